"""Draws of estimated catalog values (mdsel/study/draws.py)."""

import numpy as np
import pytest

from mdsel.case import load_case
from mdsel.catalog import laws
from mdsel.catalog.completion import complete_motors
from mdsel.catalog.io import load_catalog
from mdsel.exceptions import CatalogError
from mdsel.study.draws import Draw
from mdsel.study.uncertainty import drawn_problem, valid_draw

ROOT = __import__("pathlib").Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def ima():
    return load_case(ROOT / "cases" / "ima.yaml").machine_problem()


def test_no_draw_gives_the_nominal_catalog(ima):
    c = drawn_problem(ima, None).candidates
    np.testing.assert_array_equal(c.motors["R_ohm"], ima.candidates.motors["R_ohm"])
    np.testing.assert_array_equal(c.motors["P_star_W"], ima.candidates.motors["P_star_W"])


def test_a_draw_moves_estimates_only_and_derived_values_follow(ima):
    nom = ima.candidates.motors
    c = valid_draw(ima, 0, 1)[0].candidates.motors
    prov = ima.candidates.motor_prov
    for col in ("k_t1", "k_t2", "k_f1", "J_m_kgm2", "M_n_Nm"):  # paper:Table 6 values
        assert prov[col].str.startswith("paper:").all()
        np.testing.assert_array_equal(c[col], nom[col])
    est = prov["R_ohm"].str.startswith("estimated:").to_numpy()
    assert est.sum() >= 10
    assert not np.isclose(c["R_ohm"], nom["R_ohm"])[est].any()
    np.testing.assert_array_equal(c["R_ohm"][~est], nom["R_ohm"][~est])
    # P* = d_r R I_0² (Eq. 17) is recomputed from the drawn R and stall point
    I_0 = c["I_0_A"].to_numpy()
    np.testing.assert_allclose(c["P_star_W"], c["d_r"] * c["R_ohm"] * I_0**2, rtol=1e-12)
    assert not np.allclose(c["P_star_W"], nom["P_star_W"])
    # the stall torque is drawn as an excess over the rated one: it stays above it
    assert (c["M_0_Nm"] > c["M_n_Nm"]).all()


def test_draws_are_reproducible_and_depend_on_seed_and_sample(ima):
    keys = ((0, 1), (0, 1), (0, 2), (1, 1))
    r = [valid_draw(ima, s, k)[0].candidates.motors["R_ohm"] for s, k in keys]
    np.testing.assert_array_equal(r[0], r[1])
    assert not np.allclose(r[0], r[2]) and not np.allclose(r[0], r[3])


def test_the_log_factor_has_the_records_sigma():
    """B&R 8LSA's k_f1 comes from law kf1_J alone (J_m is Table 7's): drawn, it is the
    nominal value times exp(sigma_log z), with sigma_log the law's stored LOMO scatter and z
    the draw's normal for that value."""
    cat = load_catalog(ROOT / "catalogs" / "br_8lsa_3000rpm.csv")
    nominal = complete_motors(cat)
    for attempt in range(20):  # a drawn peak beyond the vertex of Eq. 6 fails: redraw
        d = Draw(0, 0, attempt)
        try:
            drawn = complete_motors(cat, draw=d)
            break
        except CatalogError:
            continue
    rec = nominal.estimates[(nominal.names[0], "k_f1")]
    assert rec.rule == "kf1_J" and rec.sigma_log == laws.law("kf1_J", "self").sigma_log
    z = np.array([d._normal(cat.family, "k_f1", "kf1_J", n) for n in cat.names])
    ratio = drawn.data["k_f1"] / nominal.data["k_f1"]
    np.testing.assert_allclose(ratio, np.exp(rec.sigma_log * z), rtol=1e-12)
    assert "kf1_J" in d.drawn and drawn.draw is None  # the draw is not kept on the result
    z = np.array([d._normal("f", "c", "r", f"m{i}") for i in range(4000)])
    assert abs(z.mean()) < 0.05 and z.std() == pytest.approx(1.0, abs=0.05)


def test_a_convention_is_held_and_listed(ima):
    _, d, _ = valid_draw(ima, 0, 3)
    assert any("d_r=3/2" in h for h in d.held)
    assert "pstar_M0" in d.drawn or "km_M0" in d.drawn  # the P* law behind R (issue 9)
