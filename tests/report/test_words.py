"""Sentences: estimated values and infeasible results."""

from dataclasses import replace

from mdsel.report.words import energy_sentence, estimated_sentences, infeasible_sentences
from mdsel.results import PairRecord


def test_estimated_values_in_words():
    est = [
        "SH-07060020.R_ohm: elau_selfcooled(R from footnote 5 and k_f1)",
        "SH-07060020.M_max_Nm: elau_selfcooled(M_max=3 M_n, datasheets)",
        "SH-07060020.M_max_eff_Nm: elau_selfcooled(M_max=3 M_n, datasheets)",
        "R6.mass_kg: mass not published (taken as 0)",
        "M9.k_f1: power law (LOO error 12 %)",
    ]
    s = estimated_sentences(est)
    assert s[0].startswith("For SH-07060020 the catalog does not give the winding resistance R")
    assert "peak torque M_max" in s[0] and "usable peak" not in s[0]  # no doubled peak
    assert "For R6" in s[1] and "mass" in s[1]
    assert s[-1].startswith("Expected errors: iron-loss coefficient k_f1 of M9 LOO error 12 %")
    assert s[-1].endswith("(laws and their leave-one-out errors: docs/validation.md).")
    assert "elau_selfcooled(" in s[0]  # the rule is named


def test_no_feasible_pair_ranked_in_words_with_remedies():
    lines = infeasible_sentences({"inverter": 221, "thermal": 40, "speed": 90}, 243)
    text = "\n".join(lines)
    assert "{" not in text
    assert lines[1] == "  1. drive current: fails for 221 of 243 pairs"
    assert lines[2].startswith("  2. top speed") and lines[3].startswith("  3. thermal")
    assert "larger inverter" in lines[-1] and "larger motor family" in lines[-1]
    assert "ratio range" in lines[-1]


def test_energy_sentence_says_what_the_energy_rests_on():
    pair = PairRecord(motor="M", reducer="direct", M_n_Nm=1.0, beta=1.0, estimated=())
    assert "not computed (no loss data)" in energy_sentence(pair)
    est = ("M.R_ohm: pstar_M0(LOO ±20 %)", "M.mass_kg: mass_J")
    pair = replace(pair, energy_J=165.9, estimated=est)
    assert energy_sentence(pair) == (
        "The energy of M+direct rests on estimated losses (the winding resistance R)."
    )
    assert energy_sentence(replace(pair, estimated=("M.mass_kg: mass_J",))) is None
