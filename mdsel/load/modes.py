"""``type: modes`` — several duty cycles (operating modes) of one axis, each with its share
of the operating time, mixed into one :class:`~mdsel.load.profile.Profile`.

Spec keys::

    type: modes
    modes:                       # required, at least one
      - name: production         # required, unique
        share: 0.8               # share of the operating time, > 0; the shares add up to 1
        load: {type: ball_screw, ...}   # any load type but modes
      - {name: setup, share: 0.2, load: {...}}

How the mix is scored (``docs/loads.md``, ``docs/model.md``): mode i has cycle time
t_c,i and share s_i. The mixed profile is one *mean cycle* of duration
t̄ = Σ s_i t_c,i made of every mode's cycle, with the time of mode i scaled by
k_i = s_i t̄ / t_c,i (its samples, speeds and torques unchanged). Hence every time
average over the mixed profile is the share-weighted average of the modes' averages:

* RMS torque over the mix, M_RMS = sqrt(Σ s_i M_RMS,i²), and likewise ω_RMS and the mean
  losses: the thermal check runs over the mix;
* energy per mean cycle, E = Σ k_i E_i = t̄ Σ s_i E_i/t_c,i (the mixed mean power times
  t̄); with equal cycle times k_i = s_i and E = Σ s_i E_i;
* peak torque, peak speed and the other instantaneous checks take every sample of every
  mode: feasibility holds in every mode.

Consecutive modes are joined by a gap of 1e-9 t̄ (the time must increase), whose
trapezoid is negligible. The mixed profile's time axis is share-weighted operating time,
not the time of any one cycle (plots show it so). ``J_l`` is the largest of the modes'.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from mdsel.exceptions import CaseError
from mdsel.keys import check_keys
from mdsel.load.profile import Profile, sample_budget
from mdsel.load.specs import _number, build, register

MODE_KEYS = ("name", "share", "load")
GAP = 1e-9
"""Gap between consecutive modes, relative to the mean cycle time t̄ [-]."""


def mix_profiles(profiles: Sequence[Profile], shares: Sequence[float], name: str = "") -> Profile:
    """One :class:`Profile` of several modes with time ``shares`` (> 0, adding up to 1).

    Mode i's times are scaled by k_i = s_i t̄/t_c,i with t̄ = Σ s_i t_c,i (module
    docstring); speeds, accelerations and torques are kept sample by sample.
    """
    if not profiles or len(profiles) != len(shares):
        raise ValueError("mix_profiles needs one share per profile (at least one)")
    s = np.asarray(shares, dtype=float)
    if np.any(~(s > 0)) or abs(float(s.sum()) - 1.0) > 1e-6:
        raise ValueError(f"the shares must be > 0 and add up to 1, got {s.tolist()}")
    t_bar = float(sum(si * p.t_c for si, p in zip(s, profiles, strict=True)))
    t, start = [], 0.0
    for si, p in zip(s, profiles, strict=True):
        k = si * t_bar / p.t_c  # time scale of mode i
        t.append(start + k * (p.t - p.t[0]))
        start = float(t[-1][-1]) + GAP * t_bar
    J = [p.J_l for p in profiles]
    return Profile(
        t=np.concatenate(t),
        omega_l=np.concatenate([p.omega_l for p in profiles]),
        omega_l_dot=np.concatenate([p.omega_l_dot for p in profiles]),
        L=np.concatenate([p.L for p in profiles]),
        name=name,
        source="modes: "
        + "; ".join(
            f"{p.name or i} {si:.4g} of the time (t_c = {p.t_c:.4g} s; {p.source})"
            for i, (si, p) in enumerate(zip(s, profiles, strict=True))
        )
        + f"; mixed by time share into a mean cycle of {t_bar:.6g} s",
        J_l=None if any(j is None for j in J) else float(max(j for j in J if j is not None)),
    )


@register("modes")
def build_modes(spec: Mapping, *, base_dir: Path, where: str, name: str) -> Profile:
    """``type: modes`` (keys: module docstring)."""
    check_keys(spec, ("type", "modes"), where, required=("modes",))
    modes = spec["modes"]
    if not isinstance(modes, list | tuple) or not modes:
        raise CaseError("modes must be a non-empty list of {name, share, load}", where)
    profiles: list[Profile] = []
    shares: list[float] = []
    seen: set[str] = set()
    with sample_budget():  # the modes share one budget (the case's, when there is one)
        for i, m in enumerate(modes):
            _mode(m, i, where, base_dir, profiles, shares, seen)
    total = math.fsum(shares)
    if abs(total - 1.0) > 1e-6:
        raise CaseError(f"the shares must add up to 1, they add up to {total:.6g}", where)
    return mix_profiles(profiles, shares, name)


def _mode(m, i: int, where: str, base_dir: Path, profiles: list, shares: list, seen: set):
    """Mode ``i`` of a ``modes`` list: its share and its load's profile, appended."""
    w = f"{where}.modes[{i}]"
    check_keys(m, MODE_KEYS, w, required=MODE_KEYS)
    mode = str(m["name"])
    if mode in seen:
        raise CaseError(f"duplicate mode name {mode!r}", w)
    seen.add(mode)
    shares.append(_number(m, "share", w, lo=0.0, hi=1.0))
    load = m["load"]
    if isinstance(load, Mapping) and load.get("type") == "modes":
        raise CaseError("a mode's load cannot itself be of type modes", f"{w}.load")
    profiles.append(build(load, base_dir=base_dir, where=f"{w}.load", name=mode))


__all__ = ["GAP", "MODE_KEYS", "build_modes", "mix_profiles"]
