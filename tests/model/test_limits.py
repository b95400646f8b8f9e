"""The thermal checks of mdsel.model.limits: I_RMS ≤ I_lim (Eq. 19) beside M_RMS ≤ M_lim
(Eq. 20) for a concave torque-current law, with the numbers worked by hand."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from mdsel.load.profile import Profile
from mdsel.model.limits import violations
from mdsel.model.pair import EvalSettings, score_pairs
from mdsel.pairs.fast import evaluate_fast

# k_t1 = 1 N·m/A, k_t2 = -0.1 N·m/A² (vertex at 5 A, 2.5 N·m); no iron loss, so at any
# speed I_lim = √(P*/(d_r R)) = √(6/1.5) = 2 A (Eq. 19), M_lim = 2 − 0.1·4 = 1.6 N·m (Eq. 20)
MOTOR = {
    "J_m_kgm2": 1e-4, "d_m": 0.0, "k_t1": 1.0, "k_t2": -0.1, "R_ohm": 1.0, "d_r": 1.5,
    "k_f1": 0.0, "k_f2": 0.0, "k_i0": 0.0, "k_i1": 0.0, "k_i2": 0.0, "P_star_W": 6.0,
    "M_max_eff_Nm": 100.0, "omega_max_rad_s": 1e4, "M_n_Nm": 1.0, "omega_n_rad_s": 1e4,
}  # fmt: skip
REDUCER = {"beta": 1.0, "J_r_kgm2": 0.0, "eta_dir": 1.0, "eta_inv": 1.0}
# standing load: half the cycle 0, half M_1 = g(3 A) = 3 − 0.9 = 2.1 N·m (a two-sided jump)
PROFILE = Profile(
    np.array([0.0, 0.5, 0.5, 1.0]), np.zeros(4), np.zeros(4), np.array([0.0, 0.0, 2.1, 2.1])
)
M_RMS = 2.1 / math.sqrt(2)  # 1.4849 N·m ≤ M_lim = 1.6: the paper's Eq. 26 passes
I_RMS = 3.0 / math.sqrt(2)  # 2.1213 A > I_lim = 2 A: the motor overheats


def test_rms_current_binds_when_rms_torque_passes():
    res = score_pairs(PROFILE, MOTOR, {k: np.array([v]) for k, v in REDUCER.items()})
    np.testing.assert_allclose(res["M_rms_Nm"], M_RMS, rtol=1e-12)
    np.testing.assert_allclose(res["M_lim_Nm"], 1.6, rtol=1e-12)
    np.testing.assert_allclose(res["I_rms_A"], I_RMS, rtol=1e-12)
    np.testing.assert_allclose(res["I_lim_A"], 2.0, rtol=1e-12)
    assert res["margin_thermal_Nm"][0] > 0
    assert not res["feasible"][0]
    row = {k: v[0] for k, v in res.items()}
    (v,) = violations(row)
    assert v["constraint"] == "thermal_current"
    assert math.isclose(v["margin"], 2.0 - I_RMS, rel_tol=1e-12)


def test_rms_current_check_only_under_rms_torque_and_in_the_fast_path():
    r = {k: np.array([v]) for k, v in REDUCER.items()}
    res = score_pairs(PROFILE, MOTOR, r, EvalSettings(thermal="losses"))
    assert "margin_thermal_current_A" not in res
    motors = pd.DataFrame({k: [v] for k, v in MOTOR.items()}, index=["M1"])
    reducers = pd.DataFrame({k: [v] for k, v in REDUCER.items()}, index=["R1"])
    fast = evaluate_fast(PROFILE, motors, reducers, np.array([0]), np.array([0]))
    np.testing.assert_allclose(fast["I_rms_A"], I_RMS, rtol=1e-12)
    assert not fast["feasible"][0]


def test_rms_current_checked_without_loss_data():
    """Torque-only sizing (no R, k_f1, k_f2, P*): I_lim is the chord from the law's stall
    current to its rated current (Eq. 8 at M_0 and M_n), as M_lim is the chord from M_0 to
    M_n. Here M_0 = M_n = g(2 A) = 1.6 N·m: I_lim = 2 A, M_lim = 1.6 N·m at every speed up
    to ω_n, and the standing load of the tests above passes on M_RMS, fails on I_RMS."""
    m = dict(MOTOR, R_ohm=np.nan, k_f1=np.nan, k_f2=np.nan, P_star_W=np.nan)
    m.update(M_0_Nm=1.6, M_n_Nm=1.6)
    r = {k: np.array([v]) for k, v in REDUCER.items()}
    res = score_pairs(PROFILE, {k: np.array([v]) for k, v in m.items()}, r)
    np.testing.assert_allclose(res["M_lim_Nm"], 1.6, rtol=1e-12)
    np.testing.assert_allclose(res["I_lim_A"], 2.0, rtol=1e-12)
    assert res["margin_thermal_Nm"][0] > 0 and not res["feasible"][0]
    (v,) = violations({k: val[0] for k, val in res.items()})
    assert v["constraint"] == "thermal_current"
    assert math.isclose(v["margin"], 2.0 - I_RMS, rel_tol=1e-12)
    motors = pd.DataFrame({k: [v] for k, v in m.items()}, index=["M1"])
    reducers = pd.DataFrame({k: [v] for k, v in REDUCER.items()}, index=["R1"])
    fast = evaluate_fast(PROFILE, motors, reducers, np.array([0]), np.array([0]))
    np.testing.assert_allclose(fast["I_lim_A"], 2.0, rtol=1e-12)
    assert not fast["feasible"][0]


def test_rms_current_chord_falls_with_speed_without_loss_data():
    """The current chord by hand: I_0 = g⁻¹(2.1) = 3 A, I_n = g⁻¹(1.6) = 2 A, ω_n = 100
    rad/s; at ω_m,RMS = 50 rad/s, I_lim = 3 − (3 − 2)·0.5 = 2.5 A (M_lim = 1.85 N·m)."""
    from mdsel.model.pair import limit_columns

    m = dict(MOTOR, R_ohm=np.nan, k_f1=np.nan, k_f2=np.nan, P_star_W=np.nan)
    m.update(M_0_Nm=2.1, M_n_Nm=1.6, omega_n_rad_s=100.0)
    m = {k: np.array([v]) for k, v in m.items()}
    r = {k: np.array([v]) for k, v in REDUCER.items()}
    r.update(omega_in_max_rad_s=np.array([np.nan]), M_out_max_Nm=np.array([np.nan]))
    r.update(M_out_cont_Nm=np.array([np.nan]), M_out_em_Nm=np.array([np.nan]))
    r.update(omega_in_n_rad_s=np.array([np.nan]), rating_cubic=np.array([0.0]))
    r.update(mass_kg=np.array([0.0]))
    m.update(I_inv_max_A=np.array([np.inf]), m_inv_kg=np.array([0.0]), mass_kg=np.array([1.0]))
    t = np.array([0.0, 1.0])
    spinning = Profile(t, np.full(2, 50.0), np.zeros(2), np.zeros(2))
    cols = limit_columns(spinning, m, r, 1)
    np.testing.assert_allclose(cols["I_lim_A"], 2.5, rtol=1e-12)
    np.testing.assert_allclose(cols["M_lim_Nm"], 1.85, rtol=1e-12)


def test_ima_pairs_that_pass_on_rms_torque_and_fail_on_rms_current():
    """Issue 11 cited 8 of 1,055 IMA axis/pair combinations passing M_RMS ≤ M_lim but
    failing I_RMS ≤ I_lim (k_t2 < 0). With today's catalogs (221 units × 8 axes, completed by
    the stored laws of issue 19) it is 10 of 1,768, the worst I_RMS 4.6 % above I_lim: each
    is infeasible, with thermal_current (not thermal) named as the binding check, in the
    fast path and in the exact one alike."""
    from pathlib import Path

    from mdsel.case import load_case
    from mdsel.pairs.evaluate import evaluate_pairs
    from mdsel.pairs.stage2 import evaluate_all

    case = Path(__file__).resolve().parents[2] / "cases" / "ima.yaml"
    prob = load_case(case).machine_problem()
    cand = prob.candidates
    im, ir = cand.pairs()
    hits, total, worst = 0, 0, 0.0
    for axis in prob.axes:
        res = evaluate_all(axis.profile, cand, prob.settings)
        hit = ((res["margin_thermal_Nm"] >= 0) & (res["margin_thermal_current_A"] < 0)).to_numpy()
        total += len(res)
        if not hit.any():
            continue
        hits += int(hit.sum())
        assert not res["feasible"].to_numpy()[hit].any()
        for _, row in res[hit].iterrows():
            names = {v["constraint"] for v in violations(row)}
            assert "thermal_current" in names and "thermal" not in names
        worst = max(worst, float((res["I_rms_A"] / res["I_lim_A"]).to_numpy()[hit].max()))
        exact = evaluate_pairs(
            axis.profile, cand.motors, cand.reducers, im[hit], ir[hit], prob.settings
        )
        assert not exact["feasible"].any()
        assert (exact["margin_thermal_current_A"] < 0).all()
        assert (exact["margin_thermal_Nm"] >= 0).all()
    assert (hits, total) == (10, 1768)
    assert worst - 1 == pytest.approx(0.0463, abs=5e-4)


def test_utilisation_rows_against_hand_values():
    from mdsel.model.limits import margin_column, utilisation

    row = {"M_rms_Nm": 3.0, "M_lim_Nm": 4.0, "M_peak_Nm": 9.0, "M_max_capped_Nm": 6.0,
           "M_vertex_Nm": np.inf, "I_peak_A": 2.0, "I_inv_max_A": np.nan}  # fmt: skip
    rows = {r["check"]: r for r in utilisation(row)}
    assert rows["thermal"]["pct"] == pytest.approx(75.0) and rows["thermal"]["status"] == "ok"
    assert rows["peak_torque"]["pct"] == pytest.approx(150.0)
    assert rows["peak_torque"]["status"] == "exceeded"
    assert rows["torque_current"]["status"] == "no limit"
    assert rows["inverter"]["status"] == "unchecked" and rows["inverter"]["pct"] is None
    assert rows["thermal"]["words"] == "thermal (RMS torque)" and rows["thermal"]["unit"] == "N m"
    assert "thermal_losses" not in rows  # not active under the RMS-torque criterion
    assert margin_column("thermal") == "margin_thermal_Nm"
    assert margin_column("inertia_ratio") == "margin_inertia_ratio"
