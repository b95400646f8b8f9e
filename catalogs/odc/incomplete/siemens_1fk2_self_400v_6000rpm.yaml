kind: motor
family: siemens_1fk2_self_400v_6000rpm
manufacturer: Siemens
series: 1FK2
cooling: self
winding: rated speed class 6000 rpm (4500-6000 rpm)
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
excluded:
- '1FK2203-2AK: row: not usable by mdsel today (left out): 1FK2203-2AK: R_ohm is not
  given and no completion rule provides it'
- '1FK2103-2AH: row: not usable by mdsel today (left out): 1FK2103-2AH: R_ohm is not
  given and no completion rule provides it'
- '1FK2203-4AK: row: not usable by mdsel today (left out): 1FK2203-4AK: R_ohm is not
  given and no completion rule provides it'
- '1FK2204-5AK: row: not usable by mdsel today (left out): 1FK2204-5AK: R_ohm is not
  given and no completion rule provides it'
- '1FK2104-4AK: row: not usable by mdsel today (left out): 1FK2104-4AK: R_ohm is not
  given and no completion rule provides it'
- '1FK2103-4AH: row: not usable by mdsel today (left out): 1FK2103-4AH: R_ohm is not
  given and no completion rule provides it'
- '1FK2104-5AK: row: not usable by mdsel today (left out): 1FK2104-5AK: R_ohm is not
  given and no completion rule provides it'
