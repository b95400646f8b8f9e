kind: reducer
family: wittenstein_tp_tp110mf_b24
manufacturer: Wittenstein
series: TP+ TP+110MF
description: motor bore 24 mm
source: WITTENSTEIN alpha, Technical data / Dimension sheets TP+, ALPHA-ADVANCED-LINE-TP.PDF,
  file id 3246, search TP+ in the download centre (extract of the alpha Advanced Line
  catalogue) (via open drive-train catalogue catalog/wittenstein/gearbox_tp.csv@d2448df86e89bb4f6421a65d201d9b346be77789)
provenance:
  default: 'datasheet:WITTENSTEIN alpha, Technical data / Dimension sheets TP+, ALPHA-ADVANCED-LINE-TP.PDF,
    file id 3246, search TP+ in the download centre (extract of the alpha Advanced
    Line catalogue), TP+ MF 1-stage and 2-stage tables, PDF pages 3 to 29 (odd), printed
    pages 80 to 106; edition date: the file''s Last-Modified on the download server,
    the document prints none (via open drive-train catalogue catalog/wittenstein/gearbox_tp.csv@d2448df86e89bb4f6421a65d201d9b346be77789)'
excluded:
- 'TP+110MF, 2 stage table: rated_output_torque_nm: imperial T2N row is garbled in
  the PDF text layer and was not cross-checked; metric row is clean'
notes:
- 'TP+110MF, 2 stage, ratio 16 (all hubs): no_load_torque_nm: T012 printed 7.0 N m
  but the imperial value 52 in.lb corresponds to 5.9 N m (the ratio-20 value); metric
  value kept'
