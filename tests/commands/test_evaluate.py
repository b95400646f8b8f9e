"""``mdsel evaluate`` (mdsel/commands/evaluate.py): one pair on one axis, text and JSON."""

from pathlib import Path

import pytest

from mdsel.cli import INTERNAL_ERROR
from tests.commands.cli_helpers import run, strict_json

ROOT = Path(__file__).resolve().parents[2]
CATALOGS = ROOT / "catalogs"


def test_evaluate_json(capsys):
    code, out, err = run(
        capsys, "evaluate", ROOT / "cases/winch_phase_2000.yaml",
        "--motor", "U307F30", "--reducer", "R6", "--json",
    )  # fmt: skip
    assert code == 0, err
    res = strict_json(out)
    assert res["motor"] == "U307F30" and res["reducer"] == "GFL06-i8.400"
    assert res["cycle_time_s"] == pytest.approx(141.32, abs=0.01)
    assert res["beta_speed_limit"] == pytest.approx(8.57, abs=0.02)
    assert res["feasible"] is True


def test_evaluate_text_by_paper_labels(capsys):
    code, out, err = run(
        capsys, "evaluate", ROOT / "cases/winch_phase_2000.yaml", "--motor", "M1",
        "--reducer", "R1",
    )  # fmt: skip
    assert code == 0, err
    assert "U307F20" in out and "GFL06-i3.675" in out
    assert "feasible: NO" in out and "violated thermal" in out


def test_evaluate_unknown_motor_is_one_line(capsys):
    code, out, err = run(
        capsys, "evaluate", ROOT / "cases/winch_phase_2000.yaml", "--motor", "U307F31",
        "--reducer", "R6",
    )  # fmt: skip
    assert code not in (0, INTERNAL_ERROR)
    assert out == "" and err.count("\n") == 1 and "U307F30" in err  # the closest name
    assert "Traceback" not in err
