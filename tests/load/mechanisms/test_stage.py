"""A fixed ratio stage (gear pair or belt stage) in front of any mechanism
(mdsel/load/mechanisms/common.py, key ``stage``), against hand values:
J_l = J_in + (J_out + J_mech)/i², L = J_in θ̈_l + (J_out θ̈_l/i + L_mech)/(i η̂)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from mdsel.exceptions import CaseError
from mdsel.load.builders import profile_from_spec

I, ETA, J_IN, J_OUT = 4.0, 0.9, 1e-4, 2e-3  # the stage
M, R, F = 10.0, 0.05, 100.0  # carriage [kg], pinion radius [m], press force [N]
STROKE, T, DWELL = 0.2, 0.5, 0.25


def build(spec):
    return profile_from_spec(spec, base_dir=Path("."), where="load", name="x")


def rack(stage=True, **extra):
    move = {"kind": "move", "duration_s": T, "stroke_m": STROKE, "law": "const_accel",
            "cruise_fraction": 0.5}  # fmt: skip
    segs = [
        move,
        {"kind": "dwell", "duration_s": DWELL, "F_process_N": F},
        {**move, "stroke_m": -STROKE},
        {"kind": "dwell", "duration_s": DWELL},
    ]
    spec = {"type": "rack_pinion", "m_carriage_kg": M, "r_pinion_m": R, "eta": 1.0,
            "segments": segs, **extra}  # fmt: skip
    if stage:
        spec["stage"] = {"ratio": I, "J_in_kgm2": J_IN, "J_out_kgm2": J_OUT, "eta": ETA}
    return build(spec)


def test_reflected_inertia_speed_and_holding_torque_by_hand():
    p = rack()
    # J_l = J_in + (J_out + m r²)/i² = 1e-4 + (2e-3 + 0.025)/16
    assert p.J_l == pytest.approx(1.7875e-3, rel=1e-12)
    # peak carriage speed of a 50 % cruise trapezoid: stroke / (T (1 + c)/2) = 0.5333 m/s;
    # at the load shaft i v / r = 4 × 0.5333 / 0.05
    assert np.max(p.omega_l) == pytest.approx(4 * (0.2 / 0.375) / 0.05, rel=1e-9)
    # the press dwell (at rest: direct efficiency): L = F r / (i η) = 100 × 0.05 / 3.6
    dwell = (p.t > T + 1e-6) & (p.t < T + DWELL - 1e-6)
    np.testing.assert_allclose(p.L[dwell], 5.0 / 3.6, rtol=1e-12)


def test_acceleration_torque_goes_through_the_stage_efficiency():
    p = rack()
    acc = (p.t > 1e-6) & (p.t < T / 4 - 1e-6)  # first quarter: accelerating forward
    dec = (p.t > 3 * T / 4 + 1e-6) & (p.t < T - 1e-6)  # last quarter: braking
    a = p.omega_l_dot
    J_mech = J_OUT + M * R**2  # at the stage output
    # L = J_in a + J_mech a / (i² η̂): η̂ = η when driving, 1/η when braking (Eq. 4)
    np.testing.assert_allclose(p.L[acc], J_IN * a[acc] + J_mech * a[acc] / (I**2 * ETA))
    np.testing.assert_allclose(p.L[dec], J_IN * a[dec] + J_mech * a[dec] * ETA / I**2)
    assert a[acc].min() > 0 > a[dec].max()


def test_without_a_stage_nothing_changes_and_bad_stages_are_refused():
    p = rack(stage=False)
    assert p.J_l == pytest.approx(M * R**2)
    dwell = (p.t > T + 1e-6) & (p.t < T + DWELL - 1e-6)
    np.testing.assert_allclose(p.L[dwell], F * R)
    base = {"type": "rotary_table", "J_table_kgm2": 1.0,
            "segments": [{"kind": "move", "duration_s": 1.0, "stroke_deg": 90}]}  # fmt: skip
    table = build({**base, "stage": {"ratio": 5.0, "eta": 0.8}})
    assert table.J_l == pytest.approx(1.0 / 25)
    for bad, word in (({"eta": 0.9}, "ratio"), ({"ratio": 0}, "ratio"),
                      ({"ratio": 2, "J_kgm2": 1}, "J_kgm2")):  # fmt: skip
        with pytest.raises(CaseError, match=word):
            build({**base, "stage": bad})


def test_a_screw_preload_drag_sits_behind_the_stage():
    """The nut's drag acts on the screw shaft, so it reaches the load shaft divided by
    i η: while cruising forward L = M_preload / (i η)."""
    move = {"kind": "move", "duration_s": T, "stroke_m": 0.1, "law": "const_accel",
            "cruise_fraction": 0.5}  # fmt: skip
    spec = {"type": "ball_screw", "lead_m": 0.01, "J_screw_kgm2": 1e-4, "m_carriage_kg": 0.0,
            "M_preload_Nm": 0.2, "eta": 1.0, "segments": [move, {**move, "stroke_m": -0.1}],
            "stage": {"ratio": 2.0, "eta": 0.8}}  # fmt: skip
    p = build(spec)
    cruise = (p.t > T / 4 + 1e-6) & (p.t < 3 * T / 4 - 1e-6)
    np.testing.assert_allclose(p.L[cruise], 0.2 / (2.0 * 0.8), rtol=1e-12)
