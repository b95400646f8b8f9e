"""The braking lines of the answer box's bill of materials: per bus (an axis on its own
drive, or the machine's shared bus) the braking resistor picked, with its part number, or
in words why none is needed or why it could not be checked; and the supply module where
the case names a supply catalog. Read off the :class:`~mdsel.results.DCLink` the braking
check (:mod:`mdsel.select.braking`) computed; nothing is recomputed here.

"unchecked" is never a kind word for "feasible": a DC link without capacitance or trip
voltage, with no resistor catalog to fall back on, says so.
"""

from __future__ import annotations

from dataclasses import replace

from mdsel.model.braking import RESISTOR_CHECKS
from mdsel.results import Answer, AxisAnswer, Braking, BrakingResistor, DCLink, Part
from mdsel.select.braking import UNCHECKED_WORDS
from mdsel.select.problem import BrakingParts

RESISTOR = "braking resistor"
SUPPLY = "supply"
NOT_COMPUTED = "unchecked: braking was not computed for this unit"
NO_CATALOG = "the case names no braking resistor catalog (catalogs.braking_resistors)"


def _suffices(r: BrakingResistor) -> bool:
    """Every margin given is ≥ 0 and none of the required ones is unchecked (the rule of
    :func:`mdsel.model.braking.resistor_margins`)."""
    m = r.margins
    given = all(v is None or v >= 0 for v in m.values())
    return given and all(m.get(k) is not None for k in RESISTOR_CHECKS)


def _unchecked(r: BrakingResistor) -> str | None:
    """The resistor's checks left unchecked, in words (None when none)."""
    miss = [
        w
        for k, w in UNCHECKED_WORDS.items()
        if r.margins.get(k) is None and not (r.internal and k == "R_min_ohm")
    ]
    return f"unchecked: {'; '.join(miss)}" if miss else None


def _why_none(link: DCLink) -> str:
    """Why no resistor is needed (``resistor_needed`` is False)."""
    if link.dc_link == "no braking":
        return "none needed: the bus never takes power back"
    if link.dc_link == "absorbs every event":
        return "none needed: the DC link absorbs every braking event"
    name = link.supply.name if link.supply is not None else "supply"
    return f"none needed: the regenerative supply {name} feeds the braking back to the line"


def _dc_missing(link: DCLink) -> str:
    """What the DC-link check lacks, in words."""
    miss = [w for w, v in (("capacitance", link.C_DC_F), ("trip voltage", link.V_trip_V))
            if v is None]  # fmt: skip
    return "no " + (" or ".join(miss) if miss else "nominal voltage") + " given"


def _missing(link: DCLink, parts: BrakingParts | None) -> str:
    """No resistor could be picked: none of the catalog suffices, or none is named."""
    cat = parts.resistors if parts is not None else None
    dc = (
        f"the DC link is unchecked ({_dc_missing(link)})"
        if link.dc_link == "unchecked"
        else "the DC link overflows"
    )
    if cat is not None and len(cat):
        return f"NONE suffices: none of the {len(cat)} braking resistors of the catalog ({dc})"
    if link.resistor is not None:  # the drive's internal resistor, too weak
        return f"NOT sufficient: the drive's internal resistor does not suffice; {NO_CATALOG}"
    return f"unchecked: {dc} and {NO_CATALOG}"


def resistor_part(link: DCLink | None, parts: BrakingParts | None) -> Part:
    """The braking-resistor line of one bus."""
    if link is None:
        return Part(RESISTOR, None, None, NOT_COMPUTED)
    if link.resistor_needed is False:
        return Part(RESISTOR, None, None, _why_none(link))
    r = link.resistor
    if r is None or not _suffices(r):
        return Part(RESISTOR, None, None, _missing(link, parts))
    if r.internal:
        drive = r.name.removeprefix("internal (").removesuffix(")")
        note = f"none needed: the drive's internal resistor suffices ({drive})"
        return Part(RESISTOR, None, None, note + (f"; {_unchecked(r)}" if _unchecked(r) else ""))
    family = parts.resistors.family if parts is not None and parts.resistors is not None else None
    return Part(RESISTOR, r.name, family, _unchecked(r))


def supply_part(link: DCLink | None, parts: BrakingParts | None) -> Part | None:
    """The supply-module line of one bus; None where the case names no supply catalog."""
    if parts is None or parts.supply is None:
        return None
    if link is None:
        return Part(SUPPLY, None, None, NOT_COMPUTED)
    if link.supply is None:
        return Part(SUPPLY, None, None, "NONE suffices: no supply module of the catalog covers "
                    "the power drawn")  # fmt: skip
    note = "regenerative: feeds braking back to the line" if link.supply.regenerative else None
    return Part(SUPPLY, link.supply.name, parts.supply.family, note)


def bus_parts(link: DCLink | None, parts: BrakingParts | None) -> tuple[Part, ...]:
    """The braking resistor and, where a supply catalog is named, the supply of one bus."""
    supply = supply_part(link, parts)
    return (resistor_part(link, parts), *((supply,) if supply is not None else ()))


def _axis_with(a: AxisAnswer, link: DCLink | None, parts: BrakingParts | None) -> AxisAnswer:
    kept = tuple(p for p in a.parts if p.role not in (RESISTOR, SUPPLY))
    return replace(a, parts=kept + bus_parts(link, parts))


def with_braking(ans: Answer, braking: Braking | None, parts: BrakingParts | None) -> Answer:
    """``ans`` with each axis's braking resistor (and supply) from ``braking`` (its axes in
    the order of the answer's), and the shared bus's where there is one."""
    links: list[DCLink | None] = list(braking.axes) if braking is not None else []
    links += [None] * (len(ans.axes) - len(links))
    axes = tuple(_axis_with(a, link, parts) for a, link in zip(ans.axes, links, strict=True))
    shared = braking.shared_bus if braking is not None else None
    return replace(
        ans, axes=axes, shared_bus=bus_parts(shared, parts) if shared is not None else None
    )


__all__ = [
    "NOT_COMPUTED", "RESISTOR", "SUPPLY", "bus_parts", "resistor_part", "supply_part",
    "with_braking",
]  # fmt: skip
