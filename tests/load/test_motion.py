"""Motion laws, cam cycles and piecewise constant-acceleration moves."""

import math

import numpy as np
import pytest

from mdsel.load import motion as mo
from mdsel.load.builders import profile_from_spec

U = np.linspace(0.0, 1.0, 20001)
PEAK_SPEED = {  # max s'
    "cycloidal": 2.0,
    "modified_sine": 4 * math.pi / (4 + math.pi),
    "poly345": 1.875,
    "harmonic": math.pi / 2,
    "const_accel": 2.0,
}


@pytest.mark.parametrize("name", list(mo.LAWS))
def test_law_ends_and_peak_speed(name):
    s, s1, s2 = mo.law(name, U)
    assert s[0] == pytest.approx(0.0, abs=1e-15) and s[-1] == pytest.approx(1.0, abs=1e-14)
    assert s1[0] == pytest.approx(0.0, abs=1e-14) and s1[-1] == pytest.approx(0.0, abs=1e-13)
    assert s1.max() == pytest.approx(PEAK_SPEED[name], rel=1e-6)
    if name in ("cycloidal", "poly345", "modified_sine"):  # zero acceleration at the ends
        assert abs(s2[0]) < 1e-12 and abs(s2[-1]) < 1e-9


@pytest.mark.parametrize(("name", "c"), [(n, 0.0) for n in mo.LAWS] + [("const_accel", 0.4)])
def test_law_derivatives_are_consistent(name, c):
    s, s1, s2 = mo.law(name, U, c)
    du = U[1] - U[0]
    np.testing.assert_allclose(np.gradient(s, du)[1:-1], s1[1:-1], atol=2e-3)
    jump = np.abs(np.diff(s2)) > 1.0  # skip the samples on either side of a jump of s''
    ok = np.ones_like(U, dtype=bool)
    ok[[0, -1]] = False
    ok[:-1] &= ~jump
    ok[1:] &= ~jump
    np.testing.assert_allclose(np.gradient(s1, du)[ok], s2[ok], atol=5e-3)
    assert np.max(np.abs(np.diff(s))) < 1e-3 and np.max(np.abs(np.diff(s1))) < 2e-2


def test_modified_sine_peak_acceleration_and_trapezoidal_law():
    assert mo.modified_sine(U)[2].max() == pytest.approx(4 * math.pi**2 / (4 + math.pi))
    _, s1, s2 = mo.const_accel(U, 0.5)
    assert s1.max() == pytest.approx(2 / 1.5)
    assert s2.max() == pytest.approx(4 / (1 - 0.25))
    with pytest.raises(ValueError, match="cruise_fraction"):
        mo.const_accel(U, 1.0)
    with pytest.raises(ValueError, match="unknown motion law"):
        mo.law("cycloid", U)


def test_cycloidal_cam_peak_speed_and_acceleration():
    h, T = 1.2, 0.05
    k = mo.cam_cycle([mo.Segment.rise(T, h), mo.Segment.dwell(0.02), mo.Segment.ret(T, h)])
    assert k.theta_dot.max() == pytest.approx(2 * h / T, rel=1e-6)
    assert k.theta_ddot.max() == pytest.approx(2 * math.pi * h / T**2, rel=1e-5)
    assert k.theta[0] == 0.0 and k.theta[-1] == pytest.approx(0.0, abs=1e-12)


def test_cycle_sampling_contains_boundaries():
    segs = [
        mo.Segment.rise(0.031, 1.0, "poly345"),
        mo.Segment.dwell(0.017),
        mo.Segment.ret(0.05, 1.0, "const_accel", cruise_fraction=0.2),
    ]
    k = mo.cam_cycle(segs)
    assert k.t[0] == 0.0 and k.t[-1] == k.t_c == pytest.approx(0.098)
    assert set(k.breaks) <= set(k.t)
    m = k.merged()
    assert np.all(np.diff(m.t) >= 0) and m.t.size >= 2001
    assert set(k.breaks) <= set(m.t)
    # the const_accel jumps stay two-sided once merged: both one-sided values, exactly
    t_knot = 0.048 + 0.05 * 0.4
    i = np.flatnonzero(k.t == t_knot)
    assert i.size == 2 and k.theta_ddot[i[0]] < 0 and k.theta_ddot[i[1]] == 0
    np.testing.assert_array_equal(m.theta_ddot[m.t == t_knot], k.theta_ddot[i])
    # the dwell's ends: nothing jumps from poly345 (s'' = 0 at its ends) into it: one sample
    assert np.count_nonzero(m.t == 0.031) == 1
    fine = mo.cam_cycle(segs, dt=1e-4).merged()
    assert np.all(np.diff(fine.t) <= 1e-4 * (1 + 1e-9))


def test_merge_breakpoints_keeps_both_sides_of_a_jump():
    """Issue 11: averaging put the peak one step early (1 % low on the winch)."""
    t, x, _ = mo.merge_breakpoints([0, 1, 1, 2, 2, 3], [0.0, 2.0, 4.0, 1.0, 1.0, 0], [0] * 6)
    np.testing.assert_array_equal(t, [0, 1, 1, 2, 3])
    np.testing.assert_array_equal(x, [0, 2, 4, 1, 0])


def test_peak_and_rms_of_a_trapezoidal_move_are_exact():
    """Constant-acceleration rise (|s''| = 4/(1-c²), steps at the knots): the peak of θ̈
    and its RMS over the cycle are the closed forms, at any step."""
    c, T, h = 0.5, 0.3, 2.0
    spec = {
        "type": "motion",
        "J_kgm2": 1.0,
        "dt_s": 0.0071,
        "segments": [
            {"kind": "rise", "duration_s": T, "stroke_rad": h, "law": "const_accel",
             "cruise_fraction": c},
            {"kind": "return", "duration_s": T, "stroke_rad": h, "law": "const_accel",
             "cruise_fraction": c},
        ],
    }  # fmt: skip
    p = profile_from_spec(spec, base_dir=".", where="test", name="a")
    a = h * 4 / (1 - c * c) / T**2
    assert np.max(np.abs(p.L)) == pytest.approx(a, rel=1e-12)
    assert p.rms(p.omega_l_dot) == pytest.approx(a * math.sqrt(1 - c), rel=1e-12)


def _ratio(law, stroke=1.0, J=0.1, dwell=0.0, T=0.4):
    segs = [{"kind": "rise", "duration_s": T, "stroke_rad": stroke, "law": law}]
    if dwell:
        segs.append({"kind": "dwell", "duration_s": dwell})
    segs.append({"kind": "return", "duration_s": T, "stroke_rad": stroke, "law": law})
    spec = {"type": "motion", "segments": segs, "J_kgm2": J, "eta": 0.9}
    p = profile_from_spec(spec, base_dir=".", where="test", name="a")
    return p.L_rms * p.omega_l_rms * p.t_c / p.E_m


@pytest.mark.parametrize(
    ("law", "ratio"), [("const_accel", 11.1), ("cycloidal", 13.0), ("harmonic", 15.0)]
)
def test_shape_ratio_of_inertial_rise_return(law, ratio):
    """DESIGN.md: L_RMS ω_RMS t_c / E_m depends only on the law's shape."""
    r = _ratio(law)
    assert r == pytest.approx(ratio, abs=0.06)
    assert _ratio(law, stroke=3.0, J=0.01, dwell=0.3, T=0.1) == pytest.approx(r, rel=2e-3)


def test_zone_move_single_zone_trapezoid():
    m = mo.zone_move([10.0], [2.0], 1.0)
    np.testing.assert_allclose(m.t, [0, 2, 5, 7])
    np.testing.assert_allclose(m.p, [0, 2, 8, 10])
    np.testing.assert_allclose(m.v, [0, 2, 2, 0])
    np.testing.assert_allclose(m.a, [1, 0, -1])


def test_zone_move_triangular_and_speed_limits():
    m = mo.zone_move([1.0], [5.0], 1.0)  # too short to reach 5 m/s
    np.testing.assert_allclose(m.v, [0, 1, 0])
    np.testing.assert_allclose(m.t, [0, 1, 2])
    # slow zone after a fast one: the deceleration happens in the fast zone
    m = mo.zone_move([10.0, 5.0], [3.0, 1.0], 1.0, direction=-1, p0=15.0, zones=[7, 8])
    k = m.sample(0.01)
    in_slow = k.theta <= 5.0 + 1e-9
    assert np.all(np.abs(k.theta_dot[in_slow]) <= 1.0 + 1e-12)
    assert m.p[-1] == pytest.approx(0.0, abs=1e-12) and m.v[-1] == 0
    assert set(m.zone) == {7, 8}
    # short slow zone at the end: the boundary speed drops so that it can stop in time
    m = mo.zone_move([10.0, 0.08], [3.0, 1.0], 1.0)
    assert m.p[-1] == pytest.approx(10.08) and np.max(np.abs(m.v)) <= 3.0
    i = np.flatnonzero(np.isclose(m.p, 10.0))
    assert m.v[i[0]] == pytest.approx(math.sqrt(0.16))


def test_zone_move_then_and_errors():
    a = mo.zone_move([1.0], [1.0], 1.0)
    b = mo.zone_move([1.0], [1.0], 1.0, direction=-1, p0=1.0)
    ab = a.then(b)
    assert ab.t_c == pytest.approx(a.t_c + b.t_c) and ab.p[-1] == pytest.approx(0.0)
    with pytest.raises(ValueError, match="do not join"):
        a.then(a)
    with pytest.raises(ValueError):
        mo.zone_move([1.0, -1.0], [1.0, 1.0], 1.0)
    with pytest.raises(ValueError):
        mo.zone_move([1.0], [1.0], 1.0, v_start=2.0)


# --- sampling resolves every segment (issue 11) ----------------------------------------------


def _cycle_rms(kin, x):
    k = kin.merged()
    return math.sqrt(np.trapezoid(x(k) ** 2, k.t) / kin.t_c)


def test_a_step_as_long_as_the_segment_still_resolves_the_law():
    """dt = T left only the two ends of each segment (ω_RMS = 0, issue 11); now every move
    gets MIN_INTERVALS intervals: the closed forms of the cycloidal law, h = 3 rad,
    T = 0.5 s: peak θ̇ = 2h/T, peak θ̈ = 2πh/T², θ̇_RMS = √1.5 h/T (mean of (1 − cos)²)."""
    h, T = 3.0, 0.5
    kin = mo.cam_cycle([mo.Segment.rise(T, h), mo.Segment.ret(T, h)], dt=T)
    assert np.max(np.abs(kin.theta_dot)) == pytest.approx(2 * h / T, rel=1e-12)
    assert np.max(np.abs(kin.theta_ddot)) == pytest.approx(2 * math.pi * h / T**2, rel=1e-12)
    assert _cycle_rms(kin, lambda k: k.theta_dot) == pytest.approx(math.sqrt(1.5) * h / T, 1e-12)
    assert kin.t.size >= 2 * (mo.MIN_INTERVALS + 1)


def test_poly345_peak_acceleration_at_the_coarsest_step():
    """The one peak not on a sample at 32 intervals: s'' peaks at u = 1/2 − √3/6 with
    10/√3; the sample at u = 7/32 is 0.11 % low, never high."""
    kin = mo.cam_cycle([mo.Segment.rise(1.0, 1.0, "poly345"), mo.Segment.ret(1.0, 1.0)], 1.0)
    ratio = np.max(kin.theta_ddot[kin.segment == 0]) / (10 / math.sqrt(3))
    assert 0.998 < ratio <= 1.0


def test_a_step_longer_than_the_shortest_move_is_refused_a_short_dwell_is_not():
    segs = [mo.Segment.rise(1.0, 1.0), mo.Segment.dwell(0.01), mo.Segment.ret(0.2, 1.0)]
    with pytest.raises(mo.SamplingError, match=r"shortest move, segments\[2\] \(0.2 s\)"):
        mo.cam_cycle(segs, dt=0.25)
    kin = mo.cam_cycle(segs, dt=0.2)  # longer than the dwell: it is constant, its ends do
    assert np.count_nonzero(kin.segment == 1) == 2


def test_sample_count_is_bounded_before_allocating(monkeypatch):
    monkeypatch.setattr(mo, "MAX_SAMPLES", 1000)
    many = [mo.Segment.rise(1.0, 1.0), mo.Segment.ret(1.0, 1.0)] * 20  # 40 moves x 33
    with pytest.raises(mo.SamplingError, match=r"1,320 samples .*the limit is 1,000"):
        mo.cam_cycle(many, dt=1.0)
    with pytest.raises(mo.SamplingError, match="more than 1,000 samples"):
        mo.cam_cycle(many[:2], dt=1e-3)


def test_piecewise_motion_refines_every_moving_interval():
    move = mo.zone_move([1.0], [1.0], 1.0)  # 1 s up to speed, 0 s cruise, 1 s down
    kin = move.sample(100.0)
    assert [np.count_nonzero(kin.segment == k) for k in range(move.a.size)] == [
        mo.MIN_INTERVALS + 1
    ] * move.a.size
    assert np.max(kin.theta_dot) == pytest.approx(1.0, rel=1e-12)


@pytest.mark.parametrize(
    ("load", "message"),
    [
        (
            {"type": "motion", "J_kgm2": 1.0, "dt_s": 0.6},
            r"dt_s: a step of 0.6 s is longer than the shortest move, segments\[0\] \(0.5 s\)",
        ),
        (
            {"type": "motion", "J_kgm2": 1.0, "dt_s": 1.0e-9},
            r"dt_s: a step of 1e-09 s over 1 s gives more than 1,000,000 samples",
        ),
        (
            {"type": "belt", "r_pulley_m": 0.04, "m_carriage_kg": 15, "dt_s": 1.0e6},
            r"dt_s: a step of 1e\+06 s is longer than the shortest move",
        ),
        (
            {
                "type": "ball_screw",
                "lead_m": 0.01,
                "J_screw_kgm2": 1e-4,
                "m_carriage_kg": 15,
                "dt_s": 1e-9,
            },
            r"dt_s: a step of 1e-09 s over 1 s gives more than 1,000,000 samples",
        ),
    ],
)
def test_every_builder_with_segments_checks_its_step(load, message):
    from mdsel.exceptions import CaseError

    linear = load["type"] != "motion"
    key = "stroke_m" if linear else "stroke_rad"
    kind = ("move", "move") if linear else ("rise", "return")
    seg = [{"kind": kind[0], "duration_s": 0.5, key: 0.3}, {"kind": kind[1], "duration_s": 0.5}]
    seg[1][key] = -0.3 if linear else 0.3
    spec = {**load, "segments": seg}
    with pytest.raises(CaseError, match=message):
        profile_from_spec(spec, base_dir=".", where="c.yaml: axes[0].load", name="x")
