"""The whole-pool stage 2 (mdsel/select/pool.py): the reduction keeps every answer."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from mdsel.assign.milp import fewest_units, tradeoff
from mdsel.case import load_case
from mdsel.select.machine import solve_machine
from mdsel.select.pool import local_map, pool_stage2, reduce_units

CASES = __import__("pathlib").Path(__file__).resolve().parents[2] / "cases"


def _machine(seed: int, n_axes: int = 4, n_units: int = 60):
    rng = np.random.default_rng(seed)
    feas = rng.random((n_axes, n_units)) < 0.35
    energy = np.where(feas, rng.uniform(1.0, 10.0, (n_axes, n_units)), np.inf)
    return feas, energy


@pytest.mark.parametrize("seed", range(6))
def test_the_reduced_units_give_the_same_fewest_units_and_tradeoff(seed):
    feas, energy = _machine(seed)
    feas[:, 0] = True  # every axis covered
    energy[:, 0] = np.where(np.isinf(energy[:, 0]), 9.5, energy[:, 0])
    keep = reduce_units(energy, energy, "energy", 3)
    assert keep.sum() < feas.any(axis=0).sum()  # something was dropped
    names = [f"u{u}" for u in range(feas.shape[1])]
    full = fewest_units(feas, np.where(feas, energy, 0.0), names, [None] * len(names))
    idx = np.flatnonzero(keep)
    sub = fewest_units(
        feas[:, idx], np.where(feas, energy, 0.0)[:, idx], [names[i] for i in idx],
        [None] * idx.size,
    )  # fmt: skip
    assert sub.count == full.count
    assert sub.energy_J == pytest.approx(full.energy_J, rel=1e-12)
    tf = tradeoff(feas, np.where(feas, energy, 0.0), names, [None] * len(names))
    ts = tradeoff(
        feas[:, idx], np.where(feas, energy, 0.0)[:, idx], [names[i] for i in idx],
        [None] * idx.size,
    )  # fmt: skip
    assert [p.energy_J for p in ts] == pytest.approx([p.energy_J for p in tf], rel=1e-12)


def test_reduce_units_keeps_the_shortlists():
    # axis 0: units 0..4 feasible with energies 5, 4, 3, 2, 1; unit 5 feasible on both
    energy = np.full((2, 6), np.inf)
    energy[0, :5] = [5.0, 4.0, 3.0, 2.0, 1.0]
    energy[:, 5] = [6.0, 1.0]
    keep = reduce_units(energy, energy, "energy", 2)
    # undominated: 4 (best on axis 0), 5 (the only one on axis 1); top 2 of axis 0: 4, 3
    assert keep.tolist() == [False, False, False, True, True, True]


@pytest.fixture(scope="module")
def winch():
    return load_case(CASES / "winch_phase_2000.yaml").machine_problem()


def test_pool_stage2_counts_and_kept_pairs(winch):
    problem = replace(winch, optimizer=replace(winch.optimizer, stage2="feasible"))
    small, st = pool_stage2(problem, chunk_pairs=50)
    n = winch.candidates.n_pairs
    assert st["pairs"] == [n] and st["chunks"] == -(-n // 50)
    assert st["pruned"][0] + st["scored"][0] == n
    full = solve_machine(winch)
    feasible = int(full.frames[0]["feasible"].sum())
    assert st["feasible"] == [feasible] == [st["feasible_units"]]
    assert small.candidates.n_pairs == st["kept"] == feasible  # top=None: every feasible


def test_a_pool_case_gives_the_answers_of_the_plain_path(winch):
    pooled = replace(
        winch, optimizer=replace(winch.optimizer, stage2="feasible", continuous="best")
    )
    a, b = solve_machine(winch), solve_machine(pooled, stage2_map=local_map)
    assert b.common_unit.commercial == a.common_unit.commercial
    assert b.fewest_units.units == a.fewest_units.units
    assert b.fewest_units.energy_J == a.fewest_units.energy_J
    assert [p.energy_J for p in b.tradeoff] == [p.energy_J for p in a.tradeoff]
    assert [r.motor for r in b.shortlist] == [r.motor for r in a.shortlist][: len(b.shortlist)]
    assert b.pool["kept"] <= b.pool["feasible_units"] and a.pool is None
    assert len(b.optima) == 1  # continuous "best": the common unit's families only
