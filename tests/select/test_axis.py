"""Stage 1 + 2 on the winch (Sec. 4.1, Figs. 8-9): the optimum on the speed limit."""

from pathlib import Path

import numpy as np
import pytest

from mdsel.case import load_case
from mdsel.select.axis import solve_axis

CASES = Path(__file__).resolve().parents[2] / "cases"
# Fig. 9 (3000 rpm): beta* = 12.87 on the speed limit, M_n* = 45.14 N m, E* = 648.19 kJ
FIG9_OPTIMUM = {"beta": 12.87, "M_n_Nm": 45.14, "energy_J": 648.19e3}


@pytest.fixture(scope="module")
def winch3000():
    return solve_axis(load_case(CASES / "winch_phase_3000.yaml").axis_problem())


def test_fig9_optimum_lies_on_the_speed_limit(winch3000):
    o = winch3000.continuous_optimum
    assert o.feasible and o.converged
    assert "rms_speed" in o.active_constraints
    assert abs(o.beta - winch3000.load.beta_speed_limit) < 0.05
    assert o.beta == pytest.approx(FIG9_OPTIMUM["beta"], abs=0.02)  # printed 12.87


def test_fig9_optimum_energy_gap_as_documented(winch3000):
    """docs/validation.md: our E* is 7.2 % below the paper's (estimated Phase U3 data, scaled
    from the ELAU families completed by the stored laws of issue 19; 6.0 % before them);
    M_n* is poorly determined (flat energy), 55 against 45.14 N m."""
    o = winch3000.continuous_optimum
    gap = o.energy_J / FIG9_OPTIMUM["energy_J"] - 1
    assert -0.08 < gap < -0.06
    assert 40.0 < o.M_n_Nm < 70.0


def test_slsqp_from_the_best_seeds_and_the_optimum_is_rechecked(winch3000):
    o = winch3000.continuous_optimum
    assert o.seeding == {"grid": 16, "sobol": 12, "seed_feasible": True}
    # SLSQP from the best seeds of distinct valleys (of 256 grid + 12 Sobol points)
    assert 1 <= len(o.starts) <= 3
    assert all({"x0", "x", "status", "success"} <= set(s.to_dict()) for s in o.starts)
    assert o.value <= min(s.seed_value for s in o.starts)
    assert all(v >= -1e-6 for v in o.margins.values())  # exact re-check feasible


def test_the_papers_multistart_keeps_every_start_and_agrees():
    from mdsel.continuous.problem import build_problem

    case = load_case(CASES / "winch_phase_3000.yaml")
    fam, red = case.motor_families[0].family, case.reducer_families[0].family
    prob = build_problem(case.candidates, fam, red, [case.axes[0].profile], case.settings)
    r = prob.solve(12, 0, grid_seed=0)
    assert len(r.starts) == 13 and r.seeding is None  # centre + 12 Sobol starts
    fast = prob.solve(12, 0, grid_seed=16)
    assert fast.value == pytest.approx(r.value, rel=1e-7)


def test_shortlist_pairs_are_feasible_and_not_better_than_the_optimum(winch3000):
    o = winch3000.continuous_optimum
    sl = winch3000.shortlist
    assert sl and all(p.feasible for p in sl)
    energies = [p.energy_J for p in sl]
    assert energies == sorted(energies)
    # a commercial pair lies in the continuous catalog: it cannot beat the optimum much
    assert min(energies) >= o.energy_J * (1 - 1e-3)
    assert all(np.isfinite(p.gap_pct) for p in sl)


def test_sensitivity_to_the_fit_is_reported(winch3000):
    s = winch3000.sensitivity
    assert s.fit == "approximation" and s.error is None
    assert s.shift_beta_pct == pytest.approx(0.0, abs=0.5)  # beta* stays on the limit
