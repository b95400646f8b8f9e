kind: supply
family: siemens_linemoduless120
manufacturer: Siemens
series: line_modules_s120
sorted: false
description: 'supply (line) modules; regenerative = 1: smart or active infeed (feeds
  braking back to the line), 0: basic diode infeed (needs a braking resistor)'
source: Siemens, Catalog NC 82, SINUMERIK MC, SINAMICS S120 and SIMOTICS (via open
  drive-train catalogue catalog/siemens/line_modules_s120.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
provenance:
  default: datasheet:Siemens, Catalog NC 82, SINUMERIK MC, SINAMICS S120 and SIMOTICS,
    chapter 4, Line Modules, "Technical specifications" (via open drive-train catalogue
    catalog/siemens/line_modules_s120.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
  columns:
    V_DC_trip_V: datasheet:Siemens, SINAMICS S120 Equipment Manual Booksize Power
      Sections (GH2), 6SL3097-2AC00-0BP1, Table 3-10 "Technical specifications of
      Active Line Modules", overvoltage trip threshold (via open drive-train catalogue
      catalog/siemens/dc_link_trip_s120.csv@e6ecea4ac489fbf92b8b334141103b1fa33437a6)
notes:
- '6SL3130-6TE25-5AA3: s6_dc_link_current_a, max_dc_link_current_a: 138 A and 178
  A imply about 510 V DC link, whereas all other modules follow power / 600 V; kept
  as printed'
