"""Load profiles read from CSV files.

One row per sample, units in the column names:

==========================  =========  ============================================
column                      required   meaning
==========================  =========  ============================================
``t_s``                     yes        time [s], strictly increasing
``omega_l_rad_s``           one of     load-shaft speed ω_l [rad/s] ...
``n_l_rpm``                 the two    ... or the same in rpm
``omega_l_dot_rad_s2``      no         acceleration ω̇_l [rad/s²]; if missing, the speed
                                       is differentiated (``np.gradient``, periodic
                                       at the ends for a periodic profile) and
                                       ``Profile.source`` says so
``L_Nm``                    yes        load torque at the reducer output [N·m]
==========================  =========  ============================================

Lines starting with ``#`` and blank lines are skipped; any other column is an error (a
misspelled ``omega_l_dot_rad_s2`` must not silently become a differentiated speed). The
file must hold at least two samples. If ``t[0] ≠ 0`` the time is shifted to start at 0
and ``Profile.source`` notes the shift. With ``periodic=True`` (default) the speed at
the end must equal the speed at the start within ``periodic_tol`` · max|ω_l|.

Every problem raises :class:`~mdsel.exceptions.ProfileError` naming the file and the
line (1-based, as an editor shows it) and/or the column.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from mdsel.exceptions import ProfileError
from mdsel.keys import closest, read_text, separator_hint
from mdsel.load.profile import MAX_SAMPLES, Profile, TooManySamples, claim_samples
from mdsel.units import RAD_S_PER_RPM

TIME, SPEED, SPEED_RPM, ACCEL, TORQUE = (
    "t_s",
    "omega_l_rad_s",
    "n_l_rpm",
    "omega_l_dot_rad_s2",
    "L_Nm",
)
COLUMNS = (TIME, SPEED, SPEED_RPM, ACCEL, TORQUE)


def _text(path: Path) -> str:
    return read_text(path, ProfileError)


def _lines(text: str):
    """(line number, line) of the non-blank, non-comment lines."""
    for n, line in enumerate(text.splitlines(), start=1):
        if line.strip() and not line.lstrip().startswith("#"):
            yield n, line


def _rows(text: str):
    """(line number, cells) of the non-blank, non-comment lines."""
    for n, line in _lines(text):
        yield n, [c.strip() for c in next(csv.reader([line]))]


def _header(cells: list[str], n: int, where: str) -> list[str]:
    hint = separator_hint(cells)
    if hint:
        raise ProfileError(f"line {n}: the header is one cell{hint}", where)
    seen = set()
    for c in cells:
        if c not in COLUMNS:
            hint = closest(c, COLUMNS) or f"; valid columns: {', '.join(COLUMNS)}"
            raise ProfileError(f"line {n}: unknown column {c!r}{hint}", where)
        if c in seen:
            raise ProfileError(f"line {n}: column {c!r} appears twice", where)
        seen.add(c)
    for c in (TIME, TORQUE):
        if c not in seen:
            raise ProfileError(f"missing column {c!r}", where)
    if SPEED in seen and SPEED_RPM in seen:
        raise ProfileError(f"give the speed once: {SPEED!r} or {SPEED_RPM!r}, not both", where)
    if SPEED not in seen and SPEED_RPM not in seen:
        raise ProfileError(f"missing column {SPEED!r} (or {SPEED_RPM!r})", where)
    return cells


def _value(cell: str, n: int, column: str, where: str) -> float:
    if cell == "":
        raise ProfileError(f"line {n}, column {column!r}: empty cell", where)
    try:
        x = float(cell)
    except ValueError:
        raise ProfileError(
            f"line {n}, column {column!r}: {cell!r} is not a number", where
        ) from None
    if math.isnan(x):
        raise ProfileError(f"line {n}, column {column!r}: NaN", where)
    if not math.isfinite(x):
        raise ProfileError(f"line {n}, column {column!r}: {cell!r} is not finite", where)
    return x


def _gradient(omega: np.ndarray, t: np.ndarray, periodic: bool) -> np.ndarray:
    """dω/dt by np.gradient (2nd order inside); periodic: the ends as one wrapped sample."""
    if t.size < 3:
        return np.full_like(omega, (omega[-1] - omega[0]) / (t[-1] - t[0]))
    d = np.gradient(omega, t, edge_order=2)
    if periodic:  # t_c ≡ 0: central difference across the wrap
        d[0] = d[-1] = (omega[1] - omega[-2]) / ((t[1] - t[0]) + (t[-1] - t[-2]))
    return d


def read_csv_profile(
    path: str | Path, *, periodic: bool = True, periodic_tol: float = 1e-3, name: str = ""
) -> Profile:
    """Read a load :class:`Profile` from a CSV file.

    Parameters
    ----------
    path : the CSV file
    periodic : require ω_l(t_c) = ω_l(0) (within the tolerance)
    periodic_tol : tolerance, relative to max|ω_l| [-]
    name : profile label (default: the file stem)
    """
    path = Path(path)
    where = str(path)
    text = _text(path)
    if text.count("\n") > MAX_SAMPLES:  # bounded before parsing: count the data lines
        n = sum(1 for _ in _lines(text))
        if n - 1 > MAX_SAMPLES:
            raise ProfileError(f"{n - 1:,} samples; the limit is {MAX_SAMPLES:,}", where)
    rows = _rows(text)
    first = next(rows, None)
    if first is None:
        raise ProfileError("empty file (no header, no data)", where)
    columns = _header(first[1], first[0], where)
    values: list[list[float]] = []
    lines: list[int] = []
    for n, cells in rows:
        if len(cells) != len(columns):
            raise ProfileError(
                f"line {n}: {len(cells)} cells, the header has {len(columns)}", where
            )
        values.append([_value(c, n, col, where) for c, col in zip(cells, columns, strict=True)])
        lines.append(n)
    if len(values) < 2:
        raise ProfileError(f"needs at least two data rows, found {len(values)}", where)
    try:  # the case's budget, over all its axes and modes
        claim_samples(len(values))
    except TooManySamples as exc:
        raise ProfileError(str(exc), where) from None
    data = dict(zip(columns, np.array(values).T, strict=True))
    t = data[TIME]
    dt = np.diff(t)
    if np.any(dt <= 0):
        i = int(np.flatnonzero(dt <= 0)[0]) + 1
        raise ProfileError(
            f"line {lines[i]}, column {TIME!r}: time {t[i]:g} s is not after "
            f"{t[i - 1]:g} s (line {lines[i - 1]}); it must be strictly increasing",
            where,
        )
    notes = []
    if t[0] != 0.0:
        notes.append(f"time shifted by {-t[0]:g} s to start at 0")
        t = t - t[0]
    omega = data[SPEED] if SPEED in data else data[SPEED_RPM] * RAD_S_PER_RPM
    if SPEED_RPM in data:
        notes.append("speed from n_l_rpm")
    scale = float(np.max(np.abs(omega)))
    if periodic and abs(omega[-1] - omega[0]) > periodic_tol * scale:
        raise ProfileError(
            f"line {lines[-1]}: not periodic: the speed at the end, {omega[-1]:.6g} rad/s, "
            f"differs from the start, {omega[0]:.6g} rad/s (line {lines[0]}), by more than "
            f"{periodic_tol:g} x max|ω_l|; fix the file or set periodic: false",
            where,
        )
    if ACCEL in data:
        omega_dot = data[ACCEL]
    else:
        omega_dot = _gradient(omega, t, periodic)
        notes.append("ω̇_l differentiated from ω_l (np.gradient)")
    source = f"csv {path.name}: {t.size} samples" + "".join(f"; {s}" for s in notes)
    return Profile(
        t=t,
        omega_l=omega,
        omega_l_dot=omega_dot,
        L=data[TORQUE],
        name=name or path.stem,
        source=source,
    )


__all__ = ["COLUMNS", "read_csv_profile"]
