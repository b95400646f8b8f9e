"""Case files (YAML): catalogs, axes with their loads, bus settings, objective.

See ``docs/case_format.md``. Paths are resolved relative to the case file. Unknown keys
are errors naming the closest valid key.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import yaml

from mdsel.catalog.io import Catalog, load_catalog
from mdsel.exceptions import CaseError, InputError
from mdsel.keys import check_keys
from mdsel.load.profile import Profile
from mdsel.select.candidates import Candidates, build_candidates
from mdsel.select.evaluate import REGENERATION, THERMAL, EvalSettings

OBJECTIVES = ("energy", "mass", "rms_torque", "rated_torque")
TOP_KEYS = (
    "name",
    "description",
    "catalogs",
    "bus",
    "objective",
    "thermal",
    "axes",
    "axes_from",
    "optimizer",
)
CATALOG_KEYS = ("motors", "reducers", "inverters", "direct_drive", "compatibility", "mgdb")
BUS_KEYS = ("V_DC_V", "f_s_Hz", "regeneration")
OPTIMIZER_KEYS = ("n_starts", "seed", "fit", "grid")
AXIS_KEYS = ("name", "mechanism", "description", "load")


@dataclass
class Axis:
    name: str
    profile: Profile
    mechanism: str = ""


@dataclass
class OptimizerCfg:
    """Stage-1 settings: multistart size, seed, catalog fitting (interpolation | approximation)."""

    n_starts: int = 24
    seed: int = 0
    fit: str = "interpolation"
    grid: int = 60


@dataclass
class Case:
    path: Path
    name: str
    description: str
    candidates: Candidates
    axes: list[Axis]
    settings: EvalSettings
    objective: str = "energy"
    bus: dict = field(default_factory=dict)
    optimizer: OptimizerCfg = field(default_factory=OptimizerCfg)
    motor_families: list[Catalog] = field(default_factory=list)
    reducer_families: list[Catalog] = field(default_factory=list)

    def axis(self, name: str | None) -> Axis:
        if name is None:
            if len(self.axes) != 1:
                names = ", ".join(a.name for a in self.axes)
                raise CaseError(f"the case has {len(self.axes)} axes ({names}); choose one with --axis")
            return self.axes[0]
        for a in self.axes:
            if a.name == name:
                return a
        from mdsel.keys import closest

        raise CaseError(
            f"no axis named {name!r}{closest(name, [a.name for a in self.axes])}", str(self.path)
        )


def _read_yaml(path: Path, error=CaseError):
    if not path.exists():
        raise error("file not found", str(path))
    if not path.is_file():
        raise error("not a file", str(path))
    raw = path.read_bytes()
    if b"\x00" in raw[:4096]:
        raise error("not a text file", str(path))
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise error("not UTF-8 text", str(path)) from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f"line {mark.line + 1}: " if mark else ""
        problem = getattr(exc, "problem", None) or "malformed YAML"
        raise error(f"{line}{problem}", str(path)) from None


def _paths(value, base: Path, where: str) -> list[Path]:
    if value is None:
        return []
    items = value if isinstance(value, list) else [value]
    out = []
    for i, item in enumerate(items):
        if not isinstance(item, str):
            raise CaseError(f"expected a file path, got {item!r}", f"{where}[{i}]")
        p = (base / item).resolve()
        if not p.exists():
            raise CaseError(f"catalog file {item!r} does not exist", where)
        out.append(p)
    return out


def _catalogs(spec: dict, base: Path, where: str):
    check_keys(spec, CATALOG_KEYS, where)
    motors = [load_catalog(p) for p in _paths(spec.get("motors"), base, f"{where}.motors")]
    reducers = [load_catalog(p) for p in _paths(spec.get("reducers"), base, f"{where}.reducers")]
    compat_rows = None
    if spec.get("mgdb") is not None:
        from mdsel.catalog import mgdb

        m = spec["mgdb"]
        check_keys(m, ("dir", "vendors"), f"{where}.mgdb", required=("dir",))
        src = mgdb.resolve_mgdb_dir(m["dir"], base)
        cats = mgdb.import_mgdb(src, m.get("vendors"))
        cats = cats[0] if isinstance(cats, tuple) else cats
        motors += [c for c in cats.values() if c.kind == "motor"]
        reducers += [c for c in cats.values() if c.kind == "reducer"]
        compat_rows = mgdb.compatibility_for(src, m.get("vendors"))
    for kind, cats in (("motor", motors), ("reducer", reducers)):
        for c in cats:
            if c.kind != kind:
                raise CaseError(f"{c.path} is a {c.kind} catalog, listed as {kind}s", where)
    inv = _paths(spec.get("inverters"), base, f"{where}.inverters")
    if len(inv) != 1:
        raise CaseError("give exactly one inverter catalog", f"{where}.inverters")
    inverters = load_catalog(inv[0])
    if inverters.kind != "inverter":
        raise CaseError(f"{inv[0].name} is a {inverters.kind} catalog, not inverters", where)
    direct = spec.get("direct_drive", False)
    if not isinstance(direct, bool):
        raise CaseError(f"direct_drive must be true or false, got {direct!r}", where)
    cand = build_candidates(motors, reducers, inverters, direct)
    comp = spec.get("compatibility")
    if comp is not None or compat_rows is not None:
        from mdsel.catalog.compat import load_compatibility

        src = (base / comp) if comp is not None else compat_rows
        names_r = [n for n in cand.reducers.index]
        mat = load_compatibility(src, list(cand.motors.index), names_r)
        if direct:
            mat[:, names_r.index("direct")] = True
        cand.compat = mat
    return cand, motors, reducers, inverters


def load_case(path: str | Path) -> Case:
    """Read, validate and build a case: completed catalogs, candidates, axis profiles."""
    from mdsel.load.builders import profile_from_spec

    path = Path(path)
    raw = _read_yaml(path)
    where = str(path)
    if not isinstance(raw, dict):
        raise CaseError("expected a mapping at the top level", where)
    check_keys(raw, TOP_KEYS, where, required=("catalogs",))
    base = path.resolve().parent
    cand, motors, reducers, inverters = _catalogs(raw["catalogs"], base, f"{where}: catalogs")

    bus = raw.get("bus") or {}
    check_keys(bus, BUS_KEYS, f"{where}: bus")
    regen = bus.get("regeneration", "net")
    if regen not in REGENERATION:
        raise CaseError(f"regeneration {regen!r} is not one of {', '.join(REGENERATION)}", f"{where}: bus")
    f_s = bus.get("f_s_Hz")
    f_inv = inverters.meta.get("switching_frequency_Hz")
    if f_s is not None and f_inv is not None and float(f_s) != float(f_inv):
        raise CaseError(
            f"f_s_Hz {f_s} does not match the inverter catalog's {f_inv} Hz ({inverters.path.name})",
            f"{where}: bus",
        )
    objective = raw.get("objective", "energy")
    if objective not in OBJECTIVES:
        raise CaseError(f"objective {objective!r} is not one of {', '.join(OBJECTIVES)}", where)
    thermal = raw.get("thermal", "rms_torque")
    if thermal not in THERMAL:
        raise CaseError(f"thermal {thermal!r} is not one of {', '.join(THERMAL)}", where)
    opt = raw.get("optimizer") or {}
    check_keys(opt, OPTIMIZER_KEYS, f"{where}: optimizer")
    optimizer = OptimizerCfg(**opt)
    if optimizer.fit not in ("interpolation", "approximation"):
        raise CaseError("optimizer.fit must be interpolation or approximation", where)

    axes_spec = raw.get("axes")
    if raw.get("axes_from") is not None:
        if axes_spec is not None:
            raise CaseError("give either axes or axes_from, not both", where)
        ap = base / str(raw["axes_from"])
        axes_spec = _read_yaml(ap)
        where_axes = str(ap)
    else:
        where_axes = f"{where}: axes"
    if not isinstance(axes_spec, list) or not axes_spec:
        raise CaseError("axes must be a non-empty list", where_axes)
    axes, seen = [], set()
    for i, a in enumerate(axes_spec):
        w = f"{where_axes}[{i}]"
        check_keys(a, AXIS_KEYS, w, required=("name", "load"))
        name = str(a["name"])
        if name in seen:
            raise CaseError(f"duplicate axis name {name!r}", w)
        seen.add(name)
        try:
            prof = profile_from_spec(a["load"], base_dir=base, where=f"{w}.load", name=name)
        except InputError:
            raise
        axes.append(Axis(name, prof, str(a.get("mechanism", ""))))
    return Case(
        path=path,
        name=str(raw.get("name", path.stem)),
        description=str(raw.get("description", "")),
        candidates=cand,
        axes=axes,
        settings=EvalSettings(regeneration=regen, thermal=thermal),
        objective=objective,
        bus={"V_DC_V": bus.get("V_DC_V"), "f_s_Hz": f_s, "regeneration": regen},
        optimizer=optimizer,
        motor_families=motors,
        reducer_families=reducers,
    )


__all__ = ["OBJECTIVES", "Axis", "Case", "OptimizerCfg", "load_case"]
