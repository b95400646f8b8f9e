"""MGDB import (mdsel/catalog/mgdb.py) and compatibility lists (mdsel/catalog/compat.py).

The real MGDB CSVs are read from ../shared/data/mgdb beside the repository (never copied
into it); those tests are skipped when the folder is absent. The hand-made files in
tests/data/mgdb_small (vendor "tiny") cover the rules row by row (see their README).
"""

import math
from pathlib import Path

import numpy as np
import pytest

from mdsel.catalog.compat import load_compatibility, read_compatibility, write_compatibility
from mdsel.catalog.io import PROVENANCE, load_catalog
from mdsel.catalog.mgdb import (
    DT_EFF_K,
    ENV_VAR,
    compatibility_rows,
    datasheet,
    import_mgdb,
    resolve_mgdb_dir,
    write_mdsel,
)
from mdsel.exceptions import CaseError, CatalogError

ROOT = Path(__file__).resolve().parents[2]
MGDB = ROOT.parent / "shared" / "data" / "mgdb"
SMALL = ROOT / "tests" / "data" / "mgdb_small"

needs_mgdb = pytest.mark.skipif(
    not (MGDB / "maxon_motors.csv").is_file(),
    reason=f"MGDB CSVs not found at {MGDB} (the shared data folder beside the checkout)",
)

MAXON = datasheet("maxon")
FAULHABER = datasheet("faulhaber")


@pytest.fixture(scope="module")
def mgdb():
    return import_mgdb(MGDB, ["maxon", "faulhaber"])


@pytest.fixture(scope="module")
def tiny():
    return import_mgdb(SMALL)


# --- the real MGDB ---------------------------------------------------------------------------


@needs_mgdb
def test_mgdb_counts(mgdb):
    rep = mgdb.report
    assert set(mgdb) == {
        "maxon_motors",
        "maxon_gearboxes",
        "faulhaber_motors",
        "faulhaber_gearboxes",
    }
    assert rep.read == {
        "maxon_motors": 640,
        "maxon_gearboxes": 1897,
        "faulhaber_motors": 237,
        "faulhaber_gearboxes": 644,
    }
    assert {f: len(c) for f, c in mgdb.items()} == {
        "maxon_motors": 640,
        "maxon_gearboxes": 1897,
        "faulhaber_motors": 237,
        "faulhaber_gearboxes": 613,
    }
    # the 31 Faulhaber gearboxes without an efficiency are the only rows left out
    assert len(rep.skipped) == 31
    assert rep.reasons() == {"efficiency missing or not in (0, 1]": 31}
    assert all(s.line >= 2 and s.key.startswith("FH_") for s in rep.skipped)
    assert rep.notes["faulhaber_gearboxes: direction -1 (output reversed; kept)"] == 37
    for c in mgdb.values():
        assert c.meta["sorted"] is False
        assert c.data.index.is_unique


@needs_mgdb
def test_mgdb_compatible_pairs(mgdb):
    maxon, faulhaber = mgdb.compat["maxon"], mgdb.compat["faulhaber"]
    assert maxon.matrix.shape == (640, 1897) and faulhaber.matrix.shape == (237, 613)
    assert maxon.n_pairs == 60143
    assert faulhaber.n_pairs == 24247  # 24646 before dropping the 31 gearboxes
    assert maxon.n_pairs + faulhaber.n_pairs == pytest.approx(85_000, rel=0.01)
    # MGDB 215cacc has no unknown keys; 84 Faulhaber prefixes match only dropped gearboxes
    for c in (maxon, faulhaber):
        assert not c.unknown_motors and not c.unmatched and not c.dropped_motor_lines
    assert len(faulhaber.dropped_fields) == 84
    # the raw lists, read strictly against the raw keys, give the same pairs for Maxon
    raw = read_compatibility(
        MGDB / "maxon_compatibility.csv", mgdb.motor_names("maxon"), mgdb.reducer_names("maxon")
    )
    assert raw.n_pairs == 60143 and (raw.matrix == maxon.matrix).all()


@needs_mgdb
def test_mgdb_maxon_motor_spot_values(mgdb):
    # MM_597974: BLDC, 30 V, k_t 0.136, R 0.28, inertia 5.1e-4, omega_nl 217.817, I_nl 0.493,
    # I_nom 10.5, max_int_speed 523.599, Rth 0.848 + 0.867
    cat = mgdb["maxon_motors"]
    m, p = cat.data.loc["MM_597974"], cat.prov.loc["MM_597974"]
    assert m["k_t1"] == 0.136 and m["k_T_NmA"] == 0.136 and m["k_t2"] == 0.0
    assert m["R_ohm"] == 0.28 and m["d_r"] == 1.0
    assert m["J_m_kgm2"] == 5.1e-4 and m["mass_kg"] == 0.98
    assert m["I_n_A"] == 10.5 and m["I_0_A"] == 10.5
    assert m["M_n_Nm"] == pytest.approx(0.136 * 10.5, rel=1e-12)
    assert m["omega_n_rad_s"] == pytest.approx(217.817090648892 - 0.28 * 10.5 / 0.136, rel=1e-12)
    assert m["P_star_W"] == pytest.approx(0.28 * 10.5**2, rel=1e-12)  # Eq. 17, d_r = 1
    assert m["I_max_A"] == pytest.approx(3 * 10.5)  # below V/R = 107 A
    assert m["M_max_Nm"] == pytest.approx(0.136 * 31.5)
    assert m["omega_max_rad_s"] == pytest.approx(5000 * math.pi / 30)
    assert m["d_m"] == pytest.approx(0.136 * 0.493 / 217.817090648892, rel=1e-12)
    assert m["k_f1"] == 0.0 and m["k_f2"] == 0.0
    assert m["Rth_KW"] == pytest.approx(0.848 + 0.867)
    for col in ("k_t1", "R_ohm", "J_m_kgm2", "mass_kg", "I_n_A", "omega_max_rad_s"):
        assert p[col] == MAXON == "datasheet:MGDB Maxon (ekrimsk/MGDB 215cacc)"
    assert p["k_t2"] == "estimated:linear-kt(MGDB)"
    assert p["k_f1"] == p["k_f2"] == "estimated:no-iron-loss-data"
    assert p["d_m"] == "estimated:no-load-current(d_m=k_t I_nl/w_nl)"
    assert p["omega_n_rad_s"].startswith("estimated:speed-torque-line")
    assert p["I_0_A"].startswith("estimated:I_0=I_nom")
    assert p["d_r"].startswith("estimated:d_r=1(BLDC")
    assert p["P_star_W"] == "derived:Eq.17"
    # every provenance is one of the four kinds
    assert all(PROVENANCE.match(s) for s in np.unique(cat.prov.to_numpy()) if s)
    dc = cat.prov["d_r"].str.contains(r"\(DC").sum()
    assert dc == 302 and len(cat) - dc == 338  # MGDB: 302 DC, 338 BLDC Maxon motors


@needs_mgdb
def test_mgdb_faulhaber_motor_and_gearbox_spot_values(mgdb):
    m = mgdb["faulhaber_motors"].data.loc["FH_3274G024BP4"]
    p = mgdb["faulhaber_motors"].prov.loc["FH_3274G024BP4"]
    assert m["omega_n_rad_s"] == 864.9851772883898 and p["omega_n_rad_s"] == FAULHABER
    assert m["M_n_Nm"] == pytest.approx(0.0284 * 6.9)
    assert m["I_max_A"] == pytest.approx(3 * 6.9)
    assert m["J_m_kgm2"] == 4.8e-06
    g = mgdb["faulhaber_gearboxes"]
    r, rp = g.data.loc["FH_42GPT_R3.6:1"], g.prov.loc["FH_42GPT_R3.6:1"]
    assert (r["beta"], r["eta_dir"], r["eta_inv"]) == (3.6, 0.93, 0.93)
    assert r["J_r_kgm2"] == pytest.approx(2e-6) and r["mass_kg"] == 0.31
    assert (r["M_out_max_Nm"], r["M_out_cont_Nm"]) == (3.3, 2.5)
    assert rp["eta_dir"] == FAULHABER and rp["eta_inv"] == "estimated:eta_inv=eta_dir"
    # MGDB writes inertia 0 for "not given"
    zero = g.data["J_r_kgm2"] == 0
    assert zero.sum() == 518
    assert (g.prov.loc[zero, "J_r_kgm2"] == "estimated:J_r-not-given(0)").all()
    mx = mgdb["maxon_gearboxes"].data.loc["MM_110308"]
    assert (mx["beta"], mx["J_r_kgm2"], mx["eta_dir"], mx["M_out_cont_Nm"]) == (
        4,
        3e-10,
        0.9,
        0.005,
    )


@needs_mgdb
def test_mgdb_write_round_trip(mgdb, tmp_path):
    files = write_mdsel(mgdb, tmp_path)
    assert {f.name for f in files} >= {
        "maxon_motors.csv",
        "maxon_motors.yaml",
        "faulhaber_gearboxes.csv",
        "maxon_compatibility.csv",
        "faulhaber_compatibility.csv",
    }
    for family, cat in mgdb.items():
        back = load_catalog(tmp_path / f"{family}.csv")
        assert back.kind == cat.kind and back.family == family
        assert back.meta["sorted"] is False
        assert back.meta["provenance"]["default"] in (MAXON, FAULHABER)
        assert list(back.data.index) == list(cat.data.index)
        assert list(back.data.columns) == list(cat.data.columns)
        np.testing.assert_allclose(back.data.to_numpy(), cat.data.to_numpy(), rtol=1e-11)
        assert (back.prov == cat.prov).all().all()
    for vendor in ("maxon", "faulhaber"):
        mat = load_compatibility(
            tmp_path / f"{vendor}_compatibility.csv",
            mgdb.motor_names(vendor),
            mgdb.reducer_names(vendor),
        )
        assert (mat == mgdb.compat[vendor].matrix).all()


@needs_mgdb
def test_compatibility_rows_cover_both_vendors(mgdb):
    rows = compatibility_rows(mgdb)
    motors = mgdb.motor_names("maxon") + mgdb.motor_names("faulhaber")
    reducers = mgdb.reducer_names("maxon") + mgdb.reducer_names("faulhaber")
    mat = load_compatibility(rows, motors, reducers)  # strict: only imported names
    assert mat.sum() == 60143 + 24247
    assert not mat[:640, 1897:].any() and not mat[640:, :1897].any()  # no cross-vendor pair


# --- small hand-made files ----------------------------------------------------------------------


def test_small_skips_are_reported(tiny):
    rep = tiny.report
    assert rep.read == {"tiny_motors": 6, "tiny_gearboxes": 6}
    assert rep.imported == {"tiny_motors": 3, "tiny_gearboxes": 5}
    assert tiny["tiny_motors"].names == ["TM_A", "TM_B", "TM_D"]
    why = {(Path(s.file).name, s.line, s.key): s.reason for s in rep.skipped}
    assert why == {
        ("tiny_motors.csv", 4, "TM_C"): "k_t missing or not positive",
        ("tiny_motors.csv", 6, "TM_E"): "no thermal rating (I_nom, Rth1+Rth2)",
        ("tiny_motors.csv", 7, "TM_A"): "duplicate key (first on line 2)",
        ("tiny_gearboxes.csv", 7, "TG_X_R5"): "efficiency missing or not in (0, 1]",
    }
    text = rep.summary()
    assert "tiny_motors" in text and "3 skipped" in text and "k_t missing" in text


def test_small_motor_rules(tiny):
    d, p = tiny["tiny_motors"].data, tiny["tiny_motors"].prov
    a = d.loc["TM_A"]  # I_nom 2 A, no rated speed: speed-torque line; peak 3 I_nom < V/R
    assert a["M_n_Nm"] == pytest.approx(0.1)
    assert a["omega_n_rad_s"] == pytest.approx(470 - 2.0 * 2.0 / 0.05)
    assert a["P_star_W"] == pytest.approx(8.0)
    assert (a["I_max_A"], a["M_max_Nm"]) == pytest.approx((6.0, 0.3))
    b = d.loc["TM_B"]  # rated speed given; V/R = 12 A < 3 I_nom = 15 A
    assert b["omega_n_rad_s"] == 400 and p.loc["TM_B", "omega_n_rad_s"] == datasheet("tiny")
    assert (b["I_max_A"], b["M_max_Nm"]) == pytest.approx((12.0, 1.2))
    dd, pd_ = d.loc["TM_D"], p.loc["TM_D"]  # no I_nom: P* from Rth; M_max given
    P = DT_EFF_K / (2.0 + 7.0)
    assert dd["P_star_W"] == pytest.approx(P)
    assert dd["I_n_A"] == pytest.approx(math.sqrt(P / 1.0))
    assert pd_["P_star_W"].startswith("estimated:thermal-resistance")
    assert pd_["I_n_A"].startswith("estimated:thermal-resistance")
    assert (dd["M_max_Nm"], dd["I_max_A"]) == pytest.approx((0.5, 12.5))
    assert pd_["M_max_Nm"] == datasheet("tiny") and pd_["I_max_A"] == "derived:Eq.8(linear)"


def test_small_gearbox_rules(tiny):
    g, p = tiny["tiny_gearboxes"].data, tiny["tiny_gearboxes"].prov
    assert g.loc["TG_S_R9", "beta"] == 9  # direction -1: kept
    assert tiny.report.notes["tiny_gearboxes: direction -1 (output reversed; kept)"] == 1
    assert g.loc["TG_P2_R10", "J_r_kgm2"] == 0
    assert p.loc["TG_P2_R10", "J_r_kgm2"] == "estimated:J_r-not-given(0)"


def test_small_compatibility_prefix_and_dropped(tiny):
    c = tiny.compat["tiny"]
    assert c.motor_names == ["TM_A", "TM_B", "TM_D"]
    assert c.reducer_names == ["TG_P1_R4", "TG_P1_R16", "TG_P1_R64", "TG_P2_R10", "TG_S_R9"]
    np.testing.assert_array_equal(
        c.matrix.astype(int),
        [[1, 1, 1, 0, 1], [0, 1, 0, 1, 0], [1, 0, 0, 0, 0]],  # TG_P1_R* matches three
    )
    assert c.dropped_motor_lines == [(3, "TM_C")]
    assert c.dropped_fields == [(4, "TG_X_R5")]


def test_bad_compatibility_names_file_and_line(tiny):
    path = SMALL / "tiny_bad_compatibility.csv"
    motors, reducers = tiny.motor_names("tiny"), tiny.reducer_names("tiny")
    with pytest.raises(CatalogError, match=r"line 3: unknown motor 'TM_Z'") as e:
        load_compatibility(path, motors, reducers)
    assert e.value.where == str(path)
    c = read_compatibility(path, motors, reducers, strict=False)
    assert c.unknown_motors == [(3, "TM_Z")] and c.unmatched == [(4, "TG_Q*")]
    assert c.n_pairs == 2  # TM_A-TG_P1_R4, TM_B-TG_P2_R10
    with pytest.raises(CatalogError, match=r"line 2: prefix 'TG_Q\*'.*matches no reducer"):
        load_compatibility(["TM_A,TG_P1_R4", "TM_B,TG_Q*"], motors, reducers)
    with pytest.raises(CatalogError, match=r"line 1: reducer 'TG_P1_R5'.*did you mean"):
        load_compatibility([["TM_A", "TG_P1_R5"]], motors, reducers)


def test_compatibility_write_read(tmp_path):
    motors, reducers = ["m1", "m2", "m3"], ["r1", "r2"]
    mat = np.array([[True, False], [True, True], [False, False]])
    path = tmp_path / "c.csv"
    assert write_compatibility(path, mat, motors, reducers, header="test\nsecond line") == 2
    assert path.read_text().startswith("# test\n# second line\n")
    np.testing.assert_array_equal(load_compatibility(path, motors, reducers), mat)
    # rows: a motor on two lines gets the union
    c = read_compatibility([["m1", "r1"], ["m1", "r2"]], motors, reducers)
    assert c.matrix[0].all() and c.repeated_motors == ["m1"]


def test_small_write_round_trip(tiny, tmp_path):
    write_mdsel(tiny, tmp_path)
    for family, cat in tiny.items():
        back = load_catalog(tmp_path / f"{family}.csv")
        np.testing.assert_allclose(back.data.to_numpy(), cat.data.to_numpy(), rtol=1e-11)
        assert (back.prov == cat.prov).all().all()
    side = (tmp_path / "tiny_motors.yaml").read_text()
    assert "sorted: false" in side and "motor_type: DC" in side


def test_options(tmp_path):
    split = import_mgdb(SMALL, split_types=True)
    assert split["tiny_dc_motors"].names == ["TM_A"]
    assert split["tiny_bldc_motors"].names == ["TM_B", "TM_D"]
    assert split["tiny_bldc_motors"].meta["motor_type"] == "BLDC"
    assert split.compat["tiny"].matrix.shape == (3, 5)
    iron = import_mgdb(SMALL, no_load="iron")["tiny_motors"].data.loc["TM_A"]
    k_f1 = 0.05 * 0.1  # k_t I_nl
    assert iron["k_f1"] == pytest.approx(k_f1) and iron["d_m"] == 0
    assert iron["P_star_W"] == pytest.approx(8.0 + k_f1 * 390.0)  # rated point on the curve
    volt = import_mgdb(SMALL, supply_voltage=12.0)
    a = volt["tiny_motors"].data.loc["TM_A"]
    assert a["omega_max_rad_s"] == pytest.approx(12.0 / 0.05)
    assert a["I_max_A"] == pytest.approx(6.0)  # 12 V / 2 Ω = 6 A = 3 I_nom
    assert volt["tiny_motors"].meta["supply_voltage_V"] == 12.0
    with pytest.raises(ValueError, match="no_load"):
        import_mgdb(SMALL, no_load="friction")
    with pytest.raises(CatalogError, match="no MGDB files for vendor 'maxon'"):
        import_mgdb(SMALL, ["maxon"])


def test_bad_mgdb_cell_names_line_and_column(tmp_path):
    text = (
        (SMALL / "tiny_motors.csv")
        .read_text()
        .replace("TM_B,Tiny,B,BLDC,48", "TM_B,Tiny,B,BLDC,4x8")
    )
    (tmp_path / "bad_motors.csv").write_text(text)
    (tmp_path / "bad_gearboxes.csv").write_text((SMALL / "tiny_gearboxes.csv").read_text())
    with pytest.raises(CatalogError, match=r"line 3, column 'V': '4x8' is not a number") as e:
        import_mgdb(tmp_path)
    assert e.value.where == str(tmp_path / "bad_motors.csv")


def test_resolve_mgdb_dir(tmp_path, monkeypatch):
    monkeypatch.delenv(ENV_VAR, raising=False)
    (tmp_path / "cases").mkdir()
    (tmp_path / "data").mkdir()
    assert resolve_mgdb_dir("../data", tmp_path / "cases") == (tmp_path / "data").resolve()
    with pytest.raises(CaseError, match=ENV_VAR):
        resolve_mgdb_dir("../nowhere", tmp_path / "cases")
    monkeypatch.setenv(ENV_VAR, str(SMALL))
    assert resolve_mgdb_dir("../nowhere", tmp_path / "cases") == SMALL.resolve()


def test_motor_without_rated_speed_is_skipped(tmp_path):
    rows = (SMALL / "tiny_motors.csv").read_text()
    rows += "TM_F,Tiny,F,DC,24,0.05,100,0.0002,0.3,1e-05,10,0.1,2.0,Inf,800,Inf,Inf,NaN,NaN,3,10\n"
    (tmp_path / "t_motors.csv").write_text(rows)
    (tmp_path / "t_gearboxes.csv").write_text((SMALL / "tiny_gearboxes.csv").read_text())
    imp = import_mgdb(tmp_path)
    assert "TM_F" not in imp["t_motors"].names
    assert imp.report.compat == {"t": None}
    (last,) = [s for s in imp.report.skipped if s.key == "TM_F"]
    assert last.line == 8 and last.reason.startswith("no rated speed")
