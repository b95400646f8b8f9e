"""``mdsel catalog show/list/check`` (mdsel/commands/catalog.py): every shipped family
loads, completes and prints with provenance; a bad file is one line."""

from pathlib import Path

import pytest

from mdsel.cli import INTERNAL_ERROR
from tests.commands.cli_helpers import run, strict_json

ROOT = Path(__file__).resolve().parents[2]
CATALOGS = ROOT / "catalogs"

# the paper's tables and the one complete datasheet family: these load and complete
COMPLETE = {
    "motor": [
        "elau_sh_selfcooled", "elau_sh_forced", "phase_u3_2000rpm", "phase_u3_3000rpm",
        "br_8lsa_3000rpm", "siemens_1ft7044_ak7",
    ],
    "reducer": ["lenze_gfl06", "br_8gp40"],
    "inverter": ["br_acoposmulti_5kHz", "br_acoposmulti_10kHz"],
}  # fmt: skip
KEYS = {
    "motor": ["R_ohm", "k_t1", "k_t2", "k_f1", "k_f2", "P_star_W", "J_m_kgm2", "I_max_A",
              "M_max_Nm", "omega_max_rad_s"],
    "reducer": ["beta", "J_r_kgm2", "eta_dir", "eta_inv"],
    "inverter": ["k_i0", "k_i1", "k_i2"],
}  # fmt: skip
ALL = [(kind, stem) for kind, stems in COMPLETE.items() for stem in stems]


@pytest.mark.parametrize("kind, stem", ALL, ids=[s for _, s in ALL])
def test_catalog_show_json(capsys, kind, stem):
    code, out, err = run(capsys, "catalog", "show", "--json", CATALOGS / f"{stem}.csv")
    assert code == 0, err
    cat = strict_json(out)
    assert cat["kind"] == kind and cat["components"]
    for comp in cat["components"]:
        params = comp["parameters"]
        for key in KEYS[kind]:
            assert key in params, (comp["name"], key)
            assert isinstance(params[key]["value"], float)
            assert params[key]["provenance"].startswith(
                ("datasheet", "paper:", "derived:", "estimated:")
            ), (comp["name"], key)


def test_catalog_show_json_labels_and_provenance(capsys):
    code, out, _ = run(capsys, "catalog", "show", "--json", CATALOGS / "phase_u3_2000rpm.csv")
    assert code == 0
    comps = {c["name"]: c for c in strict_json(out)["components"]}
    m2 = comps["U307F30"]
    assert m2["label"] == "M2"
    assert m2["parameters"]["M_n_Nm"] == {"value": 42.5, "provenance": "paper:Table 4"}
    assert m2["parameters"]["R_ohm"]["provenance"].startswith("estimated:phase_u3(")
    assert m2["parameters"]["J_m_kgm2"]["value"] == pytest.approx(20e-4)  # SI


@pytest.mark.parametrize("kind, stem", ALL, ids=[s for _, s in ALL])
def test_catalog_show_table(capsys, kind, stem):
    code, out, err = run(capsys, "catalog", "show", CATALOGS / f"{stem}.csv")
    assert code == 0, err
    assert out.startswith(stem) and f"({kind}s," in out
    assert "units: SI" in out


def test_catalog_show_table_marks_estimates(capsys):
    _, out, _ = run(capsys, "catalog", "show", CATALOGS / "phase_u3_2000rpm.csv")
    assert "* estimated (" in out and "phase_u3(" in out
    _, out, _ = run(capsys, "catalog", "show", CATALOGS / "siemens_1ft7044_ak7.csv")
    assert "(no estimated values)" in out


@pytest.mark.parametrize("kind, stem", ALL, ids=[s for _, s in ALL])
def test_catalog_check_ok(capsys, kind, stem):
    code, out, err = run(capsys, "catalog", "check", CATALOGS / f"{stem}.csv")
    assert code == 0, err
    assert ": OK" in out and f" {kind}s, " in out


def test_catalog_check_every_shipped_file_answers_cleanly(capsys):
    """Families without a completion rule (most datasheet families) fail with one line
    naming what is missing; nothing is an internal error."""
    for path in sorted(CATALOGS.glob("*.csv")):
        code, out, err = run(capsys, "catalog", "check", path)
        if code == 0:
            assert ": OK" in out
        else:
            assert code != INTERNAL_ERROR and err.startswith("mdsel: error: "), (path.name, err)
            assert err.count("\n") == 1 and path.name in err


def test_catalog_check_missing_file(capsys, tmp_path):
    code, _, err = run(capsys, "catalog", "check", tmp_path / "none.csv")
    assert code not in (0, INTERNAL_ERROR) and "file not found" in err


def test_catalog_list_names_the_shipped_catalogs(capsys):
    code, out, err = run(capsys, "catalog", "list")
    assert code == 0 and err == ""
    for stem in ("elau_sh_selfcooled", "br_8gp40", "br_acoposmulti_5kHz"):
        assert stem in out
    assert "per maker" in out and out.rstrip().splitlines()[-1].startswith("total")
