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

Model
-----
Candidates are first merged into *columns* by what is counted (all units of one motor when
counting motors, ...: per axis the cheapest of them; exact, since they use the same parts).
A column needs at most two parts ``p1`` (unit / motor / reducer) and ``p2`` (reducer, in
"parts"). Binary ``y_g`` stocks part ``g``; continuous ``x_p ∈ [0, 1]`` exists only for the
feasible (axis, column) pairs ``p`` (sparse).

* Count stage (fewest parts): a set-cover MILP. Per axis ``a`` and second part ``q`` (or
  none), ``v_aq ∈ [0, 1]``: ``Σ_q v_aq = 1``, ``v_aq <= y_q``, ``v_aq <= Σ_{p1 usable with q on
  a} y_p1``. Exact once ``y`` is binary; for one part per column it is plain set cover over
  the axes.
* Energy stage (least energy with at most ``K`` parts), a p-median problem::

      min Σ_p c_p x_p   s.t.  Σ_{p ∈ a} x_p = 1,   Σ_{p ∈ a, p uses g} x_p <= y_g,   Σ_g y_g <= K

  with the strong per-axis linking (the sum over the axis's pairs of one part). ``x`` need not
  be integer: once ``y`` is binary, each axis takes its cheapest open column, an LP whose
  vertices are integral. The assignment is therefore read from ``y`` in closed form (ties:
  the lowest unit index), never from a possibly fractional ``x``.

Lexicographic order (``fewest_units`` without a cap): the count stage gives ``K_min``, then
the energy stage with ``K = K_min``. With a cap ``max_units=K`` the answer is the least energy
among assignments with *at most* ``K`` parts (which may use fewer).

Exact presolve (each reduction keeps at least one optimal solution of both stages, for every
K — proofs at each function):

1. merging units into columns by what is counted (``_collapse``);
2. dominated columns (``_dominated_columns``, counts with one part per column) and, for
   "parts", pairs dominated by the direct drive of the same motor;
3. for the energy stage only: a best-improvement swap search over part sets gives an upper
   bound ``UB`` (a real solution); a Lagrangian relaxation (``_Lagrangian``: the assignment
   rows and the linking of the second parts dualised, subgradient ascent in numpy) gives a
   lower bound and, for every part and pair, the bound with it forced in; what cannot be in
   any solution of value ``<= UB`` is removed. The rest goes to HiGHS through cvxpy,
   warm-started with the UB solution, and HiGHS proves optimality.

Measured on 200 axes × 5,040 units, 2 cores (``benchmarks/bench_milp.py``): HiGHS on the
whole energy-stage model (242,063 pairs) takes ~35 s with the per-axis linking and ~285 s with
the aggregated ``Σ_a x_au <= n_u y_u``; the count stage written as an x-model took ~170 s, as
set cover 0.4 s. With the presolve, the K_min energy stage hands HiGHS 200 pairs and
``fewest_units`` takes ~2 s in all. A single compiled model with a cvxpy Parameter for K
would keep every pair, so it is not used: each K of a trade-off gets its own reduced model.

Energy optimality: HiGHS stops when the primal-dual gap is below ``mip_rel_gap`` (default
1e-7) times the total machine energy Σ_a |min_u w_a E[a, u]|; every result keeps its statuses
and gap. The fixing itself is exact (it only removes what provably cannot beat UB, with a
1e-9 margin).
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

MOTOR, REDUCER = 0, 1  # part kinds, for caps on motors and reducers separately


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
        Status of every stage, in order (``"count: optimal"``, ``"energy: optimal"``);
        ``"closed_form"`` where no solve was needed.
    optimal : bool
        Every stage returned ``optimal`` (the energy within ``mip_rel_gap``).
    mip_gap : float or None
        Gap of the last stage: relative to the total energy (energy stage) or in parts
        (count stage, ``lexicographic=False``).
    n_variables : int
        Scalar variables of the last MILP solved, after presolve.
    count_kind : str
        What ``count`` counts: ``"units"``, ``"motors"``, ``"reducers"`` or ``"parts"``.
    uncovered : list of int
        Axes with no feasible unit (only with ``allow_uncovered=True``).
    axis_energy_J : list of float
        Unweighted energy per axis [J] (NaN where uncovered).
    motors, reducers : list of str
        Distinct motor / reducer names used (direct drive contributes no reducer).
    presolve : dict
        Sizes and times of the presolve and of each MILP (evidence for the benchmark).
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


def _check_matrices(feasible, energy, unit_motor, unit_reducer, weights, where):
    feasible = np.asarray(feasible)
    if feasible.ndim != 2:
        raise InputError(
            f"feasible must be a 2-D axes × units matrix, got {feasible.ndim}-D", where
        )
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
        raise InputError(
            f"energy[{a}, {u}] = {energy[a, u]} is not finite on a feasible pair", where
        )
    unit_motor = list(unit_motor)
    unit_reducer = list(unit_reducer)
    if len(unit_motor) != n_units or len(unit_reducer) != n_units:
        raise InputError(
            f"unit_motor ({len(unit_motor)}) and unit_reducer "
            f"({len(unit_reducer)}) must name all {n_units} units",
            where,
        )
    if any(m is None for m in unit_motor):
        raise InputError("every unit needs a motor name (unit_motor has None)", where)
    if weights is None:
        weights = np.ones(n_axes)
    else:
        weights = np.asarray(weights, dtype=float)
        if weights.shape != (n_axes,):
            raise InputError(
                f"weights must have one value per axis ({n_axes}), got shape {weights.shape}", where
            )
        if not (np.isfinite(weights).all() and (weights >= 0).all()):
            raise InputError("weights must be finite and >= 0", where)
    return feasible, energy, unit_motor, unit_reducer, weights


def _check_count(count: str) -> str:
    if count not in COUNTS:
        close = difflib.get_close_matches(str(count), COUNTS, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise InputError(f"count={count!r} is not one of {', '.join(COUNTS)}{hint}")
    return count


def _check_cap(value, name):
    if value is None:
        return None
    if isinstance(value, bool) or int(value) != value or value < 0:
        raise InputError(f"{name} must be a non-negative integer or None, got {value!r}")
    return int(value)


# ---------------------------------------------------------------------------------------------
# Presolve: columns, parts, exact dominance
# ---------------------------------------------------------------------------------------------


def _collapse(feasible, energy, keys: Sequence):
    """Merge the units that share a key: per axis keep the cheapest feasible one.

    Exact for any count whose parts are a function of the key: two units with the same key
    use the same parts, so an axis assigned one of them may always take the cheaper (ties:
    the lower unit index). Returns ``(key_list, E, unit)`` with ``E[a, c] = +inf`` where no
    unit of key ``c`` is feasible on axis ``a`` and ``unit[a, c]`` the unit realising it (-1).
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
    if len(key_list) == n_units:  # nothing shared: column c is unit order[c]
        order = np.argsort(col_of_unit, kind="stable")
        e_col = e_hat[:, order]
        unit = np.where(np.isfinite(e_col), order[None, :], -1)
        return key_list, e_col, unit
    order = np.argsort(col_of_unit, kind="stable")  # units by column, index order kept
    starts = np.flatnonzero(np.r_[True, np.diff(col_of_unit[order]) != 0])
    e_sorted = e_hat[:, order]
    e_col = np.minimum.reduceat(e_sorted, starts, axis=1)
    unit = np.full((n_axes, len(key_list)), -1, dtype=np.int64)
    ends = np.r_[starts[1:], n_units]
    for c, (s, t) in enumerate(zip(starts, ends, strict=True)):
        first = np.argmin(e_sorted[:, s:t], axis=1)  # first minimum = lowest unit index
        unit[:, c] = np.where(np.isfinite(e_col[:, c]), order[s + first], -1)
    return key_list, e_col, unit


def _dominated_columns(
    e_col: np.ndarray, cost: np.ndarray, block: int = 512, probe: int = 16
) -> np.ndarray:
    """Columns that another column dominates, for counts with one part per column.

    Column ``u`` dominates column ``v`` when ``cost[u] <= cost[v]`` (parts it needs: 1, or 0
    for direct drive when counting reducers), ``F_v ⊆ F_u`` (feasible axes) and
    ``E[a, u] <= E[a, v]`` on every ``a ∈ F_v``. Dropping every dominated ``v`` is exact for
    the count stage, for the energy stage at any cap K, hence for the trade-off curve:

    * take any solution using ``v`` and move every axis assigned ``v`` to ``u``: each stays
      feasible (``F_v ⊆ F_u``) at no more energy (weights are >= 0); the count changes by
      ``cost[u] - cost[v] <= 0`` if ``u`` was unused, by ``-cost[v]`` if it was used — never
      up, since here each column is the only user of its part. So for every K the least
      energy with at most K parts is reached without ``v``, and so is the least count.
    * dominance is a preorder. ``v`` is dropped only for a dominator ``u`` placed before it
      in a fixed order; following dominators strictly moves forward in that order, so every
      dropped column has a kept dominator (transitivity), and of columns that are exact
      copies exactly one is kept.
    """
    n_col = e_col.shape[1]
    finite = np.isfinite(e_col)
    n_feas = finite.sum(axis=0)
    e_sum = np.where(finite, e_col, 0.0).sum(axis=0)
    # more axes first, then fewer parts, then lower energy sum, then index: a dominator
    # (F ⊇, cost <=, E <=) comes first (float ties in e_sum only miss a safe reduction)
    order = np.lexsort((np.arange(n_col), e_sum, cost, -n_feas))
    E = np.where(finite, e_col, np.inf)[:, order]
    F = finite[:, order]
    cs = cost[order]
    # feasible-axis sets as bit rows: F_v ⊆ F_u  ⇔  (bits_v & ~bits_u) == 0 in every word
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
            for k in range(0, len(rows), probe):  # a few axes at a time: most fail early
                rk = rows[k : k + probe]
                us = us[(E[rk[:, None], us[None, :]] <= ev[k : k + probe, None]).all(axis=0)]
                if len(us) == 0:
                    break
            dominated[v] = len(us) > 0
    out = np.zeros(n_col, dtype=bool)
    out[order] = dominated
    return out


@dataclass
class _Structure:
    """Candidates merged into columns over the covered axes (rows), and their parts."""

    cost: np.ndarray  # (n, C) weighted energy [J], +inf where infeasible
    unit: np.ndarray  # (n, C) unit realising (row, column), -1 where infeasible
    p1: np.ndarray  # (C,) first part of the column (-1: none)
    p2: np.ndarray  # (C,) second part of the column (-1: none)
    group_kind: np.ndarray  # (G,) MOTOR or REDUCER
    group_name: list  # (G,) part names
    stats: dict = field(default_factory=dict)

    @property
    def n_groups(self) -> int:
        return len(self.group_kind)

    @property
    def exclusive(self) -> bool:
        """Every column uses at most one part, and no part serves two columns."""
        used = self.p1[self.p1 >= 0]
        return bool((self.p2 < 0).all() and len(np.unique(used)) == len(used))

    def drop_columns(self, drop: np.ndarray) -> None:
        keep = ~drop
        self.cost, self.unit = self.cost[:, keep], self.unit[:, keep]
        self.p1, self.p2 = self.p1[keep], self.p2[keep]

    def enabled(self, open_groups: np.ndarray) -> np.ndarray:
        """Columns whose parts are all stocked."""
        og = np.r_[open_groups.astype(bool), True]  # index -1 → "no part needed"
        return og[self.p1] & og[self.p2]

    def best_columns(self, open_groups: np.ndarray) -> np.ndarray:
        """Per row the cheapest enabled column (-1 if none): the exact inner problem once the
        parts are fixed; ties go to the lowest column (lowest unit index)."""
        c = np.where(self.enabled(open_groups)[None, :], self.cost, np.inf)
        best = np.argmin(c, axis=1) if c.shape[1] else np.zeros(c.shape[0], np.int64)
        ok = np.isfinite(c[np.arange(c.shape[0]), best]) if c.shape[1] else best < 0
        return np.where(ok, best, -1)


def _structure_for(count, feasible, energy, weights, unit_motor, unit_reducer) -> _Structure:
    """Columns and parts for one machine and one count kind (feasible/energy: covered rows)."""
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
    cost = weights[:, None] * e_col  # w >= 0; inf stays inf (w = 0 gives nan: fixed below)
    cost[~np.isfinite(e_col)] = np.inf
    n_col = len(key_list)
    p2 = np.full(n_col, -1, dtype=np.int64)
    if count == "parts":
        motors = sorted({k[0] for k in key_list})
        reducers = sorted({k[1] for k in key_list if k[1] is not None})
        gm = {m: i for i, m in enumerate(motors)}
        gr = {r: len(motors) + i for i, r in enumerate(reducers)}
        p1 = np.array([gm[m] for m, _ in key_list], dtype=np.int64)
        p2 = np.array([gr[r] if r is not None else -1 for _, r in key_list], dtype=np.int64)
        kind = np.r_[np.full(len(motors), MOTOR), np.full(len(reducers), REDUCER)]
        names = motors + reducers
    elif count == "reducers":  # the direct-drive column needs no part
        names = [k for k in key_list if k is not None]
        g = {r: i for i, r in enumerate(names)}
        p1 = np.array([g[k] if k is not None else -1 for k in key_list], dtype=np.int64)
        kind = np.full(len(names), REDUCER)
    else:
        p1 = np.arange(n_col, dtype=np.int64)
        kind = np.full(n_col, MOTOR)
        names = key_list
    return _Structure(cost, col_unit, p1, p2, kind, list(names))


def _presolve(st: _Structure) -> None:
    """Exact reductions of the columns and pairs of ``st``, in place (see module docstring)."""
    t0 = time.perf_counter()
    st.stats.update(columns=st.cost.shape[1], feasible_pairs=int(np.isfinite(st.cost).sum()))
    empty = ~np.isfinite(st.cost).any(axis=0)
    if st.exclusive:
        dom = _dominated_columns(st.cost, (st.p1 >= 0).astype(float))
        st.stats["columns_dominated"] = int((dom & ~empty).sum())
        st.drop_columns(dom | empty)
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


# ---------------------------------------------------------------------------------------------
# Solving with HiGHS through cvxpy
# ---------------------------------------------------------------------------------------------


@dataclass
class _Solve:
    status: str
    open_groups: np.ndarray | None  # bool (G,), None if no solution
    gap: float | None = None  # absolute primal-dual gap, in objective units
    n_variables: int = 0
    seconds: float = 0.0


def _highs_start(problem: cp.Problem, start) -> bool:
    """Hand HiGHS a feasible start (an incumbent) through cvxpy's warm-start cache.

    cvxpy passes HiGHS the previous solution of the same problem when ``warm_start=True``;
    here the "previous solution" is ours, laid out in cvxpy's column order. This uses cvxpy
    internals (``_solver_cache``, the stuffing's ``var_offsets``); if they are not there, the
    start is skipped (slower, never wrong)."""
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


def _run_highs(problem: cp.Problem, y, n_groups, opts, verbose, start=None) -> _Solve:
    t0 = time.perf_counter()
    warm = start is not None and _highs_start(problem, start)
    with warnings.catch_warnings():
        # cvxpy warns "Solution may be inaccurate" on user_limit: the status says it
        warnings.simplefilter("ignore")
        try:
            problem.solve(solver=cp.HIGHS, verbose=verbose, warm_start=warm, **opts)
        except cp.error.SolverError as exc:
            return _Solve(f"solver_error: {exc}", None)
        except ValueError as exc:  # cvxpy unpacking an empty HiGHS solution
            return _Solve(f"no_solution: {exc}", None)
    status = str(problem.status)
    info = getattr(problem.solver_stats, "extra_stats", None)
    n_var = sum(v.size for v in problem.variables())
    has_sol = status in cp.settings.SOLUTION_PRESENT and (
        info is None or int(getattr(info, "primal_solution_status", 2)) == 2
    )
    if has_sol and y is not None and y.value is None:
        has_sol = False
    if not has_sol:
        return _Solve(status, None, None, n_var, time.perf_counter() - t0)
    open_g = y.value > 0.5 if y is not None else np.zeros(n_groups, bool)
    gap = None
    if info is not None:
        bound = float(info.mip_dual_bound)
        gap = (
            max(float(info.objective_function_value) - bound, 0.0)
            if np.isfinite(bound)
            else float("inf")
        )
    return _Solve(status, open_g, gap, n_var, time.perf_counter() - t0)


def _opts(deadline, rel_gap, abs_gap):
    o = {"mip_rel_gap": rel_gap, "mip_abs_gap": abs_gap}
    if deadline is not None:
        o["time_limit"] = float(max(deadline - time.perf_counter(), 1e-3))
    return o


def _cap_constraints(y, group_kind, caps: dict):
    """``caps``: {"total": K, MOTOR: K_m, REDUCER: K_r}, each optional."""
    cons = []
    if caps.get("total") is not None:
        cons.append(cp.sum(y) <= caps["total"])
    for kind in (MOTOR, REDUCER):
        if caps.get(kind) is not None:
            mask = (group_kind == kind).astype(float)
            if mask.any():
                cons.append(mask @ y <= caps[kind])
    return cons


def _min_parts(st: _Structure, caps: dict, objective: np.ndarray, deadline, verbose) -> _Solve:
    """Count stage: least ``objective @ y`` with every row covered (set-cover MILP, module
    docstring). Rows that a column needing no part covers are covered for free."""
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
        return _Solve("optimal", np.zeros(G, bool), 0.0)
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
    cons += _cap_constraints(y, st.group_kind, caps)
    prob = cp.Problem(cp.Minimize(np.asarray(objective, float) @ y), cons)
    return _run_highs(prob, y, G, _opts(deadline, 1e-9, 0.5), verbose)


# ---------------------------------------------------------------------------------------------
# Energy stage: local search, Lagrangian bound and fixing, reduced MILP
# ---------------------------------------------------------------------------------------------


def _caps_ok(kind_count: np.ndarray, total: int, caps: dict) -> bool:
    if caps.get("total") is not None and total > caps["total"]:
        return False
    return all(caps.get(k) is None or kind_count[k] <= caps[k] for k in (MOTOR, REDUCER))


def _local_search(
    st: _Structure, Dp: np.ndarray, caps: dict, start: np.ndarray, max_iter: int = 200
) -> np.ndarray:
    """Best-improvement swap search over stocked part sets (add a part, or swap one part
    for another), within the caps. ``Dp``: scaled costs with a large penalty for an
    uncovered row, so any covering set beats any non-covering one. Returns the part set."""
    G = st.n_groups
    open_g = start.astype(bool).copy()
    if G == 0:
        return open_g
    n = Dp.shape[0]
    has1, has2 = st.p1 >= 0, st.p2 >= 0
    o1 = np.argsort(np.where(has1, st.p1, G), kind="stable")[: int(has1.sum())]
    o2 = np.argsort(np.where(has2, st.p2, G), kind="stable")[: int(has2.sum())]
    g1, g2 = st.p1[o1], st.p2[o2]
    s1 = np.flatnonzero(np.r_[True, g1[1:] != g1[:-1]]) if len(o1) else np.zeros(0, int)
    s2 = np.flatnonzero(np.r_[True, g2[1:] != g2[:-1]]) if len(o2) else np.zeros(0, int)
    big = Dp.max() if Dp.size else 1.0
    if st.exclusive:  # each part enables exactly its own column
        col_of_group = np.full(G, -1)
        col_of_group[st.p1[has1]] = np.flatnonzero(has1)
        free = ~has1 & ~has2

    def gain_matrix(base_open):
        """(n, G): per row, the best cost reachable by adding part h to ``base_open``."""
        if st.exclusive:
            M = np.full((n, G), big)
            ok = col_of_group >= 0
            M[:, ok] = Dp[:, col_of_group[ok]]
            return M
        og = np.r_[base_open, True]
        M = np.full((n, G), big)
        if len(o1):
            allowed = og[st.p2[o1]]
            red = np.minimum.reduceat(np.where(allowed[None, :], Dp[:, o1], big), s1, axis=1)
            M[:, g1[s1]] = np.minimum(M[:, g1[s1]], red)
        if len(o2):
            allowed = og[st.p1[o2]]
            red = np.minimum.reduceat(np.where(allowed[None, :], Dp[:, o2], big), s2, axis=1)
            M[:, g2[s2]] = np.minimum(M[:, g2[s2]], red)
        return M

    def row_costs(og):
        if st.exclusive:
            cols = np.r_[col_of_group[og & (col_of_group >= 0)], np.flatnonzero(free)]
            return Dp[:, cols].min(axis=1) if len(cols) else np.full(n, big)
        en = st.enabled(og)
        return Dp[:, en].min(axis=1) if en.any() else np.full(n, big)

    kinds = st.group_kind
    M_full = gain_matrix(open_g) if st.exclusive else None  # base-independent there
    for _ in range(max_iter):
        cur = row_costs(open_g).sum()
        kc = np.bincount(kinds[open_g], minlength=2)
        total = int(open_g.sum())
        best_val, best_move = cur * (1 - 1e-12), None
        removals = [None, *np.flatnonzero(open_g).tolist()]
        for g in removals:
            og = open_g.copy()
            kcg = kc.copy()
            if g is not None:
                og[g] = False
                kcg[kinds[g]] -= 1
            n_after = total - (g is not None) + 1
            add_ok = np.array(
                [_caps_ok(kcg + np.eye(2, dtype=int)[k], n_after, caps) for k in (MOTOR, REDUCER)]
            )
            if not add_ok.any():
                continue
            base = row_costs(og)
            M = M_full if M_full is not None else gain_matrix(og)
            vals = np.minimum(base[:, None], M).sum(axis=0)
            vals[og] = np.inf
            if g is not None:
                vals[g] = np.inf
            vals[~add_ok[kinds]] = np.inf
            h = int(np.argmin(vals))
            if vals[h] < best_val:
                best_val, best_move = vals[h], (g, h)
        if best_move is None:
            break
        g, h = best_move
        if g is not None:
            open_g[g] = False
        open_g[h] = True
    return open_g


def _greedy(values: np.ndarray, kinds: np.ndarray, caps: dict, total_less=0, kind_less=None):
    """Parts to open in the relaxed problem: the most negative values within the caps (a cap
    on the total and per kind is a laminar matroid, for which greedy is optimal).
    ``total_less``/``kind_less`` tighten the caps by one (room for a forced part)."""
    cand = np.flatnonzero(values < 0)
    cand = cand[np.argsort(values[cand], kind="stable")]
    T = caps.get("total")
    T = None if T is None else T - total_less
    kc = {k: caps.get(k) for k in (MOTOR, REDUCER)}
    if kind_less is not None and kc[kind_less] is not None:
        kc[kind_less] -= 1
    if (T is not None and T < 0) or any(v is not None and v < 0 for v in kc.values()):
        return None  # no room for the forced part
    if kc[MOTOR] is None and kc[REDUCER] is None:
        return cand if T is None else cand[:T]
    out, used = [], {MOTOR: 0, REDUCER: 0}
    for g in cand:
        if T is not None and len(out) >= T:
            break
        k = int(kinds[g])
        if kc[k] is None or used[k] < kc[k]:
            out.append(g)
            used[k] += 1
    return np.asarray(out, dtype=np.int64)


class _Lagrangian:
    """Lagrangian relaxation of the energy stage: bounds, and exact fixing against a UB.

    Relaxed: the assignment rows ``Σ_{p∈a} x_p = 1`` (multipliers λ_a, free) and the linking
    of the second parts ``Σ_{p∈a, p2(p)=r} x_p <= y_r`` (σ_ar >= 0). Kept: per axis and first
    part g, ``Σ_{p∈a, p1(p)=g} x_p <= y_g`` (columns needing no first part share one
    always-open pseudo part, which is valid: at most one pair per axis), the caps, y binary.
    The subproblem separates by part::

        L(λ, σ) = Σ_a λ_a + V_free + min_{S within the caps} Σ_{g ∈ S} V_g
        V_g = Σ_a min(0, min_{c: p1(c)=g} D[a, c] − λ_a + σ_{a, p2(c)})   (first parts)
        V_r = −Σ_a σ_ar                                                   (second parts)

    Weak duality: L(λ, σ) <= the optimum for every λ and σ >= 0 (the subproblem has the
    integrality property, so max L is the LP bound of the model). Forcing part g open gives
    the bound ``L_g`` (the best selection that contains g); forcing pair (a, c) open also
    forces its parts and replaces the axis's term, adding ``R_ac − min(0, V_{a, p1(c)})``.
    A pair whose forced bound exceeds UB (the value of a known solution) is in no solution of
    value <= UB, hence in no optimal solution: it is removed. Rounds repeat on the reduced
    matrix; every solution of value <= UB survives each round, so the optimum is kept.
    """

    def __init__(self, D, p1, p2, kinds, caps):
        self.n = D.shape[0]
        self.G = len(kinds)
        self.kinds, self.caps = kinds, caps
        self.is_p2 = np.zeros(self.G, bool)
        self.is_p2[p2[p2 >= 0]] = True
        self._set(D, p1, p2, np.arange(D.shape[1]))

    def _set(self, D, p1, p2, col_id):
        G = self.G
        key = np.where(p1 >= 0, p1, G)  # G: the pseudo part of columns needing no first part
        o = np.argsort(key, kind="stable")
        self.D, self.p1, self.p2, self.col_id = D[:, o], p1[o], p2[o], col_id[o]
        k = key[o]
        C = len(k)
        self.starts = np.flatnonzero(np.r_[True, k[1:] != k[:-1]]) if C else np.zeros(0, int)
        self.seg_part = k[self.starts]
        self.seg_of_col = np.repeat(np.arange(len(self.starts)), np.diff(np.r_[self.starts, C]))
        self.singleton = len(self.starts) == C
        self.has_p2 = bool((p2 >= 0).any())
        if self.has_p2:
            p2i = np.where(p2[o] >= 0, p2[o], G)
            self.P2 = sp.csr_matrix((np.ones(C), (np.arange(C), p2i)), shape=(C, G + 1))
            self.p2i = p2i

    def evaluate(self, lam, sig):
        G = self.G
        Rp = self.D - lam[:, None]
        if self.has_p2:
            Rp += np.c_[sig, np.zeros(self.n)][:, self.p2i]
        V = Rp if self.singleton else np.minimum.reduceat(Rp, self.starts, axis=1)
        seg_val = np.minimum(V, 0.0).sum(axis=0)
        free_seg = self.seg_part == G
        val = np.zeros(G)
        val[self.seg_part[~free_seg]] = seg_val[~free_seg]
        if self.has_p2:
            val -= sig.sum(axis=0)  # σ is zero outside the second parts
        free_val = float(seg_val[free_seg].sum())
        sel = _greedy(val, self.kinds, self.caps)
        L = float(lam.sum() + free_val + val[sel].sum())
        return {
            "L": L,
            "Rp": Rp,
            "V": V,
            "val": val,
            "sel": sel,
            "free_val": free_val,
            "base": float(lam.sum() + free_val),
        }

    def subgradient(self, ev):
        open_part = np.r_[np.zeros(self.G, bool), True]
        open_part[ev["sel"]] = True
        open_seg = open_part[self.seg_part]
        V = ev["V"]
        g_lam = 1.0 - (V[:, open_seg] < 0).sum(axis=1)
        g_sig = None
        if self.has_p2:
            Vx = V[:, self.seg_of_col] if not self.singleton else V
            x = (ev["Rp"] <= Vx) & (Vx < 0) & open_seg[self.seg_of_col][None, :]
            g_sig = np.asarray(self.P2.T @ x.T.astype(float)).T[:, : self.G].copy()
            g_sig -= open_part[None, : self.G]
            g_sig[:, ~self.is_p2] = 0.0
        return g_lam, g_sig

    def pair_bounds(self, ev):
        """Forced bound of every working pair (n, C_work)."""
        G, val = self.G, ev["val"]
        Lg = np.full(G + 1, np.inf)
        Lg[G] = ev["L"]
        Lg[ev["sel"]] = ev["L"]
        not_sel = np.ones(G, bool)
        not_sel[ev["sel"]] = False
        for k in (MOTOR, REDUCER):
            mask = not_sel & (self.kinds == k)
            if not mask.any():
                continue
            sel_k = _greedy(val, self.kinds, self.caps, total_less=1, kind_less=k)
            if sel_k is not None:
                Lg[:G][mask] = ev["base"] + val[sel_k].sum() + val[mask]
        p1i = np.where(self.p1 >= 0, self.p1, G)
        part_b = Lg[p1i]
        if self.has_p2:
            part_b = np.maximum(part_b, Lg[self.p2i])
        V = ev["V"] if self.singleton else ev["V"][:, self.seg_of_col]
        return part_b[None, :] + (ev["Rp"] - np.minimum(V, 0.0))

    def shrink(self, keep_pair):
        D = np.where(keep_pair, self.D, np.inf)
        alive = np.isfinite(D).any(axis=0)
        self._set(D[:, alive], self.p1[alive], self.p2[alive], self.col_id[alive])

    def run(
        self, UB, lam, sig, n_cols, max_iter=3000, fix_every=25, patience=150, time_budget_s=None
    ):
        """Subgradient ascent (Polyak steps towards UB, halved after 50 steps without
        progress), shrinking the working matrix every ``fix_every`` steps; stops when L
        reaches UB, after ``patience`` steps without real progress, or at the budget.
        Returns (best L, λ, σ, kept pairs as an (n, n_cols) mask over the original columns)."""
        t_end = None if time_budget_s is None else time.perf_counter() + time_budget_s
        tol = 1e-9 * (1.0 + abs(UB))
        best = (-np.inf, lam.copy(), sig.copy())
        theta, stall, last_progress, ref = 2.0, 0, 0, -np.inf
        for it in range(max_iter):
            ev = self.evaluate(lam, sig)
            if ev["L"] > best[0]:
                best, stall = (ev["L"], lam.copy(), sig.copy()), 0
            else:
                stall += 1
                if stall >= 50:
                    theta, stall = theta / 2, 0
            if best[0] > ref + 1e-6 * (UB - ref if np.isfinite(ref) else 1.0):
                ref, last_progress = best[0], it
            if (
                UB - best[0] <= tol
                or theta < 1e-5
                or it - last_progress > patience
                or (t_end is not None and time.perf_counter() > t_end)
            ):
                break
            if (it + 1) % fix_every == 0:
                ev_b = self.evaluate(best[1], best[2])
                self.shrink(self.pair_bounds(ev_b) <= UB + tol)
                continue
            g_lam, g_sig = self.subgradient(ev)
            gg = float(g_lam @ g_lam) + (float((g_sig**2).sum()) if g_sig is not None else 0)
            if gg == 0.0:  # the relaxed solution is feasible and complementary: L is exact
                break
            step = theta * (UB - ev["L"]) / gg
            lam = lam + step * g_lam
            if g_sig is not None:
                sig = np.maximum(sig + step * g_sig, 0.0)
        self.iterations = it + 1
        _, lam, sig = best
        ev = self.evaluate(lam, sig)
        keep = np.isfinite(self.D) & (self.pair_bounds(ev) <= UB + tol)
        full = np.zeros((self.n, n_cols), dtype=bool)
        full[:, self.col_id] = keep
        return ev["L"], lam, sig, full


@dataclass
class _EnergyOut:
    solve: _Solve  # the reduced MILP's solve (status, gap in J)
    open_groups: np.ndarray  # the best part set found (MILP or local search)
    lam: tuple | None  # Lagrange multipliers (λ, σ), to start the next K
    stats: dict


def _min_energy(
    st: _Structure,
    caps: dict,
    start: np.ndarray,
    deadline,
    mip_rel_gap,
    verbose,
    lam0=None,
    exact_fixing=True,
    linking="per_axis",
) -> _EnergyOut:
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
    open_ub = _local_search(st, Dp, caps, start)
    best_ub = st.best_columns(open_ub)
    if (best_ub < 0).any():  # the search only moves to better sets; start covers every row
        raise SolverError("internal: the local search lost coverage", "heuristic")
    UB = float(D[np.arange(n), best_ub].sum())
    stats = {"ub_heuristic": UB * scale, "heuristic_s": round(time.perf_counter() - t0, 4)}
    t1 = time.perf_counter()
    if exact_fixing:
        lam = D[np.arange(n), best_ub].copy() if lam0 is None else lam0[0].copy()
        sig = np.zeros((n, st.n_groups)) if lam0 is None else lam0[1].copy()
        lag = _Lagrangian(D, st.p1, st.p2, st.group_kind, caps)
        budget = None if deadline is None else 0.3 * max(deadline - time.perf_counter(), 0)
        L, lam, sig, keep_pair = lag.run(UB, lam, sig, D.shape[1], time_budget_s=budget)
        lam = (lam, sig)
        stats["lagrangian_iterations"] = lag.iterations
    else:
        L, lam, keep_pair = -np.inf, None, finite.copy()
    keep_pair[np.arange(n), best_ub] = True  # the heuristic's solution always stays
    stats.update(
        lower_bound=L * scale,
        fixing_s=round(time.perf_counter() - t1, 4),
        milp_pairs=int(keep_pair.sum()),
        milp_columns=int(keep_pair.any(axis=0).sum()),
    )
    # the reduced MILP (parts not touched by any kept pair are irrelevant: dropped)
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
        cons += _cap_constraints(y, st.group_kind[used], caps)
    # HiGHS treats objective changes below ~1e-6 as noise and its relative gap is taken
    # against max(1, |objective|): the objective is rescaled so that the heuristic's excess
    # reads 1000, and the stopping rule is the absolute gap mip_rel_gap × total energy.
    f = 1000.0 / UB if UB > 0 else 1.0
    prob = cp.Problem(cp.Minimize((f * D[pr, pc]) @ x), cons)
    x0 = (pc == best_ub[pr]).astype(float)
    y0 = open_ub[used].astype(float) if len(used) else None
    s = _run_highs(
        prob, y, len(used), _opts(deadline, 0.0, mip_rel_gap * f), verbose, start=[(x, x0), (y, y0)]
    )  # the heuristic's solution as incumbent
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
        s.gap *= scale / f  # → J
    return _EnergyOut(s, open_g, lam, stats)


# ---------------------------------------------------------------------------------------------
# One machine, one count kind
# ---------------------------------------------------------------------------------------------


class _Machine:
    """Checked inputs + presolved structure for one machine and one count kind."""

    def __init__(
        self,
        feasible,
        energy,
        unit_motor,
        unit_reducer,
        *,
        count,
        weights,
        allow_uncovered,
        presolve,
        where,
    ):
        count = _check_count(count)
        feasible, energy, unit_motor, unit_reducer, weights = _check_matrices(
            feasible, energy, unit_motor, unit_reducer, weights, where
        )
        self.feasible, self.energy, self.weights = feasible, energy, weights
        self.unit_motor, self.unit_reducer, self.count = unit_motor, unit_reducer, count
        n_axes = feasible.shape[0]
        covered = feasible.any(axis=1)
        self.uncovered = [int(a) for a in np.flatnonzero(~covered)]
        if self.uncovered and not allow_uncovered:
            raise InfeasibleError(
                f"{len(self.uncovered)} of {n_axes} axes have no feasible unit: axes "
                f"{self.uncovered} (pass allow_uncovered=True to assign the others)"
            )
        self.rows = np.flatnonzero(covered)
        self.st = _structure_for(
            count,
            feasible[self.rows],
            energy[self.rows],
            weights[self.rows],
            unit_motor,
            unit_reducer,
        )
        if presolve:
            _presolve(self.st)
        self.stages: list[dict] = []

    def min_count(self, deadline, verbose) -> tuple[_Solve, int]:
        s = _min_parts(self.st, {}, np.ones(self.st.n_groups), deadline, verbose)
        self.stages.append(
            {
                "stage": "count",
                "status": s.status,
                "milp_s": round(s.seconds, 4),
                "milp_variables": s.n_variables,
            }
        )
        if s.open_groups is None:
            raise SolverError("the fewest-units MILP returned no solution", s.status)
        return s, int(s.open_groups.sum())

    def min_energy(self, K, start, deadline, mip_rel_gap, verbose, lam0=None) -> _EnergyOut:
        out = _min_energy(self.st, {"total": K}, start, deadline, mip_rel_gap, verbose, lam0)
        self.stages.append({"stage": f"energy K={K}", "status": out.solve.status, **out.stats})
        return out

    def assignment_of(self, open_groups) -> np.ndarray:
        best = self.st.best_columns(open_groups)
        assignment = np.full(self.feasible.shape[0], -1, dtype=np.int64)
        assignment[self.rows] = self.st.unit[np.arange(len(self.rows)), best]
        return assignment

    def result(self, assignment, statuses, gap, n_variables) -> AssignmentResult:
        idx = np.flatnonzero(assignment >= 0)
        axis_e = np.full(assignment.shape, np.nan)
        axis_e[idx] = self.energy[idx, assignment[idx]]
        units = sorted({int(u) for u in assignment[idx]})
        return AssignmentResult(
            count=self.count_of(units),
            units=units,
            assignment=[int(u) for u in assignment],
            energy_J=float(np.dot(self.weights[idx], axis_e[idx])),
            solver_status=list(statuses),
            optimal=all(_is_optimal(s) for s in statuses),
            mip_gap=gap,
            n_variables=n_variables,
            count_kind=self.count,
            uncovered=list(self.uncovered),
            axis_energy_J=[float(e) for e in axis_e],
            motors=sorted({self.unit_motor[u] for u in units}),
            reducers=sorted({self.unit_reducer[u] for u in units} - {None}),
            presolve={**self.st.stats, "stages": list(self.stages)},
        )

    def count_of(self, units) -> int:
        if self.count == "units":
            return len(units)
        m = {self.unit_motor[u] for u in units}
        r = {self.unit_reducer[u] for u in units} - {None}
        return {"motors": len(m), "reducers": len(r), "parts": len(m) + len(r)}[self.count]

    def energy_result(self, out: _EnergyOut, statuses) -> AssignmentResult:
        a = self.assignment_of(out.open_groups)
        r = self.result(a, statuses, None, out.solve.n_variables)
        if out.solve.gap is not None:
            r.mip_gap = out.solve.gap / max(abs(r.energy_J), 1e-300)
        return r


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
        ``False`` (and no cap) stops after the count stage: the assignment is then the best
        for the parts that stage found, not the best over all minimum-count part sets.
    time_limit_s : float, optional
        Wall-clock budget of the HiGHS solves together [s]. A solve stopped by it keeps its
        best solution (or the local-search one); ``optimal`` is then False and its status
        says ``user_limit``.
    allow_uncovered : bool
        Axes with no feasible unit raise ``InfeasibleError`` (listing them) unless True; then
        they get ``-1`` and appear in ``uncovered``.
    mip_rel_gap : float
        HiGHS stopping gap of the energy stage, relative to the total machine energy.
    presolve : bool
        Exact column/pair presolve (merging units is always done). Off only for testing.
    verbose : bool
        Print the HiGHS logs.

    Returns
    -------
    AssignmentResult

    Raises
    ------
    InfeasibleError
        An axis has no feasible unit, or ``max_units`` is below the least count possible.
    SolverError
        The count stage returned no solution at all (its status is attached).

    Examples
    --------
    >>> import numpy as np
    >>> feasible = np.array([[1, 1, 0], [0, 1, 1], [1, 0, 1]], bool)
    >>> energy = np.array([[1.0, 2.0, 0.0], [0.0, 2.0, 1.0], [1.0, 0.0, 3.0]])
    >>> r = fewest_units(feasible, energy, ["M1", "M2", "M3"], [None, None, "G1"])
    >>> r.count, r.assignment, r.energy_J
    (2, [0, 2, 0], 3.0)
    """
    deadline = _deadline(time_limit_s)
    max_units = _check_cap(max_units, "max_units")
    m = _Machine(
        feasible,
        energy,
        unit_motor,
        unit_reducer,
        count=count,
        weights=weights,
        allow_uncovered=allow_uncovered,
        presolve=presolve,
        where="fewest_units",
    )
    if len(m.rows) == 0:
        return m.result(np.full(m.feasible.shape[0], -1), ["closed_form"], 0.0, 0)
    s1, k_min = m.min_count(deadline, verbose)
    statuses = [f"count: {s1.status}"]
    if max_units is not None and max_units < k_min:
        proven = "" if _is_optimal(s1.status) else f" (not proven: {s1.status})"
        raise InfeasibleError(
            f"no assignment uses at most {max_units} distinct {count}; the least possible "
            f"is {k_min}{proven}"
        )
    if max_units is None and not lexicographic:
        return m.result(m.assignment_of(s1.open_groups), statuses, s1.gap, s1.n_variables)
    if max_units is not None:
        free = _free_solution(m, deadline, verbose)
        if max_units >= free.count:  # every axis can take its own best unit
            statuses.append(f"energy: {free.solver_status[-1]}")
            return m.result(np.asarray(free.assignment), statuses, 0.0, free.n_variables)
    K = k_min if max_units is None else max_units
    out = m.min_energy(K, s1.open_groups, deadline, mip_rel_gap, verbose)
    statuses.append(f"energy: {out.solve.status}")
    return m.energy_result(out, statuses)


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
    verbose: bool = False,
    progress=None,
) -> list[TradeoffPoint]:
    """The curve "at most K distinct parts → least machine energy".

    ``progress``: optional callable ``progress(done, total)`` called after each K.

    ``counts`` are the caps K to evaluate (default: K_min … max(A, K_free), where K_min is the
    fewest parts possible and K_free the fewest with which every axis takes its own best
    unit). Points with K >= K_free are known in closed form (Σ_a min_u w_a E[a, u]) and cost
    no solve; those below K_min are returned with status ``"infeasible"`` and NaN energy. The
    others are solved in increasing K, each started from the previous solution (and its
    Lagrange multipliers), and a point never gets worse than the previous one (whose solution
    is feasible for the larger K): the curve is non-increasing by construction.

    Other parameters as in :func:`fewest_units`; ``time_limit_s`` bounds the whole sweep.
    """
    deadline = _deadline(time_limit_s)
    m = _Machine(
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
    free = _free_solution(m, deadline, verbose)
    k_free = free.count
    if counts is None:
        ks = list(range(k_min, max(n_cov, k_free) + 1))
    else:
        ks = sorted({int(_check_cap(k, "counts")) for k in counts})
    points: list[TradeoffPoint] = []
    prev: TradeoffPoint | None = None
    start, lam = s1.open_groups, None
    for K in ks:
        if K < k_min:
            points.append(TradeoffPoint(K, float("nan"), [], "infeasible"))
            continue
        if K >= k_free:
            pt = TradeoffPoint(
                K,
                free.energy_J,
                free.units,
                free.solver_status[-1],
                free.count,
                free.assignment,
                free.mip_gap,
            )
        else:
            out = m.min_energy(K, start, deadline, mip_rel_gap, verbose, lam)
            r = m.energy_result(out, [out.solve.status])
            pt = TradeoffPoint(
                K, r.energy_J, r.units, out.solve.status, r.count, r.assignment, r.mip_gap
            )
            start, lam = out.open_groups, out.lam
        if prev is not None and pt.energy_J > prev.energy_J:
            # the K-1 solution is feasible for K: keep it (only a stopped solve gets here)
            pt = TradeoffPoint(
                K, prev.energy_J, prev.units, pt.status, prev.count, prev.assignment, pt.mip_gap
            )
        points.append(pt)
        prev = pt
        if progress is not None:
            progress(len(points), len(ks))
    return points


def _free_solution(m: _Machine, deadline, verbose) -> AssignmentResult:
    """Every axis its own best unit, with the fewest parts among tied optima.

    The least energy with no cap is Σ_a min_u w_a E[a, u]; the fewest parts that reach it
    solve a set cover over each axis's minimisers (a closed form when they are unique).
    """
    cost = m.st.cost
    row_min = cost.min(axis=1, keepdims=True)
    ties = cost <= row_min + 1e-12 * np.abs(row_min)
    if (ties.sum(axis=1) == 1).all() or m.st.n_groups == 0:
        open_g = np.zeros(m.st.n_groups, bool)
        cols = np.argmax(ties, axis=1)
        for p in (m.st.p1[cols], m.st.p2[cols]):
            open_g[p[p >= 0]] = True
        return m.result(m.assignment_of(open_g), ["closed_form"], 0.0, 0)
    tied = _Structure(
        np.where(ties, cost, np.inf), m.st.unit, m.st.p1, m.st.p2, m.st.group_kind, m.st.group_name
    )
    s = _min_parts(tied, {}, np.ones(tied.n_groups), deadline, verbose)
    if s.open_groups is None:
        raise SolverError("the fewest-units MILP over the per-axis optima failed", s.status)
    status = "closed_form" if _is_optimal(s.status) else s.status
    return m.result(m.assignment_of(s.open_groups), [status], 0.0, s.n_variables)


__all__ = [
    "COUNTS",
    "DEFAULT_MIP_REL_GAP",
    "AssignmentResult",
    "Count",
    "TradeoffPoint",
    "fewest_units",
    "tradeoff",
]
