"""The figures of the reports, drawn from arrays a command computed (with
:mod:`mdsel.select.curves`) by :mod:`mdsel.report.charts` and :mod:`mdsel.report.plots`.
Each figure is (id, caption, PNG bytes)."""

from __future__ import annotations

import contextlib
import functools
import io
import warnings
from collections.abc import Callable, Iterator
from typing import ParamSpec, TypeVar

from mdsel.exceptions import CaseError

DPI = 110
P = ParamSpec("P")
T = TypeVar("T")


@contextlib.contextmanager
def quiet_glyphs() -> Iterator[None]:
    """A character of a name without a glyph in the font (a tab, a control character) is
    drawn as a gap: matplotlib's UserWarning about it is noise, silenced here."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", "Glyph .* missing from font", UserWarning)
        yield


def _quiet(figure: Callable[P, T]) -> Callable[P, T]:
    """``figure`` drawn within :func:`quiet_glyphs` (layout and rendering both warn)."""

    @functools.wraps(figure)
    def drawn(*args: P.args, **kwargs: P.kwargs) -> T:
        with quiet_glyphs():
            return figure(*args, **kwargs)

    return drawn


def png(fig) -> bytes:
    """The figure as PNG bytes; the figure is closed (a report draws many)."""
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    try:
        with quiet_glyphs():
            fig.savefig(buf, format="png", dpi=DPI)
    finally:
        plt.close(fig)
    return buf.getvalue()


def split_pair(text: str) -> tuple[str, str]:
    """'MOTOR+REDUCER' (names or paper labels; reducer 'direct' for direct drive)."""
    motor, sep, reducer = text.rpartition("+")
    if not sep or not motor or not reducer:
        raise CaseError(f"--chart {text!r}: write the pair as MOTOR+REDUCER, e.g. M2+R6")
    return motor, reducer


@_quiet
def pair_figures(curves) -> list:
    """Torque–speed chart and cycle plots of one pair on one axis, from its computed
    ``curves`` (:class:`mdsel.select.curves.PairCurves`)."""
    from mdsel.report.charts import cycle_chart, torque_speed_chart

    s = curves.summary
    tag = f"{s.axis}-{s.motor}-{s.reducer}"
    what = f"{s.motor} + {s.reducer} on axis {s.axis}"
    return [
        (
            f"torque-speed-{tag}",
            f"Torque–speed chart of {what}: peak torque M_max(ω) with the inverter cap, "
            "continuous curve M_lim(ω), the cycle's trajectory, RMS and peak points.",
            png(torque_speed_chart(curves)),
        ),
        (
            f"cycle-{tag}",
            f"Cycle of {what}: load position, speed and torque; motor torque, current and "
            "electric power, braking energy shaded.",
            png(cycle_chart(curves)),
        ),
    ]


@_quiet
def map_figure(opt, grid: dict, pairs=None, best=(), title: str = ""):
    """The (M_n, β) map of one stage-1 optimum ``opt`` drawn from its computed ``grid``
    (:func:`mdsel.select.curves.map_grid`)."""
    from mdsel.report.plots import objective_map

    fig = objective_map(grid, opt if opt.feasible else None, pairs, best, None, title=title)
    fam = f"{opt.motor_family} + {opt.reducer_family or 'direct drive'}"
    return (
        f"map-{opt.motor_family}-{opt.reducer_family}".replace(" ", "_"),
        f"Map of {fam}: the objective over rated torque and ratio, the limits, the "
        "commercial pairs and the theoretical optimum.",
        png(fig),
    )


@_quiet
def tradeoff_figure(tradeoff, title: str = ""):
    from mdsel.report.charts import tradeoff_chart

    return (
        "tradeoff",
        "Units vs energy: the least machine energy with at most K distinct units.",
        png(tradeoff_chart(tradeoff, title=title)),
    )


@_quiet
def pareto_figure(fronts: dict, title: str = ""):
    from mdsel.report.charts import pareto_chart

    return (
        "pareto",
        "Pareto fronts (energy vs mass) of the feasible commercial pairs.",
        png(pareto_chart(fronts, title=title)),
    )


__all__ = ["map_figure", "pair_figures", "pareto_figure", "png", "split_pair", "tradeoff_figure"]
