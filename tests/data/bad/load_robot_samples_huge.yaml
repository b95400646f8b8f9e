catalogs:
  motors: ../../../catalogs/phase_u3_2000rpm.csv
  reducers: ../../../catalogs/lenze_gfl06.csv
  inverters: ../../../catalogs/br_acoposmulti_5kHz.csv
axes:
  - name: ax
    load: {type: robot_joint, samples: 100000000000, link_mass_kg: 0.6, link_com_m: 0.125, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}
