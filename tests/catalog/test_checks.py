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


def test_stall_current_below_the_laws_rated_current_is_refused(tmp_path):
    """A stall current I_0 = 1 A given with the law k_t1 = 0.8 N m/A (k_t2 = 0): the law's
    rated current is g⁻¹(M_n) = 1/0.8 = 1.25 A (Eq. 8), so the rated point lies outside
    the continuous-service limit; refused after completion, naming the line and columns."""
    (tmp_path / "m.csv").write_text(
        "name,M_n_Nm,n_n_rpm,n_max_rpm,J_m_kgcm2,mass_kg,I_0_A,M_max_Nm,k_t1_NmA,k_t2_NmA2,R_ohm\n"
        "BM1,1.0,3000,6000,0.5,1.5,1.0,3.0,0.8,0,4.0\n"
    )
    (tmp_path / "m.yaml").write_text("kind: motor\nfamily: m\n")
    with pytest.raises(CatalogError) as exc:
        complete_motors(load_catalog(tmp_path / "m.csv"))
    text = str(exc.value)
    for part in ("m.csv", "line 2 (BM1)", "I_0_A = 1 A", "g^-1(M_n) = 1.25 A", "M_n_Nm = 1 N m"):
        assert part in text, (part, text)
