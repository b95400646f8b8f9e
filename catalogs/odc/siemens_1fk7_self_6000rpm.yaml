kind: motor
family: siemens_1fk7_self_6000rpm
manufacturer: Siemens
series: 1FK7
cooling: self
winding: rated speed class 6000 rpm (6000-6000 rpm)
motor_type: PMSM
source: Siemens, catalogue D 21.4, SINAMICS S120 and SIMOTICS (via open drive-train
  catalogue catalog/siemens/motors_s120.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
provenance:
  default: datasheet:Siemens, catalogue D 21.4, SINAMICS S120 and SIMOTICS, selection
    and ordering data of the SIMOTICS S synchronous motors (via open drive-train catalogue
    catalog/siemens/motors_s120.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
  columns:
    M_max_Nm: datasheet:Siemens data sheet service, one data sheet per motor, the
      data sheet of the full part number in data_sheet_part_number (via open drive-train
      catalogue catalog/siemens/motors_s120_electrical.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
    I_max_A: datasheet:Siemens data sheet service, one data sheet per motor, the data
      sheet of the full part number in data_sheet_part_number (via open drive-train
      catalogue catalog/siemens/motors_s120_electrical.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
    n_max_rpm: datasheet:Siemens data sheet service, one data sheet per motor, the
      data sheet of the full part number in data_sheet_part_number (via open drive-train
      catalogue catalog/siemens/motors_s120_electrical.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
    k_T_NmA: datasheet:Siemens data sheet service, one data sheet per motor, the data
      sheet of the full part number in data_sheet_part_number (via open drive-train
      catalogue catalog/siemens/motors_s120_electrical.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
    k_e_Vs_rad: datasheet:Siemens data sheet service, one data sheet per motor, the
      data sheet of the full part number in data_sheet_part_number (via open drive-train
      catalogue catalog/siemens/motors_s120_electrical.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
    tau_th_s: datasheet:Siemens data sheet service, one data sheet per motor, the
      data sheet of the full part number in data_sheet_part_number (via open drive-train
      catalogue catalog/siemens/motors_s120_electrical.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
    R_ohm: datasheet:Siemens data sheet service, one data sheet per motor, the data
      sheet of the full part number in data_sheet_part_number (via open drive-train
      catalogue catalog/siemens/motors_s120_electrical.csv@7cf547a4fbe8b5adbcdcae4060f11b1c6823359e)
    d_r: derived:phase R of the sheet (d_r=3, Sec. 2.2.2)
completion:
- laws
excluded:
- '1FK7022-5AK7: row: not usable by mdsel today (left out): 1FK7022-5AK7: R_ohm is
  not given and no completion rule provides it'
- '1FK7040-2AK7: row: not usable by mdsel today (left out): line 7 (1FK7040-2AK7):
  M_n_Nm = 1.1 N m lies outside the motor''s own continuous-service limit, M_lim(omega_n)
  = 1.061 N m (Eq. 19-20 with P* = 50.53 W, R = 2.87 ohm, k_f1 = 0.04503 W s/rad,
  k_f2 = 0 W s2/rad2): the iron loss at the rated speed leaves too little for the
  rated current'
