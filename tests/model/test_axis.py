"""The servo axis (mdsel/model/axis.py, reducer.py): Eq. 1-2, 12-14, 22-24, 27."""

import numpy as np
import pytest

from mdsel.model.axis import axis_power_terms, cycle_energy, electric_power, motor_torque
from mdsel.model.inverter import assign_inverter, inverter_loss
from mdsel.model.reducer import DIRECT_DRIVE, eta_hat, reflected_load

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


def test_direct_drive_is_ideal():
    assert DIRECT_DRIVE["beta"] == 1.0 and DIRECT_DRIVE["J_r_kgm2"] == 0.0
    L = np.array([5.0, -5.0])
    assert reflected_load(L, np.array([1.0, 1.0]), 1.0, 1.0) == pytest.approx(L)


def test_eq12_inverter_loss():
    I = np.array([-10.0, 0.0, 10.0])
    assert inverter_loss(I, 60.0, 1.3, 0.6) == pytest.approx([133.0, 60.0, 133.0])
    assert inverter_loss(np.inf, 0.0, 0.0, 0.0) == 0.0  # no term: no loss, even at I = inf


def test_inverter_assignment_smallest_that_covers():
    I_inv = [4.7, 9.5, 18.9, 37.7]
    assert assign_inverter([1.0, 4.7, 9.6, 37.7, 40.0], I_inv).tolist() == [0, 0, 2, 3, -1]


def test_eq24_power_terms():
    omega_l = np.array([0.0, 10.0, -25.0, 30.0])
    omega_l_dot = np.array([1.0, 0.0, -1.0, 0.5])
    L = np.array([200.0, 250.0, -100.0, 430.0])
    L_hat = reflected_load(L, omega_l, ETA_DIR, ETA_INV)
    m = {k: np.array([[v]]) for k, v in MOTOR.items()}
    out = axis_power_terms(np.array([[BETA]]), m, L_hat, omega_l, omega_l_dot, J_R)
    M, w_m, I = out["M"][0], out["omega_m"][0], out["I"][0]
    assert w_m == pytest.approx(BETA * omega_l)
    assert 1.627 * I - 1.1e-3 * I**2 == pytest.approx(np.abs(M))  # Eq. 23
    assert out["P_mech"][0] == pytest.approx(M * w_m)
    assert out["P_cu"][0] == pytest.approx(1.5 * 1.81 * I**2)
    assert out["P_fe"][0] == pytest.approx(0.117 * np.abs(w_m) + 3e-5 * w_m**2)
    assert out["P_inv"][0] == pytest.approx(60 + 1.3 * I + 0.6 * I**2)
    total = out["P_mech"] + out["P_cu"] + out["P_fe"] + out["P_inv"]
    assert out["P_el"] == pytest.approx(total)
    # electric_power (Eq. 13/24) is the same sum, with (d_r R + k_i2) I²
    P = electric_power(M, w_m, I, *(MOTOR[k] for k in ("R", "d_r", "k_f1", "k_f2")),
                       MOTOR["k_i0"], MOTOR["k_i1"], MOTOR["k_i2"])  # fmt: skip
    assert P == pytest.approx(out["P_el"][0])
    printed = (  # Eq. 24 as printed: d_r (R + k_i2) I², which we do not follow
        M * w_m + 1.5 * (1.81 + 0.6) * I**2 + 0.117 * np.abs(w_m) + 3e-5 * w_m**2 + 60 + 1.3 * I
    )
    assert P - printed == pytest.approx(-0.5 * 0.6 * I**2)  # (1 − d_r) k_i2 I²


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
