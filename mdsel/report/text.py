"""Readable terminal summaries."""

from __future__ import annotations

import math

import pandas as pd


def fmt(x, digits: int = 4) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    if isinstance(x, float):
        return f"{x:.{digits}g}"
    return str(x)


def table(df: pd.DataFrame, digits: int = 4) -> str:
    """A plain-text table, non-finite numbers shown as '-'."""
    shown = df.copy()
    for c in shown.columns:
        if pd.api.types.is_float_dtype(shown[c]):
            shown[c] = shown[c].map(lambda v: fmt(v, digits))
    return shown.to_string()


def pair_summary(r: dict) -> str:
    e = r["energy_J"]
    lines = [
        f"{r['case']} — axis {r['axis']}",
        f"  motor {r['motor']} ({r['motor_family']}), inverter {r['inverter']}, "
        f"reducer {r['reducer']} (beta = {fmt(r['beta'])})",
        f"  cycle t_c = {fmt(r['cycle_time_s'], 6)} s, "
        f"omega_l,RMS = {fmt(r['omega_l_rms_rad_s'])} rad/s, "
        f"L_RMS = {fmt(r['L_rms_Nm'])} N m, beta_lim = {fmt(r['beta_speed_limit'])}",
        f"  thermal    M_RMS = {fmt(r['M_rms_Nm'])} N m  <=  M_lim = {fmt(r['M_lim_Nm'])} N m "
        f"(at omega_m,RMS = {fmt(r['omega_m_rms_rad_s'])} rad/s)",
        f"  peak       |M|max = {fmt(r['M_peak_Nm'])} N m  <=  M_max = {fmt(r['M_max_Nm'])} N m",
        f"  speed      omega_m,max = {fmt(r['omega_m_peak_rad_s'])} rad/s  <=  "
        f"{fmt(r['omega_m_max_rad_s'])} rad/s",
        f"  energy ({r['regeneration']} regeneration): total {fmt(e['total'] / 1e3, 5)} kJ = load "
        f"{fmt(e['load'] / 1e3)} + reducer {fmt(e['reducer'] / 1e3)} + copper "
        f"{fmt(e['copper'] / 1e3)} + iron {fmt(e['iron'] / 1e3)} + inverter "
        f"{fmt(e['inverter'] / 1e3)}"
        f" + inertia {fmt(e['inertia_damping'] / 1e3)} kJ; braking {fmt(e['braking'] / 1e3)} kJ",
        f"  feasible: {'yes' if r['feasible'] else 'NO'}",
    ]
    for v in r["violations"]:
        lines.append(
            f"    violated {v['constraint']}: {fmt(v['value'])} > {fmt(v['limit'])} {v['unit']}"
        )
    if r["estimated"]:
        lines.append(f"  rests on {len(r['estimated'])} estimated catalog values:")
        lines += [f"    ~ {s}" for s in r["estimated"]]
    return "\n".join(lines)


__all__ = ["fmt", "pair_summary", "table"]
