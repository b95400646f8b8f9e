"""Readable terminal summaries."""

from __future__ import annotations

from dataclasses import asdict

import numpy as np
import pandas as pd

from mdsel.report.answer import answer_lines, fit_table, wrap
from mdsel.report.glossary import header, term
from mdsel.report.numbers import energy_scale, fmt
from mdsel.report.words import REGENERATION_WORDS, estimated_sentences
from mdsel.results import PairResult

# the columns of a table of pair records (shortlist, nearest), in text and HTML
PAIR_TABLE_COLUMNS = (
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


def records_frame(records) -> pd.DataFrame:
    """A table of result records (typed results or dicts), one row each."""
    return pd.DataFrame([r.to_dict() if hasattr(r, "to_dict") else r for r in records])


def table(df: pd.DataFrame, digits: int = 4) -> str:
    """A plain-text table of raw columns (catalog keys, documented in catalog_format.md)."""
    shown = df.copy()
    for c in shown.columns:
        if pd.api.types.is_float_dtype(shown[c]):
            shown[c] = shown[c].map(lambda v: fmt(v, digits))
    return shown.to_string()


def energy_unit(value: float) -> tuple[float, str]:
    """(divisor, unit) to print an energy: kJ from 10 kJ up, J below."""
    return energy_scale(value)


def columns_shown(df: pd.DataFrame, keys) -> list[tuple[str, list[str], bool]]:
    """(header, cells, numeric) per glossary key; energies share J or kJ by their size."""
    out = []
    for key in keys:
        if key not in df:
            continue
        t = term(key)
        col = df[key]
        numeric = pd.api.types.is_numeric_dtype(col) and not pd.api.types.is_bool_dtype(col)
        unit = None
        k = 1.0
        if numeric and "kJ" in t.units:
            finite = col.to_numpy(float)
            finite = finite[np.isfinite(finite)]
            k, unit = energy_scale(float(np.abs(finite).max()) if finite.size else 0.0)
        scaled = col / k if k != 1.0 else col
        cells = [fmt(v) for v in scaled]
        out.append((header(key, unit), cells, numeric))
    return out


def glossary_table(df: pd.DataFrame, keys, indent: str = "  ") -> str:
    """A table whose headers (symbol [unit]) are taken from the glossary; numbers right-
    aligned at 4 significant digits, text left-aligned, two spaces between columns."""
    cols = columns_shown(df, keys)
    if not cols or not len(df):
        return f"{indent}(none)"
    headers = [h for h, _, _ in cols]
    rows = [[cells[i] for _, cells, _ in cols] for i in range(len(df))]
    return "\n".join(fit_table(headers, rows, [n for _, _, n in cols], indent))


def pair_summary(r: PairResult, verbose: bool = False) -> str:
    """The terminal report of ``mdsel evaluate``: the answer box, then every check, the
    figures of a maker's sizing sheet and the energy split; ``verbose`` adds β_lim and the
    long note on estimated values."""
    # J for small machines, kJ for large ones; round-off residues (1e-13 of the total) as 0
    total = abs(r.energy.total_J or 0.0)
    e = {
        key: (v if v is None or abs(v) > 1e-9 * total else 0.0)
        for key, v in asdict(r.energy).items()
    }
    k, unit = energy_unit(total)
    ld = r.load
    blim = f", β_lim = {fmt(ld.beta_speed_limit)}" if verbose else ""
    lines = answer_lines(r.answer, r.case) if r.answer is not None else []
    lines += [
        "",
        f"details — {r.case}, axis {r.axis}",
        f"  motor {r.motor} ({r.motor_family}), inverter {r.inverter}, "
        f"reducer {r.reducer} (β = {fmt(r.beta)})",
        f"  cycle t_c = {fmt(ld.cycle_time_s)} s, ω_l,RMS = {fmt(ld.omega_l_rms_rad_s)} rad/s, "
        f"L_RMS = {fmt(ld.L_rms_Nm)} N m{blim}",
        f"  thermal    M_RMS = {fmt(r.M_rms_Nm)} N m  <=  M_lim = {fmt(r.M_lim_Nm)} N m "
        f"(at ω_m,RMS = {fmt(r.omega_m_rms_rad_s)} rad/s)",
        f"  peak       |M|max = {fmt(r.M_peak_Nm)} N m  <=  M_max = {fmt(r.M_max_capped_Nm)} N m",
        f"  speed      ω_m,max = {fmt(r.omega_m_peak_rad_s)} rad/s  <=  "
        f"{fmt(r.omega_m_max_rad_s)} rad/s",
        f"  inertia    J_load/J_m = {fmt(r.inertia_ratio)}"
        + (
            f"  <=  {fmt(r.inertia_ratio_max)} (inertia_ratio_max)"
            if r.inertia_ratio_max is not None
            else " (no limit set: inertia_ratio_max)"
        ),
        *gearbox_lines(r),
        *vendor_lines(r),
        f"  energy ({REGENERATION_WORDS.get(r.regeneration, r.regeneration)}): total "
        f"{fmt(e['total_J'] / k)} {unit} = "
        f"load {fmt(e['load_J'] / k)} + reducer {fmt(e['reducer_J'] / k)} + copper "
        f"{fmt(e['copper_J'] / k)} + iron {fmt(e['iron_J'] / k)} + inverter "
        f"{fmt(e['inverter_J'] / k)} + inertia {fmt(e['inertia_damping_J'] / k)} {unit}; "
        f"braking {fmt(e['braking_J'] / k)} {unit}",
        f"  feasible: {'yes' if r.feasible else 'NO'}",
    ]
    for v in r.violations:
        lines.append(f"    violated {v.constraint}: {fmt(v.value)} > {fmt(v.limit)} {v.unit}")
    if r.unchecked:
        lines.append("  " + unchecked_text(r.reducer, list(r.unchecked)))
    if r.cycle_rate_note:
        lines.append("  ! " + r.cycle_rate_note)
    if r.estimated and verbose:
        lines.append(f"  ~ rests on {len(r.estimated)} estimated catalog values:")
        lines += [f"    {s}" for s in estimated_sentences(r.estimated)]
    return "\n".join(wrap(lines))


def vendor_lines(r: PairResult) -> list[str]:
    """The figures of a maker's sizing sheet, at the motor shaft."""
    v = r.vendor
    if v is None:
        return []
    return [
        f"  at the motor: load T_L = {fmt(v.T_L_Nm)} N m, accelerating T_P = "
        f"{fmt(v.T_P_Nm)} N m, decelerating T_S = {fmt(v.T_S_Nm)} N m, T_rms = "
        f"{fmt(v.T_rms_Nm)} N m, load inertia J_L = {fmt(v.J_L_motor_kgm2)} kg m²"
    ]


def gearbox_lines(r: PairResult) -> list[str]:
    """The gearbox-rating checks of one evaluated pair (docs/model.md), where rated."""
    out = []
    for label, v, lim, unit in (
        ("gearbox peak", "L_peak_Nm", "M_out_peak_lim_Nm", "N m (T2B)"),
        ("gearbox mean", "L_rating_Nm", "M_out_cont_Nm", "N m (T2N)"),
        ("input speed", "omega_m_peak_rad_s", "omega_in_max_rad_s", "rad/s (n1max)"),
        ("mean input", "omega_m_mean_rad_s", "omega_in_n_rad_s", "rad/s (n1N)"),
    ):
        limit = getattr(r, lim)
        if limit is not None and limit == limit:  # given (not NaN)
            out.append(f"  {label:<13}{fmt(getattr(r, v))}  <=  {fmt(limit)} {unit}")
    return out


def family_label(o) -> str:
    """A stage-1 combination's reducer family with its segment, e.g. 'br_8gp40 (reduction,
    β 3–10)' (continuous/segments.py); the family alone when it was not split. ``o``: an
    :class:`~mdsel.results.Optimum` or :class:`~mdsel.results.StageOneFailure`."""
    fam = o.reducer_family or "direct drive"
    br = o.beta_range
    return f"{fam} ({o.segment}, β {fmt(br[0])}–{fmt(br[1])})" if br else fam


def no_component_lines(optima, indent: str = "  ") -> list[str]:
    """In words, each optimum that lies where no component exists (a gap of its family)."""
    return [f"{indent}! {o.no_component}" for o in optima if o and o.no_component]


def unchecked_text(reducer: str, missing: list[str]) -> str:
    """One line, in words: a reducer whose catalog lacks ratings is not checked."""
    return (
        f"ratings unchecked: {reducer} {'have' if ', ' in reducer else 'has'} no "
        f"{', '.join(missing)} in the catalog, so the gearbox itself is not checked "
        "(feasible says nothing about it)"
    )


__all__ = [
    "columns_shown",
    "energy_unit",
    "family_label",
    "fmt",
    "gearbox_lines",
    "glossary_table",
    "no_component_lines",
    "pair_summary",
    "records_frame",
    "table",
    "unchecked_text",
]
