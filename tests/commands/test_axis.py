"""``mdsel axis`` (mdsel/commands/axis.py) through the CLI: JSON keys, the map, other
objectives, and nothing feasible (exit 6, the report still printed)."""

import json
from pathlib import Path

import pytest

from tests.commands.cli_helpers import one_error_line, run, run_process, strict_json

ROOT = Path(__file__).resolve().parents[2]
CASES = ROOT / "cases"
# a 20 t carriage on a belt: no shipped motor-reducer pair drives it
INFEASIBLE = ROOT / "tests" / "data" / "infeasible_axis.yaml"


def test_axis_json_keys_and_plot(capsys, tmp_path):
    png = tmp_path / "map.png"
    code, out, _ = run(capsys, "axis", CASES / "winch_phase_3000.yaml", "--json", "--plot", png)
    assert code == 0
    d = json.loads(out)
    for k in ("cycle_time_s", "omega_l_rms_rad_s", "beta_speed_limit", "continuous_optimum"):
        assert k in d
    o = d["continuous_optimum"]
    assert o["objective"] == "energy"
    for k in ("value", "M_n_Nm", "alpha", "beta", "energy_J", "mass_kg"):
        assert isinstance(o[k], float)
    assert {"active_constraints", "starts", "converged"} <= set(o)
    for p in d["shortlist"]:
        assert {
            "motor",
            "reducer",
            "M_n_Nm",
            "beta",
            "energy_J",
            "mass_kg",
            "feasible",
            "gap_pct",
        } <= set(p)
    assert png.stat().st_size > 10_000 and png.read_bytes()[:4] == b"\x89PNG"
    assert "NaN" not in out


@pytest.mark.parametrize("objective", ["mass", "rms_torque", "rated_torque"])
def test_axis_other_objectives(capsys, objective):
    code, out, _ = run(
        capsys, "axis", CASES / "winch_phase_3000.yaml", "--json", "--objective", objective
    )
    assert code == 0
    d = json.loads(out)
    assert d["continuous_optimum"]["objective"] == objective
    assert d["shortlist"][0]["feasible"]


# --- nothing feasible: exit 6, one stderr line in words, the whole result still printed ---


def test_nothing_feasible_exits_6_with_every_pairs_violations_in_the_json():
    proc = run_process("axis", INFEASIBLE, "--json")
    assert proc.returncode == 6
    line = one_error_line(proc.stderr)
    assert line.startswith("mdsel: error: no pair of the 221 can drive axis heavy; binding: ")
    assert "peak torque (221 pairs)" in line and "thermal (RMS torque) (221 pairs)" in line
    res = strict_json(proc.stdout)
    pairs = res["infeasible"]["pairs"]
    assert len(pairs) == res["pairs_total"] == 221 and res["pairs_feasible"] == 0
    assert all(p["violations"] for p in pairs)
    for p in pairs:
        for v in p["violations"]:
            assert set(v) == {"constraint", "value", "limit", "margin", "unit"}
    names = {v["constraint"] for p in pairs for v in p["violations"]}
    assert names == set(res["infeasible"]["binding_constraints"])
    counts = res["infeasible"]["binding_constraints"]
    for name, n in counts.items():  # the counts are the pairs that fail each check
        assert n == sum(any(v["constraint"] == name for v in p["violations"]) for p in pairs)


def test_nothing_feasible_text_html_and_map_are_still_written(tmp_path):
    html, png = tmp_path / "r.html", tmp_path / "m.png"
    proc = run_process("axis", INFEASIBLE, "--html", html, "--plot", png)
    assert proc.returncode == 6
    assert "no pair of the 221 can drive axis heavy" in one_error_line(proc.stderr)
    assert "0 of 221 feasible" in proc.stdout and "No commercial pair passes" in proc.stdout
    assert "{" not in proc.stdout  # words, never a dict repr
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert "No commercial pair passes every check" in html.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.png", "r.html"]
