"""The swap local search (mdsel/assign/milp/local_search.py): the O(n·G) move of an
exclusive structure against the one-pass-per-removal reference."""

from __future__ import annotations

import numpy as np
import pytest

from mdsel.assign.milp.assign import Machine
from mdsel.assign.milp.local_search import _best_move, _PartSets, local_search


def _instance(seed, n_axes=30, n_units=50):
    rng = np.random.default_rng(seed)
    demand = np.exp(rng.uniform(0, 3, n_axes))
    size = np.exp(rng.uniform(0, 3.2, n_units))
    feasible = (demand[:, None] <= size[None, :]) & (demand[:, None] * 4 >= size[None, :])
    feasible[np.arange(n_axes), np.argmin(np.abs(size[None, :] - demand[:, None]), axis=1)] = True
    energy = demand[:, None] * (1 + 0.1 * size[None, :] / demand[:, None])
    energy *= 1 + 0.05 * rng.random(energy.shape)
    names = [f"M{u}" for u in range(n_units)]
    m = Machine(feasible, energy, names, [None] * n_units, count="units", weights=None,
                allow_uncovered=False, presolve=True, where="t")  # fmt: skip
    st = m.st
    D = st.cost - st.cost.min(axis=1)[:, None]
    fin = np.isfinite(D)
    Dp = np.where(fin, D, (D.shape[0] + 1) * D[fin].max() + 1.0)
    return m, st, Dp


@pytest.mark.parametrize("seed", range(6))
def test_exclusive_moves_match_the_reference(seed):
    m, st, Dp = _instance(seed)
    ps = _PartSets(st, Dp)
    assert ps.exclusive
    M = ps.gain_matrix(np.zeros(st.n_groups, bool))
    rng = np.random.default_rng(seed)
    for K in (2, 4, 7):
        s1, _ = m.min_count(None, False)
        open_g = s1.open_groups.copy()
        extra = rng.choice(st.n_groups, size=3, replace=False)
        open_g[extra] = True
        for caps in ({"total": K + 3}, {"total": int(open_g.sum())}):
            fast = _best_move(ps, open_g, caps, M)
            slow = _best_move(ps, open_g, caps, None)  # one row-cost pass per removal
            assert fast == slow, (K, caps)


@pytest.mark.parametrize("seed", range(4))
def test_whole_searches_match_the_reference(seed, monkeypatch):
    import mdsel.assign.milp.local_search as ls

    m, st, Dp = _instance(seed)
    s1, _ = m.min_count(None, False)
    got = {K: local_search(st, Dp, {"total": K}, s1.open_groups) for K in (3, 5, 8)}
    reference = ls._best_move
    monkeypatch.setattr(ls, "_best_move", lambda ps, og, caps, M: reference(ps, og, caps, None))
    for K, g in got.items():
        ref = local_search(st, Dp, {"total": K}, s1.open_groups)
        assert np.array_equal(g, ref), K
