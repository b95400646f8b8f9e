"""IMA sensitivity study: which completion laws move the common unit, and by how much.

For each law the IMA motor families rest on, the law's predictions are scaled by
exp(±sigma_log) (its stored leave-one-maker-out scatter, mdsel/catalog/laws.json) while the case is loaded
and completed; the machine is then solved for the common unit (Eq. 32): the continuous
optimum with free β and with β = 1 (stage 1) and the commercial common unit (stage 2,
every pair feasible on all 8 axes, least summed energy). Prints a markdown table.

Run:  PYTHONPATH=. /tmp/venv/bin/python tools/ima_sensitivity.py [cases/ima.yaml ...]
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from mdsel.case import load_case
from mdsel.catalog.laws import law, scaled
from mdsel.results import Optimum
from mdsel.select.axis import best_optimum, continuous_optima
from mdsel.select.machine import axes_matrix

ROOT = Path(__file__).resolve().parents[1]
# the laws behind ELAU SH self-cooled and B&R 8LSA values that enter the energy or a limit
LAWS = ("pstar_M0", "km_M0", "kf1_J", "peak_M0", "nmax_voltage", "kt_voltage", "kt2_sat")


def common_unit(path: Path) -> dict:
    """Continuous (free β, β = 1) and commercial common unit of one machine case."""
    case = load_case(path).machine_problem()
    profiles = [a.profile for a in case.axes]
    optima = continuous_optima(case, profiles, "energy")
    free = best_optimum(
        [o for o in optima if isinstance(o, Optimum) and o.reducer_family != "direct drive"]
    )
    direct = best_optimum(
        [o for o in optima if isinstance(o, Optimum) and o.reducer_family == "direct drive"]
    )
    frames, units = axes_matrix(case)
    ok = np.stack([f["feasible"].to_numpy() for f in frames]).all(axis=0)
    total = np.where(ok, np.stack([f["energy_J"].to_numpy() for f in frames]).sum(0), np.inf)
    u = int(np.argmin(total))
    return {
        "free": free,
        "direct": direct,
        "unit": f"{units.iloc[u]['motor']} + {units.iloc[u]['reducer']}",
        "E_unit": float(total[u]),
    }


def row(label: str, r: dict) -> str:
    f, d = r["free"], r["direct"]
    free = f"{f.M_n_Nm:.2f} N m, β {f.beta:.2f}, {f.energy_J:.1f} J" if f else "none"
    dd = f"{d.M_n_Nm:.2f} N m, {d.energy_J:.1f} J" if d else "none"
    return f"| {label} | {free} | {dd} | {r['unit']}, {r['E_unit']:.1f} J |"


def main(argv: list[str]) -> int:
    paths = [Path(a) for a in argv] or [ROOT / "cases" / "ima.yaml", ROOT / "cases" / "ima_br.yaml"]
    for path in paths:
        print(f"\n{path.name}\n")
        print("| data | common unit, free β | β = 1 | commercial common unit |")
        print("|---|---|---|---|")
        print(row("laws as fitted", common_unit(path)))
        for name in LAWS:
            s = law(name, "self").sigma_log
            for sign in (-1, 1):
                with scaled({name: math.exp(sign * s)}):
                    r = common_unit(path)
                print(row(f"`{name}` × {math.exp(sign * s):.3g}", r))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
