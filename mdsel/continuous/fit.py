"""Continuous catalog families: a discrete family extended to a size index (Sec. 3.1, 3.1.2).

A motor family is indexed by α = M_n / M_ref (Eq. 21, ``M_ref`` defaults to the largest
rated torque of the family, so α = 1 is the largest motor); a reducer family by its ratio β.
Every numeric column ξ_i of the catalog frame becomes a function ξ_i(α) (or ξ_i(β)) by one
of these methods:

``pchip``  (alias ``cspline``)
    monotone piecewise-cubic Hermite interpolation (the paper's *cspline*). It passes
    through every catalog point and, on each interval, stays between the two endpoint
    values, so the sign of the data is kept (R > 0, k_t2 ≤ 0 ... hold between points).
``linear``
    piecewise-linear interpolation, exact at the catalog points.
``power``
    approximation ``c1 · x**c2`` by least squares in log–log space (Fig. 5). Needs data of
    one sign and no zeros (negative data are fitted as ``−|c1| x**c2``).
``constrained``
    a physics-keeping least-squares approximation (the paper's "constrained optimization
    methods ... to make it compliant with physical constraints", solved exactly by
    :func:`mdsel.continuous.lsq.lsq_inequality`):

    * strictly positive quantities (J_m, R, masses, torques, currents, speeds; unless they
      take part in a coupled constraint below) are fitted as ``log y = poly(log x)`` of
      degree ``degree`` — positivity is automatic and the residuals are relative;
    * signed or coupled quantities are fitted as ``y = b(x) · poly(log x)`` — linear in the
      polynomial coefficients, with ``b`` the power-law fit of the data (a fixed shape) —
      so every physical requirement below is a *linear* inequality on a fine grid of x and
      the fit is a convex QP:

      - signs: ``k_t1 > 0``, ``k_t2 ≤ 0``, ``k_f1, k_f2, d_m, k_i* ≥ 0``, ``P* > 0``,
        ``0 < η ≤ 1``;
      - torque law invertible up to the peak current: ``k_t1 + 2 k_t2 I_max ≥ 0``
        (the vertex of the Eq. 6 parabola lies beyond I_max; I_max from its own fit);
      - Eq. 19 numerator ``P* − k_f1 ω − k_f2 ω² > 0`` for ω up to ``ω_max(x)`` (its own
        fit; ``ω_n`` if the family has no ω_max), P*, k_f1 and k_f2 fitted jointly.

      The inequalities are imposed on ``n_grid`` log-spaced points plus the catalog points,
      then verified on a 20× finer grid; violating points are added and the QP re-solved.
``constant``
    used automatically for a column with a single distinct value, including +∞ in every
    row (a bound the catalog does not impose, e.g. the ideal drive's inverter current).

The defaults are the paper's Table 2 (strict interpolation). Evaluation outside the catalog
range is refused (:class:`OutOfDomainError`): the optimiser bounds α and β by ``domain``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from numpy.polynomial import chebyshev as cheb
from scipy.interpolate import PchipInterpolator

from mdsel.continuous.lsq import Affine, lsq_inequality
from mdsel.exceptions import CatalogError, InputError, SolverError
from mdsel.keys import closest

METHODS = ("pchip", "cspline", "linear", "power", "constrained", "constant")
_ALIASES = {"cspline": "pchip"}

#: Table 2 of the paper, motor columns (everything else numeric: ``MOTOR_DEFAULT``).
MOTOR_METHODS: dict[str, str] = {
    "M_n_Nm": "linear",
    "J_m_kgm2": "pchip",
    "R_ohm": "pchip",
    "M_max_Nm": "pchip",
    "k_t1": "pchip",
    "k_t2": "pchip",
    "k_f1": "pchip",
    "k_f2": "pchip",
    "I_max_A": "pchip",
    "omega_max_rad_s": "linear",
    "mass_kg": "linear",
    "omega_n_rad_s": "linear",
    "k_i0": "linear",
    "k_i1": "linear",
    "k_i2": "linear",
}
#: Motor columns Table 2 does not list (P_star_W, I_0_A, M_0_Nm, d_m, ...): cspline, like the
#: other electrical parameters. Inverter columns (``k_i*``, names containing ``inv``): linear.
MOTOR_DEFAULT = "pchip"
#: Table 2 of the paper, reducer columns.
REDUCER_METHODS: dict[str, str] = {
    "J_r_kgm2": "linear",
    "eta_dir": "linear",
    "eta_inv": "linear",
    "eta_r": "linear",
    "mass_kg": "linear",
}
REDUCER_DEFAULT = "linear"

#: Physical sign class of known columns: ``pos`` > 0, ``nonneg`` ≥ 0, ``nonpos`` ≤ 0,
#: ``unit`` in (0, 1]. Unknown columns get theirs from the data (used by ``constrained``).
SIGNS: dict[str, str] = {
    "k_t1": "pos",
    "k_t2": "nonpos",
    "k_f1": "nonneg",
    "k_f2": "nonneg",
    "P_star_W": "pos",
    "d_m": "nonneg",
    "d_r": "pos",
    "k_i0": "nonneg",
    "k_i1": "nonneg",
    "k_i2": "nonneg",
    "eta_dir": "unit",
    "eta_inv": "unit",
    "eta_r": "unit",
    "J_m_kgm2": "pos",
    "J_r_kgm2": "nonneg",
    "R_ohm": "pos",
    "mass_kg": "pos",
    "M_n_Nm": "pos",
    "M_0_Nm": "pos",
    "M_max_Nm": "pos",
    "I_n_A": "pos",
    "I_0_A": "pos",
    "I_max_A": "pos",
    "omega_n_rad_s": "pos",
    "omega_max_rad_s": "pos",
    "k_T_NmA": "pos",
}
# Columns coupled by a constraint: fitted in the linear form, jointly.
_TORQUE = ("k_t1", "k_t2")
_THERMAL = ("P_star_W", "k_f1", "k_f2")
_COUPLED = set(_TORQUE) | set(_THERMAL)
_SKIP = {"name", "index"}

MARGIN = 1e-6  # relative margin (of the column scale) kept by the constrained fit


class OutOfDomainError(InputError):
    """A continuous family was evaluated outside its catalog range (no extrapolation)."""


# --------------------------------------------------------------------------- curves


@dataclass(frozen=True, eq=False)
class Curve:
    """One fitted column ξ_i(x): callable on a scalar or an array already in the domain."""

    column: str
    method: str
    x: np.ndarray = field(repr=False)  # catalog index values
    y: np.ndarray = field(repr=False)  # catalog column values
    fn: Callable[[np.ndarray], np.ndarray] = field(repr=False)
    params: dict = field(default_factory=dict, repr=False)

    def __call__(self, x):
        return self.fn(np.asarray(x, dtype=float))


class _LogMap:
    """x -> t in [-1, 1], affine in log x over the domain."""

    def __init__(self, lo: float, hi: float):
        self.a = math.log(lo)
        self.b = math.log(hi)

    def __call__(self, x):
        return (2.0 * np.log(x) - self.a - self.b) / (self.b - self.a)


def _const_curve(col, x, y):
    v = float(y[0])
    return Curve(col, "constant", x, y, lambda z: np.full(np.shape(z), v), {"value": v})


def _pchip_curve(col, x, y):
    f = PchipInterpolator(x, y, extrapolate=False)
    return Curve(col, "pchip", x, y, f)


def _linear_curve(col, x, y):
    return Curve(col, "linear", x, y, lambda z: np.interp(z, x, y))


def _power_params(col, x, y) -> tuple[float, float]:
    """``y ≈ c1 x**c2`` by least squares on ``log|y|``; data of one sign, no zeros."""
    if np.any(y == 0) or not (np.all(y > 0) or np.all(y < 0)):
        raise CatalogError(
            f"power-law fit needs values of one sign and no zeros, got min {y.min():g}, "
            f"max {y.max():g}; choose another method for this column",
            col,
        )
    sign = 1.0 if y[0] > 0 else -1.0
    lx = np.log(x)
    A = np.column_stack([np.ones_like(lx), lx])
    (la, c2), *_ = np.linalg.lstsq(A, np.log(np.abs(y)), rcond=None)
    return sign * math.exp(la), float(c2)


def _power_curve(col, x, y):
    c1, c2 = _power_params(col, x, y)
    return Curve(col, "power", x, y, lambda z: c1 * np.power(z, c2), {"c1": c1, "c2": c2})


def _logpoly_curve(col, x, y, tmap, degree):
    """``log y = Σ c_j T_j(t)``: strictly positive by construction, relative residuals."""
    if np.any(y <= 0):
        raise CatalogError(
            f"constrained fit of a positive quantity needs values > 0, got min {y.min():g}",
            col,
        )
    deg = min(degree, x.size - 1)
    V = cheb.chebvander(tmap(x), deg)
    coef, *_ = np.linalg.lstsq(V, np.log(y), rcond=None)
    return Curve(
        col,
        "constrained",
        x,
        y,
        lambda z: np.exp(cheb.chebval(tmap(z), coef)),
        {"form": "log-poly", "degree": deg, "coef": coef},
    )


class _Basis:
    """``y = b(x) · Σ c_j T_j(t(x))``: linear in c, with b a fixed power-law shape."""

    def __init__(self, col, x, y, tmap, degree):
        self.deg = min(degree, x.size - 1)
        self.tmap = tmap
        self.scale = float(np.max(np.abs(y))) or 1.0
        try:
            self.c1, self.c2 = _power_params(col, x, y)
        except CatalogError:  # zeros or mixed signs: a constant shape
            self.c1, self.c2 = self.scale, 0.0

    def matrix(self, z):
        z = np.asarray(z, dtype=float)
        return (self.c1 * np.power(z, self.c2))[:, None] * cheb.chebvander(self.tmap(z), self.deg)

    def curve(self, col, x, y, coef):
        c1, c2, tmap = self.c1, self.c2, self.tmap
        coef = np.asarray(coef, dtype=float)

        def fn(z):
            return c1 * np.power(z, c2) * cheb.chebval(tmap(z), coef)

        params = {"form": "power×poly", "degree": self.deg, "c1": c1, "c2": c2, "coef": coef}
        return Curve(col, "constrained", x, y, fn, params)


# ------------------------------------------------------------------ physical constraints


def _mul(a, b):
    """Elementwise product of grid values (arrays or :class:`~.lsq.Affine`)."""
    return b * a if isinstance(b, Affine) else a * b


def _sign_class(col: str, y: np.ndarray) -> str | None:
    if col in SIGNS:
        return SIGNS[col]
    if np.all(y > 0):
        return "pos"
    if np.all(y >= 0):
        return "nonneg"
    if np.all(y < 0):
        return "neg"
    if np.all(y <= 0):
        return "nonpos"
    return None


def _requirements(vals: Mapping, scales: Mapping, speed, cls: Mapping, omega_fracs):
    """Physical requirements as ``(label, h, margin, strict)``, meaning ``h ≥ 0`` (``> 0``).

    ``vals`` maps columns to grid values (numpy arrays or :class:`~.lsq.Affine`); every ``h`` is
    normalised by a column scale. ``speed`` holds ω_top on the grid (or None).
    """
    out = []
    for col, c in cls.items():
        if col not in vals or c is None:
            continue
        y, s = vals[col], scales[col]
        if c in ("pos", "nonneg"):
            out.append((f"{col} {'>' if c == 'pos' else '>='} 0", y / s, MARGIN, c == "pos"))
        elif c in ("neg", "nonpos"):
            out.append((f"{col} {'<' if c == 'neg' else '<='} 0", -y / s, MARGIN, c == "neg"))
        elif c == "unit":
            out.append((f"{col} > 0", y / s, MARGIN, True))
            out.append((f"{col} <= 1", 1.0 - y, 0.0, False))
    if "k_t1" in vals and "k_t2" in vals and "I_max_A" in vals:
        h = (vals["k_t1"] + 2.0 * _mul(vals["k_t2"], vals["I_max_A"])) / scales["k_t1"]
        out.append(("k_t1 + 2 k_t2 I_max >= 0 (Eq. 23 invertible up to I_max)", h, 0.0, False))
    if "P_star_W" in vals and speed is not None and ("k_f1" in vals or "k_f2" in vals):
        for frac in omega_fracs:
            w = frac * speed
            num = vals["P_star_W"]
            if "k_f1" in vals:
                num = num - _mul(vals["k_f1"], w)
            if "k_f2" in vals:
                num = num - _mul(vals["k_f2"], w**2)
            label = f"Eq. 19 numerator P* - k_f1 w - k_f2 w^2 > 0 at w = {frac:g} w_top"
            out.append((label, num / scales["P_star_W"], MARGIN, True))
    return out


# ----------------------------------------------------------------------------- family


class ContinuousFamily:
    """A component family as continuous functions of its size index (α or β).

    ``family(x)`` returns ``{column: values}`` for a scalar or array ``x`` (floats for a
    scalar, arrays of ``x``'s shape otherwise), including the index itself (``'alpha'`` or
    ``'beta'``). ``domain`` is the catalog range ``(min, max)``; outside it
    :class:`OutOfDomainError` is raised.
    """

    def __init__(
        self,
        kind: str,
        index: str,
        x: np.ndarray,
        names: Sequence[str],
        curves: dict[str, Curve],
        *,
        M_ref: float | None = None,
        name: str = "",
        skipped: Mapping[str, str] | None = None,
        speed_column: str | None = None,
    ):
        self.kind = kind
        self.index = index
        self.x = np.asarray(x, dtype=float)
        self.names = tuple(names)
        self.curves = dict(curves)
        self.M_ref = M_ref
        self.name = name
        self.skipped = dict(skipped or {})
        self.speed_column = speed_column
        self.domain = (float(self.x[0]), float(self.x[-1]))
        self._stack_pchip()

    def _stack_pchip(self) -> None:
        """One PCHIP over every interpolated column that shares the catalog's x (each
        column's own PCHIP, evaluated in one call: the same values, 1 call instead of ~20)."""
        cols = [
            c for c, k in self.curves.items()
            if k.method == "pchip" and k.x.shape == self.x.shape and np.array_equal(k.x, self.x)
        ]  # fmt: skip
        self._stacked: tuple[list[str], dict[str, int], PchipInterpolator] | None = None
        if len(cols) > 1:
            Y = np.column_stack([self.curves[c].y for c in cols]).astype(float)
            f = PchipInterpolator(self.x, Y, axis=0, extrapolate=False)
            self._stacked = (cols, {c: j for j, c in enumerate(cols)}, f)

    # -- evaluation
    @property
    def columns(self) -> list[str]:
        return list(self.curves)

    @property
    def methods(self) -> dict[str, str]:
        return {c: k.method for c, k in self.curves.items()}

    def check_domain(self, x) -> np.ndarray:
        """``x`` as a float array, clipped into the domain within a round-off tolerance."""
        z = np.asarray(x, dtype=float)
        lo, hi = self.domain
        tol = 1e-9 * (hi - lo) + 1e-12 * abs(hi)
        bad = ~np.isfinite(z) | (z < lo - tol) | (z > hi + tol)
        if np.any(bad):
            v = z[bad].flat[0] if z.ndim else float(z)
            raise OutOfDomainError(
                f"{self.index} = {v:g} is outside the catalog range [{lo:g}, {hi:g}] "
                "(no extrapolation)",
                self.name or f"{self.kind} family",
            )
        return np.clip(z, lo, hi)

    def __call__(self, x, columns: Sequence[str] | None = None) -> dict:
        z = self.check_domain(x)
        cols = self.columns if columns is None else list(columns)
        out = {self.index: z}
        stacked, where = None, {}
        if self._stacked is not None and any(c in self._stacked[1] for c in cols):
            where = self._stacked[1]
            stacked = self._stacked[2](z)  # (..., k): every stacked column at once
        for col in cols:
            if col == self.index:
                continue
            if col not in self.curves:
                raise KeyError(f"{col!r} is not a column of this family{closest(col, self.curves)}")
            if stacked is not None and col in where:
                out[col] = stacked[..., where[col]]
            else:
                out[col] = self.curves[col](z)
        if z.ndim == 0:
            return {k: float(v) for k, v in out.items()}
        return out

    def eval(self, column: str, x):
        """One column at ``x``."""
        return self(x, [column])[column]

    def index_of(self, values) -> np.ndarray:
        """The size index of catalog values: α = M_n / M_ref for motors, β itself otherwise."""
        v = np.asarray(values, dtype=float)
        return v / self.M_ref if self.kind == "motor" else v

    def grid(self, n: int = 200, spacing: str = "log") -> np.ndarray:
        """``n`` points spanning the domain (endpoints included)."""
        lo, hi = self.domain
        if spacing == "log":
            g = np.geomspace(lo, hi, n)
        elif spacing == "linear":
            g = np.linspace(lo, hi, n)
        else:
            raise InputError(f"spacing must be 'log' or 'linear', got {spacing!r}")
        g[0], g[-1] = lo, hi
        return g

    # -- physics
    def physics_violations(self, n: int = 1000, omega_fracs=(0.0, 0.25, 0.5, 0.75, 1.0)):
        """Where the fitted curves break a physical requirement (signs, Eq. 23, Eq. 19).

        Returns a DataFrame with columns ``requirement, x, value`` (``value`` is the
        normalised left-hand side, which must be ≥ 0, or > 0 for strict ones); empty when
        everything holds on ``n`` log-spaced points of the domain.
        """
        z = self.grid(n)
        vals = {c: k(z) for c, k in self.curves.items()}
        scales = {c: (float(np.max(np.abs(k.y))) or 1.0) for c, k in self.curves.items()}
        cls = {c: SIGNS[c] for c in self.curves if c in SIGNS}
        speed = vals.get(self.speed_column) if self.speed_column else None
        rows = []
        for label, h, _margin, strict in _requirements(vals, scales, speed, cls, omega_fracs):
            h = np.broadcast_to(h, z.shape)
            bad = (h <= 0) if strict else (h < -1e-12)
            rows += [(label, float(zz), float(hh)) for zz, hh in zip(z[bad], h[bad], strict=True)]
        return pd.DataFrame(rows, columns=["requirement", "x", "value"])

    def __repr__(self) -> str:
        lo, hi = self.domain
        return (
            f"ContinuousFamily({self.kind} {self.name!r}, {self.index} in [{lo:g}, {hi:g}], "
            f"{len(self.names)} components, {len(self.curves)} columns)"
        )


def _method_for(col: str, kind: str, methods) -> str:
    if isinstance(methods, str):
        m = methods
    elif methods is not None and col in methods:
        m = methods[col]
    elif kind == "motor":
        if col in MOTOR_METHODS:
            m = MOTOR_METHODS[col]
        elif col.startswith("k_i") or "inv" in col:
            m = "linear"
        else:
            m = MOTOR_DEFAULT
    else:
        m = REDUCER_METHODS.get(col, REDUCER_DEFAULT)
    if m not in METHODS:
        raise InputError(
            f"unknown fitting method {m!r}{closest(m, METHODS)}; valid: {', '.join(METHODS)}",
            col,
        )
    return _ALIASES.get(m, m)


def fit_family(
    frame: pd.DataFrame,
    kind: str = "motor",
    *,
    methods: str | Mapping[str, str] | None = None,
    M_ref: float | None = None,
    columns: Sequence[str] | None = None,
    degree: int = 2,
    n_grid: int = 400,
    duplicates: str = "error",
    incomplete: str = "error",
    name: str = "",
) -> ContinuousFamily:
    """Extend a discrete family (rows = components, canonical SI columns) to a continuous one.

    Parameters
    ----------
    frame : one family; index = component names. Motors need ``M_n_Nm``, reducers ``beta``.
        Rows are sorted by the size index here (stable). Non-numeric columns, ``*.prov``
        and ``index`` columns and all-empty columns are not fitted (see ``skipped``).
    kind : ``'motor'`` (index α = M_n / M_ref, Eq. 21) or ``'reducer'`` (index β).
    methods : one method for every column, or ``{column: method}`` overriding the paper's
        Table 2 defaults (:data:`MOTOR_METHODS`, :data:`REDUCER_METHODS`).
    M_ref : reference torque of α; default the largest ``M_n`` of the family.
    columns : fit only these columns (default: every numeric column).
    degree : polynomial degree (in log x) of the ``constrained`` method.
    n_grid : grid size on which the ``constrained`` method imposes the physical requirements.
    duplicates : two components with the same index: ``'error'``, ``'mean'`` or ``'first'``.
    incomplete : a column given for some components only: ``'error'`` (default) or
        ``'skip'`` (left out, reason in ``family.skipped``; never for ``columns`` named).
    """
    if incomplete not in ("error", "skip"):
        raise InputError(f"incomplete must be 'error' or 'skip', got {incomplete!r}")
    if kind not in ("motor", "reducer"):
        raise InputError(f"kind must be 'motor' or 'reducer', got {kind!r}")
    where = name or f"{kind} family"
    index_col = "M_n_Nm" if kind == "motor" else "beta"
    frame, x, M_ref = _size_index(frame, kind, index_col, M_ref, where)
    data, skipped = _columns(frame, kind, index_col, columns, incomplete, where)
    x, names, data = _merge_duplicates(frame, x, data, kind, duplicates, where)
    speed_col = next((c for c in ("omega_max_rad_s", "omega_n_rad_s") if c in data), None)
    curves = _curves(frame, x, data, kind, methods, degree, n_grid, speed_col, where)
    return ContinuousFamily(
        kind,
        "alpha" if kind == "motor" else "beta",
        x,
        names,
        curves,
        M_ref=M_ref,
        name=name,
        skipped=skipped,
        speed_column=speed_col,
    )


def _size_index(frame: pd.DataFrame, kind: str, index_col: str, M_ref, where: str):
    """The family sorted by its size index (stable), the index values x (α = M_n/M_ref,
    Eq. 21, or β) and M_ref (default the largest M_n)."""
    if index_col not in frame.columns:
        raise CatalogError(f"a {kind} family needs the column {index_col!r}", where)
    if len(frame) == 0:
        raise CatalogError("the family has no components", where)
    raw = pd.to_numeric(frame[index_col], errors="coerce").to_numpy(dtype=float)
    if not np.all(np.isfinite(raw)) or np.any(raw <= 0):
        i = int(np.flatnonzero(~(np.isfinite(raw) & (raw > 0)))[0])
        raise CatalogError(f"{index_col} must be finite and > 0 (row {frame.index[i]!r})", where)
    if kind == "motor":
        M_ref = float(raw.max()) if M_ref is None else float(M_ref)
        if not (M_ref > 0 and math.isfinite(M_ref)):
            raise InputError(f"M_ref must be > 0, got {M_ref!r}", where)
    order = np.argsort(raw, kind="stable")
    frame = frame.iloc[order]
    x = raw[order] / M_ref if kind == "motor" else raw[order]
    return frame, x, M_ref


def _columns(frame: pd.DataFrame, kind: str, index_col: str, columns, incomplete, where: str):
    """The columns to fit, as float arrays, and the ones left out with the reason."""
    skipped: dict[str, str] = {}
    if columns is None:
        cand = [c for c in frame.columns if c not in _SKIP and not str(c).endswith(".prov")]
    else:
        cand = list(columns)
        for c in cand:
            if c not in frame.columns:
                raise CatalogError(f"no column {c!r}{closest(c, frame.columns)}", where)
    data: dict[str, np.ndarray] = {}
    for c in cand:
        s = frame[c]
        if c == index_col and kind == "reducer":
            continue
        if not (pd.api.types.is_numeric_dtype(s) and not pd.api.types.is_bool_dtype(s)):
            if columns is not None:
                raise CatalogError(f"column {c!r} is not numeric", where)
            skipped[c] = "not numeric"
            continue
        v = s.to_numpy(dtype=float)
        if np.all(np.isnan(v)):
            skipped[c] = "no values"
            continue
        if np.all(v == np.inf):
            # +∞ in every row is a legitimate "no limit" (the ideal drive's I_inv,max,
            # mdsel.case.ideal_inverters): carried as a constant ∞, never interpolated
            data[c] = v
            continue
        if not np.all(np.isfinite(v)):
            rows = [str(r) for r in frame.index[~np.isfinite(v)]]
            if incomplete == "skip" and columns is None:
                skipped[c] = f"missing for {len(rows)} of {len(v)} components"
                continue
            raise CatalogError(
                f"column {c!r} has missing or non-finite values for {', '.join(rows)}; "
                "complete them or leave the column out (columns=...)",
                where,
            )
        data[c] = v
    return data, skipped


def _merge_duplicates(frame: pd.DataFrame, x, data: dict, kind: str, duplicates, where: str):
    """Components with the same index value: an error, or merged (``mean`` | ``first``);
    returns the index values, the component names and the columns."""
    if np.any(np.diff(x) == 0):
        if duplicates == "error":
            dup = frame.index[np.r_[False, np.diff(x) == 0] | np.r_[np.diff(x) == 0, False]]
            raise CatalogError(
                f"components with the same {'alpha' if kind == 'motor' else 'beta'}: "
                f"{', '.join(map(str, dup))} (duplicates='mean' or 'first' to merge)",
                where,
            )
        if duplicates not in ("mean", "first"):
            raise InputError(f"duplicates must be 'error', 'mean' or 'first', got {duplicates!r}")
        ux, inv = np.unique(x, return_inverse=True)
        first = np.array([np.flatnonzero(inv == k)[0] for k in range(ux.size)])
        names = [frame.index[i] for i in first]
        for c, v in data.items():
            if duplicates == "mean":
                data[c] = np.bincount(inv, weights=v) / np.bincount(inv)
            else:
                data[c] = v[first]
        x = ux
    else:
        names = list(frame.index)
    return x, names, data


def _curves(frame, x, data: dict, kind: str, methods, degree, n_grid, speed_col, where):
    """One curve per column: the simple methods, the uncoupled log-polynomials, then the
    coupled groups by joint constrained least squares (:func:`_fit_group`)."""
    if isinstance(methods, Mapping):
        for c in methods:
            if c not in frame.columns:
                raise InputError(
                    f"fitting method given for {c!r}, which is not a column"
                    f"{closest(c, frame.columns)}",
                    where,
                )
    meth = {c: _method_for(c, kind, methods) for c in data}
    for c, v in data.items():
        if np.unique(v).size == 1:
            meth[c] = "constant"
    tmap = _LogMap(x[0], x[-1]) if x.size > 1 else None

    curves: dict[str, Curve] = {}
    simple = {"constant": _const_curve, "pchip": _pchip_curve, "linear": _linear_curve}
    for c, v in data.items():
        if meth[c] in simple:
            curves[c] = simple[meth[c]](c, x, v)
        elif meth[c] == "power":
            curves[c] = _power_curve(c, x, v)

    con = [c for c in data if meth[c] == "constrained"]
    cls = {c: _sign_class(c, data[c]) for c in data}
    # positive and uncoupled: log-polynomial, positivity automatic
    for c in con:
        if cls[c] == "pos" and c not in _COUPLED:
            curves[c] = _logpoly_curve(c, x, data[c], tmap, degree)
    rest = [c for c in con if c not in curves]
    groups = [[c for c in rest if c in _TORQUE], [c for c in rest if c in _THERMAL]]
    groups += [[c] for c in rest if c not in _COUPLED]
    for g in groups:
        if g:
            curves.update(
                _fit_group(g, x, data, curves, cls, tmap, degree, n_grid, speed_col, where)
            )
    return {c: curves[c] for c in data}  # catalog column order


def _fit_group(group, x, data, fixed, cls, tmap, degree, n_grid, speed_col, where):
    """Joint constrained least squares of the coupled columns ``group`` (a convex QP,
    solved exactly by :func:`~mdsel.continuous.lsq.lsq_inequality`)."""
    bases = {c: _Basis(c, x, data[c], tmap, degree) for c in group}
    offset, n_var = {}, 0
    for c, b in bases.items():
        offset[c], n_var = n_var, n_var + b.deg + 1
    rows, rhs = [], []
    for c, b in bases.items():
        y = data[c]
        w = 1.0 / np.maximum(np.abs(y), 1e-3 * b.scale)
        rows.append(Affine.linear(w[:, None] * b.matrix(x), offset[c], n_var).A)
        rhs.append(w * y)
    E, f = np.vstack(rows), np.concatenate(rhs)
    # the other columns a requirement of this group involves enter as fixed grid values
    partners = {"k_t1", "k_t2", "I_max_A"} if set(group) & set(_TORQUE) else set()
    if set(group) & set(_THERMAL):
        partners |= set(_THERMAL)
    partners = (partners - set(group)) & set(fixed)
    scales = {c: (float(np.max(np.abs(data[c]))) or 1.0) for c in set(group) | partners}
    gcls = {c: cls[c] for c in group}

    def requirements(z, values):
        speed = fixed[speed_col](z) if (speed_col and speed_col in fixed) else None
        return _requirements(values, scales, speed, gcls, (0.5, 1.0))

    z = np.union1d(np.geomspace(x[0], x[-1], n_grid), x)
    check = np.geomspace(x[0], x[-1], 20 * n_grid)
    for _round in range(6):
        vals = {c: Affine.linear(bases[c].matrix(z), offset[c], n_var) for c in group}
        vals |= {c: fixed[c](z) for c in partners}
        reqs = [(h, m) for _, h, m, _ in requirements(z, vals) if isinstance(h, Affine)]
        G = np.vstack([h.A for h, _ in reqs]) if reqs else np.zeros((0, n_var))
        h0 = np.concatenate([m - h.b for h, m in reqs]) if reqs else np.zeros(0)
        try:
            sol = lsq_inequality(E, f, G, h0)
        except SolverError as exc:
            raise SolverError(f"{where}: constrained fit of {', '.join(group)}: {exc}") from exc
        var = {c: sol[offset[c] : offset[c] + b.deg + 1] for c, b in bases.items()}
        out = {c: bases[c].curve(c, x, data[c], var[c]) for c in group}
        num = {c: k(check) for c, k in out.items()} | {c: fixed[c](check) for c in partners}
        bad = np.zeros(check.size, dtype=bool)
        for _, h, m, _ in requirements(check, num):
            bad |= np.broadcast_to(h < 0.5 * m - 1e-12, check.shape)
        if not bad.any():
            return out
        z = np.union1d(z, check[bad])
    raise SolverError(
        f"{where}: constrained fit of {', '.join(group)} still breaks a physical requirement "
        "between grid points; raise n_grid"
    )


def fit_motor_family(frame: pd.DataFrame, **kwargs) -> ContinuousFamily:
    """:func:`fit_family` with ``kind='motor'`` (α = M_n / M_ref)."""
    return fit_family(frame, "motor", **kwargs)


def fit_reducer_family(frame: pd.DataFrame, **kwargs) -> ContinuousFamily:
    """:func:`fit_family` with ``kind='reducer'`` (index β)."""
    return fit_family(frame, "reducer", **kwargs)


def export_continuous(
    family: ContinuousFamily, n: int = 200, *, spacing: str = "log"
) -> pd.DataFrame:
    """The continuous catalog sampled at ``n`` points of its domain, as a catalog-like frame.

    Rows are named ``<family>@<index>=<value>``; the first column is the index (α or β),
    then the fitted columns in canonical SI. ``attrs`` records kind, index, M_ref, domain
    and the fitting method of every column.
    """
    if n < 2:
        raise InputError(f"n must be at least 2, got {n}")
    z = family.grid(n, spacing)
    vals = family(z)
    label = family.name or family.kind
    df = pd.DataFrame(vals, index=pd.Index([f"{label}@{family.index}={v:.6g}" for v in z]))
    df.index.name = "name"
    df.attrs.update(
        kind=family.kind,
        index=family.index,
        M_ref=family.M_ref,
        domain=family.domain,
        methods=family.methods,
        family=family.name,
    )
    return df


__all__ = [
    "METHODS",
    "MOTOR_DEFAULT",
    "MOTOR_METHODS",
    "REDUCER_DEFAULT",
    "REDUCER_METHODS",
    "SIGNS",
    "ContinuousFamily",
    "Curve",
    "OutOfDomainError",
    "export_continuous",
    "fit_family",
    "fit_motor_family",
    "fit_reducer_family",
]
