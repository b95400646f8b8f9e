"""The voltage-limited peak torque of a PMSM on its drive's DC link (issue 20, item 1).

Beyond the paper (docs/model.md, "Departures: the voltage-limited torque envelope"): the
paper checks max|M| ≤ M_max with M_max flat up to ω_m,max (Eq. 26). Here the drive's
voltage bounds the current too, so that the torque available falls with speed:

* no field weakening, I_d = 0: the sheets of ``catalogs/`` do not state that field
  weakening is allowed, so the whole current is torque current (Eq. 6 applies to it);
* phase quantities from the sheets' line-to-line ones (star winding): R_ph = R/2,
  L_ph = L/2, back-EMF E_ph = k_e ω_m/√3 with k_e the line-to-line RMS voltage constant
  [V s/rad] (for a sinusoidal PMSM k_t = √3 k_e; the model keeps its own torque law,
  Eq. 6, and uses k_e only for the voltage);
* k_e at operating temperature (:func:`operating_voltage_constant`), not the sheets'
  20 °C value: the magnets of a motor at its rated point are hot;
* the largest phase voltage the inverter makes in the linear range of space-vector
  modulation, V_ph,max = V_DC/√6 RMS (V_DC/√3 peak);
* the steady-state phasor equation with I_d = 0, current I (RMS) in phase with E:
  |V|² = (s R_ph I + E_ph)² + (p ω_m L_ph I)² ≤ V_ph,max², s = +1 motoring (M ω ≥ 0),
  s = −1 generating (the resistive drop then works against E). Its largest root is
  I_v(ω_m); torque M_v = g(I_v) by Eq. 6 (capped at the vertex of the quadratic law) and
  capped by the usable M_max.

Not modelled: field weakening (I_d < 0), the minimum braking current a generator above
its no-load speed needs with I_d = 0 (only the upper root is checked), the drive's
voltage drop and the DC link's ripple.
"""

from __future__ import annotations

import numpy as np

from mdsel.model.motor import torque_from_current

SQRT3 = float(np.sqrt(3.0))
SQRT6 = float(np.sqrt(6.0))
B6_MEAN = 1.35
"""V_DC / V_line of a six-pulse (B6) diode rectifier's mean output, 3√2/π ≈ 1.35: the
DC link estimated from a motor's rated line voltage where the drive gives none."""


def operating_voltage_constant(k_e, M_0, I_0):
    """Back-EMF constant at operating temperature [V s/rad]: min(k_e, M_0/(√3 I_0)).

    Beyond the paper (docs/model.md, "Voltage-limited torque"): the sheets print k_e at
    20 °C but the stall point (M_0, I_0) at 100 K winding overtemperature; both torque and
    back-EMF constants go with the magnet flux (k_t = √3 k_e for a sinusoidal PMSM), which
    falls as the magnets warm. M_0/(√3 I_0) is the flux the hot stall point shows; it is
    never taken above the printed k_e. NaN M_0 or I_0 keeps k_e."""
    k_e = np.asarray(k_e, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        hot = np.asarray(M_0, dtype=float) / (SQRT3 * np.asarray(I_0, dtype=float))
    return np.where(np.isfinite(hot) & (hot > 0), np.fmin(k_e, hot), k_e)


def dc_link_from_line(V_line):
    """V_DC = 1.35 V_line [V] (B6 rectifier's mean, beyond the paper: an estimate)."""
    return B6_MEAN * np.asarray(V_line, dtype=float)


def voltage_current(omega_m, k_e, R, L, pole_pairs, V_DC, motoring=True):
    """Largest RMS phase current I_v(ω_m) [A] the DC link ``V_DC`` [V] can drive at motor
    speed ``omega_m`` [rad/s] with I_d = 0; ``k_e`` line-to-line RMS [V s/rad], ``R``
    [Ω] and ``L`` [H] line-to-line. 0 where no current is possible (E_ph ≥ V_ph,max when
    motoring); NaN where an input is NaN (unchecked). Broadcasts.

    Solves (R² + X²) I² + 2 s R E I + E² − V² = 0 for its largest root,
    I = (−s R E + √(R² V² + X² (V² − E²))) / (R² + X²), X = p |ω_m| L_ph (beyond the
    paper, docs/model.md); with L = 0 and s = +1 it is I = (V − E)/R.
    """
    w = np.abs(np.asarray(omega_m, dtype=float))
    E = np.asarray(k_e, dtype=float) * w / SQRT3  # phase back-EMF, RMS
    V = np.asarray(V_DC, dtype=float) / SQRT6  # SVM linear range, phase RMS
    R_ph = np.asarray(R, dtype=float) / 2.0
    X = np.asarray(pole_pairs, dtype=float) * w * np.asarray(L, dtype=float) / 2.0
    s = np.where(motoring, 1.0, -1.0)
    disc = R_ph * R_ph * V * V + X * X * (V * V - E * E)
    with np.errstate(invalid="ignore", divide="ignore"):
        I = (-s * R_ph * E + np.sqrt(np.maximum(disc, 0.0))) / (R_ph * R_ph + X * X)
    I = np.where(disc < 0, 0.0, np.maximum(I, 0.0))
    unknown = np.isnan(E + V + R_ph + X)
    return np.where(unknown, np.nan, I)


def voltage_torque(omega_m, k_e, R, L, pole_pairs, V_DC, k_t1, k_t2, M_max, motoring=True):
    """Voltage-limited peak torque M_v(ω_m) [N·m]: Eq. 6 at I_v(ω_m)
    (:func:`voltage_current`), at most the vertex of the quadratic law and ``M_max``;
    NaN (unchecked) where k_e, R, L, pole pairs or V_DC is unknown."""
    I = voltage_current(omega_m, k_e, R, L, pole_pairs, V_DC, motoring)
    k_t1 = np.asarray(k_t1, dtype=float)
    k_t2 = np.asarray(k_t2, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        I_vertex = np.where(k_t2 < 0, -k_t1 / (2 * np.where(k_t2 < 0, k_t2, -1.0)), np.inf)
    M = torque_from_current(np.minimum(I, I_vertex), k_t1, k_t2)  # Eq. 6 (NaN stays NaN)
    return np.where(np.isnan(I), np.nan, np.fmin(M, M_max))


def worst_sample(M, omega_m, k_e, R, L, pole_pairs, V_DC, k_t1, k_t2, M_max):
    """The sample of each pair nearest the voltage envelope: (|M|, M_v) there [N·m].

    ``M``, ``omega_m``: (n, n_t) torque and speed samples; the motor parameters (n, 1).
    The check M(t) ≤ M_v(ω_m(t)) at every sample is the worst sample's margin
    M_v − |M| (a sample is motoring where M ω_m ≥ 0). Rows with an unknown parameter
    give (NaN, NaN): unchecked.
    """
    motoring = np.asarray(M) * np.asarray(omega_m) >= 0
    Mv = voltage_torque(omega_m, k_e, R, L, pole_pairs, V_DC, k_t1, k_t2, M_max, motoring)
    a = np.abs(M)
    with np.errstate(invalid="ignore"):
        margin = np.where(np.isnan(Mv), np.inf, Mv - a)
    k = np.argmin(margin, axis=1)[:, None]
    rows = np.arange(a.shape[0])[:, None]
    value, limit = a[rows, k][:, 0], Mv[rows, k][:, 0]
    unknown = np.isnan(limit)
    return np.where(unknown, np.nan, value), limit


__all__ = [
    "B6_MEAN",
    "dc_link_from_line",
    "operating_voltage_constant",
    "voltage_current",
    "voltage_torque",
    "worst_sample",
]
