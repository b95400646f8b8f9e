"""Inverter (Sec. 2.2.2, 3.1): losses and assignment to motors."""

from __future__ import annotations

import numpy as np


def inverter_loss(I, k_i0, k_i1, k_i2):
    """Eq. 12: P_inv = k_i0 + k_i1 |I| + k_i2 I² [W] for the effective motor current I [A].

    A zero coefficient is no loss term at all, also where I = inf (no current gives the
    torque: the pair is infeasible): 0 · inf is taken as 0, not NaN.
    """
    I = np.abs(np.asarray(I, dtype=float))
    with np.errstate(invalid="ignore"):
        lin = np.where(np.equal(k_i1, 0), 0.0, k_i1 * I)
        quad = np.where(np.equal(k_i2, 0), 0.0, k_i2 * I * I)
    return k_i0 + lin + quad


def inverter_energy(t_c, int_abs_I, int_I2, k_i0, k_i1, k_i2):
    """Eq. 12 over the cycle: ∫ P_inv dt = k_i0 t_c + k_i1 ∫|I| dt + k_i2 ∫I² dt [J], from
    t_c [s], ∫|I| dt [A·s] and ∫I² dt [A²·s]. A zero coefficient is no term at all (as in
    :func:`inverter_loss`): its integral may be unknown (NaN) or infinite."""
    with np.errstate(invalid="ignore"):
        lin = np.where(np.equal(k_i1, 0), 0.0, k_i1 * int_abs_I)
        quad = np.where(np.equal(k_i2, 0), 0.0, k_i2 * int_I2)
    return k_i0 * t_c + lin + quad  # Eq. 12 integrated


def assign_inverter(I_m_max, I_inv_max):
    """Sec. 3.1: index of the smallest inverter with I_inv,max ≥ I_m,max, −1 if none.

    ``I_inv_max`` must be sorted ascending (catalog order).
    """
    I_inv_max = np.asarray(I_inv_max, dtype=float)
    idx = np.searchsorted(I_inv_max, np.asarray(I_m_max, dtype=float) * (1 - 1e-12), side="left")
    return np.where(idx < I_inv_max.size, idx, -1)


__all__ = ["assign_inverter", "inverter_energy", "inverter_loss"]
