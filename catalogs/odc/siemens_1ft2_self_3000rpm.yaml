kind: motor
family: siemens_1ft2_self_3000rpm
manufacturer: Siemens
series: motors_1ft2_s120
cooling: self
winding: rated speed class 3000 rpm (3000-3000 rpm)
motor_type: PMSM
source: Siemens, 1FT2 synchronous motors for SINAMICS S120, Configuration Manual,
  A5E50645584B AC (via open drive-train catalogue catalog/siemens/motors_1ft2_s120.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
provenance:
  default: datasheet:Siemens, 1FT2 synchronous motors for SINAMICS S120, Configuration
    Manual, A5E50645584B AC, chapter "Data sheets and characteristics" (via open drive-train
    catalogue catalog/siemens/motors_1ft2_s120.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
notes:
- '1FT2105-4AH: rated_speed_rad_s: manual prints 3000 rpm; its own rated torque and
  power, and the S210 catalogue, imply 4500 rpm. Left as printed.'
- '1FT2206-4AH: rated_speed_rad_s: manual prints 3000 rpm; its own rated torque and
  power, and the S210 catalogue, imply 4500 rpm. Left as printed.'
completion:
- laws
