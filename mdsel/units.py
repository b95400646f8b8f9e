"""Units in catalog column names, converted to SI once, at load.

A catalog column is named ``<symbol>_<unit>`` (``J_m_kgcm2``, ``n_n_rpm``,
``k_f1_Wrpm``); dimensionless symbols carry no unit (``beta``, ``eta_dir``).
:func:`to_si` maps one file column to its canonical SI column and scale factor.
Speeds given as ``n_*`` in rpm become ``omega_*`` in rad/s.
"""

from __future__ import annotations

import math

RAD_S_PER_RPM = math.pi / 30.0  # 1 rpm in rad/s

# unit suffix in a file -> (canonical SI suffix, factor to SI). Longest match wins.
UNITS: dict[str, tuple[str, float]] = {
    "Nm": ("Nm", 1.0),
    "mNm": ("Nm", 1e-3),
    "rpm": ("rad_s", RAD_S_PER_RPM),
    "rad_s": ("rad_s", 1.0),
    "kgcm2": ("kgm2", 1e-4),
    "gcm2": ("kgm2", 1e-7),
    "kgm2": ("kgm2", 1.0),
    "kg": ("kg", 1.0),
    "g": ("kg", 1e-3),
    "A": ("A", 1.0),
    "mA": ("A", 1e-3),
    "ohm": ("ohm", 1.0),
    "mohm": ("ohm", 1e-3),
    "NmA": ("NmA", 1.0),
    "mNmA": ("NmA", 1e-3),
    "NmA2": ("NmA2", 1.0),
    "W": ("W", 1.0),
    "kW": ("W", 1e3),
    "WA": ("WA", 1.0),
    "WA2": ("WA2", 1.0),
    # iron losses P = k_f1 |n|, n in rpm: k_f1 [W s/rad] = k_f1 [W/rpm] / RAD_S_PER_RPM
    "Wrpm": ("Ws_rad", 1.0 / RAD_S_PER_RPM),
    "Ws_rad": ("Ws_rad", 1.0),
    "Wrpm2": ("Ws2_rad2", 1.0 / RAD_S_PER_RPM**2),
    "Ws2_rad2": ("Ws2_rad2", 1.0),
    "Nms_rad": ("Nms_rad", 1.0),
    "V": ("V", 1.0),
    "KW": ("KW", 1.0),
    "Hz": ("Hz", 1.0),
    "kHz": ("Hz", 1e3),
    # informative columns of the open drive-train catalogue import (docs/catalog_format.md)
    "Vs_rad": ("Vs_rad", 1.0),  # voltage constant k_e, line-to-line RMS
    "H": ("H", 1.0),
    "mH": ("H", 1e-3),
    "s": ("s", 1.0),
    "F": ("F", 1.0),
    "J": ("J", 1.0),
    "rad": ("rad", 1.0),
    "Nm_rad": ("Nm_rad", 1.0),
}

# Canonical SI names that drop their unit suffix (the paper's coefficient symbols).
BARE = {
    "k_t1_NmA": "k_t1",
    "k_t2_NmA2": "k_t2",
    "k_f1_Ws_rad": "k_f1",
    "k_f2_Ws2_rad2": "k_f2",
    "k_i0_W": "k_i0",
    "k_i1_WA": "k_i1",
    "k_i2_WA2": "k_i2",
    "d_m_Nms_rad": "d_m",
}

# how reports and violations spell a unit suffix: the one spelling of each unit shown
SHOWN: dict[str, str] = {
    "Nm": "N m",
    "rad_s": "rad/s",
    "rad_s2": "rad/s²",
    "A": "A",
    "W": "W",
    "J": "J",
    "kJ": "kJ",
    "kg": "kg",
    "kgm2": "kg m²",
    "V": "V",
    "ohm": "Ω",
    "s": "s",
    "": "-",
}

DIMENSIONLESS = {
    "beta", "eta_dir", "eta_inv", "eta_r", "d_r", "stages", "flipped", "pole_pairs", "axes",
    "regenerative",
}  # fmt: skip

_SUFFIXES = sorted(UNITS, key=len, reverse=True)


def split_unit(column: str) -> tuple[str, str | None]:
    """``'J_m_kgcm2'`` -> ``('J_m', 'kgcm2')``; dimensionless -> ``(name, None)``."""
    if column in DIMENSIONLESS:
        return column, None
    for suffix in _SUFFIXES:
        if column.endswith("_" + suffix) and len(column) > len(suffix) + 1:
            return column[: -len(suffix) - 1], suffix
    raise KeyError(column)


def to_si(column: str) -> tuple[str, float]:
    """Canonical SI column name and the factor that converts a file value to it.

    Raises ``KeyError`` when the column's unit is unknown.
    """
    symbol, unit = split_unit(column)
    if unit is None:
        return column, 1.0
    si_unit, factor = UNITS[unit]
    if unit == "rpm" and symbol.startswith("n_"):
        symbol = "omega_" + symbol[2:]
    elif unit == "rpm":
        raise KeyError(column)  # only speeds n_* may be in rpm
    name = f"{symbol}_{si_unit}"
    return BARE.get(name, name), factor


__all__ = ["BARE", "DIMENSIONLESS", "RAD_S_PER_RPM", "SHOWN", "UNITS", "split_unit", "to_si"]
