kind: motor
family: siemens_1fk2_self_230v_1000rpm
manufacturer: Siemens
series: 1FK2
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
completion:
- laws
excluded:
- '1FK2210-3AB: row: not usable by mdsel today (left out): line 5 (1FK2210-3AB): I_0_A
  = 8.5 is below I_n_A = 8.6: the rated point would lie outside the continuous-service
  limit, which falls with speed from the stall point (Eq. 16-17, 19)'
