"""The ``linkage`` load type: a servo-driven linkage modelled as ONE inertial block.

This is how Sec. 4.2 of the paper models the axes of the IMA packaging machine: "each
transmission chain is modeled by a single mechanism block with an overall efficiency
defined according to Eq. (4), with η_dir = η_inv = 0.9. Other than that, the load is
purely inertial." The reducer output shaft θ (= θ_1 = θ_l) drives the linkage, whose
inertia reduced to θ depends on the position, J(θ) (a 4-bar's reduced inertia is a
function of its velocity ratios, dominated by the first harmonics of the crank angle):

    J(θ) = J0 (1 + Σ_k a_k cos(k (θ − φ_k)))
    C    = J(θ) θ̈ + ½ J'(θ) θ̇²                     inertial torque (Eq. 3, dV/dθ = 0)
    L    = C / η̂,   η̂ = η_dir if C θ̇ > 0,  1/η_inv if C θ̇ < 0              (Eq. 3-4)

i.e. Eq. 3 applied to an efficiency block (τ = 1, no inertia of its own) that drives the
linkage inertia, as the one-block form of ``type: motion`` does for a constant J. Where
the power is exactly zero the direct efficiency is used (isolated instants).

Spec keys (the ``load:`` mapping, ``type: linkage``; unknown keys are a CaseError naming
the closest valid key)::

    t_c_s: 0.1333333          # cycle time [s] (required)
    motion:                   # time law of θ over one cycle (required)
      law: cycloidal          # cycloidal | modified_sine | poly345 | harmonic | const_accel
                              # (the rest-to-rest laws of mdsel/load/motion.py)
      return_law: cycloidal   # law of the return stroke (default: `law`)
      stroke_rad: 1.2         # oscillating: rise by stroke_rad [rad], then return to 0
      rotate: false           # true: full-turn motion, θ advances 2π per cycle
      rise: 0.5               # share of t_c of the rise (the turn, if rotate) ...
      dwell_high: 0.0         # ... of the dwell at the top (oscillating only) ...
      return: 0.5             # ... of the return stroke (oscillating only); the rest of
                              # the cycle, 1 − sum, is a dwell at θ = 0 (or 2π)
      uniform: 0.0            # rotate only: share of the turn done at constant speed
                              # over the whole cycle; the law moves the rest, 1 − uniform,
                              # during `rise` (0: indexing, rest-to-rest)
    J_kgm2: 0.01              # J0, mean reduced inertia [kg·m²] (required)
    J_harmonics:              # J(θ) shape: [[a, φ [rad], k], ...], k integer >= 1
      - [0.3, 0.5, 1]         # (default: none, constant J)
    eta_dir: 0.9              # efficiency, power to the linkage (Eq. 4; default 1)
    eta_inv: 0.9              # efficiency, power back from it (Eq. 4; default 1)
    eta: 0.9                  # or both at once (not with eta_dir / eta_inv)
    samples: 4000             # time samples over the cycle, both ends included
    source: "..."             # free text: where the parameters come from (for reports)

θ is measured from the start of the rise (θ = 0 at t = 0). Defaults: oscillating
``rise = return = 0.5``; rotating ``rise = 1``. J(θ) must stay positive over the angles
the motion visits, else CaseError.

Sampling: the samples are spread over the pieces of the cycle in proportion to their
duration, with a pair of samples 1e-7·t_c apart at every instant where θ̈ (and so L and
the sign of the power) may jump, so the trapezoidal cycle integrals of
:class:`~mdsel.load.profile.Profile` stay accurate (E_m to ~1e-6 at 4000 samples). A
piece that moves gets at least ``MIN_INTERVALS`` = 32 intervals however short (so there
may be a few more samples than ``samples``); ``samples`` is at most 1,000,000.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mdsel.exceptions import CaseError
from mdsel.keys import check_keys, closest
from mdsel.load.motion import LAWS, MIN_INTERVALS
from mdsel.load.profile import MAX_SAMPLES, Profile, TooManySamples, claim_samples
from mdsel.load.specs import MAX_MAGNITUDE, register
from mdsel.model.reducer import eta_hat, power_sign

TWO_PI = 2.0 * np.pi

SPEC_KEYS = (
    "type",
    "t_c_s",
    "motion",
    "J_kgm2",
    "J_harmonics",
    "eta_dir",
    "eta_inv",
    "eta",
    "samples",
    "source",
)
MOTION_KEYS = (
    "law",
    "return_law",
    "stroke_rad",
    "rotate",
    "rise",
    "dwell_high",
    "return",
    "uniform",
)


# The normalised rest-to-rest laws s(u), s'(u), s''(u) (u in [0, 1]) are those of
# mdsel.load.motion (LAWS, by name). LAW_BREAKS: where, besides u = 0 and 1, a law's s''
# jumps, so that the time grid samples both sides of the jump.
LAW_BREAKS = {"const_accel": (0.5,)}


def _law(name, where: str):
    if not isinstance(name, str) or name not in LAWS:
        raise CaseError(
            f"unknown motion law {name!r}{closest(str(name), LAWS)}; valid laws: {', '.join(LAWS)}",
            where,
        )
    return LAWS[name]


def _fraction(motion: Mapping, key: str, default: float, where: str) -> float:
    value = motion.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise CaseError(f"{key} must be a number (share of t_c), got {value!r}", where)
    value = float(value)
    if not 0.0 <= value <= 1.0:
        raise CaseError(f"{key} must be a fraction of the cycle in [0, 1], got {value:g}", where)
    return value


@dataclass(frozen=True)
class Piece:
    """One piece of the cycle on u = t/t_c ∈ [start, start + length]."""

    start: float
    length: float
    stroke: float  # θ change over the piece [rad] (0 for a dwell)
    level: float  # θ at the start of the piece [rad]
    law: str | None  # None for a dwell


@dataclass(frozen=True)
class CycleMotion:
    """A parsed ``motion`` mapping: its pieces plus a uniform rotation ``2π·uniform·u``."""

    segments: tuple[Piece, ...]
    uniform: float = 0.0
    rotate: bool = False

    def breaks(self) -> list[float]:
        """Values of u where the acceleration may jump (segment ends, law-internal jumps)."""
        out = {0.0, 1.0}
        for seg in self.segments:
            out.add(seg.start)
            out.add(seg.start + seg.length)
            if seg.law is not None:
                out.update(seg.start + seg.length * b for b in LAW_BREAKS.get(seg.law, ()))
        return sorted(min(max(b, 0.0), 1.0) for b in out)

    def moves_at(self, u: float) -> bool:
        """Whether θ changes at u = t/t_c (a law's piece, or a uniform rotation)."""
        if self.uniform > 0.0:
            return True
        seg = next((s for s in self.segments if u <= s.start + s.length), self.segments[-1])
        return seg.law is not None

    def evaluate(self, t: np.ndarray, t_c: float):
        """θ, θ̇, θ̈ at times ``t`` (each sample is evaluated in the piece that contains it)."""
        u = np.asarray(t, dtype=float) / t_c
        theta = TWO_PI * self.uniform * u
        omega = np.full_like(u, TWO_PI * self.uniform / t_c)
        alpha = np.zeros_like(u)
        done = np.zeros(u.shape, dtype=bool)
        for seg in self.segments:
            mask = ~done & (u <= seg.start + seg.length + 1e-15)
            done |= mask
            if seg.law is None:
                theta[mask] += seg.level
                continue
            s, s1, s2 = LAWS[seg.law]((u[mask] - seg.start) / seg.length)
            T = seg.length * t_c
            theta[mask] += seg.level + seg.stroke * s
            omega[mask] += seg.stroke * s1 / T
            alpha[mask] += seg.stroke * s2 / T**2
        theta[~done] += self.segments[-1].level + self.segments[-1].stroke
        return theta, omega, alpha


def parse_motion(motion: Mapping, where: str = "motion") -> CycleMotion:
    """Check a ``motion`` mapping (keys: see the module docstring) and cut it in segments."""
    check_keys(motion, MOTION_KEYS, where, required=("law",))
    law = _law(motion["law"], where)
    back = _law(motion.get("return_law", motion["law"]), where)
    rotate = motion.get("rotate", False)
    if not isinstance(rotate, bool):
        raise CaseError(f"rotate must be true or false, got {rotate!r}", where)
    if rotate:
        for key in ("stroke_rad", "return", "dwell_high", "return_law"):
            if key in motion:
                raise CaseError(
                    f"{key!r} does not apply to a rotating motion (rotate: true)", where
                )
        rise = _fraction(motion, "rise", 1.0, where)
        q = _fraction(motion, "uniform", 0.0, where)
        if rise <= 0.0:
            raise CaseError("rise must be > 0", where)
        if q >= 1.0:
            raise CaseError("uniform must be < 1 (1 would be a constant speed)", where)
        segs = [Piece(0.0, rise, TWO_PI * (1.0 - q), 0.0, law_name(law))]
        if rise < 1.0:
            segs.append(Piece(rise, 1.0 - rise, 0.0, TWO_PI * (1.0 - q), None))
        return CycleMotion(tuple(segs), uniform=q, rotate=True)

    if "uniform" in motion:
        raise CaseError("'uniform' applies to a rotating motion only (rotate: true)", where)
    if "stroke_rad" not in motion:
        raise CaseError("an oscillating motion needs stroke_rad (or rotate: true)", where)
    h = motion["stroke_rad"]
    if isinstance(h, bool) or not isinstance(h, int | float) or not np.isfinite(h) or h == 0:
        raise CaseError(f"stroke_rad must be a nonzero number [rad], got {h!r}", where)
    if abs(h) > MAX_MAGNITUDE:
        raise CaseError(f"stroke_rad = {h:g} is beyond ±{MAX_MAGNITUDE:g}, the limit", where)
    h = float(h)
    rise = _fraction(motion, "rise", 0.5, where)
    dwell = _fraction(motion, "dwell_high", 0.0, where)
    ret = _fraction(motion, "return", 0.5, where)
    if rise <= 0.0 or ret <= 0.0:
        raise CaseError("rise and return must be > 0", where)
    total = rise + dwell + ret
    if total > 1.0 + 1e-12:
        raise CaseError(f"rise + dwell_high + return = {total:g} exceeds the cycle", where)
    segs = [Piece(0.0, rise, h, 0.0, law_name(law))]
    if dwell > 0.0:
        segs.append(Piece(rise, dwell, 0.0, h, None))
    segs.append(Piece(rise + dwell, ret, -h, h, law_name(back)))
    if total < 1.0 - 1e-12:
        segs.append(Piece(total, 1.0 - total, 0.0, 0.0, None))
    return CycleMotion(tuple(segs))


def law_name(fn) -> str:
    return next(k for k, v in LAWS.items() if v is fn)


def time_grid(motion: CycleMotion, t_c: float, samples: int, where: str = "samples") -> np.ndarray:
    """``samples`` times over [0, t_c], strictly increasing, spread over the pieces in
    proportion to their duration. Where the acceleration (hence L, and the sign of the
    power in Eq. 4) may jump, the grid has a sample just before and just after the jump
    (1e-7·t_c apart), so the trapezoidal cycle integrals of :class:`Profile` stay accurate.
    """
    breaks = [0.0]
    for b in motion.breaks()[1:]:
        if b - breaks[-1] > 1e-6:  # pieces shorter than 1e-6·t_c merge with the next
            breaks.append(b)
    breaks[-1] = 1.0
    pieces = list(itertools.pairwise(breaks))
    lengths = np.array([b - a for a, b in pieces])
    extra = samples - 2 * len(pieces)
    if extra < 0:
        raise CaseError(f"samples must be at least {2 * len(pieces)} for this motion", where)
    share = extra * lengths / lengths.sum()
    n = np.floor(share).astype(int)
    n[np.argsort(n - share)[: extra - n.sum()]] += 1  # largest remainders
    # a piece that moves, however short, gets >= MIN_INTERVALS intervals (k + 1 of them)
    moving = np.array([motion.moves_at(0.5 * (a + b)) for a, b in pieces])
    n = np.where(moving, np.maximum(n, MIN_INTERVALS - 1), n)
    eps = 0.5e-7
    parts = []
    for (a, b), k in zip(pieces, n, strict=True):
        lo = a + eps if a > 0.0 else 0.0
        hi = b - eps if b < 1.0 else 1.0
        parts.append(np.linspace(lo, hi, k + 2))
    u = np.concatenate(parts)
    u[0], u[-1] = 0.0, 1.0
    return u * t_c


def kinematics(motion: Mapping, t_c: float, t: np.ndarray, where: str = "motion"):
    """θ, θ̇, θ̈ at times ``t`` for a ``motion`` mapping (keys: see the module docstring)."""
    return parse_motion(motion, where).evaluate(t, t_c)


def inertia(theta: np.ndarray, J0: float, harmonics=()):
    """J(θ) = J0 (1 + Σ a cos(k (θ - φ))) and dJ/dθ, for ``harmonics`` = [(a, φ, k), ...]."""
    theta = np.asarray(theta, dtype=float)
    J = np.ones_like(theta)
    dJ = np.zeros_like(theta)
    for a, phi, k in harmonics:
        J += a * np.cos(k * (theta - phi))
        dJ -= a * k * np.sin(k * (theta - phi))
    return J0 * J, J0 * dJ


def _harmonics(value, where: str) -> list[tuple[float, float, int]]:
    if value is None:
        return []
    if not isinstance(value, list | tuple):
        raise CaseError("J_harmonics must be a list of [amplitude, phase_rad, order]", where)
    out = []
    for i, item in enumerate(value):
        if (
            not isinstance(item, list | tuple)
            or len(item) != 3
            or not all(
                isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x)
                for x in item
            )
        ):
            raise CaseError(
                f"J_harmonics[{i}] must be [amplitude, phase_rad, order], got {item!r}", where
            )
        a, phi, k = item
        if max(abs(a), abs(phi), abs(k)) > MAX_MAGNITUDE:
            raise CaseError(
                f"J_harmonics[{i}] = {item!r} has a value beyond ±{MAX_MAGNITUDE:g}, the limit",
                where,
            )
        if k != int(k) or k < 1:
            raise CaseError(
                f"J_harmonics[{i}]: order must be an integer >= 1 "
                f"(J(θ) of a linkage is 2π-periodic), got {k!r}",
                where,
            )
        out.append((float(a), float(phi), int(k)))
    return out


def _positive(spec: Mapping, key: str, where: str, default=None, upper=None) -> float:
    value = spec.get(key, default)
    if value is None:
        raise CaseError(f"missing required key {key!r}", where)
    if (
        isinstance(value, bool)
        or not isinstance(value, int | float)
        or not math.isfinite(value)
        or not value > 0
    ):
        raise CaseError(f"{key} must be a positive number, got {value!r}", where)
    if upper is not None and value > upper:
        raise CaseError(f"{key} must be <= {upper:g}, got {value:g}", where)
    if not 1 / MAX_MAGNITUDE <= value <= MAX_MAGNITUDE:  # every intermediate stays finite
        raise CaseError(
            f"{key} = {value:g} is outside [{1 / MAX_MAGNITUDE:g}, {MAX_MAGNITUDE:g}], the limit",
            where,
        )
    return float(value)


def linkage_torque(J, dJ, omega, alpha, eta_dir: float, eta_inv: float) -> np.ndarray:
    """Load torque L [N·m] of the purely inertial block: J, dJ/dθ [kg·m², kg·m²/rad] at the
    samples, θ̇ [rad/s], θ̈ [rad/s²], efficiencies η_dir, η_inv [-]."""
    C = J * alpha + 0.5 * dJ * omega**2  # Eq. 3 with dV/dθ = 0 and nothing beyond the block
    # Eq. 4: η̂ = η_dir when the power C·θ̇ flows to the linkage, 1/η_inv when it comes back
    # (at rest with θ̈ ≠ 0: on the side of the move, power_sign); Eq. 3: L = C_1 = C_2 / η̂
    # (τ = 1: inertia already reduced to θ)
    return C / eta_hat(power_sign(C, omega, alpha), eta_dir, eta_inv)


@register("linkage")
def build_linkage(
    spec: Mapping, *, base_dir: Path | str | None = None, where: str = "load", name: str = ""
) -> Profile:
    """Build the :class:`Profile` of a ``linkage`` load spec (keys: module docstring)."""
    del base_dir  # no files to read
    check_keys(spec, SPEC_KEYS, where, required=("t_c_s", "motion", "J_kgm2"))
    if spec.get("type", "linkage") != "linkage":
        raise CaseError(f"type must be 'linkage', got {spec['type']!r}", where)
    t_c = _positive(spec, "t_c_s", where)
    J0 = _positive(spec, "J_kgm2", where)
    if "eta" in spec and ("eta_dir" in spec or "eta_inv" in spec):
        raise CaseError("give eta (both ways) or eta_dir/eta_inv, not both", where)
    eta = _positive(spec, "eta", where, default=1.0, upper=1.0)
    eta_dir = _positive(spec, "eta_dir", where, default=eta, upper=1.0)
    eta_inv = _positive(spec, "eta_inv", where, default=eta, upper=1.0)
    samples = spec.get("samples", 4000)
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 16:
        raise CaseError(f"samples must be an integer >= 16, got {samples!r}", where)
    if samples > MAX_SAMPLES:
        raise CaseError(f"samples = {samples:,} is beyond {MAX_SAMPLES:,}, the limit", where)
    try:  # the case's budget, over all its axes and modes
        claim_samples(samples)
    except TooManySamples as exc:
        raise CaseError(f"samples: {exc}", where) from None
    harmonics = _harmonics(spec.get("J_harmonics"), f"{where}.J_harmonics")
    motion = spec["motion"]
    parsed = parse_motion(motion, f"{where}.motion")
    t = time_grid(parsed, t_c, samples, where)
    theta, omega, alpha = parsed.evaluate(t, t_c)
    J, dJ = inertia(theta, J0, harmonics)
    # J(θ) must be positive over the visited angles (checked on a fine grid of the range)
    grid = np.linspace(theta.min(), theta.max(), 2049)
    J_min = float(inertia(grid, J0, harmonics)[0].min())
    if J_min <= 0.0:
        raise CaseError(
            f"J(θ) is not positive over the motion (min {J_min:.3g} kg·m²); "
            "reduce the J_harmonics amplitudes",
            where,
        )
    L = linkage_torque(J, dJ, omega, alpha, eta_dir, eta_inv)
    note = spec.get("source", "")
    if not isinstance(note, str):
        raise CaseError(f"source must be text, got {note!r}", where)
    kind = "full turn" if parsed.rotate else f"{motion['stroke_rad']:.4g} rad stroke"
    source = (
        f"linkage (one inertial block, Eq. 3-4): {motion['law']} law, {kind}, "
        f"J0 = {J0:.4g} kg·m², {len(harmonics)} J(θ) harmonic(s), "
        f"η_dir/η_inv = {eta_dir:g}/{eta_inv:g}"
    )
    source = f"{note.strip()}; {source}" if note.strip() else source
    # J_l for the inertia ratio: the largest J(θ) over the motion (vendors' worst case)
    return Profile(
        t=t, omega_l=omega, omega_l_dot=alpha, L=L, name=name, source=source, J_l=float(J.max())
    )


__all__ = [
    "LAWS",
    "CycleMotion",
    "Piece",
    "build_linkage",
    "inertia",
    "kinematics",
    "linkage_torque",
    "parse_motion",
    "time_grid",
]
