"""Fewest part numbers when a unit is motor + gearbox + drive (issue 20: drives chosen with
the pair, ``--count parts``).

The main solver (:mod:`mdsel.assign.milp`) merges units into columns of at most two parts;
a drive chosen with the pair is a third. Here the plain model, without that presolve, over
the feasible (axis, unit) pairs ``p`` (sparse) and one binary ``y_g`` per part (a motor, a
gearbox or a drive part number; direct drive needs no gearbox)::

    count stage:   min Σ_g y_g
    energy stage:  min Σ_p w_a E_p x_p,  Σ_g y_g <= K
    both:          Σ_{p ∈ a} x_p = 1  (every axis),   x_p <= y_g  for every part g of p

``x_p ∈ [0, 1]`` need not be integer: once ``y`` is binary an axis may only use units whose
parts are all stocked, and the assignment is read from ``y`` in closed form (each axis its
cheapest such unit; ties: the lowest unit index). Exact; sized for the shipped machines
(axes × units of a few thousand pairs), not for the 200-axis benchmark.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import scipy.sparse as sp

from mdsel.assign.milp.exact import highs_options, run_highs
from mdsel.assign.milp.results import AssignmentResult, SweepPoint
from mdsel.exceptions import InfeasibleError, SolverError


class Triple:
    """A machine whose units each name up to three parts (``None``: no such part)."""

    def __init__(self, feasible, energy, unit_parts: Sequence[Sequence[str | None]], weights=None):
        self.feasible = np.asarray(feasible, bool)
        self.energy = np.asarray(energy, float)
        n_axes = self.feasible.shape[0]
        self.w = np.ones(n_axes) if weights is None else np.asarray(weights, float)
        bad = np.flatnonzero(~self.feasible.any(axis=1))
        if bad.size:
            raise InfeasibleError(f"axes {list(bad)} have no feasible unit")
        tagged = [[(k, n) for k, n in enumerate(u) if n is not None] for u in unit_parts]
        self.names = sorted({t for u in tagged for t in u})
        g = {t: i for i, t in enumerate(self.names)}
        self.parts = [[g[t] for t in u] for u in tagged]  # per unit, its part indices
        self.pr, self.pc = np.nonzero(self.feasible)
        self.cost = self.w[self.pr] * self.energy[self.pr, self.pc]
        self.G = len(self.names)

    def _model(self, objective: str, K: int | None):
        import cvxpy as cp

        P = len(self.pr)
        x = cp.Variable(P, nonneg=True, name="x")
        y = cp.Variable(self.G, boolean=True, name="y")
        rows = sp.csr_matrix(
            (np.ones(P), (self.pr, np.arange(P))), shape=(self.feasible.shape[0], P)
        )
        ent = [(p, g) for p, u in enumerate(self.pc) for g in self.parts[u]]
        cons = [rows @ x == 1]
        if ent:
            ep, eg = np.array(ent).T
            E = sp.csr_matrix((np.ones(len(ep)), (np.arange(len(ep)), ep)), shape=(len(ep), P))
            cons.append(E @ x <= y[eg])
        if K is not None:
            cons.append(cp.sum(y) <= K)
        f = 1000.0 / max(float(self.cost.sum()), 1e-300)  # HiGHS gaps against |objective|
        obj = cp.sum(y) if objective == "count" else (f * self.cost) @ x
        return cp.Problem(cp.Minimize(obj), cons), y

    def solve(self, objective: str, K: int | None, deadline=None):
        prob, y = self._model(objective, K)
        s = run_highs(prob, y, self.G, highs_options(deadline, 1e-9, 1e-6), False)
        if s.open_groups is None:
            raise SolverError(f"the fewest-parts MILP ({objective} stage) failed", s.status)
        return s

    def assignment_of(self, open_g: np.ndarray) -> np.ndarray:
        ok = np.array([all(open_g[g] for g in u) for u in self.parts], bool)
        c = np.where(self.feasible & ok[None, :], self.w[:, None] * self.energy, np.inf)
        best = np.argmin(c, axis=1)
        return np.where(np.isfinite(c[np.arange(c.shape[0]), best]), best, -1)

    def result(self, a: np.ndarray, statuses: list[str]) -> AssignmentResult:
        units = sorted({int(u) for u in a if u >= 0})
        used = sorted({g for u in units for g in self.parts[u]})
        axis_e = [float(self.energy[i, u]) for i, u in enumerate(a)]
        return AssignmentResult(
            count=len(used),
            units=units,
            assignment=[int(u) for u in a],
            energy_J=float(np.dot(self.w, axis_e)),
            solver_status=statuses,
            optimal=all(s.split(": ")[-1] == "optimal" for s in statuses),
            mip_gap=None,
            n_variables=len(self.pr) + self.G,
            count_kind="parts",
            axis_energy_J=axis_e,
            motors=sorted({self.names[g][1] for g in used if self.names[g][0] == 0}),
            reducers=sorted({self.names[g][1] for g in used if self.names[g][0] == 1}),
            presolve={"parts": self.G, "pairs": len(self.pr), "drives": sorted(
                {self.names[g][1] for g in used if self.names[g][0] == 2})},
        )  # fmt: skip


def fewest_parts(
    feasible, energy, unit_parts, *, max_units: int | None = None, weights=None
) -> AssignmentResult:
    """Fewest motor + gearbox + drive part numbers over the axes, then the least energy
    with that many (``max_units``: the least energy with at most that many). ``unit_parts``:
    per unit (motor, gearbox or None, drive). :class:`InfeasibleError` where an axis has no
    feasible unit or the cap is below the fewest possible."""
    t = Triple(feasible, energy, unit_parts, weights)
    s1 = t.solve("count", None)
    k_min = int(s1.open_groups.sum())
    if max_units is not None and max_units < k_min:
        raise InfeasibleError(
            f"no assignment uses at most {max_units} distinct parts; the least possible is {k_min}"
        )
    K = k_min if max_units is None else max_units
    s2 = t.solve("energy", K)
    return t.result(
        t.assignment_of(s2.open_groups), [f"count: {s1.status}", f"energy: {s2.status}"]
    )


def tradeoff_parts(
    feasible, energy, unit_parts, *, weights=None, progress=None
) -> list[SweepPoint]:
    """ "At most K part numbers → least machine energy", K from the fewest possible until
    every axis takes its own best unit (each K one energy-stage solve)."""
    t = Triple(feasible, energy, unit_parts, weights)
    k_min = int(t.solve("count", None).open_groups.sum())
    free = t.assignment_of(np.ones(t.G, bool))
    k_free = t.result(free, []).count
    out = []
    for i, K in enumerate(range(k_min, k_free + 1)):
        s = t.solve("energy", K) if K < k_free else None
        a = free if s is None else t.assignment_of(s.open_groups)
        r = t.result(a, [])
        out.append(
            SweepPoint(
                K, r.energy_J, r.units, s.status if s else "closed_form", r.count, r.assignment
            )
        )
        if progress is not None:
            progress(i + 1, k_free - k_min + 1)
    return out


__all__ = ["Triple", "fewest_parts", "tradeoff_parts"]
