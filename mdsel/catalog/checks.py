"""Physical checks of a catalog, after its values are read and converted to SI.

:func:`check_physics` refuses data no real component can have, each with the file, the
line (row) and the column, so that a wrong value never turns into a flattering result:

* a column whose name is a near-misspelling of a known quantity (``mas_kg`` for
  ``mass_kg``): read as an unknown column it would leave the quantity empty, and the
  mass, say, would be estimated (or counted as 0);
* a motor's peak torque below its rated torque (``M_max < M_n``), a maximum speed below
  the rated speed (``n_max < n_n``: the rated point would lie outside the motor's own
  limit curve, where M_lim = 0) or an infinite maximum speed (stage 1 would skip the
  speed constraint silently);
* a peak current below the rated current, a stall torque or current below the rated one
  (the rated point would lie outside the continuous-service limit). What needs the
  completed model (a derived stall point, the limit curve M_lim(ω_n) ≥ M_n of Eq. 19-20)
  is checked by completion, ``mdsel/catalog/completion.py``.

Called by :func:`mdsel.catalog.io.load_catalog` on the values as read (before completion);
every shipped catalog passes (``tests/catalog/test_checks.py``).
"""

from __future__ import annotations

import difflib

import numpy as np
import pandas as pd

from mdsel.catalog.schema import BOUNDS, EFFICIENCIES, REQUIRED, UPPER
from mdsel.exceptions import CatalogError

# (smaller, larger, why): in every row where both are given, smaller <= larger
ORDER = {
    "motor": (
        ("M_n_Nm", "M_max_Nm", "the peak torque cannot be below the rated torque"),
        ("omega_n_rad_s", "omega_max_rad_s", "the rated speed would lie beyond the motor's "
         "maximum speed, outside its own limit curve (M_lim = 0 there)"),
        ("I_n_A", "I_max_A", "the peak current cannot be below the rated current"),
        ("M_n_Nm", "M_0_Nm", "the rated point would lie outside the continuous-service limit, "
         "which falls with speed from the stall point (Eq. 16-17, 19-20)"),
        ("I_n_A", "I_0_A", "the rated point would lie outside the continuous-service limit, "
         "which falls with speed from the stall point (Eq. 16-17, 19)"),
    ),
    "reducer": (),
    "inverter": (),
    "braking_resistor": (),
}  # fmt: skip
FINITE = {"motor": ("omega_max_rad_s",), "reducer": (), "inverter": (), "braking_resistor": ()}
EXTRA_COLUMNS = (  # read by completion, ratings and the MGDB importer besides the bounded ones
    "flipped",
    "I_nl_A",
    "I_2_A",
    "I_inv_max_A",
    "M_idle_Nm",
    "M_out_em_Nm",
    "omega_idle_rad_s",
    "omega_in_n_rad_s",
    "omega_nl_rad_s",
)


def known_columns() -> set[str]:

    return (
        set(BOUNDS)
        | set(UPPER)
        | set(EFFICIENCIES)
        | {c for cols in REQUIRED.values() for c in cols}
        | set(EXTRA_COLUMNS)
    )


def _row(i: int, lines) -> str:
    return f"line {lines[i]}" if lines is not None else f"row {i + 2}"


def check_physics(
    df: pd.DataFrame, kind: str, where: str, lines=None, file_col: dict | None = None
) -> None:
    """Raise :class:`CatalogError` for the first physically impossible value (module doc)."""
    file_col = file_col or {}
    known = known_columns()

    def named(col: str) -> str:
        f = file_col.get(col, col)
        return col if f == col else f"{col} (column {f})"

    for col in df.columns:
        if col not in known:
            close = difflib.get_close_matches(col, sorted(known), n=1, cutoff=0.8)
            if close:
                raise CatalogError(
                    f"line 1, column {file_col.get(col, col)!r} is not a known quantity; did "
                    "you mean "
                    f"{close[0]!r}? (a misspelled column would leave {close[0]} empty)",
                    where,
                )
    for col in FINITE[kind]:
        if col in df:
            v = df[col].to_numpy()
            bad = np.isinf(v)
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise CatalogError(
                    f"{_row(i, lines)} ({df.index[i]}): {named(col)} is infinite; give the "
                    "datasheet's maximum speed",
                    where,
                )
    for lo, hi, why in ORDER[kind]:
        if lo in df and hi in df:
            a, b = df[lo].to_numpy(), df[hi].to_numpy()
            bad = (a > b * (1 + 1e-9)) & ~np.isnan(a) & ~np.isnan(b)
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise CatalogError(
                    f"{_row(i, lines)} ({df.index[i]}): {named(hi)} = {b[i]:g} is below "
                    f"{named(lo)} = {a[i]:g}: {why}",
                    where,
                )


__all__ = ["FINITE", "ORDER", "check_physics", "known_columns"]
