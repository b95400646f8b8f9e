"""The commercial pairs of one motor family × reducer family, as the maps show them over
the continuous optimum: on one axis (:func:`family_pairs`) and on a machine, where a pair
is feasible when it drives every axis and its energy is the machine's (Eq. 32,
:func:`common_pairs`)."""

from __future__ import annotations

import pandas as pd

from mdsel.results import AxisResult, Optimum


def map_optimum(res: AxisResult) -> Optimum | None:
    """The stage-1 optimum a map of ``res`` is drawn for: that of the best combination (of
    its segment), else the first that was solved; None when none was."""
    best = res.continuous_optimum
    opts = [o for o in res.continuous_optima if isinstance(o, Optimum)]
    if best is not None:
        same = (
            o
            for o in opts
            if (o.motor_family, o.reducer_family, o.beta_range)
            == (best.motor_family, best.reducer_family, best.beta_range)
        )
        found = next(same, None)
        if found is not None:
            return found
    return opts[0] if opts else None


def family_pairs(pairs: pd.DataFrame, motor_family: str, reducer_family: str | None):
    """The rows of the pair table ``pairs`` of one family combination."""
    sel = (pairs["motor_family"] == motor_family) & (pairs["reducer_family"] == reducer_family)
    return pairs[sel]


def common_pairs(frames, cand, motor_family: str, reducer_family: str | None):
    """Commercial pairs of one family combination over a machine's axes (``frames``: one
    pair table per axis; ``cand``: the candidates): feasible when they drive every axis,
    ``energy_J`` the sum over the axes (Eq. 32). None without frames."""
    if not frames:
        return None
    keys = ["motor", "reducer"]
    mf, rf = cand.motors["family"], cand.reducers["family"]
    sel = [
        f[(f["motor"].map(mf) == motor_family).to_numpy()
          & (f["reducer"].map(rf) == reducer_family).to_numpy()]
        for f in frames
    ]  # fmt: skip
    base = sel[0][[*keys, "M_n_Nm", "beta"]].copy()
    index = pd.MultiIndex.from_frame(base[keys])
    feas = pd.concat([s_.set_index(keys)["feasible"] for s_ in sel], axis=1).all(axis=1)
    base["feasible"] = feas.reindex(index).to_numpy(bool)
    energy = pd.concat([s_.set_index(keys)["energy_J"] for s_ in sel], axis=1)
    base["energy_J"] = energy.sum(axis=1, min_count=len(sel)).reindex(index).to_numpy()  # Eq. 32
    return base


__all__ = ["common_pairs", "family_pairs", "map_optimum"]
