"""Curves of one motor over speed and one pair over the cycle, for charts (Sec. 2.2-2.3).

Composed from the model's own functions (Eq. 1-2, 6-8, 19-20, 24), so that a chart shows
what the checks use. The motor's peak torque M_max is constant up to its top speed
(Eq. 26); its fall with speed on the drive's DC link, where the catalog gives k_e, L and
pole pairs, is :func:`mdsel.model.voltage.voltage_torque` (beyond the paper).
"""

from __future__ import annotations

import numpy as np

from mdsel.model.axis import power_terms
from mdsel.model.motor import limit_torque, torque_from_current
from mdsel.model.reducer import reflected_load


def inverter_torque(I_inv_max, k_t1, k_t2) -> float:
    """Largest torque the inverter's peak current allows [N·m]: Eq. 6 at I_inv,max, or the
    vertex of the quadratic law when I_inv,max lies beyond it (more current gives less
    torque there; the drive limits the current, it does not force it); inf without an
    inverter (the ideal drive, I_inv,max = inf) — then it caps nothing."""
    I_inv_max = float(I_inv_max)
    if not np.isfinite(I_inv_max):
        return float("inf")
    if k_t2 < 0:
        I_inv_max = min(I_inv_max, -k_t1 / (2.0 * k_t2))  # current at the vertex of Eq. 6
    return float(torque_from_current(I_inv_max, k_t1, k_t2))  # Eq. 6


def peak_envelope(omega_m, M_max, omega_max, I_inv_max, k_t1, k_t2) -> dict:
    """Peak-torque envelope over ``omega_m`` [rad/s] (NaN beyond the top speed).

    Returns ``M_motor`` (the motor's M_max), ``M_inverter`` (the torque the inverter's peak
    current gives, Eq. 6) and ``M_usable`` = the smaller of the two [N·m].
    """
    w = np.abs(np.asarray(omega_m, dtype=float))
    inside = w <= omega_max
    M_inv = inverter_torque(I_inv_max, k_t1, k_t2)
    M_motor = np.where(inside, M_max, np.nan)
    return {
        "M_motor": M_motor,
        "M_inverter": np.where(inside, M_inv, np.nan),
        "M_usable": np.fmin(M_motor, np.where(inside, M_inv, np.nan)),
    }


def continuous_envelope(omega_m, P_star, R, d_r, k_f1, k_f2, k_t1, k_t2):
    """Continuous-service torque M_lim(ω_m) [N·m] (Eq. 19-20)."""
    return limit_torque(np.abs(np.asarray(omega_m, float)), P_star, R, d_r, k_f1, k_f2, k_t1, k_t2)


def pair_cycle(t, omega_l, omega_l_dot, L, m: dict, r: dict) -> dict:
    """Per-sample quantities of one pair over the cycle.

    ``m``: motor and inverter parameters as in :func:`mdsel.model.axis.power_terms`
    (scalars); ``r``: ``beta``, ``J_r_kgm2``, ``eta_dir``, ``eta_inv``. Returns θ_l (load
    position integrated from ω_l) [rad], ω_l, L and the per-sample terms of ``power_terms``
    (``M`` [N·m], ``omega_m`` [rad/s], ``I`` [A], ``P_el`` [W], ...), arrays over ``t``.
    """
    t = np.asarray(t, dtype=float)
    omega_l = np.asarray(omega_l, dtype=float)
    L_hat = reflected_load(L, omega_l, r["eta_dir"], r["eta_inv"], omega_l_dot=omega_l_dot)
    terms = power_terms(r["beta"], m, r["J_r_kgm2"], omega_l, omega_l_dot, L_hat)  # Eq. 22-24
    theta = np.concatenate([[0.0], np.cumsum(np.diff(t) * (omega_l[1:] + omega_l[:-1]) / 2)])
    return {"t": t, "theta_l": theta, "omega_l": omega_l, "L": np.asarray(L, float), **terms}


__all__ = ["continuous_envelope", "inverter_torque", "pair_cycle", "peak_envelope"]
