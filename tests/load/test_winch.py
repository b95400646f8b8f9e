"""The sonar winch of Sec. 4.1 (Eq. 29-31, Table 1)."""

import math

import numpy as np
import pytest

from mdsel.exceptions import ProfileError
from mdsel.load import motion as mo
from mdsel.load import winch as wi
from mdsel.units import RAD_S_PER_RPM

P = wi.WinchParams()


@pytest.fixture(scope="module")
def profiles():
    return {d: wi.winch_profile(drag=d) for d in wi.DRAG_MODES}


# Table 1 of the paper as printed (A_sonar is printed in m³: it is an area, m²)
TABLE1 = {"J_winch": 0.13, "r": 0.15, "m_sonar": 152.4, "m_wire": 16.5, "eta_winch": 0.95,
          "rho_water": 1030.0, "rho_sonar": 7850.0, "A_sonar": 0.13, "V_sonar": 0.019,
          "c_sonar": 0.96}  # fmt: skip


def test_table1_defaults_are_the_printed_values():
    for key, value in TABLE1.items():
        assert getattr(P, key) == value, key


def test_cycle_time_and_rms_speed(profiles):
    p = profiles["opposing"]
    assert p.t_c == pytest.approx(141.32, abs=0.01)
    assert p.omega_l_rms == pytest.approx(24.43, abs=0.02)
    assert 2000 * RAD_S_PER_RPM / p.omega_l_rms == pytest.approx(8.57, abs=0.02)  # paper: 8.58
    assert 3000 * RAD_S_PER_RPM / p.omega_l_rms == pytest.approx(12.86, abs=0.02)  # paper: 12.87
    assert p.t[0] == 0 and np.all(np.diff(p.t) <= 0.01 + 1e-12)


def test_motion_breakpoints():
    m = wi.winch_motion()
    assert m.t_c == pytest.approx(
        1.5
        + 18.875 / 1.5
        + 2.4
        + 209.915 / 3.9
        + 3.9
        + 4.5
        + 204.875 / 4.5
        + 3
        + 18.875 / 1.5
        + 1.5
    )
    assert m.p[0] == 20 and m.p[-1] == pytest.approx(20) and m.p.min() == pytest.approx(-224)
    np.testing.assert_allclose(np.unique(np.abs(m.a)), [0, 1])
    # the surface is crossed at 1.5 m/s both ways, the speed changes happen under water
    surface = np.flatnonzero(np.isclose(m.p, 0.0, atol=1e-9))
    np.testing.assert_allclose(np.abs(m.v[surface]), [1.5, 1.5])
    k = m.sample(0.01)
    air = m.zone[k.segment] == wi.AIR
    assert np.all(k.theta[air] >= -1e-9) and np.all(k.theta[~air] <= 1e-9)
    assert np.max(np.abs(k.theta_dot[air])) == pytest.approx(1.5)
    down, up = k.theta_dot < 0, k.theta_dot > 0
    assert np.max(-k.theta_dot[down]) == pytest.approx(3.9)
    assert np.max(k.theta_dot[up]) == pytest.approx(4.5)


def test_load_torque_by_hand(profiles):
    """Eq. 29-31 at cruise under water and in the air, both directions."""
    p = profiles["opposing"]
    W_w = 9.81 * 0.019 * (7850 - 1030)
    W_a = 9.81 * 0.019 * 7850
    k = 0.5 * 1030 * 0.96 * 0.13
    r, eta = 0.15, 0.95

    def at(t):
        return p.L[np.argmin(np.abs(p.t - t))]

    assert at(40.0) == pytest.approx((W_w - k * 3.9**2) * r * eta)  # dropping: η̂ = 1/η
    assert at(100.0) == pytest.approx((W_w + k * 4.5**2) * r / eta)  # lifting: η̂ = η
    assert at(8.0) == pytest.approx(W_a * r * eta)  # air, dropping at 1.5 m/s
    assert at(133.0) == pytest.approx(W_a * r / eta)  # air, lifting
    # accelerating downward from rest: L = (W_a − m p̈) r η − J p̈ / r with p̈ = −1
    assert at(0.7) == pytest.approx((W_a - 168.9) * r * eta - 0.13 / r)
    assert at(139.0) == pytest.approx(W_a * r / eta)  # lifting, before the final stop
    assert at(140.5) == pytest.approx((W_a - 168.9) * r / eta - 0.13 / r)


def test_drag_readings_differ_only_when_dropping_under_water(profiles):
    a, b = profiles["opposing"], profiles["as_printed"]
    np.testing.assert_array_equal(a.t, b.t)
    diff = np.abs(a.L - b.L) > 1e-9
    assert np.all(a.omega_l[diff] <= 0)
    k = 0.5 * 1030 * 0.96 * 0.13
    i = np.argmin(np.abs(a.t - 40.0))
    assert b.L[i] - a.L[i] == pytest.approx(2 * k * 3.9**2 * 0.15 * 0.95)


def test_energies(profiles):
    """Net ∫Lω_l dt and the lifting phases only (no regeneration), both drag readings."""
    a, b = profiles["opposing"], profiles["as_printed"]
    assert a.E_m == pytest.approx(528.6e3, rel=1e-3)
    assert b.E_m == pytest.approx(124.8e3, rel=1e-3)
    assert wi.lifting_energy(a) == pytest.approx(625.0e3, rel=1e-3)
    assert wi.lifting_energy(b) == pytest.approx(wi.lifting_energy(a))
    assert a.L_rms == pytest.approx(262.1, rel=1e-3)
    assert b.L_rms == pytest.approx(330.1, rel=1e-3)


def test_sampling_step_does_not_change_the_results(profiles):
    coarse = wi.winch_profile(dt_s=0.1)
    fine = profiles["opposing"]
    assert coarse.t_c == fine.t_c
    assert coarse.omega_l_rms == pytest.approx(fine.omega_l_rms, rel=1e-4)
    assert coarse.E_m == pytest.approx(fine.E_m, rel=1e-4)
    assert coarse.L_rms == pytest.approx(fine.L_rms, rel=1e-3)
    assert set(np.round(wi.winch_motion().t, 9)) <= set(np.round(coarse.t, 9))


def test_eq31_is_the_one_block_chain():
    m = wi.winch_motion()
    k = m.sample(1.0)
    L, T = wi.winch_load(k, m.zone[k.segment])
    eta_hat = np.where(T * k.theta_dot >= 0, 0.95, 1 / 0.95)
    # t = 0: at rest, the instant the drop begins (θ̇ < 0 right after, T > 0): the drop's
    # side, the winch back-driven (one-sided at rest, issue 20), not the direct efficiency
    assert k.theta_dot[0] == 0 and k.theta_dot[1] < 0 and T[0] > 0
    eta_hat[0] = 1 / 0.95
    np.testing.assert_allclose(L, T * 0.15 / eta_hat + 0.13 * k.theta_ddot / 0.15)  # Eq. 31


def test_parameters_and_errors():
    with pytest.raises(ValueError, match="drag"):
        wi.winch_forces(1.0, 0.0, True, P, drag="signed")
    with pytest.raises(ValueError, match="eta_winch"):
        wi.WinchParams(eta_winch=1.1)
    with pytest.raises(ValueError, match="r must be > 0"):
        wi.WinchParams(r=0.0)
    with pytest.raises(ProfileError, match="slack"):  # a fast drop: drag beats the weight
        wi.winch_profile(P.with_(p_dot_2d=6.0), dt_s=0.1)
    p = wi.winch_profile(P.with_(depth=100.0, r=0.2), dt_s=0.1)
    assert p.t_c < 141 and math.isfinite(p.E_m)


def test_peaks_are_exact_at_any_step():
    """Issue 11: the peak is a one-sided value at a breakpoint, so it does not depend on
    the sampling step (averaging the two sides made it ≈ 1 % low and step dependent)."""
    peaks = [np.max(np.abs(wi.winch_profile(dt_s=dt).L)) for dt in (0.5, 0.01)]
    assert peaks[0] == pytest.approx(peaks[1], rel=1e-12)


def test_a_step_longer_than_a_crossing_is_refused():
    """Issue 11: ``dt_s: 1.0e+6`` was accepted. The shortest crossing of a medium is the
    air, 1.5 s + 12.583 s (module docstring) each way."""
    air = 1.5 + (P.h_air - 0.5 * P.p_dot_1**2 / P.p_ddot_0) / P.p_dot_1
    with pytest.raises(mo.SamplingError, match=rf"\({air:.4g} s in the air\)"):
        wi.winch_profile(dt_s=1.0e6)
    with pytest.raises(mo.SamplingError, match="more than 1,000,000 samples"):
        wi.winch_profile(dt_s=1.0e-9)


def test_the_coarsest_step_allowed_stays_close_to_the_fine_one(profiles):
    """At dt = the air crossing every phase still has MIN_INTERVALS intervals: the peaks
    are exact and the RMS values within 0.1 % of dt = 0.01 s."""
    fine = profiles["opposing"]
    coarse = wi.winch_profile(dt_s=14.08)
    assert np.max(np.abs(coarse.L)) == pytest.approx(np.max(np.abs(fine.L)), rel=1e-12)
    assert coarse.L_rms == pytest.approx(fine.L_rms, rel=1e-3)
    assert coarse.omega_l_rms == pytest.approx(fine.omega_l_rms, rel=1e-3)
    assert coarse.E_m == pytest.approx(fine.E_m, rel=1e-3)
