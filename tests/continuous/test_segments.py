"""Reducer-family gaps (mdsel/continuous/segments.py): no invented gearboxes."""

from pathlib import Path

import pytest

from mdsel.catalog.io import load_catalog
from mdsel.continuous.segments import Segment, gap_note, gap_of, segments

CATALOGS = Path(__file__).resolve().parents[2] / "catalogs"


def betas(stem):
    return load_catalog(CATALOGS / f"{stem}.csv").data["beta"].to_numpy()


def test_8gp40_splits_into_speed_ups_and_reductions():
    assert segments(betas("br_8gp40")) == [
        Segment(0.1, pytest.approx(1 / 3), "multiplication"),
        Segment(3.0, 10.0, "reduction"),
    ]


def test_a_family_without_gaps_is_one_segment():
    assert segments(betas("lenze_gfl06")) == [Segment(3.675, 91.25, "reduction")]


def test_a_wide_step_is_a_gap_even_on_one_side():
    assert [s[:2] for s in segments([3, 4, 5, 20, 25])] == [(3, 5), (20, 25)]
    assert gap_of([3, 4, 5, 20, 25], 10.0) == (5.0, 20.0)


def test_the_papers_ima_optima_lie_in_the_8gp40_gap():
    """The paper's common-unit optima β* = 1.04 (B&R) and 1.26 (ELAU) sit between the
    flipped 1/3 and 3, where no gearbox exists."""
    b = betas("br_8gp40")
    for beta_star in (1.04, 1.26):
        assert gap_of(b, beta_star) == (pytest.approx(1 / 3), 3.0)
        note = gap_note("br_8gp40", b, beta_star)
        assert "no gearbox exists" in note and "0.333 and 3" in note
    assert gap_of(b, 3.0) is None and gap_of(b, 5.5) is None and gap_of(b, 0.2) is None


def test_stage1_runs_each_segment_and_flags_an_optimum_in_a_gap():
    """Stage 1 splits br_8gp40 into its speed-ups and its reductions (each optimum inside
    its own segment); with reducer_gaps: interpolate an optimum inside the gap is said in
    words in the result and in the report."""
    from dataclasses import replace

    from mdsel.case import load_case
    from mdsel.report.axis import optimum_line
    from mdsel.report.text import no_component_lines
    from mdsel.select.axis import combinations, continuous_optima, segment_keys

    paper = load_case(CATALOGS.parent / "cases" / "ima_br.yaml").machine_problem()
    case = replace(paper, optimizer=replace(paper.optimizer, reducer_gaps="split"))
    segs = [s for _, r, s in combinations(case) if r == "br_8gp40"]
    assert [s.kind for s in segs] == ["multiplication", "reduction"]
    opts = continuous_optima(case, [case.axes[0].profile], "energy")
    geared = [o for o in opts if o.reducer_family == "br_8gp40"]
    assert len(geared) == 2
    for o in geared:
        lo, hi = o.beta_range
        assert lo - 1e-9 <= o.beta <= hi + 1e-9 and o.no_component is None
        assert o.segment in optimum_line(o, "energy")

    assert [s for _, r, s in combinations(paper) if r == "br_8gp40"] == [None]
    keys = segment_keys(paper, "br_8gp40", None, 1.04)  # the paper's B&R common unit
    assert "no gearbox exists" in keys["no_component"]
    line = no_component_lines([replace(geared[0], **keys)])[0]
    assert line.startswith("  ! β* = 1.04 lies between the br_8gp40 ratios 0.333 and 3")
