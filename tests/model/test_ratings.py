"""Gearbox ratings (mdsel/model/ratings.py): cubic-mean torque, mean speed, flipped mounting,
idle drag, against hand calculations; and the rated catalogs as loaded."""

from pathlib import Path

import numpy as np
import pytest

from mdsel.catalog.io import load_catalog
from mdsel.exceptions import CatalogError
from mdsel.model.ratings import cubic_mean_torque, idle_torque, mean_speed, mounted_ratings
from mdsel.units import RAD_S_PER_RPM

CATALOGS = Path(__file__).resolve().parents[2] / "catalogs"

# three 1-s steps: 10 rad/s at 20 N m, 30 rad/s at 10 N m, a dwell holding 50 N m
OMEGA = np.array([10.0, 30.0, 0.0])
L = np.array([20.0, -10.0, 50.0])
W = np.ones(3)


def test_cubic_mean_by_hand():
    # (10·20³ + 30·10³) / (10 + 30) = (80000 + 30000) / 40 = 2750; ∛2750 = 14.0102 N m
    assert cubic_mean_torque(L, OMEGA, W) == pytest.approx(14.0102, abs=5e-5)
    # the dwell torque has no speed weight: 50 N m held still does not count
    assert cubic_mean_torque(L, OMEGA, W) < 20.0


def test_cubic_mean_of_a_cycle_that_never_turns_is_its_peak():
    assert cubic_mean_torque([3.0, -7.0], [0.0, 0.0], [1.0, 1.0]) == 7.0


def test_cubic_mean_broadcasts_over_rows():
    two = cubic_mean_torque(np.stack([L, 2 * L]), OMEGA, W)
    assert two == pytest.approx([14.0102, 28.0204], abs=1e-4)


def test_mean_speed_counts_the_dwell():
    # (10 + 30 + 0) / 3 s
    assert mean_speed(OMEGA, W, 3.0) == pytest.approx(13.3333, abs=1e-4)
    assert mean_speed(-OMEGA, W, 3.0) == pytest.approx(13.3333, abs=1e-4)


def test_flipped_ratings_swap_sides_by_hand():
    # PLE060 ratio 4 mounted as a 1:4 speed-up: beta = 0.25, eta 0.96
    r = {
        "M_out_max_Nm": np.array([61.0, 61.0]),
        "M_out_cont_Nm": np.array([38.0, 38.0]),
        "omega_in_max_rad_s": np.array([13000.0, 13000.0]) * RAD_S_PER_RPM,
        "omega_in_n_rad_s": np.array([4500.0, 4500.0]) * RAD_S_PER_RPM,
        "M_idle_Nm": np.array([0.15, 0.15]),
        "omega_idle_rad_s": np.array([3000.0, 3000.0]) * RAD_S_PER_RPM,
    }
    out = mounted_ratings(r, [0.25, 4.0], [0.96, 0.96], [1, 0])
    assert out["M_out_max_Nm"] == pytest.approx([0.25 * 0.96 * 61, 61])  # 14.64 N m at the load
    assert out["M_out_cont_Nm"] == pytest.approx([9.12, 38])
    assert out["omega_in_max_rad_s"] / RAD_S_PER_RPM == pytest.approx([3250, 13000])  # at the motor
    assert out["omega_in_n_rad_s"] / RAD_S_PER_RPM == pytest.approx([1125, 4500])
    assert out["M_idle_Nm"] == pytest.approx([0.6, 0.15])
    assert out["omega_idle_rad_s"] / RAD_S_PER_RPM == pytest.approx([750, 3000])


def test_flipped_torque_limit_is_the_sheet_rating_at_the_motor_side():
    """Power balance, independent of the code: at the load-side limit L the motor-side
    torque of a 1:i speed-up is L ω_l / (ω_m η) = L / (β η), which must equal T2B."""
    beta, eta, T2B = 0.1, 0.96, 24.0
    L_lim = mounted_ratings({"M_out_max_Nm": np.array([T2B])}, [beta], [eta], [1])
    omega_l = 100.0
    omega_m = beta * omega_l
    assert L_lim["M_out_max_Nm"][0] * omega_l / (omega_m * eta) == pytest.approx(T2B)


def test_idle_drag_opposes_the_motion():
    assert idle_torque([-5.0, 0.0, 5.0], 0.15) == pytest.approx([-0.15, 0.0, 0.15])
    assert idle_torque([5.0], np.nan) == pytest.approx([0.0])  # no T012: no drag


def test_8gp40_carries_ple60_ratings_mounted():
    cat = load_catalog(CATALOGS / "br_8gp40.csv")
    d, p = cat.data, cat.prov
    # unflipped ratio 8: the PLE060 sheet, unchanged
    assert d.loc["8GP40-060hh008", "M_out_max_Nm"] == 29.0
    assert d.loc["8GP40-060hh008", "M_out_cont_Nm"] == 18.0
    assert d.loc["8GP40-060hh008", "omega_in_max_rad_s"] == pytest.approx(13000 * RAD_S_PER_RPM)
    # flipped ratio 4 (beta 1/4): T2B 61 N m on the motor side -> 0.25·0.96·61 at the load
    assert d.loc["8GP40-060hh004 (flipped)", "M_out_max_Nm"] == pytest.approx(14.64)
    n1max = d.loc["8GP40-060hh004 (flipped)", "omega_in_max_rad_s"]
    assert n1max == pytest.approx(3250 * RAD_S_PER_RPM)
    for col in ("M_out_max_Nm", "M_out_cont_Nm", "omega_in_n_rad_s", "mass_kg"):
        assert p.loc["8GP40-060hh008", col].startswith("estimated:PLE60-equivalent")
    assert "mounted flipped" in p.loc["8GP40-060hh004 (flipped)", "M_out_max_Nm"]
    assert d["rating_cubic"].eq(1.0).all()


@pytest.mark.parametrize(
    "stem", ["wittenstein_tp004_mf", "wittenstein_npt015_mf", "neugart_wple040"]
)
def test_transcribed_families_are_fully_rated(stem):
    cat = load_catalog(CATALOGS / f"{stem}.csv")
    for col in ("M_out_cont_Nm", "M_out_max_Nm", "omega_in_n_rad_s", "omega_in_max_rad_s"):
        assert cat.data[col].notna().all()
        assert cat.prov[col].str.startswith("datasheet:").all()
    assert (cat.data["M_out_max_Nm"] > cat.data["M_out_cont_Nm"]).all()  # T2B > T2N


def _family(tmp_path, rows, ratings=""):
    path = tmp_path / "red.csv"
    path.write_text("name,beta,J_r_kgcm2,eta_r,flipped,M_out_max_Nm\n" + rows)
    path.with_suffix(".yaml").write_text("kind: reducer\n" + ratings)
    return path


def test_flipped_must_be_0_or_1(tmp_path):
    with pytest.raises(CatalogError, match=r"line 2 \(G\): flipped = 2 must be 0 or 1"):
        load_catalog(_family(tmp_path, "G,0.5,0.1,0.9,2,10\n"))


def test_a_flipped_gearbox_speeds_up(tmp_path):
    with pytest.raises(CatalogError, match="flipped gearbox has beta < 1"):
        load_catalog(_family(tmp_path, "G,3,0.1,0.9,1,10\n"))


def test_unknown_rating_definition_is_named(tmp_path):
    path = _family(tmp_path, "G,3,0.1,0.9,0,10\n", "ratings:\n  rating_torque: cubic\n")
    with pytest.raises(CatalogError, match=r"red.yaml: ratings.*'cubic' is not one of"):
        load_catalog(path)


# --- the checks of a scored pair (model.pair, model.limits) --------------------------------

from mdsel.load.profile import Profile  # noqa: E402
from mdsel.model.limits import violations  # noqa: E402
from mdsel.model.pair import EvalSettings, score_pairs  # noqa: E402

# an ideal motor without limits of its own: only the gearbox checks can fail
IDEAL_MOTOR = dict.fromkeys(("d_m", "k_t2", "R_ohm", "k_f1", "k_f2", "k_i0", "k_i1", "k_i2"), 0.0)
IDEAL_MOTOR.update(J_m_kgm2=1e-4, k_t1=1.0, d_r=1.5)


def step_profile(omega, L, dt=1.0, eps=1e-9):
    """Piecewise-constant speed and torque over steps of ``dt``: each step is two samples
    (its start and its end minus ``eps``), so the trapezoid integrals are the steps' exact
    sums (to ``eps``). Accelerations are zero (only the ratings are under test)."""
    t = np.ravel([(k * dt, (k + 1) * dt - eps) for k in range(len(omega))])
    t[-1] = len(omega) * dt
    rep = np.repeat
    return Profile(
        t, rep(np.asarray(omega, float), 2), np.zeros_like(t), rep(np.asarray(L, float), 2)
    )


def reducer(**kw):
    r = {"beta": 4.0, "J_r_kgm2": 0.0, "eta_dir": 1.0, "eta_inv": 1.0, "rating_cubic": 1.0}
    return {k: np.atleast_1d(v) for k, v in {**r, **kw}.items()}


def test_rating_columns_by_hand():
    prof = step_profile([10.0, 30.0, 0.0], [20.0, 10.0, 50.0])
    res = score_pairs(prof, IDEAL_MOTOR, reducer(M_out_cont_Nm=14.0, omega_in_n_rad_s=60.0))
    # T_2m = ∛((10·20³ + 30·10³)/40) = 14.01 N m > T2N = 14: fails by 0.01 N m
    assert res["L_rating_Nm"][0] == pytest.approx(14.0102, abs=1e-4)
    assert res["margin_reducer_cont_torque_Nm"][0] == pytest.approx(-0.0102, abs=1e-4)
    # mean input speed 4·(10 + 30 + 0)/3 = 53.3 rad/s <= n1N = 60
    assert res["omega_m_mean_rad_s"][0] == pytest.approx(53.333, abs=1e-3)
    assert res["margin_reducer_mean_speed_rad_s"][0] > 0
    assert not res["feasible"][0]
    names = [v["constraint"] for v in violations({k: v[0] for k, v in res.items()})]
    assert names == ["reducer_cont_torque"]


def test_rms_rating_where_the_sheet_says_rms():
    prof = step_profile([10.0, 30.0, 0.0], [20.0, 10.0, 50.0])
    res = score_pairs(prof, IDEAL_MOTOR, reducer(rating_cubic=0.0, M_out_cont_Nm=40.0))
    assert res["L_rating_Nm"][0] == pytest.approx(prof.L_rms)  # √((400+100+2500)/3) = 31.6
    assert res["L_rating_Nm"][0] == pytest.approx(31.623, abs=1e-3)


def test_126_Nm_through_a_size_60_planetary_is_infeasible():
    """Issue 9: a 126 N m output peak through 8GP40 ratio 8 (PLE60-equivalent T2B = 29 N m)
    was reported feasible when the catalog had no ratings."""
    cat = load_catalog(CATALOGS / "br_8gp40.csv")
    row = cat.data.loc["8GP40-060hh008"]
    prof = step_profile([5.0, -5.0], [126.0, -20.0])
    r = {k: np.atleast_1d(row[k]) for k in row.index if k != "flipped"}
    res = score_pairs(prof, IDEAL_MOTOR, r)
    v = {x["constraint"]: x for x in violations({k: a[0] for k, a in res.items()})}
    assert v["reducer_peak_torque"]["value"] == pytest.approx(126.0)
    assert v["reducer_peak_torque"]["limit"] == 29.0
    assert not res["feasible"][0]
    unrated = {k: r[k] for k in ("beta", "J_r_kgm2", "eta_dir", "eta_inv")}
    assert score_pairs(prof, IDEAL_MOTOR, unrated)["feasible"][0]  # what it used to say


def test_emergency_torque_bounds_the_peak_only_where_no_T2B_is_given():
    prof = step_profile([5.0], [50.0])
    with_T2B = score_pairs(prof, IDEAL_MOTOR, reducer(M_out_max_Nm=40.0, M_out_em_Nm=80.0))
    only_em = score_pairs(prof, IDEAL_MOTOR, reducer(M_out_em_Nm=80.0))
    assert with_T2B["M_out_peak_lim_Nm"][0] == 40.0 and not with_T2B["feasible"][0]
    assert only_em["M_out_peak_lim_Nm"][0] == 80.0 and only_em["feasible"][0]


def test_flipped_gearbox_fails_at_its_motor_side_rating():
    """A 1:4 speed-up (PLE060 ratio 4 flipped, T2B = 61 N m at the motor side): a load of
    15 N m needs 15/(0.25·0.96) = 62.5 N m at the motor side, above T2B."""
    cat = load_catalog(CATALOGS / "br_8gp40.csv")
    row = cat.data.loc["8GP40-060hh004 (flipped)"]
    r = {k: np.atleast_1d(row[k]) for k in row.index if k != "flipped"}
    ok = score_pairs(step_profile([5.0], [14.0]), IDEAL_MOTOR, r)
    bad = score_pairs(step_profile([5.0], [15.0]), IDEAL_MOTOR, r)
    assert ok["margin_reducer_peak_torque_Nm"][0] > 0 > bad["margin_reducer_peak_torque_Nm"][0]


def test_idle_loss_adds_the_drag_work_by_hand():
    """With a lossless motor the idle drag costs M_idle ∫|ω_m| dt, here 0.15 N m · 4 ·
    (10 + 30) rad = 24 J, and nothing when the setting is off."""
    prof = step_profile([10.0, -30.0, 0.0], [2.0, 1.0, 0.0])
    r = reducer(M_idle_Nm=0.15)
    off = score_pairs(prof, IDEAL_MOTOR, r)
    on = score_pairs(prof, IDEAL_MOTOR, r, EvalSettings(idle_loss=True))
    assert on["energy_J"][0] - off["energy_J"][0] == pytest.approx(24.0, rel=1e-3)


def test_a_huge_rating_of_a_row_not_flipped_does_not_overflow():
    """Issue 23: M_out_max 1e308 overflowed (a RuntimeWarning) in the branch np.where does
    not take for a row that is not flipped; a flipped row's converted rating is smaller."""
    out = mounted_ratings(
        {"M_out_max_Nm": np.array([1e308, 1e308])}, np.array([10.0, 0.1]),
        np.array([0.96, 0.96]), np.array([0, 1]),
    )  # fmt: skip
    assert out["M_out_max_Nm"][0] == 1e308
    assert out["M_out_max_Nm"][1] == 0.1 * 0.96 * 1e308
