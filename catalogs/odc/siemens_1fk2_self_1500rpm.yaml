kind: motor
family: siemens_1fk2_self_1500rpm
manufacturer: Siemens
series: motors_1fk2_s120
cooling: self
winding: rated speed class 1500 rpm (1500-1500 rpm)
motor_type: PMSM
source: Siemens, 1FK2 Synchronous Motors for SINAMICS S120, Configuration Manual,
  A5E46927724B AD (via open drive-train catalogue catalog/siemens/motors_1fk2_s120.csv@0e39a73e22849ee8b77e8c7227d5c80529a23e59)
provenance:
  default: datasheet:Siemens, 1FK2 Synchronous Motors for SINAMICS S120, Configuration
    Manual, A5E46927724B AD, chapter "Data sheets and characteristics" (via open drive-train
    catalogue catalog/siemens/motors_1fk2_s120.csv@0e39a73e22849ee8b77e8c7227d5c80529a23e59)
excluded:
- '1FK2308-3AB: rotor_inertia_kgm2: left empty: the manual prints the garbled value
  ''1,60,1'''
- '1FK2308-3AB: row: not usable by mdsel today (left out): line 2 (1FK2308-3AB): J_m_kgm2
  (column J_m_kgcm2) is required'
completion:
- laws
