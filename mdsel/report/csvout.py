"""CSV files a spreadsheet reads: every cell a number, a word or empty, every column name
with its unit, a ``reason`` column saying why cells are empty, lists spread over columns."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from mdsel.keys import formula_safe
from mdsel.model.limits import LIMITS

ENERGY_TERMS = ("E_load_J", "E_reducer_J", "E_inertia_J", "E_copper_J", "E_iron_J",
                "E_inverter_J", "E_braking_J")  # fmt: skip


# the results that need the motor's loss data (Eq. 10-18, 27): not computed without it
LOSS_RESULTS = {"energy_J", "P_loss_mean_W", "I_lim_A2", *ENERGY_TERMS}
LOSS_RESULTS -= {"E_load_J", "E_reducer_J"}


def _limit_columns() -> set[str]:
    return {c.limit for c in LIMITS.values()}


def _why(col: str, value: float, feasible, no_loss: bool = False) -> str:
    if no_loss and col == "P_star_W":
        return "not given (no loss data)"
    if no_loss and col in LOSS_RESULTS:
        return "not computed (no loss data)"
    limitish = col in _limit_columns() or col.startswith("margin_")
    if np.isinf(value):
        if limitish:
            return "no limit" if value > 0 else "violated without bound"
        return "unbounded"
    if limitish:
        return "not given (unchecked)"
    if feasible is False:
        return "not computed (infeasible pair)"
    return "not defined"


def clean_frame(df: pd.DataFrame) -> pd.DataFrame:
    """Non-finite numbers become empty cells; ``reason`` lists, per row, which columns are
    empty and why."""
    out = df.copy()
    num = [c for c in out.columns if pd.api.types.is_float_dtype(out[c])]
    values = out[num].to_numpy(float) if num else np.empty((len(out), 0))
    bad = ~np.isfinite(values)
    feas = out["feasible"].to_numpy(bool) if "feasible" in out else None
    # a motor without loss data (torque-only sizing) has P* = NaN
    no_loss = out["P_star_W"].isna().to_numpy() if "P_star_W" in out else np.zeros(len(out), bool)
    reasons = []
    for i in range(len(out)):
        groups: dict[str, list[str]] = {}
        for j in np.flatnonzero(bad[i]):
            why = _why(
                num[j], values[i, j], None if feas is None else bool(feas[i]), bool(no_loss[i])
            )
            groups.setdefault(why, []).append(num[j])
        reasons.append("; ".join(f"{w}: {' '.join(cols)}" for w, cols in groups.items()))
    for k, c in enumerate(num):
        out[c] = np.where(bad[:, k], np.nan, values[:, k])
    if bad.any():
        out["reason"] = reasons
    return out  # column names as the result's (they carry their units at the source)


def spread_lists(records, key: str, prefix: str) -> pd.DataFrame:
    """Records (typed results or dicts) whose ``key`` holds a list: one column per position
    (``prefix_1``, ...)."""
    rows = []
    for rec in records:
        r = rec.to_dict() if hasattr(rec, "to_dict") else rec
        row = {k: v for k, v in r.items() if k != key}
        for i, v in enumerate(r.get(key) or (), 1):
            row[f"{prefix}_{i}"] = v
        rows.append(row)
    return pd.DataFrame(rows)


def formula_free(df: pd.DataFrame) -> pd.DataFrame:
    """``df`` with every text cell and column name that a spreadsheet would run as a
    formula (``=``, ``+``, ``-``, ``@``, tab, CR first) prefixed with ``'``
    (:func:`mdsel.keys.formula_safe`); numbers stay numbers."""
    out = df.rename(columns=lambda c: formula_safe(c) if isinstance(c, str) else c)
    for c in out.columns:
        if out[c].dtype == object or pd.api.types.is_string_dtype(out[c]):
            out[c] = out[c].map(formula_safe)
    return out


def csv_text(df: pd.DataFrame) -> str:
    """``clean_frame(df)`` as CSV text: empty cells for NaN, no index, no formulas."""
    return formula_free(clean_frame(df)).to_csv(index=False, na_rep="", lineterminator="\n")


def write_csv(df: pd.DataFrame, path) -> None:
    """:func:`csv_text` of ``df`` to ``path``."""
    Path(path).write_text(csv_text(df), encoding="utf-8")


__all__ = ["clean_frame", "csv_text", "formula_free", "spread_lists", "write_csv"]
