"""The robot_joint load type (mdsel/load/robot.py) and the case that uses it."""

import copy
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from mdsel.exceptions import CaseError
from mdsel.load.builders import BUILDERS, load_types, profile_from_spec
from mdsel.load.robot import build_robot_joint, joint_params

ROOT = Path(__file__).resolve().parents[2]
CASE = ROOT / "cases" / "robot_joint_mgdb.yaml"

SPEC = {
    "type": "robot_joint",
    "theta0_deg": -20,
    "segments": [
        {"kind": "dwell", "duration_s": 0.3},
        {"kind": "rise", "duration_s": 0.6, "stroke_deg": 80, "law": "poly345", "payload": True},
        {"kind": "dwell", "duration_s": 0.1, "payload": True},
        {
            "kind": "rise",
            "duration_s": 0.5,
            "stroke_deg": 60,
            "law": "const_accel",
            "cruise_fraction": 0.4,
            "payload": True,
        },
        {"kind": "dwell", "duration_s": 0.3, "payload": True},
        {
            "kind": "return",
            "duration_s": 0.9,
            "stroke_deg": 140,
            "law": "const_accel",
            "cruise_fraction": 0.3,
        },
        {"kind": "dwell", "duration_s": 0.2},
    ],
    "link_mass_kg": 0.6,
    "link_com_m": 0.125,
    "tool_mass_kg": 0.15,
    "tool_r_m": 0.25,
    "payload_mass_kg": 0.4,
    "viscous_Nms_rad": 0.02,
    "coulomb_Nm": 0.05,
}


def build(spec=SPEC, **changes):
    spec = {**copy.deepcopy(spec), **changes}
    return build_robot_joint(spec, base_dir=ROOT, where="test.load", name="shoulder")


def test_registered():
    assert "robot_joint" in load_types()
    assert BUILDERS["robot_joint"] is build_robot_joint
    prof = profile_from_spec(SPEC, base_dir=ROOT, where="test.load", name="shoulder")
    assert prof.name == "shoulder" and prof.source.startswith("robot_joint:")


def test_samples_and_periodicity():
    prof = build()
    assert prof.n >= 12000 >= 10000
    assert prof.t[0] == 0 and prof.t_c == pytest.approx(2.9)
    dt = np.diff(prof.t)  # two samples at one time only where something jumps (issue 11)
    assert np.all(dt >= 0) and not np.any((dt[1:] == 0) & (dt[:-1] == 0))
    # rest to rest, back at the start angle: ω(0) = ω(t_c) = 0 and ∫ω dt = 0
    assert prof.omega_l[0] == 0 and prof.omega_l[-1] == pytest.approx(0, abs=1e-12)
    assert abs(prof.integral(prof.omega_l)) < 1e-9
    # the start and the end are the same state (dwell at θ0, no payload)
    assert prof.L[0] == pytest.approx(prof.L[-1], rel=1e-12)


def test_sizes_for_small_geared_motors():
    """A few N·m and a few rad/s: what geared small DC motors (tens of W) can drive."""
    prof = build()
    assert 2.0 < np.abs(prof.L).max() < 5.0
    assert 0.8 < prof.L_rms < 2.0
    assert 2.0 < np.abs(prof.omega_l).max() < 6.0
    assert np.abs(prof.load_power).max() < 30.0


def test_static_torque_in_a_dwell():
    """First dwell at θ0 without payload: L = g (m_l r_l + m_t r_t) cos θ0 (no motion)."""
    prof = build()
    G = 9.81 * (0.6 * 0.125 + 0.15 * 0.25)
    i = np.flatnonzero(prof.t < 0.25)
    np.testing.assert_allclose(prof.L[i], G * math.cos(math.radians(-20)), rtol=1e-12)


def test_energy_is_the_payload_lift_without_friction():
    """Without friction the cycle's net work is the payload's potential energy gain from
    the grasp (-20°) to the release (120°) angle: m_p g r_p (sin 120° − sin(−20°))."""
    prof = build(viscous_Nms_rad=0.0, coulomb_Nm=0.0)
    lift = 0.4 * 9.81 * 0.25 * (math.sin(math.radians(120)) - math.sin(math.radians(-20)))
    assert prof.E_m == pytest.approx(lift, rel=1e-4)
    scara = build(viscous_Nms_rad=0.0, coulomb_Nm=0.0, g_m_s2=0.0)
    assert abs(scara.E_m) < 1e-6 * np.abs(scara.load_power).max() * scara.t_c


def test_inertia_defaults():
    p = joint_params({"link_mass_kg": 0.6, "link_com_m": 0.125}, "x")
    assert p["J_empty"] == pytest.approx(0.6 * 0.25**2 / 3)  # uniform rod about its end
    p = joint_params({"link_J_kgm2": 0.01, "payload_mass_kg": 1.0, "tool_r_m": 0.2}, "x")
    assert p["J_payload"] == pytest.approx(0.04) and p["G_payload"] == pytest.approx(9.81 * 0.2)


def test_bad_key_names_the_closest():
    spec = {**SPEC, "payload_mass": 0.4}
    with pytest.raises(CaseError, match=r"unknown key 'payload_mass'.*payload_mass_kg") as e:
        build(spec)
    assert e.value.where == "test.load"
    segs = copy.deepcopy(SPEC["segments"])
    segs[1]["paylod"] = True
    with pytest.raises(CaseError, match=r"segments\[1\]: unknown key 'paylod'"):
        build(segments=segs)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"samples": 500}, "samples must be an integer >= 1000"),
        ({"link_mass_kg": -1.0}, "link_mass_kg must be >= 0"),
        ({"segments": []}, "segments must be a non-empty list"),
        ({"segments": [{"kind": "dwell", "duration_s": 1.0}]}, "no move"),
        (
            {"segments": [{"kind": "rise", "duration_s": 1.0, "stroke_deg": 30}]},
            "back to its start.*30 deg",
        ),
        (
            {"segments": [{"kind": "dwell", "duration_s": 1.0, "payload": "yes"}]},
            "payload must be true or false",
        ),
        ({"type": "linkage"}, "type must be 'robot_joint'"),
    ],
)
def test_bad_values(changes, message):
    with pytest.raises(CaseError, match=message):
        build(**changes)


def test_case_file_load_spec():
    case = yaml.safe_load(CASE.read_text())
    assert case["catalogs"]["mgdb"] == {
        "dir": "../../shared/data/mgdb",
        "vendors": ["maxon", "faulhaber"],
    }
    axis = case["axes"][0]
    prof = profile_from_spec(axis["load"], base_dir=CASE.parent, where="case", name=axis["name"])
    ref = build()
    np.testing.assert_allclose(prof.L, ref.L)
    assert prof.n >= 10000


def test_a_move_shorter_than_the_sample_step_is_resolved():
    """samples = 1000 over 10 s is a 10 ms step; a 1 ms move got one interval (its ends,
    where θ̇ = 0). Now it gets MIN_INTERVALS: the cycloidal peak speed 2h/T is a sample."""
    from mdsel.load.motion import MIN_INTERVALS

    h = math.radians(1.0)
    segs = [
        {"kind": "rise", "duration_s": 0.001, "stroke_deg": 1.0},
        {"kind": "dwell", "duration_s": 9.998},
        {"kind": "return", "duration_s": 0.001, "stroke_deg": 1.0},
    ]
    p = build(segments=segs, samples=1000)
    assert np.count_nonzero(p.t <= 0.001) >= MIN_INTERVALS
    assert np.max(p.omega_l) == pytest.approx(2 * h / 0.001, rel=1e-9)


def test_sample_count_is_bounded_before_allocating():
    with pytest.raises(CaseError, match="samples = 100,000,000,000 is beyond 1,000,000"):
        build(samples=10**11)
