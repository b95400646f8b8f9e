kind: reducer
family: siemens_nlc_nlc060_b04
manufacturer: Siemens
series: NLC NLC060
description: motor bore 04 mm
source: Siemens, Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual,
  A5E54515894B AA (via open drive-train catalogue catalog/siemens/gearbox_nlc.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
provenance:
  default: datasheet:Siemens, Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment
    Manual, A5E54515894B AA, chapter 6 (via open drive-train catalogue catalog/siemens/gearbox_nlc.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
