"""design_pool against brute-force enumeration of every stocked part set."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from mdsel.assign.pool import MachineDemand, design_pool
from mdsel.exceptions import InfeasibleError, InputError


def random_machine(rng, name, n_axes, n_units, motors, reducers):
    feasible = rng.random((n_axes, n_units)) < 0.5
    for a in np.flatnonzero(~feasible.any(axis=1)):
        feasible[a, rng.integers(n_units)] = True
    energy = np.round(rng.uniform(1, 10, (n_axes, n_units)), 2)
    return MachineDemand(
        name=name,
        weight=float(rng.integers(1, 100)),
        feasible=feasible,
        energy=energy,
        unit_motor=[motors[i] for i in rng.integers(len(motors), size=n_units)],
        unit_reducer=[
            None if rng.random() < 0.3 else reducers[i]
            for i in rng.integers(len(reducers), size=n_units)
        ],
    )


def enumerate_pools(machines, max_parts=None, max_motors=None, max_reducers=None):
    """Least weighted energy over every part set within the caps (None: none covers)."""
    motors = sorted({m for d in machines for m in d.unit_motor})
    reducers = sorted({r for d in machines for r in d.unit_reducer if r is not None})
    best = None
    for nm in range(len(motors) + 1):
        for nr in range(len(reducers) + 1):
            if (
                (max_parts is not None and nm + nr > max_parts)
                or (max_motors is not None and nm > max_motors)
                or (max_reducers is not None and nr > max_reducers)
            ):
                continue
            for ms in itertools.combinations(motors, nm):
                for rs in itertools.combinations(reducers, nr):
                    total = 0.0
                    for d in machines:
                        ok = np.array(
                            [
                                m in ms and (r is None or r in rs)
                                for m, r in zip(d.unit_motor, d.unit_reducer, strict=True)
                            ]
                        )
                        e = np.where(d.feasible & ok[None, :], d.energy, np.inf).min(axis=1)
                        total += d.weight * e.sum()
                    if np.isfinite(total) and (best is None or total < best):
                        best = total
    return best


def two_machines(seed):
    rng = np.random.default_rng(seed)
    motors, reducers = ["M1", "M2", "M3", "M4"], ["G1", "G2", "G3"]
    return [
        random_machine(rng, "packer", 4, 6, motors, reducers),
        random_machine(rng, "wrapper", 3, 5, motors[1:], reducers),
    ]


@pytest.mark.parametrize("seed", range(4))
def test_pool_matches_enumeration(seed):
    machines = two_machines(seed)
    least = next(k for k in range(1, 8) if enumerate_pools(machines, k) is not None)
    with pytest.raises(InfeasibleError, match=f"the least is {least}"):
        design_pool(machines, least - 1)
    for K in range(least, least + 3):
        res = design_pool(machines, K)
        assert res.optimal, res.solver_status
        assert res.n_parts <= K
        assert res.weighted_energy_J == pytest.approx(enumerate_pools(machines, K), rel=1e-6)
        # every axis uses a feasible unit made of stocked parts, and the energies add up
        total = 0.0
        for d in machines:
            u = np.asarray(res.unit_index[d.name])
            assert d.feasible[np.arange(len(u)), u].all()
            for m, r in res.assignment[d.name].values():
                assert m in res.motors and (r is None or r in res.reducers)
            total += d.weight * d.energy[np.arange(len(u)), u].sum()
        assert total == pytest.approx(res.weighted_energy_J)


def test_pool_motor_and_reducer_caps():
    machines = two_machines(1)
    for max_m, max_r in [(1, 2), (2, 1), (2, 0), (3, 1)]:
        ref = enumerate_pools(machines, max_motors=max_m, max_reducers=max_r)
        if ref is None:
            with pytest.raises(InfeasibleError, match="needs at least"):
                design_pool(machines, None, max_motors=max_m, max_reducers=max_r)
            continue
        res = design_pool(machines, None, max_motors=max_m, max_reducers=max_r)
        assert len(res.motors) <= max_m and len(res.reducers) <= max_r
        assert res.weighted_energy_J == pytest.approx(ref, rel=1e-6)


def test_pool_without_caps_is_each_axis_best():
    machines = two_machines(2)
    res = design_pool(machines, None)
    assert res.solver_status == ["energy: closed_form"]
    expected = sum(
        d.weight * np.where(d.feasible, d.energy, np.inf).min(axis=1).sum() for d in machines
    )
    assert res.weighted_energy_J == pytest.approx(expected)


def test_docstring_example_volumes_decide():
    packer = MachineDemand(
        "packer",
        1000,
        np.array([[True, True], [True, False]]),
        np.array([[5.0, 3.0], [4.0, 0.0]]),
        ["M1", "M2"],
        [None, "G10"],
        axis_names=["feed", "cutter"],
    )
    palletiser = MachineDemand(
        "palletiser", 10, np.array([[True]]), np.array([[20.0]]), ["M1"], [None]
    )
    one = design_pool([packer, palletiser], 1)
    assert (one.motors, one.reducers, one.weighted_energy_J) == (["M1"], [], 9200.0)
    assert one.machine_energy_J == {"packer": 9.0, "palletiser": 20.0}
    two = design_pool([packer, palletiser], 2)  # M2 alone cannot drive the cutter
    assert two.weighted_energy_J == 9200.0 and two.n_parts == 1
    three = design_pool([packer, palletiser], 3)
    assert three.assignment["packer"] == {"feed": ("M2", "G10"), "cutter": ("M1", None)}
    assert three.weighted_energy_J == 7200.0


def test_pool_input_errors():
    d = MachineDemand(
        "m", 1, np.array([[True], [False]]), np.ones((2, 1)), ["M1"], [None], axis_names=["x", "z"]
    )
    with pytest.raises(InfeasibleError, match=r"machine 'm': axes \['z'\]"):
        design_pool([d], 2)
    ok = MachineDemand("m", 1, np.ones((1, 1), bool), np.ones((1, 1)), ["M1"], [None])
    with pytest.raises(InputError, match="unique"):
        design_pool([ok, ok], 2)
    with pytest.raises(InputError, match="weight"):
        design_pool([MachineDemand("w", -1, ok.feasible, ok.energy, ["M1"], [None])], 2)
    with pytest.raises(InputError, match="max_parts"):
        design_pool([ok], -1)
