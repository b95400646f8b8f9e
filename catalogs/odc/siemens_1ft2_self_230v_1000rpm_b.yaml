kind: motor
family: siemens_1ft2_self_230v_1000rpm_b
manufacturer: Siemens
series: 1FT2
cooling: self
winding: rated speed class 1000 rpm (1000-1000 rpm)
motor_type: PMSM
supply_voltage_V: 230.0
source: Siemens, catalogue D 32, SINAMICS S210 servo drive system (via open drive-train
  catalogue catalog/siemens/motors_s210.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
provenance:
  default: datasheet:Siemens, catalogue D 32, SINAMICS S210 servo drive system, "Specific
    technical specifications" of each shaft height (via open drive-train catalogue
    catalog/siemens/motors_s210.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
excluded:
- '1FT2210-3AC: rated_power_230v_w: left empty: the catalogue''s 230 V row for the
  1FT2 shaft height 100 motors is one value short'
- '1FT2210-3AC: row: not usable by mdsel today (left out): line 3 (1FT2210-3AC): I_0_A
  = 15 is below I_n_A = 15.5: the rated point would lie outside the continuous-service
  limit, which falls with speed from the stall point (Eq. 16-17, 19)'
completion:
- laws
