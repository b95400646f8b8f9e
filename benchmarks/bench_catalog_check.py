"""``mdsel catalog check`` on a generated 100,000-row motor catalog (issue 23: the check was
quadratic in rows, 100k rows took more than 120 s). Target: a few seconds, linear in rows.

The rows are the SH-10030100 row of ``catalogs/elau_sh_selfcooled.csv`` (every value given)
with the rated torque raised a little from row to row (the rows stay sorted by the size
index) and distinct names; the sidecar is the shipped one (completion by the laws).

    python benchmarks/bench_catalog_check.py [--rows 100000] [--runs 3]
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "catalogs" / "elau_sh_selfcooled.csv"


def make_catalog(folder: Path, rows: int) -> Path:
    """A ``rows``-row copy of one complete row, sorted by M_n, names distinct."""
    lines = [ln for ln in SRC.read_text().splitlines() if ln and not ln.startswith("#")]
    header, row = lines[0], next(ln for ln in lines if ln.startswith("SH-10030100,"))
    cells = row.split(",")
    m_n = float(cells[2])
    out = [header]
    for i in range(rows):
        c = list(cells)
        c[0], c[1] = f"G{i:06d}", f"G{i}"
        c[2] = f"{m_n * (1 + 1e-7 * i):.10g}"
        out.append(",".join(c))
    path = folder / "big_sh.csv"
    path.write_text("\n".join(out) + "\n")
    shutil.copy(SRC.with_suffix(".yaml"), path.with_suffix(".yaml"))
    return path


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, nargs="+", default=[10_000, 100_000])
    ap.add_argument("--runs", type=int, default=3)
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT))
    from mdsel.commands.catalog import completed

    print(f"cpu_count {os.cpu_count()}")
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.rows:
            path = make_catalog(Path(tmp), n)
            times = []
            for _ in range(args.runs):
                t0 = time.perf_counter()
                cat = completed(path)
                times.append(time.perf_counter() - t0)
            assert len(cat) == n
            per_row = statistics.median(times) / n * 1e6
            print(f"{n:>8,} rows: median {statistics.median(times):.2f} s ({per_row:.1f} µs/row)")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak memory {peak:.0f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
