kind: motor
family: catalog_rated_outside_limit
description: >
  BM2's iron loss at the rated speed, 0.01 W/rpm x 3000 rpm = 30 W, exceeds its P* = 21.9 W
  (Eq. 17 at the stall point): the continuous-service limit at the rated speed is
  M_lim(omega_n) = 0 < M_n = 2 N m, the rated point lies outside the motor's own limit curve.
