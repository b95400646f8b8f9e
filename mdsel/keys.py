"""User-written files: reading them as text, parsing YAML, checking the keys of mappings.

Every reader here is bounded (``docs/errors.md``, "Limits"): a file larger than
:data:`MAX_FILE_BYTES` is refused before it is read; a YAML text larger than
:data:`MAX_YAML_CHARS`, expanding through aliases to more than :data:`MAX_YAML_EXPANDED`
characters (the "billion laughs" bomb) or nested deeper than :data:`MAX_YAML_DEPTH` is
refused before any Python object is built. A key given twice in one YAML mapping is an
error naming both lines (PyYAML would keep the last one silently).
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterable, Mapping
from pathlib import Path

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from mdsel.exceptions import CaseError, InputError

MAX_FILE_BYTES = 64 * 2**20
"""Largest file mdsel reads (catalog, profile, case) [bytes]."""
MAX_YAML_CHARS = 2**20
"""Largest YAML text (case file, sidecar) [characters]."""
MAX_YAML_EXPANDED = 10_000_000
"""Largest size of a YAML document once its aliases are expanded [characters]."""
MAX_YAML_DEPTH = 64
"""Deepest nesting of YAML mappings and lists."""

_MERGE = "tag:yaml.org,2002:merge"


def _size(n: int) -> str:
    return f"{n / 2**20:.3g} MiB" if n >= 2**20 else f"{n:,} bytes"


def read_text(
    path: Path, error: type[InputError] = InputError, max_bytes: int | None = None
) -> str:
    """The UTF-8 text of a user's file; ``error`` (naming the file) if it is missing, not a
    regular file, a symlink loop, unreadable, larger than ``max_bytes``, binary (a NUL byte)
    or not UTF-8. ``max_bytes`` defaults to :data:`MAX_FILE_BYTES`."""
    where = str(path)
    max_bytes = MAX_FILE_BYTES if max_bytes is None else max_bytes
    try:
        exists, is_file = path.exists(), path.is_file()
        if not exists and path.is_symlink():
            raise error("a broken symbolic link or a symlink loop", where)
        size = path.stat().st_size if is_file else 0
        if size > max_bytes:
            raise error(f"the file is {_size(size)}; the limit is {_size(max_bytes)}", where)
        raw = path.read_bytes() if is_file else b""
    except (OSError, ValueError, RuntimeError) as exc:  # no permission, NUL byte, ELOOP ...
        if isinstance(exc, InputError):
            raise
        raise error(f"cannot read the file ({exc})", where) from None
    if not exists:
        raise error("file not found", where)
    if not is_file:
        raise error("not a file", where)
    if len(raw) > max_bytes:  # grew since stat
        raise error(f"the file is larger than {_size(max_bytes)}, the limit", where)
    if b"\x00" in raw:
        raise error("not a text file (binary content)", where)
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise error(f"not UTF-8 text (byte {exc.start})", where) from None


class _Refused(Exception):
    """A YAML document refused by a limit or a duplicate key (message ready to show)."""


def _children(node: Node) -> list[Node]:
    if isinstance(node, SequenceNode):
        return list(node.value)
    if isinstance(node, MappingNode):
        return [x for pair in node.value for x in pair]
    return []


def _measure(root: Node) -> tuple[dict[int, int], dict[int, int]]:
    """Expanded size (characters) and depth of every node, aliases counted each time they
    are used; iterative and memoised, so linear in the number of distinct nodes."""
    size: dict[int, int] = {}
    depth: dict[int, int] = {}
    on_path: set[int] = set()
    stack: list[tuple[Node, bool]] = [(root, False)]
    while stack:
        node, done = stack.pop()
        k = id(node)
        kids = _children(node)
        if done:
            on_path.discard(k)
            own = len(node.value) + 1 if isinstance(node, ScalarNode) else 1
            size[k] = own + sum(size[id(c)] for c in kids)
            depth[k] = (0 if isinstance(node, ScalarNode) else 1) + max(
                (depth[id(c)] for c in kids), default=0
            )
            continue
        if k in size:
            continue
        if k in on_path:
            raise _Refused(f"line {node.start_mark.line + 1}: an alias refers to itself")
        on_path.add(k)
        stack.append((node, True))
        stack.extend((c, False) for c in kids if id(c) not in size)
    return size, depth


def _path_to(root: Node, measure: dict[int, int]) -> str:
    """The key path (``name``, ``axes.load``) to the largest value, through mappings only."""
    node, path = root, ""
    while isinstance(node, MappingNode) and node.value:
        key_node, node = max(node.value, key=lambda kv: measure[id(kv[1])])
        key = str(key_node.value) if isinstance(key_node, ScalarNode) else "?"
        path = f"{path}.{key}" if path else key
    return path or "the document"


def _check_limits(root: Node) -> None:
    size, depth = _measure(root)
    if size[id(root)] > MAX_YAML_EXPANDED:
        where = _path_to(root, size)
        raise _Refused(
            f"{where}: expands (through aliases) to more than {MAX_YAML_EXPANDED:,} characters, "
            "the limit; write the value out instead of nesting aliases"
        )
    if depth[id(root)] > MAX_YAML_DEPTH:
        where = _path_to(root, depth)
        raise _Refused(f"{where}: nested more than {MAX_YAML_DEPTH} levels deep, the limit")


class _Loader(yaml.SafeLoader):
    """``yaml.SafeLoader`` that refuses a key given twice in one mapping."""

    def construct_mapping(self, node, deep=False):
        if isinstance(node, MappingNode):
            seen: dict = {}
            for key_node, _ in node.value:
                if key_node.tag == _MERGE or not isinstance(key_node, ScalarNode):
                    continue  # merged keys (<<) may be overridden; complex keys are refused later
                key = self.construct_object(key_node)
                try:
                    first = seen.setdefault(key, key_node)
                except TypeError:
                    continue
                if first is not key_node:
                    raise _Refused(
                        f"line {key_node.start_mark.line + 1}: key {key!r} is given twice "
                        f"(first on line {first.start_mark.line + 1}); give each key once"
                    )
        return super().construct_mapping(node, deep=deep)


def _load(text: str):
    loader = _Loader(text)
    try:
        root = loader.get_single_node()
        if root is None:
            return None
        _check_limits(root)
        return loader.construct_document(root)
    finally:
        loader.dispose()


def parse_yaml(text: str, where: str, error: type[InputError] = CaseError):
    """``yaml.safe_load(text)`` within the limits; any failure is ``error`` naming ``where``
    and the line.

    Besides syntax errors (``yaml.YAMLError``, with the line and the problem), PyYAML raises
    ``ValueError``/``TypeError``/``OverflowError`` while building some scalars (``2024-13-45``
    is read as a date and is not one) and ``RecursionError`` on absurdly deep nesting.
    """
    if len(text) > MAX_YAML_CHARS:
        raise error(
            f"the YAML text is {len(text):,} characters; the limit is {MAX_YAML_CHARS:,}", where
        )
    try:
        return _load(text)
    except _Refused as exc:
        raise error(str(exc), where) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f"line {mark.line + 1}: " if mark else ""
        problem = getattr(exc, "problem", None) or "malformed YAML"
        raise error(f"{line}malformed YAML: {problem}", where) from None
    except (ValueError, TypeError, OverflowError) as exc:
        raise error(f"malformed YAML: a value cannot be read ({exc})", where) from None
    except RecursionError:
        raise error("malformed YAML: nested too deeply", where) from None


_FLOAT_AS_TEXT = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+$")


def number_hint(value) -> str:
    """For a number YAML read as text (``1e6``: YAML 1.1 wants a dot and a sign,
    ``1.0e+6``), the hint that says so; else an empty string."""
    if isinstance(value, str) and _FLOAT_AS_TEXT.match(value.strip()):
        m, e = value.strip().lower().split("e")
        m = m if "." in m else f"{m}.0"
        e = e if e[:1] in "+-" else f"+{e}"
        return f" (YAML reads {value!r} as text: write {m}e{e})"
    return ""


# a spreadsheet reads a cell starting with one of these as a formula (OWASP, "CSV
# Injection": = + - @, tab and carriage return)
FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def formula_safe(cell):
    """``cell`` as a spreadsheet shows it literally: text starting with a formula character
    gets a leading single quote (OWASP's advice, which spreadsheets hide on display).
    Anything that is not text (a number, negative or not) is returned as it is."""
    if isinstance(cell, str) and cell.startswith(FORMULA_START):
        return "'" + cell
    return cell


def separator_hint(cells: list[str]) -> str:
    """For a header read as one cell because its cells are split by ``;`` or tabs, the hint
    that the separator must be a comma; else an empty string."""
    if len(cells) == 1:
        for sep, what in ((";", "semicolons"), ("\t", "tabs")):
            if sep in cells[0]:
                return f" (the cells are separated by {what}: separate them by commas)"
    return ""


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
            close = closest(str(key), allowed)
            hint = close or f"; valid keys: {', '.join(allowed)}"
            raise error(f"unknown key {key!r}{hint}", where)
    for key in required:
        if key not in mapping:
            raise error(f"missing required key {key!r}", where)


def closest(name: str, choices: Iterable[str]) -> str:
    """A ``; did you mean 'x'?`` hint, or an empty string: the shortest choice that starts
    with ``name`` (a part number typed without its suffix), else the closest by spelling."""
    choices = [str(c) for c in choices]
    name = str(name)
    prefixed = [c for c in choices if name and c.startswith(name) and c != name]
    if prefixed:
        return f"; did you mean {min(prefixed, key=len)!r}?"
    close = difflib.get_close_matches(name, choices, n=1, cutoff=0.5)
    return f"; did you mean {close[0]!r}?" if close else ""


__all__ = [
    "MAX_FILE_BYTES",
    "MAX_YAML_CHARS",
    "MAX_YAML_DEPTH",
    "MAX_YAML_EXPANDED",
    "check_keys",
    "closest",
    "number_hint",
    "parse_yaml",
    "read_text",
    "separator_hint",
]
