"""Braking and the DC link: the power an axis (or a shared bus) sends back, the energy of
each braking event, what the DC-link capacitors absorb, the braking resistor and the supply.

All of it is an addition to the paper, which stops at the energy of Eq. 27 (regenerated
power counted as returned, or burnt). It reads the electric power samples P_el(t) of
Eq. 13-14 / 24 that :func:`mdsel.model.axis.power_terms` computes (``keep_power`` of
:func:`mdsel.model.pair.score_pairs`); nothing here re-derives them. P_el is the power the
drive takes from the DC bus: P_el < 0 is braking power flowing back into the bus.

Functions of arrays; a catalog's rows broadcast (one call checks every resistor). A limit
the catalog does not give is NaN, and a check against it is *unchecked* (NaN margin),
never passed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class BrakingEvent:
    """One braking event: a contiguous interval of P_el < 0 (across the cycle's end when
    the cycle starts and ends braking, the cycle being periodic).

    Attributes
    ----------
    t_start_s, duration_s : float
        Start (in the cycle) and length of the interval [s].
    E_J : float
        Energy sent back to the bus, ∫ max(−P_el, 0) dt over the interval [J].
    P_peak_W : float
        Peak braking power max(−P_el) in it [W].
    """

    t_start_s: float
    duration_s: float
    E_J: float
    P_peak_W: float


def braking_power(P_el):
    """Power flowing back to the DC bus, max(−P_el, 0) [W] (addition; P_el of Eq. 13-14)."""
    return np.maximum(-np.asarray(P_el, dtype=float), 0.0)


def _segment_energy(t, P_b):
    """Trapezoid of a power on each segment [J]: the weights of Eq. 27's integral
    (``cycle_energy``), so the events add up to its ``E_braking``; a repeated time (a jump)
    is a segment of no energy, even where the power is infinite (no current gives the
    torque: an infeasible pair)."""
    dt = np.diff(t)
    with np.errstate(invalid="ignore"):
        return np.where(dt > 0, 0.5 * (P_b[:-1] + P_b[1:]) * dt, 0.0)


def drawn_figures(t, P_el) -> dict:
    """Peak and mean power drawn from the supply, regeneration dumped (Eq. 27 with
    ``regeneration: none``): ``P_bus_peak_W`` = max(P_el, 0), ``P_bus_mean_W`` =
    ∫ max(P_el, 0) dt / t_c [W] (addition)."""
    t = np.asarray(t, dtype=float)
    drawn = np.maximum(np.asarray(P_el, dtype=float), 0.0)
    return {
        "P_bus_peak_W": float(drawn.max()),
        "P_bus_mean_W": float(_segment_energy(t, drawn).sum() / (t[-1] - t[0])),
    }


def braking_events(t, P_el) -> list[BrakingEvent]:
    """The braking events of one periodic cycle sampled at ``t`` (t[0] = 0, t[-1] = t_c)
    with electric power ``P_el`` [W] (addition).

    An event is a maximal run of segments that carry braking power; a run that reaches
    the end of the cycle joins the one that starts it (the next cycle goes on braking).
    Their energies sum to ∫ max(−P_el, 0) dt of Eq. 27 (same trapezoidal weights).
    """
    t = np.asarray(t, dtype=float)
    P_b = braking_power(P_el)
    seg = _segment_energy(t, P_b)
    on = seg > 0.0
    if not on.any():
        return []
    # runs of consecutive braking segments: starts where on goes False -> True
    edges = np.diff(np.concatenate(([0], on.astype(int), [0])))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)  # ends exclusive
    runs = [(int(a), int(b)) for a, b in zip(starts, ends, strict=True)]
    wrap = len(runs) > 1 and runs[0][0] == 0 and runs[-1][1] == len(seg)
    events = []
    for a, b in runs[1:-1] if wrap else runs:
        events.append(
            BrakingEvent(
                float(t[a]), float(t[b] - t[a]), float(seg[a:b].sum()), float(P_b[a : b + 1].max())
            )
        )
    if wrap:  # the last run goes on into the first one of the next cycle
        (a0, b0), (a1, b1) = runs[0], runs[-1]
        events.append(
            BrakingEvent(
                float(t[a1]),
                float(t[b1] - t[a1] + t[b0] - t[a0]),
                float(seg[a1:b1].sum() + seg[a0:b0].sum()),
                float(max(P_b[a1 : b1 + 1].max(), P_b[a0 : b0 + 1].max())),
            )
        )
        events.sort(key=lambda e: e.t_start_s)
    return events


def braking_figures(t, P_el) -> dict:
    """Peak and mean braking power and the braking events of one cycle (addition).

    Returns ``P_brake_peak_W`` = max(−P_el, 0), ``P_brake_mean_W`` = ∫ max(−P_el, 0) dt /
    t_c, ``E_brake_J`` = ∫ max(−P_el, 0) dt (Eq. 27's braking energy), ``events`` (list of
    :class:`BrakingEvent`), ``E_event_max_J`` and ``t_event_max_s`` (the largest event's
    energy and the longest event's duration; 0 without braking).
    """
    t = np.asarray(t, dtype=float)
    events = braking_events(t, P_el)
    E = float(sum(e.E_J for e in events))
    t_c = float(t[-1] - t[0])
    return {
        "P_brake_peak_W": float(braking_power(P_el).max()),
        "P_brake_mean_W": E / t_c,
        "E_brake_J": E,
        "events": events,
        "E_event_max_J": max((e.E_J for e in events), default=0.0),
        "t_event_max_s": max((e.duration_s for e in events), default=0.0),
    }


def dc_link_energy(C_F, V_nom_V, V_trip_V):
    """Energy the DC-link capacitance takes while its voltage rises from the nominal to
    the trip level, E = ½ C (V_trip² − V_nom²) [J] (addition: the capacitor's energy ½ C V²;
    NaN where C or a voltage is not given: the check is then unchecked)."""
    C, V0, V1 = (np.asarray(x, dtype=float) for x in (C_F, V_nom_V, V_trip_V))
    return 0.5 * C * (V1 * V1 - V0 * V0)  # E = ½ C (V_trip² − V_nom²)


RESISTOR_CHECKS = ("P_cont_W", "P_peak_W")
"""The resistor checks that must be checked (not NaN) for a resistor to be feasible: its
own ratings. The others (R_min, V_trip²/R, the pulse energy) need the drive's or the
sheet's data; where missing they are *unchecked*, named in the report, as a gearbox
without T2B (the DC-link absorption, by contrast, is never feasible unchecked)."""


def resistor_margins(
    fig: dict,
    R_ohm,
    P_cont_W,
    P_max_W=np.nan,
    t_load_s=np.nan,
    E_max_J=np.nan,
    R_min_ohm=np.nan,
    V_trip_V=np.nan,
    required=RESISTOR_CHECKS,
) -> dict:
    """Margins (limit − value) of braking resistors against the braking figures ``fig``
    (:func:`braking_figures`); the resistor columns broadcast over catalog rows (addition).

    * ``P_cont_W``: continuous rating − mean braking power over the cycle [W];
    * ``P_peak_W``: peak rating (``P_max_W``; the continuous one where no peak is given)
      − peak braking power [W];
    * ``E_pulse_J``: the duty rating's pulse energy P_max · t_load (or the sheet's energy
      per event ``E_max_J``) − the largest event's energy [J]; NaN where neither is given;
    * ``R_min_ohm``: R − the drive's minimum resistance [Ω]; NaN where the drive gives none;
    * ``P_bus_W``: V_trip² / R − peak braking power [W]: the power the resistor burns at
      the trip voltage, the most it can take before the bus trips; NaN without V_trip.

    A NaN margin is *unchecked*; ``feasible`` is True only where every margin given is ≥ 0
    and none of ``required`` (:data:`RESISTOR_CHECKS`) is unchecked.
    """
    R, P_c, P_m = (np.asarray(x, dtype=float) for x in (R_ohm, P_cont_W, P_max_W))
    P_peak_lim = np.where(np.isfinite(P_m), P_m, P_c)
    pulse = np.where(np.isfinite(E_max_J), E_max_J, P_m * np.asarray(t_load_s, dtype=float))
    V = np.asarray(V_trip_V, dtype=float)
    out = {
        "P_cont_W": P_c - fig["P_brake_mean_W"],
        "P_peak_W": P_peak_lim - fig["P_brake_peak_W"],
        "E_pulse_J": pulse - fig["E_event_max_J"],
        "R_min_ohm": R - np.asarray(R_min_ohm, dtype=float),
        "P_bus_W": V * V / R - fig["P_brake_peak_W"],  # P = V_trip² / R at the trip voltage
    }
    ok = np.ones(np.broadcast(*out.values()).shape, dtype=bool)
    for k, v in out.items():
        ok &= (v >= 0) | (np.isnan(v) & (k not in required))
    out["feasible"] = ok
    return out


def supply_margins(P_mean_W, P_peak_W, P_n_W, P_max_W) -> dict:
    """Margins of supply (line) modules against the bus's mean and peak drawn power [W]
    (addition): ``P_n_W`` = rated − mean, ``P_max_W`` = peak rating − peak (NaN peak
    rating: unchecked); ``feasible`` where both are ≥ 0."""
    out = {
        "P_n_W": np.asarray(P_n_W, dtype=float) - P_mean_W,
        "P_max_W": np.asarray(P_max_W, dtype=float) - P_peak_W,
    }
    out["feasible"] = (out["P_n_W"] >= 0) & (out["P_max_W"] >= 0)
    return out


__all__ = [
    "RESISTOR_CHECKS",
    "BrakingEvent",
    "braking_events",
    "braking_figures",
    "braking_power",
    "dc_link_energy",
    "drawn_figures",
    "resistor_margins",
    "supply_margins",
]
