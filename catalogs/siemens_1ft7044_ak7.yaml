kind: motor
family: siemens_1ft7044_ak7
manufacturer: Siemens
series: 1FT7 (1FT7044-AK7)
cooling: self
winding: 6000 rpm (AK7)
motor_type: PMSM
supply_voltage_V: null
source: "Siemens 1FT7 Configuration Manual (PFT7S) 01/2009, Table 4-8; copy at easymanua.ls (https://www.easymanua.ls/siemens/1ft7/manual/704590?p=90); transcribed in ../shared/data/datasheets/siemens_1FT7044-AK7_single.csv"
description: >
  One motor only: a one-member family, which cannot be interpolated or fitted as a
  continuous catalog; use it as a discrete candidate and as a complete validation point
  (it is the only motor in the datasheets with R, stall, rated and peak points all given).
  Values for a 100 K winding temperature rise are used: M_n = 2 N m (100 K),
  M_0 = 5 N m and I_0 = 5.7 A (100 K). The sheet also gives the 60 K values
  M_0 = 4.4 N m, I_0 = 4.8 A (not used). R = 0.61 ohm is per phase at 20 C, so d_r = 3
  (P = 3 R_ph I^2). n_max = 9000 rpm is the maximum permissible mechanical speed; the
  sheet also gives 10100 rpm as the maximum permissible speed for the inverter (voltage)
  limit. J (5.43 kg cm^2) and mass (7.2 kg) are without brake (with brake: 6.3 kg cm^2,
  8.1 kg). Not given: a second point of the continuous-service curve; the supply voltage
  (not in the table; left null). Cooling is not stated in the transcribed rows; "self"
  (natural cooling, no fan) is assumed.
  Other sheet values without a catalog column: 6 poles; optimum speed 4500 rpm and power
  1.41 kW; k_E = 57 V/1000 rpm; L_D = 4.2 mH; tau_el = 7 ms; tau_mech = 1.3 ms;
  tau_th = 35 min; torsional stiffness 9500 N m/rad; recommended Motor Module 9 A rated,
  18 A max, with M_max,inv = 15 N m at 18 A (a fourth point of the torque-current curve,
  used as a check in tools/datasheet_stats.py).
provenance:
  default: "datasheet:https://www.easymanua.ls/siemens/1ft7/manual/704590?p=90"
  columns:
    M_n_Nm: "datasheet:https://www.easymanua.ls/siemens/1ft7/manual/704590?p=90 (100 K)"
    M_0_Nm: "datasheet:https://www.easymanua.ls/siemens/1ft7/manual/704590?p=90 (100 K)"
    I_0_A: "datasheet:https://www.easymanua.ls/siemens/1ft7/manual/704590?p=90 (100 K)"
    R_ohm: "datasheet:https://www.easymanua.ls/siemens/1ft7/manual/704590?p=90 (per phase, 20 C)"
    d_r: "datasheet:https://www.easymanua.ls/siemens/1ft7/manual/704590?p=90 (R given per phase => d_r = 3)"
    n_max_rpm: "datasheet:https://www.easymanua.ls/siemens/1ft7/manual/704590?p=90 (max permissible mechanical speed)"
