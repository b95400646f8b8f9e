"""The public API (mdsel/__init__.py): every name in __all__ resolves, lazily."""

import subprocess
import sys
from pathlib import Path

import mdsel

ROOT = Path(__file__).resolve().parents[1]


def test_every_public_name_resolves():
    for name in mdsel.__all__:
        assert getattr(mdsel, name) is not None, name


def test_import_mdsel_loads_no_heavy_module():
    heavy = "('pandas', 'scipy', 'cvxpy')"
    code = f"import sys, mdsel; print(' '.join(m for m in {heavy} if m in sys.modules))"
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
        env={"PYTHONPATH": str(ROOT)}, check=True,
    ).stdout  # fmt: skip
    assert out.strip() == ""


def test_a_notebook_user_reaches_answer_and_charts_from_the_public_api():
    """Issue 21: results show a short answer box (repr and notebook HTML) and the
    torque-speed, cycle and map charts are public functions returning matplotlib figures."""
    from matplotlib.figure import Figure

    case = mdsel.load_case(ROOT / "cases" / "yaskawa_ballscrew_feed.yaml")
    res = mdsel.solve_axis(case.axis_problem(), top=3)
    text = repr(res)
    lines = text.splitlines()
    best = res.shortlist[0]
    assert lines[0].startswith("ANSWER") and best.motor in text
    assert len(lines) <= 40 and all(len(x) <= 100 for x in lines)
    html = res._repr_html_()
    assert html is not None and best.motor in html and "<table" in html
    assert "Traceback" not in html and "details" not in text  # the box, not the report
    curves = mdsel.pair_curves(case.axis_problem(), best.motor, best.reducer)
    o = res.continuous_optimum
    figs = [
        mdsel.torque_speed_chart(curves),
        mdsel.cycle_chart(curves),
        mdsel.objective_map(mdsel.map_grid(o.problem, 12), o),
    ]
    import matplotlib.pyplot as plt

    for fig in figs:
        assert isinstance(fig, Figure) and fig.axes
        plt.close(fig)
