"""Linear mechanisms against hand calculations (Eq. 3-4 written out per phase)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from mdsel.exceptions import CaseError
from mdsel.load.builders import profile_from_spec

G = 9.81


def build(spec, tmp: Path | None = None):
    return profile_from_spec(spec, base_dir=tmp or Path("."), where="load", name="x")


def trapezoid(stroke=0.2, T=0.5, c=0.6, dwell=0.25, back=True):
    """A trapezoidal move out, a dwell, (optionally) the same move back and a dwell."""
    move = {"kind": "move", "duration_s": T, "stroke_m": stroke, "law": "const_accel"}
    segs = [{**move, "cruise_fraction": c}, {"kind": "dwell", "duration_s": dwell}]
    if back:
        segs += [{**move, "stroke_m": -stroke, "cruise_fraction": c}, segs[1]]
    return segs


def phases(p, tau, T=0.5, c=0.6):
    """Sample masks (accelerating, cruising, decelerating, at rest) of the first move."""
    t_a = 0.5 * (1 - c) * T
    inside = lambda a, b: (p.t > a + 1e-9) & (p.t < b - 1e-9)  # noqa: E731
    a_lin = p.omega_l_dot * tau
    return inside(0, t_a), inside(t_a, T - t_a), inside(T - t_a, T), inside(T, T + 0.25), a_lin


def test_ball_screw_horizontal_hand_calculation():
    lead, m, mu, eta, d, Ls, rho, Jc = 0.01, 50.0, 0.1, 0.9, 0.02, 0.8, 7850.0, 2e-5
    spec = {
        "type": "ball_screw",
        "lead_m": lead,
        "d_screw_m": d,
        "L_screw_m": Ls,
        "J_coupling_kgm2": Jc,
        "m_carriage_kg": m,
        "mu": mu,
        "eta": eta,
        "segments": trapezoid(),
    }
    p = build(spec)
    tau = lead / (2 * math.pi)
    J_screw = math.pi * rho * Ls * d**4 / 32  # solid steel cylinder
    assert p.J_l == pytest.approx(J_screw + Jc + m * tau**2, rel=1e-12)
    acc, cruise, dec, rest, a = phases(p, tau)
    F = m * a + mu * m * G  # carriage force, moving forward
    L_dir = (J_screw + Jc) * p.omega_l_dot + tau * F / eta  # power to the load
    L_inv = (J_screw + Jc) * p.omega_l_dot + tau * F * eta  # power coming back
    expected = np.where(F * p.omega_l > 0, L_dir, L_inv)
    for mask in (acc, cruise, dec):
        np.testing.assert_allclose(p.L[mask], expected[mask], rtol=1e-10)
    np.testing.assert_allclose(p.L[cruise], tau * mu * m * G / eta, rtol=1e-10)
    np.testing.assert_allclose(p.L[rest], 0.0, atol=1e-12)  # Coulomb friction: 0 at rest
    assert p.omega_l.max() == pytest.approx(2 / 1.6 * 0.2 / 0.5 / tau, rel=1e-9)


def test_ball_screw_vertical_counterweight_and_preload():
    lead, m, m_c, eta, M_pre = 0.005, 40.0, 25.0, 0.9, 0.05
    spec = {
        "type": "ball_screw",
        "lead_m": lead,
        "J_screw_kgm2": 1e-4,
        "m_carriage_kg": m,
        "m_counterweight_kg": m_c,
        "angle_deg": 90,
        "mu": 0.3,  # no normal force on a vertical guide: no effect
        "eta": eta,
        "M_preload_Nm": M_pre,
        "segments": trapezoid(),
    }
    p = build(spec)
    tau = lead / (2 * math.pi)
    assert p.J_l == pytest.approx(1e-4 + (m + m_c) * tau**2)
    _acc, cruise, _dec, rest, a = phases(p, tau)
    hold = tau * (m - m_c) * G / eta  # at rest: zero power, direct efficiency (Eq. 4)
    np.testing.assert_allclose(p.L[rest], hold, rtol=1e-10)
    np.testing.assert_allclose(p.L[cruise], hold + M_pre, rtol=1e-10)  # lifting
    knots = np.isclose(p.t[:, None], [0.85, 1.15]).any(axis=1)  # two-sided averages
    down = (p.omega_l < -1e-9) & ~knots  # the way back: gravity drives, power flows back
    F = (m + m_c) * a + (m - m_c) * G
    L_back = 1e-4 * p.omega_l_dot + tau * np.where(F * p.omega_l > 0, F / eta, F * eta) - M_pre
    np.testing.assert_allclose(p.L[down], L_back[down], rtol=1e-10)


def test_inclined_screw_vendor_convention_and_process_force():
    lead, m, mu, eta, alpha = 0.01, 30.0, 0.05, 0.85, 30.0
    segs = trapezoid()
    segs[0] = {**segs[0], "F_process_N": 200.0}  # e.g. pressing on the way out
    base = {
        "type": "ball_screw",
        "lead_m": lead,
        "J_screw_kgm2": 5e-5,
        "m_carriage_kg": m,
        "angle_deg": alpha,
        "mu": mu,
        "eta": eta,
        "segments": segs,
    }
    tau = lead / (2 * math.pi)
    s, c = math.sin(math.radians(alpha)), math.cos(math.radians(alpha))
    p = build(base)
    acc, _cruise, _, _, a = phases(p, tau)
    F = m * a + m * G * s + mu * m * G * c + 200.0
    np.testing.assert_allclose(p.L[acc], 5e-5 * p.omega_l_dot[acc] + tau * F[acc] / eta, rtol=1e-10)
    vendor = build({**base, "inertia_through_eta": False})  # η on the forces only
    F_static = m * G * s + mu * m * G * c + 200.0
    J_all = 5e-5 + m * tau**2
    np.testing.assert_allclose(
        vendor.L[acc], J_all * p.omega_l_dot[acc] + tau * F_static / eta, rtol=1e-10
    )
    assert vendor.J_l == pytest.approx(p.J_l)


def test_belt_rack_and_conveyor():
    r, m, m_belt = 0.03, 8.0, 1.5
    belt = build(
        {
            "type": "belt",
            "r_pulley_m": r,
            "J_pulley_kgm2": 2e-4,
            "J_idler_kgm2": 1e-4,
            "r_idler_m": 0.015,
            "m_belt_kg": m_belt,
            "m_carriage_kg": m,
            "angle_deg": 90,
            "segments": trapezoid(),
        }
    )
    J_rot = 2e-4 + 1e-4 * (r / 0.015) ** 2  # the idler turns twice as fast
    assert belt.J_l == pytest.approx(J_rot + (m + m_belt) * r**2)
    _, cruise, _, rest, _ = phases(belt, r)
    np.testing.assert_allclose(belt.L[rest], r * m * G / 0.95, rtol=1e-10)  # default η
    rack = build(
        {
            "type": "rack_pinion",
            "r_pinion_m": r,
            "J_pinion_kgm2": 3e-4,
            "m_carriage_kg": m,
            "mu": 0.1,
            "eta": 0.9,
            "segments": trapezoid(),
        }
    )
    assert rack.J_l == pytest.approx(3e-4 + m * r**2)
    _, cruise, _, _, _ = phases(rack, r)
    np.testing.assert_allclose(rack.L[cruise], r * 0.1 * m * G / 0.9, rtol=1e-10)
    conv = build(
        {
            "type": "conveyor",
            "r_pulley_m": r,
            "J_pulleys_kgm2": 4e-4,
            "m_belt_kg": m_belt,
            "m_load_kg": 20.0,
            "mu": 0.2,
            "angle_deg": 10,
            "eta": 0.9,
            "segments": trapezoid(back=False),  # a conveyor indexes: no return needed
        }
    )
    _, cruise, _, _, _ = phases(conv, r)
    s, c = math.sin(math.radians(10)), math.cos(math.radians(10))
    F = 20.0 * G * s + 0.2 * (20.0 + m_belt) * G * c  # gravity on the load only
    np.testing.assert_allclose(conv.L[cruise], r * F / 0.9, rtol=1e-10)


def test_roll_feed_and_winder():
    r, T = 0.05, 120.0
    feed = build(
        {
            "type": "roll_feed",
            "r_roll_m": r,
            "L_roll_m": 0.3,
            "web_tension_N": T,
            "m_web_kg": 2.0,
            "segments": trapezoid(back=False),
        }
    )
    J_roll = 0.5 * math.pi * 7850 * 0.3 * r**4  # solid steel roll
    assert feed.J_l == pytest.approx(J_roll + 2.0 * r**2)
    _, cruise, _, rest, _ = phases(feed, r)
    np.testing.assert_allclose(feed.L[cruise], r * T, rtol=1e-10)
    np.testing.assert_allclose(feed.L[rest], r * T, rtol=1e-10)  # tension holds at rest
    wind = build(
        {
            "type": "winder",
            "r_roll_m": 0.2,
            "r_core_m": 0.05,
            "L_roll_m": 0.5,
            "rho_roll_kgm3": 900.0,
            "J_core_kgm2": 0.01,
            "web_tension_N": 50.0,
            "segments": trapezoid(back=False),
        }
    )
    J = 0.5 * math.pi * 900 * 0.5 * (0.2**4 - 0.05**4) + 0.01
    assert wind.J_l == pytest.approx(J)
    with pytest.raises(CaseError, match="r_core_m"):
        build(
            {
                "type": "winder",
                "r_roll_m": 0.1,
                "r_core_m": 0.2,
                "L_roll_m": 0.5,
                "rho_roll_kgm3": 900.0,
                "segments": trapezoid(back=False),
            }
        )


def test_closure_index_and_unit_guards(capsys):
    base = {"type": "ball_screw", "lead_m": 0.01, "J_screw_kgm2": 1e-4, "m_carriage_kg": 10.0}
    segs = trapezoid()
    segs[2] = {**segs[2], "stroke_m": -0.15}  # out 0.2, back 0.15
    with pytest.raises(CaseError, match=r"add up to 0.05 m.*index: true"):
        build({**base, "segments": segs})
    segs[0] = {**segs[0], "index": True}  # a feed that advances 0.05 m per cycle ...
    segs[2] = {**segs[2], "index": True}  # ... says so on its moves: accepted
    build({**base, "segments": segs})
    with pytest.raises(CaseError, match="strokes are stroke_m"):
        build({**base, "segments": [{"kind": "move", "duration_s": 1, "stroke_deg": 90}]})
    build({**base, "segments": trapezoid(stroke=600.0)})  # 600 "m": mm written as metres
    err = capsys.readouterr().err
    assert err.startswith("mdsel: warning: load: peak carriage speed 1500 m/s")
    assert "stroke_m is in metres, not mm" in err and err.count("\n") == 1
    build({**base, "lead_m": 5.0, "segments": trapezoid()})
    assert "lead_m = 5 is far beyond practice" in capsys.readouterr().err
    with pytest.raises(CaseError, match="m_carriage_kg"):
        build({"type": "belt", "r_pulley_m": 0.03, "segments": trapezoid()})
    with pytest.raises(CaseError, match="counterweight needs"):
        build({**base, "m_counterweight_kg": 5.0, "segments": trapezoid()})
    with pytest.raises(CaseError, match="did you mean 'lead_m'"):
        build({**base, "lead_mm": 5.0, "segments": trapezoid()})


def test_csv_positions(tmp_path):
    """A harmonic carriage motion from a CSV of positions: differentiated, then Eq. 3-4."""
    t = np.linspace(0.0, 1.0, 4001)
    A = 0.05
    p = A * (1 - np.cos(2 * np.pi * t))
    rows = "\n".join(f"{a:.9f},{b:.12f}" for a, b in zip(t, p, strict=True))
    (tmp_path / "pos.csv").write_text("t_s,p_m\n" + rows + "\n")
    lead, m = 0.01, 20.0
    prof = build(
        {
            "type": "ball_screw",
            "lead_m": lead,
            "J_screw_kgm2": 0.0,
            "m_carriage_kg": m,
            "eta": 1.0,
            "profile_csv": "pos.csv",
        },
        tmp_path,
    )
    tau = lead / (2 * math.pi)
    a = A * (2 * np.pi) ** 2 * np.cos(2 * np.pi * t)
    np.testing.assert_allclose(prof.L[5:-5], tau * m * a[5:-5], atol=2e-4 * tau * m * a.max())
    (tmp_path / "open.csv").write_text("t_s,p_m\n0,0\n0.1,0.01\n0.2,0.02\n0.3,0.03\n")
    from mdsel.exceptions import ProfileError

    with pytest.raises(ProfileError, match="index: true"):
        build(
            {"type": "belt", "r_pulley_m": 0.02, "m_carriage_kg": 1.0, "profile_csv": "open.csv"},
            tmp_path,
        )


CASES = Path(__file__).resolve().parents[3] / "cases"


def shipped_load(case: str, **changes) -> dict:
    import yaml

    spec = yaml.safe_load((CASES / case).read_text())["axes"][0]["load"]
    return {**spec, **changes}


def test_vertical_screw_one_sided_at_rest_hand_values():
    """The shipped vertical axis (cases/vertical_axis_counterweight.yaml: 60 kg slide, 40 kg
    counterweight, lead 20 mm, 32 mm x 1.2 m steel screw, preload 0.15 N m) with η = 0.8.
    The last sample of each move (ṗ = 0, p̈ ≠ 0) belongs to that move: it takes the move's
    efficiency (issue 20), not η_dir. Hand values, Eq. 3-4 written out:
    τ = 0.02/2π, J_1 = π ρ L d⁴/32, ramps of 0.18 s to v = 0.3/0.42 m/s (a = v/0.18),
    C_2 = 100 p̈ + 20 g; L = J_1 p̈/τ + τ C_2 η̂⁻¹ ± 0.15."""
    p = build(shipped_load("vertical_axis_counterweight.yaml", eta=0.8))
    tau, J1 = 0.02 / (2 * math.pi), math.pi * 7850 * 1.2 * 0.032**4 / 32
    a = 0.3 / 0.42 / 0.18

    def L(p_ddot, sgn, eta_hat):
        return J1 * p_ddot / tau + tau * (100 * p_ddot + 20 * G) / eta_hat + 0.15 * sgn

    end_up, end_down = np.flatnonzero(np.isclose(p.t, 0.6)), np.flatnonzero(np.isclose(p.t, 1.6))
    i_up, i_down = end_up[0], end_down[0]  # the left copies: the ends of the moves
    assert p.omega_l[i_up] == 0 and p.omega_l_dot[i_up] < 0
    # up, braking: C_2 = 100 (−a) + 20 g < 0 against ṗ > 0, back-driven: η̂ = 1/η_inv
    assert p.L[i_up] == pytest.approx(L(-a, 1, 1 / 0.8), rel=1e-9)
    assert p.L[i_up] == pytest.approx(-1.5698, abs=1e-4)  # was −1.8572 with η_dir
    # down, braking: C_2 = 100 a + 20 g > 0 against ṗ < 0: back-driven too
    assert p.L[i_down] == pytest.approx(L(a, -1, 1 / 0.8), rel=1e-9)
    assert p.L[i_down] == pytest.approx(2.5691, abs=1e-4)  # was 3.4185 with η_dir
    # the peak of the down move is its braking torque, as on every other braking sample
    down = (p.t > 1.0) & (p.t <= 1.6)
    assert np.abs(p.L[down]).max() == pytest.approx(2.5691, abs=1e-4)  # was 3.4185 (+33 %)


def test_horizontal_feed_one_sided_at_rest_hand_values():
    """The shipped Yaskawa feed (cases/yaskawa_ballscrew_feed.yaml: 80 kg, μ 0.2, g 9.8,
    lead 5 mm, η 0.9, 0.1 s ramps to 0.25 m/s), with the mass through the efficiency (the
    default, ``inertia_through_eta: true``): braking, C_2 = 80 (−2.5) + 0.2·80·9.8 = −43.2 N
    against ṗ > 0, back-driven, L = J_1 θ̈ + τ C_2 η on every braking sample — the last one
    (ṗ = 0) too, where η_dir gave τ C_2/η."""
    p = build(shipped_load("yaskawa_ballscrew_feed.yaml", inertia_through_eta=True))
    tau = 0.005 / (2 * math.pi)
    J1 = math.pi * 7870 * 0.8 * 0.016**4 / 32 + 3.375e-5
    brake = p.omega_l_dot < 0
    hand = J1 * (-2.5 / tau) + tau * (80 * -2.5 + 0.2 * 80 * 9.8) * 0.9
    np.testing.assert_allclose(p.L[brake], hand, rtol=1e-9)
    last = np.flatnonzero(brake & (p.omega_l == 0))
    assert last.size == 1  # the stop, at t = 1.1 s
    assert p.L[last[0]] == pytest.approx(-0.26423, abs=1e-5)  # η_dir gave −0.27149
