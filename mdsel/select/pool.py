"""Stage 2 over a whole component pool: every motor × gearbox (× direct drive) pair of a
problem scored on every axis in chunks, keeping only the pairs feasible on some axis.

A pool of ~800 real motors and ~1,900 gearbox ratios gives ~1.5 million pairs per axis.
Their full result tables (~45 columns) would take ~0.5 GB per axis, and nearly all of them
are infeasible: a unit feasible on no axis is in no answer of a machine (not the common
unit, not the fewest-units assignment, not an axis's best pair), so dropping it changes
none of them. :func:`pool_stage2` scores the pairs chunk by chunk with
:func:`mdsel.pairs.fast.evaluate_fast` (closed-form pruning, ``prune_all``: quadratic-law
motors too), keeps the chunk's feasible pairs and their counts, and returns the problem
with its candidates restricted to them (``Candidates.compat``); the stages after it score
only those. Memory is bounded by the chunk (``chunk_pairs`` pairs × the samples of one
axis per intermediate array, ``EvalSettings.chunk_values``) plus one boolean per pair.

Chunks are independent: ``mapper`` may run them elsewhere (a Dask cluster,
:mod:`mdsel.study.stage2`); :func:`score_chunk` is the module-level scorer it sends.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from mdsel.model.limits import active_limits
from mdsel.model.pair import MOTOR_KEYS, REDUCER_KEYS, EvalSettings, limit_columns
from mdsel.pairs.evaluate import gather
from mdsel.pairs.fast import BAND, evaluate_fast
from mdsel.pairs.stage2 import objective_column
from mdsel.select.problem import AxisProblem, MachineProblem

CHUNK_PAIRS = 200_000
"""Pairs per chunk of the whole-pool stage 2 (about 60 MB per axis and chunk)."""
COUNTS = ("pairs", "pruned", "survivors", "exact", "feasible")


@dataclass(frozen=True)
class PoolData:
    """What every chunk needs (sent once to each worker): the axes' profiles, the
    candidate tables, the pairs and the model settings."""

    profiles: tuple
    motors: pd.DataFrame
    reducers: pd.DataFrame
    im: np.ndarray
    ir: np.ndarray
    settings: EvalSettings
    chunk_pairs: int = CHUNK_PAIRS
    value_col: str = "energy_J"  # the objective's column (select/problem objective_column)

    @property
    def n_chunks(self) -> int:
        return max(1, -(-self.im.size // self.chunk_pairs))


@dataclass(frozen=True)
class PoolChunk:
    """One chunk scored: ``sample`` its index (the name :mod:`mdsel.study.cluster` sorts
    by), ``keep`` the positions (in the chunk) of the pairs feasible on some axis,
    ``counts`` per axis the pairs, pruned, survivors, exact and feasible."""

    sample: int
    keep: np.ndarray
    counts: tuple[tuple[int, ...], ...]
    energy: np.ndarray  # (axes, kept) [J], +inf where infeasible on that axis
    value: np.ndarray  # (axes, kept) the objective's column, +inf where infeasible
    cpu_s: float = 0.0


def _torque_free_ok(profile, m: dict, r: dict, settings: EvalSettings) -> np.ndarray:
    """Pairs not ruled out by a check that needs no torque (speeds, gearbox speed ratings,
    the inertia ratio: the model's :func:`~mdsel.model.pair.limit_columns`): a pair that
    violates one beyond the fast path's band is infeasible there too (it would be pruned
    after its peak torque over the hull was computed, the costly part on a pool)."""
    cols = limit_columns(profile, m, r, m["k_t1"].size, settings.inertia_ratio_max)
    ok = np.ones(m["k_t1"].size, dtype=bool)
    with np.errstate(invalid="ignore"):
        for c in active_limits(settings.thermal).values():
            if c.value not in cols or c.limit not in cols:
                continue  # a torque, current or energy check: the fast path's
            v, lim = np.asarray(cols[c.value], float), np.asarray(cols[c.limit], float)
            band = BAND * (np.abs(lim) + np.abs(v))
            ok &= ~(lim - v < -np.where(np.isfinite(band), band, 0.0))
    return ok


def score_chunk(data: PoolData, spec=None, seed: int = 0, k: int = 0) -> PoolChunk:
    """Chunk ``k`` of ``data`` scored on every axis (the signature of a
    :func:`mdsel.study.cluster.run_samples` scorer; ``spec`` and ``seed`` unused)."""
    tic = time.process_time()
    lo = k * data.chunk_pairs
    im, ir = data.im[lo : lo + data.chunk_pairs], data.ir[lo : lo + data.chunk_pairs]
    counts: list[tuple[int, ...]] = []
    feas: list[np.ndarray] = []
    energy: list[np.ndarray] = []
    value: list[np.ndarray] = []
    m = gather(data.motors, MOTOR_KEYS, im)
    r = gather(data.reducers, REDUCER_KEYS, ir)
    for prof in data.profiles:
        st: dict = {}
        sel = np.flatnonzero(_torque_free_ok(prof, m, r, data.settings))
        if not sel.size:  # the fast path needs pairs: none left, none feasible
            sel = np.arange(min(1, im.size))
        res = evaluate_fast(
            prof, data.motors, data.reducers, im[sel], ir[sel], data.settings, stats=st,
            prune_all=True,
        )  # fmt: skip
        f = np.zeros(im.size, dtype=bool)
        f[sel] = res["feasible"].to_numpy(bool)
        feas.append(f)
        for out, col in ((energy, "energy_J"), (value, data.value_col)):
            v = np.full(im.size, np.inf)
            v[sel] = res[col].to_numpy(float)
            out.append(np.where(f, v, np.inf))
        st["pairs"], st["pruned"] = im.size, st.get("pruned", 0) + im.size - sel.size
        counts.append(tuple(int(st.get(c, 0)) for c in COUNTS))
    keep = np.flatnonzero(np.any(feas, axis=0))
    E, V = np.stack(energy)[:, keep], np.stack(value)[:, keep]
    return PoolChunk(k, keep, tuple(counts), E, V, time.process_time() - tic)


def local_map(score, data: PoolData, progress=None) -> list[PoolChunk]:
    """Every chunk in this process, in order."""
    out = []
    for k in range(data.n_chunks):
        out.append(score(data, None, 0, k))
        if progress is not None:
            progress(k + 1, data.n_chunks)
    return out


def reduce_units(energy: np.ndarray, value: np.ndarray, objective: str, top: int):
    """Which of the units feasible on some axis (columns of ``energy``/``value``, axes ×
    units, +inf where infeasible) a machine's answers can use: the units no other unit
    dominates (:func:`mdsel.assign.milp.presolve.dominated_columns`: exact for the fewest
    distinct units, at any cap, hence for the trade-off), and, by the objective
    (``value``), each axis's best ``top`` and the best ``top`` common units (sum over the
    axes for energy, else the largest), so that the shortlists are those of the whole
    pool. Returns a boolean mask over the units."""
    from mdsel.assign.milp.presolve import dominated_columns

    keep = ~dominated_columns(energy, np.ones(energy.shape[1]))
    for row in value:
        best = np.argsort(row, kind="stable")[:top]
        keep[best[np.isfinite(row[best])]] = True  # feasible ones only
    common = np.isfinite(value).all(axis=0)
    total = value.sum(axis=0) if objective == "energy" else value.max(axis=0)
    keep[np.argsort(np.where(common, total, np.inf), kind="stable")[: min(top, common.sum())]] = (
        True
    )
    return keep & np.isfinite(energy).any(axis=0)


def pool_stage2(
    problem: MachineProblem | AxisProblem,
    mapper=None,
    chunk_pairs: int = CHUNK_PAIRS,
    progress=None,
    objective: str | None = None,
    top: int | None = None,
):
    """``problem`` with its candidate pairs restricted to those feasible on some axis,
    and the record of the pass.

    Parameters
    ----------
    problem : a machine or one axis
    mapper : ``mapper(score_chunk, data, progress)`` -> list of :class:`PoolChunk`, e.g.
        a Dask cluster's (:func:`mdsel.study.stage2.dask_mapper`); None: this process
    chunk_pairs : pairs per chunk
    progress : ``progress(done, total)`` over the chunks
    objective : the objective whose column ranks the shortlists (default the problem's)
    top : with a value, only the units a machine's answers can use are kept, not every
        feasible one (:func:`reduce_units`; exact for the fewest distinct *units*); None:
        every unit feasible on some axis

    Returns
    -------
    (problem, dict)
        The restricted problem, and the counts: ``pairs`` (per axis), ``pruned`` (closed
        form), ``scored`` (per sample: survivors + exact), ``feasible`` per axis,
        ``feasible_units`` (feasible on some axis), ``kept`` (those, or with ``top`` those
        :func:`reduce_units` keeps; when none is, the direct-drive pairs, or the
        first 1,000, so that the report can say why), ``chunks``, ``chunk_pairs``, ``cpu_s`` (the
        chunks' CPU time, wherever they ran) and ``wall_s``.
    """
    tic = time.perf_counter()
    cand = problem.candidates
    axes = problem.axes if isinstance(problem, MachineProblem) else (problem.axis,)
    im, ir = cand.pairs()
    objective = objective or problem.objective
    data = PoolData(
        tuple(a.profile for a in axes), cand.motors, cand.reducers, im, ir,
        problem.settings, int(chunk_pairs), objective_column(objective),
    )  # fmt: skip
    chunks = (mapper or local_map)(score_chunk, data, progress)
    chunks = sorted(chunks, key=lambda c: c.sample)
    if [c.sample for c in chunks] != list(range(data.n_chunks)):
        raise RuntimeError("the whole-pool stage 2 lost chunks")  # mappers return every chunk
    keep = np.concatenate([c.keep + c.sample * data.chunk_pairs for c in chunks])
    feasible_units = int(keep.size)
    if top is not None and keep.size:
        E = np.concatenate([c.energy for c in chunks], axis=1)
        V = np.concatenate([c.value for c in chunks], axis=1)
        keep = keep[reduce_units(E, V, objective, top)]
    if not keep.size:  # nothing drives any axis: the direct-drive pairs carry the report
        keep = np.flatnonzero(cand.reducers.index.to_numpy()[ir] == "direct")
        keep = keep if keep.size else np.arange(min(im.size, 1000))
    compat = np.zeros((len(cand.motors), len(cand.reducers)), dtype=bool)
    compat[im[keep], ir[keep]] = True
    total = np.sum([c.counts for c in chunks], axis=0)  # (axes, COUNTS)
    col = {c: total[:, i].tolist() for i, c in enumerate(COUNTS)}
    stats = {
        "pairs": col["pairs"],
        "pruned": col["pruned"],
        "scored": [s + e for s, e in zip(col["survivors"], col["exact"], strict=True)],
        "feasible": col["feasible"],
        "feasible_units": feasible_units,
        "kept": int(keep.size),
        "chunks": data.n_chunks,
        "chunk_pairs": data.chunk_pairs,
        "cpu_s": float(sum(c.cpu_s for c in chunks)),
        "wall_s": time.perf_counter() - tic,
    }
    return replace(problem, candidates=replace(cand, compat=compat)), stats


__all__ = [
    "CHUNK_PAIRS", "PoolChunk", "PoolData", "local_map", "pool_stage2", "reduce_units",
    "score_chunk",
]  # fmt: skip
