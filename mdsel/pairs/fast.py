"""Stage 2 at catalog scale: every pair scored exactly, per-sample work only where needed.

:func:`mdsel.model.pair.score_pairs` runs the whole model on every sample of every pair.
Most of that is not needed. With ``x_k = (ω̇_l, ω_l, L/η̂)`` at sample k, the motor torque
of Eq. 22 is linear in ``x_k``::

    M_k = a ω̇_k + c ω_k + b L̂_k,   a = β (J_m + J_r),  c = β d_m,  b = 1/β

and ``L̂ = L/η̂`` depends on the reducer only through its efficiencies (η_dir, η_inv): a
handful of *efficiency classes* per catalog. Hence, exactly:

* ``∫ M² dt = [a c b] S [a c b]ᵀ`` with ``S = Σ_k w_k x_k x_kᵀ`` (3 × 3 per class):
  M_RMS (Eq. 25) of every pair from six moments, no sample loop;
* ``max_k |M_k|`` is the maximum of a linear function over the point set {x_k}, attained
  at a vertex of its convex hull; the hull is computed once per class (scipy/Qhull, points
  scaled, dwell repeats dropped, flat point sets reduced to their span; on any Qhull
  failure every distinct sample is a candidate; classes with few pairs just scan every
  distinct sample), and the peak of each pair is the largest |M| over those vertices only
  — the same number the sample loop finds, not a bound;
* I_peak = g⁻¹(M_peak) since g⁻¹ grows with |M| (Eq. 8); M_lim(ω_m,RMS), speeds and the
  reducer limits are closed form already;
* with a linear torque law (k_t2 = 0: every MGDB motor) I = |M|/k_t1, so copper loss and
  the k_i2 inverter term are ∝ ∫ M² (closed form), iron loss is k_f1 β∫|ω_l| + k_f2 β²∫ω_l²
  and the mechanical energy β²∫(J ω̇ + d_m ω) ω dt + ∫ L̂ ω_l dt. What needs the samples:
  ``E_braking_J`` = ∫ max(−P_el, 0) dt, the energy with regeneration "none" (∫ max(P_el, 0)),
  the k_i1 |I| inverter term, and every current-dependent term when k_t2 ≠ 0.

So every constraint of :data:`~mdsel.model.limits.LIMITS` is closed form (except
the loss-based thermal check and the RMS-current check with k_t2 ≠ 0: such pairs are
never pruned, their I_RMS and P_loss come from the samples). Pairs violating one by more
than a relative band ``BAND`` are infeasible for sure and get no per-sample work; the rest
("survivors") are scored per sample by a lean kernel that computes only the per-sample terms above.
Pairs inside the band of a closed-form constraint, and pairs the closed forms cannot
treat (non-finite or non-positive parameters, ``∫ M²`` lost to cancellation), go to the
plain :func:`~mdsel.model.pair.score_pairs` — so ``feasible`` is decided exactly as there.

Result: the frame of :func:`~mdsel.pairs.evaluate.evaluate_pairs` (same columns, order,
values to rounding), except that **for pairs proven infeasible, the columns that would need
per-sample work are NaN ("not computed")**: always ``E_braking_J``; ``energy_J`` with
regeneration "none"; ``energy_J`` and ``E_inverter_J`` where k_i1 ≠ 0; ``energy_J``,
``E_copper_J``, ``P_loss_mean_W`` (and ``E_inverter_J`` if k_i2 ≠ 0) where k_t2 ≠ 0. Every
margin and ``feasible`` are always computed. (With ``thermal="losses"`` pairs with
k_t2 ≠ 0 are never pruned: their mean-loss margin needs the samples.) ``fill_exact``
re-scores chosen rows (e.g. the pairs nearest the continuous optimum) the plain way when
their energy is wanted.

Memory: each chunk holds at most ``settings.chunk_values`` values per intermediate array;
the closed-form and kernel loops use chunks of ``CACHE_VALUES`` values (≈ 0.5 MB per array),
which stay in the CPU cache — several times faster than large chunks on this
memory-bound arithmetic.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.spatial import ConvexHull

from mdsel.load.profile import Profile
from mdsel.model.inverter import inverter_loss
from mdsel.model.limits import active_limits, mark_feasible
from mdsel.model.motor import copper_loss, current_from_torque, iron_loss
from mdsel.model.pair import (
    MOTOR_KEYS,
    REDUCER_KEYS,
    EvalSettings,
    efficiency_classes,
    limit_columns,
    score_pairs,
)
from mdsel.pairs.evaluate import evaluate_pairs, gather, mark_not_computed

DEFAULT_SETTINGS = EvalSettings()
CACHE_VALUES = 1 << 16  # values per intermediate array in the loops: stays in CPU cache
RANK_TOL = 1e-12  # relative singular value below which the sample cloud is flat
HULL_MIN_VALUES = 5_000_000  # pairs × samples of a class below which no hull is built
BAND = 1e-7  # relative band around a closed-form constraint limit sent to the exact path
COND_MAX = 1e6  # max (Σ|coef|·rms)² / ∫M²: beyond, ∫M² from moments may lose > 1e-10
KERNEL_KEYS = ("k_t1", "k_t2", "R_ohm", "d_r", "k_f1", "k_f2", "k_i0", "k_i1", "k_i2")
# motor parameters the closed forms need finite (k_t1 > 0, β > 0 checked separately)
NEEDED = (
    "J_m_kgm2", "d_m", "k_t1", "k_t2", "R_ohm", "d_r", "k_f1", "k_f2", "k_i0", "k_i1", "k_i2",
)  # fmt: skip


def _candidates(F: np.ndarray) -> np.ndarray:
    """Sample indices among which every linear function of the rows of F (n, d) attains
        its maximum and minimum: the vertices of the convex hull (coordinates scaled to unit
    standard deviation), plus any point Qhull finds within its tolerance but off a facet."""
    # repeated samples (dwells) are one point; Qhull reports other duplicates as coplanar
    first = np.flatnonzero(np.r_[True, np.any(F[1:] != F[:-1], axis=1)])
    X = F[first]
    std = X.std(axis=0)
    keep = std > 0  # a constant feature shifts every value alike
    if not keep.any():
        return first[:1]
    X = (X[:, keep] - X[:, keep].mean(axis=0)) / std[keep]
    if X.shape[1] > 1:  # points on a line or plane: their coordinates in it (Qhull needs it)
        U, sv, _ = np.linalg.svd(X, full_matrices=False)
        r = int((sv > RANK_TOL * sv[0]).sum())
        if r < X.shape[1]:
            X = U[:, :r] * sv[:r]
    if X.shape[1] == 1:
        return first[[int(np.argmin(X[:, 0])), int(np.argmax(X[:, 0]))]]
    if X.shape[0] <= X.shape[1] + 1:
        return first
    try:
        hull = ConvexHull(X, qhull_options="Qc")
    except Exception:  # degenerate (flat) point set or Qhull precision trouble: all points
        return first
    idx = hull.vertices
    if len(hull.coplanar):
        # points within Qhull's tolerance of a facet: those on it (duplicates, points along
        # straight stretches) can only tie with its vertices; any other is kept, to be exact
        pt, fc = hull.coplanar[:, 0], hull.coplanar[:, 1]
        eq = hull.equations[fc]
        dist = np.abs(np.einsum("ij,ij->i", eq[:, :-1], X[pt]) + eq[:, -1])
        idx = np.union1d(idx, pt[dist > 1e-12])
    return first[np.sort(idx)]


def _moments(profile: Profile, L_hat_u: np.ndarray) -> dict:
    w = profile.w
    wd, ww = profile.omega_l_dot * w, profile.omega_l * w
    return {
        "dd": float(profile.omega_l_dot @ wd),
        "dw": float(profile.omega_l @ wd),
        "ww": float(profile.omega_l @ ww),
        "abs_w": float(np.abs(profile.omega_l) @ w),
        "dL": L_hat_u @ wd,
        "wL": L_hat_u @ ww,
        "LL": (L_hat_u * L_hat_u) @ w,
    }


def evaluate_fast(
    profile: Profile,
    motors: pd.DataFrame,
    reducers: pd.DataFrame,
    im: np.ndarray,
    ir: np.ndarray,
    settings: EvalSettings = DEFAULT_SETTINGS,
    progress=None,
    stats: dict | None = None,
) -> pd.DataFrame:
    """Score pairs (motors.iloc[im], reducers.iloc[ir]) like
    :func:`~mdsel.pairs.evaluate.evaluate_pairs`, pruning infeasible pairs in closed form
    (module docstring). ``progress(done, total)`` is called as pairs are settled;
    ``stats`` (a dict) receives counts and timings."""
    tic = time.perf_counter()
    im = np.asarray(im, dtype=int)
    ir = np.asarray(ir, dtype=int)
    n = im.size
    m = gather(motors, MOTOR_KEYS, im)
    r = gather(reducers, REDUCER_KEYS, ir)
    mode = "net" if settings.regeneration == "shared_bus" else settings.regeneration
    if mode not in ("net", "none"):
        raise ValueError(f"unknown regeneration mode {settings.regeneration!r}")
    st = stats if stats is not None else {}
    st.update(pairs=n, samples=profile.n)
    cf = _closed_forms(profile, m, r, settings)
    st["classes"] = len(cf.uniq)
    M_peak = _peak_torque(profile, cf, settings, st)
    with np.errstate(invalid="ignore"):
        I_peak = current_from_torque(M_peak, cf.k_t1, m["k_t2"])
    I_peak = np.where(np.isnan(I_peak) & cf.ok, np.inf, I_peak)
    st["t_closed_s"] = time.perf_counter() - tic
    res = _closed_columns(profile, m, r, n, settings, cf, M_peak, I_peak, mode)

    pruned, exact, surv = _classify(res, settings, cf)
    st.update(pruned=int(pruned.sum()), survivors=int(surv.sum()))
    done = int(pruned.sum())
    if progress is not None:
        progress(done, n)
    tic2 = time.perf_counter()
    done = _score_survivors(profile, m, cf, res, surv, settings, mode, done, progress)
    # the check computed from the samples when k_t2 ≠ 0 (P_loss or I_RMS): its band, now
    v_col, l_col = ("P_loss_mean_W", "P_star_W")
    if settings.thermal != "losses":
        v_col, l_col = ("I_rms_A", "I_lim_A")
    with np.errstate(invalid="ignore"):
        v, L_ = res[v_col], res[l_col]
        band = BAND * (np.abs(L_) + np.abs(v))
        moved = surv & ~cf.linear & (np.abs(L_ - v) <= np.where(np.isfinite(band), band, 0.0))
    exact |= moved
    done -= int(moved.sum())
    st["t_samples_s"] = time.perf_counter() - tic2

    tic3 = time.perf_counter()
    _score_exact(profile, m, r, res, exact, settings, done, progress, st)
    st["t_exact_s"] = time.perf_counter() - tic3
    mark_feasible(res, settings.thermal, n)  # exactly as score_pairs decides
    st["feasible"] = int(res["feasible"].sum())
    st["t_total_s"] = time.perf_counter() - tic
    names = {"motor": motors.index.to_numpy()[im], "reducer": reducers.index.to_numpy()[ir]}
    return mark_not_computed(pd.DataFrame({**names, **res}))  # as evaluate_pairs


@dataclass
class _ClosedForms:
    """What the closed forms give for every pair, and what the later passes reuse."""

    cls: np.ndarray  # efficiency class of each pair
    L_hat_u: np.ndarray  # L̂ = L/η̂ per class (Eq. 1-2), over the samples
    E_red_u: np.ndarray  # reducer loss energy per class
    uniq: np.ndarray  # the classes' (η_dir, η_inv)
    beta: np.ndarray
    coef: np.ndarray  # (a, c, b) of M = a ω̇ + c ω + b L̂ per pair
    k_t1: np.ndarray
    Q: np.ndarray  # ∫ M² dt
    ok: np.ndarray  # treatable in closed form
    linear: np.ndarray  # k_t2 = 0
    M_rms: np.ndarray
    E_iron: np.ndarray
    E_inertia: np.ndarray
    E_mech: np.ndarray
    I2: np.ndarray  # ∫ I² dt where k_t2 = 0, else NaN
    E_copper: np.ndarray
    E_inverter: np.ndarray


def _closed_forms(profile: Profile, m: dict, r: dict, settings: EvalSettings) -> _ClosedForms:
    """∫M², the RMS torque and the energy terms of every pair from the moments of the
    profile (module docstring), and which pairs they are exact for (``ok``)."""
    t_c = profile.t_c
    # efficiency classes: L̂ = L/η̂ (Eq. 1-2) per distinct (η_dir, η_inv)
    cls, L_hat_u, E_red_u, uniq = efficiency_classes(profile, r["eta_dir"], r["eta_inv"])
    mo = _moments(profile, L_hat_u)

    beta = r["beta"]
    J = m["J_m_kgm2"] + r["J_r_kgm2"]
    a, c, b = beta * J, beta * m["d_m"], 1.0 / beta
    k_t1, k_t2 = m["k_t1"], m["k_t2"]
    Q = (
        a * a * mo["dd"]
        + c * c * mo["ww"]
        + b * b * mo["LL"][cls]
        + 2 * a * c * mo["dw"]
        + 2 * a * b * mo["dL"][cls]
        + 2 * c * b * mo["wL"][cls]
    )  # ∫ M² dt
    scale = (
        np.abs(a) * np.sqrt(mo["dd"])
        + np.abs(c) * np.sqrt(mo["ww"])
        + np.abs(b) * np.sqrt(mo["LL"][cls])
    ) ** 2
    with np.errstate(invalid="ignore", divide="ignore"):
        ok = (
            np.all(np.isfinite(np.stack([m[k] for k in NEEDED])), axis=0)
            & np.isfinite(beta) & (beta > 0) & np.isfinite(J) & (k_t1 > 0)
            & np.all(np.isfinite(uniq), axis=1)[cls] & np.all(np.isfinite(L_hat_u), axis=1)[cls]
            & (Q > 0) & (scale <= COND_MAX * Q)
        )  # fmt: skip
    if settings.idle_loss:  # the idle drag sign(ω)·T012 is no linear term: the exact path
        ok &= ~(np.nan_to_num(r["M_idle_Nm"]) > 0)
    linear = k_t2 == 0

    # closed-form columns (the non-sample ones by the very expressions of score_pairs)
    with np.errstate(invalid="ignore"):
        M_rms = np.sqrt(np.maximum(Q, 0.0) / t_c)
        E_iron = m["k_f1"] * beta * mo["abs_w"] + m["k_f2"] * beta * beta * mo["ww"]
        E_inertia = beta * beta * (J * mo["dw"] + m["d_m"] * mo["ww"])
        E_mech = E_inertia + E_red_u[cls] + profile.E_m
        I2 = np.where(linear, Q / (k_t1 * k_t1), np.nan)  # ∫ I² dt
        E_copper = m["d_r"] * m["R_ohm"] * I2
        # Eq. 12 integrated; a zero coefficient is no term at all (as in inverter_loss)
        E_inverter = (
            m["k_i0"] * t_c
            + np.where(m["k_i2"] == 0, 0.0, m["k_i2"] * I2)
            + np.where(m["k_i1"] == 0, 0.0, np.nan)  # ∫|I| needs the samples
        )
    coef = np.stack([a, c, b], axis=1)
    return _ClosedForms(
        cls, L_hat_u, E_red_u, uniq, beta, coef, k_t1, Q, ok, linear, M_rms, E_iron,
        E_inertia, E_mech, I2, E_copper, E_inverter,
    )  # fmt: skip


def _peak_torque(profile: Profile, cf: _ClosedForms, settings: EvalSettings, st: dict):
    """Peak |M| of the closed-form pairs over the hull vertices of each class (ω only
    where some d_m ≠ 0); NaN for the others."""
    ok, cls, L_hat_u, coef = cf.ok, cf.cls, cf.L_hat_u, cf.coef
    c = coef[:, 1]
    M_peak = np.full(cls.size, np.nan)
    n_cand, t_hull = [], 0.0
    for u in range(len(cf.uniq)):
        sel_u = np.flatnonzero(ok & (cls == u))
        if not sel_u.size:
            continue
        for damped in (False, True):
            sel = sel_u[(c[sel_u] != 0) == damped]
            if not sel.size:
                continue
            feats = [profile.omega_l_dot, L_hat_u[u]] + ([profile.omega_l] if damped else [])
            F = np.column_stack(feats)
            if sel.size * profile.n >= HULL_MIN_VALUES:
                th = time.perf_counter()
                K = _candidates(F)
                t_hull += time.perf_counter() - th
            else:  # a hull costs more than scanning the samples of these few pairs
                K = np.flatnonzero(np.r_[True, np.any(F[1:] != F[:-1], axis=1)])
            n_cand.append(K.size)
            X = np.stack([profile.omega_l_dot[K], profile.omega_l[K], L_hat_u[u][K]])
            step = max(1, min(settings.chunk_values, CACHE_VALUES) // K.size)
            for s0 in range(0, sel.size, step):
                ss = sel[s0 : s0 + step]
                Mk = _torque(coef[ss], X)
                M_peak[ss] = np.maximum(Mk.max(axis=1), -Mk.min(axis=1))
    st.update(candidates_max=max(n_cand, default=0), t_hull_s=t_hull)
    return M_peak


def _closed_columns(profile, m, r, n, settings, cf: _ClosedForms, M_peak, I_peak, mode):
    """The result columns as far as the closed forms give them (own, writable arrays);
    the per-sample ones (energy with ``regeneration: none``, braking) NaN."""
    res = limit_columns(profile, m, r, n, settings.inertia_ratio_max)  # as score_pairs
    res.update(
        {
            "M_rms_Nm": cf.M_rms,
            # Eq. 8 with k_t2 = 0: I = |M|/k_t1, so I_RMS = M_RMS/k_t1; else from the samples
            "I_rms_A": np.where(cf.linear, cf.M_rms / cf.k_t1, np.nan),
            "M_peak_Nm": M_peak,
            "I_peak_A": I_peak,
            "energy_J": np.full(n, np.nan),
            "E_reducer_J": cf.E_red_u[cf.cls],
            "E_inertia_J": cf.E_inertia,
            "E_copper_J": cf.E_copper,
            "E_iron_J": cf.E_iron,
            "E_inverter_J": cf.E_inverter,
            "E_braking_J": np.full(n, np.nan),
        }
    )
    res = {k: np.array(v, dtype=float) for k, v in res.items()}  # own, writable columns
    res["P_loss_mean_W"] = (res["E_copper_J"] + res["E_iron_J"]) / profile.t_c
    if mode == "net":
        res["energy_J"] = cf.E_mech + cf.E_copper + cf.E_iron + cf.E_inverter
    return res


def _classify(res: dict, settings: EvalSettings, cf: _ClosedForms):
    """(pruned, exact, survivors): pruned violate a closed-form constraint beyond the band;
    the exact path takes those inside the band or not treatable in closed form; the
    survivors get the per-sample kernel."""
    n = cf.ok.size
    active = active_limits(settings.thermal)
    pruned = np.zeros(n, dtype=bool)
    near = np.zeros(n, dtype=bool)
    with np.errstate(invalid="ignore"):
        for c in active.values():
            v, L_ = res[c.value], res[c.limit]
            margin = L_ - v
            band = BAND * (np.abs(L_) + np.abs(v))
            band = np.where(np.isfinite(band), band, 0.0)
            pruned |= margin < -band
            if c.rounded:  # the closed form reproduces the value to rounding only
                near |= np.abs(margin) <= band
    # with k_t2 ≠ 0, P_loss (thermal "losses") and I_RMS (thermal_current, under
    # "rms_torque") need the samples: such pairs are never pruned, so all margins are wanted
    pruned &= cf.linear
    exact = ~cf.ok | (near & ~pruned)
    pruned &= ~exact
    return pruned, exact, ~pruned & ~exact


def _score_survivors(profile, m, cf: _ClosedForms, res, surv, settings, mode, done, progress):
    """The per-sample terms of the survivors, into ``res``; returns the pairs settled."""
    t_c, n, linear, I2, k_t1 = profile.t_c, cf.ok.size, cf.linear, cf.I2, cf.k_t1
    for u in range(len(cf.uniq)):
        sel_u = np.flatnonzero(surv & (cf.cls == u))
        for lin in (True, False):
            sel = sel_u[linear[sel_u] == lin]
            if not sel.size:
                continue
            X = np.stack([profile.omega_l_dot, profile.omega_l, cf.L_hat_u[u]])
            step = max(1, min(settings.chunk_values, CACHE_VALUES) // profile.n)
            for s0 in range(0, sel.size, step):
                ss = sel[s0 : s0 + step]
                par = {k: m[k][ss] for k in KERNEL_KEYS}
                out = _kernel(profile, _torque(cf.coef[ss], X), par, cf.beta[ss], lin, mode)
                res["E_braking_J"][ss] = out["E_braking_J"]
                if lin:
                    if "int_absM" in out:
                        res["E_inverter_J"][ss] = (
                            m["k_i0"][ss] * t_c
                            + m["k_i2"][ss] * I2[ss]
                            + m["k_i1"][ss] / k_t1[ss] * out["int_absM"]
                        )
                else:
                    res["I_rms_A"][ss] = np.sqrt(out["int_I2"] / t_c)
                    res["E_copper_J"][ss] = out["E_copper_J"]
                    res["E_inverter_J"][ss] = out["E_inverter_J"]
                    res["P_loss_mean_W"][ss] = (out["E_copper_J"] + cf.E_iron[ss]) / t_c
                if mode == "none":
                    res["energy_J"][ss] = out["E_pos"]
                else:
                    res["energy_J"][ss] = (
                        cf.E_mech[ss]
                        + res["E_copper_J"][ss]
                        + cf.E_iron[ss]
                        + res["E_inverter_J"][ss]
                    )
                done += ss.size
                if progress is not None:
                    progress(done, n)
    return done


def _score_exact(profile, m, r, res, exact, settings, done, progress, st) -> None:
    """The pairs of ``exact`` scored by the pair model (:func:`score_pairs`), into ``res``."""
    n = exact.size
    sel = np.flatnonzero(exact)
    st["exact"] = int(sel.size)
    step = max(1, settings.chunk_values // profile.n)
    for s0 in range(0, sel.size, step):
        ss = sel[s0 : s0 + step]
        ex = score_pairs(
            profile, {k: v[ss] for k, v in m.items()}, {k: v[ss] for k, v in r.items()}, settings
        )
        for k in res:
            res[k][ss] = ex[k]
        done += ss.size
        if progress is not None:
            progress(done, n)


# The loops below work on small chunks (CACHE_VALUES). They avoid BLAS on purpose: a
# threaded OpenBLAS gemv/gemm on a (1…5, n_t) block spins its worker threads and, on a busy
# machine, was measured 5-20x slower than these single-threaded loops (docs/performance.md).
def _torque(coef: np.ndarray, X: np.ndarray) -> np.ndarray:
    """M = a ω̇ + c ω + b L̂ for a chunk: coef (k, 3) = (a, c, b), X (3, n) = (ω̇, ω, L̂)."""
    M = coef[:, 0:1] * X[0]
    if np.any(coef[:, 1] != 0):
        M += coef[:, 1:2] * X[1]
    M += coef[:, 2:3] * X[2]
    return M


def _integral(x: np.ndarray, w: np.ndarray) -> np.ndarray:
    """x @ w row by row, without BLAS (see above)."""
    return np.einsum("ij,j->i", x, w)


def _kernel(profile: Profile, M: np.ndarray, m: dict, beta: np.ndarray, linear: bool, mode: str):
    """Per-sample terms of Eq. 24/27 for a chunk of pairs with torque samples ``M``
    (chunk, n_t), overwriting ``M``'s memory as little as possible."""
    w = profile.w
    col = {k: v[:, None] for k, v in m.items()}
    out = {}
    omega_m = beta[:, None] * profile.omega_l
    if linear:
        # P_el = M ω_m + (d_r R + k_i2) M²/k_t1² + k_i1 |M|/k_t1 + P_fe(ω_m) + k_i0
        q = (col["d_r"] * col["R_ohm"] + col["k_i2"]) / (col["k_t1"] ** 2)
        P = q * M
        P += omega_m
        P *= M
        if np.any(m["k_i1"] != 0):
            absM = np.abs(M)
            out["int_absM"] = _integral(absM, w)
            absM *= col["k_i1"] / col["k_t1"]
            P += absM
            del absM
    else:
        with np.errstate(invalid="ignore"):
            I = current_from_torque(M, col["k_t1"], col["k_t2"])  # Eq. 23
        I = np.where(np.isnan(I), np.inf, I)
        P_cu = copper_loss(I, col["R_ohm"], col["d_r"])
        P_inv = inverter_loss(I, col["k_i0"], col["k_i1"], col["k_i2"])
        with np.errstate(invalid="ignore"):
            out["int_I2"] = _integral(I * I, w)  # ∫ I² dt, for I_RMS
            out["E_copper_J"] = _integral(P_cu, w)
            out["E_inverter_J"] = _integral(P_inv, w)
        P = M * omega_m
        P += P_cu
        P += P_inv
        del P_cu, P_inv, I
    if linear and (np.any(m["k_f1"] != 0) or np.any(m["k_f2"] != 0) or np.any(m["k_i0"] != 0)):
        P += iron_loss(omega_m, col["k_f1"], col["k_f2"]) + col["k_i0"]
    elif not linear:
        P += iron_loss(omega_m, col["k_f1"], col["k_f2"])
    del omega_m
    with np.errstate(invalid="ignore"):
        if mode == "none":
            out["E_pos"] = _integral(np.maximum(P, 0.0), w)
        np.minimum(P, 0.0, out=P)
        out["E_braking_J"] = 0.0 - _integral(P, w)  # (not −0.0 where nothing is braked)
    return out


def fill_exact(
    profile: Profile,
    motors: pd.DataFrame,
    reducers: pd.DataFrame,
    res: pd.DataFrame,
    rows,
    settings: EvalSettings = DEFAULT_SETTINGS,
) -> pd.DataFrame:
    """``res`` with the rows ``rows`` (index labels) re-scored by the plain
    :func:`~mdsel.pairs.evaluate.evaluate_pairs`: every column computed, also the energy of
    infeasible pairs. Motor and reducer names are looked up in ``motors`` / ``reducers``."""
    rows = list(rows)
    if not rows:
        return res
    sub = res.loc[rows]
    im = motors.index.get_indexer(sub["motor"])
    ir = reducers.index.get_indexer(sub["reducer"])
    ex = evaluate_pairs(profile, motors, reducers, im, ir, settings)
    out = res.copy()
    for k in ex.columns:
        if k in out.columns:
            out.loc[rows, k] = ex[k].to_numpy()
    return out


__all__ = ["BAND", "evaluate_fast", "fill_exact"]
