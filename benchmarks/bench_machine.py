"""`mdsel machine cases/ima.yaml` end to end (case loading included), in process.

Run: python benchmarks/bench_machine.py [case.yaml] [--runs 5]
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import resource
import statistics
import time

from mdsel.cli import main


def run(case: str, runs: int) -> None:
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        with contextlib.redirect_stdout(io.StringIO()):
            code = main(["machine", case, "--json"])
        times.append(time.perf_counter() - t)
        assert code == 0
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"cores: {os.cpu_count()}, peak RSS: {rss:.0f} MB")
    print(
        f"mdsel machine {case}: median {statistics.median(times):.2f} s over {runs} runs "
        f"(min {min(times):.2f}, max {max(times):.2f}); target < 3 s"
    )


if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("case", nargs="?", default="cases/ima.yaml")
    p.add_argument("--runs", type=int, default=5)
    a = p.parse_args()
    run(a.case, a.runs)
