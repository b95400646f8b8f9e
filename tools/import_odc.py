"""Regenerate ``catalogs/odc/`` from ``data/odc/`` (issue 19).

Same as ``mdsel catalog import-odc data/odc --out catalogs/odc``; ``tests/catalog/test_odc.py``
fails when the shipped files differ from a fresh import.

    python tools/import_odc.py
"""

from __future__ import annotations

import sys
from pathlib import Path

from mdsel.cli import main

ROOT = Path(__file__).resolve().parents[1]

if __name__ == "__main__":
    sys.exit(
        main(["catalog", "import-odc", str(ROOT / "data/odc"), "--out", str(ROOT / "catalogs/odc")])
    )
