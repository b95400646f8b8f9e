kind: braking_resistor
family: siemens_brakings120
manufacturer: Siemens
series: braking_s120
sorted: false
source: Siemens, Catalog NC 82, SINUMERIK MC, SINAMICS S120 and SIMOTICS (via open
  drive-train catalogue catalog/siemens/braking_s120.csv@0e39a73e22849ee8b77e8c7227d5c80529a23e59)
provenance:
  default: datasheet:Siemens, Catalog NC 82, SINUMERIK MC, SINAMICS S120 and SIMOTICS,
    chapter 4, DC link components, Braking Module and Braking resistors (via open
    drive-train catalogue catalog/siemens/braking_s120.csv@0e39a73e22849ee8b77e8c7227d5c80529a23e59)
notes:
- '6SN1113-1AA00-0DA0: peak_power_w: 25 kW at 17 ohm does not equal U^2/R at 770 V
  (about 35 kW), unlike the other three resistors; kept as printed'
