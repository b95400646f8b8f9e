"""Least squares under linear inequalities (mdsel/continuous/lsq.py): hand values, KKT."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import nnls

from mdsel.continuous.lsq import Affine, lsq_inequality
from mdsel.exceptions import SolverError


def test_projection_onto_a_half_plane_by_hand():
    # min (x1 - 1)^2 + (x2 - 2)^2 s.t. x1 + x2 <= 1: the foot of the perpendicular, (0, 1)
    x = lsq_inequality(np.eye(2), [1.0, 2.0], [[-1.0, -1.0]], [-1.0])
    np.testing.assert_allclose(x, [0.0, 1.0], atol=1e-14)


def test_inactive_constraints_give_the_plain_least_squares():
    E = np.array([[1.0, 0.0], [1.0, 1.0], [1.0, 2.0]])
    x = lsq_inequality(E, [1.0, 2.0, 4.0], [[1.0, 0.0]], [-10.0])
    np.testing.assert_allclose(x, [5.0 / 6.0, 1.5], rtol=1e-14)  # the normal equations


def test_bounds_by_hand_and_a_scaled_objective():
    # min 4 (x1 + 1)^2 + (x2 - 3)^2 s.t. x >= 0: (0, 3)
    x = lsq_inequality(np.diag([2.0, 1.0]), [-2.0, 3.0], np.eye(2), [0.0, 0.0])
    np.testing.assert_allclose(x, [0.0, 3.0], atol=1e-14)


def test_no_feasible_point_is_an_error():
    with pytest.raises(SolverError, match="admit no point"):
        lsq_inequality(np.eye(1), [0.0], [[1.0], [-1.0]], [1.0, 0.0])


@pytest.mark.parametrize("seed", range(8))
def test_random_problems_meet_the_kkt_conditions(seed):
    rng = np.random.default_rng(seed)
    n, m = 6, 40
    E = rng.normal(size=(15, n))
    f = rng.normal(size=15) * 3
    G = rng.normal(size=(m, n))
    h = rng.normal(size=m) - 1.0  # x = 0 has slack 1 on average: feasible
    h = np.minimum(h, -1e-3)
    x = lsq_inequality(E, f, G, h)
    slack = G @ x - h
    assert slack.min() >= -1e-10
    active = slack < 1e-9
    assert active.any()  # the random targets are far outside
    # stationarity: E^T (E x - f) = G_a^T lam with lam >= 0 (nnls finds the best lam >= 0)
    grad = E.T @ (E @ x - f)
    _lam, resid = nnls(G[active].T, grad)
    assert resid <= 1e-9 * max(1.0, np.linalg.norm(grad))


def test_affine_arithmetic_matches_numbers():
    x = np.array([2.0, -1.0])
    a = Affine.linear([[1.0], [3.0]], 0, 2)  # x0 on two rows
    b = Affine.linear([[2.0], [1.0]], 1, 2)  # x1 weighted
    w = np.array([0.5, 4.0])
    e = (1.0 - a) / 2.0 + w * b - 3.0 * (a - w)
    expect = (1.0 - np.array([2.0, 6.0])) / 2.0 + w * np.array([-2.0, -1.0])
    expect = expect - 3.0 * (np.array([2.0, 6.0]) - w)
    np.testing.assert_allclose(e.value(x), expect, rtol=1e-15)
    with pytest.raises(TypeError, match="not affine"):
        _ = a * b


@pytest.mark.parametrize("seed", range(3))
def test_no_worse_than_an_interior_point_solver(seed):
    cp = pytest.importorskip("cvxpy")
    rng = np.random.default_rng(10 + seed)
    E = rng.normal(size=(30, 5))
    f = rng.normal(size=30) * 4
    G = rng.normal(size=(200, 5))
    h = np.minimum(rng.normal(size=200) - 1.0, -1e-3)
    x = lsq_inequality(E, f, G, h)
    v = cp.Variable(5)
    cp.Problem(cp.Minimize(cp.sum_squares(E @ v - f)), [G @ v >= h]).solve(solver=cp.CLARABEL)
    mine, theirs = np.sum((E @ x - f) ** 2), np.sum((E @ v.value - f) ** 2)
    assert (G @ x - h).min() >= -1e-10
    assert mine <= theirs * (1 + 1e-9)
    np.testing.assert_allclose(x, v.value, rtol=1e-5, atol=1e-6)
