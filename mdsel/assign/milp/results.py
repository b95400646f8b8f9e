"""What the machine-level MILP returns: an assignment with its evidence, and trade-off points."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class AssignmentResult:
    """One unit per axis, with the evidence of how it was found.

    Attributes
    ----------
    count : int
        Distinct parts the assignment uses, counted as asked (``count_kind``).
    units : list of int
        Distinct unit indices used, ascending.
    assignment : list of int
        Unit index per axis; ``-1`` for an axis left uncovered (``allow_uncovered``).
    energy_J : float
        Total weighted energy Σ_a w_a E[a, u_a] [J] (w = 1 without weights).
    solver_status : list of str
        Status of every stage, in order (``"count: optimal"``, ``"energy: optimal"``);
        ``"closed_form"`` where no solve was needed.
    optimal : bool
        Every stage returned ``optimal`` (the energy within ``mip_rel_gap``).
    mip_gap : float or None
        Gap of the last stage: relative to the total energy (energy stage) or in parts
        (count stage, ``lexicographic=False``).
    n_variables : int
        Scalar variables of the last MILP solved, after presolve.
    count_kind : str
        What ``count`` counts: ``"units"``, ``"motors"``, ``"reducers"`` or ``"parts"``.
    uncovered : list of int
        Axes with no feasible unit (only with ``allow_uncovered=True``).
    axis_energy_J : list of float
        Unweighted energy per axis [J] (NaN where uncovered).
    motors, reducers : list of str
        Distinct motor / reducer names used (direct drive contributes no reducer).
    presolve : dict
        Sizes and times of the presolve and of each MILP (evidence for the benchmark).
    """

    count: int
    units: list[int]
    assignment: list[int]
    energy_J: float
    solver_status: list[str]
    optimal: bool
    mip_gap: float | None
    n_variables: int
    count_kind: str = "units"
    uncovered: list[int] = field(default_factory=list)
    axis_energy_J: list[float] = field(default_factory=list)
    motors: list[str] = field(default_factory=list)
    reducers: list[str] = field(default_factory=list)
    presolve: dict = field(default_factory=dict)


@dataclass
class SweepPoint:
    """Least machine energy with at most ``max_units`` distinct parts.

    ``units`` and ``assignment`` realise it (``count`` distinct, ``count <= max_units``);
    ``status`` is ``"optimal"``, ``"closed_form"`` (K large enough for every axis to take its
    own best unit), ``"infeasible"`` (K below the minimum; energy NaN) or the solver's status.
    """

    max_units: int
    energy_J: float
    units: list[int]
    status: str
    count: int = 0
    assignment: list[int] = field(default_factory=list)
    mip_gap: float | None = None
