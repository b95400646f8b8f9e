name: Robot arm shoulder joint, Maxon + Faulhaber (MGDB)
description: >
  The shoulder joint of a small desktop arm doing pick-and-place (not from the paper): a
  0.6 kg link (centre of mass 0.125 m from the axis), a 0.15 kg gripper at 0.25 m and a
  0.4 kg payload carried from the pick angle (-20 deg from the horizontal) up over a via
  point (60 deg) to the place angle (120 deg), then back empty. Moves with 3-4-5 and
  trapezoidal laws, dwells to grasp and release; t_c = 2.9 s, 12,000 samples. Gravity
  m g r cos(theta), viscous and Coulomb friction at the joint; the gearhead drives the
  joint directly. Peak joint torque 3.2 N·m (RMS 1.37 N·m), speeds up to 4.4 rad/s, peak
  power 11 W. Motors and gearheads: every Maxon and Faulhaber DC/BLDC motor and gearbox
  of MGDB (ekrimsk/MGDB 215cacc) with its compatibility lists, about 84,000 pairs;
  import rules in mdsel/catalog/mgdb.py. A rough check (RMS torque <= M_n, peak <= M_max,
  speed <= n_max, gearhead output limits) finds about 11,400 pairs (13 %) feasible.
catalogs:
  # MGDB is read where it is, never copied into the project. `dir` is relative to this
  # file (the checkout's ../shared/data/mgdb); point it at any folder that holds
  # maxon_motors.csv, maxon_gearboxes.csv, maxon_compatibility.csv, … , or set the
  # environment variable MDSEL_MGDB_DIR, which overrides `dir`.
  mgdb:
    dir: ../../shared/data/mgdb
    vendors: [maxon, faulhaber]
bus:
  V_DC_V: 24            # informative: MGDB motors are rated at their own nominal voltage
  # small DC drives on a mains power supply cannot send energy back: braking energy is
  # burnt in the drive's shunt/brake chopper, so negative power counts as lost
  regeneration: none
objective: energy
thermal: rms_torque
axes:
  - name: shoulder
    mechanism: arm link + gripper + payload on the gearhead output (gravity, friction)
    load:
      type: robot_joint
      theta0_deg: -20
      samples: 12000
      segments:
        - {kind: dwell, duration_s: 0.3}                                  # grasp
        - {kind: rise, duration_s: 0.6, stroke_deg: 80, law: poly345, payload: true}
        - {kind: dwell, duration_s: 0.1, payload: true}                   # via point
        - {kind: rise, duration_s: 0.5, stroke_deg: 60, law: const_accel,
           cruise_fraction: 0.4, payload: true}
        - {kind: dwell, duration_s: 0.3, payload: true}                   # release
        - {kind: return, duration_s: 0.9, stroke_deg: 140, law: const_accel,
           cruise_fraction: 0.3}
        - {kind: dwell, duration_s: 0.2}
      g_m_s2: 9.81
      link_mass_kg: 0.6
      link_com_m: 0.125
      tool_mass_kg: 0.15
      tool_r_m: 0.25
      payload_mass_kg: 0.4
      viscous_Nms_rad: 0.02
      coulomb_Nm: 0.05
