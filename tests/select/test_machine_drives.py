"""The fewest-units machine with drives chosen with the pair (issue 20): ``count="parts"``
counts motor, gearbox and drive part numbers (mdsel.assign.milp.triple)."""

from __future__ import annotations

from pathlib import Path

from mdsel.case import load_case
from mdsel.select.machine import solve_machine

ROOT = Path(__file__).resolve().parents[2]


def _two_axes(tmp_path: Path) -> Path:
    # the ball-screw feed of cases/ballscrew_odc.yaml, and the same feed with a 300 kg table
    src = (ROOT / "cases" / "ballscrew_odc.yaml").read_text().replace("../", f"{ROOT}/")
    head, axes = src.split("axes:\n")
    heavy = axes.replace("name: feed", "name: heavy").replace(
        "m_carriage_kg: 80", "m_carriage_kg: 300"
    )
    p = tmp_path / "two.yaml"
    p.write_text(head + "axes:\n" + axes + heavy)
    return p


def test_parts_count_motor_gearbox_and_drive(tmp_path):
    res = solve_machine(load_case(_two_axes(tmp_path)).machine_problem(), count="parts")
    fu = res.fewest_units
    used = set()
    for a in res.answer.axes:
        roles = {p.role: p.part for p in a.parts}
        assert roles["drive"] is not None and "@" not in roles["motor"]
        used |= {(r, roles[r]) for r in ("motor", "gearbox", "drive") if roles[r] is not None}
    # the count is the distinct part numbers the answer names, motors, gearboxes and drives
    assert fu.count_kind == "parts" and fu.count == len(used)
    assert fu.optimal and len(res.answer.axes) == 2
    # never more than one part per role and axis: at most 2 axes x 3 roles
    assert 2 <= fu.count <= 6
