"""The paper's continuous-service model (Eq. 19-20) against makers' printed S1 curves.

A maker's S1 curve is the torque a motor gives continuously at each speed. The model's own
curve, M_lim(ω) = g(I_lim(ω)) (Eq. 19-20), follows from the motor's sheet values as mdsel
completes them (stall loss P*, iron-loss coefficients k_f1, k_f2, torque law k_t1, k_t2);
this module scores it against the printed curve at a few speeds. The only printed curves in
the open drive-train catalogue are Siemens' for the S-1FK2/S-1FT2 motors on SINAMICS S210
(``siemens/s1_curves_s210``: one row per vertex of the drawn line, linear in between).

The relative error is (M_model − M_S1)/M_S1: positive means the model allows more
continuous torque than the maker prints (not conservative). The model's thermal check is
used up to the rated speed only (``rms_speed``: ω_m,RMS ≤ ω_n, :mod:`mdsel.model.limits`),
so the errors are scored on [0, ω_n]; beyond it (up to where the printed line ends) they are
reported apart, as information.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from mdsel.catalog.completion import complete_motors
from mdsel.catalog.io import Catalog, load_catalog, read_sidecar
from mdsel.exceptions import CatalogError
from mdsel.model.motor import limit_torque

# speeds of the comparison on [0, ω_n], as fractions of the rated speed
RATED_FRACTIONS = (0.0, 0.2, 0.4, 0.6, 0.8, 1.0)
CURVE_TABLE = "s1_curves_s210.csv"  # the table's file name in data/odc/siemens/
CURVE_SOURCE = "motors_s210.csv"  # the motor table those curves go with


def read_curves(path: str | Path) -> dict[str, np.ndarray]:
    """S1 curves by article: an (n, 2) array of (speed [rad/s], torque [N·m]), rising speed.

    The file has the columns ``article,speed_rad_s,torque_nm`` (the catalogue's schema v1)."""
    path = Path(path)
    out: dict[str, list[tuple[float, float]]] = {}
    with path.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        need = {"article", "speed_rad_s", "torque_nm"}
        if not need <= set(reader.fieldnames or ()):
            raise CatalogError(f"expected the columns {sorted(need)}", str(path))
        for line, row in enumerate(reader, start=2):
            try:
                point = (float(row["speed_rad_s"]), float(row["torque_nm"]))
            except ValueError:
                raise CatalogError(f"line {line}: speed_rad_s, torque_nm must be numbers",
                                   str(path)) from None  # fmt: skip
            out.setdefault(row["article"], []).append(point)
    curves = {a: np.array(sorted(p)) for a, p in out.items()}
    return curves


def curve_families(folder: str | Path) -> list[Catalog]:
    """The completed motor families of ``folder`` (an mdsel catalog folder, e.g. the
    shipped ``catalogs/odc``; its ``incomplete/`` is not read) converted from the motor table
    the S1 curves go with."""
    cats = []
    for path in sorted(Path(folder).glob("*.csv")):
        meta = read_sidecar(path)
        if meta.get("kind") != "motor" or CURVE_SOURCE not in str(meta.get("source", "")):
            continue
        cats.append(complete_motors(load_catalog(path)))
    return cats


@dataclass(frozen=True)
class MotorRow:
    """One completed motor: its family, supply voltage [V] and row of completed values."""

    family: str
    supply_V: float
    row: pd.Series


def _rows_by_article(cats: list[Catalog]) -> dict[str, list[MotorRow]]:
    out: dict[str, list[MotorRow]] = {}
    for cat in cats:
        V = float(cat.meta.get("supply_voltage_V") or np.nan)
        for name, row in cat.data.iterrows():
            out.setdefault(str(name), []).append(MotorRow(cat.family, V, row))
    return out


def model_torque(row: pd.Series, omega) -> np.ndarray:
    """M_lim(ω) [N·m] of one completed motor at speeds ``omega`` [rad/s] (Eq. 19-20)."""
    lim = ("P_star_W", "R_ohm", "d_r", "k_f1", "k_f2", "k_t1", "k_t2")
    return np.asarray(limit_torque(np.asarray(omega, float), *(row[c] for c in lim)), float)


def compare(curves: dict[str, np.ndarray], cats: list[Catalog]) -> pd.DataFrame:
    """One row per (motor, speed): the printed and modelled S1 torque and their relative
    error, ``in_range`` True on [0, ω_n]. A motor whose curve belongs to the 400 V supply is
    compared in its 400 V family (the table's convention: the 400 V curve where the motor has
    400 V rated data, else the 240 V one); motors without a completed family are skipped."""
    rows = _rows_by_article(cats)
    out = []
    for article, pts in sorted(curves.items()):
        cands = rows.get(article)
        if not cands:
            continue
        m = max(cands, key=lambda c: (c.supply_V >= 380, c.supply_V))  # 400 V if present
        w_n = float(m.row["omega_n_rad_s"])
        w_in = w_n * np.asarray(RATED_FRACTIONS)
        w_out = pts[pts[:, 0] > w_n, 0]
        w = np.concatenate([w_in, w_out])
        M_s1 = np.interp(w, pts[:, 0], pts[:, 1])  # linear between the vertices (the table's rule)
        M_mod = model_torque(m.row, w)
        with np.errstate(divide="ignore"):  # a line ending at 0 N·m: an infinite error there
            err = (M_mod - M_s1) / M_s1
        inside = [True] * len(w_in) + [False] * len(w_out)
        for wi, a, b, e, ins in zip(w, M_s1, M_mod, err, inside, strict=True):
            out.append({"motor": article, "family": m.family, "supply_V": m.supply_V,
                        "omega_rad_s": wi, "speed_frac": wi / w_n, "in_range": ins,
                        "M_s1_Nm": a, "M_model_Nm": b, "M_0_Nm": float(m.row["M_0_Nm"]),
                        "err": e})  # fmt: skip
    return pd.DataFrame(out)


def summary(points: pd.DataFrame) -> pd.DataFrame:
    """Per motor, over its speeds on [0, ω_n]: median and worst (largest |error|, signed)
    relative error and the most optimistic one (max); beyond ω_n, where the printed line
    falls to its end (often 0 N·m), the largest excess of the model over the curve as a
    fraction of the stall torque, max (M_model − M_S1)/M_0."""

    def worst(e: pd.Series) -> float:
        return float(e.iloc[int(np.argmax(np.abs(e.to_numpy())))]) if len(e) else np.nan

    recs = []
    for motor, g in points.groupby("motor", sort=True):
        inn, out = g[g["in_range"]], g[~g["in_range"]]
        recs.append({"motor": motor, "family": g["family"].iloc[0],
                     "n_speeds": len(inn), "median": float(inn["err"].median()),
                     "worst": worst(inn["err"]), "max": float(inn["err"].max()),
                     "beyond_n_of_M0": float(((out["M_model_Nm"] - out["M_s1_Nm"])
                                              / out["M_0_Nm"]).max()) if len(out) else np.nan,
                     "n_beyond": len(out)})  # fmt: skip
    return pd.DataFrame(recs).set_index("motor")


__all__ = [
    "CURVE_TABLE",
    "RATED_FRACTIONS",
    "MotorRow",
    "compare",
    "curve_families",
    "model_torque",
    "read_curves",
    "summary",
]
