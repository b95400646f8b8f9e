"""The load profile of one axis over one cycle: what the model consumes.

Every load (motion law + mechanism, winch, CSV) ends up as a :class:`Profile`:
samples of the reducer-output speed, acceleration and load torque over one period
``t_c``. Cycle averages use trapezoidal weights, so piecewise profiles sampled at their
segment boundaries integrate exactly for piecewise-linear quantities.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from mdsel.exceptions import ProfileError

MAX_SAMPLES = 1_000_000
"""Most samples a profile may hold (a sampled load, a CSV file); ``docs/errors.md``."""
MAX_VALUE = 1e100
"""Largest magnitude of a sample: its square and its products with a pair's coefficients
must stay finite."""


@dataclass(frozen=True)
class Profile:
    """Load at the reducer output shaft over one cycle.

    Parameters
    ----------
    t : sample times, non-decreasing, ``t[0] = 0``, ``t[-1] = t_c``; an interior time may
        appear twice, holding the left and the right value of a jump [s]
    omega_l : load-shaft speed ω_l [rad/s]
    omega_l_dot : load-shaft acceleration ω̇_l [rad/s²]
    L : load torque at the reducer output, Eq. 3 (C_1 = L) [N·m]
    name : label used in reports
    source : how the profile was built (for reports)
    J_l : the load's inertia reduced to the load shaft, when the mechanism knows it
        (named mechanisms, constant chains); None otherwise (CSV torques) [kg·m²]. For
        the inertia ratio J_load/J_motor only: the torques already contain it.

    Attributes
    ----------
    w : trapezoidal quadrature weights, ∫ x dt = w @ x [s]
    omega_l_rms, L_rms : RMS load speed [rad/s] and load torque [N·m] (Eq. 25)
    load_power : L·ω_l, the power the load takes from the reducer [W] (sign used by Eq. 2)
    E_m : net mechanical energy per cycle at the load shaft, ∫ L ω_l dt [J] (Table 3)
    """

    t: np.ndarray
    omega_l: np.ndarray
    omega_l_dot: np.ndarray
    L: np.ndarray
    name: str = ""
    source: str = ""
    J_l: float | None = None
    w: np.ndarray = field(init=False, repr=False)
    # derived in __post_init__ (the profile's own properties, computed once: frozen means
    # frozen, nothing is added to the object later)
    omega_l_rms: float = field(init=False, repr=False, compare=False)
    L_rms: float = field(init=False, repr=False, compare=False)
    load_power: np.ndarray = field(init=False, repr=False, compare=False)
    E_m: float = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        t = np.asarray(self.t, dtype=float)
        arrays = {
            "t": t,
            "omega_l": np.asarray(self.omega_l, dtype=float),
            "omega_l_dot": np.asarray(self.omega_l_dot, dtype=float),
            "L": np.asarray(self.L, dtype=float),
        }
        where = f"profile {self.name!r}" if self.name else "profile"
        if t.ndim != 1 or t.size < 2:
            raise ProfileError("needs at least two time samples", where)
        if t.size > MAX_SAMPLES:
            raise ProfileError(f"{t.size:,} samples; the limit is {MAX_SAMPLES:,}", where)
        for key, a in arrays.items():
            if a.shape != t.shape:
                raise ProfileError(f"{key} has {a.size} samples, t has {t.size}", where)
            if not np.all(np.isfinite(a)):
                i = int(np.flatnonzero(~np.isfinite(a))[0])
                raise ProfileError(f"{key} is not finite at sample {i}", where)
            if np.any(np.abs(a) > MAX_VALUE):
                i = int(np.flatnonzero(np.abs(a) > MAX_VALUE)[0])
                raise ProfileError(
                    f"{key} = {a[i]:.3g} at sample {i} is beyond ±{MAX_VALUE:g}, the limit", where
                )
        dt = np.diff(t)
        # two samples at one time hold the two one-sided values of a jump (two-sided profile)
        bad = (dt < 0) | ((dt == 0) & (np.roll(dt, 1) == 0))
        bad[[0, -1]] |= dt[[0, -1]] == 0
        if np.any(bad):
            i = int(np.flatnonzero(bad)[0]) + 1
            raise ProfileError(f"time is not increasing at sample {i} (t={t[i]:g} s)", where)
        for key, a in arrays.items():
            object.__setattr__(self, key, a)
        # trapezoidal quadrature weights: integral(x) = w @ x
        w = np.zeros_like(t)
        w[:-1] += dt / 2
        w[1:] += dt / 2
        object.__setattr__(self, "w", w)
        # the derived attributes (class docstring): Eq. 25, the load power, Table 3's E_m
        object.__setattr__(self, "omega_l_rms", float(self.rms(self.omega_l)))
        object.__setattr__(self, "L_rms", float(self.rms(self.L)))
        object.__setattr__(self, "load_power", self.L * self.omega_l)
        object.__setattr__(self, "E_m", float(self.integral(self.load_power)))

    @property
    def t_c(self) -> float:
        """Cycle time t_c [s]."""
        return float(self.t[-1] - self.t[0])

    @property
    def n(self) -> int:
        return int(self.t.size)

    def integral(self, x: np.ndarray) -> np.ndarray:
        """∫_0^t_c x dt along the last axis (broadcasts over leading axes)."""
        return np.asarray(x) @ self.w

    def mean(self, x: np.ndarray) -> np.ndarray:
        return self.integral(x) / self.t_c

    def rms(self, x: np.ndarray) -> np.ndarray:
        """RMS over the cycle, Eq. 25."""
        x = np.asarray(x)
        return np.sqrt(self.mean(x * x))


__all__ = ["MAX_SAMPLES", "MAX_VALUE", "Profile"]
