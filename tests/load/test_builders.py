"""Load specs → profiles: dispatch, key checks, the motion/chain builder."""

import math

import numpy as np
import pytest

from mdsel.exceptions import CaseError, ProfileError
from mdsel.load import builders as bu
from mdsel.load import specs
from mdsel.load.profile import Profile
from mdsel.load.winch import winch_profile

WHERE = "cases/x.yaml: axes[0].load"


def build(spec, base_dir=".", name="ax"):
    return bu.profile_from_spec(spec, base_dir=base_dir, where=WHERE, name=name)


def test_types_and_dispatch_errors():
    assert {"winch", "motion", "csv"} <= set(bu.load_types())
    with pytest.raises(CaseError, match=r"axes\[0\]\.load: missing required key 'type'"):
        build({})
    with pytest.raises(CaseError, match=r"unknown load type 'winhc'; did you mean 'winch'\?"):
        build({"type": "winhc"})
    with pytest.raises(CaseError, match="must be a mapping"):
        build([1, 2])


def test_winch_spec_defaults_and_overrides():
    p = build({"type": "winch", "dt_s": 0.1})
    ref = winch_profile(dt_s=0.1, name="ax")
    assert p.name == "ax" and p.t_c == ref.t_c and p.E_m == pytest.approx(ref.E_m)
    q = build({"type": "winch", "dt_s": 0.1, "drag": "as_printed", "m_wire_kg": 0.0 + 20})
    assert q.E_m < p.E_m and "as_printed" in q.source
    with pytest.raises(
        CaseError, match=r"unknown key 'J_winch_kgm'; did you mean 'J_winch_kgm2'\?"
    ):
        build({"type": "winch", "J_winch_kgm": 0.1})
    with pytest.raises(CaseError, match=r"drag must be one of opposing, as_printed, got 'opposed'"):
        build({"type": "winch", "drag": "opposed"})
    with pytest.raises(CaseError, match="eta_winch must be <= 1"):
        build({"type": "winch", "eta_winch": 1.5})
    with pytest.raises(CaseError, match="r_m must be a finite number"):
        build({"type": "winch", "r_m": "0.15"})


SEGS = [
    {"kind": "rise", "duration_s": 0.05, "stroke_deg": 90.0, "law": "modified_sine"},
    {"kind": "dwell", "duration_s": 0.02},
    {"kind": "return", "duration_s": 0.05, "stroke_rad": math.pi / 2, "law": "poly345"},
]


def test_motion_one_block():
    p = build({"type": "motion", "segments": SEGS, "J_kgm2": 0.02, "eta": 0.9, "C_ext_Nm": 1.0})
    assert isinstance(p, Profile) and p.t_c == pytest.approx(0.12) and p.n >= 2001
    C = 0.02 * p.omega_l_dot + 1.0
    expected = np.where(C * p.omega_l >= 0, C / 0.9, C * 0.9)  # Eq. 3-4
    ok = ~np.isin(p.t, [0.05, 0.07])  # boundary samples are averages of the two sides
    np.testing.assert_allclose(p.L[ok], expected[ok], rtol=1e-12)
    assert p.omega_l.max() == pytest.approx(math.pi / 2 * 1.76 / 0.05, rel=1e-3)


def test_motion_chain_rack_and_pinion():
    """Pinion (τ = 0.02 m/rad) lifting a 10 kg carriage against 20 N, motion given in metres."""
    segs = [
        {"kind": "rise", "duration_s": 0.2, "stroke_m": 0.1},
        {
            "kind": "return",
            "duration_s": 0.2,
            "stroke_m": 0.1,
            "law": "const_accel",
            "cruise_fraction": 0.3,
        },
    ]
    spec = {
        "type": "motion",
        "segments": segs,
        "C_p": 20.0,
        "chain": [
            {"tau": 0.02, "J_in_kgm2": 1e-3, "eta_dir": 0.9, "eta_inv": 0.8},
            {"m_in_kg": 10.0, "dV_in_N": 98.1},
        ],
    }
    p = build(spec)
    p_dot, p_ddot = 0.02 * p.omega_l, 0.02 * p.omega_l_dot
    F = 10.0 * p_ddot + 98.1 + 20.0
    expected = 1e-3 * p.omega_l_dot + 0.02 * np.where(F * p_dot >= 0, F / 0.9, F * 0.8)
    # the last sample (ṗ = 0, p̈ > 0) ends the return, which moves down against F > 0:
    # it takes the return's η_inv, one-sided (issue 20), not the direct efficiency
    assert p_dot[-1] == 0 and p_ddot[-1] > 0
    expected[-1] = 1e-3 * p.omega_l_dot[-1] + 0.02 * F[-1] * 0.8
    ok = ~np.isin(p.t, [0.2, 0.2 + 0.2 * 0.35, 0.2 + 0.2 * 0.65])
    np.testing.assert_allclose(p.L[ok], expected[ok], rtol=1e-10)
    assert p.omega_l.max() == pytest.approx(2 * 0.1 / 0.2 / 0.02, rel=1e-6)
    at_shaft = build({**spec, "motion_at": "load_shaft"})  # the same law, now in radians
    assert at_shaft.omega_l.max() == pytest.approx(2 * 0.1 / 0.2, rel=1e-6)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"segments": []}, "segments must be a non-empty list"),
        ({"segments": [{"kind": "rise", "duration_s": 0.1}]}, "give the stroke once"),
        (
            {"segments": [{"kind": "rise", "duration_s": 0.1, "stroke_m": 1, "stroke_rad": 1}]},
            r"found stroke_rad, stroke_m",
        ),
        (
            {"segments": [{"kind": "raise", "duration_s": 0.1}]},
            r"segments\[0\]: kind must be one of .*did you mean 'rise'\?",
        ),
        (
            {"segments": [{"kind": "dwell", "duration_s": 0.1, "law": "cycloidal"}]},
            "a dwell takes no 'law'",
        ),
        (
            {"segments": [{"kind": "rise", "duration_s": 0.1, "stroke_rad": -1}]},
            "magnitude and must be > 0",
        ),
        ({"segments": [{"kind": "move", "duration_s": 0.1, "stroke_rad": 0}]}, "must be nonzero"),
        (
            {"segments": [{"kind": "rise", "duration_s": 0, "stroke_rad": 1}]},
            "duration_s must be > 0",
        ),
        (
            {"segments": [{"kind": "rise", "duration_s": 1, "stroke_rad": 1, "law": "cycloid"}]},
            r"did you mean 'cycloidal'\?",
        ),
        (
            {
                "segments": [
                    {"kind": "rise", "duration_s": 1, "stroke_rad": 1, "cruise_fraction": 0.2}
                ]
            },
            "applies to law const_accel only",
        ),
        (
            {"segments": [{"kind": "rise", "duration_s": 1, "stroke_rad": 1, "lwa": "x"}]},
            r"unknown key 'lwa'; did you mean 'law'\?",
        ),
        ({"chain": [{"tau": 1}]}, "'J_kgm2' belongs to the one-block form"),
        ({"motion_at": "load_shaft"}, "'motion_at' needs a 'chain'"),
        ({"eta": 0.9, "eta_dir": 0.9}, "not both"),
        ({"eta": 1.2}, "eta must be <= 1"),
        ({"J_kgm2": -1.0}, "J_kgm2 must be >= 0"),
        ({"dt_s": -1.0}, "dt_s must be > 0"),
    ],
)
def test_motion_spec_errors(change, message):
    spec = {"type": "motion", "segments": SEGS, "J_kgm2": 0.02, **change}
    spec = {k: v for k, v in spec.items() if v is not None}
    with pytest.raises(CaseError, match=message) as e:
        build(spec)
    assert str(e.value).startswith(WHERE)


def test_motion_needs_a_mechanism_and_valid_blocks():
    with pytest.raises(CaseError, match="needs J_kgm2 and/or C_ext_Nm, or a chain"):
        build({"type": "motion", "segments": SEGS})
    with pytest.raises(CaseError, match=r"chain\[0\]: unknown key 'JJ'"):
        build({"type": "motion", "segments": SEGS, "chain": [{"JJ": 1}]})
    with pytest.raises(CaseError, match=r"chain\[1\]: tau must be nonzero"):
        build({"type": "motion", "segments": SEGS, "chain": [{}, {"tau": 0}]})


def test_csv_spec(tmp_path):
    (tmp_path / "prof").mkdir()
    (tmp_path / "prof" / "a.csv").write_text("t_s,omega_l_rad_s,L_Nm\n0,0,1\n1,0,1\n")
    p = build({"type": "csv", "path": "prof/a.csv"}, base_dir=tmp_path)
    assert p.name == "ax" and p.L_rms == 1.0
    with pytest.raises(ProfileError, match=r"b\.csv: file not found"):
        build({"type": "csv", "path": "prof/b.csv"}, base_dir=tmp_path)
    with pytest.raises(CaseError, match="periodic must be true or false"):
        build({"type": "csv", "path": "prof/a.csv", "periodic": "yes"}, base_dir=tmp_path)
    with pytest.raises(CaseError, match="missing required key 'path'"):
        build({"type": "csv"}, base_dir=tmp_path)


def test_register(monkeypatch):
    monkeypatch.setattr(specs, "BUILDERS", dict(specs.BUILDERS))

    @bu.register("constant")
    def constant(spec, *, base_dir, where, name):
        return Profile(t=[0, 1], omega_l=[1, 1], omega_l_dot=[0, 0], L=[2, 2], name=name)

    assert build({"type": "constant"}).E_m == 2.0
    assert bu.register("constant")(constant) is constant  # the same function again is fine
    with pytest.raises(ValueError, match="already registered"):
        bu.register("winch")(constant)


def test_every_builder_module_registers_on_import_of_builders():
    """Plain imports, no plug-in loader: importing builders registers the types of the
    modules it imports (one type each at least), and none of them imports builders."""
    import ast
    import inspect

    types = {f.__module__.rsplit(".", 1)[-1] for f in bu.BUILDERS.values()}
    for module in bu.PLUGIN_MODULES:
        name = module.__name__.rsplit(".", 1)[-1]
        if name == "mechanisms":  # a package: its submodules register
            assert {"linear", "rotary"} <= types
        else:
            assert name in types
        tree = ast.parse(inspect.getsource(module))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                assert node.module != "mdsel.load.builders", module.__name__


def test_chain_J_must_say_where_it_sits():
    """Issue 10: a belt axis written ``chain: [{tau: 0.03, J: 12, eta: 0.95}]`` read the
    12 kg carriage as 12 kg·m² on the pulley; the ambiguous key is now refused."""
    segs = [
        {"kind": "move", "duration_s": 0.5, "stroke_m": 0.3},
        {"kind": "move", "duration_s": 0.5, "stroke_m": -0.3},
    ]
    spec = {"type": "motion", "segments": segs, "chain": [{"tau": 0.03, "J": 12, "eta": 0.95}]}
    with pytest.raises(CaseError, match=r"'J' is ambiguous.*J_in_kgm2: 12.*m_in_kg: 12"):
        build(spec)
    right = build({**spec, "chain": [{"tau": 0.03, "eta": 0.95}, {"m_in_kg": 12}]})
    assert right.J_l == pytest.approx(12 * 0.03**2)
    wrong = build({**spec, "chain": [{"tau": 0.03, "J_in_kgm2": 12, "eta": 0.95}]})
    assert wrong.L_rms / right.L_rms == pytest.approx(1 / 0.03**2, rel=0.01)  # the 1111x
    with pytest.raises(CaseError, match="not both"):
        build({**spec, "chain": [{"tau": 0.03, "J_in_kgm2": 1, "m_in_kg": 1}]})


def test_motion_stroke_must_close_or_index(capsys):
    rise = {"kind": "rise", "duration_s": 0.5, "stroke_m": 0.6}
    back = {"kind": "return", "duration_s": 0.5, "stroke_m": 0.5}
    base = {"type": "motion", "J_kgm2": 0.01}
    with pytest.raises(CaseError, match=r"strokes add up to 0.1 m.*index: true"):
        build({**base, "segments": [rise, back]})
    build({**base, "segments": [{**rise, "index": True}, {**back, "index": True}]})
    quarter = {"kind": "move", "duration_s": 0.2, "stroke_deg": 90, "index": True}
    build({**base, "segments": [quarter, {"kind": "dwell", "duration_s": 0.2}]})
    assert capsys.readouterr().err == ""
    with pytest.raises(CaseError, match="add up to 90 deg"):
        build({**base, "segments": [{**quarter, "index": False}]})


def test_unit_mistake_is_warned_not_refused(capsys):
    """Issue 10: 600 written in stroke_m (meant as mm) ran at 35,355 rad/s without a word."""
    segs = [
        {"kind": "move", "duration_s": 0.5, "stroke_m": 600},
        {"kind": "move", "duration_s": 0.5, "stroke_m": -600},
    ]
    p = build({"type": "motion", "segments": segs, "chain": [{"tau": 0.03}, {"m_in_kg": 12}]})
    err = capsys.readouterr().err
    assert p.omega_l.max() == pytest.approx(2 * 600 / 0.5 / 0.03)
    assert err.startswith("mdsel: warning: cases/x.yaml: axes[0].load: peak end-effector speed")
    assert "2400 m/s is far beyond machine practice" in err and "not mm" in err
    assert err.count("\n") == 1


def test_csv_speeds_beyond_practice_are_warned(tmp_path, capsys):
    (tmp_path / "rpm.csv").write_text("t_s,omega_l_rad_s,L_Nm\n0,0,1\n0.5,3000,1\n1,0,1\n")
    build({"type": "csv", "path": "rpm.csv"}, base_dir=tmp_path)  # rpm written as rad/s
    err = capsys.readouterr().err
    assert "peak load speed 3000 rad/s is far beyond machine practice" in err
