"""Units of a machine within estimate error (mdsel/select/machine.py) on the IMA."""

from pathlib import Path

import pytest

from mdsel.case import load_case
from mdsel.select.machine import axes_matrix, label_of, unit_verdict, units_within_error

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def ima():
    problem = load_case(ROOT / "cases" / "ima.yaml").machine_problem()
    frames, units = axes_matrix(problem)
    return problem, frames, label_of(units)


def test_a_geared_sh070_is_within_estimate_error_on_the_axes_near_its_top_speed(ima):
    problem, frames, label = ima
    u = label.index("SH-07060020+8GP40-060hh008")
    assert unit_verdict(frames, u) == "feasible within estimate error"
    within = units_within_error(problem, frames, [u] * len(frames), label)
    assert list(within) == ["SH-07060020+8GP40-060hh008"]
    text = within["SH-07060020+8GP40-060hh008"]
    # axes A1, A7, A8 near the estimated top speed, A2 near the thermal current bound
    for axis in ("A1", "A2", "A7", "A8"):
        assert f"{axis}: feasible within estimate error" in text
    for axis in ("A3", "A4", "A5", "A6"):
        assert f"{axis}:" not in text
    assert "top speed; SH-07060020.omega_max_rad_s: nmax_voltage(" in text


def test_the_ima_answer_unit_is_plain(ima):
    problem, frames, label = ima
    u = label.index("SH-14030200+direct")
    assert unit_verdict(frames, u) == "feasible"
    assert units_within_error(problem, frames, [u] * len(frames), label) == {}
