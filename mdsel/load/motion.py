"""Motion laws and sampled cycles.

* **Laws**: rest-to-rest laws of the normalised time u ∈ [0, 1] for a unit stroke, each a
  pure vectorised function returning ``(s, s', s'')`` (derivatives with respect to u):
  ``cycloidal``, ``modified_sine``, ``poly345`` (3-4-5 polynomial), ``harmonic`` (simple
  harmonic), ``const_accel`` (parabolic; with a constant-velocity share ``cruise_fraction``
  it is the trapezoidal speed law). The names are those of ``mdsel/load/linkage.py``. A
  segment of duration T and stroke h gives θ = θ_0 + h s(u), θ̇ = h s'/T, θ̈ = h s''/T²
  with u = (t − t_0)/T.
* **Cam cycles**: :func:`cam_cycle` chains :class:`Segment` s (rise, dwell, return, any
  stroke) into θ(t), θ̇, θ̈ over one cycle.
* **Piecewise constant-acceleration moves**: :func:`zone_move` gives the time-optimal
  motion through consecutive zones, each with its own speed limit, under one acceleration
  limit (the sonar winch); :class:`PiecewiseMotion` holds its exact breakpoints.

Sampling: every segment is sampled uniformly with a step ≤ ``dt`` and both its ends, so
the segment boundaries are samples; so are the jumps of θ̈ inside a ``const_accel`` law
(:func:`knots`). Every piece that moves gets at least :data:`MIN_INTERVALS` intervals
whatever ``dt``, so a step close to a segment's length still resolves its law; a ``dt``
longer than the shortest move of a cam cycle is refused (:class:`SamplingError`: it is a
unit mistake, not a sampling choice), and so is one that would give more than
:data:`~mdsel.load.profile.MAX_SAMPLES` samples, before anything is allocated.

:class:`Kinematics` is *two-sided*: each interior boundary appears
twice, once with the left and once with the right limits of θ̈ (and of anything computed
from it, such as a load torque), so that what jumps there is computed on each side.
:func:`merge_breakpoints` then keeps both one-sided samples where anything jumps (the
:class:`~mdsel.load.profile.Profile` is two-sided there: two samples at one time) and
merges the boundaries where nothing does. Peaks are then the exact one-sided values, and
the trapezoidal rule, which gives the zero-length interval no weight, integrates a step
and its square (RMS) exactly. The first and last samples are the cycle's own ends.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from mdsel.load.profile import MAX_SAMPLES, TooManySamples, claim_samples

# --- normalised laws: s(u), s'(u), s''(u), u in [0, 1], s(0) = 0, s(1) = 1 ---------------

TWO_PI = 2.0 * math.pi


def cycloidal(u):
    """Cycloidal law: s = u − sin(2πu)/(2π); peak s' = 2, peak s'' = 2π (u [-])."""
    u = np.asarray(u, dtype=float)
    a = TWO_PI * u
    return u - np.sin(a) / TWO_PI, 1.0 - np.cos(a), TWO_PI * np.sin(a)


def harmonic(u):
    """Simple harmonic law: s = (1 − cos πu)/2; s'' ≠ 0 at the ends (u [-])."""
    u = np.asarray(u, dtype=float)
    a = math.pi * u
    return 0.5 * (1.0 - np.cos(a)), 0.5 * math.pi * np.sin(a), 0.5 * math.pi**2 * np.cos(a)


def poly345(u):
    """3-4-5 polynomial: s = 10u³ − 15u⁴ + 6u⁵ (u [-])."""
    u = np.asarray(u, dtype=float)
    return (
        u**3 * (10.0 - 15.0 * u + 6.0 * u * u),
        30.0 * u**2 * (1.0 - u) ** 2,
        60.0 * u * (1.0 - u) * (1.0 - 2.0 * u),
    )


def modified_sine(u):
    """Modified sine: sine quarters of period 1/2 for u ∈ [0, 1/8] ∪ [7/8, 1], of period
    3/2 in between; peak s' = 4π/(4+π) ≈ 1.76, peak s'' = 4π²/(4+π) ≈ 5.53 (u [-])."""
    u = np.asarray(u, dtype=float)
    k = 1.0 / (4.0 + math.pi)
    end = (u <= 0.125) | (u >= 0.875)
    offset = np.where(u <= 0.125, 0.0, 4.0)
    a = 4.0 * math.pi * u  # end quarters
    b = math.pi / 3.0 + 4.0 * math.pi * u / 3.0  # middle part
    s = np.where(end, offset + math.pi * u - 0.25 * np.sin(a), 2.0 + math.pi * u - 2.25 * np.sin(b))
    s1 = np.where(end, math.pi - math.pi * np.cos(a), math.pi - 3.0 * math.pi * np.cos(b))
    s2 = 4.0 * math.pi**2 * np.where(end, np.sin(a), np.sin(b))
    return k * s, k * s1, k * s2


def const_accel(u, cruise_fraction: float = 0.0):
    """Constant acceleration (parabolic) law; with ``cruise_fraction`` c ∈ [0, 1) of the
    time at constant speed it is the trapezoidal speed law: s' peaks at 2/(1+c),
    |s''| = 4/(1 − c²) (u [-], c [-])."""
    c = float(cruise_fraction)
    if not 0.0 <= c < 1.0:
        raise ValueError(f"cruise_fraction must be in [0, 1), got {c:g}")
    u = np.asarray(u, dtype=float)
    ua = 0.5 * (1.0 - c)  # duration of the acceleration (and of the deceleration)
    v = 1.0 / (1.0 - ua)  # cruise speed
    a = v / ua
    acc, dec = u < ua, u >= 1.0 - ua  # right-continuous: a jump takes the next branch
    w = 1.0 - u
    s = np.where(
        acc, 0.5 * a * u * u, np.where(dec, 1.0 - 0.5 * a * w * w, 0.5 * v * ua + v * (u - ua))
    )
    s1 = np.where(acc, a * u, np.where(dec, a * w, v))
    s2 = np.where(acc, a, np.where(dec, -a, 0.0))
    return s, s1, s2


LAWS: dict[str, Callable] = {
    "cycloidal": cycloidal,
    "modified_sine": modified_sine,
    "poly345": poly345,
    "harmonic": harmonic,
    "const_accel": const_accel,
}
"""The rest-to-rest laws by name (the names ``mdsel/load/linkage.py`` uses too)."""


def law(name: str, u, cruise_fraction: float = 0.0):
    """``(s, s', s'')`` of law ``name`` at ``u`` [-]; ``cruise_fraction`` only for const_accel."""
    if name not in LAWS:
        raise ValueError(f"unknown motion law {name!r}; valid laws: {', '.join(LAWS)}")
    if name == "const_accel":
        return const_accel(u, cruise_fraction)
    if cruise_fraction:
        raise ValueError(f"cruise_fraction applies to const_accel only, not {name!r}")
    return LAWS[name](u)


def knots(segment: Segment) -> list[float]:
    """Normalised times u ∈ (0, 1) where the law's s'' jumps (const_accel only)."""
    if segment.law != "const_accel" or segment.stroke == 0.0:
        return []
    ua = 0.5 * (1.0 - segment.cruise_fraction)
    return sorted({ua, 1.0 - ua})


# --- sampled kinematics ------------------------------------------------------------------


@dataclass(frozen=True)
class Kinematics:
    """θ(t), θ̇, θ̈ sampled over one cycle, two-sided at the segment boundaries (and knots).

    Parameters
    ----------
    t : sample times, non-decreasing; each interior boundary appears twice [s]
    theta : position θ (or p) [rad or m]
    theta_dot : speed [rad/s or m/s]
    theta_ddot : acceleration; left limit at the first copy of a boundary, right limit at
        the second [rad/s² or m/s²]
    segment : index of the segment each sample belongs to [-]
    breaks : segment boundaries, ``breaks[0] = 0``, ``breaks[-1] = t_c`` [s]
    """

    t: np.ndarray
    theta: np.ndarray
    theta_dot: np.ndarray
    theta_ddot: np.ndarray
    segment: np.ndarray
    breaks: np.ndarray

    @property
    def t_c(self) -> float:
        """Cycle time [s]."""
        return float(self.breaks[-1] - self.breaks[0])

    def merged(self) -> Kinematics:
        """The same samples, one per boundary where nothing jumps (:func:`merge_breakpoints`)."""
        arrays = (self.theta, self.theta_dot, self.theta_ddot)
        drop = _mergeable(self.t, arrays)
        t, theta, theta_dot, theta_ddot = (np.delete(a, drop) for a in (self.t, *arrays))
        seg = np.delete(self.segment, drop)
        return Kinematics(t, theta, theta_dot, theta_ddot, seg, self.breaks)


def _duplicates(t: np.ndarray) -> np.ndarray:
    """Indices i with t[i+1] == t[i] (first copy of a two-sided boundary)."""
    return np.flatnonzero(np.diff(t) == 0.0)


def merge_breakpoints(t, *x):
    """Keep both one-sided values where something jumps; merge a boundary where nothing does.

    ``t`` [s] non-decreasing, ``x`` arrays of the same length (any unit). Returns
    ``(t, *x)``: a boundary whose left and right values agree in every ``x`` becomes one
    sample; one where any of them jumps keeps its two samples at the same time (the
    :class:`~mdsel.load.profile.Profile` of such a cycle is two-sided there). So a peak is
    the exact larger one-sided value, and the trapezoidal rule, which gives the zero-length
    interval no weight, integrates a step and its square exactly. (Averaging the two
    limits, as before issue 11, put every peak one step early: 1 % low on the winch.)
    """
    t = np.asarray(t, dtype=float)
    arrays = [np.asarray(a, dtype=float) for a in x]
    drop = _mergeable(t, arrays)
    return (np.delete(t, drop), *(np.delete(a, drop) for a in arrays))


def _mergeable(t: np.ndarray, arrays) -> np.ndarray:
    """Second copies of the boundaries where every array has the same value on both sides."""
    i = _duplicates(t)
    same = np.ones(i.size, dtype=bool)
    for a in arrays:
        same &= np.asarray(a)[i] == np.asarray(a)[i + 1]
    return i[same] + 1


class SamplingError(ValueError):
    """A sampling step that would not resolve a segment, or give too many samples; the
    message ends with the fix (the caller names the file and the key)."""


MIN_INTERVALS = 32
"""Fewest sampling intervals of a piece that moves, whatever the step. With 32, every
peak of the laws of :data:`LAWS` is a sample (all but poly345's acceleration, sampled
0.11 % low, at u = 7/32 instead of 0.2113), and the trapezoidal RMS of the cycloidal and
harmonic laws is exact (tests/load/test_motion.py)."""


def _intervals(breaks: np.ndarray, dt: float, least: Sequence[int]) -> list[int]:
    """Number of sampling intervals of each piece: step ≤ dt, at least ``least[k]``."""
    return [
        max(m, math.ceil((t1 - t0) / dt * (1.0 - 1e-12)))
        for (t0, t1), m in zip(itertools.pairwise(breaks), least, strict=True)
    ]


def _sample_times(breaks: np.ndarray, dt: float, moving: Sequence[bool] | None = None):
    """Per-piece local times: uniform, step ≤ dt, both ends; returns (t, τ, piece).

    ``moving[k]``: piece k moves, so it gets at least :data:`MIN_INTERVALS` intervals
    (default: every piece). Raises :class:`SamplingError` (before allocating anything) if
    that is more than :data:`~mdsel.load.profile.MAX_SAMPLES` samples."""
    if not dt > 0:
        raise ValueError(f"sampling step dt must be > 0, got {dt!r}")
    span = float(breaks[-1] - breaks[0])
    if not span / dt < MAX_SAMPLES:  # also catches an overflowing quotient
        raise SamplingError(
            f"a step of {dt:g} s over {span:g} s gives more than {MAX_SAMPLES:,} samples, "
            f"the limit; use a step of at least {span / MAX_SAMPLES:.3g} s"
        )
    if moving is None:
        moving = [True] * (len(breaks) - 1)
    counts = _intervals(breaks, dt, [MIN_INTERVALS if m else 1 for m in moving])
    if sum(counts) + len(counts) > MAX_SAMPLES:
        raise SamplingError(
            f"a step of {dt:g} s gives {sum(counts) + len(counts):,} samples "
            f"({len(counts):,} pieces, at least {MIN_INTERVALS} intervals on each move); the "
            f"limit is {MAX_SAMPLES:,}; use a larger step or fewer segments"
        )
    try:  # the case's budget, over all its axes and modes (load.profile.sample_budget)
        claim_samples(sum(counts) + len(counts))
    except TooManySamples as exc:
        raise SamplingError(f"a step of {dt:g} s: {exc}") from None
    t_all, tau_all, seg_all = [], [], []
    for k, ((t0, t1), n) in enumerate(zip(itertools.pairwise(breaks), counts, strict=True)):
        T = t1 - t0
        tau = T * np.linspace(0.0, 1.0, n + 1)
        tt = t0 + tau
        tt[-1] = t1  # exactly the next segment's start
        t_all.append(tt)
        tau_all.append(tau)
        seg_all.append(np.full(n + 1, k))
    return np.concatenate(t_all), np.concatenate(tau_all), np.concatenate(seg_all)


def check_step(dt: float, durations: Sequence[float], moving: Sequence[bool], what: str) -> None:
    """Refuse a step ``dt`` [s] longer than the shortest moving piece of ``durations`` [s]
    (``what`` names the pieces in the message, e.g. ``"segments"``): it would not resolve
    it, and is a unit mistake, not a sampling choice."""
    moves = [k for k, m in enumerate(moving) if m]
    if not moves:
        return
    k = min(moves, key=lambda i: durations[i])
    if dt > durations[k]:
        raise SamplingError(
            f"a step of {dt:g} s is longer than the shortest move, {what}[{k}] "
            f"({durations[k]:g} s), which it would not resolve; use a step of at most "
            f"{durations[k]:g} s"
        )


# --- cam cycles ----------------------------------------------------------------------------


@dataclass(frozen=True)
class Segment:
    """One segment of a cam cycle.

    Parameters
    ----------
    duration : T > 0 [s]
    stroke : h, signed (0 = dwell) [rad or m]
    law : name in :data:`LAWS` (ignored for a dwell)
    cruise_fraction : constant-speed share of ``const_accel`` [-]
    """

    duration: float
    stroke: float = 0.0
    law: str = "cycloidal"
    cruise_fraction: float = 0.0

    def __post_init__(self):
        if not (math.isfinite(self.duration) and self.duration > 0):
            raise ValueError(f"segment duration must be > 0, got {self.duration!r}")
        if not math.isfinite(self.stroke):
            raise ValueError(f"segment stroke must be finite, got {self.stroke!r}")
        law(self.law, 0.5, self.cruise_fraction)  # validates the name and the fraction

    @classmethod
    def rise(cls, duration: float, stroke: float, law: str = "cycloidal", **kw) -> Segment:
        """Rise of ``stroke`` ≥ 0 [rad or m] in ``duration`` [s]."""
        return cls(duration, abs(stroke), law, **kw)

    @classmethod
    def ret(cls, duration: float, stroke: float, law: str = "cycloidal", **kw) -> Segment:
        """Return (fall) of ``stroke`` ≥ 0 [rad or m] in ``duration`` [s]."""
        return cls(duration, -abs(stroke), law, **kw)

    @classmethod
    def dwell(cls, duration: float) -> Segment:
        """Dwell of ``duration`` [s]."""
        return cls(duration, 0.0)


def cam_cycle(segments: Sequence[Segment], dt: float | None = None, theta0: float = 0.0):
    """Sample a cycle of consecutive segments into two-sided :class:`Kinematics`.

    Parameters
    ----------
    segments : the segments in order; t_c is the sum of their durations
    dt : sampling step [s], at most the shortest move (else :class:`SamplingError`);
        default t_c/2000 (≥ 2000 intervals per cycle); every move gets at least
        :data:`MIN_INTERVALS` intervals
    theta0 : position at t = 0 [rad or m]
    """
    if not segments:
        raise ValueError("a cycle needs at least one segment")
    if dt is not None:
        check_step(
            dt, [s.duration for s in segments], [s.stroke != 0 for s in segments], "segments"
        )
    durations = np.array([s.duration for s in segments], dtype=float)
    breaks = np.concatenate([[0.0], np.cumsum(durations)])
    t_c = float(breaks[-1])
    # pieces: the segments, split at their laws' internal jumps of s'' (two-sided there too)
    pieces = [
        (k, u0, u1)
        for k, s in enumerate(segments)
        for u0, u1 in itertools.pairwise([0.0, *knots(s), 1.0])
    ]
    k_of = np.array([k for k, _, _ in pieces])
    u0_of = np.array([u0 for _, u0, _ in pieces])
    u1_of = np.array([u1 for _, _, u1 in pieces])
    piece_breaks = np.concatenate([breaks[k_of] + durations[k_of] * u0_of, [t_c]])
    moving = [segments[k].stroke != 0.0 for k in k_of]
    t, tau, piece = _sample_times(piece_breaks, t_c / 2000.0 if dt is None else float(dt), moving)
    seg = k_of[piece]
    u = np.clip(u0_of[piece] + tau / durations[seg], 0.0, 1.0)
    last = np.flatnonzero(np.diff(piece) != 0)  # left copies of the piece ends
    u[last] = u1_of[piece[last]]
    u[-1] = 1.0
    inner = last[u[last] < 1.0]
    u[inner] = u[inner] * (1.0 - 1e-12)  # left limit of s'' at an internal jump
    theta0s = theta0 + np.concatenate([[0.0], np.cumsum([s.stroke for s in segments])])
    theta = np.empty_like(t)
    theta_dot = np.zeros_like(t)
    theta_ddot = np.zeros_like(t)
    for k, s in enumerate(segments):
        m = seg == k
        if s.stroke == 0.0:
            theta[m] = theta0s[k]
            continue
        T = s.duration
        f, f1, f2 = law(s.law, u[m], s.cruise_fraction)
        theta[m] = theta0s[k] + s.stroke * f
        theta_dot[m] = s.stroke * f1 / T
        theta_ddot[m] = s.stroke * f2 / T**2
    return Kinematics(t, theta, theta_dot, theta_ddot, seg, breaks)


# --- piecewise constant-acceleration moves -------------------------------------------------


@dataclass(frozen=True)
class PiecewiseMotion:
    """Piecewise constant-acceleration motion, exact at its breakpoints.

    Parameters
    ----------
    t : breakpoints t_0 = 0 … t_n [s]
    p : positions at the breakpoints [m or rad]
    v : speeds at the breakpoints [m/s or rad/s]
    a : acceleration on each of the n intervals [m/s² or rad/s²]
    zone : label of each interval (e.g. the medium the winch's sonar is in) [-]
    """

    t: np.ndarray
    p: np.ndarray
    v: np.ndarray
    a: np.ndarray
    zone: np.ndarray | None = field(default=None)  # None: zone 0 on every interval

    def __post_init__(self):
        for name in ("t", "p", "v", "a"):
            object.__setattr__(self, name, np.asarray(getattr(self, name), dtype=float))
        zone = np.zeros(self.a.size, int) if self.zone is None else np.asarray(self.zone, int)
        object.__setattr__(self, "zone", zone)
        n = self.a.size
        if self.t.size != n + 1 or self.p.size != n + 1 or self.v.size != n + 1 or zone.size != n:
            raise ValueError("PiecewiseMotion needs n+1 breakpoints (t, p, v) and n (a, zone)")
        if np.any(np.diff(self.t) <= 0):
            raise ValueError("PiecewiseMotion breakpoints must be strictly increasing")

    @property
    def t_c(self) -> float:
        """Duration [s]."""
        return float(self.t[-1] - self.t[0])

    @property
    def durations(self) -> np.ndarray:
        return np.diff(self.t)

    def then(self, other: PiecewiseMotion, tol: float = 1e-9) -> PiecewiseMotion:
        """This motion followed by ``other`` (shifted in time); p and v must join within tol."""
        if abs(other.p[0] - self.p[-1]) > tol * max(1.0, abs(self.p[-1])) or abs(
            other.v[0] - self.v[-1]
        ) > tol * max(1.0, abs(self.v[-1])):
            raise ValueError(
                f"moves do not join: end (p={self.p[-1]:g}, v={self.v[-1]:g}), "
                f"start (p={other.p[0]:g}, v={other.v[0]:g})"
            )
        return PiecewiseMotion(
            np.concatenate([self.t, self.t[-1] + other.t[1:] - other.t[0]]),
            np.concatenate([self.p, other.p[1:]]),
            np.concatenate([self.v, other.v[1:]]),
            np.concatenate([self.a, other.a]),
            np.concatenate([self.zone, other.zone]),
        )

    def sample(self, dt: float) -> Kinematics:
        """Two-sided :class:`Kinematics` with step ≤ ``dt`` [s] and every breakpoint; every
        interval that moves gets at least :data:`MIN_INTERVALS` sampling intervals."""
        moving = (self.a != 0.0) | (self.v[:-1] != 0.0)
        t, tau, seg = _sample_times(self.t - self.t[0], dt, moving.tolist())
        a = self.a[seg]
        return Kinematics(
            t,
            self.p[seg] + self.v[seg] * tau + 0.5 * a * tau * tau,
            self.v[seg] + a * tau,
            a,
            seg,
            self.t - self.t[0],
        )


def zone_move(
    distances: Sequence[float],
    speeds: Sequence[float],
    a_max: float,
    *,
    direction: int = 1,
    p0: float = 0.0,
    v_start: float = 0.0,
    v_end: float = 0.0,
    zones: Sequence[int] | None = None,
) -> PiecewiseMotion:
    """Time-optimal move through consecutive zones, each with its own speed limit.

    The speed never exceeds a zone's limit inside that zone, so at a boundary it is the
    lower of the two limits and the speed change happens inside the faster zone; all
    changes are at ±``a_max``; zones too short to reach their limit get a triangular
    profile (a forward-backward pass lowers the boundary speeds where the distance does
    not allow braking in time).

    Parameters
    ----------
    distances : length of each zone, > 0 [m or rad]
    speeds : speed limit (cruise speed) in each zone, > 0 [m/s or rad/s]
    a_max : acceleration and deceleration magnitude, > 0 [m/s² or rad/s²]
    direction : +1 or −1, sign of the motion
    p0 : position at the start [m or rad]
    v_start, v_end : speed magnitudes at the start and at the end [m/s or rad/s]
    zones : label of each zone, copied to its intervals (default 0, 1, …)
    """
    d = np.asarray(distances, dtype=float)
    vmax = np.asarray(speeds, dtype=float)
    n = d.size
    if n == 0 or vmax.shape != d.shape:
        raise ValueError("zone_move needs as many speeds as distances (at least one)")
    if np.any(~(d > 0)) or np.any(~(vmax > 0)) or not a_max > 0:
        raise ValueError("zone distances, speeds and a_max must be > 0")
    if direction not in (1, -1):
        raise ValueError("direction must be +1 or -1")
    labels = list(range(n)) if zones is None else list(zones)
    if len(labels) != n:
        raise ValueError("zones needs one label per distance")
    if not (0 <= v_start <= vmax[0] and 0 <= v_end <= vmax[-1]):
        raise ValueError("v_start and v_end must be within the first/last zone's limit")
    # boundary speeds: the lower adjacent limit, then reachable from both sides
    b = np.concatenate([[v_start], np.minimum(vmax[:-1], vmax[1:]), [v_end]])
    for j in range(n):
        b[j + 1] = min(b[j + 1], math.sqrt(b[j] ** 2 + 2 * a_max * d[j]))
    for j in range(n - 1, -1, -1):
        b[j] = min(b[j], math.sqrt(b[j + 1] ** 2 + 2 * a_max * d[j]))
    if b[0] < v_start - 1e-12 or b[-1] < v_end - 1e-12:
        raise ValueError("the distances are too short for v_start/v_end at this a_max")
    t, p, v, a, z = [0.0], [float(p0)], [float(b[0])], [], []

    def phase(T, acc, label):
        if T <= 1e-12:  # a phase the speeds leave no room for
            return
        v0 = v[-1]
        t.append(t[-1] + T)
        p.append(p[-1] + direction * (v0 * T + 0.5 * acc * T * T))
        v.append(v0 + acc * T)
        a.append(direction * acc + 0.0)  # + 0.0: no negative zeros
        z.append(label)

    for j in range(n):
        v_in, v_out = b[j], b[j + 1]
        v_p = min(vmax[j], math.sqrt(a_max * d[j] + 0.5 * (v_in**2 + v_out**2)))
        d_cruise = d[j] - (2 * v_p**2 - v_in**2 - v_out**2) / (2 * a_max)
        phase((v_p - v_in) / a_max, a_max, labels[j])
        phase(max(d_cruise, 0.0) / v_p, 0.0, labels[j])
        phase((v_p - v_out) / a_max, -a_max, labels[j])
        v[-1] = v_out  # exact (removes rounding)
    v_signed = direction * np.array(v) + 0.0
    return PiecewiseMotion(np.array(t), np.array(p), v_signed, np.array(a), np.array(z))


__all__ = [
    "LAWS",
    "MIN_INTERVALS",
    "Kinematics",
    "PiecewiseMotion",
    "SamplingError",
    "Segment",
    "cam_cycle",
    "check_step",
    "const_accel",
    "cycloidal",
    "harmonic",
    "knots",
    "law",
    "merge_breakpoints",
    "modified_sine",
    "poly345",
    "zone_move",
]
