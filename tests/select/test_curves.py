"""The arrays behind the pair charts, against the checked figures and hand values."""

from pathlib import Path

import numpy as np
import pytest

from mdsel.case import load_case
from mdsel.model.motor import torque_from_current
from mdsel.results import Optimum
from mdsel.select.axis import continuous_optima
from mdsel.select.curves import map_grid, pair_curves

CASES = Path(__file__).resolve().parents[2] / "cases"


@pytest.fixture(scope="module")
def winch():
    return load_case(CASES / "winch_phase_2000.yaml").axis_problem()


def test_cycle_reproduces_the_checked_figures(winch):
    c = pair_curves(winch, "M2", "R6")
    s, cyc = c.summary, c.cycle
    t = cyc["t"]
    M_rms = np.sqrt(np.trapezoid(cyc["M"] ** 2, t) / t[-1])
    assert M_rms == pytest.approx(s.M_rms_Nm, rel=1e-9)
    assert np.abs(cyc["M"]).max() == pytest.approx(s.M_peak_Nm, rel=1e-9)
    assert abs(c.peak_point[1]) == pytest.approx(s.M_peak_Nm, rel=1e-9)
    P = cyc["P_el"]
    assert np.trapezoid(P, t) == pytest.approx(s.energy.total_J, rel=1e-9)  # net mode
    assert np.trapezoid(np.maximum(-P, 0), t) == pytest.approx(s.energy.braking_J, rel=1e-9)
    # position: the winch goes down 244 m and comes back: θ_l closes over the cycle
    assert abs(cyc["theta_l"][-1]) < 1e-6 * np.abs(cyc["theta_l"]).max()


def test_envelope_hand_values(winch):
    c = pair_curves(winch, "M2", "R6")
    m = winch.candidates.motors.loc[c.summary.motor]
    w = c.omega_grid_rad_s
    inside = w <= m["omega_max_rad_s"]
    assert np.all(c.M_motor_Nm[inside] == m["M_max_Nm"]) and np.all(np.isnan(c.M_motor_Nm[~inside]))
    I_inv = m["I_inv_max_A"]
    assert np.nanmax(c.M_inverter_Nm) == pytest.approx(m["k_t1"] * I_inv + m["k_t2"] * I_inv**2)
    assert float(torque_from_current(I_inv, m["k_t1"], m["k_t2"])) == pytest.approx(
        np.nanmax(c.M_inverter_Nm)
    )
    # Eq. 20 at the RMS speed is the limit the thermal check uses
    i = np.searchsorted(w, c.summary.omega_m_rms_rad_s)
    lo, hi = sorted(c.M_lim_Nm[i - 1 : i + 1])
    assert lo - 1e-9 <= c.summary.M_lim_Nm <= hi + 1e-9
    assert np.all(np.diff(c.M_lim_Nm) <= 1e-12)  # iron losses grow with speed


def test_map_grid_per_axis_margins_bound_the_machine():
    case = load_case(CASES / "ima.yaml").machine_problem()
    opt = next(o for o in continuous_optima(case, [a.profile for a in case.axes], "energy")
               if isinstance(o, Optimum) and o.reducer_family != "direct drive")  # fmt: skip
    g = map_grid(opt.problem, 12)
    assert g["axis_names"] == [a.name for a in case.axes]
    for name, m in g["margins"].items():
        per = np.stack([a[name] for a in g["axis_margins"] if name in a])
        assert np.allclose(np.min(per, axis=0), m, equal_nan=True)
