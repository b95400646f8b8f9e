"""The objectives a selection minimises, in one place (imported by the CLI without numpy).

Each names the result column of a scored pair it minimises (its SI unit in the name), how
the reports show it, its glossary sentence and whether it needs the motors' loss data:
the electric energy per cycle (Eq. 27; Eq. 32 summed over a machine's axes), the mass of
motor, inverter and reducer (Eq. 28), the RMS motor torque (Eq. 25) and the motor's rated
torque (its size: the smallest motor that works). Every other list of objectives (CLI
choices, report units, glossary rows, stage-2 columns) is derived from :data:`OBJECTIVES`.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Objective:
    """One objective.

    Attributes
    ----------
    column : str
        The result column it minimises (SI, unit suffix in the name).
    unit : str
        That column's unit suffix (``mdsel.units.SHOWN`` spells it).
    words : str
        How the reports name it.
    shown_factor : float
        Factor from the SI value to the value the reports show [-].
    shown_unit : str
        Suffix of the unit the reports show it in.
    meaning : str
        Its glossary sentence.
    needs_losses : bool
        Whether minimising it needs the motors' loss data (Eq. 10-18).
    """

    column: str
    unit: str
    words: str
    shown_factor: float
    shown_unit: str
    meaning: str
    needs_losses: bool


OBJECTIVES: dict[str, Objective] = {
    "energy": Objective(
        "energy_J", "J", "energy", 1e-3, "kJ",
        "Electric energy per cycle (Eq. 27), the paper's objective.", True,
    ),  # Eq. 27 (Eq. 32 over a machine's axes)
    "mass": Objective(
        "mass_kg", "kg", "mass", 1.0, "kg", "Mass of motor + inverter + reducer (Eq. 28).", True
    ),  # Eq. 28
    "rms_torque": Objective(
        "M_rms_Nm", "Nm", "RMS torque", 1.0, "Nm", "RMS motor torque (Eq. 25).", False
    ),  # Eq. 25
    "rated_torque": Objective(
        "M_n_Nm", "Nm", "rated torque", 1.0, "Nm",
        "Rated torque of the motor: the smallest motor that works.", False,
    ),  # the motor's size
}  # fmt: skip
"""Objective name -> :class:`Objective`."""

__all__ = ["OBJECTIVES", "Objective"]
