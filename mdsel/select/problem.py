"""What the library solves: axes' load profiles, the candidate components, the pair
model's settings, the objective and the stage-1 optimizer settings.

A case file (:func:`mdsel.case.load_case`) builds these with
:meth:`~mdsel.case.Case.axis_problem` and :meth:`~mdsel.case.Case.machine_problem`; the
functions of :mod:`mdsel.select` take them and know nothing of YAML or paths, so that a
script can build a problem from its own profiles and catalogs.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from mdsel.catalog.io import Catalog
from mdsel.exceptions import InputError
from mdsel.load.profile import Profile
from mdsel.model.pair import EvalSettings
from mdsel.pairs.candidates import Candidates
from mdsel.pairs.stage2 import objective_column


@dataclass(frozen=True)
class Axis:
    """One axis of a machine: its name, its load profile and the mechanism it drives.

    Attributes
    ----------
    name : str
        Axis name (unique in its case).
    profile : Profile
        Load at the reducer output over one cycle.
    mechanism : str
        The mechanism it drives, in words ("" when the profile is given directly).
    """

    name: str
    profile: Profile
    mechanism: str = ""


@dataclass(frozen=True)
class OptimizerCfg:
    """Stage-1 settings: multistart size, seed, catalog fitting (interpolation | approximation).

    Attributes
    ----------
    n_starts : int
        Sobol starts of the multistart.
    seed : int
        Seed of the Sobol sequence.
    fit : str
        ``interpolation`` (PCHIP through the catalog) or ``approximation`` (Table 2).
    grid : int
        Points per side of the (α, β) maps.
    seed_grid : int
        A seed_grid² grid plus the Sobol points scored in one call, one SLSQP from the
        best; 0: the paper's multistart from every Sobol start.
    reducer_gaps : str
        ``interpolate`` (the paper's single family; an optimum in a gap is flagged in
        words) or ``split`` (one continuous family per segment: no invented gearbox).
    continuous : str
        Stage 1 for ``all`` family combinations, only those of the winning units
        (``best``), or none (``off``).
    stage2 : str
        ``all`` pairs kept, or only those ``feasible`` on some axis (the pool scored in
        chunks, :func:`mdsel.select.pool.pool_stage2`).
    """

    n_starts: int = 24
    seed: int = 0
    fit: str = "interpolation"
    grid: int = 60
    # stage 1 seeds: a seed_grid² grid plus n_starts Sobol points scored in one call, one
    # SLSQP from the best; 0: the paper's multistart from every Sobol start
    seed_grid: int = 16
    # reducer families with gaps (continuous/segments.py): interpolate (the paper's single
    # family, default; an optimum in a gap is flagged in words) | split (one continuous
    # family per segment: no invented gearbox)
    reducer_gaps: str = "interpolate"
    # stage 1 for every family combination (all), only for the winning units' (best), or
    # none (off): a pool of ~100 families makes ~20,000 combinations (select/pool.py)
    continuous: str = "all"
    # stage 2 keeps every pair (all) or, scoring the pool in chunks, only the pairs
    # feasible on some axis (feasible; select/pool.py)
    stage2: str = "all"


CONTINUOUS_MODES = ("all", "best", "off")
STAGE2_MODES = ("all", "feasible")


@dataclass(frozen=True)
class BrakingParts:
    """What the braking and DC-link check reads besides the pair (:mod:`mdsel.select.braking`).

    Parameters
    ----------
    drives : the drive (inverter) catalog as loaded, SI, indexed by name; its DC-link
        columns (``C_DC_F``, ``V_DC_V``, ``V_DC_trip_V``, ``R_brake_int_ohm``,
        ``P_brake_cont_W``, ``P_brake_max_W``, ``E_brake_max_J``, ``R_brake_min_ohm``) are
        read for the drive of the chosen pair (the motor's ``inverter``); None: none given
    resistors : the case's braking-resistor catalog (``catalogs.braking_resistors``)
    supply : the case's supply (line) module catalog (``catalogs.supply``)
    V_DC_V : the case's nominal DC-bus voltage (``bus.V_DC_V``) [V]; None: the drive's
    """

    drives: object = None  # pandas DataFrame or None
    resistors: Catalog | None = None
    supply: Catalog | None = None
    V_DC_V: float | None = None


@dataclass(frozen=True)
class AxisProblem:
    """One axis to size (``mdsel axis``, :func:`mdsel.select.axis.solve_axis`).

    Parameters
    ----------
    name : name of the study (the case's), carried into the results
    axis : the axis and its load profile (SI)
    candidates : motors with their inverters and reducers, completed, in SI
    settings : pair-model settings (regeneration, thermal check, inertia-ratio cap)
    objective : ``energy`` [J], ``mass`` [kg], ``rms_torque`` or ``rated_torque`` [N·m]
    optimizer : stage-1 settings
    braking : the drive rows, resistor and supply catalogs and bus voltage of the braking
        and DC-link check
    """

    name: str
    axis: Axis
    candidates: Candidates
    settings: EvalSettings = field(default_factory=EvalSettings)
    objective: str = "energy"
    optimizer: OptimizerCfg = field(default_factory=OptimizerCfg)
    braking: BrakingParts = field(default_factory=BrakingParts)


@dataclass(frozen=True)
class MachineProblem:
    """A multi-axis machine to equip (``mdsel machine``,
    :func:`mdsel.select.machine.solve_machine`).

    Parameters
    ----------
    name : name of the machine (the case's), carried into the results
    axes : the axes and their load profiles (SI)
    candidates : motors with their inverters and reducers, completed, in SI
    settings : pair-model settings (regeneration, thermal check, inertia-ratio cap)
    objective : ``energy`` [J] (Eq. 32), ``mass`` [kg], ``rms_torque`` or
        ``rated_torque`` [N·m]
    optimizer : stage-1 settings
    motor_families, reducer_families, inverters : the catalogs as loaded, before
        completion; only the uncertainty study (:mod:`mdsel.study`) needs them, to
        re-complete the candidates under drawn estimates
    braking : the drive rows, resistor and supply catalogs and bus voltage of the braking
        and DC-link check
    """

    name: str
    axes: tuple[Axis, ...]
    candidates: Candidates
    settings: EvalSettings = field(default_factory=EvalSettings)
    objective: str = "energy"
    optimizer: OptimizerCfg = field(default_factory=OptimizerCfg)
    motor_families: tuple[Catalog, ...] = ()
    reducer_families: tuple[Catalog, ...] = ()
    inverters: Catalog | None = None
    braking: BrakingParts = field(default_factory=BrakingParts)

    def axis_problem(self, axis: str | None = None) -> AxisProblem:
        """The problem of one axis (``axis``: its name; None when there is only one)."""
        names = [a.name for a in self.axes]
        if axis is None and len(self.axes) == 1:
            ax = self.axes[0]
        elif axis in names:
            ax = self.axes[names.index(axis)]
        else:
            raise InputError(f"no axis {axis!r} in {self.name} (axes: {', '.join(names)})")
        return AxisProblem(
            self.name, ax, self.candidates, self.settings, self.objective, self.optimizer,
            self.braking,
        )  # fmt: skip


def require(problem: object, kind: type, where: str) -> None:
    """:class:`InputError` when ``problem`` is not a ``kind`` (the API's bad argument is
    named with the way to build the right one, never a raw AttributeError)."""
    if not isinstance(problem, kind):
        how = "Case.axis_problem()" if kind is AxisProblem else "Case.machine_problem()"
        raise InputError(
            f"{where}: problem must be a {kind.__name__} (build one with {how} or "
            f"{kind.__name__}(...)), got {type(problem).__name__}"
        )


MAX_TOP = 10_000
"""Longest shortlist (``top``), as the command line's ``--top``."""


def check_arguments(where: str, top: object = 10, progress: object = None) -> None:
    """:class:`InputError` naming the argument when ``top`` is not an integer from 1 to
    :data:`MAX_TOP` (``'3'``, ``nan``, ``-5``, ``True`` …) or ``progress`` is neither None
    nor callable."""
    if isinstance(top, bool) or not isinstance(top, int | np.integer) or not 1 <= top <= MAX_TOP:
        raise InputError(f"{where}: top must be an integer from 1 to {MAX_TOP:,}, got {top!r}")
    if progress is not None and not callable(progress):
        raise InputError(
            f"{where}: progress must be None or a callable progress(done, total), got {progress!r}"
        )


def chosen_objective(objective: object, problem: AxisProblem | MachineProblem) -> str:
    """``objective``, or the problem's own when it is None; any other value, even a falsy
    one, must name an objective (:class:`InputError` with the closest one otherwise)."""
    chosen = problem.objective if objective is None else objective
    objective_column(chosen)  # type: ignore[arg-type]  # checks any value, raises InputError
    return str(chosen)


__all__ = [
    "CONTINUOUS_MODES",
    "STAGE2_MODES",
    "Axis",
    "AxisProblem",
    "BrakingParts",
    "MachineProblem",
    "OptimizerCfg",
]
