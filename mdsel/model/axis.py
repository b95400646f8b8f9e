"""The servo axis (Sec. 2, Eq. 1, 13-14, 22-27): motor torque, electric power, energy.

Arrays broadcast: catalog quantities with shape (n_pairs, 1) against time samples (n_t,).
"""

from __future__ import annotations

import numpy as np

from mdsel.model.inverter import inverter_loss
from mdsel.model.motor import copper_loss, current_from_torque, iron_loss


def motor_torque(beta, J_m, J_r, d_m, omega_l, omega_l_dot, L_hat):
    """Eq. 1 / Eq. 22: M = β[(J_m + J_r) ω̇_l + d_m ω_l] + L/(β η̂_r) [N·m].

    ``L_hat`` = L/η̂_r at the reducer output (``mdsel.model.reducer.reflected_load``).
    """
    return beta * ((J_m + J_r) * omega_l_dot + d_m * omega_l) + L_hat / beta  # Eq. 22


def electric_power(M, omega_m, I, R, d_r, k_f1, k_f2, k_i0, k_i1, k_i2):
    """Eq. 13-14 / Eq. 24: total electric power drawn by the axis [W].

    P = M ω_m + (d_r R + k_i2) I² + k_f1 |ω_m| + k_f2 ω_m² + k_i0 + k_i1 |I|.
    Eq. 24 prints d_r (R + k_i2) I²; Eq. 12-14 give d_r R I² + k_i2 I², which we follow
    (the inverter loss of Eq. 12 does not depend on how the motor resistance is specified).
    """
    return (
        M * omega_m  # mechanical power P_m
        + copper_loss(I, R, d_r)  # Eq. 9
        + iron_loss(omega_m, k_f1, k_f2)  # Eq. 10
        + inverter_loss(I, k_i0, k_i1, k_i2)  # Eq. 12
    )  # Eq. 13-14


def axis_power_terms(beta, motor, reducer_L_hat, omega_l, omega_l_dot, J_r):
    """Per-sample torque, current and the loss terms of Eq. 13 for pairs of (motor, reducer).

    ``motor`` is a mapping of arrays (shape (n, 1)): J_m, d_m, k_t1, k_t2, R, d_r, k_f1,
    k_f2, k_i0, k_i1, k_i2. Returns a dict of (n, n_t) arrays: M, omega_m, I, P_mech, P_cu,
    P_fe, P_inv, P_el.
    """
    M = motor_torque(beta, motor["J_m"], J_r, motor["d_m"], omega_l, omega_l_dot, reducer_L_hat)
    omega_m = beta * omega_l  # ω_m = β ω_l
    I = current_from_torque(M, motor["k_t1"], motor["k_t2"])  # Eq. 8 / Eq. 23
    P_mech = M * omega_m
    P_cu = copper_loss(I, motor["R"], motor["d_r"])  # Eq. 9
    P_fe = iron_loss(omega_m, motor["k_f1"], motor["k_f2"])  # Eq. 10
    P_inv = inverter_loss(I, motor["k_i0"], motor["k_i1"], motor["k_i2"])  # Eq. 12
    return {
        "M": M,
        "omega_m": omega_m,
        "I": I,
        "P_mech": P_mech,
        "P_cu": P_cu,
        "P_fe": P_fe,
        "P_inv": P_inv,
        "P_el": P_mech + P_cu + P_fe + P_inv,  # Eq. 24
    }


def cycle_energy(P_el, w, regeneration="net"):
    """Eq. 27: E = ∫ P_el dt over the cycle [J] with trapezoidal weights ``w``.

    ``regeneration``: ``"net"`` counts regenerated (negative) power as returned to the bus
    (the paper's Eq. 27); ``"none"`` dissipates it in a braking resistor, E = ∫ max(P_el, 0).
    Returns (E, E_braking) where E_braking = ∫ max(−P_el, 0) dt is what the bus must dump
    (``"none"``) or takes back (``"net"``).
    """
    P_el = np.asarray(P_el, dtype=float)
    braking = np.maximum(-P_el, 0.0) @ w
    if regeneration == "net":
        return P_el @ w, braking  # Eq. 27
    if regeneration == "none":
        return np.maximum(P_el, 0.0) @ w, braking
    raise ValueError(f"unknown regeneration mode {regeneration!r}")


__all__ = ["axis_power_terms", "cycle_energy", "electric_power", "motor_torque"]
