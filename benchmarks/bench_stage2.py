"""Stage 2 at catalog scale: every compatible pair of the MGDB robot case, fast vs plain.

Run: python benchmarks/bench_stage2.py [case.yaml] [--runs N] [--loop-pairs N]
[--plain-pairs N] [--plain-all]

* ``evaluate_all`` (mdsel/select/fast.py: closed-form constraints, per-sample work only on
  the pairs not proven infeasible) on all pairs, ``--runs`` times: median wall and CPU time;
* the same model as a plain per-pair loop: ``evaluate_pairs`` called one pair at a time on
  ``--loop-pairs`` random pairs, timed and **extrapolated** to all pairs;
* the vectorised plain model (``evaluate_pairs`` on all samples of every pair, i.e. the old
  ``evaluate_all``) on ``--plain-pairs`` random pairs, extrapolated (``--plain-all``: measured
  on every pair, ~2 min);
* peak memory (``ru_maxrss``) after loading, after the fast runs, and at the end.

The loop and plain results are checked against the fast ones on the same pairs.
Targets (issue "Catalog scale"): fast < 10 s, < 2 GB peak, ≥ 20× faster than the loop.
"""

from __future__ import annotations

import argparse
import os
import platform
import resource
import statistics
import time

import numpy as np

from mdsel.case import load_case
from mdsel.select.evaluate import evaluate_pairs
from mdsel.select.fast import evaluate_fast
from mdsel.select.stage2 import evaluate_all


def rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux


def timed(fn):
    w, c = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - w, time.process_time() - c


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", nargs="?", default="cases/robot_joint_mgdb.yaml")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--loop-pairs", type=int, default=300)
    ap.add_argument("--plain-pairs", type=int, default=3000)
    ap.add_argument("--plain-all", action="store_true")
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args(argv)

    print(f"cores (os.cpu_count): {os.cpu_count()}, python {platform.python_version()}, "
          f"numpy {np.__version__}, load average {os.getloadavg()[0]:.2f}")  # fmt: skip
    case, t_load, _ = timed(lambda: load_case(a.case))
    c, ax, s = case.candidates, case.axes[0], case.settings
    prof = ax.profile
    im, ir = c.pairs()
    n = im.size
    print(f"case {a.case}: {n:,} pairs, {prof.n:,} samples/cycle, regeneration {s.regeneration}, "
          f"thermal {s.thermal}; loaded in {t_load:.2f} s; peak RSS {rss_mb():.0f} MB")  # fmt: skip
    rss_loaded = rss_mb()

    walls, cpus, res = [], [], None
    for _ in range(a.runs):
        res, w, cp = timed(lambda: evaluate_all(prof, c, s))
        walls.append(w)
        cpus.append(cp)
    stats = {}
    evaluate_fast(prof, c.motors, c.reducers, im, ir, s, stats=stats)
    rss_fast = rss_mb()
    t_fast = statistics.median(walls)
    print(f"\nevaluate_all (fast), {a.runs} runs: median {t_fast:.2f} s wall "
          f"(min {min(walls):.2f}, max {max(walls):.2f}), median {statistics.median(cpus):.2f} s "
          f"CPU; {int(res['feasible'].sum()):,} feasible")  # fmt: skip
    print(f"  breakdown (one run): closed forms + hull peaks {stats['t_closed_s']:.2f} s, "
          f"per-sample kernel {stats['t_samples_s']:.2f} s on {stats['survivors']:,} survivors, "
          f"plain path {stats['t_exact_s']:.2f} s on {stats['exact']:,} pairs; "
          f"{stats['pruned']:,} pruned; {stats['classes']} efficiency classes, "
          f"≤ {stats['candidates_max']:,} peak candidates per class")  # fmt: skip
    print(f"  peak RSS {rss_fast:.0f} MB ({rss_fast - rss_loaded:+.0f} MB over the loaded case)")

    rng = np.random.default_rng(a.seed)
    pick = np.sort(rng.choice(n, min(a.loop_pairs, n), replace=False))
    loop_t = []
    rows = None
    for _ in range(3):
        t = time.perf_counter()
        rows = [evaluate_pairs(prof, c.motors, c.reducers, [im[k]], [ir[k]], s) for k in pick]
        loop_t.append(time.perf_counter() - t)
    per_pair = statistics.median(loop_t) / pick.size
    t_loop = per_pair * n
    feas_loop = np.array([bool(r_["feasible"].iloc[0]) for r_ in rows])
    same = (feas_loop == res["feasible"].to_numpy()[pick]).all()
    print(f"\nplain per-pair loop: {per_pair * 1e3:.2f} ms/pair (median of 3 runs on {pick.size} "
          f"random pairs) -> {t_loop:.0f} s extrapolated to {n:,} pairs; "
          f"feasible flags identical to fast: {same}")  # fmt: skip

    if a.plain_all:
        pp = np.arange(n)
    else:
        pp = np.sort(rng.choice(n, min(a.plain_pairs, n), replace=False))
    plain, w, _ = timed(lambda: evaluate_pairs(prof, c.motors, c.reducers, im[pp], ir[pp], s))
    t_plain = w * n / pp.size
    same = (plain["feasible"].to_numpy() == res["feasible"].to_numpy()[pp]).all()
    how = "measured" if a.plain_all else f"on {pp.size:,} random pairs, extrapolated"
    print(f"plain vectorised model (old evaluate_all): {t_plain:.1f} s for {n:,} pairs ({how}); "
          f"feasible flags identical: {same}")  # fmt: skip

    print(f"\nspeed-up vs per-pair loop: {t_loop / t_fast:.0f}x; vs vectorised plain: "
          f"{t_plain / t_fast:.0f}x; peak RSS at the end {rss_mb():.0f} MB")  # fmt: skip
    checks = [
        ("time < 10 s", t_fast < 10, f"{t_fast:.2f} s"),
        ("peak RSS < 2 GB", rss_fast < 2048, f"{rss_fast:.0f} MB"),
        (">= 20x faster than the loop", t_loop / t_fast >= 20, f"{t_loop / t_fast:.0f}x"),
    ]
    for name, ok, val in checks:
        print(f"  target {name:30s} {val:>10s}  {'PASS' if ok else 'FAIL'}")


if __name__ == "__main__":
    main()
