kind: motor
family: siemens_1ft2_self_230v_3000rpm_c
manufacturer: Siemens
series: 1FT2
cooling: self
winding: rated speed class 3000 rpm (3000-3000 rpm)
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
