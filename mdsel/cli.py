"""Command line: builds the parser, dispatches to :mod:`mdsel.commands` and maps
exceptions to exit codes.

Errors from :mod:`mdsel.exceptions` become one line on stderr and the error's exit code
(``docs/errors.md``); no traceback unless ``MDSEL_DEBUG=1``.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import sys
from pathlib import Path

from mdsel.commands import Outcome
from mdsel.exceptions import MdselError
from mdsel.objectives import OBJECTIVES
from mdsel.outdir import Terminated, terminate_raises
from mdsel.threads import pin_blas_threads

INTERNAL_ERROR = 70
TERMINATED = 143  # 128 + SIGTERM, as a shell reports a process killed by it


# Each command is imported when it runs, so ``mdsel --help`` stays fast.
def _evaluate(args) -> Outcome:
    from mdsel.commands import evaluate

    return evaluate.run(args)


def _axis(args) -> Outcome:
    from mdsel.commands import axis

    return axis.run(args)


def _machine(args) -> Outcome:
    from mdsel.commands import machine

    return machine.run(args)


def _catalog_show(args) -> Outcome:
    from mdsel.commands import catalog

    return catalog.show(args)


def _catalog_list(args) -> Outcome:
    from mdsel.commands import catalog

    return catalog.list_shipped(args)


def _catalog_check(args) -> Outcome:
    from mdsel.commands import catalog

    return catalog.check(args)


def _import_mgdb(args) -> Outcome:
    from mdsel.commands import import_mgdb

    return import_mgdb.run(args)


def _import_odc(args) -> Outcome:
    from mdsel.commands import import_odc

    return import_odc.run(args)


# bounds of the command-line numbers (docs/errors.md, "Limits"); a value outside is a usage
# error (exit 2, argparse's usage line first)
MAX_TOP = 10_000
MAX_SEED = 2**32 - 1  # as optimizer.seed (case.MAX_SEED)
MAX_WORKERS = 256
MAX_CONNECT_TIMEOUT_S = 600.0


def _bounded_int(lo: int, hi: int):
    """An argparse type: an integer from ``lo`` to ``hi``."""

    def parse(text: str) -> int:
        try:
            value = int(text, 10)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{value} is outside {lo} to {hi:,}")
        return value

    parse.__name__ = "integer"
    return parse


def _timeout(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not 0 < value <= MAX_CONNECT_TIMEOUT_S:  # NaN fails too
        raise argparse.ArgumentTypeError(f"{text} s is outside (0, {MAX_CONNECT_TIMEOUT_S:g}] s")
    return value


def _address(text: str) -> str:
    from mdsel.study.cluster import check_address

    try:
        return check_address(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _study_samples(text: str) -> int:
    from mdsel.study.cluster import MAX_STUDY_SAMPLES

    return _bounded_int(1, MAX_STUDY_SAMPLES)(text)


def _pool_case(path) -> bool:
    """Whether the case file at ``path`` scores its whole pool in chunks
    (``optimizer.stage2: feasible``), which ``--scheduler``/``--workers`` can run on Dask;
    a file that cannot be read says so later, when the case is loaded."""
    from mdsel.keys import parse_yaml, read_text

    try:
        raw = parse_yaml(read_text(Path(path)), str(path))
        return raw.get("optimizer", {}).get("stage2") == "feasible"
    except Exception:  # any problem of the file is the case loader's to report
        return False


def _check_combinations(args) -> None:
    """Options that do nothing without another one are usage errors, not silently ignored."""
    parser = getattr(args, "usage", None)
    if parser is None:
        return
    if getattr(args, "chart", None):
        if args.command == "axis" and not (args.html or args.plot):
            parser.error("--chart draws its pair in the HTML report: give --html FILE too")
        if args.command == "machine" and not args.out:
            parser.error("--chart draws its pair in the --out report: give --out DIR too")
    if args.command == "machine" and args.uncertainty is None and not _pool_case(args.case):
        for opt, given in (
            ("--scheduler", args.scheduler is not None),
            ("--workers", args.workers is not None),
            ("--connect-timeout", args.connect_timeout is not None),
        ):
            if given:
                parser.error(
                    f"{opt} is for the uncertainty study (or a whole-pool case, "
                    "optimizer.stage2: feasible): give --uncertainty N too"
                )
        if args.seed is not None:
            parser.error("--seed is the seed of the uncertainty draws: give --uncertainty N too")
    if args.command == "machine" and args.scheduler is not None and args.workers is not None:
        parser.error("--workers sizes the local cluster; a --scheduler has its own workers")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="mdsel",
        description="Optimal selection of the motor-reducer unit of servo axes "
        "(Meoni & Carricato 2018, and beyond).",
    )
    sub = p.add_subparsers(dest="command", required=True)

    e = sub.add_parser("evaluate", help="evaluate one motor-reducer pair on one axis exactly")
    e.add_argument("case", type=Path)
    e.add_argument("--motor", required=True, help="motor name (or paper label, e.g. M2)")
    e.add_argument("--reducer", required=True, help="reducer name, label (R6) or 'direct'")
    e.add_argument("--axis", help="axis name (needed when the case has several)")
    e.add_argument("--json", action="store_true", help="print one JSON object")
    e.add_argument("--verbose", action="store_true", help="add the method detail")
    e.set_defaults(func=_evaluate)

    objectives = list(OBJECTIVES)
    a = sub.add_parser("axis", help="stage 1 + 2 on a single-axis case")
    a.add_argument("case", type=Path)
    a.add_argument("--axis", help="axis name (needed when the case has several)")
    a.add_argument("--objective", choices=objectives)
    a.add_argument("--plot", type=Path, help="write the (M_n, beta) map to this PNG")
    a.add_argument("--html", type=Path, help="write a self-contained HTML report here")
    a.add_argument(
        "--chart",
        action="append",
        metavar="MOTOR+REDUCER",
        help="also chart this pair (torque-speed, cycle) in the HTML report; repeatable",
    )
    a.add_argument("--json", action="store_true")
    a.add_argument("--verbose", action="store_true", help="add the method detail")
    a.add_argument(
        "--top", type=_bounded_int(1, MAX_TOP), default=10,
        help=f"shortlist length (1 to {MAX_TOP:,})",
    )  # fmt: skip
    a.set_defaults(func=_axis, usage=a)

    m = sub.add_parser("machine", help="multi-axis machine: common unit, fewest distinct units")
    m.add_argument("case", type=Path)
    m.add_argument("--max-units", type=int, help="cap on the number of distinct units K")
    m.add_argument("--objective", choices=objectives)
    m.add_argument(
        "--count",
        choices=["units", "motors", "reducers", "parts"],
        default="units",
        help="what 'distinct' counts",
    )
    m.add_argument("--direct-drive", action="store_true", help="force direct drive (beta = 1)")
    m.add_argument("--out", type=Path, help="write JSON, CSV, maps and an HTML report here")
    m.add_argument(
        "--chart",
        action="append",
        metavar="MOTOR+REDUCER",
        help="also chart this pair on every axis in the --out report; repeatable",
    )
    m.add_argument("--json", action="store_true")
    m.add_argument("--verbose", action="store_true", help="add the method detail")
    m.add_argument(
        "--top", type=_bounded_int(1, MAX_TOP), default=10,
        help=f"shortlist length (1 to {MAX_TOP:,})",
    )  # fmt: skip
    m.add_argument(
        "--uncertainty",
        type=_study_samples,
        metavar="N",
        help="also draw the estimated catalog values N times (1 to 100,000) and report how "
        "often the answer stays feasible and best (Dask; pip install '.[distributed]')",
    )
    m.add_argument(
        "--seed", type=_bounded_int(0, MAX_SEED),
        help="seed of the uncertainty draws (0 to 2**32-1; default 0)",
    )  # fmt: skip
    m.add_argument(
        "--scheduler", type=_address,
        help="address of a running Dask scheduler, [tcp|tls|ws|wss://]HOST:PORT (default: "
        "a local cluster)",
    )  # fmt: skip
    m.add_argument(
        "--workers", type=_bounded_int(1, MAX_WORKERS),
        help=f"workers of the local Dask cluster (1 to {MAX_WORKERS})",
    )  # fmt: skip
    m.add_argument(
        "--connect-timeout", type=_timeout, metavar="S",
        help="seconds to reach the --scheduler, and to wait for its first worker "
        "(default 10)",
    )  # fmt: skip
    m.set_defaults(func=_machine, usage=m)

    c = sub.add_parser("catalog", help="inspect, check and import catalogs")
    csub = c.add_subparsers(dest="catalog_command", required=True)
    s = csub.add_parser("show", help="print a family with derived coefficients")
    s.add_argument("file", type=Path)
    s.add_argument("--json", action="store_true", help="every component, every parameter, SI")
    s.set_defaults(func=_catalog_show)
    li = csub.add_parser("list", help="the catalogs shipped with mdsel: name, kind, rows, source")
    li.set_defaults(func=_catalog_list)
    k = csub.add_parser("check", help="validate a catalog; non-zero exit on problems")
    k.add_argument("file", type=Path)
    k.set_defaults(func=_catalog_check)
    g = csub.add_parser("import-mgdb", help="convert MGDB CSVs into mdsel catalogs")
    g.add_argument("dir", type=Path)
    g.add_argument("--out", type=Path, required=True)
    g.set_defaults(func=_import_mgdb)
    o = csub.add_parser(
        "import-odc", help="convert open drive-train catalogue tables into mdsel catalogs"
    )
    o.add_argument("dir", type=Path)
    o.add_argument("--out", type=Path, required=True)
    o.set_defaults(func=_import_odc)
    return p


@contextlib.contextmanager
def _quiet_native_stdout():
    """Collect our output in a buffer and send native writes to fd 1 (e.g. the HiGHS banner
    printed by the C library) to /dev/null, so stdout carries only mdsel's own output."""
    buf = io.StringIO()
    try:
        sys.stdout.flush()
        saved = os.dup(1)
    except (OSError, ValueError):  # no real fd 1 (embedded, captured): nothing to redirect
        with contextlib.redirect_stdout(buf):
            yield buf
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        with contextlib.redirect_stdout(buf):
            yield buf
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    _check_combinations(args)
    pin_blas_threads()
    with terminate_raises():  # SIGTERM anywhere in a command (a Dask study included)
        return _run(args)


def _run(args) -> int:
    try:
        with _quiet_native_stdout() as buf:
            outcome = args.func(args)
        text = buf.getvalue() + outcome.text
        sys.stdout.write(text if text.endswith("\n") else text + "\n")
        sys.stdout.flush()
        if outcome.why is not None:  # e.g. nothing feasible (6): the report is printed too
            sys.stderr.write(f"mdsel: error: {' '.join(outcome.why.split())}\n")
        return outcome.code
    except MdselError as exc:
        if os.environ.get("MDSEL_DEBUG"):
            raise
        msg = " ".join(str(exc).split())
        sys.stderr.write(f"mdsel: error: {msg}\n")
        return exc.exit_code
    except KeyboardInterrupt:
        sys.stderr.write("mdsel: interrupted\n")
        return 130
    except Terminated:
        sys.stderr.write("mdsel: terminated\n")
        return TERMINATED
    except BrokenPipeError:
        return 0
    except Exception as exc:  # a bug: still one line, and a distinct code
        if os.environ.get("MDSEL_DEBUG"):
            raise
        sys.stderr.write(
            f"mdsel: internal error: {type(exc).__name__}: {exc} (set MDSEL_DEBUG=1 for details)\n"
        )
        return INTERNAL_ERROR


if __name__ == "__main__":
    sys.exit(main())
