"""Shipped catalogs: found by name from anywhere, listed by ``mdsel catalog list``."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from mdsel.case import load_case
from mdsel.catalog.completion import complete_motors
from mdsel.catalog.io import load_catalog
from mdsel.catalog.listing import shipped_catalogs
from mdsel.catalog.shipped import shipped_dir, shipped_path
from mdsel.exceptions import CaseError

ROOT = Path(__file__).resolve().parents[2]


def test_every_file_of_the_catalogs_folder_is_listed():
    """Independent listing: the top-level folder of the source tree, walked here."""
    expected = sorted(
        p.relative_to(ROOT / "catalogs").with_suffix("").as_posix()
        for p in (ROOT / "catalogs").rglob("*.csv")
    )
    cats = shipped_catalogs()
    assert [c.name for c in cats] == expected
    assert shipped_dir().resolve() == (ROOT / "catalogs").resolve()
    elau = next(c for c in cats if c.name == "elau_sh_forced")
    assert (elau.kind, elau.rows, elau.problem) == ("motor", 10, None)  # Table 5: 10 motors
    assert "Table 5" in elau.source
    premo = next(c for c in cats if c.name.endswith("wittenstein_premo_320v"))
    assert premo.rows is None and "M_n_Nm" in premo.problem


def test_completion_finds_its_reference_family_when_the_file_is_elsewhere(tmp_path):
    for suffix in (".csv", ".yaml"):  # phase_u3 borrows from elau_sh_forced, not copied
        shutil.copy(ROOT / "catalogs" / f"phase_u3_3000rpm{suffix}", tmp_path)
    moved = complete_motors(load_catalog(tmp_path / "phase_u3_3000rpm.csv"))
    here = complete_motors(load_catalog(ROOT / "catalogs" / "phase_u3_3000rpm.csv"))
    assert moved.data.equals(here.data)


def test_a_case_names_shipped_families(tmp_path):
    text = (ROOT / "cases" / "ima.yaml").read_text()
    for path in ("../catalogs/elau_sh_selfcooled.csv", "../catalogs/br_8gp40.csv"):
        assert path in text
        text = text.replace(path, Path(path).stem)
    text = text.replace("../catalogs/br_acoposmulti_5kHz.csv", "br_acoposmulti_5kHz")
    for p in (ROOT / "cases").glob("*"):  # the files the case refers to (axes, profiles)
        if p.is_file() and p.name != "ima.yaml":
            shutil.copy(p, tmp_path)
    (tmp_path / "ima.yaml").write_text(text)
    case = load_case(tmp_path / "ima.yaml")
    ref = load_case(ROOT / "cases" / "ima.yaml")
    assert list(case.candidates.motors.index) == list(ref.candidates.motors.index)
    assert shipped_path("no_such_family") is None
    (tmp_path / "bad.yaml").write_text(text.replace("br_8gp40", "br_8gp4O"))
    with pytest.raises(CaseError, match="no shipped family"):
        load_case(tmp_path / "bad.yaml")


def test_catalog_list_command():
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    p = subprocess.run(
        [sys.executable, "-m", "mdsel.cli", "catalog", "list"],
        capture_output=True,
        text=True,
        env=env,
        cwd=Path("/"),
        timeout=120,
    )
    assert p.returncode == 0, p.stderr
    for c in shipped_catalogs():
        assert c.name in p.stdout
