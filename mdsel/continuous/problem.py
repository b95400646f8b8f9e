"""Stage 1: the continuous selection problem (Sec. 3.2) and its theoretical optimum.

A motor family extended over α (Eq. 21) and a reducer family over β (or direct drive,
β = 1, J_r = 0, η_r = 1) give every quantity of the model as a function of (α, β). The
objective (energy Eq. 27 / Eq. 32, mass Eq. 28, RMS torque, rated torque) is minimised
subject to Eq. 26 on every axis by multistart SLSQP; the optimum is re-checked by the
exact model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from mdsel.continuous.fit import ContinuousFamily, fit_family
from mdsel.continuous.multistart import multistart
from mdsel.continuous.starts import sobol
from mdsel.load.profile import Profile
from mdsel.model.cycle_moments import StackedLoad, score_stacked
from mdsel.model.limits import scaled_margins
from mdsel.model.moments import ProfileMoments
from mdsel.model.pair import MOTOR_KEYS, REDUCER_KEYS, EvalSettings, score_pairs
from mdsel.model.reducer import DIRECT_DRIVE
from mdsel.objectives import OBJECTIVES
from mdsel.results import Optimum, StartRecord

APPROXIMATION_MOTOR = "constrained"
APPROXIMATION_REDUCER = {"J_r_kgm2": "power"}
ACTIVE_TOL = 2e-3
# stage 1 from seeds: SLSQP runs from the best seeds of up to this many distinct valleys,
# seeds at least SEED_SPACING apart (∞-norm in the log-scaled unit box)
LOCAL_RUNS = 3
SEED_SPACING = 0.2


def _unit(x, lo: float, hi: float) -> np.ndarray:
    """x mapped to [0, 1]: log-scaled where the bounds span ≥ 10× (as the multistart)."""
    if hi <= lo:
        return np.zeros_like(x)
    if lo > 0 and hi / lo >= 10.0:
        return np.log(x / lo) / math.log(hi / lo)
    return (x - lo) / (hi - lo)


@dataclass
class ContinuousProblem:
    """min f(α, β) s.t. Eq. 26 on every axis, over continuous catalogs.

    Attributes
    ----------
    motors : ContinuousFamily
        The motor family over α = M_n / M_ref (Eq. 21).
    reducers : ContinuousFamily or None
        The reducer family over β; None: direct drive, β = 1.
    profiles : list of Profile
        The load of every axis the unit drives.
    settings : EvalSettings
        Regeneration mode and thermal criterion.
    objective : str
        A key of :data:`mdsel.objectives.OBJECTIVES`.
    fit : str
        ``interpolation`` or ``approximation``.
    """

    motors: ContinuousFamily
    reducers: ContinuousFamily | None  # None: direct drive, β = 1
    profiles: list[Profile]
    settings: EvalSettings = field(default_factory=EvalSettings)
    objective: str = "energy"
    fit: str = "interpolation"
    # each profile's cycle integrals, built once (mdsel.model.moments): the problem's cache
    moments: list[ProfileMoments] = field(init=False, repr=False, compare=False)
    # the axes' samples stacked for batch scoring (mdsel.model.cycle_moments), built once
    stacked: StackedLoad = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        self.moments = [ProfileMoments(p) for p in self.profiles]
        self.stacked = StackedLoad.of(self.profiles, self.moments)

    @property
    def alpha_bounds(self) -> tuple[float, float]:
        return self.motors.domain

    @property
    def beta_bounds(self) -> tuple[float, float]:
        return (1.0, 1.0) if self.reducers is None else self.reducers.domain

    def params(self, alpha, beta) -> tuple[dict, dict]:
        alpha = np.atleast_1d(np.asarray(alpha, float))
        beta = np.broadcast_to(np.atleast_1d(np.asarray(beta, float)), alpha.shape)
        m = self.motors(alpha, [c for c in MOTOR_KEYS if c in self.motors.curves])
        if self.reducers is None:
            r = {k: np.full(alpha.shape, v) for k, v in DIRECT_DRIVE.items()}
        else:
            r = self.reducers(beta, [c for c in REDUCER_KEYS if c in self.reducers.curves])
        return m, r

    def evaluate(self, alpha, beta) -> dict:
        """Every axis scored at (α, β) arrays; the objective and normalised margins (≥ 0 ok)."""
        m, r = self.params(alpha, beta)
        per_axis = [
            score_pairs(p, m, r, self.settings, moments=mo)
            for p, mo in zip(self.profiles, self.moments, strict=True)
        ]
        energy = sum(a["energy_J"] for a in per_axis)  # Eq. 32 (Eq. 27 for one axis)
        out = {
            "alpha": np.atleast_1d(alpha).astype(float),
            "beta": np.asarray(r["beta"], float),
            "M_n_Nm": m["M_n_Nm"],
            "energy_J": energy,
            "mass_kg": per_axis[0]["mass_kg"],  # Eq. 28
            "M_rms_Nm": np.max([a["M_rms_Nm"] for a in per_axis], axis=0),
            "axes": per_axis,
        }
        out["objective"] = out[OBJECTIVES[self.objective].column]  # its result column
        margins = scaled_margins(per_axis, self.settings.thermal)  # Eq. 26, normalised
        out["margins"] = margins
        return out

    def evaluate_batch(self, alpha, beta) -> tuple[np.ndarray, dict]:
        """The objective (k,) and the normalised margins {check: (k,)} at k (α, β) points,
        every axis of every point in one call (:func:`mdsel.model.cycle_moments.score_stacked`,
        closed-form cycle moments where exact): what the seeds and SLSQP read. The same
        values as :meth:`evaluate` (the one path, which the reported optimum is re-checked
        by) to rounding (``tests/continuous/test_problem.py``)."""
        m, r = self.params(alpha, beta)
        res = score_stacked(self.stacked, m, r, self.settings)
        cols = {
            "energy_J": res["energy_J"].sum(axis=1),  # Eq. 32 (Eq. 27 for one axis)
            "mass_kg": res["mass_kg"][:, 0],  # Eq. 28
            "M_rms_Nm": res["M_rms_Nm"].max(axis=1),
            "M_n_Nm": np.asarray(m["M_n_Nm"], float),
        }
        margins = scaled_margins(res, self.settings.thermal)  # Eq. 26, normalised
        return cols[OBJECTIVES[self.objective].column], margins

    def seed_points(self, grid_seed: int, n_sobol: int, seed: int) -> np.ndarray:
        """(k, 2) points: a log-spaced ``grid_seed``² grid of (α, β) and ``n_sobol``
        scrambled Sobol points of the box (log-scaled where the bounds span ≥ 10×)."""
        n = max(2, grid_seed)
        g_a = self.motors.grid(n, "log")
        g_b = np.array([1.0]) if self.reducers is None else self.reducers.grid(n, "log")
        A, B = np.meshgrid(g_a, g_b, indexing="xy")
        pts = [np.column_stack([A.ravel(), B.ravel()])]
        if n_sobol > 0:
            u = sobol(1 << max(0, math.ceil(math.log2(n_sobol))), 2, seed)[:n_sobol]
            cols = []
            for k, (lo, hi) in enumerate((self.alpha_bounds, self.beta_bounds)):
                log = lo > 0 and hi / lo >= 10.0
                cols.append(lo * (hi / lo) ** u[:, k] if log else lo + u[:, k] * (hi - lo))
            pts.append(np.column_stack(cols))
        return np.concatenate(pts)

    def best_seeds(self, grid_seed: int, n_sobol: int, seed: int, k: int | None = None):
        """Up to ``k`` of :meth:`seed_points` (scored in one vectorised call): the best
        feasible one, then the next best that lie at least :data:`SEED_SPACING` (in the
        log-scaled unit box) from those taken — distinct valleys, not one valley twice."""
        k = LOCAL_RUNS if k is None else k
        X = self.seed_points(grid_seed, n_sobol, seed)
        obj, margins = self.evaluate_batch(X[:, 0], X[:, 1])
        ok = np.all([m >= 0 for m in margins.values()], axis=0)
        f = np.where(ok & np.isfinite(obj), obj, np.inf)
        U = np.column_stack([_unit(X[:, j], *b) for j, b in enumerate(self._bounds())])
        taken: list[int] = []
        for i in np.argsort(f, kind="stable"):
            if not np.isfinite(f[i]) or len(taken) == k:
                break
            if all(np.max(np.abs(U[i] - U[j])) >= SEED_SPACING for j in taken):
                taken.append(int(i))
        return [[float(X[i, 0]), float(X[i, 1])] for i in taken]

    def _bounds(self):
        return (self.alpha_bounds, self.beta_bounds)

    def solve(
        self, n_starts: int = 24, seed: int = 0, grid_seed: int = 0, local_runs: int | None = None
    ) -> Optimum:
        """The theoretical optimum on (α, β) (1-D when β is fixed), re-checked exactly.

        ``grid_seed`` > 0 (the default of the commands): a coarse ``grid_seed``² grid and
        ``n_starts`` Sobol points are scored in one vectorised call and one SLSQP run starts
        from the best feasible of them (none feasible: the multistart below). The answer is
        never worse than the best seed point (tests/continuous/test_global.py checks it
        against a dense grid on every shipped case).

        ``grid_seed`` = 0: the paper's multistart SLSQP from the box centre and ``n_starts``
        Sobol points, with the basin filter and the polish (Sec. 3.2.2).
        """
        cache: dict = {}

        def ev(x):
            key = (float(x[0]), float(x[1]))
            if key not in cache:
                if len(cache) > 4096:
                    cache.clear()
                obj, margins = self.evaluate_batch([key[0]], [key[1]])
                cache[key] = (float(obj[0]), np.array([g[0] for g in margins.values()]))
            return cache[key]

        def batch(X):
            obj, margins = self.evaluate_batch(X[:, 0], X[:, 1])
            return obj, np.stack(list(margins.values()), axis=1)

        a_lo, a_hi = self.alpha_bounds
        b_lo, b_hi = self.beta_bounds
        x0 = None
        if grid_seed > 0:
            x0 = self.best_seeds(grid_seed, n_starts, seed, local_runs) or None
        if x0 is None and b_lo == b_hi:  # one-dimensional: a third of the starts cover the line
            n_starts = max(4, n_starts // 3)
        res = multistart(
            lambda x: ev(x)[0],
            [(a_lo, a_hi), (b_lo, b_hi)],
            [lambda x: ev(x)[1]],
            n_starts=0 if x0 is not None else max(n_starts, 4 if grid_seed > 0 else 0),
            seed=seed,
            centre=x0 is None,
            x0=x0,
            log_scale="auto",
            batch=batch,
            lockstep=x0 is not None,  # the seeded runs share their batch calls
        )
        names = list(self.evaluate_batch([a_lo], [b_lo])[1])
        x = np.asarray(res.x, float)
        exact = self.evaluate([x[0]], [x[1]])
        g = {k: float(v[0]) for k, v in exact["margins"].items()}
        active = [k for k, v in g.items() if abs(v) <= ACTIVE_TOL]
        for name, v, lo, hi in (("alpha", x[0], a_lo, a_hi), ("beta", x[1], b_lo, b_hi)):
            if hi > lo and (abs(v - lo) <= 1e-6 * hi or abs(v - hi) <= 1e-6 * hi):
                active.append(f"{name}_bound")
        feasible = all(v >= -1e-6 for v in g.values())
        assert self.motors.M_ref is not None  # fit_family sets M_ref on every motor family
        return Optimum(
            objective=self.objective,
            value=float(exact["objective"][0]),
            alpha=float(x[0]),
            beta=float(x[1]),
            M_n_Nm=float(exact["M_n_Nm"][0]),
            energy_J=float(exact["energy_J"][0]),
            mass_kg=float(exact["mass_kg"][0]),
            M_rms_Nm=float(exact["M_rms_Nm"][0]),
            energy_axes_J=tuple(float(a["energy_J"][0]) for a in exact["axes"]),
            margins=g,
            active_constraints=tuple(active),
            constraint_names=tuple(names),
            feasible=bool(feasible and res.success),
            converged=bool(res.success),
            status=int(res.status),
            message=str(res.message),
            fit=self.fit,
            direct_drive=self.reducers is None,
            motor_family=self.motors.name,
            reducer_family="direct drive" if self.reducers is None else self.reducers.name,
            M_ref_Nm=float(self.motors.M_ref),
            seeding=None
            if grid_seed <= 0
            else {"grid": grid_seed, "sobol": n_starts, "seed_feasible": x0 is not None},
            starts=tuple(
                _start_record(s, ev(s.x0)[0] if x0 is not None else None) for s in res.starts
            ),
            problem=self,
        )

    def grid(self, n: int = 60) -> dict:
        """The objective and margins on an n × n grid of (α, β) (maps, grid search)."""
        a = self.motors.grid(n, "log")
        b = np.array([1.0]) if self.reducers is None else self.reducers.grid(n, "log")
        A, B = np.meshgrid(a, b, indexing="xy")
        e = self.evaluate(A.ravel(), B.ravel())
        shape = A.shape
        return {
            "alpha": A,
            "beta": B,
            "M_n_Nm": e["M_n_Nm"].reshape(shape),
            "objective": e["objective"].reshape(shape),
            "energy_J": e["energy_J"].reshape(shape),
            "margins": {k: v.reshape(shape) for k, v in e["margins"].items()},
        }


def _start_record(s, seed_value: float | None = None) -> StartRecord:
    return StartRecord(
        x0=tuple(float(v) for v in s.x0),
        x=tuple(float(v) for v in s.x) if s.x is not None else None,
        fun=float(s.fun) if s.fun is not None and np.isfinite(s.fun) else None,
        status=int(s.status),
        success=bool(s.success),
        skipped=bool(s.get("skipped", False)),
        message=str(s.message),
        seed_value=seed_value,
    )


def motor_frame(motors: pd.DataFrame, family: str) -> pd.DataFrame:
    """The numeric columns of one family (after inverter assignment) for fitting."""
    d = motors[motors["family"] == family]
    if "drive_default" in d:  # drives chosen with the pair: one row per motor, Sec. 3.1's
        d = d[d["drive_default"].fillna(True).astype(bool)]
    keep = [c for c in MOTOR_KEYS if c in d] + ["omega_n_rad_s"]
    return d[list(dict.fromkeys(keep))].astype(float)


def build_problem(
    candidates,
    family: str,
    reducer_family: str | None,
    profiles: list[Profile],
    settings: EvalSettings,
    objective: str = "energy",
    fit: str = "interpolation",
    beta_range: tuple[float, float] | None = None,
) -> ContinuousProblem:
    """A continuous problem for one motor family and one reducer family (None: direct).

    Parameters
    ----------
    candidates : Candidates
        The case's motors and reducers (:func:`mdsel.pairs.candidates.build_candidates`).
    family : str
        Motor family, fitted over α = M_n / M_ref (Eq. 21).
    reducer_family : str or None
        Reducer family, fitted over β; ``None``: direct drive (β = 1).
    profiles : list of Profile
        The load profile of every axis the unit drives (Eq. 32 sums their energies).
    settings : EvalSettings
        Regeneration mode and thermal criterion.
    objective : str
        ``energy`` [J], ``mass`` [kg], ``rms_torque`` or ``rated_torque`` [N m].
    fit : str
        ``interpolation`` (the catalog points, PCHIP) or ``approximation`` (the
        regressions of Table 2).
    beta_range : tuple of float, optional
        (lo, hi) [-]: only the reducers with lo <= β <= hi (one segment of the family,
        :mod:`mdsel.continuous.segments`), so that no gearbox is invented in a gap.

    Returns
    -------
    ContinuousProblem
        Stage 1 of the paper, solved by its ``solve`` method.
    """
    mf = motor_frame(candidates.motors, family)
    mm = None if fit == "interpolation" else APPROXIMATION_MOTOR
    cm = fit_family(mf, "motor", methods=mm, name=family)
    cr = None
    if reducer_family is not None:
        red = candidates.reducers
        rf = red[red["family"] == reducer_family]
        if beta_range is not None:
            rf = rf[(rf["beta"] >= beta_range[0]) & (rf["beta"] <= beta_range[1])]
        rf = rf[[c for c in REDUCER_KEYS if c in rf and rf[c].notna().any()]].astype(float)
        rm = None if fit == "interpolation" else APPROXIMATION_REDUCER
        cr = fit_family(rf, "reducer", methods=rm, name=reducer_family)
    return ContinuousProblem(cm, cr, profiles, settings, objective, fit)


__all__ = ["ContinuousProblem", "build_problem"]
