"""Stage 2, exact: catalog pairs (motors.iloc[im], reducers.iloc[ir]) scored on one axis
profile by the pair model (:func:`mdsel.model.pair.score_pairs`), as a table."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pandas as pd

from mdsel.model.limits import mark_feasible, violations
from mdsel.model.pair import (
    MOTOR_KEYS,
    REDUCER_KEYS,
    REGENERATION,
    THERMAL,
    EvalSettings,
    ProfileLike,
    limit_columns,
    score_pairs,
)

DEFAULT_SETTINGS = EvalSettings()


def gather(frame: pd.DataFrame, keys, idx) -> dict:
    """Columns ``keys`` of ``frame`` at rows ``idx`` as float arrays (NaN where absent)."""
    return {
        k: frame[k].to_numpy(dtype=float)[idx] if k in frame else np.full(len(idx), np.nan)
        for k in keys
    }


# the energy figures of a pair (Eq. 27 and its split, the mean losses of the loss check)
ENERGY_COLUMNS = ("energy_J", "E_load_J", "E_reducer_J", "E_inertia_J", "E_copper_J",
                  "E_iron_J", "E_inverter_J", "E_braking_J", "P_loss_mean_W")  # fmt: skip


def mark_not_computed(res: pd.DataFrame) -> pd.DataFrame:
    """``res`` with the energy figures of infeasible pairs that have no finite value (±inf
    where no current gives the torque) as NaN: one mark of "not computed" in every table
    (a CSV cell then reads empty, with its reason)."""
    if "feasible" not in res:
        return res
    bad = ~res["feasible"].to_numpy(bool)
    for c in ENERGY_COLUMNS:
        if c in res:
            v = res[c].to_numpy(float)
            res[c] = np.where(bad & np.isinf(v), np.nan, v)
    return res


def evaluate_pairs(
    profile: ProfileLike,
    motors: pd.DataFrame,
    reducers: pd.DataFrame,
    im: npt.ArrayLike,
    ir: npt.ArrayLike,
    settings: EvalSettings = DEFAULT_SETTINGS,
    keep_power: bool = False,
) -> pd.DataFrame:
    """Score pairs (motors.iloc[im], reducers.iloc[ir]) exactly on ``profile``.

    Parameters
    ----------
    profile : Profile
        Load at the reducer output over one cycle.
    motors, reducers : DataFrame
        Candidate tables in SI (:class:`mdsel.pairs.candidates.Candidates`).
    im, ir : array_like of int
        Row positions of the pairs' motors and reducers (same length n).
    settings : EvalSettings
        Regeneration mode, thermal criterion, inertia-ratio bound.
    keep_power : bool
        Also return the per-sample electric power of each pair.

    Returns
    -------
    DataFrame
        One row per pair: RMS/peak quantities [N m, A, rad/s], limits, energy terms [J],
        the margin of each check (limit − value, in the check's unit; NaN where the catalog
        gives no such limit) and ``feasible``. With ``keep_power``, the (n, samples) electric
        power in ``out.attrs["P_el"]`` [W] (for the shared-bus energy).
    """
    im = np.asarray(im, dtype=int)
    ir = np.asarray(ir, dtype=int)
    m = gather(motors, MOTOR_KEYS, im)
    r = gather(reducers, REDUCER_KEYS, ir)
    cols = score_pairs(profile, m, r, settings, keep_power)
    P_el = cols.pop("P_el_samples", None)
    res = pd.DataFrame(
        {"motor": motors.index.to_numpy()[im], "reducer": reducers.index.to_numpy()[ir], **cols}
    )
    if keep_power:
        res.attrs["P_el"] = P_el
    return mark_not_computed(res)


__all__ = [
    "ENERGY_COLUMNS",
    "MOTOR_KEYS",
    "REDUCER_KEYS",
    "REGENERATION",
    "THERMAL",
    "EvalSettings",
    "evaluate_pairs",
    "gather",
    "limit_columns",
    "mark_feasible",
    "mark_not_computed",
    "violations",
]
