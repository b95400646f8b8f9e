"""Draws of the estimated catalog values from their completion laws' error distributions.

Every value a completion rule fills carries ``estimated:<rule>(<what>)``. An uncertainty
sample multiplies each such value by ``exp(σ z)``, z ~ N(0, 1), with σ the rule's scatter
(the standard deviation of its log error), and re-runs the completion: whatever the rules
and the paper's equations derive from an estimate (P*, I_0, k_f1, the inverter assigned to
a motor …) follows the drawn value (:data:`mdsel.catalog.io.ESTIMATE_DRAW`).

σ comes from the completion law's leave-one-out scatter (``mdsel.catalog.laws.scatter``)
where the law has one. Until every rule is such a law, the interim bands of
:data:`INTERIM_BANDS` apply, matched on the rule text; each is a documented multiplicative
1-σ factor taken from the spreads in docs/datasheet_families.md. A value whose rule has no
band (a convention such as d_r = 3/2, or "mass not published") is held at its estimate and
listed as such in the study's result: never silently treated as certain.

The draw of one value depends only on (seed, sample, family, column, rule, component), not
on the order in which completion fills values nor on which worker runs the sample.
"""

from __future__ import annotations

import contextlib
import math
import zlib
from dataclasses import dataclass, field

import numpy as np

from mdsel.catalog.io import ESTIMATE_DRAW, Catalog

# (text in the rule's provenance, 1-σ multiplicative factor, why, drawn part) — first
# match wins. Drawn part "excess over M_n_Nm": the factor applies to value − M_n (a stall
# torque stays above the rated one); otherwise to the value itself.
INTERIM_BANDS: tuple[tuple[str, float, str, str | None], ...] = (
    ("R from footnote 5", 2.0, "footnote 5 read backwards is ill-conditioned for small motors: "
     "P* 6-37 W against 68-118 W on real sheets (DESIGN.md, datasheet_families.md)", None),
    ("k_m-mass law", 1.35, "k_m scatter x1.16 across makes; R goes with k_m^-2", None),
    ("k_m law", 1.35, "k_m scatter x1.16 across makes; R goes with k_m^-2", None),
    ("M_0=10/7.9", 1.5, "one motor (SH100/30) gives the stall ratio 1.27; its excess "
     "over 1 drawn x1.5 (1.18-1.40 at 1 sigma)", "M_n_Nm"),
    ("M_max=3", 1.12, "M_max/M_n of 40 datasheet motors: 2.42-3.51", None),
    ("n_max=2", 1.25, "n_max/n_n of real families: 1.33-2.0", None),
    ("mass-inertia law", 1.22, "mass-size scatter x1.22 (TECO + Siemens)", None),
    ("k_f1/mass", 1.5, "iron loss per mass: no sheet to validate it", None),
    ("iron loss of ELAU", 1.5, "iron-loss power law over one family, not validated", None),
    ("k_t1 w_n", 1.10, "k_t1 omega_n product over one family", None),
    ("k_t2 I_n/k_t1", 1.5, "torque-constant drop: 0.11-0.17 on the sheets that measure it", None),
    ("k_t1=k_T", 1.05, "(M_n/I_n)/k_T = 0.91 +-5 % on real sheets", None),
    ("same winding as Table 6", 1.05, "forced and self-cooled windings taken as identical", None),
)  # fmt: skip


def _band(provenance: str) -> tuple[float, str, str | None] | None:
    for text, factor, why, part in INTERIM_BANDS:
        if text in provenance:
            return math.log(factor), why, part
    return None


def interim_band(provenance: str) -> tuple[float, str] | None:
    """(σ of the log error, why) of an ``estimated:`` provenance by :data:`INTERIM_BANDS`."""
    b = _band(provenance)
    return None if b is None else (b[0], b[1])


def law_sigma(provenance: str) -> tuple[float, str] | None:
    """σ of a completion law's leave-one-out log error, where the rule is such a law."""
    try:
        from mdsel.catalog import laws
    except ImportError:  # the laws module is not in this version: interim bands only
        return None
    name = provenance[len("estimated:") :].split("(", 1)[0]
    if name not in getattr(laws, "LAWS", {}):
        return None
    return float(laws.scatter(name)), f"leave-one-out scatter of law {name}"


def sigma_of(provenance: str) -> tuple[float, str] | None:
    return law_sigma(provenance) or interim_band(provenance)


@dataclass
class Draw:
    """The callable behind :data:`ESTIMATE_DRAW` for one sample; records what it drew."""

    seed: int
    sample: int
    attempt: int = 0  # > 0: a redraw after a draw that failed the catalog's checks
    drawn: dict[str, str] = field(default_factory=dict)  # rule -> why (its σ's source)
    held: set[str] = field(default_factory=set)  # rules without a band: held at the estimate

    def __call__(self, cat: Catalog, column: str, values, provenance: str):
        rule = provenance[len("estimated:") :]
        band = sigma_of(provenance)
        if band is None or band[0] == 0:
            self.held.add(rule)
            return values
        sigma, why = band
        self.drawn[rule] = f"sigma_log {sigma:.3g}: {why}"
        v = np.broadcast_to(np.asarray(values, dtype=float), (len(cat.data),))
        z = np.array([self._normal(cat.family, column, rule, name) for name in cat.names])
        b = _band(provenance)
        part = b[2] if b is not None and law_sigma(provenance) is None else None
        if part is not None and part in cat.data:
            base = cat.data[part].to_numpy(float)
            return base + (v - base) * np.exp(sigma * z)
        return v * np.exp(sigma * z)

    def _normal(self, family: str, column: str, rule: str, name: str) -> float:
        key = zlib.crc32(f"{family}|{column}|{rule}|{name}".encode())
        return float(
            np.random.default_rng([self.seed, self.sample, self.attempt, key]).standard_normal()
        )


@contextlib.contextmanager
def drawn_estimates(draw: Draw | None):
    """Within the block, completion fills estimated values through ``draw`` (None: nominal)."""
    token = ESTIMATE_DRAW.set(draw)
    try:
        yield draw
    finally:
        ESTIMATE_DRAW.reset(token)


__all__ = ["INTERIM_BANDS", "Draw", "drawn_estimates", "interim_band", "law_sigma", "sigma_of"]
