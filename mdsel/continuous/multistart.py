"""Multistart SLSQP with a basin filter and a direct-search polish (Sec. 3.2.2).

The paper solves the continuous selection problem with a local SQP solver started from
``n_p`` points spread uniformly over the (α, β) box, "filtering out points that are too
close to an already discovered local minimum, and refining not-strictly convergent outputs
from the local solver by a direct search algorithm". :func:`multistart` does that:

1. variables are mapped to ``u ∈ [0, 1]^d`` (optionally log-scaled: ``x = lo (hi/lo)^u``),
   the objective is divided by a typical magnitude (SLSQP's ``ftol`` is absolute);
2. starts: the box centre, any user ``x0`` and ``n_starts`` scrambled Sobol (or Latin
   hypercube) points from ``seed``; they are run in order of merit (feasible and low first);
3. a start inside the basin of a minimum already found (distance < ``basin_factor`` × the
   largest distance from which a start converged to it) is skipped — and recorded;
4. SLSQP from every other start; every endpoint is re-evaluated and its constraint
   violation checked explicitly; feasible endpoints closer than ``dedup_tol`` are one
   local minimum;
   a run whose iterate and scaled objective stop moving (``|Δu| ≤ 10·eps`` and ``|Δf| ≤
   ftol`` over ``STALL_ITERS`` iterations; at a kink of the objective, e.g. a catalog point
   of an interpolated family, SLSQP's line search keeps failing there and it would run to
   ``maxiter``) is stopped and counted as converged: ``ftol`` is met, and the endpoint is
   checked for feasibility like every other;
5. if the best feasible endpoint is not a strictly converged SLSQP point (or nothing is
   feasible), it is polished by Nelder–Mead on an exact-penalty merit inside the box,
   followed by SLSQP from there;
6. ``success`` is True only for a feasible (``maxcv ≤ feas_tol``), finite and converged
   point. ``status``: 0 success, 1 feasible but not converged, 2 no feasible point.

Objective and constraint values that are not finite (or raise ``ArithmeticError``) count
as ``bad_value`` (objective) and ``-bad_value`` (constraints): infeasible, never a crash.
Constraints should be of order one (e.g. ``1 - M_RMS/M_lim``): ``feas_tol`` is absolute.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Mapping, Sequence

import numpy as np
import scipy
from scipy.optimize import OptimizeResult, minimize

from mdsel.continuous.lockstep import Lockstep, run_in_lockstep
from mdsel.continuous.starts import latin_hypercube, sobol
from mdsel.exceptions import InputError

# SLSQP keeps its state in a per-call dict since scipy 1.16 (the C port): runs in threads
# cannot disturb each other. On older scipy the runs stay sequential.
_REENTRANT_SLSQP = tuple(int(v) for v in scipy.__version__.split(".")[:2]) >= (1, 16)

STALL_ITERS = 5
"""SLSQP iterations without progress (iterate and objective unchanged) that end a run."""


class MultistartResult(OptimizeResult):
    """Result of :func:`multistart` (an ``OptimizeResult``; attribute or key access).

    Attributes
    ----------
    x : ndarray
        Best point, all variables (fixed ones included) [units of the variables].
    fun : float
        Objective at ``x`` [unit of the objective].
    success, status, message : bool, int, str
        See the module docstring; ``success`` is never True for an infeasible or
        unconverged point.
    maxcv : float
        The largest constraint violation at ``x`` (0 when feasible) [unit of the
        constraints].
    constr : list of ndarray
        Constraint values at ``x`` (one array per constraint).
    nit, nfev : int
        SLSQP iterations of the run that produced ``x``; all objective calls.
    converged : bool
        Whether ``x`` is a strictly converged SLSQP point or a converged polish.
    starts : list of OptimizeResult
        One per start (``x0, x, fun, status, message, success, nit, nfev, maxcv, feasible,
        converged, skipped, minimum``), in generation order.
    minima : list of OptimizeResult
        Distinct feasible local minima (``x, fun, maxcv, converged, starts,
        basin_radius``), best first.
    best_start : int
        Index in ``starts`` of the run behind ``x`` (before polishing).
    polish, polished : OptimizeResult or None, bool
        The polish record; whether it improved ``x``.
    n_skipped : int
        Starts skipped by the basin filter.
    """


def _minimize(*args, **kwargs):
    """``scipy.optimize.minimize`` without its bound-clipping warning (u is clipped here)."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", "Values in x were outside bounds", RuntimeWarning)
        return minimize(*args, **kwargs)


def _sanitize(v, bad: float, sign: float) -> np.ndarray:
    a = np.atleast_1d(np.asarray(v, dtype=float)).ravel()
    return np.where(np.isfinite(a), a, sign * bad)


class _Problem:
    """The problem in scaled variables ``u ∈ [0, 1]^d`` with cached, guarded evaluations."""

    def __init__(self, fun, lo, hi, fixed, log, constraints, args, bad_value, batch=None):
        self.fun = fun
        self.batch = batch
        self.args = args
        self.bad = bad_value
        self.base = np.where(fixed, lo, 0.0)
        self.free = np.flatnonzero(~fixed)
        self.lo, self.hi, self.log = lo[self.free], hi[self.free], log[self.free]
        with np.errstate(divide="ignore"):
            self.a = np.where(self.log, np.log(np.where(self.log, self.lo, 1.0)), self.lo)
            self.b = np.where(self.log, np.log(np.where(self.log, self.hi, 1.0)), self.hi)
        self.ineq, self.eq = [], []
        for c in constraints:
            if callable(c):
                self.ineq.append(c)
            elif isinstance(c, Mapping) and c.get("type", "ineq") in ("ineq", "eq"):
                c_args = tuple(c.get("args", ()))
                f = c["fun"]
                g = (lambda x, *a, f=f, c_args=c_args: f(x, *c_args)) if c_args else f
                (self.ineq if c.get("type", "ineq") == "ineq" else self.eq).append(g)
            else:
                raise InputError(
                    "a constraint is a callable g(x) >= 0 or a dict {'type': 'ineq'|'eq', "
                    f"'fun': g}}, got {c!r}"
                )
        self.f_scale = 1.0
        self.eps: float | None = None  # set: SLSQP's gradients are batched with this step
        self.nfev = 0
        self._fcache: dict[bytes, float] = {}
        self._gcache: dict[bytes, tuple] = {}
        self.cache_size = 256  # cleared beyond this many points (not during a lockstep)
        self.lockstep: Lockstep | None = None

    @property
    def d(self) -> int:
        return self.free.size

    def to_x(self, u) -> np.ndarray:
        u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
        v = self.a + u * (self.b - self.a)
        x = self.base.copy()
        x[self.free] = np.where(self.log, np.exp(v), v)
        # exact bounds at the ends despite exp/log round-off
        x[self.free] = np.clip(x[self.free], self.lo, self.hi)
        return x

    def to_u(self, x) -> np.ndarray:
        xf = np.clip(np.asarray(x, dtype=float)[self.free], self.lo, self.hi)
        v = np.where(self.log, np.log(np.where(self.log, xf, 1.0)), xf)
        span = self.b - self.a
        return np.clip((v - self.a) / span, 0.0, 1.0)

    def f_raw(self, u) -> float:
        key = np.asarray(u, dtype=float).tobytes()
        if self.batch is not None and key not in self._fcache:
            self.prefetch(self._with_stencil(u))  # f and g of a point in one call
        if key not in self._fcache:
            self.nfev += 1
            try:
                with np.errstate(all="ignore"):
                    f = float(np.asarray(self.fun(self.to_x(u), *self.args), dtype=float))
            except ArithmeticError:
                f = math.nan
            if len(self._fcache) > 256:
                self._fcache.clear()
            self._fcache[key] = f if math.isfinite(f) else math.inf
        return self._fcache[key]

    def f(self, u) -> float:
        f = self.f_raw(u)
        return f / self.f_scale if math.isfinite(f) else self.bad

    def g(self, u) -> tuple[list[np.ndarray], list[np.ndarray]]:
        key = np.asarray(u, dtype=float).tobytes()
        if self.batch is not None and key not in self._gcache:
            self.prefetch(self._with_stencil(u))
        if key not in self._gcache:
            x = self.to_x(u)
            out = []
            for group in (self.ineq, self.eq):
                vals = []
                for c in group:
                    try:
                        with np.errstate(all="ignore"):
                            v = c(x, *self.args)
                    except ArithmeticError:
                        v = math.nan
                    vals.append(_sanitize(v, self.bad, -1.0))
                out.append(vals)
            if len(self._gcache) > 256:
                self._gcache.clear()
            self._gcache[key] = tuple(out)
        return self._gcache[key]

    def prefetch(self, us: list[np.ndarray]) -> None:
        """Objective and constraints at several points in one ``batch`` call (cached); from
        a run in lockstep (:mod:`mdsel.continuous.lockstep`), in its shared round."""
        if self.lockstep is not None and self.lockstep.serves():
            self.lockstep.request([np.asarray(u, dtype=float) for u in us])
            return
        self._prefetch_now(us)

    def _cached(self, u) -> bool:
        return np.asarray(u, float).tobytes() in self._gcache

    def _prefetch_now(self, us: list[np.ndarray]) -> None:
        todo = [u for u in us if np.asarray(u, float).tobytes() not in self._gcache]
        if not todo:
            return
        X = np.array([self.to_x(u) for u in todo])
        self.nfev += len(todo)
        try:
            with np.errstate(all="ignore"):
                f, G = self.batch(X, *self.args)
            f = np.asarray(f, dtype=float).reshape(len(todo))
            G = np.asarray(G, dtype=float).reshape(len(todo), -1)
        except ArithmeticError:
            f, G = np.full(len(todo), math.nan), np.full((len(todo), 1), math.nan)
        if len(self._gcache) > self.cache_size:
            self._gcache.clear()
            self._fcache.clear()
        for u, fk, gk in zip(todo, f, G, strict=True):
            key = np.asarray(u, dtype=float).tobytes()
            self._fcache[key] = float(fk) if math.isfinite(fk) else math.inf
            self._gcache[key] = ([_sanitize(gk, self.bad, -1.0)], [])

    def _with_stencil(self, u) -> list[np.ndarray]:
        """``u`` and, when gradients are batched (``self.eps`` set), its forward-difference
        points: SLSQP asks for the gradient at most points it evaluates, so they share
        one batch call (a rejected line-search point costs d points more, not a call)."""
        u = np.asarray(u, dtype=float)
        return self._steps(u, self.eps)[0] if self.eps is not None else [u]

    def _steps(self, u, eps: float) -> tuple[list[np.ndarray], np.ndarray]:
        """Forward-difference points u + h_i e_i (h_i < 0 at the upper bound)."""
        u = np.asarray(u, dtype=float)
        h = np.where(u + eps <= 1.0, eps, -eps)
        pts = [u]
        for i in range(u.size):
            p = u.copy()
            p[i] += h[i]
            pts.append(p)
        return pts, h

    def jac_f(self, u, eps: float) -> np.ndarray:
        """∇f by forward differences, the points evaluated in one batch."""
        pts, h = self._steps(u, eps)
        self.prefetch(pts)
        f = np.array([self.f(p) for p in pts])
        return (f[1:] - f[0]) / h

    def jac_g(self, u, eps: float) -> np.ndarray:
        pts, h = self._steps(u, eps)
        self.prefetch(pts)
        G = np.array([np.concatenate(self.g(p)[0]) for p in pts])
        return ((G[1:] - G[0]) / h[:, None]).T

    def maxcv(self, u) -> float:
        ineq, eq = self.g(u)
        v = [np.max(-a, initial=0.0) for a in ineq] + [np.max(np.abs(a), initial=0.0) for a in eq]
        return float(max(v, default=0.0))

    def scipy_constraints(self, eps: float | None = None) -> list[dict]:
        cons: list[dict] = []
        if self.ineq:
            c = {"type": "ineq", "fun": lambda u: np.concatenate(self.g(u)[0])}
            if self.batch is not None and eps is not None:
                c["jac"] = lambda u: self.jac_g(u, eps)
            cons.append(c)
        if self.eq:
            cons.append({"type": "eq", "fun": lambda u: np.concatenate(self.g(u)[1])})
        return cons

    def penalty_merit(self, mu: float) -> Callable:
        def merit(u):
            ineq, eq = self.g(u)
            viol = sum(float(np.sum(np.maximum(-a, 0.0))) for a in ineq)
            viol += sum(float(np.sum(np.abs(a))) for a in eq)
            return self.f(u) + mu * viol

        return merit


def _bounds(x_bounds, fixed, log_scale):
    b = np.asarray(x_bounds, dtype=float)
    if b.ndim != 2 or b.shape[1] != 2 or b.shape[0] == 0:
        raise InputError(f"x_bounds must be a sequence of (lo, hi) pairs, got {x_bounds!r}")
    lo, hi = b[:, 0].copy(), b[:, 1].copy()
    n = lo.size
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
        raise InputError("x_bounds must be finite")
    if np.any(lo > hi):
        i = int(np.flatnonzero(lo > hi)[0])
        raise InputError(f"x_bounds[{i}]: lo {lo[i]:g} > hi {hi[i]:g}")
    if fixed is not None:
        items = fixed.items() if isinstance(fixed, Mapping) else enumerate(fixed)
        for i, v in items:
            if v is None or (isinstance(v, float) and math.isnan(v)):
                continue
            if not 0 <= int(i) < n:
                raise InputError(f"fixed index {i} out of range for {n} variables")
            v = float(v)
            slack = 1e-12 * max(1.0, abs(lo[i]), abs(hi[i]))
            if not lo[i] - slack <= v <= hi[i] + slack:
                raise InputError(f"fixed x[{i}] = {v:g} is outside [{lo[i]:g}, {hi[i]:g}]")
            lo[i] = hi[i] = v
    fix = lo == hi
    if log_scale is None or log_scale is False:
        log = np.zeros(n, dtype=bool)
    elif log_scale is True:
        log = np.ones(n, dtype=bool)
    elif log_scale == "auto":
        with np.errstate(divide="ignore", invalid="ignore"):
            log = (lo > 0) & (hi / np.where(lo > 0, lo, 1.0) >= 10.0)
    else:
        log = np.asarray(log_scale, dtype=bool)
        if log.shape != (n,):
            raise InputError(f"log_scale needs {n} flags, got {log_scale!r}")
    log &= ~fix
    if np.any(log & (lo <= 0)):
        i = int(np.flatnonzero(log & (lo <= 0))[0])
        raise InputError(f"log-scaled x[{i}] needs lo > 0, got {lo[i]:g}")
    return lo, hi, fix, log


def _start_points(d, n_starts, seed, sampler, centre, user_u):
    pts = []
    if centre:
        pts.append(np.full(d, 0.5))
    pts += list(user_u)
    if n_starts > 0:
        if sampler == "sobol":
            m = max(0, math.ceil(math.log2(n_starts)))
            pts += list(sobol(1 << m, d, seed)[:n_starts])
        elif sampler in ("lhs", "latin"):
            pts += list(latin_hypercube(n_starts, d, seed))
        elif sampler == "grid":
            k = max(1, math.ceil(n_starts ** (1.0 / d)))
            axes = [(np.arange(k) + 0.5) / k] * d
            pts += list(np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, d)[:n_starts])
        else:
            raise InputError(f"sampler must be 'sobol', 'lhs' or 'grid', got {sampler!r}")
    return [np.asarray(p, dtype=float) for p in pts]


def multistart(
    fun: Callable,
    x_bounds: Sequence[Sequence[float]],
    constraints: Sequence = (),
    *,
    args: tuple = (),
    n_starts: int = 16,
    seed: int = 0,
    sampler: str = "sobol",
    centre: bool = True,
    x0: Sequence[float] | Sequence[Sequence[float]] | None = None,
    fixed: Mapping[int, float] | Sequence[float | None] | None = None,
    log_scale: bool | str | Sequence[bool] | None = None,
    order: str = "merit",
    basin_factor: float = 0.5,
    basin_max: float = 0.25,
    dedup_tol: float = 1e-3,
    polish: bool = True,
    feas_tol: float = 1e-6,
    ftol: float = 1e-10,
    maxiter: int = 200,
    eps: float = 1.4901161193847656e-08,
    f_scale: float | None = None,
    penalty: float = 1e3,
    bad_value: float = 1e10,
    batch: Callable | None = None,
    lockstep: bool = False,
) -> MultistartResult:
    """Global search by multistart SLSQP (see the module docstring for the algorithm).

    Parameters
    ----------
    fun : objective ``fun(x, *args) -> float`` (x holds every variable, fixed ones too)
    x_bounds : ``[(lo, hi), ...]``; ``lo == hi`` fixes a variable (e.g. β = 1)
    constraints : callables ``g(x, *args) -> array`` meaning ``g ≥ 0`` (scipy 'ineq'), or
        scipy-style dicts ``{'type': 'ineq'|'eq', 'fun': g, 'args': ...}``
    n_starts : quasi-random starts, in addition to the box centre (``centre``) and ``x0``
        (one point or a list of points, clipped into the box)
    seed, sampler : ``'sobol'`` (scrambled), ``'lhs'`` or ``'grid'``; deterministic per seed
    fixed : ``{index: value}`` (or a sequence with None for free variables)
    log_scale : False, True, ``'auto'`` (log where lo > 0 and hi/lo ≥ 10) or one flag per
        variable; scaled variable ``u = log(x/lo)/log(hi/lo)``
    order : ``'merit'`` (run the most promising starts first) or ``'given'``
    basin_factor, basin_max : the basin filter; a minimum's radius (in u, a unit box) is
        ``basin_factor`` × the largest start-to-minimum distance of the converged starts
        that reached it, at most ``basin_max`` × √d. ``basin_factor = 0`` disables it.
    dedup_tol : endpoints closer than this (∞-norm in u) are the same minimum
    polish : Nelder–Mead + SLSQP refinement of a best point that did not strictly converge
    feas_tol : largest accepted constraint violation
    ftol, maxiter, eps : SLSQP options (``ftol`` on the scaled objective)
    f_scale : objective scale (default: median |f| over the starts)
    penalty : exact-penalty weight of the Nelder–Mead polish (on the scaled objective)
    bad_value : stand-in for non-finite objective (+) and constraint (−) values
    batch : optional ``batch(X, *args) -> (f, g)``: the objective (k,) and the inequality
        constraints concatenated in order (k, m) at the k rows of X (k, n) in one call. With
        it, the starts are scored in one call and the forward-difference gradients of
        SLSQP (step ``eps`` in the scaled variables, as scipy's) evaluate their d + 1
        points in one call: the same derivatives with a third of the calls in 2-D.
        Inequality constraints only.
    lockstep : with ``batch``, run the local runs side by side, their evaluations of a
        round in one batch call (:mod:`mdsel.continuous.lockstep`): the same records, fewer
        calls; a run the basin filter then skips was computed for nothing.
    """
    lo, hi, fix, log = _bounds(x_bounds, fixed, log_scale)
    P = _Problem(fun, lo, hi, fix, log, constraints, tuple(args), bad_value, batch)
    if batch is not None and P.eq:
        raise InputError("batch evaluation takes inequality constraints only")
    d = P.d
    user = np.zeros((0, lo.size)) if x0 is None else np.atleast_2d(np.asarray(x0, dtype=float))
    if len(user) and user.shape[1] != lo.size:
        raise InputError(f"x0 points need {lo.size} coordinates, got {user.shape[1]}")
    user_u = [P.to_u(p) for p in user]
    if d == 0:
        return _all_fixed(P, feas_tol)
    if order not in ("merit", "given"):
        raise InputError(f"order must be 'merit' or 'given', got {order!r}")
    starts_u = _start_points(d, int(n_starts), seed, sampler, centre, user_u)
    starts_x = [P.to_x(u) for u in starts_u]
    for k, p in enumerate(user):  # keep the user's own numbers (clipped into the box)
        starts_x[int(centre) + k] = np.where(fix, lo, np.clip(p, lo, hi))
    if not starts_u:
        raise InputError("no start points (n_starts = 0, centre = False and no x0)")
    run_order = _scale_and_order(P, starts_u, f_scale, order, feas_tol, batch is not None)

    if batch is not None:
        P.eps = eps
    cons = P.scipy_constraints(eps)
    opts = {"maxiter": maxiter, "ftol": ftol, "eps": eps}
    jac = (lambda u: P.jac_f(u, eps)) if batch is not None else None
    box = [(0.0, 1.0)] * d
    found = _Minima(dedup_tol, basin_factor, basin_max * math.sqrt(d))
    runs = (starts_u, starts_x, jac, box, cons, opts, feas_tol)
    done = _run_starts(
        P, run_order, found, runs, lockstep and batch is not None and _REENTRANT_SLSQP
    )

    ran = [r for r in done if not r.skipped]
    best = _best_run(ran)
    point = dict(u=best.u, fun=best.fun, maxcv=best.maxcv, feasible=best.feasible,
                 converged=best.converged, nit=best.nit)  # fmt: skip
    polish_rec, polished = None, False
    if polish and not (best.feasible and best.converged):
        polish_rec = _polish(P, best.u, box, cons, opts, penalty, feas_tol, d, jac)
        polished = _take_polish(point, polish_rec.candidates)

    # final explicit check at the reported point
    u_best = point["u"]
    f_best, cv_best, feas_best = _endpoint(P, u_best, feas_tol)
    minima = found.ranked(done)
    status, success, message = _outcome(
        feas_best, point["converged"], polished, polish, best.message, len(minima), len(ran),
        cv_best,
    )  # fmt: skip
    ineq, eq = P.g(u_best)
    return MultistartResult(
        x=P.to_x(u_best),
        fun=f_best,
        success=success,
        status=status,
        message=message,
        maxcv=cv_best,
        constr=[a.copy() for a in ineq + eq],
        converged=point["converged"],
        nit=int(point["nit"]),
        nfev=P.nfev,
        starts=done,
        minima=minima,
        best_start=best.index,
        polish=polish_rec,
        polished=polished,
        n_skipped=sum(r.skipped for r in done),
        free=P.free,
        f_scale=P.f_scale,
    )


def _scale_and_order(P, starts_u, f_scale, order: str, feas_tol: float, batch: bool):
    """Set the objective scale ``P.f_scale`` (default the median |f| at the starts) and
    return the run order: ``merit`` runs the feasible starts by value, then the others by
    constraint violation; ``given`` keeps the order of the starts."""
    if batch:
        P.prefetch(starts_u)
    f0 = np.array([P.f_raw(u) for u in starts_u])
    cv0 = np.array([P.maxcv(u) for u in starts_u])
    if f_scale is None:
        finite = np.abs(f0[np.isfinite(f0)])
        f_scale = float(np.median(finite)) if finite.size else 1.0
    P.f_scale = f_scale if (math.isfinite(f_scale) and f_scale > 0) else 1.0
    if order == "merit":
        feas = cv0 <= feas_tol
        key = np.where(feas, np.where(np.isfinite(f0), f0, np.inf), cv0)
        return np.lexsort((np.arange(len(starts_u)), key, ~feas))
    return np.arange(len(starts_u))


def _endpoint(P, u, feas_tol: float) -> tuple[float, float, bool]:
    """Objective, largest constraint violation and feasibility at ``u``."""
    f = P.f_raw(u)
    cv = P.maxcv(u)
    return f, cv, bool(math.isfinite(f) and cv <= feas_tol)


class _Minima:
    """The distinct local minima found so far, with the radius of their basins (in u)."""

    def __init__(self, dedup_tol: float, basin_factor: float, r_max: float):
        self.dedup_tol, self.basin_factor, self.r_max = dedup_tol, basin_factor, r_max
        self.items: list[OptimizeResult] = []

    def near(self, u0) -> list[int]:
        """The minima in whose basin ``u0`` lies (the start is then skipped)."""
        return [
            k
            for k, m in enumerate(self.items)
            if m.converged and np.linalg.norm(u0 - m.u) < m.basin_radius
        ]

    def assign(self, rec, u0) -> int:
        """Merge a feasible endpoint into the list of minima (dedup), update basin radii."""
        u = rec.u
        for k, m in enumerate(self.items):
            if np.max(np.abs(m.u - u)) <= self.dedup_tol:
                m.starts.append(rec.index)
                if rec.fun < m.fun:
                    m.u, m.x, m.fun, m.maxcv = u, rec.x, rec.fun, rec.maxcv
                if rec.converged:
                    m.converged = True
                    dist = float(np.linalg.norm(u0 - m.u))
                    m.basin_radius = min(self.r_max, max(m.basin_radius, self.basin_factor * dist))
                return k
        dist = float(np.linalg.norm(u0 - u))
        radius = min(self.r_max, self.basin_factor * dist) if rec.converged else 0.0
        self.items.append(
            OptimizeResult(
                u=u,
                x=rec.x,
                fun=rec.fun,
                maxcv=rec.maxcv,
                converged=rec.converged,
                starts=[rec.index],
                basin_radius=radius,
            )
        )
        return len(self.items) - 1

    def ranked(self, records) -> list[OptimizeResult]:
        """The minima by value; the records' ``minimum`` indices renumbered to match."""
        rank = sorted(range(len(self.items)), key=lambda k: (self.items[k].fun, k))
        new = {old: k for k, old in enumerate(rank)}
        for r in records:
            if r.minimum is not None:
                r.minimum = new[r.minimum]
        return [self.items[k] for k in rank]


def _skipped(i: int, x0_i, u0, minimum: int) -> OptimizeResult:
    """The record of a start not run: it lies in the basin of minimum ``minimum``."""
    return OptimizeResult(
        index=i, x0=x0_i, u0=u0, x=None, u=None, fun=math.nan, status=-2,
        message="skipped: inside the basin of a local minimum already found",
        success=False, converged=False, feasible=False, maxcv=math.nan,
        nit=0, nfev=0, skipped=True, minimum=minimum,
    )  # fmt: skip


class _Stall:
    """SLSQP callback: stops the run once the iterate and the scaled objective have not moved
    (``|Δu| ≤ xtol``, ``|Δf| ≤ ftol``) for :data:`STALL_ITERS` iterations in a row."""

    def __init__(self, xtol: float, ftol: float):
        self.xtol, self.ftol = xtol, ftol
        self.last: tuple[np.ndarray, float] | None = None
        self.quiet = 0
        self.stalled = False

    def __call__(self, intermediate_result) -> None:
        x, f = np.array(intermediate_result.x, dtype=float), float(intermediate_result.fun)
        if self.last is not None:
            x0, f0 = self.last
            still = np.max(np.abs(x - x0), initial=0.0) <= self.xtol and abs(f - f0) <= self.ftol
            self.quiet = self.quiet + 1 if still else 0
        self.last = (x, f)
        if self.quiet >= STALL_ITERS:
            self.stalled = True
            raise StopIteration


def _local_run(P, i: int, u0, x0_i, jac, box, cons, opts, feas_tol: float) -> OptimizeResult:
    """One SLSQP run from start ``i`` (``u0`` scaled, ``x0_i`` as given), its record."""
    n_before = P.nfev
    stall = _Stall(10 * opts["eps"], opts["ftol"])
    try:
        r = _minimize(
            P.f, u0, method="SLSQP", jac=jac, bounds=box, constraints=cons, options=opts,
            callback=stall,
        )  # fmt: skip
        u, status, message, nit = np.clip(r.x, 0, 1), int(r.status), str(r.message), r.nit
        if stall.stalled:
            status = 0
            message = (
                f"Optimization terminated: iterate and objective unchanged for {STALL_ITERS} "
                "iterations (|du| <= 10 eps, |df| <= ftol)"
            )
    except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
        u, status, message, nit = u0.copy(), -1, f"SLSQP raised {exc!r}", 0
    f, cv, feasible = _endpoint(P, u, feas_tol)
    return OptimizeResult(
        index=i, x0=x0_i, u0=u0, x=P.to_x(u), u=u, fun=f, status=status,
        message=message, success=bool(status == 0 and feasible),
        converged=bool(status == 0), feasible=feasible, maxcv=cv, nit=int(nit),
        nfev=P.nfev - n_before, skipped=False, minimum=None,
    )  # fmt: skip


def _run_starts(P, run_order, found, runs, lockstep: bool) -> list[OptimizeResult]:
    """Every start's record in start order: a local run, or skipped by the basin filter
    (``found``, the minima of the runs before it in ``run_order``). ``runs`` = (starts_u,
    starts_x, jac, box, cons, opts, feas_tol)."""
    starts_u, starts_x, jac, box, cons, opts, feas_tol = runs
    records: list[OptimizeResult | None] = [None] * len(starts_u)
    ahead = None
    if lockstep and len(run_order) > 1:
        ahead = _runs_in_lockstep(P, run_order, *runs)
    for i in run_order:
        u0 = starts_u[i]
        near = found.near(u0)
        if near:
            records[i] = _skipped(int(i), starts_x[i], u0, near[0])
            continue
        if ahead is not None:
            rec = ahead[int(i)]
        else:
            rec = _local_run(P, int(i), u0, starts_x[i], jac, box, cons, opts, feas_tol)
        if rec.feasible:
            rec.minimum = found.assign(rec, u0)
        records[i] = rec
    return [r for r in records if r is not None]  # every start has its record now


def _runs_in_lockstep(P, run_order, starts_u, starts_x, jac, box, cons, opts, feas_tol):
    """:func:`_local_run` from every start of ``run_order`` side by side; {start: record}
    (``nfev``: the points evaluated for that run)."""
    order = [int(i) for i in run_order]
    lock = Lockstep(P._prefetch_now, P._cached, len(order))
    jobs = [
        (lambda i=i: _local_run(P, i, starts_u[i], starts_x[i], jac, box, cons, opts, feas_tol))
        for i in order
    ]
    P.lockstep, size, P.cache_size = lock, P.cache_size, 1 << 30
    try:
        recs = run_in_lockstep(lock, jobs)
    finally:
        P.lockstep, P.cache_size = None, size
    for slot, rec in enumerate(recs):
        rec.nfev = lock.nfev[slot]
    return dict(zip(order, recs, strict=True))


def _best_run(ran) -> OptimizeResult:
    """The best run: the feasible one of least value (a converged run within round-off of
    it wins over a non-converged one that crept a hair past an active constraint, still
    within feas_tol), else the one of least constraint violation."""
    feasible_runs = [r for r in ran if r.feasible]
    if feasible_runs:
        f_min = min(r.fun for r in feasible_runs)
        tie = f_min + 1e-8 * max(1.0, abs(f_min))
        return min(feasible_runs, key=lambda r: (r.fun > tie, not r.converged, r.fun, r.index))
    return min(ran, key=lambda r: (r.maxcv if math.isfinite(r.maxcv) else math.inf, r.index))


def _take_polish(point: dict, cand) -> bool:
    """Replace ``point`` (u, fun, maxcv, feasible, converged, nit of the best run) by the
    best polish candidate when it is feasible and no worse, or (no feasible point yet)
    less infeasible; whether it did."""
    f_best = point["fun"]
    better = [
        c
        for c in cand
        if c.feasible and (not point["feasible"] or c.fun <= f_best + 1e-12 * max(1.0, abs(f_best)))
    ]
    if better:
        c = min(better, key=lambda c: (not c.converged, c.fun))
        point.update(u=c.u, fun=c.fun, maxcv=c.maxcv, feasible=True, converged=c.converged)
        point["nit"] = c.nit
        return True
    if not point["feasible"]:
        c = min(cand, key=lambda c: c.maxcv)
        if c.maxcv < point["maxcv"]:
            point.update(u=c.u, fun=c.fun, maxcv=c.maxcv, nit=c.nit)
            return True
    return False


def _outcome(feasible, converged, polished, polish, slsqp_message, n_min, n_ran, cv):
    """(status, success, message) of the search at the reported point."""
    if feasible and converged:
        how = "polished by direct search" if polished else "SLSQP converged"
        return 0, True, (
            f"Optimization terminated successfully ({how}); {n_min} distinct local "
            f"minim{'um' if n_min == 1 else 'a'} from {n_ran} runs"
        )  # fmt: skip
    if feasible:
        return 1, False, (
            "best feasible point did not converge (SLSQP: "
            f"{slsqp_message!r}{'; polish did not converge either' if polish else ''})"
        )  # fmt: skip
    return 2, False, f"no feasible point found (smallest constraint violation {cv:.3g})"


def _polish(P, u0, box, cons, opts, penalty, feas_tol, d, jac=None):
    """Nelder–Mead on the exact-penalty merit inside the box, then a tighter SLSQP from there."""
    n_before = P.nfev
    merit = P.penalty_merit(penalty)
    simplex = [u0] + [np.clip(u0 + np.eye(d)[k] * (0.05 if u0[k] < 0.95 else -0.05), 0, 1)
                      for k in range(d)]  # fmt: skip
    nm = _minimize(
        merit, u0, method="Nelder-Mead", bounds=box,
        options={"xatol": 1e-9, "fatol": 1e-13, "maxiter": 400 * d, "maxfev": 800 * d,
                 "initial_simplex": np.array(simplex)},
    )  # fmt: skip

    def candidate(method, res):
        u = np.clip(res.x, 0, 1)
        f, cv = P.f_raw(u), P.maxcv(u)
        return OptimizeResult(
            method=method, u=u, fun=f, maxcv=cv, nit=int(res.nit),
            feasible=bool(math.isfinite(f) and cv <= feas_tol),
            converged=bool(res.status == 0), message=str(res.message),
        )  # fmt: skip

    candidates = [candidate("Nelder-Mead", nm)]
    u_nm = candidates[0].u
    try:
        tight = opts | {"maxiter": max(opts["maxiter"], 500), "ftol": min(opts["ftol"], 1e-12)}
        r = _minimize(
            P.f, u_nm, method="SLSQP", jac=jac, bounds=box, constraints=cons, options=tight
        )
        candidates.append(candidate("SLSQP", r))
    except (ValueError, ArithmeticError, np.linalg.LinAlgError):
        pass
    for c in candidates:
        c.x = P.to_x(c.u)
    return OptimizeResult(candidates=candidates, nfev=P.nfev - n_before, x0=P.to_x(u0))


def _all_fixed(P, feas_tol) -> MultistartResult:
    u = np.zeros(0)
    f, cv = P.f_raw(u), P.maxcv(u)
    feasible = bool(math.isfinite(f) and cv <= feas_tol)
    ineq, eq = P.g(u)
    return MultistartResult(
        x=P.to_x(u), fun=f, success=feasible, status=0 if feasible else 2,
        message="all variables fixed: point evaluated" if feasible
        else f"all variables fixed and the point is infeasible (violation {cv:.3g})",
        maxcv=cv, constr=[a.copy() for a in ineq + eq], converged=True, nit=0, nfev=P.nfev,
        starts=[], minima=[], best_start=None, polish=None, polished=False, n_skipped=0,
        free=P.free, f_scale=1.0,
    )  # fmt: skip


__all__ = ["MultistartResult", "multistart"]
