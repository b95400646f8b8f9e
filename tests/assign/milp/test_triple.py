"""Fewest motor + gearbox + drive part numbers (mdsel.assign.milp.triple, issue 20):
a hand example and a brute force over every part set of small random machines."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from mdsel.assign.milp.triple import fewest_parts, tradeoff_parts
from mdsel.exceptions import InfeasibleError

# units: (motor, gearbox or None, drive)
UNITS = [
    ("M1", None, "D1"),  # axis 0: 1 J
    ("M1", None, "D2"),  # axis 1: 5 J
    ("M2", None, "D1"),  # axis 1: 2 J
    ("M1", "G1", "D1"),  # axis 1: 3 J
    ("M1", None, "D1"),  # axis 1: 10 J (the same parts as unit 0)
]
FEAS = np.array([[1, 0, 0, 0, 0], [0, 1, 1, 1, 1]], bool)
E = np.array([[1.0, 0, 0, 0, 0], [0, 5.0, 2.0, 3.0, 10.0]])


def test_hand_example():
    # axis 0 needs M1 and D1; axis 1 with no further part only through unit 4 (10 J):
    # 2 part numbers, 11 J. Any third part (D2, M2 or G1) lets axis 1 take 5, 2 or 3 J:
    # with at most 3, M2 (unit 2): 1 + 2 = 3 J
    r = fewest_parts(FEAS, E, UNITS)
    assert (r.count, r.assignment, r.energy_J) == (2, [0, 4], 11.0)
    assert r.motors == ["M1"] and r.reducers == [] and r.presolve["drives"] == ["D1"]
    r3 = fewest_parts(FEAS, E, UNITS, max_units=3)
    assert (r3.count, r3.assignment, r3.energy_J) == (3, [0, 2], 3.0)
    assert r3.motors == ["M1", "M2"]
    curve = tradeoff_parts(FEAS, E, UNITS)
    assert [(p.max_units, p.energy_J) for p in curve] == [(2, 11.0), (3, 3.0)]
    with pytest.raises(InfeasibleError, match="least possible is 2"):
        fewest_parts(FEAS, E, UNITS, max_units=1)


def _brute(feas, energy, units):
    names = sorted({(k, n) for u in units for k, n in enumerate(u) if n is not None})
    best: dict[int, float] = {}
    for r in range(len(names) + 1):
        for subset in itertools.combinations(names, r):
            s = set(subset)
            ok = np.array(
                [all((k, n) in s for k, n in enumerate(u) if n is not None) for u in units]
            )
            c = np.where(feas & ok[None, :], energy, np.inf).min(axis=1)
            if np.isfinite(c).all():
                best[r] = min(best.get(r, np.inf), float(c.sum()))
    k_min = min(best)
    return k_min, best[k_min]


@pytest.mark.parametrize("seed", range(6))
def test_matches_brute_force(seed):
    rng = np.random.default_rng(seed)
    n_axes, n_units = 3, 9
    units = [
        (f"M{rng.integers(3)}", None if rng.random() < 0.3 else f"G{rng.integers(2)}",
         f"D{rng.integers(3)}")
        for _ in range(n_units)
    ]  # fmt: skip
    feas = rng.random((n_axes, n_units)) < 0.5
    feas[:, 0] = True  # every axis covered
    energy = rng.uniform(1.0, 10.0, (n_axes, n_units))
    k_min, e_min = _brute(feas, energy, units)
    r = fewest_parts(feas, energy, units)
    assert r.count == k_min
    assert r.energy_J == pytest.approx(e_min, rel=1e-6)
