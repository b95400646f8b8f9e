"""The package is mypy-clean (configuration: pyproject.toml, [tool.mypy]).

mypy, types-PyYAML and pandas-stubs are in the test extras; the test fails, rather than
skips, where they are missing, so that CI cannot pass without checking the types."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_mdsel_is_mypy_clean():
    res = subprocess.run(
        [sys.executable, "-m", "mypy", "--no-error-summary"],  # files: [tool.mypy] files
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert res.returncode == 0, "mypy reports:\n" + res.stdout + res.stderr
