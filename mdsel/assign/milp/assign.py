"""The fewest distinct parts that cover every axis of a machine, then the least energy."""

from __future__ import annotations

import time
from collections.abc import Sequence

import numpy as np

from mdsel.assign.milp.energy import EnergyOut, min_energy
from mdsel.assign.milp.exact import DEFAULT_MIP_REL_GAP, Solve, min_parts
from mdsel.assign.milp.parts import (
    Count,
    Structure,
    check_cap,
    check_count,
    check_matrices,
    structure_for,
)
from mdsel.assign.milp.presolve import presolve as run_presolve
from mdsel.assign.milp.results import AssignmentResult
from mdsel.exceptions import InfeasibleError, SolverError


class Machine:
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
        count = check_count(count)
        feasible, energy, unit_motor, unit_reducer, weights = check_matrices(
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
        self.st = structure_for(
            count,
            feasible[self.rows],
            energy[self.rows],
            weights[self.rows],
            unit_motor,
            unit_reducer,
        )
        if presolve:
            run_presolve(self.st)
        self.stages: list[dict] = []

    def min_count(self, deadline, verbose) -> tuple[Solve, int]:
        s = min_parts(self.st.for_count(), {}, np.ones(self.st.n_groups), deadline, verbose)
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

    def min_energy(self, K, start, deadline, mip_rel_gap, verbose, lam0=None) -> EnergyOut:
        out = min_energy(self.st, {"total": K}, start, deadline, mip_rel_gap, verbose, lam0)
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
            optimal=all(is_optimal(s) for s in statuses),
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

    def energy_result(self, out: EnergyOut, statuses) -> AssignmentResult:
        a = self.assignment_of(out.open_groups)
        r = self.result(a, statuses, None, out.solve.n_variables)
        if out.solve.gap is not None:
            r.mip_gap = out.solve.gap / max(abs(r.energy_J), 1e-300)
        return r


def is_optimal(status: str) -> bool:
    return status.split(": ")[-1] in ("optimal", "closed_form")


def deadline_of(time_limit_s: float | None) -> float | None:
    return None if time_limit_s is None else time.perf_counter() + float(time_limit_s)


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
    deadline = deadline_of(time_limit_s)
    max_units = check_cap(max_units, "max_units")
    m = Machine(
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
        proven = "" if is_optimal(s1.status) else f" (not proven: {s1.status})"
        raise InfeasibleError(
            f"no assignment uses at most {max_units} distinct {count}; the least possible "
            f"is {k_min}{proven}"
        )
    if max_units is None and not lexicographic:
        return m.result(m.assignment_of(s1.open_groups), statuses, s1.gap, s1.n_variables)
    if max_units is not None:
        free = free_solution(m, deadline, verbose)
        if max_units >= free.count:  # every axis can take its own best unit
            statuses.append(f"energy: {free.solver_status[-1]}")
            return m.result(np.asarray(free.assignment), statuses, 0.0, free.n_variables)
    K = k_min if max_units is None else max_units
    out = m.min_energy(K, s1.open_groups, deadline, mip_rel_gap, verbose)
    statuses.append(f"energy: {out.solve.status}")
    return m.energy_result(out, statuses)


def free_solution(m: Machine, deadline, verbose) -> AssignmentResult:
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
    tied = Structure(
        np.where(ties, cost, np.inf), m.st.unit, m.st.p1, m.st.p2, m.st.group_kind, m.st.group_name
    )
    s = min_parts(tied, {}, np.ones(tied.n_groups), deadline, verbose)
    if s.open_groups is None:
        raise SolverError("the fewest-units MILP over the per-axis optima failed", s.status)
    status = "closed_form" if is_optimal(s.status) else s.status
    return m.result(m.assignment_of(s.open_groups), [status], 0.0, s.n_variables)
