"""Cycle moments in closed form, and the axes of a machine scored at many (α, β) points in
one array call (stage 1, Sec. 3.2).

Eq. 1 / Eq. 22 with Eq. 2 is linear in five load signals that do not depend on the pair,

    M(t) = v · x(t),   x = (ω̇_l, ω_l, L⁺, L⁻, sgn ω_l),
    v = (β (J_m + J_r), β d_m, 1/(β η_dir), η_inv/β, M_idle),

with L⁺ = L where the load takes power (L ω_l ≥ 0, η̂ = η_dir) and L⁻ = L where it returns
it (η̂ = 1/η_inv); M_idle is the gearbox's idle drag (zero unless ``idle_loss``). So, per
axis, with the weighted moments S = ∫ x xᵀ dt and m = ∫ x ω_l dt (constants of the load):

* ∫ M² dt = vᵀ S v: ⟨M²⟩ is a quadratic in β and 1/β (Eq. 25), no sample loop;
* ∫ M ω_m dt = β v · m (ω_m = β ω_l), and ⟨ω_m²⟩ = β² ⟨ω_l²⟩ (iron loss, Eq. 10);
* with a linear law (k_t2 = 0) I = |M|/k_t1 (Eq. 8), so the copper energy (Eq. 9) and the
  k_i2 inverter term (Eq. 12) follow from ∫ M² dt.

What has no closed form (peak |M|, ∫ |M| dt for the k_i1 term, every current term when
k_t2 ≠ 0, ∫ max(P_el, 0) dt without regeneration) is computed on the samples of every axis
at once: the axes' samples are concatenated and summed per axis with ``reduceat``.
:func:`score_stacked` returns the columns the stage-1 checks and objectives read, each of
shape (k points, A axes); it is tested against :func:`mdsel.model.pair.score_pairs`, the
one path (``tests/model/test_cycle_moments.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mdsel.model.axis import power_terms
from mdsel.model.axis import torque_coefficients as torque_coefficients_22
from mdsel.model.inverter import inverter_energy  # Eq. 12 over the cycle
from mdsel.model.moments import ProfileMoments
from mdsel.model.motor import copper_energy, current_from_torque, iron_energy  # Eq. 8; Eq. 10-11
from mdsel.model.pair import (
    MOTOR_KEYS,
    REDUCER_KEYS,
    EvalSettings,
    limit_values,
    load_constants,
)

N_SIGNALS = 5  # ω̇_l, ω_l, L⁺, L⁻, sgn ω_l


def load_signals(mo: ProfileMoments) -> np.ndarray:
    """The five signals x(t) of M = v · x (module docstring), shape (5, n_t), of the profile
    of ``mo``.

    L⁺ and L⁻ split the load torque by the direction of the load power: Eq. 2 as the pair
    model reads it, one-sided at rest (``mo.returned``, :func:`mdsel.model.reducer.power_sign`)."""
    profile = mo.profile
    L, w_l = profile.L, profile.omega_l
    taken = ~mo.returned  # Eq. 2: η̂ = η_dir where the load takes power, 1/η_inv otherwise
    return np.stack([profile.omega_l_dot, w_l, np.where(taken, L, 0.0),
                     np.where(taken, 0.0, L), np.sign(w_l)])  # fmt: skip


def torque_coefficients(beta, J_m, J_r, d_m, eta_dir, eta_inv, M_idle=0.0) -> np.ndarray:
    """v of M = v · x (Eq. 1 / 22 with Eq. 2), shape (..., 5); arguments broadcast. Built
    from the one form of Eq. 22, :func:`mdsel.model.axis.torque_coefficients` (a, c, b)."""
    a, c, b = torque_coefficients_22(beta, J_m, J_r, d_m)  # Eq. 22
    parts = np.broadcast_arrays(
        a,  # Eq. 22: β (J_m + J_r) ω̇_l
        c,  # Eq. 22: β d_m ω_l
        b / eta_dir,  # Eq. 1-2: L/(β η_dir) where the load takes power
        b * eta_inv,  # Eq. 1-2: L η_inv/β where it returns power
        np.asarray(M_idle, float) + np.zeros_like(beta),  # gearbox idle drag (docs/model.md)
    )
    return np.stack(parts, axis=-1)


def second_moments(x: np.ndarray, w: np.ndarray) -> np.ndarray:
    """S = ∫ x xᵀ dt with trapezoidal weights ``w`` (Eq. 25's integral), shape (5, 5)."""
    return (x * w) @ x.T


def mean_square_torque(v: np.ndarray, S: np.ndarray, t_c) -> np.ndarray:
    """Eq. 25 squared: ⟨M²⟩ = vᵀ S v / t_c [N²·m²]; ``v`` (..., 5), S (..., 5, 5) broadcast."""
    return np.einsum("...i,...ij,...j->...", v, S, v) / t_c


def mechanical_energy(v: np.ndarray, beta, m: np.ndarray) -> np.ndarray:
    """∫ M ω_m dt = β v · ∫ x ω_l dt [J] (ω_m = β ω_l; the P_mech term of Eq. 13, 24)."""
    return beta * np.einsum("...i,...i->...", v, m)


@dataclass(frozen=True)
class StackedLoad:
    """The profiles of A axes, their samples concatenated, with their cycle moments.

    Attributes
    ----------
    profiles : tuple of ProfileLike
        The axes, in order.
    x : ndarray
        (5, N) signals of :func:`load_signals`, the axes one after the other.
    w : ndarray
        (N,) trapezoidal weights [s].
    starts : ndarray
        (A,) index of each axis's first sample in ``x``.
    S : ndarray
        (A, 5, 5) second moments ∫ x xᵀ dt per axis.
    m : ndarray
        (A, 5) ∫ x ω_l dt per axis.
    t_c : ndarray
        (A,) cycle times [s].
    int_abs_omega : ndarray
        (A,) ∫ |ω_l| dt per axis [rad].
    constants : dict
        The per-axis load figures of :func:`mdsel.model.pair.load_constants`, arrays (A,).
    """

    profiles: tuple
    x: np.ndarray
    w: np.ndarray
    starts: np.ndarray
    S: np.ndarray
    m: np.ndarray
    t_c: np.ndarray
    int_abs_omega: np.ndarray
    constants: dict

    @classmethod
    def of(cls, profiles, moments=None) -> StackedLoad:
        """Stack ``profiles`` (at least one), with their moments
        (:class:`~mdsel.model.moments.ProfileMoments`, built here when not given)."""
        profiles = tuple(profiles)
        moments = [ProfileMoments(p) for p in profiles] if moments is None else list(moments)
        xs = [load_signals(mo) for mo in moments]
        S = np.stack([second_moments(x, p.w) for x, p in zip(xs, profiles, strict=True)])
        m = np.stack([(x * p.w) @ p.omega_l for x, p in zip(xs, profiles, strict=True)])
        sizes = np.array([p.n for p in profiles])
        consts = [load_constants(mo) for mo in moments]
        return cls(
            profiles,
            np.concatenate(xs, axis=1),
            np.concatenate([p.w for p in profiles]),
            np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(int),
            S,
            m,
            np.array([p.t_c for p in profiles], float),
            np.array([np.abs(p.omega_l) @ p.w for p in profiles], float),
            {k: np.array([c[k] for c in consts], float) for k in consts[0]},
        )

    def integrate(self, y: np.ndarray) -> np.ndarray:
        """∫ y dt per axis: (k, N) samples -> (k, A)."""
        return np.add.reduceat(y * self.w, self.starts, axis=-1)

    def peak(self, y: np.ndarray) -> np.ndarray:
        """max |y| per axis: (k, N) -> (k, A)."""
        return np.maximum.reduceat(np.abs(y), self.starts, axis=-1)


def torque_samples(v: np.ndarray, x: np.ndarray) -> np.ndarray:
    """M = v · x (Eq. 22) on every sample: ``v`` (k, 5), ``x`` (5, N) -> (k, N). Summed
    signal by signal (no BLAS call: deterministic, no threads); all-zero terms skipped."""
    M = np.zeros((v.shape[0], x.shape[1]))
    term = np.empty_like(M)  # one scratch buffer for the products
    for j in range(x.shape[0]):
        if np.any(v[:, j] != 0):
            M += np.multiply(v[:, j, None], x[j], out=term)
    return M


def score_stacked(load: StackedLoad, m: dict, r: dict, settings: EvalSettings) -> dict:
    """Every axis of ``load`` scored at k (α, β) points in one call: the columns of
    :func:`mdsel.model.pair.score_pairs` that stage 1 reads (``energy_J``, ``E_copper``,
    ``E_iron``, ``P_loss_mean_W``, ``M_rms_Nm``, ``M_peak_Nm`` and the limits of
    :func:`~mdsel.model.pair.limit_values`), each of shape (k, A) or (k, 1).

    ``m`` and ``r`` hold :data:`~mdsel.model.pair.MOTOR_KEYS` and
    :data:`~mdsel.model.pair.REDUCER_KEYS` arrays of shape (k,) (missing keys: NaN). The
    closed forms of the module docstring are used where they are exact: with net energy
    the mechanical and iron terms always, the current terms when k_t2 = 0 and k_t1 > 0 at
    every point (else Eq. 8 on the samples); without regeneration (∫ max(P_el, 0) dt) the
    model's own per-sample terms (:func:`mdsel.model.axis.power_terms`). Points are taken
    in chunks of at most ``settings.chunk_values`` point × samples.
    """
    k = np.asarray(r["beta"]).size

    nan = np.full(k, np.nan)

    def vec(v):
        a = np.asarray(v, dtype=float)
        return a if a.shape == (k,) else np.broadcast_to(a, (k,))

    m = {c: vec(m[c]) if c in m else nan for c in MOTOR_KEYS}
    r = {c: vec(r[c]) if c in r else nan for c in REDUCER_KEYS}
    step = max(1, settings.chunk_values // max(load.w.size, 1))
    if k <= step:
        return _score_chunk(load, m, r, settings)
    parts = [
        _score_chunk(load, {c: v[a:a + step] for c, v in m.items()},
                     {c: v[a:a + step] for c, v in r.items()}, settings)
        for a in range(0, k, step)
    ]  # fmt: skip
    return {c: np.concatenate([p[c] for p in parts]) for c in parts[0]}


def _score_chunk(load: StackedLoad, m: dict, r: dict, settings: EvalSettings) -> dict:
    """:func:`score_stacked` on one chunk of points (arrays (k,))."""
    k = np.asarray(r["beta"]).size
    m = {c: np.asarray(v, float)[:, None] for c, v in m.items()}
    r = {c: np.asarray(v, float)[:, None] for c, v in r.items()}
    beta, t_c = r["beta"], load.t_c
    idle = np.nan_to_num(r["M_idle_Nm"]) if settings.idle_loss else np.zeros((k, 1))
    v = torque_coefficients(beta, m["J_m_kgm2"], r["J_r_kgm2"], m["d_m"], r["eta_dir"],
                            r["eta_inv"], idle)  # fmt: skip  # (k, 1, 5)
    mode = "net" if settings.regeneration == "shared_bus" else settings.regeneration
    linear = bool(np.all(m["k_t2"] == 0) and np.all(m["k_t1"] > 0))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        int_M2 = mean_square_torque(v, load.S, 1.0)  # (k, A): ∫ M² dt = vᵀ S v
        M = torque_samples(v[:, 0, :], load.x)  # (k, N): Eq. 22 on every axis's samples
        out = {"M_rms_Nm": np.sqrt(int_M2 / t_c), "M_peak_Nm": load.peak(M)}  # Eq. 25
        if mode == "net":
            out.update(_energy_net(load, m, r, v, M, int_M2, linear))
        else:
            out.update(_energy_samples(load, m, r, idle, mode))
        res = limit_values(load.constants, m, r, (k, t_c.size), settings.inertia_ratio_max)
        res.update(out)
        res["P_loss_mean_W"] = (res["E_copper_J"] + res["E_iron_J"]) / t_c  # Eq. 11, mean losses
    return res


def _energy_net(load: StackedLoad, m: dict, r: dict, v, M, int_M2, linear: bool) -> dict:
    """Eq. 27 (net): the mechanical and iron terms in closed form; the current terms from
    ∫ M² dt when k_t2 = 0 (I = |M|/k_t1, Eq. 8), else from Eq. 8 on every sample."""
    beta, t_c, k_t1 = r["beta"], load.t_c, m["k_t1"]
    E_mech = mechanical_energy(v, beta, load.m)  # ∫ M ω_m dt = β v · m
    E_fe = iron_energy(beta, m["k_f1"], m["k_f2"], load.int_abs_omega, load.S[:, 1, 1])  # Eq. 10
    if linear:
        int_I2 = int_M2 / k_t1**2  # ∫ I² dt, I = |M|/k_t1 (Eq. 8 with k_t2 = 0)
        int_I = load.integrate(np.abs(M)) / k_t1 if np.any(m["k_i1"] != 0) else 0.0
    else:
        I = current_from_torque(M, k_t1, m["k_t2"])  # Eq. 8 / Eq. 23; NaN beyond the vertex
        I[np.isnan(I)] = np.inf  # (a fresh array: set in place)
        int_I2, int_I = load.integrate(I * I), load.integrate(I)
    E_cu = copper_energy(int_I2, m["R_ohm"], m["d_r"])  # Eq. 9
    E_inv = inverter_energy(t_c, int_I, int_I2, m["k_i0"], m["k_i1"], m["k_i2"])  # Eq. 12
    return {
        "energy_J": E_mech + E_cu + E_fe + E_inv,
        "E_copper_J": E_cu,
        "E_iron_J": E_fe,
    }  # Eq. 27


def _energy_samples(load: StackedLoad, m: dict, r: dict, idle, mode: str) -> dict:
    """Eq. 27 from the model's per-sample terms (power_terms) on every axis's samples."""
    x = load.x
    L_hat = x[2] / r["eta_dir"] + x[3] * r["eta_inv"]  # Eq. 1-2: L/η̂ per point, (k, N)
    M_idle = idle if np.any(idle != 0) else None
    p = power_terms(r["beta"], m, r["J_r_kgm2"], x[1], x[0], L_hat, M_idle=M_idle)  # Eq. 22-24
    P_el = p["P_el"]
    E = load.integrate(P_el if mode == "net" else np.maximum(P_el, 0.0))  # Eq. 27
    return {"energy_J": E, "E_copper_J": load.integrate(p["P_cu"]),
            "E_iron_J": load.integrate(p["P_fe"])}  # fmt: skip


__all__ = [
    "N_SIGNALS",
    "StackedLoad",
    "load_signals",
    "mean_square_torque",
    "mechanical_energy",
    "score_stacked",
    "second_moments",
    "torque_coefficients",
    "torque_samples",
]
