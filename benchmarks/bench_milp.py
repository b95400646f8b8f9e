"""Benchmark of the machine-level MILP: 200 axes × 5,040 candidate units (fixed seed).

    python benchmarks/bench_milp.py                   # presolve, fewest_units, full sweep
    python benchmarks/bench_milp.py --motors 952      # 19,992 units
    python benchmarks/bench_milp.py --sweep 20        # sweep K_min … K_min+19
    python benchmarks/bench_milp.py --sweep-gap 1e-3 --workers 2 --sweep-check 3,10,30,60,100
    python benchmarks/bench_milp.py --baseline        # + HiGHS on the full model

The presolve line times the sort-based dominance against the quadratic all-pairs check it
replaced (tests/assign/milp/test_presolve.py), on the same columns, as a ratio. The sweep
runs with ``--sweep-gap`` and ``--workers``; ``--sweep-check`` re-solves the listed K with
the default gap (1e-7) and prints the relative energy error of the sweep at those K.

The machine is generated, physics-like (so that feasibility and energy have the structure of
real catalogs, not noise): 240 motors (rated torque 0.3–60 N·m, log-uniform; max speed
falling with size; rotor inertia, copper and iron loss coefficients scaling with size) × 21
reducer options (direct drive, and 4 frame sizes × ratios 3, 4, 5, 7, 10 with output torque
and input speed limits) = 5,040 units; 200 axes with load power 5 W–2.5 kW and max speed
8–450 rad/s. A unit is feasible when its rms and peak motor torque, motor speed and reducer
limits hold; its energy per cycle is load energy / η + copper + iron losses, with 2 % noise.
Feasible density ≈ 33 %; every axis has 25+ feasible units.
"""

from __future__ import annotations

import argparse
import itertools
import os
import resource
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mdsel.assign import milp
from mdsel.assign.milp import assign, energy, fewest_units, tradeoff
from mdsel.assign.milp.parts import structure_for
from mdsel.assign.milp.presolve import dominated_columns

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "select" / "milp"))
from test_presolve import quadratic_dominated_columns  # the reference: the replaced presolve


def generate_machine(n_axes=200, n_motors=240, seed=0):
    """(feasible, energy, unit_motor, unit_reducer) of a generated machine."""
    rng = np.random.default_rng(seed)
    rpm = 2 * np.pi / 60
    T_n = np.exp(rng.uniform(np.log(0.3), np.log(60.0), n_motors))  # rated torque
    n_max = (
        np.clip(7000 * (T_n / 0.3) ** -0.18 * rng.uniform(0.85, 1.15, n_motors), 1500, 9000) * rpm
    )
    J_m = 1.2e-5 * T_n**1.4 * rng.uniform(0.8, 1.25, n_motors)  # rotor inertia
    c_cu = 8.0 / T_n * rng.uniform(0.8, 1.25, n_motors)  # W/(N·m)²
    k_fe = 2e-3 * T_n**0.8 * rng.uniform(0.8, 1.25, n_motors)  # W/(rad/s)
    ratio, T_out, n_in, J_r, eta, name = [1.0], [np.inf], [np.inf], [0.0], [1.0], [None]
    for f, (Tf, nf, Jf) in enumerate(
        zip(
            [12.0, 45.0, 160.0, 600.0],
            [8000.0, 6500.0, 5000.0, 4000.0],
            [2e-5, 8e-5, 4e-4, 2e-3],
            strict=True,
        )
    ):
        for r in (3.0, 4.0, 5.0, 7.0, 10.0):
            ratio.append(r)
            T_out.append(Tf)
            n_in.append(nf * rpm)
            J_r.append(Jf)
            eta.append(0.97 - 0.004 * r)
            name.append(f"GP{f}-{r:g}")
    ratio, T_out, n_in, J_r, eta = map(np.array, (ratio, T_out, n_in, J_r, eta))
    mi, ri = (
        g.ravel() for g in np.meshgrid(np.arange(n_motors), np.arange(len(ratio)), indexing="ij")
    )
    P_ax = np.exp(rng.uniform(np.log(5.0), np.log(2500.0), n_axes))  # load power
    w_max = np.exp(rng.uniform(np.log(8.0), np.log(450.0), n_axes))  # load speed
    L_rms = np.minimum(P_ax / w_max, 200.0)
    L_pk = L_rms * rng.uniform(1.8, 3.0, n_axes)
    w_rms = w_max * rng.uniform(0.4, 0.6, n_axes)
    a_rms = w_max * rng.uniform(5, 20, n_axes)
    E_load = L_rms * w_rms * rng.uniform(0.3, 0.7, n_axes)  # J per 1 s cycle
    r, e, J = ratio[ri], eta[ri], J_m[mi] + J_r[ri]
    M_rms = np.sqrt((L_rms[:, None] / (r * e)) ** 2 + (J * r * a_rms[:, None]) ** 2)
    M_pk = L_pk[:, None] / (r * e) + 2 * J * r * a_rms[:, None]
    feasible = (
        (M_rms <= T_n[mi])
        & (M_pk <= 3 * T_n[mi])
        & (r * w_max[:, None] <= np.minimum(n_max[mi], n_in[ri]))
        & (L_pk[:, None] <= T_out[ri])
    )
    energy = E_load[:, None] / e + c_cu[mi] * M_rms**2 + k_fe[mi] * r * w_rms[:, None]
    energy *= 1 + 0.02 * rng.standard_normal(energy.shape)
    return feasible, energy, [f"M{m:03d}" for m in mi], [name[k] for k in ri]


def peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux


def stage_line(stage: dict) -> str:
    keys = (
        "status",
        "milp_s",
        "milp_variables",
        "heuristic_s",
        "fixing_s",
        "lagrangian_iterations",
        "milp_pairs",
    )
    return ", ".join(f"{k}={stage[k]}" for k in keys if k in stage)


def main(argv=None):
    """Run the benchmark (``argv``: command-line arguments)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--axes", type=int, default=200)
    ap.add_argument("--motors", type=int, default=240, help="units = 21 × motors")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--counts", default="units,motors,reducers,parts")
    ap.add_argument(
        "--sweep",
        default="full",
        help="'full' (K_min … A), a number of K values from K_min, or 'none'",
    )
    ap.add_argument("--sweep-count", default="units")
    ap.add_argument("--sweep-gap", type=float, default=milp.DEFAULT_MIP_REL_GAP)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--sweep-check", default="", help="K values to re-solve exactly")
    ap.add_argument(
        "--baseline",
        action="store_true",
        help="also time HiGHS on the whole energy-stage model (no presolve, no "
        "fixing), per-axis and aggregated x <= y; slow",
    )
    ap.add_argument("--baseline-limit", type=float, default=600.0)
    args = ap.parse_args(argv)

    t0 = time.perf_counter()
    F, E, um, ur = generate_machine(args.axes, args.motors, args.seed)
    print(f"cores (os.cpu_count): {os.cpu_count()}")
    print(
        f"machine: {F.shape[0]} axes × {F.shape[1]} units, feasible density {F.mean():.3f}, "
        f"min feasible units per axis {F.sum(axis=1).min()}, seed {args.seed} "
        f"(generated in {time.perf_counter() - t0:.2f} s)"
    )

    st = structure_for("units", F, E, np.ones(F.shape[0]), um, ur)
    cost = np.ones(st.cost.shape[1])
    t = time.perf_counter()
    new = dominated_columns(st.cost, cost)
    t_new = time.perf_counter() - t
    t = time.perf_counter()
    old = quadratic_dominated_columns(st.cost, cost)
    t_old = time.perf_counter() - t
    print(
        f"\ndominance presolve ({st.cost.shape[1]} columns): sort-based {t_new:.3f} s, "
        f"quadratic {t_old:.3f} s, ratio {t_old / t_new:.1f}x, same columns "
        f"{bool((new == old).all())} ({int((~new).sum())} kept)"
    )

    for count in [c for c in args.counts.split(",") if c]:
        t = time.perf_counter()
        r = fewest_units(F, E, um, ur, count=count)
        wall = time.perf_counter() - t
        p = r.presolve
        print(
            f"\nfewest_units(count={count!r}): {wall:.2f} s wall, count {r.count}, "
            f"energy {r.energy_J:.3f} J, statuses {r.solver_status}, optimal {r.optimal}, "
            f"mip_gap {r.mip_gap:.1e}, peak RSS {peak_mb():.0f} MB"
        )
        print(
            f"  presolve {p['presolve_s']:.2f} s: columns {p['columns']} -> "
            f"{p['columns_kept']} ({p.get('count_columns', '-')} for the count stage), "
            f"pairs {p['feasible_pairs']} -> {p['pairs_kept']}"
        )
        for stage in p["stages"]:
            print(f"  {stage['stage']}: {stage_line(stage)}")

    if args.sweep != "none":
        counts = None
        if args.sweep != "full":
            k_min = fewest_units(F, E, um, ur, count=args.sweep_count, lexicographic=False).count
            counts = range(k_min, k_min + int(args.sweep))
        t = time.perf_counter()
        pts = tradeoff(
            F,
            E,
            um,
            ur,
            count=args.sweep_count,
            counts=counts,
            mip_rel_gap=args.sweep_gap,
            workers=args.workers,
        )
        wall = time.perf_counter() - t
        solved = [q for q in pts if q.status not in ("closed_form", "infeasible")]
        statuses = sorted({q.status for q in pts})
        mono = all(b.energy_J <= a.energy_J for a, b in itertools.pairwise(pts))
        print(
            f"\ntradeoff(count={args.sweep_count!r}, mip_rel_gap={args.sweep_gap:g}, "
            f"workers={args.workers}): {len(pts)} points "
            f"(K {pts[0].max_units}…{pts[-1].max_units}), {len(solved)} MILPs, "
            f"{wall:.1f} s wall ({wall / max(len(solved), 1):.2f} s per solved K), "
            f"statuses {statuses}, non-increasing {mono}, peak RSS {peak_mb():.0f} MB"
        )
        for q in pts if len(pts) <= 14 else pts[:12] + pts[-2:]:
            print(f"  K={q.max_units:4d}  E={q.energy_J:11.3f} J  used {q.count:4d}  {q.status}")
        check = [int(k) for k in args.sweep_check.split(",") if k]
        if check:
            by_k = {q.max_units: q for q in pts}
            t = time.perf_counter()
            errs = []
            for k in check:
                ref = fewest_units(F, E, um, ur, count=args.sweep_count, max_units=k)
                errs.append((by_k[k].energy_J - ref.energy_J) / ref.energy_J)
                print(f"  check K={k}: sweep {by_k[k].energy_J:.3f} J, exact {ref.energy_J:.3f} J")
            print(
                f"  energy error of the sweep at K={check}: max {max(errs):.1e} relative "
                f"(exact re-solves {time.perf_counter() - t:.1f} s)"
            )

    if args.baseline:
        for linking in ("per_axis", "aggregated"):
            m = assign.Machine(
                F,
                E,
                um,
                ur,
                count="units",
                weights=None,
                allow_uncovered=False,
                presolve=False,
                where="bench",
            )
            s1, k = m.min_count(None, False)
            t = time.perf_counter()
            out = energy.min_energy(
                m.st,
                {"total": k},
                s1.open_groups,
                time.perf_counter() + args.baseline_limit,
                1e-7,
                False,
                exact_fixing=False,
                linking=linking,
            )
            print(
                f"\nbaseline energy stage K={k}, whole model, {linking} x <= y: "
                f"{time.perf_counter() - t:.1f} s, status {out.solve.status}, "
                f"{out.stats['milp_variables']} variables, peak RSS {peak_mb():.0f} MB"
            )


if __name__ == "__main__":
    main()
