kind: reducer
family: neugart_plfe_plfe064
manufacturer: Neugart
series: PLFE PLFE064
source: Neugart, Complete gearbox catalog 05.2026 (100324320), English; Neugart, product
  catalogue chapter PLFE, 05.2026, English (via open drive-train catalogue catalog/neugart/gearbox_plfe.csv@a2cd4778312d649ca07491ee054d556712b53cdb)
provenance:
  default: 'datasheet:Neugart, product catalogue chapter PLFE, 05.2026, English, Technical
    data, printed pages 48 to 50: Gearbox characteristics, Output shaft loads, Input
    characteristics, Output torques (T2Z, T2max, T2D, T2Stop), Input speeds (n1D,
    n1max) (via open drive-train catalogue catalog/neugart/gearbox_plfe.csv@a2cd4778312d649ca07491ee054d556712b53cdb)'
notes:
- 'PLFE064 (all rows): max_radial_force_n, max_tilting_moment_nm: printed Fr max 900
  N and MK max 20 N m are below those of the smaller PLFE055 (1150 N, 25 N m); kept
  as printed'
