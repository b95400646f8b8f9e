"""Named mechanisms against vendors' published sizing examples (docs/validation.md).

Each example is rebuilt from the vendor's input data only; our load torque, load inertia
and motor torques (through :func:`mdsel.model.axis.motor_torque`, Eq. 1/22) are compared
with the figures printed in the manual, at the printed precision. Vendors reflect masses
to the motor without the efficiency (``inertia_through_eta: false``) and use g = 9.8.

* Yaskawa, Sigma-7 rotary servomotor product manual, Sec. 2.1.1 "Capacity Selection
  Example for a Rotary Servomotor: For Speed Control" (copy:
  https://manualshive.com/en/manual/yaskawa/e-series/e-series_product-manual_3259625-37.html
  and its result on https://manualshive.com/ru/manual/yaskawa/e-series/3259625?page=39).
* Yaskawa, same manual, Sec. 2.1.2 "... For Position Control"
  (https://manualshive.com/ru/manual/yaskawa/sgmmv/907516?page=40).
* FANUC AC servo motor alpha-i-S/alpha-i series descriptions B-65262EN/03, 3.2.1
  "Calculating the load torque", example for condition 1
  (http://cncmanuals.com/fanuc/41/ac-servo-motor-alpha-i-is-series-descriptions/page/64).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from mdsel.load.builders import profile_from_spec
from mdsel.model.axis import motor_torque

RAD_S_PER_RPM = math.pi / 30


def build(spec):
    return profile_from_spec(spec, base_dir=Path("."), where="load", name="feed")


def feed(stroke_m, t_move_s, t_acc_s, t_cycle_s):
    """A one-way trapezoidal feed (accelerate, run, decelerate), then standstill."""
    return [
        {
            "kind": "move",
            "duration_s": t_move_s,
            "stroke_m": stroke_m,
            "law": "const_accel",
            "cruise_fraction": 1 - 2 * t_acc_s / t_move_s,
            "index": True,  # the feed advances every cycle
        },
        {"kind": "dwell", "duration_s": t_cycle_s - t_move_s},
    ]


def cruise_value(p, x):
    """x while the load runs at its top speed."""
    return float(np.median(x[p.omega_l > 0.999 * p.omega_l.max()]))


YASKAWA_SPEED = {  # Sec. 2.1.1: 250 kg on a 10 mm lead screw, gear 1/2
    "type": "ball_screw",
    "lead_m": 0.01,
    "d_screw_m": 0.02,
    "L_screw_m": 1.0,
    "rho_screw_kgm3": 7.87e3,
    "m_carriage_kg": 250,
    "mu": 0.2,
    "eta": 0.9,
    "g_m_s2": 9.8,
    "inertia_through_eta": False,
    "dt_s": 1e-4,
    # 0.275 m at 15 m/min, 40 feeds a minute: t = 1.5 s, ta = td = 0.1 s, tc = 1.0 s
    "segments": feed(0.275, 1.2, 0.1, 1.5),
}


def test_yaskawa_speed_control_example():
    p = build(YASKAWA_SPEED)
    beta, J_G = 2.0, 0.40e-4  # gear ratio R = 2; gear + coupling inertia at the motor
    assert cruise_value(p, beta * p.omega_l) / RAD_S_PER_RPM == pytest.approx(3000, rel=1e-9)  # n_M
    T_L = cruise_value(p, p.L) / beta  # at the motor shaft, gear lossless (η in the screw)
    J_L = p.J_l / beta**2 + J_G
    assert round(T_L, 2) == 0.43  # printed: T_L = 0.43 N·m
    assert round(J_L * 1e4, 2) == 2.29  # printed: J_L = 2.29e-4 kg·m²
    J_M = 0.263e-4  # SGM7J-02A (Sigma-7 ratings table, catalogs/yaskawa_sgm7j_200v.csv)
    M = motor_torque(beta, J_M, J_G, 0.0, p.omega_l, p.omega_l_dot, p.L)  # Eq. 22
    T_P, T_S, T_rms = M.max(), M.min(), float(p.rms(M))
    # the vendor's own formulas with our unrounded T_L and J_L (closed form, per phase)
    alpha = 2 * math.pi * 3000 / 60 / 0.1
    T_P_hand, T_S_hand = (J_M + J_L) * alpha + T_L, -(J_M + J_L) * alpha + T_L
    T_rms_hand = math.sqrt((T_P_hand**2 * 0.1 + T_L**2 * 1.0 + T_S_hand**2 * 0.1) / 1.5)
    assert T_P == pytest.approx(T_P_hand, rel=1e-9)
    assert T_S == pytest.approx(T_S_hand, rel=1e-9)
    assert T_rms == pytest.approx(T_rms_hand, rel=1e-4)  # sampled, dt = 0.1 ms
    # printed: T_P = 1.23, T_S = -0.37, T_rms ≈ 0.483 N·m; Yaskawa carries T_L = 0.43 and
    # J_L = 2.29e-4 rounded into them, which moves T_P by +0.004 and T_rms by +0.003
    assert round(T_S, 2) == -0.37
    assert T_P == pytest.approx(1.23, abs=0.006) and round(T_P, 2) == 1.24
    assert T_rms == pytest.approx(0.483, abs=0.004)
    rounded = math.sqrt((1.232**2 * 0.1 + 0.43**2 * 1.0 + 0.372**2 * 0.1) / 1.5)
    assert round(rounded, 3) == 0.483  # their rounded intermediates give their print


YASKAWA_POSITION = {  # Sec. 2.1.2: 80 kg on a 5 mm lead screw, direct coupling
    "type": "ball_screw",
    "lead_m": 0.005,
    "d_screw_m": 0.016,
    "L_screw_m": 0.8,
    "rho_screw_kgm3": 7.87e3,
    "J_coupling_kgm2": 0.3 * 0.03**2 / 8,  # m_C d_C²/8
    "m_carriage_kg": 80,
    "mu": 0.2,
    "eta": 0.9,
    "g_m_s2": 9.8,
    "inertia_through_eta": False,
    "dt_s": 1e-4,
    # 0.25 m at 15 m/min, 40 a minute: ta = td = 0.1 s, tc = 0.9 s, settling 0.1 s
    "segments": feed(0.25, 1.1, 0.1, 1.5),
}


def test_yaskawa_position_control_example():
    p = build(YASKAWA_POSITION)
    assert cruise_value(p, p.omega_l) / RAD_S_PER_RPM == pytest.approx(3000, rel=1e-9)
    T_L = cruise_value(p, p.L)
    assert round(T_L, 3) == 0.139  # printed: T_L = 0.139 N·m
    tau = 0.005 / (2 * math.pi)
    assert round(80 * tau**2 * 1e4, 3) == 0.507  # printed J_L1
    assert round(p.J_l * 1e4, 2) == 1.25  # printed: J_L = J_L1 + J_B + J_C = 1.25e-4
    J_M, M_n, M_max = 0.0659e-4, 0.318, 1.11  # the SGM7J-01A Yaskawa selects
    M = motor_torque(1.0, J_M, 0.0, 0.0, p.omega_l, p.omega_l_dot, p.L)
    P_o = T_L * 3000 * RAD_S_PER_RPM
    # printed: load moving power P_O = 43.7 W, from T_L rounded to 0.139 (ours 0.1386)
    assert P_o == pytest.approx(43.7, abs=0.2)
    alpha = 3000 * RAD_S_PER_RPM / 0.1
    P_a = p.J_l * alpha * 3000 * RAD_S_PER_RPM  # printed 123.4 W, from J_L rounded to 1.25e-4
    assert P_a == pytest.approx(123.4 * p.J_l / 1.25e-4, rel=5e-4)
    assert M.max() < M_max and float(p.rms(M)) < M_n  # SGM7J-01A is applicable
    M_a5a = motor_torque(1.0, 0.0395e-4, 0.0, 0.0, p.omega_l, p.omega_l_dot, p.L)
    assert float(p.rms(M_a5a)) > 0.159  # the next smaller SGM7J-A5A is not: 01A is it


def test_fanuc_constant_load_torque_example():
    """B-65262EN/03: F = 0.05 (11760 + 490) = 612.5 N; T_m = 612.5·0.02/(2π·0.9) + 0.8
    = 3.0 N·m (table 1200 kg, gib force 490 N, lead 20 mm, nut friction 0.8 N·m)."""
    p = build(
        {
            "type": "ball_screw",
            "lead_m": 0.02,
            "J_screw_kgm2": 0.0,
            "m_carriage_kg": 1200,
            "mu": 0.05,
            "F_coulomb_N": 0.05 * 490,  # μ × the gib fastening force
            "M_preload_Nm": 0.8,  # friction torque of the nut, at the motor shaft
            "eta": 0.9,
            "g_m_s2": 9.8,
            "segments": feed(0.5, 1.0, 0.1, 1.2),
        }
    )
    assert round(cruise_value(p, p.L), 1) == 3.0


def test_yaskawa_position_case_selects_the_vendors_motor():
    """cases/yaskawa_ballscrew_feed.yaml on the shipped SGM7J catalog: the smallest
    feasible motor is Yaskawa's selection, SGM7J-01A, at Yaskawa's inertia ratio."""
    from mdsel.case import load_case
    from mdsel.pairs.stage2 import evaluate_all

    root = Path(__file__).resolve().parents[3]
    case = load_case(root / "cases" / "yaskawa_ballscrew_feed.yaml")
    res = evaluate_all(case.axes[0].profile, case.candidates, case.settings)
    feasible = res[res["feasible"]].sort_values("M_n_Nm")
    assert feasible["motor"].iloc[0] == "SGM7J-01A"
    a5a = res[res["motor"] == "SGM7J-A5A"].iloc[0]
    assert not a5a["feasible"] and a5a["margin_thermal_Nm"] < 0  # too small: RMS torque
    ratio = feasible["inertia_ratio"].iloc[0]
    assert ratio == pytest.approx(1.25e-4 / 0.0659e-4, rel=2e-3)  # Yaskawa's J_L / J_M
