"""Regenerate ``catalogs/odc/`` from ``data/odc/`` (issue 19).

The families go to ``catalogs/odc/``, those no row of which mdsel can complete today to
``catalogs/odc/incomplete/`` (a source folder under git, not an ``--out`` bundle: the
command ``mdsel catalog import-odc data/odc --out DIR`` writes the usable families only).
``tests/catalog/test_odc.py`` fails when the shipped files differ from a fresh import.

    python tools/import_odc.py
"""

from __future__ import annotations

import shutil
from pathlib import Path

from mdsel.catalog.odc import import_odc, write_odc

ROOT = Path(__file__).resolve().parents[1]

if __name__ == "__main__":
    out = ROOT / "catalogs/odc"
    cats, report = import_odc(ROOT / "data/odc")
    for old in (*out.glob("*.csv"), *out.glob("*.yaml"), out / "mdsel-manifest.json"):
        old.unlink(missing_ok=True)  # the folder's own files only, all under git
    shutil.rmtree(out / "incomplete", ignore_errors=True)
    written = write_odc(cats, out)
    print(f"{report.summary()}\nwrote {len(written)} files to {out}")
