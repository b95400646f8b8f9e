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
