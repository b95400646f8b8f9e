"""The arrays the charts of one pair draw: its torque–speed envelope and its cycle.

Gathers the catalog rows and the axis profile of a problem and calls the model
(:mod:`mdsel.model.envelope`); the scalars (RMS point, peak, margins, braking energy) are
those of :func:`mdsel.select.pair.evaluate_pair`, so a chart shows the checked numbers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mdsel.model.envelope import continuous_envelope, pair_cycle, peak_envelope
from mdsel.model.limits import scaled_margins
from mdsel.model.pair import VOLTAGE_KEYS
from mdsel.model.voltage import voltage_torque
from mdsel.results import PairResult
from mdsel.select.pair import evaluate_pair
from mdsel.select.problem import AxisProblem


@dataclass(frozen=True)
class PairCurves:
    """One pair on one axis: envelope over speed, samples over the cycle, checked figures."""

    omega_grid_rad_s: np.ndarray
    M_motor_Nm: np.ndarray  # motor peak torque over speed (NaN beyond n_max)
    M_inverter_Nm: np.ndarray  # torque the inverter's peak current gives
    M_lim_Nm: np.ndarray  # continuous-service curve, Eq. 20
    omega_n_rad_s: float  # rated speed: M_lim is known up to here (Eq. 19-20)
    cycle: dict  # t, theta_l, omega_l, L, omega_m, M, I, P_el, ... (arrays over t)
    summary: PairResult  # evaluate_pair's result (M_rms_Nm, M_lim_Nm, margins, energy_J, ...)
    # voltage-limited peak torque M_v(ω), motoring (mdsel.model.voltage; beyond the paper);
    # None where the motor or its drive gives no envelope (the check is unchecked)
    M_voltage_Nm: np.ndarray | None = None
    V_DC_V: float = float("nan")  # the DC link it is drawn for [V]

    @property
    def peak_point(self) -> tuple[float, float]:
        """(ω_m, M) at the sample of largest |M|."""
        i = int(np.nanargmax(np.abs(self.cycle["M"])))
        return float(self.cycle["omega_m"][i]), float(self.cycle["M"][i])


def pair_curves(problem: AxisProblem, motor: str, reducer: str, n: int = 200) -> PairCurves:
    """Curves of ``motor`` + ``reducer`` (names or paper labels) on the axis of ``problem``,
    over ``n`` speeds.

    Parameters
    ----------
    problem : AxisProblem
        The axis, its candidates and settings.
    motor, reducer : str
        Catalog names (``direct``: direct drive).
    n : int
        Speeds of the limit curves.

    Returns
    -------
    PairCurves
        The pair's result, its limit curves and its cycle (SI), for the chart functions.
    """
    summary = evaluate_pair(problem, motor, reducer)
    cand = problem.candidates
    m = cand.motors.iloc[cand.motor_index(motor)]
    r = cand.reducers.iloc[cand.reducer_index(reducer)]
    prof = problem.axis.profile
    keys = ("J_m_kgm2", "d_m", "k_t1", "k_t2", "R_ohm", "d_r", "k_f1", "k_f2", "k_i0", "k_i1",
            "k_i2")  # fmt: skip
    params = {k: float(m[k]) if k in m else np.nan for k in keys}
    params["d_m"] = float(np.nan_to_num(params["d_m"]))  # no damping given: none
    red = {k: float(r[k]) for k in ("beta", "J_r_kgm2", "eta_dir", "eta_inv")}
    cycle = pair_cycle(prof.t, prof.omega_l, prof.omega_l_dot, prof.L, params, red)
    w_top = float(m["omega_max_rad_s"])
    w_cycle = float(np.abs(cycle["omega_m"]).max())
    w_end = 1.05 * (w_top if np.isfinite(w_top) else w_cycle)
    grid = np.linspace(0.0, max(w_end, 1.05 * w_cycle), n)
    peak = peak_envelope(
        grid, float(m["M_max_Nm"]), w_top, float(m["I_inv_max_A"]), params["k_t1"], params["k_t2"]
    )
    M_lim = continuous_envelope(
        grid, float(m["P_star_W"]), params["R_ohm"], params["d_r"], params["k_f1"],
        params["k_f2"], params["k_t1"], params["k_t2"],
    )  # fmt: skip
    volt = {k: float(m[k]) if k in m else np.nan for k in VOLTAGE_KEYS}
    M_v = voltage_torque(grid, volt["k_e_Vs_rad"], volt["R_ohm"], volt["L_H"], volt["pole_pairs"],
                         volt["V_DC_V"], params["k_t1"], params["k_t2"],
                         float(m["M_max_eff_Nm"]))  # fmt: skip
    return PairCurves(
        M_voltage_Nm=None
        if np.isnan(M_v).all()
        else np.where(np.isnan(peak["M_motor"]), np.nan, M_v),
        V_DC_V=volt["V_DC_V"],
        omega_grid_rad_s=grid,
        M_motor_Nm=peak["M_motor"],
        M_inverter_Nm=peak["M_inverter"],
        M_lim_Nm=M_lim,
        omega_n_rad_s=float(m["omega_n_rad_s"]),
        cycle=cycle,
        summary=summary,
    )


def _binding_axis(per_axis: list[dict], check: str, shape) -> np.ndarray:
    """Index of the axis with the smallest margin of ``check`` at each grid point (NaN and
    an axis without that check never bind)."""
    stack = np.stack([a.get(check, np.full(shape, np.inf)) for a in per_axis])
    return np.argmin(np.where(np.isnan(stack), np.inf, stack), axis=0)


def map_grid(prob, n: int = 60) -> dict:
    """A stage-1 problem on an n × n (α, β) grid, for maps: M_n, β, the objective, the
    margins of the machine (min over axes) and of each axis (normalised as in stage 1),
    where it is feasible and, per check, which axis binds.

    Parameters
    ----------
    prob : ContinuousProblem
        A stage-1 problem (``Optimum.problem``).
    n : int
        Points per side of the grid.

    Returns
    -------
    dict
        Arrays of shape (n, n): ``M_n_Nm``, ``beta``, ``objective``, margins, ``feasible``.
    """
    a = prob.motors.grid(n, "log")
    b = np.array([1.0]) if prob.reducers is None else prob.reducers.grid(n, "log")
    A, B = np.meshgrid(a, b, indexing="xy")
    e = prob.evaluate(A.ravel(), B.ravel())
    shape = A.shape
    thermal = prob.settings.thermal
    per_axis = [
        {k: v.reshape(shape) for k, v in scaled_margins([ax], thermal).items()} for ax in e["axes"]
    ]
    margins = {k: v.reshape(shape) for k, v in e["margins"].items()}
    objective = e["objective"].reshape(shape)
    return {
        "M_n_Nm": e["M_n_Nm"].reshape(shape),
        "beta": B,
        "objective": objective,
        "margins": margins,
        # feasible: every check holds and the objective is finite
        "feasible": np.all([m >= 0 for m in margins.values()], axis=0) & np.isfinite(objective),
        "axis_margins": per_axis,
        # per check, the index of the axis whose margin is smallest (binds) at each point
        "binding_axis": {k: _binding_axis(per_axis, k, m.shape) for k, m in margins.items()},
        "axis_names": [p.name for p in prob.profiles],
        "objective_name": prob.objective,
        "direct_drive": prob.reducers is None,
    }


__all__ = ["PairCurves", "map_grid", "pair_curves"]
