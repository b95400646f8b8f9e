"""tools/datasheet_stats.py runs on the shipped datasheet families and prints the
figures quoted in docs/datasheet_families.md."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
RAW = ROOT.parent / "shared" / "data" / "datasheets"


@pytest.mark.skipif(not RAW.is_dir(), reason="../shared/data/datasheets not beside the clone")
def test_footnote5_iron_loss_of_the_1ft7044() -> None:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    run = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "datasheet_stats.py")],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
        check=False,
    )
    assert run.returncode == 0, run.stderr[-2000:]
    # Footnote 5 by hand from the 1FT7044-AK7 sheet (catalogs/siemens_1ft7044_ak7.csv):
    # d_r R (I_0^2 - I_n^2) / omega_n = 3 * 0.61 * (5.7^2 - 2.5^2) / (6000 pi/30)
    #                                 = 1.83 * 26.24 / 628.32 = 0.0764 W s/rad
    hit = re.search(r"1FT7044-AK7: datasheet currents\s+k_f1 = ([0-9.]+) W s/rad", run.stdout)
    assert hit, run.stdout[-2000:]
    assert float(hit.group(1)) == pytest.approx(0.0764, abs=5e-5)
