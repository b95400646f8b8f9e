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


def energy_unit(value: float) -> tuple[float, str]:
    """(divisor, unit) to print an energy: kJ from 10 kJ up, J below."""
    return (1e3, "kJ") if abs(value) >= 1e4 else (1.0, "J")


def pair_summary(r: dict) -> str:
    # J for small machines, kJ for large ones; round-off residues (1e-13 of the total) as 0
    total = abs(r["energy_J"]["total"] or 0.0)
    e = {
        key: (v if v is None or abs(v) > 1e-9 * total else 0.0) for key, v in r["energy_J"].items()
    }
    k, unit = energy_unit(total)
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
        f"  energy ({r['regeneration']} regeneration): total {fmt(e['total'] / k, 5)} {unit} = "
        f"load {fmt(e['load'] / k)} + reducer {fmt(e['reducer'] / k)} + copper "
        f"{fmt(e['copper'] / k)} + iron {fmt(e['iron'] / k)} + inverter "
        f"{fmt(e['inverter'] / k)} + inertia {fmt(e['inertia_damping'] / k)} {unit}; "
        f"braking {fmt(e['braking'] / k)} {unit}",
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


__all__ = ["energy_unit", "fmt", "pair_summary", "table"]
