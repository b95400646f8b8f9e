"""A component pool shared by several machines: which motors and reducers to stock.

Procurement's question (design brief): "which small set of motors and reducers should we
stock so that all axes of these machines are covered?" — and, within a given pool size, which
set costs the least energy over what is built. Each machine brings its own candidate units
(an axes × units feasibility and energy matrix, as for :func:`mdsel.assign.milp.fewest_units`)
and its production volume; units are identified across machines by their (motor, reducer)
names, so the same part number stocked once serves every machine that can use it.

The MILP is the energy stage of :mod:`mdsel.assign.milp` over all axes of all machines:
binary ``z_g`` per stocked part, every axis assigned one unit whose motor and reducer are
both stocked, minimising Σ_machines weight × Σ_axes energy, with caps on the number of parts,
motors and reducers. The same exact presolve, local search and Lagrangian fixing apply.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from mdsel.assign.milp.assign import deadline_of, is_optimal
from mdsel.assign.milp.energy import min_energy
from mdsel.assign.milp.exact import DEFAULT_MIP_REL_GAP, min_parts
from mdsel.assign.milp.parts import (
    MOTOR,
    REDUCER,
    Structure,
    check_cap,
    check_matrices,
    collapse,
    part_index,
)
from mdsel.assign.milp.presolve import presolve
from mdsel.exceptions import InfeasibleError, InputError, SolverError


@dataclass
class MachineDemand:
    """What one machine needs from the pool.

    Attributes
    ----------
    name : str
        Machine name (unique within a pool design).
    weight : float
        Units of this machine built per year (or any non-negative volume weight) [-]; the
        objective is Σ weight × machine energy per cycle.
    feasible : (A, U) array of bool
        ``feasible[a, u]``: candidate unit ``u`` can drive axis ``a`` of this machine.
    energy : (A, U) array of float
        Energy per cycle of unit ``u`` on axis ``a`` [J] (only feasible entries are read).
    unit_motor, unit_reducer : sequences of length U
        Part names of each candidate unit (``None`` reducer = direct drive).
    axis_names : sequence of str, optional
        Names of the A axes (default ``"a0"``, ``"a1"``, …).
    """

    name: str
    weight: float
    feasible: np.ndarray
    energy: np.ndarray
    unit_motor: Sequence[str]
    unit_reducer: Sequence[str | None]
    axis_names: Sequence[str] | None = None


@dataclass
class PoolResult:
    """The stocked parts and what every axis of every machine uses.

    Attributes
    ----------
    motors, reducers : list of str
        Parts to stock (only those some axis uses).
    assignment : dict
        ``assignment[machine][axis] = (motor, reducer)`` (reducer ``None``: direct drive).
    unit_index : dict
        ``unit_index[machine]`` = per axis, the index of the chosen unit in that machine's
        candidate list.
    weighted_energy_J : float
        Σ_machines weight × Σ_axes energy per cycle [J] (the objective).
    machine_energy_J : dict
        Per machine, Σ_axes energy per cycle [J] (unweighted).
    n_parts : int
        ``len(motors) + len(reducers)``.
    solver_status : list of str
        Status of every stage (``"count: optimal"``, ``"energy: optimal"``), or
        ``["energy: closed_form"]`` when every axis's own best unit fits the caps.
    optimal : bool
        Every stage returned optimal (the energy within ``mip_rel_gap``).
    mip_gap : float or None
        Gap of the energy stage relative to the weighted energy [-].
    presolve : dict
        Sizes and times of the presolve and of each stage.
    """

    motors: list[str]
    reducers: list[str]
    assignment: dict[str, dict[str, tuple[str, str | None]]]
    unit_index: dict[str, list[int]]
    weighted_energy_J: float
    machine_energy_J: dict[str, float]
    n_parts: int
    solver_status: list[str]
    optimal: bool
    mip_gap: float | None
    presolve: dict = field(default_factory=dict)


def _check_machines(machines: Sequence[MachineDemand]):
    if not machines:
        raise InputError("design_pool needs at least one machine")
    names = [m.name for m in machines]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"machine names must be unique; repeated: {dup}")
    checked = []
    for m in machines:
        where = f"machine {m.name!r}"
        w = float(m.weight)
        if not (np.isfinite(w) and w >= 0):
            raise InputError(f"weight must be finite and >= 0, got {m.weight!r}", where)
        feas, en, um, ur, _ = check_matrices(
            m.feasible, m.energy, m.unit_motor, m.unit_reducer, None, where
        )
        axes = (
            [f"a{i}" for i in range(feas.shape[0])]
            if m.axis_names is None
            else [str(a) for a in m.axis_names]
        )
        if len(axes) != feas.shape[0] or len(set(axes)) != len(axes):
            raise InputError(f"axis_names must be {feas.shape[0]} distinct names", where)
        bad = np.flatnonzero(~feas.any(axis=1))
        if len(bad):
            raise InfeasibleError(
                f"machine {m.name!r}: axes {[axes[i] for i in bad]} have no feasible unit"
            )
        checked.append((m.name, w, feas, en, um, ur, axes))
    return checked


def _pool_structure(checked) -> tuple[Structure, list]:
    """All axes of all machines as rows; columns are the distinct (motor, reducer) pairs."""
    keys: list = []
    index: dict = {}
    blocks = []
    for name, w, feas, en, um, ur, axes in checked:
        k_list, e_col, unit = collapse(feas, en, list(zip(um, ur, strict=True)))
        for k in k_list:
            if k not in index:
                index[k] = len(keys)
                keys.append(k)
        blocks.append((name, w, axes, [index[k] for k in k_list], e_col, unit))
    C = len(keys)
    n = sum(len(b[2]) for b in blocks)
    cost = np.full((n, C), np.inf)
    unit = np.full((n, C), -1, dtype=np.int64)
    rows = []
    r0 = 0
    for name, w, axes, cols, e_col, u in blocks:
        r1 = r0 + len(axes)
        fin = np.isfinite(e_col)
        cost[r0:r1, cols] = np.where(fin, w * np.where(fin, e_col, 0.0), np.inf)
        unit[r0:r1, cols] = u
        rows += [(name, a) for a in axes]
        r0 = r1
    p1, p2, kind, names = part_index(keys)
    st = Structure(cost, unit, p1, p2, kind, names)
    return st, rows


def design_pool(
    machines: Sequence[MachineDemand],
    max_parts: int | None,
    *,
    max_motors: int | None = None,
    max_reducers: int | None = None,
    time_limit_s: float | None = None,
    mip_rel_gap: float = DEFAULT_MIP_REL_GAP,
    verbose: bool = False,
) -> PoolResult:
    """Choose the motors and reducers to stock for several machines, least weighted energy.

    Every axis of every machine gets one of its feasible units whose motor and reducer are
    both stocked; the pool holds at most ``max_parts`` parts (motors + reducers; direct drive
    needs no reducer), at most ``max_motors`` motors and ``max_reducers`` reducers (``None``:
    no cap). Among such pools the one of least Σ_machines weight × Σ_axes energy is returned
    (optimal within ``mip_rel_gap`` of that total). Only parts some axis uses are reported.

    Parameters
    ----------
    machines : sequence of MachineDemand
        The machines, each with its own candidate units, matched across machines by
        (motor, reducer) names.
    max_parts, max_motors, max_reducers : int or None
        Caps on the pool. With no cap at all every axis simply takes its best unit.
    time_limit_s : float, optional
        Wall-clock budget of the solves [s]; a stopped solve is reported (``optimal`` False).
    mip_rel_gap : float
        Stopping gap of the energy stage, relative to the total weighted energy [-].
    verbose : bool
        Print the HiGHS logs.

    Returns
    -------
    PoolResult

    Raises
    ------
    InfeasibleError
        An axis has no feasible unit, or the caps are too tight: the message states the
        least number of parts (or motors / reducers) that covers every axis.
    SolverError
        A solve returned no solution at all.

    Examples
    --------
    Two machines, one built 1000 times a year and one 10 times. One motor M1 covers every
    axis of both, but the high-volume machine's first axis spends less with M2:

    >>> import numpy as np
    >>> from mdsel.assign.pool import MachineDemand, design_pool
    >>> packer = MachineDemand(
    ...     name="packer", weight=1000,
    ...     feasible=np.array([[True, True], [True, False]]),
    ...     energy=np.array([[5.0, 3.0], [4.0, 0.0]]),
    ...     unit_motor=["M1", "M2"], unit_reducer=[None, "G10"],
    ...     axis_names=["feed", "cutter"])
    >>> palletiser = MachineDemand(
    ...     name="palletiser", weight=10,
    ...     feasible=np.array([[True]]), energy=np.array([[20.0]]),
    ...     unit_motor=["M1"], unit_reducer=[None])
    >>> one = design_pool([packer, palletiser], max_parts=1)
    >>> one.motors, one.reducers, one.weighted_energy_J
    (['M1'], [], 9200.0)
    >>> three = design_pool([packer, palletiser], max_parts=3)
    >>> three.assignment["packer"]["feed"], three.weighted_energy_J
    (('M2', 'G10'), 7200.0)
    """
    deadline = deadline_of(time_limit_s)
    caps = {
        "total": check_cap(max_parts, "max_parts"),
        MOTOR: check_cap(max_motors, "max_motors"),
        REDUCER: check_cap(max_reducers, "max_reducers"),
    }
    checked = _check_machines(machines)
    st, rows = _pool_structure(checked)
    presolve(st)
    stages: list[dict] = []
    statuses: list[str] = []
    gap: float | None = 0.0  # absolute gap of the energy MILP [J]; None: it reported none
    # every axis its own best unit: optimal whenever those parts fit the caps
    best = np.argmin(st.cost, axis=1)
    open_g = np.zeros(st.n_groups, bool)
    for p in (st.p1[best], st.p2[best]):
        open_g[p[p >= 0]] = True
    if _within_caps(open_g, st.group_kind, caps):
        statuses.append("energy: closed_form")
    else:
        kind_caps = {MOTOR: caps[MOTOR], REDUCER: caps[REDUCER]}
        s1 = min_parts(st, kind_caps, np.ones(st.n_groups), deadline, verbose)
        stages.append({"stage": "count", "status": s1.status, "milp_s": round(s1.seconds, 4)})
        statuses.append(f"count: {s1.status}")
        if s1.open_groups is None:
            if s1.status.startswith("infeasible"):
                raise InfeasibleError(_kind_caps_message(st, caps, deadline, verbose))
            raise SolverError("the least-parts MILP returned no solution", s1.status)
        n_min = int(s1.open_groups.sum())
        if caps["total"] is not None and n_min > caps["total"]:
            proven = "" if is_optimal(s1.status) else f" (not proven: {s1.status})"
            raise InfeasibleError(
                f"no pool of at most {caps['total']} parts covers every axis"
                f"{_caps_text(caps)}; the least is {n_min}{proven}"
            )
        out = min_energy(st, caps, s1.open_groups, deadline, mip_rel_gap, verbose)
        stages.append({"stage": "energy", "status": out.solve.status, **out.stats})
        statuses.append(f"energy: {out.solve.status}")
        open_g = out.open_groups
        gap = out.solve.gap
    best = st.best_columns(open_g)
    units = st.unit[np.arange(len(rows)), best]
    assignment: dict[str, dict[str, tuple[str, str | None]]] = {}
    unit_index: dict[str, list[int]] = {}
    machine_e: dict[str, float] = {}
    weighted, r0 = 0.0, 0
    for mname, w, _, en, um, ur, axes in checked:  # rows are the machines' axes, in order
        u = units[r0 : r0 + len(axes)]
        r0 += len(axes)
        assignment[mname] = {ax: (um[k], ur[k]) for ax, k in zip(axes, u, strict=True)}
        unit_index[mname] = [int(k) for k in u]
        machine_e[mname] = float(en[np.arange(len(axes)), u].sum())
        weighted += w * machine_e[mname]
    motors = sorted({m for asg in assignment.values() for m, _ in asg.values()})
    reducers = sorted({g for asg in assignment.values() for _, g in asg.values() if g is not None})
    return PoolResult(
        motors=motors,
        reducers=reducers,
        assignment=assignment,
        unit_index=unit_index,
        weighted_energy_J=weighted,
        machine_energy_J=machine_e,
        n_parts=len(motors) + len(reducers),
        solver_status=statuses,
        optimal=all(is_optimal(s) for s in statuses),
        mip_gap=None if gap is None else gap / max(abs(weighted), 1e-300),
        presolve={**st.stats, "stages": stages},
    )


def _within_caps(open_g, kinds, caps) -> bool:
    n = {
        MOTOR: int((open_g & (kinds == MOTOR)).sum()),
        REDUCER: int((open_g & (kinds == REDUCER)).sum()),
    }
    return (caps["total"] is None or n[MOTOR] + n[REDUCER] <= caps["total"]) and all(
        caps[k] is None or n[k] <= caps[k] for k in (MOTOR, REDUCER)
    )


def _caps_text(caps) -> str:
    parts = [
        f"{k}={caps[v]}"
        for k, v in (("max_motors", MOTOR), ("max_reducers", REDUCER))
        if caps[v] is not None
    ]
    return f" with {', '.join(parts)}" if parts else ""


def _kind_caps_message(st: Structure, caps, deadline, verbose) -> str:
    """Why the motor/reducer caps cannot hold together: what each needs given the other."""

    def need(kind, other, label):
        other_cap = {other: caps[other]} if caps[other] is not None else {}
        s = min_parts(st, other_cap, (st.group_kind == kind).astype(float), deadline, verbose)
        if s.open_groups is None:
            return "no number of " + label + " covers every axis"
        return f"it needs at least {int(s.open_groups[st.group_kind == kind].sum())} {label}"

    text = []
    if caps[REDUCER] is not None:
        text.append(f"with at most {caps[REDUCER]} reducers {need(MOTOR, REDUCER, 'motors')}")
    if caps[MOTOR] is not None:
        text.append(f"with at most {caps[MOTOR]} motors {need(REDUCER, MOTOR, 'reducers')}")
    return f"no pool covers every axis{_caps_text(caps)}: {'; '.join(text)}"


__all__ = ["MachineDemand", "PoolResult", "design_pool"]
