"""Every exit code of docs/errors.md, produced by the CLI as a real process (issue 11).

One case per code (more for 2, 6 and 8), each a real bad input run by ``python -m mdsel.cli``;
the documented table must list exactly the codes the code can return
(``mdsel/exceptions.py``, ``mdsel/cli.py``) and every one of them must have a case here.

Two codes cannot be reached by a well-formed input, by design, so their failure is
injected into the real process (``python -c``, then ``mdsel.cli.main``): 7, a solver
that returns no solution (``run_highs`` answering ``user_limit``, what HiGHS answers at
its time limit; the CLI sets no time limit), and 70, a bug (``load_case`` raising a
TypeError). 130 and 143 are a SIGINT and a SIGTERM sent while ``--out`` is written.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BAD = ROOT / "tests" / "data" / "bad"
SMALL = ROOT / "tests" / "data" / "out" / "machine_small.yaml"
HEAVY = ROOT / "tests" / "data" / "exit" / "nothing_feasible.yaml"  # axis "heavy": no pair
ENV = {**{k: v for k, v in os.environ.items() if k != "MDSEL_DEBUG"}, "PYTHONPATH": str(ROOT)}
EVAL = ["--motor", "M2", "--reducer", "R6"]

INJECT = {  # code run in the process before mdsel.cli.main (the failure it injects)
    "solver": (
        "import mdsel.assign.milp.exact as x\n"
        "x.run_highs = lambda *a, **k: x.Solve('user_limit', None)\n"
    ),
    "bug": (
        "import mdsel.case as c\n"
        "def load_case(*a, **k):\n"
        "    raise TypeError('injected bug')\n"
        "c.load_case = load_case\n"
    ),
    # the bundle stays half written for a minute, so a signal always lands mid-write
    # (without it a small bundle could be complete before the signal arrived)
    "slow_write": (
        "import time\n"
        "import mdsel.outdir as o\n"
        "_write_folder = o.write_folder\n"
        "def write_folder(out, fill, command=''):\n"
        "    return _write_folder(out, lambda tmp: (fill(tmp), time.sleep(60)), command)\n"
        "o.write_folder = write_folder\n"
    ),
}

# (id, code, argv, injected failure or None, substring of the one stderr line)
CASES = [
    ("ok", 0, ["evaluate", "case_good.yaml", *EVAL], None, None),
    ("usage", 2, ["evaluate", "case_good.yaml", "--motor", "M2"], None, "required: --reducer"),
    (
        "input",
        2,
        ["machine", str(SMALL), "--max-units", "-1"],
        None,
        "max_units must be a non-negative integer",
    ),
    ("catalog", 3, ["catalog", "check", "cat_unknown_unit.csv"], None, "unknown unit 'kgmm2'"),
    ("case", 4, ["evaluate", "case_fs_mismatch.yaml", *EVAL], None, "f_s_Hz 10000"),
    ("profile", 5, ["evaluate", "case_profile_not_periodic.yaml", *EVAL], None, "not periodic"),
    (
        "max_units_0",
        6,
        ["machine", str(SMALL), "--max-units", "0"],
        None,
        "the least possible is 1",
    ),
    (
        "axis_nothing_feasible",
        6,
        ["axis", str(HEAVY), "--axis", "heavy"],
        None,
        "binding: drive current",
    ),
    ("machine_axis_undrivable", 6, ["machine", str(HEAVY)], None, "no unit can drive axis heavy"),
    ("solver", 7, ["machine", str(SMALL)], "solver", "(solver status: user_limit)"),
    ("out_under_a_file", 8, ["machine", str(SMALL), "--out", "{file}/sub"], None, "is a file"),
    (
        "plot_extension",
        8,
        ["axis", str(SMALL), "--axis", "a1", "--plot", "x.nothing"],
        None,
        "ending in .png",
    ),
    ("internal", 70, ["evaluate", "case_good.yaml", *EVAL], "bug", "injected bug"),
]


def run(argv, cwd, inject=None, **kw):
    if inject is None:
        cmd = [sys.executable, "-m", "mdsel.cli", *argv]
    else:
        code = f"{INJECT[inject]}import sys\nfrom mdsel.cli import main\nsys.exit(main({argv!r}))\n"
        cmd = [sys.executable, "-c", code]
    return subprocess.Popen(
        cmd, cwd=cwd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw
    )


PENDING: dict[str, str] = {}  # ident -> reason, for a code not yet produced (strict xfail)


def _params():
    return [
        pytest.param(
            code,
            argv,
            inject,
            part,
            id=f"{code}-{ident}",
            marks=[pytest.mark.xfail(strict=True, reason=PENDING[ident])]
            if ident in PENDING
            else [],
        )
        for ident, code, argv, inject, part in CASES
    ]


@pytest.mark.parametrize(("code", "argv", "inject", "part"), _params())
def test_exit_code_through_the_cli(code, argv, inject, part, tmp_path):
    (tmp_path / "file").write_text("keep")
    argv = [a.replace("{file}", str(tmp_path / "file")) for a in argv]
    p = run(argv, BAD if "{file}" not in " ".join(argv) else tmp_path, inject)
    out, err = p.communicate(timeout=600)
    assert p.returncode == code, err
    assert "Traceback" not in err
    if code == 0:
        assert err == "" and out
        return
    if code != 6:  # nothing feasible: the report of what was computed is still printed
        assert out == ""
    if code == 2 and "required" in part:  # argparse: its usage line, then the error
        assert err.splitlines()[-1].endswith(part)
        return
    assert err.count("\n") == 1, err
    prefix = "mdsel: internal error: " if code == 70 else "mdsel: error: "
    assert err.startswith(prefix) and part in err
    assert (tmp_path / "file").read_text() == "keep"


@pytest.mark.parametrize(
    ("sig", "code", "line"),
    [(signal.SIGINT, 130, "mdsel: interrupted\n"), (signal.SIGTERM, 143, "mdsel: terminated\n")],
)
def test_signal_while_writing_out(sig, code, line, tmp_path):
    # a shell without job control starts background jobs with SIGINT ignored, and Python
    # then keeps it ignored: give the child the default disposition, as a terminal would
    p = run(
        ["machine", str(SMALL), "--out", "bundle"],
        tmp_path,
        "slow_write",
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    deadline = time.monotonic() + 300
    hidden = []
    while not hidden and p.poll() is None and time.monotonic() < deadline:
        hidden = [q for q in tmp_path.iterdir() if ".mdsel-" in q.name]
        time.sleep(0.005)
    assert hidden, "the run ended before its temporary folder was seen"
    p.send_signal(sig)
    _, err = p.communicate(timeout=120)
    assert (p.returncode, err) == (code, line)
    assert list(tmp_path.iterdir()) == []  # nothing left behind


def documented_codes() -> set[int]:
    """The codes of the first table of docs/errors.md (rows ``| code | class | ...``,
    before its first ``##`` section)."""
    text = (ROOT / "docs" / "errors.md").read_text(encoding="utf-8").split("\n## ")[0]
    return {int(m) for m in re.findall(r"^\|\s*(\d+)\s*\|", text, flags=re.M)}


def test_the_documented_codes_are_the_codes_of_the_code():
    import mdsel.exceptions as ex
    from mdsel import cli

    raised = {
        c.exit_code
        for c in vars(ex).values()
        if isinstance(c, type) and issubclass(c, ex.MdselError) and c is not ex.MdselError
    }
    returned = {0, 2, cli.INTERNAL_ERROR, 130, cli.TERMINATED}  # success, argparse, main()
    documented = documented_codes()
    assert documented - {1} == raised | returned  # 1: the base class, never raised alone
    tested = {code for _, code, *_ in CASES} | {130, 143}
    assert documented - {1} == tested
