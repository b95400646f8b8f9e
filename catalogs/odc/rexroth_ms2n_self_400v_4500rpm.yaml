kind: motor
family: rexroth_ms2n_self_400v_4500rpm
manufacturer: Bosch Rexroth
series: MS2N
cooling: self
winding: rated speed class 4500 rpm (3800-4980 rpm)
motor_type: PMSM
supply_voltage_V: 400.0
source: Bosch Rexroth, MS2N Synchronous Servo Motors, project planning manual, R911347583
  (DOK-MOTOR*-MS2N*******-PR11-EN-P) (via open drive-train catalogue catalog/rexroth/motors_ms2n.csv@fa845870c34394e1f0a86e4d6793e971973d48f6)
provenance:
  default: datasheet:Bosch Rexroth, MS2N Synchronous Servo Motors, project planning
    manual, R911347583 (DOK-MOTOR*-MS2N*******-PR11-EN-P), chapter 6 "Technical data",
    sections 6.2 to 6.7 (MS2N03 to MS2N10), one table per motor, pages 76 to 337;
    rated-data definition chapter 5.3, page 64 (via open drive-train catalogue catalog/rexroth/motors_ms2n.csv@fa845870c34394e1f0a86e4d6793e971973d48f6)
  columns:
    d_r: derived:line-to-line R of the sheet (d_r=1.5, Sec. 2.2.2)
