"""The whole real-maker pool (issue 22): the IMA (or any pool case) sized from every
shipped maker's motor and gearbox; stage 2 in process and on Dask.

Run: python benchmarks/bench_pool.py [case.yaml] [--workers 1 2] [--scheduler ADDRESS]
[--chunk 200000] [--profile] [--no-command]

Printed, each with the load average and CPU time beside the wall time:

* the case loaded (catalog reading and completion of ~800 motors, ~1,900 gearboxes);
* the whole-pool stage 2 in process (:func:`mdsel.select.pool.pool_stage2`): pairs per
  axis, pruned in closed form, scored per sample, feasible, units kept; pairs × axes per
  second; the peak RSS of this process;
* the same on a local Dask cluster of each ``--workers`` count (or a running
  ``--scheduler``): wall time of the chunks (cluster start-up apart), throughput, and a
  check that the kept units are the same;
* the whole command ``mdsel machine CASE --json`` in a child process under
  ``/usr/bin/time -v`` (wall, user + system CPU, peak RSS), unless ``--no-command``;
* with ``--profile``, the cProfile top entries of the in-process stage 2.

Targets (issue 22, on a quiet 2-core machine): whole command < 5 s, < 1 GB peak.
"""

from __future__ import annotations

import argparse
import cProfile
import os
import pstats
import resource
import subprocess
import sys
import time
from pathlib import Path

from mdsel.case import load_case
from mdsel.select.pool import pool_stage2
from mdsel.threads import pin_blas_threads


def load() -> str:
    return f"load {os.getloadavg()[0]:.2f}"


def timed(fn, *args, **kw):
    w, c = time.perf_counter(), time.process_time()
    out = fn(*args, **kw)
    return out, time.perf_counter() - w, time.process_time() - c


def command(case: str) -> None:
    tv = Path("/usr/bin/time")
    if not tv.exists():
        print("whole command: /usr/bin/time not found, skipped")
        return
    mdsel = Path(sys.executable).with_name("mdsel")
    before = load()
    run = subprocess.run(
        [str(tv), "-v", str(mdsel), "machine", case, "--json"],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    fields = {}
    for line in run.stderr.splitlines():
        key, _, value = line.strip().rpartition(": ")
        fields[key] = value
    cpu = float(fields.get("User time (seconds)", "nan")) + float(
        fields.get("System time (seconds)", "nan")
    )
    rss = int(fields.get("Maximum resident set size (kbytes)", "0")) / 1024
    print(
        f"whole command mdsel machine {case} --json: exit {run.returncode}, wall "
        f"{fields.get('Elapsed (wall clock) time (h:mm:ss or m:ss)')}, CPU {cpu:.1f} s, "
        f"peak RSS {rss:.0f} MB ({before} before, {load()} after)"
    )


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", nargs="?", default="cases/ima_pool.yaml")
    ap.add_argument("--workers", type=int, nargs="*", default=[1, 2])
    ap.add_argument("--scheduler")
    ap.add_argument("--chunk", type=int, default=200_000)
    ap.add_argument("--top", type=int, default=10)
    ap.add_argument("--profile", action="store_true")
    ap.add_argument("--no-command", action="store_true")
    a = ap.parse_args(argv)
    pin_blas_threads()
    print(f"cores: {os.cpu_count()}, {load()}")
    case, w, c = timed(load_case, a.case)
    problem = case.machine_problem()
    cand = case.candidates
    print(
        f"case loaded: {len(cand.motors)} motors ({cand.motors['family'].nunique()} families), "
        f"{len(cand.reducers)} reducers ({cand.reducers['family'].nunique()} families), "
        f"{cand.n_pairs:,} pairs per axis, {len(case.axes)} axes: wall {w:.2f} s, "
        f"CPU {c:.2f} s ({load()})"
    )
    prof = cProfile.Profile() if a.profile else None
    if prof:
        prof.enable()
    (_, st), w, c = timed(pool_stage2, problem, None, a.chunk, None, None, a.top)
    if prof:
        prof.disable()
    n = sum(st["pairs"])
    print(f"stage 2 in process: wall {w:.2f} s, CPU {c:.2f} s ({load()}): "
          f"{n / c:,.0f} pair-axes per CPU second")  # fmt: skip
    for k in ("pairs", "pruned", "scored", "feasible"):
        print(f"  {k:9s} per axis: {st[k]}  (sum {sum(st[k]):,})")
    print(f"  units feasible on some axis {st['feasible_units']:,}, kept {st['kept']:,}; "
          f"{st['chunks']} chunks of {st['chunk_pairs']:,} pairs")  # fmt: skip
    print(f"  peak RSS of this process: "
          f"{resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")  # fmt: skip
    if prof:
        pstats.Stats(prof).sort_stats("tottime").print_stats(15)
    if a.workers or a.scheduler:
        dask(problem, st, a)
    if not a.no_command:
        command(a.case)


def dask(problem, ref: dict, a) -> None:
    try:
        from mdsel.study.stage2 import dask_mapper
    except ImportError:
        print('Dask: not installed (pip install ".[distributed]")')
        return
    runs = [(None, a.scheduler)] if a.scheduler else [(k, None) for k in a.workers]
    for workers, sched in runs:
        mapper = dask_mapper(sched, workers)
        (_, st), w, c = timed(pool_stage2, problem, mapper, a.chunk, None, None, a.top)
        n = sum(st["pairs"])
        same = st["kept"] == ref["kept"] and st["feasible"] == ref["feasible"]
        who = sched or f"{workers} worker(s)"
        print(f"stage 2 on Dask, {who}: wall {w:.2f} s incl. cluster start-up, this process "
              f"CPU {c:.2f} s, the chunks' CPU {st['cpu_s']:.2f} s ({load()}): "
              f"{n / w:,.0f} pair-axes per wall second; same kept units: {same}")  # fmt: skip


if __name__ == "__main__":
    main()
