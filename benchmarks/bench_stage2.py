"""Stage 2 at catalog scale: every compatible pair of the MGDB robot case, fast vs plain.

Run: python benchmarks/bench_stage2.py [case.yaml] [--runs N] [--loop-pairs N]
[--convex-pairs N] [--plain-pairs N] [--plain-all] [--frame-loop]

All ratios come from one run of this script, on one machine state:

* ``evaluate_all`` (mdsel/pairs/fast.py: closed-form constraints, per-sample work only on
  the pairs not proven infeasible) on all pairs, ``--runs`` times: median wall and CPU time;
* **the plain numpy loop** (the honest baseline): the model itself,
  ``mdsel.model.pair.score_pairs``, called one pair at a time on numpy arrays gathered once
  (no pandas in the loop), on ``--loop-pairs`` random pairs, extrapolated to all pairs;
* **one convex problem per pair, CORDS style** (a stand-in: cvxpy + Clarabel; per pair the
  current samples are the variables, ``k_t1 I = M`` the equality, ``|I| <= I_max`` the peak
  limit, copper energy the objective): measured on ``--convex-pairs`` random pairs and
  extrapolated;
* the vectorised plain model (``evaluate_pairs`` on all samples of every pair) on
  ``--plain-pairs`` random pairs, extrapolated (``--plain-all``: on every pair, ~2 min);
* ``--frame-loop``: the old baseline, ``evaluate_pairs`` one pair at a time (a pandas frame
  per pair), for comparison with earlier figures only;
* peak memory (``ru_maxrss``) after loading, after the fast runs, and at the end.

The loop results are checked against the fast ones on the same pairs (feasible flags,
energies of the feasible pairs). Targets (issue 14): fast < 0.7 s and >= 30x the plain loop.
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
from mdsel.model.pair import MOTOR_KEYS, REDUCER_KEYS, score_pairs
from mdsel.pairs.evaluate import evaluate_pairs
from mdsel.pairs.fast import evaluate_fast
from mdsel.pairs.stage2 import evaluate_all
from mdsel.threads import pin_blas_threads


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
    ap.add_argument("--loop-pairs", type=int, default=1000)
    ap.add_argument("--convex-pairs", type=int, default=10)
    ap.add_argument("--frame-loop", action="store_true")
    ap.add_argument("--plain-pairs", type=int, default=3000)
    ap.add_argument("--plain-all", action="store_true")
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args(argv)
    pin_blas_threads()  # as the CLI: one BLAS thread (a threaded gemv spins on busy cores)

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
    t_loop, feas_loop, e_loop = plain_loop(prof, c, im, ir, pick, s)
    per_pair = t_loop / pick.size
    t_loop = per_pair * n
    fast_feas = res["feasible"].to_numpy()[pick]
    fast_e = res["energy_J"].to_numpy()[pick]
    same = (feas_loop == fast_feas).all()
    close = np.allclose(e_loop[fast_feas], fast_e[fast_feas], rtol=1e-9)
    print(f"\nplain numpy loop (model per pair): {per_pair * 1e3:.3f} ms/pair (median of 3 runs "
          f"on {pick.size} random pairs) -> {t_loop:.1f} s extrapolated to {n:,} pairs; "
          f"feasible flags identical to fast: {same}; energies of feasible pairs "
          f"equal to 1e-9: {close}")  # fmt: skip

    cpick = np.sort(rng.choice(n, min(a.convex_pairs, n), replace=False))
    t_cvx = convex_per_pair(prof, c, im, ir, cpick)
    print(f"one convex problem per pair (cvxpy + Clarabel, CORDS-style stand-in): "
          f"{t_cvx:.3f} s/pair on {cpick.size} random pairs -> {t_cvx * n / 3600:.1f} h "
          f"extrapolated to {n:,} pairs")  # fmt: skip

    if a.frame_loop:
        fl = []
        for _ in range(3):
            t = time.perf_counter()
            for k in pick[:300]:
                evaluate_pairs(prof, c.motors, c.reducers, [im[k]], [ir[k]], s)
            fl.append((time.perf_counter() - t) / min(300, pick.size))
        print(f"old baseline, evaluate_pairs per pair (a pandas frame each): "
              f"{statistics.median(fl) * 1e3:.2f} ms/pair")  # fmt: skip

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

    print(f"\nspeed-up vs the plain numpy loop: {t_loop / t_fast:.1f}x; vs one convex problem "
          f"per pair: {t_cvx * n / t_fast:,.0f}x; vs vectorised plain: {t_plain / t_fast:.0f}x; "
          f"peak RSS at the end {rss_mb():.0f} MB")  # fmt: skip
    checks = [
        ("time < 0.7 s", t_fast < 0.7, f"{t_fast:.2f} s"),
        ("peak RSS < 2 GB", rss_fast < 2048, f"{rss_fast:.0f} MB"),
        (">= 30x the plain numpy loop", t_loop / t_fast >= 30, f"{t_loop / t_fast:.1f}x"),
    ]
    for name, ok, val in checks:
        print(f"  target {name:30s} {val:>10s}  {'PASS' if ok else 'FAIL'}")


def plain_loop(prof, c, im, ir, pick, s):
    """The model one pair at a time on numpy arrays (gathered once): median of 3 runs."""
    M = {k: c.motors[k].to_numpy(float) for k in MOTOR_KEYS if k in c.motors}
    R = {k: c.reducers[k].to_numpy(float) for k in REDUCER_KEYS if k in c.reducers}
    times, feas, energy = [], np.zeros(pick.size, bool), np.zeros(pick.size)
    for _ in range(3):
        t = time.perf_counter()
        for j, k in enumerate(pick):
            a, b = im[k], ir[k]
            out = score_pairs(prof, {q: v[a : a + 1] for q, v in M.items()},
                              {q: v[b : b + 1] for q, v in R.items()}, s)  # fmt: skip
            feas[j], energy[j] = out["feasible"][0], out["energy_J"][0]
        times.append(time.perf_counter() - t)
    return statistics.median(times), feas, energy


def convex_per_pair(prof, c, im, ir, pick) -> float:
    """Seconds per pair of one convex problem per pair (cvxpy + Clarabel)."""
    import cvxpy as cp

    w = np.asarray(prof.w, float)
    t0 = time.perf_counter()
    for k in pick:
        m, r = c.motors.iloc[im[k]], c.reducers.iloc[ir[k]]
        beta = float(r["beta"])
        M = (
            beta * (m["J_m_kgm2"] + r["J_r_kgm2"]) * prof.omega_l_dot
            + beta * m["d_m"] * (prof.omega_l)
            + prof.L / (beta * float(r["eta_dir"]))
        )  # Eq. 22 (direct efficiency: a stand-in)
        I = cp.Variable(prof.n)
        cons = [float(m["k_t1"]) * I == M, cp.abs(I) <= float(m["I_max_A"])]
        obj = cp.Minimize(float(m["d_r"] * m["R_ohm"]) * (w @ cp.square(I)))
        cp.Problem(obj, cons).solve(solver=cp.CLARABEL)
    return (time.perf_counter() - t0) / pick.size


if __name__ == "__main__":
    main()
