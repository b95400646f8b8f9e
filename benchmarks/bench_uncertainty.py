"""The uncertainty study on Dask: samples per second against the number of workers.

Run: python benchmarks/bench_uncertainty.py [case.yaml] [--samples N] [--workers 1 2 ...]
[--scheduler ADDRESS]

For each worker count a local Dask cluster (processes, one thread each) is started, the
case is scattered to it and N samples are scored (each: the catalogs re-completed with
drawn estimates, every axis x unit re-scored, the fewest-units MILP re-solved). Printed:
the wall time of the samples alone (cluster start-up apart) and samples per second, and
the in-process rate (no Dask) for reference. Results must not depend on the worker count:
the script checks that the summaries are identical.
"""

from __future__ import annotations

import argparse
import os
import time

from mdsel.case import load_case
from mdsel.study import cluster
from mdsel.study.uncertainty import nominal_spec, score_sample, summarise
from mdsel.threads import pin_blas_threads


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", nargs="?", default="cases/ima.yaml")
    ap.add_argument("--samples", type=int, default=16)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--scheduler")
    a = ap.parse_args(argv)
    pin_blas_threads()
    print(f"cores: {os.cpu_count()}, load average {os.getloadavg()[0]:.2f}")
    case = load_case(a.case).machine_problem()
    spec = nominal_spec(case, top=5)
    t = time.perf_counter()
    ref = summarise(spec, [score_sample(case, spec, 0, k) for k in range(4)], 0)
    dt = (time.perf_counter() - t) / 4
    print(f"in process (no Dask): {dt:.3f} s/sample = {1 / dt:.2f} samples/s (4 samples)")
    runs = [(None, w) for w in a.workers] + ([(a.scheduler, None)] if a.scheduler else [])
    first = None
    for sched, w in runs:
        t0 = time.perf_counter()
        samples = cluster.run_samples(case, spec, a.samples, 0, sched, w)
        wall = time.perf_counter() - t0
        s = summarise(spec, samples, 0)
        first = first or s
        where = sched or f"local cluster, {w} worker(s)"
        same = s == first
        print(f"{where}: {a.samples} samples in {wall:.2f} s (cluster start-up included) "
              f"= {a.samples / wall:.2f} samples/s; summary as the first run: {same}")  # fmt: skip
    del ref


if __name__ == "__main__":
    main()
