"""The ``linkage`` load type and the rebuilt IMA axes (cases/ima_axes.yaml, Table 3)."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from mdsel.exceptions import CaseError
from mdsel.load import chain as ch
from mdsel.load.builders import profile_from_spec
from mdsel.load.linkage import build_linkage, inertia, parse_motion, time_grid

ROOT = Path(__file__).resolve().parents[2]
CASE = ROOT / "cases" / "ima_axes.yaml"
TABLE3_CSV = ROOT.parent / "shared" / "data" / "paper" / "table3_ima_axes.csv"
T_C = 60.0 / 450.0

# Table 3 of the paper: L_RMS [N·m], ω_l,RMS [rad/s], E_m [J]
TABLE3 = {
    "A1": ("4-bar", 1.0747, 67.75, 0.83),
    "A2": ("double 4-bar", 5.7297, 70.09, 4.93),
    "A3": ("4-bar", 6.2316, 55.48, 2.97),
    "A4": ("4-bar", 1.9041, 52.96, 1.13),
    "A5": ("5-bar", 3.8885, 35.76, 1.56),
    "A6": ("5-bar", 1.7614, 39.68, 0.38),
    "A7": ("4-bar", 0.45676, 60.81, 0.28),
    "A8": ("4-bar", 0.94313, 63.72, 0.73),
}


def _axes():
    return {a["name"]: a for a in yaml.safe_load(CASE.read_text())}


def _ratio(p):
    return p.L_rms * p.omega_l_rms * p.t_c / p.E_m


def _spec(**kw):
    spec = {
        "type": "linkage",
        "t_c_s": T_C,
        "motion": {"law": "cycloidal", "stroke_rad": 1.0},
        "J_kgm2": 0.01,
        "eta_dir": 0.9,
        "eta_inv": 0.9,
    }
    spec.update(kw)
    return spec


# --- the rebuilt IMA axes ------------------------------------------------------------------


def test_case_file_lists_the_eight_axes():
    axes = _axes()
    assert list(axes) == list(TABLE3)
    for name, axis in axes.items():
        assert axis["mechanism"] == TABLE3[name][0]
        load = axis["load"]
        assert load["type"] == "linkage"
        assert load["t_c_s"] == pytest.approx(T_C, rel=1e-12)
        assert load["eta_dir"] == load["eta_inv"] == 0.9


@pytest.mark.parametrize("name", list(TABLE3))
def test_axis_matches_table3(name):
    axis = _axes()[name]
    p = profile_from_spec(axis["load"], base_dir=CASE.parent, where=f"{CASE}: {name}", name=name)
    _, L_rms, omega_rms, E_m = TABLE3[name]
    assert p.name == name
    assert p.t_c == pytest.approx(T_C, rel=1e-12)
    assert p.L_rms == pytest.approx(L_rms, rel=0.01)
    assert p.omega_l_rms == pytest.approx(omega_rms, rel=0.01)
    assert p.E_m == pytest.approx(E_m, rel=0.01)
    # the fit reaches far better than the 1 % asked for: keep it that way
    for got, want in ((p.L_rms, L_rms), (p.omega_l_rms, omega_rms), (p.E_m, E_m)):
        assert abs(got / want - 1.0) < 1e-4
    assert "rebuilt to Table 3, fitted parameters" in p.source
    assert "not IMA's data" in p.source


@pytest.mark.parametrize("name", list(TABLE3))
def test_axis_inertia_positive_and_motion_periodic(name):
    load = _axes()[name]["load"]
    motion = parse_motion(load["motion"])
    theta, omega, _ = motion.evaluate(time_grid(motion, T_C, 4000), T_C)
    grid = np.linspace(theta.min(), theta.max(), 5001)
    J, _ = inertia(grid, load["J_kgm2"], load["J_harmonics"])
    assert J.min() > 0.25 * load["J_kgm2"]  # positive, with the fit's margin
    assert omega[0] == pytest.approx(omega[-1], abs=1e-9)
    span = 2 * math.pi if motion.rotate else 0.0
    assert theta[-1] - theta[0] == pytest.approx(span, abs=1e-9)


def test_table3_transcription_matches_shared_csv():
    if not TABLE3_CSV.exists():
        pytest.skip(f"{TABLE3_CSV} not available")
    with open(TABLE3_CSV, newline="") as f:
        rows = {r["axis"]: r for r in csv.DictReader(f)}
    for name, (mech, L_rms, omega_rms, E_m) in TABLE3.items():
        r = rows[name]
        assert r["mechanism"] == mech
        assert (float(r["L_rms_Nm"]), float(r["omega_l_rms_rad_s"]), float(r["E_m_J"])) == (
            L_rms,
            omega_rms,
            E_m,
        )


# --- the model -----------------------------------------------------------------------------

C_ETA = (1 / 0.81 + 0.81) / 2  # mean of 1/η̂² over the accelerating and braking halves
DE = 1 / 0.9 - 0.9  # E_m per unit of kinetic energy put in (η = 0.9 both ways)


@pytest.mark.parametrize(
    ("law", "expected"),
    [
        # ∫s''² = 2π², ∫s'² = 3/2, peak s' = 2 for each of the two strokes
        ("cycloidal", math.sqrt(12 * math.pi**2 * C_ETA) / (4 * DE)),
        # ∫s''² = 16, ∫s'² = 4/3, peak s' = 2
        ("const_accel", math.sqrt(4 * 16 * 4 / 3 * C_ETA) / (4 * DE)),
    ],
)
def test_constant_inertia_shape_ratio(law, expected):
    assert expected == pytest.approx(13.03 if law == "cycloidal" else 11.06, abs=0.01)
    for stroke, J, timing in (
        (1.0, 0.01, {}),
        (0.3, 0.2, {"rise": 0.3, "dwell_high": 0.2, "return": 0.3}),
        (2.5, 0.001, {"rise": 0.4, "return": 0.4}),
    ):
        p = build_linkage(_spec(motion={"law": law, "stroke_rad": stroke, **timing}, J_kgm2=J))
        assert _ratio(p) == pytest.approx(expected, rel=1e-4)
    assert expected == pytest.approx(13.0 if law == "cycloidal" else 11.1, abs=0.05)


def test_position_dependent_inertia_moves_the_shape_ratio():
    base = _ratio(build_linkage(_spec(motion={"law": "cycloidal", "rotate": True, "rise": 0.8})))
    varied = _ratio(
        build_linkage(
            _spec(
                motion={"law": "cycloidal", "rotate": True, "rise": 0.8},
                J_harmonics=[[0.3, 3.3, 1]],
            )
        )
    )
    assert base == pytest.approx(13.03, abs=0.01)
    assert abs(varied - base) > 0.5


def test_lossless_block_takes_no_net_energy():
    """With η = 1 the load is conservative: ∫(J θ̈ + ½ J' θ̇²) θ̇ dt = Δ(½ J θ̇²) = 0."""
    for motion in (
        {"law": "modified_sine", "rotate": True, "rise": 0.7},
        {"law": "cycloidal", "rotate": True, "uniform": 0.4},
        {"law": "poly345", "stroke_rad": 2.0, "rise": 0.3, "return": 0.5},
    ):
        p = build_linkage(
            _spec(
                motion=motion, eta_dir=1.0, eta_inv=1.0, J_harmonics=[[0.4, 1.0, 1], [0.2, 0.3, 2]]
            )
        )
        positive = p.integral(np.maximum(p.load_power, 0.0))
        assert abs(p.E_m) < 1e-5 * positive


def test_matches_the_chain_of_eq3_blocks():
    """Same torque as mdsel.load.chain: efficiency block (τ = 1) driving J(θ)."""
    J0, harm = 0.02, [(0.3, 0.7, 1), (0.1, 2.0, 2)]
    spec = _spec(
        motion={"law": "modified_sine", "rotate": True, "rise": 0.75},
        J_kgm2=J0,
        J_harmonics=[list(h) for h in harm],
        eta_dir=0.85,
        eta_inv=0.8,
    )
    p = build_linkage(spec)
    motion = parse_motion(spec["motion"])
    theta, omega, alpha = motion.evaluate(p.t, T_C)
    blocks = [
        ch.Block(eta_dir=0.85, eta_inv=0.8),
        ch.Block(J=lambda th: inertia(th, J0, harm)[0], dJ=lambda th: inertia(th, J0, harm)[1]),
    ]
    states = ch.forward_kinematics(blocks, theta, omega, alpha)
    np.testing.assert_allclose(p.L, ch.load_torque(blocks, states), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(p.omega_l, omega)
    np.testing.assert_allclose(p.omega_l_dot, alpha)


def test_matches_the_motion_load_type_for_constant_inertia():
    timing = {"rise": 0.4, "dwell_high": 0.1, "return": 0.35}
    p = build_linkage(_spec(motion={"law": "cycloidal", "stroke_rad": 1.3, **timing}))
    q = profile_from_spec(
        {
            "type": "motion",
            "segments": [
                {"kind": "rise", "duration_s": 0.4 * T_C, "stroke_rad": 1.3},
                {"kind": "dwell", "duration_s": 0.1 * T_C},
                {"kind": "return", "duration_s": 0.35 * T_C, "stroke_rad": 1.3},
                {"kind": "dwell", "duration_s": 0.15 * T_C},
            ],
            "J_kgm2": 0.01,
            "eta": 0.9,
        },
        base_dir=ROOT,
        where="test",
        name="m",
    )
    for a, b in ((p.L_rms, q.L_rms), (p.omega_l_rms, q.omega_l_rms), (p.E_m, q.E_m)):
        assert a == pytest.approx(b, rel=1e-4)


def test_accuracy_across_jumps_of_the_acceleration():
    """const_accel: θ̈ jumps mid-stroke; E_m is exact to sampling, not O(1/samples)."""
    h, T = 1.0, 0.5 * T_C
    expected = DE * 2 * 0.5 * 0.01 * (2 * h / T) ** 2  # two strokes, peak speed 2h/T
    for n in (200, 4000):
        p = build_linkage(_spec(motion={"law": "const_accel", "stroke_rad": h}, samples=n))
        assert p.n == n
        assert p.E_m == pytest.approx(expected, rel=1e-6)


def test_rotating_motion_turns_once_with_a_dwell():
    spec = _spec(motion={"law": "cycloidal", "rotate": True, "rise": 0.6})
    motion = parse_motion(spec["motion"])
    t = time_grid(motion, T_C, 4000)
    theta, omega, _ = motion.evaluate(t, T_C)
    assert theta[-1] == pytest.approx(2 * math.pi)
    assert np.all(omega >= -1e-12)
    assert np.all(omega[t > 0.6 * T_C + 1e-9] == 0.0)
    p = build_linkage(spec)
    assert p.omega_l_rms == pytest.approx(2 * math.pi / T_C * math.sqrt(1.5 / 0.6), rel=1e-5)


# --- spec errors ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        (_spec(J_kgm=0.01), "did you mean 'J_kgm2'"),
        (_spec(J_harmonic=[]), "did you mean 'J_harmonics'"),
        (_spec(motion={"law": "cycloidal", "stroke": 1.0}), "did you mean 'stroke_rad'"),
        (_spec(motion={"law": "cycloidal", "stroke_rad": 1.0, "dwell": 0.1}), "did you mean"),
        (_spec(motion={"law": "cycloid", "stroke_rad": 1.0}), "did you mean 'cycloidal'"),
    ],
)
def test_bad_keys_raise_case_error_with_a_suggestion(spec, message):
    with pytest.raises(CaseError, match=message):
        build_linkage(spec, where="case.yaml: axes[0].load")
    with pytest.raises(CaseError, match=r"case\.yaml: axes"):
        build_linkage(spec, where="case.yaml: axes[0].load")


@pytest.mark.parametrize(
    ("kw", "message"),
    [
        ({"J_harmonics": [[1.2, math.pi, 1]]}, "not positive"),  # J(0) = -0.2 J0
        ({"J_harmonics": [[0.2, 0.0, 1.5]]}, "integer"),
        ({"J_harmonics": [[0.2, 0.0]]}, "amplitude, phase_rad, order"),
        ({"J_kgm2": -1.0}, "positive"),
        ({"eta": 0.9, "eta_dir": 0.9}, "not both"),
        ({"eta_inv": 1.2}, "<= 1"),
        ({"samples": 5}, "samples"),
        ({"motion": {"law": "cycloidal"}}, "stroke_rad"),
        ({"motion": {"law": "cycloidal", "rotate": True, "stroke_rad": 1.0}}, "rotating"),
        ({"motion": {"law": "cycloidal", "stroke_rad": 1.0, "uniform": 0.2}}, "rotating"),
        ({"motion": {"law": "cycloidal", "stroke_rad": 1.0, "rise": 0.7}}, "exceeds"),
        ({"motion": {"law": "cycloidal", "stroke_rad": 1.0, "rise": "half"}}, "number"),
    ],
)
def test_bad_values_raise_case_error(kw, message):
    with pytest.raises(CaseError, match=message):
        build_linkage(_spec(**kw))


def test_missing_required_key():
    spec = _spec()
    del spec["J_kgm2"]
    with pytest.raises(CaseError, match="missing required key 'J_kgm2'"):
        build_linkage(spec)


def test_a_short_rise_is_resolved_whatever_the_sample_count():
    """A rise of 0.1 % of the cycle got ~4 of 4000 samples; now at least MIN_INTERVALS, so
    the cycloidal peak speed 2h/(rise t_c) is a sample."""
    from mdsel.load.motion import MIN_INTERVALS

    motion = {"law": "cycloidal", "stroke_rad": 1.0, "rise": 0.001, "return": 0.5}
    p = build_linkage(_spec(motion=motion), base_dir=ROOT, where="w", name="a")
    rise = p.t <= 0.001 * T_C
    assert np.count_nonzero(rise) >= MIN_INTERVALS
    assert np.max(p.omega_l) == pytest.approx(2.0 / (0.001 * T_C), rel=1e-6)


def test_sample_count_is_bounded_before_allocating():
    with pytest.raises(CaseError, match="samples = 100,000,000,000 is beyond 1,000,000"):
        build_linkage(_spec(samples=10**11), base_dir=ROOT, where="w", name="a")


@pytest.mark.parametrize(
    ("kw", "message"),
    [
        ({"t_c_s": 1e300}, r"t_c_s = 1e\+300 is outside \[1e-09, 1e\+09\]"),
        ({"J_kgm2": 1e-300}, r"J_kgm2 = 1e-300 is outside"),
        ({"motion": {"law": "cycloidal", "stroke_rad": 1e300}}, r"stroke_rad = 1e\+300 is beyond"),
        ({"J_harmonics": [[0.1, 1e300, 1]]}, r"J_harmonics\[0\] = .* beyond ±1e\+09"),
    ],
)
def test_extreme_values_are_refused_naming_the_key(kw, message):
    """Issue 11 (found by tests/test_properties.py): t_c_s = 1e300 raised a raw
    OverflowError from θ̈ = h s''/T²."""
    with pytest.raises(CaseError, match=message):
        build_linkage(_spec(**kw), base_dir=ROOT, where="w", name="a")
