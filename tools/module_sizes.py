"""Module sizes of mdsel/ at two commits: the largest modules and the long functions.

For each commit, every ``mdsel/**/*.py`` file is read from git (no checkout) and parsed
with ``ast``; a function's length is ``end_lineno - lineno + 1`` (decorators excluded,
docstring included), and methods and nested functions count on their own. Prints a
Markdown table of the ``--top`` largest modules (by the larger of the two counts; a module
that exists at one commit only shows "-" at the other) and the functions over
``--limit`` lines at each commit.

Run:  python tools/module_sizes.py BASE [HEAD] [--top 15] [--limit 80]
e.g.  python tools/module_sizes.py 7f1364a HEAD   (7f1364a: main before issue 12's work)
"""

from __future__ import annotations

import argparse
import ast
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _git(*args: str) -> str:
    return subprocess.run(
        ["git", *args], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout


def sources(commit: str) -> dict[str, str]:
    """Path -> text of every Python file under mdsel/ at ``commit``."""
    names = _git("ls-tree", "-r", "--name-only", commit, "--", "mdsel").split()
    return {n: _git("show", f"{commit}:{n}") for n in names if n.endswith(".py")}


def long_functions(text: str, limit: int) -> list[tuple[str, int]]:
    """(qualified name, lines) of every function in ``text`` longer than ``limit`` lines."""
    out: list[tuple[str, int]] = []

    def visit(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                name = f"{prefix}{child.name}"
                if not isinstance(child, ast.ClassDef):
                    n = (child.end_lineno or child.lineno) - child.lineno + 1
                    if n > limit:
                        out.append((name, n))
                visit(child, name + ".")
            else:
                visit(child, prefix)

    visit(ast.parse(text), "")
    return out


def lines(text: str) -> int:
    return len(text.splitlines())


def report(base: str, head: str, top: int, limit: int) -> str:
    a, b = sources(base), sources(head)
    names = sorted(set(a) | set(b), key=lambda n: -max(lines(a.get(n, "")), lines(b.get(n, ""))))
    rows = [f"| module | {base} | {head} |", "|---|---:|---:|"]
    for n in names[:top]:
        before = str(lines(a[n])) if n in a else "-"
        after = str(lines(b[n])) if n in b else "-"
        rows.append(f"| {n} | {before} | {after} |")
    total = [sum(lines(t) for t in s.values()) for s in (a, b)]
    rows.append(f"| all of mdsel/ ({len(a)} / {len(b)} files) | {total[0]} | {total[1]} |")
    out = ["\n".join(rows)]
    for commit, src in ((base, a), (head, b)):
        found = sorted(
            ((f"{p}::{f}", k) for p, t in src.items() for f, k in long_functions(t, limit)),
            key=lambda x: -x[1],
        )
        out.append(f"\nfunctions over {limit} lines at {commit}: {len(found)}")
        out += [f"  {k:4d}  {name}" for name, k in found]
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("base")
    ap.add_argument("head", nargs="?", default="HEAD")
    ap.add_argument("--top", type=int, default=15, help="modules listed (default 15)")
    ap.add_argument("--limit", type=int, default=80, help="long function, lines (default 80)")
    args = ap.parse_args(argv)
    try:
        print(report(args.base, args.head, args.top, args.limit))
    except subprocess.CalledProcessError as exc:
        print(f"module_sizes: git failed: {exc.stderr.strip()}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
