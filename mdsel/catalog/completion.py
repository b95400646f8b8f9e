"""Completion rules: fill the motor quantities a catalog does not publish.

The paper's catalogs (Tables 4-7) lack, per motor, several quantities the model needs
(R, stall and peak points, n_max, mass). Each rule below is named; every value it fills
carries a typed record (:class:`~mdsel.catalog.estimate.Estimate`: law, inputs, stated
error, extrapolation) and the provenance ``estimated:<rule>(<what>)`` rendered from it;
values computed by the paper's
equations from others carry ``derived:Eq.N``. How well each rule reproduces the values
that are known is in ``docs/validation.md`` (and tested in ``tests/catalog``).

Rules (named in a family's sidecar ``completion:`` list):

``laws``             the stored datasheet laws of :mod:`mdsel.catalog.laws` (fitted once by
                     tools/fit_laws.py over the shipped real sheets, in the family's cooling
                     class where one is stored; cross-maker errors in docs/validation.md)
                     for every needed value not given: torque law by Eq. 7 from the given
                     points; n_max by ``nmax_voltage`` (families with a supply voltage) or
                     ``nmax_ratio``; k_f1 by ``kf1_J`` (k_f2 = 0, footnote 5). Without R: R
                     and the stall point from the P* law ``pstar_M0`` and Eq. 16-17
                     (:func:`stall_from_pstar_law`), within the stall torques the law was
                     fitted on; beyond them the motor constant law ``km_M0`` read as
                     P* = (M_0/k_m)² in the same solve (the first law, flagged extrapolated,
                     where neither range holds the solved M_0). With R (TECO): P* from
                     Eq. 16 at the rated point. With the stall point but no R (Siemens
                     1FK2/1FT2): R from ``km_M0`` at M_0 by Eq. 17, k_f1 by footnote 5
                     (:func:`_R_from_stall`). Then M_max by ``peak_M0`` (from the stall
                     torque, capped at the vertex of Eq. 6) and mass by ``mass_J``. Used by
                     ELAU SH self-cooled (Table 6), TECO and Yaskawa.
``br_8lsa``          Table 7 gives M_n, J_m, n_n: k_t1 by ``kt_voltage`` (k_t1 ω_n ∝ V_DC),
                     k_t2 by ``kt2_sat``, then ``laws``.
``elau_forced``      Table 5 motors are the forced-ventilated versions of Table 6 motors
                     (same names, same inertia): winding data (k_t1, k_t2, R, k_f1, M_max,
                     n_max) are taken from the completed self-cooled family; the thermal
                     limit follows from the forced rated point, P* = d_r R I_n² + k_f1 ω_n
                     (Eq. 16 at the rated point), and M_0 from Eq. 17/6.
``phase_u3``         Table 4 gives k_T: linear law (k_t1 = k_T, k_t2 = 0); I_n = M_n/k_T.
                     R from the motor constant k_m = k_T/√(d_r R), taken from the power law
                     k_m(mass) of the completed ELAU forced family (forced cooling: no real
                     forced-cooled sheet with R exists here, so this rule still rests on a
                     completed family, not on datasheets). Both windings of a frame get the
                     same k_m. k_f1 = c·m with c the ELAU SH median of k_f1/m (Steinmetz);
                     k_f2 = 0 (Sec. 4.1). P* from Eq. 16 at the rated point, I_0 from Eq. 17;
                     M_max and n_max by the laws ``peak_M0`` and ``nmax_ratio``.

After the rules, :func:`derive` applies the paper's equations to whatever is missing:
Eq. 6/8 between torques and currents, Eq. 7 for k_t1/k_t2, Eq. 17 for P*, Eq. 18 or
footnote 5 for k_f1/k_f2.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np

from mdsel.catalog import laws
from mdsel.catalog.estimate import Estimate
from mdsel.catalog.io import Catalog, load_catalog
from mdsel.catalog.shipped import shipped_path
from mdsel.exceptions import CatalogError
from mdsel.model.motor import (
    VERTEX_RTOL,
    current_from_torque,
    fit_iron_loss,
    fit_torque_current,
    iron_loss,
    limit_torque,
    p_star,
    torque_from_current,
    torque_vertex,
)

# what the model needs of every motor (after completion)
NEEDED = (
    "M_n_Nm",
    "omega_n_rad_s",
    "J_m_kgm2",
    "k_t1",
    "k_t2",
    "R_ohm",
    "d_r",
    "k_f1",
    "k_f2",
    "P_star_W",
    "M_0_Nm",
    "I_0_A",
    "I_n_A",
    "M_max_Nm",
    "I_max_A",
    "omega_max_rad_s",
    "d_m",
    "mass_kg",
)

# the loss data (Eq. 10-18): needed by an energy objective and by ``thermal: losses``, not
# by a torque-only sizing (objective rms_torque or rated_torque, ``thermal: rms_torque``)
LOSS_DATA = ("R_ohm", "k_f1", "k_f2", "P_star_W")
NO_LOSS_DATA = "not given (no loss data)"

RULES: dict[str, Callable[[Catalog], None]] = {}


def rule(name: str):
    def deco(fn):
        RULES[name] = fn
        return fn

    return deco


def _power_law(x, y):
    """Least-squares y = c1 x^c2 in log-log space; returns (c1, c2)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = (x > 0) & (y > 0) & np.isfinite(x) & np.isfinite(y)
    c2, logc1 = np.polyfit(np.log(x[ok]), np.log(y[ok]), 1)
    return float(np.exp(logc1)), float(c2)


def _sibling(cat: Catalog, stem: str) -> Catalog:
    """A completed reference family shipped next to ``cat``'s file."""
    return complete_motors(load_catalog(_reference_path(cat, stem)), draw=cat.draw)


def _reference_path(cat: Catalog, stem: str) -> Path:
    """A reference family by name: next to ``cat``'s file, else the shipped one."""
    if cat.path is not None and (cat.path.parent / f"{stem}.csv").exists():
        return cat.path.parent / f"{stem}.csv"
    path = shipped_path(stem)
    if path is None:
        raise CatalogError(f"completion needs the reference family {stem}.csv", str(cat.path))
    return path


def _v_dc(cat: Catalog) -> float:
    v = cat.meta.get("supply_voltage_V")
    return float(np.sqrt(2.0) * v) if v else float("nan")  # AC mains -> DC bus


def _torque_law(cat: Catalog) -> None:
    """Eq. 7 where currents are known at two or more points (k_t2 <= 0, Eq. 6 is concave:
    a convex fit becomes the straight line refitted over the same points,
    :func:`mdsel.model.motor.fit_torque_current`). Everything derived afterwards from
    k_t1, k_t2 (the model's I_n, the stall point by Eq. 16-17, the cap of M_max at the
    vertex) follows this law."""
    d = cat.data
    if cat.has("k_t1").all():
        return
    nan = np.nan * d["M_n_Nm"]
    I = np.stack([d.get(c, nan) for c in ("I_0_A", "I_n_A", "I_max_A")], -1)
    M = np.stack([d.get(c, nan) for c in ("M_0_Nm", "M_n_Nm", "M_max_Nm")], -1)
    k1, k2 = fit_torque_current(I, M)  # Eq. 7 under k_t2 <= 0
    cat.set("k_t1", k1, "derived:Eq.7")
    cat.set("k_t2", k2, "derived:Eq.7")


def _law(cat: Catalog, name: str) -> laws.StoredLaw:
    """Law ``name`` in the class of ``cat`` (its cooling), else the pooled fit."""
    return laws.law(name, cat.meta.get("cooling"))


def _fill(cat: Catalog, column: str, name: str, x, rows=None, cap=None) -> None:
    """Fill ``column`` by law ``name`` at regressors ``x`` (where empty, or ``rows``), each
    value with its typed record; ``cap``: an upper bound applied to the law's value."""
    f = _law(cat, name)
    filled = ~cat.has(column).to_numpy() if rows is None else np.asarray(rows, bool)
    cat.set(column, f(x), f.estimates(x, cooling=cat.meta.get("cooling")), rows=filled)
    if cap is not None:  # after an uncertainty draw too: a drawn peak stays below the cap
        v = cat.data[column].to_numpy(float)
        cat.data.loc[filled, column] = np.fmin(v, cap)[filled]


def _speed(cat: Catalog) -> None:
    """n_max from the voltage law where the family has a supply voltage, else the ratio law."""
    d = cat.data
    V = _v_dc(cat)
    if np.isfinite(V) and "k_t1" in d:
        _fill(
            cat,
            "omega_max_rad_s",
            "nmax_voltage",
            np.stack([d["omega_n_rad_s"], V / d["k_t1"]], -1),
        )
    _fill(cat, "omega_max_rad_s", "nmax_ratio", d["omega_n_rad_s"])


def _peak_and_mass(cat: Catalog) -> None:
    """M_max from the stall torque (law ``peak_M0``, capped at the vertex of Eq. 6: no current
    gives more); mass from the rotor inertia (law ``mass_J``); where not given."""
    d = cat.data
    top = None
    if "k_t1" in d and "k_t2" in d:
        top = torque_vertex(d["k_t1"].to_numpy(float), d["k_t2"].to_numpy(float))
    if "M_0_Nm" in d:
        _fill(cat, "M_max_Nm", "peak_M0", d["M_0_Nm"].to_numpy(float), cap=top)
    _fill(cat, "mass_kg", "mass_J", d["J_m_kgm2"])


def _speed_and_peak(cat: Catalog) -> None:
    """n_max, M_max, mass by the laws (where not given)."""
    _speed(cat)
    _peak_and_mass(cat)


def _bisect(h, lo, hi, n=100):
    """Root of h, decreasing on [lo, hi] row by row (NaN where h(hi) >= 0: no root)."""
    lo, hi = np.array(lo, float), np.array(hi, float)
    ok = h(hi) < 0
    for _ in range(n):
        mid = np.sqrt(lo * hi)
        pos = h(mid) > 0
        lo, hi = np.where(pos, mid, lo), np.where(pos, hi, mid)
    return np.where(ok, np.sqrt(lo * hi), np.nan)


def stall_from_pstar_law(M_n, k_t1, k_t2, P_Fe_n, d_r, p_star_of_M0):
    """R and stall current of motors with a rated point and iron loss but no R (Eq. 16-17).

    Unknowns I_0 and R: Eq. 17 at stall with P* from a law ``p_star_of_M0`` (``pstar_M0``,
    or ``km_M0`` read as P* = (M_0/k_m)²), d_r R I_0² = P*(g(I_0)), and Eq. 16 at the
    rated point, d_r R (I_0² − I_n²) = P_Fe(ω_n) (footnote 5 with the given or estimated
    k_f1). Eliminating R, h(I_0) = P_Fe I_0²/(I_0² − I_n²) − P*(g(I_0)) decreases from +∞
    at I_n, so its root is unique where it exists; NaN where it does not (the law's P* never
    exceeds the iron loss at ω_n before the vertex of Eq. 6). Returns (I_0, R).
    """
    M_n, k_t1, k_t2, P_Fe_n, d_r = (np.asarray(v, float) for v in (M_n, k_t1, k_t2, P_Fe_n, d_r))
    I_n = current_from_torque(M_n, k_t1, k_t2)
    with np.errstate(divide="ignore"):
        I_top = np.where(k_t2 < 0, -k_t1 / (2 * np.minimum(k_t2, -1e-300)), 20 * I_n)
    I_top = np.minimum(I_top, 20 * I_n)

    def h(I_0):
        M_0 = torque_from_current(I_0, k_t1, k_t2)
        return P_Fe_n * I_0**2 / (I_0**2 - I_n**2) - p_star_of_M0(M_0)

    I_0 = _bisect(h, I_n * (1 + 1e-9), I_top)
    R = p_star_of_M0(torque_from_current(I_0, k_t1, k_t2)) / (d_r * I_0**2)  # Eq. 17
    return I_0, R


def _pstar_laws(cat: Catalog) -> list[tuple[laws.StoredLaw, Callable]]:
    """The stall-loss laws as P*(M_0), in order of preference: ``pstar_M0``, then the motor
    constant ``km_M0`` (P* = d_r R I_0² = (k_t1 I_0/k_m)² ≈ (M_0/k_m(M_0))²)."""
    p, km = _law(cat, "pstar_M0"), _law(cat, "km_M0")
    return [(p, p), (km, lambda M_0: (M_0 / km(M_0)) ** 2)]


def _stall_by_laws(cat: Catalog, no_R, P_Fe, I_n) -> list:
    """R and P* of the motors without R nor stall point, by the first law of
    :func:`_pstar_laws` whose M_0 range holds the solved stall torque; the law's P* is set
    first, R follows it by Eq. 16. Where neither range holds it (or the solve has no root),
    R from the motor constant ``km_M0`` at M_n (M_0 ≥ M_n: a lower k_m, a higher R), P*
    then by Eq. 16. Returns the (rows, law, regressor) groups it filled."""
    d = cat.data
    cooling = cat.meta.get("cooling")
    left, out = no_R.copy(), []
    for law, p_of in _pstar_laws(cat):
        I_0, _ = stall_from_pstar_law(d["M_n_Nm"], d["k_t1"], d["k_t2"], P_Fe, d["d_r"], p_of)
        M_0 = np.asarray(torque_from_current(I_0, d["k_t1"], d["k_t2"]), float)
        rows = left & np.isfinite(M_0) & (law.beyond(np.nan_to_num(M_0, nan=1.0)) <= 1.0)
        left &= ~rows
        if not rows.any():
            continue
        cat.set("P_star_W", p_of(M_0), law.estimates(M_0, cooling=cooling), rows=rows)
        R = (d["P_star_W"] - P_Fe) / (d["d_r"] * I_n**2)  # Eq. 16 at the rated point
        cat.set("R_ohm", R, law.estimates(M_0, "R by Eq. 16", cooling), rows=rows)
        out.append((rows, law, M_0))
    if left.any():
        km, M_n = _law(cat, "km_M0"), d["M_n_Nm"].to_numpy(float)
        R_km = (d["k_t1"] / km(M_n)) ** 2 / d["d_r"]  # k_m = k_t1/√(d_r R), at M_0 = M_n
        est = km.estimates(M_n, cooling=cooling)
        cat.set("R_ohm", R_km, [replace(e, note=_join(e.note, "at M_n")) for e in est], rows=left)
        out.append((left, km, M_n))
    return out


def _join(*parts: str) -> str:
    return "; ".join(p for p in parts if p)


def _R_from_stall(cat: Catalog) -> np.ndarray:
    """R of the motors whose sheet gives the stall point but no R (Siemens 1FK2/1FT2): the
    motor constant law ``km_M0`` at the sheet's M_0 gives the stall loss P* = (M_0/k_m)²,
    and Eq. 17 gives R = P*/(d_r I_0²) with I_0 = g⁻¹(M_0) (Eq. 8, the current the model's
    copper loss goes with). k_f1 is left to :func:`derive` (footnote 5 through the sheet's
    stall and rated points), not to the ``kf1_J`` law: the sheet fixes both points of the
    limit curve. Returns the rows filled."""
    d = cat.data
    rows = (~cat.has("R_ohm") & cat.has("M_0_Nm") & ~cat.has("k_f1")).to_numpy()
    if not rows.any():
        return rows
    km, M_0 = _law(cat, "km_M0"), d["M_0_Nm"].to_numpy(float)
    I_0 = current_from_torque(M_0, d["k_t1"], d["k_t2"])  # Eq. 8
    # departure from the paper (R from the sheet): the k_m law's P* = (M_0/k_m)², docs/model.md
    R = (M_0 / km(M_0)) ** 2 / (d["d_r"] * I_0**2)  # Eq. 17 with P* = (M_0/k_m)²
    cat.set("R_ohm", R, km.estimates(M_0, "R by Eq. 17", cat.meta.get("cooling")), rows=rows)
    return rows


def _losses_by_laws(cat: Catalog) -> None:
    """k_f1 (law), then R and the stall point (P* law, else k_m law), or, where R is given,
    the stall point from Eq. 16 at the rated point; where the stall point is given and R is
    not, R from the k_m law at M_0 (:func:`_R_from_stall`)."""
    d = cat.data
    cooling = cat.meta.get("cooling")
    by_stall = _R_from_stall(cat)
    _fill(cat, "k_f1", "kf1_J", d["J_m_kgm2"], rows=~cat.has("k_f1").to_numpy() & ~by_stall)
    cat.set("k_f2", 0.0, "estimated:footnote 5 (linear iron loss, k_f2=0)")
    w_n = d["omega_n_rad_s"]
    I_n = current_from_torque(d["M_n_Nm"], d["k_t1"], d["k_t2"])  # Eq. 8
    cat.set("I_n_A", I_n, "derived:Eq.8")
    P_Fe = iron_loss(w_n, d["k_f1"], d["k_f2"])  # Eq. 10 at the rated speed
    no_R = (~cat.has("R_ohm") & ~cat.has("M_0_Nm")).to_numpy()
    no_stall = (~cat.has("M_0_Nm") & ~cat.has("I_0_A")).to_numpy()
    f = _law(cat, "kf1_J")
    # R given (TECO): the stall point from Eq. 16-17, following the k_f1 law
    groups = [(no_stall & ~no_R, f, d["J_m_kgm2"].to_numpy(float))]
    if no_R.any():
        groups += _stall_by_laws(cat, no_R, P_Fe, I_n)
    for rows, src, x in groups:
        # Eq. 16 at the rated point, then Eq. 17 and Eq. 6 (rated point on the limit curve)
        P = d["d_r"] * d["R_ohm"] * I_n**2 + P_Fe
        cat.set("P_star_W", P, src.estimates(x, "P* by Eq. 16", cooling),
                rows=rows & ~cat.has("P_star_W"))  # fmt: skip
        I_0 = np.sqrt(d["P_star_W"] / (d["d_r"] * d["R_ohm"]))  # Eq. 17
        cat.set("I_0_A", I_0, src.estimates(x, "I_0 by Eq. 17", cooling),
                rows=rows & ~cat.has("I_0_A"))  # fmt: skip
        M_0 = torque_from_current(d["I_0_A"], d["k_t1"], d["k_t2"])  # Eq. 6
        cat.set("M_0_Nm", M_0, src.estimates(x, "M_0 by Eq. 6", cooling),
                rows=rows & ~cat.has("M_0_Nm"))  # fmt: skip


@rule("laws")
def _laws(cat: Catalog) -> None:
    """The datasheet laws (mdsel/catalog/laws.py) for every needed value not given."""
    cat.set("d_r", 1.5, "estimated:line-to-line R (d_r=3/2, Sec. 2.2.2)")
    _torque_law(cat)
    _speed(cat)
    _losses_by_laws(cat)
    _peak_and_mass(cat)  # M_max from the stall torque, given or just estimated


@rule("elau_forced")
def _elau_forced(cat: Catalog) -> None:
    tag = "elau_forced"
    ref = _sibling(cat, "elau_sh_selfcooled")
    missing = [n for n in cat.names if n not in ref.data.index]
    if missing:
        raise CatalogError(f"{missing[0]} has no self-cooled twin in Table 6", str(cat.path))
    # forced and self-cooled windings taken as identical: drawn with a 1-σ factor 1.05
    same = Estimate(tag, note="same winding as Table 6", sigma_log=math.log(1.05))
    for col in ("k_t1", "k_t2", "R_ohm", "d_r", "k_f1", "k_f2", "M_max_Nm", "omega_max_rad_s"):
        cat.set(col, ref.data.loc[cat.names, col].to_numpy(), same)
    d = cat.data
    I_n = current_from_torque(d["M_n_Nm"], d["k_t1"], d["k_t2"])
    cat.set("I_n_A", I_n, "derived:Eq.8")
    # Eq. 16 at the forced rated point (k_f2 = 0 for this family)
    P = (
        d["d_r"] * d["R_ohm"] * I_n**2
        + d["k_f1"] * d["omega_n_rad_s"]
        + d["k_f2"] * d["omega_n_rad_s"] ** 2
    )
    cat.set("P_star_W", P, "derived:Eq.16")
    I_0 = np.sqrt(d["P_star_W"] / (d["d_r"] * d["R_ohm"]))  # Eq. 17
    cat.set("I_0_A", I_0, "derived:Eq.17")
    cat.set("M_0_Nm", torque_from_current(I_0, d["k_t1"], d["k_t2"]), "derived:Eq.6")
    # the forced motor keeps its peak current; a peak below the forced stall point is raised
    low = d["M_max_Nm"] < d["M_0_Nm"]
    _fill(cat, "M_max_Nm", "peak_M0", d["M_0_Nm"].to_numpy(float), rows=low)


def km_law(ref: Catalog, size: str = "M_n_Nm") -> tuple[float, float]:
    """Power law k_m(size) = c1 size^c2 of a completed family, k_m = k_t1/√(d_r R) [N·m/√W]."""
    d = ref.data
    return _power_law(d[size], d["k_t1"] / np.sqrt(d["d_r"] * d["R_ohm"]))


def iron_per_mass(ref: Catalog) -> float:
    """Median k_f1/mass [W·s/(rad·kg)] of a family with real masses (hysteresis loss ∝ iron
    volume × frequency, Steinmetz [19])."""
    d = ref.data
    return float(np.median(d["k_f1"] / d["mass_kg"]))


@rule("phase_u3")
def _phase_u3(cat: Catalog) -> None:
    tag = "phase_u3"
    d = cat.data
    # (M_n/I_n)/k_T = 0.91 ± 5 % on real sheets: drawn with a 1-σ factor 1.05
    cat.set(
        "k_t1", d["k_T_NmA"], Estimate(tag, note="linear law, k_t1=k_T", sigma_log=math.log(1.05))
    )
    cat.set("k_t2", 0.0, f"estimated:{tag}(linear law, k_t2=0)")
    cat.set("I_n_A", d["M_n_Nm"] / d["k_T_NmA"], "derived:M_n=k_T I_n")
    cat.set("d_r", 1.5, "estimated:line-to-line R (d_r=3/2, Sec. 2.2.2)")
    ref = _sibling(cat, "elau_sh_forced")
    c1, c2 = km_law(ref, "mass_kg")  # mass: the same for both windings of a frame
    k_m = c1 * d["mass_kg"] ** c2
    # k_m scatters ×1.16 across makes and R goes with k_m⁻²: a 1-σ factor 1.35 on R; the
    # iron loss per mass has no sheet to validate it: 1.5
    km_mass = Estimate(tag, note="k_m-mass law of ELAU SH forced", sigma_log=math.log(1.35))
    cat.set("R_ohm", (d["k_t1"] / k_m) ** 2 / d["d_r"], km_mass)
    kf1 = Estimate(tag, note="k_f1/mass of ELAU SH", sigma_log=math.log(1.5))
    cat.set("k_f1", iron_per_mass(ref) * d["mass_kg"], kf1)
    cat.set("k_f2", 0.0, "paper:Sec. 4.1 (k_f2 = 0)")
    w_n = d["omega_n_rad_s"]
    P = d["d_r"] * d["R_ohm"] * d["I_n_A"] ** 2 + d["k_f1"] * w_n  # Eq. 16 at the rated point
    cat.set("P_star_W", P, "derived:Eq.16")
    cat.set("I_0_A", np.sqrt(d["P_star_W"] / (d["d_r"] * d["R_ohm"])), "derived:Eq.17")
    cat.set("M_0_Nm", d["k_t1"] * d["I_0_A"], "derived:Eq.6")
    _speed_and_peak(cat)


@rule("br_8lsa")
def _br_8lsa(cat: Catalog) -> None:
    """Table 7 gives M_n, J_m, n_n: the torque law from the voltage laws, the rest as ``laws``."""
    d = cat.data
    _fill(cat, "k_t1", "kt_voltage", _v_dc(cat) / d["omega_n_rad_s"])
    I_n_lin = d["M_n_Nm"] / d["k_t1"]
    f = _law(cat, "kt2_sat")
    x = d["k_t1"] / I_n_lin
    cat.set("k_t2", -f(x), f.estimates(x, cooling=cat.meta.get("cooling")))
    cat.set("k_f2", 0.0, "paper:Sec. 4.2")
    _laws(cat)


def derive(cat: Catalog) -> None:
    """Apply the paper's equations to fill what the rules and the file left empty."""
    d = cat.data
    dc = cat.meta.get("motor_type", "PMSM") in ("DC", "BLDC")
    cat.set(
        "d_r",
        1.0 if dc else 1.5,
        "estimated:d_r=1 (DC)" if dc else "estimated:d_r=3/2 (Sec. 2.2.2)",
    )
    cat.set("d_m", 0.0, "paper:Sec. 4.1 (d_m = 0)")
    if "k_T_NmA" in d:
        cat.set("I_n_A", d["M_n_Nm"] / d["k_T_NmA"], "derived:M_n=k_T I_n")
    _torque_law(cat)  # Eq. 7 where currents are known at two or more points
    for I_col, M_col in (("I_0_A", "M_0_Nm"), ("I_n_A", "M_n_Nm"), ("I_max_A", "M_max_Nm")):
        if M_col in d:
            cat.set(I_col, current_from_torque(d[M_col], d["k_t1"], d["k_t2"]), "derived:Eq.8")
        if I_col in d:
            cat.set(M_col, torque_from_current(d[I_col], d["k_t1"], d["k_t2"]), "derived:Eq.6")
    # Eq. 17 and Eq. 18 with the law's currents g⁻¹(M) (Eq. 8) at the stall and rated
    # torques, not the sheet's: the model's copper loss goes with g⁻¹(M)², so its limit
    # curve then passes through the sheet's (0, M_0) and (ω_n, M_n) even where a fitted law
    # misses the sheet's currents (1FT7044-AK7: g(I_n) = 2.18 N m for M_n = 2 N m, 9 % above)
    if "R_ohm" in d and "M_0_Nm" in d:
        I_0 = current_from_torque(d["M_0_Nm"], d["k_t1"], d["k_t2"])  # Eq. 8
        cat.set("P_star_W", p_star(d["R_ohm"], I_0, d["d_r"]), "derived:Eq.17")
    if "P_star_W" in d and "R_ohm" in d:
        I_n = current_from_torque(d["M_n_Nm"], d["k_t1"], d["k_t2"])  # Eq. 8
        I_pts = np.stack([I_n, d.get("I_2_A", _I2(cat))], -1)
        w_pts = np.stack([d["omega_n_rad_s"], d.get("omega_2_rad_s", np.nan * d["M_n_Nm"])], -1)
        need = ~cat.has("k_f1") & ~cat.has("k_f2")
        two = np.isfinite(I_pts).all(-1) & need.to_numpy()
        k1, k2 = fit_iron_loss(d["P_star_W"], d["R_ohm"], d["d_r"], I_pts, w_pts)  # Eq. 18
        cat.set("k_f1", k1, "derived:Eq.18", rows=two)
        cat.set("k_f2", k2, "derived:Eq.18", rows=two)
        cat.set("k_f2", 0.0, "derived:footnote 5 (k_f2=0)")
        k1, _ = fit_iron_loss(
            d["P_star_W"], d["R_ohm"], d["d_r"], I_pts[:, :1], w_pts[:, :1], quadratic=False
        )
        cat.set("k_f1", k1, "derived:footnote 5")


def _I2(cat: Catalog):
    d = cat.data
    if "M_2_Nm" not in d:
        return np.nan * d["M_n_Nm"]
    return current_from_torque(d["M_2_Nm"], d["k_t1"], d["k_t2"])  # I_2 = g⁻¹(M_2), Sec. 2.3


def allow_no_losses(cat: Catalog) -> None:
    """Torque-only sizing: rows without loss data keep R, k_f1, k_f2, P* as NaN (energies
    are then not computed). Without a published stall point M_0 = M_n: the continuous curve
    does not rise with speed (Eq. 19 with k_f1, k_f2 ≥ 0), so M_n is a lower bound of it up
    to the rated speed (conservative; docs/model.md)."""
    d = cat.data
    for col in LOSS_DATA:
        cat.set(col, np.nan, NO_LOSS_DATA)  # creates the column where the file has none
        cat.prov.loc[cat.data[col].isna(), col] = NO_LOSS_DATA
    no_loss = ~np.isfinite(d[list(LOSS_DATA)].to_numpy(float)).all(axis=1)
    stall = ~cat.has("M_0_Nm").to_numpy() & ~cat.has("I_0_A").to_numpy() & no_loss
    cat.set("M_0_Nm", d["M_n_Nm"], "estimated:M_0=M_n (no loss data, conservative)", rows=stall)
    I_0 = current_from_torque(d["M_0_Nm"], d["k_t1"], d["k_t2"])  # Eq. 8 at M_0 = M_n
    cat.set("I_0_A", I_0, "estimated:I_0=I_n (no loss data, conservative)", rows=stall)


def _row(cat: Catalog, i: int) -> str:
    """``line N (name)`` of row ``i`` (the file's line, as in mdsel.catalog.io), else the name."""
    lines, name = cat.lines, str(cat.data.index[i])  # one name: Catalog.names copies them all
    return f"line {lines[i]} ({name})" if lines is not None else name


def _check_vertex(cat: Catalog, where: str) -> None:
    """No given torque beyond the vertex of the quadratic law (Eq. 6-8): its current is NaN
    (no current gives that torque), which would otherwise read as "not given"."""
    d = cat.data
    if "k_t1" not in d or "k_t2" not in d:
        return
    with np.errstate(invalid="ignore", divide="ignore"):
        vertex = torque_vertex(d["k_t1"].to_numpy(float), d["k_t2"].to_numpy(float))
    for col in ("M_max_Nm", "M_0_Nm", "M_n_Nm"):
        if col not in d:
            continue
        v = d[col].to_numpy(float)
        bad = np.flatnonzero(v > vertex * (1 + VERTEX_RTOL))
        if bad.size:
            i = int(bad[0])
            raise CatalogError(
                f"{_row(cat, i)}: {col} {v[i]:g} N m lies beyond the vertex of the quadratic "
                f"torque-current law, {vertex[i]:.4g} N m for k_t1 = {d['k_t1'].iloc[i]:g}, "
                f"k_t2 = {d['k_t2'].iloc[i]:g} (Eq. 6-8): no current gives it",
                where,
            )


def _check_stall(cat: Catalog, where: str) -> None:
    """The stall current I_0 is not below the current the torque law gives at the rated
    torque, g⁻¹(M_n) (Eq. 8): both in the model's terms, not against the sheet's I_n, which
    a fitted law need not pass through (SGMAH-A3A: g⁻¹(M_n) = 0.4348 A by the refitted
    line of Eq. 7, I_n = 0.44 A on the sheet)."""
    d = cat.data
    rel = 1e-9
    I_n = np.asarray(current_from_torque(d["M_n_Nm"], d["k_t1"], d["k_t2"]), float)  # Eq. 8
    low = np.flatnonzero(d["I_0_A"].to_numpy(float) < I_n * (1 - rel))
    if low.size:
        i = int(low[0])
        r = d.iloc[i]
        raise CatalogError(
            f"{_row(cat, i)}: stall current I_0_A = {r['I_0_A']:.4g} A (M_0 = {r['M_0_Nm']:g} "
            f"N m) is below the rated current the torque law gives, g^-1(M_n) = {I_n[i]:.4g} A "
            f"(M_n_Nm = {r['M_n_Nm']:g} N m, Eq. 8): the rated point lies outside the "
            "continuous-service limit (Eq. 16-17)",
            where,
        )


def _check_limit_curve(cat: Catalog, where: str) -> None:
    """The rated point lies on or inside the motor's own continuous-service limit: the
    model's limit curve at the rated speed, M_lim(ω_n) (Eq. 19-20), is not below M_n."""
    d = cat.data
    rel = 1e-9
    lim = (d["P_star_W"], d["R_ohm"], d["d_r"], d["k_f1"], d["k_f2"], d["k_t1"], d["k_t2"])
    M_lim = np.asarray(limit_torque(d["omega_n_rad_s"], *lim), float)  # Eq. 19-20 at ω_n
    out = np.flatnonzero(M_lim < d["M_n_Nm"].to_numpy(float) * (1 - rel))
    if out.size:  # NaN (no loss data: a torque-only sizing) is not compared
        i = int(out[0])
        r = d.iloc[i]
        raise CatalogError(
            f"{_row(cat, i)}: M_n_Nm = {r['M_n_Nm']:g} N m lies outside the motor's own "
            f"continuous-service limit, M_lim(omega_n) = {M_lim[i]:.4g} N m (Eq. 19-20 "
            f"with P* = {r['P_star_W']:.4g} W, R = {r['R_ohm']:.4g} ohm, k_f1 = "
            f"{r['k_f1']:.4g} W s/rad, k_f2 = {r['k_f2']:.4g} W s2/rad2): the iron loss at the "
            "rated speed leaves too little for the rated current",
            where,
        )


def _check_rows(cat: Catalog, cols: list[str], where: str) -> None:
    """Every row's completed values finite (n_max too: an infinite one would skip the speed
    check), and, for a motor with loss data, R > 0, P* > 0 and iron losses ≥ 0 up to
    ω_max (Eq. 10, 17, 18). Vectorised over the rows (linear in rows); the first failing
    row is reported, with its first failing check."""
    d = cat.data
    values = d[cols].to_numpy(float)
    bad_value = ~np.isfinite(values)
    lossy = np.isfinite(d[list(LOSS_DATA)].to_numpy(float)).all(axis=1)  # else torque-only

    def col(name: str) -> np.ndarray:
        return d[name].to_numpy(float) if name in d else np.full(len(d), np.nan)

    R, P, k1, k2, w_max = (col(c) for c in ("R_ohm", "P_star_W", "k_f1", "k_f2",
                                            "omega_max_rad_s"))  # fmt: skip
    w = w_max[:, None] * np.linspace(0.0, 1.0, 9)[None, :]
    with np.errstate(invalid="ignore", over="ignore"):
        negative_iron = (k1 < 0) | np.any(iron_loss(w, k1[:, None], k2[:, None]) < 0, axis=1)
    checks = np.column_stack(
        [bad_value.any(axis=1), lossy & (R <= 0), lossy & ~(P > 0), lossy & negative_iron]
    )
    failing = np.flatnonzero(checks.any(axis=1))
    if not failing.size:
        return
    i = int(failing[0])
    row, first = _row(cat, i), int(np.flatnonzero(checks[i])[0])
    if first == 0:
        c = cols[int(np.flatnonzero(bad_value[i])[0])]
        raise CatalogError(f"{row}: completed {c} = {d[c].iloc[i]:g} is not finite", where)
    if first == 1:
        raise CatalogError(f"{row}: completed R = {R[i]:g} ohm is not positive", where)
    if first == 2:
        raise CatalogError(f"{row}: P* = {P[i]:g} W (Eq. 17) is not positive", where)
    raise CatalogError(
        f"{row}: iron-loss coefficients k_f1 = {k1[i]:.4g} W s/rad, k_f2 = "
        f"{k2[i]:.4g} W s2/rad2 give negative losses below omega_max (Eq. 10, 18)",
        where,
    )


def check_complete(cat: Catalog, losses: bool = True) -> None:
    """Every needed quantity present and physically consistent, else CatalogError.

    ``losses=False`` (a torque-only sizing) accepts missing loss data (:data:`LOSS_DATA`).
    A torque beyond the vertex of the quadratic law is reported as such before the check for
    missing values (:func:`_check_vertex`); the stall point against the rated one
    (:func:`_check_stall`) and the rated point against the limit curve
    (:func:`_check_limit_curve`) after it.
    """
    where = str(cat.path) if cat.path else cat.family
    _check_vertex(cat, where)
    needed = NEEDED if losses else tuple(c for c in NEEDED if c not in LOSS_DATA)
    for col in needed:
        if col == "mass_kg":
            cat.set("mass_kg", 0.0, "estimated:mass not published (taken as 0)")
        if col not in cat.data or cat.data[col].isna().any():
            rows = cat.data.index if col not in cat.data else cat.data.index[cat.data[col].isna()]
            raise CatalogError(
                f"{rows[0]}: {col} is not given and no completion rule provides it", where
            )
    _check_stall(cat, where)
    _check_rows(cat, list(needed), where)
    _check_limit_curve(cat, where)


def complete_motors(cat: Catalog, losses: bool = True, draw: Callable | None = None) -> Catalog:
    """Completed copy of a motor family: named rules, then :func:`derive`, then checks.

    ``losses=False`` (a torque-only sizing) lets motors without loss data through
    (:func:`allow_no_losses`). ``draw``: an uncertainty study's draw of the estimated
    values (:class:`mdsel.study.draws.Draw`; None: nominal), passed to the reference
    families a rule completes too."""
    if cat.kind != "motor":
        raise CatalogError(f"expected a motor family, got a {cat.kind} family", str(cat.path))
    out = cat.copy()
    out.draw = draw
    where = str(cat.path) if cat.path else cat.family
    for name in cat.meta.get("completion") or []:
        if name not in RULES:
            from mdsel.keys import closest

            raise CatalogError(f"unknown completion rule {name!r}{closest(name, RULES)}", where)
        try:
            with np.errstate(all="ignore"):  # bad values surface in check_complete
                RULES[name](out)
        except KeyError as exc:  # a column the rule reads is not in the file
            raise CatalogError(
                f"completion rule {name!r} needs the column {exc.args[0]}, which is not given",
                where,
            ) from None
    try:
        with np.errstate(all="ignore"):
            derive(out)
    except KeyError as exc:
        hint = " (k_t1 and k_t2 go together: give both, or neither)" if "k_t" in str(exc) else ""
        raise CatalogError(
            f"{exc.args[0]} is needed to complete the family (Eq. 6-19) and is not given{hint}",
            where,
        ) from None
    if not losses:
        allow_no_losses(out)
    check_complete(out, losses)
    out.draw = None  # the draw belongs to this completion only
    return out


def complete_reducers(cat: Catalog) -> Catalog:
    """Reducers: inverse efficiency defaults to the direct one; mass 0 where not published."""
    out = cat.copy()
    out.set("eta_inv", out.data["eta_dir"], "estimated:eta_inv=eta_dir")
    out.set("mass_kg", 0.0, "estimated:mass not published (taken as 0)")
    return out


def complete_inverters(cat: Catalog) -> Catalog:
    out = cat.copy()
    out.set("mass_kg", 0.0, "estimated:mass not published (taken as 0)")
    return out


__all__ = [
    "LOSS_DATA",
    "NEEDED",
    "NO_LOSS_DATA",
    "RULES",
    "allow_no_losses",
    "check_complete",
    "complete_inverters",
    "complete_motors",
    "complete_reducers",
    "derive",
]
