"""``mdsel machine``: a multi-axis machine (common unit, fewest distinct units, trade-off);
text or JSON, the uncertainty study, and the ``--out`` bundle (JSON, CSV, maps, HTML)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from mdsel.case import Case, load_case
from mdsel.commands import Outcome
from mdsel.commands.axis import chart_figures
from mdsel.outdir import check_folder, write_folder
from mdsel.pairs.stage2 import pareto
from mdsel.report.csvout import spread_lists, write_csv
from mdsel.report.figures import map_figure, pareto_figure, split_pair, tradeoff_figure
from mdsel.report.jsonout import dumps
from mdsel.report.machine import infeasible_reason, machine_text
from mdsel.report.progress import make_progress
from mdsel.report.text import records_frame
from mdsel.results import FewestUnits, MachineResult, Optimum
from mdsel.select.curves import map_grid
from mdsel.select.families import common_pairs
from mdsel.select.machine import solve_machine
from mdsel.select.problem import MachineProblem


def map_figures(res: MachineResult, case: Case, folder: Path) -> list:
    """The map of every stage-1 optimum of the common unit (PNG also saved in ``folder``)."""
    figs = []
    for o in res.optima:
        if not isinstance(o, Optimum) or o.problem is None:
            continue
        pairs = common_pairs(res.frames, case.candidates, o.motor_family, o.reducer_family)
        title = f"{case.name}: {o.motor_family} + {o.reducer_family}"
        fig = map_figure(o, map_grid(o.problem, case.optimizer.grid), pairs, (), title)
        name = f"map_{o.motor_family}_{o.reducer_family}.png".replace(" ", "_")
        (folder / name).write_bytes(fig[2])
        figs.append(fig)
    return figs


def machine_figures(res: MachineResult, case: Case, folder: Path, charts=()) -> tuple:
    """Machine figures (maps, trade-off, Pareto fronts; also saved as PNG in ``folder``)
    and, per axis, the charts of its unit and of the ``charts`` pairs."""
    figs = map_figures(res, case, folder)
    if res.tradeoff:
        fig = tradeoff_figure(res.tradeoff, case.name)
        (folder / "tradeoff.png").write_bytes(fig[2])
        figs.append(fig)
    fronts = {}
    for a, f in zip(case.axes, res.frames, strict=False):
        front = pareto(f, "energy_J", "mass_kg")
        fronts[a.name] = front[["motor", "reducer", "energy_J", "mass_kg"]].to_dict("records")
    if any(fronts.values()):
        figs.append(pareto_figure(fronts, case.name))
        (folder / "pareto.png").write_bytes(figs[-1][2])
    units = res.units
    label = (
        {f"{m}+{r}": (m, r) for m, r in zip(units["motor"], units["reducer"], strict=True)}
        if units is not None
        else {}
    )
    fu = res.fewest_units
    assignment = fu.assignment if isinstance(fu, FewestUnits) else {}
    per_axis = {}
    for a in case.axes:
        wanted = [label[assignment[a.name]]] if assignment.get(a.name) in label else []
        wanted += [split_pair(c) for c in charts]
        per_axis[a.name] = chart_figures(case, a.name, wanted)
    return figs, per_axis


def write_out(res: MachineResult, case: Case, out: Path, charts=()) -> None:
    """Everything into ``out``, safely (``mdsel.outdir``: a new folder or mdsel's own)."""
    from mdsel.report.pages import machine_page

    def fill(tmp: Path) -> None:
        (tmp / "machine.json").write_text(dumps(res))
        for a, f in zip(case.axes, res.frames, strict=False):
            write_csv(f, tmp / f"pairs_{a.name}.csv")
        write_csv(spread_lists(res.tradeoff, "units", "unit"), tmp / "tradeoff.csv")
        write_csv(records_frame(res.shortlist), tmp / "shortlist.csv")
        if res.answer is not None:
            write_csv(res.answer.to_frame(), tmp / "answer.csv")
        figs, per_axis = machine_figures(res, case, tmp, charts)
        files = [*sorted(p.name for p in tmp.iterdir()), "report.html"]
        html_text = machine_page(res, figs, per_axis, files)
        (tmp / "report.html").write_text(html_text, encoding="utf-8")

    write_folder(out, fill, "machine")


def with_uncertainty(res: MachineResult, problem: MachineProblem, args) -> MachineResult:
    """``res`` with the uncertainty study of ``args.uncertainty`` draws (Dask)."""
    from mdsel.study.uncertainty import uncertainty_study

    study = uncertainty_study(
        problem, args.uncertainty, args.seed, args.scheduler, args.workers,
        make_progress(not args.json, "uncertainty"), objective=args.objective,
        top=args.top, count=args.count, max_units=args.max_units,
        direct_only=args.direct_drive,
    )  # fmt: skip
    return replace(res, uncertainty=study)


def run(args) -> Outcome:
    """Select the units of a multi-axis machine.

    Parameters
    ----------
    args : argparse.Namespace
        ``case`` (path), ``objective`` (or None: the case's), ``max_units`` (cap on the
        distinct units, or None), ``count`` (``units``, ``motors``, ``reducers``, ``parts``),
        ``direct_drive`` (bool), ``top`` (shortlist length), ``json`` (bool), ``out``
        (folder or None), ``chart`` (MOTOR+REDUCER strings or None), ``uncertainty``
        (number of draws or None), ``seed``, ``scheduler``, ``workers``.

    Returns
    -------
    Outcome
        The report (text or JSON); exit 6 with one line naming why when an axis has no
        unit that drives it or no assignment fits ``max_units`` (the report and ``--out``
        are still written in full).
    """
    if args.out:
        check_folder(args.out)  # before any work; checked again when it is written
    case = load_case(args.case)
    bar = make_progress(not args.json, "trade-off")
    problem = case.machine_problem()
    res = solve_machine(
        problem, args.objective, args.max_units, args.count, args.direct_drive, args.top, bar
    )
    text = "" if args.json else machine_text(res, getattr(args, "verbose", False))
    if getattr(args, "uncertainty", None):
        from mdsel.report.uncertainty import uncertainty_text

        res = with_uncertainty(res, problem, args)
        if not args.json and res.uncertainty is not None:
            text = f"{text}\n{uncertainty_text(res.uncertainty)}"
    if args.out:
        write_out(res, case, args.out, getattr(args, "chart", None) or ())
    return Outcome.of(dumps(res) if args.json else text, infeasible_reason(res))


__all__ = ["machine_figures", "run", "write_out"]
