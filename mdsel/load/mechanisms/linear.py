"""Linear mechanisms: ball screw, belt (timing belt and pulley), rack and pinion,
conveyor, roll feed and winder. Keys, units and defaults: ``docs/loads.md``.

Each is a two-block chain (Eq. 3-4), node 1 the load shaft θ_l [rad], node 2 the carriage
(or web) p [m], node 3 the end-effector load C_p [N]:

* block 1, τ_1 = ṗ/θ̇_l [m/rad] (lead/2π, or a pulley/pinion/roll radius), J_1 = the
  rotating inertia at the load shaft (screw, coupling, pulleys, rolls), η_dir/η_inv of
  the mechanism;
* block 2, τ_2 = 1, J_2 = the translating mass m (carriage, belt, counterweight, web),
  dV_2/dp = (m_carriage − m_counterweight) g sin α (gravity along +p, α the angle of +p
  above the horizontal);
* C_p = friction + process force: μ m_carriage g cos α sgn(ṗ) + F_c sgn(ṗ) + c ṗ + F_proc.

So L = J_1 θ̈_l + τ_1 [m p̈ + m_g g sin α + C_p]/η̂ (Eq. 3, η̂ by Eq. 4). Vendors' sizing
examples reflect the masses to the motor shaft without the efficiency (J_L = m τ_1²);
``inertia_through_eta: false`` reproduces that by moving m τ_1² into J_1, so η then acts
on the forces only (a departure from Eq. 3-4 kept for comparison; the default follows them).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mdsel.exceptions import CaseError
from mdsel.keys import check_keys
from mdsel.load import chain as ch
from mdsel.load import guards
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
from mdsel.load.specs import _efficiencies, _number, register

GUIDE_KEYS = (
    "angle_deg",
    "mu",
    "F_coulomb_N",
    "c_viscous_Ns_m",
    "g_m_s2",
    "eta",
    "eta_dir",
    "eta_inv",
    "inertia_through_eta",
)
"""Gravity, friction and efficiency keys of every linear drive and the conveyor."""

CARRIAGE_KEYS = ("m_carriage_kg", "m_counterweight_kg", *GUIDE_KEYS)
"""Keys every linear drive takes (besides its own and the motion's)."""


@dataclass(frozen=True)
class LinearDrive:
    """A rotary-to-linear drive, reduced to the two blocks of the module docstring.

    Parameters
    ----------
    tau : τ_1 = ṗ/θ̇_l [m/rad]
    J_rot : rotating inertia at the load shaft [kg·m²]
    m_move : translating mass (carriage, belt, counterweight, web) [kg]
    m_grav : net mass lifted along +p (carriage − counterweight) [kg]
    m_normal : mass pressing on the guides (μ acts on its weight) [kg]
    """

    tau: float
    J_rot: float
    m_move: float
    m_grav: float
    m_normal: float
    angle: float = 0.0  # α [rad]
    mu: float = 0.0
    F_coulomb: float = 0.0  # [N]
    c_viscous: float = 0.0  # [N·s/m]
    g: float = 9.81  # [m/s²]
    eta_dir: float = 1.0
    eta_inv: float = 1.0
    inertia_through_eta: bool = True
    M_preload: float = 0.0  # Coulomb torque at the load shaft [N·m]

    @property
    def J_l(self) -> float:
        """Inertia reduced to the load shaft, J_1 + m τ_1² (without η) [kg·m²]."""
        return self.J_rot + self.m_move * self.tau**2

    def blocks(self) -> list[ch.Block]:
        """The two blocks of Eq. 3 (module docstring)."""
        through = self.inertia_through_eta
        J_1 = self.J_rot if through else self.J_l
        gravity = self.m_grav * self.g * math.sin(self.angle)  # dV_2/dp
        return [
            ch.Block(tau=self.tau, J=J_1, eta_dir=self.eta_dir, eta_inv=self.eta_inv),
            ch.Block(J=self.m_move if through else 0.0, dV=gravity),
        ]

    def end_load(self, p_dot, t, F_process) -> np.ndarray:
        """C_p: guide friction (Coulomb on the normal force, plus F_c and c ṗ) + process [N];
        ``p_dot`` [m/s] at two-sided times ``t`` [s]."""
        F_c = self.mu * self.m_normal * self.g * abs(math.cos(self.angle)) + self.F_coulomb
        return friction(p_dot, t, F_c, self.c_viscous) + F_process


def carriage(spec: Mapping, where: str, m_extra_kg: float = 0.0) -> dict:
    """The carriage keys of a linear drive as :class:`LinearDrive` fields (SI)."""
    m = nonneg(spec, "m_carriage_kg", where) if "m_carriage_kg" in spec else None
    if m is None:
        raise CaseError("missing required key 'm_carriage_kg'", where)
    m_cw = nonneg(spec, "m_counterweight_kg", where)
    angle = _angle(spec, where)
    if m_cw and angle == 0.0:
        raise CaseError("a counterweight needs an inclined or vertical axis (angle_deg)", where)
    eta_dir, eta_inv = _efficiencies(spec, where)
    guards.warn_value(m + m_cw, "moving mass [kg]", 2.0e4, where, "masses are in kg")
    return {
        "m_move": m + m_cw + m_extra_kg,
        "m_grav": m - m_cw,
        "m_normal": m,
        "angle": angle,
        "mu": _number01(spec, "mu", where),
        "F_coulomb": nonneg(spec, "F_coulomb_N", where),
        "c_viscous": nonneg(spec, "c_viscous_Ns_m", where),
        "g": nonneg(spec, "g_m_s2", where, 9.81),
        "eta_dir": eta_dir,
        "eta_inv": eta_inv,
        "inertia_through_eta": flag(spec, "inertia_through_eta", where, True),
    }


def _angle(spec: Mapping, where: str) -> float:
    a = _number(spec, "angle_deg", where, 0.0)
    if not -90.0 <= a <= 90.0:
        raise CaseError(
            f"angle_deg must be in [-90, 90] (+p above the horizontal), got {a:g}", where
        )
    return math.radians(a)


def _number01(spec: Mapping, key: str, where: str) -> float:
    return _number(spec, key, where, 0.0, lo=0.0, hi=1.0, strict=False)


def _with_eta_default(spec: Mapping, eta: float) -> dict:
    """``spec`` with ``eta: <default>`` unless it gives eta or eta_dir/eta_inv."""
    if any(k in spec for k in ("eta", "eta_dir", "eta_inv")):
        return dict(spec)
    return {**spec, "eta": eta}


def _build(
    spec: Mapping, drive: LinearDrive, *, base_dir: Path, where: str, name: str, what: str
) -> Profile:
    motion = motion_from_spec(
        spec, base_dir=base_dir, where=where, linear=True, index_default=spec["type"] in INDEXING
    )
    C_p = drive.end_load(motion.kin.theta_dot, motion.kin.t, motion.F_process)
    source = (
        f"{spec['type']}: {motion.source}; {what}, J_l = {drive.J_l:.4g} kg·m² at the load "
        f"shaft, η = {drive.eta_dir:g}/{drive.eta_inv:g}"
    )
    return chain_profile(
        drive.blocks(),
        motion,
        C_p,
        name=name,
        source=source,
        J_l=drive.J_l,
        M_shaft_friction=drive.M_preload,
        stage=fixed_stage(spec, where),
    )


INDEXING = ("conveyor", "roll_feed", "winder")
"""Types whose moves advance for good unless a segment says ``index: false``."""

BALL_SCREW_KEYS = (
    "lead_m",
    "J_screw_kgm2",
    "d_screw_m",
    "L_screw_m",
    "rho_screw_kgm3",
    "J_coupling_kgm2",
    "M_preload_Nm",
)


@register("ball_screw")
def build_ball_screw(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """``type: ball_screw``: τ_1 = lead/2π; J_1 = screw (solid cylinder) + coupling."""
    check_keys(spec, ("type", *MOTION_KEYS, STAGE_KEY, *CARRIAGE_KEYS, *BALL_SCREW_KEYS), where)
    spec = _with_eta_default(spec, 0.9)
    lead = positive(spec, "lead_m", where)
    guards.warn_value(lead, "lead_m", 0.1, where, "the lead is metres per turn (10 mm = 0.01)")
    J_screw = rotating_inertia(spec, where, "screw")
    if J_screw is None:
        raise CaseError("give J_screw_kgm2 or the screw's d_screw_m and L_screw_m", where)
    for key, hi in (("d_screw_m", 0.3), ("L_screw_m", 12.0)):
        if key in spec:
            guards.warn_value(spec[key], key, hi, where, "lengths are in metres")
    drive = LinearDrive(
        tau=lead / (2.0 * math.pi),  # ṗ = lead θ̇/2π
        J_rot=J_screw + nonneg(spec, "J_coupling_kgm2", where),
        M_preload=nonneg(spec, "M_preload_Nm", where),
        **carriage(spec, where),
    )
    what = f"lead {lead * 1e3:.4g} mm, screw J = {J_screw:.4g} kg·m²"
    return _build(spec, drive, base_dir=base_dir, where=where, name=name, what=what)


PULLEY_KEYS = ("r_pulley_m", "J_pulley_kgm2", "J_idler_kgm2", "r_idler_m", "m_belt_kg")


def _pulley_drive(spec: Mapping, where: str) -> tuple[float, float]:
    """(τ_1 = r, J_1 = J_pulley + J_idler (r/r_idler)²) of a belt drive."""
    r = positive(spec, "r_pulley_m", where)
    guards.warn_value(r, "r_pulley_m", 1.0, where, "the radius is in metres (not a diameter in mm)")
    r_idler = positive(spec, "r_idler_m", where, r)
    J = (
        nonneg(spec, "J_pulley_kgm2", where)
        + nonneg(spec, "J_idler_kgm2", where) * (r / r_idler) ** 2
    )
    return r, J


@register("belt")
def build_belt(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """``type: belt``: a carriage on a timing belt; τ_1 = r_pulley; the belt moves with it
    (its mass adds to the moving mass; its weight, a closed loop, does not lift)."""
    check_keys(spec, ("type", *MOTION_KEYS, STAGE_KEY, *CARRIAGE_KEYS, *PULLEY_KEYS), where)
    spec = _with_eta_default(spec, 0.95)
    m_belt = nonneg(spec, "m_belt_kg", where)
    keys = carriage(spec, where, m_extra_kg=m_belt)
    r, J = _pulley_drive(spec, where)
    drive = LinearDrive(tau=r, J_rot=J, **keys)
    what = f"pulley r = {r * 1e3:.4g} mm, belt {m_belt:g} kg"
    return _build(spec, drive, base_dir=base_dir, where=where, name=name, what=what)


RACK_KEYS = ("r_pinion_m", "J_pinion_kgm2")


@register("rack_pinion")
def build_rack_pinion(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """``type: rack_pinion``: τ_1 = the pinion's pitch radius; the moving part (the
    carriage carrying the motor, or the rack) is ``m_carriage_kg``."""
    check_keys(spec, ("type", *MOTION_KEYS, STAGE_KEY, *CARRIAGE_KEYS, *RACK_KEYS), where)
    spec = _with_eta_default(spec, 0.95)
    r = positive(spec, "r_pinion_m", where)
    guards.warn_value(r, "r_pinion_m", 0.5, where, "the pitch radius is in metres")
    drive = LinearDrive(tau=r, J_rot=nonneg(spec, "J_pinion_kgm2", where), **carriage(spec, where))
    what = f"pinion r = {r * 1e3:.4g} mm"
    return _build(spec, drive, base_dir=base_dir, where=where, name=name, what=what)


CONVEYOR_KEYS = (
    "r_pulley_m",
    "J_pulleys_kgm2",
    "m_belt_kg",
    "m_load_kg",
    *GUIDE_KEYS,
)


@register("conveyor")
def build_conveyor(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """``type: conveyor``: a belt conveyor carrying ``m_load_kg``; μ acts on the weight of
    the load and of the whole belt (conservative), gravity on the load only (the belt is a
    loop); moves default to ``index: true``."""
    check_keys(spec, ("type", *MOTION_KEYS, STAGE_KEY, *CONVEYOR_KEYS), where)
    spec = _with_eta_default(spec, 0.95)
    r = positive(spec, "r_pulley_m", where)
    guards.warn_value(r, "r_pulley_m", 1.0, where, "the radius is in metres")
    m_belt, m_load = nonneg(spec, "m_belt_kg", where), nonneg(spec, "m_load_kg", where)
    keys = carriage({**spec, "m_carriage_kg": m_load}, where, m_extra_kg=m_belt)
    keys["m_normal"] = m_load + m_belt
    drive = LinearDrive(tau=r, J_rot=nonneg(spec, "J_pulleys_kgm2", where), **keys)
    what = f"pulley r = {r * 1e3:.4g} mm, {m_load:g} kg on a {m_belt:g} kg belt"
    return _build(spec, drive, base_dir=base_dir, where=where, name=name, what=what)


ROLL_KEYS = (
    "r_roll_m",
    "J_roll_kgm2",
    "L_roll_m",
    "rho_roll_kgm3",
    "r_core_m",
    "J_core_kgm2",
    "web_tension_N",
    "m_web_kg",
    "M_coulomb_Nm",
    "c_viscous_Ns_m",
    "eta",
    "eta_dir",
    "eta_inv",
    "inertia_through_eta",
)


def _roll_inertia(spec: Mapping, where: str, r: float, winder: bool) -> float:
    """A roll of radius r: ``J_roll_kgm2``, or a cylinder of width ``L_roll_m`` and density
    ``rho_roll_kgm3``: solid (roll feed), or wound on a core of ``r_core_m`` (winder):
    J = ½ π ρ L (r⁴ − r_core⁴) + J_core."""
    if "J_roll_kgm2" in spec:
        if "L_roll_m" in spec or "rho_roll_kgm3" in spec:
            raise CaseError("give J_roll_kgm2 or L_roll_m and rho_roll_kgm3, not both", where)
        return nonneg(spec, "J_roll_kgm2", where)
    if "L_roll_m" not in spec:
        return nonneg(spec, "J_core_kgm2", where)
    L = positive(spec, "L_roll_m", where)
    rho = positive(spec, "rho_roll_kgm3", where, 7850.0 if not winder else None)
    r_core = nonneg(spec, "r_core_m", where) if winder else 0.0
    if r_core >= r:
        raise CaseError(f"r_core_m ({r_core:g}) must be smaller than r_roll_m ({r:g})", where)
    return 0.5 * math.pi * rho * L * (r**4 - r_core**4) + nonneg(spec, "J_core_kgm2", where)


def _roll(spec: Mapping, *, base_dir: Path, where: str, name: str, winder: bool) -> Profile:
    allowed = set(ROLL_KEYS) - ({"r_core_m", "J_core_kgm2"} if not winder else set())
    check_keys(spec, ("type", *MOTION_KEYS, STAGE_KEY, *sorted(allowed)), where)
    spec = _with_eta_default(spec, 1.0)
    r = positive(spec, "r_roll_m", where)
    guards.warn_value(r, "r_roll_m", 2.0, where, "the radius is in metres")
    J = _roll_inertia(spec, where, r, winder)
    eta_dir, eta_inv = _efficiencies(spec, where)
    T = nonneg(spec, "web_tension_N", where)
    drive = LinearDrive(
        tau=r,
        J_rot=J,
        m_move=nonneg(spec, "m_web_kg", where),
        m_grav=0.0,
        m_normal=0.0,
        F_coulomb=0.0,
        c_viscous=nonneg(spec, "c_viscous_Ns_m", where),
        eta_dir=eta_dir,
        eta_inv=eta_inv,
        inertia_through_eta=flag(spec, "inertia_through_eta", where, True),
        M_preload=nonneg(spec, "M_coulomb_Nm", where),
    )
    motion = motion_from_spec(spec, base_dir=base_dir, where=where, linear=True, index_default=True)
    # the web tension pulls against the feed whatever the direction: a constant C_p
    C_p = drive.end_load(motion.kin.theta_dot, motion.kin.t, motion.F_process) + T
    what = f"roll r = {r * 1e3:.4g} mm, J = {J:.4g} kg·m², web tension {T:g} N"
    source = f"{spec['type']}: {motion.source}; {what}, η = {eta_dir:g}/{eta_inv:g}"
    return chain_profile(
        drive.blocks(),
        motion,
        C_p,
        name=name,
        source=source,
        J_l=drive.J_l,
        M_shaft_friction=drive.M_preload,
        stage=fixed_stage(spec, where),
    )


@register("roll_feed")
def build_roll_feed(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """``type: roll_feed``: a feed roll pulling a web against its tension."""
    return _roll(spec, base_dir=base_dir, where=where, name=name, winder=False)


@register("winder")
def build_winder(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """``type: winder``: a roll winding a web at its current radius (constant over a cycle)."""
    return _roll(spec, base_dir=base_dir, where=where, name=name, winder=True)


__all__ = [
    "CARRIAGE_KEYS",
    "LinearDrive",
    "build_ball_screw",
    "build_belt",
    "build_conveyor",
    "build_rack_pinion",
    "build_roll_feed",
    "build_winder",
    "carriage",
]
