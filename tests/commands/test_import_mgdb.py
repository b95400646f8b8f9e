"""``mdsel catalog import-mgdb DIR --out OUT`` (mdsel/commands/import_mgdb.py): the summary,
and --out written like every output of mdsel (mdsel/outdir.py): a new folder or one mdsel
made, atomically, never over the user's files."""

import json
from pathlib import Path

import pytest

from mdsel.outdir import MANIFEST
from tests.commands.cli_helpers import run

SMALL = Path(__file__).resolve().parents[1] / "data" / "mgdb_small"


def test_summary_and_files(capsys, tmp_path):
    out = tmp_path / "out"
    code, text, err = run(capsys, "catalog", "import-mgdb", SMALL, "--out", out)
    assert code == 0, err
    assert "tiny_motors" in text and "7 compatible pairs" in text and "wrote 5 files" in text
    assert (out / "tiny_compatibility.csv").is_file()
    listed = json.loads((out / MANIFEST).read_text())
    assert listed["command"] == "import-mgdb"
    assert sorted(f["name"] for f in listed["files"]) == sorted(
        p.name for p in out.iterdir() if p.name != MANIFEST
    )


def test_rerun_replaces_its_own_folder(capsys, tmp_path):
    out = tmp_path / "out"
    assert run(capsys, "catalog", "import-mgdb", SMALL, "--out", out)[0] == 0
    before = sorted(p.name for p in out.iterdir())
    assert run(capsys, "catalog", "import-mgdb", SMALL, "--out", out)[0] == 0
    assert sorted(p.name for p in out.iterdir()) == before
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporaries


@pytest.mark.parametrize("what", ["user file", "empty folder", "file"])
def test_never_writes_over_the_users_files(capsys, tmp_path, what):
    out = tmp_path / "out"
    if what == "file":
        out.write_text("keep")
    else:
        out.mkdir()
        if what == "user file":
            (out / "thesis.tex").write_text("keep")
    code, text, err = run(capsys, "catalog", "import-mgdb", SMALL, "--out", out)
    assert code == 8 and text == ""
    assert err.startswith("mdsel: error: ") and err.count("\n") == 1 and str(out) in err
    if what == "file":
        assert out.read_text() == "keep"
    else:
        assert [p.name for p in out.iterdir()] == (["thesis.tex"] if what == "user file" else [])


def test_bad_source_writes_nothing(capsys, tmp_path):
    bad = tmp_path / "src"
    bad.mkdir()
    (bad / "tiny_motors.csv").write_text(
        (SMALL / "tiny_motors.csv")
        .read_text()
        .replace("TM_B,Tiny,B,BLDC,48", "TM_B,Tiny,B,BLDC,4x8")
    )
    (bad / "tiny_gearboxes.csv").write_text((SMALL / "tiny_gearboxes.csv").read_text())
    out = tmp_path / "out"
    code, _, err = run(capsys, "catalog", "import-mgdb", bad, "--out", out)
    assert code == 3 and "'4x8' is not a number" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["src"]  # no out, no temporaries
