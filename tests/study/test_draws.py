"""Draws of estimated catalog values (mdsel/study/draws.py)."""

import math

import numpy as np
import pytest

from mdsel.case import load_case
from mdsel.study.draws import Draw, interim_band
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


def test_the_log_factor_has_the_band_sigma(ima):
    sigma, _ = interim_band("estimated:elau_selfcooled(M_max=3 M_n, datasheets)")
    assert sigma == pytest.approx(math.log(1.12))
    d = Draw(0, 0)
    z = np.array([d._normal("f", "c", "r", f"m{i}") for i in range(4000)])
    assert abs(z.mean()) < 0.05 and z.std() == pytest.approx(1.0, abs=0.05)


def test_a_convention_is_held_and_listed(ima):
    _, d, _ = valid_draw(ima, 0, 3)
    assert any("d_r=3/2" in h for h in d.held)
    assert any(r.startswith("pstar_M0(") for r in d.drawn)  # the P* law behind R (issue 9)
