"""Exceptions of mdsel. Each subclasses a built-in so callers can catch either.

The CLI maps them to exit codes (see ``docs/errors.md``):

=====================  ====  ==============================================
class                  code  raised for
=====================  ====  ==============================================
``InputError``         2     generic bad input (base of the next three)
``CatalogError``       3     a catalog file: columns, units, values, rows
``CaseError``          4     a case file: keys, names, settings
``ProfileError``       5     a load profile: time, periodicity, NaN
``InfeasibleError``    6     nothing feasible (no pair, no unit, no optimum)
``SolverError``        7     a solver failed or did not converge
``OutputError``        8     an output path mdsel cannot or may not write
=====================  ====  ==============================================
"""

from __future__ import annotations


class MdselError(Exception):
    """Base of every mdsel error; ``exit_code`` is what the CLI returns.

    Attributes
    ----------
    exit_code : int
        The CLI's exit status for this error (docs/errors.md).
    """

    exit_code = 1


class InputError(MdselError, ValueError):
    """Bad user input. ``where`` names the file and row/key."""

    exit_code = 2

    def __init__(self, message: str, where: str | None = None):
        self.where = where
        super().__init__(f"{where}: {message}" if where else message)


class CatalogError(InputError):
    exit_code = 3


class CaseError(InputError):
    exit_code = 4


class ProfileError(InputError):
    exit_code = 5


class OutputError(InputError):
    """An output path (``--out``, ``--plot``) that mdsel cannot or may not write to."""

    exit_code = 8


class InfeasibleError(MdselError, RuntimeError):
    exit_code = 6


class SolverError(MdselError, RuntimeError):
    """A solver failed; ``status`` is the solver's own status string."""

    exit_code = 7

    def __init__(self, message: str, status: str | None = None):
        self.status = status
        super().__init__(f"{message} (solver status: {status})" if status else message)


__all__ = [
    "CaseError",
    "CatalogError",
    "InfeasibleError",
    "InputError",
    "MdselError",
    "OutputError",
    "ProfileError",
    "SolverError",
]
