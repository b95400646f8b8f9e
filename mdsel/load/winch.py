"""The sonar winch of Sec. 4.1 (Fig. 6-7, Eq. 29-31, Table 1), in SI.

A winch of radius r on a helicopter drops a sonar from ``h_air`` above the sea to
``depth`` below it and lifts it back. p is the sonar's height above the sea surface,
measured upward (p = h_air at the start, p = −depth at the bottom); the sonar is treated
as a point, so buoyancy and drag act only while p < 0, and the winch shaft turns at
ω_l = ṗ/r (positive when lifting).

**Motion** (:func:`winch_motion`): speed limits ṗ_1 = 1.5 m/s in the air, ṗ_2d = 3.9 m/s
under water on the way down, ṗ_2l = 4.5 m/s on the way up, every speed change at
p̈_0 = 1 m/s², no dwell. Reading of Sec. 4.1: each speed is a limit of its medium, so
the speed changes at the surface happen *under water* — on the drop the sonar crosses
the surface at 1.5 m/s and then accelerates to 3.9 m/s; on the lift it decelerates from
4.5 to 1.5 m/s so as to reach the surface at 1.5 m/s — i.e. the time-optimal motion
under both limits (:func:`mdsel.load.motion.zone_move`). Drop: 1.5 s + 12.583 s in the
air, 2.4 s + 53.824 s + 3.9 s under water (74.208 s); lift: 4.5 s + 45.528 s + 3 s under
water, 12.583 s + 1.5 s in the air (67.111 s); t_c = 141.319 s, as the paper's 141.32 s.
Placing either change in the air instead gives 137.32, 138.66 or 134.66 s.

**Forces**:

    W + D − T + (m_sonar + m_wire) p̈ = 0                                    (Eq. 29)
    W = g [V_a ρ_sonar + V_w (ρ_sonar − ρ_water)],  D = ½ ρ_water ṗ² c A     (Eq. 30)
    L = T r / η̂_winch + J_winch p̈ / r,   η̂_winch per Eq. 4                  (Eq. 31)

Eq. 30 prints the drag without a sign (always adding to the tension). With p upward,
the drag opposes the motion, D = ½ ρ_water c A ṗ|ṗ|: ``drag="opposing"`` (default);
``drag="as_printed"`` keeps ½ ρ_water ṗ² c A. W uses V_sonar ρ_sonar = 149.15 kg, not
m_sonar = 152.4 kg, and no wire weight, exactly as Eq. 30 prints it. Eq. 31 is the chain
of Eq. 3 with one block (τ = r, J = J_winch, η = η_winch both ways) and C_p = T; since
T > 0, η̂ = η_winch while lifting and 1/η_winch while dropping. L is the torque at the
winch shaft, i.e. at the reducer output.
"""

from __future__ import annotations

import itertools
from dataclasses import asdict, dataclass, replace

import numpy as np

from mdsel.exceptions import ProfileError
from mdsel.load.chain import Block, inverse_kinematics, load_torque
from mdsel.load.motion import (
    Kinematics,
    PiecewiseMotion,
    SamplingError,
    merge_breakpoints,
    zone_move,
)
from mdsel.load.profile import Profile

AIR, WATER = 0, 1
"""Zone labels of the winch motion's intervals."""

DRAG_MODES = ("opposing", "as_printed")


@dataclass(frozen=True)
class WinchParams:
    """Sonar winch parameters: Table 1 and the motion of Sec. 4.1 (SI).

    Parameters
    ----------
    J_winch : winch inertia [kg·m²]
    r : winch radius [m]
    m_sonar : sonar mass [kg]
    m_wire : mass of the wire between winch and sonar [kg]
    eta_winch : winch efficiency, direct and inverse [-]
    rho_water : water density [kg/m³]
    rho_sonar : sonar density [kg/m³]
    A_sonar : sonar area normal to the motion [m²] (Table 1 prints m³: it is an area)
    V_sonar : sonar volume [m³]
    c_sonar : drag shape coefficient [-]
    g : gravity [m/s²]
    h_air : height of the winch above the sea [m]
    depth : depth reached under water [m]
    p_dot_1 : speed in the air, both ways [m/s]
    p_dot_2d : speed under water, dropping [m/s]
    p_dot_2l : speed under water, lifting [m/s]
    p_ddot_0 : acceleration of every speed change [m/s²]
    """

    J_winch: float = 0.13
    r: float = 0.15
    m_sonar: float = 152.4
    m_wire: float = 16.5
    eta_winch: float = 0.95
    rho_water: float = 1030.0
    rho_sonar: float = 7850.0
    A_sonar: float = 0.13  # m²: Table 1 prints "m³", but it is the frontal area
    V_sonar: float = 0.019
    c_sonar: float = 0.96
    g: float = 9.81
    h_air: float = 20.0
    depth: float = 224.0
    p_dot_1: float = 1.5
    p_dot_2d: float = 3.9
    p_dot_2l: float = 4.5
    p_ddot_0: float = 1.0

    def __post_init__(self):
        for key, value in asdict(self).items():
            if not (np.isfinite(value) and value > 0):
                raise ValueError(f"winch parameter {key} must be > 0, got {value!r}")
        if self.eta_winch > 1:
            raise ValueError(f"eta_winch must be <= 1, got {self.eta_winch!r}")

    def with_(self, **changes) -> WinchParams:
        """A copy with some parameters changed."""
        return replace(self, **changes)


def winch_motion(params: WinchParams = WinchParams()) -> PiecewiseMotion:
    """Exact breakpoints of the drop-and-lift cycle of p(t) [m] (intervals tagged AIR/WATER)."""
    P = params
    drop = zone_move(
        [P.h_air, P.depth],
        [P.p_dot_1, P.p_dot_2d],
        P.p_ddot_0,
        direction=-1,
        p0=P.h_air,
        zones=[AIR, WATER],
    )
    lift = zone_move(
        [P.depth, P.h_air],
        [P.p_dot_2l, P.p_dot_1],
        P.p_ddot_0,
        direction=1,
        p0=drop.p[-1],
        zones=[WATER, AIR],
    )
    return drop.then(lift)


def winch_forces(p_dot, p_ddot, under_water, params: WinchParams = WinchParams(), drag="opposing"):
    """Weight W, drag D and cable tension T [N] (Eq. 29-30).

    Parameters
    ----------
    p_dot : sonar speed, upward positive [m/s]
    p_ddot : sonar acceleration [m/s²]
    under_water : bool array, sonar below the surface
    drag : "opposing" (½ρ c A ṗ|ṗ|) or "as_printed" (½ρ ṗ² c A, Eq. 30 as printed)
    """
    P = params
    if drag not in DRAG_MODES:
        raise ValueError(f"drag must be one of {DRAG_MODES}, got {drag!r}")
    p_dot, p_ddot = np.asarray(p_dot, dtype=float), np.asarray(p_ddot, dtype=float)
    V_w = np.where(under_water, P.V_sonar, 0.0)
    V_a = P.V_sonar - V_w
    W = P.g * (V_a * P.rho_sonar + V_w * (P.rho_sonar - P.rho_water))  # Eq. 30
    # Eq. 30 prints D = ½ρ ṗ² c A, with no sign; the physical drag opposes the motion
    speed_term = p_dot * np.abs(p_dot) if drag == "opposing" else p_dot**2
    D = np.where(under_water, 0.5 * P.rho_water * P.c_sonar * P.A_sonar * speed_term, 0.0)  # Eq. 30
    T = W + D + (P.m_sonar + P.m_wire) * p_ddot  # Eq. 29
    return W, D, T


def winch_block(params: WinchParams = WinchParams()) -> Block:
    """The winch as one chain block: τ = r [m/rad], J = J_winch, η = η_winch both ways."""
    P = params
    return Block(tau=P.r, J=P.J_winch, eta_dir=P.eta_winch, eta_inv=P.eta_winch)


def winch_load(kin: Kinematics, zone, params: WinchParams = WinchParams(), drag="opposing"):
    """Load torque L [N·m] at the winch shaft and tension T [N] on sampled p(t) (Eq. 31)."""
    _, _, T = winch_forces(kin.theta_dot, kin.theta_ddot, zone == WATER, params, drag)
    block = winch_block(params)
    states = inverse_kinematics([block], kin.theta, kin.theta_dot, kin.theta_ddot)
    L = load_torque([block], states, C_p=T)  # Eq. 31 = Eq. 3 with τ = r, C_2 = T, Eq. 4
    return L, T


def check_crossings(motion: PiecewiseMotion, dt_s: float) -> None:
    """Refuse a step ``dt_s`` [s] longer than the shortest crossing of a medium (the drop
    through the air, the time under water, the lift through the air): it would not resolve
    it. (Every interval of the motion gets :data:`~mdsel.load.motion.MIN_INTERVALS`
    samples anyway; a step that long is a unit mistake.)"""
    zone = motion.zone
    assert zone is not None  # __post_init__ sets zone on every PiecewiseMotion
    new_run = np.flatnonzero(np.diff(zone) != 0) + 1
    edges = np.concatenate([[0], new_run, [zone.size]])
    spans = [float(motion.t[j] - motion.t[i]) for i, j in itertools.pairwise(edges)]
    where = ("in the air", "under water")
    k = int(np.argmin(spans))
    if dt_s > spans[k]:
        raise SamplingError(
            f"a step of {dt_s:g} s is longer than the shortest crossing of a medium "
            f"({spans[k]:.4g} s {where[zone[edges[k]]]}), which it would not resolve; "
            f"use a step of at most {spans[k]:.4g} s"
        )


def winch_profile(
    params: WinchParams = WinchParams(),
    *,
    drag: str = "opposing",
    dt_s: float = 0.01,
    name: str = "winch",
) -> Profile:
    """The winch load :class:`Profile` at the winch shaft (reducer output).

    Parameters
    ----------
    params : mechanism and motion parameters (Table 1 defaults)
    drag : "opposing" (default, physical) or "as_printed" (Eq. 30 as printed)
    dt_s : sampling step, at most the shortest crossing of a medium (else
        :class:`~mdsel.load.motion.SamplingError`); every breakpoint is a sample too [s]
    name : profile label
    """
    motion = winch_motion(params)
    check_crossings(motion, dt_s)
    kin = motion.sample(dt_s)
    assert motion.zone is not None  # __post_init__ sets zone on every PiecewiseMotion
    L, T = winch_load(kin, motion.zone[kin.segment], params, drag)
    if np.any(T < 0):
        i = int(np.flatnonzero(T < 0)[0])
        raise ProfileError(
            f"the cable goes slack (T = {T[i]:.4g} N at t = {kin.t[i]:.4g} s); "
            "Eq. 29 assumes T > 0",
            f"winch {name!r}",
        )
    r = params.r
    t, omega_l, omega_l_dot, L = merge_breakpoints(
        kin.t, kin.theta_dot / r, kin.theta_ddot / r, L
    )  # ω_l = ṗ/r
    source = (
        f"winch (Sec. 4.1, Eq. 29-31): {params.h_air:g} m air + {params.depth:g} m water, "
        f"{params.p_dot_1:g}/{params.p_dot_2d:g}/{params.p_dot_2l:g} m/s at "
        f"{params.p_ddot_0:g} m/s², drag {drag}, dt {dt_s:g} s"
    )
    J_l = params.J_winch + (params.m_sonar + params.m_wire) * r**2  # at the winch shaft
    return Profile(
        t=t, omega_l=omega_l, omega_l_dot=omega_l_dot, L=L, name=name, source=source, J_l=J_l
    )


def lifting_energy(profile: Profile) -> float:
    """∫ max(L ω_l, 0) dt [J]: the load energy with nothing given back (the lifting phases)."""
    return float(profile.integral(np.maximum(profile.load_power, 0.0)))


__all__ = [
    "AIR",
    "DRAG_MODES",
    "WATER",
    "WinchParams",
    "check_crossings",
    "lifting_energy",
    "winch_block",
    "winch_forces",
    "winch_load",
    "winch_motion",
    "winch_profile",
]
