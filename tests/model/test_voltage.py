"""The voltage-limited torque envelope (mdsel/model/voltage.py, issue 20 item 1) against
hand values: the L = 0 closed form, the no-load speed, a catalog motor worked by hand, the
rated points of the MS2N and AM8000 tables, and the check in the pair model and the fast
path (beyond the paper: docs/model.md, "Voltage-limited torque")."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from mdsel.load.profile import Profile
from mdsel.model.pair import score_pairs
from mdsel.model.voltage import (
    dc_link_from_line,
    operating_voltage_constant,
    voltage_current,
    voltage_torque,
)
from mdsel.pairs.evaluate import evaluate_pairs
from mdsel.pairs.fast import evaluate_fast

ODC = Path(__file__).resolve().parents[2] / "catalogs" / "odc"


def test_no_inductance_closed_form():
    # k_e = 1 V s/rad, R = 2 Ω (R_ph = 1), L = 0, V_DC = 600 V, ω = 100 rad/s:
    # V_ph = 600/√6 = 244.949, E_ph = 100/√3 = 57.735, I = (V_ph − E_ph)/R_ph = 187.214 A
    I = voltage_current(100.0, 1.0, 2.0, 0.0, 4, 600.0)
    assert I == pytest.approx(244.94897 - 57.73503, rel=1e-6)
    # generating: the drop over R works against E, I = (V_ph + E_ph)/R_ph = 302.684 A
    I_gen = voltage_current(100.0, 1.0, 2.0, 0.0, 4, 600.0, motoring=False)
    assert I_gen == pytest.approx(244.94897 + 57.73503, rel=1e-6)


def test_no_load_speed_gives_no_torque():
    # E_ph = V_ph at ω_0 = √3 V_DC/(√6 k_e) = 600/(√2 · 1) = 424.264 rad/s, with any L
    w0 = 600.0 / math.sqrt(2.0)
    args = (1.0, 2.0, 0.01, 4, 600.0, 1.0, 0.0, 1e3)
    assert voltage_torque(w0, *args) == pytest.approx(0.0, abs=1e-9)
    assert voltage_torque(1.01 * w0, *args) == 0.0
    assert voltage_torque(0.99 * w0, *args) > 0.0
    # at standstill the voltage allows V_ph/R_ph = 244.9 A: the cap M_max = 100 N·m binds
    assert voltage_torque(0.0, 1.0, 2.0, 0.01, 4, 600.0, 1.0, 0.0, 100.0) == 100.0


def test_unknown_data_is_unchecked():
    assert np.isnan(voltage_torque(100.0, np.nan, 2.0, 0.01, 4, 600.0, 1.0, 0.0, 10.0))
    assert np.isnan(voltage_torque(100.0, 1.0, 2.0, np.nan, 4, 600.0, 1.0, 0.0, 10.0))
    assert np.isnan(voltage_torque(100.0, 1.0, 2.0, 0.01, 4, np.nan, 1.0, 0.0, 10.0))


def test_beckhoff_am8031_rated_point_by_hand():
    # AM8031-0C (catalogs/odc/beckhoff_am8000_self_400v_3000rpm.csv): k_e 0.945380 V s/rad,
    # R 51 Ω, L 134 mH line-to-line, 4 pole pairs; rated 1.34 N m, 0.95 A at 3000 rpm.
    # 400 V mains: V_DC = 1.35 · 400 = 540 V, V_ph = 540/√6 = 220.454 V;
    # ω_n = 314.159 rad/s, E_ph = 0.945380 · 314.159/√3 = 171.473 V, R_ph = 25.5 Ω,
    # X = 4 · 314.159 · 0.067 = 84.195 Ω; R_ph² + X² = 7738.2;
    # √(R_ph² V_ph² + X² (V_ph² − E_ph²)) = √(31.603e6 + 136.06e6) = 12948.3;
    # I_v = (12948.3 − 25.5 · 171.473)/7738.2 = 1.1083 A ≥ 0.95 A: inside the envelope
    V_DC = float(dc_link_from_line(400.0))
    assert V_DC == pytest.approx(540.0)
    I = voltage_current(314.159265, 0.945380361966, 51.0, 0.134, 4, V_DC)
    assert I == pytest.approx(1.1083, rel=1e-4)
    # with the sheet's k_T = 1.37 N m/A (linear law): M_v = 1.518 N m ≥ M_n = 1.34 N m
    assert voltage_torque(314.159265, 0.945380361966, 51.0, 0.134, 4, V_DC, 1.37, 0.0, 6.1) == (
        pytest.approx(1.37 * 1.1083, rel=1e-4)
    )


def _rated_rows() -> pd.DataFrame:
    files = sorted(ODC.glob("rexroth_ms2n_*_400v_*.csv")) + sorted(
        ODC.glob("beckhoff_am8000_*_400v_*.csv")
    )
    return pd.concat([pd.read_csv(f, comment="#") for f in files], ignore_index=True)


def test_rated_points_of_ms2n_and_am8000_at_400v():
    # every row of the 400 V tables: is the rated current I_n available at the rated speed
    # n_n (a maker's printed fact) on a 540 V link (1.35 × 400 V, also the ctrlX XCS2's
    # printed DC bus)? Measured, not tuned (docs/model.md reports it). With the sheets'
    # 20 °C k_e only 158 of 251 rows pass (at √2 · 400 = 566 V, 244; at 600 V, 251): the
    # model was too conservative. The makers print k_e at 20 °C but M_0, I_0 at 100 K
    # winding overtemperature (Rexroth MS2N PR11 ch. 6, "Km at 20 °C, M0 and I0 at 100 K";
    # Beckhoff AM8000 BA 4.9.1 sec. 4.1, "100 K ... except the voltage constant (20 °C)",
    # both via the open drive-train catalogue's notes): with the hot flux
    # k_e = min(k_e, M_0/(√3 I_0)) 250 of 251 pass; the one left, MS2N07-C0BNL, needs
    # 542 V (0.4 % above 540 V). Hot R too (×1.39 at 100 K) would leave 247 (worst 549 V).
    d = _rated_rows()
    w = d["n_n_rpm"].to_numpy() * math.pi / 30
    rest = (d["R_ohm"], d["L_H"], d["pole_pairs"])
    cold = voltage_current(w, d["k_e_Vs_rad"], *rest, 540.0)
    assert len(d) == 251 and np.isfinite(cold).all()
    assert int((cold >= d["I_n_A"]).sum()) == 158
    assert int((voltage_current(w, d["k_e_Vs_rad"], *rest, 600.0) >= d["I_n_A"]).sum()) == 251
    k_e = operating_voltage_constant(d["k_e_Vs_rad"], d["M_0_Nm"], d["I_0_A"])
    hot = voltage_current(w, k_e, *rest, 540.0) >= d["I_n_A"]
    assert int(hot.sum()) == 250 and list(d["name"][~hot]) == ["MS2N07-C0BNL"]
    assert (voltage_current(w, k_e, *rest, 545.0) >= d["I_n_A"]).all()


def test_operating_voltage_constant_by_hand():
    # MS2N03-A0BYN: k_e 0.181437 V s/rad (20 °C), M_0 0.53 N m at I_0 1.85 A (100 K):
    # M_0/(√3 I_0) = 0.53/(1.73205 · 1.85) = 0.165402 < k_e: the hot value
    assert operating_voltage_constant(0.181436635, 0.53, 1.85) == pytest.approx(0.165402, rel=1e-5)
    # never above the printed k_e; no stall point: k_e as printed
    assert operating_voltage_constant(0.1, 0.53, 1.85) == 0.1
    assert operating_voltage_constant(0.1, np.nan, 1.85) == 0.1


T = np.linspace(0.0, 1.0, 101)
MOTOR = {  # linear law k_t1 = 1; k_e = 1 V s/rad, R = 2 Ω, L = 0, V_DC = 600 V
    "J_m_kgm2": 1e-4, "d_m": 0.0, "k_t1": 1.0, "k_t2": 0.0, "R_ohm": 2.0, "d_r": 1.5,
    "k_f1": 0.0, "k_f2": 0.0, "k_i0": 0.0, "k_i1": 0.0, "k_i2": 0.0, "P_star_W": 1e9,
    "M_max_eff_Nm": 1e3, "omega_max_rad_s": 1e4, "M_n_Nm": 1e3, "omega_n_rad_s": 1e4,
    "k_e_Vs_rad": np.array([1.0, np.nan]), "L_H": 0.0, "pole_pairs": 4.0, "V_DC_V": 600.0,
}  # fmt: skip


@pytest.mark.parametrize(
    ("L", "margin"),
    [(500.0, 216.0815 - 100.0), (1500.0, 216.0815 - 300.0), (-1500.0, 273.8165 - 300.0)],
)
def test_check_in_the_pair_model(L, margin):
    # ω_l = 10 rad/s, β = 5: ω_m = 50 rad/s, M = L/5 at every sample; E_ph = 28.8675 V,
    # motoring I_v = 244.9490 − 28.8675 = 216.0815 A, generating 244.9490 + 28.8675
    prof = Profile(T, np.full_like(T, 10.0), np.zeros_like(T), np.full_like(T, L))
    red = {"beta": np.array([5.0, 5.0]), "J_r_kgm2": 0.0, "eta_dir": 1.0, "eta_inv": 1.0}
    res = score_pairs(prof, MOTOR, red)
    assert res["M_volt_Nm"][0] == pytest.approx(abs(L) / 5)
    assert res["margin_voltage_torque_Nm"][0] == pytest.approx(margin, rel=1e-6)
    assert res["feasible"][0] == (margin >= 0)
    # no k_e: unchecked (NaN), never failed
    assert np.isnan(res["margin_voltage_torque_Nm"][1]) and np.isnan(res["M_volt_lim_Nm"][1])
    assert res["feasible"][1]


def test_fast_path_decides_as_the_model():
    t = np.linspace(0.0, 1.0, 401)
    omega = 40.0 * np.sin(np.pi * t) ** 2
    prof = Profile(t, omega, np.gradient(omega, t), 2.0 + 0.1 * np.gradient(omega, t))
    k_e = np.array([0.2, 0.5, 0.9, np.nan, 1.4])
    motors = pd.DataFrame(
        {**{k: v for k, v in MOTOR.items() if np.ndim(v) == 0}, "k_e_Vs_rad": k_e,
         "L_H": 0.02, "mass_kg": 1.0, "m_inv_kg": 0.0},
        index=[f"M{i}" for i in range(5)],
    )  # fmt: skip
    reducers = pd.DataFrame(
        {"beta": [1.0, 3.0, 8.0], "J_r_kgm2": 1e-6, "eta_dir": 0.9, "eta_inv": 0.8,
         "mass_kg": 0.1},
        index=["R0", "R1", "R2"],
    )  # fmt: skip
    im, ir = (a.ravel() for a in np.meshgrid(range(5), range(3), indexing="ij"))
    ref = evaluate_pairs(prof, motors, reducers, im, ir)
    res = evaluate_fast(prof, motors, reducers, im, ir)
    m = ref["margin_voltage_torque_Nm"].to_numpy()
    assert (m < 0).any() and (m >= 0).any() and np.isnan(m).sum() == 3  # M3: no k_e
    np.testing.assert_array_equal(res["feasible"], ref["feasible"])
    np.testing.assert_allclose(res["margin_voltage_torque_Nm"], m, rtol=1e-12)
