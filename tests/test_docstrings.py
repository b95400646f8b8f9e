"""Every public callable (``mdsel.__all__``) has a numpydoc docstring: a one-line summary,
a ``Parameters`` section (``Attributes`` for a dataclass) with an entry for each argument
or field, and, for a function, a ``Returns`` section. Each entry whose annotation is a
float states its unit in brackets (``[N m]``, ``[-]`` when dimensionless).

Read with :mod:`inspect` (the ``numpydoc`` package is not needed)."""

from __future__ import annotations

import dataclasses
import inspect
import re

import pytest

import mdsel

RULE = re.compile(r"^-{3,}$")
ENTRY = re.compile(r"^(\*{0,2}\w+(?:\s*,\s*\*{0,2}\w+)*)\s*:(.*)$")  # "name : type" at column 0


def sections(doc: str) -> dict[str, list[str]]:
    """Section title -> its lines (numpydoc: a title underlined with dashes)."""
    lines = inspect.cleandoc(doc).splitlines()
    out: dict[str, list[str]] = {}
    current = None
    for i, line in enumerate(lines):
        if i + 1 < len(lines) and RULE.match(lines[i + 1].strip()) and line.strip():
            current = line.strip()
            out[current] = []
        elif current is not None and not RULE.match(line.strip()):
            out[current].append(line)
    return out


def entries(lines: list[str]) -> dict[str, str]:
    """Entry name -> its type line and description (names of "a, b : type" split)."""
    out: dict[str, str] = {}
    names: list[str] = []
    for line in lines:
        m = ENTRY.match(line) if line[:1].strip() else None
        if m:
            names = [n.strip().lstrip("*") for n in m.group(1).split(",")]
            for n in names:
                out[n] = m.group(2)
        else:
            for n in names:
                out[n] += " " + line.strip()
    return out


def arguments(obj) -> dict[str, str]:
    """What the docstring must describe: name -> annotation (as text). A dataclass: its
    fields; a class: the arguments of the call (none readable for a built-in's, e.g. an
    exception's ``*args``); a function: its parameters."""
    if dataclasses.is_dataclass(obj):
        return {f.name: str(f.type) for f in dataclasses.fields(obj) if f.init}
    try:
        params = inspect.signature(obj).parameters.values()
    except (TypeError, ValueError):
        return {}
    return {
        p.name: "" if p.annotation is inspect.Parameter.empty else str(p.annotation)
        for p in params
        if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    }


def problems(obj) -> list[str]:
    """What the docstring of ``obj`` lacks (empty: complete)."""
    doc = obj.__doc__ if inspect.isclass(obj) else inspect.getdoc(obj)
    if not doc or not doc.strip():
        return ["no docstring"]
    out = []
    summary = inspect.cleandoc(doc).splitlines()[0]
    if dataclasses.is_dataclass(obj) and summary.startswith(obj.__name__ + "("):
        out.append("no summary (the dataclass's generated signature stands in for it)")
    secs = sections(doc)
    args = arguments(obj)
    described = {**entries(secs.get("Parameters", [])), **entries(secs.get("Attributes", []))}
    if inspect.isclass(obj):
        if not secs.keys() & {"Parameters", "Attributes"}:
            out.append("no Parameters or Attributes section")
    else:
        if args and "Parameters" not in secs:
            out.append("no Parameters section")
        if "Returns" not in secs and "Yields" not in secs:
            out.append("no Returns section")
    for name, annotation in args.items():
        if described and name not in described:
            out.append(f"{name!r} not described")
        elif "float" in annotation and name in described and "[" not in described[name]:
            out.append(f"{name!r} has no unit in brackets")
    return out


PUBLIC = sorted(n for n in mdsel.__all__ if callable(getattr(mdsel, n)))


@pytest.mark.parametrize("name", PUBLIC)
def test_public_callable_has_numpydoc(name):
    missing = problems(getattr(mdsel, name))
    assert not missing, f"mdsel.{name}: " + "; ".join(missing)


def _complete(x: float, n: int = 2) -> float:
    """Scale a length.

    Parameters
    ----------
    x : float
        Length [m].
    n : int
        Factor.

    Returns
    -------
    float
        ``n x`` [m].
    """
    return n * x


def _no_returns(x: float) -> float:
    """Scale a length.

    Parameters
    ----------
    x : float
        Length.
    """
    return x


@dataclasses.dataclass
class _Point:
    """A point.

    Attributes
    ----------
    x_m : float
        Abscissa [m].
    """

    x_m: float
    y_m: float


def test_the_check_can_fail():
    assert problems(_complete) == []
    assert problems(_no_returns) == ["no Returns section", "'x' has no unit in brackets"]
    assert problems(_Point) == ["'y_m' not described"]
    assert problems(lambda a: a) == ["no docstring"]
