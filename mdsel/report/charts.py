"""Charts of one pair (torque–speed envelope with the cycle on it; the cycle over time) and
of a machine (units-vs-energy trade-off, Pareto fronts). They draw computed arrays only
(:mod:`mdsel.select.curves`, the results of stage 2 and the MILP): no physics here."""

from __future__ import annotations

import unicodedata

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from mdsel.report.glossary import header
from mdsel.report.numbers import energy_scale, fmt, fmt_energy
from mdsel.report.words import REGENERATION_WORDS
from mdsel.units import RAD_S_PER_RPM

MAX_LINE = 90
"""Characters of one line of chart text; a longer line keeps its start and its end."""


def _shorten(line: str) -> str:
    return line if len(line) <= MAX_LINE else f"{line[:60]}…{line[-(MAX_LINE - 61) :]}"


def literal(text) -> str:
    """``text`` as matplotlib shows it literally: every ``$`` escaped (no mathtext, so a
    name like ``$\\bogus$`` is text, not a formula), control characters other than the
    newline written as escapes (``\\t``, ``\\x00``: the fonts have no glyph for them),
    a line longer than :data:`MAX_LINE` shortened in its middle (``…``) so the figure
    keeps its layout; the reports' tables give names in full."""
    out = []
    for ch in "\n".join(map(_shorten, str(text).split("\n"))):
        if ch == "$":
            out.append(r"\$")
        elif ch != "\n" and unicodedata.category(ch) == "Cc":
            out.append(ch.encode("unicode_escape").decode("ascii"))
        else:
            out.append(ch)
    return "".join(out)


def _margin_pct(value: float, limit: float) -> str:
    if not (np.isfinite(value) and np.isfinite(limit)) or limit == 0:
        return "unchecked"
    return f"margin {fmt((limit - value) / limit * 100)} %"


def _rpm_axis(ax) -> None:
    to_rpm, to_rad_s = (lambda w: w / RAD_S_PER_RPM), (lambda n: n * RAD_S_PER_RPM)
    top = ax.secondary_xaxis("top", functions=(to_rpm, to_rad_s))
    top.set_xlabel("motor speed [rpm]", fontsize=8)


def torque_speed_chart(curves, path=None, title: str | None = None):
    """M_max(ω) (motor and inverter), M_lim(ω), the cycle's (|ω_m|, |M|) trajectory, the RMS
    and the peak point with their margins.
    Parameters
    ----------
    curves : PairCurves
        The arrays of one pair (:func:`mdsel.select.curves.pair_curves`).
    path : str or Path, optional
        Also save the figure there as PNG.
    title : str, optional
        Title above the chart.

    Returns
    -------
    matplotlib.figure.Figure
    """
    s = curves.summary
    w = curves.omega_grid_rad_s
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    cyc = curves.cycle
    ax.plot(np.abs(cyc["omega_m"]), np.abs(cyc["M"]), color="0.55", lw=0.8,
            label="cycle: (|ω_m(t)|, |M(t)|)")  # fmt: skip
    ax.plot(w, curves.M_motor_Nm, color="firebrick", lw=2, label="M_max(ω): motor peak torque")
    tops = [np.nanmax(curves.M_motor_Nm)]
    if np.nanmax(curves.M_inverter_Nm) < 1.5 * np.nanmax(curves.M_motor_Nm):
        tops.append(np.nanmax(curves.M_inverter_Nm))
        ax.plot(w, curves.M_inverter_Nm, color="darkorange", ls="--", lw=1.5,
                label=f"inverter cap ({literal(s.inverter)}: peak current)")  # fmt: skip
    M_v = getattr(curves, "M_voltage_Nm", None)
    if M_v is not None:  # beyond the paper: mdsel.model.voltage (I_d = 0)
        label = f"M_v(ω): voltage limit (V_DC = {fmt(curves.V_DC_V)} V, I_d = 0)"
        ax.plot(w, M_v, color="purple", lw=1.5, label=label)
    rated = w <= curves.omega_n_rad_s
    ax.plot(w[rated], curves.M_lim_Nm[rated], color="navy", lw=2,
            label="continuous-service limit M_lim(ω)")  # fmt: skip
    ax.plot(w[~rated], curves.M_lim_Nm[~rated], color="navy", lw=1, ls=":",
            label="M_lim beyond rated speed (not allowed for the RMS point)")  # fmt: skip
    ax.fill_between(w[rated], 0, curves.M_lim_Nm[rated], color="navy", alpha=0.07, lw=0)
    w_rms, M_rms = s.omega_m_rms_rad_s, s.M_rms_Nm
    ax.plot([w_rms], [M_rms], "o", ms=9, mfc="navy", mec="w", zorder=5,
            label=f"RMS point: M_RMS = {fmt(M_rms)} N m, {_margin_pct(M_rms, s.M_lim_Nm)} "
            "to M_lim")  # fmt: skip
    w_pk, M_pk = curves.peak_point
    ax.plot([abs(w_pk)], [abs(M_pk)], "^", ms=10, mfc="firebrick", mec="w", zorder=5,
            label=f"peak point: |M|max = {fmt(abs(M_pk))} N m, "
            f"{_margin_pct(abs(M_pk), s.M_max_capped_Nm)} to M_max")  # fmt: skip
    if np.isfinite(s.omega_m_max_rad_s):
        ax.axvline(s.omega_m_max_rad_s, color="k", lw=0.8, ls="-.")
        ax.annotate("n_max", (s.omega_m_max_rad_s, 0), xytext=(3, 3),
                    textcoords="offset points", fontsize=7)  # fmt: skip
    ax.set_xlim(0, w[-1])
    ax.set_ylim(0, 1.1 * np.nanmax([*tops, abs(M_pk), M_rms]))
    ax.set_xlabel(
        "motor speed |ω_m| [rad/s]"
        + ("" if M_v is not None else "  (no voltage limit drawn: the catalogs give none)")
    )
    ax.set_ylabel("motor torque |M| [N m]")
    _rpm_axis(ax)
    ax.set_title(literal(title) if title else _pair_title(s), fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, frameon=False)
    return _finish(fig, path)


def _pair_title(s) -> str:
    names = f"axis {s.axis}: {s.motor} + {s.reducer}"
    return f"{literal(s.case)}\n{literal(names)} (β = {fmt(s.beta)})"


def cycle_chart(curves, path=None, title: str | None = None):
    """The cycle over time: load position, speed and torque (left); motor torque, current and
    electric power with the braking energy shaded (right).
    Parameters
    ----------
    curves : PairCurves
        The arrays of one pair (:func:`mdsel.select.curves.pair_curves`).
    path : str or Path, optional
        Also save the figure there as PNG.
    title : str, optional
        Title above the chart.

    Returns
    -------
    matplotlib.figure.Figure
    """
    c = curves.cycle
    s = curves.summary
    t = c["t"]
    fig, axs = plt.subplots(3, 2, figsize=(9.0, 6.5), sharex=True)
    panels = [
        (axs[0, 0], c["theta_l"], "load position θ_l [rad]", "tab:blue"),
        (axs[1, 0], c["omega_l"], "load speed ω_l [rad/s]", "tab:blue"),
        (axs[2, 0], c["L"], "load torque L [N m]", "tab:blue"),
        (axs[0, 1], c["M"], "motor torque M [N m]", "firebrick"),
        (axs[1, 1], c["I"], "motor current I [A]", "darkorange"),
    ]
    for ax, y, label, color in panels:
        ax.plot(t, y, color=color, lw=1.2)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
    ax = axs[2, 1]
    k, unit = (1e3, "kW") if np.nanmax(np.abs(c["P_el"])) >= 1e4 else (1.0, "W")
    P = c["P_el"] / k
    ax.plot(t, P, color="darkgreen", lw=1.2)
    ax.fill_between(t, P, 0, where=P < 0, color="crimson", alpha=0.35, lw=0,
                    label=f"braking: {fmt_energy(s.energy.braking_J)} per cycle")  # fmt: skip
    ax.fill_between(t, P, 0, where=P >= 0, color="darkgreen", alpha=0.12, lw=0,
                    label=f"drawing power; E = {fmt_energy(s.energy.total_J)} per cycle "
                    f"({REGENERATION_WORDS.get(s.regeneration, s.regeneration)})")  # fmt: skip
    ax.axhline(0, color="k", lw=0.6)
    ax.set_ylabel(f"electric power P_el [{unit}]", fontsize=8)
    ax.legend(fontsize=7, loc="best")
    ax.grid(alpha=0.3)
    for a in axs[2]:
        a.set_xlabel("time t [s]")
    fig.suptitle(literal(title) if title else _pair_title(s), fontsize=9)
    return _finish(fig, path)


def tradeoff_chart(tradeoff, path=None, title: str = ""):
    """Least machine energy for at most K distinct units, K = 1 … n (a step curve);
    ``tradeoff``: :class:`~mdsel.results.TradeoffPoint` records.
    Parameters
    ----------
    tradeoff : sequence of TradeoffPoint
        ``MachineResult.tradeoff``.
    path : str or Path, optional
        Also save the figure there as PNG.
    title : str, optional
        Title above the chart.

    Returns
    -------
    matplotlib.figure.Figure
    """
    K = np.array([p.max_units for p in tradeoff])
    E = np.array([np.nan if p.energy_J is None else p.energy_J for p in tradeoff], float)
    k, unit = energy_scale(np.nanmax(np.abs(E)) if np.isfinite(E).any() else 0.0)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    ax.step(K, E / k, where="post", color="0.4", lw=1)
    ax.plot(K, E / k, "o", color="tab:blue")
    for kk, e, p in zip(K, E, tradeoff, strict=True):
        if np.isfinite(e):
            ax.annotate(f"{fmt(e / k)}\n{p.count} used", (kk, e / k), xytext=(0, 8),
                        textcoords="offset points", ha="center", fontsize=7)  # fmt: skip
    ax.set_xticks(K)
    ax.set_xlabel("at most K distinct units")
    ax.set_ylabel(f"least machine energy per cycle [{unit}]")
    ax.set_title(literal(title) if title else "units vs energy trade-off", fontsize=9)
    ax.margins(y=0.25)
    ax.grid(alpha=0.3)
    return _finish(fig, path)


def pareto_chart(fronts: dict, x: str = "energy_J", y: str = "mass_kg", path=None, title=""):
    """Pareto fronts (both minimised), one line per label: ``fronts`` maps a label (an axis)
    to a list of pair records with ``x``, ``y``, motor and reducer.

    Parameters
    ----------
    fronts : dict
        Label -> list of pair records (dicts).
    x, y : str
        The two result columns minimised (default energy [J] and mass [kg]).
    path : str or Path, optional
        Also save the figure there as PNG.
    title : str, optional
        Title above the chart.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    allx = [r[x] for f in fronts.values() for r in f if r.get(x) is not None]
    k, unit = energy_scale(max(map(abs, allx)) if allx and x == "energy_J" else 0.0)
    for label, front in fronts.items():
        if not front:
            continue
        xs = np.array([r[x] for r in front], float) / (k if x == "energy_J" else 1.0)
        ys = np.array([r[y] for r in front], float)
        line = ax.plot(xs, ys, "o-", ms=4, lw=1, label=literal(label))[0]
        if len(fronts) > 2:
            continue  # names of the lowest-energy pairs only when they can be read
        ax.annotate(literal(f"{front[0]['motor']}+{front[0]['reducer']}"), (xs[0], ys[0]),
                    xytext=(4, -10), textcoords="offset points", fontsize=6,
                    color=line.get_color())  # fmt: skip
    ax.set_xlabel(header(x, unit if x == "energy_J" else None).replace("E [", "energy E ["))
    ax.set_ylabel(header(y))
    ax.set_title(literal(title) if title else "Pareto fronts of the feasible commercial pairs",
                 fontsize=9)  # fmt: skip
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    return _finish(fig, path)


def _finish(fig, path):
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
        plt.close(fig)
    return fig


__all__ = ["cycle_chart", "literal", "pareto_chart", "torque_speed_chart", "tradeoff_chart"]
