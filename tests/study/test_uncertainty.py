"""The uncertainty study (mdsel/study/uncertainty.py) without Dask: samples and summary."""

from pathlib import Path

import pytest

from mdsel.case import load_case
from mdsel.select.machine import solve_machine
from mdsel.study import draws
from mdsel.study.uncertainty import nominal_spec, score_sample, summarise

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def ima():
    return load_case(ROOT / "cases" / "ima.yaml").machine_problem()


@pytest.fixture(scope="module")
def spec(ima):
    return nominal_spec(ima, top=3)


@pytest.fixture(scope="module")
def machine(ima):
    return solve_machine(ima)


def test_nominal_answer_is_the_machine_commands(ima, spec, machine):
    res = machine
    c = res.common_unit.commercial
    assert spec.shortlist[0] == f"{c.motor}+{c.reducer}"
    assert list(spec.assignment) == list(res.fewest_units.assignment.values())


def test_without_scatter_every_sample_is_the_nominal_answer(ima, spec, machine, monkeypatch):
    monkeypatch.setattr(draws.Draw, "_normal", lambda *a: 0.0)  # every factor exp(0) = 1
    s = summarise(spec, [score_sample(ima, spec, 0, k) for k in range(2)], 0)
    top = s["shortlist"][0]
    assert top["p_feasible"] == 1 and top["p_best"] == 1
    e = machine.common_unit.commercial.energy_J
    assert top["energy_J"]["p5"] == pytest.approx(e, rel=1e-12)
    assert top["energy_J"]["p95"] == pytest.approx(e, rel=1e-12)
    f = s["fewest_units"]
    assert f["p_feasible"] == 1 and f["p_best"] == 1 and f["resolved_count"] == {"1": 2}
    assert s["drawn_rules"] and s["held_rules"]


def test_with_scatter_the_answer_can_fail_and_the_summary_counts_it(ima, spec):
    samples = [score_sample(ima, spec, 0, k) for k in range(5)]
    s = summarise(spec, samples, 0)
    assert s["valid_samples"] == 5
    top = s["shortlist"][0]
    # by hand from the records
    feas = [r.unit_feasible[0] for r in samples]
    assert top["p_feasible"] == pytest.approx(sum(feas) / 5)
    assert top["p_best"] == pytest.approx(
        sum(r.best_unit == spec.shortlist[0] for r in samples) / 5
    )
    # with the stored laws (issue 19) the nominal best, SH140/30-200 direct, rests on an
    # estimated R (Eq. 16 from the P* law, amplified by its large iron loss) and stays
    # feasible in every draw, but the scatter makes another unit (SH100/30 direct, whose R
    # the paper prints, in 2 of these 5) the best in most of them
    assert top["p_feasible"] == 1 and top["p_best"] < 1
    e = sorted(r.unit_energy_J[0] for r in samples)
    assert (
        e[0] <= top["energy_J"]["p5"] <= top["energy_J"]["p50"] <= top["energy_J"]["p95"] <= e[-1]
    )


def test_invalid_samples_count_their_draws_and_zero_valid_is_an_error(spec):
    """Issue 23: 0 of 4 valid samples, each after 20 rejected draws, said '0 draws
    redrawn' and exited 0. Now the rejected draws of invalid samples are counted, the
    text says how many of how many are valid, and none valid is exit 6."""
    from mdsel.exceptions import InfeasibleError
    from mdsel.report.uncertainty import uncertainty_text
    from mdsel.study.uncertainty import MAX_ATTEMPTS, SampleResult, study_failure

    why = "line 3 (M1): M_max_Nm 9 N m lies beyond the vertex"
    bad = [SampleResult(k, error=why, rejected=(why,) * MAX_ATTEMPTS) for k in range(4)]
    u = summarise(spec, bad, 0)
    assert u["valid_samples"] == 0 and u["rejected_draws"] == 4 * MAX_ATTEMPTS
    text = uncertainty_text(u)
    assert "0 of 4 samples valid" in text and f"{4 * MAX_ATTEMPTS} draws rejected" in text
    assert f"4 samples without a valid draw: each of their {MAX_ATTEMPTS} draws" in text
    cls, line = study_failure(u)
    assert cls is InfeasibleError and "none of the 4 samples is valid" in line
    part = summarise(spec, bad[:1], 0, asked=4, lost="the Dask scheduler was lost")
    assert part["partial"] == {"done": 1, "asked": 4, "why": "the Dask scheduler was lost"}
    assert study_failure(part)[0] is InfeasibleError  # none valid still comes first
    assert "PARTIAL: 1 of 4 samples done" in uncertainty_text(part)
