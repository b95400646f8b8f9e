kind: motor
family: siemens_1ft7_liquid_2000rpm
manufacturer: Siemens
series: 1FT7
cooling: liquid
winding: rated speed class 2000 rpm (2000-2000 rpm)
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
excluded:
- '1FT7082-5WC7: row: not usable by mdsel today (left out): line 2 (1FT7082-5WC7):
  I_0_A = 10.7 is below I_n_A = 11: the rated point would lie outside the continuous-service
  limit, which falls with speed from the stall point (Eq. 16-17, 19)'
- '1FT7084-5WC7: row: not usable by mdsel today (left out): line 2 (1FT7084-5WC7):
  I_0_A = 16.5 is below I_n_A = 17: the rated point would lie outside the continuous-service
  limit, which falls with speed from the stall point (Eq. 16-17, 19)'
- '1FT7102-5WC7: row: not usable by mdsel today (left out): line 2 (1FT7102-5WC7):
  I_0_A = 25.5 is below I_n_A = 29.3: the rated point would lie outside the continuous-service
  limit, which falls with speed from the stall point (Eq. 16-17, 19)'
- '1FT7086-5WC7: row: not usable by mdsel today (left out): line 2 (1FT7086-5WC7):
  I_0_A = 23 is below I_n_A = 24: the rated point would lie outside the continuous-service
  limit, which falls with speed from the stall point (Eq. 16-17, 19)'
- '1FT7105-5WC7: row: not usable by mdsel today (left out): line 2 (1FT7105-5WC7):
  I_0_A = 39 is below I_n_A = 40.8: the rated point would lie outside the continuous-service
  limit, which falls with speed from the stall point (Eq. 16-17, 19)'
- '1FT7108-5WC7: row: not usable by mdsel today (left out): line 2 (1FT7108-5WC7):
  I_0_A = 45.3 is below I_n_A = 47.5: the rated point would lie outside the continuous-service
  limit, which falls with speed from the stall point (Eq. 16-17, 19)'
