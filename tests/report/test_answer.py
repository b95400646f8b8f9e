"""The answer box (mdsel/report/answer.py, built by mdsel/select/answer.py): first in every
output, derived from LIMITS, and the same numbers in text, JSON, CSV, HTML and frames."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from mdsel.case import load_case
from mdsel.model.limits import DRIVE_CHECKS, active_limits
from mdsel.report.answer import WIDTH, answer_html, answer_lines, fit_table
from mdsel.report.axis import axis_text
from mdsel.report.csvout import clean_frame
from mdsel.report.jsonout import dumps
from mdsel.report.numbers import fmt, fmt_energy
from mdsel.select.axis import solve_axis

CASES = Path(__file__).resolve().parents[2] / "cases"


@pytest.fixture(scope="module")
def yaskawa():
    case = load_case(CASES / "yaskawa_ballscrew_feed.yaml")
    return case, solve_axis(case.axis_problem(), None, 5)


def test_fit_table_wraps_into_blocks_within_the_width():
    rows = [["a" * 10, *("1.234" for _ in range(30))]]
    lines = fit_table(["name", *(f"col{i:02d}" for i in range(30))], rows, [False] + [True] * 30)
    assert all(len(x) <= WIDTH for x in lines)
    assert sum(x.strip().startswith("name") for x in lines) == 3  # 30 x 7 columns: 3 blocks
    assert all(x.strip().startswith("aaaaaaaaaa") for x in lines[1::2])  # first col repeated


def test_answer_rows_follow_limits_and_agree_with_the_frame(yaskawa):
    _, res = yaskawa
    a = res.answer.axes[0]
    best = res.shortlist[0]
    assert a.pair == f"{best.motor}+{best.reducer}" and a.energy_J == pytest.approx(best.energy_J)
    # one row per active check, but a direct drive has no gearbox to check, and a case
    # without drive families no drive chosen with the pair
    want = [
        k
        for k in active_limits("rms_torque")
        if not k.startswith("reducer_") and k not in DRIVE_CHECKS
    ]
    assert sorted(c.check for c in a.checks) == sorted(want)
    row = res.pairs[(res.pairs.motor == best.motor) & (res.pairs.reducer == best.reducer)]
    th = next(c for c in a.checks if c.check == "thermal")
    assert th.value == pytest.approx(float(row["M_rms_Nm"].iloc[0]))
    assert th.pct == pytest.approx(100 * th.value / th.limit)
    # no drive catalog in this case: drive 'not selected', its current unchecked
    assert a.parts[2].part is None and "not selected" in a.parts[2].note
    assert next(c for c in a.checks if c.check == "inverter").status == "unchecked"
    assert a.parts[3].role == "braking resistor" and a.parts[3].part is None


def test_answer_first_in_text_json_html_and_the_numbers_agree(yaskawa):
    case, res = yaskawa
    a = res.answer.axes[0]
    text = axis_text(res, case.name)
    assert text.startswith("ANSWER")
    assert all(len(x) <= WIDTH for x in text.splitlines())
    d = json.loads(dumps(res))
    assert next(iter(d)) == "answer"
    frame = res.answer.to_frame()
    csv = clean_frame(frame)
    th = frame[frame.check == "thermal"].iloc[0]
    html = answer_html(res.answer)
    for shown in (fmt_energy(a.energy_J), fmt(th["value"]), fmt(th["pct"], 3)):
        assert shown.split()[0] in text and shown.split()[0] in html
    assert d["answer"]["axes"][0]["energy_J"] == pytest.approx(float(frame.energy_J.iloc[0]))
    assert list(csv.columns[:3]) == ["axis", "pair", "feasible"]


def test_infeasible_nearest_pair_is_marked_with_its_check_in_words(yaskawa):
    _, res = yaskawa
    bad = [r for r in res.nearest if not r.feasible]
    assert bad and all("thermal" in r.binding for r in bad)
    assert all(r.binding == "" for r in res.nearest if r.feasible)


def test_one_name_and_one_not_computed_mark_per_format(yaskawa):
    _, res = yaskawa
    df = res.to_frame()
    assert "E_copper_J" in df and "E_copper" not in df
    assert "margin_thermal_Nm" in df and "margin_thermal" not in df
    for c in ("energy_J", "E_copper_J"):
        v = df.loc[~df["feasible"], c].to_numpy(float)
        assert not np.isinf(v).any()  # not computed is NaN, never inf
    assert list(clean_frame(df).columns[: len(df.columns)]) == list(df.columns)


def test_every_shipped_case_answer_fits_100_columns():
    """The answer box of every shipped case's first axis, built from its stage-2 frame
    (cheap: no stage 1), within 100 columns."""
    from mdsel.pairs.stage2 import evaluate_all
    from mdsel.select.answer import answer, axis_answer, least_failing

    for path in sorted(CASES.glob("*.yaml")):
        if "mgdb" in path.name or path.name == "ima_axes.yaml":
            continue
        case = load_case(path)
        prob = case.machine_problem()
        if prob.optimizer.stage2 == "feasible":  # a whole pool: tests/test_cases_pool.py
            continue
        axes = []
        for ax in prob.axes:
            f = evaluate_all(ax.profile, prob.candidates, prob.settings)
            row = f.iloc[least_failing(f, "energy_J")]
            axes.append(axis_answer(ax.name, row, prob.candidates, prob.settings.thermal, "t"))
        lines = answer_lines(answer(axes), case.name)
        long = [x for x in lines if len(x) > WIDTH]
        assert not long, (path.name, long)


def _case_with(tmp_path, name, extra):
    """A shipped case with catalogs added (absolute paths), in ``tmp_path``."""
    root = CASES.parent
    src = (CASES / name).read_text().replace("catalogs:\n", "catalogs:\n" + extra, 1)
    for other in CASES.glob("*.yaml"):  # axis files a case includes
        if other.name != name and other.name in src:
            (tmp_path / other.name).write_text(other.read_text())
    path = tmp_path / name
    path.write_text(src.replace("../catalogs", str(root / "catalogs")))
    return path


ODC = CASES.parent / "catalogs" / "odc"
RESISTORS = f"  braking_resistors: {ODC / 'siemens_brakings120.csv'}\n"
SUPPLY = f"  supply: {ODC / 'siemens_linemoduless120.csv'}\n"


def test_axis_answer_names_the_braking_resistor_in_text_html_and_csv(tmp_path):
    case = load_case(_case_with(tmp_path, "vertical_axis_counterweight.yaml", RESISTORS))
    res = solve_axis(case.axis_problem(), None, 3)
    link = res.braking.axes[0]
    # the drive gives no DC-link capacitance: a resistor takes every event. 2 s cycle,
    # braking far below the smallest sheet's 300 W continuous, 25 kW peak, 25 kW · 0.1 s
    assert link.dc_link == "unchecked" and link.P_brake_mean_W < 300.0
    assert link.P_brake_peak_W < 25e3 and link.E_event_max_J < 2.5e3
    text = axis_text(res, case.name)
    assert "braking resistor: 6SN1113-1AA00-0DA0 (siemens_brakings120); unchecked: R ≥" in text
    assert all(len(x) <= WIDTH for x in text.splitlines())
    assert "6SN1113-1AA00-0DA0 (siemens_brakings120)" in answer_html(res.answer)
    frame = clean_frame(res.answer.to_frame())
    assert set(frame["braking_resistor"]) == {"6SN1113-1AA00-0DA0"}
    assert frame["braking_resistor_note"].iloc[0].startswith("unchecked: R ≥ the drive's")
    assert "supply" not in frame  # no supply catalog named: no supply line
    d = json.loads(dumps(res))["answer"]["axes"][0]["parts"][3]
    note = frame["braking_resistor_note"][0]
    assert d == {"role": "braking resistor", "part": "6SN1113-1AA00-0DA0",
                 "family": "siemens_brakings120", "note": note}  # fmt: skip


def test_a_regenerative_line_module_replaces_the_resistor(tmp_path):
    case = load_case(_case_with(tmp_path, "vertical_axis_counterweight.yaml", RESISTORS + SUPPLY))
    res = solve_axis(case.axis_problem(), None, 3)
    lines = answer_lines(res.answer)
    assert all(len(x) <= WIDTH for x in lines)
    text = " ".join(x.strip() for x in lines)  # wrapped lines joined
    # the 5 kW Smart Line Module (10 kW peak) covers a 2 s cycle of a 1 N m-class motor and
    # is regenerative: it takes the braking back
    assert ("supply: 6SL3130-6AE15-0AB1 (siemens_linemoduless120); regenerative: feeds braking "
            "back to the line") in text  # fmt: skip
    assert ("braking resistor: none needed: the regenerative supply 6SL3130-6AE15-0AB1 feeds "
            "the braking back to the line") in text  # fmt: skip


def test_machine_answer_groups_the_braking_lines_and_gives_the_shared_bus(tmp_path):
    from mdsel.select.machine import solve_machine

    case = load_case(_case_with(tmp_path, "ima.yaml", RESISTORS))
    res = solve_machine(case.machine_problem())
    lines = answer_lines(res.answer, case.name)
    assert all(len(x) <= WIDTH for x in lines)
    text = "\n".join(lines)
    names = ", ".join(a.axis for a in res.answer.axes)
    assert "braking resistor (" + names + " on own drive): " in " ".join(x.strip() for x in lines)
    shared = res.braking.shared_bus.resistor.name
    assert f"  shared bus: braking resistor: {shared} (siemens_brakings120)" in text
    assert "Shared DC bus" in answer_html(res.answer) and shared in answer_html(res.answer)
    frame = res.answer.to_frame()
    assert set(frame["shared_bus_braking_resistor"]) == {shared}
    assert json.loads(dumps(res))["answer"]["shared_bus"][0]["part"] == shared
