kind: motor
family: phase_u3_3000rpm
manufacturer: Phase Motion Control
series: U3 (forced ventilation)
cooling: forced
winding: 3000 rpm
motor_type: PMSM
source: "Meoni & Carricato (2018), Table 4, after PHASE Motion Control U3 catalog [29]"
description: >
  The paper's Table 4 gives, per motor, inertia, mass and, for the 3000 rpm winding, rated
  torque and linear torque constant. Resistance, stall and peak points and maximum speed
  are not published: they are filled by the completion rule `phase_u3` (mdsel/catalog/completion.py).
provenance:
  default: "paper:Table 4"
completion: [phase_u3]
