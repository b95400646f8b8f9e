catalogs:
  motors: ../../../catalogs/phase_u3_2000rpm.csv
  reducers: ../../../catalogs/lenze_gfl06.csv
  inverters: ../../../catalogs/br_acoposmulti_5kHz.csv
axes:
  - name: ax
    load: {type: linkage, t_c_s: 1.0e+300, J_kgm2: 1.0, motion: {law: cycloidal, stroke_rad: 1.0}}
