"""mdsel: pick the motor, gearbox and drive of servo axes from makers' catalogs.

One axis::

    import mdsel
    case = mdsel.load_case("cases/winch_phase_2000.yaml")
    res = mdsel.solve_axis(case.axis_problem())   # -> mdsel.AxisResult
    res                      # the answer box: parts, energy per cycle, % of each limit
    res.answer.to_frame()    # the same as a table, one row per check
    res.to_frame()           # every catalog pair scored

A whole machine (the fewest distinct units, the trade-off, a shared DC bus)::

    res = mdsel.solve_machine(mdsel.load_case("cases/ima.yaml").machine_problem())
    res.fewest_units.assignment, res.to_dict()    # to_dict() is the CLI's --json

One pair, with the figures of a maker's sizing sheet (``res.vendor``)::

    res = mdsel.evaluate_pair(case.axis_problem(), "U307F30", "R6")

Charts (matplotlib figures)::

    curves = mdsel.pair_curves(case.axis_problem(), "U307F30", "R6")
    mdsel.torque_speed_chart(curves), mdsel.cycle_chart(curves)

Every quantity is SI and its name carries its unit (``energy_J``, ``M_rms_Nm``). The
symbols and headers are explained in docs/glossary.md; case files in docs/case_format.md.
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

# the names are imported lazily, on first use: ``import mdsel`` (and ``mdsel --help``) stays
# light; this module sits at the top layer (docs/architecture.md), no module imports it
_EXPORTS = {
    # cases and profiles
    "load_case": "mdsel.case",
    "Case": "mdsel.case",
    "Profile": "mdsel.load.profile",
    # what the library solves (a case builds them; a script may build its own)
    "Axis": "mdsel.select.problem",
    "AxisProblem": "mdsel.select.problem",
    "MachineProblem": "mdsel.select.problem",
    "OptimizerCfg": "mdsel.select.problem",
    "Candidates": "mdsel.pairs.candidates",
    "build_candidates": "mdsel.pairs.candidates",
    # the pair model and its checks
    "EvalSettings": "mdsel.model.pair",
    "score_pairs": "mdsel.model.pair",
    "LIMITS": "mdsel.model.limits",
    "Limit": "mdsel.model.limits",
    # stage 1, stage 2, machines, pools
    "build_problem": "mdsel.continuous.problem",
    "ContinuousProblem": "mdsel.continuous.problem",
    "MultistartResult": "mdsel.continuous.multistart",
    "evaluate_pairs": "mdsel.pairs.evaluate",
    "evaluate_pair": "mdsel.select.pair",
    "solve_axis": "mdsel.select.axis",
    "solve_machine": "mdsel.select.machine",
    "machine_demand": "mdsel.select.machine",
    "design_pool": "mdsel.assign.pool",
    "MachineDemand": "mdsel.assign.pool",
    "PoolResult": "mdsel.assign.pool",
    # typed results
    "OBJECTIVES": "mdsel.results",
    "AxisLoad": "mdsel.results",
    "AxisResult": "mdsel.results",
    "CommercialUnit": "mdsel.results",
    "CommonUnit": "mdsel.results",
    "EnergyTerms": "mdsel.results",
    "Failure": "mdsel.results",
    "FewestUnits": "mdsel.results",
    "MachineAxis": "mdsel.results",
    "MachineResult": "mdsel.results",
    "Optimum": "mdsel.results",
    "PairRecord": "mdsel.results",
    "PairResult": "mdsel.results",
    "Sensitivity": "mdsel.results",
    "SharedBus": "mdsel.results",
    "StageOneFailure": "mdsel.results",
    "StartRecord": "mdsel.results",
    "TradeoffPoint": "mdsel.results",
    "Violation": "mdsel.results",
    # charts (matplotlib figures) and the arrays behind them
    "pair_curves": "mdsel.select.curves",
    "map_grid": "mdsel.select.curves",
    "torque_speed_chart": "mdsel.report.charts",
    "cycle_chart": "mdsel.report.charts",
    "tradeoff_chart": "mdsel.report.charts",
    "pareto_chart": "mdsel.report.charts",
    "objective_map": "mdsel.report.plots",
    # the answer box
    "Answer": "mdsel.results",
    "AxisAnswer": "mdsel.results",
    "Check": "mdsel.results",
    "Part": "mdsel.results",
    "VendorFigures": "mdsel.results",
    # errors
    "MdselError": "mdsel.exceptions",
}

__all__ = ["__version__", *_EXPORTS]


def __getattr__(name: str):
    if name in _EXPORTS:
        # results show their answer box (repr, notebook HTML) once the formatter is loaded
        importlib.import_module("mdsel.report.answer")
        value = getattr(importlib.import_module(_EXPORTS[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'mdsel' has no attribute {name!r}")


def __dir__():
    return sorted(__all__)
