"""Machine level: the fewest distinct units that cover every axis, and what each extra unit buys.

Inputs are matrices over axes ``a = 0..A-1`` and candidate units ``u = 0..U-1`` (a unit is
one motor–reducer pair; direct drive is a unit whose reducer is ``None``):

* ``feasible[a, u]`` — unit ``u`` satisfies every constraint of axis ``a`` (Eq. 25–26);
* ``energy[a, u]`` — its energy per cycle [J] (Eq. 27; read only where feasible);
* ``unit_motor[u]``, ``unit_reducer[u]`` — part names, used to count motors and reducers.

The paper selects one *common* unit for all axes (Eq. 32); here the number of distinct parts
is the decision. What is counted (``count``):

``"units"``      distinct units (unit indices)
``"motors"``     distinct motor names
``"reducers"``   distinct reducer names; direct drive needs no reducer and counts nothing
``"parts"``      motors + reducers (direct drive adds its motor only)

The MILP (cvxpy, solved by HiGHS) has a continuous ``x_p ∈ [0, 1]`` for every feasible
(axis, candidate) pair ``p`` only, and a binary ``y_g`` for every counted part ``g``:

    Σ_{p ∈ axis a} x_p = 1                           every axis gets one unit
    Σ_{p ∈ axis a, p uses g} x_p ≤ y_g               (per axis and part: the strong linking)
    Σ_g y_g ≤ K                                      the cap, a cvxpy Parameter

``x`` need not be integer: once ``y`` is binary, what remains is, per axis, "pick the cheapest
candidate whose parts are all stocked", an LP whose vertices are integral. The assignment is
therefore read from ``y`` in closed form (each axis its cheapest open candidate), never from a
possibly fractional ``x``; HiGHS branches on ``y`` only.

Lexicographic order (``fewest_units`` without a cap): solve 1 minimises Σ y; solve 2, on the
same compiled problem with ``K`` set to that minimum and warm-started from solve 1, minimises
the (weighted) energy. With a cap ``max_units=K`` the answer is the least energy among
assignments with *at most* ``K`` distinct parts (not necessarily the fewest).

Energy optimality: HiGHS stops at a relative gap ``mip_rel_gap`` (default 1e-7) measured
against the total machine energy Σ_a |min_u E[a, u]|; every result keeps its status and gap.
"""

from __future__ import annotations

import difflib
import time
import warnings
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Literal

import cvxpy as cp
import numpy as np
import scipy.sparse as sp

from mdsel.exceptions import InfeasibleError, InputError, SolverError

Count = Literal["units", "motors", "reducers", "parts"]
COUNTS: tuple[str, ...] = ("units", "motors", "reducers", "parts")

#: HiGHS's default stopping gap is 1e-4; machine energies are compared closer than that.
DEFAULT_MIP_REL_GAP = 1e-7


# ---------------------------------------------------------------------------------------------
# Results
# ---------------------------------------------------------------------------------------------


@dataclass
class AssignmentResult:
    """One unit per axis, with the evidence of how it was found.

    Attributes
    ----------
    count : int
        Distinct parts the assignment uses, counted as asked (``count_kind``).
    units : list of int
        Distinct unit indices used, ascending.
    assignment : list of int
        Unit index per axis; ``-1`` for an axis left uncovered (``allow_uncovered``).
    energy_J : float
        Total weighted energy Σ_a w_a E[a, u_a] [J] (w = 1 without weights).
    solver_status : list of str
        cvxpy/HiGHS status of every solve, in order (``"count: optimal"``,
        ``"energy: optimal"``; ``"closed_form"`` where no solve was needed).
    optimal : bool
        Every solve returned ``optimal`` (within ``mip_rel_gap``).
    mip_gap : float or None
        Gap of the last solve, relative to the total energy (energy stage) or to the count.
    n_variables : int
        Scalar variables in the MILP after presolve (x pairs + y parts).
    count_kind : str
        What ``count`` counts: ``"units"``, ``"motors"``, ``"reducers"`` or ``"parts"``.
    uncovered : list of int
        Axes with no feasible unit (only with ``allow_uncovered=True``).
    axis_energy_J : list of float
        Unweighted energy per axis [J] (NaN where uncovered).
    motors, reducers : list
        Distinct motor / reducer names used (direct drive contributes no reducer).
    presolve : dict
        Sizes before and after the exact presolve (candidates, columns, pairs, time).
    """

    count: int
    units: list[int]
    assignment: list[int]
    energy_J: float
    solver_status: list[str]
    optimal: bool
    mip_gap: float | None
    n_variables: int
    count_kind: str = "units"
    uncovered: list[int] = field(default_factory=list)
    axis_energy_J: list[float] = field(default_factory=list)
    motors: list[str] = field(default_factory=list)
    reducers: list[str] = field(default_factory=list)
    presolve: dict = field(default_factory=dict)


@dataclass
class TradeoffPoint:
    """Least machine energy with at most ``max_units`` distinct parts.

    ``units`` and ``assignment`` realise it (``count`` distinct, ``count <= max_units``);
    ``status`` is ``"optimal"``, ``"closed_form"`` (K large enough for every axis to take its
    own best unit), ``"infeasible"`` (K below the minimum; energy NaN) or the solver's status.
    """

    max_units: int
    energy_J: float
    units: list[int]
    status: str
    count: int = 0
    assignment: list[int] = field(default_factory=list)
    mip_gap: float | None = None


# ---------------------------------------------------------------------------------------------
# Input checks
# ---------------------------------------------------------------------------------------------


def _check_matrices(feasible, energy, unit_motor, unit_reducer, weights, where="fewest_units"):
    feasible = np.asarray(feasible)
    if feasible.ndim != 2:
        raise InputError(f"feasible must be a 2-D axes × units matrix, got {feasible.ndim}-D",
                         where)
    if feasible.dtype != bool:
        if not np.isin(feasible, (0, 1)).all():
            raise InputError("feasible must be boolean (or 0/1)", where)
        feasible = feasible.astype(bool)
    energy = np.asarray(energy, dtype=float)
    if energy.shape != feasible.shape:
        raise InputError(f"energy has shape {energy.shape}, feasible {feasible.shape}", where)
    n_axes, n_units = feasible.shape
    bad = feasible & ~np.isfinite(energy)
    if bad.any():
        a, u = np.argwhere(bad)[0]
        raise InputError(f"energy[{a}, {u}] = {energy[a, u]} is not finite on a feasible pair",
                         where)
    unit_motor = list(unit_motor)
    unit_reducer = list(unit_reducer)
    if len(unit_motor) != n_units or len(unit_reducer) != n_units:
        raise InputError(f"unit_motor ({len(unit_motor)}) and unit_reducer "
                         f"({len(unit_reducer)}) must name all {n_units} units", where)
    if any(m is None for m in unit_motor):
        raise InputError("every unit needs a motor name (unit_motor has None)", where)
    if weights is None:
        weights = np.ones(n_axes)
    else:
        weights = np.asarray(weights, dtype=float)
        if weights.shape != (n_axes,):
            raise InputError(f"weights must have one value per axis ({n_axes}), "
                             f"got shape {weights.shape}", where)
        if not (np.isfinite(weights).all() and (weights >= 0).all()):
            raise InputError("weights must be finite and >= 0", where)
    return feasible, energy, unit_motor, unit_reducer, weights


def _check_count(count: str) -> str:
    if count not in COUNTS:
        close = difflib.get_close_matches(str(count), COUNTS, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise InputError(f"count={count!r} is not one of {', '.join(COUNTS)}{hint}")
    return count


# ---------------------------------------------------------------------------------------------
# Presolve: columns, groups, exact dominance
# ---------------------------------------------------------------------------------------------


def _collapse(feasible, energy, keys: Sequence):
    """Merge the units that share a key: per axis keep the cheapest feasible one.

    Exact for any count whose parts are a function of the key: two units with the same key use
    the same parts, so an axis assigned one of them may always take the cheaper (ties: the
    lower unit index). Returns ``(key_list, E, unit)`` with ``E[a, c] = +inf`` where no unit of
    key ``c`` is feasible on axis ``a`` and ``unit[a, c]`` the unit realising it (-1 if none).
    """
    n_axes, n_units = feasible.shape
    key_list: list = []
    index: dict = {}
    col_of_unit = np.empty(n_units, dtype=np.int64)
    for u, k in enumerate(keys):
        if k not in index:
            index[k] = len(key_list)
            key_list.append(k)
        col_of_unit[u] = index[k]
    e_hat = np.where(feasible, energy, np.inf)
    if len(key_list) == n_units:  # nothing shared: keep the unit order
        order = np.argsort(col_of_unit, kind="stable")
        unit = np.broadcast_to(order, (n_axes, n_units)).copy()
        unit[~np.isfinite(e_hat[:, order])] = -1
        return key_list, e_hat[:, order], unit
    order = np.argsort(col_of_unit, kind="stable")  # units by column, index order kept
    starts = np.flatnonzero(np.r_[True, np.diff(col_of_unit[order]) != 0])
    e_sorted = e_hat[:, order]
    e_col = np.minimum.reduceat(e_sorted, starts, axis=1)
    unit = np.full((n_axes, len(key_list)), -1, dtype=np.int64)
    ends = np.r_[starts[1:], n_units]
    for c, (s, t) in enumerate(zip(starts, ends, strict=True)):
        block = e_sorted[:, s:t]
        first = np.argmin(block, axis=1)  # first minimum = lowest unit index among ties
        unit[:, c] = np.where(np.isfinite(e_col[:, c]), order[s + first], -1)
    return key_list, e_col, unit


def _dominated_columns(e_col: np.ndarray, cost: np.ndarray, block: int = 512) -> np.ndarray:
    """Columns that some other column dominates, for counts where each column is its own part.

    Column ``u`` dominates column ``v`` when ``cost[u] <= cost[v]``, ``F_v ⊆ F_u`` and
    ``E[a, u] <= E[a, v]`` on every ``a ∈ F_v`` (``E = +inf`` off ``F``, so the energy test
    contains the subset test). Proof that dropping every dominated ``v`` is exact, for the
    count stage, the energy stage at any cap K, and so for the trade-off curve:

    * take any solution using ``v`` and move every axis assigned ``v`` to ``u``: each stays
      feasible (``F_v ⊆ F_u``) at no more energy (weights are >= 0); the count changes by
      ``-cost[v] + cost[u]`` if ``u`` was unused, by ``-cost[v]`` if it was used — never up,
      since each column is the only member of its part. So for every K the least energy with
      at most K parts is reached without ``v``, and so is the least count.
    * dominance is a preorder (reflexive, transitive). We drop ``v`` only for a dominator
      ``u`` earlier in a fixed order (position ``pos``); following dominators strictly
      decreases ``pos``, so every dropped column has a kept dominator (transitivity), and
      columns that are exact copies of each other keep exactly one.
    """
    n_axes, n_col = e_col.shape
    finite = np.isfinite(e_col)
    n_feas = finite.sum(axis=0)
    e_sum = np.where(finite, e_col, 0.0).sum(axis=0)
    # order: more axes first, then cheaper part, then lower energy sum, then index — a
    # dominator (F ⊇, cost <=, E <=) never comes after what it dominates, except through
    # float ties in e_sum, which only cost a missed (safe) reduction.
    pos_order = np.lexsort((np.arange(n_col), e_sum, cost, -n_feas))
    pos = np.empty(n_col, dtype=np.int64)
    pos[pos_order] = np.arange(n_col)
    f32 = finite.astype(np.float32)
    e0 = np.where(finite, e_col, 0.0)
    dominated = np.zeros(n_col, dtype=bool)
    for v0 in range(0, n_col, block):
        vs = np.arange(v0, min(v0 + block, n_col))
        # necessary: F_v ⊆ F_u  (|F_u ∩ F_v| = |F_v|; counts are small exact integers in f32)
        inter = f32.T @ f32[:, vs]                               # (n_col, block)
        cand = inter >= n_feas[vs][None, :] - 0.5
        # necessary: Σ_{F_v} E_u <= Σ_{F_v} E_v (tolerance only lets more through)
        sums = e0.T @ f32[:, vs].astype(float)                   # Σ_{a ∈ F_v} E[a, u]
        tol = 1e-9 * (np.abs(e0).T @ f32[:, vs].astype(float)) + 1e-300
        cand &= sums <= sums[vs, np.arange(len(vs))][None, :] + tol
        cand &= cost[:, None] <= cost[vs][None, :]
        cand &= pos[:, None] < pos[vs][None, :]
        for j in np.flatnonzero(cand.any(axis=0)):
            v = vs[j]
            us = np.flatnonzero(cand[:, j])
            rows = finite[:, v]
            ok = (e_col[np.ix_(rows, us)] <= e_col[rows, v][:, None]).all(axis=0)
            if ok.any():
                dominated[v] = True
    return dominated


@dataclass
class _Reduced:
    """The presolved problem: pairs (axis row, column) and the parts each column uses."""

    rows: np.ndarray            # covered axes, in order (row r is axis rows[r])
    pair_row: np.ndarray        # (P,) row of each pair
    pair_col: np.ndarray        # (P,) column of each pair
    pair_energy: np.ndarray     # (P,) unweighted energy [J]
    pair_unit: np.ndarray       # (P,) unit index realising the pair
    pair_groups: sp.csr_matrix  # (P, G) parts each pair needs
    n_groups: int
    group_motor: np.ndarray     # (G,) bool: part is a motor (for "parts" reports)
    stats: dict


def _columns_for(count, feasible, energy, unit_motor, unit_reducer):
    """Columns (merged candidates) and the parts (groups) of each column, per count kind."""
    n_units = feasible.shape[1]
    if count == "units":
        keys = list(range(n_units))
    elif count == "motors":
        keys = unit_motor
    elif count == "reducers":
        keys = unit_reducer
    else:
        keys = list(zip(unit_motor, unit_reducer, strict=True))
    key_list, e_col, col_unit = _collapse(feasible, energy, keys)
    n_col = len(key_list)
    if count == "parts":
        motors = sorted({k[0] for k in key_list})
        reducers = sorted({k[1] for k in key_list if k[1] is not None})
        g_of = {("m", m): i for i, m in enumerate(motors)}
        g_of.update({("r", r): len(motors) + i for i, r in enumerate(reducers)})
        col_groups = [[g_of["m", m]] + ([g_of["r", r]] if r is not None else [])
                      for m, r in key_list]
        n_groups = len(motors) + len(reducers)
        group_motor = np.r_[np.ones(len(motors), bool), np.zeros(len(reducers), bool)]
    else:
        # one part per column; in "reducers" the direct-drive column needs none
        free = [c for c, k in enumerate(key_list) if count == "reducers" and k is None]
        col_groups, g = [], 0
        for c in range(n_col):
            if c in free:
                col_groups.append([])
            else:
                col_groups.append([g])
                g += 1
        n_groups = g
        group_motor = np.full(n_groups, count == "motors")
    return key_list, e_col, col_unit, col_groups, n_groups, group_motor


def _reduce(count, feasible, energy, unit_motor, unit_reducer, rows, presolve=True) -> _Reduced:
    t0 = time.perf_counter()
    key_list, e_col, col_unit, col_groups, n_groups, group_motor = _columns_for(
        count, feasible[rows], energy[rows], unit_motor, unit_reducer)
    n_col = len(key_list)
    keep_pair = np.isfinite(e_col)
    n_dominated = 0
    if presolve and count != "parts":
        cost = np.array([len(g) for g in col_groups], dtype=float)
        dom = _dominated_columns(e_col, cost)
        n_dominated = int(dom.sum())
        keep_pair &= ~dom[None, :]
    elif presolve:
        # "parts": pair (a, (m, r)) is dominated by (a, (m, direct)) when that is feasible at
        # no more energy — it needs a subset of the parts, so moving the axis never adds a
        # part nor energy (exact for every K).
        direct = {k[0]: c for c, k in enumerate(key_list) if k[1] is None}
        for c, (m, r) in enumerate(key_list):
            d = direct.get(m)
            if r is not None and d is not None:
                keep_pair[:, c] &= ~(e_col[:, d] <= e_col[:, c])
    pr, pc = np.nonzero(keep_pair)
    ind_ptr = np.zeros(n_col + 1, dtype=np.int64)
    ind_ptr[1:] = np.cumsum([len(g) for g in col_groups])
    col_g = sp.csr_matrix((np.ones(ind_ptr[-1]), np.concatenate(
        [np.asarray(g, dtype=np.int64) for g in col_groups] + [np.zeros(0, np.int64)]),
        ind_ptr), shape=(n_col, n_groups))
    stats = {
        "candidates": int(feasible.shape[1]),
        "feasible_pairs": int(feasible[rows].sum()),
        "columns": n_col,
        "columns_dominated": n_dominated,
        "pairs": len(pr),
        "parts": n_groups,
        "presolve_s": 0.0,
    }
    red = _Reduced(
        rows=np.asarray(rows), pair_row=pr, pair_col=pc, pair_energy=e_col[pr, pc],
        pair_unit=col_unit[pr, pc], pair_groups=col_g[pc].tocsr(), n_groups=n_groups,
        group_motor=group_motor, stats=stats)
    stats["presolve_s"] = time.perf_counter() - t0
    return red


# ---------------------------------------------------------------------------------------------
# The MILP
# ---------------------------------------------------------------------------------------------


@dataclass
class _Solve:
    status: str
    open_groups: np.ndarray | None   # bool (G,), None if no solution
    mip_gap: float | None
    objective: float | None


class _AssignmentMILP:
    """Compiled once; stages and caps change only Parameters (DPP), so cvxpy re-uses the
    canonicalisation and HiGHS is warm-started from the previous stage's solution."""

    def __init__(self, n_rows, pair_row, pair_cost, pair_groups, caps: dict[str, np.ndarray],
                 linking="per_axis"):
        pair_groups = sp.csr_matrix(pair_groups)
        n_pairs, n_groups = pair_groups.shape
        self.n_rows, self.n_pairs, self.n_groups = n_rows, n_pairs, n_groups
        self.pair_row = np.asarray(pair_row)
        self.pair_cost = np.asarray(pair_cost, dtype=float)
        self.pair_groups = pair_groups
        row_min = np.full(n_rows, np.inf)
        np.minimum.at(row_min, self.pair_row, self.pair_cost)
        self.row_min = row_min
        # the energy objective is the excess over the per-axis best, scaled by the total
        # machine energy: gaps are then relative to that total (module docstring)
        total = float(np.abs(row_min).sum())
        self.scale = total if total > 0 else max(float(np.abs(self.pair_cost).max()), 1.0)
        excess = (self.pair_cost - row_min[self.pair_row]) / self.scale

        x = cp.Variable(n_pairs, nonneg=True, name="x")
        y = cp.Variable(n_groups, boolean=True, name="y") if n_groups else None
        R = sp.csr_matrix((np.ones(n_pairs), (self.pair_row, np.arange(n_pairs))),
                          shape=(n_rows, n_pairs))
        cons = [R @ x == 1]
        self.w_count = cp.Parameter(n_groups, nonneg=True, name="w_count") if n_groups else None
        self.w_energy = cp.Parameter(nonneg=True, name="w_energy", value=1.0)
        self.caps: dict[str, tuple[cp.Parameter, np.ndarray]] = {}
        if n_groups:
            pg = pair_groups.tocoo()
            if linking == "per_axis":
                # Σ_{p ∈ row r, p uses g} x_p <= y_g, one row per (r, g) that occurs
                key = self.pair_row[pg.row] * n_groups + pg.col
                uniq, k_of = np.unique(key, return_inverse=True)
                L = sp.csr_matrix((np.ones(len(key)), (k_of, pg.row)),
                                  shape=(len(uniq), n_pairs))
                S = sp.csr_matrix((np.ones(len(uniq)), (np.arange(len(uniq)), uniq % n_groups)),
                                  shape=(len(uniq), n_groups))
                cons.append(L @ x <= S @ y)
            elif linking == "aggregated":
                # Σ_{p uses g} x_p <= n_g y_g, n_g = rows touching g (weaker LP, fewer rows)
                rows_g = np.zeros(n_groups)
                key = np.unique(self.pair_row[pg.row] * n_groups + pg.col)
                np.add.at(rows_g, key % n_groups, 1.0)
                cons.append(pair_groups.T.tocsr() @ x <= cp.multiply(rows_g, y))
            else:
                raise InputError(f"linking={linking!r}: 'per_axis' or 'aggregated'")
            for name, vec in caps.items():
                vec = np.asarray(vec, dtype=float)
                par = cp.Parameter(nonneg=True, name=f"cap_{name}", value=float(vec.sum()))
                cons.append(vec @ y <= par)
                self.caps[name] = (par, vec)
            objective = self.w_count @ y + self.w_energy * (excess @ x)
        else:
            objective = self.w_energy * (excess @ x)
        self.x, self.y = x, y
        self.problem = cp.Problem(cp.Minimize(objective), cons)
        self.n_variables = n_pairs + n_groups

    def set_caps(self, values: dict[str, float | None]):
        for name, (par, vec) in self.caps.items():
            v = values.get(name)
            par.value = float(vec.sum()) if v is None else float(max(v, 0))

    def solve(self, *, count_vec=None, time_limit_s=None, mip_rel_gap=DEFAULT_MIP_REL_GAP,
              verbose=False) -> _Solve:
        """``count_vec`` given: minimise ``count_vec @ y``; else minimise energy."""
        if self.n_groups:
            if count_vec is not None:
                self.w_count.value = np.asarray(count_vec, dtype=float)
                self.w_energy.value = 0.0
            else:
                self.w_count.value = np.zeros(self.n_groups)
                self.w_energy.value = 1.0
        elif count_vec is not None:  # nothing to count: every assignment has count 0
            return _Solve("optimal", np.zeros(0, bool), 0.0, 0.0)
        opts = {"mip_rel_gap": mip_rel_gap, "mip_abs_gap": mip_rel_gap if count_vec is None
                else 0.5}
        if time_limit_s is not None:
            opts["time_limit"] = float(max(time_limit_s, 1e-3))
        with warnings.catch_warnings():
            # "Solution may be inaccurate" for user_limit: the status below says it
            warnings.simplefilter("ignore")
            try:
                self.problem.solve(solver=cp.HIGHS, warm_start=True, verbose=verbose, **opts)
            except cp.error.SolverError as exc:
                return _Solve(f"solver_error: {exc}", None, None, None)
            except ValueError as exc:  # cvxpy, unpacking an empty HiGHS solution
                return _Solve(f"no_solution: {exc}", None, None, None)
        status = str(self.problem.status)
        info = getattr(self.problem.solver_stats, "extra_stats", None)
        has_sol = status in cp.settings.SOLUTION_PRESENT and (
            info is None or int(getattr(info, "primal_solution_status", 2)) == 2)
        if self.n_groups and has_sol and self.y.value is None:
            has_sol = False
        if not has_sol:
            return _Solve(status, None, None, None)
        open_g = (self.y.value > 0.5) if self.n_groups else np.zeros(0, bool)
        gap = None
        if info is not None:
            obj = float(info.objective_function_value)
            bound = float(info.mip_dual_bound)
            gap = max(obj - bound, 0.0) if np.isfinite(bound) else float("inf")
        return _Solve(status, open_g, gap, float(self.problem.value))

    def assign(self, open_groups: np.ndarray) -> np.ndarray:
        """Per row, the cheapest pair whose parts are all open (-1 if none): the exact inner
        problem once y is fixed (ties: the first pair, i.e. the lowest column)."""
        if self.n_groups:
            closed = (~open_groups).astype(float)
            ok = (self.pair_groups @ closed) == 0
        else:
            ok = np.ones(self.n_pairs, bool)
        cost = np.where(ok, self.pair_cost, np.inf)
        order = np.lexsort((np.arange(self.n_pairs), cost, self.pair_row))
        r_sorted = self.pair_row[order]
        first = np.r_[True, r_sorted[1:] != r_sorted[:-1]]
        best = np.full(self.n_rows, -1, dtype=np.int64)
        sel = order[first]
        best[self.pair_row[sel]] = np.where(np.isfinite(cost[sel]), sel, -1)
        return best


# ---------------------------------------------------------------------------------------------
# Shared driver for fewest_units and tradeoff
# ---------------------------------------------------------------------------------------------


class _Machine:
    """Checked inputs + presolve + compiled model for one machine and one count kind."""

    def __init__(self, feasible, energy, unit_motor, unit_reducer, *, count, weights,
                 allow_uncovered, presolve=True, linking="per_axis", where="fewest_units"):
        count = _check_count(count)
        feasible, energy, unit_motor, unit_reducer, weights = _check_matrices(
            feasible, energy, unit_motor, unit_reducer, weights, where)
        self.feasible, self.energy, self.weights = feasible, energy, weights
        self.unit_motor, self.unit_reducer, self.count = unit_motor, unit_reducer, count
        n_axes = feasible.shape[0]
        covered = feasible.any(axis=1)
        self.uncovered = [int(a) for a in np.flatnonzero(~covered)]
        if self.uncovered and not allow_uncovered:
            raise InfeasibleError(
                f"{len(self.uncovered)} of {n_axes} axes have no feasible unit: axes "
                f"{self.uncovered} (pass allow_uncovered=True to assign the others)")
        self.rows = np.flatnonzero(covered)
        self.red = _reduce(count, feasible, energy, unit_motor, unit_reducer, self.rows,
                           presolve=presolve)
        t0 = time.perf_counter()
        w = weights[self.rows][self.red.pair_row]
        self.model = _AssignmentMILP(
            len(self.rows), self.red.pair_row, w * self.red.pair_energy, self.red.pair_groups,
            {"count": np.ones(self.red.n_groups)}, linking=linking)
        self.red.stats["build_s"] = time.perf_counter() - t0
        self.ones = np.ones(self.red.n_groups)

    # -- results ------------------------------------------------------------------------------
    def result_from(self, open_groups, statuses, gap) -> AssignmentResult:
        n_axes = self.feasible.shape[0]
        best = self.model.assign(open_groups)
        assignment = np.full(n_axes, -1, dtype=np.int64)
        assignment[self.rows] = self.red.pair_unit[best]
        return self.result_for_assignment(assignment, statuses, gap)

    def result_for_assignment(self, assignment, statuses, gap) -> AssignmentResult:
        idx = np.flatnonzero(assignment >= 0)
        axis_e = np.full(assignment.shape, np.nan)
        axis_e[idx] = self.energy[idx, assignment[idx]]
        units = sorted({int(u) for u in assignment[idx]})
        motors = sorted({self.unit_motor[u] for u in units})
        reducers = sorted({self.unit_reducer[u] for u in units} - {None})
        return AssignmentResult(
            count=self.count_of(units), units=units, assignment=[int(u) for u in assignment],
            energy_J=float(np.dot(self.weights[idx], axis_e[idx])),
            solver_status=list(statuses), optimal=all(_is_optimal(s) for s in statuses),
            mip_gap=gap, n_variables=self.model.n_variables, count_kind=self.count,
            uncovered=list(self.uncovered), axis_energy_J=[float(e) for e in axis_e],
            motors=motors, reducers=reducers, presolve=dict(self.red.stats))

    def count_of(self, units) -> int:
        if self.count == "units":
            return len(units)
        m = {self.unit_motor[u] for u in units}
        r = {self.unit_reducer[u] for u in units} - {None}
        return {"motors": len(m), "reducers": len(r), "parts": len(m) + len(r)}[self.count]

    # -- stages -------------------------------------------------------------------------------
    def min_count(self, deadline, mip_rel_gap, verbose) -> tuple[_Solve, int]:
        self.model.set_caps({})
        s = self.model.solve(count_vec=self.ones, time_limit_s=_left(deadline),
                             mip_rel_gap=mip_rel_gap, verbose=verbose)
        if s.open_groups is None:
            raise SolverError("the fewest-units MILP returned no solution", s.status)
        return s, int(round(s.open_groups.sum()))

    def min_energy(self, K, deadline, mip_rel_gap, verbose) -> _Solve:
        self.model.set_caps({"count": K})
        s = self.model.solve(time_limit_s=_left(deadline), mip_rel_gap=mip_rel_gap,
                             verbose=verbose)
        if s.mip_gap is not None and s.open_groups is not None:
            # HiGHS's gap is in scaled excess units: back to J, then relative to the energy
            s.mip_gap = s.mip_gap * self.model.scale / max(abs(self._energy_of(s)), 1e-300)
        return s

    def _energy_of(self, s: _Solve) -> float:
        best = self.model.assign(s.open_groups)
        return float(self.model.pair_cost[best].sum())


def _left(deadline):
    return None if deadline is None else deadline - time.perf_counter()


def _is_optimal(status: str) -> bool:
    return status.split(": ")[-1] in ("optimal", "closed_form")


def _deadline(time_limit_s):
    return None if time_limit_s is None else time.perf_counter() + float(time_limit_s)


# ---------------------------------------------------------------------------------------------
# Public API
# ---------------------------------------------------------------------------------------------


def fewest_units(
    feasible,
    energy,
    unit_motor: Sequence[str],
    unit_reducer: Sequence[str | None],
    *,
    count: Count = "units",
    max_units: int | None = None,
    weights=None,
    lexicographic: bool = True,
    time_limit_s: float | None = None,
    allow_uncovered: bool = False,
    mip_rel_gap: float = DEFAULT_MIP_REL_GAP,
    presolve: bool = True,
    linking: str = "per_axis",
    verbose: bool = False,
) -> AssignmentResult:
    """Assign one unit to every axis with the fewest distinct parts, then the least energy.

    Parameters
    ----------
    feasible : (A, U) array of bool
        ``feasible[a, u]``: unit ``u`` can drive axis ``a``.
    energy : (A, U) array of float
        Energy per cycle of unit ``u`` on axis ``a`` [J]; only feasible entries are read.
    unit_motor, unit_reducer : sequences of length U
        Motor name and reducer name (``None`` = direct drive) of every unit.
    count : {"units", "motors", "reducers", "parts"}
        What is counted (module docstring).
    max_units : int, optional
        Cap K on the count. Without it: lexicographic — fewest parts, then least energy among
        assignments with that many. With it: the least energy among assignments with at most
        K parts (which may use fewer). K below the minimum raises ``InfeasibleError`` stating
        the minimum.
    weights : (A,) array, optional
        Non-negative weight of each axis in the energy sum (e.g. cycles per hour).
    lexicographic : bool
        ``False`` stops after the count stage (no cap given): the assignment is then the best
        for the parts that stage found, not the best over all minimum-count part sets.
    time_limit_s : float, optional
        Wall-clock budget for all solves together [s]. A solve stopped by it keeps its best
        solution; ``optimal`` is then False and its status says ``user_limit``.
    allow_uncovered : bool
        Axes with no feasible unit raise ``InfeasibleError`` (listing them) unless True; then
        they get ``-1`` and appear in ``uncovered``.
    mip_rel_gap : float
        HiGHS stopping gap for the energy stage, relative to the total machine energy.
    presolve : bool
        Exact presolve (merging units by what is counted, dominance). Off only for testing.
    linking : {"per_axis", "aggregated"}
        ``x <= y`` per axis and part (strong LP, the default) or summed per part.

    Returns
    -------
    AssignmentResult

    Raises
    ------
    InfeasibleError
        An axis has no feasible unit, or ``max_units`` is below the least count possible.
    SolverError
        A solve returned no solution at all (its status is attached).
    """
    deadline = _deadline(time_limit_s)
    if max_units is not None and (int(max_units) != max_units or max_units < 0):
        raise InputError(f"max_units must be a non-negative integer, got {max_units!r}")
    m = _Machine(feasible, energy, unit_motor, unit_reducer, count=count, weights=weights,
                 allow_uncovered=allow_uncovered, presolve=presolve, linking=linking)
    if len(m.rows) == 0:
        return m.result_for_assignment(np.full(m.feasible.shape[0], -1), ["closed_form"], 0.0)
    statuses: list[str] = []
    if max_units is not None:
        s = m.min_energy(int(max_units), deadline, mip_rel_gap, verbose)
        statuses.append(f"energy: {s.status}")
        if s.open_groups is None:
            if s.status in ("infeasible", "infeasible_inaccurate"):
                s1, k_min = m.min_count(deadline, mip_rel_gap, verbose)
                proven = "" if _is_optimal(s1.status) else f" (not proven: {s1.status})"
                raise InfeasibleError(
                    f"no assignment uses at most {max_units} distinct {count}; the least "
                    f"possible is {k_min}{proven}")
            raise SolverError("the least-energy MILP returned no solution", s.status)
        return m.result_from(s.open_groups, statuses, s.mip_gap)
    s1, k_min = m.min_count(deadline, mip_rel_gap, verbose)
    statuses.append(f"count: {s1.status}")
    gap = s1.mip_gap
    if not lexicographic:
        return m.result_from(s1.open_groups, statuses, gap)
    s2 = m.min_energy(k_min, deadline, mip_rel_gap, verbose)
    statuses.append(f"energy: {s2.status}")
    if s2.open_groups is None:  # keep the count stage's answer, flagged
        return m.result_from(s1.open_groups, statuses, gap)
    return m.result_from(s2.open_groups, statuses, s2.mip_gap)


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
    presolve: bool = True,
    linking: str = "per_axis",
    verbose: bool = False,
) -> list[TradeoffPoint]:
    """The curve "at most K distinct parts → least machine energy".

    ``counts`` are the caps K to evaluate (default: K_min … max(A, K_free), where K_min is the
    fewest parts possible and K_free the fewest with which every axis takes its own best
    unit). Points with K >= K_free are known in closed form (Σ_a min_u w_a E[a, u]) and cost
    no solve; those below K_min are returned with status ``"infeasible"`` and NaN energy. The
    others are solved on one compiled model (K is a cvxpy Parameter), in increasing K, each
    warm-started from the previous, so the curve is non-increasing by construction.

    Other parameters as in :func:`fewest_units`; ``time_limit_s`` bounds the whole sweep.
    """
    deadline = _deadline(time_limit_s)
    m = _Machine(feasible, energy, unit_motor, unit_reducer, count=count, weights=weights,
                 allow_uncovered=allow_uncovered, presolve=presolve, linking=linking,
                 where="tradeoff")
    n_cov = len(m.rows)
    if n_cov == 0:
        return []
    s1, k_min = m.min_count(deadline, mip_rel_gap, verbose)
    free = _free_solution(m, deadline, mip_rel_gap, verbose)
    k_free = free.count
    if counts is None:
        ks = list(range(k_min, max(n_cov, k_free) + 1))
    else:
        ks = sorted({int(k) for k in counts})
    points: list[TradeoffPoint] = []
    prev: TradeoffPoint | None = None
    for K in ks:
        if K < k_min:
            points.append(TradeoffPoint(K, float("nan"), [], "infeasible"))
            continue
        if K >= k_free:
            pt = TradeoffPoint(K, free.energy_J, free.units, free.solver_status[-1],
                               free.count, free.assignment, free.mip_gap)
        else:
            s = m.min_energy(K, deadline, mip_rel_gap, verbose)
            if s.open_groups is None:
                if prev is None:
                    raise SolverError(f"the least-energy MILP for K={K} returned no solution",
                                      s.status)
                pt = TradeoffPoint(K, prev.energy_J, prev.units, s.status, prev.count,
                                   prev.assignment, None)
            else:
                r = m.result_from(s.open_groups, [s.status], s.mip_gap)
                pt = TradeoffPoint(K, r.energy_J, r.units, s.status, r.count, r.assignment,
                                   r.mip_gap)
        if prev is not None and pt.energy_J > prev.energy_J:
            # a solution for K-1 is feasible for K: keep it (only a stopped solve gets here)
            pt = TradeoffPoint(K, prev.energy_J, prev.units, pt.status, prev.count,
                               prev.assignment, pt.mip_gap)
        points.append(pt)
        prev = pt
    return points


def _free_solution(m: _Machine, deadline, mip_rel_gap, verbose) -> AssignmentResult:
    """Every axis its own best unit, with the fewest parts among the tied optima.

    The least energy with no cap is Σ_a min_u w_a E[a, u]; the fewest parts achieving it is a
    set cover over each axis's minimisers (usually one each, then no solve is needed).
    """
    e_hat = np.where(m.feasible[m.rows], m.energy[m.rows], np.inf)
    e_min = e_hat.min(axis=1, keepdims=True)
    ties = e_hat <= e_min + 1e-12 * np.abs(e_min)
    n_axes = m.feasible.shape[0]
    if (ties.sum(axis=1) == 1).all():
        assignment = np.full(n_axes, -1, dtype=np.int64)
        assignment[m.rows] = np.argmax(ties, axis=1)
        return m.result_for_assignment(assignment, ["closed_form"], 0.0)
    feas_t = np.zeros_like(m.feasible)
    feas_t[m.rows] = ties
    sub = _Machine(feas_t, m.energy, m.unit_motor, m.unit_reducer, count=m.count,
                   weights=m.weights, allow_uncovered=True)
    s, _ = sub.min_count(deadline, mip_rel_gap, verbose)
    r = sub.result_from(s.open_groups, [s.status], 0.0)
    if _is_optimal(s.status):
        r.solver_status = ["closed_form"]
    return r


__all__ = [
    "COUNTS",
    "AssignmentResult",
    "Count",
    "TradeoffPoint",
    "fewest_units",
    "tradeoff",
]
