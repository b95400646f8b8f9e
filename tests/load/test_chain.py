"""The serial chain of Eq. 3-4 against hand computations."""

import numpy as np
import pytest

from mdsel.load import chain as ch


def test_two_block_chain_by_hand():
    """Gear (τ1 = 0.1) driving a drum (τ2 = 0.05 m/rad) hoisting a load."""
    g1 = ch.Block(tau=0.1, J=0.01, eta_dir=0.9, eta_inv=0.8)
    g2 = ch.Block(tau=0.05, J=0.002, dV=0.3, eta_dir=0.95, eta_inv=0.85)
    p_dot = np.array([1.0, 1.0, -1.0, -1.0, 0.0])
    p_ddot = np.array([2.0, -2.0, 2.0, -2.0, 0.0])
    F = np.array([100.0, -100.0, 100.0, -100.0, 100.0])  # C_p [N]
    states = ch.inverse_kinematics([g1, g2], np.zeros(5), p_dot, p_ddot)
    C1, C2, C3 = ch.chain_torques([g1, g2], states, F)
    np.testing.assert_array_equal(C3, F)
    w2, a2 = p_dot / 0.05, p_ddot / 0.05
    w1, a1 = w2 / 0.1, a2 / 0.1
    np.testing.assert_allclose(states[0].theta_dot, w1)
    for k in range(5):  # Eq. 3 with η̂ of Eq. 4, written out sample by sample
        P3 = F[k] * p_dot[k]
        eta2 = 0.95 if P3 >= 0 else 1 / 0.85
        c2 = 0.002 * a2[k] + 0.3 + 0.05 * F[k] / eta2
        assert C2[k] == pytest.approx(c2)
        eta1 = 0.9 if c2 * w2[k] >= 0 else 1 / 0.8
        assert C1[k] == pytest.approx(0.01 * a1[k] + 0.1 * c2 / eta1)
    np.testing.assert_array_equal(ch.load_torque([g1, g2], states, F), C1)


def test_zero_power_uses_direct_efficiency():
    b = ch.Block(tau=1.0, eta_dir=0.5, eta_inv=0.25)
    st = ch.inverse_kinematics([b], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0])
    np.testing.assert_allclose(ch.load_torque([b], st, [10.0, -10.0]), [20.0, -20.0])


def test_position_dependent_inertia_term():
    """½ dJ/dθ θ̇² of Eq. 3, with dJ given and by central difference."""
    J0, a = 0.02, 0.4
    J = lambda th: J0 * (1 + a * np.cos(th))  # noqa: E731
    dJ = lambda th: -J0 * a * np.sin(th)  # noqa: E731
    th = np.linspace(0, 6, 13)
    w = 3.0 + np.sin(th)
    al = np.cos(th)
    exact = J(th) * al + 0.5 * dJ(th) * w**2
    for block in (ch.Block(J=J, dJ=dJ), ch.Block(J=J)):
        st = ch.forward_kinematics([block], th, w, al)
        np.testing.assert_allclose(ch.load_torque([block], st), exact, rtol=1e-7, atol=1e-10)


def test_forward_kinematics_with_variable_ratio():
    tau = lambda th: 1 + 0.5 * np.sin(th)  # noqa: E731
    b = ch.Block(tau=tau, theta_next=lambda th: th - 0.5 * np.cos(th) + 0.5)
    th = np.array([0.0, 0.5, 1.0])
    w, al = np.array([2.0, 2.0, 2.0]), np.array([1.0, 0.0, -1.0])
    _, s2 = ch.forward_kinematics([b], th, w, al)
    np.testing.assert_allclose(s2.theta_dot, tau(th) * w)
    np.testing.assert_allclose(s2.theta_ddot, tau(th) * al + 0.5 * np.cos(th) * w**2, rtol=1e-7)
    np.testing.assert_allclose(s2.theta, th - 0.5 * np.cos(th) + 0.5)
    with pytest.raises(ValueError, match="constant, nonzero tau"):
        ch.inverse_kinematics([b], th, w, al)
    with pytest.raises(ValueError, match="theta_next or the times"):
        ch.forward_kinematics([ch.Block(tau=tau)], th, w, al)
    t = np.linspace(0, 1, 201)
    s = ch.forward_kinematics([ch.Block(tau=tau)], 2 * t, 2 + 0 * t, 0 * t, t)[1]
    np.testing.assert_allclose(s.theta, 2 * t - 0.5 * np.cos(2 * t) + 0.5, atol=1e-4)


def test_block_validation():
    with pytest.raises(ValueError, match="eta_dir"):
        ch.Block(eta_dir=1.2)
    with pytest.raises(ValueError, match="eta_inv"):
        ch.Block(eta_inv=0.0)
    with pytest.raises(ValueError, match="node states"):
        ch.chain_torques([ch.Block()], [], 0.0)
