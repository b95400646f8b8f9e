name: IMA packaging section (Sec. 4.2), ELAU SH self-cooled motors (Table 6)
description: >
  The 8 servo axes of the IMA folding section of Meoni & Carricato (2018), Sec. 4.2, at
  450 cycles/min (t_c = 60/450 s), each a linkage modelled as one inertial block with
  eta_dir = eta_inv = 0.9 (Eq. 3-4). IMA's profiles are not published: the axes in
  ima_axes.yaml are rebuilt (tools/fit_ima.py, docs/ima_profiles.md) so that L_RMS,
  omega_l,RMS and E_m match Table 3; they are a reconstruction, not IMA's data.
  Motors: ELAU SH self-cooled motors (Table 6); reducers: B&R 8GP40 size 60 incl. flipped (Table 9) and direct drive;
  inverters: B&R ACOPOSmulti at 5 kHz (Table 10). V_DC = 560 V. Energies per axis are
  net (Eq. 27, regenerated energy returned to the DC bus), as in the paper.
catalogs:
  motors: ../catalogs/elau_sh_selfcooled.csv
  reducers: ../catalogs/br_8gp40.csv
  inverters: ../catalogs/br_acoposmulti_5kHz.csv
  direct_drive: true
bus:
  V_DC_V: 560
  f_s_Hz: 5000
  regeneration: net
objective: energy
thermal: rms_torque
optimizer:
  n_starts: 12
axes_from: ima_axes.yaml
