kind: reducer
family: apex_af_af100_b19
manufacturer: Apex Dynamics
series: AF AF100
description: motor bore 19 mm
source: Apex Dynamics, High precision high speed planetary gearbox AF / AFR Series,
  APEX-2025-02-AF/AFR SERIES-1.0-TWN (via open drive-train catalogue catalog/apex/gearbox_af.csv@a2cd4778312d649ca07491ee054d556712b53cdb)
provenance:
  default: datasheet:Apex Dynamics, High precision high speed planetary gearbox AF
    / AFR Series, APEX-2025-02-AF/AFR SERIES-1.0-TWN, printed pages 2 (ordering code),
    3 (Specifications / AF Series), 4 (Gearbox Inertia), 5 and 6 (Dimensions, row
    C3) (via open drive-train catalogue catalog/apex/gearbox_af.csv@a2cd4778312d649ca07491ee054d556712b53cdb)
notes:
- 'AF100 (all rows): max_axial_force_n: AFR table of the same catalogue gives 5800
  N for this output size against 5820 N here; AF table value kept'
