"""Exact presolve: columns another column dominates, pairs a direct drive dominates."""

from __future__ import annotations

import time

import numpy as np

from mdsel.assign.milp.parts import Structure


def dominated_columns(e_col: np.ndarray, cost: np.ndarray) -> np.ndarray:
    """Columns that another column dominates, for counts with one part per column.

    Column ``u`` dominates column ``v`` when ``cost[u] <= cost[v]`` (parts it needs: 1, or 0
    for direct drive when counting reducers), ``F_v ⊆ F_u`` (feasible axes) and
    ``E[a, u] <= E[a, v]`` on every ``a ∈ F_v`` — with ``E = +inf`` off ``F``, simply
    ``E[:, u] <= E[:, v]`` on every axis. Dropping every dominated ``v`` is exact for the
    count stage, for the energy stage at any cap K, hence for the trade-off curve:

    * take any solution using ``v`` and move every axis assigned ``v`` to ``u``: each stays
      feasible (``F_v ⊆ F_u``) at no more energy (weights are >= 0); the count changes by
      ``cost[u] - cost[v] <= 0`` if ``u`` was unused, by ``-cost[v]`` if it was used — never
      up, since here each column is the only user of its part. So for every K the least
      energy with at most K parts is reached without ``v``, and so is the least count.
    * dominance is a preorder. ``v`` is dropped when a dominator ``u`` is placed before it
      in a fixed order (more feasible axes, fewer parts, lower energy sum, lower index: a
      dominator never comes later, the float sum being monotone); following dominators
      strictly moves forward in that order, so every dropped column has a kept dominator
      (transitivity), and of columns that are exact copies exactly one is kept.

    Sort-based search: per axis the columns are sorted by energy once (O(A U log U)). Every
    dominator of ``v`` is among the columns at most as costly as ``v`` on ``v``'s most
    selective axis (the one where fewest columns are): only those, and only the ones kept
    so far (enough, by transitivity), are checked — bit-packed feasible sets first, then
    the energies a few axes at a time. The work beyond the sort is the number of such
    candidates, small on catalog-like data (benchmarks/bench_milp.py); it is quadratic only
    in the worst case, as general dominance in A dimensions is. The result is the same set
    as checking every earlier column (tests/assign/milp/test_presolve.py).
    """
    n_axes, n_col = e_col.shape
    finite = np.isfinite(e_col)
    n_feas = finite.sum(axis=0)
    e_sum = np.where(finite, e_col, 0.0).sum(axis=0)
    order = np.lexsort((np.arange(n_col), e_sum, cost, -n_feas))
    E = np.where(finite, e_col, np.inf)
    by_energy = np.argsort(E, axis=1, kind="stable")  # (A, U): columns by energy, per axis
    sorted_e = np.take_along_axis(E, by_energy, axis=1)
    # rank[a, v] = #{u: E[a, u] <= E[a, v]}, n_col + 1 off F_v. E[a, u] <= E[a, v] exactly
    # when rank[a, u] <= rank[a, v] (a larger value counts itself): ranks stand in for energies
    rank = np.full((n_axes, n_col), n_col + 1, dtype=np.int32)
    for a in range(n_axes):
        rank[a, finite[a]] = np.searchsorted(sorted_e[a], E[a, finite[a]], side="right")
    best_axis = np.argmin(rank, axis=0)  # the most selective axis of each column
    n_cand = rank[best_axis, np.arange(n_col)]
    rank_T = np.ascontiguousarray(rank.T)  # (U, A): a column's ranks contiguous
    pos = np.empty(n_col, dtype=np.int64)
    pos[order] = np.arange(n_col)
    dominated = _first_candidates(rank_T, by_energy, best_axis, n_cand, pos, cost)
    kept = np.zeros(n_col, dtype=bool)  # decided and kept, i.e. placed before the current v
    cheapest_kept = np.inf  # a column feasible nowhere is dominated by any kept no-costlier one
    for v in order:
        if dominated[v]:
            continue
        if n_feas[v] == 0:
            dominated[v] = cheapest_kept <= cost[v]
        else:
            us = by_energy[best_axis[v], : n_cand[v]]
            us = us[kept[us]]
            dominated[v] = _dominated(rank, rank_T, us[cost[us] <= cost[v]], v)
        if not dominated[v]:
            kept[v] = True
            cheapest_kept = min(cheapest_kept, float(cost[v]))
    return dominated


def _first_candidates(rank_T, by_energy, best_axis, n_cand, pos, cost, first=8, block=2048):
    """Columns dominated by one of the ``first`` columns cheapest on their most selective
    axis that come before them in the order, all columns at once (a vectorised first pass
    that settles most dominated columns; the rest are decided one by one)."""
    n_col = len(pos)
    out = np.zeros(n_col, dtype=bool)
    k = min(first, n_col)
    cand = by_energy[best_axis, :k]  # (U, k)
    ok = (np.arange(k)[None, :] < n_cand[:, None]) & (pos[cand] < pos[:, None])
    ok &= cost[cand] <= cost[:, None]
    for v0 in range(0, n_col, block):
        v = np.arange(v0, min(v0 + block, n_col))
        le = (rank_T[cand[v]] <= rank_T[v][:, None, :]).all(axis=2)  # (b, k)
        out[v] = (le & ok[v]).any(axis=1)
    return out


def _dominated(rank, rank_T, us, v, first: int = 8, chunk: int = 64, n_sel: int = 8) -> bool:
    """Some candidate ``u`` in ``us`` has ``rank[:, u] <= rank[:, v]`` on every axis.

    A dominated column usually has many dominators, the cheapest on its most selective axis
    among them: the ``first`` candidates are checked on every axis first. Otherwise the rest
    are filtered on ``v``'s next most selective axes while many remain (few survive for a
    column that is kept) and checked ``chunk`` at a time."""
    rv = rank_T[v]
    if (rank_T[us[:first]] <= rv).all(axis=1).any():
        return True
    us = us[first:]
    if len(us) > chunk:
        n_sel = min(n_sel, len(rv) - 1)
        for a in np.argpartition(rv, n_sel)[: n_sel + 1]:  # the most selective, any order
            us = us[rank[a, us] <= rv[a]]
            if len(us) <= chunk:
                break
    for k in range(0, len(us), chunk):
        if (rank_T[us[k : k + chunk]] <= rv).all(axis=1).any():
            return True
    return False


def presolve(st: Structure) -> None:
    """Exact reductions of the columns and pairs of ``st``, in place (see module docstring)."""
    t0 = time.perf_counter()
    st.stats.update(columns=st.cost.shape[1], feasible_pairs=int(np.isfinite(st.cost).sum()))
    empty = ~np.isfinite(st.cost).any(axis=0)
    if st.exclusive:
        dom = dominated_columns(st.cost, (st.p1 >= 0).astype(float))
        st.stats["columns_dominated"] = int((dom & ~empty).sum())
        st.drop_columns(dom | empty)
        # the count stage reads only feasibility: a column whose feasible axes another column
        # at most as costly covers is not needed there (same exchange argument, energies
        # ignored); the energy stage keeps it
        cover = np.where(np.isfinite(st.cost), 0.0, np.inf)
        st.count_columns = ~dominated_columns(cover, (st.p1 >= 0).astype(float))
        st.stats["count_columns"] = int(st.count_columns.sum())
    else:
        # pair (a, (m, r)) is dominated by (a, (m, direct drive)) when that is feasible at no
        # more energy: it needs a subset of the parts, so moving the axis there adds neither
        # a part nor energy, for every cap (exact). Ties go to the direct drive.
        direct = {
            int(m): c for c, (m, r) in enumerate(zip(st.p1, st.p2, strict=True)) if r < 0 and m >= 0
        }
        n_pairs = 0
        for c in np.flatnonzero(st.p2 >= 0):
            d = direct.get(int(st.p1[c]))
            if d is not None:
                hit = st.cost[:, d] <= st.cost[:, c]
                n_pairs += int((hit & np.isfinite(st.cost[:, c])).sum())
                st.cost[hit, c] = np.inf
        st.stats["pairs_dominated"] = n_pairs
        st.drop_columns(empty | ~np.isfinite(st.cost).any(axis=0))
    st.stats.update(
        columns_kept=st.cost.shape[1],
        pairs_kept=int(np.isfinite(st.cost).sum()),
        presolve_s=round(time.perf_counter() - t0, 4),
    )
