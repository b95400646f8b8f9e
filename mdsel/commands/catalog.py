"""``mdsel catalog show/list/check``: load and complete a catalog, hand it to the report."""

from __future__ import annotations

from pathlib import Path

from mdsel.catalog.completion import complete_inverters, complete_motors, complete_reducers
from mdsel.catalog.io import Catalog, load_catalog
from mdsel.catalog.listing import format_shipped, shipped_catalogs
from mdsel.commands import Outcome
from mdsel.report.catalog import catalog_json, catalog_table, check_line
from mdsel.report.jsonout import dumps

COMPLETE = {
    "motor": complete_motors,
    "reducer": complete_reducers,
    "inverter": complete_inverters,
    "braking_resistor": Catalog.copy,  # nothing to complete (nothing selects it yet)
}
"""Catalog kind -> the completion that fills its missing values (``mdsel.catalog``)."""


def completed(path: Path) -> Catalog:
    """The catalog at ``path``, loaded (SI) and completed by its family's rules."""
    cat = load_catalog(path)
    return COMPLETE[cat.kind](cat)


def show(args) -> Outcome:
    """``mdsel catalog show FILE [--json]``: a family with its derived coefficients.

    Parameters
    ----------
    args : argparse.Namespace
        ``file`` (path of the catalog CSV) and ``json`` (bool).

    Returns
    -------
    Outcome
        The table (estimated values starred) or the JSON of every component, exit 0.
    """
    cat = completed(args.file)
    return Outcome(dumps(catalog_json(cat)) if args.json else catalog_table(cat))


def list_shipped(args) -> Outcome:
    """``mdsel catalog list``: the catalogs shipped with mdsel (name, kind, rows, source).

    Parameters
    ----------
    args : argparse.Namespace
        Unused.

    Returns
    -------
    Outcome
        One line per shipped catalog, exit 0.
    """
    return Outcome(format_shipped(shipped_catalogs()))


def check(args) -> Outcome:
    """``mdsel catalog check FILE``: load, validate and complete a catalog.

    Parameters
    ----------
    args : argparse.Namespace
        ``file`` (path of the catalog CSV).

    Returns
    -------
    Outcome
        ``FILE: OK — N kinds, M estimated values``, exit 0; a bad catalog raises
        :class:`~mdsel.exceptions.CatalogError` (exit 3) before.
    """
    return Outcome(check_line(args.file, completed(args.file)))


__all__ = ["COMPLETE", "check", "completed", "list_shipped", "show"]
