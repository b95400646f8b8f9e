"""``mdsel catalog import-mgdb DIR --out OUT``: MGDB CSVs to mdsel catalogs, written safely."""

from __future__ import annotations

from pathlib import Path

from mdsel.catalog.mgdb import import_mgdb, write_mdsel
from mdsel.commands import Outcome
from mdsel.outdir import check_folder, write_folder


def run(args) -> Outcome:
    """Import the MGDB folder ``args.dir`` and write the catalogs into ``args.out``.

    ``args.out`` is written like ``machine --out`` (:mod:`mdsel.outdir`): a new folder, or
    one mdsel wrote before; built in a temporary sibling and renamed into place, so an
    error or a signal leaves nothing half-written, and no file of the user's is touched.

    Parameters
    ----------
    args : argparse.Namespace
        ``dir`` (the MGDB folder, holding ``<vendor>_motors.csv`` …) and ``out`` (path).

    Returns
    -------
    Outcome
        The import summary (kept, skipped and why, compatible pairs) and the number of
        files written, exit 0.
    """
    out = check_folder(args.out)  # before any work; checked again when it is written
    imp = import_mgdb(args.dir)
    written: list[Path] = []
    write_folder(out, lambda b: written.extend(write_mdsel(imp, out, sink=b.write)), "import-mgdb")
    return Outcome(f"{imp.report.summary()}\nwrote {len(written)} files to {Path(args.out)}")


__all__ = ["run"]
