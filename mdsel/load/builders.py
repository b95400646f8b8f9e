"""Load specs (the ``load:`` mapping of a case file's axis) → :class:`Profile`.

:func:`profile_from_spec` dispatches on ``spec["type"]`` through the registry
:data:`mdsel.load.specs.BUILDERS`. A builder is ``f(spec, *, base_dir, where, name) ->
Profile`` and registers itself with ``@register("type_name")`` (:mod:`mdsel.load.specs`);
this module defines ``winch``, ``motion`` and ``csv`` and imports the modules that define
the others (``linkage``: ``mdsel.load.linkage``, ``robot_joint``: ``mdsel.load.robot``,
the named mechanisms: ``mdsel.load.mechanisms``, ``modes``: ``mdsel.load.modes``; their
keys are documented there), so that importing it registers every type. Every spec is
key-checked: an unknown key is a :class:`~mdsel.exceptions.CaseError` naming the closest
valid one.

``type: winch`` — the sonar winch of Sec. 4.1 (``mdsel/load/winch.py``). Every key is
optional; the defaults are Table 1 and the motion of Sec. 4.1::

    dt_s: 0.01              # sampling step, plus every breakpoint [s]
    drag: opposing          # opposing (½ρcA ṗ|ṗ|, physical) | as_printed (½ρṗ²cA, Eq. 30)
    J_winch_kgm2: 0.13      # winch inertia
    r_m: 0.15               # winch radius
    m_sonar_kg: 152.4
    m_wire_kg: 16.5         # wire between winch and sonar
    eta_winch: 0.95         # direct and inverse
    rho_water_kgm3: 1030
    rho_sonar_kgm3: 7850
    A_sonar_m2: 0.13        # frontal area (Table 1 prints m³)
    V_sonar_m3: 0.019
    c_sonar: 0.96           # drag shape coefficient
    g_m_s2: 9.81
    h_air_m: 20             # winch height above the sea
    depth_m: 224            # depth reached
    p_dot_1_m_s: 1.5        # speed in the air (both ways)
    p_dot_2d_m_s: 3.9       # speed under water, dropping
    p_dot_2l_m_s: 4.5       # speed under water, lifting
    p_ddot_0_m_s2: 1.0      # acceleration of every speed change

``type: motion`` — a cam cycle (``mdsel/load/motion.py``) through a mechanism::

    segments:               # required, in order; t_c = sum of the durations
      - {kind: rise, duration_s: 0.05, stroke_rad: 1.2, law: cycloidal}
      - {kind: dwell, duration_s: 0.02}
      - {kind: return, duration_s: 0.0633, stroke_deg: 68.75, law: modified_sine}
      - {kind: move, duration_s: 0.01, stroke_m: -0.002, law: const_accel,
         cruise_fraction: 0.4, index: true}
    dt_s: null              # sampling step [s]; default t_c/2000
    # mechanism, EITHER the one-block form (the motion law is the load shaft's) ...
    J_kgm2: 0.02            # inertia beyond the efficiency, reduced to the load shaft
    eta: 0.9                # efficiency both ways, or eta_dir / eta_inv (default 1)
    C_ext_Nm: 0.0           # constant external torque on that inertia
    # ... OR a chain of constant-parameter blocks (Eq. 3-4), block 1 at the reducer output
    chain:
      - {tau: 0.05, J_in_kgm2: 0.001, eta: 0.95}   # or eta_dir / eta_inv
      - {m_in_kg: 12.0, dV_in_N: 117.7}            # a carriage: its node is linear
    C_p: 0.0                # constant external load on the end-effector
    motion_at: end_effector # the segments move the end-effector (default) | load_shaft

  ``kind``: ``rise`` / ``return`` take a stroke magnitude > 0, ``move`` a signed nonzero
  stroke, ``dwell`` none. The stroke is given once, as ``stroke_rad``, ``stroke_deg`` or
  ``stroke_m`` (the coordinate the law moves). The strokes must add up to zero (one
  periodic cycle) except those of segments marked ``index: true`` (a move that advances
  for good, like an indexing table's). ``law``: cycloidal (default), modified_sine,
  poly345, harmonic, const_accel (``cruise_fraction`` ∈ [0, 1): share of the segment at
  constant speed, i.e. a trapezoidal speed law). The one-block form is
  L = (J θ̈ + C_ext)/η̂ with η̂ per Eq. 4. A chain block's inertia and potential force sit
  at its INPUT node (the side towards the motor), so their keys say which kind of node
  that is: ``J_in_kgm2`` [kg·m²] and ``dV_in_Nm`` [N·m] on a rotary node, ``m_in_kg``
  [kg] and ``dV_in_N`` [N] on a linear one; a carriage driven by block i is the input
  node of block i+1. ``tau`` = θ̇_{i+1}/θ̇_i (e.g. m/rad); ``C_p`` is in N·m or N after
  the last node. Peak speeds and accelerations far beyond machine practice are warned on
  stderr (``mdsel/load/guards.py``). The named mechanisms (``ball_screw``, ``belt``, …,
  ``mdsel/load/mechanisms/``, ``docs/loads.md``) build these chains for you.

``type: csv`` — a sampled profile (``mdsel/load/csvprofile.py``, columns there)::

    path: profiles/axis1.csv   # required, relative to the case file
    periodic: true             # require ω_l(t_c) = ω_l(0)
    periodic_tol: 1.0e-3       # relative to max|ω_l|
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from mdsel.exceptions import CaseError
from mdsel.keys import check_keys
from mdsel.load import chain as ch
from mdsel.load import guards, linkage, mechanisms, modes, robot
from mdsel.load import motion as mo
from mdsel.load.csvprofile import read_csv_profile
from mdsel.load.profile import Profile
from mdsel.load.specs import (
    BUILDERS,
    MAX_MAGNITUDE,
    SEGMENT_KEYS,
    SEGMENT_KINDS,
    _choice,
    _efficiencies,
    _number,
    _segment,
    build,
    register,
)
from mdsel.load.winch import DRAG_MODES, WinchParams, winch_profile

PLUGIN_MODULES = (linkage, robot, mechanisms, modes)
"""The modules beyond this one that register load types (linkage, robot_joint, the named
mechanisms, modes): plain imports above, so that every type is registered once this module
is imported; they import the registry (:mod:`mdsel.load.specs`), never this module."""


def load_types() -> list[str]:
    """Names of the load types available."""
    return sorted(BUILDERS)


def profile_from_spec(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """Build the :class:`Profile` of a load spec.

    Parameters
    ----------
    spec : the ``load:`` mapping, dispatched on ``spec["type"]``
    base_dir : directory that relative paths in the spec start from (the case file's)
    where : location for error messages, e.g. ``"cases/x.yaml: axes[0].load"``
    name : profile label (the axis name)
    """
    return build(spec, base_dir=base_dir, where=where, name=name)


# --- winch ---------------------------------------------------------------------------------

WINCH_KEYS = {  # spec key -> WinchParams field
    "J_winch_kgm2": "J_winch",
    "r_m": "r",
    "m_sonar_kg": "m_sonar",
    "m_wire_kg": "m_wire",
    "eta_winch": "eta_winch",
    "rho_water_kgm3": "rho_water",
    "rho_sonar_kgm3": "rho_sonar",
    "A_sonar_m2": "A_sonar",
    "V_sonar_m3": "V_sonar",
    "c_sonar": "c_sonar",
    "g_m_s2": "g",
    "h_air_m": "h_air",
    "depth_m": "depth",
    "p_dot_1_m_s": "p_dot_1",
    "p_dot_2d_m_s": "p_dot_2d",
    "p_dot_2l_m_s": "p_dot_2l",
    "p_ddot_0_m_s2": "p_ddot_0",
}


@register("winch")
def build_winch(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """``type: winch`` (keys: module docstring)."""
    del base_dir
    check_keys(spec, ("type", "dt_s", "drag", *WINCH_KEYS), where)
    defaults = WinchParams()
    values = {
        field: _number(
            spec,
            key,
            where,
            getattr(defaults, field),
            lo=0.0,
            hi=1.0 if key == "eta_winch" else None,
        )
        for key, field in WINCH_KEYS.items()
    }
    drag = _choice(spec, "drag", DRAG_MODES, where, "opposing")
    dt = _number(spec, "dt_s", where, 0.01, lo=0.0)
    try:
        return winch_profile(WinchParams(**values), drag=drag, dt_s=dt, name=name)
    except mo.SamplingError as exc:
        raise CaseError(f"dt_s: {exc}", where) from None


# --- motion --------------------------------------------------------------------------------

BLOCK_KEYS = (
    "tau",
    "J_in_kgm2",
    "m_in_kg",
    "dV_in_Nm",
    "dV_in_N",
    "eta",
    "eta_dir",
    "eta_inv",
)
ONE_BLOCK_KEYS = ("J_kgm2", "eta", "eta_dir", "eta_inv", "C_ext_Nm")
CHAIN_KEYS = ("chain", "C_p", "motion_at")
MOTION_AT = ("end_effector", "load_shaft")


def _block(spec: Mapping, where: str) -> ch.Block:
    for old, rot, lin in (("J", "J_in_kgm2", "m_in_kg"), ("dV", "dV_in_Nm", "dV_in_N")):
        if isinstance(spec, Mapping) and old in spec:
            raise CaseError(
                f"{old!r} is ambiguous: a block's {old} sits at its INPUT node (towards the "
                f"motor); write {rot}: {spec[old]!r} if that node turns, or {lin}: "
                f"{spec[old]!r} if it translates. A carriage moved by this block is the "
                f"input of the NEXT block, e.g. chain: [{{tau: 0.03, eta: 0.95}}, "
                f"{{m_in_kg: 12}}]",
                where,
            )
    check_keys(spec, BLOCK_KEYS, where)
    tau = _number(spec, "tau", where, 1.0)
    if tau == 0:
        raise CaseError("tau must be nonzero", where)
    for rot, lin in (("J_in_kgm2", "m_in_kg"), ("dV_in_Nm", "dV_in_N")):
        if rot in spec and lin in spec:
            raise CaseError(f"give {rot} (rotary input node) or {lin} (linear), not both", where)
    J_key = "m_in_kg" if "m_in_kg" in spec else "J_in_kgm2"
    dV_key = "dV_in_N" if "dV_in_N" in spec else "dV_in_Nm"
    eta_dir, eta_inv = _efficiencies(spec, where)
    return ch.Block(
        tau=tau,
        J=_number(spec, J_key, where, 0.0, lo=0.0, strict=False),
        dV=_number(spec, dV_key, where, 0.0),
        eta_dir=eta_dir,
        eta_inv=eta_inv,
    )


def _cycle(segs, where: str) -> list[mo.Segment]:
    """The segments of a ``motion`` spec, closed into one periodic cycle unless indexed."""
    if not isinstance(segs, list | tuple) or not segs:
        raise CaseError("segments must be a non-empty list", where)
    segments, index = [], []
    for i, s in enumerate(segs):
        w = f"{where}.segments[{i}]"
        flag = s.get("index", False) if isinstance(s, Mapping) else False
        if not isinstance(flag, bool):
            raise CaseError(f"index must be true or false, got {flag!r}", w)
        index.append(flag)
        rest = {k: v for k, v in s.items() if k != "index"} if isinstance(s, Mapping) else s
        segments.append(_segment(rest, w))
    strokes = [s.stroke for s in segments]
    linear = all("stroke_m" in s for s in segs if isinstance(s, Mapping) and s["kind"] != "dwell")
    guards.check_closure(strokes, index, where, "m" if linear else "rad")
    return segments


@register("motion")
def build_motion(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """``type: motion`` (keys: module docstring)."""
    del base_dir
    check_keys(
        spec,
        ("type", "segments", "dt_s", *ONE_BLOCK_KEYS, *CHAIN_KEYS),
        where,
        required=("segments",),
    )
    segments = _cycle(spec["segments"], where)
    t_c = sum(s.duration for s in segments)
    dt = None if spec.get("dt_s") is None else _number(spec, "dt_s", where, lo=0.0)
    try:  # a dt_s longer than the shortest move, or too many samples: SamplingError
        kin = mo.cam_cycle(segments, dt)
    except mo.SamplingError as exc:
        raise CaseError(f"dt_s: {exc}", where) from None
    if "chain" in spec:
        one_block = [k for k in ONE_BLOCK_KEYS if k in spec]
        if one_block:
            raise CaseError(
                f"{one_block[0]!r} belongs to the one-block form, not with 'chain'", where
            )
        chain = spec["chain"]
        if not isinstance(chain, list | tuple) or not chain:
            raise CaseError("chain must be a non-empty list of blocks", where)
        blocks = [_block(b, f"{where}.chain[{i}]") for i, b in enumerate(chain)]
        C_p = _number(spec, "C_p", where, 0.0)
        at = _choice(spec, "motion_at", MOTION_AT, where, "end_effector")
        if at == "end_effector":
            states = ch.inverse_kinematics(blocks, kin.theta, kin.theta_dot, kin.theta_ddot)
        else:
            states = ch.forward_kinematics(blocks, kin.theta, kin.theta_dot, kin.theta_ddot, kin.t)
        mech = (
            f"chain of {len(blocks)} block(s), C_p = {C_p:g}, motion at the {at.replace('_', ' ')}"
        )
    else:
        extra = [k for k in CHAIN_KEYS if k in spec]
        at = "load_shaft"
        if extra:
            raise CaseError(f"{extra[0]!r} needs a 'chain'", where)
        if "J_kgm2" not in spec and "C_ext_Nm" not in spec:
            raise CaseError("the mechanism needs J_kgm2 and/or C_ext_Nm, or a chain", where)
        J = _number(spec, "J_kgm2", where, 0.0, lo=0.0, strict=False)
        eta_dir, eta_inv = _efficiencies(spec, where)
        C_p = _number(spec, "C_ext_Nm", where, 0.0)
        # efficiency block (τ = 1) driving the inertia J: L = (J θ̈ + C_ext)/η̂ (Eq. 3-4)
        blocks = [ch.Block(eta_dir=eta_dir, eta_inv=eta_inv), ch.Block(J=J)]
        states = ch.forward_kinematics(blocks, kin.theta, kin.theta_dot, kin.theta_ddot)
        mech = f"J = {J:.4g} kg·m², η = {eta_dir:g}/{eta_inv:g}, C_ext = {C_p:g} N·m"
    L = ch.load_torque(blocks, states, C_p)
    moved = states[-1] if "chain" in spec and at == "end_effector" else states[0]
    linear = all("stroke_m" in s for s in spec["segments"] if s["kind"] != "dwell")
    what = "end-effector" if moved is states[-1] else "load"
    if not guards.warn_kinematics(
        moved.theta_dot, moved.theta_ddot, where, linear=linear, what=what
    ):
        guards.warn_kinematics(states[0].theta_dot, states[0].theta_ddot, where, linear=False)
    t, omega_l, omega_l_dot, L = mo.merge_breakpoints(
        kin.t, states[0].theta_dot, states[0].theta_ddot, L
    )
    laws = ", ".join(
        "dwell" if s.stroke == 0 else f"{'+' if s.stroke > 0 else '-'}{abs(s.stroke):.4g} {s.law}"
        for s in segments
    )
    source = f"motion: t_c = {t_c:.6g} s [{laws}]; {mech}"
    return Profile(
        t=t,
        omega_l=omega_l,
        omega_l_dot=omega_l_dot,
        L=np.asarray(L),
        name=name,
        source=source,
        J_l=_reduced_inertia(blocks),
    )


def _reduced_inertia(blocks) -> float:
    """Σ J_i (Π_{k<i} τ_k)² of constant blocks: their inertia reduced to node 1 (the load
    shaft), without the efficiencies (for the inertia ratio) [kg·m²]."""
    J, ratio = 0.0, 1.0
    for b in blocks:
        if callable(b.J) or callable(b.tau):
            raise ValueError("the reduced inertia needs constant blocks")
        J += b.J * ratio**2
        ratio *= b.tau
    return J


# --- csv -----------------------------------------------------------------------------------


@register("csv")
def build_csv(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """``type: csv`` (keys: module docstring); file errors are ProfileErrors naming the file."""
    check_keys(spec, ("type", "path", "periodic", "periodic_tol"), where, required=("path",))
    path = spec["path"]
    if not isinstance(path, str | Path) or not str(path):
        raise CaseError(f"path must be a file path, got {path!r}", where)
    periodic = spec.get("periodic", True)
    if not isinstance(periodic, bool):
        raise CaseError(f"periodic must be true or false, got {periodic!r}", where)
    tol = _number(spec, "periodic_tol", where, 1e-3, lo=0.0, strict=False)
    profile = read_csv_profile(
        Path(base_dir) / path, periodic=periodic, periodic_tol=tol, name=name
    )
    guards.warn_kinematics(profile.omega_l, profile.omega_l_dot, where, linear=False)
    return profile


__all__ = [
    "BUILDERS",
    "MAX_MAGNITUDE",
    "PLUGIN_MODULES",
    "SEGMENT_KEYS",
    "SEGMENT_KINDS",
    "load_types",
    "profile_from_spec",
    "register",
]
