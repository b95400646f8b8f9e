"""Stage 2: every commercial pair of a case scored exactly, shortlists, Pareto fronts."""

from __future__ import annotations

import numpy as np
import pandas as pd

from mdsel.exceptions import InputError
from mdsel.keys import closest
from mdsel.load.profile import Profile
from mdsel.model.limits import CHECK_OF_MARGIN, violations
from mdsel.objectives import OBJECTIVES
from mdsel.pairs.candidates import Candidates
from mdsel.pairs.evaluate import EvalSettings
from mdsel.pairs.fast import evaluate_fast
from mdsel.pairs.verdict import add_verdicts
from mdsel.results import PairViolations, Violation

OBJECTIVE_COLUMN = {name: o.column for name, o in OBJECTIVES.items()}
"""Objective name -> the result column it minimises (:data:`mdsel.objectives.OBJECTIVES`)."""


def objective_column(objective: str) -> str:
    """The result column of ``objective``; :class:`InputError` (closest named) if unknown."""
    if not isinstance(objective, str) or objective not in OBJECTIVE_COLUMN:
        raise InputError(
            f"objective {objective!r} is not one of {', '.join(OBJECTIVE_COLUMN)}"
            f"{closest(str(objective), OBJECTIVE_COLUMN)}"
        )
    return OBJECTIVE_COLUMN[objective]


def evaluate_all(
    profile: Profile,
    candidates: Candidates,
    settings: EvalSettings = EvalSettings(),  # noqa: B008 (frozen dataclass)
    progress=None,
) -> pd.DataFrame:
    """Every allowed pair (motor × reducer, direct drive included) scored exactly.

    The columns of :func:`~mdsel.pairs.evaluate.evaluate_pairs`, computed by
    :func:`mdsel.pairs.fast.evaluate_fast`: constraints in closed form, per-sample work only
    for pairs not proven infeasible. For pairs proven infeasible the energy columns that
    need the samples (``E_braking_J``; ``energy_J`` with regeneration "none", …) are NaN,
    "not computed"; margins and ``feasible`` are always computed.

    ``progress``: optional callable ``progress(done, total)`` (pairs settled so far).
    """
    im, ir = candidates.pairs()
    res = evaluate_fast(
        profile, candidates.motors, candidates.reducers, im, ir, settings, progress=progress
    )
    res["motor_family"] = candidates.motors["family"].to_numpy()[im]
    res["reducer_family"] = candidates.reducers["family"].to_numpy()[ir]
    add_verdicts(res, profile, candidates, settings, im, ir)  # "feasible within estimate error"
    return res


TIE_BREAK = ("energy_J", "I_drive_n_A")
"""Ties of the objective are ordered by energy, then by the drive's continuous current
(the smaller drive first, where drives are chosen with the pair: pairs differing only by
drive score alike when the drives' losses are the same). NaN (no drive chosen) sorts last;
rows still tied keep their candidate order (a stable sort)."""


def ranked(res: pd.DataFrame, col: str) -> pd.DataFrame:
    """``res`` sorted by ``col``, ties broken by :data:`TIE_BREAK` (the columns present)."""
    keys = [col, *(c for c in TIE_BREAK if c in res and c != col)]
    return res.sort_values(keys, kind="stable", na_position="last")


def shortlist(
    res: pd.DataFrame, objective: str = "energy", top: int = 10, optimum: float | None = None
) -> pd.DataFrame:
    """The best feasible pairs by ``objective``, with the gap to the theoretical optimum [%]."""
    col = OBJECTIVE_COLUMN[objective]
    ok = ranked(res[res["feasible"]], col).head(top).copy()
    if optimum is not None and np.isfinite(optimum) and optimum != 0:
        ok["gap_pct"] = (ok[col] - optimum) / abs(optimum) * 100.0
    else:
        ok["gap_pct"] = np.nan
    return ok


def nearest(res: pd.DataFrame, M_n: float, beta: float, top: int = 5) -> pd.DataFrame:
    """The pairs nearest the continuous optimum (M_n*, β*) in log distance."""
    d = np.hypot(np.log(res["M_n_Nm"] / M_n), np.log(res["beta"] / beta))
    return res.assign(distance=d).sort_values("distance").head(top)


def pareto(res: pd.DataFrame, x: str = "energy_J", y: str = "mass_kg") -> pd.DataFrame:
    """Feasible pairs not dominated in (x, y) (both minimised), sorted by x."""
    ok = res[res["feasible"]].sort_values([x, y])
    best = np.inf
    keep = []
    for i, v in zip(ok.index, ok[y].to_numpy(), strict=True):
        if v < best:
            keep.append(i)
            best = v
    return ok.loc[keep]


def pair_violations(res: pd.DataFrame) -> tuple[PairViolations, ...]:
    """Every pair's failed checks (:func:`mdsel.model.limits.violations`), for the record
    of a selection where nothing is feasible."""
    return tuple(
        PairViolations(r["motor"], r["reducer"], tuple(Violation(**v) for v in violations(r)))
        for r in res.to_dict("records")
    )


def binding(res: pd.DataFrame) -> dict[str, int]:
    """For infeasible pairs: how many fail each constraint."""
    out = {}
    for c in [c for c in res.columns if c in CHECK_OF_MARGIN]:
        n = int((res[c] < 0).sum())
        if n:
            out[CHECK_OF_MARGIN[c]] = n
    return out


__all__ = [
    "OBJECTIVE_COLUMN",
    "TIE_BREAK",
    "binding",
    "evaluate_all",
    "nearest",
    "objective_column",
    "pair_violations",
    "pareto",
    "ranked",
    "shortlist",
]
