"""Stage 1 on the winch: multistart SLSQP (the paper's, and the commands' seeded one) vs a
dense grid search reaching the same value.

Run: python benchmarks/bench_stage1.py [case.yaml] — prints cores, peak memory, medians.
"""

from __future__ import annotations

import os
import resource
import statistics
import sys
import time

import numpy as np

from mdsel.case import load_case
from mdsel.continuous.problem import build_problem


def main(path="cases/winch_phase_3000.yaml", repeats=3):
    case = load_case(path)
    prob = build_problem(
        case.candidates,
        case.motor_families[0].family,
        case.reducer_families[0].family,
        [a.profile for a in case.axes],
        case.settings,
    )
    t_ms, res = [], None
    for _ in range(repeats):
        t = time.perf_counter()
        res = prob.solve(case.optimizer.n_starts, case.optimizer.seed)
        t_ms.append(time.perf_counter() - t)
    target = res.value
    # the commands' default seeding: a 16² grid + the Sobol points, SLSQP from 3 valleys
    t_seeded = []
    for _ in range(repeats):
        t = time.perf_counter()
        seeded = prob.solve(case.optimizer.n_starts, case.optimizer.seed, 16, 3)
        t_seeded.append(time.perf_counter() - t)
    # grid search: refine n until the best feasible grid value is within 0.1 % of the optimum
    n, t_grid, best = 20, None, np.inf
    while n <= 640:
        t = time.perf_counter()
        g = prob.grid(n)
        feas = np.all([m >= 0 for m in g["margins"].values()], axis=0)
        best = float(np.min(np.where(feas, g["objective"], np.inf)))
        t_grid = time.perf_counter() - t
        if best <= target * 1.001:
            break
        n *= 2
    ms = statistics.median(t_ms)
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"cores: {os.cpu_count()}, peak RSS: {rss:.0f} MB")
    print(
        f"multistart ({case.optimizer.n_starts} starts): median {ms:.3f} s over {repeats} runs, "
        f"optimum {target / 1e3:.3f} kJ at M_n {res.M_n_Nm:.2f} N m, beta {res.beta:.3f}"
    )
    print(
        f"seeded (16² grid + {case.optimizer.n_starts} Sobol, 3 SLSQP runs): median "
        f"{statistics.median(t_seeded):.3f} s, optimum {seeded.value / 1e3:.3f} kJ"
    )
    print(
        f"grid search {n}x{n}: {t_grid:.3f} s, best feasible {best / 1e3:.3f} kJ "
        f"({(best / target - 1) * 100:+.3f} %)"
    )
    print(f"ratio grid / multistart: {t_grid / ms:.1f}")
    print(f"ratio grid / seeded: {t_grid / statistics.median(t_seeded):.1f}")


if __name__ == "__main__":
    main(*sys.argv[1:2])
