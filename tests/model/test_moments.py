"""The profile's cycle integrals (mdsel/model/moments.py) and the closed forms built on
them (axis.py, motor.py, inverter.py, ratings.py), against hand values on a 3-sample
profile: t = 0, 1, 2 s, trapezoid weights w = (0.5, 1, 0.5) s."""

import numpy as np
import pytest

from mdsel.load.profile import Profile
from mdsel.model.axis import inertia_energy, motor_torque, torque_square_integral
from mdsel.model.inverter import inverter_energy, inverter_loss
from mdsel.model.moments import ProfileMoments
from mdsel.model.motor import (
    copper_energy,
    copper_loss,
    current_from_torque,
    iron_energy,
    iron_loss,
)
from mdsel.model.pair import score_pairs
from mdsel.model.ratings import idle_energy

ETA_DIR, ETA_INV = 0.8, 0.5


def hand_profile() -> Profile:
    # ω = 0, 2, 0 rad/s; ω̇ = 2, 1, −2 rad/s²; L = 1, 3, 1 N·m (L ω ≥ 0 everywhere, and the
    # two samples at rest lean on the side of a move where L ω > 0: η_dir throughout)
    return Profile(np.array([0.0, 1.0, 2.0]), [0.0, 2.0, 0.0], [2.0, 1.0, -2.0], [1.0, 3.0, 1.0])


def test_profile_moments_by_hand():
    mo = ProfileMoments(hand_profile())
    assert mo.t_c == 2.0
    assert mo.dd == pytest.approx(5.0)  # 4·0.5 + 1·1 + 4·0.5
    assert mo.dw == pytest.approx(2.0)  # 2·1·1
    assert mo.ww == pytest.approx(4.0)
    assert mo.abs_w == pytest.approx(2.0)
    assert mo.E_m == pytest.approx(6.0)  # 3·2·1
    assert mo.L_rms == pytest.approx(np.sqrt(5.0))  # √((0.5 + 9 + 0.5)/2)
    assert mo.L_cubic == pytest.approx(3.0)  # ∛(2·27/2)
    assert mo.omega_mean == pytest.approx(1.0)
    assert mo.L_peak == 3.0 and mo.omega_l_peak == 2.0
    refl = mo.reflected(ETA_DIR, ETA_INV)  # L̂ = L/0.8 = 1.25, 3.75, 1.25
    np.testing.assert_allclose(refl.L_hat, [1.25, 3.75, 1.25])
    assert refl.dL == pytest.approx(3.75)  # 1.25·2·0.5 + 3.75·1 − 1.25·2·0.5
    assert refl.wL == pytest.approx(7.5)
    assert refl.LL == pytest.approx(15.625)  # 1.5625·0.5·2 + 14.0625
    assert refl.E_reducer == pytest.approx(1.5)  # 7.5 − 6
    assert mo.reflected(ETA_DIR, ETA_INV) is refl  # computed once per class


def test_quadratic_form_and_inertia_energy_by_hand():
    p, mo = hand_profile(), None
    mo = ProfileMoments(p)
    refl = mo.reflected(ETA_DIR, ETA_INV)
    a, c, b = 1.0, 0.5, 2.0  # M = ω̇ + 0.5 ω + 2 L̂ = 4.5, 9.5, 0.5 N·m
    Q = torque_square_integral(a, c, b, mo, refl.dL, refl.wL, refl.LL)
    assert Q == pytest.approx(100.5)  # 20.25·0.5 + 90.25 + 0.25·0.5
    # the same from the samples of motor_torque (β = 2: a = 2 (J_m + J_r), c = 2 d_m, b = 1/2)
    M = motor_torque(2.0, 0.3, 0.2, 0.25, p.omega_l, p.omega_l_dot, refl.L_hat)
    assert (M * M) @ p.w == pytest.approx(
        torque_square_integral(1.0, 0.5, 0.5, mo, refl.dL, refl.wL, refl.LL)
    )
    # ∫ (a ω̇ + c ω) β ω dt = 2 (2 + 0.5·4) = 8 J
    assert inertia_energy(2.0, a, c, mo) == pytest.approx(8.0)


def test_energies_from_integrals_by_hand():
    p, mo = hand_profile(), ProfileMoments(hand_profile())
    # iron: 0.1·2·2 + 0.01·4·4 = 0.56 J, the trapezoid of iron_loss(2 ω) = 0, 0.56, 0 W
    assert iron_energy(2.0, 0.1, 0.01, mo.abs_w, mo.ww) == pytest.approx(0.56)
    assert iron_loss(2.0 * p.omega_l, 0.1, 0.01) @ p.w == pytest.approx(0.56)
    I = np.array([1.0, 3.0, 2.0])  # ∫ I² = 0.5 + 9 + 2 = 11.5 A²·s, ∫ |I| = 0.5 + 3 + 1
    assert copper_energy(11.5, 2.0, 1.5) == pytest.approx(34.5)
    assert copper_loss(I, 2.0, 1.5) @ p.w == pytest.approx(34.5)
    assert inverter_energy(2.0, 4.5, 11.5, 60.0, 1.3, 0.6) == pytest.approx(120 + 5.85 + 6.9)
    assert inverter_loss(I, 60.0, 1.3, 0.6) @ p.w == pytest.approx(132.75)
    # a zero coefficient is no term, even where its integral is unknown or infinite
    assert inverter_energy(2.0, np.nan, np.inf, 1.0, 0.0, 0.0) == 2.0
    assert idle_energy(2.0, 0.3, mo.abs_w) == pytest.approx(1.2)  # 0.3 N·m · 2 · 2 rad


def test_linear_current_law_is_homogeneous():
    """The fast path's ∫|I| = g⁻¹(∫|M|), ∫I² = g⁻¹(g⁻¹(∫M²)) rest on this (k_t2 = 0)."""
    M = np.array([0.0, 0.3, 7.0, 250.0])
    assert np.array_equal(current_from_torque(M, 1.627, 0.0), M / 1.627)
    assert current_from_torque(3 * M, 1.627, 0.0) == pytest.approx(3 * M / 1.627)


MOTOR = {
    "J_m_kgm2": 1e-4, "d_m": 1e-3, "k_t1": 0.5, "k_t2": -0.01, "R_ohm": 2.0, "d_r": 1.5,
    "k_f1": 1e-3, "k_f2": 1e-6, "k_i0": 1.0, "k_i1": 0.1, "k_i2": 0.05, "P_star_W": 30.0,
    "M_max_eff_Nm": 20.0, "omega_max_rad_s": 500.0, "I_inv_max_A": 30.0, "M_n_Nm": 1.0,
    "M_0_Nm": 1.1, "omega_n_rad_s": 300.0, "mass_kg": 1.0, "m_inv_kg": 0.5,
}  # fmt: skip
REDUCER = {"beta": 4.0, "J_r_kgm2": 1e-5, "eta_dir": ETA_DIR, "eta_inv": ETA_INV}


def test_scoring_leaves_the_profile_untouched():
    """Frozen means frozen: nothing is cached in the profile (issue 18, item 4)."""
    p = hand_profile()
    before = dict(vars(p))
    mo = ProfileMoments(p)
    score_pairs(p, MOTOR, REDUCER)
    score_pairs(p, MOTOR, REDUCER, moments=mo)
    assert vars(p).keys() == before.keys()
    assert all(vars(p)[k] is v for k, v in before.items())
    with pytest.raises(ValueError, match="another profile"):
        score_pairs(hand_profile(), MOTOR, REDUCER, moments=mo)


def test_score_pairs_energy_terms_by_hand():
    """Eq. 22-27 on the hand profile for one pair; the terms add up to the net energy."""
    p = hand_profile()
    res = score_pairs(p, {**MOTOR, "k_t2": 0.0}, REDUCER)
    a, c = 4.0 * (1e-4 + 1e-5), 4.0 * 1e-3
    assert res["E_inertia_J"][0] == pytest.approx(4.0 * (a * 2.0 + c * 4.0))
    assert res["E_iron_J"][0] == pytest.approx(1e-3 * 4 * 2 + 1e-6 * 16 * 4)
    assert res["E_reducer_J"][0] == pytest.approx(1.5)
    terms = ("E_inertia_J", "E_reducer_J", "E_copper_J", "E_iron_J", "E_inverter_J")
    parts = sum(res[k][0] for k in terms)
    assert res["energy_J"][0] == pytest.approx(parts + 6.0)  # + E_load
