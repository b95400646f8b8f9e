name: A belt axis no shipped unit can drive (exit 6 test)
description: >
  The belt axis of cases/belt_axis.yaml with a 20 t carriage moved 0.8 m in 0.5 s: far
  beyond every B&R 8LSA motor with every 8GP40 reducer or direct drive. Used by
  tests/commands/test_axis.py and test_machine.py to check that "nothing feasible" exits 6 with one stderr line.
catalogs:
  motors: ../../catalogs/br_8lsa_3000rpm.csv
  reducers: ../../catalogs/br_8gp40.csv
  inverters: ../../catalogs/br_acoposmulti_5kHz.csv
  direct_drive: true
bus: {V_DC_V: 560, f_s_Hz: 5000, regeneration: net}
objective: energy
optimizer: {n_starts: 2, seed_grid: 4, grid: 8}  # few stage-1 starts: a fast test
axes:
  - name: heavy
    load:
      type: belt
      r_pulley_m: 0.04
      J_pulley_kgm2: 5.0e-4
      J_idler_kgm2: 5.0e-4
      m_belt_kg: 1.2
      m_carriage_kg: 20000
      mu: 0.01
      eta: 0.95
      segments:
        - {kind: move, duration_s: 0.5, stroke_m: 0.8, law: poly345}
        - {kind: dwell, duration_s: 0.25}
        - {kind: move, duration_s: 0.5, stroke_m: -0.8, law: poly345}
        - {kind: dwell, duration_s: 0.25}
