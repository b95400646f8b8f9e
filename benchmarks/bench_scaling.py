"""How stage 2 (fast ``evaluate_all``) scales with the number of pairs and of samples.

Run: python benchmarks/bench_scaling.py [case.yaml] [--runs N]

* pairs: random subsets of the compatible pairs of the case (default: the MGDB robot
  joint), on its own profile;
* samples: the robot profile linearly interpolated onto 2,000 … 50,000 uniform samples per
  cycle (``Profile`` objects built here), all pairs.

Prints the median wall and CPU time of ``--runs`` runs, CPU ns per pair × sample, the
number of pairs scored per sample (survivors) and the peak RSS; the cost should grow
linearly or better in pairs × samples.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import time

import numpy as np

from mdsel.case import load_case
from mdsel.load.profile import Profile
from mdsel.pairs.fast import evaluate_fast


def resample(p: Profile, n: int) -> Profile:
    t = np.linspace(p.t[0], p.t[-1], n)
    return Profile(
        t,
        np.interp(t, p.t, p.omega_l),
        np.interp(t, p.t, p.omega_l_dot),
        np.interp(t, p.t, p.L),
        name=f"{p.name} ({n} samples)",
    )


def run(prof, c, im, ir, s, runs):
    times, cpus, stats = [], [], {}
    for _ in range(runs):
        stats = {}
        t, cp = time.perf_counter(), time.process_time()
        evaluate_fast(prof, c.motors, c.reducers, im, ir, s, stats=stats)
        times.append(time.perf_counter() - t)
        cpus.append(time.process_time() - cp)
    return statistics.median(times), statistics.median(cpus), stats


def row(label, t, cpu, stats):
    ns = cpu / (stats["pairs"] * stats["samples"]) * 1e9
    return (
        f"{label:>10s} {stats['pairs']:>8,} {stats['samples']:>8,} {t:>8.3f} {cpu:>8.3f} "
        f"{ns:>8.3f} "
        f"{stats['survivors']:>9,} {stats['t_closed_s']:>8.3f} {stats['t_samples_s']:>8.3f} "
        f"{stats['candidates_max']:>7,}"
    )


HEAD = (
    f"{'':>10s} {'pairs':>8s} {'samples':>8s} {'wall s':>8s} {'CPU s':>8s} {'ns/p·s':>8s} "
    f"{'survivor':>9s} "
    f"{'closed s':>8s} {'kernel s':>8s} {'cand.':>7s}"
)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", nargs="?", default="cases/robot_joint_mgdb.yaml")
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args(argv)
    case = load_case(a.case)
    c, s, prof = case.candidates, case.settings, case.axes[0].profile
    im, ir = c.pairs()
    n = im.size
    print(f"cores (os.cpu_count): {os.cpu_count()}, load average {os.getloadavg()[0]:.2f}; "
          f"{a.case}: {n:,} pairs, {prof.n:,} samples; median of {a.runs} runs")  # fmt: skip
    rng = np.random.default_rng(0)
    print("\nvs pairs (own profile)\n" + HEAD)
    for k in (1_000, 3_000, 10_000, 30_000, n):
        k = min(k, n)
        pick = np.sort(rng.choice(n, k, replace=False))
        print(row("pairs", *run(prof, c, im[pick], ir[pick], s, a.runs)))
    print("\nvs samples per cycle (all pairs, profile resampled)\n" + HEAD)
    for k in (2_000, 5_000, 12_000, 25_000, 50_000):
        print(row("samples", *run(resample(prof, k), c, im, ir, s, a.runs)))
    print(f"\npeak RSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")


if __name__ == "__main__":
    main()
