kind: motor
family: br_8lsa_3000rpm
manufacturer: B&R
series: 8LSA, self-cooled
cooling: self
winding: 3000 rpm
motor_type: PMSM
supply_voltage_V: 400
source: "Meoni & Carricato (2018), Table 7, after B&R 8LS user's manual [17]"
description: >
  Only rated torque, inertia and rated speed are published; every electrical quantity is
  filled by the completion rule `br_8lsa` (scaled from the ELAU self-cooled family, see docs/validation.md).
provenance:
  default: "paper:Table 7"
completion: [br_8lsa]
