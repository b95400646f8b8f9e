# tests/test_exit_codes.py: exit 6. Axis "heavy" needs 100 kN m at standstill, far beyond
# every motor of the family in direct drive; axis "light" is drivable.
name: nothing feasible
catalogs:
  motors: ../../../catalogs/phase_u3_2000rpm.csv
  inverters: ../../../catalogs/br_acoposmulti_5kHz.csv
  direct_drive: true
optimizer: {n_starts: 2, seed_grid: 4, grid: 8}
axes:
  - name: heavy
    load: {type: motion, J_kgm2: 0.5, C_ext_Nm: 1.0e+5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}
  - name: light
    load: {type: motion, J_kgm2: 0.5, segments: [{kind: rise, duration_s: 0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}
