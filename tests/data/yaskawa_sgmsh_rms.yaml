name: Ball-screw feed on a Yaskawa Sigma-II SGMSH, near its rated torque (issue 20)
description: >
  The Yaskawa Sigma-7 ball-screw feed of cases/yaskawa_ballscrew_feed.yaml (same screw,
  coupling, friction, efficiency and 0.25 m stroke in 1.1 s every 1.5 s) with a 1860 kg
  table instead of 80 kg, sized over the SGMSH 200 V family. SGMSH-10AA then runs at
  T_rms 3.21 N m, above its rated 3.18 N m: it passes only because its stall torque, and
  with it the continuous-service curve, is estimated from the P* law (the sheet gives no
  stall point). Its verdict is "feasible within estimate error".
catalogs:
  motors: ../../mdsel/catalogs/yaskawa_sgmsh_200v.csv
  direct_drive: true
objective: rated_torque
thermal: rms_torque
axes:
  - name: feed
    mechanism: horizontal ball screw, direct coupling
    load:
      type: ball_screw
      lead_m: 0.005
      d_screw_m: 0.016
      L_screw_m: 0.8
      rho_screw_kgm3: 7870           # Yaskawa's steel density
      J_coupling_kgm2: 3.375e-5      # m d^2/8 = 0.3 kg x (0.03 m)^2 / 8
      m_carriage_kg: 1860
      mu: 0.2
      eta: 0.9
      g_m_s2: 9.8
      inertia_through_eta: false     # vendors' convention: J_L = m (P_B/2 pi)^2
      dt_s: 1.0e-4
      segments:
        - {kind: move, duration_s: 1.1, stroke_m: 0.25, law: const_accel,
           cruise_fraction: 0.8181818181818182, index: true}   # 0.1 + 0.9 + 0.1 s
        - {kind: dwell, duration_s: 0.4}
