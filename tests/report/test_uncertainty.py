"""The text of an uncertainty study (mdsel.report.uncertainty), from a hand-made summary."""

from mdsel.report.uncertainty import uncertainty_text


def summary():
    """A study summary shaped as mdsel.study.uncertainty.summarise returns it."""
    energy = {"p5": 101.0, "p50": 110.0, "p95": 125.0}
    return {
        "samples": 20, "valid_samples": 20, "seed": 0, "rejected_draws": 0,
        "invalid_samples": 0, "rejected_reasons": {}, "percentiles": [5, 50, 95],
        "shortlist": [
            {"motor": "SH100/30", "reducer": "direct drive", "p_feasible": 1.0,
             "p_best": 0.55, "energy_J": energy},
            {"motor": "SH070/60", "reducer": "8GP40-060hh005", "p_feasible": 0.4,
             "p_best": 0.45, "energy_J": energy},
        ],
        "fewest_units": {"units": []}, "drawn_rules": {}, "held_rules": [],
    }  # fmt: skip


def test_the_units_table_is_laid_out_like_the_other_tables():
    """Issue 21: the table was pandas' to_string, its index column (0, 1) first. Now the
    headers start at the indent, numbers are right-aligned under their header."""
    lines = uncertainty_text(summary()).splitlines()
    i = lines.index("common units:")
    head, row1, row2 = lines[i + 1 : i + 4]
    assert head.split()[:4] == ["motor", "reducer", "P(feasible)", "P(best)"]
    assert head.startswith("  motor") and row1.startswith("  SH100/30")
    assert row2.startswith("  SH070/60")
    assert "energy p5/p50/p95 [J]" in head
    # right-aligned: the percentage ends where its header ends
    assert row1.index("100 %") + len("100 %") == head.index("P(feasible)") + len("P(feasible)")
    assert row2.rstrip().endswith("101.00 / 110.00 / 125.00")
    assert all(len(line) <= 100 for line in lines)
