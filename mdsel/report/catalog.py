"""Text and JSON of a completed catalog (``mdsel catalog show/check``): a family with its
derived coefficients and provenance. Formats the catalog it is given."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mdsel.catalog.io import Catalog
from mdsel.report.text import table

SHOW = {
    "motor": [
        "M_n_Nm",
        "omega_n_rad_s",
        "J_m_kgm2",
        "mass_kg",
        "R_ohm",
        "k_t1",
        "k_t2",
        "k_f1",
        "k_f2",
        "P_star_W",
        "I_0_A",
        "I_n_A",
        "M_max_Nm",
        "I_max_A",
        "omega_max_rad_s",
    ],
    "reducer": ["beta", "J_r_kgm2", "eta_dir", "eta_inv", "mass_kg"],
    "inverter": ["I_max_A", "I_n_A", "k_i0", "k_i1", "k_i2"],
    "braking_resistor": ["R_ohm", "P_cont_W", "P_max_W"],
    "supply": ["P_n_W", "P_max_W", "regenerative"],
}


def plural(kind: str) -> str:
    """A catalog kind in the plural (``supply`` -> ``supply modules``)."""
    return "supply modules" if kind == "supply" else f"{kind}s"


def catalog_table(cat: Catalog) -> str:
    """A completed catalog as a table: SI values, estimated ones starred, their rules."""
    cols = [c for c in SHOW[cat.kind] if c in cat.data] + [
        c for c in cat.data if c not in SHOW[cat.kind]
    ]
    shown = cat.data[cols].copy().astype(object)
    n_est = 0
    for c in cols:
        est = cat.prov[c].astype(str).str.startswith("estimated:")
        n_est += int(est.sum())
        shown[c] = [
            (f"{v:.4g}" if np.isfinite(v) else "-") + ("*" if e else "")
            for v, e in zip(cat.data[c].to_numpy(float), est, strict=True)
        ]
    head = (
        f"{cat.family} ({plural(cat.kind)}, {len(cat)}): {cat.meta.get('manufacturer', '')} "
        f"{cat.meta.get('series', '')}\nsource: {cat.meta.get('source', '-')}\n"
        "units: SI (N m, rad/s, kg m2, kg, ohm, A, W; k_f1 W s/rad, k_f2 W s2/rad2)\n"
    )
    rules = sorted({p for p in cat.prov.to_numpy().ravel() if str(p).startswith("estimated:")})
    foot = f"\n* estimated ({n_est} values), by the rules:\n" + "\n".join(f"  {r}" for r in rules)
    return head + table(shown) + (foot if n_est else "\n(no estimated values)")


def catalog_json(cat: Catalog) -> dict:
    """A completed catalog as plain Python: every parameter with its provenance."""
    comps = []
    for name in cat.names:
        params = {}
        for c in cat.data.columns:
            v = float(cat.data.at[name, c])  # type: ignore[arg-type]  # a float column
            if np.isfinite(v):
                params[c] = {"value": v, "provenance": cat.prov.at[name, c]}
        comps.append({"name": name, "label": cat.labels.get(name, ""), "parameters": params})
    meta = {k: v for k, v in cat.meta.items() if k not in ("provenance",)}
    return {"family": cat.family, "kind": cat.kind, "meta": meta, "components": comps}


def check_line(path: Path, cat: Catalog) -> str:
    """The line of ``catalog check`` for the completed catalog ``cat`` read from ``path``."""
    n_est = int(
        cat.prov.astype(str).apply(lambda s: s.str.startswith("estimated:")).to_numpy().sum()
    )
    return f"{path}: OK — {len(cat)} {plural(cat.kind)}, {n_est} estimated values"


__all__ = ["catalog_json", "catalog_table", "check_line"]
