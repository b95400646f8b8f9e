kind: reducer
family: wittenstein_sp_sp060mf_b19
manufacturer: Wittenstein
series: SP+ SP+060MF
description: motor bore 19 mm
source: WITTENSTEIN alpha, Technical data / Dimension sheets SP+, ALPHA-ADVANCED-LINE-SP.PDF,
  file id 3243, search SP+ in the download centre (extract of the alpha Advanced Line
  catalogue) (via open drive-train catalogue catalog/wittenstein/gearbox_sp.csv@a2cd4778312d649ca07491ee054d556712b53cdb)
provenance:
  default: 'datasheet:WITTENSTEIN alpha, Technical data / Dimension sheets SP+, ALPHA-ADVANCED-LINE-SP.PDF,
    file id 3243, search SP+ in the download centre (extract of the alpha Advanced
    Line catalogue), SP+ MF 1-stage and 2-stage tables, PDF pages 3 to 29 (odd), printed
    pages 26 to 52; edition date: the file''s Last-Modified on the download server,
    the document prints none (via open drive-train catalogue catalog/wittenstein/gearbox_sp.csv@a2cd4778312d649ca07491ee054d556712b53cdb)'
