"""Fit the completion laws once, over the shipped real datasheet motors, and store them.

Run from the checkout root after a shipped motor catalog changed (or a law below):

    .venv/bin/python tools/fit_laws.py           # writes mdsel/catalog/laws.json + the docs table
    .venv/bin/python tools/fit_laws.py --check   # exit 1 if either is stale

mdsel reads ``mdsel/catalog/laws.json`` at run time (:mod:`mdsel.catalog.laws`) and never
refits. ``tests/tools/test_fit_laws.py`` recomputes :func:`inputs_sha256` from the shipped
catalogs and fails when the stored laws are stale.

**Data.** Every shipped motor family (``catalogs/**/*.csv`` of kind motor) is read; a value
enters a law only with a ``datasheet`` provenance — or, for the laws about a quantity that
no sheet prints and the paper does (``paper_ok``: P* of SH100/30, k_f1 and k_t2 of Table 6,
the masses of Tables 4-5), with a ``paper:`` one. Never an estimated or derived value of
mdsel's own: only P* = d_r R I_0² (Eq. 17), k_m = k_T/√(d_r R) and footnote 5's k_f1 =
d_r R (I_0² − I_n²)/ω_n are computed here, from sheet values only.

**Classes.** Each law is fitted over the pooled motors ("any") and, where a cooling class
has at least :data:`MIN_N` motors of at least two makers, over that class alone (self vs
forced: a fan or water jacket raises P*, M_0 and the mass). Runs pick the class of the
family being completed, else the pooled fit (the tag then says which class the data are).

**Errors.** Leave-one-maker-out (LOMO: every motor predicted by the law refitted without its
maker), leave-one-frame-out (LOFO: without the motors of the same maker and rotor inertia,
i.e. the other windings of its frame) and leave-one-out; for each the median and 90th
percentile of |relative error| and the bias (median signed error), LOMO also per held-out
maker. The stated error is the larger of LOMO and LOFO (a tag never quotes less than the
cross-maker error); σ_log for an uncertainty study is the RMS of the LOMO log errors (bias
included).
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "mdsel" / "catalog" / "laws.json"
DOC = ROOT / "docs" / "validation.md"
BEGIN, END = "<!-- laws:begin -->", "<!-- laws:end -->"
MIN_N = 8  # motors a class needs for a fit of its own (and at least two makers)

# printed by the paper, not computable from its tables: Sec. 2.3, P* of SH100/30 (ELAU
# self-cooled), by (family, motor)
PAPER_PSTAR = {("elau_sh_selfcooled", "SH-10030100"): 112.6}

COLUMNS = (
    "M_n_Nm", "omega_n_rad_s", "J_m_kgm2", "mass_kg", "k_T_NmA", "k_t1", "k_t2", "I_n_A",
    "M_0_Nm", "I_0_A", "M_max_Nm", "I_max_A", "omega_max_rad_s", "R_ohm", "k_f1",
)  # fmt: skip


def _values(cat, col: str, prefixes: tuple[str, ...]) -> np.ndarray:
    """Values of ``col`` whose provenance starts with one of ``prefixes``, NaN elsewhere."""
    if col not in cat.data:
        return np.full(len(cat), np.nan)
    v = cat.data[col].to_numpy(float).copy()
    v[~cat.prov[col].astype(str).str.startswith(prefixes).to_numpy()] = np.nan
    return v


def _maker(meta: dict, family: str) -> str:
    """The maker, short: the sidecar's ``manufacturer`` up to the first space."""
    return str(meta.get("manufacturer") or family).split()[0].strip(",")


def _family_frame(cat, source: tuple[str, ...]) -> pd.DataFrame:
    df = pd.DataFrame({c: _values(cat, c, source) for c in COLUMNS}, index=cat.data.index)
    # d_r is the basis of the sheet's R (line-to-line 3/2, per phase 3), a convention
    d_r = cat.data["d_r"].to_numpy(float) if "d_r" in cat.data else np.full(len(cat), 1.5)
    df["d_r"] = np.where(np.isfinite(d_r), d_r, 1.5)
    v = cat.meta.get("supply_voltage_V")
    df["V_DC_V"] = math.sqrt(2.0) * float(v) if v else math.nan  # AC mains -> DC bus
    df["family"] = cat.family
    df["maker"] = _maker(cat.meta, cat.family)
    df["cooling"] = "forced" if cat.meta.get("cooling") in ("forced", "liquid") else "self"
    return df


def _derived(df: pd.DataFrame) -> pd.DataFrame:
    """P* (Eq. 17), k_m, footnote-5 k_f1 and the voltage regressors, from sheet values."""
    k_T = df["k_T_NmA"].fillna(df["k_t1"])
    df["P_star_W"] = df["d_r"] * df["R_ohm"] * df["I_0_A"] ** 2  # Eq. 17
    for (family, name), p in PAPER_PSTAR.items():
        at = (df.index == name) & (df["source"] == "paper") & (df["family"] == family)
        df.loc[at, "P_star_W"] = p
    m0_over_pstar = df["M_0_Nm"] / np.sqrt(df["P_star_W"])  # k_m at stall (k_T I_0 = M_0)
    df["k_m"] = (k_T / np.sqrt(df["d_r"] * df["R_ohm"])).fillna(m0_over_pstar)
    fn5 = df["d_r"] * df["R_ohm"] * (df["I_0_A"] ** 2 - df["I_n_A"] ** 2) / df["omega_n_rad_s"]
    df["k_f1"] = df["k_f1"].fillna(fn5.where(fn5 > 0))  # footnote 5, sheet currents
    df["V_DC_per_omega_n"] = df["V_DC_V"] / df["omega_n_rad_s"]
    df["V_DC_per_k_T"] = df["V_DC_V"] / k_T
    df["k_T"] = k_T
    I_n = df["M_n_Nm"] / df["k_t1"]  # Table 6: the linear part of Eq. 6 at M_n
    df["k_t1_per_I_n"] = df["k_t1"] / I_n
    df["minus_k_t2"] = -df["k_t2"]
    df["frame"] = df["maker"] + ":" + df["J_m_kgm2"].map(lambda j: f"{j:.3g}")
    return df


@cache
def reference_motors(root: Path | None = None) -> pd.DataFrame:
    """Every shipped motor, SI, sheet values only (``source`` datasheet) plus, as separate
    rows marked ``source`` paper, the paper's values (for the ``paper_ok`` laws)."""
    from mdsel.catalog.io import load_catalog, read_sidecar
    from mdsel.catalog.shipped import shipped_dir
    from mdsel.exceptions import CatalogError

    base = root or shipped_dir()
    frames = []
    for path in sorted(base.rglob("*.csv")):
        if read_sidecar(path).get("kind") != "motor":
            continue
        try:
            cat = load_catalog(path, partial=True)
        except CatalogError as exc:  # a sheet that fails its own physics checks is left out
            print(f"left out: {exc}", file=sys.stderr)
            continue
        for source, prefixes in (("datasheet", ("datasheet",)), ("paper", ("paper:",))):
            df = _family_frame(cat, prefixes)
            if df[list(COLUMNS)].notna().to_numpy().any():
                df["source"] = source
                frames.append(df)
    return _derived(pd.concat(frames))


# ----------------------------------------------------------------------------- law forms


def fit_power(x, y):
    """log y = log a + b log x, least squares; returns (a, b)."""
    b, la = np.polyfit(np.log(x), np.log(y), 1)
    return (float(np.exp(la)), float(b))


def fit_ratio(x, y):
    """Constant ratio y/x = c: the median of y/x (robust to one odd sheet)."""
    return (float(np.median(y / x)),)


def fit_speed(x, y):
    """n_max = min(r ω_n, c V_DC/k_T): r, c by least squares in log space (grid + polish)."""
    from scipy.optimize import minimize

    lx, ly = np.log(np.asarray(x, float)), np.log(np.asarray(y, float))

    def sse(q):
        q = np.asarray(q, float).reshape(-1, 2)
        pred = np.minimum(q[:, :1] + lx[None, :, 0], q[:, 1:] + lx[None, :, 1])
        return ((ly[None, :] - pred) ** 2).sum(-1)

    a, b = np.meshgrid(np.linspace(0.0, 1.5, 61), np.linspace(-1.0, 1.5, 101), indexing="ij")
    grid = np.stack([a.ravel(), b.ravel()], -1)
    q0 = grid[int(np.argmin(sse(grid)))]
    opts = {"xatol": 1e-6, "fatol": 1e-12}
    q = minimize(lambda q: float(sse(q)[0]), q0, method="Nelder-Mead", options=opts).x
    return (float(np.exp(q[0])), float(np.exp(q[1])))


FITS: dict[str, Callable] = {"power": fit_power, "ratio": fit_ratio, "speed": fit_speed}


@dataclass(frozen=True)
class LawSpec:
    """One law to fit: output column ``y`` from regressor column(s) ``x`` by ``form``."""

    name: str
    quantity: str  # what it estimates, with unit
    words: str  # the formula in words
    form: str  # "power" | "ratio" | "speed" (mdsel.catalog.laws.FORMS)
    x: tuple[str, ...]
    y: str
    paper_ok: bool = False  # the paper's values of this quantity may enter (no sheet prints it)
    by_cooling: bool = True  # fit a class of its own where the data support one


SPECS = (
    LawSpec("pstar_M0", "P* [W] (stall copper loss, Eq. 17)", "P* = a M_0^b", "power",
            ("M_0_Nm",), "P_star_W", paper_ok=True),
    LawSpec("km_M0", "k_m = k_T/sqrt(d_r R) [N m/sqrt(W)] (motor constant)", "k_m = a M_0^b",
            "power", ("M_0_Nm",), "k_m"),
    LawSpec("kf1_J", "k_f1 [W s/rad] (hysteresis iron loss, Eq. 10)", "k_f1 = a J_m^b", "power",
            ("J_m_kgm2",), "k_f1", paper_ok=True),
    LawSpec("peak_M0", "M_max [N m] (peak torque)", "M_max = a M_0^b", "power",
            ("M_0_Nm",), "M_max_Nm"),
    LawSpec("nmax_ratio", "n_max [rad/s]", "n_max = c n_n", "ratio",
            ("omega_n_rad_s",), "omega_max_rad_s"),
    LawSpec("nmax_voltage", "n_max [rad/s]", "n_max = min(r n_n, c V_DC/k_T), V_DC = sqrt(2) V_supply",
            "speed", ("omega_n_rad_s", "V_DC_per_k_T"), "omega_max_rad_s"),
    LawSpec("kt_voltage", "k_t1 [N m/A] (torque constant of a winding on a bus)",
            "k_t1 = c V_DC/omega_n", "ratio", ("V_DC_per_omega_n",), "k_T"),
    LawSpec("kt2_sat", "k_t2 [N m/A^2] (saturation of the torque-current law, Eq. 6)",
            "k_t2 = -c k_t1/I_n", "ratio", ("k_t1_per_I_n",), "minus_k_t2", paper_ok=True,
            by_cooling=False),
    LawSpec("mass_J", "mass [kg]", "m = a J_m^b", "power", ("J_m_kgm2",), "mass_kg",
            paper_ok=True),
)  # fmt: skip


def _predict(spec: LawSpec, params, x):
    from mdsel.catalog.laws import FORMS

    return FORMS[spec.form](params, x)


def law_data(spec: LawSpec, ref: pd.DataFrame, cooling: str = "any") -> pd.DataFrame:
    """The motors of ``ref`` that give the law's regressors and output (one row each: a
    motor's sheet row wins over its paper row)."""
    src = ref[ref["source"] == "datasheet"] if not spec.paper_ok else ref
    cols = [*spec.x, spec.y]
    vals = src[cols].to_numpy(float)
    ok = np.isfinite(vals).all(1) & (vals > 0).all(1)
    if cooling != "any":
        ok &= (src["cooling"] == cooling).to_numpy()
    d = src[ok]
    return d[~d.index.duplicated(keep="first")]


def _stats(err: np.ndarray) -> dict:
    """median, p90 of |relative error| [%] and bias (median signed error) [%] of log errors."""
    rel = np.expm1(err)
    return {
        "n": len(err),
        "median_pct": round(float(np.median(np.abs(rel))) * 100, 2),
        "p90_pct": round(float(np.percentile(np.abs(rel), 90)) * 100, 2),
        "bias_pct": round(float(np.expm1(np.median(err))) * 100, 2),
    }


def _held_out(spec: LawSpec, d: pd.DataFrame, groups: pd.Series) -> np.ndarray:
    """Log errors log(y/ŷ) of every motor, ŷ by the law refitted without its group (NaN
    where fewer than 3 motors remain)."""
    x = d[list(spec.x)].to_numpy(float)
    x = x[:, 0] if len(spec.x) == 1 else x
    y = d[spec.y].to_numpy(float)
    err = np.full(len(d), np.nan)
    for g in groups.unique():
        out = (groups == g).to_numpy()
        if (~out).sum() < 3:
            continue
        p = FITS[spec.form](x[~out], y[~out])
        err[out] = np.log(y[out] / _predict(spec, p, x[out]))
    return err


def fit(spec: LawSpec, d: pd.DataFrame, cooling: str) -> dict:
    """The stored record of one law fitted on ``d``: parameters, range, errors, motors."""
    x = d[list(spec.x)].to_numpy(float)
    x1 = x[:, 0] if len(spec.x) == 1 else x
    params = FITS[spec.form](x1, d[spec.y].to_numpy(float))
    errors = {}
    for kind, groups in (
        ("lomo", d["maker"]),
        ("lofo", d["frame"]),
        ("loo", pd.Series(np.arange(len(d)), index=d.index)),
    ):
        err = _held_out(spec, d, groups)
        ok = np.isfinite(err)
        if d["maker"].nunique() < 2 and kind == "lomo":
            errors[kind] = None  # one maker: no cross-maker error can be measured
            continue
        rec = _stats(err[ok]) if ok.any() else None
        if rec and kind == "lomo":
            rec["per_maker"] = {  # None: too few motors left without that maker
                m: _stats(err[ok & is_m]) if (ok & is_m).any() else None
                for m in sorted(d["maker"].unique())
                for is_m in [(d["maker"] == m).to_numpy()]
            }
        errors[kind] = rec
    lomo, lofo = errors["lomo"], errors["lofo"] or errors["loo"]
    basis = [r for r in (lomo, lofo) if r]
    stated = {
        "median_pct": max(r["median_pct"] for r in basis),
        "p90_pct": max(r["p90_pct"] for r in basis),
        "basis": "max(LOMO, LOFO)" if lomo else "LOFO (one maker: cross-maker error unknown)",
    }
    e = _held_out(spec, d, d["maker"] if lomo else d["frame"])
    sigma = float(np.sqrt(np.nanmean(e**2)))
    return {
        "name": spec.name,
        "quantity": spec.quantity,
        "formula": spec.words,
        "form": spec.form,
        "regressors": list(spec.x),
        "class": {"cooling": cooling},
        "params": [float(f"{p:.6g}") for p in params],
        "range": {c: [float(f"{d[c].min():.6g}"), float(f"{d[c].max():.6g}")] for c in spec.x},
        "n": len(d),
        "makers": {m: int(n) for m, n in sorted(d["maker"].value_counts().items())},
        "classes": {c: int(n) for c, n in sorted(d["cooling"].value_counts().items())},
        "errors": errors,
        "stated": stated,
        "sigma_log": round(sigma, 4),
        "motors": [[str(n), str(m)] for n, m in zip(d.index, d["maker"], strict=True)],
    }


def fit_all(ref: pd.DataFrame) -> list[dict]:
    out = []
    for spec in SPECS:
        pooled = law_data(spec, ref)
        out.append(fit(spec, pooled, "any"))
        if not spec.by_cooling or pooled["cooling"].nunique() < 2:
            continue  # one class in the data: its fit is the pooled one
        for cooling in ("self", "forced"):
            d = law_data(spec, ref, cooling)
            if len(d) >= MIN_N and d["maker"].nunique() >= 2:
                out.append(fit(spec, d, cooling))
    return out


def inputs_sha256(ref: pd.DataFrame) -> str:
    """sha256 of what the fit depends on: the law specs and every value they read."""
    h = hashlib.sha256()
    h.update(repr(SPECS).encode())
    cols = sorted({c for s in SPECS for c in (*s.x, s.y)})
    keep = ["source", "maker", "frame", "cooling", *cols]
    h.update(ref[keep].to_csv(float_format="%.9g", lineterminator="\n").encode())
    return h.hexdigest()


def stored(ref: pd.DataFrame) -> dict:
    return {
        "about": "completion laws of mdsel, fitted by tools/fit_laws.py; do not edit by hand",
        "inputs_sha256": inputs_sha256(ref),
        "laws": fit_all(ref),
    }


# ----------------------------------------------------------------------------- docs table


def _pct(r: dict | None, key: str = "median_pct") -> str:
    return "—" if not r else f"{r[key]:.0f}"


def table(laws: list[dict]) -> str:
    """The docs table: one row per law and class, errors per held-out maker."""
    lines = [
        "| law | class | form | params | n (makers) | range | LOMO median / p90 / bias [%] "
        "| per held-out maker: median / bias [%] | LOFO median / p90 [%] | stated | σ_log |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for law in laws:
        e = law["errors"]
        lomo = e["lomo"]
        per = "; ".join(
            f"{m} ({r['n']}): {r['median_pct']:.0f} / {r['bias_pct']:+.0f}"
            if r
            else f"{m} ({law['makers'][m]}): — (too few left)"
            for m, r in (lomo or {}).get("per_maker", {}).items()
        )
        rng = "; ".join(f"{c} {lo:.3g}–{hi:.3g}" for c, (lo, hi) in law["range"].items())
        lom = f"{_pct(lomo)} / {_pct(lomo, 'p90_pct')} / {_pct(lomo, 'bias_pct')}" if lomo else "—"
        lofo = e["lofo"]
        s = law["stated"]
        lines.append(
            f"| `{law['name']}` | {law['class']['cooling']} | {law['formula']} | "
            f"{', '.join(f'{p:.4g}' for p in law['params'])} | {law['n']} ({len(law['makers'])}) | "
            f"{rng} | {lom} | {per or 'one maker'} | {_pct(lofo)} / {_pct(lofo, 'p90_pct')} | "
            f"±{s['median_pct']:.0f} % (p90 {s['p90_pct']:.0f} %) | {law['sigma_log']:.3f} |"
        )
    return "\n".join(lines)


def _doc_text(laws: list[dict]) -> str:
    text = DOC.read_text()
    i, j = text.index(BEGIN) + len(BEGIN), text.index(END)
    return text[:i] + "\n" + table(laws) + "\n" + text[j:]


def main(argv: list[str]) -> int:
    sys.path.insert(0, str(ROOT))
    ref = reference_motors()
    if "--check" in argv:
        old = json.loads(OUT.read_text())
        stale = old.get("inputs_sha256") != inputs_sha256(ref)
        doc = _doc_text(old["laws"]) != DOC.read_text()
        for what, bad in (("mdsel/catalog/laws.json", stale), ("docs/validation.md", doc)):
            if bad:
                print(f"{what} is stale: run tools/fit_laws.py", file=sys.stderr)
        return int(stale or doc)
    data = stored(ref)
    OUT.write_text(json.dumps(data, indent=1, ensure_ascii=False) + "\n")
    DOC.write_text(_doc_text(data["laws"]))
    print(table(data["laws"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
