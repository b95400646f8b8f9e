"""The bad-input corpus (tests/data/bad, table EXPECTED.yaml): every bad input is one clear line.

Each entry runs ``mdsel.cli.main(argv)`` from the corpus folder and must give the documented
exit code (docs/errors.md), exactly one stderr line ``mdsel: error: …`` with every expected
substring (the file, the line/key, the problem), no traceback — and never 70, the code of
an unhandled exception. A few run once more as a real subprocess.

``--out DIR`` ("nothing half-written") is not tested here: ``evaluate`` and ``catalog
check`` write nothing.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from mdsel.cli import INTERNAL_ERROR, main

BAD = Path(__file__).parent / "data" / "bad"
ENTRIES = yaml.safe_load((BAD / "EXPECTED.yaml").read_text(encoding="utf-8"))
BY_ID = {e["id"]: e for e in ENTRIES}
CODES = {0, 2, 3, 4, 5, 6, 7}


def run_main(argv, capsys, monkeypatch):
    monkeypatch.chdir(BAD)
    monkeypatch.delenv("MDSEL_DEBUG", raising=False)
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def check_stderr(entry, code, err):
    assert code == entry["code"], f"{entry['id']}: exit {code}, expected {entry['code']}: {err}"
    assert code != INTERNAL_ERROR
    assert "Traceback" not in err
    if entry["code"] == 0:
        assert err == ""
        return
    lines = err.splitlines()
    assert len(lines) == 1, f"{entry['id']}: {len(lines)} stderr lines: {err!r}"
    assert err.endswith("\n")
    line = lines[0]
    assert line.startswith("mdsel: error: "), line
    for part in entry["contains"]:
        assert part in line, f"{entry['id']}: {part!r} not in {line!r}"


def test_corpus_table_is_consistent():
    ids = [e["id"] for e in ENTRIES]
    assert len(ids) == len(set(ids))
    bad = [e for e in ENTRIES if e["code"] != 0]
    assert len(bad) >= 45
    for e in ENTRIES:
        assert set(e) == {"id", "argv", "code", "contains"}, e["id"]
        assert e["code"] in CODES, e["id"]
        assert e["argv"][0] in ("evaluate", "catalog"), e["id"]
        assert e["code"] == 0 or e["contains"], e["id"]
    # every file set of the corpus is run by some entry (directly or through a case file)
    named = {a for e in ENTRIES for a in e["argv"]}
    text = "".join(p.read_text(errors="ignore") for p in BAD.glob("case_*.yaml") if p.is_file())
    for p in BAD.iterdir():
        if p.name == "EXPECTED.yaml" or p.suffix not in (".csv", ".yaml"):
            continue
        stem_csv = p.with_suffix(".csv").name
        assert p.name in named or stem_csv in named or p.name in text, f"{p.name} is not used"


@pytest.mark.parametrize("entry", ENTRIES, ids=[e["id"] for e in ENTRIES])
def test_bad_input_gives_one_clear_line(entry, capsys, monkeypatch):
    code, out, err = run_main(entry["argv"], capsys, monkeypatch)
    check_stderr(entry, code, err)
    if entry["code"] != 0:
        assert out == ""  # nothing half-printed on stdout either


SUBPROCESS = [
    "cat_unknown_unit",
    "case_fs_not_a_number",
    "case_profile_not_periodic",
    "case_misspelled_load_key",
]


@pytest.mark.parametrize("ident", SUBPROCESS)
def test_bad_input_in_a_real_process(ident):
    entry = BY_ID[ident]
    env = {k: v for k, v in os.environ.items() if k != "MDSEL_DEBUG"}
    proc = subprocess.run(
        [sys.executable, "-m", "mdsel.cli", *entry["argv"]],
        cwd=BAD,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    check_stderr(entry, proc.returncode, proc.stderr)
    assert proc.stdout == ""


def test_debug_mode_shows_the_traceback(capsys, monkeypatch):
    """MDSEL_DEBUG=1 re-raises: the developer gets the exception, not the line."""
    from mdsel.exceptions import CatalogError

    monkeypatch.chdir(BAD)
    monkeypatch.setenv("MDSEL_DEBUG", "1")
    with pytest.raises(CatalogError, match="unknown unit"):
        main(["catalog", "check", "cat_unknown_unit.csv"])
