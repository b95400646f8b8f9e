"""The one list of objectives (mdsel/objectives.py) and every place that reads it."""

from __future__ import annotations

import numpy as np

from mdsel.load.profile import Profile
from mdsel.model.pair import score_pairs
from mdsel.objectives import OBJECTIVES


def test_every_objective_is_a_result_column_of_a_scored_pair():
    # a standing load of 2 N m for 1 s on a linear-law motor (k_t1 = 1 N m/A, R = 1 Ω,
    # d_r = 1.5, no other loss) with direct drive: I = 2 A, E = 1.5·1·2²·1 = 6 J, M_RMS = 2
    prof = Profile(np.array([0.0, 1.0]), np.zeros(2), np.zeros(2), np.full(2, 2.0))
    m = {"J_m_kgm2": 1e-4, "d_m": 0.0, "k_t1": 1.0, "k_t2": 0.0, "R_ohm": 1.0, "d_r": 1.5,
         "k_f1": 0.0, "k_f2": 0.0, "k_i0": 0.0, "k_i1": 0.0, "k_i2": 0.0, "P_star_W": 10.0,
         "M_n_Nm": 3.0, "mass_kg": 4.0, "m_inv_kg": 1.0}  # fmt: skip
    r = {"beta": np.array([1.0]), "J_r_kgm2": 0.0, "eta_dir": 1.0, "eta_inv": 1.0, "mass_kg": 0.0}
    res = score_pairs(prof, m, r)
    hand = {"energy": 6.0, "mass": 5.0, "rms_torque": 2.0, "rated_torque": 3.0}
    assert set(OBJECTIVES) == set(hand)
    for name, o in OBJECTIVES.items():
        assert np.isclose(res[o.column][0], hand[name], rtol=1e-12), name
        assert o.column.endswith("_" + o.unit), name  # the unit is the column's own


def test_every_reader_follows_the_list():
    from mdsel.cli import build_parser
    from mdsel.pairs.stage2 import OBJECTIVE_COLUMN
    from mdsel.report import glossary
    from mdsel.report.numbers import OBJECTIVE_SHOWN

    assert OBJECTIVE_COLUMN["energy"] == "energy_J" and OBJECTIVE_COLUMN["mass"] == "mass_kg"
    # how the reports show each: derived from the list, spelled by mdsel.units.SHOWN
    assert OBJECTIVE_SHOWN["energy"] == ("energy", 1e-3, "kJ")
    assert OBJECTIVE_SHOWN["rms_torque"] == ("RMS torque", 1.0, "N m")
    assert "Eq. 28" in glossary.term("mass").meaning
    for name in OBJECTIVES:
        glossary.term(name)  # described in the glossary
    axis = next(a for a in build_parser()._subparsers._group_actions[0].choices.values()
                if any(o.dest == "objective" for o in a._actions))  # fmt: skip
    choices = next(o.choices for o in axis._actions if o.dest == "objective")
    assert list(choices) == list(OBJECTIVES)
