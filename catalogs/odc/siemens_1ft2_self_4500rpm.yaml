kind: motor
family: siemens_1ft2_self_4500rpm
manufacturer: Siemens
series: motors_1ft2_s120
cooling: self
winding: rated speed class 4500 rpm (4500-4500 rpm)
motor_type: PMSM
source: Siemens, 1FT2 synchronous motors for SINAMICS S120, Configuration Manual,
  A5E50645584B AC (via open drive-train catalogue catalog/siemens/motors_1ft2_s120.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
provenance:
  default: datasheet:Siemens, 1FT2 synchronous motors for SINAMICS S120, Configuration
    Manual, A5E50645584B AC, chapter "Data sheets and characteristics" (via open drive-train
    catalogue catalog/siemens/motors_1ft2_s120.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
completion:
- laws
excluded:
- '1FT2205-2AH: row: not usable by mdsel today (left out): line 4 (1FT2205-2AH): omega_max_rad_s
  (column n_max_rpm) = 31.4159 is below omega_n_rad_s (column n_n_rpm) = 471.239:
  the rated speed would lie beyond the motor''s maximum speed, outside its own limit
  curve (M_lim = 0 there)'
