"""``mdsel axis``: stage 1 + stage 2 on one axis, as text, JSON and a map."""

from __future__ import annotations

import pandas as pd

from mdsel.case import load_case
from mdsel.report.jsonout import dumps
from mdsel.report.text import energy_unit, fmt, table
from mdsel.select.axis import solve_axis

OBJ_UNIT = {
    "energy": ("energy_J", 1e-3, "kJ"),
    "mass": ("mass_kg", 1, "kg"),
    "rms_torque": ("M_rms_Nm", 1, "N m"),
    "rated_torque": ("M_n_Nm", 1, "N m"),
}


def optimum_line(o: dict, objective: str) -> str:
    _, s, u = OBJ_UNIT[objective]
    ek, eu = energy_unit(o.get("energy_J") or 0.0)
    if objective == "energy":
        s, u = 1 / ek, eu
    if "error" in o:
        return f"  {o['motor_family']} + {o['reducer_family'] or 'direct drive'}: {o['error']}"
    state = "optimal" if o["feasible"] else f"NOT feasible/converged ({o['message']})"
    also = "" if objective == "energy" else f", energy = {fmt(o['energy_J'] / ek, 5)} {eu}"
    return (
        f"  {o['motor_family']} + {o['reducer_family']}: M_n* = {fmt(o['M_n_Nm'])} N m, "
        f"beta* = {fmt(o['beta'])}, {objective} = {fmt(o['value'] * s, 5)} {u}{also}; active: "
        f"{', '.join(o['active_constraints']) or 'none'}; {state}; "
        f"{sum(not s_['skipped'] for s_ in o['starts'])} starts"
    )


def beta_lim_text(res: dict) -> str:
    b = res["beta_speed_limit"]
    if isinstance(b, list):
        return f"{fmt(min(b))} ... {fmt(max(b))} ({len(b)} rated speeds)"
    return fmt(b)


def pairs_table(records, objective) -> str:
    if not records:
        return "  (none)"
    df = pd.DataFrame(records)
    cols = [
        c
        for c in (
            "motor",
            "reducer",
            "M_n_Nm",
            "beta",
            "energy_J",
            "mass_kg",
            "M_rms_Nm",
            "gap_pct",
        )
        if c in df
    ]
    df = df[cols].copy()
    k, unit = energy_unit(float(df["energy_J"].abs().max()) if df["energy_J"].notna().any() else 0)
    df["energy_J"] = df["energy_J"] / k
    df = df.rename(columns={"energy_J": f"energy_{unit}"})
    return table(df, 5)


def run_axis(args) -> str:
    case = load_case(args.case)
    from mdsel.report.progress import make_progress

    bar = make_progress(not args.json, "scoring pairs")
    res = solve_axis(case, args.axis, args.objective, args.top, bar)
    if args.plot:
        from mdsel.report.plots import objective_map

        best = res["continuous_optimum"]
        opts = [o for o in res["_optima"] if "error" not in o]
        o = best and next(
            x
            for x in opts
            if x["motor_family"] == best["motor_family"]
            and x["reducer_family"] == best["reducer_family"]
        )
        o = o or (opts[0] if opts else None)
        if o is not None:
            pairs = res["_pairs"]
            rf = o["reducer_family"]
            sel = pairs[
                (pairs["motor_family"] == o["motor_family"]) & (pairs["reducer_family"] == rf)
            ]
            sl = pd.DataFrame(res["shortlist"][:1])
            top = list(sl.iterrows()) if len(sl) else []
            objective_map(
                o["_problem"],
                o if o["feasible"] else None,
                sel,
                top,
                args.plot,
                n=case.optimizer.grid,
                title=f"{case.name} — {o['motor_family']} + {rf}",
            )
    if args.json:
        return dumps({k: v for k, v in res.items() if not k.startswith("_")})
    lines = [
        f"{case.name} — axis {res['axis']} ({res['regeneration']} regeneration)",
        f"  t_c = {fmt(res['cycle_time_s'], 6)} s, omega_l,RMS = {fmt(res['omega_l_rms_rad_s'])} "
        f"rad/s, L_RMS = {fmt(res['L_rms_Nm'])} N m, beta_lim = {beta_lim_text(res)}",
        f"theoretical optimum ({res['objective']}, stage 1):",
        *[optimum_line(o, res["objective"]) for o in res["continuous_optima"]],
    ]
    if res.get("sensitivity"):
        s = res["sensitivity"]
        lines.append(
            f"  sensitivity to the catalog fit ({s['fit']}): "
            + (
                s["error"]
                if "error" in s
                else f"M_n {fmt(s['shift_M_n_pct'], 3)} %, beta {fmt(s['shift_beta_pct'], 3)} %, "
                f"value {fmt(s['shift_value_pct'], 3)} %"
            )
        )
    lines += [
        f"commercial pairs (stage 2): {res['pairs_feasible']} of {res['pairs_total']} feasible",
        "shortlist (best feasible):",
        pairs_table(res["shortlist"], res["objective"]),
    ]
    if res.get("nearest"):
        lines += ["nearest the optimum:", pairs_table(res["nearest"], res["objective"])]
    if res.get("infeasible"):
        lines.append(f"no feasible pair; binding constraints: {res['infeasible']}")
    n_est = sum(bool(r.get("estimated")) for r in res["shortlist"])
    if n_est:
        lines.append(
            f"({n_est} shortlisted pairs rest on estimated catalog values; --json lists them)"
        )
    return "\n".join(lines)


__all__ = ["run_axis"]
