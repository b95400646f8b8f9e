"""The sort-based dominance presolve against the quadratic all-pairs check it replaced."""

from __future__ import annotations

import numpy as np
import pytest

from mdsel.assign.milp.presolve import dominated_columns


def quadratic_dominated_columns(e_col, cost, block=512, probe=16):
    """The previous presolve, an independent implementation kept as the reference: every
    column is checked against every column before it in the same fixed order (feasible
    sets as bit rows, all pairs a block at a time), O(U²)."""
    n_col = e_col.shape[1]
    finite = np.isfinite(e_col)
    n_feas = finite.sum(axis=0)
    e_sum = np.where(finite, e_col, 0.0).sum(axis=0)
    order = np.lexsort((np.arange(n_col), e_sum, cost, -n_feas))
    E = np.where(finite, e_col, np.inf)[:, order]
    F = finite[:, order]
    cs = cost[order]
    packed = np.packbits(F, axis=0)
    packed = np.concatenate([packed, np.zeros(((-packed.shape[0]) % 8, n_col), np.uint8)])
    bits = np.ascontiguousarray(packed.T).view(np.uint64)
    not_bits = ~bits
    dominated = np.zeros(n_col, dtype=bool)
    for v0 in range(0, n_col, block):
        v1 = min(v0 + block, n_col)
        viol = np.zeros((v1, v1 - v0), dtype=bool)
        for w in range(bits.shape[1]):
            viol |= (not_bits[:v1, w][:, None] & bits[v0:v1, w][None, :]) != 0
        cand = ~viol
        cand &= np.arange(v1)[:, None] < np.arange(v0, v1)[None, :]
        cand &= cs[:v1, None] <= cs[v0:v1][None, :]
        for j in np.flatnonzero(cand.any(axis=0)):
            v = v0 + j
            us = np.flatnonzero(cand[:, j])
            rows = np.flatnonzero(F[:, v])
            ev = E[rows, v]
            for k in range(0, len(rows), probe):
                rk = rows[k : k + probe]
                us = us[(E[rk[:, None], us[None, :]] <= ev[k : k + probe, None]).all(axis=0)]
                if len(us) == 0:
                    break
            dominated[v] = len(us) > 0
    out = np.zeros(n_col, dtype=bool)
    out[order] = dominated
    return out


def random_columns(rng):
    """Axes × columns with ties, exact copies, columns feasible nowhere, 0/1 part costs."""
    n_axes, n_col = int(rng.integers(1, 14)), int(rng.integers(1, 300))
    if rng.random() < 0.5:
        E = rng.integers(1, 5, (n_axes, n_col)).astype(float)  # many ties
    else:
        E = np.round(rng.uniform(1, 10, (n_axes, n_col)), 2)
    E[rng.random((n_axes, n_col)) > rng.uniform(0.2, 0.9)] = np.inf
    E[:, rng.integers(n_col, size=n_col // 10)] = np.inf  # some columns feasible nowhere
    copies = rng.integers(n_col, size=(n_col // 8, 2))
    E[:, copies[:, 0]] = E[:, copies[:, 1]]
    cost = (rng.random(n_col) < rng.uniform(0.5, 1.0)).astype(float)
    return E, cost


@pytest.mark.parametrize("seed", range(40))
def test_same_columns_as_the_quadratic_check(seed):
    E, cost = random_columns(np.random.default_rng(seed))
    np.testing.assert_array_equal(dominated_columns(E, cost), quadratic_dominated_columns(E, cost))


def test_catalog_like_machine():
    """Units of motors × ratios, energies with the monotone structure of real catalogs."""
    rng = np.random.default_rng(3)
    demand = np.exp(rng.uniform(0, 4, 40))
    size = np.exp(rng.uniform(0, 4, 300))
    E = demand[:, None] * (1 + 0.2 * size[None, :] / demand[:, None])
    E *= 1 + 0.02 * rng.random(E.shape)
    E[demand[:, None] > 3 * size[None, :]] = np.inf
    cost = np.ones(E.shape[1])
    dom = dominated_columns(E, cost)
    np.testing.assert_array_equal(dom, quadratic_dominated_columns(E, cost))
    assert 0 < dom.sum() < len(dom)


def test_hand_example():
    inf = np.inf
    E = np.array(
        [
            [1.0, 2.0, 1.0, inf, 1.0],
            [2.0, 2.0, 2.0, 1.0, inf],
        ]
    )
    cost = np.array([1.0, 1.0, 1.0, 1.0, 0.0])
    # 1 is dominated by 0; 2 is a copy of 0 (the later index goes); 3 and 4 are not
    # dominated (4 needs no part, 3 is cheapest on axis 1)
    assert dominated_columns(E, cost).tolist() == [False, True, True, False, False]
