"""Maps like the paper's Figs. 8-12: the objective over (M_n, β), the limits (labelled per
axis on a machine), the infeasible side hatched, the commercial pairs and the optimum.

Draws the arrays of :func:`mdsel.select.curves.map_grid`; computes no physics.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib import colors, ticker
from matplotlib.artist import Artist
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from mdsel.objectives import OBJECTIVES
from mdsel.report.charts import literal
from mdsel.report.glossary import check_words
from mdsel.report.numbers import OBJECTIVE_SHOWN, fmt
from mdsel.results import Optimum

STYLES = {
    "thermal": "-",
    "thermal_losses": "-",
    "peak_torque": "--",
    "speed": ":",
    "rms_speed": "-.",
    "torque_current": (0, (5, 1, 1, 1)),
    "inverter": (0, (3, 1, 1, 1, 1, 1)),
    "reducer_speed": (0, (1, 1)),
    "reducer_peak_torque": (0, (6, 2)),
    "reducer_cont_torque": (0, (2, 2, 6, 2)),
}
ONE_AXIS_COLOURS = {"thermal": "k", "thermal_losses": "k", "peak_torque": "tab:red",
                    "speed": "tab:blue", "rms_speed": "k", "torque_current": "m"}  # fmt: skip


def _plain_log_ticks(axis) -> None:
    """Log axis with plain labels (60, not 6×10¹) at 1-2-5 steps."""
    axis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    axis.set_minor_formatter(ticker.NullFormatter())


def _crosses_zero(m: np.ndarray) -> bool:
    """Whether the margins ``m`` (NaN: unknown) change sign over the grid."""
    known = m[~np.isnan(m)]
    return bool(known.size) and bool(known.min() < 0 < known.max())


def _limits(ax, g, feasible) -> list[Artist]:
    """Zero contours of the checks; on a machine, each piece coloured by the axis that binds
    there (the axis with the smallest margin of that check). Returns legend handles."""
    X, Y = g["M_n_Nm"], g["beta"]
    names = g["axis_names"]
    many = len(names) > 1
    palette = plt.get_cmap("tab10")
    handles: list[Artist] = []
    used_axes: set[int] = set()
    for cname, m in g["margins"].items():
        if not _crosses_zero(m):
            continue
        ls = STYLES.get(cname, "--")
        if many:
            binding = g["binding_axis"][cname]
            for i in np.unique(binding):
                piece = np.where(binding == i, m, np.nan)
                if _crosses_zero(piece):
                    ax.contour(X, Y, piece, levels=[0.0], colors=[palette(i % 10)],
                               linestyles=[ls], linewidths=1.5)  # fmt: skip
                    used_axes.add(int(i))
            handles.append(Line2D([], [], color="k", ls=ls, label=f"{check_words(cname)} limit"))
        else:
            c = ONE_AXIS_COLOURS.get(cname, "w")
            ax.contour(X, Y, m, levels=[0.0], colors=[c], linestyles=[ls], linewidths=1.5)
            handles.append(Line2D([], [], color=c, ls=ls, label=f"{check_words(cname)} limit"))
    for i in sorted(used_axes):
        handles.append(
            Line2D([], [], color=palette(i % 10), lw=3, label=literal(f"axis {names[i]}"))
        )
    # the infeasible side hatched: the feasible side is what stays clear
    ax.contourf(X, Y, (~feasible).astype(float), levels=[0.5, 1.5], colors=["0.6"],
                alpha=0.45, hatches=["//"])  # fmt: skip
    handles.append(Patch(facecolor="0.6", alpha=0.45, hatch="//", label="infeasible side"))
    return handles


def objective_map(g: dict, opt: Optimum | None, pairs=None, best=(), path: Path | None = None,
                  title: str = ""):  # fmt: skip
    """Draw one map from ``g`` (:func:`~mdsel.select.curves.map_grid`). ``pairs``: commercial
    pairs of this family combination (columns M_n_Nm, beta, feasible, energy_J); ``best``:
    rows of the best commercial pairs (ringed); ``opt``: the theoretical optimum.

    Parameters
    ----------
    g : dict
        The grid of :func:`~mdsel.select.curves.map_grid`.
    opt : Optimum or None
        The theoretical optimum (red diamond).
    pairs : DataFrame, optional
        The commercial pairs of this family combination.
    best : sequence of (index, row)
        The best commercial pairs, ringed.
    path : Path, optional
        Also save the figure there as PNG.
    title : str
        Title above the map.

    Returns
    -------
    matplotlib.figure.Figure
    """
    name, scale, unit = OBJECTIVE_SHOWN[g["objective_name"]]
    Z0 = g["objective"]
    feasible = g["feasible"]
    finite = Z0[np.isfinite(Z0)]  # none where nothing is feasible (e.g. no current)
    if g["objective_name"] == "energy" and finite.size and np.median(finite) < 1e4:
        scale, unit = 1.0, "J"  # fmt: skip
    fig, ax = plt.subplots(figsize=(7.5, 6.2))
    Z = Z0 * scale
    one_d = g["direct_drive"]
    handles = []
    if one_d:
        x = g["M_n_Nm"][0]
        ax.plot(x, Z[0], "k-", lw=1.5, label=f"{name} [{unit}]")
        if not finite.size:  # no value to draw: the axis still spans the sizes
            ax.set_xlim(np.nanmin(x), np.nanmax(x))
        ax.plot(x[feasible[0]], Z[0][feasible[0]], "g-", lw=3, alpha=0.5, label="feasible")
        ax.set_ylabel(f"{name} [{unit}]")
    else:
        # colours: from the best feasible value up, compressed (gamma) so that the region
        # near the optimum is resolved instead of saturating; the infeasible side is hatched
        ref = Z[feasible] if feasible.any() else Z[np.isfinite(Z)]
        lo, hi = (np.nanmin(ref), np.nanpercentile(ref, 95)) if ref.size else (0.0, 1.0)
        norm = colors.PowerNorm(0.4, vmin=lo, vmax=max(hi, lo * 1.001 + 1e-12))
        # below the best feasible value: only infeasible points, grey
        cmap = plt.get_cmap("viridis_r").with_extremes(under="0.88")
        pc = ax.pcolormesh(g["M_n_Nm"], g["beta"], np.where(np.isfinite(Z), Z, np.nan),
                           shading="auto", cmap=cmap, norm=norm)  # fmt: skip
        cb = fig.colorbar(pc, ax=ax, extend="both")
        cb.set_label(f"{name} [{unit}] (above {fmt(hi)}: one colour; below the best "
                     "feasible: grey)")  # fmt: skip
        handles = _limits(ax, g, feasible)
        ax.set_ylabel("gear ratio β [-]")
        ax.set_yscale("log")
        _plain_log_ticks(ax.yaxis)
    # a direct-drive map plots the objective itself: the pairs at their objective's column
    col = OBJECTIVES[g["objective_name"]].column
    if pairs is not None and len(pairs):
        yv = pairs["beta"] if not one_d else pairs[col] * scale
        f = pairs["feasible"].to_numpy(bool)
        ax.scatter(pairs["M_n_Nm"][f], yv[f], s=16, c="limegreen", edgecolors="k",
                   linewidths=0.4, label="commercial pair, feasible", zorder=3)  # fmt: skip
        ax.scatter(pairs["M_n_Nm"][~f], yv[~f], s=12, c="white", edgecolors="0.3",
                   linewidths=0.5, label="commercial pair, infeasible", zorder=3)  # fmt: skip
        for k, (_, row) in enumerate(best):
            yb = row["beta"] if not one_d else row[col] * scale
            ax.scatter([row["M_n_Nm"]], [yb], s=170, marker="h", facecolors="none",
                       edgecolors="lime", linewidths=2, zorder=4,
                       label="best commercial pair" if k == 0 else None)  # fmt: skip
    if opt is not None:
        yo = opt.beta if not one_d else opt.value * scale
        ax.scatter([opt.M_n_Nm], [yo], marker="D", s=70, c="red", edgecolors="k", zorder=5,
                   label=f"theoretical optimum {fmt(opt.value * scale)} {unit}")  # fmt: skip
    ax.set_xscale("log")
    _plain_log_ticks(ax.xaxis)
    ax.set_xlabel("rated torque M_n [N m]")
    ax.set_title(literal(title), fontsize=9)
    h, _ = ax.get_legend_handles_labels()
    ax.legend(handles=h + handles, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12),
              ncol=3, frameon=False)  # fmt: skip
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
        plt.close(fig)
    return fig


__all__ = ["objective_map"]
