"""The whole-pool stage 2 (:func:`mdsel.select.pool.pool_stage2`) on Dask: the same
``--scheduler`` (or local cluster, ``--workers``) as the uncertainty study.

The chunks of pairs are the "samples" of :func:`mdsel.study.cluster.run_samples`: the pool
(profiles, candidate tables, pairs) is scattered to every worker once, each task scores one
chunk on every axis with :func:`mdsel.select.pool.score_chunk` and returns the positions of
its feasible pairs and its counts, a few kilobytes. A chunk lost with its worker is
resubmitted as a sample is; a study cut short (the scheduler lost, no worker left) is a
:class:`~mdsel.exceptions.SolverError`, since a pool with chunks missing has no answer.
"""

from __future__ import annotations

from mdsel.exceptions import SolverError
from mdsel.select.pool import PoolData
from mdsel.study.cluster import CONNECT_TIMEOUT_S, run_samples


def dask_mapper(scheduler: str | None = None, workers: int | None = None, timeout_s=None):
    """A ``mapper`` for :func:`mdsel.select.pool.pool_stage2` running the chunks on Dask:
    at ``scheduler`` (an address), else on a local cluster of ``workers`` processes."""
    timeout = CONNECT_TIMEOUT_S if timeout_s is None else timeout_s

    def mapper(score, data: PoolData, progress=None) -> list:
        out = run_samples(
            score, data, None, data.n_chunks, 0, scheduler, workers, progress, timeout
        )
        if out.partial:
            raise SolverError(
                f"whole-pool stage 2: {len(out)} of {data.n_chunks} chunks done: {out.lost}"
            )
        return list(out)

    return mapper


__all__ = ["dask_mapper"]
