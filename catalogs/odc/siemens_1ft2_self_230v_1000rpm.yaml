kind: motor
family: siemens_1ft2_self_230v_1000rpm
manufacturer: Siemens
series: 1FT2
cooling: self
winding: rated speed class 1000 rpm (750-1000 rpm)
motor_type: PMSM
supply_voltage_V: 230.0
source: Siemens, catalogue D 32, SINAMICS S210 servo drive system (via open drive-train
  catalogue catalog/siemens/motors_s210.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
provenance:
  default: datasheet:Siemens, catalogue D 32, SINAMICS S210 servo drive system, "Specific
    technical specifications" of each shaft height (via open drive-train catalogue
    catalog/siemens/motors_s210.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
excluded:
- '1FT2210-2AC: rated_power_230v_w: left empty: the catalogue''s 230 V row for the
  1FT2 shaft height 100 motors is one value short'
- '1FT2210-3AB: rated_power_230v_w: left empty: the catalogue''s 230 V row for the
  1FT2 shaft height 100 motors is one value short'
- '1FT2210-4AB: rated_power_230v_w: left empty: the catalogue''s 230 V row for the
  1FT2 shaft height 100 motors is one value short'
- '1FT2210-4AC: rated_power_230v_w: left empty: the catalogue''s 230 V row for the
  1FT2 shaft height 100 motors is one value short'
- '1FT2210-5AB: rated_power_230v_w: left empty: the catalogue''s 230 V row for the
  1FT2 shaft height 100 motors is one value short'
- '1FT2206-2AC: row: not usable by mdsel today (left out): line 3 (1FT2206-2AC): I_0_A
  = 2.8 is below I_n_A = 3.75: the rated point would lie outside the continuous-service
  limit, which falls with speed from the stall point (Eq. 16-17, 19)'
- '1FT2210-3AB: row: not usable by mdsel today (left out): line 13 (1FT2210-3AB):
  I_0_A = 8.5 is below I_n_A = 8.6: the rated point would lie outside the continuous-service
  limit, which falls with speed from the stall point (Eq. 16-17, 19)'
notes:
- '1FT2206-2AC: rated_current_230v_a: 3.75 A is printed, which is above the motor''s
  stall current (2.8 A) and its converter''s 3 A. Left as printed.'
completion:
- laws
