kind: motor
family: siemens_1ft2_forced_230v_1000rpm_b
manufacturer: Siemens
series: 1FT2
cooling: forced
winding: rated speed class 1000 rpm (1000-1000 rpm)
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
