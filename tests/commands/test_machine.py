"""``mdsel machine`` (mdsel/commands/machine.py) through the CLI: JSON keys, the --out
bundle, and nothing feasible (exit 6, the report and --out still written)."""

import json
from pathlib import Path

import pytest

from mdsel.outdir import file_name
from tests.commands.cli_helpers import one_error_line, run, run_process, strict_json

ROOT = Path(__file__).resolve().parents[2]
CASES = ROOT / "cases"
# a 20 t carriage on a belt: no shipped motor-reducer pair drives it
INFEASIBLE = ROOT / "tests" / "data" / "infeasible_axis.yaml"


def test_machine_json_keys(capsys):
    code, out, _ = run(capsys, "machine", CASES / "ima.yaml", "--json", "--max-units", "2")
    assert code == 0
    d = json.loads(out)  # nothing but JSON on stdout (no solver banner)
    for a in d["axes"]:
        assert {
            "name",
            "L_rms_Nm",
            "omega_l_rms_rad_s",
            "E_m_J",
            "continuous_optimum",
            "best_pair",
        } <= set(a)
    cu = d["common_unit"]
    assert {"M_n_Nm", "beta", "energy_J"} <= set(cu["continuous"])
    assert {"motor", "reducer", "energy_J"} <= set(cu["commercial"])
    fu = d["fewest_units"]
    assert {"count", "units", "assignment", "energy_J", "solver_status"} <= set(fu)
    assert fu["count"] <= 2 and len(fu["assignment"]) == 8
    assert d["tradeoff"][0]["max_units"] == 1
    assert all({"max_units", "energy_J"} <= set(p) for p in d["tradeoff"])
    assert d["shortlist"]
    b = d["braking"]  # per axis on its drive, then the shared bus (issue 20)
    assert [x["bus"] for x in b["axes"]] == [a["name"] for a in d["axes"]]
    assert {"P_brake_peak_W", "P_brake_mean_W", "E_event_max_J", "dc_link"} <= set(b["shared_bus"])
    assert b["shared_bus"]["E_brake_J"] == pytest.approx(d["shared_bus"]["braking_J"])


def test_machine_out_bundle(capsys, tmp_path):
    out_dir = tmp_path / "report"
    code, text, _ = run(capsys, "machine", CASES / "ima_br.yaml", "--out", out_dir)
    assert code == 0 and "fewest distinct units" in text
    names = {p.name for p in out_dir.iterdir()}
    assert {"machine.json", "tradeoff.csv", "shortlist.csv", "braking.csv", "report.html"} <= names
    assert any(n.startswith("map_") and n.endswith(".png") for n in names)
    assert len([n for n in names if n.startswith("pairs_")]) == 8
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".mdsel-")]  # no leftovers
    import csv

    for f in out_dir.glob("*.csv"):  # cells are numbers, words or empty: no inf, no lists
        with open(f, newline="") as fh:
            rows = list(csv.reader(fh))
        cells = [c for r in rows[1:] for c in r]
        assert not [c for c in cells if c.lower() in ("inf", "-inf", "nan") or "[" in c], f
    html = (out_dir / "report.html").read_text()
    assert html.count("<table") >= 4 and "data:image/png;base64," in html
    assert "id='axis-A1'" in html and "torque-speed-A1-" in html
    assert "<h3>Braking and DC link</h3>" in html
    braking = (out_dir / "braking.csv").read_text().splitlines()
    assert braking[0].startswith("bus,drives,P_brake_peak_W") and len(braking) == 1 + 8 + 1


def test_machine_out_on_a_file_fails_cleanly(capsys, tmp_path):
    target = tmp_path / "not_a_dir"
    target.write_text("keep me")
    code, out, err = run(capsys, "machine", CASES / "ima.yaml", "--out", target)
    assert code != 0 and out == ""
    assert len(err.strip().splitlines()) == 1 and "not a folder" in err
    assert target.read_text() == "keep me"
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".mdsel-")]


# --- nothing feasible: exit 6, one stderr line in words, the whole result still written ---


def test_axis_no_unit_can_drive_exits_6_and_writes_the_bundle(tmp_path):
    out = tmp_path / "bundle"
    proc = run_process("machine", INFEASIBLE, "--json", "--out", out)
    assert proc.returncode == 6
    line = one_error_line(proc.stderr)
    assert line.startswith("mdsel: error: no unit can drive axis heavy; binding: ")
    assert "peak torque (221 pairs)" in line
    res = strict_json(proc.stdout)
    (unc,) = res["uncovered_axes"]
    assert unc["axis"] == "heavy" and len(unc["pairs"]) == 221
    assert all(p["violations"] for p in unc["pairs"])
    assert strict_json((out / "machine.json").read_text()) == res
    names = {p.name for p in out.iterdir()}  # the complete bundle: every pair, the report
    heavy = file_name("pairs_", "heavy", suffix=".csv")
    assert {heavy, "report.html", "shortlist.csv", "tradeoff.csv"} <= names
    assert len((out / heavy).read_text().splitlines()) == 1 + 221
    assert "no unit can drive it" in (out / "report.html").read_text()


def test_axis_no_unit_can_drive_text():
    proc = run_process("machine", INFEASIBLE)
    assert proc.returncode == 6
    assert "no unit can drive axis heavy" in one_error_line(proc.stderr)
    assert "axis heavy: no unit can drive it." in proc.stdout and "{" not in proc.stdout


@pytest.mark.parametrize("k", ["0", "1"])
def test_no_assignment_within_max_units_exits_6(tmp_path, k):
    small = ROOT / "tests" / "data" / "out" / "machine_small.yaml"  # two axes, phase_u3
    out = tmp_path / "bundle"
    proc = run_process("machine", small, "--max-units", k, "--out", out, "--json")
    res = strict_json(proc.stdout)
    least = res["fewest_units"].get("count")
    if k == "1" and least is not None:  # one unit drives both axes: nothing to refuse
        assert proc.returncode == 0 and proc.stderr == ""
        return
    assert proc.returncode == 6
    line = one_error_line(proc.stderr)
    assert f"no assignment uses at most {k} distinct units; the least possible is" in line
    assert res["fewest_units"]["solver_status"] == "infeasible"
    assert strict_json((out / "machine.json").read_text()) == res
    pairs = {file_name("pairs_", a, suffix=".csv") for a in ("a1", "a2")}
    assert {*pairs, "report.html"} <= {p.name for p in out.iterdir()}
