kind: motor
family: beckhoff_am8500_self_480v_3000rpm
manufacturer: Beckhoff
series: AM8500
cooling: self
winding: rated speed class 3000 rpm (2800-3400 rpm)
motor_type: PMSM
supply_voltage_V: 480.0
source: Beckhoff, AM8000 and AM8500 Synchronous Servomotors, operating instructions,
  version 4.9.1 (via open drive-train catalogue catalog/beckhoff/motors_am8000.csv@fa845870c34394e1f0a86e4d6793e971973d48f6)
provenance:
  default: datasheet:Beckhoff, AM8000 and AM8500 Synchronous Servomotors, operating
    instructions, version 4.9.1, chapter 4 "Technical data", sections 4.4 to 4.9 (pages
    33 to 77), tables "Electrical data" and "Mechanical data" (via open drive-train
    catalogue catalog/beckhoff/motors_am8000.csv@fa845870c34394e1f0a86e4d6793e971973d48f6)
  columns:
    d_r: derived:line-to-line R of the sheet (d_r=1.5, Sec. 2.2.2)
