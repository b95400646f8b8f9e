kind: motor
family: wittenstein_premo_320v
manufacturer: WITTENSTEIN alpha
series: premo (SP/TP/XP servo actuators), motor data for 320 V DC link
cooling: self
winding: 320 V DC-link winding (no rated speed given)
motor_type: PMSM
supply_voltage_V: 320
source: "WITTENSTEIN premo operating manual rev.02, Tbl-16 'Motor specifications premo 320 V'; copy at manualshive.com (https://manualshive.com/en/manual/wittenstein-alpha/premo-sp-series/990162?page=30); transcribed in ../shared/data/datasheets/wittenstein_premo_motor_320V.csv"
description: >
  Six motor (stator) sizes 1C, 2C, 1D, 2D, 1F, 3F of the premo servo actuators (motor with
  integrated alpha planetary gearhead); the values are the motor's. supply_voltage_V is the
  DC-link voltage U_DC = 320 V given by the table (not an AC line voltage). The table gives
  k_t [N m/A rms], the stall point T0/I0, the peak point Tmax/Imax, the terminal
  resistance R (line-to-line, so d_r = 3/2, paper Sec. 2.2.2) and J without brake.
  NOT given: any rated point (M_n, n_n, I_n) — so the required size index M_n and omega_n
  are missing and this family cannot be used before a completion rule supplies them —,
  the maximum mechanical speed n_max, the mass (the actuator's mass includes the gearhead)
  and any point of the continuous-service curve other than stall. Cooling is not stated;
  "self" (no fan) is assumed.
  Sheet quantities without a catalog column, per size 1C/2C/1D/2D/1F/3F:
  no-load speed at 320 V n0 = 10530/9330/8855/7023/7166/6908 rpm (a voltage limit, not
  the mechanical n_max, hence not put in n_max_rpm); maximum power Pmax =
  0.9/1.88/1.38/2.49/2.75/8.98 kW; thermal resistance Rth = 1.19/0.94/0.98/0.81/0.71/0.54 K/W;
  thermal time constant 12.0/15.7/13.0/17.4/24.0/33.2 min; J with brake
  0.23/0.45/0.52/1.08/1.68/5.34 kg cm^2; also k_e, L, tau_e, pole pairs (4).
  With d_r = 3/2, P* = d_r R I0^2 times Rth gives a stall temperature rise of 64-83 K with
  the sheet's R (docs/datasheet_families.md): consistent across the family.
provenance:
  default: "datasheet:https://manualshive.com/en/manual/wittenstein-alpha/premo-sp-series/990162?page=30"
  columns:
    d_r: "datasheet:https://manualshive.com/en/manual/wittenstein-alpha/premo-sp-series/990162?page=30 (R given as terminal resistance => line-to-line, d_r = 3/2)"
