"""Exact solves with HiGHS through cvxpy: the count stage (set cover) and the reduced
energy-stage MILP, with HiGHS's own output kept off stdout unless ``verbose``."""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import scipy.sparse as sp

from mdsel.assign.milp.parts import MOTOR, REDUCER, Structure

if TYPE_CHECKING:  # cvxpy (0.6-0.9 s to import) is loaded when a MILP is built
    import cvxpy as cp

#: HiGHS's default stopping gap is 1e-4; machine energies are compared closer than that.
DEFAULT_MIP_REL_GAP = 1e-7


@dataclass
class Solve:
    status: str
    open_groups: np.ndarray | None  # bool (G,), None if no solution
    gap: float | None = None  # absolute primal-dual gap, in objective units
    n_variables: int = 0
    seconds: float = 0.0


def highs_start(problem: cp.Problem, start) -> bool:
    """Hand HiGHS a feasible start (an incumbent) through cvxpy's warm-start cache.

    cvxpy passes HiGHS the previous solution of the same problem when ``warm_start=True``;
    here the "previous solution" is ours, laid out in cvxpy's column order. This uses cvxpy
    internals (``_solver_cache``, the stuffing's ``var_offsets``); if they are not there, the
    start is skipped (slower, never wrong)."""
    import cvxpy as cp

    try:
        import highspy

        _, _, inverse = problem.get_problem_data(cp.HIGHS)
        inv = next(i for i in inverse if hasattr(i, "var_offsets") and hasattr(i, "x_length"))
        col = np.zeros(inv.x_length)
        for var, val in start:
            if var is not None and val is not None:
                off = inv.var_offsets[var.id]
                col[off : off + var.size] = val
        sol = highspy.HighsSolution()
        sol.col_value = col.tolist()
        sol.value_valid = True
        problem._solver_cache[cp.HIGHS] = (
            None,
            None,
            {"model_status": "kOptimal", "solution": sol},
        )
        return True
    except Exception:  # cvxpy internals moved: run without the start
        return False


_banner_consumed = False


def quiet_highs_banner() -> None:
    """Keep HiGHS's once-per-process banner off stdout.

    cvxpy passes ``log_to_console=verbose`` to HiGHS, but HiGHS prints its banner ("Running
    HiGHS ...") when a solver instance first registers its callbacks, before any option can
    be set. An instance set up here with ``log_to_console`` off first marks the banner as
    written without printing it; the solves' own logs still follow ``verbose``. Should
    highspy's core class move, nothing is done (tests/assign/milp/test_exact.py then fails).
    """
    global _banner_consumed
    if _banner_consumed:
        return
    _banner_consumed = True
    try:
        from highspy import _core

        h = _core._Highs()
        h.setOptionValue("log_to_console", False)
        h.setCallback(lambda *args: None, None)
    except Exception:  # highspy internals moved: the banner may show (the test says so)
        pass


def run_highs(problem: cp.Problem, y, n_groups, opts, verbose, start=None) -> Solve:
    """Solve ``problem`` with HiGHS (``opts``: HiGHS options, ``start``: an incumbent);
    the stocked parts are read from the boolean ``y`` (None: no part variable)."""
    import cvxpy as cp

    t0 = time.perf_counter()
    if not verbose:
        quiet_highs_banner()
    warm = start is not None and highs_start(problem, start)
    with warnings.catch_warnings():
        # cvxpy warns "Solution may be inaccurate" on user_limit: the status says it
        warnings.simplefilter("ignore")
        try:
            problem.solve(solver=cp.HIGHS, verbose=verbose, warm_start=warm, **opts)
        except cp.error.SolverError as exc:
            return Solve(f"solver_error: {exc}", None)
        except ValueError as exc:  # cvxpy unpacking an empty HiGHS solution
            return Solve(f"no_solution: {exc}", None)
    status = str(problem.status)
    info = getattr(problem.solver_stats, "extra_stats", None)
    n_var = sum(v.size for v in problem.variables())
    has_sol = status in cp.settings.SOLUTION_PRESENT and (
        info is None or int(getattr(info, "primal_solution_status", 2)) == 2
    )
    if has_sol and y is not None and y.value is None:
        has_sol = False
    if not has_sol:
        return Solve(status, None, None, n_var, time.perf_counter() - t0)
    open_g = y.value > 0.5 if y is not None else np.zeros(n_groups, bool)
    gap = None
    if info is not None:
        bound = float(info.mip_dual_bound)
        gap = (
            max(float(info.objective_function_value) - bound, 0.0)
            if np.isfinite(bound)
            else float("inf")
        )
    return Solve(status, open_g, gap, n_var, time.perf_counter() - t0)


def highs_options(deadline, rel_gap, abs_gap) -> dict:
    o = {"mip_rel_gap": rel_gap, "mip_abs_gap": abs_gap}
    if deadline is not None:
        o["time_limit"] = float(max(deadline - time.perf_counter(), 1e-3))
    return o


def cap_constraints(y, group_kind, caps: dict):
    """``caps``: {"total": K, MOTOR: K_m, REDUCER: K_r}, each optional."""
    import cvxpy as cp

    cons = []
    if caps.get("total") is not None:
        cons.append(cp.sum(y) <= caps["total"])
    for kind in (MOTOR, REDUCER):
        if caps.get(kind) is not None:
            mask = (group_kind == kind).astype(float)
            if mask.any():
                cons.append(mask @ y <= caps[kind])
    return cons


def min_parts(st: Structure, caps: dict, objective: np.ndarray, deadline, verbose) -> Solve:
    """Count stage: least ``objective @ y`` with every row covered (set-cover MILP, module
    docstring). Rows that a column needing no part covers are covered for free."""
    import cvxpy as cp

    G = st.n_groups
    fin = np.isfinite(st.cost)
    pr, pc = np.nonzero(fin)
    q, p1 = st.p2[pc], st.p1[pc]
    key = pr * (G + 1) + (q + 1)
    uniq, k_of = np.unique(key, return_inverse=True)
    k_row = uniq // (G + 1)
    k_q = uniq % (G + 1) - 1
    p1_free = np.zeros(len(uniq), bool)
    p1_free[k_of[p1 < 0]] = True
    free_rows = np.unique(k_row[p1_free & (k_q < 0)])
    keep_k = ~np.isin(k_row, free_rows)
    if not keep_k.any() or G == 0:
        return Solve("optimal", np.zeros(G, bool), 0.0)
    new_k = np.cumsum(keep_k) - 1
    n_k = int(keep_k.sum())
    rows_left, r_of = np.unique(k_row[keep_k], return_inverse=True)
    v = cp.Variable(n_k, nonneg=True, name="v")
    y = cp.Variable(G, boolean=True, name="y")
    cons = [
        sp.csr_matrix((np.ones(n_k), (r_of, np.arange(n_k))), shape=(len(rows_left), n_k)) @ v == 1
    ]
    kq = np.flatnonzero(keep_k & (k_q >= 0))
    if len(kq):
        cons.append(v[new_k[kq]] <= y[k_q[kq]])
    # v_k <= Σ y_p1 over the distinct first parts of key k (keys with a part-free column: none)
    sel = keep_k[k_of] & ~p1_free[k_of]
    if sel.any():
        kk = new_k[k_of[sel]]
        pairs = np.unique(np.c_[kk, p1[sel]], axis=0)
        ks = np.unique(pairs[:, 0])
        kpos = np.searchsorted(ks, pairs[:, 0])
        M = sp.csr_matrix((np.ones(len(pairs)), (kpos, pairs[:, 1])), shape=(len(ks), G))
        cons.append(v[ks] <= M @ y)
    cons += cap_constraints(y, st.group_kind, caps)
    prob = cp.Problem(cp.Minimize(np.asarray(objective, float) @ y), cons)
    return run_highs(prob, y, G, highs_options(deadline, 1e-9, 0.5), verbose)


def solve_energy_milp(
    st: Structure,
    D: np.ndarray,
    keep_pair: np.ndarray,
    caps: dict,
    best_ub: np.ndarray,
    open_ub: np.ndarray,
    UB: float,
    deadline: float | None,
    mip_rel_gap: float,
    verbose: bool,
    linking: str = "per_axis",
) -> tuple[Solve, np.ndarray]:
    """The energy-stage MILP over the kept pairs (module docstring of :mod:`..milp`), started
    from the local-search solution (``best_ub``, ``open_ub``; value ``UB`` in units of ``D``).

    Parts no kept pair touches are dropped. Returns the solve (its gap in units of ``D``)
    and the indices of the parts it decided (``Solve.open_groups`` is over those)."""
    import cvxpy as cp

    n = D.shape[0]
    pr, pc = np.nonzero(keep_pair)
    used = np.unique(np.r_[st.p1[pc], st.p2[pc]])
    used = used[used >= 0]
    gmap = np.full(st.n_groups + 1, -1)
    gmap[used] = np.arange(len(used))
    x = cp.Variable(len(pr), nonneg=True, name="x")
    cons = [
        sp.csr_matrix((np.ones(len(pr)), (pr, np.arange(len(pr)))), shape=(n, len(pr))) @ x == 1
    ]
    y = None
    if len(used):
        y = cp.Variable(len(used), boolean=True, name="y")
        ent_p = np.r_[np.arange(len(pr)), np.arange(len(pr))]
        ent_g = np.r_[gmap[st.p1[pc]], gmap[st.p2[pc]]]
        ok = ent_g >= 0
        ent_p, ent_g = ent_p[ok], ent_g[ok]
        # Σ_{p ∈ row r, p uses g} x_p <= y_g, one row per (r, g) that occurs
        key = pr[ent_p] * len(used) + ent_g
        uniq, k_of = np.unique(key, return_inverse=True)
        if linking == "aggregated":
            Lg = sp.csr_matrix((np.ones(len(ent_p)), (ent_g, ent_p)), shape=(len(used), len(pr)))
            cons.append(
                Lg @ x <= cp.multiply(np.bincount(uniq % len(used), minlength=len(used)), y)
            )
        else:
            Lnk = sp.csr_matrix((np.ones(len(key)), (k_of, ent_p)), shape=(len(uniq), len(pr)))
            cons.append(Lnk @ x <= y[uniq % len(used)])
        cons += cap_constraints(y, st.group_kind[used], caps)
    # HiGHS treats objective changes below ~1e-6 as noise and its relative gap is taken
    # against max(1, |objective|): the objective is rescaled so that the heuristic's excess
    # reads 1000, and the stopping rule is the absolute gap mip_rel_gap × total energy.
    f = 1000.0 / UB if UB > 0 else 1.0
    prob = cp.Problem(cp.Minimize((f * D[pr, pc]) @ x), cons)
    x0 = (pc == best_ub[pr]).astype(float)
    y0 = open_ub[used].astype(float) if len(used) else None
    opts = highs_options(deadline, 0.0, mip_rel_gap * f)
    s = run_highs(prob, y, len(used), opts, verbose, start=[(x, x0), (y, y0)])
    if s.gap is not None:
        s.gap /= f
    return s, used
