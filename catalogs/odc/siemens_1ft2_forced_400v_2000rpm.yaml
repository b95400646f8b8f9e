kind: motor
family: siemens_1ft2_forced_400v_2000rpm
manufacturer: Siemens
series: 1FT2
cooling: forced
winding: rated speed class 2000 rpm (2000-3000 rpm)
motor_type: PMSM
supply_voltage_V: 400.0
source: Siemens, catalogue D 32, SINAMICS S210 servo drive system (via open drive-train
  catalogue catalog/siemens/motors_s210.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
provenance:
  default: datasheet:Siemens, catalogue D 32, SINAMICS S210 servo drive system, "Specific
    technical specifications" of each shaft height (via open drive-train catalogue
    catalog/siemens/motors_s210.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
completion:
- laws
