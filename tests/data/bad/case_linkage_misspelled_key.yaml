catalogs:
  motors: ../../../catalogs/phase_u3_2000rpm.csv
  reducers: ../../../catalogs/lenze_gfl06.csv
  inverters: ../../../catalogs/br_acoposmulti_5kHz.csv
axes:
  - name: ax
    load: {type: linkage, t_c_s: 0.5, motion: {law: cycloidal, stroke_rad: 1.0}, J_kgm2: 0.1, J_harmonic: [[0.2, 0.0, 1]]}
