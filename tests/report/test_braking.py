"""The "Braking and DC link" section (mdsel/report/braking.py): text, CSV frame and HTML
from hand-made result records."""

from mdsel.report.braking import braking_frame, braking_html, braking_lines
from mdsel.results import Braking, BrakingResistor, DCLink, SupplyModule


def link(bus, **kw):
    base = dict(
        bus=bus, drives=("D1",), P_brake_peak_W=1500.0, P_brake_mean_W=120.0, E_brake_J=40.0,
        braking_events=2, E_event_max_J=25.0, t_event_max_s=0.03, P_bus_peak_W=3900.0,
        P_bus_mean_W=1100.0, C_DC_F=None, V_nom_V=560.0, V_trip_V=None, E_dc_link_J=None,
        dc_link="unchecked", resistor_needed=None, summary="DC link unchecked: words",
    )  # fmt: skip
    base.update(kw)
    return DCLink(**base)


RES = BrakingResistor("6SN1113-1AA00-0DA0", False, 17.0, 300.0, 25000.0,
                      {"P_cont_W": 180.0, "P_peak_W": 23500.0, "E_pulse_J": 2475.0,
                       "R_min_ohm": None, "P_bus_W": None})  # fmt: skip
SUP = SupplyModule(
    "6SL3130-6AE15-0AB1", 5000.0, 10000.0, True, {"P_n_W": 3900.0, "P_max_W": 6100.0}
)


def test_text_table_and_words():
    b = Braking((link("A1"),), link("shared bus", resistor=RES, supply=SUP, summary="sb words"))
    text = "\n".join(braking_lines(b))
    assert "braking and DC link:" in text
    assert "P_bus,peak [W]" in text and "E_event,max [J]" in text and "supply" in text
    assert "6SN1113-1AA00-0DA0" in text and "6SL3130-6AE15-0AB1" in text
    assert "  A1: DC link unchecked: words" in text and "  shared bus: sb words" in text
    assert "None" not in text and "nan" not in text
    assert braking_lines(None) == []


def test_no_supply_column_without_a_supply():
    text = "\n".join(braking_lines(Braking((link("A1"),))))
    assert "resistor" in text and "supply" not in text


def test_csv_frame_spreads_the_margins():
    df = braking_frame(Braking((link("A1"),), link("shared bus", resistor=RES, supply=SUP)))
    assert df["bus"].tolist() == ["A1", "shared bus"]
    assert df["resistor"].tolist() == ["none", "6SN1113-1AA00-0DA0"]
    assert df.loc[1, "resistor_margin_P_cont_W"] == 180.0
    assert df.loc[1, "supply_margin_P_max_W"] == 6100.0
    assert bool(df.loc[1, "supply_regenerative"]) is True


def test_html_section():
    page = braking_html(Braking((link("A1"),)))
    assert page.startswith("<h3>Braking and DC link</h3>") and "<table" in page
    assert "A1: DC link unchecked: words" in page
