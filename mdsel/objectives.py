"""The objectives a selection minimises, in one place (imported by the CLI without numpy).

Each maps to the result column of a scored pair it minimises and that column's unit: the
electric energy per cycle (Eq. 27; Eq. 32 summed over a machine's axes), the mass of motor,
inverter and reducer (Eq. 28), the RMS motor torque (Eq. 25) and the motor's rated torque
(its size: the smallest motor that works).
"""

from __future__ import annotations

OBJECTIVES: dict[str, tuple[str, str]] = {
    "energy": ("energy_J", "J"),  # Eq. 27 (Eq. 32 over a machine's axes)
    "mass": ("mass_kg", "kg"),  # Eq. 28
    "rms_torque": ("M_rms_Nm", "N m"),  # Eq. 25
    "rated_torque": ("M_n_Nm", "N m"),  # the motor's size
}
"""Objective name -> (result column it minimises, unit)."""

__all__ = ["OBJECTIVES"]
