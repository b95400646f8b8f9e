"""PMSM model (mdsel/model/motor.py): Eq. 6-11 and 16-20."""

import numpy as np
import pytest

from mdsel.model.motor import (
    VERTEX_RTOL,
    copper_loss,
    current_from_torque,
    fit_iron_loss,
    fit_torque_current,
    iron_loss,
    limit_current,
    limit_radicand,
    limit_torque,
    p_star,
    torque_from_current,
    torque_vertex,
)
from mdsel.units import RAD_S_PER_RPM

# ELAU SH100/30: Table 6 law, Sec. 2.3 points and resistance
K_T1, K_T2 = 1.627, -1.1e-3
R, D_R = 1.81, 1.5
M_0, M_N, M_2 = 10.0, 7.9, 9.0
W_N, W_2 = 3000 * RAD_S_PER_RPM, 2000 * RAD_S_PER_RPM


def eq8_as_printed(M, k_t1, k_t2):
    """Eq. 8 exactly as printed: −k_t1/(2 k_t2) + √(k_t1² + 4 k_t2 |M|)/(2 k_t2)."""
    a = np.abs(M)
    return -k_t1 / (2 * k_t2) + np.sqrt(k_t1**2 + 4 * k_t2 * a) / (2 * k_t2)


# --- Eq. 6-8 ---------------------------------------------------------------------------------


def test_eq6_eq8_round_trip():
    I = np.linspace(0.0, 0.99 * K_T1 / (-2 * K_T2), 201)  # rising branch, up to the vertex
    M = torque_from_current(I, K_T1, K_T2)
    assert current_from_torque(M, K_T1, K_T2) == pytest.approx(I, rel=1e-10, abs=1e-12)
    assert current_from_torque(-M, K_T1, K_T2) == pytest.approx(I, rel=1e-10, abs=1e-12)  # |M|


def test_rationalised_eq8_equals_the_printed_form():
    M = np.linspace(-600.0, 600.0, 121)  # |M| up to 0.99 of the vertex (601.6 N m)
    assert current_from_torque(M, K_T1, K_T2) == pytest.approx(
        eq8_as_printed(M, K_T1, K_T2), rel=1e-9, abs=1e-12
    )


def test_eq8_linear_law_and_tiny_k_t2():
    M = np.array([0.0, 1.0, 50.0])
    assert current_from_torque(M, 2.0, 0.0) == pytest.approx(M / 2.0)  # k_t2 = 0: |M|/k_t1
    # the printed form loses digits as k_t2 -> 0; the rationalised one tends to |M|/k_t1
    assert current_from_torque(M, 2.0, -1e-13) == pytest.approx(M / 2.0, rel=1e-9)


def test_vertex_and_nan_beyond_it():
    vertex = torque_vertex(K_T1, K_T2)
    assert vertex == pytest.approx(601.6202, rel=1e-6)  # k_t1²/(4|k_t2|) = 2.647129/0.0044
    assert float(torque_from_current(K_T1 / (-2 * K_T2), K_T1, K_T2)) == pytest.approx(vertex)
    assert float(current_from_torque(vertex, K_T1, K_T2)) == pytest.approx(K_T1 / (-2 * K_T2))
    beyond = current_from_torque(np.array([1.001 * vertex, -2 * vertex]), K_T1, K_T2)
    assert np.isnan(beyond).all()  # no current gives that torque
    assert torque_vertex(1.0, 0.0) == np.inf


def test_eq7_least_squares_recovers_coefficients():
    rng = np.random.default_rng(7)
    k1 = rng.uniform(0.5, 3.0, 50)
    k2 = -rng.uniform(0.0, 0.02, 50)
    I = np.sort(rng.uniform(0.5, 10.0, (50, 3)), axis=1)  # (I_n, I_0, I_max)-like points
    M = torque_from_current(I, k1[:, None], k2[:, None])
    f1, f2 = fit_torque_current(I, M)
    assert f1 == pytest.approx(k1, rel=1e-9)
    assert f2 == pytest.approx(k2, rel=1e-6, abs=1e-12)


def test_eq7_least_squares_is_the_overdetermined_optimum():
    I = np.array([4.87, 6.17, 14.7])
    M = np.array([7.9, 10.0, 23.0])  # not on one parabola through the origin
    k1, k2 = fit_torque_current(I, M)
    A = np.stack([I, I**2], -1)
    expected, *_ = np.linalg.lstsq(A, M, rcond=None)
    assert [float(k1), float(k2)] == pytest.approx(list(expected), rel=1e-10)


def test_eq7_ignores_missing_points_and_falls_back_to_the_ratio():
    k1, k2 = fit_torque_current([2.0, np.nan, 6.0], [3.0, np.nan, 8.0])
    assert float(k1) * 2 + float(k2) * 4 == pytest.approx(3.0)  # exact through two points
    k1, k2 = fit_torque_current([2.0, np.nan, np.nan], [3.0, np.nan, np.nan])
    assert (float(k1), float(k2)) == (1.5, 0.0)  # one point: linear law


# --- Eq. 9-11 --------------------------------------------------------------------------------


def test_loss_terms():
    assert copper_loss(np.array([-2.0, 2.0]), R, D_R) == pytest.approx([1.5 * R * 4] * 2)
    assert iron_loss(np.array([-100.0, 100.0]), 0.1, 1e-4) == pytest.approx([11.0, 11.0])


# --- Eq. 16-20 on SH100/30 (Sec. 2.3) -------------------------------------------------------


@pytest.fixture(scope="module")
def sh100():
    I_0, I_n, I_2 = (float(current_from_torque(M, K_T1, K_T2)) for M in (M_0, M_N, M_2))
    P = float(p_star(R, I_0, D_R))  # Eq. 17
    k_f1, k_f2 = (float(x) for x in fit_iron_loss(P, R, D_R, [I_n, I_2], [W_N, W_2]))  # Eq. 18
    return dict(I_0=I_0, I_n=I_n, I_2=I_2, P=P, k_f1=k_f1, k_f2=k_f2)


def test_eq17_p_star(sh100):
    # by hand: Eq. 8 at M_0 = 10 N m, I_0 = (1.627 − √(1.627² − 4·1.1e-3·10))/(2·1.1e-3)
    # = 0.013578/0.0022 = 6.1720 A; Eq. 17, P* = 1.5·1.81·6.1720² = 103.43 W
    assert sh100["I_0"] == pytest.approx(6.1720, abs=5e-4)
    assert sh100["P"] == pytest.approx(103.43, abs=0.01)  # paper: 112.6 W (test_completion)


def test_eq18_solves_eq16_at_both_points(sh100):
    s = sh100
    for I, w in ((s["I_n"], W_N), (s["I_2"], W_2)):
        assert D_R * R * I**2 + iron_loss(w, s["k_f1"], s["k_f2"]) == pytest.approx(s["P"])
    assert s["k_f1"] * RAD_S_PER_RPM == pytest.approx(3.588e-3, rel=2e-3)  # paper: 4.3e-3 W/rpm
    # paper: 3.44e-6 W/rpm²
    assert s["k_f2"] * RAD_S_PER_RPM**2 == pytest.approx(3.137e-6, rel=2e-3)


def test_eq18_footnote5_linear(sh100):
    s = sh100
    k1, k2 = fit_iron_loss(s["P"], R, D_R, [s["I_n"]], [W_N])
    assert float(k2) == 0.0
    assert float(k1) == pytest.approx(D_R * R * (s["I_0"] ** 2 - s["I_n"] ** 2) / W_N)  # fn. 5
    k1q, k2q = fit_iron_loss(s["P"], R, D_R, [s["I_n"], s["I_2"]], [W_N, W_2], quadratic=False)
    assert float(k2q) == 0.0 and float(k1q) > 0


def test_eq19_eq20_limit_curve_through_the_three_points(sh100):
    s = sh100
    args = (s["P"], R, D_R, s["k_f1"], s["k_f2"])
    w = np.array([0.0, W_2, W_N])
    assert limit_current(w, *args) == pytest.approx([s["I_0"], s["I_2"], s["I_n"]], rel=1e-9)
    assert limit_torque(w, *args, K_T1, K_T2) == pytest.approx([M_0, M_2, M_N], rel=1e-9)
    # monotonically falling with speed
    curve = limit_torque(np.linspace(0, W_N, 50), *args, K_T1, K_T2)
    assert np.all(np.diff(curve) < 0)


def test_limit_torque_zero_where_radicand_negative(sh100):
    """With the Sec. 2.3 quadratic iron loss, iron losses alone reach P* near 5200 rpm:
    beyond, Eq. 19's radicand is negative and no continuous torque remains (M_lim = 0)."""
    s = sh100
    args = (s["P"], R, D_R, s["k_f1"], s["k_f2"])
    w = np.array([5000.0, 6000.0, 8000.0]) * RAD_S_PER_RPM  # n_max = 6000 rpm
    rad = limit_radicand(w, *args)
    assert rad[0] > 0 and (rad[1:] < 0).all()
    assert (limit_current(w[1:], *args) == 0).all()
    assert (limit_torque(w[1:], *args, K_T1, K_T2) == 0).all()
    assert limit_torque(w[:1], *args, K_T1, K_T2)[0] > 0


def test_limit_torque_capped_at_the_vertex():
    # a huge P*: I_lim beyond the vertex current; M_lim stops at the vertex torque
    M = limit_torque(0.0, 1e6, 1.0, 1.5, 0.0, 0.0, K_T1, K_T2)
    assert float(M) == pytest.approx(torque_vertex(K_T1, K_T2))


def test_model_broadcasts_over_rows_and_samples():
    k1 = np.array([[1.0], [2.0]])  # two catalog rows
    k2 = np.array([[-0.01], [0.0]])
    M = np.array([0.0, 5.0, 10.0])  # three samples
    I = current_from_torque(M, k1, k2)
    assert I.shape == (2, 3)
    assert torque_from_current(I, k1, k2) == pytest.approx(np.broadcast_to(M, (2, 3)))


def test_convex_fit_refits_the_straight_line():
    """Issue 11: a convex Eq. 7 fit (k_t2 > 0) becomes the straight line refitted over the
    same points, k_t1 = Σ I M / Σ I², the least squares under k_t2 ≤ 0. Constructed case:
    (I_n, M_n) = (1 A, 1 N m), (I_max, M_max) = (3 A, 225/64 N m). By hand: the exact
    parabola is k_t1 = 0.9140625, k_t2 = +0.0859375; its k_t1 with k_t2 clipped to 0 gives
    3·0.9140625 = 2.7421875 N m at I_max, 22 % under M_max; the line is
    k_t1 = (1·1 + 3·3.515625)/(1 + 9) = 1.1546875 N m/A, 3.4640625 N m at I_max (−1.5 %)."""
    from scipy.optimize import lsq_linear

    I, M = np.array([1.0, 3.0]), np.array([1.0, 225 / 64])
    q1, q2 = fit_torque_current(I, M, concave=False)
    assert (float(q1), float(q2)) == pytest.approx((0.9140625, 0.0859375), rel=1e-12)
    assert 3 * float(q1) / M[1] == pytest.approx(0.78, rel=1e-12)  # the old clip: 22 % low
    k1, k2 = fit_torque_current(I, M)
    assert float(k2) == 0.0 and float(k1) == pytest.approx(1.1546875, rel=1e-12)
    assert float(torque_from_current(3.0, k1, k2)) == pytest.approx(3.4640625, rel=1e-12)
    # the constrained least squares, solved independently (bounded LSQ, k_t2 ≤ 0)
    A = np.stack([I, I**2], -1)
    ref = lsq_linear(A, M, bounds=([-np.inf, -np.inf], [np.inf, 0.0]), method="bvls").x
    assert [float(k1), float(k2)] == pytest.approx(list(ref), rel=1e-9, abs=1e-12)
    # concave fits are left alone
    c1, c2 = fit_torque_current(I, I - 0.01 * I**2)
    assert float(c1) == pytest.approx(1.0, rel=1e-12)
    assert float(c2) == pytest.approx(-0.01, rel=1e-10)


def test_current_at_the_vertex_is_the_vertex_current():
    """Issue 11: at exactly the vertex torque −k_t1²/(4 k_t2) the radicand of Eq. 8 rounds
    to −1.1e-16 for these coefficients; the current is the vertex current −k_t1/(2 k_t2)
    = 1.22977662 A, not NaN. Beyond the vertex it stays NaN."""
    k1, k2 = 0.8197988614472861, -0.3333121011991793
    vertex = -(k1**2) / (4 * k2)
    assert k1**2 + 4 * k2 * vertex < 0  # the rounding this test is about
    I = current_from_torque(np.array([vertex, float(torque_vertex(k1, k2))]), k1, k2)
    assert I == pytest.approx([1.2297766245, 1.2297766245], rel=1e-8)
    assert np.isnan(current_from_torque(vertex * (1 + 1e-6), k1, k2))


def _eq8_reference(M, k_t1, k_t2):
    """Eq. 8 as written before the in-place form (issue 22): the bits to keep."""
    a = np.abs(np.asarray(M, dtype=float))
    radicand = k_t1**2 + 4 * k_t2 * a
    at_vertex = (radicand < 0) & (radicand >= -VERTEX_RTOL * k_t1**2)
    with np.errstate(invalid="ignore"):
        root = np.sqrt(np.where(at_vertex, 0.0, np.where(radicand >= 0, radicand, np.nan)))
    return 2 * a / (k_t1 + root)


def test_eq8_in_place_gives_the_same_bits_on_every_branch():
    rng = np.random.default_rng(3)
    k1 = rng.uniform(0.5, 2.0, (40, 1))
    k2 = -rng.uniform(0.0, 1e-2, (40, 1))
    k2[:5] = 0.0  # linear law
    k1[7], k2[8] = np.nan, np.nan  # unknown laws
    vertex = -(k1**2) / (4 * np.where(k2 < 0, k2, -1.0))
    M = rng.normal(scale=60.0, size=(40, 300))  # many points beyond the vertex
    M[:, 0] = vertex[:, 0] * (1 + 1e-15)  # at the vertex within rounding
    M[:, 1] = -vertex[:, 0]
    M[:, 2] = 0.0
    for args in ((M, k1, k2), (M[0], 1.3, -2e-3), (5.0, 1.3, -2e-3), (M[:3], k1[:3], 0.0)):
        got, want = current_from_torque(*args), _eq8_reference(*args)
        assert np.shape(got) == np.shape(want)
        np.testing.assert_array_equal(got, want)
        g, w = np.asarray(got), np.asarray(want)
        fin = np.isfinite(w)
        assert np.array_equal(g[fin].view(np.int64), w[fin].view(np.int64))
    assert np.isnan(current_from_torque(M, k1, k2)).any()  # the beyond-vertex branch ran
    assert np.isscalar(current_from_torque(5.0, 1.3, -2e-3))
