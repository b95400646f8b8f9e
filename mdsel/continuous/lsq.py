"""Least squares under linear inequalities, exact and without a modelling layer.

The constrained fits of :mod:`mdsel.continuous.fit` are small convex QPs,
``min ‖E x − f‖²  s.t.  G x ≥ h`` (a few dozen coefficients, a few hundred grid rows).
They were solved with cvxpy + Clarabel, whose import alone (0.35–0.6 s) was a third of
``mdsel axis``. Here they are solved the classical way (Lawson & Hanson, *Solving Least
Squares Problems*, 1974, ch. 23, the algorithm SLSQP itself uses): with ``E = Q R``,
``z = R x − Qᵀ f`` turns the problem into a least-distance program
``min ‖z‖  s.t.  Ĝ z ≥ ĥ`` (``Ĝ = G R⁻¹``, ``ĥ = h − Ĝ Qᵀ f``), whose solution is the residual
of one non-negative least-squares problem (``scipy.optimize.nnls``). The active set NNLS
finds is then re-solved as an equality-constrained least-norm problem, so the answer sits on
its active constraints to rounding (an interior-point solver stops ~1e-8 inside them).

:class:`Affine` carries ``A x + b`` through the requirement formulas of the fit (sums,
products with grid arrays), so the same formulas give numbers or constraint rows.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import nnls

from mdsel.exceptions import SolverError


class Affine:
    """``A @ x + b`` over the stacked unknowns ``x``: rows ``A`` (n, m), offsets ``b`` (n,)."""

    __array_ufunc__ = None  # numpy defers to the reflected operators below

    def __init__(self, A, b):
        self.A = np.atleast_2d(np.asarray(A, dtype=float))
        self.b = np.broadcast_to(np.asarray(b, dtype=float), (self.A.shape[0],)).copy()

    @classmethod
    def linear(cls, M, offset: int, n_var: int) -> Affine:
        """``M @ x[offset : offset + M.shape[1]]`` inside an unknown vector of ``n_var``."""
        M = np.atleast_2d(np.asarray(M, dtype=float))
        A = np.zeros((M.shape[0], n_var))
        A[:, offset : offset + M.shape[1]] = M
        return cls(A, 0.0)

    def _coerce(self, other) -> Affine:
        if isinstance(other, Affine):
            return other
        return Affine(np.zeros_like(self.A), other)

    def __add__(self, other) -> Affine:
        o = self._coerce(other)
        return Affine(self.A + o.A, self.b + o.b)

    __radd__ = __add__

    def __neg__(self) -> Affine:
        return Affine(-self.A, -self.b)

    def __sub__(self, other) -> Affine:
        return self + (-self._coerce(other))

    def __rsub__(self, other) -> Affine:
        return self._coerce(other) - self

    def __mul__(self, other) -> Affine:
        if isinstance(other, Affine):
            raise TypeError("the product of two unknown expressions is not affine")
        w = np.broadcast_to(np.asarray(other, dtype=float), self.b.shape)
        return Affine(self.A * w[:, None], self.b * w)

    __rmul__ = __mul__

    def __truediv__(self, other) -> Affine:
        return self * (1.0 / np.asarray(other, dtype=float))

    def value(self, x) -> np.ndarray:
        return self.A @ x + self.b


def lsq_inequality(E, f, G, h) -> np.ndarray:
    """``argmin ‖E x − f‖²`` subject to ``G x ≥ h`` (E of full column rank).

    Raises :class:`~mdsel.exceptions.SolverError` if the constraints admit no point.
    """
    E, f = np.asarray(E, float), np.asarray(f, float)
    G, h = np.asarray(G, float).reshape(-1, E.shape[1]), np.asarray(h, float).ravel()
    Q, R = np.linalg.qr(E)
    qf = Q.T @ f
    x_free = np.linalg.solve(R, qf)
    if G.shape[0] == 0 or np.all(G @ x_free >= h):
        return x_free
    Rinv = np.linalg.solve(R, np.eye(R.shape[0]))
    Gh = G @ Rinv
    hh = h - Gh @ qf
    # LDP: min ‖z‖ s.t. Gh z ≥ hh, through NNLS on [Ghᵀ; hhᵀ] u ≈ (0, …, 0, 1), u ≥ 0
    # (Lawson & Hanson, Algorithm LDP, ch. 23); row scaling leaves the feasible set alone.
    s = 1.0 / np.maximum(np.linalg.norm(Gh, axis=1), 1e-300)
    Gs, hs = Gh * s[:, None], hh * s
    n = Gs.shape[1]
    M = np.vstack([Gs.T, hs[None, :]])
    rhs = np.zeros(n + 1)
    rhs[-1] = 1.0
    u, _ = nnls(M, rhs, maxiter=50 * M.shape[1])
    r = M @ u - rhs
    if abs(r[-1]) < 1e-12:
        raise SolverError("constrained least squares: the constraints admit no point")
    z = -r[:n] / r[-1]
    z = _polish(Gs, hs, z, u > 0)
    return Rinv @ (z + qf)


def _polish(Gs, hs, z, active) -> np.ndarray:
    """The least-norm ``z`` on the active constraints (equalities), if it stays feasible and
    its multipliers are non-negative; else the NNLS answer."""
    if not active.any():
        return z
    Ga, ha = Gs[active], hs[active]
    lam, *_ = np.linalg.lstsq(Ga @ Ga.T, ha, rcond=None)
    z2 = Ga.T @ lam
    tol = 1e-12 * max(1.0, float(np.max(np.abs(hs))))
    if np.all(lam >= -tol) and np.all(Gs @ z2 >= hs - tol):
        return z2
    return z


__all__ = ["Affine", "lsq_inequality"]
