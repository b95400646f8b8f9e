"""The peak-torque envelope of a chart (mdsel/model/envelope.py), by hand (issue 23: the
inverter cap of an ideal drive was inf - inf = NaN, a RuntimeWarning on the Yaskawa case)."""

import math

import numpy as np

from mdsel.model.envelope import inverter_torque, peak_envelope


def test_inverter_torque_by_hand():
    # Eq. 6: 0.8 * 5 - 0.01 * 25 = 3.75 N m
    assert math.isclose(inverter_torque(5.0, 0.8, -0.01), 3.75)
    # beyond the vertex current (0.8 / 0.02 = 40 A) the cap is the vertex, 0.8**2 / 0.04 = 16
    assert math.isclose(inverter_torque(100.0, 0.8, -0.01), 16.0)
    assert math.isclose(inverter_torque(10.0, 0.8, 0.0), 8.0)  # a linear law


def test_an_ideal_drive_caps_nothing():
    assert inverter_torque(np.inf, 0.8, -0.01) == np.inf
    env = peak_envelope([0.0, 100.0, 400.0], 3.0, 300.0, np.inf, 0.8, -0.01)
    assert env["M_inverter"][:2].tolist() == [np.inf, np.inf] and np.isnan(env["M_inverter"][2])
    assert env["M_usable"][:2].tolist() == [3.0, 3.0]
