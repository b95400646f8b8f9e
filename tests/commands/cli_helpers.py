"""Helpers the command tests share: the CLI in process and as a subprocess, strict JSON,
the one-line error."""

import json
import os
import subprocess
import sys
from pathlib import Path

from mdsel.cli import main

ROOT = Path(__file__).resolve().parents[2]
CASES = ROOT / "cases"


def run(capsys, *argv):
    """``mdsel ARGV`` in process: its exit code, stdout and stderr."""
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def run_process(*argv, cwd=ROOT):
    """The CLI as a user runs it: a subprocess, its exit code, stdout and stderr."""
    env = {k: v for k, v in os.environ.items() if k != "MDSEL_DEBUG"}
    env["PYTHONPATH"] = str(ROOT)
    return subprocess.run(
        [sys.executable, "-m", "mdsel.cli", *map(str, argv)],
        cwd=cwd, env=env, capture_output=True, text=True, timeout=600,
    )  # fmt: skip


def strict_json(text):
    """JSON parsed with NaN and Infinity refused."""

    def refuse(const):
        raise AssertionError(f"{const} in JSON")

    return json.loads(text, parse_constant=refuse)


def one_error_line(stderr: str) -> str:
    """The single ``mdsel: error:`` line of stderr."""
    lines = stderr.splitlines()
    assert len(lines) == 1, stderr
    assert lines[0].startswith("mdsel: error: ")
    return lines[0]
