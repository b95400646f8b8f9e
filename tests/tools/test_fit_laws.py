"""tools/fit_laws.py: the reference data, the held-out errors by hand, and the stored laws
current against the shipped catalogs."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from mdsel.catalog import laws

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import fit_laws  # noqa: E402

sys.path.pop(0)


@pytest.fixture(scope="module")
def ref():
    return fit_laws.reference_motors()


def test_stored_laws_are_current(ref):
    """laws.json was fitted on the shipped catalogs as they are (else: refit them)."""
    assert fit_laws.inputs_sha256(ref) == laws.stored()["inputs_sha256"], (
        "mdsel/catalog/laws.json is stale against the shipped catalogs: "
        "run `.venv/bin/python tools/fit_laws.py` and commit laws.json and docs/validation.md"
    )


def test_docs_table_is_current():
    assert fit_laws.main(["--check"]) == 0, "run tools/fit_laws.py"


def test_reference_values_by_hand(ref):
    sheet = ref[ref["source"] == "datasheet"]
    # Siemens 1FT7044-AK7 sheet: P* = d_r R I_0^2 = 3 · 0.61 Ω · 5.7² A² (per-phase R)
    assert sheet.loc["1FT7044-AK7", "P_star_W"] == pytest.approx(3 * 0.61 * 5.7**2)
    # premo-1C: k_m = k_T/√(d_r R) = 0.35/√(1.5 · 15.1)
    assert sheet.loc["premo-1C", "k_m"] == pytest.approx(0.35 / math.sqrt(1.5 * 15.1))
    paper = ref[(ref["source"] == "paper") & (ref["family"] == "elau_sh_selfcooled")]
    assert paper.loc["SH-10030100", "P_star_W"] == 112.6  # Sec. 2.3 as printed
    assert np.isnan(paper.loc["SH-05580005", "R_ohm"])  # not published: in no fit
    assert "SH-10030100" not in sheet.index  # the paper's values are not a datasheet's


def _frame(y_over_x, makers, frames=None):
    n = len(y_over_x)
    return pd.DataFrame(
        {
            "omega_n_rad_s": np.ones(n),
            "omega_max_rad_s": np.asarray(y_over_x, float),
            "maker": makers,
            "frame": frames or [f"{m}:{i}" for i, m in enumerate(makers)],
            "cooling": "self",
        },
        index=[f"m{i}" for i in range(n)],
    )


def test_leave_one_maker_out_by_hand():
    """Ratio law (median of y/x): makers A (2, 2), B (3), C (4). Holding out C predicts it
    by the median of (2, 2, 3) = 2: error 4/2 - 1 = 100 %; holding out B: median (2, 2, 4) =
    2, 50 %; holding out A leaves 2 motors, fewer than 3: not measured."""
    spec = next(s for s in fit_laws.SPECS if s.name == "nmax_ratio")
    d = _frame([2, 2, 3, 4], ["A", "A", "B", "C"])
    rec = fit_laws.fit(spec, d, "any")
    assert rec["errors"]["lomo"]["median_pct"] == pytest.approx(75.0)
    assert rec["errors"]["lomo"]["p90_pct"] == pytest.approx(95.0)
    assert rec["errors"]["lomo"]["per_maker"]["A"] is None
    assert rec["errors"]["lomo"]["per_maker"]["C"]["median_pct"] == pytest.approx(100.0)
    assert rec["stated"]["median_pct"] >= rec["errors"]["lomo"]["median_pct"]
    assert rec["params"] == [2.5] and rec["range"] == {"omega_n_rad_s": [1.0, 1.0]}
    assert rec["motors"][3] == ["m3", "C"]


def test_exact_power_law_has_zero_held_out_error():
    spec = next(s for s in fit_laws.SPECS if s.name == "kf1_J")
    x = np.array([0.5, 1.0, 2.0, 4.0, 8.0, 16.0])
    d = pd.DataFrame(
        {"J_m_kgm2": x, "k_f1": 2 * x**0.5, "maker": list("aabbcc"), "cooling": "self"},
        index=list("uvwxyz"),
    )
    d["frame"] = d.index
    rec = fit_laws.fit(spec, d, "any")
    assert rec["params"] == pytest.approx([2.0, 0.5], rel=1e-9)
    assert rec["stated"]["p90_pct"] == pytest.approx(0.0, abs=1e-6)


def test_one_maker_states_no_cross_maker_error():
    spec = next(s for s in fit_laws.SPECS if s.name == "nmax_ratio")
    rec = fit_laws.fit(spec, _frame([2, 2.2, 3, 4], ["A"] * 4), "any")
    assert rec["errors"]["lomo"] is None
    assert rec["stated"]["basis"].startswith("LOFO (one maker")
