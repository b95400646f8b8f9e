"""The ``robot_joint`` load type: one joint of a small robot arm doing pick-and-place.

The reducer output drives the joint directly (joint angle θ = load-shaft angle). The
joint carries a link, a gripper (tool) at radius r_t and, on the segments that hold it, a
payload at radius r_p; θ is measured from the horizontal, so gravity loads the joint with
m g r cos θ (set ``g_m_s2: 0`` for a SCARA joint, whose axis is vertical). The other
joints are held still, so the inertia about the joint does not depend on θ. The load
torque at the reducer output (Eq. 3 for one rigid body with potential V = G sin θ):

    L = J θ̈ + G cos θ + b θ̇ + c sgn θ̇
    J = J_hub + J_link + m_t r_t² + [m_p r_p² + J_p]          (payload held)
    G = g (m_link r_link + m_t r_t + [m_p r_p])

The motion is a cam cycle of point-to-point moves and dwells (the segment keys of
``type: motion``, ``mdsel/load/builders.py``), each with a ``payload`` flag; the strokes
must add up to zero (the joint ends where it starts: one periodic cycle). Where the flag
changes between segments, the profile keeps both one-sided values of the boundary
(``mdsel.load.motion.merge_breakpoints``). ``samples`` is a minimum: every move gets at
least ``MIN_INTERVALS`` (32) intervals, however short; at most 1,000,000.

Spec keys (YAML mapping under ``load:``)::

    type: robot_joint
    theta0_deg: -20           # start (and end) angle from the horizontal [deg]
    segments:                 # required: moves and dwells, in order (t_c = sum)
      - {kind: dwell, duration_s: 0.3, payload: false}
      - {kind: rise, duration_s: 0.6, stroke_deg: 80, law: poly345, payload: true}
      - {kind: return, duration_s: 0.9, stroke_deg: 80, law: const_accel,
         cruise_fraction: 0.3}
    samples: 12000            # samples per cycle (at least this many; >= 1000)
    g_m_s2: 9.81              # gravity; 0 for a joint with a vertical axis
    link_mass_kg: 0.8         # link (arm) mass
    link_com_m: 0.15          # distance joint axis - link centre of mass
    link_J_kgm2: null         # link inertia about the joint axis; default: a uniform
                              #   rod of length 2·link_com_m, m (2 l)²/3
    hub_J_kgm2: 0.0           # inertia turning with the joint at its axis (hub, bearings)
    tool_mass_kg: 0.0         # gripper, at tool_r_m, always carried
    tool_r_m: 0.3
    payload_mass_kg: 0.0      # carried on the segments with payload: true
    payload_r_m: null         # default tool_r_m
    payload_J_kgm2: 0.0       # payload inertia about its own centre of mass
    viscous_Nms_rad: 0.0      # viscous friction at the joint, b
    coulomb_Nm: 0.0           # Coulomb friction at the joint, c (0 at rest)
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from mdsel.exceptions import CaseError
from mdsel.keys import check_keys
from mdsel.load import motion as mo
from mdsel.load.friction import motion_sign
from mdsel.load.profile import MAX_SAMPLES, Profile
from mdsel.load.specs import _number, _segment, register

SPEC_KEYS = (
    "type",
    "theta0_deg",
    "segments",
    "samples",
    "g_m_s2",
    "link_mass_kg",
    "link_com_m",
    "link_J_kgm2",
    "hub_J_kgm2",
    "tool_mass_kg",
    "tool_r_m",
    "payload_mass_kg",
    "payload_r_m",
    "payload_J_kgm2",
    "viscous_Nms_rad",
    "coulomb_Nm",
)
MIN_SAMPLES = 1000
DEFAULT_SAMPLES = 12000


def joint_torque(theta, theta_dot, theta_ddot, held, p: dict, sgn=None) -> np.ndarray:
    """Load torque L [N·m] at the joint: θ [rad], θ̇ [rad/s], θ̈ [rad/s²], ``held`` (bool,
    payload carried), ``p`` the parameters (SI, keys of :func:`joint_params`); ``sgn``
    the sign of motion for Coulomb friction (default sgn θ̇; two-sided samples:
    :func:`mdsel.load.friction.motion_sign`)."""
    sgn = np.sign(theta_dot) if sgn is None else sgn
    held = np.asarray(held, dtype=float)
    J = p["J_empty"] + held * p["J_payload"]
    G = p["G_empty"] + held * p["G_payload"]
    return (
        J * theta_ddot  # inertia (constant per segment: no ½ J' θ̇² term)
        + G * np.cos(theta)  # gravity, dV/dθ with V = G sin θ
        + p["b"] * theta_dot
        + p["c"] * sgn
    )


def joint_params(spec: Mapping, where: str) -> dict:
    """Masses, radii and friction of a ``robot_joint`` spec → J, G, b, c (SI)."""

    def nonneg(key, default=0.0):
        return _number(spec, key, where, default, lo=0.0, strict=False)

    g = nonneg("g_m_s2", 9.81)
    m_l = nonneg("link_mass_kg", 0.0)
    r_l = nonneg("link_com_m", 0.0)
    J_l = spec.get("link_J_kgm2")
    J_l = m_l * (2.0 * r_l) ** 2 / 3.0 if J_l is None else nonneg("link_J_kgm2")
    m_t, r_t = nonneg("tool_mass_kg"), nonneg("tool_r_m", 0.3)
    m_p = nonneg("payload_mass_kg")
    r_p = r_t if spec.get("payload_r_m") is None else nonneg("payload_r_m")
    J_empty = nonneg("hub_J_kgm2") + J_l + m_t * r_t**2
    if not J_empty > 0:
        raise CaseError("the joint has no inertia: give link_*, tool_* or hub_J_kgm2", where)
    return {
        "J_empty": J_empty,
        "J_payload": m_p * r_p**2 + nonneg("payload_J_kgm2"),
        "G_empty": g * (m_l * r_l + m_t * r_t),
        "G_payload": g * m_p * r_p,
        "b": nonneg("viscous_Nms_rad"),
        "c": nonneg("coulomb_Nm"),
    }


@register("robot_joint")
def build_robot_joint(
    spec: Mapping, *, base_dir: Path | str | None = None, where: str = "load", name: str = ""
) -> Profile:
    """Build the :class:`Profile` of a ``robot_joint`` load spec (keys: module docstring)."""
    del base_dir  # no files to read
    check_keys(spec, SPEC_KEYS, where, required=("segments",))
    if spec.get("type", "robot_joint") != "robot_joint":
        raise CaseError(f"type must be 'robot_joint', got {spec['type']!r}", where)
    segs = spec["segments"]
    if not isinstance(segs, list | tuple) or not segs:
        raise CaseError("segments must be a non-empty list", where)
    segments, held = [], []
    for i, s in enumerate(segs):
        w = f"{where}.segments[{i}]"
        if not isinstance(s, Mapping):
            raise CaseError(f"a segment must be a mapping, got {type(s).__name__}", w)
        flag = s.get("payload", False)
        if not isinstance(flag, bool):
            raise CaseError(f"payload must be true or false, got {flag!r}", w)
        segments.append(_segment({k: v for k, v in s.items() if k != "payload"}, w))
        held.append(flag)
    net = sum(s.stroke for s in segments)
    if abs(net) > 1e-9 * max(1.0, sum(abs(s.stroke) for s in segments)):
        raise CaseError(
            f"the segments must bring the joint back to its start (one periodic cycle): "
            f"their strokes add up to {math.degrees(net):.6g} deg",
            where,
        )
    if all(s.stroke == 0 for s in segments):
        raise CaseError("the cycle has no move (only dwells)", where)
    samples = spec.get("samples", DEFAULT_SAMPLES)
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < MIN_SAMPLES:
        raise CaseError(f"samples must be an integer >= {MIN_SAMPLES}, got {samples!r}", where)
    if samples > MAX_SAMPLES:
        raise CaseError(f"samples = {samples:,} is beyond {MAX_SAMPLES:,}, the limit", where)
    theta0 = math.radians(_number(spec, "theta0_deg", where, 0.0))
    p = joint_params(spec, where)
    t_c = sum(s.duration for s in segments)
    # cam_cycle samples each segment with a step <= dt and both ends: >= `samples` per
    # cycle, and >= MIN_INTERVALS per move however short (the step may not exceed it)
    shortest = min(s.duration for s in segments if s.stroke != 0)
    try:
        kin = mo.cam_cycle(segments, min(t_c / samples, shortest), theta0)
    except mo.SamplingError as exc:  # too many segments for the sample limit
        raise CaseError(f"samples: {exc}", where) from None
    held_k = np.asarray(held)[kin.segment]
    sgn = motion_sign(kin.theta_dot, kin.t)  # friction up to the instant a move stops
    L = joint_torque(kin.theta, kin.theta_dot, kin.theta_ddot, held_k, p, sgn)
    t, omega, alpha, L = mo.merge_breakpoints(kin.t, kin.theta_dot, kin.theta_ddot, L)
    moves = sum(s.stroke != 0 for s in segments)
    source = (
        f"robot_joint: {moves} moves, {len(segments) - moves} dwells, t_c = {t_c:.6g} s, "
        f"theta0 = {math.degrees(theta0):.4g} deg; J = {p['J_empty']:.4g} "
        f"(+{p['J_payload']:.4g} with payload) kg·m², gravity {p['G_empty']:.4g} "
        f"(+{p['G_payload']:.4g}) N·m, b = {p['b']:g} N·m·s/rad, c = {p['c']:g} N·m"
    )
    J_l = p["J_empty"] + p["J_payload"]  # the inertia ratio's worst case: payload held
    return Profile(t=t, omega_l=omega, omega_l_dot=alpha, L=L, name=name, source=source, J_l=J_l)


__all__ = ["SPEC_KEYS", "build_robot_joint", "joint_params", "joint_torque"]
