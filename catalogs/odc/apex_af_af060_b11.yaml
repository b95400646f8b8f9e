kind: reducer
family: apex_af_af060_b11
manufacturer: Apex Dynamics
series: AF AF060
description: motor bore 11 mm
source: Apex Dynamics, High precision high speed planetary gearbox AF / AFR Series,
  APEX-2025-02-AF/AFR SERIES-1.0-TWN (via open drive-train catalogue catalog/apex/gearbox_af.csv@a2cd4778312d649ca07491ee054d556712b53cdb)
provenance:
  default: datasheet:Apex Dynamics, High precision high speed planetary gearbox AF
    / AFR Series, APEX-2025-02-AF/AFR SERIES-1.0-TWN, printed pages 2 (ordering code),
    3 (Specifications / AF Series), 4 (Gearbox Inertia), 5 and 6 (Dimensions, row
    C3) (via open drive-train catalogue catalog/apex/gearbox_af.csv@a2cd4778312d649ca07491ee054d556712b53cdb)
