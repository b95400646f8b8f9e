"""Every shipped catalog works in every command (issue 9, item 2).

Walks ``catalogs/``: each family passes ``catalog show`` and ``catalog check``; each motor
family, in a small case of its own (a cycloidal rise-dwell-return of a constant inertia
scaled to the family, through the 8GP40 reducers or direct drive, ACOPOSmulti inverters),
runs through ``evaluate``, ``axis`` and a two-axis ``machine``, all via the CLI entry point
``mdsel.cli.main`` (the same code a shell runs, in-process). The families imported from the
open drive-train catalogue (``catalogs/odc/``, issue 19) are walked too. ``catalogs/incomplete/``
and ``catalogs/odc/incomplete/`` hold
the families that cannot be used yet: each must fail with one clear line, not a traceback.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from mdsel.catalog.completion import complete_motors
from mdsel.catalog.io import load_catalog, read_sidecar
from mdsel.cli import main

CATALOGS = Path(__file__).resolve().parents[1] / "catalogs"
FAMILIES = sorted(CATALOGS.glob("*.csv")) + sorted((CATALOGS / "odc").glob("*.csv"))
MOTORS = [p for p in FAMILIES if read_sidecar(p)["kind"] == "motor"]


def _one_per_series(paths: list[Path]) -> list[Path]:
    """Every hand-made family, and of the imported ones (catalogs/odc) the first of each
    maker, series and cooling: every family is loaded, completed, shown and checked
    (test_catalog_show_and_check); the whole commands run on one family of each series,
    which share one importer and one sidecar layout (the suite stays within CI's time)."""
    seen, out = set(), []
    for p in paths:
        meta = read_sidecar(p)
        key = (meta.get("manufacturer"), meta.get("series"), meta.get("cooling"))
        if p.parent.name != "odc" or key not in seen:
            seen.add(key)
            out.append(p)
    return out


MOTORS_RUN = _one_per_series(MOTORS)
INCOMPLETE = sorted((CATALOGS / "incomplete").glob("*.csv")) + sorted(
    (CATALOGS / "odc" / "incomplete").glob("*.csv")
)


def run(capsys, *argv) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("path", FAMILIES, ids=lambda p: p.stem)
def test_catalog_show_and_check(capsys, path):
    for cmd in ("show", "check"):
        code, out, err = run(capsys, "catalog", cmd, path)
        assert code == 0, err
        assert out.strip() and not err.strip()


@pytest.mark.parametrize("path", INCOMPLETE, ids=lambda p: p.stem)
def test_incomplete_family_fails_with_one_clear_line(capsys, path):
    code, _, err = run(capsys, "catalog", "check", path)
    assert code != 0
    assert len(err.strip().splitlines()) == 1 and path.name in err and "Traceback" not in err


def _case(tmp_path: Path, motors: Path, n_axes: int) -> tuple[Path, str]:
    """A case sized to the family: load inertia 3 × the median J_m, a 1 rad cycloidal rise
    whose peak torque at direct drive is half the median M_n (cycloidal peak acceleration
    2π s/T²), a dwell, the return and a dwell."""
    d = complete_motors(load_catalog(motors)).data
    J_m, M_n = float(np.median(d["J_m_kgm2"])), float(np.median(d["M_n_Nm"]))
    J_L = 3 * J_m
    T = math.sqrt(2 * math.pi * (J_m + J_L) / (0.5 * M_n))
    seg = (
        f"        - {{kind: rise, duration_s: {T:.6e}, stroke_rad: 1.0, law: cycloidal}}\n"
        f"        - {{kind: dwell, duration_s: {T:.6e}}}\n"
        f"        - {{kind: return, duration_s: {T:.6e}, stroke_rad: 1.0, law: cycloidal}}\n"
        f"        - {{kind: dwell, duration_s: {T:.6e}}}\n"
    )
    axes = "".join(
        f"  - name: a{i}\n    load:\n      type: motion\n      J_kgm2: {J_L:.6e}\n"
        f"      segments:\n{seg}"
        for i in range(n_axes)
    )
    text = (
        f"name: walk {motors.stem}\n"
        "catalogs:\n"
        f"  motors: {motors}\n"
        f"  reducers: {CATALOGS / 'br_8gp40.csv'}\n"
        f"  inverters: {CATALOGS / 'br_acoposmulti_5kHz.csv'}\n"
        "  direct_drive: true\n"
        "bus: {V_DC_V: 560, f_s_Hz: 5000, regeneration: net}\n"
        "objective: energy\n"
        "optimizer: {n_starts: 1, seed: 0, grid: 3}\n"
        f"axes:\n{axes}"
    )
    path = tmp_path / f"{motors.stem}_{n_axes}.yaml"
    path.write_text(text)
    return path, str(d.index[len(d) // 2])


@pytest.mark.parametrize("motors", MOTORS_RUN, ids=lambda p: p.stem)
def test_motor_family_runs_evaluate_axis_and_machine(capsys, tmp_path, motors):
    case, motor = _case(tmp_path, motors, 1)
    code, out, err = run(capsys, "evaluate", case, "--motor", motor, "--reducer", "direct")
    assert code == 0, err
    assert "energy" in out.lower()
    code, out, err = run(capsys, "axis", case)
    assert code == 0, err
    assert "commercial pairs" in out
    case2, _ = _case(tmp_path, motors, 2)
    code, out, err = run(capsys, "machine", case2)
    assert code == 0, err
    assert out.strip()
