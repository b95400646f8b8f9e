"""Issue 20 item 5: the uncertainty study's P(feasible) against the "within estimate error"
verdict (mdsel/pairs/verdict.py) on the IMA common-unit shortlist.

What is guaranteed and tested (docs/validation.md, "Verdicts within estimate error"): every
unit the study finds uncertain (0 < P(feasible) < 1) is flagged "feasible within estimate
error"; the converse is not guaranteed (a flagged unit fails only when one of its estimates
is moved by about its p90 error, which few samples may never draw), and unflagged units of
this shortlist stay feasible in every sample.
"""

from pathlib import Path

import pytest

from mdsel.case import load_case
from mdsel.select.machine import solve_machine
from mdsel.study.uncertainty import nominal_spec, score_sample, summarise

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = 8


@pytest.fixture(scope="module")
def study():
    ima = load_case(ROOT / "cases" / "ima.yaml").machine_problem()
    res = solve_machine(ima)
    spec = nominal_spec(ima, top=10)
    summary = summarise(spec, [score_sample(ima, spec, 0, k) for k in range(SAMPLES)], 0)
    verdict = {f"{r.motor}+{r.reducer}": r.verdict for r in res.shortlist}
    p = {f"{x['motor']}+{x['reducer']}": x["p_feasible"] for x in summary["shortlist"]}
    return verdict, p


def test_uncertain_units_are_flagged(study):
    verdict, p = study
    assert set(p) == set(verdict)  # the same ten units, the nominal shortlist
    uncertain = [u for u, x in p.items() if 0 < x < 1]
    assert uncertain, "the study found no uncertain unit: the test would prove nothing"
    for u in uncertain:
        assert verdict[u] == "feasible within estimate error", u


def test_unflagged_units_stay_feasible_and_flags_are_the_geared_small_motors(study):
    verdict, p = study
    plain = [u for u, v in verdict.items() if v == "feasible"]
    flagged = [u for u, v in verdict.items() if v == "feasible within estimate error"]
    assert plain and flagged and len(plain) + len(flagged) == len(verdict)
    assert all(p[u] == 1 for u in plain)
    # the flagged units are the SH070 motors on 8GP40 gearboxes: geared up, they run near
    # their estimated top speed (n_max law, p90 91 %: the bound can fall 48 %) or, on A2,
    # near the thermal current limit resting on the estimated P*; the direct drives
    # (SH100, SH140) are not within estimate error
    assert all(u.startswith("SH-0706") and "+8GP40" in u for u in flagged)
    assert all(u.endswith("+direct") for u in plain)
