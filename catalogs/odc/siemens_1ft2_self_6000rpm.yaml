kind: motor
family: siemens_1ft2_self_6000rpm
manufacturer: Siemens
series: motors_1ft2_s120
cooling: self
winding: rated speed class 6000 rpm (6000-6000 rpm)
motor_type: PMSM
source: Siemens, 1FT2 synchronous motors for SINAMICS S120, Configuration Manual,
  A5E50645584B AC (via open drive-train catalogue catalog/siemens/motors_1ft2_s120.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
provenance:
  default: datasheet:Siemens, 1FT2 synchronous motors for SINAMICS S120, Configuration
    Manual, A5E50645584B AC, chapter "Data sheets and characteristics" (via open drive-train
    catalogue catalog/siemens/motors_1ft2_s120.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
completion:
- laws
