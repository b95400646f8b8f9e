"""Catalog patterns in case files (mdsel/case.py, docs/case_format.md "Many families at
once"): a glob names the files of the key's kind; no match is one clear CaseError."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from mdsel.case import load_case
from mdsel.exceptions import CaseError

CATALOGS = Path(__file__).resolve().parents[1] / "catalogs"
AXES = """axes:
  - name: a
    load:
      type: linkage
      t_c_s: 0.13333333333333333
      motion: {law: cycloidal, rise: 0.4, dwell_high: 0.1, return: 0.4, stroke_rad: 2.0}
      J_kgm2: 0.0001
      eta_dir: 0.9
      eta_inv: 0.9
"""


@pytest.fixture
def folder(tmp_path):
    cats = tmp_path / "cats"
    cats.mkdir()
    for fam in ("yaskawa_sgm7j_200v", "yaskawa_sgmah_200v", "lenze_gfl06"):
        for ext in (".csv", ".yaml"):
            shutil.copy(CATALOGS / f"{fam}{ext}", cats / f"{fam}{ext}")
    return tmp_path


def _case(folder: Path, motors: str, reducers: str) -> Path:
    p = folder / "case.yaml"
    p.write_text(
        f"catalogs:\n  motors: {motors}\n  reducers: {reducers}\n  direct_drive: true\n"
        f"objective: rated_torque\n{AXES}",
        encoding="utf-8",
    )
    return p


def test_one_pattern_serves_both_keys_by_kind(folder):
    case = load_case(_case(folder, "cats/*.csv", "cats/*.csv"))
    assert sorted(case.candidates.motors["family"].unique()) == [
        "yaskawa_sgm7j_200v", "yaskawa_sgmah_200v",
    ]  # fmt: skip
    fams = set(case.candidates.reducers["family"])
    assert fams == {"lenze_gfl06", "direct drive"}
    # 7 + 6 motors (the sheets), 27 Lenze ratios + direct drive
    assert case.candidates.n_pairs == (7 + 6) * (27 + 1)


def test_a_pattern_and_a_list_of_paths_give_the_same_candidates(folder):
    a = load_case(_case(folder, "cats/yaskawa_*.csv", "cats/lenze_gfl06.csv"))
    b = load_case(
        _case(folder, "[cats/yaskawa_sgm7j_200v.csv, cats/yaskawa_sgmah_200v.csv]",
              "cats/lenze_gfl06.csv")
    )  # fmt: skip
    assert list(a.candidates.motors.index) == list(b.candidates.motors.index)


@pytest.mark.parametrize(
    ("motors", "words"),
    [
        ("cats/nope_*.csv", "matches no catalog file"),
        ("cats/lenze_*.csv", "matches no motor catalog"),  # files, but of another kind
    ],
)
def test_a_pattern_without_a_catalog_of_its_kind_is_one_error(folder, motors, words):
    with pytest.raises(CaseError, match=words) as exc:
        load_case(_case(folder, motors, "cats/lenze_gfl06.csv"))
    assert "catalogs.motors" in str(exc.value) and "\n" not in str(exc.value)
