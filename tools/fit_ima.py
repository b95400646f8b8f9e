"""Rebuild the 8 IMA axis load profiles of Sec. 4.2 (Table 3) as ``linkage`` loads.

The paper publishes, per axis, only L_RMS (load torque at the reducer output, RMS),
ω_l,RMS and E_m = ∫ L ω_l dt over the cycle (t_c = 60/450 s), and says each axis is one
mechanism block with η_dir = η_inv = 0.9, otherwise purely inertial (Eq. 3-4). This script
chooses, per axis, a motion consistent with its mechanism (a design choice, listed in
``DESIGNS``) and fits the free parameters so that the three published numbers are met:

    J(θ) = J0 (1 + Σ_k a_k cos(k (θ − φ_k)))        (reduced inertia of the linkage)
    L    = (J θ̈ + ½ J' θ̇²) / η̂                      (Eq. 3, η̂ by Eq. 4)

The fit separates because of how the targets scale:

1. ω_l,RMS depends on the kinematics only: one kinematic parameter per axis (the stroke
   of an oscillation, the indexing share ``rise`` or the ``uniform`` share of a full-turn
   motion) is found by a root search on ω_l,RMS.
2. The shape ratio r = L_RMS ω_l,RMS t_c / E_m does not depend on J0; it is set by the
   law and by the shape of J(θ). Constant J gives the law's own ratio (13.0 cycloidal,
   15.0 harmonic, ...), Table 3 asks for 10.9 … 24.5. The harmonic coefficients
   (c_k, s_k) = a_k (cos kφ_k, sin kφ_k) are the *least-varying* J(θ) that gives the
   target ratio: scipy ``least_squares`` on the residuals [w·ln(r/r_target), k·c_k, k·s_k]
   (w = 1e3; higher orders cost more, so the smoothest J(θ) wins), with a penalty that
   keeps J ≥ 0.3·J0, from a fixed list of starting points (deterministic); the best is kept.
3. J0 scales L and E_m; a final ``least_squares`` on (ln J0, kinematic parameter, scale of
   the harmonic amplitudes) matches all three targets together.

The parameters are rounded to 10 significant digits, written as YAML to
``cases/ima_axes.yaml`` (a list of {name, mechanism, load}), rebuilt from that file
through the ``linkage`` builder, and the achieved values printed against Table 3.
These are reconstructions with the published summaries, not IMA's data.

Run:  /work/venv/bin/python tools/fit_ima.py [--table PATH] [--out PATH]
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path

import numpy as np
import yaml
from scipy.optimize import brentq, least_squares

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from mdsel.load.linkage import build_linkage, inertia  # noqa: E402

TABLE3 = ROOT.parent / "shared" / "data" / "paper" / "table3_ima_axes.csv"
OUT = ROOT / "cases" / "ima_axes.yaml"
T_C = 60.0 / 450.0  # 450 cycles per minute (Sec. 4.2.1) [s]
ETA = 0.9  # η_dir = η_inv of the single block (Sec. 4.2.1)
W_RATIO = 1e3  # weight of the shape-ratio residual against the J(θ) variation
J_FLOOR = 0.3  # keep J(θ) >= J_FLOOR·J0 over the motion

# Per-axis design choices: the motion (law, oscillating or full-turn, timing), which
# kinematic key is fitted (with its bracket) and the orders of the J(θ) harmonics.
# 4-bars: crank driven through a full turn (intermittent indexing with a dwell, or a
# continuous turn with a variable speed), or a rocker swing; first and second harmonics
# (J of a 4-bar reduced to the crank is a function of τ(θ)², dominated by k = 1, 2).
# Double 4-bar: up to the third harmonic. 5-bar (A5 and A6 drive the same 2-DoF pusher,
# Sec. 4.2.1): oscillating strokes, A5 rise-dwell-return-dwell, A6 a pure sinusoidal
# swing (harmonic law, no dwell); the coupling with the other input, which the single
# block cannot represent, shows up as a strongly varying J(θ).
DESIGNS = {
    "A1": {
        "motion": {"law": "cycloidal", "rotate": True},
        "free": ("rise", 0.3, 1.0),
        "orders": (1, 2),
    },
    "A2": {
        "motion": {"law": "cycloidal", "rotate": True},
        "free": ("rise", 0.3, 1.0),
        "orders": (1, 2, 3),
    },
    "A3": {
        "motion": {"law": "cycloidal", "rotate": True, "rise": 1.0},
        "free": ("uniform", 0.0, 0.9),
        "orders": (1, 2),
    },
    "A4": {
        "motion": {"law": "cycloidal", "rotate": True, "rise": 1.0},
        "free": ("uniform", 0.0, 0.9),
        "orders": (1, 2),
    },
    "A5": {
        "motion": {"law": "cycloidal", "rise": 0.35, "dwell_high": 0.15, "return": 0.35},
        "free": ("stroke_rad", 0.2, 2 * math.pi),
        "orders": (1, 2),
    },
    "A6": {
        "motion": {"law": "harmonic", "rise": 0.5, "return": 0.5},
        "free": ("stroke_rad", 0.2, 2 * math.pi),
        "orders": (1, 2),
    },
    "A7": {
        "motion": {"law": "cycloidal", "rise": 0.4, "dwell_high": 0.1, "return": 0.4},
        "free": ("stroke_rad", 0.2, 2 * math.pi),
        "orders": (1, 2),
    },
    "A8": {
        "motion": {"law": "modified_sine", "rotate": True},
        "free": ("rise", 0.3, 1.0),
        "orders": (1, 2),
    },
}
SOURCE = (
    "IMA axis {name} (Sec. 4.2): rebuilt to Table 3, fitted parameters (tools/fit_ima.py); "
    "not IMA's data"
)


def read_table3(path: Path) -> dict[str, dict]:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {
        r["axis"]: {
            "mechanism": r["mechanism"],
            "L_rms": float(r["L_rms_Nm"]),
            "omega_rms": float(r["omega_l_rms_rad_s"]),
            "E_m": float(r["E_m_J"]),
        }
        for r in rows
    }


def spec_for(design: dict, x: float, J0: float, harmonics, name: str = "") -> dict:
    """The ``linkage`` load spec for kinematic parameter x, J0 and [a, φ, k] harmonics."""
    motion = dict(design["motion"])
    motion[design["free"][0]] = x
    spec = {
        "type": "linkage",
        "t_c_s": T_C,
        "motion": motion,
        "J_kgm2": J0,
        "J_harmonics": [list(h) for h in harmonics],
        "eta_dir": ETA,
        "eta_inv": ETA,
    }
    if name:
        spec["source"] = SOURCE.format(name=name)
    return spec


def summary(spec: dict) -> tuple[float, float, float]:
    p = build_linkage(spec)
    return p.L_rms, p.omega_l_rms, p.E_m


def shape_ratio(L_rms: float, omega_rms: float, E_m: float) -> float:
    return L_rms * omega_rms * T_C / E_m


def to_harmonics(z, orders):
    """(c_k, s_k) pairs → [a_k, φ_k, k] with a_k >= 0, φ_k in [0, 2π/k)."""
    out = []
    for i, k in enumerate(orders):
        c, s = z[2 * i], z[2 * i + 1]
        a = math.hypot(c, s)
        phi = (math.atan2(s, c) / k) % (2 * math.pi / k) if a > 0 else 0.0
        out.append((a, phi, k))
    return out


def theta_range(design: dict, x: float) -> np.ndarray:
    if design["motion"].get("rotate"):
        return np.linspace(0.0, 2 * math.pi, 1025)
    return np.linspace(min(0.0, x), max(0.0, x), 1025)


def j_min(design: dict, x: float, harmonics) -> float:
    """min J(θ)/J0 over the visited angles."""
    return float(inertia(theta_range(design, x), 1.0, harmonics)[0].min())


def fit_axis(name: str, target: dict, design: dict) -> dict:
    _, lo, hi = design["free"]
    orders = design["orders"]

    # 1. kinematics from ω_l,RMS (independent of J)
    def omega_err(x):
        return summary(spec_for(design, x, 1.0, []))[1] - target["omega_rms"]

    x = brentq(omega_err, lo, hi, xtol=1e-13)

    # 2. least-varying J(θ) shape for the ratio
    r_target = shape_ratio(target["L_rms"], target["omega_rms"], target["E_m"])
    weights = np.repeat(np.asarray(orders, dtype=float), 2)

    def shape_residuals(z):
        harm = to_harmonics(z, orders)
        floor = j_min(design, x, harm)
        if floor <= 0.05:  # far outside the admissible region: a flat, large residual
            return np.concatenate([[W_RATIO * 10.0 * (1.0 + J_FLOOR - floor)], weights * z, [0.0]])
        r = shape_ratio(*summary(spec_for(design, x, 1.0, harm)))
        penalty = W_RATIO * max(0.0, J_FLOOR - floor)
        return np.concatenate([[W_RATIO * math.log(r / r_target)], weights * z, [penalty]])

    starts = [np.zeros(2 * len(orders))]
    for i in range(len(orders)):
        for c, s in ((0.15, 0.0), (-0.15, 0.0), (0.0, 0.15), (0.0, -0.15)):
            z0 = np.zeros(2 * len(orders))
            z0[2 * i : 2 * i + 2] = c, s
            starts.append(z0)
    best = None
    for z0 in starts:
        res = least_squares(
            shape_residuals,
            z0,
            x_scale=0.1,
            diff_step=1e-6,
            xtol=1e-12,
            ftol=1e-12,
            gtol=1e-12,
            max_nfev=400,
        )
        ok = abs(res.fun[0]) < W_RATIO * 1e-3 and res.fun[-1] == 0.0
        if ok and (best is None or res.cost < best.cost - 1e-12):
            best = res
    if best is None:
        raise RuntimeError(f"{name}: no J(θ) shape within the bounds gives ratio {r_target:.3f}")
    z = best.x

    # 3. all three targets together: ln J0, the kinematic parameter, amplitude scale
    E1 = summary(spec_for(design, x, 1.0, to_harmonics(z, orders)))[2]
    targets = np.array([target["L_rms"], target["omega_rms"], target["E_m"]])

    def residuals(p):
        lnJ0, xk, scale = p
        got = np.array(
            summary(spec_for(design, xk, math.exp(lnJ0), to_harmonics(scale * z, orders)))
        )
        return got / targets - 1.0

    res = least_squares(
        residuals,
        [math.log(target["E_m"] / E1), x, 1.0],
        bounds=([-30.0, lo, 0.0], [10.0, hi, 2.0]),
        x_scale=[1.0, 0.01, 0.01],
        diff_step=1e-7,
        xtol=1e-15,
        ftol=1e-15,
        gtol=1e-15,
        max_nfev=200,
    )
    lnJ0, x, scale = res.x
    harm = [
        (_round(a), _round(phi), k) for a, phi, k in to_harmonics(scale * z, orders) if a > 1e-9
    ]
    spec = spec_for(design, _round(x), _round(math.exp(lnJ0)), harm, name=name)
    return spec


def _round(v: float, digits: int = 10) -> float:
    return float(f"{v:.{digits}g}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--table", type=Path, default=TABLE3, help="Table 3 CSV")
    ap.add_argument("--out", type=Path, default=OUT, help="YAML file to write")
    args = ap.parse_args(argv)
    table = read_table3(args.table)
    axes = []
    for name, design in DESIGNS.items():
        spec = fit_axis(name, table[name], design)
        axes.append({"name": name, "mechanism": table[name]["mechanism"], "load": spec})

    header = (
        "# The 8 servo axes of the IMA packaging section (Meoni & Carricato 2018, Sec. 4.2),\n"
        "# rebuilt as `linkage` loads (one inertial block, eta_dir = eta_inv = 0.9, Eq. 3-4).\n"
        "# The paper gives only L_RMS, omega_l,RMS and E_m per axis (Table 3); the motion\n"
        "# laws and the position-dependent inertias J(theta) below are a reconstruction\n"
        "# fitted to those three numbers, NOT IMA's data. Generated by tools/fit_ima.py\n"
        "# (do not edit by hand; see docs/ima_profiles.md).\n"
    )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    text = yaml.safe_dump(
        axes, sort_keys=False, default_flow_style=None, width=120, allow_unicode=True
    )
    args.out.write_text(header + text)

    # rebuild from the written file and compare with Table 3
    rebuilt = yaml.safe_load(args.out.read_text())
    print(f"wrote {args.out}")
    print(
        f"{'axis':4s} {'mechanism':13s} {'quantity':9s} {'Table 3':>10s} {'rebuilt':>12s} "
        f"{'rel.err':>10s}"
    )
    worst = 0.0
    for axis in rebuilt:
        p = build_linkage(axis["load"], name=axis["name"])
        t = table[axis["name"]]
        for label, want, got in (
            ("L_RMS", t["L_rms"], p.L_rms),
            ("w_l,RMS", t["omega_rms"], p.omega_l_rms),
            ("E_m", t["E_m"], p.E_m),
        ):
            err = got / want - 1.0
            worst = max(worst, abs(err))
            print(
                f"{axis['name']:4s} {axis['mechanism']:13s} {label:9s} {want:10.5g} "
                f"{got:12.7g} {err:+10.2e}"
            )
        load = axis["load"]
        m = load["motion"]
        kin = (
            "full turn, "
            + (f"rise {m['rise']:.4g}" if "uniform" not in m else f"uniform {m['uniform']:.4g}")
            if m.get("rotate")
            else f"stroke {m['stroke_rad']:.4g} rad"
        )
        harm = ", ".join(f"a{k}={a:.3f} φ{k}={phi:.3f}" for a, phi, k in load["J_harmonics"])
        print(
            f"     {m['law']}, {kin}; J0 = {load['J_kgm2']:.4g} kg·m²; {harm}; "
            f"ratio {shape_ratio(p.L_rms, p.omega_l_rms, p.E_m):.2f}"
        )
    print(f"worst relative error: {worst:.2e}")
    return 0 if worst < 1e-3 else 1


if __name__ == "__main__":
    raise SystemExit(main())
