"""Property-based tests (hypothesis): the model's invariants, and fuzzed loaders.

Model: losses even and of their order in I and ω; electric energy ≥ load energy when the
load only takes power and nothing is regenerated; g(g⁻¹(M)) = M on [0, vertex]; the
per-sample RMS torque equals its closed form from profile moments when d_m = 0; interpolated
catalogs pass through their points; evaluation is deterministic and independent of chunking
and order.

Loaders: random bytes, random YAML mappings (and mutations of a valid case) and random CSV
tables must raise only :class:`mdsel.exceptions.InputError` subclasses — warnings are
errors in this suite, so a numpy RuntimeWarning is caught as a leak too — or give a valid
result: a profile, case or pair with finite numbers (a NaN or an infinity in what a loader
returns is a leak as well). Covered: catalogs (with the gearbox rating columns), sidecars,
cases, every load type (the named mechanisms with their friction and process keys, modes),
CSV profiles, the YAML limits of ``mdsel/keys.py`` (aliases, nesting, duplicate keys),
extreme numbers in load specs, and the API's arguments.
"""

import copy
import io
import math
import os
import string
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from mdsel.case import load_case
from mdsel.catalog.completion import RULES
from mdsel.catalog.io import load_catalog
from mdsel.commands.catalog import COMPLETE
from mdsel.continuous.fit import fit_family
from mdsel.exceptions import InputError
from mdsel.load import builders
from mdsel.load.csvprofile import COLUMNS, read_csv_profile
from mdsel.load.profile import Profile
from mdsel.model.inverter import inverter_loss
from mdsel.model.limits import CHECK_OF_MARGIN, DRIVE_CHECKS
from mdsel.model.motor import (
    copper_loss,
    current_from_torque,
    iron_loss,
    torque_from_current,
    torque_vertex,
)
from mdsel.model.pair import score_pairs
from mdsel.model.reducer import reflected_load
from mdsel.pairs.evaluate import EvalSettings

ROOT = Path(__file__).resolve().parents[1]
BAD = ROOT / "tests" / "data" / "bad"
GOOD_MOTORS = BAD / "cat_good_motors.csv"
REDUCERS = ROOT / "catalogs" / "lenze_gfl06.csv"
INVERTERS = ROOT / "catalogs" / "br_acoposmulti_5kHz.csv"

# modest by default (the whole file runs in ~10 s); MDSEL_HYPOTHESIS_SCALE=20 for a longer hunt
SCALE = float(os.environ.get("MDSEL_HYPOTHESIS_SCALE", "1"))
MODEL = settings(max_examples=int(60 * SCALE), deadline=None)
FUZZ = settings(
    max_examples=int(80 * SCALE),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)

pos = st.floats(1e-3, 1e3, allow_nan=False)
nonneg = st.one_of(st.just(0.0), st.floats(1e-6, 1e2))


# --- strategies ------------------------------------------------------------------------------


@st.composite
def motors(draw):
    """A physical motor + its inverter: k_t1 > 0, k_t2 <= 0, R > 0, losses >= 0."""
    k_t1 = draw(st.floats(0.05, 5.0))
    k_t2 = draw(st.one_of(st.just(0.0), st.floats(-0.2, -1e-6)))
    return {
        "J_m_kgm2": draw(st.floats(1e-6, 1e-2)),
        "d_m": 0.0,
        "k_t1": k_t1,
        "k_t2": k_t2,
        "R_ohm": draw(st.floats(1e-2, 20.0)),
        "d_r": draw(st.sampled_from([1.0, 1.5])),
        "k_f1": draw(st.floats(0.0, 0.1)),
        "k_f2": draw(st.floats(0.0, 1e-4)),
        "k_i0": draw(st.floats(0.0, 100.0)),
        "k_i1": draw(st.floats(0.0, 10.0)),
        "k_i2": draw(st.floats(0.0, 1.0)),
        "P_star_W": draw(st.floats(1.0, 2000.0)),
        "M_max_eff_Nm": draw(st.floats(0.1, 100.0)),
        "omega_max_rad_s": draw(st.floats(10.0, 1000.0)),
        "I_inv_max_A": draw(st.floats(1.0, 200.0)),
        "M_n_Nm": draw(st.floats(0.1, 50.0)),
        "omega_n_rad_s": draw(st.floats(10.0, 600.0)),
        "mass_kg": draw(st.floats(0.0, 50.0)),
        "m_inv_kg": draw(st.floats(0.0, 10.0)),
    }


@st.composite
def reducers(draw):
    return {
        "beta": draw(st.floats(0.5, 50.0)),
        "J_r_kgm2": draw(st.floats(0.0, 1e-3)),
        "eta_dir": draw(st.floats(0.5, 1.0)),
        "eta_inv": draw(st.floats(0.5, 1.0)),
        "mass_kg": draw(st.floats(0.0, 20.0)),
        "omega_in_max_rad_s": np.nan,
        "M_out_max_Nm": np.nan,
        "M_out_cont_Nm": np.nan,
    }


@st.composite
def profiles(draw, n_max=40):
    """Arbitrary samples (ω, ω̇, L need not be consistent): strictly increasing time."""
    n = draw(st.integers(2, n_max))
    dt = draw(st.lists(st.floats(1e-3, 1.0), min_size=n - 1, max_size=n - 1))
    t = np.concatenate([[0.0], np.cumsum(dt)])
    vals = st.floats(-100.0, 100.0)
    w, wd, L = (np.array(draw(st.lists(vals, min_size=n, max_size=n))) for _ in range(3))
    return Profile(t, w, wd, L)


@st.composite
def consuming_profiles(draw):
    """Periodic, consistent ω(t) (a trigonometric polynomial, ω̇ its derivative) and a load
    that only takes power: L = c_v ω + c_c sign(ω) (viscous + Coulomb), so L ω >= 0."""
    K = draw(st.integers(1, 3))
    t_c = draw(st.floats(0.05, 10.0))
    n = draw(st.integers(16, 120))
    t = np.linspace(0.0, t_c, n)
    w = np.full(n, draw(st.floats(-20.0, 20.0)))
    wd = np.zeros(n)
    for k in range(1, K + 1):
        a, phi = draw(st.floats(0.0, 50.0)), draw(st.floats(0.0, 2 * math.pi))
        arg = 2 * math.pi * k * t / t_c + phi
        w += a * np.sin(arg)
        wd += a * 2 * math.pi * k / t_c * np.cos(arg)
    c_v, c_c = draw(st.floats(0.0, 10.0)), draw(st.floats(0.0, 50.0))
    return Profile(t, w, wd, c_v * w + c_c * np.sign(w))


def as_arrays(d: dict) -> dict:
    return {k: np.array([v], dtype=float) for k, v in d.items()}


# --- model invariants ------------------------------------------------------------------------


@MODEL
@given(motors(), st.lists(st.floats(-1e3, 1e3), min_size=1, max_size=20))
def test_loss_terms_are_even_and_of_their_order(m, x):
    """Eq. 9, 10, 12 by their laws, not their formulas: each loss is even in the current or
    speed (a loss never changes sign with the direction), copper loss is of order 2 in I,
    iron loss of order 1 in |ω| (k_f1) plus order 2 (k_f2), inverter loss affine in |I|
    (k_i0, k_i1) plus order 2 (k_i2); all are ≥ 0 for coefficients ≥ 0."""
    x = np.array(x)
    close = dict(rel=1e-12, abs=1e-9)
    P_cu = copper_loss(x, m["R_ohm"], m["d_r"])
    assert np.all(P_cu >= 0)
    assert copper_loss(-x, m["R_ohm"], m["d_r"]) == pytest.approx(P_cu, **close)
    assert copper_loss(3 * x, m["R_ohm"], m["d_r"]) == pytest.approx(9 * P_cu, **close)
    k_f1, k_f2 = m["k_f1"], m["k_f2"]
    P_fe = iron_loss(x, k_f1, k_f2)
    assert np.all(P_fe >= 0) and iron_loss(-x, k_f1, k_f2) == pytest.approx(P_fe, **close)
    hy, ed = iron_loss(x, k_f1, 0.0), iron_loss(x, 0.0, k_f2)
    assert hy + ed == pytest.approx(P_fe, **close)
    assert iron_loss(3 * x, k_f1, 0.0) == pytest.approx(3 * hy, **close)
    assert iron_loss(3 * x, 0.0, k_f2) == pytest.approx(9 * ed, **close)
    k_i0, k_i1, k_i2 = m["k_i0"], m["k_i1"], m["k_i2"]
    P_inv = inverter_loss(x, k_i0, k_i1, k_i2)
    assert np.all(P_inv >= 0) and inverter_loss(-x, k_i0, k_i1, k_i2) == pytest.approx(
        P_inv, **close
    )
    assert inverter_loss(0.0, k_i0, k_i1, k_i2) == k_i0
    lin, quad = inverter_loss(x, 0.0, k_i1, 0.0), inverter_loss(x, 0.0, 0.0, k_i2)
    assert k_i0 + lin + quad == pytest.approx(P_inv, **close)
    assert inverter_loss(3 * x, 0.0, k_i1, 0.0) == pytest.approx(3 * lin, **close)
    assert inverter_loss(3 * x, 0.0, 0.0, k_i2) == pytest.approx(9 * quad, **close)


@MODEL
@given(motors(), reducers(), profiles(), st.sampled_from(["net", "none", "shared_bus"]))
def test_cycle_losses_never_negative(m, r, prof, regeneration):
    res = score_pairs(prof, as_arrays(m), as_arrays(r), EvalSettings(regeneration=regeneration))
    for key in ("E_copper_J", "E_iron_J", "E_inverter_J", "E_braking_J", "P_loss_mean_W"):
        v = res[key][0]
        assert not np.isnan(v) and v >= 0, key  # +inf where no current gives the torque
    # the reducer loses energy in both directions: ∫ (L/η̂ − L) ω dt >= 0
    scale = prof.integral(np.abs(prof.L * prof.omega_l)) + 1e-300
    assert res["E_reducer_J"][0] >= -1e-9 * scale


@MODEL
@given(motors(), reducers(), consuming_profiles())
def test_energy_covers_the_load_without_regeneration(m, r, prof):
    assert np.all(prof.L * prof.omega_l >= 0)
    res = score_pairs(prof, as_arrays(m), as_arrays(r), EvalSettings(regeneration="none"))
    E, E_load = res["energy_J"][0], res["E_load_J"][0]
    assert E_load >= 0
    beta, J = r["beta"], m["J_m_kgm2"] + r["J_r_kgm2"]
    # ∫ ω ω̇ = 0 over a period (exact for the trapezoidal rule): only round-off remains
    slack = 1e-9 * (beta**2 * J * prof.integral(np.abs(prof.omega_l * prof.omega_l_dot)) + E_load)
    assert E >= E_load - slack - 1e-12


@MODEL
@given(st.floats(0.05, 5.0), st.one_of(st.just(0.0), st.floats(-0.5, -1e-6)), st.floats(0, 1))
def test_torque_law_inverts_on_zero_to_vertex(k_t1, k_t2, u):
    vertex = float(torque_vertex(k_t1, k_t2))
    M_top = vertex if math.isfinite(vertex) else 1e3
    M = u * M_top
    I = current_from_torque(M, k_t1, k_t2)
    assert I >= 0
    assert torque_from_current(I, k_t1, k_t2) == pytest.approx(M, rel=1e-9, abs=1e-12 * M_top)
    assert current_from_torque(-M, k_t1, k_t2) == I  # Eq. 8 takes |M|
    # the other way, away from the vertex where g' -> 0 makes g⁻¹ ill-conditioned
    I_top = M_top / k_t1 if k_t2 == 0 else -k_t1 / (2 * k_t2)
    J = 0.9 * u * I_top
    back = current_from_torque(torque_from_current(J, k_t1, k_t2), k_t1, k_t2)
    assert back == pytest.approx(J, rel=1e-8, abs=1e-12 * I_top)


@MODEL
@given(motors(), reducers(), profiles())
def test_rms_torque_equals_closed_form_from_moments(m, r, prof):
    """d_m = 0: M = a ω̇ + b L̂ with a = β(J_m + J_r), b = 1/β, L̂ = L/η̂ (Eq. 1-2), so
    M_RMS² = a²⟨ω̇²⟩ + 2ab⟨ω̇ L̂⟩ + b²⟨L̂²⟩ (DESIGN.md, performance notes)."""
    res = score_pairs(prof, as_arrays(m), as_arrays(r))
    a = r["beta"] * (m["J_m_kgm2"] + r["J_r_kgm2"])
    b = 1.0 / r["beta"]
    # Eq. 2, one-sided at rest (issue 20)
    L_hat = reflected_load(
        prof.L, prof.omega_l, r["eta_dir"], r["eta_inv"], omega_l_dot=prof.omega_l_dot
    )
    wd = prof.omega_l_dot
    closed = (
        a * a * prof.mean(wd * wd) + 2 * a * b * prof.mean(wd * L_hat) + b * b * prof.mean(L_hat**2)
    )
    scale = prof.mean((np.abs(a * wd) + np.abs(b * L_hat)) ** 2)
    assert res["M_rms_Nm"][0] ** 2 == pytest.approx(closed, rel=1e-9, abs=1e-12 * scale + 1e-300)


@st.composite
def families(draw):
    n = draw(st.integers(2, 8))
    steps = draw(st.lists(st.floats(0.05, 10.0), min_size=n, max_size=n))
    size = np.cumsum(steps)
    cols = {
        "J_m_kgm2": draw(st.lists(st.floats(1e-6, 1e-1), min_size=n, max_size=n)),
        "R_ohm": draw(st.lists(st.floats(1e-2, 50.0), min_size=n, max_size=n)),
        # (no values near 1e-308: scipy's pchip overflows on slopes between such numbers)
        "k_t2": draw(
            st.lists(st.one_of(st.just(0.0), st.floats(-1.0, -1e-9)), min_size=n, max_size=n)
        ),
        "mass_kg": draw(st.lists(st.floats(0.1, 100.0), min_size=n, max_size=n)),
    }
    return size, pd.DataFrame(cols, index=[f"C{i}" for i in range(n)])


@MODEL
@given(families(), st.sampled_from(["pchip", "linear"]), st.sampled_from(["motor", "reducer"]))
def test_interpolated_family_passes_through_its_points(fam, method, kind):
    size, frame = fam
    frame = frame.copy()
    frame["M_n_Nm" if kind == "motor" else "beta"] = size
    f = fit_family(frame, kind, methods=method)
    x = f.index_of(size)
    got = f(x)
    for col in frame.columns:
        if col in ("M_n_Nm", "beta") and col != f.index:
            np.testing.assert_allclose(got[col], size, rtol=1e-12)
            continue
        if col == "beta":
            continue
        np.testing.assert_allclose(got[col], frame[col].to_numpy(), rtol=1e-9, atol=1e-15)
    # between two points both methods stay within the two values (pchip: shape-preserving)
    mid = np.sqrt(x[:-1] * x[1:])
    vals = f(mid)
    for col in ("J_m_kgm2", "R_ohm", "k_t2", "mass_kg"):
        y = frame[col].to_numpy()
        lo, hi = np.minimum(y[:-1], y[1:]), np.maximum(y[:-1], y[1:])
        tol = 1e-12 * np.maximum(np.abs(hi), 1e-300)
        assert np.all(vals[col] >= lo - tol) and np.all(vals[col] <= hi + tol), col


@MODEL
@given(
    st.lists(st.tuples(motors(), reducers()), min_size=2, max_size=6),
    profiles(n_max=30),
    st.sampled_from(["net", "none"]),
    st.sampled_from(["rms_torque", "losses"]),
)
def test_evaluation_is_deterministic_and_chunk_independent(pairs, prof, regen, thermal):
    m = {k: np.array([p[0][k] for p in pairs]) for k in pairs[0][0]}
    r = {k: np.array([p[1][k] for p in pairs]) for k in pairs[0][1]}
    s = EvalSettings(regeneration=regen, thermal=thermal)
    a = score_pairs(prof, m, r, s)
    b = score_pairs(prof, m, r, s)
    c = score_pairs(prof, m, r, EvalSettings(regeneration=regen, thermal=thermal, chunk_values=1))
    rev = slice(None, None, -1)
    d = score_pairs(prof, {k: v[rev] for k, v in m.items()}, {k: v[rev] for k, v in r.items()}, s)
    # another chunking or order changes the shapes BLAS sums over: round-off only, on the
    # scale of the largest term (E_inertia is a difference of such terms)
    terms = np.concatenate([np.ravel(v) for k, v in a.items() if k.startswith(("E_", "energy"))])
    scale = np.max(np.abs(terms[np.isfinite(terms)]), initial=0.0)
    for key in a:
        np.testing.assert_array_equal(a[key], b[key], err_msg=key)  # bit for bit
        tol = 1e-11 * scale if key.startswith(("E_", "energy", "P_loss")) else 0.0
        for other in (c[key], np.asarray(d[key])[rev]):
            np.testing.assert_allclose(a[key], other, rtol=1e-12, atol=tol, err_msg=key)


# --- fuzzing the loaders ---------------------------------------------------------------------

SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**6), 10**6),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=12),
    st.sampled_from(
        [
            "net",
            "energy",
            "motion",
            "winch",
            "csv",
            "linkage",
            "rise",
            "dwell",
            "2024-13-45",
            "1e309",
            "~",
            "\x00",
            "../catalogs",
            "cycloidal",
        ]
    ),
)
VALUES = st.recursive(
    SCALARS,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=8), inner, max_size=4)
    ),
    max_leaves=12,
)


def expect_input_error_only(fn, *args, **kwargs):
    """Run ``fn``: an InputError is fine; a result must be valid (:func:`check_valid`)."""
    try:
        result = fn(*args, **kwargs)
    except InputError:
        return None
    check_valid(result)
    return result


def check_valid(result) -> None:
    """What a loader returns holds no NaN or infinity: a profile's samples and cycle
    values, every axis profile of a case."""
    if isinstance(result, Profile):
        values = [result.L_rms, result.omega_l_rms, result.E_m, result.t_c]
        assert np.isfinite(values).all(), (result.name, values)
        assert result.t_c > 0
        if result.J_l is not None:
            assert math.isfinite(result.J_l) and result.J_l >= 0
    elif hasattr(result, "axes") and hasattr(result, "candidates"):  # a Case
        for axis in result.axes:
            check_valid(axis.profile)


@pytest.fixture(scope="module")
def fuzz_dir(tmp_path_factory):
    """A scratch folder holding the reference families the completion rules read."""
    d = tmp_path_factory.mktemp("fuzz")
    for stem in ("elau_sh_forced", "elau_sh_selfcooled"):
        for ext in (".csv", ".yaml"):
            (d / (stem + ext)).write_bytes((ROOT / "catalogs" / (stem + ext)).read_bytes())
    return d


def check_catalog(path: Path):
    cat = load_catalog(path)
    COMPLETE[cat.kind](cat)


@FUZZ
@given(data=st.binary(max_size=400), kind=st.sampled_from(["motor", "reducer", "inverter"]))
def test_fuzz_catalog_random_bytes(fuzz_dir, data, kind):
    (fuzz_dir / "b.yaml").write_text(f"kind: {kind}\n")
    (fuzz_dir / "b.csv").write_bytes(data)
    expect_input_error_only(check_catalog, fuzz_dir / "b.csv")


@FUZZ
@given(data=st.one_of(st.binary(max_size=300), st.text(max_size=300).map(str.encode)))
def test_fuzz_sidecar_random_bytes(fuzz_dir, data):
    (fuzz_dir / "s.csv").write_text(GOOD_MOTORS.read_text())
    (fuzz_dir / "s.yaml").write_bytes(data)
    expect_input_error_only(check_catalog, fuzz_dir / "s.csv")


SIDE_KEYS = [
    "kind",
    "family",
    "manufacturer",
    "cooling",
    "motor_type",
    "supply_voltage_V",
    "switching_frequency_Hz",
    "provenance",
    "completion",
    "sorted",
    "kid",
    "famliy",
]


@FUZZ
@given(
    meta=st.dictionaries(st.sampled_from(SIDE_KEYS), VALUES, max_size=6),
    kind=st.sampled_from(["motor", "reducer", "inverter", "motors", None]),
)
def test_fuzz_sidecar_random_mapping(fuzz_dir, meta, kind):
    if kind is not None:
        meta = {"kind": kind, **meta}
    (fuzz_dir / "m.csv").write_text(GOOD_MOTORS.read_text())
    (fuzz_dir / "m.yaml").write_text(yaml.safe_dump(meta))
    expect_input_error_only(check_catalog, fuzz_dir / "m.csv")


CAT_COLUMNS = [
    "name",
    "index",
    "M_n_Nm",
    "n_n_rpm",
    "omega_n_rad_s",
    "J_m_kgcm2",
    "J_m_kgm2",
    "mass_kg",
    "M_0_Nm",
    "I_0_A",
    "M_max_Nm",
    "I_max_A",
    "I_n_A",
    "n_max_rpm",
    "k_t1_NmA",
    "k_t2_NmA2",
    "k_T_NmA",
    "R_ohm",
    "k_f1_Wrpm",
    "k_f2_Wrpm2",
    "P_star_W",
    "M_2_Nm",
    "n_2_rpm",
    "d_r",
    "beta",
    "J_r_kgcm2",
    "eta_r",
    "eta_dir",
    "eta_inv",
    "k_i0_W",
    "k_i1_WA",
    "k_i2_WA2",
    "M_out_max_Nm",
    "n_in_max_rpm",
    "M_out_cont_Nm",
    "M_out_em_Nm",
    "n_in_n_rpm",
    "M_idle_Nm",
    "n_idle_rpm",
    "flipped",
    "Rth_KW",
    "V_n_V",
    "I_inv_max_A",
    "R_ohm.prov",
    "mas_kg",
    "J_m",
    "R_ohms",
    "M_n_rpm",
    "x_Nm",
    "",
]
CELLS = st.one_of(
    st.sampled_from(
        [
            "",
            "0",
            "1",
            "-1",
            "2.5",
            "1e308",
            "1e-308",
            "nan",
            "inf",
            "-inf",
            "abc",
            '"1,5"',
            "#",
            " ",
            "datasheet",
            "paper:Table 4",
            "-0",
            "1e-320",
            "M1",
        ]
    ),
    st.floats(-1e6, 1e6).map(repr),
    st.floats(1e-9, 1e4).map(repr),
    st.text(alphabet=string.printable, max_size=6),
)


@FUZZ
@given(
    columns=st.lists(st.sampled_from(CAT_COLUMNS), min_size=1, max_size=12),
    n_rows=st.integers(0, 5),
    data=st.data(),
    kind=st.sampled_from(["motor", "reducer", "inverter"]),
    completion=st.lists(st.sampled_from(sorted(RULES)), max_size=1),
)
def test_fuzz_catalog_random_table(fuzz_dir, columns, n_rows, data, kind, completion):
    if data.draw(st.booleans(), label="name first"):
        columns = ["name", *[c for c in columns if c != "name"]]
    rows = [",".join(columns)]
    for _ in range(n_rows):
        n = len(columns) + data.draw(st.sampled_from([0, 0, 0, 0, -1, 1]), label="ragged")
        rows.append(",".join(data.draw(CELLS, label="cell") for _ in range(max(n, 0))))
    (fuzz_dir / "t.csv").write_text("\n".join(rows) + "\n")
    (fuzz_dir / "t.yaml").write_text(yaml.safe_dump({"kind": kind, "completion": completion}))
    expect_input_error_only(check_catalog, fuzz_dir / "t.csv")


@FUZZ
@given(
    columns=st.lists(
        st.sampled_from(["name", *CAT_COLUMNS[2:20]]), min_size=3, max_size=10, unique=True
    ),
    data=st.data(),
    completion=st.lists(st.sampled_from(sorted(RULES)), max_size=1),
)
def test_fuzz_motor_catalog_random_numbers(fuzz_dir, columns, data, completion):
    """Well-formed motor tables with random positive numbers, with or without a completion
    rule: the completion (Eq. 6-19) must reject inconsistent data with a CatalogError,
    never a warning or a crash."""
    columns = ["name", *[c for c in columns if c != "name"]]
    n = data.draw(st.integers(1, 4), label="rows")
    rows = [",".join(columns)]
    for i in range(n):
        cells = [f"m{i}"] + [repr(data.draw(st.floats(1e-6, 1e6), label=c)) for c in columns[1:]]
        rows.append(",".join(cells))
    (fuzz_dir / "n.csv").write_text("\n".join(rows) + "\n")
    meta = {"kind": "motor", "sorted": False, "completion": completion}
    (fuzz_dir / "n.yaml").write_text(yaml.safe_dump(meta))
    expect_input_error_only(check_catalog, fuzz_dir / "n.csv")


BASE_CASE = {
    "name": "fuzz",
    "catalogs": {
        "motors": str(GOOD_MOTORS),
        "reducers": str(REDUCERS),
        "inverters": str(INVERTERS),
    },
    "bus": {"f_s_Hz": 5000, "regeneration": "none", "V_DC_V": 560},
    "objective": "energy",
    "thermal": "rms_torque",
    "optimizer": {"n_starts": 8, "seed": 1, "fit": "interpolation", "grid": 20},
    "axes": [
        {
            "name": "ax",
            "load": {
                "type": "motion",
                "dt_s": 0.01,
                "J_kgm2": 2.0,
                "eta": 0.9,
                "segments": [
                    {"kind": "rise", "duration_s": 0.5, "stroke_rad": 3.0, "law": "cycloidal"},
                    {"kind": "dwell", "duration_s": 0.1},
                    {"kind": "return", "duration_s": 0.5, "stroke_rad": 3.0},
                ],
            },
        }
    ],
}


def mutate(obj, data, depth=0):
    """A copy of ``obj`` with one random change somewhere: a value replaced, a key added or
    deleted, or the change made deeper down."""
    if not isinstance(obj, dict | list) or not obj:
        return data.draw(VALUES, label="value")
    keys = list(obj) if isinstance(obj, dict) else list(range(len(obj)))
    key = data.draw(st.sampled_from(keys), label=f"key{depth}")
    action = data.draw(st.sampled_from(["deeper", "deeper", "replace", "add", "delete"]))
    out = copy.copy(obj)
    if action == "deeper":
        out[key] = mutate(obj[key], data, depth + 1)
    elif action == "replace":
        out[key] = data.draw(VALUES, label="value")
    elif action == "add" and isinstance(out, dict):
        out[data.draw(st.text(max_size=10), label="new key")] = data.draw(VALUES)
    elif action == "add":
        out.append(data.draw(VALUES, label="item"))
    elif isinstance(out, dict):
        del out[key]
    else:
        out.pop(key)
    return out


def test_fuzz_base_case_is_valid(tmp_path):
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(BASE_CASE))
    case = load_case(tmp_path / "c.yaml")
    assert case.axes[0].name == "ax" and len(case.candidates.motors) == 3


@FUZZ
@given(data=st.data())
def test_fuzz_case_mutations(fuzz_dir, data):
    case = BASE_CASE
    for _ in range(data.draw(st.integers(1, 3), label="mutations")):
        case = mutate(case, data)
    try:
        text = yaml.safe_dump(case, allow_unicode=True)
    except yaml.YAMLError:
        assume(False)
    (fuzz_dir / "c.yaml").write_text(text, encoding="utf-8")
    expect_input_error_only(load_case, fuzz_dir / "c.yaml")


@FUZZ
@given(
    raw=st.one_of(
        VALUES,
        st.dictionaries(
            st.sampled_from(
                [
                    "name",
                    "catalogs",
                    "bus",
                    "objective",
                    "thermal",
                    "axes",
                    "axes_from",
                    "optimizer",
                    "x",
                ]
            ),
            VALUES,
            max_size=5,
        ),
    )
)
def test_fuzz_case_random_mapping(fuzz_dir, raw):
    (fuzz_dir / "r.yaml").write_text(yaml.safe_dump(raw, allow_unicode=True), encoding="utf-8")
    expect_input_error_only(load_case, fuzz_dir / "r.yaml")


@FUZZ
@given(data=st.one_of(st.binary(max_size=300), st.text(max_size=300).map(str.encode)))
def test_fuzz_case_random_bytes(fuzz_dir, data):
    (fuzz_dir / "x.yaml").write_bytes(data)
    expect_input_error_only(load_case, fuzz_dir / "x.yaml")


MECHANISM_KEYS = (
    "profile_csv",
    "index",
    "angle_deg",
    "mu",
    "F_coulomb_N",
    "c_viscous_Ns_m",
    "inertia_through_eta",
    "m_carriage_kg",
    "m_counterweight_kg",
    "lead_m",
    "J_screw_kgm2",
    "d_screw_m",
    "L_screw_m",
    "M_preload_Nm",
    "r_pulley_m",
    "J_pulley_kgm2",
    "m_belt_kg",
    "r_pinion_m",
    "m_load_kg",
    "r_roll_m",
    "r_core_m",
    "L_roll_m",
    "web_tension_N",
    "d_table_m",
    "J_table_kgm2",
    "mu_support",
    "ratio",
)
LOAD_KEYS = sorted(
    {
        *builders.WINCH_KEYS,
        "dt_s",
        "drag",
        "segments",
        "chain",
        "C_p",
        "motion_at",
        "J_kgm2",
        "eta",
        "eta_dir",
        "eta_inv",
        "C_ext_Nm",
        "path",
        "periodic",
        "periodic_tol",
        "t_c_s",
        "motion",
        "J_harmonics",
        "samples",
        "source",
        "modes",
        *MECHANISM_KEYS,
    }
)


@FUZZ
@given(
    spec=st.dictionaries(st.sampled_from(LOAD_KEYS), VALUES, max_size=5),
    kind=st.sampled_from([*builders.load_types(), "nope"]),
)
def test_fuzz_load_specs(fuzz_dir, spec, kind):
    spec = {"type": kind, **spec}
    if "samples" in spec and isinstance(spec["samples"], int):
        spec["samples"] = min(abs(spec["samples"]), 5000)  # keep each example quick
    expect_input_error_only(
        builders.profile_from_spec, spec, base_dir=fuzz_dir, where="fuzz", name="ax"
    )


SEGMENTS = [
    {"kind": "rise", "duration_s": 0.3, "stroke_deg": 60.0, "law": "modified_sine"},
    {"kind": "dwell", "duration_s": 0.1},
    {
        "kind": "return",
        "duration_s": 0.3,
        "stroke_deg": 60.0,
        "law": "const_accel",
        "cruise_fraction": 0.3,
    },
]
BASE_LOADS = [
    {
        "type": "motion",
        "dt_s": 0.01,
        "J_kgm2": 0.5,
        "eta_dir": 0.9,
        "eta_inv": 0.8,
        "C_ext_Nm": 2.0,
        "segments": SEGMENTS,
    },
    {
        "type": "motion",
        "dt_s": 0.01,
        "C_p": 1.0,
        "motion_at": "end_effector",
        "chain": [
            {"tau": 0.05, "J_in_kgm2": 0.001, "eta": 0.95},
            {"tau": 2.0, "m_in_kg": 3.0, "dV_in_N": 1.0},
        ],
        "segments": [
            {"kind": "move", "duration_s": 0.2, "stroke_m": 0.1},
            {"kind": "move", "duration_s": 0.2, "stroke_m": -0.1},
        ],
    },
    {"type": "winch", "dt_s": 1.0, "drag": "as_printed", "depth_m": 50.0},
    {"type": "csv", "path": "profile_good.csv", "periodic": True, "periodic_tol": 1e-3},
    {
        "type": "linkage",
        "t_c_s": 0.2,
        "samples": 400,
        "J_kgm2": 0.01,
        "eta": 0.9,
        "motion": {"law": "cycloidal", "stroke_rad": 1.0, "rise": 0.4, "return": 0.4},
        "J_harmonics": [[0.2, 0.5, 1], [0.05, 0.0, 2]],
    },
    {
        "type": "linkage",
        "t_c_s": 0.2,
        "samples": 400,
        "J_kgm2": 0.01,
        "motion": {"law": "poly345", "rotate": True, "rise": 0.8, "uniform": 0.3},
    },
    {
        "type": "robot_joint",
        "theta0_deg": -20.0,
        "samples": 1000,
        "payload_mass_kg": 1.0,
        "link_mass_kg": 0.8,
        "link_com_m": 0.15,
        "segments": [{**SEGMENTS[0], "payload": True}, SEGMENTS[1], SEGMENTS[2]],
    },
]


TRAPEZOID = [
    {"kind": "move", "duration_s": 0.3, "stroke_m": 0.2, "law": "const_accel",
     "cruise_fraction": 0.4, "F_process_N": 50.0},
    {"kind": "dwell", "duration_s": 0.2},
    {"kind": "move", "duration_s": 0.3, "stroke_m": -0.2, "law": "poly345"},
]  # fmt: skip
INDEX = [
    {"kind": "move", "duration_s": 0.4, "stroke_deg": 90.0, "index": True},
    {"kind": "dwell", "duration_s": 0.6, "M_process_Nm": 5.0},
]
FRICTION = {"mu": 0.05, "F_coulomb_N": 3.0, "c_viscous_Ns_m": 2.0, "eta": 0.9}
BASE_LOADS += [
    {"type": "ball_screw", "lead_m": 0.02, "d_screw_m": 0.032, "L_screw_m": 1.2,
     "m_carriage_kg": 60.0, "m_counterweight_kg": 40.0, "angle_deg": 90.0,
     "M_preload_Nm": 0.15, "dt_s": 0.005, **FRICTION, "segments": TRAPEZOID},
    {"type": "belt", "r_pulley_m": 0.04, "J_pulley_kgm2": 5e-4, "m_belt_kg": 1.2,
     "m_carriage_kg": 15.0, **FRICTION, "segments": TRAPEZOID},
    {"type": "rack_pinion", "r_pinion_m": 0.03, "m_carriage_kg": 8.0, "angle_deg": 30.0,
     **FRICTION, "segments": TRAPEZOID},
    {"type": "conveyor", "r_pulley_m": 0.03, "m_belt_kg": 1.5, "m_load_kg": 20.0,
     "mu": 0.2, "angle_deg": 10.0, "segments": [{**TRAPEZOID[0], "index": True}, TRAPEZOID[1]]},
    {"type": "roll_feed", "r_roll_m": 0.05, "L_roll_m": 0.3, "web_tension_N": 120.0,
     "segments": [{**TRAPEZOID[0], "index": True}, TRAPEZOID[1]]},
    {"type": "winder", "r_roll_m": 0.2, "r_core_m": 0.05, "L_roll_m": 0.5, "rho_roll_kgm3": 900.0,
     "web_tension_N": 50.0, "segments": [{**TRAPEZOID[0], "index": True}, TRAPEZOID[1]]},
    {"type": "rotary_table", "d_table_m": 0.6, "L_table_m": 0.03, "mu_support": 0.01,
     "ratio": 4, "eta": 0.9, "segments": INDEX},
    {"type": "modes", "modes": [
        {"name": "run", "share": 0.7, "load": BASE_LOADS[0]},
        {"name": "setup", "share": 0.3, "load": {"type": "belt", "r_pulley_m": 0.04,
                                                "m_carriage_kg": 5.0, "segments": TRAPEZOID}},
    ]},
]  # fmt: skip


def test_fuzz_base_loads_are_valid():
    for spec in BASE_LOADS:
        prof = builders.profile_from_spec(spec, base_dir=BAD, where="base", name="ax")
        assert prof.n >= 2


@settings(FUZZ, max_examples=int(300 * SCALE))
@given(base=st.sampled_from(BASE_LOADS), data=st.data())
def test_fuzz_load_spec_mutations(base, data):
    spec = base
    for _ in range(data.draw(st.integers(1, 2), label="mutations")):
        spec = mutate(spec, data)
    if isinstance(spec, dict) and isinstance(spec.get("samples"), int | float):
        if not isinstance(spec["samples"], bool) and abs(spec["samples"]) > 5000:
            spec = {**spec, "samples": 5000}  # keep each example quick
    if isinstance(spec, dict) and isinstance(spec.get("dt_s"), float) and 0 < spec["dt_s"] < 1e-3:
        spec = {**spec, "dt_s": 1e-3}
    expect_input_error_only(builders.profile_from_spec, spec, base_dir=BAD, where="f", name="ax")


@FUZZ
@given(
    columns=st.lists(st.sampled_from([*COLUMNS, "t", "L_nm", ""]), min_size=1, max_size=5),
    data=st.data(),
    periodic=st.booleans(),
)
def test_fuzz_profile_csv(fuzz_dir, columns, data, periodic):
    rows = [",".join(columns)]
    for _ in range(data.draw(st.integers(0, 6), label="rows")):
        rows.append(",".join(data.draw(CELLS, label="cell") for _ in columns))
    (fuzz_dir / "p.csv").write_text("\n".join(rows) + "\n")
    expect_input_error_only(read_csv_profile, fuzz_dir / "p.csv", periodic=periodic)


# --- extreme numbers in load specs (issue 11: C_ext 1e300, eta 1e-300, duration 1e-300) ---

EXTREMES = st.sampled_from(
    [1e300, -1e300, 1e-300, -1e-300, 1e9, -1e9, 1.5e9, 1e-9, 9e-10, 5e-324, 1e154, 0.0, -0.0]
)


def numeric_paths(obj, path=()):
    """Every (path, value) of a number inside nested dicts and lists."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from numeric_paths(v, (*path, k))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from numeric_paths(v, (*path, i))
    elif isinstance(obj, int | float) and not isinstance(obj, bool):
        yield path, obj


def replaced(obj, path, value):
    if not path:
        return value
    out = copy.copy(obj)
    out[path[0]] = replaced(obj[path[0]], path[1:], value)
    return out


@settings(FUZZ, max_examples=int(200 * SCALE))
@given(base=st.sampled_from(BASE_LOADS), data=st.data())
def test_fuzz_extreme_load_values(base, data):
    """One or two numbers of a valid load set to an extreme: a CaseError naming the key, or
    a profile whose every number is finite; never a RuntimeWarning (an error here)."""
    spec = base
    paths = [p for p, _ in numeric_paths(base) if p[-1] != "samples"]
    for _ in range(data.draw(st.integers(1, 2), label="changes")):
        path = data.draw(st.sampled_from(paths), label="path")
        spec = replaced(spec, path, data.draw(EXTREMES, label="value"))
    expect_input_error_only(builders.profile_from_spec, spec, base_dir=BAD, where="f", name="ax")


# --- the YAML limits of mdsel/keys.py: anchors, aliases, nesting, duplicate keys -----------


@st.composite
def yaml_texts(draw):
    """YAML text with anchors and aliases (defined or not), merge keys, repeated keys, a
    "billion laughs" chain of some width and depth, and nesting of some depth."""
    anchors: list[str] = []

    def node(depth: int) -> str:
        kinds = ["scalar", "alias", "list", "map", "map"] if depth < 12 else ["scalar"]
        kind = draw(st.sampled_from(kinds))
        if kind == "alias" and anchors:
            return "*" + draw(st.sampled_from(anchors if depth % 5 else [*anchors, "nope"]))
        if kind in ("scalar", "alias"):
            text = draw(st.sampled_from(["1", "1e6", "x", "~", "'a: b'", "2024-13-45", "[]"]))
        elif kind == "list":
            text = "[" + ", ".join(node(depth + 1) for _ in range(draw(st.integers(0, 4)))) + "]"
        else:
            keys = draw(st.lists(st.sampled_from(["a", "b", "<<", "name", "axes"]), max_size=4))
            text = "{" + ", ".join(f"{k}: {node(depth + 1)}" for k in keys) + "}"
        if draw(st.booleans()):
            anchors.append(f"a{len(anchors)}")
            return f"&{anchors[-1]} {text}"
        return text

    lines = [f"k{i}: {node(0)}" for i in range(draw(st.integers(1, 3)))]
    width, levels = draw(st.integers(1, 9)), draw(st.integers(0, 6))
    for j in range(levels):  # l{j} holds `width` copies of l{j-1}: width**levels leaves
        item = "lol" if j == 0 else f"*l{j - 1}"
        lines.append(f"l{j}: &l{j} [{', '.join([item] * width)}]")
    depth = draw(st.integers(0, 14))
    lines.append("deep: " + "[" * depth + "1" + "]" * depth)
    if draw(st.booleans()):
        lines.append(lines[0])  # a repeated top-level key
    return "\n".join(lines) + "\n"


@FUZZ
@given(text=yaml_texts())
def test_fuzz_yaml_anchors_and_nesting(text):
    """With small limits (10,000 expanded characters, 8 levels) the limits are hit often:
    the parser answers a value or one CaseError, never a raw YAML or recursion error."""
    from unittest import mock

    from mdsel import keys

    with (
        mock.patch.object(keys, "MAX_YAML_EXPANDED", 10_000),
        mock.patch.object(keys, "MAX_YAML_DEPTH", 8),
    ):
        expect_input_error_only(keys.parse_yaml, text, "fuzz.yaml")


# --- gearbox ratings: well-formed reducer tables, then one pair scored ---------------------


RATING_COLUMNS = [
    "M_out_cont_Nm",
    "M_out_max_Nm",
    "M_out_em_Nm",
    "n_in_n_rpm",
    "n_in_max_rpm",
    "M_idle_Nm",
    "n_idle_rpm",
    "mass_kg",
]


@settings(FUZZ, max_examples=int(60 * SCALE))
@given(
    columns=st.lists(st.sampled_from(RATING_COLUMNS), max_size=6, unique=True),
    data=st.data(),
    cubic=st.booleans(),
)
def test_fuzz_gearbox_ratings_then_a_pair(fuzz_dir, columns, data, cubic):
    """A reducer catalog with random positive ratings (some flipped rows) loads or gives
    one CatalogError; the pair it makes with a motor is scored with finite numbers, a
    current only where Eq. 8 defines one (else the pair fails ``torque_current``), a NaN
    margin only for a limit the catalog lacks (the gearbox ratings in ``unchecked``, the
    inertia ratio without a bound), and a feasible verdict only with no violation."""
    from mdsel.select.pair import evaluate_pair

    n = data.draw(st.integers(1, 3), label="rows")
    header = ["name", "beta", "J_r_kgcm2", "eta_r", "flipped", *columns]
    rows = [",".join(header)]
    for i in range(n):
        beta = data.draw(st.floats(0.2, 50.0), label="beta")
        flipped = int(beta < 1 and data.draw(st.booleans(), label="flipped"))
        cells = [f"G{i}", repr(beta), "0.1", "0.95", str(flipped)]
        cells += [repr(data.draw(st.floats(1e-3, 1e5), label=c)) for c in columns]
        rows.append(",".join(cells))
    (fuzz_dir / "g.csv").write_text("\n".join(rows) + "\n")
    meta = {"kind": "reducer", "sorted": False}
    if cubic:
        meta["ratings"] = {"rating_torque": "cubic_mean"}
    (fuzz_dir / "g.yaml").write_text(yaml.safe_dump(meta))
    case = {**BASE_CASE, "catalogs": {**BASE_CASE["catalogs"], "reducers": str(fuzz_dir / "g.csv")}}
    (fuzz_dir / "gc.yaml").write_text(yaml.safe_dump(case))
    loaded = expect_input_error_only(load_case, fuzz_dir / "gc.yaml")
    if loaded is None:
        return
    res = evaluate_pair(loaded.axis_problem(), "BM2", "G0")
    for key in ("M_rms_Nm", "M_peak_Nm", "beta", "inertia_ratio", "mass_kg"):
        assert math.isfinite(getattr(res, key)), key
    failed = {v.constraint for v in res.violations}
    if not math.isfinite(res.I_peak_A):  # beyond the vertex of Eq. 8: undefined, said so
        assert "torque_current" in failed and not res.feasible
    for key, margin in res.margins.items():  # NaN only where a limit is unknown: unchecked
        unknown = (
            (key.startswith("reducer_") and res.unchecked)
            or (key == "inertia_ratio" and res.inertia_ratio_max is None)
            # the fuzz motor gives no k_e, L; no drive is chosen with the pair: unchecked
            or CHECK_OF_MARGIN["margin_" + key] in ("voltage_torque", *DRIVE_CHECKS)
        )
        assert margin is None or unknown or not math.isnan(margin), key
    assert res.feasible == (not failed)
    if res.feasible:
        assert all(m is None or m >= 0 for m in res.margins.values())
        assert math.isfinite(res.energy.total_J)


# --- the API's arguments -----------------------------------------------------------------


ARGUMENTS = st.one_of(
    st.none(), st.booleans(), st.integers(-3, 3), st.floats(allow_nan=True), st.text(max_size=8),
    st.lists(st.text(max_size=3), max_size=2), st.sampled_from(["energy", "M2", "R6", "ax", ""]),
)  # fmt: skip


@pytest.fixture(scope="module")
def good_case():
    return load_case(BAD / "case_good.yaml")


@settings(FUZZ, max_examples=int(80 * SCALE))
@given(motor=ARGUMENTS, reducer=ARGUMENTS, axis=ARGUMENTS, objective=ARGUMENTS)
def test_api_bad_arguments_raise_input_errors(good_case, motor, reducer, axis, objective):
    """evaluate_pair, and solve_axis given a bad objective, take any Python value: an
    InputError naming it, or a result (issue 11: a raw TypeError or KeyError before). Only
    None means the case's own objective; a falsy one ("", 0, []) is refused like any other."""
    from mdsel.results import OBJECTIVES
    from mdsel.select.axis import solve_axis
    from mdsel.select.pair import evaluate_pair

    problem = expect_input_error_only(good_case.axis_problem, axis)
    if problem is not None:
        expect_input_error_only(evaluate_pair, problem, motor, reducer)
    assume(objective is not None and not (isinstance(objective, str) and objective in OBJECTIVES))
    with pytest.raises(InputError, match="is not one of"):
        solve_axis(good_case.axis_problem(), objective=objective)


# --- hostile names (issue 23) ---------------------------------------------------------------

# the character classes of issue 23's attacks: a path separator, NUL, 300 characters, a
# spreadsheet formula, matplotlib mathtext, a tab (and the other formula starts)
HOSTILE = ("/", "\x00", "x" * 300, "=cmd|' /C calc'!A0", "$\\bogus$", "\t", "+", "-", "@",
           "\r", '=HYPERLINK("http://x","y")', "-2+3+cmd", "@SUM(1+1)")  # fmt: skip
HOSTILE_NAMES = st.one_of(
    st.sampled_from(HOSTILE),
    st.builds(lambda a, b, c: a + b + c, st.text(max_size=4), st.sampled_from(HOSTILE),
              st.text(max_size=4)),
)  # fmt: skip


@settings(FUZZ, max_examples=int(25 * SCALE))
@given(motor=HOSTILE_NAMES, axis=HOSTILE_NAMES)
def test_fuzz_hostile_names_reach_the_csv_as_text(fuzz_dir, motor, axis):
    """A motor and an axis named from the attack classes: the catalog and the case either
    refuse the name (an InputError) or score it; its pairs CSV then holds no cell a
    spreadsheet would run as a formula (a negative number is a number, not text)."""
    import csv

    from mdsel.keys import FORMULA_START
    from mdsel.pairs.stage2 import evaluate_all
    from mdsel.report.csvout import write_csv

    rows = GOOD_MOTORS.read_text().splitlines()
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    for k, line in enumerate(rows):
        cells = line.split(",")
        if k == 2:
            cells[0] = motor
        w.writerow(cells)
    (fuzz_dir / "m.csv").write_text(buf.getvalue(), encoding="utf-8")
    (fuzz_dir / "m.yaml").write_text("kind: motor\nfamily: hostile\n")
    case = copy.deepcopy(BASE_CASE)
    case["catalogs"]["motors"] = str(fuzz_dir / "m.csv")
    case["axes"][0]["name"] = axis
    (fuzz_dir / "h.yaml").write_text(yaml.safe_dump(case, allow_unicode=True), encoding="utf-8")
    loaded = expect_input_error_only(load_case, fuzz_dir / "h.yaml")
    if loaded is None:
        return
    problem = loaded.axis_problem()
    frame = evaluate_all(problem.axis.profile, problem.candidates, problem.settings)
    write_csv(frame, fuzz_dir / "pairs.csv")
    with open(fuzz_dir / "pairs.csv", newline="", encoding="utf-8") as f:
        cells = [c for row in csv.reader(f) for c in row]
    for c in cells:
        if c.startswith(FORMULA_START):
            float(c)  # only a number may start so
    if motor.startswith(FORMULA_START) and motor.strip() == motor:
        assert "'" + motor in cells
