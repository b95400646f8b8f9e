"""mdsel/keys.py: bounded reading, YAML limits, duplicate keys, hints (issue 11)."""

import os
import time
from pathlib import Path

import pytest

from mdsel import keys
from mdsel.cli import main
from mdsel.exceptions import CaseError, CatalogError, InputError, ProfileError
from mdsel.keys import closest, number_hint, parse_yaml, read_text

BAD = Path(__file__).parent / "data" / "bad"


def test_alias_bomb_is_refused_before_it_is_built():
    text = (BAD / "case_yaml_alias_bomb.yaml").read_text()
    t0 = time.perf_counter()
    with pytest.raises(CaseError, match=r"name: expands \(through aliases\)"):
        parse_yaml(text, "bomb.yaml")
    assert time.perf_counter() - t0 < 5  # generous: today it fails in milliseconds


def test_aliases_within_the_limit_and_merge_keys_still_work():
    doc = parse_yaml("base: &b {x: 1, y: 2}\nd: {<<: *b, x: 3}\ne: [*b, *b]\n", "m.yaml")
    assert doc["d"] == {"x": 3, "y": 2}  # an explicit key overrides a merged one
    assert doc["e"] == [{"x": 1, "y": 2}] * 2


def test_duplicate_key_in_a_nested_mapping_names_both_lines():
    with pytest.raises(CaseError, match=r"line 3: key 'n_starts' is given twice \(first on line 2"):
        parse_yaml("optimizer:\n  n_starts: 4\n  n_starts: 8\n", "c.yaml")


def test_yaml_text_over_the_limit(monkeypatch):
    monkeypatch.setattr(keys, "MAX_YAML_CHARS", 100)
    with pytest.raises(CatalogError, match="the limit is 100"):
        parse_yaml("a: " + "x" * 200, "s.yaml", CatalogError)


def test_depth_limit_names_the_key():
    with pytest.raises(CaseError, match=r"a\.b: nested more than 64 levels"):
        parse_yaml("a: {b: " + "[" * 70 + "]" * 70 + "}", "c.yaml")


def test_a_huge_file_is_refused_before_it_is_read(tmp_path):
    """A sparse 10 GiB file (no disk used): the size is checked before reading a byte."""
    f = tmp_path / "huge.csv"
    with open(f, "wb") as fh:
        fh.truncate(10 * 2**30)
    t0 = time.perf_counter()
    with pytest.raises(ProfileError, match=r"the file is 1.02e\+04 MiB; the limit is 64 MiB"):
        read_text(f, ProfileError)
    assert time.perf_counter() - t0 < 5


def test_symlink_loop_as_a_file(tmp_path):
    loop = tmp_path / "loop.csv"
    os.symlink(loop, loop)
    with pytest.raises(CatalogError, match="symlink loop"):
        read_text(loop, CatalogError)


def test_symlink_loop_as_a_catalog_in_the_cli(tmp_path, capsys):
    loop = tmp_path / "loop.csv"
    os.symlink(loop, loop)
    case = tmp_path / "case.yaml"
    case.write_text(
        "catalogs: {motors: loop.csv}\naxes: [{name: a, load: {type: motion, J_kgm2: 1, "
        "segments: [{kind: rise, duration_s: 1, stroke_rad: 1}]}}]\n"
    )
    assert main(["catalog", "check", str(loop)]) == 3
    assert "symlink loop" in capsys.readouterr().err
    assert main(["evaluate", str(case), "--motor", "x", "--reducer", "direct"]) == 4
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "loop.csv" in err and "not a usable path" in err


def test_number_hint():
    assert number_hint("1e6") == " (YAML reads '1e6' as text: write 1.0e+6)"
    assert number_hint("-2.5E-3") == " (YAML reads '-2.5E-3' as text: write -2.5e-3)"
    assert number_hint("M2") == number_hint(3.0) == ""


def test_closest_prefers_a_prefix_then_spelling():
    names = ["GFL06-i6.450", "GFL06-i45.963", "GFL06-i4.000"]
    assert closest("GFL06-i45", names) == "; did you mean 'GFL06-i45.963'?"
    assert closest("GFL06-i6.45", names) == "; did you mean 'GFL06-i6.450'?"
    assert closest("manufacterer", ["manufacturer", "family"]) == "; did you mean 'manufacturer'?"
    assert closest("zzz", names) == ""


def test_load_case_without_a_path_is_a_case_error():
    from mdsel.case import load_case

    for bad in (None, "", 3):
        with pytest.raises(CaseError, match="needs the path of a case file"):
            load_case(bad)


def test_unknown_objective_through_the_api_is_an_input_error():
    from mdsel.case import load_case
    from mdsel.select.axis import solve_axis
    from mdsel.select.machine import solve_machine

    case = load_case(BAD / "case_good.yaml")
    with pytest.raises(InputError, match="objective 'bogus' is not one of"):
        solve_axis(case.axis_problem(), objective="bogus")
    with pytest.raises(InputError, match="did you mean 'energy'"):
        solve_machine(case.machine_problem(), objective="enrgy")


def test_csv_profile_sample_count_is_bounded_before_parsing(tmp_path, monkeypatch):
    from mdsel.load import csvprofile

    monkeypatch.setattr(csvprofile, "MAX_SAMPLES", 1000)
    f = tmp_path / "p.csv"
    f.write_text("t_s,omega_l_rad_s,L_Nm\n" + "".join(f"{i},0,0\n" for i in range(1001)))
    with pytest.raises(ProfileError, match="1,001 samples; the limit is 1,000"):
        csvprofile.read_csv_profile(f)


def test_hypothesis_is_derandomized_by_default():
    from hypothesis import settings

    if os.environ.get("HYPOTHESIS_PROFILE", "ci") == "ci":
        assert settings().derandomize and settings().database is None
