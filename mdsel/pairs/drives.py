"""Drives chosen with the pair (issue 20, item 2; beyond the paper, docs/model.md).

The paper gives each motor one inverter, the smallest whose peak current covers the
motor's (Sec. 3.1, :func:`mdsel.pairs.candidates.attach_inverters`). When a case names
drive families (``catalogs: drives:``), each motor is instead offered every *compatible*
drive, and stage 2 scores motor × reducer × drive: a candidate motor row here is one
motor with one drive (named ``<motor>@<drive>``; column ``motor_part`` keeps the motor's
part number, ``inverter`` the drive's, ``drive_family`` its family).

Compatible, pruned before any scoring (so the search stays bounded):

* voltage class: the drive family's ``supply_voltage_V`` equals the motor family's (where
  both give one);
* within one drive family, sorted by peak current, only the drives up to the first that
  covers the motor's whole range, I_max,drive ≥ I_max,motor and I_n,drive ≥ I_0,motor: a
  larger drive of the same family cannot pass a current check the covering one fails
  (the motor's own limits bind first; its DC link is the family's) and only adds k_i0
  losses and mass. Drives too small for the cycle stay: the checks reject them.

No motor or drive table of ``catalogs/`` carries a maker's pairing table (the MS2N and
AM8000 sheets say so), so none is applied.

Each row carries the drive's Eq. 12 coefficients (k_i0, k_i1, k_i2 with their
provenance: the sheet's where given, else the documented estimate), its continuous and
peak current (``I_drive_n_A``, ``I_inv_max_A``), overload time (``t_drive_max_s``, NaN
where the sheet gives none), DC link (``V_DC_V``) and mass. The motor's usable peak
torque is capped by the drive's peak current (Eq. 6), as in Sec. 3.1's capped case.
``drive_default`` marks the row of the drive Sec. 3.1 would assign (the smallest whose
peak current covers the motor's, else the family's largest): stage 1, which fits one
point per motor, reads those rows only.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from mdsel.catalog.completion import complete_inverters
from mdsel.catalog.io import Catalog
from mdsel.exceptions import CatalogError
from mdsel.model.inverter import assign_inverter
from mdsel.model.motor import torque_from_current

SEP = "@"
"""Between the motor's and the drive's part number in a candidate row's name."""


def _voltage_fits(motors: Catalog, drives: Catalog) -> bool:
    vm, vd = motors.meta.get("supply_voltage_V"), drives.meta.get("supply_voltage_V")
    return vm is None or vd is None or float(vm) == float(vd)


def drive_choices(I_m_max, I_m_0, I_d_max, I_d_n) -> list[np.ndarray]:
    """Per motor, the positions of the drives (one family, sorted by peak current) kept:
    every drive up to and including the first with I_max,drive ≥ I_max,motor and
    I_n,drive ≥ I_0,motor (all of them where none covers the motor) [A, RMS]."""
    I_d_max, I_d_n = np.asarray(I_d_max, float), np.asarray(I_d_n, float)
    out = []
    for im, i0 in zip(np.asarray(I_m_max, float), np.asarray(I_m_0, float), strict=True):
        covers = (I_d_max >= im * (1 - 1e-12)) & ~(I_d_n < i0 * (1 - 1e-12))
        first = int(np.argmax(covers)) if covers.any() else len(I_d_max) - 1
        out.append(np.arange(first + 1))
    return out


def attach_drives(motors: Catalog, drive_families: list[Catalog]):
    """Motor frame × compatible drives (module docstring): one row per (motor, drive),
    with the drive's columns. Returns ``(data, prov, V_DC, V_DC_prov)``, the last two the
    drives' DC link per row (NaN, "" where the sheet gives none) for
    :func:`mdsel.pairs.candidates.dc_link_columns`. Raises :class:`CatalogError` when no
    drive family fits the motor family's voltage class."""
    fits = [f for f in drive_families if _voltage_fits(motors, f)]
    if not fits:
        volts = ", ".join(f"{f.family}: {f.meta.get('supply_voltage_V')} V" for f in drive_families)
        raise CatalogError(
            f"no drive family fits the {motors.meta.get('supply_voltage_V')} V motors of "
            f"{motors.family} ({volts}); name a drive family of that voltage class",
            str(motors.path) if motors.path else None,
        )
    parts = [_family_rows(motors, fam) for fam in fits]
    d = pd.concat([x[0] for x in parts])
    p = pd.concat([x[1] for x in parts]).fillna("")
    return d, p, np.concatenate([x[2] for x in parts]), np.concatenate([x[3] for x in parts])


def _family_rows(motors: Catalog, fam: Catalog):
    done = complete_inverters(fam)
    inv = done.data.sort_values("I_max_A", kind="stable")
    iprov = done.prov.loc[inv.index]
    m, mp = motors.data, motors.prov
    I_n = inv["I_n_A"].to_numpy(float) if "I_n_A" in inv else np.full(len(inv), np.nan)
    I_0 = m["I_0_A"].to_numpy(float) if "I_0_A" in m else np.full(len(m), np.nan)
    keep = drive_choices(m["I_max_A"], I_0, inv["I_max_A"], I_n)
    default = assign_inverter(m["I_max_A"].to_numpy(float), inv["I_max_A"].to_numpy(float))
    default = np.where(default < 0, len(inv) - 1, default)
    im = np.concatenate([np.full(len(k), i) for i, k in enumerate(keep)])
    idx = np.concatenate(keep)
    d = m.iloc[im].copy()
    p = mp.iloc[im].copy()
    row = inv.iloc[idx]
    names = [f"{a}{SEP}{b}" for a, b in zip(m.index[im], row.index, strict=True)]
    d.index = p.index = pd.Index(names, name=m.index.name)
    d["motor_part"] = m.index.to_numpy()[im]
    d["inverter"] = row.index.to_numpy()
    d["drive_family"] = done.family
    d["drive_default"] = idx == default[im]
    p["motor_part"] = p["drive_family"] = p["drive_default"] = "derived:drives chosen with the pair"
    p["inverter"] = "derived:drives chosen with the pair"
    for col in ("k_i0", "k_i1", "k_i2"):
        d[col] = row[col].to_numpy()
        p[col] = iprov[col].iloc[idx].to_numpy()
    d["I_inv_max_A"] = row["I_max_A"].to_numpy()
    p["I_inv_max_A"] = iprov["I_max_A"].iloc[idx].to_numpy()
    d["I_drive_n_A"] = I_n[idx]
    p["I_drive_n_A"] = iprov["I_n_A"].iloc[idx].to_numpy() if "I_n_A" in iprov else ""
    has_t = "t_max_s" in row
    d["t_drive_max_s"] = row["t_max_s"].to_numpy(float) if has_t else np.nan
    p["t_drive_max_s"] = iprov["t_max_s"].iloc[idx].to_numpy() if has_t else ""
    d["m_inv_kg"] = row["mass_kg"].to_numpy()
    p["m_inv_kg"] = iprov["mass_kg"].iloc[idx].to_numpy()
    # the usable peak: the motor's, or what the drive's peak current gives (Eq. 6)
    M_inv = torque_from_current(d["I_inv_max_A"], d["k_t1"], d["k_t2"])
    capped = d["I_inv_max_A"].to_numpy(float) < d["I_max_A"].to_numpy(float)
    d["M_max_eff_Nm"] = np.where(capped, np.minimum(d["M_max_Nm"], M_inv), d["M_max_Nm"])
    d["inverter_limited"] = capped
    p["M_max_eff_Nm"] = np.where(capped, "derived:drive current limit", p["M_max_Nm"])
    p["inverter_limited"] = "derived:drives chosen with the pair"
    V = row["V_DC_V"].to_numpy(float) if "V_DC_V" in row else np.full(len(row), np.nan)
    Vp = iprov["V_DC_V"].iloc[idx].to_numpy() if "V_DC_V" in iprov else np.full(len(row), "")
    return d, p, V, Vp


__all__ = ["SEP", "attach_drives", "drive_choices"]
