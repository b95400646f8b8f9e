"""The terminal report of ``mdsel machine``, from its :class:`~mdsel.results.MachineResult`
(the ``--out`` bundle and its HTML are assembled by :mod:`mdsel.commands.machine`)."""

from __future__ import annotations

import pandas as pd

from mdsel.report.answer import answer_lines, wrap
from mdsel.report.numbers import fmt, fmt_energy
from mdsel.report.text import (
    family_label,
    glossary_table,
    no_component_lines,
    records_frame,
    unchecked_text,
)
from mdsel.report.words import (
    REGENERATION_WORDS,
    estimated_sentences,
    infeasible_line,
    infeasible_sentences,
)
from mdsel.results import CommonUnit, Failure, FewestUnits, MachineResult, SharedBus

AXIS_COLUMNS = (
    "axis",
    "L_rms_Nm",
    "omega_l_rms_rad_s",
    "E_m_J",
    "opt_M_n_Nm",
    "opt_beta",
    "opt_energy_J",
    "best_pair",
    "best_energy_J",
    "inertia_ratio",
)
SHORTLIST_COLUMNS = ("motor", "reducer", "M_n_Nm", "beta", "energy_J", "inertia_ratio", "gap_pct")
TRADEOFF_COLUMNS = ("max_units", "energy_J", "count")
TRADEOFF_COLUMNS_VERBOSE = (*TRADEOFF_COLUMNS, "status")


def axis_rows(res: MachineResult) -> pd.DataFrame:
    """Per axis: load figures, theoretical optimum, best commercial pair (glossary keys)."""
    rows = []
    for a in res.axes:
        o, b = a.continuous_optimum, a.best_pair
        rows.append(
            {
                "axis": a.name,
                "L_rms_Nm": a.L_rms_Nm,
                "omega_l_rms_rad_s": a.omega_l_rms_rad_s,
                "E_m_J": a.E_m_J,
                "opt_M_n_Nm": o.M_n_Nm if o else None,
                "opt_beta": o.beta if o else None,
                "opt_energy_J": o.energy_J if o else None,
                "best_pair": f"{b.motor}+{b.reducer}" if b else "none feasible",
                "best_energy_J": b.energy_J if b else None,
                "inertia_ratio": b.inertia_ratio if b else None,
            }
        )
    return pd.DataFrame(rows)


def common_unit_lines(cu: CommonUnit, verbose: bool = True) -> list[str]:
    """The common unit (Eq. 32): continuous, continuous without reducer, commercial;
    ``verbose`` adds the active constraints."""
    lines = []
    for c, title in (
        (cu.continuous, "common unit, theoretical optimum"),
        (cu.continuous_direct, "common unit, theoretical optimum, direct drive"),
    ):
        if c is not None:
            active = f"; active: {', '.join(c.active_constraints) or 'none'}" if verbose else ""
            lines.append(
                f"{title}: M_n* = {fmt(c.M_n_Nm)} N m, β* = {fmt(c.beta)}, "
                f"E~ = {fmt_energy(c.energy_J)} ({c.motor_family} + "
                f"{family_label(c)}){active}"
            )
            lines += no_component_lines([c])
    u = cu.commercial
    lines.append(
        f"common unit, commercial: {u.motor} + {u.reducer}, E~ = {fmt_energy(u.energy_J)}"
        if u
        else "common unit, commercial: none drives every axis"
    )
    if u and u.unchecked:
        lines.append("  " + unchecked_text(u.reducer, list(u.unchecked)))
    return lines


def fewest_units_lines(fu: FewestUnits | Failure | None, verbose: bool = True) -> list[str]:
    """The fewest distinct units (MILP): count, energy, the axes each unit drives and
    what it rests on; ``verbose`` adds the solver word and the long estimated note."""
    if fu is None:
        return []
    if isinstance(fu, Failure):
        return [f"fewest distinct units: {fu.error}"]
    solver = f", solver: {', '.join(fu.solver_status)}" if verbose else ""
    lines = [
        f"fewest distinct units ({fu.count_kind}): {fu.count}, E = "
        f"{fmt_energy(fu.energy_J)}{solver}"
    ]
    by_unit: dict[str, list[str]] = {}
    for ax, u in fu.assignment.items():
        by_unit.setdefault(u, []).append(ax)
    lines += [f"  {u}: axes {', '.join(axes)}" for u, axes in by_unit.items()]
    for unit, est in fu.estimated.items():
        if est and verbose:
            lines.append(f"  ~ {unit} rests on {len(est)} estimated catalog values:")
            lines += [f"    {x}" for x in estimated_sentences(est)]
    for unit, miss in fu.unchecked.items():
        lines.append("  " + unchecked_text(unit.split("+", 1)[1], list(miss)))
    return lines


def shared_bus_line(sb: SharedBus) -> str:
    """The machine energy with one DC bus over the fewest-units assignment."""
    return (
        f"shared DC bus (fewest-units assignment): {fmt_energy(sb.energy_J)} drawn, "
        f"{fmt_energy(sb.braking_J)} to dump; per-axis net sum "
        f"{fmt_energy(sb.net_sum_J)}, without regeneration "
        f"{fmt_energy(sb.no_regeneration_sum_J)}"
    )


def machine_text(res: MachineResult, verbose: bool = False) -> str:
    """The terminal report of ``mdsel machine``: the answer box, the machine summary
    (fewest units, trade-off, shared bus, common unit), then the details per axis;
    ``verbose`` adds the method detail (solver words, active constraints)."""
    lines = answer_lines(res.answer, res.case) if res.answer else []
    regen = REGENERATION_WORDS.get(res.regeneration, res.regeneration)
    lines += ["", f"machine — {regen}, objective {res.objective}"]
    lines += fewest_units_lines(res.fewest_units, verbose)
    if res.tradeoff:
        cols = TRADEOFF_COLUMNS_VERBOSE if verbose else TRADEOFF_COLUMNS
        lines += [
            "trade-off (at most K distinct units -> least machine energy):",
            glossary_table(records_frame(res.tradeoff), cols),
        ]
    if isinstance(res.shared_bus, SharedBus):
        lines.append(shared_bus_line(res.shared_bus))
    lines += common_unit_lines(res.common_unit, verbose)
    for u in res.uncovered_axes:
        lines.append(f"axis {u.axis}: no unit can drive it.")
        lines += [f"  {x}" for x in infeasible_sentences(u.binding_constraints)]
    if res.shortlist:
        lines += [
            "shortlist of common units:",
            glossary_table(records_frame(res.shortlist), SHORTLIST_COLUMNS),
        ]
    lines += [
        "",
        "details — per axis (theoretical optimum, best commercial pair):",
        glossary_table(axis_rows(res), AXIS_COLUMNS),
    ]
    for a in res.axes:
        lines += no_component_lines([a.continuous_optimum], f"  axis {a.name} optimum: ")
    return "\n".join(wrap(lines))


def infeasible_reason(res: MachineResult) -> str | None:
    """The one stderr line when the machine has no feasible assignment, else None: an axis
    no unit can drive (its binding checks in words), or no assignment within --max-units."""
    if res.uncovered_axes:
        return "; ".join(
            infeasible_line(u.binding_constraints, f"no unit can drive axis {u.axis}")
            for u in res.uncovered_axes
        )
    if isinstance(res.fewest_units, Failure):
        return res.fewest_units.error
    return None


__all__ = [
    "AXIS_COLUMNS",
    "SHORTLIST_COLUMNS",
    "TRADEOFF_COLUMNS",
    "axis_rows",
    "common_unit_lines",
    "fewest_units_lines",
    "infeasible_reason",
    "machine_text",
    "shared_bus_line",
]
