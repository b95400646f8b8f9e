"""Uncertainty study of a machine's answer: does it survive the estimated catalog values?

Each sample draws every estimated catalog value from its completion law's error
distribution (:mod:`mdsel.study.draws`), re-completes the catalogs, re-scores every axis ×
every unit exactly (stage 2, :func:`mdsel.select.machine.axes_matrix`) and re-solves the
fewest-units assignment (:func:`mdsel.assign.milp.fewest_units`). Against the nominal answer
(no draw) it reports, over the samples:

* per unit of the nominal common-unit shortlist: the probability that it drives every axis
  (feasible), that it is the best common unit of the sample, and percentiles of the machine
  energy it gives;
* for the nominal fewest-units assignment: the probability that it stays feasible, that the
  re-solved fewest-units answer is the same set of units, the distribution of the re-solved
  count, and energy percentiles.

Samples run on Dask (:mod:`mdsel.study.cluster`); sample k uses draws seeded by (seed, k), so
the result does not depend on the number of workers or the order they finish in.
"""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from mdsel.assign.milp import fewest_units
from mdsel.exceptions import CatalogError, InfeasibleError, MdselError, SolverError
from mdsel.pairs.candidates import build_candidates
from mdsel.pairs.stage2 import OBJECTIVE_COLUMN
from mdsel.select.machine import axes_matrix
from mdsel.select.problem import MachineProblem, require
from mdsel.select.problem import check_arguments as check_top
from mdsel.study.draws import Draw

PERCENTILES = (5.0, 50.0, 95.0)
# a draw whose completed catalog fails its physical checks (e.g. a peak torque beyond the
# vertex of the torque-current law) is redrawn, at most this many times; the study reports
# how many draws were rejected, so the conditioning on physical catalogs is visible
MAX_ATTEMPTS = 20


@dataclass(frozen=True)
class StudySpec:
    """What a study re-scores: the nominal answer's units and how the machine is judged."""

    shortlist: tuple[str, ...]  # unit labels "motor+reducer", best first
    assignment: tuple[str, ...]  # nominal fewest-units unit of each axis
    units: tuple[str, ...]  # the distinct units of that assignment, sorted
    objective: str = "energy"
    count: Literal["units", "motors", "reducers", "parts"] = "units"
    max_units: int | None = None
    direct_only: bool = False


@dataclass(frozen=True)
class SampleResult:
    """One sample, re-scored (``error``: the drawn catalog failed its checks)."""

    sample: int
    error: str | None = None
    unit_feasible: tuple[bool, ...] = ()  # per shortlist unit: drives every axis
    unit_energy_J: tuple[float, ...] = ()  # per shortlist unit: machine energy
    best_unit: str | None = None  # the best common unit of the sample (any unit)
    assignment_feasible: bool = False
    assignment_energy_J: float = float("nan")
    fewest: tuple[str, ...] | None = None  # the re-solved fewest-units set, sorted
    drawn: dict[str, str] = field(default_factory=dict)
    held: tuple[str, ...] = ()
    rejected: tuple[str, ...] = ()  # draws redrawn because the catalog failed its checks


def _labels(units) -> list[str]:
    return [f"{m}+{r}" for m, r in zip(units["motor"], units["reducer"], strict=True)]


def _matrices(problem: MachineProblem, direct_only: bool, objective: str):
    frames, units = axes_matrix(problem, direct_only=direct_only)
    col = OBJECTIVE_COLUMN[objective]
    feas = np.stack([f["feasible"].to_numpy() for f in frames])
    energy = np.stack([f["energy_J"].to_numpy() for f in frames])
    value = np.stack([f[col].to_numpy() for f in frames])
    all_ok = feas.all(axis=0)
    total = value.sum(axis=0) if objective == "energy" else value.max(axis=0)
    return units, feas, energy, np.where(all_ok, total, np.inf), all_ok


def _fewest(feas, energy, units, spec: StudySpec):
    um = units["motor"].tolist()
    ur = [None if r == "direct" else r for r in units["reducer"]]
    try:
        return fewest_units(feas, energy, um, ur, count=spec.count, max_units=spec.max_units)
    except InfeasibleError:
        return None


def nominal_spec(
    problem: MachineProblem,
    objective: str | None = None,
    top: int = 10,
    count: Literal["units", "motors", "reducers", "parts"] = "units",
    max_units: int | None = None,
    direct_only: bool = False,
) -> StudySpec:
    """The nominal answer (no draw): common-unit shortlist and fewest-units assignment."""
    require(problem, MachineProblem, "nominal_spec")
    check_top("nominal_spec", top)
    objective = objective or problem.objective
    units, feas, energy, total, all_ok = _matrices(problem, direct_only, objective)
    labels = _labels(units)
    order = np.argsort(total, kind="stable")[: min(top, int(all_ok.sum()))]
    spec = StudySpec((), (), (), objective, count, max_units, direct_only)
    fu = _fewest(feas, energy, units, spec) if feas.any(axis=1).all() else None
    assignment = tuple(labels[u] for u in fu.assignment) if fu else ()
    return dataclasses.replace(
        spec,
        shortlist=tuple(labels[u] for u in order),
        assignment=assignment,
        units=tuple(sorted(set(assignment))),
    )


def drawn_problem(problem: MachineProblem, draw: Draw | None) -> MachineProblem:
    """The problem with its catalogs re-completed under ``draw`` (the same pairs allowed)."""
    if problem.inverters is None:
        raise CatalogError(
            "the problem keeps no inverter family: build it with load_case(...).machine_problem()"
        )
    direct = "direct" in problem.candidates.reducers.index
    cand = build_candidates(
        list(problem.motor_families),
        list(problem.reducer_families),
        problem.inverters,
        direct,
        draw=draw,
    )
    cand.compat = problem.candidates.compat
    return dataclasses.replace(problem, candidates=cand)


def valid_draw(
    problem: MachineProblem, seed: int, sample: int
) -> tuple[MachineProblem | None, Draw, list[str]]:
    """The first draw of sample ``sample`` whose catalogs pass their checks (None if none
    of :data:`MAX_ATTEMPTS` does), its :class:`Draw` and the rejected draws' errors."""
    errors: list[str] = []
    for attempt in range(MAX_ATTEMPTS):
        draw = Draw(seed, sample, attempt)
        try:
            return drawn_problem(problem, draw), draw, errors
        except CatalogError as exc:
            errors.append(str(exc))
    return None, draw, errors


def score_sample(problem: MachineProblem, spec: StudySpec, seed: int, sample: int) -> SampleResult:
    """Draw sample ``sample`` of the estimated values and re-score the machine."""
    drawn, draw, errors = valid_draw(problem, seed, sample)
    if drawn is None:  # every attempt rejected: the sample is invalid, its draws counted
        return SampleResult(
            sample, error=errors[0], drawn=draw.drawn, held=tuple(draw.held),
            rejected=tuple(errors),
        )  # fmt: skip
    units, feas, energy, total, all_ok = _matrices(drawn, spec.direct_only, spec.objective)
    labels = _labels(units)
    where = {lab: k for k, lab in enumerate(labels)}
    sl = [where[u] for u in spec.shortlist]
    e_unit = energy.sum(axis=0)
    best = labels[int(np.argmin(total))] if all_ok.any() else None
    axes = range(len(spec.assignment))
    au = [where[u] for u in spec.assignment]
    fu = _fewest(feas, energy, units, spec) if feas.any(axis=1).all() else None
    return SampleResult(
        sample=sample,
        unit_feasible=tuple(bool(all_ok[k]) for k in sl),
        unit_energy_J=tuple(float(e_unit[k]) for k in sl),
        best_unit=best,
        assignment_feasible=bool(all(feas[a, u] for a, u in zip(axes, au, strict=True))),
        assignment_energy_J=float(sum(energy[a, u] for a, u in zip(axes, au, strict=True))),
        fewest=tuple(sorted({labels[u] for u in fu.units})) if fu else None,
        drawn=draw.drawn,
        held=tuple(sorted(draw.held)),
        rejected=tuple(errors),
    )


def _percentiles(x) -> dict[str, float | None]:
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    return {f"p{p:g}": (float(np.percentile(x, p)) if x.size else None) for p in PERCENTILES}


def _reasons(messages) -> dict[str, int]:
    """How often each kind of check failed (the message with its numbers as #)."""
    out: dict[str, int] = {}
    for m in messages:
        key = re.sub(r"-?\d[\d.e+-]*", "#", m.split(": ", 1)[-1])
        out[key] = out.get(key, 0) + 1
    return dict(sorted(out.items(), key=lambda kv: -kv[1])[:5])


def summarise(
    spec: StudySpec, samples: list[SampleResult], seed: int, asked: int | None = None,
    lost: str | None = None,
) -> dict:  # fmt: skip
    """The study's answer (probabilities over the valid samples, energy percentiles [J]).

    ``asked``: the samples asked for (default: those given); ``lost``: why the study
    stopped before all of them were scored — the result is then marked ``partial``
    (done, asked, why)."""
    asked = len(samples) if asked is None else asked
    partial = None
    if lost is not None or len(samples) < asked:
        partial = {"done": len(samples), "asked": asked, "why": lost or "not all scored"}
    samples = sorted(samples, key=lambda s: s.sample)
    ok = [s for s in samples if s.error is None]
    n = len(ok)

    def frac(flags) -> float | None:
        flags = list(flags)
        return float(np.mean(flags)) if flags else None

    pairs = []
    for k, label in enumerate(spec.shortlist):
        motor, reducer = label.split("+", 1)
        pairs.append(
            {
                "motor": motor,
                "reducer": reducer,
                "p_feasible": frac(s.unit_feasible[k] for s in ok),
                "p_best": frac(s.best_unit == label for s in ok),
                "energy_J": _percentiles([s.unit_energy_J[k] for s in ok]),
            }
        )
    counts: dict[int, int] = {}
    for s in ok:
        c = len(s.fewest) if s.fewest is not None else 0
        counts[c] = counts.get(c, 0) + 1
    drawn: dict[str, str] = {}
    held: set[str] = set()
    for s in samples:
        drawn.update(s.drawn)
        held.update(s.held)
    invalid = [s for s in samples if s.error is not None]
    return {
        "samples": len(samples),
        "asked": asked,
        "partial": partial,
        "valid_samples": n,
        "invalid_samples": len(samples) - n,
        "invalid_reasons": sorted({s.error for s in samples if s.error})[:5],
        "rejected_draws": sum(len(s.rejected) for s in samples),
        "attempts_per_sample": MAX_ATTEMPTS,
        "invalid_draws": sum(len(s.rejected) for s in invalid),
        "rejected_reasons": _reasons(r for s in samples for r in s.rejected),
        "seed": seed,
        "percentiles": list(PERCENTILES),
        "shortlist": pairs,
        "fewest_units": {
            "units": list(spec.units),
            "assignment": list(spec.assignment),
            "p_feasible": frac(s.assignment_feasible for s in ok),
            "p_best": frac(s.fewest == spec.units for s in ok),
            "energy_J": _percentiles([s.assignment_energy_J for s in ok if s.assignment_feasible]),
            "resolved_count": {str(c): counts[c] for c in sorted(counts)},
        },
        "drawn_rules": dict(sorted(drawn.items())),
        "held_rules": sorted(held),
    }


def uncertainty_study(
    problem: MachineProblem,
    n: int,
    seed: int = 0,
    scheduler: str | None = None,
    workers: int | None = None,
    progress=None,
    timeout_s: float = 10.0,
    **spec_kw,
) -> dict:
    """Run ``n`` samples on Dask (a local cluster, or the scheduler at ``scheduler``) and
    summarise them; ``spec_kw`` go to :func:`nominal_spec` (objective, top, count, …).
    ``timeout_s``: how long to wait for the scheduler and for a worker [s]. A study cut
    short (scheduler or workers lost) is summarised over the samples done and marked
    ``partial``; see :func:`study_failure`."""
    from mdsel.study.cluster import check_arguments, run_samples

    check_arguments(n, seed, workers, timeout_s)  # before the nominal answer's work
    spec = nominal_spec(problem, **spec_kw)
    samples = run_samples(
        score_sample, problem, spec, n, seed, scheduler, workers, progress, timeout_s
    )
    return summarise(spec, samples, seed, n, getattr(samples, "lost", None))


def study_failure(summary: dict) -> tuple[type[MdselError], str] | None:
    """Why a study's answer cannot be trusted, with the error class whose exit code the
    command gives (the report is still printed and written): no valid sample at all
    (:class:`InfeasibleError`, 6), or a study cut short (:class:`SolverError`, 7)."""
    part = summary.get("partial")
    if summary["valid_samples"] == 0 and summary["samples"] > 0:
        reasons = "; ".join(summary["rejected_reasons"]) or "; ".join(summary["invalid_reasons"])
        return InfeasibleError, (
            f"uncertainty: none of the {summary['samples']} samples is valid: each of their "
            f"{summary['attempts_per_sample']} draws failed the catalog checks ({reasons[:200]})"
        )
    if part is not None:
        return SolverError, (
            f"uncertainty: partial study, {part['done']} of {part['asked']} samples done: "
            f"{part['why']}"
        )
    return None


__all__ = [
    "SampleResult",
    "StudySpec",
    "drawn_problem",
    "nominal_spec",
    "score_sample",
    "study_failure",
    "summarise",
    "uncertainty_study",
    "valid_draw",
]
