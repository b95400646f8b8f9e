"""The command line (mdsel/cli.py) through ``mdsel.cli.main``: exit codes and output."""

import json
from pathlib import Path

import pytest

from mdsel.cli import main

ROOT = Path(__file__).resolve().parents[1]


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def strict_json(text):
    def refuse(const):
        raise AssertionError(f"{const} in JSON")

    return json.loads(text, parse_constant=refuse)


NO_LOSS = ROOT / "tests" / "data" / "no_loss"


def test_torque_only_axis_without_loss_data(capsys):
    """SGM7A without R and k_f1, direct drive, a triangular speed profile (±2000 rad/s²)
    against 7.5 N m. By hand, M_RMS = √(7.5² + (J_m α)²) under M_lim = M_n (M_0 = M_n, no
    stall point given): SGM7A-20A 7.516 > 6.36 fails, SGM7A-25A √(7.5² + 0.638²) = 7.527
    ≤ 7.96 is the lowest feasible M_RMS (SGM7A-30A: 7.630)."""
    code, out, err = run(capsys, "axis", NO_LOSS / "torque_only_rms_torque.yaml", "--json")
    assert code == 0, err
    best = strict_json(out)["shortlist"][0]
    assert best["motor"] == "SGM7A-25A"
    assert best["M_rms_Nm"] == pytest.approx((7.5**2 + (3.19e-4 * 2000) ** 2) ** 0.5, rel=1e-3)
    assert best["energy_J"] is None  # not computed (no loss data)
    code, out, err = run(capsys, "axis", NO_LOSS / "torque_only_rms_torque.yaml")
    assert code == 0 and "not computed (no loss data)" in out


@pytest.mark.parametrize(
    ("argv", "why"),
    [
        (["axis", NO_LOSS / "torque_only_energy.yaml"], ""),
        (["axis", NO_LOSS / "torque_only_rms_torque.yaml", "--objective", "energy"], ""),
        (["machine", NO_LOSS / "torque_only_rms_torque.yaml"], "mdsel machine ranks"),
    ],
)
def test_energy_sizing_without_loss_data_is_an_input_error(capsys, argv, why):
    code, out, err = run(capsys, *argv)
    assert code == 3 and out == ""
    assert err.count("\n") == 1 and "Traceback" not in err
    assert "sgm7a_no_loss.csv: SGM7A-15A: R_ohm is not given and no completion rule" in err
    assert why in err


def test_an_outcome_with_a_reason_prints_the_report_then_one_line(capsys, monkeypatch):
    """cli.main hands a command's Outcome on: the report on stdout, the reason as one
    stderr line (whitespace folded), the command's exit code (6: nothing feasible)."""
    from mdsel.commands import Outcome, evaluate

    monkeypatch.setattr(evaluate, "run", lambda args: Outcome.of("the report", "none\n  fits"))
    code, out, err = run(capsys, "evaluate", "x.yaml", "--motor", "M", "--reducer", "R")
    assert (code, out, err) == (6, "the report\n", "mdsel: error: none fits\n")
    monkeypatch.setattr(evaluate, "run", lambda args: Outcome.of("fine"))
    assert run(capsys, "evaluate", "x.yaml", "--motor", "M", "--reducer", "R") == (0, "fine\n", "")


ROOT_CASES = Path(__file__).resolve().parents[1] / "cases"


@pytest.mark.parametrize(
    ("argv", "why"),
    [
        (["axis", "winch_phase_2000.yaml", "--top", "-5"], "argument --top: -5 is outside 1"),
        (["machine", "ima.yaml", "--top", "-3"], "argument --top: -3 is outside 1"),
        (["axis", "winch_phase_2000.yaml", "--top", "0"], "argument --top: 0 is outside"),
        (["axis", "winch_phase_2000.yaml", "--top", "3.5"], "'3.5' is not an integer"),
        (["machine", "ima.yaml", "--uncertainty", "0"], "argument --uncertainty: 0 is outside"),
        (["machine", "ima.yaml", "--uncertainty", "1", "--seed", "-1"], "--seed: -1 is outside"),
        (["machine", "ima.yaml", "--uncertainty", "1", "--workers", "-1"], "--workers: -1"),
        (["axis", "winch_phase_2000.yaml", "--chart", "M2+R6"], "give --html FILE too"),
        (["machine", "ima.yaml", "--chart", "M2+R6"], "give --out DIR too"),
    ],
)
def test_numbers_and_combinations_are_checked_at_parse_time(argv, why, capsys):
    """Issue 23: --top -5 printed 39 rows (a negative slice), --uncertainty 0 and --chart
    without its report were ignored without a word: usage errors (exit 2) now."""
    argv = [argv[0], str(ROOT_CASES / argv[1]), *argv[2:]]
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert why in err and err.startswith("usage: mdsel ") and "Traceback" not in err


HEAVY = ("cvxpy", "scipy.spatial", "scipy.optimize", "matplotlib", "dask", "pandas")


@pytest.mark.parametrize(
    ("module", "allowed"),
    [
        ("mdsel.cli", ()),
        ("mdsel.case", ("pandas",)),  # case loading: catalogs are frames
        # stage 1 needs SLSQP (scipy.optimize, which itself loads scipy.spatial)
        ("mdsel.commands.axis", ("pandas", "scipy.optimize", "scipy.spatial")),
        ("mdsel.commands.machine", ("pandas", "scipy.optimize", "scipy.spatial")),
    ],
)
def test_imports_leave_heavy_modules_to_the_code_that_uses_them(module, allowed):
    """cvxpy (MILP, constrained fits), matplotlib (plots), dask (studies) load on use."""
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[1]
    code = f"import sys, {module}; print(' '.join(m for m in {HEAVY!r} if m in sys.modules))"
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=root,
        env={"PYTHONPATH": str(root)}, check=True,
    ).stdout  # fmt: skip
    assert set(out.split()) <= set(allowed), (module, out)
