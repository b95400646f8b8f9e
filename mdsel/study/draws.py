"""Draws of the estimated catalog values from their typed records.

Every value a completion rule estimates carries an :class:`~mdsel.catalog.estimate.Estimate`
with the 1-σ log scatter of its law or rule (``sigma_log``: for a stored law the RMS of its
leave-one-maker-out log errors, ``mdsel/catalog/laws.json``; for the few rules that are not
laws a documented band set at the rule, ``mdsel/catalog/completion.py``). An uncertainty
sample multiplies each such value by ``exp(σ z)``, z ~ N(0, 1), while completion runs: the
study passes its :class:`Draw` to :func:`mdsel.catalog.completion.complete_motors`
(``draw=``), and ``Catalog.set`` passes every estimate through it, so whatever the rules and
the paper's equations derive from an estimate (P*, I_0, k_f1, the inverter assigned to a
motor …) follows the drawn value. A value computed from another estimate (``follows``) is
not drawn again. A value with no scatter (a convention such as d_r = 3/2, or "mass not
published", or an ``estimated:`` provenance read from a catalog file) is held at its
estimate and listed as such in the study's result: never silently treated as certain.

The draw of one value depends only on (seed, sample, attempt, family, column, rule,
component), not on the order in which completion fills values nor on which worker runs the
sample.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field

import numpy as np

from mdsel.catalog.estimate import Estimate
from mdsel.catalog.io import Catalog


@dataclass
class Draw:
    """One sample's draw of the estimated values; records what it drew and what it held."""

    seed: int
    sample: int
    attempt: int = 0  # > 0: a redraw after a draw that failed the catalog's checks
    drawn: dict[str, str] = field(default_factory=dict)  # rule -> its σ and where it is from
    held: set[str] = field(default_factory=set)  # estimates without a scatter: held

    def __call__(
        self,
        cat: Catalog,
        column: str,
        values,
        records: list[Estimate] | None,
        provenance: str,
    ):
        """``values`` of ``column`` with every drawable record's row drawn."""
        if records is None:  # an estimated provenance without a record: a convention
            self.held.add(provenance[len("estimated:") :])
            return values
        v = np.array(np.broadcast_to(np.asarray(values, dtype=float), (len(cat.data),)))
        for i, (rec, name) in enumerate(zip(records, cat.names, strict=True)):
            if rec.follows:
                continue
            if rec.sigma_log <= 0:
                self.held.add(rec.render()[len("estimated:") :])
                continue
            self.drawn[rec.rule] = f"sigma_log {rec.sigma_log:.3g}: {_basis(rec)}"
            v[i] *= np.exp(rec.sigma_log * self._normal(cat.family, column, rec.rule, name))
        return v

    def _normal(self, family: str, column: str, rule: str, name: str) -> float:
        key = zlib.crc32(f"{family}|{column}|{rule}|{name}".encode())
        return float(
            np.random.default_rng([self.seed, self.sample, self.attempt, key]).standard_normal()
        )


def _basis(rec: Estimate) -> str:
    """Where a record's σ comes from, in words."""
    if rec.median_pct is not None:
        return f"leave-one-maker-out scatter of law {rec.rule} (docs/validation.md)"
    return f"band of rule {rec.rule} ({rec.note})"


__all__ = ["Draw"]
