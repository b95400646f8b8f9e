"""fewest_units / tradeoff against brute-force enumeration of every assignment."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from mdsel.assign.milp import COUNTS, assign, exact, fewest_units, presolve, tradeoff
from mdsel.assign.milp import energy as energy_stage
from mdsel.exceptions import InfeasibleError, InputError, SolverError

REL = 1e-6  # the energy stage is optimal within 1e-7 of the total energy


def parts_used(units, motor, reducer, count):
    if count == "units":
        return len(set(units))
    m = {motor[u] for u in units}
    r = {reducer[u] for u in units} - {None}
    return {"motors": len(m), "reducers": len(r), "parts": len(m) + len(r)}[count]


def enumerate_best(feasible, energy, motor, reducer, count, weights=None):
    """{number of distinct parts: least weighted energy}, over every assignment."""
    n_axes = feasible.shape[0]
    w = np.ones(n_axes) if weights is None else weights
    best: dict[int, float] = {}
    for units in itertools.product(*(np.flatnonzero(feasible[a]) for a in range(n_axes))):
        k = parts_used(units, motor, reducer, count)
        e = float(sum(w[a] * energy[a, u] for a, u in enumerate(units)))
        best[k] = min(best.get(k, np.inf), e)
    return best


def least_with_cap(best, K):
    vals = [e for k, e in best.items() if k <= K]
    return min(vals) if vals else None


def random_instance(seed, ties=False):
    """4–6 axes × 5–8 units, a few shared motors and reducers, some direct drives."""
    rng = np.random.default_rng(seed)
    n_axes, n_units = int(rng.integers(4, 7)), int(rng.integers(5, 9))
    feasible = rng.random((n_axes, n_units)) < rng.uniform(0.35, 0.7)
    for a in np.flatnonzero(~feasible.any(axis=1)):
        feasible[a, rng.integers(n_units)] = True
    if ties:  # few distinct values: many equal-energy alternatives
        energy = rng.integers(1, 4, size=(n_axes, n_units)).astype(float)
    else:
        energy = np.round(rng.uniform(1, 10, size=(n_axes, n_units)), 3)
    energy[~feasible] = np.nan  # never read
    motor = [f"M{rng.integers(3)}" for _ in range(n_units)]
    reducer = [None if rng.random() < 0.3 else f"G{rng.integers(3)}" for _ in range(n_units)]
    return feasible, energy, motor, reducer


CASES = [(seed, seed % 2 == 1) for seed in range(6)]


@pytest.mark.parametrize("count", COUNTS)
@pytest.mark.parametrize(("seed", "ties"), CASES)
def test_lexicographic_matches_enumeration(seed, ties, count):
    feasible, energy, motor, reducer = random_instance(seed, ties)
    best = enumerate_best(feasible, energy, motor, reducer, count)
    k_min = min(best)
    res = fewest_units(feasible, energy, motor, reducer, count=count)
    assert res.optimal, res.solver_status
    assert res.count == k_min
    assert res.energy_J == pytest.approx(best[k_min], rel=REL)
    # the reported assignment is real: feasible, with the reported count and energy
    a = np.asarray(res.assignment)
    assert feasible[np.arange(len(a)), a].all()
    assert parts_used(a, motor, reducer, count) == res.count
    assert energy[np.arange(len(a)), a].sum() == pytest.approx(res.energy_J)


@pytest.mark.parametrize("count", COUNTS)
def test_caps_and_tradeoff_match_enumeration(count):
    for seed in (0, 3):
        feasible, energy, motor, reducer = random_instance(seed, ties=seed == 3)
        weights = np.linspace(0.5, 2.0, feasible.shape[0])
        best = enumerate_best(feasible, energy, motor, reducer, count, weights)
        k_min = min(best)
        with pytest.raises(InfeasibleError, match=f"the least possible is {k_min}"):
            fewest_units(
                feasible, energy, motor, reducer, count=count, weights=weights, max_units=k_min - 1
            )
        for K in range(k_min, max(best) + 2):
            res = fewest_units(
                feasible, energy, motor, reducer, count=count, weights=weights, max_units=K
            )
            assert res.count <= K
            assert res.energy_J == pytest.approx(least_with_cap(best, K), rel=REL)
        points = tradeoff(feasible, energy, motor, reducer, count=count, weights=weights)
        assert points[0].max_units == k_min
        energies = [p.energy_J for p in points]
        assert all(b <= a for a, b in itertools.pairwise(energies))  # non-increasing
        for p in points:
            assert p.count <= p.max_units
            assert p.energy_J == pytest.approx(least_with_cap(best, p.max_units), rel=REL)
        assert points[-1].status == "closed_form"


def test_tradeoff_given_counts_below_minimum_are_infeasible():
    feasible, energy, motor, reducer = random_instance(2)
    k_min = fewest_units(feasible, energy, motor, reducer).count
    points = tradeoff(feasible, energy, motor, reducer, counts=[k_min + 1, k_min - 1, k_min])
    assert [p.max_units for p in points] == [k_min - 1, k_min, k_min + 1]
    assert points[0].status == "infeasible" and np.isnan(points[0].energy_J)
    assert points[1].energy_J >= points[2].energy_J


def test_hand_made_counts_by_kind():
    # axis 0: M1 direct or M1+G1; axis 1: M2+G1 or M1+G2; axis 2: M2 direct or M1+G1
    feasible = np.array([[1, 1, 0, 0, 0], [0, 0, 1, 1, 0], [0, 1, 0, 0, 1]], bool)
    energy = np.array([[1.0, 2.0, 0, 0, 0], [0, 0, 1.0, 5.0, 0], [0, 1.0, 0, 0, 4.0]])
    motor = ["M1", "M1", "M2", "M1", "M2"]
    reducer = [None, "G1", "G1", "G2", None]
    units = fewest_units(feasible, energy, motor, reducer, count="units")
    assert units.count == 2 and units.units == [1, 2] and units.energy_J == 4.0
    motors = fewest_units(feasible, energy, motor, reducer, count="motors")
    assert motors.count == 1 and motors.motors == ["M1"] and motors.energy_J == 7.0
    reducers = fewest_units(feasible, energy, motor, reducer, count="reducers")
    assert reducers.count == 1 and reducers.reducers == ["G1"] and reducers.energy_J == 3.0
    parts = fewest_units(feasible, energy, motor, reducer, count="parts")
    assert parts.count == 3 and parts.energy_J == 3.0  # M1, M2, G1
    assert sorted(parts.motors) == ["M1", "M2"] and parts.reducers == ["G1"]


def test_ties_keep_count_and_energy():
    # every unit costs the same everywhere: any minimum cover is optimal
    feasible = np.array([[1, 1, 0, 0], [0, 1, 1, 0], [0, 0, 1, 1], [1, 0, 0, 1]], bool)
    energy = np.full(feasible.shape, 2.0)
    res = fewest_units(feasible, energy, ["A", "B", "C", "D"], [None] * 4)
    assert res.count == 2 and res.energy_J == 8.0 and res.optimal
    assert res.units in ([0, 2], [1, 3])
    # duplicated units (same columns, same energies) count as distinct units
    f2 = np.c_[feasible, feasible]
    e2 = np.c_[energy, energy]
    res2 = fewest_units(f2, e2, list("ABCDABCD"), [None] * 8)
    assert res2.count == 2 and res2.energy_J == 8.0


def test_infeasible_axis_is_named():
    feasible = np.array([[1, 0], [0, 0], [1, 1], [0, 0]], bool)
    energy = np.ones((4, 2))
    with pytest.raises(InfeasibleError, match=r"axes \[1, 3\]"):
        fewest_units(feasible, energy, ["M1", "M2"], [None, None])
    res = fewest_units(feasible, energy, ["M1", "M2"], [None, None], allow_uncovered=True)
    assert res.uncovered == [1, 3]
    assert res.assignment[1] == -1 and res.assignment[3] == -1
    assert res.count == 1 and res.energy_J == 2.0
    assert np.isnan(res.axis_energy_J[1])


def test_lexicographic_off_and_direct_drive_reducers():
    feasible = np.ones((3, 3), bool)
    energy = np.array([[3.0, 1.0, 2.0], [3.0, 2.0, 1.0], [3.0, 1.0, 1.0]])
    motor, reducer = ["M1", "M2", "M3"], [None, "G1", "G2"]
    res = fewest_units(feasible, energy, motor, reducer, lexicographic=False)
    assert res.count == 1 and res.solver_status == ["count: optimal"]
    assert fewest_units(feasible, energy, motor, reducer).energy_J == 4.0
    # direct drive needs no reducer: zero reducers suffice
    red = fewest_units(feasible, energy, motor, reducer, count="reducers")
    assert red.count == 0 and red.energy_J == 9.0


def test_stopped_energy_stage_is_reported_not_hidden(monkeypatch):
    feasible, energy, motor, reducer = random_instance(4)
    real = exact.run_highs

    def stopped(problem, y, n_groups, opts, verbose, start=None):
        if start is None:  # the count stage runs normally
            return real(problem, y, n_groups, opts, verbose)
        return exact.Solve("user_limit", None)

    monkeypatch.setattr(exact, "run_highs", stopped)
    res = fewest_units(feasible, energy, motor, reducer)
    assert not res.optimal
    assert res.solver_status == ["count: optimal", "energy: user_limit"]
    a = np.asarray(res.assignment)  # the local-search solution: feasible, fewest units
    assert feasible[np.arange(len(a)), a].all()
    assert res.count == min(enumerate_best(feasible, energy, motor, reducer, "units"))


def test_no_solution_at_all_raises_with_status(monkeypatch):
    feasible, energy, motor, reducer = random_instance(4)
    monkeypatch.setattr(exact, "run_highs", lambda *a, **k: exact.Solve("user_limit", None))
    with pytest.raises(SolverError, match="user_limit") as err:
        fewest_units(feasible, energy, motor, reducer)
    assert err.value.status == "user_limit"


def test_input_errors():
    f = np.ones((2, 2), bool)
    e = np.ones((2, 2))
    with pytest.raises(InputError, match="did you mean 'motors'"):
        fewest_units(f, e, ["a", "b"], [None, None], count="motor")
    with pytest.raises(InputError, match="shape"):
        fewest_units(f, np.ones((2, 3)), ["a", "b"], [None, None])
    with pytest.raises(InputError, match="not finite"):
        fewest_units(f, np.array([[1.0, np.nan], [1.0, 1.0]]), ["a", "b"], [None, None])
    with pytest.raises(InputError, match="name all 2 units"):
        fewest_units(f, e, ["a"], [None, None])
    with pytest.raises(InputError, match="weights"):
        fewest_units(f, e, ["a", "b"], [None, None], weights=[1.0, -1.0])
    with pytest.raises(InputError, match="max_units"):
        fewest_units(f, e, ["a", "b"], [None, None], max_units=1.5)


def test_dominance_keeps_a_dominator_for_every_dropped_column():
    rng = np.random.default_rng(7)
    for _ in range(20):
        E = np.where(rng.random((6, 12)) < 0.6, rng.integers(1, 4, (6, 12)).astype(float), np.inf)
        E[:, 5] = E[:, 2]  # an exact copy: exactly one of the two may go
        cost = (rng.random(12) < 0.8).astype(float)
        dom = presolve.dominated_columns(E, cost)

        def dominates(u, v, E=E, cost=cost):
            fv = np.isfinite(E[:, v])
            return cost[u] <= cost[v] and bool((E[fv, u] <= E[fv, v]).all())

        assert dom[2] or dom[5]
        for v in np.flatnonzero(dom):
            assert any(dominates(u, v) for u in np.flatnonzero(~dom) if u != v)


@pytest.mark.parametrize("count", ["units", "parts"])
def test_fixing_agrees_with_plain_milp_on_a_larger_machine(count):
    """30 axes × 120 units: presolve + Lagrangian fixing vs HiGHS on the whole model."""
    rng = np.random.default_rng(11)
    n_axes, n_m, n_r = 30, 20, 5
    demand = np.exp(rng.uniform(0, 3, n_axes))
    size = np.exp(rng.uniform(0, 3.2, n_m))
    ratio = np.r_[1.0, rng.uniform(2, 8, n_r)]
    mi, ri = np.divmod(np.arange(n_m * (n_r + 1)), n_r + 1)
    cap = size[mi] * ratio[ri] ** 0.5
    feasible = (demand[:, None] <= cap[None, :]) & (demand[:, None] * 3 >= cap[None, :])
    feasible[np.arange(n_axes), np.argmin(np.abs(cap[None, :] - demand[:, None]), axis=1)] = True
    energy = demand[:, None] * (1 + 0.1 * size[mi] / demand[:, None] + 0.05 * ri)
    energy *= 1 + 0.05 * rng.random(energy.shape)
    motor = [f"M{m}" for m in mi]
    reducer = [None if r == 0 else f"G{r}" for r in ri]
    m = assign.Machine(
        feasible,
        energy,
        motor,
        reducer,
        count=count,
        weights=None,
        allow_uncovered=False,
        presolve=True,
        where="test",
    )
    plain = assign.Machine(
        feasible,
        energy,
        motor,
        reducer,
        count=count,
        weights=None,
        allow_uncovered=False,
        presolve=False,
        where="test",
    )
    s1, k_min = m.min_count(None, False)
    s0, k0 = plain.min_count(None, False)
    assert k_min == k0
    for K in (k_min, k_min + 2):
        out_fast = m.min_energy(K, s1.open_groups, None, 1e-9, False)
        assert out_fast.stats["milp_pairs"] < m.st.stats["pairs_kept"] / 2  # fixing bites
        fast = m.energy_result(out_fast, ["x"])
        out = energy_stage.min_energy(
            plain.st, {"total": K}, s0.open_groups, None, 1e-9, False, exact_fixing=False
        )
        ref = plain.energy_result(out, ["x"])
        assert out.solve.status == "optimal"
        assert fast.energy_J == pytest.approx(ref.energy_J, rel=1e-8)
