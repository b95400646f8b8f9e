"""Typed results (mdsel/results.py): frozen, JSON-safe ``to_dict``, ``to_frame``."""

import json
from pathlib import Path

import numpy as np
import pytest

from mdsel.case import load_case
from mdsel.results import EnergyTerms, PairRecord, PairResult, Violation, to_json
from mdsel.select.pair import evaluate_pair

CASES = Path(__file__).resolve().parents[1] / "cases"


def python_only(x, path="res"):
    """Every leaf is a plain Python scalar (no numpy type leaks into JSON)."""
    if isinstance(x, dict):
        for k, v in x.items():
            assert isinstance(k, str), path
            python_only(v, f"{path}.{k}")
    elif isinstance(x, list):
        for i, v in enumerate(x):
            python_only(v, f"{path}[{i}]")
    else:
        assert x is None or type(x) in (bool, int, float, str), f"{path}: {type(x)}"


@pytest.fixture(scope="module")
def infeasible():
    case = load_case(CASES / "winch_phase_2000.yaml")
    return evaluate_pair(case.axis_problem(), "M1", "R1")


def test_pair_result_holds_the_checks_that_fail(infeasible):
    """M1 + R1 on the 2000 rpm winch: the smallest motor with the smallest ratio; its
    violations are the typed records of the failed checks, each value above its limit."""
    r = infeasible
    assert isinstance(r, PairResult) and isinstance(r.energy, EnergyTerms)
    assert not r.feasible and {"thermal", "peak_torque"} <= {v.constraint for v in r.violations}
    for v in r.violations:
        assert isinstance(v, Violation) and v.value > v.limit, v
    assert r.margins["thermal_Nm"] == pytest.approx(r.M_lim_Nm - r.M_rms_Nm)
    assert r.margins["thermal_Nm"] < 0


def test_to_dict_is_plain_json(infeasible):
    d = infeasible.to_dict()
    python_only(d)
    json.dumps(d, allow_nan=False)
    # the flattened load figures, the renamed peak limit and the margins are there
    assert d["cycle_time_s"] == pytest.approx(141.3188, abs=1e-4)
    assert "M_max_capped_Nm" in d and "M_max_Nm" not in d
    assert d["margins"]["thermal_Nm"] == pytest.approx(d["M_lim_Nm"] - d["M_rms_Nm"])
    assert d["margins"]["thermal_Nm"] < 0 and not d["feasible"]


def test_to_frame_is_one_row_of_scalars(infeasible):
    f = infeasible.to_frame()
    assert len(f) == 1 and f.loc[0, "motor"] == infeasible.motor
    assert "violations" not in f and "energy_J" not in f


def test_optional_fields_are_left_out_when_none():
    r = PairRecord("M1", "R1", np.float64(2.5), 3.0, energy_J=np.nan)
    assert r.to_dict() == {"motor": "M1", "reducer": "R1", "M_n_Nm": 2.5, "beta": 3.0,
                           "energy_J": None}  # fmt: skip
    assert type(r.to_dict()["M_n_Nm"]) is float


def test_to_json_maps_non_finite_to_none():
    assert to_json({"a": np.array([1.0, np.inf]), "b": np.int64(3), "c": np.bool_(True)}) == {
        "a": [1.0, None],
        "b": 3,
        "c": True,
    }
