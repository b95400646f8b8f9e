"""tools/check_figures.py runs and prints the figures docs/validation.md quotes (its two
cheapest sections, against values worked by hand from the paper's and the vendor's inputs)."""

from __future__ import annotations

import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def figures(*sections: str) -> dict[str, str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    run = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "check_figures.py"), *sections],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
        check=False,
    )
    assert run.returncode == 0, run.stderr[-2000:]
    return dict(re.findall(r"^([^:\n]+): (.*)$", run.stdout, flags=re.M))


def test_sec23_p_star_and_yaskawa_load_torque_by_hand() -> None:
    out = figures("sh100", "vendor")
    # Eq. 17 at stall, Sec. 2.3: d_r R I_0^2 = 1.5 * 1.81 * 6.172^2 = 103.4 W, with
    # I_0 = g^-1(10 N m) of Table 6's law: (1.627 - sqrt(1.627^2 - 4 * 1.1e-3 * 10)) / 2.2e-3
    I_0 = (1.627 - math.sqrt(1.627**2 - 4 * 1.1e-3 * 10)) / (2 * 1.1e-3)
    assert float(out["sh100.currents_A (I_0, I_n, I_2)"].split(",")[0]) == pytest.approx(
        I_0, abs=5e-4
    )
    assert float(out["sh100.P_star_W"]) == pytest.approx(1.5 * 1.81 * I_0**2, abs=0.05)
    # Yaskawa Sec. 2.1.1: mu m g lead / (2 pi eta) / gear = 0.2*250*9.8*0.01/(2 pi 0.9)/2
    T_L = 0.2 * 250 * 9.8 * 0.01 / (2 * math.pi * 0.9) / 2
    assert float(out["vendor.yaskawa_speed.T_L_Nm"]) == pytest.approx(T_L, abs=5e-5)
