"""Several duty cycles per axis: the mix against the share-weighted hand sums."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from mdsel.exceptions import CaseError
from mdsel.load.builders import profile_from_spec
from mdsel.model.pair import score_pairs


def load(J, stroke, T):
    return {
        "type": "motion",
        "J_kgm2": J,
        "C_ext_Nm": 1.0,
        "segments": [
            {"kind": "rise", "duration_s": T, "stroke_rad": stroke},
            {"kind": "return", "duration_s": T, "stroke_rad": stroke},
        ],
    }


def build(spec):
    return profile_from_spec(spec, base_dir=Path("."), where="load", name="ax")


SPEC = {
    "type": "modes",
    "modes": [
        {"name": "production", "share": 0.7, "load": load(0.02, 2.0, 0.1)},
        {"name": "setup", "share": 0.3, "load": load(0.05, 6.0, 0.4)},  # longer cycle
    ],
}
MOTOR = {
    "J_m_kgm2": 1e-3, "d_m": 0.0, "k_t1": 1.0, "k_t2": 0.0, "R_ohm": 2.0, "d_r": 1.5,
    "k_f1": 0.01, "k_f2": 1e-5, "k_i0": 5.0, "k_i1": 0.1, "k_i2": 0.01, "P_star_W": 1e6,
    "M_max_eff_Nm": 1e3, "omega_max_rad_s": 1e4, "M_n_Nm": 1e3, "omega_n_rad_s": 1e4,
}  # fmt: skip
REDUCER = {"beta": np.array([3.0]), "J_r_kgm2": 1e-4, "eta_dir": 0.95, "eta_inv": 0.9}


def test_mix_is_the_share_weighted_sum_of_the_modes():
    mix = build(SPEC)
    a, b = (build(m["load"]) for m in SPEC["modes"])
    t_bar = 0.7 * a.t_c + 0.3 * b.t_c
    assert mix.t_c == pytest.approx(t_bar, rel=1e-8)
    assert mix.L_rms == pytest.approx(math.sqrt(0.7 * a.L_rms**2 + 0.3 * b.L_rms**2), rel=1e-7)
    assert mix.J_l == pytest.approx(0.05)  # the largest of the modes'
    ra, rb, rm = (score_pairs(p, MOTOR, REDUCER) for p in (a, b, mix))
    M_rms = math.sqrt(0.7 * ra["M_rms_Nm"][0] ** 2 + 0.3 * rb["M_rms_Nm"][0] ** 2)
    assert rm["M_rms_Nm"][0] == pytest.approx(M_rms, rel=1e-7)  # thermal over the mix
    P_loss = 0.7 * ra["P_loss_mean_W"][0] + 0.3 * rb["P_loss_mean_W"][0]
    assert rm["P_loss_mean_W"][0] == pytest.approx(P_loss, rel=1e-7)
    E = t_bar * (0.7 * ra["energy_J"][0] / a.t_c + 0.3 * rb["energy_J"][0] / b.t_c)
    assert rm["energy_J"][0] == pytest.approx(E, rel=1e-7)  # mean power x mean cycle
    assert rm["M_peak_Nm"][0] == pytest.approx(max(ra["M_peak_Nm"][0], rb["M_peak_Nm"][0]))
    peaks = (ra["omega_m_peak_rad_s"][0], rb["omega_m_peak_rad_s"][0])
    assert rm["omega_m_peak_rad_s"][0] == pytest.approx(max(peaks))  # every mode is checked


def test_equal_cycle_times_give_the_plain_time_weighted_energy():
    spec = {
        "type": "modes",
        "modes": [
            {"name": "a", "share": 0.25, "load": load(0.02, 2.0, 0.2)},
            {"name": "b", "share": 0.75, "load": load(0.01, 1.0, 0.2)},
        ],
    }
    mix = build(spec)
    a, b = (build(m["load"]) for m in spec["modes"])
    ra, rb, rm = (score_pairs(p, MOTOR, REDUCER) for p in (a, b, mix))
    E = 0.25 * ra["energy_J"][0] + 0.75 * rb["energy_J"][0]
    assert rm["energy_J"][0] == pytest.approx(E, rel=1e-7)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"modes": []}, "non-empty list"),
        ({"modes": [{"name": "a", "share": 0.5, "load": load(0.02, 2.0, 0.1)}]}, "add up to 1"),
        ({"modes": [{"name": "a", "share": 1.0}]}, "missing required key 'load'"),
        (
            {"modes": [{"name": "a", "share": 1.0, "load": {"type": "modes", "modes": []}}]},
            "cannot itself be of type modes",
        ),
        (
            {
                "modes": [
                    {"name": "a", "share": 0.5, "load": load(0.02, 2.0, 0.1)},
                    {"name": "a", "share": 0.5, "load": load(0.02, 2.0, 0.1)},
                ]
            },
            "duplicate mode name",
        ),
    ],
)
def test_bad_modes(change, message):
    with pytest.raises(CaseError, match=message):
        build({**SPEC, **change})


def test_4500_modes_at_a_fine_step_are_refused_quickly_with_little_memory(tmp_path):
    """Issue 23: 4,500 plain modes at dt_s 1e-5 (a 1 MB case) reached MemoryError at a 4 GB
    cap: each mode was built before the sum was checked. Now the sum over the modes is
    claimed before each mode is sampled; the run is capped at 1.5 GB of address space."""
    import resource
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[2]
    seg = ("{type: motion, J_kgm2: 2.0, dt_s: 1.0e-5, segments: [{kind: rise, duration_s: "
           "0.5, stroke_rad: 3.0}, {kind: return, duration_s: 0.5, stroke_rad: 3.0}]}")  # fmt: skip
    n = 4500
    modes = ", ".join(f"{{name: m{i}, share: {1 / n!r}, load: {seg}}}" for i in range(n))
    cat = root / "catalogs"
    (tmp_path / "c.yaml").write_text(
        f"catalogs:\n  motors: {cat / 'phase_u3_2000rpm.csv'}\n  reducers: "
        f"{cat / 'lenze_gfl06.csv'}\n  inverters: {cat / 'br_acoposmulti_5kHz.csv'}\n"
        f"axes:\n  - name: ax\n    load: {{type: modes, modes: [{modes}]}}\n"
    )
    assert (tmp_path / "c.yaml").stat().st_size > 800_000

    def cap():
        resource.setrlimit(resource.RLIMIT_AS, (1536 * 2**20, 1536 * 2**20))

    p = subprocess.run(
        [sys.executable, "-m", "mdsel.cli", "evaluate", str(tmp_path / "c.yaml"),
         "--motor", "M2", "--reducer", "R6"],
        capture_output=True, text=True, timeout=300, preexec_fn=cap, cwd=root,
    )  # fmt: skip
    assert p.returncode == 4, p.stderr
    assert "axes[0].load.modes[9].load: dt_s" in p.stderr
    assert "the limit for a whole case" in p.stderr and len(p.stderr.splitlines()) == 1
