"""Stage 1 (Sec. 3.2) on catalogs with and without an inverter: mdsel.continuous.problem."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from mdsel.case import ideal_inverters, load_case
from mdsel.continuous.fit import fit_family
from mdsel.continuous.problem import build_problem
from mdsel.pairs.candidates import build_candidates

CASE = Path(__file__).resolve().parents[2] / "cases" / "yaskawa_ballscrew_feed.yaml"


def _optimum(case, inverters):
    cand = build_candidates(case.motor_families, [], inverters, True)
    fam = cand.motors["family"].iloc[0]
    ax = case.axes[0]
    prob = build_problem(cand, fam, None, [ax.profile], case.settings, "rated_torque")
    o = prob.solve(case.optimizer.n_starts, case.optimizer.seed, case.optimizer.seed_grid)
    return prob, o, cand


def test_ideal_drive_carried_as_constant_infinity():
    """+∞ in every row is a bound the catalog does not impose, not a missing value."""
    frame = ideal_inverters().data.iloc[[0, 0, 0]].reset_index(drop=True)
    frame["M_n_Nm"] = [1.0, 2.0, 4.0]
    fam = fit_family(frame, "motor")
    assert fam.methods["I_max_A"] == "constant"
    assert np.all(np.isinf(fam.eval("I_max_A", [0.3, 0.7, 1.0])))


def test_ideal_drive_stage1_equals_unlimited_inverter():
    """Stage 1 with the ideal drive (no inverter catalog) is finite and equals the optimum
    with an inverter whose I_inv,max is far above every motor's I_max (no cap either way)."""
    case = load_case(CASE)
    ideal = ideal_inverters()
    assert case.inverters.family == "ideal"  # the case names no inverter catalog
    prob, o_ideal, cand = _optimum(case, ideal)
    assert math.isinf(prob.motors.eval("I_inv_max_A", 1.0))
    big = float(case.candidates.motors["I_max_A"].max()) * 1e3
    data = ideal.data.assign(I_max_A=big)
    _, o_big, _ = _optimum(case, dataclasses.replace(ideal, family="big", data=data))
    assert o_ideal.feasible and o_big.feasible
    assert math.isfinite(o_ideal.value) and o_ideal.value > 0
    assert o_ideal.value == pytest.approx(o_big.value, rel=1e-6)
    assert o_ideal.alpha == pytest.approx(o_big.alpha, rel=1e-6)
    # the peak-torque cap of stage 1 is the motor's own M_max (Sec. 3.1, ideal inverter)
    m = cand.motors
    assert np.array_equal(m["M_max_eff_Nm"].to_numpy(), m["M_max_Nm"].to_numpy())


def _case_problem(name, axes=None):
    case = load_case(CASE.parent / name)
    profiles = [a.profile for a in case.axes][: axes or None]
    red = case.reducer_families[0].family if case.reducer_families else None
    return build_problem(case.candidates, case.motor_families[0].family, red, profiles,
                         case.settings)  # fmt: skip


@pytest.mark.parametrize(
    "name, axes",
    [("winch_phase_3000.yaml", None), ("ima.yaml", None), ("belt_axis.yaml", None)],
)
def test_batch_equals_the_model_at_sample_points(name, axes):
    """evaluate_batch (every axis in one call, closed forms where exact: the winch's Phase
    U3 law is linear; the IMA's ELAU SH is not, over 8 axes) gives the objective and every
    margin of evaluate (score_pairs per axis) at 30 random points of the box."""
    prob = _case_problem(name, axes)
    rng = np.random.default_rng(3)
    (a_lo, a_hi), (b_lo, b_hi) = prob.alpha_bounds, prob.beta_bounds
    a = a_lo * (a_hi / a_lo) ** rng.uniform(0, 1, 30)
    b = b_lo * (b_hi / b_lo) ** rng.uniform(0, 1, 30) if b_hi > b_lo else np.full(30, b_lo)
    exact = prob.evaluate(a, b)
    obj, margins = prob.evaluate_batch(a, b)
    np.testing.assert_allclose(obj, exact["objective"], rtol=1e-10)
    assert list(margins) == list(exact["margins"])
    for k, g in exact["margins"].items():
        np.testing.assert_allclose(margins[k], g, rtol=1e-10, atol=1e-12, err_msg=k)
