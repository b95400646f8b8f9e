"""Braking and the DC link of the chosen units (mdsel/select/braking.py): the DC-link
verdict, the resistor (internal first) and the supply module, by hand; the case keys; the
winch and the IMA."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from mdsel.case import load_case
from mdsel.catalog.io import load_catalog
from mdsel.cli import main
from mdsel.exceptions import CaseError
from mdsel.select.axis import solve_axis
from mdsel.select.braking import dc_link, machine_braking
from mdsel.select.machine import shared_bus
from mdsel.select.problem import BrakingParts

ROOT = Path(__file__).resolve().parents[2]
CASES = ROOT / "cases"
ODC = ROOT / "catalogs" / "odc"
RESISTORS = load_catalog(ODC / "siemens_brakings120.csv")
SUPPLY = load_catalog(ODC / "siemens_linemoduless120.csv")


def stop(E_J=50.0, t_c=2.0, n=2001):
    """A constant-deceleration stop (J ω0²/2 = ``E_J``, 0.5 s from 100 rad/s) after 0.5 s
    of acceleration, then at rest, lossless: P_el = J ω ω̇ (the jump times repeated, as
    the load profiles sample a jump); peak braking power 4 E / 1 s."""
    J = 2 * E_J / 100.0**2
    t1, t2, t3 = np.linspace(0, 0.5, n), np.linspace(0.5, 1.0, n), np.linspace(1.0, t_c, n)
    t = np.concatenate((t1, t2, t3))
    w = np.concatenate((200 * t1, 100 - 200 * (t2 - 0.5), 0 * t3))
    wd = np.concatenate((np.full(n, 200.0), np.full(n, -200.0), np.zeros(n)))
    return t, J * w * wd


def drives(**cols):
    return pd.DataFrame({k: [v] for k, v in cols.items()}, index=pd.Index(["D1"], name="name"))


def test_the_dc_link_absorbs_a_small_stop_and_no_resistor_is_needed():
    t, P = stop(E_J=20.0)
    # ½ · 470 µF · (820² − 560²) = 84.3 J > 20 J
    parts = BrakingParts(drives(C_DC_F=470e-6, V_DC_trip_V=820.0), None, None, 560.0)
    link = dc_link("x", t, P, ["D1"], parts)
    assert link.E_dc_link_J == pytest.approx(0.5 * 470e-6 * (820**2 - 560**2))
    assert link.E_event_max_J == pytest.approx(20.0, rel=1e-3)
    assert link.dc_link == "absorbs every event" and link.resistor_needed is False
    assert link.resistor is None and "no braking resistor needed" in link.summary


def test_without_capacitance_the_dc_link_is_unchecked_never_absorbing():
    t, P = stop(E_J=1.0)
    parts = BrakingParts(drives(V_DC_trip_V=820.0), None, None, 560.0)
    link = dc_link("x", t, P, ["D1"], parts)
    assert link.dc_link == "unchecked" and link.resistor_needed is None
    assert "no capacitance" in link.summary and link.E_dc_link_J is None


def test_the_internal_resistor_counts_first_where_it_suffices():
    t, P = stop(E_J=200.0)  # 200 J > 84 J: overflows; mean 100 W, peak 800 W
    d = drives(C_DC_F=470e-6, V_DC_trip_V=820.0, R_brake_int_ohm=75.0, P_brake_cont_W=150.0,
               P_brake_max_W=8000.0)  # fmt: skip
    link = dc_link("x", t, P, ["D1"], BrakingParts(d, RESISTORS, None, 560.0))
    assert link.dc_link == "overflows" and link.resistor_needed is True
    assert link.resistor.internal and link.resistor.name == "internal (D1)"
    assert link.resistor.margins["P_cont_W"] == pytest.approx(150.0 - 100.0, rel=1e-3)
    assert link.resistor.margins["P_bus_W"] == pytest.approx(820**2 / 75 - 800, rel=1e-3)
    # too weak an internal resistor: the catalog's smallest sufficient one instead
    weak = replace(BrakingParts(d.assign(P_brake_cont_W=50.0), RESISTORS, None, 560.0))
    link = dc_link("x", t, P, ["D1"], weak)
    assert not link.resistor.internal
    # 6SN1113-1AA00-0DA0: 17 Ω, 300 W ≥ 100 W, 25 kW ≥ 800 W, 25 kW · 0.1 s ≥ 200 J
    assert link.resistor.name == "6SN1113-1AA00-0DA0"
    assert "R ≥ the drive's minimum" in link.summary  # no R_brake_min_ohm: unchecked


def test_the_drives_minimum_resistance_rules_out_low_resistors():
    t, P = stop(E_J=2000.0)  # mean 1 kW, peak 8 kW, event 2 kJ
    d = drives(C_DC_F=470e-6, V_DC_trip_V=820.0, R_brake_min_ohm=10.0)
    link = dc_link("x", t, P, ["D1"], BrakingParts(d, RESISTORS, None, 560.0))
    # 300 W and 1.5 kW (5.7 Ω < 10 Ω) are out; 6SE7023-2ES87-2DC0: 20 Ω, 5 kW, 30 kW
    assert link.resistor.name == "6SE7023-2ES87-2DC0"
    assert link.resistor.margins["R_min_ohm"] == pytest.approx(10.0)
    d = drives(C_DC_F=470e-6, V_DC_trip_V=820.0, R_brake_min_ohm=30.0)
    link = dc_link("x", t, P, ["D1"], BrakingParts(d, RESISTORS, None, 560.0))
    assert link.resistor is None and "none of the 4 braking resistors" in link.summary


def test_the_supply_module_is_the_smallest_covering_mean_and_peak():
    t, P = stop(E_J=50.0)  # drawn: the acceleration, peak 200 W; braking handed back
    P = P + 4000.0 * (
        np.arange(t.size) < 2001
    )  # a 4 kW process load while accelerating: peak 4.2 kW
    link = dc_link("x", t, P, ["D1"], BrakingParts(None, None, SUPPLY, 560.0))
    # mean drawn ≈ (4 kW · 0.5 s + 50 J) / 2 s ≈ 1.03 kW; the 5 kW Smart Line Module
    # (peak 10 kW) covers it, and it is regenerative: no resistor needed
    assert link.supply.name == "6SL3130-6AE15-0AB1" and link.supply.regenerative
    assert link.supply.margins["P_max_W"] == pytest.approx(10000.0 - link.P_bus_peak_W)
    assert link.resistor_needed is False and "feeds the braking back" in link.summary


def test_case_keys_wrong_kind_is_a_case_error(tmp_path):
    src = (CASES / "winch_phase_2000.yaml").read_text()
    case = tmp_path / "c.yaml"
    text = src.replace("catalogs:\n", f"catalogs:\n  braking_resistors: {SUPPLY.path}\n", 1)
    case.write_text(text.replace("../catalogs", str(ROOT / "catalogs")))
    with pytest.raises(CaseError, match="is a supply catalog, listed as braking_resistors"):
        load_case(case)


@pytest.fixture(scope="module")
def winch_braking(tmp_path_factory):
    """The winch (2000 rpm winding) with the Siemens resistors and line modules named."""
    src = (CASES / "winch_phase_2000.yaml").read_text()
    extra = f"  braking_resistors: {RESISTORS.path}\n  supply: {SUPPLY.path}\n"
    path = tmp_path_factory.mktemp("winch") / "winch_braking.yaml"
    path.write_text(
        src.replace("catalogs:\n", "catalogs:\n" + extra, 1).replace(
            "../catalogs", str(ROOT / "catalogs")
        )
    )
    return path


def test_the_winch_with_resistors_and_supply(winch_braking):
    res = solve_axis(load_case(winch_braking).axis_problem())
    link = res.braking.axes[0]
    # the descent returns tens of kJ per event: no capacitor takes that; ACOPOSmulti rows
    # give no C: unchecked. The 10 kW Smart Line Module covers the 14 kW peak drawn and
    # feeds the 2.3 kW braking peak back to the line: no resistor needed
    assert link.dc_link == "unchecked" and link.E_event_max_J > 10e3
    assert link.supply.name == "6SL3130-6AE21-0AB1"
    assert link.resistor_needed is False
    d = res.to_dict()["braking"]["axes"][0]
    assert d["supply"]["name"] == "6SL3130-6AE21-0AB1"


def test_ima_shared_bus_braking_matches_the_shared_bus_energy():
    ima = load_case(CASES / "ima.yaml").machine_problem()
    from mdsel.select.machine import axes_matrix

    _, units = axes_matrix(ima, direct_only=True)
    pick = [int(np.flatnonzero(units["motor"] == "SH-10030100")[0])] * len(ima.axes)
    b = machine_braking(ima, pick, units)
    sb = shared_bus(ima, pick, units)
    # two paths to one number: the shared bus's dumped energy and the bus's braking events
    assert b.shared_bus.E_brake_J == pytest.approx(sb.braking_J, rel=1e-9)
    assert b.shared_bus.P_brake_peak_W == pytest.approx(sb.peak_regenerated_W, rel=1e-9)
    assert b.shared_bus.P_bus_peak_W == pytest.approx(sb.peak_power_W, rel=1e-9)
    assert len(b.axes) == 8 and b.shared_bus.dc_link == "unchecked"
    # the shared bus dumps less than the axes each on their own drive
    assert b.shared_bus.E_brake_J < sum(a.E_brake_J for a in b.axes)


def test_axis_text_and_json_show_the_section(capsys, winch_braking):
    assert main(["axis", str(winch_braking)]) == 0
    out = capsys.readouterr().out
    assert "braking and DC link:" in out and "P_brake,peak [W]" in out
    assert "6SL3130-6AE21-0AB1" in out
