"""``mdsel machine``: text, JSON and the ``--out`` bundle (JSON, CSV, maps, HTML)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pandas as pd

from mdsel.case import load_case
from mdsel.report.jsonout import dumps
from mdsel.report.numbers import fmt, fmt_energy
from mdsel.report.text import (
    family_label,
    glossary_table,
    no_component_lines,
    records_frame,
    unchecked_text,
)
from mdsel.report.words import estimated_sentences, infeasible_sentences
from mdsel.select.machine import solve_machine


def public(res) -> dict:
    return res.to_dict()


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
)
SHORTLIST_COLUMNS = ("motor", "reducer", "M_n_Nm", "beta", "energy_J", "gap_pct")
TRADEOFF_COLUMNS = ("max_units", "energy_J", "count", "status")


def axis_rows(res: dict) -> pd.DataFrame:
    """Per axis: load figures, theoretical optimum, best commercial pair (glossary keys)."""
    rows = []
    for a in res["axes"]:
        o, b = a["continuous_optimum"], a["best_pair"]
        rows.append(
            {
                "axis": a["name"],
                "L_rms_Nm": a["L_rms_Nm"],
                "omega_l_rms_rad_s": a["omega_l_rms_rad_s"],
                "E_m_J": a["E_m_J"],
                "opt_M_n_Nm": o["M_n_Nm"] if o else None,
                "opt_beta": o["beta"] if o else None,
                "opt_energy_J": o["energy_J"] if o else None,
                "best_pair": f"{b['motor']}+{b['reducer']}" if b else "none feasible",
                "best_energy_J": b["energy_J"] if b else None,
            }
        )
    return pd.DataFrame(rows)


def common_unit_lines(cu: dict) -> list[str]:
    lines = []
    for key, title in (
        ("continuous", "common unit, continuous"),
        ("continuous_direct", "common unit, continuous, β = 1"),
    ):
        if key in cu:
            c = cu[key]
            lines.append(
                f"{title}: M_n* = {fmt(c['M_n_Nm'])} N m, β* = {fmt(c['beta'])}, "
                f"E~ = {fmt_energy(c['energy_J'])} ({c['motor_family']} + "
                f"{family_label(c)}); active: {', '.join(c['active_constraints']) or 'none'}"
            )
            lines += no_component_lines([c])
    c = cu.get("commercial")
    lines.append(
        f"common unit, commercial: {c['motor']} + {c['reducer']}, E~ = {fmt_energy(c['energy_J'])}"
        if c
        else "common unit, commercial: none drives every axis"
    )
    if c and c.get("unchecked"):
        lines.append("  " + unchecked_text(c["reducer"], c["unchecked"]))
    return lines


def fewest_units_lines(fu: dict | None) -> list[str]:
    if not fu:
        return []
    if "error" in fu:
        return [f"fewest distinct units: {fu['error']}"]
    lines = [
        f"fewest distinct units ({fu['count_kind']}): {fu['count']}, E = "
        f"{fmt_energy(fu['energy_J'])}, solver: {', '.join(fu['solver_status'])}"
    ]
    lines += [f"  {ax}: {u}" for ax, u in fu["assignment"].items()]
    for unit, est in fu.get("estimated", {}).items():
        if est:
            lines.append(f"  ~ {unit} rests on {len(est)} estimated catalog values:")
            lines += [f"    {x}" for x in estimated_sentences(est)]
    for unit, miss in fu.get("unchecked", {}).items():
        lines.append("  " + unchecked_text(unit.split("+", 1)[1], miss))
    return lines


def machine_text(res: dict) -> str:
    lines = [f"{res['case']} ({res['regeneration']} regeneration, objective {res['objective']})"]
    lines += [
        "per axis (theoretical optimum, best commercial pair):",
        glossary_table(axis_rows(res), AXIS_COLUMNS),
    ]
    for a in res["axes"]:
        lines += no_component_lines([a["continuous_optimum"]], f"  axis {a['name']} optimum: ")
    lines += common_unit_lines(res["common_unit"])
    lines += fewest_units_lines(res.get("fewest_units"))
    if res["tradeoff"]:
        lines += [
            "trade-off (at most K distinct units -> least machine energy):",
            glossary_table(records_frame(res["tradeoff"]), TRADEOFF_COLUMNS),
        ]
    if res.get("shared_bus") and "error" not in res["shared_bus"]:
        sb = res["shared_bus"]
        lines.append(
            f"shared DC bus (fewest-units assignment): {fmt_energy(sb['energy_J'])} drawn, "
            f"{fmt_energy(sb['braking_J'])} to dump; per-axis net sum "
            f"{fmt_energy(sb['net_sum_J'])}, without regeneration "
            f"{fmt_energy(sb['no_regeneration_sum_J'])}"
        )
    for u in res.get("uncovered_axes", []):
        lines.append(f"axis {u['axis']}: no unit can drive it.")
        lines += [f"  {x}" for x in infeasible_sentences(u["binding_constraints"])]
    if res["shortlist"]:
        lines += [
            "shortlist of common units:",
            glossary_table(records_frame(res["shortlist"]), SHORTLIST_COLUMNS),
        ]
    return "\n".join(lines)


def common_pairs(frames, cand, motor_family: str, reducer_family: str):
    """Commercial pairs of one family combination, feasible when they drive every axis."""
    if not frames:
        return None
    keys = ["motor", "reducer"]
    mf, rf = cand.motors["family"], cand.reducers["family"]
    sel = [
        f[(f["motor"].map(mf) == motor_family).to_numpy()
          & (f["reducer"].map(rf) == reducer_family).to_numpy()]
        for f in frames
    ]  # fmt: skip
    base = sel[0][[*keys, "M_n_Nm", "beta"]].copy()
    feas = pd.concat([s_.set_index(keys)["feasible"] for s_ in sel], axis=1).all(axis=1)
    base["feasible"] = feas.reindex(pd.MultiIndex.from_frame(base[keys])).to_numpy(bool)
    base["energy_J"] = (
        sum(s_.set_index(keys)["energy_J"] for s_ in sel)
        .reindex(pd.MultiIndex.from_frame(base[keys]))
        .to_numpy()
    )
    return base


def machine_figures(res: dict, case, folder: Path, charts=()) -> tuple[list, dict]:
    """Machine figures (maps, trade-off, Pareto fronts; maps and trade-off also saved as
    PNG in ``folder``) and, per axis, the charts of its unit and of the ``charts`` pairs."""
    from mdsel.report.figures import (
        map_figure,
        pair_figures,
        pareto_figure,
        split_pair,
        tradeoff_figure,
    )
    from mdsel.select.stage2 import pareto

    figs = []
    for o in res.get("_optima", []):
        if "error" in o or "_problem" not in o:
            continue
        pairs = common_pairs(
            res.get("_frames", []), case.candidates, o["motor_family"], o["reducer_family"]
        )
        title = f"{case.name}: {o['motor_family']} + {o['reducer_family']}"
        fig = map_figure(o, case.optimizer.grid, pairs, (), title)
        name = f"map_{o['motor_family']}_{o['reducer_family']}.png".replace(" ", "_")
        (folder / name).write_bytes(fig[2])
        figs.append(fig)
    if res["tradeoff"]:
        fig = tradeoff_figure(res["tradeoff"], case.name)
        (folder / "tradeoff.png").write_bytes(fig[2])
        figs.append(fig)
    fronts = {}
    for a, f in zip(case.axes, res.get("_frames", []), strict=False):
        front = pareto(f, "energy_J", "mass_kg")
        fronts[a.name] = front[["motor", "reducer", "energy_J", "mass_kg"]].to_dict("records")
    if any(fronts.values()):
        figs.append(pareto_figure(fronts, case.name))
        (folder / "pareto.png").write_bytes(figs[-1][2])
    units = res.get("_units")
    label = (
        {f"{m}+{r}": (m, r) for m, r in zip(units["motor"], units["reducer"], strict=True)}
        if units is not None
        else {}
    )
    assignment = (res.get("fewest_units") or {}).get("assignment", {})
    per_axis = {}
    for a in case.axes:
        wanted = [label[assignment[a.name]]] if assignment.get(a.name) in label else []
        wanted += [split_pair(c) for c in charts]
        per_axis[a.name] = [f for m, r in dict.fromkeys(wanted) for f in
                            pair_figures(case, m, r, a.name)]  # fmt: skip
    return figs, per_axis


def machine_html(res: dict, case, folder: Path, charts=()) -> str:
    from mdsel.report.pages import machine_page

    figs, per_axis = machine_figures(res, case, folder, charts)
    files = [*sorted(p.name for p in folder.iterdir()), "report.html"]
    return machine_page(res, figs, per_axis, files)


def write_out(res: dict, case, out: Path, charts=()) -> None:
    """Everything into ``out``, safely (``mdsel.outdir``: a new folder or mdsel's own)."""
    from mdsel.outdir import write_folder
    from mdsel.report.csvout import spread_lists, write_csv

    def fill(tmp: Path) -> None:
        (tmp / "machine.json").write_text(dumps(public(res)))
        for a, f in zip(case.axes, res.get("_frames", []), strict=False):
            write_csv(f, tmp / f"pairs_{a.name}.csv")
        write_csv(spread_lists(res["tradeoff"], "units", "unit"), tmp / "tradeoff.csv")
        write_csv(records_frame(res["shortlist"]), tmp / "shortlist.csv")
        html_text = machine_html(res, case, tmp, charts)
        (tmp / "report.html").write_text(html_text, encoding="utf-8")

    write_folder(out, fill, "machine")


def run_machine(args) -> str:
    if args.out:
        from mdsel.outdir import check_folder

        check_folder(args.out)  # before any work; checked again when it is written
    case = load_case(args.case)
    from mdsel.report.progress import make_progress

    bar = make_progress(not args.json, "trade-off")
    problem = case.machine_problem()
    res = solve_machine(
        problem, args.objective, args.max_units, args.count, args.direct_drive, args.top, bar
    )

    text = "" if args.json else machine_text(res)
    if getattr(args, "uncertainty", None):
        from mdsel.report.uncertainty import uncertainty_text
        from mdsel.study.uncertainty import uncertainty_study

        res = replace(res, uncertainty=uncertainty_study(
            problem, args.uncertainty, args.seed, args.scheduler, args.workers,
            make_progress(not args.json, "uncertainty"), objective=args.objective,
            top=args.top, count=args.count, max_units=args.max_units,
            direct_only=args.direct_drive,
        ))  # fmt: skip
        text = text if args.json else f"{text}\n{uncertainty_text(res['uncertainty'])}"
    if args.out:
        write_out(res, case, args.out, getattr(args, "chart", None) or ())
    return dumps(public(res)) if args.json else text


__all__ = ["machine_text", "run_machine", "write_out"]
