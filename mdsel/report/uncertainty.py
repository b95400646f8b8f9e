"""Text of an uncertainty study (mdsel.study.uncertainty): formats, computes nothing."""

from __future__ import annotations

from mdsel.report.answer import fit_table, wrap
from mdsel.report.text import fmt


def _pct(p) -> str:
    return "-" if p is None else f"{100 * p:.0f} %"


def _energy(e: dict) -> str:
    return " / ".join(fmt(e[k], 5) if e[k] is not None else "-" for k in e)


def uncertainty_text(u: dict) -> str:
    """The study as lines: per shortlisted unit and for the fewest-units answer."""
    pcts = "/".join(f"p{p:g}" for p in u["percentiles"])
    lines = [
        f"uncertainty of the estimated catalog values: {u['valid_samples']} of "
        f"{u['samples']} samples valid (seed {u['seed']}; {u['rejected_draws']} draws "
        f"rejected for failing the catalog checks)"
    ]
    if u["invalid_samples"]:
        why = "; ".join(f"{k} ({n})" for k, n in u["rejected_reasons"].items())
        lines.append(
            f"  {u['invalid_samples']} samples without a valid draw: each of their "
            f"{u.get('attempts_per_sample', '?')} draws failed the catalog checks"
            + (f", most often: {why}" if why else "")
        )
    part = u.get("partial")
    if part:
        lines.append(
            f"  PARTIAL: {part['done']} of {part['asked']} samples done ({part['why']}); "
            "the figures below are over those only"
        )
    # laid out like every other table (report.answer.fit_table): no index column
    headers = ["motor", "reducer", "P(feasible)", "P(best)", f"energy {pcts} [J]"]
    rows = [
        [p["motor"], p["reducer"], _pct(p["p_feasible"]), _pct(p["p_best"]),
         _energy(p["energy_J"])]
        for p in u["shortlist"]
    ]  # fmt: skip
    if rows:
        lines += ["common units:", *fit_table(headers, rows, [False, False, True, True, True])]
    f = u["fewest_units"]
    if f["units"]:
        counts = ", ".join(f"{c}: {k}" for c, k in f["resolved_count"].items())
        lines.append(
            f"fewest units ({', '.join(f['units'])}): P(feasible) {_pct(f['p_feasible'])}, "
            f"P(still the answer) {_pct(f['p_best'])}, E_J {pcts} {_energy(f['energy_J'])}; "
            f"re-solved count (units: samples) {counts}"
        )
    for rule, why in u["drawn_rules"].items():
        lines.append(f"  drawn: {rule} ({why})")
    if u["held_rules"]:
        lines.append(f"  held at the estimate (no error law): {'; '.join(u['held_rules'])}")
    return "\n".join(wrap(lines))


__all__ = ["uncertainty_text"]
