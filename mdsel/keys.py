"""Checking the keys of user-written mappings (case files, sidecars)."""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Mapping

from mdsel.exceptions import CaseError, InputError


def check_keys(
    mapping: Mapping,
    allowed: Iterable[str],
    where: str,
    required: Iterable[str] = (),
    error: type[InputError] = CaseError,
) -> None:
    """Raise ``error`` naming the first unknown key (with the closest valid key) or missing one."""
    if not isinstance(mapping, Mapping):
        raise error(f"expected a mapping, got {type(mapping).__name__}", where)
    allowed = list(allowed)
    for key in mapping:
        if key not in allowed:
            close = difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.5)
            hint = f"; did you mean {close[0]!r}?" if close else f"; valid keys: {', '.join(allowed)}"
            raise error(f"unknown key {key!r}{hint}", where)
    for key in required:
        if key not in mapping:
            raise error(f"missing required key {key!r}", where)


def closest(name: str, choices: Iterable[str]) -> str:
    """A ``; did you mean 'x'?`` hint, or an empty string."""
    close = difflib.get_close_matches(str(name), list(choices), n=1, cutoff=0.5)
    return f"; did you mean {close[0]!r}?" if close else ""


__all__ = ["check_keys", "closest"]
