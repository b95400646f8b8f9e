"""Maps like the paper's Figs. 8-12: the objective over (M_n, β), feasibility boundaries,
commercial pairs, the optimum."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

UNITS = {
    "energy": ("energy", 1e-3, "kJ"),
    "mass": ("mass", 1.0, "kg"),
    "rms_torque": ("RMS torque", 1.0, "N m"),
    "rated_torque": ("rated torque", 1.0, "N m"),
}
STYLES = {
    "thermal": ("k", "-"),
    "thermal_losses": ("k", "-"),
    "peak_torque": ("g", "--"),
    "speed": ("b", ":"),
    "rms_speed": ("k", "-."),
    "torque_current": ("m", "--"),
}


def objective_map(
    prob, opt: dict | None, pairs, best=(), path: Path | None = None, n: int = 60, title: str = ""
):
    """Draw one map; ``pairs`` is the stage-2 frame of this family combination."""
    g = prob.grid(n)
    name, scale, unit = UNITS[prob.objective]
    Z0 = g["objective"]
    feasible = np.all([m >= 0 for m in g["margins"].values()], axis=0) & np.isfinite(Z0)
    if (
        prob.objective == "energy"
        and np.isfinite(Z0).any()
        and np.nanmedian(np.where(np.isfinite(Z0), Z0, np.nan)) < 1e4
    ):
        scale, unit = 1.0, "J"
    fig, ax = plt.subplots(figsize=(7.5, 6.0))
    Z = g["objective"] * scale
    finite = np.isfinite(Z)
    one_d = prob.reducers is None
    if one_d:
        x = g["M_n_Nm"][0]
        ax.plot(x, Z[0], "k-", lw=1.5, label=f"{name} [{unit}]")
        feas = np.all([m[0] >= 0 for m in g["margins"].values()], axis=0)
        ax.plot(x[feas], Z[0][feas], "g-", lw=3, alpha=0.5, label="feasible")
        ax.set_ylabel(f"{name} [{unit}]")
    else:
        # colours span the feasible region (or everything finite): outliers do not wash it out
        ref = Z[feasible] if feasible.any() else Z[finite]
        lo, hi = np.nanpercentile(ref, [0, 95]) if ref.size else (0, 1)
        pc = ax.pcolormesh(
            g["M_n_Nm"],
            g["beta"],
            np.where(finite, Z, np.nan),
            shading="auto",
            cmap="viridis",
            vmin=lo,
            vmax=hi,
        )
        fig.colorbar(pc, ax=ax, label=f"{name} [{unit}]")
        for cname, m in g["margins"].items():
            if np.nanmin(m) < 0 < np.nanmax(m):
                color, ls = STYLES.get(cname, ("w", "--"))
                ax.contour(
                    g["M_n_Nm"],
                    g["beta"],
                    m,
                    levels=[0.0],
                    colors=color,
                    linestyles=ls,
                    linewidths=1.4,
                )
                ax.plot([], [], color=color, ls=ls, label=f"{cname} limit")
        ax.set_ylabel("gear ratio β [-]")
        ax.set_yscale("log")
    if pairs is not None and len(pairs):
        yv = pairs["beta"] if not one_d else pairs["energy_J"] * scale
        f = pairs["feasible"].to_numpy()
        ax.scatter(
            pairs["M_n_Nm"][f],
            yv[f],
            s=14,
            c="limegreen",
            edgecolors="k",
            linewidths=0.3,
            label="commercial, feasible",
            zorder=3,
        )
        ax.scatter(
            pairs["M_n_Nm"][~f],
            (yv[~f] if not one_d else np.full((~f).sum(), np.nan)),
            s=10,
            c="lightgrey",
            edgecolors="grey",
            linewidths=0.3,
            label="commercial, infeasible",
            zorder=3,
        )
        for _, row in best:
            yb = row["beta"] if not one_d else row["energy_J"] * scale
            ax.scatter(
                [row["M_n_Nm"]],
                [yb],
                s=160,
                marker="h",
                facecolors="none",
                edgecolors="lime",
                linewidths=2,
                zorder=4,
            )
    if opt is not None:
        yo = opt["beta"] if not one_d else opt["value"] * scale
        ax.scatter(
            [opt["M_n_Nm"]],
            [yo],
            marker="D",
            s=70,
            c="red",
            edgecolors="k",
            zorder=5,
            label=f"optimum {opt['value'] * scale:.5g} {unit}",
        )
    ax.set_xscale("log")
    ax.set_xlabel("rated torque M_n [N m]")
    ax.set_title(title, fontsize=9)
    # below the axes, so that no pair is hidden behind it
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3, frameon=False)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=120)
        plt.close(fig)
    return fig


__all__ = ["objective_map"]
