"""PMSM model (Sec. 2.2-2.3): torque-current law, losses, continuous-service limit.

Pure functions of numpy arrays that broadcast over catalog rows and time samples.
Speeds in rad/s, torques in N·m, currents in A (effective), powers in W.
"""

from __future__ import annotations

import numpy as np

# a torque within this fraction above the vertex of Eq. 6 is taken as the vertex (rounding:
# −k_t1²/(4 k_t2) evaluated in floating point can land a few ulp beyond it); the catalog
# check of torques beyond the vertex uses the same tolerance
VERTEX_RTOL = 1e-9


def torque_from_current(I, k_t1, k_t2):
    """Eq. 6: M = g_q(I) = k_t1 I + k_t2 I² [N·m] for a current magnitude I [A]."""
    I = np.asarray(I, dtype=float)
    return k_t1 * I + k_t2 * I * I


def torque_vertex(k_t1, k_t2):
    """Largest torque the quadratic law can give (vertex of Eq. 6) [N·m]; inf if k_t2 = 0."""
    k_t1, k_t2 = np.broadcast_arrays(np.asarray(k_t1, float), np.asarray(k_t2, float))
    with np.errstate(divide="ignore"):
        return np.where(k_t2 < 0, -(k_t1**2) / (4 * np.where(k_t2 < 0, k_t2, -1.0)), np.inf)


def current_from_torque(M, k_t1, k_t2):
    """Eq. 8: I = g_q⁻¹(|M|) [A]; NaN beyond the vertex of the parabola (no current gives M).

    Eq. 8, (−k_t1 + √(k_t1² + 4 k_t2 |M|)) / (2 k_t2), is evaluated in its rationalised form
    2|M| / (k_t1 + √(k_t1² + 4 k_t2 |M|)), which is the same root, stays accurate for small
    k_t2 and reduces to |M|/k_t1 for the linear law (k_t2 = 0).

    At the vertex the radicand k_t1² (1 − |M|/M_vertex) is 0 and rounding can make it
    slightly negative: a radicand down to −VERTEX_RTOL·k_t1² (a torque up to VERTEX_RTOL
    beyond the vertex) gives the vertex current −k_t1/(2 k_t2); below that, NaN.
    """
    a = np.abs(np.asarray(M, dtype=float))
    k_t1, k_t2 = np.asarray(k_t1, dtype=float), np.asarray(k_t2, dtype=float)
    shape = np.broadcast_shapes(a.shape, k_t1.shape, k_t2.shape)
    # one buffer, updated in place (stage 1 calls this on points x samples): the same
    # operations in the same order as k_t1² + 4 k_t2 |M| and 2|M| / (k_t1 + √·)
    radicand = 4 * k_t2 * a
    if not isinstance(radicand, np.ndarray) or radicand.shape != shape:
        radicand = np.array(np.broadcast_to(radicand, shape), dtype=float)  # scalars too
    radicand += k_t1**2
    with np.errstate(invalid="ignore"):
        beyond = radicand < -VERTEX_RTOL * k_t1**2  # past the vertex by more than rounding
        root = np.sqrt(np.maximum(radicand, 0.0, out=radicand), out=radicand)
        if np.any(beyond):
            root[beyond] = np.nan
        root += k_t1
        current = np.divide(2 * a, root, out=root)  # Eq. 8
    return current[()] if shape == () else current


def fit_torque_current(I, M, concave: bool = True):
    """Eq. 7: least-squares k_t1, k_t2 through (I_j, M_j) with M(0) = 0.

    ``I`` and ``M`` have shape (..., n_points); NaN points are ignored. Returns arrays
    (k_t1, k_t2) of shape (...). With fewer than two valid points k_t2 = 0 and k_t1 is the
    ratio of the single point.

    ``concave`` (default): the model's law is concave, k_t2 ≤ 0 (Sec. 2.2.1, saturation).
    Where the unconstrained fit comes out convex (k_t2 > 0, e.g. rounded sheet values), the
    least squares under k_t2 ≤ 0 lies on k_t2 = 0: the straight line refitted over the same
    points, k_t1 = Σ I M / Σ I² (departure: the paper does not meet a convex fit). Keeping
    the quadratic fit's k_t1 with its k_t2 dropped would fit no point and under-predict the
    torque at high current. ``concave=False``: the unconstrained Eq. 7 fit.
    """
    I = np.atleast_2d(np.asarray(I, dtype=float))
    M = np.atleast_2d(np.asarray(M, dtype=float))
    ok = np.isfinite(I) & np.isfinite(M)
    I0 = np.where(ok, I, 0.0)
    M0 = np.where(ok, M, 0.0)
    # normal equations of min Σ (k_t1 I + k_t2 I² − M)²   (Eq. 7, overdetermined)
    s2, s3, s4 = (I0**2).sum(-1), (I0**3).sum(-1), (I0**4).sum(-1)
    b1, b2 = (I0 * M0).sum(-1), (I0**2 * M0).sum(-1)
    det = s2 * s4 - s3**2
    n = ok.sum(-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        k_t1 = np.where(n >= 2, (s4 * b1 - s3 * b2) / det, b1 / s2)
        k_t2 = np.where(n >= 2, (s2 * b2 - s3 * b1) / det, 0.0)
        if concave:  # Eq. 7 with k_t2 = 0 where the quadratic term would be convex
            line = (k_t2 > 0) & (n >= 2)
            k_t1 = np.where(line, b1 / s2, k_t1)
            k_t2 = np.where(line, 0.0, k_t2)
    return np.squeeze(k_t1), np.squeeze(k_t2)


def copper_loss(I, R, d_r=1.5):
    """Eq. 9: P_Cu = d_r R I² [W]; d_r = 3/2 for a line-to-line R and effective current."""
    I = np.asarray(I, dtype=float)
    return d_r * R * I * I


def copper_energy(int_I2, R, d_r=1.5):
    """Eq. 9 over the cycle: ∫ P_Cu dt = d_r R ∫ I² dt [J], from ∫ I² dt [A²·s]."""
    return d_r * R * int_I2  # Eq. 9 integrated (d_r R does not vary over the cycle)


def iron_loss(omega_m, k_f1, k_f2):
    """Eq. 10-11: P_Hy + P_Ed = k_f1 |ω_m| + k_f2 ω_m² [W], k_f1 in W·s/rad, k_f2 in W·s²/rad²."""
    w = np.asarray(omega_m, dtype=float)
    return k_f1 * np.abs(w) + k_f2 * w * w


def iron_energy(beta, k_f1, k_f2, abs_w, ww):
    """Eq. 10-11 over the cycle with ω_m = β ω_l (β > 0): ∫ P_fe dt = k_f1 β ∫|ω_l| dt +
    k_f2 β² ∫ω_l² dt [J], from the profile's moments ``abs_w`` = ∫|ω_l| dt [rad] and
    ``ww`` = ∫ω_l² dt [rad²/s] (:class:`~mdsel.model.moments.ProfileMoments`)."""
    return k_f1 * beta * abs_w + k_f2 * beta * beta * ww  # Eq. 10-11 integrated


def p_star(R, I_0, d_r=1.5):
    """Eq. 17: P*_el,m = d_r R I_0² [W], the loss that heats the motor to its limit."""
    return d_r * R * np.asarray(I_0, dtype=float) ** 2


def fit_iron_loss(P_star, R, d_r, I_pts, omega_pts, quadratic=True):
    """Eq. 18 (or its least-squares version): k_f1, k_f2 from points on the limit curve.

    Each point (I_j, ω_j) of the continuous-service curve satisfies Eq. 16:
    P* − d_r R I_j² = k_f1 |ω_j| + k_f2 ω_j². ``I_pts``, ``omega_pts`` have shape
    (..., n); NaN points are ignored. With one point, or ``quadratic=False``, k_f2 = 0 and
    k_f1 is the least-squares slope (footnote 5 for the rated point alone).
    """
    I = np.atleast_2d(np.asarray(I_pts, dtype=float))
    w = np.abs(np.atleast_2d(np.asarray(omega_pts, dtype=float)))
    P_star = np.asarray(P_star, dtype=float)[..., None]
    R = np.asarray(R, dtype=float)[..., None]
    d_r = np.asarray(d_r, dtype=float)[..., None]
    y = P_star - d_r * R * I**2  # Eq. 16 rearranged: iron loss at each point
    ok = np.isfinite(y) & np.isfinite(w)
    y0, w0 = np.where(ok, y, 0.0), np.where(ok, w, 0.0)
    n = ok.sum(-1)
    s2, s3, s4 = (w0**2).sum(-1), (w0**3).sum(-1), (w0**4).sum(-1)
    b1, b2 = (w0 * y0).sum(-1), (w0**2 * y0).sum(-1)
    det = s2 * s4 - s3**2
    two = (n >= 2) & quadratic
    with np.errstate(divide="ignore", invalid="ignore"):
        k_f1 = np.where(two, (s4 * b1 - s3 * b2) / det, b1 / s2)  # Eq. 18
        k_f2 = np.where(two, (s2 * b2 - s3 * b1) / det, 0.0)
    return np.squeeze(k_f1), np.squeeze(k_f2)


def limit_radicand(omega_m, P_star, R, d_r, k_f1, k_f2):
    """Numerator of Eq. 19 divided by d_r R: I_lim² [A²]; negative where no current is allowed."""
    return (P_star - iron_loss(omega_m, k_f1, k_f2)) / (d_r * R)


def limit_current(omega_m, P_star, R, d_r, k_f1, k_f2):
    """Eq. 19: continuous-service current I_lim(ω_m) [A]; 0 where the radicand is negative
    (iron losses alone exceed P*: no continuous torque at that speed)."""
    rad = limit_radicand(omega_m, P_star, R, d_r, k_f1, k_f2)
    return np.sqrt(np.maximum(rad, 0.0))  # Eq. 19


def limit_torque(omega_m, P_star, R, d_r, k_f1, k_f2, k_t1, k_t2):
    """Eq. 20: M_lim(ω_m) = g(I_lim(ω_m)) [N·m], capped at the vertex of the quadratic law."""
    I_lim = limit_current(omega_m, P_star, R, d_r, k_f1, k_f2)
    if np.any(np.asarray(k_t2) < 0):
        I_vertex = np.where(np.asarray(k_t2) < 0, -k_t1 / (2 * np.minimum(k_t2, -1e-300)), np.inf)
        I_lim = np.minimum(I_lim, I_vertex)
    return torque_from_current(I_lim, k_t1, k_t2)  # Eq. 20


__all__ = [
    "VERTEX_RTOL",
    "copper_energy",
    "copper_loss",
    "current_from_torque",
    "fit_iron_loss",
    "fit_torque_current",
    "iron_energy",
    "iron_loss",
    "limit_current",
    "limit_radicand",
    "limit_torque",
    "p_star",
    "torque_from_current",
    "torque_vertex",
]
