"""What every named mechanism shares: its motion, process forces, friction, the chain.

**Motion.** The end-effector (carriage, web, table) follows either ``segments`` (the
segment keys of ``type: motion``, ``mdsel/load/builders.py``), each optionally with

* ``F_process_N`` (linear mechanisms) or ``M_process_Nm`` (rotary ones): a process force
  on the end-effector during that segment, positive against the +p direction (a press
  force resisting a downward stroke written as +p), default 0;
* ``index``: the move advances for good (indexing table, feed); without it the strokes
  must add up to zero (one periodic cycle, :func:`mdsel.load.guards.check_closure`);

or ``profile_csv``: a file of positions over time, columns ``t_s`` and ``p_m`` (linear)
or ``theta_rad`` / ``theta_deg`` (rotary), optionally ``F_process_N`` / ``M_process_Nm``;
speed and acceleration are differentiated (``np.gradient``, second order), so the file
must be sampled finely and smoothly; ``index: true`` on the load lets the position not
come back. ``dt_s`` sets the sampling step of ``segments`` (default t_c/2000).

**Fixed stage.** ``stage: {ratio, J_in_kgm2, J_out_kgm2, eta | eta_dir/eta_inv}`` puts a
gear pair or belt stage of constant ratio between the load shaft (the reducer output) and
the mechanism: ``ratio`` i = load-shaft speed / mechanism input speed, ``J_in_kgm2`` the
part on the load shaft (pinion, driving pulley), ``J_out_kgm2`` the part on the
mechanism's shaft (gear, driven pulley), η the stage's efficiency (Eq. 4). Two blocks of
Eq. 3 in front of the mechanism's: τ = 1/i with J_in, then τ = 1 with J_out, so
L = J_in θ̈_l + (J_out θ̈_l/i + L_mech)/(i η̂) and J_l = J_in + (J_out + J_mech)/i².

**Friction** on the end-effector is Coulomb, ``F_c sgn(ṗ)`` (zero at rest), plus viscous
``c ṗ``; it enters Eq. 3 as part of the end-effector load C_p, like the process force.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from mdsel.exceptions import CaseError, ProfileError
from mdsel.keys import check_keys
from mdsel.load import chain as ch
from mdsel.load import guards
from mdsel.load import motion as mo
from mdsel.load.csvprofile import _rows, _text, _value
from mdsel.load.friction import friction, motion_sign
from mdsel.load.profile import Profile
from mdsel.load.specs import _efficiencies, _number, _segment

MOTION_KEYS = ("segments", "profile_csv", "dt_s", "index")
STAGE_KEY = "stage"
STAGE_KEYS = ("ratio", "J_in_kgm2", "J_out_kgm2", "eta", "eta_dir", "eta_inv")
LINEAR_FORCE, ROTARY_FORCE = "F_process_N", "M_process_Nm"


@dataclass(frozen=True)
class Motion:
    """End-effector motion over one cycle (two-sided :class:`~mdsel.load.motion.Kinematics`)
    and the process load on it, one value per sample [N or N·m]; ``source`` describes it."""

    kin: mo.Kinematics
    F_process: np.ndarray
    source: str


def nonneg(spec: Mapping, key: str, where: str, default: float = 0.0) -> float:
    """``spec[key]`` (default ``default``) as a finite float ≥ 0."""
    return _number(spec, key, where, default, lo=0.0, strict=False)


def positive(spec: Mapping, key: str, where: str, default: float | None = None) -> float:
    """``spec[key]`` as a finite float > 0 (required if ``default`` is None)."""
    return _number(spec, key, where, default, lo=0.0)


def flag(spec: Mapping, key: str, where: str, default: bool) -> bool:
    x = spec.get(key, default)
    if not isinstance(x, bool):
        raise CaseError(f"{key} must be true or false, got {x!r}", where)
    return x


def motion_from_spec(
    spec: Mapping, *, base_dir: Path, where: str, linear: bool, index_default: bool
) -> Motion:
    """The :class:`Motion` of a mechanism spec: ``segments`` or ``profile_csv``.

    ``linear``: the end-effector translates (strokes in m) or rotates (rad/deg);
    ``index_default``: the value of a segment's ``index`` flag when it gives none.
    """
    has = [k for k in ("segments", "profile_csv") if k in spec]
    if len(has) != 1:
        raise CaseError("give the motion once: segments or profile_csv", where)
    if has[0] == "segments":
        if "index" in spec:
            raise CaseError("with segments, 'index' is a key of each segment", where)
        motion = _from_segments(spec, where, linear, index_default)
    else:
        if "dt_s" in spec:
            raise CaseError("dt_s applies to segments; a profile_csv keeps its own samples", where)
        path = spec["profile_csv"]
        if not isinstance(path, str) or not path:
            raise CaseError(f"profile_csv must be a file path, got {path!r}", where)
        index = flag(spec, "index", where, index_default)
        motion = _from_csv(Path(base_dir) / path, linear, index)
    what = "carriage" if linear else "table"
    guards.warn_kinematics(
        motion.kin.theta_dot, motion.kin.theta_ddot, where, linear=linear, what=what
    )
    return motion


def _from_segments(spec: Mapping, where: str, linear: bool, index_default: bool) -> Motion:
    segs = spec["segments"]
    if not isinstance(segs, list | tuple) or not segs:
        raise CaseError("segments must be a non-empty list", where)
    force_key = LINEAR_FORCE if linear else ROTARY_FORCE
    wrong = ("stroke_rad", "stroke_deg") if linear else ("stroke_m",)
    segments, forces, index = [], [], []
    for i, s in enumerate(segs):
        w = f"{where}.segments[{i}]"
        if not isinstance(s, Mapping):
            raise CaseError(f"a segment must be a mapping, got {type(s).__name__}", w)
        bad = [k for k in wrong if k in s]
        if bad:
            right = "stroke_m" if linear else "stroke_deg or stroke_rad"
            raise CaseError(f"{bad[0]!r}: this mechanism's strokes are {right}", w)
        forces.append(_number(s, force_key, w, 0.0))
        index.append(flag(s, "index", w, index_default))
        segments.append(_segment({k: v for k, v in s.items() if k not in (force_key, "index")}, w))
    guards.check_closure([s.stroke for s in segments], index, where, "m" if linear else "rad")
    if all(s.stroke == 0 for s in segments):
        raise CaseError("the cycle has no move (only dwells)", where)
    dt = None if spec.get("dt_s") is None else _number(spec, "dt_s", where, lo=0.0)
    try:
        kin = mo.cam_cycle(segments, dt)
    except mo.SamplingError as exc:  # a dt_s longer than the shortest move, or too fine
        raise CaseError(f"dt_s: {exc}", where) from None
    t_c = float(kin.breaks[-1])
    moves = sum(s.stroke != 0 for s in segments)
    source = f"{moves} moves, {len(segments) - moves} dwells, t_c = {t_c:.6g} s"
    return Motion(kin, np.asarray(forces)[kin.segment], source)


def _from_csv(path: Path, linear: bool, index: bool) -> Motion:
    """Positions over time from a CSV file (columns: module docstring)."""
    where = str(path)
    pos_cols = ("p_m",) if linear else ("theta_rad", "theta_deg")
    force_col = LINEAR_FORCE if linear else ROTARY_FORCE
    allowed = ("t_s", *pos_cols, force_col)
    rows = list(_rows(_text(path)))
    if len(rows) < 4:
        raise ProfileError("needs a header and at least three data rows", where)
    (n0, header), data = rows[0], rows[1:]
    for c in header:
        if c not in allowed:
            raise ProfileError(
                f"line {n0}: unknown column {c!r}; valid: {', '.join(allowed)}", where
            )
    pos = [c for c in pos_cols if c in header]
    if "t_s" not in header or len(pos) != 1 or len(set(header)) != len(header):
        raise ProfileError(
            f"line {n0}: the header needs t_s and one position column ({' or '.join(pos_cols)})",
            where,
        )
    values = []
    for n, cells in data:
        if len(cells) != len(header):
            raise ProfileError(f"line {n}: {len(cells)} cells, the header has {len(header)}", where)
        values.append([_value(c, n, col, where) for c, col in zip(cells, header, strict=True)])
    cols = dict(zip(header, np.array(values).T, strict=True))
    t = cols["t_s"] - cols["t_s"][0]
    if np.any(np.diff(t) <= 0):
        i = int(np.flatnonzero(np.diff(t) <= 0)[0]) + 1
        raise ProfileError(f"line {data[i][0]}: time must be strictly increasing", where)
    p = np.radians(cols["theta_deg"]) if pos[0] == "theta_deg" else cols[pos[0]]
    span = float(np.ptp(p))
    if not index and abs(p[-1] - p[0]) > 1e-6 * max(span, 1e-12):
        raise ProfileError(
            f"the position ends {p[-1] - p[0]:.6g} {'m' if linear else 'rad'} away from its "
            "start: not one periodic cycle; fix the file, or set index: true on the load "
            "(a move that advances for good)",
            where,
        )
    v = np.gradient(p, t, edge_order=2)  # differentiated positions (module docstring)
    a = np.gradient(v, t, edge_order=2)
    F = cols.get(force_col, np.zeros_like(t))
    kin = mo.Kinematics(t, p, v, a, np.zeros(t.size, int), np.array([0.0, t[-1]]))
    return Motion(kin, F, f"csv {path.name}: {t.size} positions, differentiated")


@dataclass(frozen=True)
class FixedStage:
    """A gear pair or belt stage of constant ratio in front of a mechanism (module
    docstring): ``ratio`` i [-], ``J_in`` on the load shaft and ``J_out`` on the
    mechanism's shaft [kg·m²], efficiencies [-]."""

    ratio: float
    J_in: float = 0.0
    J_out: float = 0.0
    eta_dir: float = 1.0
    eta_inv: float = 1.0

    def blocks(self) -> list[ch.Block]:
        """Block 1: τ = 1/i, J_in, η (Eq. 3-4); block 2: τ = 1, J_out (ideal)."""
        return [
            ch.Block(tau=1.0 / self.ratio, J=self.J_in, eta_dir=self.eta_dir, eta_inv=self.eta_inv),
            ch.Block(J=self.J_out),
        ]

    def J_l(self, J_mech: float) -> float:
        """Inertia at the load shaft of this stage and a mechanism of ``J_mech`` at its
        input: J_in + (J_out + J_mech)/i² (without η) [kg·m²]."""
        return self.J_in + (self.J_out + J_mech) / self.ratio**2

    def words(self) -> str:
        return f"fixed stage i = {self.ratio:g}, η = {self.eta_dir:g}/{self.eta_inv:g}"


def fixed_stage(spec: Mapping, where: str) -> FixedStage | None:
    """The ``stage`` key of a mechanism (module docstring), or None without one."""
    if STAGE_KEY not in spec:
        return None
    st = spec[STAGE_KEY]
    w = f"{where}.{STAGE_KEY}"
    check_keys(st, STAGE_KEYS, w, required=("ratio",))
    eta_dir, eta_inv = _efficiencies(st, w)
    stage = FixedStage(
        ratio=positive(st, "ratio", w),
        J_in=nonneg(st, "J_in_kgm2", w),
        J_out=nonneg(st, "J_out_kgm2", w),
        eta_dir=eta_dir,
        eta_inv=eta_inv,
    )
    guards.warn_value(stage.ratio, "stage ratio", 1000.0, w, "ratio is speed in / speed out")
    return stage


def chain_profile(
    blocks: Sequence[ch.Block],
    motion: Motion,
    C_p: np.ndarray,
    *,
    name: str,
    source: str,
    J_l: float,
    M_shaft_friction: float = 0.0,
    stage: FixedStage | None = None,
) -> Profile:
    """:class:`Profile` of a constant-ratio chain driven from its end-effector.

    ``C_p``: end-effector load per sample (process + friction) [N or N·m];
    ``J_l``: the mechanism's inertia reduced to its input shaft (reported, e.g. for the
    inertia ratio) [kg·m²]; ``M_shaft_friction``: a Coulomb torque at the mechanism's
    input shaft (e.g. a ball-screw nut's preload drag) [N·m]; ``stage``: a fixed stage
    between the load shaft and the mechanism (its blocks go first, J_l is reflected).
    """
    if stage is not None:
        blocks = [*stage.blocks(), *blocks]
        J_l = stage.J_l(J_l)
        source = f"{source}; {stage.words()}, J_l = {J_l:.4g} kg·m² at the load shaft"
    return _chain_profile(blocks, motion, C_p, name, source, J_l, M_shaft_friction, stage)


def _chain_profile(blocks, motion, C_p, name, source, J_l, M_shaft_friction, stage) -> Profile:
    """The profile of :func:`chain_profile` (its blocks, stage first, and J_l final)."""
    kin = motion.kin
    states = ch.inverse_kinematics(blocks, kin.theta, kin.theta_dot, kin.theta_ddot)
    if M_shaft_friction and stage is not None:
        # a drag at the mechanism's shaft (node 3, behind the stage): a generalised force
        # there, like dV_3/dθ_3 of Eq. 3
        node = 2
        drag = friction(states[node].theta_dot, kin.t, M_shaft_friction, 0.0)
        dV = drag + ch.evaluate(blocks[node].dV, states[node].theta)
        blocks = [*blocks[:node], replace(blocks[node], dV=dV), *blocks[node + 1 :]]
        M_shaft_friction = 0.0
    L = ch.load_torque(blocks, states, C_p)  # Eq. 3-4 from the end-effector backwards
    # Eq. 3 at node 1: a friction torque there is a generalised force like dV_1/dθ_1
    L = L + friction(states[0].theta_dot, kin.t, M_shaft_friction, 0.0)
    t, omega_l, omega_l_dot, L = mo.merge_breakpoints(
        kin.t, states[0].theta_dot, states[0].theta_ddot, L
    )
    return Profile(
        t=t, omega_l=omega_l, omega_l_dot=omega_l_dot, L=L, name=name, source=source, J_l=J_l
    )


def rotating_inertia(spec: Mapping, where: str, prefix: str) -> float | None:
    """Inertia of a cylinder: ``J_<prefix>_kgm2``, or from ``d_<prefix>_m``,
    ``L_<prefix>_m`` (length/width) and ``rho_<prefix>_kgm3`` (default steel, 7850):
    J = π ρ L d⁴/32 (solid cylinder about its axis) [kg·m²]. Returns None if neither given."""
    J_key, d_key, L_key, rho_key = (
        f"J_{prefix}_kgm2",
        f"d_{prefix}_m",
        f"L_{prefix}_m",
        f"rho_{prefix}_kgm3",
    )
    dims = [k for k in (d_key, L_key, rho_key) if k in spec]
    if J_key in spec and dims:
        raise CaseError(f"give {J_key} or the dimensions ({d_key}, {L_key}), not both", where)
    if J_key in spec:
        return nonneg(spec, J_key, where)
    if not dims:
        return None
    d, length = positive(spec, d_key, where), positive(spec, L_key, where)
    rho = positive(spec, rho_key, where, 7850.0)
    return math.pi * rho * length * d**4 / 32.0


__all__ = [
    "LINEAR_FORCE",
    "MOTION_KEYS",
    "ROTARY_FORCE",
    "STAGE_KEY",
    "FixedStage",
    "Motion",
    "chain_profile",
    "fixed_stage",
    "flag",
    "friction",
    "motion_from_spec",
    "motion_sign",
    "nonneg",
    "positive",
    "rotating_inertia",
]
