"""Import the Motor-Gearbox Database (MGDB, ekrimsk/MGDB) into mdsel catalogs.

MGDB (the catalog behind the CORDS selection tool) lists Maxon and Faulhaber DC and
brushless DC motors and gearboxes in SI units, one CSV per vendor and kind, plus a
compatibility list per vendor (``<vendor>_motors.csv``, ``<vendor>_gearboxes.csv``,
``<vendor>_compatibility.csv``; column meanings in the MGDB README). The files are read
where they are (``/work/shared/data/mgdb`` or ``$MDSEL_MGDB_DIR``), never copied.

:func:`import_mgdb` gives one motor and one reducer :class:`~mdsel.catalog.io.Catalog`
per vendor (``maxon_motors``, ``maxon_gearboxes``, …), in memory, with the vendor's
compatibility matrix and an :class:`ImportReport` (what was read, kept, skipped and why).
:func:`write_mdsel` writes them in mdsel's own format (``docs/catalog_format.md``).

Rules (values carried over unchanged get ``datasheet:MGDB <Vendor> (ekrimsk/MGDB 215cacc)``;
the others name their rule)
----------------------------------------------------------------------------------------

Motors — the paper's PMSM model (Sec. 2.2) with the DC/BLDC reading of its symbols:

* Torque law: linear, ``k_t1 = k_t`` (datasheet), ``k_t2 = 0`` (``estimated:linear-kt(MGDB)``).
* Copper loss ``d_r R I²`` with ``d_r = 1``. DC: R is the armature (terminal) resistance,
  exact. BLDC: MGDB's R is the terminal (phase-to-phase) resistance and k_t, I_nl, I_nom
  refer to the DC-equivalent current of block commutation (two phases in series carry
  it), so R·I² is exact for block commutation and within a few % for sinusoidal
  commutation; the model's current I is that DC-equivalent current (not a phase rms).
* No-load loss (``no_load="damping"``, default): the no-load torque k_t·I_nl, measured at
  the no-load speed ω_nl, becomes the viscous damping ``d_m = k_t I_nl / ω_nl`` of Eq. 1
  (``estimated:no-load-current(d_m=k_t I_nl/w_nl)``); iron losses ``k_f1 = k_f2 = 0``
  (``estimated:no-iron-loss-data``). As a torque, friction draws current and so counts in
  the copper loss and in the thermal check, as it does in the datasheets' own ratings
  (I_nom is a Joule-loss limit: (Rth1+Rth2)·R·I_nom² is ≈ 63 K for all 868 MGDB motors
  with thermal resistances, IQR 56–77 K). ``no_load="iron"`` instead puts the no-load
  torque into the iron loss, ``k_f1 = k_t I_nl`` (a Coulomb torque k_t I_nl times |ω|),
  ``d_m = 0``; then the limit curve is made to pass through the rated point,
  ``P* = R I_nom² + k_f1 ω_n`` (Eq. 16) — with ``P* = R I_nom²`` (I_0 = I_nom) the loss
  k_f1 ω_n alone reaches P* for 222 of the 640 Maxon motors (35 %), which would then have
  no continuous torque at their rated speed. ``no_load="none"``: d_m = k_f1 = k_f2 = 0.
  (Faulhaber's coulomb_friction/viscous_friction columns agree with k_t I_nl: where both
  are given, (C_0 + C_v ω_nl)/(k_t I_nl) = 0.98 ± 0.03; they are not used separately.)
* Thermal limit: ``I_n = I_nom`` (datasheet, max. continuous current) and, with a flat
  continuous-service curve (no iron loss), stall = rated: ``I_0 = I_nom``
  (``estimated:I_0=I_nom``), ``P* = d_r R I_0²`` (``derived:Eq.17``). Without I_nom:
  ``P* = ΔT_eff/(Rth1+Rth2)`` with ``ΔT_eff = 63 K`` (:data:`DT_EFF_K`, the median above:
  it is the rise the ratings imply with the 25 °C resistance R, i.e. it includes the hot
  winding's higher resistance) and ``I_n = I_0 = √(P*/(d_r R))``.
* Rated point (the size index): ``M_n = k_t I_n``; ``ω_n = max_cont_speed`` where finite
  (Faulhaber's rated speed), else the speed–torque line at the nominal voltage,
  ``ω_n = ω_nl − R I_n/k_t`` (``estimated:speed-torque-line``; Maxon's own definition of
  the nominal speed), capped at ω_max.
* Peak: ``M_max = max_int_torque`` where finite (never, in MGDB 215cacc) else
  ``I_max = min(V/R, 3 I_n)`` — the stall current at the supply voltage (V: the nominal
  voltage, or ``supply_voltage`` when given) or three times the continuous current (the
  usual peak/continuous ratio of Maxon ESCON/EPOS and Faulhaber MC drives,
  :data:`PEAK_FACTOR`), whichever is lower, not below I_0; ``M_max = k_t I_max``.
* Speed: ``ω_max = max_int_speed`` (datasheet; Inf = no limit). With ``supply_voltage``
  V_s, also ``ω_max ≤ V_s/k_t`` (no-load speed at V_s; ``estimated:no-load-speed-at-supply``).
* ``J_m = inertia``, ``mass``, ``V_n = V``, ``ω_nl``, ``I_nl`` and ``Rth = Rth1 + Rth2``
  are carried over (informative columns ``V_n_V``, ``omega_nl_rad_s``, ``I_nl_A``, ``Rth_KW``).

Gearboxes: ``beta = ratio`` (input/output speed), ``J_r = inertia`` (at the input; MGDB
writes 0 for "not given" — kept as 0, ``estimated:J_r-not-given(0)``), ``eta_dir =
efficiency``, ``eta_inv = eta_dir`` (``estimated:eta_inv=eta_dir``), ``mass``,
``M_out_max = max_int_torque``, ``M_out_cont = max_cont_torque`` (output side),
``stages``. MGDB's ``direction`` is the sense of the output relative to the input
(−1: spur gearheads with an odd number of stages); the model uses magnitudes and power
signs only, so these are kept and counted in the report.

Skipped rows (counted, with the file line and the reason, in :class:`ImportReport`):
motors without k_t, R, inertia (finite, > 0), of a type other than DC/BLDC, without any
thermal rating (I_nom nor Rth1+Rth2), rated speed or maximum speed; gearboxes without a
ratio or an efficiency in (0, 1]; empty or repeated keys (the first row is kept).
"""

from __future__ import annotations

import csv
import io
import os
from collections import Counter
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from mdsel.catalog.compat import Compatibility, read_compatibility, write_compatibility
from mdsel.catalog.io import Catalog, _validate_values
from mdsel.catalog.writer import Sink, folder_sink, write_catalog
from mdsel.exceptions import CaseError, CatalogError
from mdsel.keys import read_text

MGDB_REF = "ekrimsk/MGDB 215cacc"
ENV_VAR = "MDSEL_MGDB_DIR"
VENDOR_NAMES = {"maxon": "Maxon", "faulhaber": "Faulhaber"}

PEAK_FACTOR = 3.0  # I_max <= 3 I_nom: peak/continuous current of Maxon and Faulhaber drives
DT_EFF_K = 63.0  # median (Rth1+Rth2) R I_nom² over the 868 MGDB motors with both [K]
NO_LOAD_RULES = ("damping", "iron", "none")

MOTOR_FIELDS = (
    "key", "manufacturer", "ID", "type", "V", "k_t", "R", "L", "mass", "inertia",
    "omega_nl", "I_nl", "I_nom", "max_int_torque", "max_int_speed", "max_cont_speed",
    "max_cont_power", "coulomb_friction", "viscous_friction", "Rth1", "Rth2",
)  # fmt: skip
GEARBOX_FIELDS = (
    "key", "manufacturer", "ID", "type", "stages", "ratio", "mass", "inertia",
    "efficiency", "direction", "max_int_torque", "max_cont_torque",
)  # fmt: skip
TEXT_FIELDS = ("key", "manufacturer", "ID", "type")

# canonical SI column -> column written by write_mdsel (units of the datasheets)
MOTOR_FILE_COLUMNS = {
    "M_n_Nm": "M_n_mNm",
    "omega_n_rad_s": "n_n_rpm",
    "I_n_A": "I_n_A",
    "M_0_Nm": "M_0_mNm",
    "I_0_A": "I_0_A",
    "M_max_Nm": "M_max_mNm",
    "I_max_A": "I_max_A",
    "omega_max_rad_s": "n_max_rpm",
    "J_m_kgm2": "J_m_gcm2",
    "mass_kg": "mass_g",
    "k_T_NmA": "k_T_mNmA",
    "k_t1": "k_t1_mNmA",
    "k_t2": "k_t2_NmA2",
    "R_ohm": "R_ohm",
    "d_r": "d_r",
    "P_star_W": "P_star_W",
    "k_f1": "k_f1_Wrpm",
    "k_f2": "k_f2_Wrpm2",
    "d_m": "d_m_Nms_rad",
    "V_n_V": "V_n_V",
    "omega_nl_rad_s": "n_nl_rpm",
    "I_nl_A": "I_nl_mA",
    "Rth_KW": "Rth_KW",
}
REDUCER_FILE_COLUMNS = {
    "beta": "beta",
    "stages": "stages",
    "J_r_kgm2": "J_r_gcm2",
    "eta_dir": "eta_dir",
    "eta_inv": "eta_inv",
    "mass_kg": "mass_g",
    "M_out_max_Nm": "M_out_max_Nm",
    "M_out_cont_Nm": "M_out_cont_Nm",
}


def datasheet(vendor: str) -> str:
    """Provenance of a value carried over from MGDB."""
    return f"datasheet:MGDB {VENDOR_NAMES.get(vendor, vendor.capitalize())} ({MGDB_REF})"


# --- report --------------------------------------------------------------------------------


@dataclass(frozen=True)
class Skipped:
    """One MGDB row not imported: file, line (1 = header), key and the reason."""

    file: str
    line: int
    key: str
    reason: str


@dataclass
class ImportReport:
    """What :func:`import_mgdb` read, kept and skipped (nothing is dropped silently).

    ``read``/``imported``: rows per MGDB file stem (``maxon_motors``…); ``skipped``: one
    :class:`Skipped` per row left out; ``notes``: counted facts about kept rows (reducers
    with a reversed output, values set by a fallback rule …); ``compat``: the parsed
    compatibility list per vendor (None when the vendor has no list).
    """

    src_dir: Path
    read: dict[str, int] = field(default_factory=dict)
    imported: dict[str, int] = field(default_factory=dict)
    skipped: list[Skipped] = field(default_factory=list)
    notes: Counter = field(default_factory=Counter)
    compat: dict[str, Compatibility | None] = field(default_factory=dict)

    def reasons(self, stem: str | None = None) -> Counter:
        """Counts of skip reasons (of one file stem, or of all)."""
        return Counter(s.reason for s in self.skipped if stem is None or Path(s.file).stem == stem)

    def skipped_keys(self, stem: str) -> list[str]:
        return [s.key for s in self.skipped if Path(s.file).stem == stem and s.key]

    def summary(self) -> str:
        lines = [f"MGDB import from {self.src_dir} ({MGDB_REF})"]
        for stem, n in self.read.items():
            k = self.imported.get(stem, 0)
            text = f"  {stem:22s} {n:5d} read, {k:5d} imported, {n - k:4d} skipped"
            why = self.reasons(stem)
            if why:
                text += ": " + "; ".join(f"{r} ({c})" for r, c in why.most_common())
            lines.append(text)
        for vendor, c in self.compat.items():
            lines.append(
                f"  {vendor + ' compatibility':22s} "
                + ("no list (every pair allowed)" if c is None else c.summary())
            )
        if self.notes:
            lines.append("  notes:")
            lines += [f"    {n:5d} {what}" for what, n in sorted(self.notes.items())]
        return "\n".join(lines)


class MgdbImport(dict):
    """``dict[family, Catalog]`` returned by :func:`import_mgdb`, plus ``report`` (an
    :class:`ImportReport`) and ``compat`` (vendor -> :class:`Compatibility` or None).

    ``compat[v].matrix`` rows follow ``motor_names(v)`` and columns ``reducer_names(v)``.
    """

    def __init__(self, catalogs: Mapping[str, Catalog], report: ImportReport, vendors):
        super().__init__(catalogs)
        self.report = report
        self.vendors = list(vendors)

    @property
    def compat(self) -> dict[str, Compatibility | None]:
        return self.report.compat

    def _of(self, vendor: str, kind: str) -> list[Catalog]:
        return [c for c in self.values() if c.kind == kind and c.meta.get("mgdb_vendor") == vendor]

    def motor_names(self, vendor: str) -> list[str]:
        return [n for c in self._of(vendor, "motor") for n in c.names]

    def reducer_names(self, vendor: str) -> list[str]:
        return [n for c in self._of(vendor, "reducer") for n in c.names]


# --- reading MGDB files --------------------------------------------------------------------


def _read_table(path: Path, fields: tuple[str, ...]):
    """Rows of an MGDB CSV: (line numbers, text columns, float columns)."""
    text = read_text(path, CatalogError)
    reader = csv.reader(io.StringIO(text))
    header = [h.strip() for h in next(reader, [])]
    missing = [f for f in fields if f not in header]
    if missing:
        raise CatalogError(
            f"line 1: missing MGDB column(s) {', '.join(missing)} (header: {', '.join(header)})",
            str(path),
        )
    pos = {f: header.index(f) for f in fields}
    lines, rows = [], []
    for row in reader:
        if not any(c.strip() for c in row):
            continue
        if len(row) != len(header):
            raise CatalogError(
                f"line {reader.line_num}: {len(row)} fields, the header has {len(header)}",
                str(path),
            )
        lines.append(reader.line_num)
        rows.append(row)
    texts = {f: [r[pos[f]].strip() for r in rows] for f in fields if f in TEXT_FIELDS}
    nums = {}
    for f in fields:
        if f in TEXT_FIELDS:
            continue
        v = np.full(len(rows), np.nan)
        for i, r in enumerate(rows):
            cell = r[pos[f]].strip()
            if cell == "":
                continue
            try:
                v[i] = float(cell)
            except ValueError:
                raise CatalogError(
                    f"line {lines[i]}, column {f!r}: {cell!r} is not a number", str(path)
                ) from None
        nums[f] = v
    return np.asarray(lines, dtype=int), texts, nums


def _positive(x: np.ndarray, allow_inf: bool = False) -> np.ndarray:
    ok = x > 0
    return ok if allow_inf else ok & np.isfinite(x)


class _Rows:
    """Per-row validity with the first reason a row fails."""

    def __init__(self, path: Path, lines: np.ndarray, keys: list[str]):
        self.path, self.lines, self.keys = path, lines, keys
        self.reason: list[str | None] = [None] * len(keys)
        first: dict[str, int] = {}
        for i, k in enumerate(keys):
            if not k:
                self.reason[i] = "empty key"
            elif k in first:
                self.reason[i] = f"duplicate key (first on line {lines[first[k]]})"
            else:
                first[k] = i

    def require(self, ok: np.ndarray, reason: str) -> None:
        for i in np.flatnonzero(~np.asarray(ok, dtype=bool)):
            if self.reason[i] is None:
                self.reason[i] = reason

    @property
    def keep(self) -> np.ndarray:
        return np.array([r is None for r in self.reason], dtype=bool)

    def skipped(self) -> list[Skipped]:
        return [
            Skipped(str(self.path), int(self.lines[i]), self.keys[i], r)
            for i, r in enumerate(self.reason)
            if r is not None
        ]


class _Builder:
    """Columns and provenance of one catalog under construction (rows already kept)."""

    def __init__(self, names: list[str], default: str):
        self.names, self.default = names, default
        self.data: dict[str, np.ndarray] = {}
        self.prov: dict[str, np.ndarray] = {}

    def put(self, column: str, values, prov=None) -> None:
        v = np.broadcast_to(np.asarray(values, dtype=float), (len(self.names),)).copy()
        p = np.broadcast_to(
            np.asarray(self.default if prov is None else prov, dtype=object), v.shape
        )
        p = p.copy()
        p[np.isnan(v)] = ""
        self.data[column], self.prov[column] = v, p

    def catalog(self, kind: str, family: str, meta: dict, where: str) -> Catalog:
        index = pd.Index(self.names, name="name")
        order = MOTOR_FILE_COLUMNS if kind == "motor" else REDUCER_FILE_COLUMNS
        cols = [c for c in order if c in self.data] + [c for c in self.data if c not in order]
        df = pd.DataFrame({c: self.data[c] for c in cols}, index=index)
        pv = pd.DataFrame({c: self.prov[c] for c in cols}, index=index)
        _validate_values(df, kind, where)  # what load_catalog would check on the written file
        return Catalog(kind, family, meta, df, pv, None, pd.Series("", index=index, dtype=object))


def _no_load(b: _Builder, k_t, x: dict, no_load: str) -> None:
    """The no-load torque k_t I_nl (at the no-load speed) as friction (``damping``), as iron
    loss (``iron``) or not at all (``none``): d_m, k_f1, k_f2 of the motors."""
    M_nl = k_t * x["I_nl"]
    has_nl = _positive(M_nl) & _positive(x["omega_nl"])
    if no_load == "damping":
        b.put(
            "d_m",
            np.where(has_nl, M_nl / x["omega_nl"], 0.0),
            np.where(
                has_nl, "estimated:no-load-current(d_m=k_t I_nl/w_nl)", "estimated:no-friction-data"
            ),
        )
        b.put("k_f1", 0.0, "estimated:no-iron-loss-data")
    elif no_load == "iron":
        b.put("d_m", 0.0, "estimated:no-load-as-iron-loss(d_m=0)")
        b.put(
            "k_f1",
            np.where(has_nl, M_nl, 0.0),
            np.where(
                has_nl, "estimated:no-load-current(k_f1=k_t I_nl)", "estimated:no-iron-loss-data"
            ),
        )
    else:
        b.put("d_m", 0.0, "estimated:no-friction(no_load=none)")
        b.put("k_f1", 0.0, "estimated:no-iron-loss-data")
    b.put("k_f2", 0.0, "estimated:no-iron-loss-data")


def _stall(b: _Builder, no_load: str, d_r, R, I_n, k_f1, w_n, has_in):
    """The thermal limit: the stall current and P* (Eq. 16-17); returns I_0."""
    if no_load == "iron":
        P = d_r * R * I_n**2 + k_f1 * w_n  # Eq. 16 at the rated point (k_f2 = 0)
        b.put("P_star_W", P, "derived:Eq.16(rated point on the limit curve)")
        I_0 = np.sqrt(P / (d_r * R))  # Eq. 17
        b.put("I_0_A", I_0, "derived:Eq.17")
    else:
        I_0 = I_n
        b.put(
            "I_0_A", I_0, np.where(has_in, "estimated:I_0=I_nom(flat limit curve)", "derived:Eq.17")
        )
        b.put(
            "P_star_W",
            d_r * R * I_0**2,
            np.where(
                has_in, "derived:Eq.17", f"estimated:thermal-resistance(dT_eff={DT_EFF_K:g} K)"
            ),
        )
    return I_0


def _rated(b: _Builder, x: dict, rth, d_r, w_max, ds: str, path: Path, notes):
    """The continuous current and the rated speed (and M_n = k_t I_n); returns I_n, w_n and
    where I_nom is given."""
    k_t, R = x["k_t"], x["R"]
    has_in = _positive(x["I_nom"])
    P_rth = DT_EFF_K / rth
    I_n = np.where(has_in, x["I_nom"], np.sqrt(P_rth / (d_r * R)))
    b.put(
        "I_n_A", I_n, np.where(has_in, ds, f"estimated:thermal-resistance(dT_eff={DT_EFF_K:g} K)")
    )
    notes[f"{path.stem}: I_n from Rth1+Rth2 (no I_nom)"] += int(np.sum(~has_in))
    w_line = x["omega_nl"] - R * I_n / k_t  # Maxon's nominal speed: speed-torque line at V_n
    has_wc = _positive(x["max_cont_speed"])
    w_n = np.where(has_wc, x["max_cont_speed"], w_line)
    p_wn = np.where(has_wc, ds, "estimated:speed-torque-line(w_nl - R I_n/k_t)")
    capped = w_n > w_max
    w_n = np.where(capped, w_max, w_n)
    p_wn = np.where(capped, "estimated:n_n capped at n_max", p_wn)
    notes[f"{path.stem}: n_n capped at n_max"] += int(capped.sum())
    b.put("omega_n_rad_s", w_n, p_wn)
    b.put("M_n_Nm", k_t * I_n, "derived:Eq.6(linear; M_n=k_t I_n)")
    return I_n, w_n, has_in


def _motors(path, vendor, *, supply_voltage, peak_factor, no_load, notes):
    lines, txt, x = _read_table(path, MOTOR_FIELDS)
    rows = _Rows(path, lines, txt["key"])
    mtype = np.array([t.upper() for t in txt["type"]], dtype=object)
    rows.require(np.isin(mtype, ["DC", "BLDC"]), "type is not DC or BLDC")
    for col in ("k_t", "R", "inertia"):
        rows.require(_positive(x[col]), f"{col} missing or not positive")
    rth = np.where(np.isfinite(x["Rth2"]), x["Rth1"] + x["Rth2"], x["Rth1"])  # Rth1 may be lumped
    rows.require(_positive(x["I_nom"]) | _positive(rth), "no thermal rating (I_nom, Rth1+Rth2)")
    rows.require(
        _positive(x["max_int_speed"], allow_inf=True) | _positive(x["omega_nl"]),
        "no speed limit (max_int_speed, omega_nl)",
    )
    I_pre = np.where(_positive(x["I_nom"]), x["I_nom"], np.sqrt(DT_EFF_K / rth / x["R"]))
    rows.require(
        _positive(x["max_cont_speed"]) | _positive(x["omega_nl"] - x["R"] * I_pre / x["k_t"]),
        "no rated speed (max_cont_speed, or omega_nl - R I_n/k_t > 0)",
    )
    keep = rows.keep
    ds = datasheet(vendor)
    x = {k: v[keep] for k, v in x.items()}
    mtype, rth = mtype[keep], rth[keep]
    names = [k for k, ok in zip(txt["key"], keep, strict=True) if ok]
    b = _Builder(names, ds)
    k_t, R = x["k_t"], x["R"]
    n = len(names)

    b.put("k_T_NmA", k_t)
    b.put("k_t1", k_t)
    b.put("k_t2", 0.0, "estimated:linear-kt(MGDB)")
    b.put("R_ohm", R)
    b.put(
        "d_r",
        1.0,
        np.where(
            mtype == "BLDC",
            "estimated:d_r=1(BLDC terminal R; DC-equivalent current)",
            "estimated:d_r=1(DC armature R)",
        ),
    )
    d_r = 1.0
    b.put("J_m_kgm2", x["inertia"])
    b.put("mass_kg", np.where(x["mass"] > 0, x["mass"], np.nan))
    b.put("V_n_V", np.where(x["V"] > 0, x["V"], np.nan))
    b.put("omega_nl_rad_s", np.where(x["omega_nl"] > 0, x["omega_nl"], np.nan))
    b.put("I_nl_A", np.where(x["I_nl"] > 0, x["I_nl"], np.nan))
    b.put("Rth_KW", np.where(rth > 0, rth, np.nan))
    notes[f"{path.stem}: no mass (left empty)"] += int(np.sum(~(x["mass"] > 0)))

    # speed limit
    w_max = np.where(_positive(x["max_int_speed"], True), x["max_int_speed"], x["omega_nl"])
    p_wmax = np.where(_positive(x["max_int_speed"], True), ds, "estimated:n_max=no-load speed")
    if supply_voltage is not None:
        w_v = supply_voltage / k_t
        lower = w_v < w_max
        w_max = np.where(lower, w_v, w_max)
        p_wmax = np.where(lower, f"estimated:no-load-speed-at-supply({supply_voltage:g} V)", p_wmax)
        notes[f"{path.stem}: n_max lowered to the no-load speed at the supply"] += int(lower.sum())
    b.put("omega_max_rad_s", w_max, p_wmax)

    _no_load(b, k_t, x, no_load)  # d_m, k_f1, k_f2 from the no-load current
    k_f1 = b.data["k_f1"]

    I_n, w_n, has_in = _rated(b, x, rth, d_r, w_max, ds, path, notes)
    I_0 = _stall(b, no_load, d_r, R, I_n, k_f1, w_n, has_in)  # Eq. 16-17
    b.put("M_0_Nm", k_t * I_0, "derived:Eq.6(linear)")

    # peak
    has_mm = _positive(x["max_int_torque"])
    V = np.full(n, float(supply_voltage)) if supply_voltage is not None else x["V"]
    I_pk = np.fmin(V / R, peak_factor * I_n)  # fmin: a missing V leaves peak_factor I_n
    I_pk = np.maximum(I_pk, I_0)
    rule = f"estimated:peak-current(min(V/R; {peak_factor:g} I_n))"
    I_max = np.where(has_mm, x["max_int_torque"] / k_t, I_pk)
    b.put("I_max_A", I_max, np.where(has_mm, "derived:Eq.8(linear)", rule))
    b.put("M_max_Nm", k_t * I_max, np.where(has_mm, ds, "derived:Eq.6(linear)"))
    notes[f"{path.stem}: I_max = V/R (stall current below {peak_factor:g} I_n)"] += int(
        np.sum(~has_mm & (V / R < peak_factor * I_n))
    )
    return b, mtype, rows


def _gearboxes(path, vendor, notes):
    lines, txt, x = _read_table(path, GEARBOX_FIELDS)
    rows = _Rows(path, lines, txt["key"])
    rows.require(_positive(x["ratio"]), "ratio missing or not positive")
    rows.require(
        (x["efficiency"] > 0) & (x["efficiency"] <= 1), "efficiency missing or not in (0, 1]"
    )
    rows.require(np.isnan(x["inertia"]) | (x["inertia"] >= 0), "inertia negative")
    d = x["direction"]
    rows.require(np.isnan(d) | (np.abs(d) == 1), "direction is not +1 or -1")
    keep = rows.keep
    ds = datasheet(vendor)
    x = {k: v[keep] for k, v in x.items()}
    names = [k for k, ok in zip(txt["key"], keep, strict=True) if ok]
    b = _Builder(names, ds)
    b.put("beta", x["ratio"])
    b.put("stages", np.where(x["stages"] > 0, x["stages"], np.nan))
    given = x["inertia"] > 0
    b.put(
        "J_r_kgm2",
        np.where(given, x["inertia"], 0.0),
        np.where(given, ds, "estimated:J_r-not-given(0)"),
    )
    notes[f"{path.stem}: inertia 0 or missing (J_r = 0)"] += int(np.sum(~given))
    b.put("eta_dir", x["efficiency"])
    b.put("eta_inv", x["efficiency"], "estimated:eta_inv=eta_dir")
    b.put("mass_kg", np.where(x["mass"] > 0, x["mass"], np.nan))
    b.put("M_out_max_Nm", np.where(x["max_int_torque"] > 0, x["max_int_torque"], np.nan))
    b.put("M_out_cont_Nm", np.where(x["max_cont_torque"] > 0, x["max_cont_torque"], np.nan))
    notes[f"{path.stem}: direction -1 (output reversed; kept)"] += int(np.sum(x["direction"] == -1))
    return b, rows


def _meta(kind, family, vendor, path, **extra) -> dict:
    meta = {
        "kind": kind,
        "family": family,
        "manufacturer": VENDOR_NAMES.get(vendor, vendor.capitalize()),
        "series": "MGDB, all series",
        "cooling": "self",
        "winding": "various",
        **extra,
        "source": f"MGDB ({MGDB_REF}), {path.name}",
        "description": "Imported by mdsel.catalog.mgdb; rules in that module's docstring.",
        "provenance": {"default": datasheet(vendor)},
        "sorted": False,
        "mgdb_vendor": vendor,
    }
    return meta


def find_vendors(src_dir: str | Path) -> list[str]:
    """Vendors with both ``<vendor>_motors.csv`` and ``<vendor>_gearboxes.csv`` in src_dir."""
    src = Path(src_dir)
    return sorted(
        p.name[: -len("_motors.csv")]
        for p in src.glob("*_motors.csv")
        if (src / p.name.replace("_motors.csv", "_gearboxes.csv")).is_file()
    )


def import_mgdb(
    src_dir: str | Path,
    vendors: Iterable[str] | None = None,
    *,
    supply_voltage: float | None = None,
    peak_factor: float = PEAK_FACTOR,
    no_load: str = "damping",
    split_types: bool = False,
    strict_compat: bool = False,
) -> MgdbImport:
    """Read MGDB CSVs into mdsel catalogs (in memory; rules in the module docstring).

    Parameters
    ----------
    src_dir : folder with ``<vendor>_motors.csv``, ``<vendor>_gearboxes.csv`` and
        (optional) ``<vendor>_compatibility.csv``
    vendors : e.g. ``["maxon", "faulhaber"]``; default every vendor found in src_dir
    supply_voltage : supply voltage of the drives [V]; bounds ω_max (V/k_t) and I_max (V/R).
        Default: each motor at its own nominal voltage (I_max) and no voltage speed limit
    peak_factor : I_max ≤ peak_factor · I_n [-]
    no_load : where the no-load torque k_t I_nl goes: ``damping`` (d_m), ``iron`` (k_f1),
        ``none``
    split_types : one motor catalog per vendor and type (``maxon_dc_motors``,
        ``maxon_bldc_motors``) instead of ``maxon_motors`` (sidecar ``motor_type: DC``
        for a mixed family: the model treats DC and BLDC alike; the ``d_r`` provenance
        names each row's type)
    strict_compat : raise on compatibility keys that match nothing (default: count them)

    Returns an :class:`MgdbImport`: ``{family: Catalog}`` plus ``.report`` and ``.compat``.
    """
    src = Path(src_dir)
    if not src.is_dir():
        raise CatalogError("MGDB folder not found", str(src))
    if no_load not in NO_LOAD_RULES:
        raise ValueError(f"no_load must be one of {', '.join(NO_LOAD_RULES)}, got {no_load!r}")
    if supply_voltage is not None and not supply_voltage > 0:
        raise ValueError(f"supply_voltage must be > 0, got {supply_voltage!r}")
    if not peak_factor >= 1:
        raise ValueError(f"peak_factor must be >= 1, got {peak_factor!r}")
    found = find_vendors(src)
    vendors = found if vendors is None else [str(v).lower() for v in vendors]
    if not vendors:
        raise CatalogError("no <vendor>_motors.csv with a <vendor>_gearboxes.csv", str(src))
    report = ImportReport(src)
    cats: dict[str, Catalog] = {}
    extra = {"supply_voltage_V": supply_voltage} if supply_voltage is not None else {}
    for v in vendors:
        mpath, gpath = src / f"{v}_motors.csv", src / f"{v}_gearboxes.csv"
        if v not in found:
            have = ", ".join(found) or "none"
            raise CatalogError(f"no MGDB files for vendor {v!r} (vendors found: {have})", str(src))
        with np.errstate(divide="ignore", invalid="ignore"):
            mb, mtype, mrows = _motors(
                mpath, v, supply_voltage=supply_voltage, peak_factor=peak_factor,
                no_load=no_load, notes=report.notes,
            )  # fmt: skip
        groups = [("DC", "BLDC")] if not split_types else [("DC",), ("BLDC",)]
        for types in groups:
            sel = np.isin(mtype, types)
            if split_types and not sel.any():
                continue
            fam = f"{v}_motors" if not split_types else f"{v}_{types[0].lower()}_motors"
            sub = _Builder([n for n, s in zip(mb.names, sel, strict=True) if s], mb.default)
            sub.data = {c: a[sel] for c, a in mb.data.items()}
            sub.prov = {c: a[sel] for c, a in mb.prov.items()}
            mt = types[0] if split_types else ("BLDC" if set(mtype) == {"BLDC"} else "DC")
            cats[fam] = sub.catalog(
                "motor", fam, _meta("motor", fam, v, mpath, motor_type=mt, **extra), str(mpath)
            )
        gb, grows = _gearboxes(gpath, v, report.notes)
        fam = f"{v}_gearboxes"
        cats[fam] = gb.catalog("reducer", fam, _meta("reducer", fam, v, gpath), str(gpath))
        for stem, rows in ((mpath.stem, mrows), (gpath.stem, grows)):
            report.read[stem] = len(rows.keys)
            report.imported[stem] = int(rows.keep.sum())
            report.skipped += rows.skipped()
        cpath = src / f"{v}_compatibility.csv"
        imp = MgdbImport(cats, report, vendors)
        if cpath.is_file():
            report.compat[v] = read_compatibility(
                cpath,
                imp.motor_names(v),
                imp.reducer_names(v),
                strict=strict_compat,
                dropped_motors=report.skipped_keys(mpath.stem),
                dropped_reducers=report.skipped_keys(gpath.stem),
            )
        else:
            report.compat[v] = None
    report.notes = Counter({k: c for k, c in report.notes.items() if c})
    return MgdbImport(cats, report, vendors)


# --- writing mdsel files ---------------------------------------------------------------------


def _vendor_of(cat: Catalog) -> str | None:
    return cat.meta.get("mgdb_vendor")


def write_mdsel(
    catalogs: Mapping[str, Catalog],
    out_dir: str | Path,
    compat: Mapping[str, Compatibility | None] | None = None,
    sink: Sink | None = None,
) -> list[Path]:
    """Write imported catalogs (and their compatibility lists) in mdsel's file format.

    One ``<family>.csv`` + ``<family>.yaml`` per catalog; one ``<vendor>_compatibility.csv``
    per vendor (explicit names; default: ``catalogs.compat`` of an :class:`MgdbImport`).
    Every file goes through ``sink`` (default: a writer into ``out_dir``). Returns the files
    written (their paths in ``out_dir``).
    """
    out = Path(out_dir)
    sink = folder_sink(out) if sink is None else sink
    written: list[Path] = []
    for family, cat in catalogs.items():
        cols = MOTOR_FILE_COLUMNS if cat.kind == "motor" else REDUCER_FILE_COLUMNS
        head = f"{family}: {cat.meta.get('source', '')}; imported by mdsel.catalog.mgdb"
        written += write_catalog(cat, out / f"{family}.csv", cols, header=head, sink=sink)
    compat = getattr(catalogs, "compat", {}) if compat is None else compat
    for vendor, c in compat.items():
        if c is None:
            continue

        def fams(kind, v=vendor):
            return ", ".join(
                f for f, cat in catalogs.items() if cat.kind == kind and _vendor_of(cat) == v
            )

        path = out / f"{vendor}_compatibility.csv"
        write_compatibility(
            path,
            c.matrix,
            c.motor_names,
            c.reducer_names,
            header=(
                f"motors: {fams('motor')}; reducers: {fams('reducer')}\n"
                f"from {c.source} ({MGDB_REF}): {c.n_pairs} pairs"
            ),
            sink=sink,
        )
        written.append(path)
    return written


def resolve_mgdb_dir(spec_dir: str | Path | None, base_dir: str | Path) -> Path:
    """The MGDB folder of a case: ``$MDSEL_MGDB_DIR`` if set, else ``spec_dir`` relative to
    ``base_dir`` (the case file's folder). Raises :class:`CaseError` if it is not a folder."""
    env = os.environ.get(ENV_VAR, "").strip()
    if env:
        path, how = Path(env).expanduser(), f"${ENV_VAR}"
    elif spec_dir is None:
        raise CaseError(f"no MGDB folder: give catalogs.mgdb.dir or set ${ENV_VAR}", str(base_dir))
    else:
        path, how = Path(base_dir) / Path(spec_dir).expanduser(), "catalogs.mgdb.dir"
    if not path.is_dir():
        raise CaseError(
            f"MGDB folder {str(path)!r} (from {how}) not found; point catalogs.mgdb.dir or "
            f"${ENV_VAR} at the folder holding maxon_motors.csv …",
            str(base_dir),
        )
    return path.resolve()


def compatibility_rows(imported: MgdbImport) -> list[list[str]]:
    """The compatibility of every vendor of an import as explicit rows ``[motor, reducer…]``
    (only imported names: rows for dropped components are already left out), ready for
    :func:`~mdsel.catalog.compat.load_compatibility` over all motor and reducer names."""
    rows = []
    for vendor, c in imported.compat.items():
        if c is None:  # no list: every pair of the vendor
            reducers = imported.reducer_names(vendor)
            rows += [[m, *reducers] for m in imported.motor_names(vendor)]
            continue
        for i, motor in enumerate(c.motor_names):
            cols = np.flatnonzero(c.matrix[i])
            if cols.size:
                rows.append([motor, *(c.reducer_names[j] for j in cols)])
    return rows


def compatibility_for(src_dir: str | Path, vendors: Iterable[str] | None = None, **options):
    """:func:`compatibility_rows` of ``import_mgdb(src_dir, vendors, **options)``.

    A vendor without a compatibility file gets every pair of its own motors and reducers;
    pass an existing import to :func:`compatibility_rows` to avoid reading twice."""
    return compatibility_rows(import_mgdb(src_dir, vendors, **options))


__all__ = [
    "DT_EFF_K",
    "ENV_VAR",
    "MGDB_REF",
    "PEAK_FACTOR",
    "ImportReport",
    "MgdbImport",
    "Skipped",
    "compatibility_for",
    "compatibility_rows",
    "datasheet",
    "find_vendors",
    "import_mgdb",
    "resolve_mgdb_dir",
    "write_catalog",
    "write_mdsel",
]
