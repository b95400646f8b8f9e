"""The pair model (mdsel/model/pair.py) against hand values: the inertia ratio and its bound,
every energy term, the loss-based thermal check, the violations of an overloaded pair and
the direct drive."""

from __future__ import annotations

import numpy as np
import pytest

from mdsel.load.profile import Profile
from mdsel.model.limits import violations
from mdsel.model.pair import EvalSettings, score_pairs

T = np.linspace(0.0, 1.0, 1001)
OMEGA = 10.0 * np.sin(2 * np.pi * T)
ALPHA = 20.0 * np.pi * np.cos(2 * np.pi * T)
MOTOR = {  # a linear-law motor without losses beyond copper, no limits but torque
    "J_m_kgm2": np.array([1e-4, 4e-4]),
    "d_m": 0.0,
    "k_t1": 1.0,
    "k_t2": 0.0,
    "R_ohm": 1.0,
    "d_r": 1.5,
    "k_f1": 0.0,
    "k_f2": 0.0,
    "k_i0": 0.0,
    "k_i1": 0.0,
    "k_i2": 0.0,
    "P_star_W": 1e6,
    "M_max_eff_Nm": 1e3,
    "omega_max_rad_s": 1e4,
    "M_n_Nm": 1e3,
    "omega_n_rad_s": 1e4,
}
REDUCER = {"beta": np.array([5.0, 5.0]), "J_r_kgm2": 2e-5, "eta_dir": 1.0, "eta_inv": 1.0}


def profile(J_l):
    return Profile(T, OMEGA, ALPHA, J_l * ALPHA if J_l else 0.0 * T, J_l=J_l)


def test_inertia_ratio_reported_and_bounded():
    res = score_pairs(profile(0.02), MOTOR, REDUCER)
    expected = (2e-5 + 0.02 / 25) / MOTOR["J_m_kgm2"]  # 8.2 and 2.05
    np.testing.assert_allclose(res["inertia_ratio"], expected, rtol=1e-12)
    assert res["feasible"].all() and np.isnan(res["margin_inertia_ratio"]).all()  # no bound
    bounded = score_pairs(profile(0.02), MOTOR, REDUCER, EvalSettings(inertia_ratio_max=5.0))
    assert bounded["feasible"].tolist() == [False, True]
    np.testing.assert_allclose(bounded["margin_inertia_ratio"], 5.0 - expected)


def test_unknown_load_inertia_is_unchecked_not_failed():
    res = score_pairs(profile(None), MOTOR, REDUCER)
    assert np.isnan(res["inertia_ratio"]).all() and res["feasible"].all()


def test_case_bound_needs_a_known_inertia(tmp_path):
    from mdsel.case import load_case
    from mdsel.exceptions import CaseError

    (tmp_path / "p.csv").write_text("t_s,omega_l_rad_s,L_Nm\n0,0,1\n0.5,1,1\n1,0,1\n")
    catalogs = "/".join([str(__import__("pathlib").Path(__file__).resolve().parents[2])])
    (tmp_path / "c.yaml").write_text(
        f"catalogs: {{motors: {catalogs}/catalogs/elau_sh_selfcooled.csv, direct_drive: true}}\n"
        "inertia_ratio_max: 10\n"
        "axes: [{name: a, load: {type: csv, path: p.csv}}]\n"
    )
    with pytest.raises(CaseError, match="inertia_ratio_max needs the load's inertia"):
        load_case(tmp_path / "c.yaml")


def test_without_loss_data_energy_is_not_computed_and_the_limit_is_the_chord():
    """No R, k_f1, k_f2, P* (a torque-only sizing): energies NaN, feasibility from the torque
    checks alone, M_lim the chord from (0, M_0) to (ω_n, M_n), below Eq. 19-20's curve."""
    m = {**MOTOR, "M_n_Nm": 2.0, "M_0_Nm": 3.0, "omega_n_rad_s": 200.0}
    m.update({k: np.nan for k in ("R_ohm", "k_f1", "k_f2", "P_star_W")})
    res = score_pairs(profile(0.0), m, REDUCER)
    omega_rms = 5.0 * 10.0 / np.sqrt(2.0)  # β ω_l,RMS of a sine of amplitude 10 rad/s
    np.testing.assert_allclose(res["M_lim_Nm"], 3.0 - omega_rms / 200.0, rtol=1e-3)
    assert np.isnan(res["energy_J"]).all() and res["feasible"].all()
    # M_RMS = J_m β α_RMS (no load torque): 4e-4 · 5 · 20π/√2 = 0.0889 N m; limits below it fail
    m["M_n_Nm"] = m["M_0_Nm"] = np.array([1.0, 0.05])
    assert score_pairs(profile(0.0), m, REDUCER)["feasible"].tolist() == [True, False]


# --- a steady hoist, every term by hand (replaces test_energy_terms_add_up, whose total
# equalled the sum of its parts by construction) ----------------------------------------------

# Lift 3 s at ω_l = +10 rad/s against L = 250 N·m (L ω_l > 0: L/η_dir), then lower 2 s at
# ω_l = −10 rad/s with the same L (L ω_l < 0: L·η_inv); ω̇_l = 0, a two-sided jump at 3 s.
HOIST = Profile(
    np.array([0.0, 3.0, 3.0, 5.0]),
    np.array([10.0, 10.0, -10.0, -10.0]),
    np.zeros(4),
    np.full(4, 250.0),
)
# the motor and reducer of tests/model/test_axis.py (SH100/30-like, GFL06 i = 8.4)
HOIST_MOTOR = {
    "J_m_kgm2": 4.22e-4, "d_m": 2e-3, "k_t1": 1.627, "k_t2": -1.1e-3, "R_ohm": 1.81,
    "d_r": 1.5, "k_f1": 0.117, "k_f2": 3e-5, "k_i0": 60.0, "k_i1": 1.3, "k_i2": 0.6,
    "P_star_W": 1e4, "M_max_eff_Nm": 100.0, "omega_max_rad_s": 1e3, "I_inv_max_A": 100.0,
    "M_n_Nm": 30.0, "M_0_Nm": 35.0, "omega_n_rad_s": 300.0,
}  # fmt: skip
HOIST_REDUCER = {"beta": np.array([8.4]), "J_r_kgm2": 4.264e-4, "eta_dir": 0.96, "eta_inv": 0.94}
# Per sample (ω_m = ±84 rad/s):
#   lift:  M = 8.4·2e-3·10 + 250/(0.96·8.4) = 0.168 + 31.001984 = 31.169984 N·m
#   lower: M = 8.4·2e-3·(−10) + 250·0.94/8.4 = −0.168 + 27.976190 = 27.808190 N·m
#   Eq. 8 as printed, I = (k_t1 − √(k_t1² − 4|k_t2| M))/(2|k_t2|): 19.412738 A, 17.293901 A
#   P_cu = 1.5·1.81·I²:       1023.15964 W, 811.99954 W
#   P_fe = 0.117·84 + 3e-5·84²: 10.03968 W both
#   P_inv = 60 + 1.3 I + 0.6 I²: 311.34919 W, 261.92948 W
#   P_el = M ω_m + the three:  2618.27867 + … = 3962.82717 W; −2335.888 + … = −1251.91929 W
HOIST_HAND = {
    "E_load_J": 250 * 10 * 3 - 250 * 10 * 2,  # ∫ L ω_l dt = 7500 − 5000 = 2500 J
    # ∫ (L/η̂ − L) ω_l dt = (250/0.96 − 250)·10·3 + (250·0.94 − 250)·(−10)·2 = 312.5 + 300
    "E_reducer_J": 612.5,
    "E_inertia_J": 2e-3 * 8.4**2 * 10**2 * 5,  # ω̇ = 0: d_m β² ω_l² t_c = 70.56 J
    "E_copper_J": 1023.15964 * 3 + 811.99954 * 2,  # 4693.4780 J
    "E_iron_J": 10.03968 * 5,  # 50.1984 J
    "E_inverter_J": 311.34919 * 3 + 261.92948 * 2,  # 1457.9065 J
    "energy_J": 3962.82717 * 3 - 1251.91929 * 2,  # net (Eq. 27): 9384.6429 J
    "E_braking_J": 1251.91929 * 2,  # 2503.8386 J returned while lowering
    # √((31.169984²·3 + 27.808190²·2)/5), √((19.412738²·3 + 17.293901²·2)/5)
    "M_rms_Nm": 29.870704,
    "I_rms_A": 18.594199,
    "M_peak_Nm": 31.169984,
    "I_peak_A": 19.412738,
    "P_loss_mean_W": (1023.15964 * 3 + 811.99954 * 2 + 10.03968 * 5) / 5,  # 948.73528 W
    "omega_m_rms_rad_s": 84.0,
}


def test_energy_terms_of_a_steady_hoist_by_hand():
    res = score_pairs(HOIST, HOIST_MOTOR, HOIST_REDUCER)
    for key, hand in HOIST_HAND.items():
        assert res[key][0] == pytest.approx(hand, rel=2e-7), key
    assert res["feasible"][0]
    none = score_pairs(HOIST, HOIST_MOTOR, HOIST_REDUCER, EvalSettings(regeneration="none"))
    assert none["energy_J"][0] == pytest.approx(3962.82717 * 3, rel=2e-7)  # lift only


def test_loss_based_thermal_check_by_hand():
    """Mean motor losses 948.73528 W (above) against P*: 1000 W passes by 51.26472 W,
    900 W fails by 48.73528 W; only the loss check is active under ``thermal: losses``."""
    losses = EvalSettings(thermal="losses")
    for P_star, margin in ((1000.0, 51.26472), (900.0, -48.73528)):
        res = score_pairs(HOIST, {**HOIST_MOTOR, "P_star_W": P_star}, HOIST_REDUCER, losses)
        assert res["margin_thermal_losses_W"][0] == pytest.approx(margin, rel=1e-6)
        assert res["feasible"][0] == (margin > 0)
        assert "margin_thermal_Nm" not in res and "margin_thermal_current_A" not in res


def test_violations_of_an_overloaded_hoist_by_hand():
    """The hoist of tests/model/test_pair.py (M_RMS 29.870704 N·m, I_RMS 18.594199 A, peaks
    31.169984 N·m and 19.412738 A, ω_m,RMS = 84 rad/s) on a motor too small for it. With
    P* = 900 W, Eq. 19 at 84 rad/s: I_lim² = (900 − 0.117·84 − 3e-5·84²)/(1.5·1.81)
    = 889.96032/2.715 = 327.793856 A², I_lim = 18.105078 A; Eq. 20: M_lim = 1.627·18.105078
    − 1.1e-3·327.793856 = 29.096389 N·m. Peak torque 30 N·m, inverter 19 A, ω_n 80 rad/s."""
    small = {**HOIST_MOTOR, "P_star_W": 900.0, "M_max_eff_Nm": 30.0, "I_inv_max_A": 19.0,
             "omega_n_rad_s": 80.0}  # fmt: skip
    res = score_pairs(HOIST, small, HOIST_REDUCER)
    assert not res["feasible"][0]
    found = {v["constraint"]: v for v in violations({k: v[0] for k, v in res.items()})}
    hand = {  # check: (value, limit, unit)
        "thermal": (29.870704, 29.096389, "N m"),
        "thermal_current": (18.594199, 18.105078, "A"),
        "peak_torque": (31.169984, 30.0, "N m"),
        "inverter": (19.412738, 19.0, "A"),
        "rms_speed": (84.0, 80.0, "rad/s"),
    }
    assert set(found) == set(hand)
    for name, (value, limit, unit) in hand.items():
        v = found[name]
        assert v["value"] == pytest.approx(value, rel=1e-7), name
        assert v["limit"] == pytest.approx(limit, rel=1e-7), name
        assert v["margin"] == pytest.approx(limit - value, rel=1e-5), name
        assert v["unit"] == unit, name


# --- the direct drive (replaces test_direct_drive_is_ideal) ----------------------------------

# A rest-to-rest move of 1 rad in 1 s at constant acceleration: ω̇_l = ±4 rad/s², peak
# ω_l = 2 rad/s at 0.5 s, driving a pure inertia J_l = 0.01 kg·m² (L = J_l ω̇_l) with a motor
# of J_m = 0.002 kg·m² and no loss at all.
MOVE = Profile(
    np.array([0.0, 0.5, 0.5, 1.0]),
    np.array([0.0, 2.0, 2.0, 0.0]),
    np.array([4.0, 4.0, -4.0, -4.0]),
    0.01 * np.array([4.0, 4.0, -4.0, -4.0]),
)
LOSSLESS = {**HOIST_MOTOR, "J_m_kgm2": 0.002, "d_m": 0.0, "R_ohm": 0.0, "k_f1": 0.0,
            "k_f2": 0.0, "k_i0": 0.0, "k_i1": 0.0, "k_i2": 0.0, "k_t2": 0.0}  # fmt: skip


def test_direct_drive_moves_an_inertia_without_reducer_loss():
    from mdsel.model.reducer import DIRECT_DRIVE

    none = EvalSettings(regeneration="none")
    res = score_pairs(MOVE, LOSSLESS, DIRECT_DRIVE, none)
    # M = (J_m + J_l) ω̇_l = ±0.012·4: M_RMS = M_peak = 0.048 N·m
    assert res["M_rms_Nm"][0] == pytest.approx(0.048, rel=1e-12)
    assert res["M_peak_Nm"][0] == pytest.approx(0.048, rel=1e-12)
    assert res["E_reducer_J"][0] == 0.0 and res["E_load_J"][0] == pytest.approx(0.0, abs=1e-15)
    # nothing regenerated: the kinetic energy ½ (J_m + J_l) ω_peak² = ½·0.012·2² = 0.024 J is
    # drawn to accelerate and all of it dumped while braking
    assert res["energy_J"][0] == pytest.approx(0.024, rel=1e-12)
    assert res["E_braking_J"][0] == pytest.approx(0.024, rel=1e-12)
    assert score_pairs(MOVE, LOSSLESS, DIRECT_DRIVE)["energy_J"][0] == pytest.approx(0, abs=1e-15)
    # a β = 1 gearbox of η = 0.9 both ways loses, of the load's ½ J_l ω² = 0.02 J,
    # 0.02 (1/0.9 − 1) = 0.0022222 J accelerating and 0.02 (1 − 0.9) = 0.002 J braking
    geared = {**DIRECT_DRIVE, "eta_dir": 0.9, "eta_inv": 0.9}
    assert score_pairs(MOVE, LOSSLESS, geared)["E_reducer_J"][0] == pytest.approx(
        0.02 / 0.9 - 0.02 + 0.002, rel=1e-12
    )


def test_vendor_figures_against_hand_values():
    """Inertial load J_l = 0.01 kg m² with L = J_l α through β = 5, η = 1: M = 2.6e-3 α
    (β (J_m + J_r) = 6e-4, J_l/β = 2e-3), α_max = 20π rad/s²."""
    from mdsel.model.pair import vendor_figures

    m = {**MOTOR, "J_m_kgm2": np.array([1e-4])}
    r = {**REDUCER, "beta": np.array([5.0])}
    v = vendor_figures(profile(0.01), m, r, EvalSettings())
    assert v["T_P_Nm"][0] == pytest.approx(0.16336, rel=1e-4)  # 2.6e-3 x 62.832
    assert v["T_S_Nm"][0] == pytest.approx(-0.16336, rel=1e-4)
    assert v["T_L_Nm"][0] == pytest.approx(0.12566, rel=1e-4)  # 0.01 x 62.832 / 5
    assert v["T_rms_Nm"][0] == pytest.approx(0.11551, rel=1e-3)  # 0.16336 / sqrt(2)
    assert v["J_L_motor_kgm2"][0] == pytest.approx(4.2e-4)  # 2e-5 + 0.01/25
