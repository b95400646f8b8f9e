"""Ratios and scaling laws from the real manufacturer datasheet families.

Reads the transcribed catalogs in ``catalogs/`` (TECO JSMA-PM, WITTENSTEIN premo 320 V,
Yaskawa Sigma-7 / Sigma-II, Siemens 1FT7044-AK7) and prints the quantities that
completion rules for the paper's incomplete catalogs could rely on:

* M_0/M_n, M_max/M_n, I_max/I_n, n_max/n_n;
* rated copper loss P_cu,n = d_r R I_n^2 [W] and its ratio to P_n = M_n omega_n;
* power laws (log-log least squares) P_cu,n = a M_n^b and k_m = c M_n^e, with the motor
  constant k_m = k_T / sqrt(d_r R) [N m / sqrt(W)]; the stall analogues P* = d_r R I_0^2
  (Eq. 17) and k_m against M_0 for the motors with a stall point;
* k_t1 [N m/A], k_t2 [N m/A^2] of Eq. 6 by least squares over Eq. 7 where I_0, I_n, I_max are
  all known (labelled "3pt-LSQ"); where only two points exist, the exact two-point solution
  (labelled "2pt", not the paper's fit);
* the footnote-5 iron-loss coefficient k_f1 = d_r R (I_0^2 - I_n^2) / omega_n in W s/rad and
  W/rpm, where both stall and rated points and R are known;
* consistency checks of the transcription and of the d_r conventions (rated output, power
  rate, mechanical time constant, thermal resistance).

Only datasheet values enter; the few sheet quantities without a catalog column (time
constants, thermal resistance, power rate) are read from ../shared/data/datasheets/.

Run:  /work/venv/bin/python tools/datasheet_stats.py
"""

from __future__ import annotations

import csv
import math
import statistics
import sys
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
CATALOGS = ROOT / "catalogs"
RAW = ROOT.parent / "shared" / "data" / "datasheets"
RAD_S_PER_RPM = math.pi / 30.0  # 1 rpm in rad/s

# one list of the real datasheet families: the one the completion laws are fitted on
FAMILIES = [  # the real datasheet families transcribed before the open drive-train catalogue
    "teco_jsma_pmb_2000rpm", "teco_jsma_pmc_3000rpm", "teco_jsma_pmh_1500rpm",
    "siemens_1ft7044_ak7", "yaskawa_sgm7a_200v", "yaskawa_sgm7a_200v_fan",
    "yaskawa_sgm7j_200v", "yaskawa_sgmah_100v", "yaskawa_sgmah_200v", "yaskawa_sgmsh_200v",
    "incomplete/wittenstein_premo_320v",
]  # fmt: skip
NUM = [
    "M_n_Nm",
    "n_n_rpm",
    "J_m_kgcm2",
    "mass_kg",
    "k_T_NmA",
    "I_n_A",
    "M_0_Nm",
    "I_0_A",
    "M_max_Nm",
    "I_max_A",
    "n_max_rpm",
    "R_ohm",
    "d_r",
]


# ---------------------------------------------------------------------------- loading
def load_family(stem: str) -> list[dict]:
    meta = yaml.safe_load((CATALOGS / f"{stem}.yaml").read_text())
    lines = [
        ln
        for ln in (CATALOGS / f"{stem}.csv").read_text().splitlines()
        if ln.strip() and not ln.lstrip().startswith("#")
    ]
    out = []
    for row in csv.DictReader(lines):
        m = {"family": stem, "name": row["name"], "cooling": meta.get("cooling")}
        for c in NUM:
            v = row.get(c, "")
            m[c] = float(v) if v not in ("", None) else None
        out.append(m)
    return out


def raw_rows(fname: str) -> list[dict]:
    with open(RAW / fname, newline="") as f:
        return list(csv.DictReader(f))


def have(m: dict, *cols: str) -> bool:
    return all(m.get(c) is not None for c in cols)


# ---------------------------------------------------------------------------- model bits
def kt_fit(points: list[tuple[float, float]]) -> tuple[float, float]:
    """k_t1, k_t2 of M = k_t1 I + k_t2 I^2: least squares (exact for two points)."""
    a = np.array([[i, i * i] for i, _ in points])
    b = np.array([mm for _, mm in points])
    (k1, k2), *_ = np.linalg.lstsq(a, b, rcond=None)
    return float(k1), float(k2)


def g_inv(m: float, k1: float, k2: float) -> float:
    """Eq. 8 (branch before the vertex); k2 == 0 -> linear."""
    if abs(k2) < 1e-15:
        return m / k1
    disc = k1 * k1 + 4.0 * k2 * m
    return (-k1 + math.sqrt(disc)) / (2.0 * k2)


def power_law(x: list[float], y: list[float]) -> dict:
    """log10 y = log10 a + b log10 x. Scatter as a multiplicative factor."""
    lx, ly = np.log10(x), np.log10(y)
    b, la = np.polyfit(lx, ly, 1)
    res = ly - (la + b * lx)
    dof = max(len(x) - 2, 1)
    s = math.sqrt(float(np.sum(res**2)) / dof)
    return {
        "a": 10**la,
        "b": b,
        "n": len(x),
        "sigma_factor": 10**s,
        "max_factor": 10 ** float(np.max(np.abs(res))),
    }


def stats(vals: list[float]) -> str:
    v = [x for x in vals if x is not None and not math.isnan(x)]
    if not v:
        return "n=0"
    return f"median {statistics.median(v):.4g}  range [{min(v):.4g}, {max(v):.4g}]  n={len(v)}"


def fmt(x, spec=".3g", width=9):
    return f"{'-' if x is None else format(x, spec):>{width}}"


# ---------------------------------------------------------------------------- per motor
def derive(m: dict) -> dict:
    d = dict(m)
    d["w_n"] = m["n_n_rpm"] * RAD_S_PER_RPM if have(m, "n_n_rpm") else None
    d["M0_Mn"] = m["M_0_Nm"] / m["M_n_Nm"] if have(m, "M_0_Nm", "M_n_Nm") else None
    d["Mmax_Mn"] = m["M_max_Nm"] / m["M_n_Nm"] if have(m, "M_max_Nm", "M_n_Nm") else None
    d["Imax_In"] = m["I_max_A"] / m["I_n_A"] if have(m, "I_max_A", "I_n_A") else None
    d["I0_In"] = m["I_0_A"] / m["I_n_A"] if have(m, "I_0_A", "I_n_A") else None
    d["Mmax_M0"] = m["M_max_Nm"] / m["M_0_Nm"] if have(m, "M_max_Nm", "M_0_Nm") else None
    d["Imax_I0"] = m["I_max_A"] / m["I_0_A"] if have(m, "I_max_A", "I_0_A") else None
    d["kTn"] = (
        m["M_n_Nm"] / m["I_n_A"] / m["k_T_NmA"] if have(m, "M_n_Nm", "I_n_A", "k_T_NmA") else None
    )
    d["kT0"] = (
        m["M_0_Nm"] / m["I_0_A"] / m["k_T_NmA"] if have(m, "M_0_Nm", "I_0_A", "k_T_NmA") else None
    )
    d["nmax_nn"] = m["n_max_rpm"] / m["n_n_rpm"] if have(m, "n_max_rpm", "n_n_rpm") else None
    d["P_n"] = m["M_n_Nm"] * d["w_n"] if have(m, "M_n_Nm") and d["w_n"] else None
    hasR = have(m, "R_ohm", "d_r")
    dR = m["d_r"] * m["R_ohm"] if hasR else None
    d["P_cu_n"] = dR * m["I_n_A"] ** 2 if hasR and have(m, "I_n_A") else None
    d["Pcu_Pn"] = d["P_cu_n"] / d["P_n"] if d["P_cu_n"] is not None and d["P_n"] else None
    d["P_star"] = dR * m["I_0_A"] ** 2 if hasR and have(m, "I_0_A") else None
    d["k_m"] = m["k_T_NmA"] / math.sqrt(dR) if hasR and have(m, "k_T_NmA") else None
    # torque-current law
    pts = [
        (m[i], m[t])
        for i, t in (("I_0_A", "M_0_Nm"), ("I_n_A", "M_n_Nm"), ("I_max_A", "M_max_Nm"))
        if have(m, i, t)
    ]
    d["kt_kind"] = {3: "3pt-LSQ", 2: "2pt"}.get(len(pts))
    d["k_t1"], d["k_t2"] = kt_fit(pts) if len(pts) >= 2 else (None, None)
    if d["k_t2"] is not None and abs(d["k_t2"]) < 1e-12:
        d["k_t2"] = 0.0  # two collinear points (M/I equal): round-off only
    # footnote 5
    d["k_f1"] = d["k_f1_g"] = None
    if hasR and have(m, "I_0_A", "I_n_A") and d["w_n"]:
        d["k_f1"] = dR * (m["I_0_A"] ** 2 - m["I_n_A"] ** 2) / d["w_n"]  # W s/rad
        if d["k_t1"] is not None:
            i0 = g_inv(m["M_0_Nm"], d["k_t1"], d["k_t2"])
            i_n = g_inv(m["M_n_Nm"], d["k_t1"], d["k_t2"])
            d["k_f1_g"] = dR * (i0**2 - i_n**2) / d["w_n"]
    return d


# ---------------------------------------------------------------------------- report
def main() -> int:
    motors = [derive(m) for stem in FAMILIES for m in load_family(stem)]
    withR = [m for m in motors if m["R_ohm"] is not None]
    noR = [m for m in motors if m["R_ohm"] is None]

    print("Units: torque N m, current A rms, speed rpm (omega in rad/s), R ohm, power W,")
    print("k_m N m/sqrt(W), k_t1 N m/A, k_t2 N m/A^2, k_f1 W s/rad (= W/(rad/s)) and W/rpm.")
    print("TECO d_r = 1.5 is an assumption (R taken as line-to-line); d_r = 3 would double its")
    print("P_cu and divide its k_m by sqrt(2).\n")

    print(
        "A. Motors with R (the only ones where losses can be checked); kTn = (M_n/I_n)/k_T, kT0 = (M_0/I_0)/k_T"
    )
    hdr = (
        f"{'motor':<13}{'d_r':>4}{'M_n':>7}{'n_n':>6}{'M0/Mn':>7}{'Mx/Mn':>7}{'Ix/In':>7}{'Ix/I0':>7}"
        f"{'nx/nn':>6}{'kTn':>6}{'kT0':>6}{'P_cu,n':>8}{'Pcu/Pn':>8}{'P*':>7}{'k_m':>7}  {'fit':<8}{'k_t1':>7}{'k_t2':>10}"
        f"{'k_f1':>8}{'k_f1':>9}"
    )
    print(hdr)
    print(
        f"{'':<13}{'':>4}{'Nm':>7}{'rpm':>6}{'':>7}{'':>7}{'':>7}{'':>7}{'':>6}{'':>6}{'':>6}{'W':>8}{'%':>8}{'W':>7}"
        f"{'':>7}  {'':<8}{'':>7}{'':>10}{'Ws/rad':>8}{'W/rpm':>9}"
    )
    for m in withR:
        print(
            f"{m['name']:<13}{m['d_r']:>4.1f}{fmt(m['M_n_Nm'], '.3g', 7)}{fmt(m['n_n_rpm'], '.0f', 6)}"
            f"{fmt(m['M0_Mn'], '.3f', 7)}{fmt(m['Mmax_Mn'], '.3f', 7)}{fmt(m['Imax_In'], '.3f', 7)}"
            f"{fmt(m['Imax_I0'], '.3f', 7)}{fmt(m['nmax_nn'], '.3f', 6)}{fmt(m['kTn'], '.3f', 6)}"
            f"{fmt(m['kT0'], '.3f', 6)}{fmt(m['P_cu_n'], '.1f', 8)}"
            f"{fmt(None if m['Pcu_Pn'] is None else 100 * m['Pcu_Pn'], '.2f', 8)}"
            f"{fmt(m['P_star'], '.1f', 7)}{fmt(m['k_m'], '.3f', 7)}  {m['kt_kind'] or '-':<8}"
            f"{fmt(m['k_t1'], '.4f', 7)}{fmt(m['k_t2'], '.3e', 10)}{fmt(m['k_f1'], '.4f', 8)}"
            f"{fmt(None if m['k_f1'] is None else m['k_f1'] * RAD_S_PER_RPM, '.2e', 9)}"
        )

    print(
        "\nB. Motors without R (ratios only; k_t by the exact 2-point solution through (I_n,M_n),(I_max,M_max))"
    )
    print(
        f"{'motor':<13}{'family':<24}{'M_n':>7}{'Mx/Mn':>7}{'Ix/In':>7}{'nx/nn':>7}{'(Mn/In)/kT':>11}"
        f"{'k_t1':>8}{'k_t2':>11}{'k_t2*Ix/k_t1':>13}"
    )
    for m in noR:
        curv = m["k_t2"] * m["I_max_A"] / m["k_t1"] if m["k_t1"] else None
        print(
            f"{m['name']:<13}{m['family']:<24}{fmt(m['M_n_Nm'], '.3g', 7)}{fmt(m['Mmax_Mn'], '.3f', 7)}"
            f"{fmt(m['Imax_In'], '.3f', 7)}{fmt(m['nmax_nn'], '.3f', 7)}"
            f"{fmt(m['M_n_Nm'] / m['I_n_A'] / m['k_T_NmA'], '.3f', 11)}"
            f"{fmt(m['k_t1'], '.4f', 8)}{fmt(m['k_t2'], '.3e', 11)}{fmt(curv, '.3f', 13)}"
        )

    print("\nC. Medians and ranges")
    groups = {
        "TECO (9)": [m for m in motors if m["family"].startswith("teco")],
        "WITTENSTEIN (6)": [m for m in motors if m["family"].startswith("wittenstein")],
        "Siemens (1)": [m for m in motors if m["family"].startswith("siemens")],
        "Yaskawa (30)": [m for m in motors if m["family"].startswith("yaskawa")],
        "all with R": withR,
    }
    keys = [
        ("M0_Mn", "M_0/M_n"),
        ("Mmax_Mn", "M_max/M_n"),
        ("Imax_In", "I_max/I_n"),
        ("Mmax_M0", "M_max/M_0"),
        ("Imax_I0", "I_max/I_0"),
        ("nmax_nn", "n_max/n_n"),
        ("kTn", "(M_n/I_n)/k_T"),
        ("kT0", "(M_0/I_0)/k_T"),
        ("Pcu_Pn", "P_cu,n/P_n"),
        ("k_t2rel", "k_t2 I_max/k_t1"),
        ("P_cu_n", "P_cu,n [W]"),
        ("P_star", "P* [W]"),
        ("k_f1", "k_f1 [W s/rad]"),
    ]
    for m in motors:
        m["k_t2rel"] = m["k_t2"] * m["I_max_A"] / m["k_t1"] if m["k_t1"] else None
    for g, ms in groups.items():
        print(f"  {g}")
        for k, label in keys:
            v = [m[k] for m in ms if m[k] is not None]
            if v:
                print(f"    {label:<16}{stats(v)}")

    print(
        "\nD. Power laws y = a x^b (log-log least squares); scatter = 10^(RMS log10 residual),"
        " max = worst motor (factor)"
    )
    rated = [m for m in withR if m["P_cu_n"] is not None]
    stall = [m for m in withR if m["P_star"] is not None]
    teco = [m for m in rated if m["family"].startswith("teco")]
    fits = [
        ("P_cu,n [W] vs M_n [N m]", "TECO+Siemens", rated, "M_n_Nm", "P_cu_n"),
        ("P_cu,n [W] vs M_n [N m]", "TECO only", teco, "M_n_Nm", "P_cu_n"),
        ("k_m [N m/sqrt W] vs M_n [N m]", "TECO+Siemens", rated, "M_n_Nm", "k_m"),
        ("k_m [N m/sqrt W] vs M_n [N m]", "TECO only", teco, "M_n_Nm", "k_m"),
        ("P* [W] vs M_0 [N m]", "premo+Siemens", stall, "M_0_Nm", "P_star"),
        ("k_m [N m/sqrt W] vs M_0 [N m]", "premo+Siemens", stall, "M_0_Nm", "k_m"),
        ("R [ohm] * (k_T [N m/A])^-2 vs M_n", "TECO only", teco, "M_n_Nm", "R_kT2"),
        ("mass [kg] vs M_n [N m]", "TECO+Siemens", rated, "M_n_Nm", "mass_kg"),
        ("J_m [kg cm^2] vs M_n [N m]", "TECO+Siemens", rated, "M_n_Nm", "J_m_kgcm2"),
    ]
    for m in motors:
        m["R_kT2"] = m["R_ohm"] / m["k_T_NmA"] ** 2 if m["R_ohm"] is not None else None
    for label, subset, ms, xk, yk in fits:
        f = power_law([m[xk] for m in ms], [m[yk] for m in ms])
        print(
            f"  {label:<36}{subset:<15} n={f['n']:<3} a={f['a']:<9.4g} b={f['b']:<7.3f} "
            f"scatter x{f['sigma_factor']:.3f}  max x{f['max_factor']:.3f}"
        )
    same_frame = [
        (a["name"], b["name"], a["P_cu_n"], b["P_cu_n"])
        for a in teco
        for b in teco
        if a["family"] < b["family"] and abs(a["M_n_Nm"] - b["M_n_Nm"]) < 1e-9
    ]
    print("  TECO pairs with equal M_n in different windings (P_cu,n should coincide):")
    for a, b, pa, pb in same_frame:
        print(f"    {a} {pa:.1f} W  vs  {b} {pb:.1f} W")

    print(
        "\nE. Footnote 5, k_f1 = d_r R (I_0^2 - I_n^2)/omega_n (only motors with R, stall and rated points)"
    )
    for m in withR:
        if m["k_f1"] is None:
            continue
        print(
            f"  {m['name']}: datasheet currents  k_f1 = {m['k_f1']:.4f} W s/rad = {m['k_f1'] * RAD_S_PER_RPM:.3e} W/rpm"
            f"  (P_Fe at n_n = {m['k_f1'] * m['w_n']:.1f} W = {100 * m['k_f1'] * m['w_n'] / m['P_star']:.0f} % of P*)"
        )
        print(
            f"  {m['name']}: I = g^-1(M), 3pt fit  k_f1 = {m['k_f1_g']:.4f} W s/rad = {m['k_f1_g'] * RAD_S_PER_RPM:.3e} W/rpm"
        )
    print(
        "  Not computable elsewhere: TECO and Yaskawa have no stall point, premo no rated point,"
        " Yaskawa no R."
    )

    print("\nF. Checks")
    sm = {r["quantity"]: float(r["value"]) for r in raw_rows("siemens_1FT7044-AK7_single.csv")}
    s = next(m for m in motors if m["family"].startswith("siemens"))
    i4, m4 = sm["Max inverter current"], sm["Max torque at Imax,inv"]
    print(
        f"  Siemens 4th point (I={i4} A, M={m4} N m): 3pt-LSQ fit gives M = "
        f"{s['k_t1'] * i4 + s['k_t2'] * i4**2:.2f} N m; residuals of the 3 points: "
        + ", ".join(
            f"{s['k_t1'] * i + s['k_t2'] * i * i - t:+.3f}"
            for i, t in (
                (s["I_0_A"], s["M_0_Nm"]),
                (s["I_n_A"], s["M_n_Nm"]),
                (s["I_max_A"], s["M_max_Nm"]),
            )
        )
    )
    k1_4, k2_4 = kt_fit(
        [
            (s["I_0_A"], s["M_0_Nm"]),
            (s["I_n_A"], s["M_n_Nm"]),
            (s["I_max_A"], s["M_max_Nm"]),
            (i4, m4),
        ]
    )
    print(f"  Siemens 4pt-LSQ: k_t1 = {k1_4:.4f} N m/A, k_t2 = {k2_4:.3e} N m/A^2")
    print(
        f"  Siemens k_T (sheet) = {s['k_T_NmA']} vs M_0/I_0 = {s['M_0_Nm'] / s['I_0_A']:.3f}, "
        f"M_n/I_n = {s['M_n_Nm'] / s['I_n_A']:.3f}, M_max/I_max = {s['M_max_Nm'] / s['I_max_A']:.3f}"
    )
    # mechanical time constant tau_m = J d_r R / k_T^2 -> implied d_r
    tm_s = sm["Mechanical time constant"] * 1e-3
    print(
        f"  tau_m -> implied d_r = tau_m k_T^2 / (J R):  Siemens {tm_s * s['k_T_NmA'] ** 2 / (s['J_m_kgcm2'] * 1e-4 * s['R_ohm']):.2f}"
        f" (per-phase R: physics says 3)"
    )
    teco_raw = {r["model"]: r for r in raw_rows("teco_JSMA-PM.csv")}
    imp = []
    for m in teco:
        r = teco_raw[m["name"]]
        imp.append(
            float(r["Tm_ms"]) * 1e-3 * m["k_T_NmA"] ** 2 / (m["J_m_kgcm2"] * 1e-4 * m["R_ohm"])
        )
    print(
        "  TECO implied d_r from tau_m: "
        + ", ".join(f"{m['name'][5:]} {v:.2f}" for m, v in zip(teco, imp, strict=True))
        + "  (neither 1.5 nor 3: TECO's tau_m follows J R/k_T^2, a DC-motor formula)"
    )
    tau_e = [
        float(teco_raw[m["name"]]["armature_L_mH"])
        / m["R_ohm"]
        / float(teco_raw[m["name"]]["Te_ms"])
        for m in teco
    ]
    print(f"  TECO (L/R)/tau_e: {stats(tau_e)}  (R and L quoted on the same basis)")
    dP = [abs(float(teco_raw[m["name"]]["rated_output_kW"]) * 1e3 / m["P_n"] - 1) for m in teco]
    print(f"  TECO rated output vs M_n omega_n: max deviation {100 * max(dP):.2f} %")
    # premo thermal resistance: Delta T = P* Rth
    wr = {"premo-" + r["stator"]: r for r in raw_rows("wittenstein_premo_motor_320V.csv")}
    dts = [
        (m["name"], m["P_star"] * float(wr[m["name"]]["Rth_K_per_W"]))
        for m in stall
        if m["name"] in wr
    ]
    print(
        "  premo stall temperature rise P* Rth [K] (d_r = 1.5, R at sheet temperature): "
        + ", ".join(f"{n[6:]} {v:.0f}" for n, v in dts)
    )
    tau_e_w = [
        float(wr[m["name"]]["L_terminal_mH"]) / m["R_ohm"] / float(wr[m["name"]]["tau_e_ms"])
        for m in stall
        if m["name"] in wr
    ]
    print(f"  premo (L/R)/tau_e: {stats(tau_e_w)}")
    print(
        f"  premo k_t vs M_0/I_0: {stats([m['M_0_Nm'] / m['I_0_A'] / m['k_T_NmA'] for m in stall if m['name'] in wr])}"
    )
    # Yaskawa power rate M_n^2/J [kW/s] and angular acceleration M_n/J [rad/s^2]
    ydev_p, ydev_a = [], []
    for fname, key in (
        ("yaskawa_sigma7_SGM7A_15A-70A_200V.csv", "model"),
        ("yaskawa_sigma7_SGM7J_200V.csv", "model"),
        ("yaskawa_sigma2_SGMAH.csv", "model"),
        ("yaskawa_sigma2_SGMSH_200V.csv", "model"),
    ):
        for r in raw_rows(fname):
            m = next(x for x in motors if x["name"] == r[key])
            j = m["J_m_kgcm2"] * 1e-4
            ydev_p.append(m["M_n_Nm"] ** 2 / j / 1e3 / float(r["rated_power_rate_kW_s"]) - 1)
            ydev_a.append(m["M_n_Nm"] / j / float(r["rated_ang_accel_rad_s2"]) - 1)
    print(
        f"  Yaskawa M_n^2/J vs rated power rate: max |dev| {100 * max(map(abs, ydev_p)):.2f} %;"
        f" M_n/J vs rated angular acceleration: max |dev| {100 * max(map(abs, ydev_a)):.2f} %"
    )
    # SGMSH: R implied by the inertia time constant (not a datasheet value)
    print("  SGMSH R implied by the inertia time constant (estimate, not a datasheet value):")
    for r in raw_rows("yaskawa_sigma2_SGMSH_200V.csv"):
        m = next(x for x in motors if x["name"] == r["model"])
        base = (
            float(r["inertia_time_const_ms"]) * 1e-3 * m["k_T_NmA"] ** 2 / (m["J_m_kgcm2"] * 1e-4)
        )
        print(
            f"    {m['name']}: R_LL = tau_m k_T^2/(1.5 J) = {base / 1.5:.3f} ohm (physical formula);"
            f" R = tau_m k_T^2/J = {base:.3f} ohm (DC formula, as TECO); "
            f"P_cu,n with d_r=1.5 R_LL: {base * m['I_n_A'] ** 2:.1f} W"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
