"""mdsel: optimal selection of the motor-reducer unit of servo axes.

The public API, importable from here::

    import mdsel
    case = mdsel.load_case("cases/ima.yaml")
    res = mdsel.solve_machine(case.machine_problem())   # -> mdsel.MachineResult
    res.common_unit.commercial.motor, res.to_dict(), res.to_frame()

Why ``importlib`` here: the names are re-exported lazily, each module imported on first
access (module ``__getattr__``), because importing them all would load numpy, pandas,
scipy and cvxpy on ``import mdsel`` and on every CLI start, even ``mdsel --help`` (issue
14). It is no plug-in mechanism: ``_EXPORTS`` names fixed modules. This package sits at
the top layer (``docs/architecture.md``): no module of mdsel imports it.
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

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
