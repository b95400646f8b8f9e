"""A multi-axis machine: per-axis optima, the common unit (Eq. 32), the fewest distinct
units (MILP), the units-vs-energy trade-off and the shared-DC-bus energy."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd

from mdsel.assign.milp import fewest_units, tradeoff
from mdsel.assign.milp.parts import check_count
from mdsel.assign.milp.triple import fewest_parts, tradeoff_parts
from mdsel.exceptions import InfeasibleError
from mdsel.model.axis import cycle_energy, shared_bus_energy
from mdsel.model.limits import LIMITS
from mdsel.pairs.evaluate import EvalSettings, evaluate_pairs
from mdsel.pairs.stage2 import binding, objective_column, pair_violations, ranked
from mdsel.pairs.verdict import add_verdicts, stated_errors
from mdsel.results import (
    Answer,
    Braking,
    CommercialUnit,
    CommonUnit,
    Failure,
    FewestUnits,
    MachineAxis,
    MachineResult,
    Optimum,
    PairRecord,
    SharedBus,
    TradeoffPoint,
    UncoveredAxis,
    py,
)
from mdsel.select.answer import answer, axis_answer, least_failing
from mdsel.select.axis import best_optimum, continuous_optima, pair_records
from mdsel.select.bom import with_braking
from mdsel.select.braking import axis_dc_link, machine_braking
from mdsel.select.pool import pool_stage2
from mdsel.select.problem import MachineProblem, check_arguments, chosen_objective, require


def axes_matrix(
    problem: MachineProblem, settings: EvalSettings | None = None, direct_only: bool = False
):
    """Every axis × every allowed unit scored: (list of per-axis frames, unit table)."""
    settings = settings or problem.settings
    cand = problem.candidates
    im, ir = cand.pairs()
    if direct_only:
        keep = cand.reducers.index.to_numpy()[ir] == "direct"
        im, ir = im[keep], ir[keep]
    frames = [
        evaluate_pairs(a.profile, cand.motors, cand.reducers, im, ir, settings)
        for a in problem.axes
    ]
    errors = stated_errors(cand)
    for a, f in zip(problem.axes, frames, strict=True):  # "feasible within estimate error"
        add_verdicts(f, a.profile, cand, settings, im, ir, errors)
    units = pd.DataFrame(
        {
            "motor": cand.motors.index.to_numpy()[im],
            "reducer": cand.reducers.index.to_numpy()[ir],
            "M_n_Nm": cand.motors["M_n_Nm"].to_numpy()[im],
            "beta": cand.reducers["beta"].to_numpy()[ir],
            "motor_family": cand.motors["family"].to_numpy()[im],
            "reducer_family": cand.reducers["family"].to_numpy()[ir],
            "im": im,
            "ir": ir,
        }
    )
    return frames, units


def machine_demand(problem: MachineProblem, weight: float = 1.0, direct_only: bool = False):
    """A machine as a :class:`mdsel.assign.pool.MachineDemand` (every axis × every allowed
    unit scored exactly), for :func:`mdsel.assign.pool.design_pool`.

    Parameters
    ----------
    problem : MachineProblem
        The machine (e.g. ``load_case(path).machine_problem()``).
    weight : float
        Machines of this kind built (or any non-negative volume weight) [-].
    direct_only : bool
        Only direct-drive units.

    Returns
    -------
    MachineDemand
        Feasibility and energy per cycle [J] of every unit on every axis.

    >>> from mdsel.case import load_case                      # doctest: +SKIP
    >>> from mdsel.assign.pool import design_pool              # doctest: +SKIP
    >>> ima = load_case("cases/ima.yaml").machine_problem()    # doctest: +SKIP
    >>> br = load_case("cases/ima_br.yaml").machine_problem()  # doctest: +SKIP
    >>> pool = design_pool([machine_demand(ima, 1000), machine_demand(br, 200)],
    ...                    max_parts=3)                         # doctest: +SKIP
    """
    from mdsel.assign.pool import MachineDemand

    frames, units = axes_matrix(problem, direct_only=direct_only)
    return MachineDemand(
        name=problem.name,
        weight=weight,
        feasible=np.stack([f["feasible"].to_numpy() for f in frames]),
        energy=np.stack([f["energy_J"].to_numpy() for f in frames]),
        unit_motor=units["motor"].tolist(),
        unit_reducer=[None if r == "direct" else r for r in units["reducer"]],
        axis_names=[a.name for a in problem.axes],
    )


def shared_bus(
    problem: MachineProblem, assignment: list[int], units: pd.DataFrame, n: int = 20000
) -> SharedBus | Failure:
    """Machine energy with one DC bus: axes' electric powers summed instant by instant
    before regeneration is clipped; the braking energy the bus must dump."""
    cand = problem.candidates
    t_c = problem.axes[0].profile.t_c
    if any(abs(a.profile.t_c - t_c) > 1e-9 * t_c for a in problem.axes):
        return Failure("axes have different cycle times; a shared bus needs one period")
    settings = replace(problem.settings, regeneration="net")
    per_axis_net, per_axis_none, powers = [], [], []
    for a, u in zip(problem.axes, assignment, strict=True):
        row = units.iloc[u]
        r = evaluate_pairs(
            a.profile, cand.motors, cand.reducers, [row["im"]], [row["ir"]], settings, True
        )
        P = r.attrs["P_el"][0]
        per_axis_net.append(float(r["energy_J"].iloc[0]))
        per_axis_none.append(float(cycle_energy(P, a.profile.w, "none")[0]))
        powers.append(P)
    bus = shared_bus_energy([a.profile.t for a in problem.axes], powers, t_c, n)
    return SharedBus(
        net_sum_J=float(sum(per_axis_net)),
        no_regeneration_sum_J=float(sum(per_axis_none)),
        **bus,
    )


def _family_of(problem: MachineProblem, row) -> tuple:
    """The stage-1 combination of a unit: (motor family, reducer family or None)."""
    cand = problem.candidates
    red = cand.reducers.loc[row["reducer"], "family"]
    return (cand.motors.loc[row["motor"], "family"], None if red == "direct drive" else red)


def _axis_records(
    problem: MachineProblem, frames, objective: str, direct_only: bool
) -> list[MachineAxis]:
    """Per axis: load figures, theoretical optimum, best commercial pair."""
    col = objective_column(objective)
    mode = problem.optimizer.continuous
    axes = []
    for a, f in zip(problem.axes, frames, strict=True):
        p = a.profile
        ok = f[f["feasible"]]
        b = ranked(ok, col).iloc[0] if len(ok) else None
        # per-axis optima are context (the machine's answer is the common unit): SLSQP
        # runs from the best seeds of distinct valleys of a vectorised 24 x 24 grid;
        # continuous "best": only for the family of the axis's best pair, "off": none
        only = {_family_of(problem, b)} if mode == "best" and b is not None else None
        opt = None
        if mode == "all" or only:
            opt = best_optimum(
                continuous_optima(problem, [p], objective, direct_only, 0, 24, only=only)
            )
        best = None
        if b is not None:
            keys = ("motor", "reducer", "M_n_Nm", "beta", "energy_J", "mass_kg", "inertia_ratio")
            best = PairRecord(**{k: py(b[k]) for k in keys})
        axes.append(
            MachineAxis(
                name=a.name,
                mechanism=a.mechanism,
                L_rms_Nm=p.L_rms,
                omega_l_rms_rad_s=p.omega_l_rms,
                E_m_J=p.E_m,
                cycle_time_s=p.t_c,
                continuous_optimum=replace(opt, starts=None) if opt else None,
                best_pair=best,
                binding_constraints=None if len(ok) else binding(f),
            )
        )
    return axes


def _unit_order(problem: MachineProblem, units, tot_val, total) -> np.ndarray:
    """Units by the objective, ties by energy, then by the drive's continuous current (the
    smaller drive first; :data:`mdsel.pairs.stage2.TIE_BREAK`), then candidate order."""
    m = problem.candidates.motors
    im = units["im"].to_numpy(int)
    I_n = m["I_drive_n_A"].to_numpy(float)[im] if "I_drive_n_A" in m else np.zeros(len(units))
    return np.lexsort((np.where(np.isnan(I_n), np.inf, I_n), total, tot_val))


def _common_unit(
    problem: MachineProblem, optima, units, feas, energy, value, objective, top, ratio=None
):
    """The common unit (Eq. 32): continuous over the intersection of the feasible regions,
    and the best commercial unit with the shortlist of units that drive every axis (each
    unit's gap measured against the optimum of its own kind, direct drive or geared; its
    inertia ratio the largest over the axes, ``ratio`` axes × units)."""
    cont = {}
    for key, direct in (("continuous", False), ("continuous_direct", True)):
        o = best_optimum([x for x in optima if (x.reducer_family == "direct drive") == direct])
        cont[key] = replace(o, starts=None) if o is not None else None
    all_ok = feas.all(axis=0)
    total = np.where(all_ok, energy.sum(axis=0), np.inf)
    tot_val = np.where(
        all_ok, value.sum(axis=0) if objective == "energy" else value.max(axis=0), np.inf
    )
    if not all_ok.any():
        return CommonUnit(commercial=None, **cont), ()
    order = _unit_order(problem, units, tot_val, total)
    u = int(order[0])
    row = units.iloc[u]
    commercial = CommercialUnit(
        motor=row["motor"],
        reducer=row["reducer"],
        M_n_Nm=py(row["M_n_Nm"]),
        beta=py(row["beta"]),
        energy_J=float(total[u]),
        energy_axes_J=tuple(float(e) for e in energy[:, u]),
        estimated=tuple(problem.candidates.estimated(int(row["im"]), int(row["ir"]))),
        unchecked=tuple(problem.candidates.unchecked(int(row["ir"]))),
    )
    order = order[: min(top, int(all_ok.sum()))]
    sl = units.iloc[order][["motor", "reducer", "M_n_Nm", "beta"]].copy()
    sl["energy_J"] = total[order]
    if ratio is not None:  # the largest over the axes (NaN where no axis knows its inertia)
        worst = np.max(np.where(np.isnan(ratio[:, order]), -np.inf, ratio[:, order]), axis=0)
        sl["inertia_ratio"] = np.where(np.isneginf(worst), np.nan, worst)
    sl["feasible"] = True
    geared = cont["continuous"] or cont["continuous_direct"]
    no_gear = cont["continuous_direct"] or cont["continuous"]
    ref = [no_gear if r == "direct" else geared for r in sl["reducer"]]
    sl["gap_pct"] = [
        (e / o.energy_J - 1) * 100 if o is not None else np.nan
        for e, o in zip(sl["energy_J"], ref, strict=True)
    ]
    return CommonUnit(commercial=commercial, **cont), pair_records(sl, ("gap_pct",))


def _common_optima(problem: MachineProblem, units, feas, energy, value, objective, direct_only):
    """Stage 1 of the common unit (Eq. 32 over the axes): for every family combination
    (``optimizer.continuous: all``), for that of the best common unit only (``best``), or
    none (``off``)."""
    mode = problem.optimizer.continuous
    if mode == "off":
        return []
    only = None
    if mode == "best":
        first, _ = _common_unit(problem, [], units, feas, energy, value, objective, 1)
        if first.commercial is None:
            return []
        u = int(np.flatnonzero(
            (units["motor"] == first.commercial.motor)
            & (units["reducer"] == first.commercial.reducer)
        )[0])  # fmt: skip
        only = {_family_of(problem, units.iloc[u])}
    profiles = [a.profile for a in problem.axes]
    return continuous_optima(problem, profiles, objective, direct_only, only=only)


def machine_answer(
    problem: MachineProblem, frames, col: str, assignment=None, braking: Braking | None = None
) -> Answer:
    """The answer box: per axis the unit ``assignment`` (unit positions per axis, the
    fewest-units machine) gives it, else its own best feasible unit by ``col``, else the
    unit failing the fewest checks; its braking resistor (and supply) from ``braking`` (that
    of the fewest-units machine), else from each axis's unit on its own drive."""
    axes, links = [], []
    for a, (ax, f) in enumerate(zip(problem.axes, frames, strict=True)):
        if assignment is not None:
            pos, basis = int(assignment[a]), "the unit of the fewest-units machine"
        elif f["feasible"].any():
            ok = ranked(f[f["feasible"]], col)
            pos, basis = int(f.index.get_loc(ok.index[0])), "the axis's own best unit"
        else:
            pos, basis = least_failing(f, col), "no unit is feasible: the one failing least"
        row = f.iloc[pos]
        axes.append(axis_answer(ax.name, row, problem.candidates, problem.settings.thermal, basis))
        if braking is None:
            links.append(axis_dc_link(ax.name, ax.profile, problem.candidates, row,
                                      problem.settings, problem.braking))  # fmt: skip
    return with_braking(answer(axes), braking or Braking(tuple(links)), problem.braking)


def label_of(units: pd.DataFrame) -> list[str]:
    """The unit labels ``motor+reducer`` of a unit table."""
    return [f"{m}+{r}" for m, r in zip(units["motor"], units["reducer"], strict=True)]


def unit_verdict(frames, u: int) -> str:
    """The verdict of unit ``u`` over every axis (``frames``): infeasible if one axis is
    (within estimate error if every failing axis is), else feasible within estimate error
    if one axis is, else feasible."""
    v = [str(f["verdict"].iloc[u]) if "verdict" in f else "" for f in frames]
    if any(x.startswith("infeasible") for x in v):
        bad = [x for x in v if x.startswith("infeasible")]
        return (
            "infeasible within estimate error" if all("within" in x for x in bad) else "infeasible"
        )
    return "feasible within estimate error" if any("within" in x for x in v) else "feasible"


def units_within_error(problem: MachineProblem, frames, assignment, label) -> dict[str, str]:
    """The units of an assignment (unit position per axis) whose verdict on an axis they
    drive is "within estimate error": unit label -> axis, verdict, check and estimate."""
    out: dict[str, str] = {}
    for a, u in enumerate(assignment):
        row = frames[a].iloc[int(u)]
        if str(row.get("verdict", "")).endswith("within estimate error"):
            words = LIMITS[str(row["verdict_check"])].words
            why = f"{problem.axes[a].name}: {row['verdict']} ({words}; {row['verdict_estimate']})"
            out[label[int(u)]] = out[label[int(u)]] + "; " + why if label[int(u)] in out else why
    return out


def _fewest_record(problem: MachineProblem, fu, units: pd.DataFrame, label, max_units, frames):
    """The MILP's fewest-units answer ``fu`` as a :class:`~mdsel.results.FewestUnits`, with
    the estimated values and the unchecked ratings of its units, and those of its units
    whose verdict is within estimate error (on ``frames``, the axes' scored units)."""
    cand = problem.candidates
    within = units_within_error(problem, frames, fu.assignment, label)
    return FewestUnits(
        count=fu.count,
        count_kind=fu.count_kind,
        max_units=max_units,
        units=tuple(label[u] for u in fu.units),
        assignment={problem.axes[a].name: label[u] for a, u in enumerate(fu.assignment)},
        energy_J=fu.energy_J,
        energy_axes_J=tuple(fu.axis_energy_J),
        solver_status=tuple(fu.solver_status),
        optimal=fu.optimal,
        mip_gap=fu.mip_gap,
        estimated={
            label[u]: tuple(cand.estimated(int(units.iloc[u]["im"]), int(units.iloc[u]["ir"])))
            for u in fu.units
        },
        unchecked={
            label[u]: tuple(cand.unchecked(int(units.iloc[u]["ir"])))
            for u in fu.units
            if cand.unchecked(int(units.iloc[u]["ir"]))
        },
        units_within_estimate_error=len(within),
        within_estimate_error=within,
    )


def solve_machine(
    problem: MachineProblem,
    objective: str | None = None,
    max_units: int | None = None,
    count: str = "units",
    direct_only: bool = False,
    top: int = 10,
    progress=None,
    stage2_map=None,
) -> MachineResult:
    """Everything ``mdsel machine`` reports.

    Parameters
    ----------
    problem : the axes, the candidates and the settings (e.g.
        ``load_case(path).machine_problem()``)
    objective : ``energy`` [J] (Eq. 32), ``mass`` [kg], ``rms_torque``, ``rated_torque``
        [N·m]; default the problem's
    max_units : at most this many distinct units (None: no cap)
    count : what the MILP counts: ``units``, ``motors``, ``reducers`` or ``parts``
    direct_only : only direct-drive units
    top : shortlist length
    progress : ``progress(done, total)`` called along the trade-off sweep
    stage2_map : with ``optimizer.stage2: feasible``, how the whole-pool chunks run
        (:func:`mdsel.select.pool.pool_stage2`'s ``mapper``; None: in this process)

    Returns
    -------
    :class:`~mdsel.results.MachineResult` (SI)
    """
    require(problem, MachineProblem, "solve_machine")
    check_arguments("solve_machine", top, progress)
    objective = chosen_objective(objective, problem)
    problem.candidates.check_losses(
        objective,
        problem.settings.thermal,
        "mdsel machine ranks common units by their energy, which needs loss data "
        "(size the axes one by one with mdsel axis)",
    )
    col = objective_column(objective)
    pool = None
    if problem.optimizer.stage2 == "feasible":  # the whole pool, kept where feasible
        exact_for_units = check_count(count) == "units"  # dominance: exact for units only
        top_n = max(top, 10) if exact_for_units else None
        problem, pool = pool_stage2(problem, stage2_map, objective=objective, top=top_n)
        pool = {k: v for k, v in pool.items() if k not in ("cpu_s", "wall_s")}  # JSON: same bits
    frames, units = axes_matrix(problem, direct_only=direct_only)
    feas = np.stack([f["feasible"].to_numpy() for f in frames])
    energy = np.stack([f["energy_J"].to_numpy() for f in frames])
    value = np.stack([f[col].to_numpy() for f in frames])
    axes = _axis_records(problem, frames, objective, direct_only)
    ratio = np.stack([f["inertia_ratio"].to_numpy(float) for f in frames])
    optima = _common_optima(problem, units, feas, energy, value, objective, direct_only)
    ok_optima = [o for o in optima if isinstance(o, Optimum)]
    common, sl = _common_unit(problem, ok_optima, units, feas, energy, value, objective, top, ratio)
    at = {lab: u for u, lab in enumerate(label_of(units))}
    sl = tuple(replace(r, verdict=unit_verdict(frames, at[f"{r.motor}+{r.reducer}"])) for r in sl)
    uncovered = tuple(
        UncoveredAxis(a.name, a.binding_constraints or {}, pair_violations(fr))
        for a, f, fr in zip(axes, feas, frames, strict=True)
        if not f.any()
    )
    base = dict(
        case=problem.name,
        objective=objective,
        regeneration=problem.settings.regeneration,
        axes=tuple(axes),
        common_unit=common,
        shortlist=sl,
        uncovered_axes=uncovered,
        frames=tuple(frames),  # in every outcome: --out holds every pair, feasible or not
        units=units,
        optima=tuple(optima),
        pool=pool,
    )
    if uncovered:
        box = machine_answer(problem, frames, col)
        return MachineResult(**base, fewest_units=None, tradeoff=(), answer=box)
    um = units["motor"].tolist()
    ur = [None if r == "direct" else r for r in units["reducer"]]
    kind = check_count(count)
    triple = _drive_parts(problem.candidates, units) if kind == "parts" else None
    try:
        if triple is not None:  # drives chosen with the pair: motor + gearbox + drive
            fu = fewest_parts(feas, energy, triple, max_units=max_units)
        else:
            fu = fewest_units(feas, energy, um, ur, count=kind, max_units=max_units)
    except InfeasibleError as exc:
        fail = Failure(str(exc), "infeasible")
        box = machine_answer(problem, frames, col)
        return MachineResult(**base, fewest_units=fail, tradeoff=(), answer=box)
    label = [f"{m}+{r}" for m, r in zip(units["motor"], units["reducer"], strict=True)]
    fewest = _fewest_record(problem, fu, units, label, max_units, frames)
    if triple is not None:
        tr = tradeoff_parts(feas, energy, triple, progress=progress)
    else:
        tr = tradeoff(feas, energy, um, ur, count=kind, progress=progress)
    points = tuple(
        TradeoffPoint(p.max_units, p.energy_J, p.count, tuple(label[u] for u in p.units), p.status)
        for p in tr
    )
    braking = machine_braking(problem, fu.assignment, units)
    return MachineResult(
        **base,
        fewest_units=fewest,
        tradeoff=points,
        shared_bus=shared_bus(problem, fu.assignment, units),
        braking=braking,
        answer=machine_answer(problem, frames, col, fu.assignment, braking),
    )


def _drive_parts(cand, units: pd.DataFrame) -> list[tuple] | None:
    """Per unit (motor part, gearbox or None, drive) where the case chooses drives with the
    pair (:mod:`mdsel.pairs.drives`), for the three-part count
    (:mod:`mdsel.assign.milp.triple`); None otherwise."""
    m = cand.motors
    if "drive_family" not in m:
        return None
    im = units["im"].to_numpy()
    motor = m["motor_part"].to_numpy()[im]
    drive = m["inverter"].to_numpy()[im]
    red = [None if r == "direct" else r for r in units["reducer"]]
    return [(str(a), b, str(c)) for a, b, c in zip(motor, red, drive, strict=True)]


__all__ = ["axes_matrix", "machine_demand", "shared_bus", "solve_machine"]
