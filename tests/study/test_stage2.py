"""The whole-pool stage 2 on Dask (mdsel/study/stage2.py): the same chunks, the same units."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

pytest.importorskip("distributed")

from mdsel.case import load_case
from mdsel.select.pool import pool_stage2
from mdsel.study.stage2 import dask_mapper

CASES = Path(__file__).resolve().parents[2] / "cases"


def test_dask_chunks_keep_the_units_of_the_local_run():
    problem = load_case(CASES / "winch_phase_2000.yaml").machine_problem()
    problem = replace(problem, optimizer=replace(problem.optimizer, stage2="feasible"))
    local, st_local = pool_stage2(problem, chunk_pairs=40, top=3)
    done = []
    remote, st = pool_stage2(
        problem, dask_mapper(workers=1), chunk_pairs=40, top=3,
        progress=lambda d, n: done.append((d, n)),
    )  # fmt: skip
    assert (remote.candidates.compat == local.candidates.compat).all()
    for k in ("pairs", "pruned", "scored", "feasible", "kept", "chunks"):
        assert st[k] == st_local[k]
    assert done[-1] == (st["chunks"], st["chunks"])
