kind: motor
family: siemens_1ft2_self_400v_2000rpm
manufacturer: Siemens
series: 1FT2
cooling: self
winding: rated speed class 2000 rpm (2000-2000 rpm)
motor_type: PMSM
supply_voltage_V: 400.0
source: Siemens, catalogue D 32, SINAMICS S210 servo drive system (via open drive-train
  catalogue catalog/siemens/motors_s210.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
provenance:
  default: datasheet:Siemens, catalogue D 32, SINAMICS S210 servo drive system, "Specific
    technical specifications" of each shaft height (via open drive-train catalogue
    catalog/siemens/motors_s210.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
excluded:
- '1FT2210-2AC: rated_power_230v_w: left empty: the catalogue''s 230 V row for the
  1FT2 shaft height 100 motors is one value short'
- '1FT2210-3AC: rated_power_230v_w: left empty: the catalogue''s 230 V row for the
  1FT2 shaft height 100 motors is one value short'
- '1FT2210-4AC: rated_power_230v_w: left empty: the catalogue''s 230 V row for the
  1FT2 shaft height 100 motors is one value short'
notes:
- '1FT2206-2AC: rated_current_230v_a: 3.75 A is printed, which is above the motor''s
  stall current (2.8 A) and its converter''s 3 A. Left as printed.'
completion:
- laws
