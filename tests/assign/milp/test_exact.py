"""HiGHS stays off stdout unless asked (file descriptor 1 of a fresh process)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]

SOLVE = """
import numpy as np
from mdsel.assign.milp import fewest_units, tradeoff
feasible = np.array([[1, 1, 0], [0, 1, 1], [1, 0, 1]], bool)
energy = np.array([[1.0, 2.0, 0.0], [0.0, 2.0, 1.0], [1.0, 0.0, 3.0]])
r = fewest_units(feasible, energy, ["M1", "M2", "M3"], [None, None, "G1"], verbose={v})
tradeoff(feasible, energy, ["M1", "M2", "M3"], [None, None, "G1"], verbose={v})
assert r.count == 2
"""


def run(code: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=300
    )


def test_no_solver_output_on_stdout():
    p = run(SOLVE.format(v=False))
    assert p.returncode == 0, p.stderr
    assert p.stdout == ""


def test_verbose_shows_the_solver_log():
    p = run(SOLVE.format(v=True))
    assert p.returncode == 0, p.stderr
    assert "HiGHS" in p.stdout or "MIP" in p.stdout


@pytest.mark.slow
def test_solve_machine_prints_nothing():
    code = (
        "from mdsel.case import load_case\n"
        "from mdsel.select.machine import solve_machine\n"
        f"solve_machine(load_case({str(ROOT / 'cases' / 'ima.yaml')!r}).machine_problem())\n"
    )
    p = run(code)
    assert p.returncode == 0, p.stderr
    assert p.stdout == ""
