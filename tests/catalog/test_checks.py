"""Physically impossible catalogs are refused (issue 11): mdsel/catalog/checks.py on the
values as read, mdsel/catalog/completion.py on the completed model. Each refusal is one
CatalogError (exit code 3, docs/errors.md) naming the file, the line and the column; the
file cases are in tests/data/bad (run through the CLI by tests/test_bad_inputs.py)."""

from pathlib import Path

import pytest

from mdsel.catalog.completion import complete_motors
from mdsel.catalog.io import load_catalog
from mdsel.exceptions import CatalogError

ROOT = Path(__file__).resolve().parents[2]
BAD = ROOT / "tests" / "data" / "bad"
SHIPPED = sorted(p for p in (ROOT / "catalogs").rglob("*.csv") if "incomplete" not in p.parts)


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_every_shipped_catalog_passes_the_physical_checks(path):
    load_catalog(path)  # raises CatalogError on a violation


# (file, what the one line must name: the row, the column, the problem)
REFUSED = {
    "cat_peak_below_rated": ("line 4 (BM3)", "M_max_Nm = 3.5 is below M_n_Nm = 4"),
    "cat_max_speed_below_rated": ("line 3 (BM2)", "column n_max_rpm", "outside its own limit"),
    "cat_max_speed_infinite": ("line 4 (BM3)", "column n_max_rpm", "is infinite"),
    "cat_misspelled_mass": ("line 1, column 'mas_kg'", "did you mean 'mass_kg'?"),
    "cat_stall_below_rated": ("line 2 (BM1)", "M_0_Nm = 0.9 is below M_n_Nm = 1"),
    # needs the completed model: M_lim(ω_n) = 0 by Eq. 19-20, 30 W of iron loss > P* 21.99 W
    "catalog_rated_outside_limit": ("line 3 (BM2)", "M_n_Nm = 2 N m", "M_lim(omega_n) = 0 N m"),
}


@pytest.mark.parametrize("stem", sorted(REFUSED))
def test_impossible_data_is_refused_with_file_line_and_column(stem):
    path = BAD / f"{stem}.csv"
    with pytest.raises(CatalogError) as exc:
        complete_motors(load_catalog(path))
    assert exc.value.exit_code == 3
    text = str(exc.value)
    assert "\n" not in text and f"{stem}.csv" in text
    for part in REFUSED[stem]:
        assert part in text, (part, text)


def test_the_good_twin_of_the_impossible_files_passes():
    """The refused files are cat_good_motors with one value changed: the checks refuse that
    value, not the rest of the table."""
    complete_motors(load_catalog(BAD / "cat_good_motors.csv"))
