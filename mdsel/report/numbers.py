"""How the reports write numbers: 4 significant digits, round-off residues as 0, one mark
for "not applicable" and one for "not given" (``docs/glossary.md``)."""

from __future__ import annotations

import math

import numpy as np

from mdsel.objectives import OBJECTIVES
from mdsel.report.glossary import NOT_APPLICABLE, NOT_GIVEN
from mdsel.units import SHOWN

DIGITS = 4
RESIDUE = 1e-9  # relative to the figure a value belongs to (its scale)
TINY = 1e-12  # absolute floor for values with no scale given

OBJECTIVE_SHOWN: dict[str, tuple[str, float, str]] = {
    name: (o.words, o.shown_factor, SHOWN[o.shown_unit]) for name, o in OBJECTIVES.items()
}
"""Objective name -> (words, factor from SI, unit) as the reports show its value, from
:data:`mdsel.objectives.OBJECTIVES`."""


def is_missing(x) -> bool:
    return x is None or (isinstance(x, float | np.floating) and math.isnan(x))


def clean_residue(x: float, scale: float | None = None) -> float:
    """0 for a round-off residue: |x| below 1e-9 of ``scale`` (or below 1e-12)."""
    floor = RESIDUE * abs(scale) if scale else TINY
    return 0.0 if abs(x) < max(floor, TINY) else x


def fmt(x, digits: int = DIGITS, scale: float | None = None, mark: str = NOT_APPLICABLE) -> str:
    """One number as text: ``digits`` significant digits, no exponent between 1e-3 and 1e9.

    ``None``/NaN give ``mark`` (``NOT_APPLICABLE`` by default, ``NOT_GIVEN`` for a value the
    catalog lacks); ±inf gives "∞"/"-∞"; integers and booleans are written as they are.
    """
    if is_missing(x):
        return mark
    if isinstance(x, bool | np.bool_):
        return "yes" if x else "no"
    if isinstance(x, int | np.integer):
        return str(int(x))
    if not isinstance(x, float | np.floating):
        return str(x)
    x = float(x)
    if math.isinf(x):
        return "∞" if x > 0 else "-∞"
    x = clean_residue(x, scale)
    if x == 0:
        return "0"
    x = float(f"{x:.{digits - 1}e}")  # round first: 9.9996 -> 10.00, not 10.000
    mag = math.floor(math.log10(abs(x)))
    if mag >= 9 or mag < -3:
        return f"{x:.{digits - 1}e}"
    if mag >= digits - 1:  # 12345 -> 12350: round to the significant digits, no decimals
        return f"{round(x, digits - 1 - mag):.0f}"
    return f"{x:.{digits - 1 - mag}f}"


def fmt_unit(x, unit: str, **kw) -> str:
    """``fmt(x)`` followed by its unit (no unit after a mark)."""
    s = fmt(x, **kw)
    return s if s in (NOT_APPLICABLE, NOT_GIVEN) or not unit or unit == "-" else f"{s} {unit}"


def energy_scale(value: float | None) -> tuple[float, str]:
    """(divisor, unit) to show an energy: kJ from 10 kJ up, J below."""
    v = 0.0 if value is None or is_missing(value) or not math.isfinite(value) else abs(value)
    return (1e3, "kJ") if v >= 1e4 else (1.0, "J")


def fmt_energy(value, scale: float | None = None) -> str:
    """An energy with J or kJ chosen by its size (residues relative to ``scale``)."""
    k, unit = energy_scale(value)
    if is_missing(value):
        return NOT_APPLICABLE
    return f"{fmt(value / k, scale=None if scale is None else scale / k)} {unit}"


def fmt_pct(x, **kw) -> str:
    """A percentage; residues (below 1e-9 of 100 %) as 0."""
    kw.setdefault("scale", 100.0)
    return fmt_unit(x, "%", **kw)


__all__ = [
    "DIGITS",
    "OBJECTIVE_SHOWN",
    "clean_residue",
    "energy_scale",
    "fmt",
    "fmt_energy",
    "fmt_pct",
    "fmt_unit",
    "is_missing",
]
