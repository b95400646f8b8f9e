"""Energy stage: least energy within caps on the parts (local search, Lagrangian fixing,
then the reduced MILP)."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from mdsel.assign.milp.bounds import Lagrangian
from mdsel.assign.milp.exact import DEFAULT_MIP_REL_GAP, Solve, solve_energy_milp
from mdsel.assign.milp.local_search import local_search
from mdsel.assign.milp.parts import Structure
from mdsel.exceptions import SolverError


@dataclass
class EnergyOut:
    solve: Solve  # the reduced MILP's solve (status, gap in J)
    open_groups: np.ndarray  # the best part set found (MILP or local search)
    lam: tuple | None  # Lagrange multipliers (λ, σ), to start the next K
    stats: dict


def min_energy(
    st: Structure,
    caps: dict,
    start: np.ndarray,
    deadline,
    mip_rel_gap,
    verbose,
    lam0=None,
    exact_fixing=True,
    linking="per_axis",
) -> EnergyOut:
    """Least energy with the parts within ``caps``; ``start`` is a feasible part set.

    ``exact_fixing=False`` hands HiGHS every pair and ``linking="aggregated"`` uses
    ``Σ_{p uses g} x_p <= n_g y_g`` (n_g: axes that part g can serve) instead of the per-axis
    rows: both only for the benchmark's comparisons."""
    t0 = time.perf_counter()
    n = st.cost.shape[0]
    row_min = st.cost.min(axis=1)
    total = float(np.abs(row_min).sum())
    scale = total if total > 0 else 1.0
    D = (st.cost - row_min[:, None]) / scale  # excess over each row's best, >= 0
    finite = np.isfinite(D)
    big = (n + 1) * (float(D[finite].max()) if finite.any() else 1.0) + 1.0
    Dp = np.where(finite, D, big)
    open_ub = local_search(st, Dp, caps, start)
    best_ub = st.best_columns(open_ub)
    if (best_ub < 0).any():  # the search only moves to better sets; start covers every row
        raise SolverError("internal: the local search lost coverage", "heuristic")
    UB = float(D[np.arange(n), best_ub].sum())
    stats = {"ub_heuristic": UB * scale, "heuristic_s": round(time.perf_counter() - t0, 4)}
    t1 = time.perf_counter()
    if exact_fixing:
        lam = D[np.arange(n), best_ub].copy() if lam0 is None else lam0[0].copy()
        sig = np.zeros((n, st.n_groups)) if lam0 is None else lam0[1].copy()
        lag = Lagrangian(D, st.p1, st.p2, st.group_kind, caps)
        budget = None if deadline is None else 0.3 * max(deadline - time.perf_counter(), 0)
        # a gap looser than the default: a bound that proves the heuristic's set within it
        # ends the K without HiGHS (the exact solves keep HiGHS's own certificate)
        loose = mip_rel_gap if mip_rel_gap > DEFAULT_MIP_REL_GAP else 0.0
        L, lam, sig, keep_pair = lag.run(
            UB, lam, sig, D.shape[1], time_budget_s=budget, stop_gap=loose
        )
        lam = (lam, sig)
        stats["lagrangian_iterations"] = lag.iterations
        if loose and UB - L <= loose:  # D is in units of `scale`: the MILP's own stopping rule
            stats.update(lower_bound=L * scale, fixing_s=round(time.perf_counter() - t1, 4),
                         milp_pairs=0, milp_columns=0, milp_s=0.0, milp_variables=0,
                         proved_by_bound=True)  # fmt: skip
            return EnergyOut(Solve("optimal", None, max(UB - L, 0.0) * scale), open_ub, lam,
                             stats)  # fmt: skip
    else:
        L, lam, keep_pair = -np.inf, None, finite.copy()
    keep_pair[np.arange(n), best_ub] = True  # the heuristic's solution always stays
    stats.update(
        lower_bound=L * scale,
        fixing_s=round(time.perf_counter() - t1, 4),
        milp_pairs=int(keep_pair.sum()),
        milp_columns=int(keep_pair.any(axis=0).sum()),
    )
    s, used = solve_energy_milp(
        st, D, keep_pair, caps, best_ub, open_ub, UB, deadline, mip_rel_gap, verbose, linking
    )
    stats["milp_s"] = round(s.seconds, 4)
    stats["milp_variables"] = s.n_variables
    open_g = open_ub
    if s.open_groups is not None:
        cand = np.zeros(st.n_groups, bool)
        cand[used[s.open_groups]] = True
        b = st.best_columns(cand)
        if (b >= 0).all() and D[np.arange(n), b].sum() <= UB:
            open_g = cand
    if s.gap is not None:
        s.gap *= scale  # → J
    return EnergyOut(s, open_g, lam, stats)
