"""Reading catalog files: CSV + YAML sidecar -> :class:`Catalog` in SI, with provenance.

See ``docs/catalog_format.md``. Units are converted here, once; every value gets a
provenance string; problems raise :class:`~mdsel.exceptions.CatalogError` naming the
file, the row and the column.
"""

from __future__ import annotations

import io
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from mdsel.exceptions import CatalogError
from mdsel.keys import check_keys
from mdsel.units import to_si

KINDS = ("motor", "reducer", "inverter")

REQUIRED = {
    "motor": ("M_n_Nm", "omega_n_rad_s", "J_m_kgm2"),
    "reducer": ("beta", "J_r_kgm2", "eta_dir"),
    "inverter": ("I_max_A", "k_i0", "k_i1", "k_i2"),
}

# canonical column -> (lower bound, strict?) ; values must be finite when given
BOUNDS: dict[str, tuple[float, bool]] = {
    "M_n_Nm": (0.0, True),
    "omega_n_rad_s": (0.0, True),
    "J_m_kgm2": (0.0, True),
    "J_r_kgm2": (0.0, False),
    "mass_kg": (0.0, False),
    "k_T_NmA": (0.0, True),
    "I_n_A": (0.0, True),
    "M_0_Nm": (0.0, True),
    "I_0_A": (0.0, True),
    "M_max_Nm": (0.0, True),
    "I_max_A": (0.0, True),
    "omega_max_rad_s": (0.0, True),
    "omega_in_max_rad_s": (0.0, True),
    "M_out_max_Nm": (0.0, True),
    "M_out_cont_Nm": (0.0, True),
    "R_ohm": (0.0, True),
    "d_r": (0.0, True),
    "k_t1": (0.0, True),
    "k_f1": (0.0, False),
    "k_f2": (0.0, False),
    "P_star_W": (0.0, True),
    "M_2_Nm": (0.0, True),
    "omega_2_rad_s": (0.0, True),
    "d_m": (0.0, False),
    "beta": (0.0, True),
    "k_i0": (0.0, False),
    "k_i1": (0.0, False),
    "k_i2": (0.0, False),
    "Rth_KW": (0.0, True),
    "V_n_V": (0.0, True),
}
UPPER = {"k_t2": 0.0}  # k_t2 <= 0: the quadratic law (Eq. 6) is concave
EFFICIENCIES = ("eta_dir", "eta_inv", "eta_r")

# where a size index is required to increase row by row (Sec. 3.1)
SIZE_INDEX = {"motor": "M_n_Nm", "reducer": "beta", "inverter": "I_max_A"}

SIDECAR_KEYS = (
    "kind",
    "family",
    "manufacturer",
    "series",
    "cooling",
    "winding",
    "motor_type",
    "supply_voltage_V",
    "switching_frequency_Hz",
    "source",
    "description",
    "provenance",
    "completion",
    "sorted",
)

PROVENANCE = re.compile(r"^(datasheet(:.+)?|paper:.+|derived:.+|estimated:.+)$")


@dataclass
class Catalog:
    """One family of components, in SI, with one provenance string per value.

    ``data`` and ``prov`` share index (component names) and columns (canonical SI names,
    ``docs/catalog_format.md``). A missing value is NaN in ``data`` and ``""`` in ``prov``.
    """

    kind: str
    family: str
    meta: dict
    data: pd.DataFrame
    prov: pd.DataFrame
    path: Path | None = None
    labels: pd.Series = field(default_factory=lambda: pd.Series(dtype=object))

    @property
    def names(self) -> list[str]:
        return list(self.data.index)

    def __len__(self) -> int:
        return len(self.data)

    def set(self, column: str, values, provenance, rows=None) -> None:
        """Fill ``column`` (where ``rows`` is True, default: where empty) with a provenance."""
        values = pd.Series(np.broadcast_to(values, len(self.data)), index=self.data.index)
        if column not in self.data:
            self.data[column] = np.nan
            self.prov[column] = ""
        if rows is None:
            rows = self.data[column].isna()
        rows = pd.Series(np.broadcast_to(rows, len(self.data)), index=self.data.index)
        rows &= values.notna()
        self.data.loc[rows, column] = values[rows].astype(float)
        self.prov.loc[rows, column] = provenance
        self.data[column] = self.data[column].astype(float)

    def has(self, column: str) -> pd.Series:
        if column not in self.data:
            return pd.Series(False, index=self.data.index)
        return self.data[column].notna()

    def estimated(self, name: str) -> dict[str, str]:
        """The estimated values of one component: {column: provenance}."""
        row = self.prov.loc[name]
        return {c: p for c, p in row.items() if isinstance(p, str) and p.startswith("estimated:")}

    def resolve(self, name: str) -> str:
        """Find a component by name or by its paper label (``M2``, ``R6``)."""
        if name in self.data.index:
            return name
        hits = [n for n, lab in self.labels.items() if lab == name]
        if len(hits) == 1:
            return hits[0]
        raise KeyError(name)

    def copy(self) -> Catalog:
        return Catalog(
            self.kind,
            self.family,
            dict(self.meta),
            self.data.copy(),
            self.prov.copy(),
            self.path,
            self.labels.copy(),
        )


def _read_text(path: Path) -> str:
    if not path.exists():
        raise CatalogError("file not found", str(path))
    if not path.is_file():
        raise CatalogError("not a file", str(path))
    raw = path.read_bytes()
    if b"\x00" in raw[:4096]:
        raise CatalogError("not a text file", str(path))
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise CatalogError(f"not UTF-8 text (byte {exc.start})", str(path)) from None


def read_sidecar(csv_path: Path) -> dict:
    side = csv_path.with_suffix(".yaml")
    if not side.exists():
        raise CatalogError(f"missing sidecar {side.name} (family metadata)", str(csv_path))
    text = _read_text(side)
    try:
        meta = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f"line {mark.line + 1}: " if mark else ""
        raise CatalogError(f"{line}malformed YAML", str(side)) from None
    if not isinstance(meta, dict):
        raise CatalogError("expected a mapping of family metadata", str(side))
    check_keys(meta, SIDECAR_KEYS, str(side), required=("kind",), error=CatalogError)
    if meta["kind"] not in KINDS:
        raise CatalogError(f"kind {meta['kind']!r} is not one of {', '.join(KINDS)}", str(side))
    prov = meta.get("provenance") or {}
    check_keys(prov, ("default", "columns"), f"{side}: provenance", error=CatalogError)
    for key, value in [("default", prov.get("default")), *(prov.get("columns") or {}).items()]:
        if value is not None and not PROVENANCE.match(str(value)):
            raise CatalogError(
                f"provenance {value!r} for {key!r} is not datasheet, paper:…, derived:… "
                "or estimated:…",
                f"{side}: provenance",
            )
    return meta


def load_catalog(path: str | Path) -> Catalog:
    """Read and validate one catalog family (CSV + sidecar) and convert it to SI."""
    path = Path(path)
    text = _read_text(path)
    meta = read_sidecar(path)
    kind = meta["kind"]
    where = str(path)
    try:
        raw = pd.read_csv(
            io.StringIO(text), dtype=str, comment="#", skipinitialspace=True, keep_default_na=False
        )
    except (pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        msg = str(exc).strip().splitlines()[-1] if str(exc).strip() else "empty file"
        raise CatalogError(f"malformed CSV: {msg}", where) from None
    if raw.empty:
        raise CatalogError("no components (empty table)", where)
    raw.columns = [c.strip() for c in raw.columns]
    if "name" not in raw.columns:
        raise CatalogError("missing required column 'name'", where)
    names = raw["name"].str.strip()
    for i, n in enumerate(names):
        if not n:
            raise CatalogError(f"row {i + 2}: empty name", where)
    dup = names[names.duplicated()]
    if len(dup):
        i = int(dup.index[0])
        raise CatalogError(f"row {i + 2}: duplicate component name {dup.iloc[0]!r}", where)

    prov_meta = meta.get("provenance") or {}
    default_prov = prov_meta.get("default", "datasheet")
    col_prov = prov_meta.get("columns") or {}
    for c in col_prov:
        if c not in raw.columns:
            raise CatalogError(f"provenance given for unknown column {c!r}", where)

    data, prov = {}, {}
    for col in raw.columns:
        if col in ("name", "index") or col.endswith(".prov"):
            continue
        try:
            si, factor = to_si(col)
        except KeyError:
            raise CatalogError(
                f"column {col!r}: unknown or missing unit (write e.g. J_m_kgcm2, n_n_rpm; "
                "see docs/catalog_format.md)",
                where,
            ) from None
        if si in data:
            raise CatalogError(f"column {col!r} gives {si} a second time", where)
        values = np.full(len(raw), np.nan)
        for i, cell in enumerate(raw[col]):
            cell = cell.strip()
            if cell == "":
                continue
            try:
                values[i] = float(cell)
            except ValueError:
                raise CatalogError(
                    f"row {i + 2}, column {col!r}: {cell!r} is not a number", where
                ) from None
            if not np.isfinite(values[i]) and not (si.startswith(("M_out", "omega")) and values[i] > 0):
                raise CatalogError(f"row {i + 2}, column {col!r}: {cell!r} is not finite", where)
        data[si] = values * factor
        p = np.where(np.isnan(values), "", col_prov.get(col, default_prov)).astype(object)
        if f"{col}.prov" in raw.columns:
            for i, cell in enumerate(raw[f"{col}.prov"]):
                cell = cell.strip()
                if cell and not PROVENANCE.match(cell):
                    raise CatalogError(
                        f"row {i + 2}, column {col}.prov: {cell!r} is not a provenance", where
                    )
                if cell and not np.isnan(values[i]):
                    p[i] = cell
        prov[si] = p
    for col in raw.columns:
        if col.endswith(".prov") and col[:-5] not in raw.columns:
            raise CatalogError(f"column {col!r} has no value column {col[:-5]!r}", where)

    df = pd.DataFrame(data, index=pd.Index(names, name="name"))
    pv = pd.DataFrame(prov, index=df.index)
    if kind == "reducer" and "eta_r" in df:
        # one efficiency for both directions (Table 8/9 captions)
        for target in ("eta_dir", "eta_inv"):
            if target not in df:
                df[target] = df["eta_r"]
                pv[target] = pv["eta_r"]
        df = df.drop(columns="eta_r")
        pv = pv.drop(columns="eta_r")
    _validate_values(df, kind, where)
    labels = raw["index"].str.strip() if "index" in raw.columns else pd.Series("", index=raw.index)
    labels.index = df.index
    cat = Catalog(kind, str(meta.get("family", path.stem)), meta, df, pv, path, labels)
    if meta.get("sorted", True):
        _check_order(cat, where)
    return cat


def _validate_values(df: pd.DataFrame, kind: str, where: str) -> None:
    for col in REQUIRED[kind]:
        if col not in df:
            raise CatalogError(f"missing required column for a {kind}: {col}", where)
        missing = df[col].isna()
        if missing.any():
            i = int(np.flatnonzero(missing.to_numpy())[0])
            raise CatalogError(f"row {i + 2} ({df.index[i]}): {col} is required", where)
    for col in df.columns:
        v = df[col].to_numpy()
        given = ~np.isnan(v)
        bad = np.zeros_like(given)
        if col in BOUNDS:
            lo, strict = BOUNDS[col]
            bad = given & ((v <= lo) if strict else (v < lo))
            rule = "must be positive" if strict else "must not be negative"
        elif col in UPPER:
            bad = given & (v > UPPER[col])
            rule = "must be <= 0 (concave torque-current law, Eq. 6)"
        elif col in EFFICIENCIES:
            bad = given & ((v <= 0) | (v > 1))
            rule = "must be in (0, 1]"
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise CatalogError(f"row {i + 2} ({df.index[i]}): {col} = {v[i]:g} {rule}", where)


def _check_order(cat: Catalog, where: str) -> None:
    col = SIZE_INDEX[cat.kind]
    v = cat.data[col].to_numpy()
    strict = cat.kind != "inverter"
    d = np.diff(v)
    bad = (d <= 0) if strict else (d < 0)
    if bad.any():
        i = int(np.flatnonzero(bad)[0]) + 1
        raise CatalogError(
            f"row {i + 2} ({cat.names[i]}): {col} {v[i]:g} is not above the previous row's "
            f"{v[i - 1]:g}; rows must be sorted by the size index (Sec. 3.1)",
            where,
        )


__all__ = ["KINDS", "REQUIRED", "Catalog", "load_catalog", "read_sidecar"]
