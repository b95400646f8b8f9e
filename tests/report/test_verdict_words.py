"""The verdict "within estimate error" in the answer box: text, HTML, frame, fewest units."""

from pathlib import Path

import pytest

from mdsel.case import load_case
from mdsel.report.answer import answer_html, answer_lines
from mdsel.report.machine import fewest_units_lines
from mdsel.results import FewestUnits
from mdsel.select.axis import solve_axis

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def sgmsh():
    return solve_axis(load_case(ROOT / "tests" / "data" / "yaskawa_sgmsh_rms.yaml").axis_problem())


def test_text_and_html_say_it_in_words(sgmsh):
    text = "\n".join(answer_lines(sgmsh.answer, "t"))
    assert "every check passes, 1 within estimate error" in text
    flat = " ".join(text.split())
    assert "SGMSH-10AA + direct" in flat and "feasible within estimate error (thermal" in flat
    assert "estimated admissible loss of SGMSH-10AA" in flat
    assert max(len(x) for x in text.splitlines()) <= 100
    html = answer_html(sgmsh.answer, "t")
    assert "1 within estimate error" in html and "feasible within estimate error (thermal" in html


def test_frames_and_json_carry_the_verdict(sgmsh):
    f = sgmsh.answer.to_frame()
    assert list(f.columns[:4]) == ["axis", "pair", "feasible", "verdict"]
    assert set(f["verdict"]) == {"feasible within estimate error"} and f["feasible"].all()
    d = sgmsh.to_dict()
    a = d["answer"]["axes"][0]
    assert a["verdict"] == "feasible within estimate error"
    assert a["verdict_check"] in ("thermal", "thermal_current")
    assert a["verdict_estimate"].startswith("SGMSH-10AA.P_star_W:")
    assert d["answer"]["within_estimate_error"] == 1
    assert d["shortlist"][0]["verdict"] == "feasible within estimate error"
    assert "verdict" in sgmsh.to_frame() and "verdict_estimate" in sgmsh.to_frame()


def _fewest(n: int, within: dict) -> FewestUnits:
    return FewestUnits(
        count=2, count_kind="units", max_units=None, units=("A+x", "B+y"),
        assignment={"a1": "A+x", "a2": "B+y"}, energy_J=10.0, energy_axes_J=(4.0, 6.0),
        solver_status=("optimal",), optimal=True, mip_gap=0.0, estimated={},
        units_within_estimate_error=n, within_estimate_error=within,
    )  # fmt: skip


def test_fewest_units_say_how_many_units_are_within_estimate_error():
    why = "a1: feasible within estimate error (top speed; A.omega_max_rad_s: nmax_voltage(...))"
    lines = fewest_units_lines(_fewest(1, {"A+x": why}), verbose=False)
    assert "  ~ 1 of its 2 units feasible within estimate error:" in lines
    assert f"    A+x: {why}" in lines
    assert "  none of its units is within estimate error" in fewest_units_lines(_fewest(0, {}))


def test_csv_says_why_a_verdict_has_no_error(sgmsh):
    from mdsel.report.csvout import clean_frame

    out = clean_frame(sgmsh.pairs)
    plain = out[out["verdict"] == "feasible"]
    assert len(plain) and plain["reason"].str.contains("plain verdict: verdict_error_pct").all()
    within = out[out["verdict"] == "feasible within estimate error"]
    assert not within["reason"].fillna("").str.contains("verdict_error_pct").any()


def test_evaluate_says_feasible_within_estimate_error_not_just_yes():
    """Issue 20: 'feasible: yes' with T_rms above the rated torque, resting on an estimate."""
    from mdsel.report.text import pair_summary
    from mdsel.select.pair import evaluate_pair

    problem = load_case(ROOT / "tests" / "data" / "yaskawa_sgmsh_rms.yaml").axis_problem()
    r = evaluate_pair(problem, "SGMSH-10AA", "direct")
    assert r.M_rms_Nm > 3.18 and r.feasible and r.verdict == "feasible within estimate error"
    text = " ".join(pair_summary(r).split())
    assert "feasible: yes — feasible within estimate error (thermal" in text
    assert r.to_frame()["verdict"].iloc[0] == "feasible within estimate error"
