"""Multistart SLSQP (Sec. 3.2.2): mdsel.continuous.multistart."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import OptimizeResult, minimize

from mdsel.continuous.multistart import _REENTRANT_SLSQP, MultistartResult, multistart
from mdsel.exceptions import InputError


def two_wells(x):
    """Two local minima, at x0 ≈ −1 (lower) and x0 ≈ +0.96."""
    return (x[0] ** 2 - 1) ** 2 + 0.3 * x[0] + x[1] ** 2


def cut(x):
    """x0 ≥ −0.8 − 0.2 x1²: cuts the lower well; the global optimum is (−0.8, 0) on it."""
    return np.array([x[0] + 0.8 + 0.2 * x[1] ** 2])


BOX = [(-2.0, 2.0), (-2.0, 2.0)]
F_STAR = (0.64 - 1) ** 2 - 0.24  # two_wells(-0.8, 0)


def test_global_minimum_on_a_constraint_boundary():
    res = multistart(two_wells, BOX, [cut], n_starts=16, seed=0)
    assert isinstance(res, MultistartResult) and isinstance(res, OptimizeResult)
    assert res.success and res.status == 0
    np.testing.assert_allclose(res.x, [-0.8, 0.0], atol=1e-6)
    assert res.fun == pytest.approx(F_STAR, abs=1e-10)
    assert res.maxcv <= 1e-8 and cut(res.x)[0] == pytest.approx(0, abs=1e-8)
    # both local minima were found, best first
    assert len(res.minima) == 2
    assert res.minima[0].fun == pytest.approx(F_STAR, abs=1e-10)
    assert res.minima[1].x[0] == pytest.approx(0.9601, abs=1e-3)
    assert res.minima[1].fun > res.fun + 0.3
    # a single local run started in that well stays there
    local = minimize(two_wells, [1.0, 0.0], method="SLSQP", bounds=BOX,
                     constraints=[{"type": "ineq", "fun": cut}])  # fmt: skip
    assert local.x[0] == pytest.approx(0.9601, abs=1e-3)


def test_every_start_is_kept_and_the_basin_filter_skips_some():
    # seed 1: a draw whose starts fall twice in a found basin (seed 0's happen not to)
    res = multistart(two_wells, BOX, [cut], n_starts=16, seed=1)
    assert len(res.starts) == 17  # box centre + 16 Sobol points
    assert [s.index for s in res.starts] == list(range(17))
    np.testing.assert_array_equal(res.starts[0].x0, [0.0, 0.0])  # the centre
    for s in res.starts:
        assert {"x0", "x", "fun", "status", "message", "success", "nit"} <= set(s)
        assert np.all(s.x0 >= -2) and np.all(s.x0 <= 2)
        if s.skipped:
            assert s.status == -2 and "basin" in s.message and not s.success
        else:
            assert s.x is not None and s.feasible == (s.maxcv <= 1e-6)
    assert res.n_skipped == sum(s.skipped for s in res.starts) > 0
    runs = [s for s in res.starts if not s.skipped]
    for k, m in enumerate(res.minima):
        assert all(res.starts[i].minimum == k for i in m.starts)
    assert sum(len(m.starts) for m in res.minima) == sum(s.feasible for s in runs)
    # without the filter every start runs
    res0 = multistart(two_wells, BOX, [cut], n_starts=16, seed=1, basin_factor=0)
    assert res0.n_skipped == 0 and res0.fun == pytest.approx(res.fun, abs=1e-12)


def test_deterministic_for_a_seed():
    a = multistart(two_wells, BOX, [cut], n_starts=12, seed=3)
    b = multistart(two_wells, BOX, [cut], n_starts=12, seed=3)
    c = multistart(two_wells, BOX, [cut], n_starts=12, seed=4)
    assert a.fun == b.fun and np.array_equal(a.x, b.x)
    for sa, sb in zip(a.starts, b.starts, strict=True):
        np.testing.assert_array_equal(sa.x0, sb.x0)
        assert sa.skipped == sb.skipped and sa.status == sb.status
        if not sa.skipped:
            np.testing.assert_array_equal(sa.x, sb.x)
    assert not np.array_equal(a.starts[1].x0, c.starts[1].x0)
    lhs = multistart(two_wells, BOX, [cut], n_starts=12, seed=3, sampler="lhs")
    assert lhs.success and lhs.fun == pytest.approx(F_STAR, abs=1e-9)


def test_infeasible_problem_is_not_reported_as_optimal():
    cons = [lambda x: np.array([x[0] - 1.0]), lambda x: np.array([-x[0] - 1.5])]
    res = multistart(two_wells, BOX, cons, n_starts=8)
    assert not res.success and res.status == 2
    assert "no feasible point" in res.message and res.maxcv > 1.0
    assert not any(s.success for s in res.starts) and res.minima == []


def test_unconverged_is_flagged_and_polish_fixes_it():
    def rosen(x):
        return 100 * (x[1] - x[0] ** 2) ** 2 + (1 - x[0]) ** 2

    raw = multistart(rosen, BOX, n_starts=4, maxiter=2, polish=False)
    assert not raw.success and raw.status == 1 and "did not converge" in raw.message
    assert all(s.status == 9 for s in raw.starts if not s.skipped)  # iteration limit
    res = multistart(rosen, BOX, n_starts=4, maxiter=2, polish=True)
    assert res.success and res.polished and res.polish is not None
    np.testing.assert_allclose(res.x, [1.0, 1.0], atol=1e-4)


def test_non_finite_values_do_not_crash():
    def f(x):  # undefined (NaN) left of 0, log(0) = -inf at 0
        return (x[0] - 0.5) ** 2 + 0 * np.log(x[0]) if x[0] > 0 else math.nan

    def g(x):  # NaN constraint for x1 < -0.5 (infeasible there), else x1 ≥ -0.25
        return np.array([np.sqrt(x[1] + 0.5) - 0.5])

    res = multistart(f, [(-1.0, 1.0), (-1.0, 1.0)], [g], n_starts=8)
    assert res.success
    assert res.x[0] == pytest.approx(0.5, abs=1e-5) and res.x[1] >= -0.25 - 1e-7
    bad = multistart(lambda x: math.inf, [(0.0, 1.0)], n_starts=4)
    assert not bad.success and bad.status == 2

    def boom(x):
        return 1.0 / 0.0

    assert multistart(boom, [(0.0, 1.0)], n_starts=2).status == 2


def test_fixed_variables_and_log_scale():
    def f(x):
        return (x[0] - 3.0) ** 2 + (np.log(x[1]) - np.log(0.2)) ** 2

    box = [(-5.0, 5.0), (0.01, 10.0)]
    free = multistart(f, box, n_starts=8, log_scale="auto")
    np.testing.assert_allclose(free.x, [3.0, 0.2], rtol=1e-6)
    one = multistart(f, box, n_starts=4, fixed={1: 1.0})
    assert one.success and one.x[1] == 1.0 and one.x[0] == pytest.approx(3.0, abs=1e-7)
    assert list(one.free) == [0] and all(s.x0[1] == 1.0 for s in one.starts)
    same = multistart(f, [(-5.0, 5.0), (1.0, 1.0)], n_starts=4)
    np.testing.assert_allclose(same.x, one.x, rtol=1e-12)
    user = multistart(f, box, x0=[2.0, 0.5], n_starts=0, centre=False, log_scale=[False, True])
    assert len(user.starts) == 1 and list(user.starts[0].x0) == [2.0, 0.5] and user.success
    none = multistart(f, box, fixed=[3.0, 0.2])
    assert none.success and none.fun == 0.0 and none.starts == []
    with pytest.raises(InputError, match="outside"):
        multistart(f, box, fixed={1: 20.0})
    with pytest.raises(InputError, match="lo > 0"):
        multistart(f, [(-5.0, 5.0), (0.0, 10.0)], log_scale=True)
    with pytest.raises(InputError, match="lo"):
        multistart(f, [(5.0, -5.0), (0.1, 10.0)])


def test_scipy_style_and_equality_constraints():
    cons = [{"type": "eq", "fun": lambda x, c: x[0] + x[1] - c, "args": (1.0,)}]
    res = multistart(lambda x: x[0] ** 2 + 2 * x[1] ** 2, BOX, cons, n_starts=4)
    assert res.success
    np.testing.assert_allclose(res.x, [2 / 3, 1 / 3], atol=1e-6)
    with pytest.raises(InputError, match="constraint"):
        multistart(two_wells, BOX, ["x >= 0"])


def test_optimal_ratio_of_a_purely_inertial_load():
    """M(β) = (β J_m + J_L/β) ω̇_l through an ideal reducer: β* = √(J_L/J_m) (1-D mode)."""
    J_m, J_L = 1.2e-3, 0.6
    t_r, t_c, h = 0.2, 0.5, 2.0  # cycloidal rise of h rad in t_r, return, dwell
    t = np.linspace(0.0, t_c, 5001)
    tau = np.clip(t / t_r, 0, 1)
    tau2 = np.clip((t - t_r) / t_r, 0, 1)
    rise = np.sin(2 * np.pi * tau) * (t <= t_r)
    back = np.sin(2 * np.pi * tau2) * ((t > t_r) & (t <= 2 * t_r))
    acc = h * 2 * np.pi / t_r**2 * (rise - back)

    def m_rms(x):
        _alpha, beta = x  # α fixed: the motor does not change
        M = (beta * J_m + J_L / beta) * acc
        return math.sqrt(np.trapezoid(M**2, t) / t_c)

    beta_star = math.sqrt(J_L / J_m)
    res = multistart(m_rms, [(0.5, 0.5), (1.0, 100.0)], n_starts=6, log_scale=True)
    assert res.success and res.x[0] == 0.5
    assert res.x[1] == pytest.approx(beta_star, rel=1e-3)
    rms_acc = math.sqrt(np.trapezoid(acc**2, t) / t_c)
    assert res.fun == pytest.approx(2 * math.sqrt(J_L * J_m) * rms_acc, rel=1e-9)
    # the same with the `fixed` argument and linear scaling
    res2 = multistart(m_rms, [(0.1, 1.0), (1.0, 100.0)], fixed={0: 0.5}, n_starts=6)
    assert res2.success and res2.x[1] == pytest.approx(beta_star, rel=1e-3)


def _batched(counter):
    def batch(X):
        counter.append(len(X))
        f = np.array([two_wells(x) for x in X])
        g = np.array([cut(x) for x in X])
        return f, g

    return batch


@pytest.mark.skipif(not _REENTRANT_SLSQP, reason="SLSQP runs sequentially before scipy 1.16")
@pytest.mark.parametrize(("seed", "basin"), [(0, 0.5), (1, 0.5), (1, 0.0)])
def test_runs_in_lockstep_give_the_sequential_records_with_fewer_calls(seed, basin):
    seq_calls, lock_calls = [], []
    kw = dict(n_starts=8, seed=seed, basin_factor=basin)
    seq = multistart(two_wells, BOX, [cut], batch=_batched(seq_calls), **kw)
    lock = multistart(two_wells, BOX, [cut], batch=_batched(lock_calls), lockstep=True, **kw)
    assert [s.skipped for s in lock.starts] == [s.skipped for s in seq.starts]
    for a, b in zip(seq.starts, lock.starts, strict=True):
        assert (a.status, a.message, a.nit, a.minimum) == (b.status, b.message, b.nit, b.minimum)
        if not a.skipped:
            assert a.fun == b.fun and np.array_equal(a.x, b.x)  # the same bits
    assert lock.fun == seq.fun and np.array_equal(lock.x, seq.x)
    assert len(lock_calls) < len(seq_calls)


def test_an_error_in_a_shared_round_reaches_the_caller():
    calls = []

    def batch(X):
        calls.append(len(X))
        if len(calls) > 3:
            raise KeyError("broken model")
        return _batched([])(X)

    with pytest.raises(KeyError, match="broken model"):
        multistart(two_wells, BOX, [cut], n_starts=4, batch=batch, lockstep=True)
