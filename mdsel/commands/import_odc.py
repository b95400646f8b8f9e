"""``mdsel catalog import-odc DIR --out OUT``: open drive-train catalogue tables to mdsel
catalogs, written safely."""

from __future__ import annotations

from pathlib import Path

from mdsel.catalog.odc import import_odc, write_odc
from mdsel.commands import Outcome
from mdsel.outdir import check_folder, write_folder


def run(args) -> Outcome:
    """Import the catalogue folder ``args.dir`` and write the families into ``args.out``.

    ``args.out`` is written like ``import-mgdb --out`` (:mod:`mdsel.outdir`): a new folder,
    or one mdsel wrote before; nothing half-written is left behind.

    Parameters
    ----------
    args : argparse.Namespace
        ``dir`` (the catalogue folder, holding ``<maker>/<table>.csv`` with sidecars) and
        ``out`` (path).

    Returns
    -------
    Outcome
        The import summary (per table: rows, families; tables skipped and why) and the
        number of files written, exit 0.
    """
    out = check_folder(args.out)  # before any work; checked again when it is written
    cats, report = import_odc(args.dir)
    written: list[Path] = []
    write_folder(out, lambda b: written.extend(write_odc(cats, out, sink=b.write)), "import-odc")
    return Outcome(f"{report.summary()}\nwrote {len(written)} files to {Path(args.out)}")


__all__ = ["run"]
