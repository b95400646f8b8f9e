catalogs:
  motors: ../../../catalogs/phase_u3_2000rpm.csv
  reducers: ../../../catalogs/lenze_gfl06.csv
  inverters: ../../../catalogs/br_acoposmulti_5kHz.csv
axes:
  - name: ax
    load:
      type: modes
      modes:
      - {name: m0, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m1, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m2, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m3, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m4, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m5, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m6, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m7, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m8, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m9, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m10, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m11, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m12, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m13, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m14, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m15, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m16, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m17, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m18, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
      - {name: m19, share: 0.05, load: {type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}}
