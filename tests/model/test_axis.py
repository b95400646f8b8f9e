"""The servo axis (mdsel/model/axis.py, reducer.py): Eq. 1-2, 12-14, 22-24, 27."""

import numpy as np
import pytest

from mdsel.model.axis import cycle_energy, motor_torque, power_terms
from mdsel.model.inverter import assign_inverter, inverter_loss
from mdsel.model.reducer import eta_hat, reflected_load

MOTOR = dict(
    J_m=4.22e-4, d_m=2e-3, k_t1=1.627, k_t2=-1.1e-3, R=1.81, d_r=1.5,
    k_f1=0.117, k_f2=3e-5, k_i0=60.0, k_i1=1.3, k_i2=0.6,
)  # fmt: skip
BETA, J_R, ETA_DIR, ETA_INV = 8.4, 4.264e-4, 0.96, 0.94


def test_eq22_against_hand_computation():
    omega_l, omega_l_dot, L = 20.0, 1.5, 300.0  # load takes power: η̂ = η_dir
    L_hat = float(reflected_load(L, omega_l, ETA_DIR, ETA_INV))
    M = float(motor_torque(BETA, MOTOR["J_m"], J_R, MOTOR["d_m"], omega_l, omega_l_dot, L_hat))
    hand = 8.4 * ((4.22e-4 + 4.264e-4) * 1.5 + 2e-3 * 20.0) + 300.0 / (8.4 * 0.96)
    assert M == pytest.approx(hand, rel=1e-12)
    assert M == pytest.approx(0.346690 + 37.202381, abs=1e-5)  # inertia+damping, load


def test_eq2_efficiency_switches_on_the_sign_of_load_power():
    L = np.array([300.0, 300.0, -300.0, -300.0, 300.0])
    w = np.array([20.0, -20.0, 20.0, -20.0, 0.0])
    # L ω_l > 0: the load takes power through η_dir; < 0: it returns it, η̂ = 1/η_inv
    expected = np.array([ETA_DIR, 1 / ETA_INV, 1 / ETA_INV, ETA_DIR, ETA_DIR])
    assert eta_hat(L * w, ETA_DIR, ETA_INV) == pytest.approx(expected)
    assert reflected_load(L, w, ETA_DIR, ETA_INV) == pytest.approx(L / expected)
    # returned power is reduced by the reducer (L η_inv), taken power increased (L / η_dir)
    assert abs(reflected_load(-300.0, 20.0, ETA_DIR, ETA_INV)) == pytest.approx(300 * 0.94)


def test_eq12_inverter_loss():
    I = np.array([-10.0, 0.0, 10.0])
    assert inverter_loss(I, 60.0, 1.3, 0.6) == pytest.approx([133.0, 60.0, 133.0])
    assert inverter_loss(np.inf, 0.0, 0.0, 0.0) == 0.0  # no term: no loss, even at I = inf


def test_inverter_assignment_smallest_that_covers():
    I_inv = [4.7, 9.5, 18.9, 37.7]
    assert assign_inverter([1.0, 4.7, 9.6, 37.7, 40.0], I_inv).tolist() == [0, 0, 2, 3, -1]


def test_eq24_power_terms_against_hand_values():
    """One motoring sample (L ω_l > 0: L/η_dir) and one regenerating (L ω_l < 0: L η_inv),
    both at ω_l = 10 rad/s, ω̇_l = 0 (ω_m = 84 rad/s); hand values from Eq. 8 as printed,
    (k_t1 − √(k_t1² − 4|k_t2||M|)) / (2|k_t2|), and Eq. 9, 10, 12."""
    omega_l, omega_l_dot = np.array([10.0, 10.0]), np.array([0.0, 0.0])
    L_hat = reflected_load(np.array([250.0, -250.0]), omega_l, ETA_DIR, ETA_INV)
    keys = {"J_m": "J_m_kgm2", "R": "R_ohm"}
    m = {keys.get(k, k): np.array([[v]]) for k, v in MOTOR.items()}
    out = power_terms(np.array([[BETA]]), m, np.array([[J_R]]), omega_l, omega_l_dot, L_hat)
    hand = {
        # 8.4·(2e-3·10) + 250/(0.96·8.4);  8.4·(2e-3·10) − 250·0.94/8.4
        "M": [31.169984, -27.808190],
        "omega_m": [84.0, 84.0],
        "I": [19.412738, 17.293901],
        "P_mech": [2618.2787, -2335.888],
        "P_cu": [1023.1596, 811.99954],  # 1.5 · 1.81 · I²
        "P_fe": [10.03968, 10.03968],  # 0.117 · 84 + 3e-5 · 84²
        "P_inv": [311.34919, 261.92948],  # 60 + 1.3 I + 0.6 I²
        "P_el": [3962.8272, -1251.9193],
    }
    for k, v in hand.items():
        assert out[k][0] == pytest.approx(v, rel=1e-6), k
    # Eq. 24 as printed, d_r (R + k_i2) I², would add (d_r − 1) k_i2 I² = 0.3 I²: not followed
    printed = 2618.2787 + 1.5 * (1.81 + 0.6) * 19.412738**2 + 10.03968 + 60 + 1.3 * 19.412738
    assert printed - out["P_el"][0, 0] == pytest.approx(0.3 * 19.412738**2, rel=1e-5)


def test_power_terms_beyond_the_vertex_give_no_current():
    # vertex of M = 1 I − 0.01 I²: 25 N·m at 50 A; 30 N·m asks for a current no law gives
    m = {k: np.array([[v]]) for k, v in MOTOR.items()}
    m.update(J_m_kgm2=np.array([[0.0]]), R_ohm=m["R"], k_t1=np.array([[1.0]]))
    m["k_t2"] = np.array([[-0.01]])
    out = power_terms(np.array([[1.0]]), m, np.array([[0.0]]), np.zeros(1), np.zeros(1),
                      np.array([30.0]))  # fmt: skip
    assert np.isinf(out["I"][0, 0]) and np.isinf(out["P_el"][0, 0])


def test_eq27_cycle_energy_net_none_and_braking():
    t = np.linspace(0.0, 4.0, 5)
    w = np.full(5, 1.0)
    w[[0, -1]] = 0.5  # trapezoidal weights, dt = 1 s
    P = np.array([100.0, 100.0, -50.0, -50.0, 100.0])  # W
    E_net, brake_net = cycle_energy(P, w, "net")
    E_none, brake_none = cycle_energy(P, w, "none")
    assert E_net == pytest.approx(np.trapezoid(P, t))  # Eq. 27: the net integral
    assert E_none == pytest.approx(np.trapezoid(np.maximum(P, 0), t))
    assert brake_net == brake_none == pytest.approx(np.trapezoid(np.maximum(-P, 0), t))
    assert E_none - E_net == pytest.approx(brake_none)  # none = net + what the resistor dumps
    with pytest.raises(ValueError, match="regeneration"):
        cycle_energy(P, w, "shared_bus")  # a bus-level mode, not a per-axis one


def test_eq27_energy_of_many_pairs_at_once():
    w = np.array([0.5, 1.0, 0.5])
    P = np.array([[10.0, -10.0, 10.0], [1.0, 2.0, 3.0]])
    E, brake = cycle_energy(P, w, "none")
    assert E == pytest.approx([10.0, 4.0]) and brake == pytest.approx([10.0, 0.0])


def test_shared_bus_energy_by_hand():
    """Two axes over t_c = 1 s: P_1 = 100 − 200 t (sampled at 3 instants), P_2 = −50 + 100 t
    (at 5). Alone, without regeneration, each spends ∫ max(P, 0): 25 J and 12.5 J; on one
    bus the sum 50 − 100 t spends ∫_0^½ (50 − 100 t) dt = 12.5 J and the bus dumps 12.5 J;
    peaks 50 W drawn, 50 W regenerated."""
    from mdsel.model.axis import shared_bus_energy

    t1, t2 = np.linspace(0, 1, 3), np.linspace(0, 1, 5)
    P1, P2 = 100 - 200 * t1, -50 + 100 * t2
    bus = shared_bus_energy([t1, t2], [P1, P2], 1.0, n=2001)  # t = ½ on the grid: exact
    assert bus == pytest.approx(
        {"energy_J": 12.5, "braking_J": 12.5, "peak_power_W": 50.0, "peak_regenerated_W": 50.0},
        rel=1e-12,
    )
    w1 = np.array([0.25, 0.5, 0.25])
    assert cycle_energy(P1, w1, "none")[0] == pytest.approx(25.0)  # each alone: 25 J
    assert shared_bus_energy([t1], [P1], 1.0, n=2000)["energy_J"] == pytest.approx(25.0, rel=1e-6)


def test_eq2_one_sided_at_rest():
    """At ω = 0 with ω̇ ≠ 0 the sample ends or begins a move: the power's sign is the
    limit from that side (issue 20). Samples: a move forward that stops (index 2), a dwell,
    a move backward that starts (index 4), a reversal (index 7) and a dwell."""
    from mdsel.model.reducer import power_sign

    omega = np.array([1.0, 0.5, 0.0, 0.0, 0.0, -0.5, -0.2, 0.0, 0.3, 0.0])
    omega_dot = np.array([-1.0, -1.0, -1.0, 0.0, -1.0, -1.0, 1.0, 1.0, 1.0, 0.0])
    L = np.full(10, 2.0)
    s = power_sign(L, omega, omega_dot)
    # 2 ends the forward move (L ω > 0 on its side), 4 begins the backward one (L ω < 0)
    np.testing.assert_array_equal(s, [1, 1, 1, 0, -1, -1, -1, 0, 1, 0])
    # without ω̇: the sign of L ω, 0 at rest (the direct efficiency)
    np.testing.assert_array_equal(power_sign(L, omega), [1, 1, 0, 0, 0, -1, -1, 0, 1, 0])
    L_hat = reflected_load(L, omega, ETA_DIR, ETA_INV, omega_l_dot=omega_dot)
    assert L_hat[2] == pytest.approx(2.0 / ETA_DIR) and L_hat[4] == pytest.approx(2.0 * ETA_INV)
