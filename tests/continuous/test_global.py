"""Global optima (issue 9 item 6): on every shipped case and every catalog combination the
reported stage-1 optimum is no worse than the best feasible point of a dense grid."""

import os
from pathlib import Path

import numpy as np
import pytest

from mdsel.case import load_case
from mdsel.results import Optimum
from mdsel.select.axis import continuous_optima

CASES = sorted((Path(__file__).resolve().parents[2] / "cases").glob("*.yaml"))
CASES = [c for c in CASES if c.name != "ima_axes.yaml"]  # the axes list of ima.yaml
DENSE = 64  # 64² points, against the 12² seeds of the commands


def _case(path):
    root = Path(__file__).resolve().parents[2]
    for mgdb in (root.parent / "shared/data/mgdb", root.parents[1] / "shared/data/mgdb"):
        if "MDSEL_MGDB_DIR" not in os.environ and mgdb.is_dir():
            os.environ["MDSEL_MGDB_DIR"] = str(mgdb)
    try:
        return load_case(path).machine_problem()
    except Exception as exc:  # e.g. the MGDB folder is not on this machine
        pytest.skip(f"{path.name}: {exc}")


@pytest.mark.parametrize("path", CASES, ids=[c.stem for c in CASES])
def test_reported_optimum_is_no_worse_than_a_dense_grid(path):
    case = _case(path)
    if case.optimizer.continuous != "all":  # a whole pool (~17,000 combinations)
        pytest.skip(f"{path.name}: stage 1 only for the winners' families (test_cases_pool)")
    profiles = [a.profile for a in case.axes]
    optima = [
        o for o in continuous_optima(case, profiles, case.objective) if isinstance(o, Optimum)
    ]
    if not optima:
        pytest.skip(f"{path.name}: no continuous family (stage 2 only)")
    for o in optima:
        g = o.problem.grid(DENSE)
        ok = np.all([m >= 0 for m in g["margins"].values()], axis=0)
        f = np.where(ok & np.isfinite(g["objective"]), g["objective"], np.inf)
        best = float(f.min())
        where = f"{path.name}: {o.motor_family} + {o.reducer_family}"
        if not np.isfinite(best):
            continue  # no feasible grid point: nothing to beat
        assert o.feasible, f"{where}: the grid has a feasible point, the optimum is not"
        assert o.value <= best * (1 + 1e-9) + 1e-12, (
            f"{where}: optimum {o.value:.6g} worse than the dense grid's {best:.6g}"
        )
