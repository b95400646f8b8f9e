"""The IMA machine (Sec. 4.2): common unit, fewest units, trade-off, shared DC bus."""

import itertools
from pathlib import Path

import numpy as np
import pytest

from mdsel.case import load_case
from mdsel.select.machine import solve_machine

CASES = Path(__file__).resolve().parents[2] / "cases"
# Sec. 4.2: with beta = 1 the ELAU optimum is M_n* = 7.50 N m, E~ = 113.03 J; the machine
# as built uses ELAU SH100-30 (SH-10030100) without reducer on all 8 axes
SEC42_DIRECT = {"M_n_Nm": 7.50, "energy_J": 113.03}


@pytest.fixture(scope="module")
def ima():
    return load_case(CASES / "ima.yaml").machine_problem()


@pytest.fixture(scope="module")
def direct(ima):
    return solve_machine(ima, direct_only=True)


def test_direct_drive_common_unit_near_the_paper(direct):
    """The energy lands within 6 % of the paper's (106.5 J against 113.03 J); the size does
    not since the stored laws of issue 19: M_n* = 12.3 N m (SH140/30-200) against 7.50 N m,
    the estimated R of the larger ELAU frames (self-cooled P* law over 9 makers, Eq. 16) being
    lower than the k_m(M_n) law of issue 9 gave (docs/validation.md, "What moved")."""
    c = direct.common_unit.continuous_direct
    assert c.energy_J == pytest.approx(SEC42_DIRECT["energy_J"], rel=0.06)
    assert c.M_n_Nm == pytest.approx(12.3, rel=0.02)


def test_direct_drive_commercial_answer_and_the_machine_as_built(direct):
    """The fewest-units answer is one unit, SH140/30-200 direct (estimated R); the machine as
    built, SH100/30 direct (R printed in the paper), is within 2.5 % of it."""
    assert direct.common_unit.commercial.motor == "SH-14030200"
    fu = direct.fewest_units
    assert fu.count == 1 and fu.optimal
    assert set(fu.assignment.values()) == {"SH-14030200+direct"}
    assert all(s.endswith("optimal") for s in fu.solver_status)
    built = next(p for p in direct.shortlist if (p.motor, p.reducer) == ("SH-10030100", "direct"))
    assert 0 < built.energy_J / fu.energy_J - 1 < 0.025


def test_tradeoff_is_monotone_and_ends_at_the_per_axis_optimum(direct):
    tr = direct.tradeoff
    e = [p.energy_J for p in tr]
    assert all(a >= b - 1e-9 for a, b in itertools.pairwise(e))
    best_each = sum(a.best_pair.energy_J for a in direct.axes)
    assert e[-1] == pytest.approx(best_each, rel=1e-9)
    assert e[0] == pytest.approx(direct.fewest_units.energy_J, rel=1e-9)


def test_shared_bus_accounting(direct):
    sb = direct.shared_bus
    assert sb.net_sum_J == pytest.approx(direct.fewest_units.energy_J, rel=1e-6)
    # summing before clipping can only lose less than clipping each axis
    assert sb.net_sum_J - 1e-6 <= sb.energy_J <= sb.no_regeneration_sum_J + 1e-6
    assert sb.energy_J - sb.braking_J == pytest.approx(sb.net_sum_J, rel=2e-3)


def test_axes_summaries_match_table3(direct):
    table3 = {
        "A1": (1.0747, 67.75, 0.83),
        "A3": (6.2316, 55.48, 2.97),
        "A7": (0.45676, 60.81, 0.28),
    }
    by_name = {a.name: a for a in direct.axes}
    for name, (L, w, E) in table3.items():
        a = by_name[name]
        assert a.L_rms_Nm == pytest.approx(L, rel=0.01)
        assert a.omega_l_rms_rad_s == pytest.approx(w, rel=0.01)
        assert a.E_m_J == pytest.approx(E, rel=0.01)
        assert a.best_pair is not None and a.continuous_optimum is not None


def test_an_axis_no_unit_can_drive_is_reported_not_a_crash(ima):
    from dataclasses import replace

    from mdsel.load.profile import Profile

    p = ima.axes[2].profile
    heavy = Profile(p.t, p.omega_l, p.omega_l_dot, 1e4 * p.L, name="heavy")
    axes = (*ima.axes[:2], replace(ima.axes[2], name="heavy", profile=heavy))
    res = solve_machine(replace(ima, axes=axes), direct_only=True)
    assert res.fewest_units is None
    (u,) = res.uncovered_axes
    assert u.axis == "heavy" and u.binding_constraints
    assert np.isfinite([a.L_rms_Nm for a in res.axes]).all()


def test_pool_for_two_machines_from_their_cases(ima):
    """Procurement: the ELAU and the B&R machine share the 8GP40 reducers; a pool of at
    most 3 parts covers both, and its weighted energy is what the assignment costs."""
    from mdsel.assign.pool import design_pool
    from mdsel.select.machine import machine_demand

    br = load_case(CASES / "ima_br.yaml").machine_problem()
    demands = [machine_demand(ima, 1000.0), machine_demand(br, 200.0)]
    pool = design_pool(demands, max_parts=3)
    assert pool.optimal and pool.n_parts <= 3
    for d in demands:
        used = pool.assignment[d.name]
        assert len(used) == 8
        for motor, reducer in used.values():
            assert motor in pool.motors and (reducer is None or reducer in pool.reducers)
    total = sum(d.weight * pool.machine_energy_J[d.name] for d in demands)
    assert pool.weighted_energy_J == pytest.approx(total, rel=1e-9)
    # a bigger pool can only help
    assert design_pool(demands, max_parts=6).weighted_energy_J <= pool.weighted_energy_J + 1e-9
