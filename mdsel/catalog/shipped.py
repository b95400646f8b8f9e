"""The catalogs shipped with mdsel: where they are, and what each one holds.

They live in the top-level ``catalogs/`` folder of the source tree; ``mdsel/catalogs`` links
to it, so the same path works from a checkout and from an installed package (the wheel
carries every ``*.csv`` and ``*.yaml`` under it, see pyproject.toml).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def shipped_dir() -> Path:
    """Folder of the shipped catalogs (inside the installed package, or the checkout)."""
    return Path(str(resources.files("mdsel") / "catalogs"))


def shipped_path(stem: str) -> Path | None:
    """The shipped family file ``<stem>.csv`` (top folder only), or None."""
    path = shipped_dir() / f"{stem}.csv"
    return path if path.is_file() else None


__all__ = ["shipped_dir", "shipped_path"]
