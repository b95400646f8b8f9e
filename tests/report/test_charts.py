"""The charts draw what they say: legend entries, margins, plain tick labels."""

from pathlib import Path

import matplotlib.pyplot as plt
import pytest

from mdsel.case import load_case
from mdsel.report.charts import (
    cycle_chart,
    literal,
    pareto_chart,
    torque_speed_chart,
    tradeoff_chart,
)
from mdsel.results import TradeoffPoint
from mdsel.select.curves import pair_curves

CASES = Path(__file__).resolve().parents[2] / "cases"


@pytest.fixture(scope="module")
def curves():
    return pair_curves(load_case(CASES / "winch_phase_2000.yaml").axis_problem(), "M2", "R6")


def _legend(fig):
    return [t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().texts]


def test_torque_speed_chart(curves, tmp_path):
    fig = torque_speed_chart(curves)
    labels = " | ".join(_legend(fig))
    s = curves.summary
    m_rms = (s.M_lim_Nm - s.M_rms_Nm) / s.M_lim_Nm * 100
    assert f"margin {m_rms:.2f} % to M_lim" in labels  # 24.07 % for M2+R6
    assert "M_max(ω)" in labels and "M_lim(ω)" in labels and "cycle" in labels
    assert "peak point" in labels and "to M_max" in labels
    fig.savefig(tmp_path / "ts.png")
    plt.close(fig)
    assert (tmp_path / "ts.png").stat().st_size > 10_000


def test_voltage_limit_drawn_where_the_catalog_gives_it(curves):
    # the winch's Phase motors have no k_e: nothing drawn, and the axis label says so
    fig = torque_speed_chart(curves)
    assert curves.M_voltage_Nm is None and "voltage limit" not in " | ".join(_legend(fig))
    assert "no voltage limit drawn" in fig.axes[0].get_xlabel()
    plt.close(fig)
    # MS2N03-A0BYN with the XCS2-W0010 chosen with it (540 V link): M_v = M_max = 1.71 N m
    # at low speed; at n_max = 942.5 rad/s, with k_e at 100 K = M_0/(√3 I_0) =
    # 0.53/(√3 · 1.85) = 0.165402 V s/rad: E_ph = 90.00 V, R_ph = 4.48 Ω, X = 29.15 Ω,
    # I_v = 6.376 A: M_v = 0.28664 · 6.376 − 0.006989 · 6.376² = 1.543 N m (Eq. 6, the
    # completed law), below M_max (mdsel/model/voltage.py); the grid's last point ≤ n_max
    # is a bit below n_max, so a bit above
    prob = load_case(CASES / "ballscrew_odc.yaml").axis_problem()
    odc = pair_curves(prob, "MS2N03-A0BYN@XCS2-W0010", "direct")
    assert odc.V_DC_V == 540.0 and odc.M_voltage_Nm[0] == pytest.approx(1.71)
    top = odc.M_voltage_Nm[odc.omega_grid_rad_s <= 942.5][-1]
    assert 1.543 < top < 1.6
    fig = torque_speed_chart(odc)
    assert "voltage limit (V_DC = 540" in " | ".join(_legend(fig))
    plt.close(fig)


def test_cycle_chart_shades_braking(curves):
    fig = cycle_chart(curves)
    labels = " | ".join(_legend(fig))
    assert "braking: 80.78 kJ per cycle" in labels  # E_braking of M2+R6 (691.4 - 610.6 kJ)
    ylabels = [ax.get_ylabel() for ax in fig.axes]
    for word in ("position", "load speed", "load torque", "motor torque", "current", "power"):
        assert any(word in y for y in ylabels), word
    plt.close(fig)


def test_machine_charts():
    tr = [
        TradeoffPoint(max_units=1, energy_J=92.47, count=1, units=("A",), status="optimal"),
        TradeoffPoint(max_units=2, energy_J=89.63, count=2, units=("A", "B"), status="optimal"),
    ]
    fig = tradeoff_chart(tr)
    assert [t.get_text() for t in fig.axes[0].get_xticklabels()] == ["1", "2"]
    plt.close(fig)
    front = [{"motor": "M1", "reducer": "R1", "energy_J": 1e5, "mass_kg": 30.0},
             {"motor": "M2", "reducer": "R2", "energy_J": 2e5, "mass_kg": 20.0}]  # fmt: skip
    fig = pareto_chart({"winch": front})
    assert "kJ" in fig.axes[0].get_xlabel() and _legend(fig) == ["winch"]
    plt.close(fig)


@pytest.mark.parametrize(
    ("name", "shown"),
    [
        ("$\\bogus$", "$\\bogus$"),  # mathtext would raise ValueError on this
        ("a/b", "a/b"),
        ("=cmd|' '", "=cmd|' '"),
        ("tab\there", "tab\\there"),  # no glyph for a tab or a NUL: written as escapes
        ("nul\0x", "nul\\x00x"),
        ("n" * 300, "n" * 60 + "…" + "n" * 29),
    ],
)
def test_chart_text_is_shown_literally(name, shown):
    """Issue 23: a name is text, never mathtext; what the figure draws is the name."""
    fig, ax = plt.subplots()
    title = ax.set_title(literal(name))
    fig.canvas.draw()  # mathtext parses at draw time
    text, is_math = title._preprocess_math(title.get_text())
    plt.close(fig)
    assert (text, is_math) == (shown, False)


def test_a_tab_in_a_name_leaks_no_warning():
    """Issue 23: a tab (no glyph in the font) gave matplotlib's UserWarning on stderr; the
    suite turns warnings into errors, so drawing must stay silent."""
    from mdsel.report.figures import pareto_figure

    fronts = {
        "ax\tis": [
            {"motor": "M\t1", "reducer": "R\t6", "energy_J": 1.0, "mass_kg": 2.0},
            {"motor": "M2", "reducer": "R6", "energy_J": 2.0, "mass_kg": 1.0},
        ]
    }
    fig_id, _, png = pareto_figure(fronts, title="a\ttitle")
    assert fig_id == "pareto" and png.startswith(b"\x89PNG")
