kind: motor
family: kollmorgen_akm2g_self_240v_3000rpm
manufacturer: Kollmorgen
series: AKM2G
cooling: self
winding: rated speed class 3000 rpm (2500-3600 rpm)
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
excluded:
- 'AKM2G-72R: torque_constant_nm_a, voltage_constant_v_s_rad, line_resistance_20c_ohm,
  line_inductance_h: the AKM2G-7x Motor Parameters table labels its seventh column
  P where the Performance Data table has AKM2G-72R; the columns were read in the performance
  table''s order, so that column was taken as the 72R (the 72''s fourth winding, with
  the highest current)'
- 'AKM2G-72R: row: not usable by mdsel today (left out): AKM2G-72R: R_ohm is not given
  and no completion rule provides it'
- 'AKM2G-31D: row: not usable by mdsel today (left out): line 2 (AKM2G-31D): M_n_Nm
  = 1.62 N m lies outside the motor''s own continuous-service limit, M_lim(omega_n)
  = 1.584 N m (Eq. 19-20 with P* = 69.38 W, R = 10.9 ohm, k_f1 = 0.02166 W s/rad,
  k_f2 = 0 W s2/rad2): the iron loss at the rated speed leaves too little for the
  rated current'
- 'AKM2G-32E: row: not usable by mdsel today (left out): line 3 (AKM2G-32E): M_n_Nm
  = 2.67 N m lies outside the motor''s own continuous-service limit, M_lim(omega_n)
  = 2.631 N m (Eq. 19-20 with P* = 78.27 W, R = 6.9 ohm, k_f1 = 0.03097 W s/rad, k_f2
  = 0 W s2/rad2): the iron loss at the rated speed leaves too little for the rated
  current'
- 'AKM2G-41E: row: not usable by mdsel today (left out): line 3 (AKM2G-41E): M_n_Nm
  = 2.73 N m lies outside the motor''s own continuous-service limit, M_lim(omega_n)
  = 2.726 N m (Eq. 19-20 with P* = 77.25 W, R = 6.04 ohm, k_f1 = 0.03014 W s/rad,
  k_f2 = 0 W s2/rad2): the iron loss at the rated speed leaves too little for the
  rated current'
completion:
- laws
