"""Gear reducer (Sec. 2.1): direct/inverse efficiency and the direct-drive option."""

from __future__ import annotations

import numpy as np


def by_power_direction(load_power, taken, returned):
    """Eq. 2's rule, in one place: ``taken`` where the load takes power (L ω_l ≥ 0; at
    exactly zero power the direct branch, whose torque term is then zero or the speed is),
    ``returned`` where it gives power back (L ω_l < 0)."""
    return np.where(np.asarray(load_power, dtype=float) < 0, returned, taken)


def power_sign(C, omega, omega_dot=None):
    """Sign of the power C·ω that Eq. 2 (and Eq. 4 in a chain) reads, per sample: +1 where
    it flows to the load, −1 where it comes back, 0 where it is zero.

    ``C`` the torque [N·m] (or force [N]) and ``omega`` the speed [rad/s] (or [m/s]) at the
    same node, samples in time order along the last axis; ``omega_dot`` its acceleration.

    One-sided at rest (given ``omega_dot``): a sample with ω = 0 and ω̇ ≠ 0 is the last
    instant of a move that stops there or the first of one that starts there. Its power
    C·ω is zero, but the torque it carries is the limit of the move's: the sign is taken
    from that side, where ω has the sign of −ω̇ (a move that ends: the sample before moves
    against ω̇) or of ω̇ (a move that begins: the sample after moves with it). Where ω
    passes through zero with both neighbours moving (a reversal), both one-sided limits
    are attained; the sign is left 0 (the direct efficiency, the larger |L/η̂| of the two),
    as at an isolated sample at rest. Departure from the paper's Eq. 2, which does not say
    which efficiency holds at zero power (issue 20).
    """
    C = np.asarray(C, dtype=float)
    omega = np.asarray(omega, dtype=float)
    sign = np.sign(C * omega)
    if omega_dot is None:
        return sign
    a = np.broadcast_to(np.asarray(omega_dot, dtype=float), omega.shape)
    rest = (omega == 0) & (a != 0)
    if not rest.any():
        return sign
    zero = np.zeros((*omega.shape[:-1], 1))
    before = np.concatenate([zero, omega[..., :-1]], axis=-1)  # ω at the previous sample
    after = np.concatenate([omega[..., 1:], zero], axis=-1)  # ω at the next sample
    ends, begins = before * a < 0, after * a > 0
    side = np.where(ends & ~begins, -np.sign(a), np.where(begins & ~ends, np.sign(a), 0.0))
    return np.where(rest, np.sign(C * side), sign)  # the move's side, ω → 0


def eta_hat(load_power, eta_dir, eta_inv):
    """Eq. 2: η̂_r = η_dir where the load takes power (L ω_l > 0), 1/η_inv where it returns it.

    ``load_power`` = L ω_l [W]; it does not depend on the pair.
    """
    return by_power_direction(load_power, eta_dir, 1.0 / np.asarray(eta_inv, dtype=float))


def reflected_load(L, omega_l, eta_dir, eta_inv, returned=None, omega_l_dot=None):
    """L / η̂_r [N·m] at the reducer output (Eq. 1 without the 1/β): L/η_dir or L·η_inv.

    ``returned`` (bool per sample, optional): where the load gives power back, if already
    known (it does not depend on the pair); else from the sign of L ω_l
    (:func:`power_sign`, one-sided at rest when ``omega_l_dot`` is given).
    """
    L = np.asarray(L, dtype=float)
    if returned is None:
        returned = power_sign(L, omega_l, omega_l_dot) < 0
    return np.where(returned, L * eta_inv, L / eta_dir)  # Eq. 1-2


DIRECT_DRIVE = {"beta": 1.0, "J_r_kgm2": 0.0, "eta_dir": 1.0, "eta_inv": 1.0, "mass_kg": 0.0}
"""Direct drive: β = 1, J_r = 0, η_r = 1 (Sec. 4.2)."""

__all__ = ["DIRECT_DRIVE", "by_power_direction", "eta_hat", "power_sign", "reflected_load"]
