"""Stored completion laws (mdsel/catalog/laws.py reading laws.json): classes, ranges, the
stated errors and the typed records they give; the stall solve."""

import math

import numpy as np
import pytest

from mdsel.catalog import laws
from mdsel.catalog.completion import stall_from_pstar_law
from mdsel.catalog.estimate import Estimate
from mdsel.model.motor import current_from_torque, torque_from_current


def test_every_law_is_stored_with_its_evidence():
    for name in laws.names():
        f = laws.law(name)
        assert f.cooling == "any" and f.n == len(f.motors) >= 7, name
        assert sum(f.makers.values()) == f.n, name
        assert set(f.range) == set(f.regressors), name
        assert f.errors["lofo"] is not None and f.sigma_log > 0, name


def test_a_tag_never_quotes_less_than_the_cross_maker_error():
    """The stated error is at least the leave-one-maker-out and leave-one-frame-out error."""
    for f in laws._laws().values():
        for kind in ("lomo", "lofo"):
            e = f.errors[kind]
            if e is None:
                assert kind == "lomo" and len(f.makers) == 1, f.name
                assert "one maker" in f.stated["basis"]
                continue
            assert f.stated["median_pct"] >= e["median_pct"], (f.name, kind)
            assert f.stated["p90_pct"] >= e["p90_pct"], (f.name, kind)
        est = f.estimate()
        assert est.median_pct == f.stated["median_pct"]
        assert f"±{est.median_pct:.2g}"[:3] in est.render() or est.median_pct >= 10


def test_pstar_law_against_the_published_sh100_value():
    """Sec. 2.3 prints P* = 112.6 W for SH100/30 (M_0 = 10 N m, self-cooled): the law gives it
    within the 90th percentile of the error it states (a law that misses its own stated
    error on the paper's worked example fails here)."""
    f = laws.law("pstar_M0", "self")
    assert abs(float(f(10.0)) / 112.6 - 1) * 100 <= f.stated["p90_pct"]


def test_extrapolation_factor_by_hand():
    f = laws.law("pstar_M0")
    lo, hi = f.range["M_0_Nm"]
    b = f.beyond(np.array([lo, (lo + hi) / 2, hi, 4 * hi, lo / 2]))
    np.testing.assert_allclose(b, [1, 1, 1, 4, 2])
    tag = f.estimates(np.array([4 * hi]))[0].render()
    assert tag.startswith("estimated:pstar_M0(±") and "extrapolated 4x beyond the data" in tag


def test_class_fit_where_stored_else_pooled_with_a_note():
    classed = {(n, c) for n, c in laws._laws() if c != "any"}
    for name, cooling in classed:
        assert laws.law(name, cooling).cooling == cooling
        assert "fit" in laws.law(name, cooling).note(cooling)
    f = laws.law("kt2_sat", "forced")  # fitted on one class only: pooled, said so
    assert f.cooling == "any"
    if f.classes.get("forced", 0) == 0:
        assert f.note("forced") == "fitted on no forced-cooled (fan or liquid) motor"
    with pytest.raises(KeyError, match="pstar_M0"):
        laws.law("pstar_m0")


def test_estimate_renders_and_follows():
    e = Estimate("pstar_M0", "R by Eq. 16", ("M_0_Nm",), 29.0, 42.0, 0.0, 40.0, follows=True)
    assert e.render() == (
        "estimated:R by Eq. 16 via pstar_M0(±29 % median / 42 % p90 across makers; "
        "extrapolated 40x beyond the data; docs/validation.md)"
    )
    band = Estimate("phase_u3", note="k_m-mass law of ELAU SH forced", sigma_log=math.log(1.35))
    assert band.render() == "estimated:phase_u3(k_m-mass law of ELAU SH forced)"
    assert laws.law("kf1_J").estimates([1e-4], "P* by Eq. 16")[0].follows


def test_stall_solve_round_trip():
    """A motor built on a P*(M_0) law (R, I_0 chosen, k_f1 from Eq. 16) is solved back."""

    def law(M_0):
        return 80.0 * np.asarray(M_0) ** 0.3

    k1, k2, d_r = 1.2, -0.01, 1.5
    I_0 = 4.0
    M_0 = float(torque_from_current(I_0, k1, k2))
    R = float(law(M_0)) / (d_r * I_0**2)  # Eq. 17
    M_n = 0.8 * M_0
    I_n = float(current_from_torque(M_n, k1, k2))
    P_Fe = d_r * R * (I_0**2 - I_n**2)  # Eq. 16 at the rated point
    I, Rs = stall_from_pstar_law(np.array([M_n]), k1, k2, P_Fe, d_r, law)
    assert float(I[0]) == pytest.approx(I_0, rel=1e-9)
    assert float(Rs[0]) == pytest.approx(R, rel=1e-9)


def test_scaled_multiplies_one_law_inside_the_block_only():
    f = laws.law("pstar_M0")
    base = float(f(2.0))
    with laws.scaled({"pstar_M0": 1.5}):
        assert float(f(2.0)) == pytest.approx(1.5 * base, rel=1e-12)
    assert float(f(2.0)) == base
    with pytest.raises(KeyError, match="pstar_M0"):
        with laws.scaled({"pstar_m0": 2.0}):
            pass
