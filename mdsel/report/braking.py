"""The "Braking and DC link" section of the axis and machine reports (text, CSV, HTML),
formatted from :class:`mdsel.results.Braking` (computes nothing)."""

from __future__ import annotations

import pandas as pd

from mdsel.report import html as h
from mdsel.report.glossary import NOT_GIVEN
from mdsel.report.text import glossary_table
from mdsel.results import Braking, DCLink

BRAKING_COLUMNS = (
    "bus",
    "P_bus_peak_W",
    "P_bus_mean_W",
    "P_brake_peak_W",
    "P_brake_mean_W",
    "E_event_max_J",
    "E_dc_link_J",
    "dc_link",
    "resistor",
    "supply",
)
"""The columns of the braking table (glossary keys)."""


def _links(b: Braking) -> list[DCLink]:
    return [*b.axes, *([b.shared_bus] if b.shared_bus is not None else [])]


def braking_frame(b: Braking) -> pd.DataFrame:
    """One row per bus (each axis on its drive, then the shared bus): every scalar of
    :class:`~mdsel.results.DCLink`, the resistor's and supply's names and margins spread
    into ``resistor_*`` and ``supply_*`` columns (``braking.csv``)."""
    rows = []
    for link in _links(b):
        d = link.to_dict()
        res, sup = d.pop("resistor", None) or {}, d.pop("supply", None) or {}
        d["drives"] = ", ".join(d["drives"])
        d["resistor"] = res.get("name", "none")
        d["supply"] = sup.get("name", "none")
        for k, v in (res.get("margins") or {}).items():
            d[f"resistor_margin_{k}"] = v
        for k in ("R_ohm", "P_cont_W", "P_max_W"):
            if k in res:
                d[f"resistor_{k}"] = res[k]
        for k, v in (sup.get("margins") or {}).items():
            d[f"supply_margin_{k}"] = v
        if sup:
            d["supply_regenerative"] = sup.get("regenerative")
        rows.append(d)
    return pd.DataFrame(rows)


def _shown(b: Braking) -> tuple[pd.DataFrame, list[str]]:
    """The table shown: no resistor or supply marked as not given; the supply column only
    where the case names a supply catalog."""
    df = braking_frame(b)
    df["resistor"] = df["resistor"].where(df["resistor"] != "none", NOT_GIVEN)
    df["supply"] = df["supply"].where(df["supply"] != "none", NOT_GIVEN)
    keys = [k for k in BRAKING_COLUMNS if k != "supply" or (df["supply"] != NOT_GIVEN).any()]
    return df, keys


def braking_lines(b: Braking | None) -> list[str]:
    """The text section: a table per bus, then each bus's verdict in words."""
    if b is None:
        return []
    df, keys = _shown(b)
    lines = ["", "braking and DC link:", glossary_table(df, keys)]
    lines += [f"  {link.bus}: {link.summary}" for link in _links(b)]
    return lines


def braking_html(b: Braking | None) -> str:
    """The HTML section (same table and words as the text)."""
    if b is None:
        return ""
    df, keys = _shown(b)
    return (
        "<h3>Braking and DC link</h3>"
        + h.table(df, keys)
        + h.paragraphs([f"{link.bus}: {link.summary}" for link in _links(b)])
    )


__all__ = ["BRAKING_COLUMNS", "braking_frame", "braking_html", "braking_lines"]
