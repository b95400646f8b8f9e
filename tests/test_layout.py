"""Imports flow one way (issue 12, ``docs/architecture.md``).

Every module of ``mdsel/`` is parsed with :mod:`ast`; every import counts, at module level
or inside a function (a lazy import is still a dependency). A module may import its own
package and the packages of lower layers, never a higher layer, nor another package of its
own layer. The layers, lowest first::

    0  exceptions, units            errors; unit conversions at the catalog edge
    1  keys, results, threads       YAML keys and limits; typed results; BLAS threads
    2  model | assign               the physics (Eqs. 1-28) | units to axes (MILP, pools)
    3  load | catalog               load profiles | component catalogs
    4  continuous | pairs           stage 1: continuous catalogs, multistart | stage 2 pairs
    5  select                       the stage runners: axes, machines (takes problems)
    6  study                        the uncertainty study over select
    7  case                         case files (YAML) -> problems
    8  outdir                       the one output writer
    9  report                       formats typed results
    10 commands                     one function per CLI command
    11 cli                          parses and dispatches
    12 mdsel (__init__)             the public API, re-exported lazily

A new top-level module or package must be placed in :data:`LAYERS` (and in the docs).

Within a package, modules must not import each other in a loop; checked for the packages
in :data:`ACYCLIC`. In :data:`SHORT` (select/, pairs/, assign/, continuous/, catalog/, case.py) a
function's code, after its signature and docstring, stays within :data:`MAX_BODY` lines
unless its docstring says why (``Long because ...``). Every package is in ACYCLIC: the
last loops (catalog checks <-> io, study cluster <-> uncertainty) are gone (issue 18).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1] / "mdsel"

LAYERS: tuple[tuple[str, ...], ...] = (
    ("exceptions", "units", "objectives"),
    ("keys", "results", "threads"),
    ("model", "assign"),
    ("load", "catalog"),
    ("continuous", "pairs"),
    ("select",),
    ("study",),
    ("case",),
    ("outdir",),
    ("report",),
    ("commands",),
    ("cli",),
    ("mdsel",),
)
RANK = {name: i for i, layer in enumerate(LAYERS) for name in layer}
ACYCLIC = (
    "model", "assign", "load", "catalog", "continuous", "pairs", "select", "study", "report",
    "commands",
)  # fmt: skip
SHORT = ("select", "pairs", "assign", "continuous", "case", "catalog")
MAX_BODY = 80


def long_functions(source: str, limit: int = MAX_BODY) -> list[tuple[str, int, int, int]]:
    """(name, line, total lines, code lines after the docstring) of every function whose
    code exceeds ``limit`` lines and whose docstring does not say ``Long because``."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            continue
        doc = ast.get_docstring(node) or ""
        first = node.body[0]
        has_doc = isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant)
        start = first.end_lineno + 1 if has_doc and first.end_lineno else first.lineno
        assert node.end_lineno is not None
        body = node.end_lineno - start + 1
        if body > limit and "Long because" not in doc:
            out.append((node.name, node.lineno, node.end_lineno - node.lineno + 1, body))
    return out


def module_sources(root: Path = ROOT) -> dict[str, str]:
    """Dotted module name -> source, for every ``.py`` file under ``root``."""
    out = {}
    for path in sorted(root.rglob("*.py")):
        parts = path.relative_to(root.parent).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path.read_text(encoding="utf-8")
    return out


def imports(module: str, source: str, is_package: bool = False) -> list[tuple[int, str]]:
    """(line, imported name) of every import in ``source``, relative ones resolved; a
    ``from X import y`` gives X and X.y (y may be a module)."""
    package = module if is_package else module.rpartition(".")[0]
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join([*base, *([node.module] if node.module else [])])
            else:
                target = node.module or ""
            out.append((node.lineno, target))
            out += [(node.lineno, f"{target}.{a.name}") for a in node.names if a.name != "*"]
    return out


def top(module: str) -> str:
    """The layer name of a dotted mdsel module: ``mdsel.select.axis`` -> ``select``."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else parts[0]


def violations(sources: dict[str, str], packages: frozenset[str] = frozenset()) -> list[str]:
    """Every import of a higher layer or of another package of the same layer, in words;
    ``packages``: the modules that are packages (``__init__.py``)."""
    out = []
    for module, source in sources.items():
        here = top(module)
        if here not in RANK:
            out.append(f"{module}: {here!r} is in no layer of tests/test_layout.py LAYERS")
            continue
        seen = set()  # (line, layer): ``from X import y`` is reported once, as X
        for line, name in imports(module, source, module in packages):
            if name != "mdsel" and not name.startswith("mdsel."):
                continue
            there = top(name)
            if there == here or there not in RANK or (line, there) in seen:
                continue  # its own package; X.y where y is no module is caught as X
            if RANK[there] >= RANK[here]:
                seen.add((line, there))
                kind = "a higher" if RANK[there] > RANK[here] else "the same"
                out.append(f"{module}:{line} imports {name} ({there!r}, {kind} layer)")
    return sorted(out)


def cycles(sources: dict[str, str], packages: frozenset[str] = frozenset()) -> list[list[str]]:
    """The import loops among ``sources`` (strongly connected components of > 1 module)."""
    edges = {
        m: {n for _, n in imports(m, s, m in packages) if n in sources and n != m}
        for m, s in sources.items()
    }
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    found = []

    def visit(v: str) -> None:  # Tarjan
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in edges[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in sources:
        if v not in index:
            visit(v)
    return sorted(found)


def _packages(root: Path = ROOT) -> frozenset[str]:
    return frozenset(
        ".".join(p.relative_to(root.parent).parts[:-1]) for p in root.rglob("__init__.py")
    )


def test_imports_flow_one_way():
    assert violations(module_sources(), _packages()) == []


@pytest.mark.parametrize("package", ACYCLIC)
def test_no_import_loops_within(package):
    sources = {m: s for m, s in module_sources().items() if top(m) == package}
    assert cycles(sources, _packages()) == []


def test_an_upward_import_fails():
    """The check can fail: function-level, relative, plain and same-layer imports."""
    fake = {
        "mdsel.model.fake": "import numpy\n\ndef f():\n    from mdsel.select.axis import f\n",
        "mdsel.model.rel": "from ..continuous import problem\n",
        "mdsel.units": "import mdsel.report.text\nimport mdsel\n",
        "mdsel.load.x": "from mdsel.catalog.io import Catalog\nfrom mdsel.model import pair\n",
        "mdsel.select.ok": "from mdsel.continuous.problem import build_problem\n",
        "mdsel.gizmo": "",
    }
    assert violations(fake) == [
        "mdsel.gizmo: 'gizmo' is in no layer of tests/test_layout.py LAYERS",
        "mdsel.load.x:1 imports mdsel.catalog.io ('catalog', the same layer)",
        "mdsel.model.fake:4 imports mdsel.select.axis ('select', a higher layer)",
        "mdsel.model.rel:1 imports mdsel.continuous ('continuous', a higher layer)",
        "mdsel.units:1 imports mdsel.report.text ('report', a higher layer)",
        "mdsel.units:2 imports mdsel ('mdsel', a higher layer)",
    ]


def test_an_import_loop_is_found():
    fake = {
        "mdsel.load.a": "from mdsel.load.b import f\n",
        "mdsel.load.b": "def f():\n    from mdsel.load import a\n",
        "mdsel.load.c": "from mdsel.load.a import g\n",
    }
    assert cycles(fake) == [["mdsel.load.a", "mdsel.load.b"]]


@pytest.mark.parametrize("package", SHORT)
def test_functions_stay_short(package):
    found = {m: long_functions(s) for m, s in module_sources().items() if top(m) == package}
    assert {m: f for m, f in found.items() if f} == {}


def test_a_long_function_is_found():
    body = "".join(f"    x{i} = {i}\n" for i in range(81))
    assert long_functions(f'def f():\n    """Doc."""\n{body}') == [("f", 1, 83, 81)]
    assert long_functions(f"def f():\n{body}") == [("f", 1, 82, 81)]
    assert long_functions(f'def f():\n    """Long because: one table."""\n{body}') == []
    eighty = "".join(f"    x{i} = {i}\n" for i in range(80))
    assert long_functions(f'def f():\n    """Doc."""\n{eighty}') == []
