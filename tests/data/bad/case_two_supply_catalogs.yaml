catalogs:
  motors: ../../../catalogs/phase_u3_2000rpm.csv
  reducers: ../../../catalogs/lenze_gfl06.csv
  inverters: ../../../catalogs/br_acoposmulti_5kHz.csv
  supply: [../../../catalogs/odc/siemens_linemoduless120.csv, ../../../catalogs/odc/siemens_linemoduless120.csv]
bus:
  f_s_Hz: 5000
  regeneration: net
axes:
  - name: ax
    load: {type: motion, J_kgm2: 2.0, C_ext_Nm: 50.0, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}
