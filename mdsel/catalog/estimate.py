"""Typed provenance of an estimated catalog value.

A value that a completion rule fills carries an :class:`Estimate`: which law or rule made
it, from which inputs, its stated error (median and 90th percentile of |relative error|,
the larger of the law's leave-one-maker-out and leave-one-frame-out errors), the 1-σ log
scatter an uncertainty study draws it with, and how far outside the law's data it lies. The
provenance string of the catalog (``estimated:…``) is rendered from it
(:meth:`Estimate.render`) and never parsed back: the uncertainty study
(:mod:`mdsel.study.draws`) reads the records.
"""

from __future__ import annotations

from dataclasses import dataclass

DOCS = "docs/validation.md"


def _pct(v: float) -> str:
    """A percentage with two significant digits, never in exponent form (119, 8.9, 0.35)."""
    return f"{v:.0f}" if abs(v) >= 10 else f"{v:.2g}"


@dataclass(frozen=True)
class Estimate:
    """The record behind one estimated value (or one row of them).

    Attributes
    ----------
    rule : str
        The law (``pstar_M0``, see ``mdsel/catalog/laws.json``) or completion rule
        (``phase_u3``) that made the value.
    what : str
        How the value follows from the rule's, in words (``"R by Eq. 16"``); ``""`` for
        the rule's own value.
    inputs : tuple of str
        The catalog columns the rule reads.
    median_pct, p90_pct : float or None
        Stated error: median and 90th percentile of |relative error| [%] (None: none
        measured, e.g. a band set by judgement).
    sigma_log : float
        1-σ of the log error an uncertainty study draws the value with (0: held fixed).
    beyond : float
        Extrapolation factor: 1 inside the law's data range, else how many times beyond
        its nearest end the regressor lies.
    note : str
        What else a reader must know (the class the law was fitted on, a band's reason).
    follows : bool
        Computed by the paper's equations from another estimate of the same rule: an
        uncertainty draw moves that one, and this one follows (it is not drawn again).
    """

    rule: str
    what: str = ""
    inputs: tuple[str, ...] = ()
    median_pct: float | None = None
    p90_pct: float | None = None
    sigma_log: float = 0.0
    beyond: float = 1.0
    note: str = ""
    follows: bool = False

    @property
    def extrapolated(self) -> bool:
        return self.beyond > 1.0 + 1e-9

    def error_words(self) -> str:
        """The stated error, e.g. '±15 % median / 40 % p90 across makers'."""
        if self.median_pct is None:
            return ""
        p90 = f" / {_pct(self.p90_pct)} % p90" if self.p90_pct is not None else ""
        return f"±{_pct(self.median_pct)} % median{p90} across makers"

    def render(self) -> str:
        """The provenance string: ``estimated:[what via ]rule(error; note; range; docs)``
        (the docs reference only where an error or a range is stated)."""
        parts = [p for p in (self.error_words(), self.note) if p]
        if self.extrapolated:
            parts.append(f"extrapolated {_pct(self.beyond)}x beyond the data")
        if self.median_pct is not None or self.extrapolated:
            parts.append(DOCS)
        head = f"{self.what} via {self.rule}" if self.what else self.rule
        return f"estimated:{head}({'; '.join(parts)})"


__all__ = ["DOCS", "Estimate"]
