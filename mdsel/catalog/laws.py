"""Completion laws: stored data, fitted once over the shipped real datasheets.

A catalog that omits a quantity the model needs (R, the stall point, k_f1, n_max, M_max,
mass) gets it from a *law*: a log-log power law ``y = a x^b``, a constant ratio, or the
speed form ``min(r ω_n, c V_DC/k_T)``. The laws are fitted by ``tools/fit_laws.py`` over
every shipped motor that publishes the quantity on its sheet, and stored in
``mdsel/catalog/laws.json`` with, per law and cooling class: parameters, the regressors'
data range, leave-one-maker-out (LOMO) and leave-one-frame-out (LOFO) errors (median and 90th
percentile of |relative error|, bias, LOMO per held-out maker), the motors used and a sha256
of the inputs (a test fails when it is stale against the shipped catalogs). This module
only reads that file: a run never refits.

Each estimated value gets a typed :class:`~mdsel.catalog.estimate.Estimate` with the
law's *stated* error, the larger of LOMO and LOFO (a tag never quotes less than the
cross-maker error), and the extrapolation factor where the regressor lies outside the
law's data (``StoredLaw.estimates``).

MGDB's small DC/BLDC motors (Maxon, Faulhaber) are a class of their own: they never enter
these PMSM servo-motor laws (their completion is in :mod:`mdsel.catalog.mgdb`).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from functools import cache
from importlib import resources

import numpy as np
import pandas as pd

from mdsel.catalog.estimate import Estimate


def _power(p, x):
    return p[0] * np.asarray(x, float) ** p[1]


def _ratio(p, x):
    return p[0] * np.asarray(x, float)


def _speed(p, x):
    x = np.asarray(x, float)
    return np.minimum(p[0] * x[..., 0], p[1] * x[..., 1])


# the law forms by name, as laws.json names them (tools/fit_laws.py fits them)
FORMS: dict[str, Callable] = {"power": _power, "ratio": _ratio, "speed": _speed}
COOLING_WORDS = {"self": "self-cooled", "forced": "forced-cooled (fan or liquid)"}


def cooling_class(cooling: str | None) -> str:
    """The law class of a family's ``cooling``: forced (fan, liquid) or self."""
    return "forced" if cooling in ("forced", "liquid") else "self"


@dataclass(frozen=True)
class StoredLaw:
    """One law of ``laws.json`` for one class: ``y = FORMS[form](params, x)``."""

    name: str
    quantity: str
    formula: str
    form: str
    regressors: tuple[str, ...]
    cooling: str  # "any" (pooled), "self" or "forced"
    params: tuple[float, ...]
    range: dict[str, tuple[float, float]]
    n: int
    makers: dict[str, int]
    classes: dict[str, int]  # motors per cooling class in the data
    errors: dict
    stated: dict
    sigma_log: float
    motors: tuple[tuple[str, str], ...] = field(repr=False)

    def __call__(self, x):
        return FORMS[self.form](self.params, x) * _SCALE.get(self.name, 1.0)

    def beyond(self, x) -> np.ndarray:
        """Extrapolation factor per row: max over the regressors of x/max or min/x, ≥ 1."""
        x = np.asarray(x, float)
        if len(self.regressors) == 1:
            x = x[..., None]
        f = np.ones(x.shape[:-1])
        for k, col in enumerate(self.regressors):
            lo, hi = self.range[col]
            xk = x[..., k]
            with np.errstate(divide="ignore", invalid="ignore"):
                r = np.fmax(xk / hi, lo / xk)
            f = np.fmax(f, np.where(np.isfinite(r), r, 1.0))
        return f

    def note(self, cooling: str | None) -> str:
        """What the tag says about the class: the class fitted, or the pooled data's."""
        if self.cooling != "any":
            return f"{COOLING_WORDS[self.cooling]} fit"
        want = cooling_class(cooling)
        if self.classes.get(want, 0) == 0:
            return f"fitted on no {COOLING_WORDS[want]} motor"
        return ""

    def estimate(self, beyond: float = 1.0, what: str = "", cooling: str | None = None) -> Estimate:
        s = self.stated
        return Estimate(
            rule=self.name,
            what=what,
            inputs=self.regressors,
            median_pct=float(s["median_pct"]),
            p90_pct=float(s["p90_pct"]),
            sigma_log=0.0 if what else self.sigma_log,
            beyond=float(beyond),
            note=self.note(cooling),
            follows=bool(what),
        )

    def estimates(self, x, what: str = "", cooling: str | None = None) -> list[Estimate]:
        """One record per row of ``x`` (its own extrapolation factor); ``what``: a value that
        follows from this law's by the paper's equations (not drawn again)."""
        cache: dict[float, Estimate] = {}
        out = []
        for b in np.atleast_1d(self.beyond(x)).tolist():
            b = round(b, 2) if b > 1.0 + 1e-9 else 1.0
            if b not in cache:
                cache[b] = self.estimate(b, what, cooling)
            out.append(cache[b])
        return out


def _stored(rec: dict) -> StoredLaw:
    return StoredLaw(
        name=rec["name"],
        quantity=rec["quantity"],
        formula=rec["formula"],
        form=rec["form"],
        regressors=tuple(rec["regressors"]),
        cooling=rec["class"]["cooling"],
        params=tuple(rec["params"]),
        range={c: (float(lo), float(hi)) for c, (lo, hi) in rec["range"].items()},
        n=int(rec["n"]),
        makers=dict(rec["makers"]),
        classes=dict(rec.get("classes", {})),
        errors=rec["errors"],
        stated=rec["stated"],
        sigma_log=float(rec["sigma_log"]),
        motors=tuple((str(n), str(m)) for n, m in rec["motors"]),
    )


@cache
def stored() -> dict:
    """``laws.json`` as read (inputs_sha256, laws)."""
    text = (resources.files("mdsel.catalog") / "laws.json").read_text(encoding="utf-8")
    return json.loads(text)


@cache
def _laws() -> dict[tuple[str, str], StoredLaw]:
    return {(r["name"], r["class"]["cooling"]): _stored(r) for r in stored()["laws"]}


def names() -> tuple[str, ...]:
    """The laws' names, in the file's order."""
    return tuple(dict.fromkeys(n for n, _ in _laws()))


def law(name: str, cooling: str | None = None) -> StoredLaw:
    """Law ``name`` for a family of ``cooling`` (its class fit where stored, else pooled);
    ``cooling=None``: the pooled fit."""
    laws = _laws()
    if cooling is not None and (name, cooling_class(cooling)) in laws:
        return laws[(name, cooling_class(cooling))]
    if (name, "any") not in laws:
        raise KeyError(f"unknown law {name!r}; known: {', '.join(names())}")
    return laws[(name, "any")]


def law_table() -> pd.DataFrame:
    """One row per law and class: form, parameters, n, makers, stated and LOMO errors."""
    rows = []
    for (name, cooling), f in _laws().items():
        lomo = f.errors.get("lomo") or {}
        rows.append(
            {
                "law": name,
                "class": cooling,
                "estimates": f.quantity,
                "form": f.formula,
                "params": ", ".join(f"{p:.4g}" for p in f.params),
                "n": f.n,
                "makers": len(f.makers),
                "stated_median_pct": f.stated["median_pct"],
                "stated_p90_pct": f.stated["p90_pct"],
                "lomo_median_pct": lomo.get("median_pct"),
                "sigma_log": f.sigma_log,
            }
        )
    return pd.DataFrame(rows).set_index(["law", "class"])


def scatter(name: str) -> float:
    """sigma_log of the pooled law ``name`` (RMS of its LOMO log errors)."""
    return law(name).sigma_log


# multiplicative factors on laws' predictions, set only inside ``scaled`` (the sensitivity
# tool, tools/ima_sensitivity.py); empty otherwise
_SCALE: dict[str, float] = {}


@contextmanager
def scaled(factors: Mapping[str, float]) -> Iterator[None]:
    """Within the block, law ``name`` predicts ``factor`` × its fit (e.g. exp(±sigma_log)).
    Catalogs completed inside the block carry the scaled values; the tags are unchanged."""
    unknown = set(factors) - set(names())
    if unknown:
        raise KeyError(f"unknown law(s) {sorted(unknown)}; known: {', '.join(names())}")
    old = dict(_SCALE)
    _SCALE.update(factors)
    try:
        yield
    finally:
        _SCALE.clear()
        _SCALE.update(old)


__all__ = [
    "FORMS",
    "StoredLaw",
    "cooling_class",
    "law",
    "law_table",
    "names",
    "scaled",
    "scatter",
    "stored",
]
