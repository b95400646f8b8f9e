"""One motor-reducer pair on one axis: the full exact result (``mdsel evaluate``)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from mdsel.model.limits import MARGIN_COLUMNS
from mdsel.model.pair import MOTOR_KEYS, REDUCER_KEYS, vendor_figures
from mdsel.pairs.evaluate import evaluate_pairs, gather, violations
from mdsel.pairs.verdict import add_verdicts
from mdsel.results import (
    AxisLoad,
    Braking,
    EnergyTerms,
    PairResult,
    VendorFigures,
    Violation,
    py,
)
from mdsel.select.answer import answer, axis_answer
from mdsel.select.bom import with_braking
from mdsel.select.braking import axis_dc_link
from mdsel.select.problem import AxisProblem, require


def axis_summary(profile, motors=None) -> AxisLoad:
    """Load figures of one axis; β_lim = ω_m,n/ω_l,RMS for each rated speed of ``motors``."""
    lim = None
    if motors is not None:
        speeds = np.unique(motors["omega_n_rad_s"].to_numpy())
        with np.errstate(divide="ignore"):  # a standing load (ω_l ≡ 0): no limit, inf
            lims = speeds / profile.omega_l_rms  # β_lim = ω_m,n / ω_l,RMS (Sec. 4.1)
        lim = float(lims[0]) if lims.size == 1 else tuple(float(x) for x in lims)
    return AxisLoad(
        cycle_time_s=profile.t_c,
        omega_l_rms_rad_s=profile.omega_l_rms,
        omega_l_peak_rad_s=float(np.abs(profile.omega_l).max()),
        L_rms_Nm=profile.L_rms,
        L_peak_Nm=float(np.abs(profile.L).max()),
        E_m_J=profile.E_m,
        samples=profile.n,
        source=profile.source,
        beta_speed_limit=lim,
    )


def evaluate_pair(problem: AxisProblem, motor: str, reducer: str) -> PairResult:
    """Exact evaluation of one pair on one axis.

    Parameters
    ----------
    problem : the axis, its candidates and settings (e.g.
        ``load_case(path).axis_problem(name)``)
    motor, reducer : catalog names (``direct`` for direct drive); close misspellings are
        suggested in the error

    Returns
    -------
    :class:`~mdsel.results.PairResult` (SI, names as the paper's)
    """
    require(problem, AxisProblem, "evaluate_pair")
    ax, cand, settings = problem.axis, problem.candidates, problem.settings
    im, ir = cand.motor_index(motor), cand.reducer_index(reducer)
    res = evaluate_pairs(ax.profile, cand.motors, cand.reducers, [im], [ir], settings)
    add_verdicts(res, ax.profile, cand, settings, [im], [ir])  # within estimate error?
    r = {str(k): py(v) for k, v in res.iloc[0].items()}
    m_par = gather(cand.motors, MOTOR_KEYS, [im])
    r_par = gather(cand.reducers, REDUCER_KEYS, [ir])
    vendor = {k: float(v[0]) for k, v in vendor_figures(ax.profile, m_par, r_par, settings).items()}
    mrow = cand.motors.iloc[im]
    with np.errstate(divide="ignore"):  # ω_l ≡ 0: no speed limit on β (inf, null in JSON)
        lim = float(mrow["omega_n_rad_s"] / ax.profile.omega_l_rms)
    return PairResult(
        case=problem.name,
        axis=ax.name,
        load=replace(axis_summary(ax.profile), beta_speed_limit=lim),
        motor=str(cand.motors.index[im]),
        motor_family=str(mrow["family"]),
        inverter=str(mrow["inverter"]),
        reducer=str(cand.reducers.index[ir]),
        M_n_Nm=float(mrow["M_n_Nm"]),
        **{k: r[k] for k in PAIR_RESULT_COLUMNS},
        inertia_ratio_max=settings.inertia_ratio_max,
        regeneration=settings.regeneration,
        thermal=settings.thermal,
        energy=EnergyTerms(
            total_J=r["energy_J"],
            load_J=r["E_load_J"],
            reducer_J=r["E_reducer_J"],
            inertia_damping_J=r["E_inertia_J"],
            copper_J=r["E_copper_J"],
            iron_J=r["E_iron_J"],
            inverter_J=r["E_inverter_J"],
            braking_J=r["E_braking_J"],
        ),
        feasible=bool(r["feasible"]),
        margins={c[len("margin_") :]: r[c] for c in MARGIN_COLUMNS.values() if c in r},
        violations=tuple(Violation(**v) for v in violations(r)),
        estimated=tuple(cand.estimated(im, ir)),
        unchecked=tuple(cand.unchecked(ir)),
        cycle_rate_note=cycle_rate_note(cand, ir, ax.profile.t_c),
        vendor=VendorFigures(**vendor),
        answer=with_braking(
            answer([axis_answer(ax.name, r, cand, settings.thermal, "the pair asked for")]),
            Braking((axis_dc_link(ax.name, ax.profile, cand, r, settings, problem.braking),)),
            problem.braking,
        ),
        verdict=str(r["verdict"]),
    )


def cycle_rate_note(cand, ir: int, t_c: float) -> str | None:
    """In words, when the axis cycles faster than the rate the gearbox sheet rates T2B for
    (sidecar ``ratings.max_cycles_per_hour``): the peak check is then not conservative."""
    fam = cand.reducers["family"].iloc[ir]
    cat = cand.reducer_families.get(fam)
    cph = (cat.meta.get("ratings") or {}).get("max_cycles_per_hour") if cat else None
    rate = 3600.0 / t_c
    if cph is None or rate <= cph:
        return None
    return (
        f"T2B of {fam} is rated for at most {cph:g} cycles per hour and this axis runs "
        f"{rate:.3g}: the peak check is not conservative (the maker's shock factor for "
        "faster cycling is not applied; the sheet does not print it)"
    )


# result columns of the pair model a PairResult carries under the same name
PAIR_RESULT_COLUMNS = (
    "beta", "M_rms_Nm", "omega_m_rms_rad_s", "M_lim_Nm", "M_peak_Nm", "M_max_capped_Nm",
    "I_peak_A", "omega_m_peak_rad_s", "omega_m_max_rad_s", "P_loss_mean_W", "P_star_W",
    "mass_kg", "inertia_ratio", "L_peak_Nm", "M_out_peak_lim_Nm", "L_rating_Nm",
    "M_out_cont_Nm", "omega_in_max_rad_s", "omega_m_mean_rad_s", "omega_in_n_rad_s",
)  # fmt: skip

__all__ = ["axis_summary", "cycle_rate_note", "evaluate_pair"]
