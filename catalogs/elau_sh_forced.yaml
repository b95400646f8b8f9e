kind: motor
family: elau_sh_forced
manufacturer: ELAU (Schneider Electric)
series: PacDrive SH, forced ventilation
cooling: forced
winding: standard
motor_type: PMSM
source: "Meoni & Carricato (2018), Table 5, after Schneider Electric PacDrive SH manual [16]"
description: >
  Inertia, mass, rated torque and speed as printed in Table 5. Every motor of this table is
  the forced-ventilated version of a motor of Table 6 (same name, same inertia): the
  completion rule `elau_forced` takes the winding data from the completed self-cooled family.
provenance:
  default: "paper:Table 5"
completion: [elau_forced]
