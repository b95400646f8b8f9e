"""Gearbox ratings (beyond the paper): what a servo gearbox sheet rates and how a cycle
is compared with it.

Sheets of servo planetary gearboxes (Neugart, WITTENSTEIN, Apex ...) rate, at the output
(slow) shaft, a nominal torque T2N (continuous, at the nominal input speed n1N), a maximum
acceleration torque T2B (cyclic operation) and an emergency-stop torque; at the input
(fast) shaft a nominal or "mean thermal" input speed n1N, a maximum input speed n1max and
an idle (no-load) torque T012. The functions here are the physics of comparing a cycle with
them; the checks themselves are named in :mod:`mdsel.model.limits`. See docs/model.md,
"Gearbox ratings".

Catalog columns (SI, ``docs/catalog_format.md``): ``M_out_cont_Nm`` = T2N,
``M_out_max_Nm`` = T2B, ``M_out_em_Nm`` = emergency-stop torque, ``omega_in_n_rad_s`` = n1N,
``omega_in_max_rad_s`` = n1max, ``M_idle_Nm`` = T012 and ``omega_idle_rad_s`` the input
speed at which it is measured.
"""

from __future__ import annotations

import numpy as np

#: Ratings at the slow (output) shaft and at the fast (input) shaft of a gearbox.
OUTPUT_TORQUES = ("M_out_cont_Nm", "M_out_max_Nm", "M_out_em_Nm")
INPUT_SPEEDS = ("omega_in_n_rad_s", "omega_in_max_rad_s")
#: The rating columns whose absence makes a reducer "ratings unchecked".
RATING_COLUMNS = ("M_out_cont_Nm", "M_out_max_Nm", "omega_in_n_rad_s", "omega_in_max_rad_s")


def cubic_mean_torque(L, omega, w):
    """Speed-weighted cubic mean of the output torque [N·m]:

        T_2m = ( ∫ |ω| |L|³ dt / ∫ |ω| dt )^(1/3)

    ``L`` the output torque [N·m] and ``omega`` the output speed [rad/s] per sample (any
    common scale of the speed cancels), ``w`` the integration weights [s]. This is the mean
    torque servo-gearbox makers compare with T2N for a cyclic duty (a load-spectrum
    equivalent with exponent 3, weighted by revolutions). A cycle that never turns has no
    speed weight: its mean is then its peak |L| (conservative).
    """
    L = np.abs(np.asarray(L, dtype=float))
    a = np.abs(np.asarray(omega, dtype=float)) * np.asarray(w, dtype=float)
    turns = a.sum(axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.cbrt((L**3 * a).sum(axis=-1) / turns)
    return np.where(turns > 0, mean, L.max(axis=-1))


def mean_speed(omega, w, t_c):
    """Mean absolute speed over the whole cycle, dwells included [rad/s]: ∫ |ω| dt / t_c.

    Compared with the nominal (mean thermal) input speed n1N, which the sheets rate for
    continuous duty: the dwell of a cycle counts as standstill, as for the heat balance.
    """
    return (np.abs(np.asarray(omega, dtype=float)) @ np.asarray(w, dtype=float)) / t_c


def mounted_ratings(ratings: dict, beta, eta_dir, flipped) -> dict:
    """Ratings of a gearbox as mounted, in the frame the checks use.

    The checks compare the torque at the load side (L, the reducer's output in Eq. 1) with
    the ``M_out_*`` columns and the speed at the motor side (ω_m = β ω_l) with the
    ``omega_in_*`` columns. A gearbox mounted the other way round (``flipped`` true,
    β = 1/i < 1, Sec. 3.1 footnote 6) has its rated output (slow) shaft on the motor and its
    rated input (fast) shaft on the load, so the sheet's ratings swap sides:

    * slow-shaft torque T2 at the motor side: the motor-side torque is L/(β η̂) (Eq. 1-2),
      so L/(β η_dir) ≤ T2 ⟺ L ≤ β η_dir T2. Exact where the load takes power, conservative
      where it returns it (there the motor-side torque is L η_inv/β, smaller);
    * fast-shaft speed n1 at the load side: |ω_l| ≤ n1 ⟺ |ω_m| = β |ω_l| ≤ β n1;
    * idle torque T012 on the fast shaft, now the load side: β⁻¹ T012 at the motor side,
      measured at a motor speed of β n_idle.

    ``ratings`` maps column names to arrays (NaN where not given); columns not named above
    pass through unchanged. Returns a new dict; rows with ``flipped`` false are unchanged.
    """
    beta = np.asarray(beta, dtype=float)
    f = np.asarray(flipped, dtype=float) == 1.0
    out = dict(ratings)
    # np.where evaluates both branches: a huge rating (1e308) of a row that is not flipped
    # (β > 1) overflows in the branch it does not take — noise, silenced; a flipped row has
    # β < 1, η ≤ 1, so its converted rating is never larger than the given one
    with np.errstate(over="ignore"):
        for col in OUTPUT_TORQUES:
            if col in out:
                out[col] = np.where(f, beta * np.asarray(eta_dir, float) * out[col], out[col])
        for col in (*INPUT_SPEEDS, "omega_idle_rad_s"):
            if col in out:
                out[col] = np.where(f, beta * np.asarray(out[col], float), out[col])
    if "M_idle_Nm" in out:
        out["M_idle_Nm"] = np.where(f, np.asarray(out["M_idle_Nm"], float) / beta, out["M_idle_Nm"])
    return out


def idle_torque(omega_m, M_idle):
    """Idle (no-load) drag torque of the gearbox at the motor shaft [N·m] (optional loss).

    The sheets give T012 at one input speed only (3000 rpm, 20 °C); we apply it as a
    Coulomb drag, M_idle·sign(ω_m), at every speed: more than the sheet's value below that
    speed, less above it (docs/model.md). A gearbox without T012 adds none.
    """
    return np.nan_to_num(np.asarray(M_idle, dtype=float)) * np.sign(omega_m)


def idle_energy(beta, M_idle, abs_w):
    """∫ idle_torque(ω_m) ω_m dt [J] with ω_m = β ω_l (β > 0): M_idle β ∫|ω_l| dt, from the
    profile's ``abs_w`` = ∫|ω_l| dt [rad] (the drag :func:`idle_torque` over the cycle)."""
    return np.nan_to_num(np.asarray(M_idle, dtype=float)) * beta * abs_w


__all__ = [
    "INPUT_SPEEDS",
    "OUTPUT_TORQUES",
    "RATING_COLUMNS",
    "cubic_mean_torque",
    "idle_energy",
    "idle_torque",
    "mean_speed",
    "mounted_ratings",
]
