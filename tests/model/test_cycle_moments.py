"""Closed-form cycle moments and the stacked stage-1 scoring: mdsel.model.cycle_moments.

Hand values on a three-sample profile, and the one path (``score_pairs``) on random pairs
and profiles, for the closed forms (k_t2 = 0, net) and the per-sample route (k_t2 < 0,
regeneration none, idle drag).
"""

from __future__ import annotations

import numpy as np
import pytest

from mdsel.load.profile import Profile
from mdsel.model.cycle_moments import (
    StackedLoad,
    load_signals,
    mean_square_torque,
    mechanical_energy,
    score_stacked,
    second_moments,
    torque_coefficients,
)
from mdsel.model.limits import scaled_margins
from mdsel.model.moments import ProfileMoments
from mdsel.model.pair import EvalSettings, score_pairs

# t = 0, 1, 2 s: trapezoidal weights 0.5, 1, 0.5 s
TINY = Profile(t=[0.0, 1.0, 2.0], omega_l=[0.0, 1.0, 0.0], omega_l_dot=[1.0, 0.0, -1.0],
               L=[2.0, -1.0, 1.0])  # fmt: skip
# β 2, J_m + J_r = 0.15 kg m², η_dir 0.8, η_inv 0.5; linear law k_t1 = 2 N m/A
PAIR_M = {"J_m_kgm2": 0.1, "d_m": 0.0, "k_t1": 2.0, "k_t2": 0.0, "R_ohm": 1.0, "d_r": 1.5,
          "k_f1": 0.1, "k_f2": 0.01, "k_i0": 1.0, "k_i1": 0.5, "k_i2": 0.1}  # fmt: skip
PAIR_R = {"beta": 2.0, "J_r_kgm2": 0.05, "eta_dir": 0.8, "eta_inv": 0.5}


def test_tiny_profile_by_hand():
    """Worked by hand. L ω_l = 0, −1, 0: taken, returned, taken, so L/η̂ = 2.5, −0.5,
    1.25 N m; M = 0.3 ω̇ + L̂/2 = 1.55, −0.25, 0.325 N m. ∫M² = 0.5·2.4025 + 0.0625 +
    0.5·0.105625 = 1.3165625 N² m² s; ∫M ω_m = 2·(−0.25·1) = −0.5 J; copper 1.5·1·∫M²/4
    = 0.4937109375 J; iron 0.1·2·1 + 0.01·4·1 = 0.24 J; inverter 1·2 + 0.5·(1.1875/2) +
    0.1·(1.3165625/4) = 2.3297890625 J; energy (net) 2.5635 J."""
    x = load_signals(ProfileMoments(TINY))
    assert x[2].tolist() == [2.0, 0.0, 1.0] and x[3].tolist() == [0.0, -1.0, 0.0]
    v = torque_coefficients(2.0, 0.1, 0.05, 0.0, 0.8, 0.5)
    assert v == pytest.approx([0.3, 0.0, 0.625, 0.25, 0.0])
    S = second_moments(x, TINY.w)
    assert mean_square_torque(v, S, 1.0) == pytest.approx(1.3165625, rel=1e-14)
    assert mechanical_energy(v, 2.0, (x * TINY.w) @ TINY.omega_l) == pytest.approx(-0.5)
    m = {k: np.array([v_]) for k, v_ in PAIR_M.items()}
    r = {k: np.array([v_]) for k, v_ in PAIR_R.items()}
    res = score_stacked(StackedLoad.of([TINY]), m, r, EvalSettings())
    assert res["M_rms_Nm"][0, 0] == pytest.approx(np.sqrt(1.3165625 / 2), rel=1e-14)
    assert res["M_peak_Nm"][0, 0] == pytest.approx(1.55, rel=1e-14)
    assert res["E_copper_J"][0, 0] == pytest.approx(0.4937109375, rel=1e-14)
    assert res["E_iron_J"][0, 0] == pytest.approx(0.24, rel=1e-14)
    assert res["energy_J"][0, 0] == pytest.approx(2.5635, rel=1e-13)
    # the one path gives the same hand values
    one = score_pairs(TINY, m, r, EvalSettings())
    assert one["energy_J"][0] == pytest.approx(2.5635, rel=1e-13)
    assert one["M_peak_Nm"][0] == pytest.approx(1.55, rel=1e-14)


def _profile(rng, n, name):
    t = np.sort(rng.uniform(0, 3, n))
    t = np.concatenate([[0.0], t, [3.0]])
    return Profile(t, rng.normal(0, 20, t.size), rng.normal(0, 300, t.size),
                   rng.normal(0, 5, t.size), name=name, J_l=0.01)  # fmt: skip


def _pairs(rng, k, quadratic):
    m = {
        "J_m_kgm2": rng.uniform(1e-4, 1e-3, k), "d_m": rng.uniform(0, 1e-3, k),
        "k_t1": rng.uniform(0.5, 2, k),
        "k_t2": -rng.uniform(0, 5e-3, k) if quadratic else np.zeros(k),
        "R_ohm": rng.uniform(0.2, 3, k), "d_r": np.full(k, 1.5),
        "k_f1": rng.uniform(0, 0.05, k), "k_f2": rng.uniform(0, 1e-5, k),
        "k_i0": rng.uniform(0, 30, k), "k_i1": rng.uniform(0, 5, k), "k_i2": rng.uniform(0, 1, k),
        "P_star_W": rng.uniform(50, 300, k), "M_max_eff_Nm": rng.uniform(5, 30, k),
        "omega_max_rad_s": rng.uniform(300, 600, k), "M_n_Nm": rng.uniform(2, 10, k),
        "M_0_Nm": rng.uniform(2, 12, k), "omega_n_rad_s": rng.uniform(200, 400, k),
        "mass_kg": rng.uniform(1, 9, k), "I_inv_max_A": rng.uniform(10, 40, k),
    }  # fmt: skip
    r = {
        "beta": rng.uniform(0.5, 12, k), "J_r_kgm2": rng.uniform(0, 1e-4, k),
        "eta_dir": rng.uniform(0.7, 1, k), "eta_inv": rng.uniform(0.5, 1, k),
        "mass_kg": rng.uniform(0, 3, k), "omega_in_max_rad_s": rng.uniform(300, 800, k),
        "M_out_max_Nm": rng.uniform(10, 80, k), "M_idle_Nm": rng.uniform(0, 0.2, k),
    }  # fmt: skip
    return m, r


COLUMNS = ("energy_J", "E_copper_J", "E_iron_J", "P_loss_mean_W", "M_rms_Nm", "M_peak_Nm",
           "M_lim_Nm", "omega_m_peak_rad_s", "L_rating_Nm", "mass_kg")  # fmt: skip


@pytest.mark.parametrize(
    "quadratic, settings",
    [
        (False, EvalSettings()),  # closed forms
        (True, EvalSettings()),  # per-sample currents
        (False, EvalSettings(regeneration="none", idle_loss=True)),  # per-sample powers
        (True, EvalSettings(thermal="losses", chunk_values=500)),  # in chunks of points
    ],
)
def test_stacked_equals_the_one_path(quadratic, settings):
    """Three random profiles stacked, 40 random pairs: every column and every stage-1
    margin equals score_pairs axis by axis (and scaled_margins over the list of axes)."""
    rng = np.random.default_rng(7 + quadratic)
    profiles = [_profile(rng, n, f"a{n}") for n in (5, 40, 17)]
    m, r = _pairs(rng, 40, quadratic)
    res = score_stacked(StackedLoad.of(profiles), m, r, settings)
    per_axis = [score_pairs(p, m, r, settings) for p in profiles]
    for a, one in enumerate(per_axis):
        for c in COLUMNS:
            got = np.broadcast_to(res[c], (40, len(profiles)))[:, a]
            np.testing.assert_allclose(got, one[c], rtol=1e-11, atol=1e-12, err_msg=c)
    g_stacked = scaled_margins(res, settings.thermal)
    g_list = scaled_margins(per_axis, settings.thermal)
    assert list(g_stacked) == list(g_list) and "speed" in g_list
    for name, g in g_list.items():
        np.testing.assert_allclose(g_stacked[name], g, rtol=1e-11, atol=1e-12, err_msg=name)


def test_beyond_the_vertex_is_infinite_energy_as_the_model():
    """A torque beyond the vertex of Eq. 6 has no current: energy inf in both paths."""
    m = {k: np.array([v_]) for k, v_ in PAIR_M.items()} | {"k_t2": np.array([-1.0])}
    r = {k: np.array([v_]) for k, v_ in PAIR_R.items()}
    res = score_stacked(StackedLoad.of([TINY]), m, r, EvalSettings())
    one = score_pairs(TINY, m, r, EvalSettings())
    assert np.isinf(one["energy_J"][0]) and np.isinf(res["energy_J"][0, 0])
