"""User-written files: reading them as text, parsing YAML, checking the keys of mappings."""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Mapping
from pathlib import Path

import yaml

from mdsel.exceptions import CaseError, InputError


def read_text(path: Path, error: type[InputError] = InputError) -> str:
    """The UTF-8 text of a user's file; ``error`` (naming the file) if it is missing, not a
    regular file, unreadable, binary (a NUL byte) or not UTF-8."""
    where = str(path)
    try:
        exists, is_file = path.exists(), path.is_file()
        raw = path.read_bytes() if is_file else b""
    except (OSError, ValueError) as exc:  # no permission, NUL byte or too long a name ...
        raise error(f"cannot read the file ({exc})", where) from None
    if not exists:
        raise error("file not found", where)
    if not is_file:
        raise error("not a file", where)
    if b"\x00" in raw:
        raise error("not a text file (binary content)", where)
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise error(f"not UTF-8 text (byte {exc.start})", where) from None


def parse_yaml(text: str, where: str, error: type[InputError] = CaseError):
    """``yaml.safe_load(text)``; any failure is ``error`` naming ``where`` and the line.

    Besides syntax errors (``yaml.YAMLError``, with the line and the problem), PyYAML raises
    ``ValueError``/``TypeError``/``OverflowError`` while building some scalars (``2024-13-45``
    is read as a date and is not one) and ``RecursionError`` on absurdly deep nesting.
    """
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f"line {mark.line + 1}: " if mark else ""
        problem = getattr(exc, "problem", None) or "malformed YAML"
        raise error(f"{line}malformed YAML: {problem}", where) from None
    except (ValueError, TypeError, OverflowError) as exc:
        raise error(f"malformed YAML: a value cannot be read ({exc})", where) from None
    except RecursionError:
        raise error("malformed YAML: nested too deeply", where) from None


def check_keys(
    mapping: Mapping,
    allowed: Iterable[str],
    where: str,
    required: Iterable[str] = (),
    error: type[InputError] = CaseError,
) -> None:
    """Raise ``error`` naming the first unknown key (with the closest valid key) or missing one."""
    if not isinstance(mapping, Mapping):
        got = {list: "a list", str: "text", type(None): "nothing"}.get(
            type(mapping), type(mapping).__name__
        )
        raise error(f"expected a mapping (key: value lines), got {got}", where)
    allowed = list(allowed)
    for key in mapping:
        if key not in allowed:
            close = difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.5)
            hint = (
                f"; did you mean {close[0]!r}?" if close else f"; valid keys: {', '.join(allowed)}"
            )
            raise error(f"unknown key {key!r}{hint}", where)
    for key in required:
        if key not in mapping:
            raise error(f"missing required key {key!r}", where)


def closest(name: str, choices: Iterable[str]) -> str:
    """A ``; did you mean 'x'?`` hint, or an empty string."""
    close = difflib.get_close_matches(str(name), list(choices), n=1, cutoff=0.5)
    return f"; did you mean {close[0]!r}?" if close else ""


__all__ = ["check_keys", "closest", "parse_yaml", "read_text"]
