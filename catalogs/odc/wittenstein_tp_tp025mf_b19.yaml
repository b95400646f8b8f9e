kind: reducer
family: wittenstein_tp_tp025mf_b19
manufacturer: Wittenstein
series: TP+ TP+025MF
description: motor bore 19 mm
source: WITTENSTEIN alpha, Technical data / Dimension sheets TP+, ALPHA-ADVANCED-LINE-TP.PDF,
  file id 3246, search TP+ in the download centre (extract of the alpha Advanced Line
  catalogue) (via open drive-train catalogue catalog/wittenstein/gearbox_tp.csv@d2448df86e89bb4f6421a65d201d9b346be77789)
provenance:
  default: 'datasheet:WITTENSTEIN alpha, Technical data / Dimension sheets TP+, ALPHA-ADVANCED-LINE-TP.PDF,
    file id 3246, search TP+ in the download centre (extract of the alpha Advanced
    Line catalogue), TP+ MF 1-stage and 2-stage tables, PDF pages 3 to 29 (odd), printed
    pages 80 to 106; edition date: the file''s Last-Modified on the download server,
    the document prints none (via open drive-train catalogue catalog/wittenstein/gearbox_tp.csv@d2448df86e89bb4f6421a65d201d9b346be77789)'
