"""Inputs, columns and part indexing shared by the machine MILP and the component pool.

A *column* is a group of candidate units merged by what is counted; a *part* (group ``g``)
is what is stocked: a unit, a motor or a reducer. Every column needs at most two parts,
``p1`` and ``p2`` (-1: none). :func:`part_index` numbers motors then reducers the same way
for :mod:`mdsel.assign.milp` and :mod:`mdsel.assign.pool`.
"""

from __future__ import annotations

import difflib
from collections.abc import Hashable, Sequence
from dataclasses import dataclass, field
from typing import Literal, cast

import numpy as np

from mdsel.exceptions import InputError

Count = Literal["units", "motors", "reducers", "parts"]
COUNTS: tuple[str, ...] = ("units", "motors", "reducers", "parts")

MOTOR, REDUCER = 0, 1  # part kinds, for caps on motors and reducers separately


def check_matrices(feasible, energy, unit_motor, unit_reducer, weights, where):
    feasible = np.asarray(feasible)
    if feasible.ndim != 2:
        raise InputError(
            f"feasible must be a 2-D axes × units matrix, got {feasible.ndim}-D", where
        )
    if feasible.dtype != bool:
        if not np.isin(feasible, (0, 1)).all():
            raise InputError("feasible must be boolean (or 0/1)", where)
        feasible = feasible.astype(bool)
    energy = np.asarray(energy, dtype=float)
    if energy.shape != feasible.shape:
        raise InputError(f"energy has shape {energy.shape}, feasible {feasible.shape}", where)
    n_axes, n_units = feasible.shape
    bad = feasible & ~np.isfinite(energy)
    if bad.any():
        a, u = np.argwhere(bad)[0]
        raise InputError(
            f"energy[{a}, {u}] = {energy[a, u]} is not finite on a feasible pair", where
        )
    unit_motor = list(unit_motor)
    unit_reducer = list(unit_reducer)
    if len(unit_motor) != n_units or len(unit_reducer) != n_units:
        raise InputError(
            f"unit_motor ({len(unit_motor)}) and unit_reducer "
            f"({len(unit_reducer)}) must name all {n_units} units",
            where,
        )
    if any(m is None for m in unit_motor):
        raise InputError("every unit needs a motor name (unit_motor has None)", where)
    if weights is None:
        weights = np.ones(n_axes)
    else:
        weights = np.asarray(weights, dtype=float)
        if weights.shape != (n_axes,):
            raise InputError(
                f"weights must have one value per axis ({n_axes}), got shape {weights.shape}", where
            )
        if not (np.isfinite(weights).all() and (weights >= 0).all()):
            raise InputError("weights must be finite and >= 0", where)
    return feasible, energy, unit_motor, unit_reducer, weights


def check_count(count: str) -> Count:
    """``count`` itself, once it is one of :data:`COUNTS` (else :class:`InputError`)."""
    if count not in COUNTS:
        close = difflib.get_close_matches(str(count), COUNTS, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise InputError(f"count={count!r} is not one of {', '.join(COUNTS)}{hint}")
    return cast(Count, count)  # checked against COUNTS, the values of Count, just above


def check_cap(value, name):
    if value is None:
        return None
    if isinstance(value, bool) or int(value) != value or value < 0:
        raise InputError(f"{name} must be a non-negative integer or None, got {value!r}")
    return int(value)


def collapse(feasible, energy, keys: Sequence):
    """Merge the units that share a key: per axis keep the cheapest feasible one.

    Exact for any count whose parts are a function of the key: two units with the same key
    use the same parts, so an axis assigned one of them may always take the cheaper (ties:
    the lower unit index). Returns ``(key_list, E, unit)`` with ``E[a, c] = +inf`` where no
    unit of key ``c`` is feasible on axis ``a`` and ``unit[a, c]`` the unit realising it (-1).
    """
    n_axes, n_units = feasible.shape
    key_list: list = []
    index: dict = {}
    col_of_unit = np.empty(n_units, dtype=np.int64)
    for u, k in enumerate(keys):
        if k not in index:
            index[k] = len(key_list)
            key_list.append(k)
        col_of_unit[u] = index[k]
    e_hat = np.where(feasible, energy, np.inf)
    if len(key_list) == n_units:  # nothing shared: column c is unit order[c]
        order = np.argsort(col_of_unit, kind="stable")
        e_col = e_hat[:, order]
        unit = np.where(np.isfinite(e_col), order[None, :], -1)
        return key_list, e_col, unit
    order = np.argsort(col_of_unit, kind="stable")  # units by column, index order kept
    starts = np.flatnonzero(np.r_[True, np.diff(col_of_unit[order]) != 0])
    e_sorted = e_hat[:, order]
    e_col = np.minimum.reduceat(e_sorted, starts, axis=1)
    unit = np.full((n_axes, len(key_list)), -1, dtype=np.int64)
    ends = np.r_[starts[1:], n_units]
    for c, (s, t) in enumerate(zip(starts, ends, strict=True)):
        first = np.argmin(e_sorted[:, s:t], axis=1)  # first minimum = lowest unit index
        unit[:, c] = np.where(np.isfinite(e_col[:, c]), order[s + first], -1)
    return key_list, e_col, unit


@dataclass
class Structure:
    """Candidates merged into columns over the covered axes (rows), and their parts."""

    cost: np.ndarray  # (n, C) weighted energy [J], +inf where infeasible
    unit: np.ndarray  # (n, C) unit realising (row, column), -1 where infeasible
    p1: np.ndarray  # (C,) first part of the column (-1: none)
    p2: np.ndarray  # (C,) second part of the column (-1: none)
    group_kind: np.ndarray  # (G,) MOTOR or REDUCER
    group_name: list  # (G,) part names
    stats: dict = field(default_factory=dict)
    #: columns the count stage needs (None: all); see ``presolve.presolve``
    count_columns: np.ndarray | None = None

    @property
    def n_groups(self) -> int:
        return len(self.group_kind)

    @property
    def exclusive(self) -> bool:
        """Every column uses at most one part, and no part serves two columns."""
        used = self.p1[self.p1 >= 0]
        return bool((self.p2 < 0).all() and len(np.unique(used)) == len(used))

    def drop_columns(self, drop: np.ndarray) -> None:
        keep = ~drop
        self.cost, self.unit = self.cost[:, keep], self.unit[:, keep]
        self.p1, self.p2 = self.p1[keep], self.p2[keep]
        if self.count_columns is not None:
            self.count_columns = self.count_columns[keep]

    def for_count(self) -> Structure:
        """The columns the count stage needs, over the same parts (group numbering kept)."""
        if self.count_columns is None:
            return self
        k = self.count_columns
        return Structure(
            self.cost[:, k],
            self.unit[:, k],
            self.p1[k],
            self.p2[k],
            self.group_kind,
            self.group_name,
        )

    def enabled(self, open_groups: np.ndarray) -> np.ndarray:
        """Columns whose parts are all stocked."""
        og = np.r_[open_groups.astype(bool), True]  # index -1 → "no part needed"
        return og[self.p1] & og[self.p2]

    def best_columns(self, open_groups: np.ndarray) -> np.ndarray:
        """Per row the cheapest enabled column (-1 if none): the exact inner problem once the
        parts are fixed; ties go to the lowest column (lowest unit index)."""
        c = np.where(self.enabled(open_groups)[None, :], self.cost, np.inf)
        best = np.argmin(c, axis=1) if c.shape[1] else np.zeros(c.shape[0], np.int64)
        ok = np.isfinite(c[np.arange(c.shape[0]), best]) if c.shape[1] else best < 0
        return np.where(ok, best, -1)


def structure_for(count, feasible, energy, weights, unit_motor, unit_reducer) -> Structure:
    """Columns and parts for one machine and one count kind (feasible/energy: covered rows)."""
    n_units = feasible.shape[1]
    keys: Sequence[Hashable]
    if count == "units":
        keys = list(range(n_units))
    elif count == "motors":
        keys = unit_motor
    elif count == "reducers":
        keys = unit_reducer
    else:
        keys = list(zip(unit_motor, unit_reducer, strict=True))
    key_list, e_col, col_unit = collapse(feasible, energy, keys)
    cost = weights[:, None] * e_col  # w >= 0; inf stays inf (w = 0 gives nan: fixed below)
    cost[~np.isfinite(e_col)] = np.inf
    n_col = len(key_list)
    p2 = np.full(n_col, -1, dtype=np.int64)
    if count == "parts":
        p1, p2, kind, names = part_index(key_list)
    elif count == "reducers":  # the direct-drive column needs no part
        names = [k for k in key_list if k is not None]
        g = {r: i for i, r in enumerate(names)}
        p1 = np.array([g[k] if k is not None else -1 for k in key_list], dtype=np.int64)
        kind = np.full(len(names), REDUCER)
    else:
        p1 = np.arange(n_col, dtype=np.int64)
        kind = np.full(n_col, MOTOR)
        names = key_list
    return Structure(cost, col_unit, p1, p2, kind, list(names))


def part_index(keys: Sequence[tuple[str, str | None]]):
    """Parts of (motor, reducer) columns: motors first, then reducers, each sorted by name.

    Returns ``(p1, p2, kind, names)``: per column its motor part and its reducer part (-1 for
    direct drive), per part its kind (``MOTOR``/``REDUCER``) and name. The one numbering of
    parts for :func:`structure_for` ("parts") and the component pool."""
    motors = sorted({k[0] for k in keys})
    reducers = sorted({k[1] for k in keys if k[1] is not None})
    gm = {m: i for i, m in enumerate(motors)}
    gr = {r: len(motors) + i for i, r in enumerate(reducers)}
    p1 = np.array([gm[m] for m, _ in keys], dtype=np.int64)
    p2 = np.array([gr[r] if r is not None else -1 for _, r in keys], dtype=np.int64)
    kind = np.r_[np.full(len(motors), MOTOR), np.full(len(reducers), REDUCER)].astype(np.int64)
    return p1, p2, kind, [*motors, *reducers]
