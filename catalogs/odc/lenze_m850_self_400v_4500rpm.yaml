kind: motor
family: lenze_m850_self_400v_4500rpm
manufacturer: Lenze
series: m850
cooling: self
winding: rated speed class 4500 rpm (3960-3960 rpm)
motor_type: PMSM
supply_voltage_V: 400.0
source: 'Lenze, Project planning, Servo motors: m850 synchronous servo motor, version
  7.0 (via open drive-train catalogue catalog/lenze/motors_m850.csv@fa845870c34394e1f0a86e4d6793e971973d48f6)'
provenance:
  default: 'datasheet:Lenze, Project planning, Servo motors: m850 synchronous servo
    motor, version 7.0, Technical data: Rated data, Inverter mains connection 400
    V, Self-ventilated motors (pages 33 to 35); Selection tables, i950 cabinet servo
    inverter at 3x 400 V (pages 37 and 38); Weights, Additional weights (page 57);
    Product extensions, Brakes (pages 67 and 68) (via open drive-train catalogue catalog/lenze/motors_m850.csv@fa845870c34394e1f0a86e4d6793e971973d48f6)'
  columns:
    d_r: derived:line-to-line R of the sheet (d_r=1.5, Sec. 2.2.2)
