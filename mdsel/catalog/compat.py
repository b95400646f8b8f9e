"""Motor-reducer compatibility lists: which reducer mounts on which motor.

File format (MGDB's ``*_compatibility.csv``, also what :func:`write_compatibility`
writes; ``docs/catalog_format.md``, section "Compatibility files")::

    # comment lines start with '#'; blank lines are ignored
    MM_606793,MM_223080,MM_223081,MM_2230*
    FH_2264W012BP4,FH_26_1R_R*,FH_22GPT_R*

The first field of a line is a motor name; every further non-empty field is a reducer
name, or a prefix ending in ``*`` that matches every reducer whose name starts with it.
A motor may appear on several lines (the lists are joined). Empty fields (MGDB's
trailing commas) are ignored.

Errors name the file and the line: a motor name that is not in the motor catalog, or a
reducer field that matches no reducer, raises :class:`~mdsel.exceptions.CatalogError`.
With ``strict=False`` such lines/fields are skipped and counted instead
(:class:`Compatibility`). Names the caller knows were dropped on purpose (an importer
that skipped incomplete rows) are passed as ``dropped_motors``/``dropped_reducers``:
they are counted apart and never raise.
"""

from __future__ import annotations

import bisect
import csv
import io
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from mdsel.exceptions import CatalogError
from mdsel.keys import closest, read_text


@dataclass
class Compatibility:
    """A parsed compatibility list and what was skipped while reading it.

    Parameters
    ----------
    matrix : bool array (n_motors × n_reducers), True where the reducer mounts on the motor
    motor_names, reducer_names : the row and column labels of ``matrix``
    source : the file (or ``"<rows>"``)
    lines : number of motor lines read (comments and blank lines excluded)
    unknown_motors : ``(line, name)`` of motor names not in the catalog (strict=False)
    unmatched : ``(line, field)`` of reducer fields matching no reducer (strict=False)
    dropped_motor_lines : ``(line, name)`` of lines whose motor was dropped by the caller
    dropped_fields : ``(line, field)`` of fields matching only dropped reducers
    repeated_motors : motors listed on more than one line (lists joined)
    """

    matrix: np.ndarray
    motor_names: list[str]
    reducer_names: list[str]
    source: str = "<rows>"
    lines: int = 0
    unknown_motors: list[tuple[int, str]] = field(default_factory=list)
    unmatched: list[tuple[int, str]] = field(default_factory=list)
    dropped_motor_lines: list[tuple[int, str]] = field(default_factory=list)
    dropped_fields: list[tuple[int, str]] = field(default_factory=list)
    repeated_motors: list[str] = field(default_factory=list)

    @property
    def n_pairs(self) -> int:
        """Number of compatible (motor, reducer) pairs."""
        return int(self.matrix.sum())

    def summary(self) -> str:
        parts = [
            f"{self.n_pairs} compatible pairs ({len(self.motor_names)} motors × "
            f"{len(self.reducer_names)} reducers, {self.lines} lines)"
        ]
        if self.unknown_motors:
            parts.append(f"{len(self.unknown_motors)} lines with an unknown motor skipped")
        if self.unmatched:
            parts.append(f"{len(self.unmatched)} reducer fields matching no reducer skipped")
        if self.dropped_motor_lines:
            parts.append(f"{len(self.dropped_motor_lines)} lines of dropped motors skipped")
        if self.dropped_fields:
            parts.append(f"{len(self.dropped_fields)} fields naming only dropped reducers")
        if self.repeated_motors:
            parts.append(f"{len(self.repeated_motors)} motors on several lines (joined)")
        return "; ".join(parts)


def _rows(source) -> tuple[str, Iterable[tuple[int, list[str]]]]:
    """(where, iterator of (line number, fields)) for a path or in-memory rows."""
    if isinstance(source, str | Path):
        path = Path(source)
        text = read_text(path, CatalogError)
        reader = csv.reader(io.StringIO(text))
        return str(path), ((reader.line_num, row) for row in reader)

    def gen():
        for i, row in enumerate(source, start=1):
            if isinstance(row, str):
                row = next(csv.reader([row]), [])
            yield i, [str(x) for x in row]

    return "<rows>", gen()


class _PrefixIndex:
    """Exact and prefix lookup of names (prefix: bisection on the sorted names)."""

    def __init__(self, names: Sequence[str]):
        self.pos = {n: i for i, n in enumerate(names)}
        order = sorted(range(len(names)), key=lambda i: names[i])
        self.sorted = [names[i] for i in order]
        self.order = np.asarray(order, dtype=int)

    def match(self, key: str) -> np.ndarray:
        if key.endswith("*"):
            p = key[:-1]
            lo = bisect.bisect_left(self.sorted, p)
            hi = bisect.bisect_left(self.sorted, p + "\U0010ffff")
            return self.order[lo:hi]
        i = self.pos.get(key)
        return np.asarray([] if i is None else [i], dtype=int)


def read_compatibility(
    source: str | Path | Iterable[Sequence[str] | str],
    motor_names: Sequence[str],
    reducer_names: Sequence[str],
    *,
    strict: bool = True,
    dropped_motors: Iterable[str] = (),
    dropped_reducers: Iterable[str] = (),
) -> Compatibility:
    """Parse a compatibility list into a :class:`Compatibility` (matrix + counts).

    ``source`` is a file path or in-memory rows (lists of fields, or CSV lines as
    strings). ``strict`` (default) raises :class:`CatalogError` naming the file and line
    for an unknown motor or a reducer field that matches nothing; ``strict=False`` skips
    and counts them.
    """
    motor_names = [str(n) for n in motor_names]
    reducer_names = [str(n) for n in reducer_names]
    where, rows = _rows(source)
    motors = {n: i for i, n in enumerate(motor_names)}
    reducers = _PrefixIndex(reducer_names)
    gone_m = set(dropped_motors)
    gone_r = _PrefixIndex(sorted(set(dropped_reducers)))
    out = Compatibility(
        np.zeros((len(motor_names), len(reducer_names)), dtype=bool),
        motor_names,
        reducer_names,
        where,
    )
    seen: set[str] = set()
    for line, row in rows:
        fields = [f.strip() for f in row]
        if not fields or not any(fields) or fields[0].startswith("#"):
            continue
        out.lines += 1
        motor, keys = fields[0], [f for f in fields[1:] if f]
        if not motor:
            raise CatalogError(f"line {line}: empty motor name in the first field", where)
        if motor not in motors:
            if motor in gone_m:
                out.dropped_motor_lines.append((line, motor))
                continue
            if strict:
                raise CatalogError(
                    f"line {line}: unknown motor {motor!r}{closest(motor, motor_names)}", where
                )
            out.unknown_motors.append((line, motor))
            continue
        if motor in seen and motor not in out.repeated_motors:
            out.repeated_motors.append(motor)
        seen.add(motor)
        i = motors[motor]
        for key in keys:
            hits = reducers.match(key)
            if hits.size:
                out.matrix[i, hits] = True
            elif gone_r.match(key).size:
                out.dropped_fields.append((line, key))
            elif strict:
                what = "prefix" if key.endswith("*") else "reducer"
                hint = "" if key.endswith("*") else closest(key, reducer_names)
                raise CatalogError(
                    f"line {line}: {what} {key!r} (for motor {motor!r}) matches no reducer{hint}",
                    where,
                )
            else:
                out.unmatched.append((line, key))
    return out


def load_compatibility(
    path_or_rows: str | Path | Iterable[Sequence[str] | str],
    motor_names: Sequence[str],
    reducer_names: Sequence[str],
    *,
    strict: bool = True,
    dropped_motors: Iterable[str] = (),
    dropped_reducers: Iterable[str] = (),
) -> np.ndarray:
    """Boolean matrix (n_motors × n_reducers) of a compatibility list; see
    :func:`read_compatibility` for the arguments and the counts of what was skipped."""
    return read_compatibility(
        path_or_rows,
        motor_names,
        reducer_names,
        strict=strict,
        dropped_motors=dropped_motors,
        dropped_reducers=dropped_reducers,
    ).matrix


def write_compatibility(
    path: str | Path,
    matrix: np.ndarray,
    motor_names: Sequence[str],
    reducer_names: Sequence[str],
    header: str | None = None,
    sink=None,
) -> int:
    """Write ``matrix`` as a compatibility list (explicit names, no prefixes); one line per
    motor with at least one reducer. ``header`` becomes ``#`` comment lines. Returns the
    number of motor lines written. ``sink(name, text)`` receives the file instead of the
    folder of ``path`` when given (:data:`mdsel.catalog.writer.Sink`)."""
    matrix = np.asarray(matrix, dtype=bool)
    if matrix.shape != (len(motor_names), len(reducer_names)):
        raise ValueError(
            f"matrix shape {matrix.shape} != ({len(motor_names)}, {len(reducer_names)})"
        )
    buf = io.StringIO()
    for text in (header or "").splitlines():
        buf.write(f"# {text}\n".replace("# \n", "#\n"))
    w = csv.writer(buf, lineterminator="\n")
    n = 0
    for i, m in enumerate(motor_names):
        cols = np.flatnonzero(matrix[i])
        if cols.size:
            w.writerow([m, *(reducer_names[int(j)] for j in cols)])
            n += 1
    if sink is None:
        Path(path).write_text(buf.getvalue(), encoding="utf-8")
    else:
        sink(Path(path).name, buf.getvalue())
    return n


__all__ = ["Compatibility", "load_compatibility", "read_compatibility", "write_compatibility"]
