"""Exact evaluation of motor-reducer pairs on one axis profile (Eq. 22-27), vectorised.

Pairs are processed in chunks so that memory stays bounded: each chunk holds
``chunk_pairs × n_samples`` values per intermediate array.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from mdsel.load.profile import Profile
from mdsel.model.axis import cycle_energy, motor_torque
from mdsel.model.inverter import inverter_loss
from mdsel.model.motor import (
    copper_loss,
    current_from_torque,
    iron_loss,
    limit_radicand,
    limit_torque,
    torque_vertex,
)
from mdsel.model.reducer import reflected_load

REGENERATION = ("net", "none", "shared_bus")
THERMAL = ("rms_torque", "losses")

# constraint name -> (value column, limit column, unit)
CONSTRAINTS = {
    "inverter": ("I_peak_A", "I_inv_max_A", "A"),
    "thermal": ("M_rms_Nm", "M_lim_Nm", "N m"),
    "thermal_losses": ("P_loss_mean_W", "P_star_W", "W"),
    "peak_torque": ("M_peak_Nm", "M_max_Nm", "N m"),
    "torque_current": ("M_peak_Nm", "M_vertex_Nm", "N m"),
    "speed": ("omega_m_peak_rad_s", "omega_m_max_rad_s", "rad/s"),
    # the continuous-service curve (Eq. 19-20) is known up to the rated speed: the
    # equivalent point must lie inside it, ω_m,RMS ≤ ω_m,n (β ≤ β_lim, Sec. 4.1, Fig. 8)
    "rms_speed": ("omega_m_rms_rad_s", "omega_n_rad_s", "rad/s"),
    "reducer_speed": ("omega_m_peak_rad_s", "omega_in_max_rad_s", "rad/s"),
    "reducer_peak_torque": ("L_peak_Nm", "M_out_max_Nm", "N m"),
    "reducer_cont_torque": ("L_rms_Nm", "M_out_cont_Nm", "N m"),
}


@dataclass(frozen=True)
class EvalSettings:
    """How pairs are judged: regeneration mode of Eq. 27 and the thermal criterion."""

    regeneration: str = "net"  # net | none | shared_bus (per axis, shared_bus counts as net)
    thermal: str = "rms_torque"  # rms_torque (Eq. 26) | losses (mean motor losses <= P*)
    chunk_values: int = 4_000_000  # pairs x samples per chunk


def _col(frame: pd.DataFrame, name: str, idx, default=np.nan):
    if name not in frame:
        return np.full(len(idx), default)
    return frame[name].to_numpy(dtype=float)[idx]


MOTOR_KEYS = (
    "J_m_kgm2",
    "d_m",
    "k_t1",
    "k_t2",
    "R_ohm",
    "d_r",
    "k_f1",
    "k_f2",
    "k_i0",
    "k_i1",
    "k_i2",
    "P_star_W",
    "M_max_eff_Nm",
    "omega_max_rad_s",
    "I_inv_max_A",
    "M_n_Nm",
    "omega_n_rad_s",
    "mass_kg",
    "m_inv_kg",
)
REDUCER_KEYS = (
    "beta",
    "J_r_kgm2",
    "eta_dir",
    "eta_inv",
    "mass_kg",
    "omega_in_max_rad_s",
    "M_out_max_Nm",
    "M_out_cont_Nm",
)


def evaluate_pairs(
    profile: Profile,
    motors: pd.DataFrame,
    reducers: pd.DataFrame,
    im: np.ndarray,
    ir: np.ndarray,
    settings: EvalSettings = EvalSettings(),
    keep_power: bool = False,
) -> pd.DataFrame:
    """Score pairs (motors.iloc[im], reducers.iloc[ir]) exactly on ``profile``.

    Returns one row per pair with RMS/peak quantities, limits, energy terms [J], the margin
    of each constraint (limit − value, in the constraint's unit; NaN where the catalog
    gives no such limit) and ``feasible``. With ``keep_power`` the per-sample electric
    power of each pair is returned in ``out.attrs["P_el"]`` (for the shared-bus energy).
    """
    im = np.asarray(im, dtype=int)
    ir = np.asarray(ir, dtype=int)
    m = {k: _col(motors, k, im) for k in MOTOR_KEYS}
    r = {k: _col(reducers, k, ir) for k in REDUCER_KEYS}
    cols = score(profile, m, r, settings, keep_power)
    P_el = cols.pop("P_el_samples", None)
    res = pd.DataFrame(
        {"motor": motors.index.to_numpy()[im], "reducer": reducers.index.to_numpy()[ir], **cols}
    )
    if keep_power:
        res.attrs["P_el"] = P_el
    return res


def score(
    profile: Profile, m: dict, r: dict, settings: EvalSettings = EvalSettings(), keep_power=False
) -> dict:
    """The exact model on arrays: ``m`` (MOTOR_KEYS) and ``r`` (REDUCER_KEYS), each of shape
    (n,). Returns a dict of (n,) arrays (the columns of :func:`evaluate_pairs`)."""
    n = np.asarray(r["beta"]).size
    m = {k: _vector(m.get(k, np.nan), n) for k in MOTOR_KEYS}
    r = {k: _vector(r.get(k, np.nan), n) for k in REDUCER_KEYS}
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        return _score(profile, m, r, n, settings, keep_power)


def _vector(v, n: int) -> np.ndarray:
    a = np.asarray(v, dtype=float)
    return a if a.shape == (n,) else np.broadcast_to(a, (n,))


def _reflected(profile: Profile, eta_dir: float, eta_inv: float):
    """L/η̂ (Eq. 2) and ∫ (L/η̂ − L) ω_l dt for one efficiency pair, cached on the profile."""
    cache = profile.__dict__.setdefault("_reflected", {})
    key = (float(eta_dir), float(eta_inv))
    if key not in cache:
        L_hat = reflected_load(profile.L, profile.omega_l, *key)
        cache[key] = (L_hat, float(L_hat @ (profile.omega_l * profile.w)) - profile.E_m)
    return cache[key]


def _score(profile, m, r, n, settings, keep_power) -> dict:
    t_c = profile.t_c
    w = profile.w
    mode = "net" if settings.regeneration == "shared_bus" else settings.regeneration

    # per reducer: L/η̂ (Eq. 2) only depends on the reducer's efficiencies
    if n == 1:
        uniq, inv_eff = [(r["eta_dir"][0], r["eta_inv"][0])], np.zeros(1, dtype=int)
    else:
        eff = np.stack([r["eta_dir"], r["eta_inv"]], axis=1)
        uniq, inv_eff = np.unique(eff, axis=0, return_inverse=True)
        inv_eff = inv_eff.ravel()
    refl = [_reflected(profile, e_dir, e_inv) for e_dir, e_inv in uniq]
    L_hat_u = np.stack([x[0] for x in refl])
    E_red_u = np.array([x[1] for x in refl])  # ∫ (L/η̂ − L) ω_l dt

    keys = ("M_rms", "M_peak", "I_peak", "E_mech", "E_copper", "E_iron", "E_inverter", "E", "E_b")
    out = {k: np.empty(n) for k in keys}
    P_keep = np.empty((n, profile.n)) if keep_power else None
    step = max(1, settings.chunk_values // max(profile.n, 1))
    for a in range(0, n, step):
        s = slice(a, min(n, a + step))
        col = {k: v[s, None] for k, v in m.items()}
        beta = r["beta"][s, None]
        L_hat = L_hat_u[inv_eff[s]]
        M = motor_torque(
            beta,
            col["J_m_kgm2"],
            r["J_r_kgm2"][s, None],
            col["d_m"],
            profile.omega_l,
            profile.omega_l_dot,
            L_hat,
        )  # Eq. 22
        omega_m = beta * profile.omega_l
        I = current_from_torque(M, col["k_t1"], col["k_t2"])  # Eq. 23; NaN beyond the vertex
        I = np.where(np.isnan(I), np.inf, I)
        P_mech = M * omega_m
        P_cu = copper_loss(I, col["R_ohm"], col["d_r"])  # Eq. 9
        P_fe = iron_loss(omega_m, col["k_f1"], col["k_f2"])  # Eq. 10
        P_inv = inverter_loss(I, col["k_i0"], col["k_i1"], col["k_i2"])  # Eq. 12
        P_el = P_mech + P_cu + P_fe + P_inv  # Eq. 24
        out["M_rms"][s] = np.sqrt((M * M) @ w / t_c)  # Eq. 25
        out["M_peak"][s] = np.abs(M).max(axis=1)
        out["I_peak"][s] = I.max(axis=1)
        with np.errstate(invalid="ignore"):
            out["E_mech"][s] = P_mech @ w
            out["E_copper"][s] = P_cu @ w
            out["E_iron"][s] = P_fe @ w
            out["E_inverter"][s] = P_inv @ w
            out["E"][s], out["E_b"][s] = cycle_energy(P_el, w, mode)  # Eq. 27
        if keep_power:
            P_keep[s] = P_el

    res = limit_columns(profile, m, r, n)
    res.update(
        {
            "M_rms_Nm": out["M_rms"],
            "M_peak_Nm": out["M_peak"],
            "I_peak_A": out["I_peak"],
            "energy_J": out["E"],
            "E_reducer": E_red_u[inv_eff],
            "E_inertia": out["E_mech"] - (E_red_u[inv_eff] + profile.E_m),
            "E_copper": out["E_copper"],
            "E_iron": out["E_iron"],
            "E_inverter": out["E_inverter"],
            "E_braking": out["E_b"],
        }
    )
    # mean motor losses for the loss-based thermal check (copper + iron, Eq. 11)
    res["P_loss_mean_W"] = (res["E_copper"] + res["E_iron"]) / t_c
    mark_feasible(res, settings, n)
    if keep_power:
        res["P_el_samples"] = P_keep
    return res


def limit_columns(profile: Profile, m: dict, r: dict, n: int) -> dict:
    """The columns of a result that need no per-sample work: limits (Eq. 19-20, 26),
    speeds, load figures, mass (Eq. 28). Shared by :func:`score` and the fast path."""
    omega_m_rms = r["beta"] * profile.omega_l_rms
    lim_args = (omega_m_rms, m["P_star_W"], m["R_ohm"], m["d_r"], m["k_f1"], m["k_f2"])
    return {
        "M_n_Nm": m["M_n_Nm"],
        "beta": r["beta"],
        "omega_m_rms_rad_s": omega_m_rms,
        "M_lim_Nm": limit_torque(*lim_args, m["k_t1"], m["k_t2"]),  # Eq. 19-20
        "I_lim_A2": limit_radicand(*lim_args),
        "M_max_Nm": m["M_max_eff_Nm"],
        "M_vertex_Nm": torque_vertex(m["k_t1"], m["k_t2"]),
        "I_inv_max_A": m["I_inv_max_A"],
        "omega_m_peak_rad_s": r["beta"] * np.abs(profile.omega_l).max(),
        "omega_m_max_rad_s": m["omega_max_rad_s"],
        "omega_n_rad_s": m["omega_n_rad_s"],
        "omega_in_max_rad_s": r["omega_in_max_rad_s"],
        "L_peak_Nm": np.full(n, np.abs(profile.L).max()),
        "L_rms_Nm": np.full(n, profile.L_rms),
        "M_out_max_Nm": r["M_out_max_Nm"],
        "M_out_cont_Nm": r["M_out_cont_Nm"],
        "P_star_W": m["P_star_W"],
        "E_load": np.full(n, profile.E_m),
        "mass_kg": m["mass_kg"] + np.nan_to_num(m["m_inv_kg"]) + np.nan_to_num(r["mass_kg"]),
    }


def mark_feasible(res: dict, settings: EvalSettings, n: int) -> None:
    """Add ``margin_<constraint>`` (limit − value; NaN where the catalog has no such limit)
    and ``feasible`` to a result dict, for the constraints ``settings`` selects."""
    active = dict(CONSTRAINTS)
    active.pop("thermal_losses" if settings.thermal == "rms_torque" else "thermal")
    feasible = np.ones(n, dtype=bool)
    with np.errstate(invalid="ignore"):
        for name, (val, lim, _) in active.items():
            margin = res[lim] - res[val]
            margin = np.where(np.isnan(res[lim]), np.nan, margin)  # no such limit
            res[f"margin_{name}"] = margin
            feasible &= ~(margin < 0) & ~np.isnan(res[val])
        # a non-finite result (current beyond the vertex) is never feasible
        feasible &= np.isfinite(res["energy_J"])
    res["feasible"] = feasible


def violations(row: pd.Series, thermal: str = "rms_torque") -> list[dict]:
    """The constraints one evaluated pair fails, with value, limit and margin."""
    out = []
    for name, (val, lim, unit) in CONSTRAINTS.items():
        key = f"margin_{name}"
        if key not in row or (not np.isfinite(row[lim]) and not np.isinf(row[val])):
            continue
        margin = row[key]
        if np.isnan(margin) and np.isfinite(row[val]):
            continue
        if not (margin >= 0):
            out.append(
                {
                    "constraint": name,
                    "value": _finite(row[val]),
                    "limit": _finite(row[lim]),
                    "margin": _finite(margin),
                    "unit": unit,
                }
            )
    return out


def _finite(x):
    x = float(x)
    return x if np.isfinite(x) else None


__all__ = [
    "CONSTRAINTS",
    "REGENERATION",
    "THERMAL",
    "EvalSettings",
    "evaluate_pairs",
    "limit_columns",
    "mark_feasible",
    "score",
    "violations",
]
