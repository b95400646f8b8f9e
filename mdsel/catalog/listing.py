"""What each shipped catalog holds (``mdsel catalog list``): kind, maker, series, rows,
how many values are estimated after completion. Apart from :mod:`mdsel.catalog.shipped`
(where the files are), which completion itself reads."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from mdsel.catalog.completion import complete_inverters, complete_motors, complete_reducers
from mdsel.catalog.io import load_catalog, read_sidecar
from mdsel.catalog.shipped import shipped_dir
from mdsel.exceptions import CatalogError


@dataclass(frozen=True)
class ShippedCatalog:
    """One shipped family: ``name`` (path under the folder, no suffix), ``kind``, ``rows``
    (components, or None where it does not load), ``source`` (the sidecar's, one line),
    ``problem`` (why it does not load or complete, or None), ``manufacturer``, ``series``
    and ``estimated`` (values filled by a completion rule or estimated by the importer,
    after completion; None where it does not complete)."""

    name: str
    kind: str
    rows: int | None
    source: str
    problem: str | None
    path: Path
    manufacturer: str = ""
    series: str = ""
    estimated: int | None = None


def shipped_catalogs() -> list[ShippedCatalog]:
    """Every shipped family (``*.csv`` with its sidecar, subfolders included), by name."""
    complete = {"motor": complete_motors, "reducer": complete_reducers,
                "inverter": complete_inverters}  # fmt: skip
    base = shipped_dir()
    out = []
    for path in sorted(base.rglob("*.csv")):
        name = path.relative_to(base).with_suffix("").as_posix()
        try:
            meta = read_sidecar(path)
        except CatalogError as exc:
            out.append(ShippedCatalog(name, "?", None, "", str(exc), path))
            continue
        source = " ".join(str(meta.get("source", "")).split())
        rows = estimated = problem = None
        try:
            cat = load_catalog(path)
            rows = len(cat.data)
            cat = complete.get(cat.kind, lambda c: c)(cat)
            estimated = int(
                cat.prov.astype(str).map(lambda p: p.startswith("estimated:")).sum().sum()
            )
        except CatalogError as exc:
            problem = str(exc)
        out.append(ShippedCatalog(
            name, str(meta["kind"]), rows, source, problem, path,
            str(meta.get("manufacturer", "")), str(meta.get("series", "")), estimated,
        ))  # fmt: skip
    return out


def format_shipped(cats: list[ShippedCatalog], width: int = 40) -> str:
    """A text table of ``cats``: name, kind, maker, series, rows, estimated values, source
    (cut to ``width``)."""
    if not cats:
        return f"no shipped catalogs found in {shipped_dir()}"
    w = max(len(c.name) for c in cats)
    wm = min(20, max(len(c.manufacturer) for c in cats))
    ws = min(24, max(len(c.series) for c in cats))
    lines = [
        f"catalogs shipped in {shipped_dir()}",
        f"{'name':<{w}}  {'kind':<8}  {'maker':<{wm}}  {'series':<{ws}}  {'rows':>4}  "
        f"{'est.':>5}  source",
        "-" * (w + wm + ws + 33 + width),
    ]
    for c in cats:
        rows = str(c.rows) if c.rows is not None else "-"
        est = str(c.estimated) if c.estimated is not None else "-"
        src = c.source if len(c.source) <= width else c.source[: width - 1] + "…"
        series = c.series if len(c.series) <= ws else c.series[: ws - 1] + "…"
        lines.append(
            f"{c.name:<{w}}  {c.kind:<8}  {c.manufacturer[:wm]:<{wm}}  {series:<{ws}}  {rows:>4}  "
            f"{est:>5}  {src}"
        )
        if c.problem:
            lines.append(f"{'':<{w}}  not usable: {c.problem}")
    return "\n".join(lines)


__all__ = ["ShippedCatalog", "format_shipped", "shipped_catalogs"]
