kind: reducer
family: neugart_pln_pln190
manufacturer: Neugart
series: PLN PLN190
source: Neugart, Complete gearbox catalog 05.2026 (100324320), English; Neugart, product
  catalogue chapter PLN, 05.2026, English (via open drive-train catalogue catalog/neugart/gearbox_pln.csv@a2cd4778312d649ca07491ee054d556712b53cdb)
provenance:
  default: 'datasheet:Neugart, product catalogue chapter PLN, 05.2026, English, Technical
    data, printed pages 130 to 132: Gearbox characteristics, Output shaft loads, Input
    characteristics, Output torques (T2Z, T2max, T2D, T2Stop), Input speeds (n1D,
    n1max) (via open drive-train catalogue catalog/neugart/gearbox_pln.csv@a2cd4778312d649ca07491ee054d556712b53cdb)'
