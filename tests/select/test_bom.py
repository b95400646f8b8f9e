"""The braking lines of the answer box's bill of materials (mdsel/select/bom.py): the
resistor picked or, in words, why none is needed or why it is unchecked, and the supply;
per axis and for the shared bus; with drives chosen, the motor's and drive's part numbers
and ties ordered by the smaller drive."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from mdsel.case import load_case
from mdsel.catalog.io import load_catalog
from mdsel.pairs.stage2 import ranked
from mdsel.select.axis import solve_axis
from mdsel.select.bom import NOT_COMPUTED, bus_parts, resistor_part, supply_part
from mdsel.select.braking import dc_link
from mdsel.select.machine import solve_machine
from mdsel.select.problem import BrakingParts
from tests.select.test_braking import drives, stop

ROOT = Path(__file__).resolve().parents[2]
CASES = ROOT / "cases"
ODC = ROOT / "catalogs" / "odc"
RESISTORS = load_catalog(ODC / "siemens_brakings120.csv")
SUPPLY = load_catalog(ODC / "siemens_linemoduless120.csv")


BUS = {"C_DC_F": 470e-6, "V_DC_trip_V": 820.0}  # ½ · 470 µF · (820² − 560²) = 84.3 J


def part_of(E_J, parts):
    t, P = stop(E_J)
    return resistor_part(dc_link("x", t, P, ["D1"], parts), parts)


def test_no_resistor_where_the_dc_link_absorbs_every_event():
    p = part_of(20.0, BrakingParts(drives(**BUS), RESISTORS, None, 560.0))  # 20 J < 84.3 J
    assert p.part is None and p.note == "none needed: the DC link absorbs every braking event"


def test_the_internal_resistor_suffices_is_said_not_listed():
    d = drives(**BUS, R_brake_int_ohm=75.0, P_brake_cont_W=150.0, P_brake_max_W=8000.0)
    p = part_of(200.0, BrakingParts(d, RESISTORS, None, 560.0))  # mean 100 W < 150 W
    assert p.part is None
    assert p.note.startswith("none needed: the drive's internal resistor suffices (D1)")


def test_the_catalog_resistor_with_its_part_number_and_what_is_unchecked():
    # 200 J overflows 84.3 J; mean 100 W, peak 800 W: the 300 W, 25 kW 6SN1113-1AA00-0DA0
    p = part_of(200.0, BrakingParts(drives(**BUS), RESISTORS, None, 560.0))
    assert (p.part, p.family) == ("6SN1113-1AA00-0DA0", "siemens_brakings120")
    assert p.note == "unchecked: R ≥ the drive's minimum (no R_brake_min_ohm)"
    # the drive's minimum 30 Ω rules out all four (17, 5.7, 20 and 8 Ω)
    d = drives(**BUS, R_brake_min_ohm=30.0)
    p = part_of(200.0, BrakingParts(d, RESISTORS, None, 560.0))
    assert p.part is None and p.note.startswith("NONE suffices: none of the 4 braking resistors")


def test_unchecked_without_capacitance_and_without_a_resistor_catalog():
    p = part_of(1.0, BrakingParts(drives(V_DC_trip_V=820.0), None, None, 560.0))
    assert p.part is None and p.note.startswith("unchecked: the DC link is unchecked")
    assert "no capacitance given" in p.note and "catalogs.braking_resistors" in p.note
    assert "none needed" not in p.note  # unchecked never reads as feasible
    p = part_of(200.0, BrakingParts(drives(**BUS), None, None, 560.0))
    assert p.note.startswith("unchecked: the DC link overflows and the case names no")


def test_a_regenerative_supply_feeds_the_braking_back():
    # no capacitance: DC link unchecked; mean braking 25 W, peak 200 W within the 5 kW
    # Smart Line Module 6SL3130-6AE15-0AB1 (regenerative), the smallest covering the drawn
    t, P = stop(50.0)
    parts = BrakingParts(drives(V_DC_trip_V=820.0), None, SUPPLY, 560.0)
    link = dc_link("x", t, P, ["D1"], parts)
    res, sup = bus_parts(link, parts)
    assert res.note == (
        "none needed: the regenerative supply 6SL3130-6AE15-0AB1 feeds the braking back to the line"
    )
    assert (sup.role, sup.part, sup.family) == (
        "supply", "6SL3130-6AE15-0AB1", "siemens_linemoduless120",
    )  # fmt: skip


def test_not_computed_and_no_supply_catalog():
    assert resistor_part(None, None).note == NOT_COMPUTED
    assert supply_part(None, BrakingParts()) is None  # no supply catalog: no line


def test_ties_order_the_smaller_drive_first():
    f = pd.DataFrame({"energy_J": [2.0, 1.0, 1.0, 1.0], "I_drive_n_A": [1.0, 7.7, 3.3, np.nan]},
                     index=["a@big", "b@big", "b@small", "c"])  # fmt: skip
    assert list(ranked(f, "energy_J").index) == ["b@small", "b@big", "c", "a@big"]


def _with_catalogs(tmp_path, name, resistors=True, supply=True):
    src = (CASES / name).read_text()
    extra = (f"  braking_resistors: {RESISTORS.path}\n" if resistors else "") + (
        f"  supply: {SUPPLY.path}\n" if supply else ""
    )
    path = tmp_path / name
    path.write_text(src.replace("catalogs:\n", "catalogs:\n" + extra, 1))
    for other in CASES.glob("*.yaml"):  # included axis files
        if other.name != name and other.name in src:
            (tmp_path / other.name).write_text(other.read_text())
    text = path.read_text().replace("../catalogs", str(ROOT / "catalogs"))
    path.write_text(text.replace("../data", str(ROOT / "data")))
    return path


def test_ballscrew_odc_answer_names_motor_drive_and_supply(tmp_path):
    res = solve_axis(load_case(_with_catalogs(tmp_path, "ballscrew_odc.yaml")).axis_problem())
    a = res.answer.axes[0]
    roles = {p.role: p for p in a.parts}
    assert a.pair == "MS2N03-B0BYN@XCS2-W0010+direct"
    assert roles["motor"].part == "MS2N03-B0BYN"  # the motor's part number, no '@drive'
    assert roles["drive"].part == "XCS2-W0010"
    # the largest braking event, 0.147 J, is far below what the drive's 200 µF and the
    # supply's 220 µF absorb from 560 V to 900 V: ½ · 420 µF · (900² − 560²) = 104.2 J
    link = res.braking.axes[0]
    assert link.E_dc_link_J == pytest.approx(0.5 * 420e-6 * (900**2 - 560**2))
    assert roles["braking resistor"].note == "none needed: the DC link absorbs every braking event"
    # mean drawn ≈ 105 W, peak ≈ 296 W: the smallest line module, 5 kW
    assert roles["supply"].part == "6SL3130-6AE15-0AB1"
    # ties by energy: the smaller drive (XCS2-W0010, I_n 3.3 A) before XCS2-W0023 (7.7 A)
    names = [r.motor for r in res.shortlist]
    assert names.index("MS2N03-D0BYN@XCS2-W0010") < names.index("MS2N03-D0BYN@XCS2-W0023")


def test_ima_answer_shows_the_inverters_and_the_shared_bus_resistor(tmp_path):
    path = _with_catalogs(tmp_path, "ima.yaml", supply=False)
    res = solve_machine(load_case(path).machine_problem())
    inverters = load_catalog(ROOT / "catalogs" / "br_acoposmulti_5kHz.csv").names
    for a in res.answer.axes:
        motor, _, drive, resistor = a.parts
        assert "@" not in motor.part and drive.part in inverters  # Sec. 3.1's inverter
        assert resistor.part in RESISTORS.names or resistor.note.startswith("none needed")
    bus = res.answer.shared_bus
    assert len(bus) == 1 and bus[0].role == "braking resistor"
    assert bus[0].part == res.braking.shared_bus.resistor.name
