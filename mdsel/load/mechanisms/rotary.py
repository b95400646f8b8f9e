"""Rotary table / indexer. Keys, units and defaults: ``docs/loads.md``.

A two-block chain (Eq. 3-4): node 1 the load shaft θ_l, node 2 the table φ [rad], node 3
the table's load C_p [N·m]:

* block 1, τ_1 = φ̇/θ̇_l = 1/``ratio`` (a fixed stage between the reducer and the table:
  gear ring, worm, belt; 1 when the reducer drives the table), J_1 = ``J_drive_kgm2`` at
  the load shaft, η of that stage;
* block 2, τ_2 = 1, J_2 = the table (a disc, J = π ρ t d⁴/32 or m d²/8, or ``J_table_kgm2``)
  + the work pieces (point masses n m r²) + ``J_extra_kgm2``;
* C_p = μ m g d_support/2 sgn(φ̇) (support bearing) + M_c sgn(φ̇) + c φ̇ + M_process.

L = J_1 θ̈_l + τ_1 [J_2 φ̈ + C_p]/η̂. The table's axis is vertical (no gravity torque).
Moves default to ``index: true`` (an indexer advances; an oscillating table closes).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path

from mdsel.exceptions import CaseError
from mdsel.keys import check_keys
from mdsel.load import chain as ch
from mdsel.load.mechanisms.common import (
    MOTION_KEYS,
    STAGE_KEY,
    chain_profile,
    fixed_stage,
    flag,
    friction,
    motion_from_spec,
    nonneg,
    positive,
    rotating_inertia,
)
from mdsel.load.profile import Profile
from mdsel.load.specs import _efficiencies, register

TABLE_KEYS = (
    "J_table_kgm2",
    "d_table_m",
    "L_table_m",
    "rho_table_kgm3",
    "m_table_kg",
    "J_extra_kgm2",
    "m_work_kg",
    "r_work_m",
    "n_work",
    "mu_support",
    "d_support_m",
    "M_coulomb_Nm",
    "c_viscous_Nms_rad",
    "ratio",
    "J_drive_kgm2",
    "g_m_s2",
    "eta",
    "eta_dir",
    "eta_inv",
    "inertia_through_eta",
)


def table_inertia(spec: Mapping, where: str) -> tuple[float, float]:
    """(J about the axis [kg·m²], mass on the support [kg]) of the table and its work."""
    if "m_table_kg" in spec:  # a disc of given mass and diameter: J = m d²/8
        if "J_table_kgm2" in spec or "L_table_m" in spec or "rho_table_kgm3" in spec:
            raise CaseError("give m_table_kg with d_table_m, or the other table keys", where)
        m = nonneg(spec, "m_table_kg", where)
        J = m * positive(spec, "d_table_m", where) ** 2 / 8.0
    else:
        J_disc = rotating_inertia(spec, where, "table")
        if J_disc is None:
            raise CaseError(
                "give J_table_kgm2, or d_table_m with L_table_m (and rho_table_kgm3), "
                "or m_table_kg with d_table_m",
                where,
            )
        J, m = J_disc, 0.0
        if "d_table_m" in spec:  # the disc's mass, ρ π d² t/4
            rho = positive(spec, "rho_table_kgm3", where, 7850.0)
            m = rho * math.pi * spec["d_table_m"] ** 2 * spec["L_table_m"] / 4.0
        elif "mu_support" in spec:
            raise CaseError("mu_support with J_table_kgm2 needs m_table_kg for the weight", where)
    n = spec.get("n_work", 1)
    if isinstance(n, bool) or not isinstance(n, int) or n < 0:
        raise CaseError(f"n_work must be a whole number >= 0, got {n!r}", where)
    m_work = nonneg(spec, "m_work_kg", where)
    r_work = nonneg(spec, "r_work_m", where)
    J_work = n * m_work * r_work**2  # point masses at radius r
    return J + J_work + nonneg(spec, "J_extra_kgm2", where), m + n * m_work


@register("rotary_table")
def build_rotary_table(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """``type: rotary_table`` (module docstring)."""
    check_keys(spec, ("type", *MOTION_KEYS, STAGE_KEY, *TABLE_KEYS), where)
    J_table, m = table_inertia(spec, where)
    ratio = positive(spec, "ratio", where, 1.0)
    J_drive = nonneg(spec, "J_drive_kgm2", where)
    eta_dir, eta_inv = _efficiencies(spec, where)
    through = flag(spec, "inertia_through_eta", where, True)
    g = nonneg(spec, "g_m_s2", where, 9.81)
    d_sup = nonneg(spec, "d_support_m", where)
    M_c = nonneg(spec, "mu_support", where) * m * g * d_sup / 2.0 + nonneg(
        spec, "M_coulomb_Nm", where
    )
    tau = 1.0 / ratio  # φ̇ = θ̇_l/ratio
    J_l = J_drive + J_table * tau**2
    blocks = [
        ch.Block(tau=tau, J=J_drive if through else J_l, eta_dir=eta_dir, eta_inv=eta_inv),
        ch.Block(J=J_table if through else 0.0),
    ]
    motion = motion_from_spec(
        spec, base_dir=base_dir, where=where, linear=False, index_default=True
    )
    C_p = friction(
        motion.kin.theta_dot, motion.kin.t, M_c, nonneg(spec, "c_viscous_Nms_rad", where)
    )
    C_p = C_p + motion.F_process
    source = (
        f"rotary_table: {motion.source}; table J = {J_table:.4g} kg·m², ratio {ratio:g}, "
        f"J_l = {J_l:.4g} kg·m² at the load shaft, η = {eta_dir:g}/{eta_inv:g}"
    )
    stage = fixed_stage(spec, where)
    return chain_profile(blocks, motion, C_p, name=name, source=source, J_l=J_l, stage=stage)


__all__ = ["TABLE_KEYS", "build_rotary_table", "table_inertia"]
