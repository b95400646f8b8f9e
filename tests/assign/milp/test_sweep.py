"""The trade-off sweep: parallel chains, the MIP-gap option and exact points."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from mdsel.assign.milp import tradeoff
from mdsel.exceptions import InputError


def machine(seed=5, n_axes=24, n_units=60):
    rng = np.random.default_rng(seed)
    demand = np.exp(rng.uniform(0, 3, n_axes))
    size = np.exp(rng.uniform(0, 3.2, n_units))
    feasible = (demand[:, None] <= size[None, :]) & (demand[:, None] * 4 >= size[None, :])
    feasible[np.arange(n_axes), np.argmin(np.abs(size[None, :] - demand[:, None]), axis=1)] = True
    energy = demand[:, None] * (1 + 0.1 * size[None, :] / demand[:, None])
    energy *= 1 + 0.05 * rng.random(energy.shape)
    return feasible, energy, [f"M{u}" for u in range(n_units)], [None] * n_units


def test_parallel_chains_give_the_same_curve():
    f, e, m, r = machine()
    one = tradeoff(f, e, m, r)
    two = tradeoff(f, e, m, r, workers=2)
    assert [p.max_units for p in one] == [p.max_units for p in two]
    assert [p.status for p in two] == [p.status for p in one]
    np.testing.assert_allclose([p.energy_J for p in two], [p.energy_J for p in one], rtol=1e-6)


def test_gap_option_and_exact_points():
    f, e, m, r = machine()
    exact = tradeoff(f, e, m, r)
    k_mid = exact[len(exact) // 3].max_units
    loose = tradeoff(f, e, m, r, mip_rel_gap=0.05, exact_counts=[k_mid])
    for p, q in zip(loose, exact, strict=True):
        assert p.status in ("optimal", "closed_form")
        assert q.energy_J <= p.energy_J * (1 + 1e-9) <= q.energy_J * 1.05 + 1e-9
        if p.max_units == k_mid:
            assert p.energy_J == pytest.approx(q.energy_J, rel=1e-6)
    energies = [p.energy_J for p in loose]
    assert all(b <= a for a, b in itertools.pairwise(energies))


def test_workers_must_be_positive():
    f, e, m, r = machine()
    with pytest.raises(InputError, match="workers"):
        tradeoff(f, e, m, r, workers=0)


def test_a_loose_gap_proven_by_the_bound_skips_highs():
    from mdsel.assign.milp.assign import Machine
    from mdsel.assign.milp.exact import DEFAULT_MIP_REL_GAP

    f, e, m, r = machine()
    exact = {p.max_units: p.energy_J for p in tradeoff(f, e, m, r)}
    mach = Machine(f, e, m, r, count="units", weights=None, allow_uncovered=False,
                   presolve=True, where="test")  # fmt: skip
    s1, k_min = mach.min_count(None, False)
    proved = 0
    for K in range(k_min, k_min + 6):
        for gap in (0.05, DEFAULT_MIP_REL_GAP):
            out = mach.min_energy(K, s1.open_groups, None, gap, False)
            res = mach.energy_result(out, [out.solve.status])
            assert out.solve.status == "optimal"
            assert exact[K] <= res.energy_J * (1 + 1e-9) <= exact[K] * (1 + gap) + 1e-9
            if out.stats.get("proved_by_bound"):
                assert gap > DEFAULT_MIP_REL_GAP  # the exact solves always run HiGHS
                assert out.stats["milp_variables"] == 0 and res.mip_gap <= gap
                proved += 1
    assert proved > 0
