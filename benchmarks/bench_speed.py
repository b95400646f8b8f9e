"""Issue 22's figures in one run: stage 1 in process, whole commands, imports.

For each source tree (this one, and ``--before DIR``, e.g. ``git archive <commit> | tar -x
-C DIR``), interleaved round by round so both see the same machine load:

* stage 1 of ``cases/winch_phase_3000.yaml`` with the commands' seeding (16² grid + 12
  Sobol points, SLSQP from 3 valleys), in a fresh process: CPU and wall per solve (median
  of ``--solves``), the model evaluations (batch calls and points) and the optimum
  (E*, M_n*, β*);
* the whole commands ``mdsel machine cases/ima.yaml`` and ``mdsel axis
  cases/winch_phase_3000.yaml`` (``python -m mdsel.cli``): wall and CPU (user + sys of the
  child, ``resource.getrusage``);
* ``solve_machine`` on ``cases/ima.yaml`` in process (after a warm-up run): CPU per run
  and stage 1's batch calls and points (deterministic);
* ``python -c "import mdsel.cli, mdsel.select.machine"``: wall, CPU, whether cvxpy,
  scipy.stats, scipy.interpolate or scipy.spatial got imported.

Every figure is printed with the 1-minute load average measured beside it; ratios
after/before are of medians from the same rounds. Run from the repository root:
``python benchmarks/bench_speed.py [--before DIR] [--rounds 3] [--solves 5]``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

STAGE1 = r"""
import json, sys, time
import numpy as np
from mdsel.case import load_case
from mdsel.continuous import problem as P
case = load_case("cases/winch_phase_3000.yaml")
counts = {"calls": 0, "points": 0}
name = "evaluate_batch" if hasattr(P.ContinuousProblem, "evaluate_batch") else "evaluate"
orig = getattr(P.ContinuousProblem, name)
def counted(self, a, b):
    counts["calls"] += 1
    counts["points"] += np.atleast_1d(a).size
    return orig(self, a, b)
setattr(P.ContinuousProblem, name, counted)
def problem():
    return P.build_problem(case.candidates, case.motor_families[0].family,
                           case.reducer_families[0].family, [a.profile for a in case.axes],
                           case.settings)
problem().solve(12, 0, 16, None)  # warm-up
cpu, wall = [], []
for _ in range(int(sys.argv[1])):
    prob = problem()
    counts.update(calls=0, points=0)
    c, w = time.process_time(), time.perf_counter()
    o = prob.solve(12, 0, 16, None)
    cpu.append(time.process_time() - c)
    wall.append(time.perf_counter() - w)
print(json.dumps({"cpu": cpu, "wall": wall, "calls": counts["calls"], "points": counts["points"],
                  "path": name, "E": o.value, "M_n": o.M_n_Nm, "beta": o.beta}))
"""

IMA = r"""
import json, sys, time
import numpy as np
from mdsel.case import load_case
from mdsel.continuous import problem as P
from mdsel.select import machine as SM
counts = {"calls": 0, "points": 0}
orig = P.ContinuousProblem.evaluate_batch
def counted(self, a, b):
    counts["calls"] += 1
    counts["points"] += np.atleast_1d(a).size
    return orig(self, a, b)
P.ContinuousProblem.evaluate_batch = counted
mp = load_case("cases/ima.yaml").machine_problem()
SM.solve_machine(mp)  # warm-up (cvxpy and HiGHS loaded)
cpu = []
for _ in range(int(sys.argv[1])):
    counts.update(calls=0, points=0)
    c = time.process_time()
    SM.solve_machine(mp)
    cpu.append(time.process_time() - c)
print(json.dumps({"cpu": cpu, "calls": counts["calls"], "points": counts["points"]}))
"""

IMPORTS = (
    "import sys, mdsel.cli, mdsel.select.machine; "
    "print(' '.join(m for m in ('cvxpy', 'scipy.stats', 'scipy.interpolate', 'scipy.spatial') "
    "if m in sys.modules))"
)


def _load() -> float:
    return os.getloadavg()[0]


def _child(args, cwd: Path, env: dict) -> tuple[float, float, str]:
    """Run ``args`` in ``cwd``: (wall s, CPU s of the child, stdout)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    out = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, check=True)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, out.stdout


def _env(tree: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree))
    env.setdefault("MDSEL_MGDB_DIR", str(ROOT.parent.parent / "shared" / "data" / "mgdb"))
    return env


def measure(tree: Path, solves: int) -> dict:
    """One round of every figure for the source tree ``tree``."""
    env, py = _env(tree), sys.executable
    out: dict = {}
    load = _load()
    _, _, s = _child([py, "-c", STAGE1, str(solves)], tree, env)
    out["stage1"] = json.loads(s.strip().splitlines()[-1]) | {"load": load}
    load = _load()
    _, _, s = _child([py, "-c", IMA, str(max(1, solves // 2))], tree, env)
    out["ima"] = json.loads(s.strip().splitlines()[-1]) | {"load": load}
    commands = {
        "machine ima": ["machine", "cases/ima.yaml"],
        "axis winch_phase_3000": ["axis", "cases/winch_phase_3000.yaml"],
    }
    for key, cmd in commands.items():
        load = _load()
        wall, cpu, _ = _child([py, "-m", "mdsel.cli", *cmd], tree, env)
        out[key] = {"wall": wall, "cpu": cpu, "load": load}
    load = _load()
    wall, cpu, s = _child([py, "-c", IMPORTS], tree, env)
    out["imports"] = {"wall": wall, "cpu": cpu, "load": load, "loaded": s.strip()}
    return out


def _summary(rounds: list[dict]) -> dict:
    med = statistics.median
    s1 = [r["stage1"] for r in rounds]
    out = {
        "stage1 cpu": med([med(x["cpu"]) for x in s1]),
        "stage1 wall": med([med(x["wall"]) for x in s1]),
        "solve_machine ima cpu": med([med(r["ima"]["cpu"]) for r in rounds]),
    }
    for key in ("machine ima", "axis winch_phase_3000", "imports"):
        out[f"{key} wall"] = med([r[key]["wall"] for r in rounds])
        out[f"{key} cpu"] = med([r[key]["cpu"] for r in rounds])
    return out


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--before", type=Path, help="source tree to compare with (same run)")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--solves", type=int, default=5)
    a = p.parse_args()
    trees = {"after": ROOT} | ({"before": a.before.resolve()} if a.before else {})
    rounds: dict[str, list[dict]] = {k: [] for k in trees}
    for i in range(a.rounds):
        for name, tree in trees.items():
            r = measure(tree, a.solves)
            rounds[name].append(r)
            s1 = r["stage1"]
            print(
                f"round {i + 1} {name}: stage 1 {statistics.median(s1['cpu']):.3f} s CPU "
                f"{statistics.median(s1['wall']):.3f} s wall, {s1['calls']} calls / "
                f"{s1['points']} points ({s1['path']}), E* {s1['E']:.3f} J, M_n* "
                f"{s1['M_n']:.4f} N m, beta* {s1['beta']:.6f} (load {s1['load']:.2f}); "
                f"solve_machine IMA {statistics.median(r['ima']['cpu']):.3f} s CPU, stage 1 "
                f"{r['ima']['calls']} calls / {r['ima']['points']} points "
                f"(load {r['ima']['load']:.2f}); "
                + "; ".join(
                    f"{k} {r[k]['wall']:.2f} s wall {r[k]['cpu']:.2f} s CPU "
                    f"(load {r[k]['load']:.2f})"
                    for k in ("machine ima", "axis winch_phase_3000", "imports")
                )
                + f"; imported: {r['imports']['loaded'] or '-'}",
                flush=True,
            )
    print(f"cores: {os.cpu_count()}, load now {_load():.2f}")
    summ = {k: _summary(v) for k, v in rounds.items()}
    for key in summ["after"]:
        line = f"{key}: after {summ['after'][key]:.3f} s"
        if "before" in summ:
            b = summ["before"][key]
            line += f", before {b:.3f} s, after/before {summ['after'][key] / b:.2f}"
        print(line)


if __name__ == "__main__":
    main()
