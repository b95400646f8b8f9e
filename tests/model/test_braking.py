"""Braking and the DC link (mdsel/model/braking.py): hand values of closed-form profiles and
makers' published figures."""

import numpy as np
import pytest

from mdsel.model.axis import cycle_energy, power_terms
from mdsel.model.braking import (
    braking_events,
    braking_figures,
    dc_link_energy,
    drawn_figures,
    resistor_margins,
    supply_margins,
)

# A constant-deceleration stop of a known inertia: J = 0.01 kg m², accelerated from rest to
# 100 rad/s in 0.5 s, decelerated to rest in 0.5 s, then 1 s at rest (t_c = 2 s).
J, W0, TD, TC = 0.01, 100.0, 0.5, 2.0


def stop_profile(n=10001):
    """Samples of the three pieces, the times of the jumps in ω̇ repeated (as the load
    profiles sample a jump)."""
    a = W0 / TD
    t1, t2, t3 = (np.linspace(x0, x1, n) for x0, x1 in ((0, TD), (TD, 2 * TD), (2 * TD, TC)))
    t = np.concatenate((t1, t2, t3))
    w = np.concatenate((a * t1, W0 - a * (t2 - TD), 0.0 * t3))
    wd = np.concatenate((np.full(n, a), np.full(n, -a), np.zeros(n)))
    return t, w, wd


def lossless_power(w, wd):
    """P_el of a lossless drive, straight from the model (Eq. 13-14 with R = k_f = k_i = 0)."""
    m = {k: np.array([[v]]) for k, v in dict(
        J_m_kgm2=J, d_m=0.0, k_t1=1.0, k_t2=-1e-9, R_ohm=0.0, d_r=1.5,
        k_f1=0.0, k_f2=0.0, k_i0=0.0, k_i1=0.0, k_i2=0.0).items()}  # fmt: skip
    p = power_terms(np.array([[1.0]]), m, np.array([[0.0]]), w, wd, np.zeros_like(w))
    return p["P_el"][0]


def test_a_constant_deceleration_stop_gives_the_hand_energy_and_peak():
    t, w, wd = stop_profile()
    P = lossless_power(w, wd)
    fig = braking_figures(t, P)
    # hand: E = ½ J ω0² = 50 J, peak J (ω0/t_d) ω0 = 0.01 · 200 · 100 = 200 W at the
    # start of the deceleration; mean over the cycle 50 J / 2 s = 25 W; one event of 0.5 s
    assert fig["E_brake_J"] == pytest.approx(50.0, rel=1e-6)
    assert fig["P_brake_peak_W"] == pytest.approx(200.0, rel=1e-3)
    assert fig["P_brake_mean_W"] == pytest.approx(25.0, rel=1e-6)
    assert len(fig["events"]) == 1
    ev = fig["events"][0]
    assert ev.t_start_s == pytest.approx(0.5, abs=2e-4)
    assert ev.duration_s == pytest.approx(0.5, abs=2e-4)
    # the events sum to Eq. 27's braking energy (the same trapezoidal weights)
    w_trap = (np.diff(t, prepend=0.0) + np.diff(t, append=TC)) / 2
    assert fig["E_brake_J"] == pytest.approx(float(cycle_energy(P, w_trap, "none")[1]), rel=1e-9)


def test_copper_losses_eat_into_the_braking_energy_by_hand():
    # the same stop with R = 1 Ω (d_r = 1.5) and k_t = 1 N m/A: M = J ω̇ = ∓2 N m, I = 2 A,
    # P_cu = 1.5 · 1 · 4 = 6 W; braking while 2 ω > 6 W, i.e. until ω = 3 rad/s (t* = 0.485 s
    # after the start of the stop): E = ∫ (2 ω − 6) dt = 194 t* − 200 t*² = 47.045 J
    t, w, wd = stop_profile(100001)
    P = lossless_power(w, wd) + 6.0
    fig = braking_figures(t, P)
    assert fig["E_brake_J"] == pytest.approx(194 * 0.485 - 200 * 0.485**2, rel=1e-4)
    assert fig["P_brake_peak_W"] == pytest.approx(194.0, rel=1e-3)
    assert fig["events"][0].duration_s == pytest.approx(0.485, abs=1e-4)


def test_an_event_across_the_cycle_end_is_one_event():
    t = np.linspace(0.0, 4.0, 401)
    P = np.where((t < 1.0) | (t > 3.0), -100.0, 50.0)  # brakes 0-1 s and 3-4 s: one event
    ev = braking_events(t, P)
    assert len(ev) == 1
    assert ev[0].t_start_s == pytest.approx(3.0, abs=0.02)
    assert ev[0].duration_s == pytest.approx(2.0, abs=0.03)
    assert ev[0].E_J == pytest.approx(200.0, rel=0.02)
    # two separate events elsewhere
    P2 = np.where((t > 0.5) & (t < 1.0) | (t > 2.0) & (t < 3.0), -100.0, 50.0)
    assert [e.E_J for e in braking_events(t, P2)] == pytest.approx([50.0, 100.0], rel=0.02)


def test_no_braking_gives_no_event():
    t = np.linspace(0.0, 1.0, 11)
    fig = braking_figures(t, np.full(11, 10.0))
    assert fig["events"] == [] and fig["E_event_max_J"] == 0.0 and fig["P_brake_peak_W"] == 0.0


def test_dc_link_energy_by_hand_and_unchecked_without_c_or_v_trip():
    # ½ · 235 µF · (840² − 560²) = 0.5 · 235e-6 · 392000 = 46.06 J
    assert dc_link_energy(235e-6, 560.0, 840.0) == pytest.approx(46.06, rel=1e-12)
    assert np.isnan(dc_link_energy(np.nan, 560.0, 840.0))
    assert np.isnan(dc_link_energy(235e-6, 560.0, np.nan))


def test_dc_link_energy_against_kollmorgens_published_table():
    """Kollmorgen, "Calculation of brake power" (developer network, valid for AKD, S300,
    S400, S600, S700; https://www.kollmorgen.com/en-us/developer-network/calculation-brake-power/),
    table "Electrical Energy stored in the DC Link - Capacitors": AKD-x00307 / x00607,
    235 µF: 35 Ws on a 3 x 400 V mains, 20 Ws on 3 x 480 V (values rounded to 5 Ws).
    The capacitors fill until the regen circuit switches on: the AKD's 760 V
    (catalogs/odc/kollmorgen_akd_400v.csv, V_brake_V), from the rectified mains
    V_nom = 1.35 V_line (mean of a six-pulse bridge, 3√2/π). Ours: 33.6 Ws and 18.5 Ws,
    within the table's rounding (−4 %, −7.5 %)."""
    for line, printed, tol in ((400.0, 35.0, 0.05), (480.0, 20.0, 0.08)):
        E = dc_link_energy(235e-6, 3 * np.sqrt(2) / np.pi * line, 760.0)
        assert E == pytest.approx(printed, rel=tol)
    # the same capacitance at the 840 V trip level holds more: what an axis without a
    # resistor can use (½ C (840² − 540²) = 48.6 Ws)
    assert dc_link_energy(235e-6, 540.0, 840.0) == pytest.approx(48.67, rel=1e-3)


def test_mean_braking_power_against_beckhoffs_resistor_sizing_formula():
    """Beckhoff, AL2000 linear motor manual, "Calculation of the brake resistor"
    (https://infosys.beckhoff.com/content/1033/al2000_ba/396155531.html):
    P_max = 0.9 m v² / (2 t_b), P_rated = P_max t_b / t_z. A carriage of 20 kg stopped
    from 2 m/s in t_b = 0.2 s every t_z = 1.6 s, 90 % of its kinetic energy reaching the bus:
    P_max = 0.9 · 20 · 4 / 0.4 = 180 W, P_rated = 180 · 0.2 / 1.6 = 22.5 W. Ours: the mean
    braking power over the cycle is that P_rated; the braking-phase mean (Beckhoff's P_max)
    is half our peak, the peak of a constant deceleration being m a v = 2 × its mean."""
    m, v, tb, tz = 20.0, 2.0, 0.2, 1.6
    t = np.linspace(0.0, tz, 160001)
    speed = np.where(t < tb, v * (1 - t / tb), 0.0)
    P = np.where(t < tb, -0.9 * m * (v / tb) * speed, 5.0)  # 5 W standby while at rest
    fig = braking_figures(t, P)
    assert fig["P_brake_mean_W"] == pytest.approx(22.5, rel=1e-4)
    assert fig["E_brake_J"] / tb == pytest.approx(180.0, rel=1e-4)
    assert fig["P_brake_peak_W"] == pytest.approx(360.0, rel=1e-3)


def test_resistor_margins_by_hand():
    fig = {"P_brake_mean_W": 25.0, "P_brake_peak_W": 200.0, "E_event_max_J": 50.0}
    # Siemens 6SN1113-1AA00-0DA0 (17 Ω, 300 W, 25 kW for 0.1 s in 11.5 s) on a drive with
    # R_min 15 Ω, trip 820 V: every margin by hand
    m = resistor_margins(fig, 17.0, 300.0, 25000.0, 0.1, np.nan, 15.0, 820.0)
    assert m["P_cont_W"] == 275.0
    assert m["P_peak_W"] == 24800.0
    assert m["E_pulse_J"] == pytest.approx(2500.0 - 50.0)
    assert m["R_min_ohm"] == 2.0
    assert m["P_bus_W"] == pytest.approx(820.0**2 / 17.0 - 200.0)
    assert bool(m["feasible"])
    # too small a resistance for the drive, and too high one for the peak at the trip level
    assert not bool(
        resistor_margins(fig, 10.0, 300.0, 25000.0, 0.1, np.nan, 15.0, 820.0)["feasible"]
    )
    lim = resistor_margins(fig, 4000.0, 300.0, 25000.0, 0.1, np.nan, 15.0, 820.0)
    assert lim["P_bus_W"] < 0 and not bool(lim["feasible"])
    # no R_min, no trip voltage: those two unchecked (NaN), the ratings still decide
    un = resistor_margins(fig, 17.0, 300.0, 25000.0, 0.1)
    assert np.isnan(un["R_min_ohm"]) and np.isnan(un["P_bus_W"]) and bool(un["feasible"])
    # no continuous rating: never feasible
    assert not bool(resistor_margins(fig, 17.0, np.nan, 25000.0)["feasible"])
    # a catalog broadcasts: the first row too weak for the mean
    rows = resistor_margins(fig, np.array([17.0, 17.0]), np.array([20.0, 300.0]), 25000.0,
                            0.1, np.nan, 15.0, 820.0)  # fmt: skip
    assert rows["feasible"].tolist() == [False, True]


def test_the_energy_per_event_of_an_internal_resistor_counts():
    # Siemens S210 6SL3210-5HE10-4UF0: internal resistor 50 W continuous, 1.2 kW peak,
    # 300 J per braking (SINAMICS S210 operating instructions, Table 4-4)
    fig = {"P_brake_mean_W": 25.0, "P_brake_peak_W": 200.0, "E_event_max_J": 350.0}
    m = resistor_margins(fig, np.inf, 50.0, 1200.0, np.nan, 300.0, np.nan, 820.0)
    assert m["E_pulse_J"] == pytest.approx(-50.0)


def test_supply_margins_by_hand():
    m = supply_margins(4000.0, 15000.0, np.array([5000.0, 10000.0]), np.array([10000.0, 20000.0]))
    assert m["P_n_W"].tolist() == [1000.0, 6000.0]
    assert m["P_max_W"].tolist() == [-5000.0, 5000.0]
    assert m["feasible"].tolist() == [False, True]


def test_an_infinite_power_at_a_jump_gives_no_nan():
    # an infeasible pair: no current gives the torque, P_el = +inf on samples, one of them
    # at a repeated time (a jump): no warning, no NaN, the drawn peak is infinite
    t = np.array([0.0, 0.5, 0.5, 1.0, 2.0])
    P = np.array([10.0, np.inf, -50.0, -50.0, 10.0])
    fig = braking_figures(t, P)
    # braking power 0, 0, 50, 50, 0 W: trapezoids 0 + 0 (the jump) + 25 + 25 J
    assert fig["E_brake_J"] == pytest.approx(50.0)
    d = drawn_figures(t, P)
    assert d["P_bus_peak_W"] == np.inf and d["P_bus_mean_W"] == np.inf


def test_drawn_figures_by_hand():
    t = np.array([0.0, 1.0, 2.0, 4.0])
    P = np.array([100.0, 100.0, -100.0, -100.0])
    # trapezoids of max(P, 0): 100 + 50 + 0 = 150 J over 4 s
    d = drawn_figures(t, P)
    assert d["P_bus_peak_W"] == 100.0 and d["P_bus_mean_W"] == pytest.approx(37.5)
