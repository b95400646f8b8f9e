kind: motor
family: br_8ls_self_400v_6000rpm_b
manufacturer: B&R
series: 8LSA...-3
cooling: self
winding: rated speed class 6000 rpm (6000-6000 rpm)
motor_type: PMSM
supply_voltage_V: 400.0
source: B&R Industrial Automation, 8LS...-3 three-phase synchronous motors, user's
  manual V2.51, MAMOT2-ENG (via open drive-train catalogue catalog/br/motors_8ls.csv@fa845870c34394e1f0a86e4d6793e971973d48f6)
provenance:
  default: datasheet:B&R Industrial Automation, 8LS...-3 three-phase synchronous motors,
    user's manual V2.51, MAMOT2-ENG, chapter 2.14 8LSA - Technical data, pages 52
    to 167 (tables 2.14.1 to 2.14.9) (via open drive-train catalogue catalog/br/motors_8ls.csv@fa845870c34394e1f0a86e4d6793e971973d48f6)
  columns:
    d_r: derived:line-to-line R of the sheet (d_r=1.5, Sec. 2.2.2)
