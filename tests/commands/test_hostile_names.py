"""Names are any text (issue 23): axis, motor and family names with ``/``, a NUL byte, 300
characters, ``=cmd|' '``, ``$\\bogus$`` (mathtext) and a tab go through ``machine --out``
(with ``--chart``) and ``axis --plot --html --chart`` in a real process: exit 0, nothing on
stderr (no warning either), one file per axis whose name is a slug plus a hash, the
names shown literally in the page.
"""

from __future__ import annotations

import html
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from mdsel import outdir

ROOT = Path(__file__).resolve().parents[2]
CATALOGS = ROOT / "mdsel" / "catalogs"
ENV = {
    **{k: v for k, v in os.environ.items() if k != "MDSEL_DEBUG"},
    "PYTHONPATH": str(ROOT),
    "PYTHONWARNINGS": "error",  # a warning (a missing glyph, a layout) fails the run
}
LONG = "n" * 300
MATH = "$\\bogus$"
FORMULA = "=cmd|' '"
# axis names: '/' and NUL; one whose slug is the same as the first's; formula, tab,
# mathtext and 300 characters in one
AXES = ["a/b\0x", "a_b_x", f"{FORMULA}\t{MATH}{LONG}"]
MOTORS = {0: f"M/slash{MATH}", 1: FORMULA, 2: LONG}  # row -> new name
FAMILY = f"fam/{MATH}\t{FORMULA}\0 end"


def yaml_text(s: str) -> str:
    """``s`` as a YAML double-quoted scalar (JSON is valid YAML; NUL as \\0)."""
    return json.dumps(s).replace("\\u0000", "\\0")


@pytest.fixture(scope="module")
def hostile(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("names")
    rows = (CATALOGS / "phase_u3_2000rpm.csv").read_text().splitlines()
    for i, name in MOTORS.items():
        cells = rows[1 + i].split(",")
        rows[1 + i] = ",".join([name if "," not in name else f'"{name}"', *cells[1:]])
    (d / "hostile.csv").write_text("\n".join(rows) + "\n")
    side = (CATALOGS / "phase_u3_2000rpm.yaml").read_text()
    (d / "hostile.yaml").write_text(
        side.replace("family: phase_u3_2000rpm", f"family: {yaml_text(FAMILY)}")
    )
    load = (
        "{type: motion, J_kgm2: 0.5, C_ext_Nm: 5.0, segments: [{kind: rise, duration_s: 0.5, "
        "stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}"
    )
    axes = "".join(f"  - name: {yaml_text(a)}\n    load: {load}\n" for a in AXES)
    (d / "case.yaml").write_text(
        f"name: {yaml_text('case ' + MATH + ' / ' + FORMULA)}\n"
        f"catalogs:\n  motors: hostile.csv\n"
        f"  inverters: {CATALOGS / 'br_acoposmulti_5kHz.csv'}\n  direct_drive: true\n"
        "optimizer: {n_starts: 2, seed_grid: 4, grid: 8}\n"
        f"axes:\n{axes}"
    )
    return d


def run(argv, cwd) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "mdsel.cli", *argv],
        cwd=cwd,
        env=ENV,
        capture_output=True,
        text=True,
        timeout=900,
    )


def test_file_names_from_names_are_distinct_plain_and_short():
    names = [*AXES, "a/b", "a_b", "a b", "", ".", "..", "é", MATH, "x" * 5000]
    files = [outdir.file_name("pairs_", n, suffix=".csv") for n in names]
    assert len(set(files)) == len(files)  # distinct names never collide
    assert all(outdir.plain_name(f) and len(f.encode()) <= 100 for f in files)
    assert outdir.file_name("map_", "a", "b_c") != outdir.file_name("map_", "a_b", "c")
    assert outdir.file_name("pairs_", "A1", suffix=".csv").startswith("pairs_A1-")  # readable


def test_machine_out_with_hostile_names(hostile, tmp_path):
    chart = f"{MOTORS[0]}+direct"
    proc = run(
        ["machine", hostile / "case.yaml", "--out", tmp_path / "b", "--chart", chart], hostile
    )
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    files = sorted(os.listdir(tmp_path / "b"))
    pairs = [f for f in files if f.startswith("pairs_")]
    assert sorted(pairs) == sorted(outdir.file_name("pairs_", a, suffix=".csv") for a in AXES)
    assert [f for f in files if f.startswith("map_")] == [
        outdir.file_name("map_", FAMILY, "direct drive", suffix=".png")
    ]
    assert outdir.verify(tmp_path / "b")[1] is None
    page = (tmp_path / "b" / "report.html").read_text()
    for name in (AXES[1], MOTORS[0], FORMULA, LONG):  # shown in full, escaped
        assert html.escape(name) in page, name


def test_axis_plot_html_and_chart_with_hostile_names(hostile, tmp_path):
    argv = ["axis", hostile / "case.yaml", "--axis", AXES[2], "--plot", tmp_path / "m.png"]
    argv += ["--html", tmp_path / "r.html", "--chart", f"{MOTORS[0]}+direct"]
    argv += ["--chart", f"{FORMULA}+direct", "--chart", f"{LONG}+direct"]
    proc = run(argv, hostile)
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    assert outdir.png_is_ours(tmp_path / "m.png") and outdir.html_is_ours(tmp_path / "r.html")
    page = (tmp_path / "r.html").read_text()
    assert page.count("data:image/png;base64,") >= 1 + 2 * 3  # the map, 2 charts per pair
    assert html.escape(MATH) in page and "<script" not in page
