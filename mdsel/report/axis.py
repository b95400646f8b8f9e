"""``mdsel axis``: stage 1 + stage 2 on one axis, as text, JSON and a map."""

from __future__ import annotations

from mdsel.case import load_case
from mdsel.report.jsonout import dumps
from mdsel.report.numbers import fmt, fmt_energy, fmt_pct
from mdsel.report.text import (
    family_label,
    glossary_table,
    no_component_lines,
    records_frame,
    unchecked_text,
)
from mdsel.report.words import energy_sentence, estimated_sentences, infeasible_sentences
from mdsel.select.axis import solve_axis

OBJ_UNIT = {
    "energy": ("energy_J", 1e-3, "kJ"),
    "mass": ("mass_kg", 1, "kg"),
    "rms_torque": ("M_rms_Nm", 1, "N m"),
    "rated_torque": ("M_n_Nm", 1, "N m"),
}


def optimum_line(o: dict, objective: str) -> str:
    _, s, u = OBJ_UNIT[objective]
    if "error" in o:
        return f"  {o['motor_family']} + {family_label(o)}: {o['error']}"
    state = "optimal" if o["feasible"] else f"NOT feasible/converged ({o['message']})"
    value = fmt_energy(o["value"]) if objective == "energy" else f"{fmt(o['value'] * s)} {u}"
    also = "" if objective == "energy" else f", E = {fmt_energy(o['energy_J'])}"
    return (
        f"  {o['motor_family']} + {family_label(o)}: M_n* = {fmt(o['M_n_Nm'])} N m, "
        f"β* = {fmt(o['beta'])}, {objective} = {value}{also}; active: "
        f"{', '.join(o['active_constraints']) or 'none'}; {state}; "
        f"{sum(not s_['skipped'] for s_ in o['starts'])} starts"
    )


def beta_lim_text(res: dict) -> str:
    b = res["beta_speed_limit"]
    if isinstance(b, list):
        return f"{fmt(min(b))} ... {fmt(max(b))} ({len(b)} rated speeds)"
    return fmt(b)


PAIR_COLUMNS = (
    "motor",
    "reducer",
    "M_n_Nm",
    "beta",
    "energy_J",
    "mass_kg",
    "M_rms_Nm",
    "inertia_ratio",
    "gap_pct",
)


def pairs_table(records, objective=None) -> str:
    return glossary_table(records_frame(records), PAIR_COLUMNS)


def sensitivity_line(s: dict) -> str:
    if "error" in s:
        return f"  sensitivity to the catalog fit ({s['fit']}): {s['error']}"
    return (
        f"  sensitivity to the catalog fit (refitted by {s['fit']}): M_n* moves "
        f"{fmt_pct(s['shift_M_n_pct'])}, β* {fmt_pct(s['shift_beta_pct'])}, the objective "
        f"{fmt_pct(s['shift_value_pct'])}"
    )


def map_inputs(res: dict):
    """(optimum, commercial pairs of its families, best pair rows) for the map, or None."""
    best = res["continuous_optimum"]
    opts = [o for o in res["_optima"] if "error" not in o]
    o = best and next(
        x
        for x in opts
        if x["motor_family"] == best["motor_family"]
        and x["reducer_family"] == best["reducer_family"]
        and x.get("beta_range") == best.get("beta_range")
    )
    o = o or (opts[0] if opts else None)
    if o is None:
        return None
    pairs = res["_pairs"]
    rf = o["reducer_family"]
    sel = pairs[(pairs["motor_family"] == o["motor_family"]) & (pairs["reducer_family"] == rf)]
    sl = records_frame(res["shortlist"][:1])
    return o, sel, (list(sl.iterrows()) if len(sl) else [])


def write_axis_html(res: dict, case, path, best_map, charts=()) -> None:
    """The HTML report of one axis: tables, the map, the charts of the best pair and of
    ``charts`` (MOTOR+REDUCER), written atomically."""
    from mdsel.report.figures import map_figure, pair_figures, split_pair
    from mdsel.report.pages import axis_page
    from mdsel.report.safe_write import write_text_atomic

    figs = []
    if best_map is not None:
        o, sel, top = best_map
        title = f"{case.name} — {o['motor_family']} + {o['reducer_family']}"
        figs.append(map_figure(o, case.optimizer.grid, sel, top, title))
    wanted = [(r["motor"], r["reducer"]) for r in res["shortlist"][:1]]
    wanted += [split_pair(c) for c in charts]
    for m, r in dict.fromkeys(wanted):
        figs += pair_figures(case, m, r, res["axis"])
    write_text_atomic(path, axis_page(res, figs))


def unchecked_lines(records) -> list[str]:
    """One line per reported reducer whose ratings are missing ("ratings unchecked")."""
    seen = {r["reducer"]: tuple(r["unchecked"]) for r in records if r.get("unchecked")}
    by_missing: dict[tuple, list[str]] = {}
    for red, miss in seen.items():
        by_missing.setdefault(miss, []).append(red)
    return [unchecked_text(", ".join(reds), list(m)) for m, reds in by_missing.items()]


def run_axis(args) -> str:
    if args.plot:
        from mdsel.outdir import check_plot

        check_plot(args.plot)  # before any work; checked again when it is written
    case = load_case(args.case)
    from mdsel.report.progress import make_progress

    bar = make_progress(not args.json, "scoring pairs")
    res = solve_axis(case.axis_problem(args.axis), args.objective, args.top, bar)
    if args.plot or args.html:
        best_map = map_inputs(res)
        if args.plot and best_map is not None:
            from mdsel.report.figures import map_figure

            o, sel, top = best_map
            title = f"{case.name} — {o['motor_family']} + {o['reducer_family']}"
            from mdsel.outdir import write_png

            write_png(args.plot, map_figure(o, case.optimizer.grid, sel, top, title)[2])
    if args.html:
        write_axis_html(res, case, args.html, best_map, args.chart or ())
    if args.json:
        return dumps(res)
    lines = [
        f"{case.name} — axis {res['axis']} ({res['regeneration']} regeneration)",
        f"  t_c = {fmt(res['cycle_time_s'])} s, ω_l,RMS = {fmt(res['omega_l_rms_rad_s'])} "
        f"rad/s, L_RMS = {fmt(res['L_rms_Nm'])} N m, β_lim = {beta_lim_text(res)}",
        f"theoretical optimum ({res['objective']}, stage 1):",
        *[optimum_line(o, res["objective"]) for o in res["continuous_optima"]],
        *no_component_lines(res["continuous_optima"]),
    ]
    if res.get("sensitivity"):
        lines.append(sensitivity_line(res["sensitivity"]))
    lines += [
        f"commercial pairs (stage 2): {res['pairs_feasible']} of {res['pairs_total']} feasible",
        "shortlist (best feasible):",
        pairs_table(res["shortlist"], res["objective"]),
    ]
    if res.get("nearest"):
        lines += ["nearest the optimum:", pairs_table(res["nearest"], res["objective"])]
    if res.get("infeasible"):
        lines += infeasible_sentences(
            res["infeasible"]["binding_constraints"], res.get("pairs_total")
        )
    if res["shortlist"] and res["shortlist"][0].get("estimated"):
        best = res["shortlist"][0]
        lines.append(
            f"~ the best pair {best['motor']}+{best['reducer']} rests on estimated values:"
        )
        lines += [f"  {x}" for x in estimated_sentences(best["estimated"])]
    if res["shortlist"] and (energy := energy_sentence(res["shortlist"][0])):
        lines.append(energy)
    lines += unchecked_lines(res["shortlist"] + res.get("nearest", []))
    n_est = sum(bool(r.get("estimated")) for r in res["shortlist"])
    if n_est:
        lines.append(f"({n_est} shortlisted pairs rest on estimated values; --json lists them)")
    return "\n".join(lines)


__all__ = ["run_axis"]
