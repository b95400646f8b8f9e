"""``mdsel evaluate``: one motor-reducer pair scored exactly on one axis."""

from __future__ import annotations

from mdsel.case import load_case
from mdsel.commands import Outcome
from mdsel.exceptions import MdselError
from mdsel.report.jsonout import dumps
from mdsel.report.text import pair_summary
from mdsel.select.pair import evaluate_pair


def run(args) -> Outcome:
    """Evaluate ``args.motor`` + ``args.reducer`` on ``args.axis`` of ``args.case``.

    Parameters
    ----------
    args : argparse.Namespace
        ``case`` (path), ``motor``, ``reducer`` (names or paper labels, ``direct``),
        ``axis`` (name or None) and ``json`` (bool).

    Returns
    -------
    Outcome
        The pair's summary (text or JSON), exit code 0; an infeasible pair is a result,
        not an error.
    """
    case = load_case(args.case)
    try:
        res = evaluate_pair(case.axis_problem(args.axis), args.motor, args.reducer)
    except MdselError as exc:
        if getattr(exc, "where", True) is None:  # name the case the motor/reducer is not in
            raise type(exc)(str(exc), str(args.case)) from None
        raise
    return Outcome(dumps(res) if args.json else pair_summary(res, getattr(args, "verbose", False)))


__all__ = ["run"]
