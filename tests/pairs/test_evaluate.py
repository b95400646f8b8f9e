"""Exact pair evaluation (mdsel/pairs/evaluate.py, pair.py) on the sonar winch of Sec. 4.1.

The paper's figures rest on its unavailable dataset [32]; our Phase U3 motors are completed
by the rule ``phase_u3`` (R and k_f1 estimated), so we land near, not on, the published
energies. The gaps asserted below are the ones measured now (±2 % around our values): a
change of the model, the load or a completion rule that moves them fails here and must be
explained in docs/validation.md.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from mdsel.case import load_case
from mdsel.load.winch import winch_profile
from mdsel.model.limits import LIMITS
from mdsel.pairs.evaluate import EvalSettings, evaluate_pairs
from mdsel.report.jsonout import dumps
from mdsel.select.pair import evaluate_pair

CASES = Path(__file__).resolve().parents[2] / "cases"

# Sec. 4.1 / Fig. 8 (2000 rpm winding) and Fig. 9 (3000 rpm winding): commercial pairs
# (paper labels), the paper's E_el,tot [kJ], and ours [kJ] as measured with the case files'
# load (drag opposing the motion) in both regeneration modes of Eq. 27.
WINCH_SEC41_PAIRS = {
    #  id            case                  motor   reducer paper   none    net
    "fig8_M2_R6": ("winch_phase_2000", "M2", "R6", 676.2, 691.4, 610.6),
    "fig8_M7_R6": ("winch_phase_2000", "M7", "R6", 658.5, 704.6, 656.5),
    "fig9_M2_R9": ("winch_phase_3000", "M2", "R9", 654.0, 683.4, 604.2),
    "fig9_M1_R9": ("winch_phase_3000", "M1", "R9", 679.8, 690.2, 609.6),
}
# Sec. 4.1: t_c, and β_lim = ω_m,n/ω_l,RMS (the paper prints 8.58 and 12.87)
WINCH_SEC41_LOAD = {"t_c": 141.32, "beta_lim_2000": 8.57, "beta_lim_3000": 12.86}


@pytest.fixture(scope="module")
def cases():
    return {
        stem: load_case(CASES / f"{stem}.yaml").axis_problem()
        for stem in ("winch_phase_2000", "winch_phase_3000")
    }


@pytest.fixture(scope="module")
def profile(cases):
    return cases["winch_phase_2000"].axis.profile


def energy_kJ(case, motor, reducer, regeneration, profile=None):
    c = case.candidates
    prof = profile if profile is not None else case.axis.profile
    res = evaluate_pairs(
        prof,
        c.motors,
        c.reducers,
        [c.motor_index(motor)],
        [c.reducer_index(reducer)],
        EvalSettings(regeneration=regeneration),
    )
    return res.iloc[0]


# --- the done criteria -------------------------------------------------------------


def test_winch_phase_2000_u307f30_r6_load_figures(cases):
    res = evaluate_pair(cases["winch_phase_2000"], "U307F30", "R6")
    assert res.load.cycle_time_s == pytest.approx(WINCH_SEC41_LOAD["t_c"], abs=0.01)
    assert res.load.beta_speed_limit == pytest.approx(WINCH_SEC41_LOAD["beta_lim_2000"], abs=0.02)
    assert res.motor == "U307F30" and res.reducer == "GFL06-i8.400"
    assert res.beta == 8.4 and res.inverter == "8BVI0220HxS"


def test_winch_phase_3000_speed_limit(cases):
    res = evaluate_pair(cases["winch_phase_3000"], "M2", "R9")
    assert res.load.beta_speed_limit == pytest.approx(WINCH_SEC41_LOAD["beta_lim_3000"], abs=0.02)


@pytest.mark.parametrize("pair", WINCH_SEC41_PAIRS, ids=list(WINCH_SEC41_PAIRS))
def test_pair_energies_against_the_paper(cases, pair):
    """Ours vs the paper, both regeneration modes. Why we differ: R and k_f1 of every Phase
    motor are estimated (rule phase_u3: k_m law and iron loss per kg of the ELAU family), the
    paper's full dataset is not available; and the paper does not say whether regenerated
    energy is counted. Gaps now (stored laws of issue 19 behind the ELAU family that
    phase_u3 scales from): no regeneration +1.5 … +7.0 %, net −10.3 … −0.3 %."""
    stem, motor, reducer, paper, ours_none, ours_net = WINCH_SEC41_PAIRS[pair]
    r_none = energy_kJ(cases[stem], motor, reducer, "none")
    r_net = energy_kJ(cases[stem], motor, reducer, "net")
    assert r_none["feasible"] and r_net["feasible"]  # the paper's pairs are commercial solutions
    E_none, E_net = r_none["energy_J"] / 1e3, r_net["energy_J"] / 1e3
    assert E_none == pytest.approx(ours_none, rel=0.02)
    assert E_net == pytest.approx(ours_net, rel=0.02)
    assert 0.01 < E_none / paper - 1 < 0.08  # no regeneration: above the paper
    assert -0.11 < E_net / paper - 1 < 0.0  # net: below it
    # the two modes differ by the braking energy only
    assert r_none["energy_J"] - r_net["energy_J"] == pytest.approx(r_none["E_braking_J"], rel=1e-9)


def test_case_files_count_in_the_mode_they_declare(cases):
    for stem, motor, reducer, _, ours_none, ours_net in WINCH_SEC41_PAIRS.values():
        res = evaluate_pair(cases[stem], motor, reducer)
        expected = {"none": ours_none, "net": ours_net}[res.regeneration]
        assert res.energy.total_J / 1e3 == pytest.approx(expected, rel=0.02)


def test_pair_differences_under_both_modes(cases):
    """The paper: M2+R6 costs 17.7 kJ more than M7+R6 (2000 rpm); M2+R9 costs 25.8 kJ less
    than M1+R9 (3000 rpm). Without regeneration we get −13.1 / −6.8 kJ; counting
    regenerated energy (net), −45.9 / −5.4 kJ: the 2000 rpm order is the paper's opposite in
    both modes since the stored laws of issue 19 (before: +4.8 kJ without regeneration); it
    rests on U313F20's estimated iron loss (k_f1 ∝ mass) and the estimated Phase
    resistances, both scaled from the completed ELAU families (docs/validation.md)."""
    d = {}
    for mode in ("none", "net"):
        e = {k: energy_kJ(cases[v[0]], v[1], v[2], mode)["energy_J"] / 1e3
             for k, v in WINCH_SEC41_PAIRS.items()}  # fmt: skip
        d[mode] = (e["fig8_M2_R6"] - e["fig8_M7_R6"], e["fig9_M2_R9"] - e["fig9_M1_R9"])
    assert d["none"][0] == pytest.approx(-13.1, abs=1.5) and d["none"][0] < 0  # paper +17.7
    assert d["net"][0] == pytest.approx(-45.9, abs=1.5) and d["net"][0] < 0  # wrong sign
    assert d["none"][1] == pytest.approx(-6.8, abs=1.5)  # paper −25.8
    assert d["net"][1] == pytest.approx(-5.4, abs=1.5)


def test_no_regeneration_has_a_floor_the_paper_goes_below(cases, profile):
    """Without regeneration every pair spends at least the lifting energy through the
    reducer, ∫ max(L ω_l, 0) dt / η_dir = 625.0 kJ / 0.96 = 651.0 kJ, whatever the motor.
    The paper's 3000 rpm optimum, 648.19 kJ, is below that floor, and its M2+R9, 654 kJ,
    would leave 3 kJ for every motor and inverter loss of the 67 s lift: the paper's
    energies count regenerated energy (net, Eq. 27 as printed), given our load."""
    from mdsel.load.winch import lifting_energy

    floor = lifting_energy(profile) / 0.96
    assert floor / 1e3 == pytest.approx(651.0, abs=0.2)
    for case in cases.values():
        c = case.candidates
        im, ir = c.pairs()
        res = evaluate_pairs(profile, c.motors, c.reducers, im, ir, EvalSettings("none"))
        assert (res["energy_J"] > floor).all()
    assert 648.19e3 < floor  # Fig. 9 optimum E*
    net_floor = (
        profile.E_m
        + lifting_energy(profile) * (1 / 0.96 - 1)
        + (lifting_energy(profile) - profile.E_m) * (1 - 0.96)
    )  # load + reducer losses both ways
    assert net_floor / 1e3 == pytest.approx(558.5, abs=0.2)  # leaves 90-120 kJ for losses


def test_drag_as_printed_breaks_the_paper_m1_r9(cases):
    """Eq. 30 as printed (drag always adds to the tension) raises the RMS torque: the paper's
    M1+R9 (3000 rpm) becomes thermally infeasible, while the paper presents it as a solution."""
    prof = winch_profile(drag="as_printed")
    case = cases["winch_phase_3000"]
    r = energy_kJ(case, "M1", "R9", "none", prof)
    assert not r["feasible"] and r["margin_thermal_Nm"] < 0
    assert r["M_rms_Nm"] == pytest.approx(28.88, abs=0.05)
    assert energy_kJ(case, "M1", "R9", "none")["M_rms_Nm"] == pytest.approx(23.55, abs=0.05)


# --- the result ----------------------------------------------------------------------------

RESULT_KEYS = {
    "case", "axis", "cycle_time_s", "omega_l_rms_rad_s", "omega_l_peak_rad_s", "L_rms_Nm",
    "L_peak_Nm", "E_m_J", "samples", "source", "beta_speed_limit", "motor", "motor_family",
    "inverter", "reducer", "M_n_Nm", "beta", "M_rms_Nm", "omega_m_rms_rad_s", "M_lim_Nm",
    "M_peak_Nm", "M_max_capped_Nm", "I_peak_A", "omega_m_peak_rad_s", "omega_m_max_rad_s",
    "P_loss_mean_W", "P_star_W", "mass_kg", "regeneration", "thermal", "energy",
    "feasible", "violations", "estimated",
}  # fmt: skip
ENERGY_KEYS = {"total_J", "load_J", "reducer_J", "inertia_damping_J", "copper_J", "iron_J",
               "inverter_J", "braking_J"}  # fmt: skip


def no_nan(text):
    def refuse(const):
        raise AssertionError(f"{const} in JSON")

    return json.loads(text, parse_constant=refuse)


def test_json_keys_present_and_no_nan(cases):
    res = evaluate_pair(cases["winch_phase_2000"], "U307F30", "R6")
    out = no_nan(dumps(res))
    assert RESULT_KEYS <= set(out)
    assert ENERGY_KEYS == set(out["energy"])
    for key, value in out.items():
        if isinstance(value, float):
            assert math.isfinite(value), key
    assert out["feasible"] is True and out["violations"] == []


def test_winch_load_energy_is_the_design_estimate(cases):
    """The net load energy at the winch shaft, ∫ L ω_l dt, is ≈ 529 kJ (the estimate of
    ../shared/DESIGN.md, from Table 1 and the rebuilt motion law); the inertia term is zero
    over a rest-to-rest cycle with d_m = 0 (the kinetic energy returns): every energy term
    against hand values is tests/model/test_pair.py::test_energy_terms_of_a_steady_hoist_by_hand."""
    e = evaluate_pair(cases["winch_phase_2000"], "U307F30", "R6").energy
    assert e.load_J / 1e3 == pytest.approx(529, abs=0.5)
    assert abs(e.inertia_damping_J) < 1.0


def test_violations_of_an_infeasible_pair(cases):
    """The smallest motor with the smallest ratio: overloaded, over its peak and inverter."""
    res = evaluate_pair(cases["winch_phase_2000"], "M1", "R1")
    assert res.feasible is False
    names = [v.constraint for v in res.violations]
    assert {"thermal", "peak_torque", "inverter"} <= set(names)
    for v in res.violations:
        assert v.constraint in LIMITS
        assert v.value > v.limit and v.margin < 0
    no_nan(dumps(res))  # values, limits and margins by hand: tests/model/test_pair.py


def test_speed_violations_beyond_the_rated_speed(cases):
    res = evaluate_pair(cases["winch_phase_2000"], "M2", "R7")  # β 9.463 > β_lim 8.57
    names = {v.constraint for v in res.violations}
    assert names == {"rms_speed"}
    assert res.omega_m_rms_rad_s > 2000 * math.pi / 30


def test_estimated_list_names_the_rules(cases):
    est = evaluate_pair(cases["winch_phase_2000"], "U307F30", "R6").estimated
    assert est
    assert all(": " in e and e.startswith(("U307F30.", "GFL06-i8.400.")) for e in est)
    assert any(e.startswith("U307F30.R_ohm: phase_u3(") for e in est)
    assert any(e.startswith("U307F30.k_f1: phase_u3(") for e in est)


def test_inverter_limited_peak_torque(cases):
    """U313F40 at 3000 rpm needs 750 A peak; the largest inverter gives 330 A: the usable
    peak torque is what 330 A gives (docs/model.md)."""
    c = cases["winch_phase_3000"].candidates
    row = c.motors.loc["U313F40"]
    assert bool(row["inverter_limited"]) and row["inverter"] == "8BVI1650HxS"
    assert row["M_max_eff_Nm"] == pytest.approx(1.84 * 330.0)
    assert row["M_max_eff_Nm"] < row["M_max_Nm"]


# --- vectorised evaluation ------------------------------------------------------------------


def test_all_pairs_at_once_equal_one_at_a_time(cases, profile):
    c = cases["winch_phase_2000"].candidates
    im, ir = c.pairs()
    s = EvalSettings(regeneration="none")
    whole = evaluate_pairs(profile, c.motors, c.reducers, im, ir, s)
    small = EvalSettings(regeneration="none", chunk_values=profile.n * 7)  # 7 pairs a chunk
    chunked = evaluate_pairs(profile, c.motors, c.reducers, im, ir, small)
    assert len(whole) == 9 * 27
    assert np.array_equal(whole["feasible"], chunked["feasible"])
    assert whole["energy_J"].to_numpy() == pytest.approx(chunked["energy_J"].to_numpy(), rel=1e-12)
    one = energy_kJ(cases["winch_phase_2000"], "M7", "R6", "none")
    hit = whole[(whole["motor"] == "U313F20") & (whole["reducer"] == "GFL06-i8.400")].iloc[0]
    assert hit["energy_J"] == pytest.approx(one["energy_J"], rel=1e-12)
    # ratio above β_lim is infeasible for every motor (rms speed), and it is the only reason
    # for the largest motor
    fast = whole[whole["beta"] > 2000 * math.pi / 30 / profile.omega_l_rms]
    assert not fast["feasible"].any()


def test_shared_bus_counts_as_net_per_axis(cases, profile):
    c = cases["winch_phase_2000"].candidates
    args = (profile, c.motors, c.reducers, [1], [5])
    net = evaluate_pairs(*args, EvalSettings(regeneration="net")).iloc[0]
    bus = evaluate_pairs(*args, EvalSettings(regeneration="shared_bus")).iloc[0]
    assert bus["energy_J"] == net["energy_J"]


def test_thermal_setting_picks_one_check(cases, profile):
    c = cases["winch_phase_2000"].candidates
    args = (profile, c.motors, c.reducers, [1], [5])
    rms = evaluate_pairs(*args, EvalSettings(thermal="rms_torque")).iloc[0]
    loss = evaluate_pairs(*args, EvalSettings(thermal="losses")).iloc[0]
    assert "margin_thermal_Nm" in rms and "margin_thermal_losses_W" not in rms
    assert "margin_thermal_losses_W" in loss and "margin_thermal_Nm" not in loss
    # the loss check by hand: tests/model/test_pair.py::test_loss_based_thermal_check_by_hand


def test_winch_peak_torque_is_the_exact_one_sided_value():
    """Issue 11: M2 + R6 on the winch (2000 rpm) peaks at 53.92 N·m, a one-sided value at
    a breakpoint; averaging the two sides there gave 53.36 N·m."""
    from mdsel.select.pair import evaluate_pair

    root = Path(__file__).resolve().parents[2]
    res = evaluate_pair(
        load_case(root / "cases" / "winch_phase_2000.yaml").axis_problem(), "M2", "R6"
    )
    assert res.M_peak_Nm == pytest.approx(53.92, abs=0.005)
