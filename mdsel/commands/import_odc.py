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

    def fill(bundle) -> None:
        written.extend(write_odc(cats, out, sink=bundle.write, incomplete=False))

    write_folder(out, fill, "import-odc")
    left = sorted(f.split("/", 1)[1] for f in cats if "/" in f)
    note = (f"\nnot written ({len(left)} families no row of which mdsel can complete today): "
            + ", ".join(left)) if left else ""  # fmt: skip
    return Outcome(f"{report.summary()}\nwrote {len(written)} files to {Path(args.out)}{note}")


__all__ = ["run"]
