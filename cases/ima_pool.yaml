name: IMA packaging section (Sec. 4.2) sized from the whole shipped real-maker pool
description: >
  The 8 rebuilt IMA axes of cases/ima.yaml (ima_axes.yaml: a reconstruction fitted to
  Table 3, not IMA's data) sized from every real maker's motor and gearbox shipped with
  mdsel at once: every motor family imported from the open drive-train catalogue
  (catalogs/odc/, not catalogs/odc/incomplete) at the 400 V class where a maker rates the
  same motor at several supplies (the IMA's 560 V DC bus: Beckhoff's 480 V, Kollmorgen's
  240 V, Mitsubishi's HK-KT 200 V and Siemens' S120 and S210 230 V ratings of the 1FK2/1FT2
  repeat motors of the 400 V families and are left out, since a motor name is one candidate) plus the makers' own sheets under
  catalogs/ (Yaskawa Sigma-7 and Sigma-II, TECO JSMA, Siemens 1FT7044), every gearbox
  family of catalogs/odc/ (Apex, Harmonic Drive, Neugart, Siemens, WITTENSTEIN; every
  ratio and bore) and direct drive. Drives: the case keeps today's inverter handling (one
  inverter catalog at most, every motor on it), so it names none: every motor runs on
  the ideal, lossless drive without current limit (docs/model.md) until drives become a
  chosen component; the makers' own drive families are catalogs/odc/beckhoff_ax*,
  br_acoposp3*, kollmorgen_akd*, lenze_i950*, rexroth_ctrlx*, sew_movidrive*,
  siemens_s210*, yaskawa_sgd7s*. Stage 1 runs only for the families of the winning units
  (optimizer.continuous: best); stage 2 scores the whole pool in chunks and keeps the
  units a machine's answers can use (optimizer.stage2: feasible). Net energy (Eq. 27).
catalogs:
  motors:
    - ../catalogs/odc/*_400v_*.csv                    # Beckhoff, B&R, Kollmorgen, Lenze,
                                                      # Mitsubishi, Rexroth, SEW, Siemens
                                                      # 1FK2/1FT2 (S210, 400 V)
    - ../catalogs/odc/siemens_1fk7_*.csv              # Siemens 1FK7/1FT7 (S120, 400 V)
    - ../catalogs/odc/siemens_1ft7_*.csv
    - ../catalogs/odc/mitsubishi_hkst_self_200v_*.csv
    - ../catalogs/yaskawa_*.csv
    - ../catalogs/teco_*.csv
    - ../catalogs/siemens_1ft7044_ak7.csv
  reducers: ../catalogs/odc/*.csv
  direct_drive: true
bus:
  V_DC_V: 560
  regeneration: net
objective: energy
thermal: rms_torque
optimizer:
  n_starts: 12
  continuous: best
  stage2: feasible
axes_from: ima_axes.yaml
