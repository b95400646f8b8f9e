"""Reading load specs: the registry of load types and the checked readers of spec values.

A builder is ``f(spec, *, base_dir, where, name) -> Profile`` and registers itself with
``@register("type_name")`` in :data:`BUILDERS`; :func:`build` dispatches a spec on its
``type``. The modules that define builders (``builders``, ``linkage``, ``robot``,
``mechanisms``, ``modes``) import this module, never each other, and
:mod:`mdsel.load.builders` imports all of them: :func:`mdsel.load.builders.profile_from_spec`
is the entry point with every load type registered. ``modes`` builds its modes' loads
through :func:`build`, so a mode may be of any registered type.

The readers (:func:`_number`, :func:`_choice`, :func:`_efficiencies`, :func:`_segment`)
turn one key into a checked value or a :class:`~mdsel.exceptions.CaseError` naming it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from pathlib import Path

import numpy as np

from mdsel.exceptions import CaseError, ProfileError
from mdsel.keys import check_keys, closest, number_hint
from mdsel.load import motion as mo
from mdsel.load.profile import Profile

Builder = Callable[..., Profile]

BUILDERS: dict[str, Builder] = {}
"""Load type name → builder ``f(spec, *, base_dir, where, name) -> Profile``."""


def register(type_name: str) -> Callable[[Builder], Builder]:
    """Decorator: register ``f`` as the builder of load ``type_name``; returns ``f``."""

    def decorator(f: Builder) -> Builder:
        old = BUILDERS.get(type_name)
        if old is not None and (old.__module__, old.__qualname__) != (
            f.__module__,
            f.__qualname__,
        ):  # the same function again (a module reload) may replace itself
            raise ValueError(f"load type {type_name!r} is already registered by {old.__module__}")
        BUILDERS[type_name] = f
        return f

    return decorator


def build(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """The :class:`Profile` of a load spec, by the builder registered for ``spec["type"]``
    (parameters: :func:`mdsel.load.builders.profile_from_spec`)."""
    if not isinstance(spec, Mapping):
        raise CaseError(f"a load spec must be a mapping, got {type(spec).__name__}", where)
    if "type" not in spec:
        raise CaseError("missing required key 'type'", where)
    kind = spec["type"]
    if not isinstance(kind, str) or kind not in BUILDERS:
        raise CaseError(
            f"unknown load type {kind!r}{closest(str(kind), BUILDERS)}; "
            f"valid types: {', '.join(sorted(BUILDERS))}",
            where,
        )
    # values too large for their products to stay finite are refused below, naming the spec
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        try:
            return BUILDERS[kind](spec, base_dir=Path(base_dir), where=where, name=name)
        except ProfileError as exc:
            inside = f"profile {name!r}" if name else "profile"
            if exc.where != inside:  # a CSV file's own error, naming that file
                raise
            what = str(exc)[len(inside) + 2 :]
            raise CaseError(
                f"the load computed from this spec is not usable ({what}); check the "
                "magnitudes of its values (durations, strokes, inertias, efficiencies, forces)",
                where,
            ) from None


# --- value checks --------------------------------------------------------------------------


MAX_MAGNITUDE = 1e9
"""Largest magnitude of a number in a load spec, and (for a positive key) the inverse of the
smallest; within it every intermediate value of the load stays finite (``docs/errors.md``)."""


def _number(spec: Mapping, key: str, where: str, default=None, *, lo=None, hi=None, strict=True):
    """``spec[key]`` as a finite float (``lo < x`` or ``lo <= x`` if not strict, ``x <= hi``),
    within ±:data:`MAX_MAGNITUDE` (and ≥ 1/MAX_MAGNITUDE if it must be positive)."""
    x = spec.get(key, default)
    if x is None:
        raise CaseError(f"missing required key {key!r}", where)
    if isinstance(x, bool) or not isinstance(x, int | float) or not math.isfinite(x):
        raise CaseError(f"{key} must be a finite number, got {x!r}{number_hint(x)}", where)
    if lo is not None and (x <= lo if strict else x < lo):
        raise CaseError(f"{key} must be {'>' if strict else '>='} {lo:g}, got {x:g}", where)
    if hi is not None and x > hi:
        raise CaseError(f"{key} must be <= {hi:g}, got {x:g}", where)
    if abs(x) > MAX_MAGNITUDE:
        raise CaseError(f"{key} = {x:g} is beyond ±{MAX_MAGNITUDE:g}, the limit", where)
    if lo == 0 and strict and x < 1 / MAX_MAGNITUDE:
        raise CaseError(f"{key} = {x:g} is below {1 / MAX_MAGNITUDE:g}, the limit", where)
    return float(x)


def _choice(spec: Mapping, key: str, choices, where: str, default=None) -> str:
    """``spec[key]`` (or ``default``), which must be one of ``choices``."""
    x = spec.get(key, default)
    if not isinstance(x, str) or x not in choices:
        hint = closest(str(x), choices)
        raise CaseError(f"{key} must be one of {', '.join(choices)}, got {x!r}{hint}", where)
    return x


def _efficiencies(spec: Mapping, where: str) -> tuple[float, float]:
    """``eta`` (both ways) or ``eta_dir``/``eta_inv``, each in (0, 1], default 1."""
    if "eta" in spec and ("eta_dir" in spec or "eta_inv" in spec):
        raise CaseError("give eta (both ways) or eta_dir/eta_inv, not both", where)
    if "eta" in spec:
        eta = _number(spec, "eta", where, lo=0.0, hi=1.0)
        return eta, eta
    return (
        _number(spec, "eta_dir", where, 1.0, lo=0.0, hi=1.0),
        _number(spec, "eta_inv", where, 1.0, lo=0.0, hi=1.0),
    )


# --- motion segments -----------------------------------------------------------------------

SEGMENT_KEYS = (
    "kind",
    "duration_s",
    "stroke_rad",
    "stroke_deg",
    "stroke_m",
    "law",
    "cruise_fraction",
)
SEGMENT_KINDS = ("rise", "return", "dwell", "move")


def _segment(spec: Mapping, where: str) -> mo.Segment:
    check_keys(spec, SEGMENT_KEYS, where, required=("kind", "duration_s"))
    kind = _choice(spec, "kind", SEGMENT_KINDS, where)
    T = _number(spec, "duration_s", where, lo=0.0)
    strokes = [k for k in ("stroke_rad", "stroke_deg", "stroke_m") if k in spec]
    if kind == "dwell":
        extra = [k for k in (*strokes, "law", "cruise_fraction") if k in spec]
        if extra:
            raise CaseError(f"a dwell takes no {extra[0]!r}", where)
        return mo.Segment.dwell(T)
    if len(strokes) != 1:
        raise CaseError(
            "give the stroke once: stroke_rad, stroke_deg or stroke_m"
            + (f" (found {', '.join(strokes)})" if strokes else ""),
            where,
        )
    h = _number(spec, strokes[0], where)
    if strokes[0] == "stroke_deg":
        h = math.radians(h)
    if kind in ("rise", "return") and not h > 0:
        raise CaseError(
            f"{strokes[0]} of a {kind} is its magnitude and must be > 0, got {h:g}", where
        )
    if kind == "move" and h == 0:
        raise CaseError(f"{strokes[0]} of a move must be nonzero (use a dwell)", where)
    law = _choice(spec, "law", tuple(mo.LAWS), where, "cycloidal")
    c = _number(spec, "cruise_fraction", where, 0.0, lo=0.0, strict=False)
    if c and law != "const_accel":
        raise CaseError(f"cruise_fraction applies to law const_accel only, not {law!r}", where)
    if not c < 1.0:
        raise CaseError(f"cruise_fraction must be < 1, got {c:g}", where)
    stroke = -h if kind == "return" else h
    return mo.Segment(T, stroke, law, c)


__all__ = [
    "BUILDERS",
    "MAX_MAGNITUDE",
    "SEGMENT_KEYS",
    "SEGMENT_KINDS",
    "Builder",
    "build",
    "register",
]
