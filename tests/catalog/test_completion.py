"""Completion rules (mdsel/catalog/completion.py) and how well they validate.

Every shipped paper family must complete with every needed quantity finite and physically
consistent; every filled value names its rule or equation; the given ones keep their
provenance. The few complete data points there are (ELAU SH100/30 in Sec. 2.3, the Siemens
1FT7044 datasheet) measure the rules: the expected gaps are asserted, so a change that
moves them fails here (docs/validation.md explains each gap).
"""

from pathlib import Path

import numpy as np
import pytest

from mdsel.catalog import laws
from mdsel.catalog.completion import (
    NEEDED,
    RULES,
    complete_motors,
    derive,
    km_law,
)
from mdsel.catalog.io import load_catalog
from mdsel.exceptions import CatalogError
from mdsel.model.motor import (
    current_from_torque,
    fit_iron_loss,
    fit_torque_current,
    limit_torque,
    p_star,
    torque_from_current,
    torque_vertex,
)
from mdsel.units import RAD_S_PER_RPM

CATALOGS = Path(__file__).resolve().parents[2] / "catalogs"

PAPER_FAMILIES = [
    "elau_sh_selfcooled",  # Table 6
    "elau_sh_forced",  # Table 5
    "phase_u3_2000rpm",  # Table 4
    "phase_u3_3000rpm",  # Table 4
    "br_8lsa_3000rpm",  # Table 7
]
COMPLETE_FAMILIES = [*PAPER_FAMILIES, "siemens_1ft7044_ak7"]  # + the one complete datasheet

# Sec. 2.3 / Fig. 3: ELAU SH100/30 (SH-10030100, Table 6 M10), self-cooled
SH100_SEC23 = dict(
    M_0=10.0, M_n=7.9, n_n=3000.0, n_max=6000.0, M_2=9.0, n_2=2000.0, R=1.81,
    P_star=112.6, k_f1_Wrpm=0.0043, k_f2_Wrpm2=3.44e-6,
)  # fmt: skip
SH100_TABLE6 = dict(k_t1=1.627, k_t2=-1.1e-3, k_f1_Wrpm=12.3e-3)
D_R = 1.5


@pytest.fixture(scope="module")
def raw():
    return {stem: load_catalog(CATALOGS / f"{stem}.csv") for stem in COMPLETE_FAMILIES}


@pytest.fixture(scope="module")
def done(raw):
    return {stem: complete_motors(cat) for stem, cat in raw.items()}


# --- every family completes, consistently ---------------------------------------------------


@pytest.mark.parametrize("stem", COMPLETE_FAMILIES)
def test_family_completes_with_finite_values(done, stem):
    d = done[stem].data
    for col in NEEDED:
        assert col in d, col
        assert np.isfinite(d[col].to_numpy(float)).all(), col


@pytest.mark.parametrize("stem", COMPLETE_FAMILIES)
def test_completed_family_is_physically_consistent(done, stem):
    d = done[stem].data
    assert (d["R_ohm"] > 0).all()
    assert (d["k_t1"] > 0).all() and (d["k_t2"] <= 0).all()  # concave Eq. 6
    assert (d["k_f1"] >= 0).all() and (d["k_f2"] >= 0).all()
    # the model's rated current is the law's, g⁻¹(M_n) (Eq. 8): a fitted law need not pass
    # through the sheet's I_n (SGMAH-A3A: 0.4348 A by the refitted line, 0.44 A on the sheet)
    I_n = current_from_torque(d["M_n_Nm"], d["k_t1"], d["k_t2"])
    # the rated point leaves room for iron losses: P* > d_r R I_n² (Eq. 16 at ω_n)
    assert (d["P_star_W"] > d["d_r"] * d["R_ohm"] * I_n**2).all()
    # the peak lies on the rising branch of the parabola, below its vertex (Eq. 6-8)
    # (at most on it: the peak law's value is capped there, B&R 8LSA today)
    top = torque_vertex(d["k_t1"].to_numpy(), d["k_t2"].to_numpy())
    assert (d["M_max_Nm"] <= top * (1 + 1e-12)).all()
    assert (d["I_0_A"] > I_n).all() and (d["M_0_Nm"] > d["M_n_Nm"]).all()
    assert (d["M_max_Nm"] >= d["M_0_Nm"]).all() and (d["I_max_A"] >= d["I_0_A"]).all()
    assert (d["omega_max_rad_s"] > d["omega_n_rad_s"]).all()
    assert (d["mass_kg"] > 0).all()
    # the currents are the law's: I = g⁻¹(M) at the stall and peak points
    I_0 = current_from_torque(d["M_0_Nm"], d["k_t1"], d["k_t2"])
    if stem != "siemens_1ft7044_ak7":  # the Siemens has datasheet currents, off its LSQ law
        assert d["I_0_A"].to_numpy() == pytest.approx(np.asarray(I_0), rel=1e-9)


@pytest.mark.parametrize("stem", [s for s in PAPER_FAMILIES if s != "br_8lsa_3000rpm"])
def test_limit_curve_passes_through_stall_and_rated_points(done, stem):
    """Eq. 16-20 with the completed values: M_lim(0) = M_0 and M_lim(ω_n) = M_n."""
    d = done[stem].data
    if stem == "elau_sh_selfcooled":  # its given R = 1.81 Ω is not the rule's: see below
        d = d.drop(index="SH-10030100")
    args = (d["P_star_W"], d["R_ohm"], d["d_r"], d["k_f1"], d["k_f2"], d["k_t1"], d["k_t2"])
    assert limit_torque(0 * d["omega_n_rad_s"], *args).to_numpy() == pytest.approx(
        d["M_0_Nm"].to_numpy(), rel=1e-9
    )
    assert limit_torque(d["omega_n_rad_s"], *args).to_numpy() == pytest.approx(
        d["M_n_Nm"].to_numpy(), rel=1e-9
    )


def test_sh100_rated_point_with_the_true_resistance(done):
    """SH-10030100 keeps R = 1.81 Ω (Sec. 2.3) with Table 6's footnote-5 k_f1: its limit curve
    passes 1.6 % above M_n at ω_n (footnote 5 with R = 1.81 would give k_f1 = 13.0e-3 W/rpm,
    Table 6 prints 12.3e-3: the paper's currents are not g⁻¹(M) of its Table 6 law)."""
    r = done["elau_sh_selfcooled"].data.loc["SH-10030100"]
    args = (r["P_star_W"], r["R_ohm"], r["d_r"], r["k_f1"], r["k_f2"], r["k_t1"], r["k_t2"])
    assert limit_torque(r["omega_n_rad_s"], *args) / r["M_n_Nm"] == pytest.approx(1.016, abs=0.002)


def test_br_8lsa_limit_curve_passes_through_the_rated_point(done):
    """br_8lsa takes P* from Eq. 16 at the rated point: M_lim(ω_n) = M_n for every motor."""
    d = done["br_8lsa_3000rpm"].data
    args = (d["P_star_W"], d["R_ohm"], d["d_r"], d["k_f1"], d["k_f2"], d["k_t1"], d["k_t2"])
    ratio = limit_torque(d["omega_n_rad_s"], *args) / d["M_n_Nm"]
    assert ratio.to_numpy() == pytest.approx(1.0, abs=1e-9)


# --- provenance -------------------------------------------------------------------------

# values the paper itself sets for whole families, filled with a paper provenance:
# d_m = 0 (Sec. 4.1, 4.2), k_f2 = 0 (Sec. 4.1 for Phase U3, Sec. 4.2 for ELAU and B&R)
PAPER_SETTINGS = {"d_m", "k_f2"}


@pytest.mark.parametrize("stem", COMPLETE_FAMILIES)
def test_filled_values_name_their_rule_given_ones_keep_theirs(raw, done, stem):
    r, c = raw[stem], done[stem]
    for col in c.data.columns:
        for name in c.names:
            v, p = c.data.at[name, col], c.prov.at[name, col]
            if not np.isfinite(v):
                continue
            given = col in r.data and np.isfinite(r.data.at[name, col])
            if given:
                assert p == r.prov.at[name, col], (name, col)
                assert p.startswith(("paper:", "datasheet")), (name, col, p)
                assert v == r.data.at[name, col], (name, col)
            elif col in PAPER_SETTINGS and p.startswith("paper:Sec. 4."):
                assert v == 0.0, (name, col)
            else:
                assert p.startswith(("estimated:", "derived:")), (name, col, p)


@pytest.mark.parametrize("stem", PAPER_FAMILIES)
def test_estimates_name_the_family_rule(done, stem):
    rule = done[stem].meta["completion"][0]
    assert rule in RULES
    est = {p for p in done[stem].prov.to_numpy().ravel() if str(p).startswith("estimated:")}
    named = {
        rule,
        *laws.names(),
    }  # a rule's own estimate, or a datasheet law (mdsel/catalog/laws.py)
    assert any(p.startswith(f"estimated:{n}(") for p in est for n in named)
    assert "R_ohm" in done[stem].estimated(done[stem].names[0])


def test_unknown_rule_is_an_error(raw):
    cat = raw["phase_u3_2000rpm"].copy()
    cat.meta["completion"] = ["phase_u4"]
    with pytest.raises(CatalogError, match="phase_u3"):  # the closest rule is named
        complete_motors(cat)


def test_missing_quantity_without_rule_is_an_error(raw):
    cat = raw["phase_u3_2000rpm"].copy()
    cat.meta["completion"] = []
    with pytest.raises(CatalogError, match="no completion rule provides it"):
        complete_motors(cat)


NO_LOSS = Path(__file__).resolve().parents[1] / "data" / "no_loss" / "sgm7a_no_loss.csv"


def test_torque_only_completion_allows_missing_loss_data():
    """Yaskawa SGM7A without R, k_f1 and the stall point: a torque-only sizing completes it
    with the loss data unknown and M_0 = M_n (the conservative stall point)."""
    done = complete_motors(load_catalog(NO_LOSS), losses=False)
    d, p = done.data, done.prov
    for col in ("R_ohm", "k_f1", "k_f2", "P_star_W"):
        assert d[col].isna().all() and (p[col] == "not given (no loss data)").all()
    np.testing.assert_array_equal(d["M_0_Nm"], d["M_n_Nm"])
    assert p["M_0_Nm"].str.startswith("estimated:M_0=M_n").all()
    assert d.loc["SGM7A-25A", "k_t1"] == pytest.approx(0.538, rel=0.05)  # near the sheet's k_T


def test_energy_sizing_still_needs_the_loss_data():
    with pytest.raises(
        CatalogError, match="SGM7A-15A: R_ohm is not given and no completion rule provides it"
    ):
        complete_motors(load_catalog(NO_LOSS))


# --- validation on SH100/30 (Sec. 2.3) -------------------------------------------------------


def test_laws_recover_sh100_resistance_stall_point_and_speed(raw):
    """SH100/30 with its Sec. 2.3 values (R, M_0, n_max, second point) removed, completed by
    the stored laws (self-cooled fits over 9 makers) from Table 6's k_t1, k_t2, k_f1: the P*
    law and Eq. 16-17 give R = 2.34 Ω (true 1.81 Ω, +29 %: beyond the law's median error
    of 22 %, within its p90 of 40 %) and M_0 = 9.48 N m (true 10, −5 %); the voltage law
    gives n_max = 6643 rpm (true 6000 rpm, +11 %, within its stated ±29 %)."""
    cat = raw["elau_sh_selfcooled"].copy()
    for col in ("R_ohm", "M_0_Nm", "omega_max_rad_s", "M_2_Nm", "omega_2_rad_s"):
        cat.data.loc["SH-10030100", col] = np.nan
        cat.prov.loc["SH-10030100", col] = ""
    RULES["laws"](cat)
    r, p = cat.data.loc["SH-10030100"], cat.prov.loc["SH-10030100"]
    assert p["P_star_W"].startswith("estimated:pstar_M0(")
    assert p["R_ohm"].startswith("estimated:R by Eq. 16 via pstar_M0(")
    assert p["omega_max_rad_s"].startswith("estimated:nmax_voltage(")
    stated = cat.estimates[("SH-10030100", "P_star_W")]
    assert r["R_ohm"] / SH100_SEC23["R"] - 1 == pytest.approx(0.292, abs=0.01)
    assert r["M_0_Nm"] / SH100_SEC23["M_0"] - 1 == pytest.approx(-0.052, abs=0.01)
    assert stated.median_pct < 100 * (r["R_ohm"] / SH100_SEC23["R"] - 1) < stated.p90_pct
    assert r["omega_max_rad_s"] / (SH100_SEC23["n_max"] * RAD_S_PER_RPM) - 1 == pytest.approx(
        0.107, abs=0.01
    )
    # the rated point lies on the limit curve: Eq. 16 holds at ω_n with the Table 6 k_f1
    args = (r["P_star_W"], r["R_ohm"], r["d_r"], r["k_f1"], r["k_f2"], r["k_t1"], r["k_t2"])
    assert float(limit_torque(r["omega_n_rad_s"], *args)) == pytest.approx(7.9, rel=1e-9)


@pytest.fixture(scope="module")
def sh100_currents():
    """I = g⁻¹(M) at the stall, rated and second points with Table 6's law."""
    k1, k2 = SH100_TABLE6["k_t1"], SH100_TABLE6["k_t2"]
    return {
        key: float(current_from_torque(SH100_SEC23[key], k1, k2)) for key in ("M_0", "M_n", "M_2")
    }


def test_sh100_sec23_p_star(sh100_currents):
    """Eq. 17 with R = 1.81 Ω and I_0 = g⁻¹(10 N m) = 6.17 A: P* = 103.4 W, −8.2 % from the
    printed 112.6 W, which needs I_0 = 6.44 A (M_0/I_0 = 1.553 N m/A): the paper used the
    datasheet current, not g⁻¹ of its Table 6 fit."""
    P = float(p_star(SH100_SEC23["R"], sh100_currents["M_0"], D_R))
    assert sh100_currents["M_0"] == pytest.approx(6.172, abs=0.001)
    assert P == pytest.approx(103.43, abs=0.05)
    assert P / SH100_SEC23["P_star"] - 1 == pytest.approx(-0.0815, abs=0.003)


def test_sh100_sec23_iron_loss_coefficients(sh100_currents):
    """Eq. 18 through (I_n, 3000 rpm) and (I_2 = g⁻¹(9 N m), 2000 rpm): k_f1 = 3.59e-3 W/rpm
    (printed 4.3e-3, −17 %), k_f2 = 3.14e-6 W/rpm² (printed 3.44e-6, −9 %)."""
    s = SH100_SEC23
    P = p_star(s["R"], sh100_currents["M_0"], D_R)
    I = [sh100_currents["M_n"], sh100_currents["M_2"]]
    k1, k2 = fit_iron_loss(P, s["R"], D_R, I, [s["n_n"] * RAD_S_PER_RPM, s["n_2"] * RAD_S_PER_RPM])
    k1_Wrpm, k2_Wrpm2 = float(k1) * RAD_S_PER_RPM, float(k2) * RAD_S_PER_RPM**2
    assert k1_Wrpm == pytest.approx(3.588e-3, rel=2e-3)
    assert k2_Wrpm2 == pytest.approx(3.137e-6, rel=2e-3)
    assert k1_Wrpm / s["k_f1_Wrpm"] - 1 == pytest.approx(-0.166, abs=0.005)
    assert k2_Wrpm2 / s["k_f2_Wrpm2"] - 1 == pytest.approx(-0.088, abs=0.005)


def test_derive_applies_eq18_where_a_second_point_is_given(raw, sh100_currents):
    """``derive`` on SH100/30 without Table 6's iron losses: Eq. 17 + Eq. 18 with (M_2, n_2)."""
    cat = raw["elau_sh_selfcooled"].copy()
    cat.data = cat.data.loc[["SH-10030100"]]
    cat.prov = cat.prov.loc[["SH-10030100"]]
    for col in ("k_f1", "k_f2"):
        cat.data[col] = np.nan
        cat.prov[col] = ""
    derive(cat)
    r, p = cat.data.iloc[0], cat.prov.iloc[0]
    assert p["P_star_W"] == "derived:Eq.17" and p["k_f1"] == p["k_f2"] == "derived:Eq.18"
    assert r["P_star_W"] == pytest.approx(103.43, abs=0.05)
    assert r["k_f1"] * RAD_S_PER_RPM == pytest.approx(3.588e-3, rel=2e-3)
    assert r["k_f2"] * RAD_S_PER_RPM**2 == pytest.approx(3.137e-6, rel=2e-3)
    # the limit curve then passes through all three points (Eq. 19-20)
    args = (r["P_star_W"], r["R_ohm"], r["d_r"], r["k_f1"], r["k_f2"], r["k_t1"], r["k_t2"])
    for M, n in ((10.0, 0.0), (7.9, 3000.0), (9.0, 2000.0)):
        assert float(limit_torque(n * RAD_S_PER_RPM, *args)) == pytest.approx(M, rel=1e-9)


def test_table6_torque_current_law_round_trip(done):
    """Eq. 7 least squares on points of the Table 6 laws gives k_t1, k_t2 back."""
    d = done["elau_sh_selfcooled"].data
    k1, k2 = d["k_t1"].to_numpy(), d["k_t2"].to_numpy()
    I = np.stack([d["I_0_A"], d["I_n_A"], d["I_max_A"]], -1)
    M = torque_from_current(I, k1[:, None], k2[:, None])
    f1, f2 = fit_torque_current(I, M)
    assert f1 == pytest.approx(k1, rel=1e-9)
    assert f2 == pytest.approx(k2, rel=1e-7, abs=1e-12)


def test_derive_uses_eq7_where_currents_are_given(done):
    cat = done["elau_sh_selfcooled"].copy()
    table6 = cat.data[["k_t1", "k_t2"]].copy()
    for col in ("k_t1", "k_t2"):
        cat.data[col] = np.nan
        cat.prov[col] = ""
    derive(cat)
    assert set(cat.prov["k_t1"]) == {"derived:Eq.7"} == set(cat.prov["k_t2"])
    assert cat.data["k_t1"].to_numpy() == pytest.approx(table6["k_t1"].to_numpy(), rel=1e-9)
    assert cat.data["k_t2"].to_numpy() == pytest.approx(table6["k_t2"].to_numpy(), rel=1e-6)


# --- validation on the Siemens 1FT7044-AK7 (the one complete datasheet) ------------------------


def test_siemens_footnote5_iron_loss(done):
    """Eq. 17 and footnote 5 with the law's currents at the sheet's torques (Eq. 8, printed
    form here): I_0 = g⁻¹(5 N m) = 5.809 A, I_n = g⁻¹(2 N m) = 2.287 A against the sheet's
    5.7 A and 2.5 A; P* = 3·0.61·I_0² = 61.75 W, k_f1 = d_r R (I_0² − I_n²)/ω_n = 0.0830
    W s/rad (0.0764 with the sheet's currents, docs/datasheet_families.md, section D). The
    limit curve then passes through the sheet's stall and rated torques; with the sheet's
    currents it would give M_lim(ω_n) = g(2.5 A) = 2.18 N m, 9 % above M_n."""
    c = done["siemens_1ft7044_ak7"]
    r = c.data.iloc[0]
    k1, k2 = r["k_t1"], r["k_t2"]
    assert k1 == pytest.approx(0.8833, abs=1e-4)
    assert k2 == pytest.approx(-3.886e-3, abs=1e-6)

    def g_inv(M):  # Eq. 8 as printed
        return (-k1 + np.sqrt(k1**2 + 4 * k2 * M)) / (2 * k2)

    I_0, I_n = g_inv(5.0), g_inv(2.0)
    assert (I_0, I_n) == pytest.approx((5.809, 2.287), abs=1e-3)
    assert c.prov.iloc[0]["k_f1"] == "derived:footnote 5"
    assert r["P_star_W"] == pytest.approx(3 * 0.61 * I_0**2, rel=1e-9)
    assert r["P_star_W"] == pytest.approx(61.75, abs=0.01)
    k_f1 = 3 * 0.61 * (I_0**2 - I_n**2) / (6000 * RAD_S_PER_RPM)
    assert r["k_f1"] == pytest.approx(k_f1, rel=1e-9)
    assert r["k_f1"] == pytest.approx(0.0830, abs=1e-4) and r["k_f2"] == 0.0
    args = (r["P_star_W"], r["R_ohm"], r["d_r"], r["k_f1"], r["k_f2"], k1, k2)
    assert float(limit_torque(0.0, *args)) == pytest.approx(5.0, rel=1e-9)
    assert float(limit_torque(6000 * RAD_S_PER_RPM, *args)) == pytest.approx(2.0, rel=1e-9)


# --- the other rules -----------------------------------------------------------------------


def test_elau_forced_takes_the_self_cooled_winding(done):
    sc, fc = done["elau_sh_selfcooled"].data, done["elau_sh_forced"].data
    twin = sc.loc[fc.index]
    for col in ("k_t1", "k_t2", "R_ohm", "k_f1", "k_f2"):
        assert fc[col].to_numpy() == pytest.approx(twin[col].to_numpy(), rel=1e-12), col
    assert fc.loc["SH-10030100", "R_ohm"] == 1.81  # the one known R carries over
    # forced ventilation dissipates more: higher P* and stall torque than the self-cooled twin
    assert (fc["P_star_W"] > twin["P_star_W"]).all()
    assert (fc["M_0_Nm"] > twin["M_0_Nm"]).all()


def test_phase_u3_windings_copper_loss_at_equal_torque(done):
    """phase_u3: R = k_T²/(d_r k_m²) with k_m = c1 m^c2 of the ELAU forced family (real Table
    5 masses). The mass of a frame does not depend on its winding, so both windings get the
    same k_m: R_3000/R_2000 = (k_T3000/k_T2000)² and equal copper loss at equal torque."""
    a, b = done["phase_u3_2000rpm"].data, done["phase_u3_3000rpm"].data
    assert list(a.index) == list(b.index)  # same frames
    c1, c2 = km_law(done["elau_sh_forced"], "mass_kg")
    assert c1 > 0 and 0 < c2 < 1.5  # its values follow the stored laws behind ELAU SH
    assert (b["R_ohm"] / a["R_ohm"]).to_numpy() == pytest.approx(
        ((b["k_T_NmA"] / a["k_T_NmA"]) ** 2).to_numpy(), rel=1e-9
    )
    M = 30.0  # same torque on both windings
    cu_a = a["d_r"] * a["R_ohm"] * (M / a["k_t1"]) ** 2
    cu_b = b["d_r"] * b["R_ohm"] * (M / b["k_t1"]) ** 2
    assert (cu_b / cu_a).to_numpy() == pytest.approx(1.0, rel=1e-9)


def test_phase_u3_linear_law_and_rated_current(done):
    d = done["phase_u3_2000rpm"].data
    assert (d["k_t2"] == 0).all() and (d["k_t1"] == d["k_T_NmA"]).all()
    assert d["I_n_A"].to_numpy() == pytest.approx((d["M_n_Nm"] / d["k_T_NmA"]).to_numpy())
    assert d.loc["U307F30", "R_ohm"] == pytest.approx(0.8395, abs=0.002)  # stored laws (issue 19)


# --- a convex Eq. 7 fit: the refitted line reaches everything derived from it (issue 11) ------


def test_convex_fit_line_reaches_the_stall_point_and_limit_curve(tmp_path):
    """The constructed case of tests/model/test_motor.py as a catalog: (I_n, M_n) = (1 A,
    1 N m), (I_max, M_max) = (3 A, 225/64 N m), R = 1 Ω, M_0 = 1.2 N m. By hand: the line
    k_t1 = 1.1546875 N m/A (the clipped parabola's 0.9140625 gave 22 % less than M_max at
    I_max); the law's currents I_0 = 1.2/1.1546875 = 1.03924 A, I_n = 1/1.1546875 =
    0.86604 A (not the sheet's 1 A); P* = 1.5·1·I_0² = 1.62004 W (Eq. 17); k_f1 =
    1.5 (I_0² − I_n²)/ω_n (footnote 5); M_lim(0) = M_0 and M_lim(ω_n) = M_n (Eq. 19-20)."""
    (tmp_path / "convex.csv").write_text(
        "name,M_n_Nm,n_n_rpm,n_max_rpm,J_m_kgcm2,mass_kg,I_n_A,M_0_Nm,M_max_Nm,I_max_A,R_ohm\n"
        "C1,1.0,3000,6000,0.5,1.5,1.0,1.2,3.515625,3.0,1.0\n"
    )
    (tmp_path / "convex.yaml").write_text("kind: motor\nfamily: convex\n")
    cat = complete_motors(load_catalog(tmp_path / "convex.csv"))
    r, p = cat.data.iloc[0], cat.prov.iloc[0]
    assert p["k_t1"] == p["k_t2"] == "derived:Eq.7"
    assert r["k_t1"] == pytest.approx(1.1546875, rel=1e-12) and r["k_t2"] == 0.0
    I_0, I_n = 1.2 / 1.1546875, 1.0 / 1.1546875
    assert r["I_0_A"] == pytest.approx(I_0, rel=1e-12) and r["I_n_A"] == 1.0  # the sheet's
    assert r["P_star_W"] == pytest.approx(1.62004, abs=1e-5)
    w_n = 3000 * RAD_S_PER_RPM
    assert r["k_f1"] == pytest.approx(1.5 * (I_0**2 - I_n**2) / w_n, rel=1e-9)
    args = (r["P_star_W"], r["R_ohm"], r["d_r"], r["k_f1"], r["k_f2"], r["k_t1"], r["k_t2"])
    assert float(limit_torque(0.0, *args)) == pytest.approx(1.2, rel=1e-9)
    assert float(limit_torque(w_n, *args)) == pytest.approx(1.0, rel=1e-9)


def test_sgmah_a3a_line_and_stall_point():
    """SGMAH-A3A (a convex two-point fit on the sheet): the line through (0.44 A, 0.0955 N m)
    and (1.3 A, 0.286 N m) is k_t1 = (0.44·0.0955 + 1.3·0.286)/(0.44² + 1.3²) = 0.21970 N m/A;
    the law's rated current 0.0955/0.21970 = 0.43469 A; the stall current derived with it
    (Eq. 16-17 and the P* law) is above it, and the family passes ``catalog check``."""
    cat = complete_motors(load_catalog(CATALOGS / "yaskawa_sgmah_200v.csv"))
    r = cat.data.loc["SGMAH-A3A"]
    k1 = (0.44 * 0.0955 + 1.3 * 0.286) / (0.44**2 + 1.3**2)
    assert r["k_t1"] == pytest.approx(k1, rel=1e-12) and r["k_t2"] == 0.0
    assert k1 == pytest.approx(0.21970, abs=1e-5)
    I_n = 0.0955 / k1
    assert I_n == pytest.approx(0.43469, abs=1e-5)
    assert r["I_0_A"] > I_n and r["M_0_Nm"] > r["M_n_Nm"]
    args = (r["P_star_W"], r["R_ohm"], r["d_r"], r["k_f1"], r["k_f2"], r["k_t1"], r["k_t2"])
    assert float(limit_torque(r["omega_n_rad_s"], *args)) == pytest.approx(0.0955, rel=1e-9)


def test_the_completion_checks_are_linear_in_rows(tmp_path, monkeypatch):
    """Issue 23: check_complete built Catalog.names (every name) once per row: 100k rows
    took more than 120 s. Now the checks run on arrays; the names are built a bounded
    number of times, whatever the rows (the timing: benchmarks/bench_catalog_check.py)."""
    import sys

    from mdsel.catalog import io as catalog_io
    from mdsel.catalog.completion import complete_motors

    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    from bench_catalog_check import make_catalog

    calls = []
    names = catalog_io.Catalog.names.fget
    monkeypatch.setattr(
        catalog_io.Catalog, "names", property(lambda self: calls.append(1) or names(self))
    )
    counts = {}
    for n in (20, 400):
        calls.clear()
        complete_motors(load_catalog(make_catalog(tmp_path, n)))
        counts[n] = len(calls)
    assert counts[400] == counts[20] < 40


def test_r_from_the_motor_constant_law_where_the_sheet_gives_the_stall_point(tmp_path):
    """Siemens 1FK2/1FT2 sheets give the stall, rated and peak points but no R (issue 19):
    R = (M_0/k_m(M_0))²/(d_r I_0²) (Eq. 17 with the ``km_M0`` law, self-cooled class), k_f1
    by footnote 5 through the sheet's points, not by the ``kf1_J`` law. Collinear points
    give the line k_t1 = 1 N m/A, k_t2 = 0; by hand with the stored law k_m = a M_0^b:
    R = (2/(a 2^b))²/(1.5·4), k_f1 = 1.5 R (2² − 1.6²)/ω_n."""
    (tmp_path / "s.csv").write_text(
        "name,M_n_Nm,n_n_rpm,n_max_rpm,J_m_kgcm2,mass_kg,I_n_A,M_0_Nm,I_0_A,M_max_Nm,I_max_A\n"
        "S1,1.6,3000,6000,0.5,1.5,1.6,2.0,2.0,6.0,6.0\n"
    )
    (tmp_path / "s.yaml").write_text("kind: motor\nfamily: s\ncooling: self\ncompletion: [laws]\n")
    cat = complete_motors(load_catalog(tmp_path / "s.csv"))
    r, p = cat.data.iloc[0], cat.prov.iloc[0]
    a, b = laws.law("km_M0", "self").params
    R = (2.0 / (a * 2.0**b)) ** 2 / (1.5 * 2.0**2)
    assert r["k_t1"] == pytest.approx(1.0, rel=1e-12) and r["k_t2"] == 0.0
    assert r["R_ohm"] == pytest.approx(R, rel=1e-9)
    assert "R by Eq. 17 via km_M0" in p["R_ohm"] and "self-cooled" in p["R_ohm"]
    w_n = 3000 * RAD_S_PER_RPM
    assert p["k_f1"] == "derived:footnote 5"
    assert r["k_f1"] == pytest.approx(1.5 * R * (2.0**2 - 1.6**2) / w_n, rel=1e-9)
    assert r["P_star_W"] == pytest.approx(1.5 * R * 4.0, rel=1e-9)  # Eq. 17
    args = (r["P_star_W"], r["R_ohm"], r["d_r"], r["k_f1"], r["k_f2"], r["k_t1"], r["k_t2"])
    assert float(limit_torque(0.0, *args)) == pytest.approx(2.0, rel=1e-9)
    assert float(limit_torque(w_n, *args)) == pytest.approx(1.6, rel=1e-9)
