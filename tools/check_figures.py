"""Print the figures docs/validation.md quotes, as the code at HEAD computes them.

One command for the lead (and for ``git bisect run``) to see whether a change moved a
documented figure. Every figure comes from the public command line in process (``mdsel
evaluate/axis/machine --json``), on the shipped cases or on temporary copies of them with
another regeneration mode or drag reading, plus a few library calls for the completion
checks of Sec. 2.3 and the vendors' worked examples (whose inputs are read from their
tests, not copied). Nothing here re-derives physics: it prints what the code returns.

Run:  PYTHONPATH=. /tmp/venv/bin/python tools/check_figures.py [SECTION ...] [--sensitivity]

Sections: load pairs forced stage1 sh100 laws ima vendor (default: all). ``--sensitivity``
also runs tools/ima_sensitivity.py (about 30 machine solves, minutes). The output is
plain ``name: value`` lines, so two runs compare with ``diff``.
"""

from __future__ import annotations

import contextlib
import importlib.util
import io
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "cases"
sys.path.insert(0, str(ROOT))

from mdsel.cli import main as cli  # noqa: E402

# the paper's commercial winch pairs of Sec. 4.1 (Fig. 8 at 2000 rpm, Fig. 9 at 3000 rpm)
WINCH_PAIRS = [
    ("fig8_M2_R6", "winch_phase_2000", "M2", "R6"),
    ("fig8_M7_R6", "winch_phase_2000", "M7", "R6"),
    ("fig9_M2_R9", "winch_phase_3000", "M2", "R9"),
    ("fig9_M1_R9", "winch_phase_3000", "M1", "R9"),
]
STAGE1_CASES = ("winch_phase_3000", "winch_phase_2000", "winch_elau_forced")
ENERGY_TERMS = ("total_J", "load_J", "reducer_J", "inertia_damping_J", "copper_J", "iron_J",
                "inverter_J", "braking_J")  # fmt: skip


def run_json(*argv: str) -> Any:
    """``mdsel ARGV --json`` in process; its stdout parsed."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = cli([*argv, "--json"])
    if code:
        raise SystemExit(f"mdsel {' '.join(argv)} exited {code}")
    return json.loads(out.getvalue())


def variant(stem: str, tmp: Path, regeneration: str, drag: str | None = None) -> str:
    """A copy of cases/STEM.yaml with another regeneration mode (and winch drag reading)."""
    spec = yaml.safe_load((CASES / f"{stem}.yaml").read_text())
    spec["catalogs"] = {
        k: str((CASES / v).resolve()) if isinstance(v, str) and v.endswith(".csv") else v
        for k, v in spec["catalogs"].items()
    }
    spec["bus"]["regeneration"] = regeneration
    if drag is not None:
        spec["axes"][0]["load"]["drag"] = drag
    path = tmp / f"{stem}_{regeneration}_{drag or 'case'}.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return str(path)


def show(name: str, value: Any, fmt: str = ".6g") -> None:
    if isinstance(value, float):
        value = format(value, fmt)
    print(f"{name}: {value}")


def section_load(tmp: Path) -> None:
    from mdsel.load.winch import lifting_energy, winch_profile

    for drag in ("opposing", "as_printed"):
        r = run_json("evaluate", variant("winch_phase_2000", tmp, "net", drag),
                     "--motor", "M2", "--reducer", "R6")  # fmt: skip
        show(f"load.{drag}.t_c_s", r["cycle_time_s"])
        show(f"load.{drag}.omega_l_rms_rad_s", r["omega_l_rms_rad_s"])
        show(f"load.{drag}.omega_l_peak_rad_s", r["omega_l_peak_rad_s"])
        show(f"load.{drag}.L_rms_Nm", r["L_rms_Nm"])
        show(f"load.{drag}.E_m_kJ", r["E_m_J"] / 1e3)
        lift = lifting_energy(winch_profile(drag=drag))
        show(f"load.{drag}.lifting_kJ", lift / 1e3)
        if drag == "opposing":
            show("load.beta_lim_2000", r["beta_speed_limit"])
            show("load.floor_none_kJ (lifting/0.96)", lift / 0.96 / 1e3)
            E_m = r["E_m_J"]
            net_floor = E_m + lift * (1 / 0.96 - 1) + (lift - E_m) * (1 - 0.96)
            show("load.floor_net_kJ (load + reducer both ways)", net_floor / 1e3)
    r = run_json("evaluate", str(CASES / "winch_phase_3000.yaml"), "--motor", "M2",
                 "--reducer", "R9")  # fmt: skip
    show("load.beta_lim_3000", r["beta_speed_limit"])


def section_pairs(tmp: Path) -> None:
    for drag in ("opposing", "as_printed"):
        for regen in ("none", "net"):
            for label, stem, motor, reducer in WINCH_PAIRS:
                case = variant(stem, tmp, regen, drag)
                r = run_json("evaluate", case, "--motor", motor, "--reducer", reducer)
                key = f"pair.{label}.{drag}.{regen}"
                e = r["energy"]
                show(f"{key}.E_kJ", e["total_J"] / 1e3, ".5g")
                show(f"{key}.feasible", r["feasible"])
                if regen == "none":
                    show(f"{key}.E_braking_kJ", e["braking_J"] / 1e3, ".4g")
                    show(f"{key}.M_rms_Nm", r["M_rms_Nm"], ".5g")
                    show(f"{key}.M_lim_Nm", r["M_lim_Nm"], ".5g")
                    show(f"{key}.M_peak_Nm", r["M_peak_Nm"], ".5g")
                if regen == "net":
                    split = ", ".join(f"{t} {e[t] / 1e3:.1f}" for t in ENERGY_TERMS)
                    show(f"{key}.split_kJ", split)


def section_forced(tmp: Path) -> None:
    for motor in ("M6", "M8"):
        for regen in ("net", "none"):
            case = variant("winch_elau_forced", tmp, regen)
            r = run_json("evaluate", case, "--motor", motor, "--reducer", "R9")
            key = f"forced.{motor}_R9.{regen}"
            show(f"{key}.E_kJ", r["energy"]["total_J"] / 1e3, ".5g")
            show(f"{key}.feasible", r["feasible"])
            if regen == "net":
                show(f"{key}.motor", r["motor"])
                show(f"{key}.M_peak_Nm", r["M_peak_Nm"], ".4g")
                # the column was named M_max_Nm before 923ccd7 (for git bisect runs)
                capped = r.get("M_max_capped_Nm", r.get("M_max_Nm"))
                show(f"{key}.M_max_capped_Nm", capped, ".4g")


def section_stage1(tmp: Path) -> None:
    for stem in STAGE1_CASES:
        r = run_json("axis", str(CASES / f"{stem}.yaml"))
        o, s = r["continuous_optimum"], r["sensitivity"]
        show(f"stage1.{stem}.beta", o["beta"], ".5g")
        show(f"stage1.{stem}.beta_lim", r["beta_speed_limit"], ".5g")
        show(f"stage1.{stem}.M_n_Nm", o["M_n_Nm"], ".4g")
        show(f"stage1.{stem}.E_kJ", o["energy_J"] / 1e3, ".5g")
        show(f"stage1.{stem}.active", ",".join(o["active_constraints"]))
        if s:
            shifts = [s.get(k) for k in ("shift_M_n_pct", "shift_beta_pct", "shift_value_pct")]
            show(f"stage1.{stem}.sensitivity_pct (M_n, beta, E)",
                 ", ".join("-" if v is None else f"{v:+.2f}" for v in shifts))  # fmt: skip
        for i, p in enumerate(r["shortlist"][:2]):
            show(f"stage1.{stem}.shortlist{i + 1}",
                 f"{p['motor']} + {p['reducer']} {p['energy_J'] / 1e3:.1f} kJ "
                 f"({p['gap_pct']:+.1f} %)")  # fmt: skip


def section_sh100(tmp: Path) -> None:
    """Sec. 2.3: Eq. 17/18 with g^-1 currents of Table 6's law, and the laws' recovery."""
    from mdsel.catalog.completion import RULES
    from mdsel.catalog.io import load_catalog
    from mdsel.model.motor import current_from_torque, fit_iron_loss, p_star
    from mdsel.units import RAD_S_PER_RPM

    R, d_r, k1, k2 = 1.81, 1.5, 1.627, -1.1e-3  # Sec. 2.3 R; Table 6 law of SH100/30
    I = {k: float(current_from_torque(M, k1, k2)) for k, M in (("0", 10.0), ("n", 7.9), ("2", 9.0))}
    show("sh100.currents_A (I_0, I_n, I_2)", ", ".join(f"{I[k]:.4g}" for k in ("0", "n", "2")))
    P = float(p_star(R, I["0"], d_r))
    kf1, kf2 = fit_iron_loss(
        P, R, d_r, [I["n"], I["2"]], [3000 * RAD_S_PER_RPM, 2000 * RAD_S_PER_RPM]
    )
    show("sh100.P_star_W", P, ".4g")
    show("sh100.k_f1_W_per_rpm", float(kf1) * RAD_S_PER_RPM, ".4g")
    show("sh100.k_f2_W_per_rpm2", float(kf2) * RAD_S_PER_RPM**2, ".4g")
    cat = load_catalog(ROOT / "catalogs" / "elau_sh_selfcooled.csv")
    for col in ("R_ohm", "M_0_Nm", "omega_max_rad_s", "M_2_Nm", "omega_2_rad_s"):
        cat.data.loc["SH-10030100", col] = np.nan
        cat.prov.loc["SH-10030100", col] = ""
    RULES["laws"](cat)
    r = cat.data.loc["SH-10030100"]
    show("sh100.laws.R_ohm", float(r["R_ohm"]), ".4g")
    show("sh100.laws.M_0_Nm", float(r["M_0_Nm"]), ".4g")
    show("sh100.laws.n_max_rpm", float(r["omega_max_rad_s"]) / RAD_S_PER_RPM, ".4g")


def section_laws(tmp: Path) -> None:
    from mdsel.catalog import laws

    for name in laws.names():
        f = laws.law(name)
        s = f.stated
        show(f"laws.{name}", f"n {f.n}, makers {len(f.makers)}, stated ±{s['median_pct']:.1f} % "
             f"(p90 {s['p90_pct']:.0f} %), sigma_log {f.sigma_log:.3f}")  # fmt: skip
    tool = ROOT / "tools" / "fit_laws.py"
    stale = subprocess.run([sys.executable, str(tool), "--check"], cwd=ROOT).returncode
    show("laws.table_in_docs", "stale" if stale else "current")


def _unit(u: dict | None) -> str:
    if not u:
        return "none"
    beta = f", beta {u['beta']:.2f}" if u.get("beta") is not None else ""
    return f"{u['M_n_Nm']:.3g} N m{beta}, {u['energy_J']:.1f} J"


def section_ima(tmp: Path) -> None:
    for stem in ("ima", "ima_br"):
        r = run_json("machine", str(CASES / f"{stem}.yaml"))
        c = r["common_unit"]
        show(f"ima.{stem}.continuous_free", _unit(c["continuous"]))
        show(f"ima.{stem}.continuous_direct", _unit(c["continuous_direct"]))
        com = c["commercial"] or {}
        show(f"ima.{stem}.commercial",
             f"{com.get('motor')} + {com.get('reducer')}, {com.get('energy_J', np.nan):.1f} J")  # fmt: skip
        for i, p in enumerate(r["shortlist"][:3]):
            show(f"ima.{stem}.shortlist{i + 1}",
                 f"{p['motor']} + {p['reducer']} {p['energy_J']:.1f} J")  # fmt: skip
        f = r["fewest_units"]
        show(f"ima.{stem}.fewest_units", f"{f['count']} unit(s), {f['energy_J']:.1f} J")
        trade = [t for t in r["tradeoff"] if t["max_units"] in (1, 2, 3)]
        show(f"ima.{stem}.tradeoff_1_2_3_J",
             ", ".join(f"{t['max_units']}: {t['energy_J']:.1f}" for t in trade))  # fmt: skip
        b = r["shared_bus"]
        if b:
            show(f"ima.{stem}.shared_bus_J (drawn, dump, net sum, none sum)",
                 ", ".join(f"{b[k]:.1f}" for k in ("energy_J", "braking_J", "net_sum_J",
                                                   "no_regeneration_sum_J")))  # fmt: skip


def section_vendor(tmp: Path) -> None:
    """The vendors' worked examples, with the inputs their tests hold."""
    from mdsel.model.axis import motor_torque

    path = ROOT / "tests" / "load" / "mechanisms" / "test_vendor_examples.py"
    spec = importlib.util.spec_from_file_location("vendor_examples", path)
    assert spec and spec.loader
    v = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(v)
    p = v.build(v.YASKAWA_SPEED)
    beta, J_G, J_M = 2.0, 0.40e-4, 0.263e-4  # gear 1/2, J_G, SGM7J-02A
    T_L = v.cruise_value(p, p.L) / beta
    M = motor_torque(beta, J_M, J_G, 0.0, p.omega_l, p.omega_l_dot, p.L)
    show("vendor.yaskawa_speed.T_L_Nm", T_L, ".4g")
    show("vendor.yaskawa_speed.J_L_1e-4kgm2", (p.J_l / beta**2 + J_G) * 1e4, ".4g")
    show("vendor.yaskawa_speed.T_P_T_S_T_rms_Nm",
         f"{M.max():.4g}, {M.min():.4g}, {float(p.rms(M)):.4g}")  # fmt: skip
    p = v.build(v.YASKAWA_POSITION)
    show("vendor.yaskawa_position.T_L_Nm", v.cruise_value(p, p.L), ".4g")
    show("vendor.yaskawa_position.J_L_1e-4kgm2", p.J_l * 1e4, ".4g")
    for name, J_M in (("SGM7J-01A", 0.0659e-4), ("SGM7J-A5A", 0.0395e-4)):
        M = motor_torque(1.0, J_M, 0.0, 0.0, p.omega_l, p.omega_l_dot, p.L)
        show(f"vendor.yaskawa_position.{name}.T_P_T_S_T_rms_Nm",
             f"{M.max():.4g}, {M.min():.4g}, {float(p.rms(M)):.4g}")  # fmt: skip


SECTIONS = {
    "load": section_load,
    "pairs": section_pairs,
    "forced": section_forced,
    "stage1": section_stage1,
    "sh100": section_sh100,
    "laws": section_laws,
    "ima": section_ima,
    "vendor": section_vendor,
}


def main(argv: list[str]) -> int:
    names = [a for a in argv if not a.startswith("--")] or list(SECTIONS)
    unknown = set(names) - set(SECTIONS)
    if unknown:
        print(f"unknown section(s) {sorted(unknown)}; choose from {list(SECTIONS)}",
              file=sys.stderr)  # fmt: skip
        return 2
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="mdsel-check-") as tmp:
        for name in names:
            SECTIONS[name](Path(tmp))
            sys.stdout.flush()
    if "--sensitivity" in argv:
        tool = ROOT / "tools" / "ima_sensitivity.py"
        subprocess.run([sys.executable, str(tool)], cwd=ROOT, check=True)
    print(f"# {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
