"""The library's inputs: a problem built by hand solves like the case that names the same
profiles and catalogs, and a case's problems carry what the case file says."""

from dataclasses import FrozenInstanceError
from pathlib import Path

import pytest

from mdsel.case import load_case
from mdsel.exceptions import CaseError, InputError
from mdsel.pairs.candidates import build_candidates
from mdsel.select.pair import evaluate_pair
from mdsel.select.problem import Axis, AxisProblem, MachineProblem

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def winch():
    return load_case(ROOT / "cases" / "winch_phase_2000.yaml")


def test_a_problem_built_without_a_case_file(winch):
    """From a profile and catalogs, no YAML: the paper's M2+R6 winch pair (Sec. 4.1), whose
    peak motor torque the CLI prints as 53.92 N m (docs/validation.md)."""
    cand = build_candidates(winch.motor_families, winch.reducer_families, winch.inverters)
    prob = AxisProblem("by hand", Axis("winch", winch.axes[0].profile), cand, winch.settings)
    res = evaluate_pair(prob, "M2", "R6")
    assert res.case == "by hand" and res.axis == "winch"
    assert res.M_peak_Nm == pytest.approx(53.92, abs=0.005)


def test_case_problems_carry_the_case(winch):
    ap = winch.axis_problem()
    assert (ap.name, ap.axis.name, ap.objective) == (winch.name, winch.axes[0].name, "energy")
    assert ap.candidates is winch.candidates and ap.optimizer == winch.optimizer
    mp = winch.machine_problem()
    assert mp.axes == tuple(winch.axes) and mp.inverters is winch.inverters
    assert mp.axis_problem() == ap
    with pytest.raises(FrozenInstanceError):
        ap.objective = "mass"  # type: ignore[misc]


def test_naming_an_axis():
    ima = load_case(ROOT / "cases" / "ima.yaml")
    mp = ima.machine_problem()
    name = ima.axes[2].name
    assert mp.axis_problem(name).axis is ima.axes[2]
    with pytest.raises(InputError, match="no axis 'nope'"):
        mp.axis_problem("nope")
    with pytest.raises(InputError, match="no axis None"):  # 8 axes: one must be named
        mp.axis_problem()
    with pytest.raises(CaseError, match="choose one with --axis"):
        ima.axis_problem()
    assert isinstance(mp, MachineProblem)


@pytest.mark.parametrize("call", ["solve_axis", "solve_machine", "evaluate_pair"])
@pytest.mark.parametrize("bad", [None, "cases/ima.yaml", 3])
def test_a_wrong_problem_is_an_input_error_naming_how_to_build_one(call, bad):
    """Issue 11: the API raises the project's own errors for bad arguments (a raw
    AttributeError before)."""
    from mdsel.select.axis import solve_axis
    from mdsel.select.machine import solve_machine

    fn = {"solve_axis": solve_axis, "solve_machine": solve_machine, "evaluate_pair": evaluate_pair}[
        call
    ]
    args = (bad, "M2", "R6") if call == "evaluate_pair" else (bad,)
    with pytest.raises(InputError, match=rf"{call}: problem must be a \w+Problem \(build one"):
        fn(*args)


@pytest.mark.parametrize("falsy", [0, "", []])
def test_a_falsy_objective_is_refused_not_taken_for_the_default(falsy):
    """Only None means the problem's own objective; 0, "" or [] were silently the default."""
    from mdsel.select.axis import solve_axis

    problem = load_case(ROOT / "cases" / "winch_phase_2000.yaml").axis_problem()
    with pytest.raises(InputError, match="is not one of"):
        solve_axis(problem, objective=falsy)


@pytest.mark.parametrize(
    ("kw", "why"),
    [
        ({"top": "3"}, "top must be an integer from 1 to 10,000, got '3'"),
        ({"top": float("nan")}, "top must be an integer"),
        ({"top": -5}, "got -5"),
        ({"top": 0}, "got 0"),
        ({"top": True}, "got True"),
        ({"progress": 5}, "progress must be None or a callable"),
    ],
)
def test_bad_top_and_progress_are_input_errors_naming_them(winch, kw, why):
    """Issue 23: top='3' / nan raised a raw TypeError, top=-5 gave a negative slice."""
    from mdsel.select.axis import solve_axis
    from mdsel.select.machine import solve_machine

    with pytest.raises(InputError, match=r"^solve_axis: ") as exc:
        solve_axis(winch.axis_problem(), **kw)
    assert why in str(exc.value)
    with pytest.raises(InputError, match=r"^solve_machine: "):
        solve_machine(winch.machine_problem(), **kw)
