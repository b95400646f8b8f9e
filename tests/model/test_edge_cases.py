"""Numerical edge cases of the model: nothing non-finite leaks into a result or a report.

* a torque beyond the vertex of the quadratic law: Eq. 8 has no current (NaN inside), the
  pair is infeasible and the JSON holds null, never NaN;
* a negative radicand in Eq. 19 (iron losses alone exceed P*): I_lim = M_lim = 0, the
  thermal check fails;
* standing (ω_l ≡ 0) and idle (ω_l ≡ 0, L ≡ 0) loads: finite energies, and with no load
  only the constant inverter loss k_i0 t_c;
* a catalog where every pair is infeasible: each result names its failing constraints.

Warnings are errors in this test suite (pyproject), so a RuntimeWarning counts as a leak.
"""

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from mdsel.cli import main
from mdsel.load.profile import Profile
from mdsel.model.limits import violations
from mdsel.model.motor import (
    current_from_torque,
    limit_current,
    limit_radicand,
    limit_torque,
    torque_from_current,
    torque_vertex,
)
from mdsel.model.pair import score_pairs
from mdsel.pairs.evaluate import EvalSettings, evaluate_pairs
from mdsel.report.jsonout import dumps

ROOT = Path(__file__).resolve().parents[2]  # the shipped catalogs are in ROOT/catalogs

MOTOR = dict(
    J_m_kgm2=1e-4,
    d_m=0.0,
    k_t1=1.0,
    k_t2=-0.01,  # vertex at 25 N m (I = 50 A)
    R_ohm=1.0,
    d_r=1.5,
    k_f1=0.01,
    k_f2=0.0,
    k_i0=20.0,
    k_i1=1.0,
    k_i2=0.1,
    P_star_W=100.0,
    M_max_eff_Nm=10.0,
    omega_max_rad_s=600.0,
    I_inv_max_A=50.0,
    M_n_Nm=3.0,
    mass_kg=3.0,
    m_inv_kg=1.0,
)
REDUCER = dict(
    beta=5.0,
    J_r_kgm2=1e-5,
    eta_dir=0.9,
    eta_inv=0.9,
    mass_kg=1.0,
    omega_in_max_rad_s=np.nan,
    M_out_max_Nm=np.nan,
    M_out_cont_Nm=np.nan,
)
T = np.linspace(0.0, 1.0, 201)


def one(profile, settings=None, **changes) -> pd.Series:
    settings = settings or EvalSettings()
    m = {k: np.array([v]) for k, v in MOTOR.items()}
    r = {k: np.array([v]) for k, v in REDUCER.items()}
    for k, v in changes.items():
        (m if k in m else r)[k] = np.array([v])
    res = score_pairs(profile, m, r, settings)
    return pd.Series({k: np.asarray(v)[0] for k, v in res.items()})


def strict_json(text: str):
    """Parse JSON refusing NaN/Infinity (what allow_nan=False promises)."""

    def refuse(name):
        raise AssertionError(f"non-finite JSON constant {name}")

    return json.loads(text, parse_constant=refuse)


# --- Eq. 8 beyond the vertex ----------------------------------------------------------------


def test_eq8_has_no_current_beyond_the_vertex():
    k1, k2 = 1.0, -0.01
    v = float(torque_vertex(k1, k2))
    assert v == pytest.approx(25.0)
    I_v = current_from_torque(v, k1, k2)
    assert I_v == pytest.approx(50.0)  # the vertex itself is reachable (radicand 0)
    assert torque_from_current(I_v, k1, k2) == pytest.approx(v)
    beyond = current_from_torque(np.array([v * 1.001, 1e3, -1e3]), k1, k2)
    assert np.isnan(beyond).all()
    assert math.isinf(float(torque_vertex(k1, 0.0)))  # linear law: no vertex
    assert np.isfinite(current_from_torque(1e6, k1, 0.0))


def test_pair_beyond_the_vertex_is_infeasible_and_reports_no_nan():
    # L = 200 N m through β = 5, η = 0.9: M ≈ 44 N m > 25 N m vertex
    prof = Profile(T, 10 * np.sin(2 * np.pi * T), 20 * np.pi * np.cos(2 * np.pi * T), 200 + 0 * T)
    row = one(prof)
    assert not row["feasible"]
    assert row["M_peak_Nm"] > row["M_vertex_Nm"]
    names = [v["constraint"] for v in violations(row)]
    assert "torque_current" in names and "inverter" in names
    assert row["margin_torque_current_Nm"] < 0
    text = dumps({k: row[k] for k in row.index})
    data = strict_json(text)
    assert data["energy_J"] is None and data["I_peak_A"] is None  # undefined, not NaN
    for v in violations(row):
        strict_json(dumps(v))


# --- Eq. 19 with a negative radicand --------------------------------------------------------


def test_eq19_negative_radicand_gives_zero_limit():
    w = np.array([0.0, 5000.0, 20000.0])  # iron loss k_f1 ω: 0, 50, 200 W against P* = 100 W
    args = (w, 100.0, 1.0, 1.5, 0.01, 0.0)
    rad = limit_radicand(*args)
    assert rad[0] > 0 and rad[2] < 0
    I_lim = limit_current(*args)
    assert I_lim[2] == 0.0 and np.all(I_lim >= 0)
    M_lim = limit_torque(*args, 1.0, -0.01)
    assert M_lim[2] == 0.0 and np.all(np.isfinite(M_lim))
    assert M_lim[0] <= torque_vertex(1.0, -0.01)  # capped at the vertex


@pytest.mark.parametrize("thermal", ["rms_torque", "losses"])
def test_pair_above_the_iron_loss_limit_is_thermally_infeasible(thermal):
    # ω_m = 5 · 1000 rad/s, k_f1 = 0.05: iron losses 250 W > P* = 100 W
    prof = Profile(T, 1000 + 0 * T, 0 * T, 0.5 + 0 * T)
    row = one(prof, EvalSettings(thermal=thermal), k_f1=0.05, omega_max_rad_s=1e5)
    assert row["I_lim_A2"] < 0 and row["M_lim_Nm"] == 0.0
    assert not row["feasible"]
    names = [v["constraint"] for v in violations(row)]
    assert ("thermal" if thermal == "rms_torque" else "thermal_losses") in names
    strict_json(dumps({k: row[k] for k in row.index}))


# --- standing and idle loads ----------------------------------------------------------------


@pytest.mark.parametrize("regeneration", ["net", "none", "shared_bus"])
def test_idle_profile_costs_only_the_constant_inverter_loss(regeneration):
    prof = Profile(T, 0 * T, 0 * T, 0 * T)
    row = one(prof, EvalSettings(regeneration=regeneration))
    assert row["energy_J"] == pytest.approx(MOTOR["k_i0"] * prof.t_c)
    assert row["E_inverter_J"] == pytest.approx(MOTOR["k_i0"] * prof.t_c)
    for k in ("E_load_J", "E_reducer_J", "E_inertia_J", "E_copper_J", "E_iron_J", "E_braking_J"):
        assert row[k] == 0.0, k
    assert row["M_rms_Nm"] == 0.0 and row["I_peak_A"] == 0.0
    assert row["feasible"]


def test_standing_load_has_finite_energies():
    prof = Profile(T, 0 * T, 0 * T, 5 + 0 * T)  # holds 5 N m without moving
    row = one(prof)
    I = float(current_from_torque(5 / (5 * 0.9), MOTOR["k_t1"], MOTOR["k_t2"]))
    P = 1.5 * 1.0 * I**2 + 20.0 + 1.0 * I + 0.1 * I**2
    assert row["energy_J"] == pytest.approx(P * prof.t_c)
    assert row["E_load_J"] == 0.0 and row["E_iron_J"] == 0.0 and row["E_inertia_J"] == 0.0
    assert row["feasible"]
    for k in row.index:  # NaN only where the catalog gives no such limit (reducer limits,
        # the continuous current of a drive chosen with the pair: none here)
        if k.startswith(
            ("E_", "energy", "M_rms", "M_lim", "M_peak", "I_", "P_", "omega_m_rms")
        ) and (k != "I_drive_n_A"):
            assert np.isfinite(row[k]), k


def write_case(tmp_path, load: str, motors="phase_u3_2000rpm", reducers="lenze_gfl06", extra=""):
    cat = ROOT / "catalogs"
    text = (
        "catalogs:\n"
        f"  motors: {cat / (motors + '.csv')}\n"
        f"  reducers: {cat / (reducers + '.csv')}\n"
        f"  inverters: {cat / 'br_acoposmulti_5kHz.csv'}\n"
        f"{extra}"
        "axes:\n"
        "  - name: ax\n"
        f"    load: {load}\n"
    )
    path = tmp_path / "case.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize("C", [0.0, 5.0])
def test_cli_json_of_a_standing_load_has_no_nan(tmp_path, capsys, C):
    load = f"{{type: motion, C_ext_Nm: {C}, segments: [{{kind: dwell, duration_s: 1.0}}]}}"
    path = write_case(tmp_path, load)
    assert main(["evaluate", str(path), "--motor", "M2", "--reducer", "R6", "--json"]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    data = strict_json(out)
    assert data["beta_speed_limit"] is None  # ω_l ≡ 0: no speed limit on β
    assert data["energy"]["iron_J"] == 0.0 and data["energy"]["load_J"] == 0.0
    assert data["energy"]["total_J"] > 0 and data["feasible"]
    if C == 0.0:
        assert data["energy"]["total_J"] == pytest.approx(data["energy"]["inverter_J"])
        assert data["energy"]["copper_J"] == 0.0


# --- every pair infeasible -----------------------------------------------------------------

HEAVY = (
    "{type: motion, J_kgm2: 1.0, C_ext_Nm: 5000.0, segments: [{kind: rise, duration_s: 0.5, "
    "stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}"
)


def test_every_pair_infeasible_names_its_failing_constraints(tmp_path, capsys):
    from mdsel.case import load_case

    path = write_case(
        tmp_path,
        HEAVY,
        motors="elau_sh_selfcooled",
        reducers="br_8gp40",
        extra="  direct_drive: true\n",
    )
    case = load_case(path)
    cand = case.candidates
    im, ir = cand.pairs()
    res = evaluate_pairs(case.axes[0].profile, cand.motors, cand.reducers, im, ir, case.settings)
    assert len(res) == len(cand.motors) * len(cand.reducers)
    assert not res["feasible"].any()
    beyond = 0
    for _, row in res.iterrows():
        v = violations(row)
        assert v, f"{row['motor']} + {row['reducer']} is infeasible but lists no constraint"
        beyond += any(x["constraint"] == "torque_current" for x in v)
        strict_json(dumps(v))
    assert beyond > 0  # some pairs go beyond the vertex of their motor
    strict_json(dumps(res.drop(columns=["motor", "reducer"]).to_dict("list")))
    # the CLI: the smallest motor, direct drive — the JSON lists the violations, no NaN
    argv = ["evaluate", str(path), "--motor", cand.motors.index[0], "--reducer", "direct"]
    assert main([*argv, "--json"]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    data = strict_json(out)
    assert data["feasible"] is False
    got = {v["constraint"] for v in data["violations"]}
    assert {"thermal", "peak_torque", "torque_current"} <= got
    assert data["energy"]["total_J"] is None  # no current gives the torque: undefined
    assert main(argv) == 0
    text, err = capsys.readouterr()
    assert "feasible: NO" in text and "violated torque_current" in text and "nan" not in text
    assert err == ""
