"""CSV cells are numbers, words or empty; empty cells have a reason; lists are spread."""

import io

import numpy as np
import pandas as pd

from mdsel.report.csvout import clean_frame, spread_lists, write_csv


def test_non_finite_cells_become_empty_with_reasons(tmp_path):
    df = pd.DataFrame(
        {
            "motor": ["M1", "M2"],
            "M_vertex_Nm": [np.inf, 5.0],  # a linear torque law: no vertex
            "margin_reducer_speed_rad_s": [np.nan, 1.0],  # catalog gives no input-speed rating
            "margin_inverter_A": [-np.inf, 2.0],
            "E_braking_J": [np.nan, 3.0],
            "feasible": [False, True],
        }
    )
    path = tmp_path / "p.csv"
    write_csv(df, path)
    text = path.read_text()
    assert "inf" not in text.replace("infeasible", "") and "nan" not in text.lower()
    back = pd.read_csv(io.StringIO(text))
    assert list(back.columns) == [
        "motor", "M_vertex_Nm", "margin_reducer_speed_rad_s", "margin_inverter_A",
        "E_braking_J", "feasible", "reason",
    ]  # fmt: skip
    r0 = back["reason"][0]
    assert "no limit: M_vertex_Nm" in r0
    assert "not given (unchecked): margin_reducer_speed_rad_s" in r0
    assert "violated without bound: margin_inverter_A" in r0
    assert "not computed (infeasible pair): E_braking_J" in r0
    assert pd.isna(back["reason"][1]) and back["E_braking_J"][1] == 3.0


def test_clean_frame_without_gaps_adds_no_reason():
    out = clean_frame(pd.DataFrame({"energy_J": [1.0, 2.0]}))
    assert list(out.columns) == ["energy_J"]


def test_lists_spread_over_columns():
    tr = [{"max_units": 1, "units": ["a+b"]}, {"max_units": 2, "units": ["a+b", "c+d"]}]
    df = spread_lists(tr, "units", "unit")
    assert list(df.columns) == ["max_units", "unit_1", "unit_2"]
    assert df["unit_2"].isna().tolist() == [True, False]


def test_energies_without_loss_data_are_empty_with_their_reason():
    df = pd.DataFrame(
        {
            "motor": ["no R", "with R"],
            "feasible": [True, True],
            "energy_J": [np.nan, 165.9],
            "E_copper_J": [np.nan, 40.0],
            "P_star_W": [np.nan, 80.0],
        }
    )
    out = clean_frame(df)
    assert out["reason"].tolist() == [
        "not computed (no loss data): energy_J E_copper_J; not given (no loss data): P_star_W",
        "",
    ]
    assert np.isnan(out["energy_J"].iloc[0]) and out["energy_J"].iloc[1] == 165.9


# --- issue 23: CSV formula injection --------------------------------------------------------


def test_formula_cells_get_a_quote_numbers_stay_numbers(tmp_path):
    from mdsel.keys import formula_safe

    assert formula_safe('=HYPERLINK("http://x","y")') == '\'=HYPERLINK("http://x","y")'
    for text in ("+cmd|' /C calc'!A0", "@SUM(1+1)", "-2+3+cmd", "\tx", "\rx"):
        assert formula_safe(text) == "'" + text
    for value in ("BM1", "a=b", "", -2.5, -3, None):
        assert formula_safe(value) == value
    df = pd.DataFrame(
        {
            "motor": ["=cmd|' /C calc'!A0", "@SUM(1+1)", "BM3"],
            "reducer": ["+x", "-2+3+cmd", "R6"],
            "energy_J": [-1.5, 2.0, -3.0e-4],  # negative numbers are not text
            "feasible": [True, False, True],
        }
    )
    path = tmp_path / "pairs.csv"
    write_csv(df, path)
    lines = path.read_text().splitlines()
    assert lines[1] == "'=cmd|' /C calc'!A0,'+x,-1.5,True"
    assert lines[2] == "'@SUM(1+1),'-2+3+cmd,2.0,False"
    assert lines[3] == "BM3,R6,-0.0003,True"
    back = pd.read_csv(path)
    assert back["energy_J"].dtype == float and back["energy_J"].iloc[0] == -1.5
    assert df["motor"].iloc[0] == "=cmd|' /C calc'!A0"  # the caller's frame is not changed
