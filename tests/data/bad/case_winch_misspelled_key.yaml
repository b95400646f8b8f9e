catalogs:
  motors: ../../../catalogs/phase_u3_2000rpm.csv
  reducers: ../../../catalogs/lenze_gfl06.csv
  inverters: ../../../catalogs/br_acoposmulti_5kHz.csv
axes:
  - name: w
    load: {type: winch, dt: 0.01}
