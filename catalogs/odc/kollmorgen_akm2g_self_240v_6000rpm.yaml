kind: motor
family: kollmorgen_akm2g_self_240v_6000rpm
manufacturer: Kollmorgen
series: AKM2G
cooling: self
winding: rated speed class 6000 rpm (6200-7300 rpm)
motor_type: PMSM
supply_voltage_V: 240.0
source: Kollmorgen, AKM2G Servo Motor Selection Guide, KM_SG_000315 Rev E (EN) (via
  open drive-train catalogue catalog/kollmorgen/motors_akm2g.csv@174bc0035d19f7f6c350b5695ec086c94a2d2791)
provenance:
  default: 'datasheet:Kollmorgen, AKM2G Servo Motor Selection Guide, KM_SG_000315
    Rev E (EN), System Performance tables (printed pages 9-15); AKM2G-2x ... AKM2G-7x
    Series Motor Specifications: the Performance Data and Motor Parameters table of
    each frame with their notes (printed pages 20-49) (via open drive-train catalogue
    catalog/kollmorgen/motors_akm2g.csv@174bc0035d19f7f6c350b5695ec086c94a2d2791)'
  columns:
    d_r: derived:line-to-line R of the sheet (d_r=1.5, Sec. 2.2.2)
