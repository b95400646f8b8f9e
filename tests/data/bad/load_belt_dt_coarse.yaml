catalogs:
  motors: ../../../catalogs/phase_u3_2000rpm.csv
  reducers: ../../../catalogs/lenze_gfl06.csv
  inverters: ../../../catalogs/br_acoposmulti_5kHz.csv
axes:
  - name: ax
    load: {type: belt, r_pulley_m: 0.04, m_carriage_kg: 15, dt_s: 1.0e+6, segments: [{kind: move, duration_s: 0.5, stroke_m: 0.3}, {kind: move, duration_s: 0.5, stroke_m: -0.3}]}
