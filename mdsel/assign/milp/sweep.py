"""The trade-off curve "at most K distinct parts → least machine energy"."""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed

import numpy as np

from mdsel.assign.milp.assign import Machine, deadline_of, free_solution
from mdsel.assign.milp.exact import DEFAULT_MIP_REL_GAP
from mdsel.assign.milp.parts import Count, check_cap
from mdsel.assign.milp.results import AssignmentResult, SweepPoint
from mdsel.exceptions import InputError


def tradeoff(
    feasible,
    energy,
    unit_motor: Sequence[str],
    unit_reducer: Sequence[str | None],
    *,
    count: Count = "units",
    counts: Iterable[int] | None = None,
    weights=None,
    time_limit_s: float | None = None,
    allow_uncovered: bool = False,
    mip_rel_gap: float = DEFAULT_MIP_REL_GAP,
    exact_counts: Iterable[int] = (),
    workers: int = 1,
    presolve: bool = True,
    verbose: bool = False,
    progress: Callable[[int, int], object] | None = None,
) -> list[SweepPoint]:
    """The curve "at most K distinct parts → least machine energy".

    ``counts`` are the caps K to evaluate (default: K_min … max(A, K_free), where K_min is the
    fewest parts possible and K_free the fewest with which every axis takes its own best
    unit). Points with K >= K_free are known in closed form (Σ_a min_u w_a E[a, u]) and cost
    no solve; those below K_min are returned with status ``"infeasible"`` and NaN energy. The
    others are solved in increasing K, each started from the solution of the K before it in
    its chain (and its Lagrange multipliers). A point never gets worse than a smaller K's
    (whose solution is feasible for the larger K): the curve is non-increasing by
    construction.

    Parameters
    ----------
    mip_rel_gap : float
        Stopping gap of every K's energy stage, relative to the machine energy. ``1e-3``
        makes a 200-axis sweep several times faster, with energies within the gap of the
        optimum (measured error in docs/performance.md); each point keeps its status and gap.
    exact_counts : iterable of int
        Caps K solved with the default gap (1e-7) whatever ``mip_rel_gap`` says: the points
        where the exact optimum matters.
    workers : int
        Processes that solve the K values (K is dealt round-robin, so each chain still starts
        from a nearby solution); 1 solves in this process. The processes are spawned: a
        script that asks for more than one needs the ``if __name__ == "__main__":`` guard.
    progress : callable, optional
        ``progress(done, total)``, called after each K (with ``workers > 1``: after each
        chain).

    Other parameters as in :func:`fewest_units`; ``time_limit_s`` bounds the whole sweep.
    """
    if isinstance(workers, bool) or int(workers) != workers or workers < 1:
        raise InputError(f"workers must be a positive integer, got {workers!r}")
    deadline = deadline_of(time_limit_s)
    m = Machine(
        feasible,
        energy,
        unit_motor,
        unit_reducer,
        count=count,
        weights=weights,
        allow_uncovered=allow_uncovered,
        presolve=presolve,
        where="tradeoff",
    )
    n_cov = len(m.rows)
    if n_cov == 0:
        return []
    s1, k_min = m.min_count(deadline, verbose)
    free = free_solution(m, deadline, verbose)
    k_free = free.count
    if counts is None:
        ks = list(range(k_min, max(n_cov, k_free) + 1))
    else:
        ks = sorted({int(check_cap(k, "counts")) for k in counts})
    exact = {int(check_cap(k, "exact_counts")) for k in exact_counts}
    gaps = {K: (min(mip_rel_gap, DEFAULT_MIP_REL_GAP) if K in exact else mip_rel_gap) for K in ks}
    to_solve = [K for K in ks if k_min <= K < k_free]
    solved = _solve_all(m, to_solve, s1.open_groups, deadline, gaps, verbose, workers, progress)
    points: list[SweepPoint] = []
    prev: SweepPoint | None = None
    for K in ks:
        if K < k_min:
            points.append(SweepPoint(K, float("nan"), [], "infeasible"))
            continue
        pt = solved[K] if K < k_free else _point(K, free, free.solver_status[-1])
        if prev is not None and pt.energy_J > prev.energy_J:
            # the smaller K's solution is feasible for K: keep it (a stopped solve, or one
            # within its gap of the optimum)
            pt = SweepPoint(
                K, prev.energy_J, prev.units, pt.status, prev.count, prev.assignment, pt.mip_gap
            )
        points.append(pt)
        prev = pt
    return points


def _point(K: int, r: AssignmentResult, status: str) -> SweepPoint:
    return SweepPoint(K, r.energy_J, r.units, status, r.count, r.assignment, r.mip_gap)


def _solve_chain(
    m: Machine, ks: list[int], start: np.ndarray, deadline, gaps: dict, verbose: bool, progress
) -> dict[int, SweepPoint]:
    """Solve the caps ``ks`` in increasing order, each started from the one before."""
    out: dict[int, SweepPoint] = {}
    lam = None
    for K in ks:
        e = m.min_energy(K, start, deadline, gaps[K], verbose, lam)
        out[K] = _point(K, m.energy_result(e, [e.solve.status]), e.solve.status)
        start, lam = e.open_groups, e.lam
        if progress is not None:
            progress(K)
    return out


def _solve_all(m, ks, start, deadline, gaps, verbose, workers, progress):
    """Every cap of ``ks``: one chain here, or ``workers`` round-robin chains in processes.

    The processes are spawned, not forked: HiGHS's thread pool does not survive a fork (a
    forked child waits on it forever). The presolved machine is sent to them pickled."""
    total = len(ks)
    if workers == 1 or total < 2 * workers:
        done = iter(range(1, total + 1))
        tick = (lambda K: progress(next(done), total)) if progress is not None else None
        return _solve_chain(m, ks, start, deadline, gaps, verbose, tick)
    chains = [ks[i::workers] for i in range(workers)]
    solved: dict[int, SweepPoint] = {}
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
        futures = [
            pool.submit(_solve_chain, m, c, start, deadline, gaps, verbose, None) for c in chains
        ]
        for f in as_completed(futures):
            solved.update(f.result())
            if progress is not None:
                progress(len(solved), total)
    return solved
