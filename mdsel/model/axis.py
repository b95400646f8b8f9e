"""The servo axis (Sec. 2, Eq. 1, 13-14, 22-27): motor torque, electric power, energy.

Arrays broadcast: catalog quantities with shape (n_pairs, 1) against time samples (n_t,).
"""

from __future__ import annotations

import numpy as np

from mdsel.model.inverter import inverter_loss
from mdsel.model.motor import copper_loss, current_from_torque, iron_loss
from mdsel.model.ratings import idle_torque


def torque_coefficients(beta, J_m, J_r, d_m):
    """Eq. 22 written as M = a ω̇_l + c ω_l + b L̂, linear in the samples (ω̇_l, ω_l, L̂):
    returns (a, c, b) = (β (J_m + J_r), β d_m, 1/β) [kg·m², N·m·s/rad, -].

    The one form of Eq. 22: :func:`motor_torque` (every sample) and the closed forms below
    (:func:`torque_square_integral`, :func:`inertia_energy`) are built from it.
    """
    return beta * (J_m + J_r), beta * d_m, 1.0 / beta  # Eq. 22


def motor_torque(beta, J_m, J_r, d_m, omega_l, omega_l_dot, L_hat):
    """Eq. 1 / Eq. 22: M = β[(J_m + J_r) ω̇_l + d_m ω_l] + L/(β η̂_r) [N·m].

    ``L_hat`` = L/η̂_r at the reducer output (``mdsel.model.reducer.reflected_load``).
    """
    a, c, b = torque_coefficients(beta, J_m, J_r, d_m)
    return a * omega_l_dot + c * omega_l + b * L_hat  # Eq. 22


def torque_square_integral(a, c, b, mo, dL, wL, LL):
    """∫ M² dt of pairs [N²·m²·s] from the profile's moments, M = a ω̇ + c ω + b L̂ (Eq. 22):
    the quadratic form [a c b] S [a c b]ᵀ with S = ∫ (ω̇, ω, L̂)ᵀ (ω̇, ω, L̂) dt.

    ``(a, c, b)`` from :func:`torque_coefficients`; ``mo`` a
    :class:`~mdsel.model.moments.ProfileMoments` (``dd``, ``dw``, ``ww``); ``dL``, ``wL``,
    ``LL`` the moments of each pair's L̂ (:class:`~mdsel.model.moments.ReflectedLoad`).
    Exact algebra, but it cancels where the terms nearly balance: the caller checks the
    conditioning (:func:`torque_square_scale`).
    """
    return (
        a * a * mo.dd
        + c * c * mo.ww
        + b * b * LL
        + 2 * a * c * mo.dw
        + 2 * a * b * dL
        + 2 * c * b * wL
    )  # Eq. 22 squared and integrated (Eq. 25: M_RMS² t_c)


def torque_square_scale(a, c, b, mo, LL):
    """(Σ |coef| · rms(feature))² t_c: ∫ M² dt without cancellation between the terms, the
    scale against which the rounding of :func:`torque_square_integral` is judged."""
    return (np.abs(a) * np.sqrt(mo.dd) + np.abs(c) * np.sqrt(mo.ww) + np.abs(b) * np.sqrt(LL)) ** 2


def inertia_energy(beta, a, c, mo):
    """∫ β (J ω̇_l + d_m ω_l) · β ω_l dt [J]: the part of ∫ M ω_m dt (ω_m = β ω_l) spent on the
    motor and reducer inertia and the motor's viscous drag, from Eq. 22's coefficients
    (:func:`torque_coefficients`) and the profile's moments ``mo``. The rest of ∫ M ω_m dt is
    ∫ L̂ ω_l dt (b β = 1): the load's energy and the reducer's losses."""
    return beta * (a * mo.dw + c * mo.ww)  # ∫ (a ω̇ + c ω) β ω dt


def power_terms(beta, m, J_r, omega_l, omega_l_dot, L_hat, M_idle=None) -> dict:
    """Per-sample torque, speed, current and the power terms of Eq. 13-14 / 24 of pairs.

    ``m`` maps the motor (and inverter) parameters ``J_m_kgm2, d_m, k_t1, k_t2, R_ohm, d_r,
    k_f1, k_f2, k_i0, k_i1, k_i2`` to arrays of shape (n, 1); ``beta`` and ``J_r`` [kg·m²]
    have shape (n, 1); ``omega_l`` [rad/s], ``omega_l_dot`` [rad/s²] shape (n_t,) and
    ``L_hat`` = L/η̂_r [N·m] shape (n, n_t) or (n_t,). Returns a dict of (n, n_t) arrays:
    ``M`` [N·m], ``omega_m`` [rad/s], ``I`` [A] (inf where no current gives M: beyond the
    vertex of Eq. 6), ``P_mech, P_cu, P_fe, P_inv, P_el`` [W]. ``M_idle`` (shape (n, 1),
    optional) adds the gearbox's idle torque as a drag at the motor shaft (docs/model.md).

    Eq. 24 prints d_r (R + k_i2) I²; Eq. 12-14 give d_r R I² + k_i2 I², which we follow
    (the inverter loss of Eq. 12 does not depend on how the motor resistance is specified).
    """
    M = motor_torque(beta, m["J_m_kgm2"], J_r, m["d_m"], omega_l, omega_l_dot, L_hat)  # Eq. 22
    omega_m = beta * omega_l  # ω_m = β ω_l
    if M_idle is not None:  # departure: the gearbox's idle drag (model.ratings.idle_torque)
        M = M + idle_torque(omega_m, M_idle)
    I = current_from_torque(M, m["k_t1"], m["k_t2"])  # Eq. 8 / Eq. 23; NaN beyond the vertex
    I = np.where(np.isnan(I), np.inf, I)
    P_mech = M * omega_m
    P_cu = copper_loss(I, m["R_ohm"], m["d_r"])  # Eq. 9
    P_fe = iron_loss(omega_m, m["k_f1"], m["k_f2"])  # Eq. 10
    P_inv = inverter_loss(I, m["k_i0"], m["k_i1"], m["k_i2"])  # Eq. 12
    return {
        "M": M,
        "omega_m": omega_m,
        "I": I,
        "P_mech": P_mech,
        "P_cu": P_cu,
        "P_fe": P_fe,
        "P_inv": P_inv,
        "P_el": P_mech + P_cu + P_fe + P_inv,  # Eq. 13-14, 24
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


def summed_power(times, powers, t_c: float, n: int = 20000):
    """Axes' electric powers on one DC bus: each axis's P_el (Eq. 13-14) at its sample
    ``times`` over one common period ``t_c`` [s], resampled linearly on ``n`` equally
    spaced instants and summed instant by instant. Returns (t [s], Σ P_el [W])."""
    t = np.linspace(0.0, t_c, n)
    total = np.zeros(n)
    for t_a, P_a in zip(times, powers, strict=True):
        total += np.interp(t, t_a, P_a)
    return t, total


def shared_bus_energy(times, powers, t_c: float, n: int = 20000) -> dict:
    """Energy of axes sharing one DC bus [J]: their electric powers summed instant by
    instant, then Eq. 27 with what the sum regenerates dumped (a braking resistor on the bus).

    ``times`` and ``powers`` are per axis: sample times over one common period ``t_c`` [s]
    and P_el at them [W] (Eq. 13-14). Each is resampled linearly on ``n`` equally spaced
    instants. Returns ``energy_J`` = ∫ max(Σ P_el, 0) dt, ``braking_J`` = ∫ max(−Σ P_el, 0)
    dt, ``peak_power_W`` = max Σ P_el and ``peak_regenerated_W`` = max(0, −min Σ P_el).
    """
    _, total = summed_power(times, powers, t_c, n)
    w = np.full(n, t_c / (n - 1))  # trapezoidal weights on the uniform grid
    w[0] = w[-1] = w[0] / 2
    energy, braking = cycle_energy(total, w, "none")  # Eq. 27, regeneration clipped
    return {
        "energy_J": float(energy),
        "braking_J": float(braking),
        "peak_power_W": float(total.max()),
        "peak_regenerated_W": float(max(0.0, -total.min())),
    }


__all__ = [
    "cycle_energy",
    "inertia_energy",
    "motor_torque",
    "power_terms",
    "shared_bus_energy",
    "summed_power",
    "torque_coefficients",
    "torque_square_integral",
    "torque_square_scale",
]
