name: Ball-screw feed on real makers' data (Bosch Rexroth MS2N, Neugart PLE060, ctrlX DRIVE)
description: >
  The Yaskawa ball-screw feed of cases/yaskawa_ballscrew_feed.yaml (80 kg table, lead 5 mm,
  0.25 m at 15 m/min, 40 times a minute) sized from families imported from the open
  drive-train catalogue (catalogs/odc/, mdsel catalog import-odc): self-cooled MS2N
  motors of the 6000 rpm class at 400 V, the Neugart PLE060 planetary gearbox (every
  ratio, with its T2N/T2B/n1N/n1max ratings) or direct drive, and the ctrlX DRIVE XCS2
  single-axis drives (k_i of Eq. 12 estimated, Table 10 of the paper), chosen with the
  pair: each motor is scored with every XCS2 drive up to the first that covers its peak
  and stall currents (docs/model.md, "Drives chosen with the pair"). Energy objective.
catalogs:
  motors: ../catalogs/odc/rexroth_ms2n_self_400v_6000rpm.csv
  reducers: ../catalogs/odc/neugart_ple_ple060.csv
  drives: ../catalogs/odc/rexroth_ctrlxdrivexcs2_400v.csv   # chosen with the pair
  direct_drive: true
bus: {V_DC_V: 560, regeneration: net}
objective: energy
optimizer: {n_starts: 4, seed: 0}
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
      m_carriage_kg: 80
      mu: 0.2
      eta: 0.9
      g_m_s2: 9.8
      inertia_through_eta: false     # vendors' convention: J_L = m (P_B/2 pi)^2
      dt_s: 1.0e-4
      segments:
        - {kind: move, duration_s: 1.1, stroke_m: 0.25, law: const_accel,
           cruise_fraction: 0.8181818181818182, index: true}   # 0.1 + 0.9 + 0.1 s
        - {kind: dwell, duration_s: 0.4}
