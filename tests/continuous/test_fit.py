"""Continuous catalog families (Sec. 3.1, 3.1.2, Table 2): mdsel.continuous.fit."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from mdsel.continuous.fit import (
    OutOfDomainError,
    export_continuous,
    fit_family,
    fit_motor_family,
    fit_reducer_family,
)
from mdsel.exceptions import CatalogError, InputError

RAD_S_PER_RPM = math.pi / 30

# Table 6 of the paper (ELAU SH self-cooled), in canonical SI columns.
ELAU = pd.DataFrame(
    {
        "index": [f"M{i}" for i in range(1, 18)],
        "M_n_Nm": [0.48, 0.72, 1.05, 1.3, 1.9, 2.3, 2.7, 4.6, 5.7, 7.9, 9.2, 12.3, 12.9,
                   16.1, 17.5, 38.1, 50.7],
        "omega_n_rad_s": np.array([8000, 8000, 8000, 6000, 6000, 6000, 5000, 4000, 4000, 3000,
                                   3000, 3000, 3000, 3000, 3000, 2000, 2000]) * RAD_S_PER_RPM,
        "J_m_kgm2": np.array([0.059, 0.096, 0.134, 0.25, 0.41, 0.58, 1.4, 2.31, 3.22, 4.22,
                              7.41, 12.68, 17.94, 23.7, 71.4, 129, 190]) * 1e-4,
        "k_t1": [0.787, 0.705, 0.797, 0.870, 0.777, 0.786, 1.007, 1.257, 1.245, 1.627, 1.442,
                 1.474, 1.584, 1.584, 1.815, 2.423, 2.822],
        "k_t2": np.array([-93.0, -38.5, -39.8, -45.0, -11.3, -7.2, -17.3, -10.9, -8.7, -1.1,
                          -6.9, -2.5, -1.7, -2.1, -6.3, -1.6, -2.91]) * 1e-3,
        "k_f1": np.array([0.3, 0.3, 0.8, 1.3, 1.2, 2.4, 5.2, 4.8, 8.0, 12.3, 14.6, 33.5, 50.5,
                          51.2, 57.8, 110.8, 130.2]) * 1e-3 / RAD_S_PER_RPM,
        "d_r": 1.5,
    },
    index=pd.Index(
        ["SH-05580005", "SH-05580009", "SH-05580013", "SH-07060010", "SH-07060020",
         "SH-07060030", "SH-10050030", "SH-10040060", "SH-10040080", "SH-10030100",
         "SH-14030120", "SH-14030200", "SH-14030270", "SH-14030330", "SH-20530360",
         "SH-20520650", "SH-20520900"], name="name"),
)  # fmt: skip

# Table 9 (B&R 8GP40, flipped ones included), SI.
GP40 = pd.DataFrame(
    {
        "beta": [0.1, 0.125, 1 / 7, 0.2, 0.25, 1 / 3, 3, 4, 5, 7, 8, 10],
        "J_r_kgm2": np.array([6.4, 4.16, 3.528, 1.95, 1.488, 1.215, 0.135, 0.093, 0.078,
                              0.072, 0.065, 0.064]) * 1e-4,
        "eta_r": 0.96,
        "stages": 1,
    },
    index=[f"R{i}" for i in range(1, 13)],
)  # fmt: skip


def test_interpolation_passes_through_catalog_points():
    fam = fit_motor_family(ELAU)
    alpha = ELAU["M_n_Nm"].to_numpy() / 50.7
    np.testing.assert_allclose(fam.x, alpha, rtol=1e-15)
    vals = fam(alpha)
    for col in ("J_m_kgm2", "k_t1", "k_t2", "k_f1", "omega_n_rad_s", "M_n_Nm"):
        np.testing.assert_allclose(vals[col], ELAU[col].to_numpy(), rtol=1e-12, err_msg=col)
    lin = fit_motor_family(ELAU, methods="linear")
    vals = lin(alpha)
    for col in ("J_m_kgm2", "k_t2"):
        np.testing.assert_allclose(vals[col], ELAU[col].to_numpy(), rtol=1e-12)
    # linear M_n is exactly α·M_ref between the points too
    z = np.linspace(alpha[0], 1, 77)
    np.testing.assert_allclose(fam(z)["M_n_Nm"], 50.7 * z, rtol=1e-12)


# Table 2 of the paper as printed: ξ_i -> fitting method; motor columns over α, the reducer's
# m_reducer, J_r and η_r over β (k_i, the inverter's, rides on the motor, Sec. 3.1). We read
# "cspline" as PCHIP, the shape-preserving cubic (docs and mdsel/continuous/fit.py: a C²
# spline overshoots between catalog points, e.g. k_t2 > 0).
TABLE_2_MOTOR = {
    "M_n_Nm": "linear", "J_m_kgm2": "cspline", "k_t1": "cspline", "k_f1": "cspline",
    "I_max_A": "cspline", "mass_kg": "linear", "R_ohm": "cspline", "M_max_Nm": "cspline",
    "k_t2": "cspline", "k_f2": "cspline", "omega_max_rad_s": "linear",
    "omega_n_rad_s": "linear", "k_i0": "linear", "k_i1": "linear", "k_i2": "linear",
}  # fmt: skip
TABLE_2_REDUCER = {"mass_kg": "linear", "J_r_kgm2": "linear", "eta_r": "linear"}


def chord_midpoint(x, y, k):
    """Linear interpolation halfway between catalog points k and k+1."""
    return (y[k] + y[k + 1]) / 2


def pchip_midpoint(x, y, k):
    """PCHIP halfway between interior points k and k+1, by hand: the cubic Hermite gives
    (y_k + y_k+1)/2 + h (d_k − d_k+1)/8, with Fritsch-Butland slopes d_j = 0 where the
    secants δ change sign, else (w1 + w2)/(w1/δ_j−1 + w2/δ_j), w1 = 2h_j + h_j−1,
    w2 = h_j + 2h_j−1."""

    def slope(j):
        h0, h1 = x[j] - x[j - 1], x[j + 1] - x[j]
        d0, d1 = (y[j] - y[j - 1]) / h0, (y[j + 1] - y[j]) / h1
        if d0 * d1 <= 0:
            return 0.0
        w1, w2 = 2 * h1 + h0, h1 + 2 * h0
        return (w1 + w2) / (w1 / d0 + w2 / d1)

    return (y[k] + y[k + 1]) / 2 + (x[k + 1] - x[k]) * (slope(k) - slope(k + 1)) / 8


def _table_2_motors():
    """Table 6 (ELAU) plus the Table 2 columns it lacks, made up as smooth laws of M_n that
    are not linear (so that a chord and a cubic differ between points)."""
    df = ELAU.copy()
    M = df["M_n_Nm"].to_numpy()
    df["R_ohm"] = 30.0 * M**-1.2
    df["M_max_Nm"] = 3.2 * M**1.05
    df["I_max_A"] = 6.0 * M**0.7
    df["k_f2"] = 1e-6 * M**1.5
    df["mass_kg"] = 1.1 * M**0.8
    df["omega_max_rad_s"] = 900.0 * M**-0.3
    df["k_i0"], df["k_i1"], df["k_i2"] = 5 * M**0.5, 0.5 * M**0.6, 0.05 * M**0.4
    return df


def test_defaults_follow_table_2_between_catalog_points():
    """Halfway between every two interior catalog points, each column Table 2 fits linearly
    lies on the chord and each cspline one on the PCHIP cubic worked by hand; for every
    column some of these midpoints tell the two apart (by more than 1e-4)."""
    df = _table_2_motors()
    fam = fit_motor_family(df)
    x = df["M_n_Nm"].to_numpy() / df["M_n_Nm"].max()  # α, Eq. 21
    ks = range(1, len(x) - 2)  # both ends of the interval interior points
    got = fam((x[1:-2] + x[2:-1]) / 2)
    for col, method in TABLE_2_MOTOR.items():
        y = df[col].to_numpy()
        chord = np.array([chord_midpoint(x, y, k) for k in ks])
        cubic = np.array([pchip_midpoint(x, y, k) for k in ks])
        if col != "M_n_Nm":  # M_n is α·M_ref: linear by definition
            assert np.max(np.abs(cubic / chord - 1)) > 1e-4, col
        expected = chord if method == "linear" else cubic
        np.testing.assert_allclose(got[col], expected, rtol=1e-12, err_msg=f"{col} {method}")
    assert "index" not in fam.columns  # label column, not fitted
    # "cspline" named in a case is the same fit
    alias = fit_motor_family(df, methods={"J_m_kgm2": "cspline"})
    assert alias(0.3)["J_m_kgm2"] == fam(0.3)["J_m_kgm2"]

    red = GP40.assign(
        mass_kg=0.4 + 0.3 * GP40["beta"] ** 0.5, eta_r=0.99 - 0.02 * GP40["beta"] ** 0.5
    )
    fam = fit_reducer_family(red)
    b = red["beta"].to_numpy()
    ks = range(1, len(b) - 2)
    got = fam((b[1:-2] + b[2:-1]) / 2)
    for col in TABLE_2_REDUCER:
        y = red[col].to_numpy()
        chord = np.array([chord_midpoint(b, y, k) for k in ks])
        cubic = np.array([pchip_midpoint(b, y, k) for k in ks])
        assert np.max(np.abs(cubic / chord - 1)) > 1e-4, col
        np.testing.assert_allclose(got[col], chord, rtol=1e-12, err_msg=col)


def test_pchip_keeps_the_sign_between_points():
    fam = fit_motor_family(ELAU)
    v = fam(fam.grid(5000))
    assert np.all(v["k_t2"] < 0) and np.all(v["J_m_kgm2"] > 0) and np.all(v["k_f1"] > 0)


def test_no_extrapolation():
    fam = fit_motor_family(ELAU)
    lo, hi = fam.domain
    assert lo == pytest.approx(0.48 / 50.7) and hi == 1.0
    fam(lo), fam(hi), fam([lo, hi])  # the ends are in
    for bad in (0.5 * lo, 1.0001, math.nan, [0.5, 2.0]):
        with pytest.raises(OutOfDomainError, match="outside the catalog range"):
            fam(bad)
    assert issubclass(OutOfDomainError, ValueError)
    assert issubclass(OutOfDomainError, InputError)
    # custom M_ref moves α, not the catalog range in N·m
    fam2 = fit_motor_family(ELAU, M_ref=10.0)
    assert fam2.domain == pytest.approx((0.048, 5.07))
    assert fam2.eval("J_m_kgm2", 0.79) == pytest.approx(4.22e-4)


def test_scalar_and_array_evaluation():
    fam = fit_motor_family(ELAU)
    s = fam(0.3)
    assert isinstance(s["J_m_kgm2"], float) and s["alpha"] == 0.3
    z = np.array([[0.1, 0.2], [0.3, 0.4]])
    a = fam(z)
    assert a["k_t1"].shape == (2, 2) and a["d_r"].shape == (2, 2)
    assert a["k_t1"][1, 0] == pytest.approx(s["k_t1"])
    assert set(fam(0.3, ["k_t1"])) == {"alpha", "k_t1"}
    with pytest.raises(KeyError, match="k_t1"):
        fam(0.3, ["k_t11"])


def test_power_law_recovers_known_coefficients():
    M_n = np.array([1.0, 2.5, 4.0, 9.0, 15.0, 30.0])
    alpha = M_n / 30.0
    df = pd.DataFrame(
        {"M_n_Nm": M_n, "J_m_kgm2": 3e-3 * alpha**1.7, "k_t2": -2e-3 * alpha**-0.8},
        index=[f"m{i}" for i in range(6)],
    )
    fam = fit_motor_family(df, methods="power")
    p = fam.curves["J_m_kgm2"].params
    assert p["c1"] == pytest.approx(3e-3, rel=1e-10) and p["c2"] == pytest.approx(1.7, rel=1e-10)
    p = fam.curves["k_t2"].params
    assert p["c1"] == pytest.approx(-2e-3, rel=1e-10) and p["c2"] == pytest.approx(-0.8, rel=1e-10)
    assert fam.curves["M_n_Nm"].params == pytest.approx({"c1": 30.0, "c2": 1.0})
    # an approximation does not go through the points, but is still bounded by the catalog
    with pytest.raises(OutOfDomainError):
        fam(1.5)
    df.loc["m3", "k_t2"] = 0.0
    with pytest.raises(CatalogError, match="one sign"):
        fit_motor_family(df, methods={"k_t2": "power"})


def test_reducer_family_and_constants():
    fam = fit_reducer_family(GP40)
    assert fam.index == "beta" and fam.domain == (0.1, 10.0)
    assert fam.methods == {"J_r_kgm2": "linear", "eta_r": "constant", "stages": "constant"}
    np.testing.assert_allclose(fam(GP40["beta"])["J_r_kgm2"], GP40["J_r_kgm2"], rtol=1e-12)
    v = fam(np.geomspace(0.1, 10, 50))
    assert np.all(v["eta_r"] == 0.96) and np.all(v["beta"] == np.geomspace(0.1, 10, 50))
    # unsorted input is sorted by the index
    fam2 = fit_reducer_family(GP40.iloc[::-1])
    assert fam2.names == tuple(GP40.index)
    assert fam2(2.0) == fam(2.0)


def _physics_data():
    """A family whose data a plain polynomial fit breaks physics on (steep R and k_t2 → 0)."""
    M_n = np.array([2.0, 3.5, 6, 9, 14, 20, 28, 40])
    k_t1 = np.array([0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0])
    k_t2 = np.array([-0.09, -0.04, -0.02, -0.008, -0.004, -0.002, -0.001, -0.0005])
    w_max = np.array([8000, 7000, 6000, 5000, 4500, 4000, 3500, 3000]) * RAD_S_PER_RPM
    P = np.array([30, 50, 80, 120, 180, 260, 380, 500.0])
    return pd.DataFrame(
        {
            "M_n_Nm": M_n,
            "R_ohm": [20, 8, 3, 1.2, 0.5, 0.25, 0.12, 0.08],
            "J_m_kgm2": [1e-5, 2e-5, 5e-5, 1.2e-4, 3e-4, 7e-4, 1.5e-3, 4e-3],
            "k_t1": k_t1,
            "k_t2": k_t2,
            "I_max_A": 0.9 * k_t1 / (2 * -k_t2),  # vertex of Eq. 6 just beyond I_max
            "omega_max_rad_s": w_max,
            "P_star_W": P,
            "k_f1": 0.9 * P / w_max,  # Eq. 19 numerator = 0.1 P* at ω_max
            "k_f2": 0.0,
        },
        index=[f"M{i}" for i in range(1, 9)],
    )


def _breaks(v) -> dict[str, bool]:
    w = v["omega_max_rad_s"]
    return {
        "R > 0": bool(np.all(v["R_ohm"] > 0)),
        "J > 0": bool(np.all(v["J_m_kgm2"] > 0)),
        "k_t2 <= 0": bool(np.all(v["k_t2"] <= 0)),
        "Eq. 19": bool(np.all(v["P_star_W"] - v["k_f1"] * w - v["k_f2"] * w**2 > 0)),
        "Eq. 23": bool(np.all(v["k_t1"] + 2 * v["k_t2"] * v["I_max_A"] >= 0)),
    }


def test_constrained_fit_keeps_physics_where_a_polynomial_does_not():
    df = _physics_data()
    alpha = df["M_n_Nm"].to_numpy() / 40
    z = np.geomspace(alpha[0], 1.0, 20001)
    poly = {c: np.polyval(np.polyfit(alpha, df[c], 2), z) for c in df.columns}
    assert not all(_breaks(poly).values())  # a plain quadratic breaks at least one
    assert not _breaks(poly)["R > 0"] and not _breaks(poly)["k_t2 <= 0"]

    fam = fit_motor_family(df, methods="constrained")
    assert all(_breaks(fam(z)).values()), _breaks(fam(z))
    assert fam.physics_violations(5000).empty
    # and it is still a fit of the data (relative error at the catalog points)
    at = fam(alpha)
    for col, tol in (("R_ohm", 0.3), ("J_m_kgm2", 0.15), ("k_t2", 0.3), ("k_f1", 0.15)):
        err = np.max(np.abs(at[col] / df[col].to_numpy() - 1))
        assert err < tol, (col, err)
    np.testing.assert_allclose(at["M_n_Nm"], df["M_n_Nm"], rtol=1e-12)  # log-linear: exact
    assert fam.curves["R_ohm"].params["form"] == "log-poly"
    assert fam.curves["k_t2"].params["form"] == "power×poly"


def test_strict_interpolation_can_break_eq19_between_points():
    # P* log-concave, ω_max log-convex, k_f1 ω_max = 0.97 P* at every catalog point
    M_n = np.array([2.0, 3.5, 6, 9, 14, 20, 28, 40])
    a = M_n / 40
    P = 500 * a**0.8 * np.exp(-0.1 * np.log(a) ** 2)
    w = 3000 * RAD_S_PER_RPM * a**-0.3 * np.exp(0.2 * np.log(a) ** 2)
    df = pd.DataFrame(
        {"M_n_Nm": M_n, "omega_max_rad_s": w, "P_star_W": P, "k_f1": 0.97 * P / w},
        index=[f"M{i}" for i in range(8)],
    )
    strict = fit_motor_family(df)  # Table 2: pchip P*, k_f1; linear ω_max
    bad = strict.physics_violations(2000)
    assert not bad.empty and bad["requirement"].str.startswith("Eq. 19").all()
    fam = fit_motor_family(df, methods={"P_star_W": "constrained", "k_f1": "constrained"})
    assert fam.physics_violations(5000).empty
    v = fam(fam.grid(20001))
    assert np.all(v["P_star_W"] - v["k_f1"] * v["omega_max_rad_s"] > 0)
    assert fam.methods["omega_max_rad_s"] == "linear"  # the partner keeps its own fit


def test_export_continuous():
    fam = fit_motor_family(ELAU, name="elau_sh_self")
    df = export_continuous(fam, n=50)
    assert len(df) == 50 and list(df.columns) == ["alpha", *fam.columns]
    assert df["alpha"].iloc[0] == fam.domain[0] and df["alpha"].iloc[-1] == 1.0
    assert df.index[0].startswith("elau_sh_self@alpha=") and df.index.name == "name"
    assert df.attrs["methods"]["J_m_kgm2"] == "pchip" and df.attrs["M_ref"] == 50.7
    assert np.all(np.diff(df["M_n_Nm"]) > 0)
    lin = export_continuous(fam, n=11, spacing="linear")
    np.testing.assert_allclose(np.diff(lin["alpha"]), (1 - fam.domain[0]) / 10)
    with pytest.raises(InputError):
        export_continuous(fam, n=1)


def test_bad_input():
    with pytest.raises(InputError, match="did you mean 'pchip'"):
        fit_motor_family(ELAU, methods={"J_m_kgm2": "pchp"})
    with pytest.raises(InputError, match="did you mean 'J_m_kgm2'"):
        fit_motor_family(ELAU, methods={"J_m_kgm": "power"})
    dup = ELAU.copy()
    dup.iloc[1, dup.columns.get_loc("M_n_Nm")] = 0.48
    with pytest.raises(CatalogError, match="same alpha"):
        fit_motor_family(dup)
    merged = fit_motor_family(dup, duplicates="mean")
    assert len(merged.x) == 16
    assert merged.eval("J_m_kgm2", merged.domain[0]) == pytest.approx(0.5 * (0.059 + 0.096) * 1e-4)
    gap = ELAU.copy()
    gap.iloc[3, gap.columns.get_loc("k_f1")] = np.nan
    with pytest.raises(CatalogError, match="SH-07060010"):
        fit_motor_family(gap)
    assert "k_f1" not in fit_motor_family(gap, columns=["M_n_Nm", "J_m_kgm2"]).columns
    part = fit_motor_family(gap, incomplete="skip")
    assert "k_f1" not in part.columns and part.skipped["k_f1"] == "missing for 1 of 17 components"
    with pytest.raises(CatalogError, match="M_n_Nm"):
        fit_motor_family(ELAU.drop(columns="M_n_Nm"))
    with pytest.raises(CatalogError, match="beta"):
        fit_reducer_family(ELAU)
    with pytest.raises(InputError):
        fit_family(ELAU, "inverter")


def test_the_stacked_pchip_gives_each_columns_own_values():
    """One PCHIP over all interpolated columns (one call) equals each column's own PCHIP."""
    from pathlib import Path

    from mdsel.case import load_case
    from mdsel.continuous.problem import build_problem

    case = load_case(Path(__file__).resolve().parents[2] / "cases" / "winch_phase_3000.yaml")
    fam = build_problem(
        case.candidates, case.motor_families[0].family, None, [case.axes[0].profile],
        case.settings,
    ).motors  # fmt: skip
    assert fam._stacked is not None and len(fam._stacked[0]) >= 4
    z = fam.grid(301)
    out = fam(z)
    for c in fam._stacked[0]:
        np.testing.assert_array_equal(out[c], fam.curves[c](z))
        assert fam(float(z[7]))[c] == fam.curves[c](z[7])
