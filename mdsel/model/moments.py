"""The cycle integrals of one load profile that the model reuses: an explicit cache, built
once per profile and passed (issue 18: no hidden state in the frozen profile).

The pair model needs, besides the samples, a few integrals over the cycle that do not
depend on the pair (trapezoidal weights ``w`` of the profile, ∫ x dt = x @ w):

* the moments of the motion, ∫ ω̇_l² dt, ∫ ω̇_l ω_l dt, ∫ ω_l² dt, ∫ |ω_l| dt, from which
  the inertia and iron energies of every pair follow in closed form (Eq. 10, 22, 27;
  :func:`mdsel.model.axis.inertia_energy`, :func:`mdsel.model.motor.iron_energy`), and
  ∫ M² dt of a pair is a quadratic form (:func:`mdsel.model.axis.torque_square_integral`);
* the load figures (E_m, L_RMS, ω_l,RMS, peaks, the gearbox-rating means);
* per efficiency class (η_dir, η_inv), the reflected load L̂ = L/η̂ (Eq. 1-2) and its
  moments ∫ L̂ ω̇_l dt, ∫ L̂ ω_l dt, ∫ L̂² dt: it depends on the reducer only through its
  two efficiencies, so a catalog has a handful of classes (:meth:`ProfileMoments.reflected`).

:class:`ProfileMoments` computes the first two eagerly and fills the third on demand, in
its own dictionary: it is a cache object and says so. The profile is only read.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mdsel.model.ratings import cubic_mean_torque, mean_speed
from mdsel.model.reducer import power_sign, reflected_load

MAX_CLASSES = 256
"""Efficiency classes a :class:`ProfileMoments` keeps (continuous families may give a new
(η_dir, η_inv) at every evaluation)."""


@dataclass(frozen=True)
class ReflectedLoad:
    """L̂ = L/η̂ (Eq. 1-2) of one efficiency class over the samples, and its moments.

    Attributes
    ----------
    L_hat : (n_t,) array
        L/η̂_r at the reducer output [N·m].
    E_reducer : float
        ∫ (L̂ − L) ω_l dt, the reducer's loss energy over the cycle [J].
    dL, wL, LL : float
        ∫ L̂ ω̇_l dt [N·m·rad/s], ∫ L̂ ω_l dt [J], ∫ L̂² dt [N²·m²·s].
    """

    L_hat: np.ndarray
    E_reducer: float
    dL: float
    wL: float
    LL: float


class ProfileMoments:
    """The pair-independent cycle integrals of one profile (module docstring).

    Parameters
    ----------
    profile : any object with the attributes of :class:`mdsel.model.pair.ProfileLike`

    Attributes
    ----------
    profile : the profile these moments belong to (read, never written)
    t_c : cycle time [s]
    dd, dw, ww, abs_w : ∫ ω̇_l² dt [rad²/s³], ∫ ω̇_l ω_l dt [rad²/s²], ∫ ω_l² dt [rad²/s],
        ∫ |ω_l| dt [rad]
    E_m : net load energy ∫ L ω_l dt [J] (Table 3)
    omega_l_rms, L_rms : RMS load speed [rad/s] and torque [N·m] (Eq. 25)
    omega_l_peak, L_peak : max |ω_l| [rad/s], max |L| [N·m]
    L_cubic : speed-weighted cubic mean of |L| [N·m]
        (:func:`~mdsel.model.ratings.cubic_mean_torque`)
    omega_mean : ∫ |ω_l| dt / t_c [rad/s] (:func:`~mdsel.model.ratings.mean_speed`)
    returned : (n_t,) bool, where the load gives power back (Eq. 2, one-sided at ω_l = 0:
        :func:`~mdsel.model.reducer.power_sign`)
    """

    def __init__(self, profile) -> None:
        self.profile = profile
        omega, omega_dot, L, w = profile.omega_l, profile.omega_l_dot, profile.L, profile.w
        self.t_c = float(profile.t_c)
        ww, wd = omega * w, omega_dot * w
        self.dd = float(omega_dot @ wd)
        self.dw = float(omega @ wd)
        self.ww = float(omega @ ww)
        self.abs_w = float(np.abs(omega) @ w)
        self.E_m = float(profile.E_m)
        self.omega_l_rms = float(profile.omega_l_rms)
        self.L_rms = float(profile.L_rms)
        self.omega_l_peak = float(np.abs(omega).max())
        self.L_peak = float(np.abs(L).max())
        self.L_cubic = float(cubic_mean_torque(L, omega, w))
        self.omega_mean = float(mean_speed(omega, w, profile.t_c))
        self.returned = power_sign(L, omega, omega_dot) < 0  # Eq. 2, the same for every pair
        self._reflected: dict[tuple[float, float], ReflectedLoad] = {}

    def reflected(self, eta_dir: float, eta_inv: float) -> ReflectedLoad:
        """L̂ and its moments for one efficiency class, computed once per class."""
        key = (float(eta_dir), float(eta_inv))
        hit = self._reflected.get(key)
        if hit is None:
            p = self.profile
            L_hat = reflected_load(p.L, p.omega_l, *key, returned=self.returned)  # Eq. 1-2
            wL = float(L_hat @ (p.omega_l * p.w))
            hit = ReflectedLoad(
                L_hat=L_hat,
                E_reducer=wL - self.E_m,  # ∫ (L̂ − L) ω_l dt
                dL=float(L_hat @ (p.omega_l_dot * p.w)),
                wL=wL,
                LL=float((L_hat * L_hat) @ p.w),
            )
            if len(self._reflected) >= MAX_CLASSES:  # bounded: drop the oldest class
                self._reflected.pop(next(iter(self._reflected)))
            self._reflected[key] = hit
        return hit

    def classes(self, eta_dir, eta_inv):
        """The efficiency classes of n pairs: (index of each pair's class (n,), the
        classes' :class:`ReflectedLoad` (k,), the distinct (η_dir, η_inv) (k, 2))."""
        eff = np.stack([np.asarray(eta_dir, float), np.asarray(eta_inv, float)], axis=1)
        if eff.shape[0] == 1:
            uniq, cls = eff, np.zeros(1, dtype=int)
        elif np.isfinite(eff).all():
            # the same classes, in the same (lexicographic) order, as np.unique(axis=0),
            # which sorts rows as bytes: ~50x slower on a pool's million pairs
            z, cls = np.unique(eff[:, 0] + 1j * eff[:, 1], return_inverse=True)
            uniq, cls = np.column_stack([z.real, z.imag]), cls.ravel()
        else:
            uniq, cls = np.unique(eff, axis=0, return_inverse=True)
            cls = cls.ravel()
        return cls, [self.reflected(e_dir, e_inv) for e_dir, e_inv in uniq], uniq


def moments_of(profile, moments: ProfileMoments | None) -> ProfileMoments:
    """``moments`` if given (checked to be this profile's), else built now."""
    if moments is None:
        return ProfileMoments(profile)
    if moments.profile is not profile:
        raise ValueError("moments belong to another profile")
    return moments


__all__ = ["MAX_CLASSES", "ProfileMoments", "ReflectedLoad", "moments_of"]
