kind: motor
family: siemens_1fk2_self_3000rpm
manufacturer: Siemens
series: motors_1fk2_s120
cooling: self
winding: rated speed class 3000 rpm (3000-3000 rpm)
motor_type: PMSM
source: Siemens, 1FK2 Synchronous Motors for SINAMICS S120, Configuration Manual,
  A5E46927724B AD (via open drive-train catalogue catalog/siemens/motors_1fk2_s120.csv@0e39a73e22849ee8b77e8c7227d5c80529a23e59)
provenance:
  default: datasheet:Siemens, 1FK2 Synchronous Motors for SINAMICS S120, Configuration
    Manual, A5E46927724B AD, chapter "Data sheets and characteristics" (via open drive-train
    catalogue catalog/siemens/motors_1fk2_s120.csv@0e39a73e22849ee8b77e8c7227d5c80529a23e59)
completion:
- laws
