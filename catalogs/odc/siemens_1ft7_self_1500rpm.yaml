kind: motor
family: siemens_1ft7_self_1500rpm
manufacturer: Siemens
series: 1FT7
cooling: self
winding: rated speed class 1500 rpm (1500-1500 rpm)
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
