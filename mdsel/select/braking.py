"""Braking and the DC link of the chosen units: per axis on its own drive and on the
machine's shared bus; the braking resistor (the drive's internal one first) and the supply
module picked from the case's catalogs. The physics is :mod:`mdsel.model.braking`; the
electric power samples are the model's (``evaluate_pairs(..., keep_power=True)``).

The drive's columns are read from the drive catalog row the pair runs on (the motor's
``inverter`` column, :func:`mdsel.pairs.candidates.attach_inverters`), so this works
whichever way the drive is chosen.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from mdsel.model.axis import summed_power
from mdsel.model.braking import (
    braking_figures,
    dc_link_energy,
    drawn_figures,
    resistor_margins,
    supply_margins,
)
from mdsel.pairs.evaluate import evaluate_pairs
from mdsel.results import Braking, BrakingResistor, DCLink, SupplyModule
from mdsel.select.problem import BrakingParts

SHARED = "shared bus"
UNCHECKED_WORDS = {
    "R_min_ohm": "R ≥ the drive's minimum (no R_brake_min_ohm)",
    "P_bus_W": "V_trip²/R ≥ the peak braking power (no V_DC_trip_V)",
}
"""The resistor checks that may be unchecked, in words (a drive's internal resistor is
matched to its chopper by the maker: R_min is not asked of it)."""


def _num(x) -> float:
    try:
        v = float(x)
    except (TypeError, ValueError):
        return math.nan
    return v


def _opt(x: float) -> float | None:
    return x if math.isfinite(x) else None


def drive_rows(parts: BrakingParts, names) -> pd.DataFrame:
    """The drive catalog rows of ``names`` (empty columns where a drive is not listed)."""
    drives = parts.drives
    if not isinstance(drives, pd.DataFrame):
        return pd.DataFrame(index=pd.Index(list(names)))
    return drives.reindex(list(names))


def _col(rows: pd.DataFrame, col: str) -> np.ndarray:
    return rows[col].to_numpy(float) if col in rows else np.full(len(rows), np.nan)


def _known_sum(v: np.ndarray) -> float:
    """Sum of the values given (a lower bound of a capacitance: conservative); NaN if none."""
    return float(np.nansum(v)) if np.isfinite(v).any() else math.nan


def _known_min(v: np.ndarray) -> float:
    return float(np.nanmin(v)) if np.isfinite(v).any() else math.nan


def _internal(fig: dict, rows: pd.DataFrame, V_trip: float):
    """The drives' internal resistors, in parallel on one bus (their powers add), and
    whether they suffice: (BrakingResistor, bool); None where no drive gives an internal
    resistor's continuous power."""
    P_c = _col(rows, "P_brake_cont_W")
    if not np.isfinite(P_c).any():
        return None
    has = np.isfinite(P_c)
    R = _col(rows, "R_brake_int_ohm")[has]
    R_par = 1.0 / np.sum(1.0 / R) if np.isfinite(R).all() else math.nan  # parallel resistors
    P_m = _col(rows, "P_brake_max_W")[has]
    E_m = _col(rows, "E_brake_max_J")[has]
    sums = (
        float(P_c[has].sum()),
        _known_sum(P_m) if np.isfinite(P_m).all() else math.nan,
        _known_sum(E_m) if np.isfinite(E_m).all() else math.nan,
    )
    m = resistor_margins(fig, R_par, sums[0], sums[1], math.nan, sums[2], math.nan, V_trip)
    names = ", ".join(str(n) for n in rows.index[has])
    return BrakingResistor(
        name=f"internal ({names})",
        internal=True,
        R_ohm=_opt(float(R_par)),
        P_cont_W=sums[0],
        P_max_W=_opt(sums[1]),
        margins={k: _opt(float(v)) for k, v in m.items() if k != "feasible"},
    ), bool(m["feasible"])


def _external(fig: dict, parts: BrakingParts, R_min: float, V_trip: float):
    """The catalog resistor of least continuous rating that passes every check; None if
    the case names no resistor catalog; (None, n) if none of its n rows suffices."""
    cat = parts.resistors
    if cat is None or not len(cat):
        return None, 0
    d = cat.data
    m = resistor_margins(
        fig,
        _col(d, "R_ohm"),
        _col(d, "P_cont_W"),
        _col(d, "P_max_W"),
        _col(d, "t_load_s"),
        _col(d, "E_max_J"),
        R_min,
        V_trip,
    )
    ok = np.flatnonzero(m["feasible"])
    if not len(ok):
        return None, len(d)
    i = int(ok[np.argmin(_col(d, "P_cont_W")[ok])])
    row = d.iloc[i]
    return BrakingResistor(
        name=str(d.index[i]),
        internal=False,
        R_ohm=_opt(_num(row.get("R_ohm"))),
        P_cont_W=_opt(_num(row.get("P_cont_W"))),
        P_max_W=_opt(_num(row.get("P_max_W"))),
        margins={k: _opt(float(np.asarray(v)[i])) for k, v in m.items() if k != "feasible"},
    ), len(d)


def _supply(parts: BrakingParts, P_mean: float, P_peak: float):
    """The supply module of least rated power that covers the mean and peak drawn power."""
    cat = parts.supply
    if cat is None or not len(cat):
        return None, None
    d = cat.data
    P_max = np.where(np.isfinite(_col(d, "P_max_W")), _col(d, "P_max_W"), _col(d, "P_n_W"))
    m = supply_margins(P_mean, P_peak, _col(d, "P_n_W"), P_max)
    ok = np.flatnonzero(m["feasible"])
    if not len(ok):
        return None, d
    i = int(ok[np.argmin(_col(d, "P_n_W")[ok])])
    return SupplyModule(
        name=str(d.index[i]),
        P_n_W=_opt(float(_col(d, "P_n_W")[i])),
        P_max_W=_opt(float(P_max[i])),
        regenerative=bool(_col(d, "regenerative")[i] == 1),
        margins={k: _opt(float(np.asarray(v)[i])) for k, v in m.items() if k != "feasible"},
    ), d.iloc[[i]]


def dc_link(bus: str, t, P, drives: list[str], parts: BrakingParts) -> DCLink:
    """Braking and the DC link of one bus with electric power ``P`` [W] at times ``t`` [s]
    (one cycle) fed by ``drives`` (names in ``parts.drives``): braking figures, DC-link
    absorption, the resistor (internal first) and the supply module."""
    fig = braking_figures(t, P)
    drawn = drawn_figures(t, P)
    P_mean, P_peak = drawn["P_bus_mean_W"], drawn["P_bus_peak_W"]
    rows = drive_rows(parts, drives)
    supply, srow = _supply(parts, P_mean, P_peak)
    on_bus = pd.concat([rows, srow]) if srow is not None else rows
    C = _known_sum(_col(on_bus, "C_DC_F"))
    V_trip = _known_min(_col(on_bus, "V_DC_trip_V"))
    V_nom = parts.V_DC_V if parts.V_DC_V is not None else _known_min(_col(rows, "V_DC_V"))
    E_dc = float(dc_link_energy(C, V_nom, V_trip))
    R_min = (
        float(np.nanmax(_col(on_bus, "R_brake_min_ohm")))
        if np.isfinite(_col(on_bus, "R_brake_min_ohm")).any()
        else math.nan
    )
    if fig["E_brake_J"] <= 0.0:
        state, needed = "no braking", False
    elif not math.isfinite(E_dc):
        state, needed = "unchecked", None
    elif fig["E_event_max_J"] <= E_dc:
        state, needed = "absorbs every event", False
    else:
        state, needed = "overflows", True
    fed_back = False
    if needed is not False and supply is not None and supply.regenerative:
        back = supply_margins(
            fig["P_brake_mean_W"], fig["P_brake_peak_W"], supply.P_n_W, supply.P_max_W
        )
        if bool(back["feasible"]):
            needed, fed_back = False, True
    resistor, words = _resistor_words(fig, rows, parts, R_min, V_trip, needed)
    return DCLink(
        bus=bus,
        drives=tuple(drives),
        P_brake_peak_W=fig["P_brake_peak_W"],
        P_brake_mean_W=fig["P_brake_mean_W"],
        E_brake_J=fig["E_brake_J"],
        braking_events=len(fig["events"]),
        E_event_max_J=fig["E_event_max_J"],
        t_event_max_s=fig["t_event_max_s"],
        P_bus_peak_W=P_peak,
        P_bus_mean_W=P_mean,
        C_DC_F=_opt(C),
        V_nom_V=_opt(_num(V_nom)),
        V_trip_V=_opt(V_trip),
        E_dc_link_J=_opt(E_dc),
        dc_link=state,
        resistor_needed=needed,
        summary=_summary(state, C, V_trip, fig, E_dc, words, supply, parts, fed_back),
        resistor=resistor,
        supply=supply,
    )


def _resistor_words(fig, rows, parts, R_min, V_trip, needed):
    """The resistor picked (internal first) and what to say of it."""
    if needed is False:
        return None, "no braking resistor needed"
    got = _internal(fig, rows, V_trip)
    if got is not None and got[1]:
        return got[0], f"the drive's internal resistor suffices ({got[0].name}){_unchecked(got[0])}"
    ext, n = _external(fig, parts, R_min, V_trip)
    if ext is not None:
        why = "the internal resistor does not suffice; " if got is not None else ""
        return ext, f"{why}braking resistor {ext.name}{_unchecked(ext)}"
    if n:
        return None, f"none of the {n} braking resistors of the catalog suffices"
    if got is not None:
        return got[0], (
            "the drive's internal resistor does not suffice, and the case names "
            "no braking resistor catalog"
        )
    return None, "the case names no braking resistor catalog (catalogs.braking_resistors)"


def _unchecked(r: BrakingResistor) -> str:
    """The resistor's checks left unchecked, in words ("" when none)."""
    miss = [
        w
        for k, w in UNCHECKED_WORDS.items()
        if r.margins.get(k) is None and not (r.internal and k == "R_min_ohm")
    ]
    return f" (unchecked: {'; '.join(miss)})" if miss else ""


def _j(x: float) -> str:
    """An energy in words: J below 1 kJ, kJ above, 3 significant digits."""
    return f"{x / 1000:.3g} kJ" if abs(x) >= 1000 else f"{x:.3g} J"


def _summary(state, C, V_trip, fig, E_dc, words, supply, parts, fed_back) -> str:
    if state == "no braking":
        head = "no braking: the bus never takes power back"
    elif state == "unchecked":
        whose = "drive and supply rows" if supply is not None else "drive rows"
        miss = (
            " and ".join(
                n for n, v in (("capacitance", C), ("trip voltage", V_trip)) if not math.isfinite(v)
            )
            or "nominal voltage"
        )
        head = (
            f"DC link unchecked: the {whose} give no {miss}; largest braking event "
            f"{_j(fig['E_event_max_J'])}"
        )
    elif state == "absorbs every event":
        head = (
            f"the DC link absorbs every braking event (largest {_j(fig['E_event_max_J'])} "
            f"of {_j(E_dc)})"
        )
    else:
        head = (
            f"the DC link overflows: largest braking event {_j(fig['E_event_max_J'])}, "
            f"it absorbs {_j(E_dc)}"
        )
    if fed_back:
        head += "; the supply feeds the braking back to the line"
    tail = ""
    if parts.supply is not None:
        tail = f"; supply {supply.name}" if supply else "; no supply module of the catalog suffices"
    return f"{head}; {words}{tail}"


def axis_dc_link(name: str, profile, candidates, pick, settings, parts) -> DCLink:
    """Braking and the DC link of the pair ``pick`` (a row with ``motor`` and ``reducer``)
    on one axis, on its own drive."""
    im = candidates.motor_index(str(pick["motor"]))
    ir = candidates.reducer_index(str(pick["reducer"]))
    r = evaluate_pairs(profile, candidates.motors, candidates.reducers, [im], [ir], settings, True)
    drive = candidates.motors["inverter"].iloc[im] if "inverter" in candidates.motors else None
    return dc_link(
        name, profile.t, r.attrs["P_el"][0], [] if drive is None else [str(drive)], parts
    )


def machine_braking(problem, assignment: list[int], units: pd.DataFrame, n: int = 20000):
    """Per axis on its own drive and on the shared bus (the axes' powers summed), for the
    units ``assignment`` (rows of ``units``); no shared bus when the cycle times differ."""
    cand = problem.candidates
    axes, times, powers, drives = [], [], [], []
    for a, u in zip(problem.axes, assignment, strict=True):
        row = units.iloc[u]
        r = evaluate_pairs(
            a.profile, cand.motors, cand.reducers, [row["im"]], [row["ir"]], problem.settings, True
        )
        drive = str(cand.motors["inverter"].iloc[row["im"]])
        axes.append(dc_link(a.name, a.profile.t, r.attrs["P_el"][0], [drive], problem.braking))
        times.append(a.profile.t)
        powers.append(r.attrs["P_el"][0])
        drives.append(drive)
    t_c = problem.axes[0].profile.t_c
    if any(abs(a.profile.t_c - t_c) > 1e-9 * t_c for a in problem.axes):
        return Braking(tuple(axes))
    t, total = summed_power(times, powers, t_c, n)
    return Braking(tuple(axes), dc_link(SHARED, t, total, drives, problem.braking))


__all__ = ["SHARED", "axis_dc_link", "dc_link", "machine_braking"]
