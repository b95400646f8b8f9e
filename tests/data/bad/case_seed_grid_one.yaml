catalogs:
  motors: ../../../catalogs/phase_u3_2000rpm.csv
  reducers: ../../../catalogs/lenze_gfl06.csv
  inverters: ../../../catalogs/br_acoposmulti_5kHz.csv
optimizer: {seed_grid: 1}
axes:
  - name: ax
    load: {type: motion, J_kgm2: 2.0, dt_s: 0.01, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}
