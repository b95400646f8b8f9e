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
* with a linear torque law (k_t2 = 0: every MGDB motor) I = |M|/k_t1, so ∫ I² dt and
  ∫ |I| dt follow from ∫ M² dt and ∫ |M| dt; the energy terms are functions of those
  integrals and of the profile's moments. What needs the samples: ``E_braking_J`` =
  ∫ max(−P_el, 0) dt, the energy with regeneration "none" (∫ max(P_el, 0)), ∫ |M| dt for
  the k_i1 |I| inverter term, and ∫ I² dt, ∫ |I| dt when k_t2 ≠ 0.

**One physics path** (issue 18). This module holds no physics of its own; every formula
it evaluates is a function of :mod:`mdsel.model` that the plain model uses too:

* Eq. 22: the coefficients (a, c, b) are :func:`mdsel.model.axis.torque_coefficients`,
  from which :func:`~mdsel.model.axis.motor_torque` builds every sample (in the order of
  :func:`_torque`, so the torque samples are the same bits); ∫ M² dt is
  :func:`~mdsel.model.axis.torque_square_integral` over the profile's
  :class:`~mdsel.model.moments.ProfileMoments`;
* the energy terms (inertia, reducer, copper, iron, inverter, net) are
  :func:`mdsel.model.pair.energy_terms`, which :func:`~mdsel.model.pair.score_pairs`
  calls with the current integrals from its samples and this module with the closed-form
  ones; each term is the cycle integral written next to its per-sample law
  (``copper_energy``/``iron_energy`` in ``motor.py``, ``inverter_energy`` in
  ``inverter.py``, ``inertia_energy`` in ``axis.py``), so a change of Eq. 9, 10, 12 or 22
  touches one file;
* the per-sample kernel of linear-law pairs folds copper + inverter loss into
  ``c0 + c1 |M| + c2 M²``, read off the model's ``copper_loss`` and ``inverter_loss`` at
  |M| = 0, s, 2 s and checked at 3 s (:func:`_loss_polynomial`): a loss law that is no
  quadratic in I fails the check and those pairs go to the plain model; pairs with
  k_t2 ≠ 0 call ``current_from_torque``, ``copper_loss``, ``inverter_loss`` sample by
  sample; iron loss is ``iron_loss``.

Why not the other way, restricting this module to pruning and batching and letting the
model score the survivors: that runs the model's ~55 array operations per sample (every
power term kept apart, currents through Eq. 8's square root) where the linear-law kernel
needs 15-20, on
10,645 survivors × 12,016 samples in the MGDB robot case. Sharing the functions keeps
the speed (docs/performance.md, "Issue 18: one physics path") and still leaves no
formula in two places; only ∫ M² from moments rounds differently from the sample sum,
which the conditioning guard below and the band send to the plain model where it matters.

So every constraint of :data:`~mdsel.model.limits.LIMITS` is closed form (except
the loss-based thermal check and the RMS-current check with k_t2 ≠ 0: such pairs are
never pruned, their I_RMS and P_loss come from the samples). Pairs violating one by more
than a relative band ``BAND`` are infeasible for sure and get no per-sample work; the rest
("survivors") are scored per sample by a lean kernel that computes only the per-sample
integrals above. Pairs inside the band of a closed-form constraint, and pairs the closed
forms cannot treat (non-finite or non-positive parameters, ``∫ M²`` lost to cancellation,
a loss law that is no quadratic), go to the plain :func:`~mdsel.model.pair.score_pairs` —
so ``feasible`` is decided exactly as there.

Result: the frame of :func:`~mdsel.pairs.evaluate.evaluate_pairs` (same columns, order,
values to rounding), except that **for pairs proven infeasible, the columns that would need
per-sample work are NaN ("not computed")**: always ``E_braking_J`` and the voltage check's
``M_volt_Nm``, ``M_volt_lim_Nm`` and the drive's ``t_overload_s`` (pairs with a drive
overload time that are not pruned all go to the exact path; the voltage-limited torque of
the survivors is checked in their per-sample loop by the model's own check, on the same
torque samples); ``energy_J`` with
regeneration "none"; ``energy_J`` and ``E_inverter_J`` where k_i1 ≠ 0; ``energy_J``,
``E_copper_J``, ``P_loss_mean_W`` (and ``E_inverter_J`` if k_i2 ≠ 0) where k_t2 ≠ 0. Every
margin and ``feasible`` are always computed. (With ``thermal="losses"`` pairs with
k_t2 ≠ 0 are never pruned: their mean-loss margin needs the samples.) ``fill_exact``
re-scores chosen rows (e.g. the pairs nearest the continuous optimum) the plain way when
their energy is wanted.

With ``prune_all`` (a whole pool, :mod:`mdsel.select.pool`, which reads ``feasible`` and
the objective's column only) the voltage check is decided without the samples where it
can be: passed where the peak |M| is below the envelope at the cycle's top speed, or in
each of 16 speed bands below the envelope at the band's top (:func:`voltage_passes`:
``M_volt_*`` are then NaN, "not computed", on feasible pairs too), failed where the
model's check fails at one of the candidate samples of the peak torque (``M_volt_*`` then
hold that sample's values, a violation but not necessarily the least margin, and the pair
counts as pruned); and with net regeneration the survivors integrate only their current,
so ``E_braking_J`` is NaN on every pair.

Memory: each chunk holds at most ``settings.chunk_values`` values per intermediate array;
the closed-form and kernel loops use chunks of ``CACHE_VALUES`` values (≈ 0.5 MB per array),
which stay in the CPU cache — several times faster than large chunks on this
memory-bound arithmetic.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from mdsel.load.profile import Profile
from mdsel.model.axis import torque_coefficients, torque_square_integral, torque_square_scale
from mdsel.model.inverter import inverter_loss
from mdsel.model.limits import active_limits, mark_feasible
from mdsel.model.moments import ProfileMoments, moments_of
from mdsel.model.motor import copper_loss, current_from_torque, iron_loss
from mdsel.model.pair import (
    ENERGY_TERMS,
    MOTOR_KEYS,
    REDUCER_KEYS,
    VOLTAGE_KEYS,
    EvalSettings,
    class_moments,
    energy_terms,
    limit_columns,
    overload_known,
    score_pairs,
    voltage_check,
    voltage_known,
)
from mdsel.model.voltage import voltage_torque
from mdsel.pairs.evaluate import evaluate_pairs, gather, mark_not_computed

DEFAULT_SETTINGS = EvalSettings()
CACHE_VALUES = 1 << 16  # values per intermediate array in the loops: stays in CPU cache
RANK_TOL = 1e-12  # relative singular value below which the sample cloud is flat
HULL_MIN_VALUES = 5_000_000  # pairs × samples of a class below which no hull is built
BAND = 1e-7  # relative band around a closed-form constraint limit sent to the exact path
COND_MAX = 1e6  # max (Σ|coef|·rms)² / ∫M²: beyond, ∫M² from moments may lose > 1e-10
# what the model's voltage check (model.pair) reads of a pair
VOLTAGE_COLS = (*VOLTAGE_KEYS, "k_t1", "k_t2", "M_max_eff_Nm")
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
    from scipy.spatial import ConvexHull  # 0.3 s to import: only when a hull is built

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


def evaluate_fast(
    profile: Profile,
    motors: pd.DataFrame,
    reducers: pd.DataFrame,
    im: np.ndarray,
    ir: np.ndarray,
    settings: EvalSettings = DEFAULT_SETTINGS,
    progress=None,
    stats: dict | None = None,
    moments: ProfileMoments | None = None,
    prune_all: bool = False,
) -> pd.DataFrame:
    """Score pairs (motors.iloc[im], reducers.iloc[ir]) like
    :func:`~mdsel.pairs.evaluate.evaluate_pairs`, pruning infeasible pairs in closed form
    (module docstring). ``progress(done, total)`` is called as pairs are settled;
    ``stats`` (a dict) receives counts and timings; ``moments`` the profile's
    :class:`~mdsel.model.moments.ProfileMoments` (built here if None). ``prune_all``:
    prune pairs with k_t2 ≠ 0 too (their sampled columns, I_RMS and the energies, are then
    NaN, "not computed"; ``feasible`` is the same): a whole pool, where most real motors
    have a quadratic torque law; also the voltage check's proofs without samples and, with
    net regeneration, no ``E_braking_J`` (module docstring)."""
    tic = time.perf_counter()
    mo = moments_of(profile, moments)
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
    cf = _closed_forms(mo, m, r, settings)
    st["classes"] = len(cf.uniq)
    M_peak = _peak_torque(profile, cf, settings, st)
    with np.errstate(invalid="ignore"):
        I_peak = current_from_torque(M_peak, cf.k_t1, m["k_t2"])
    I_peak = np.where(np.isnan(I_peak) & cf.ok, np.inf, I_peak)
    st["t_closed_s"] = time.perf_counter() - tic
    res = _closed_columns(profile, mo, m, r, n, settings, cf, M_peak, I_peak)
    _energy_columns(res, mo, m, r, cf, settings, mode)

    pruned, exact, surv = _classify(res, settings, cf, prune_all)
    # the drive's overload time ("drive_overload") is checked at every sample: the pairs
    # that have one and are not proven infeasible go to the exact path (pruned ones keep
    # it NaN, "not computed", like their per-sample energies)
    over = overload_known(m) & ~pruned
    exact |= over
    surv &= ~over
    # the voltage-limited torque (LIMITS["voltage_torque"]): checked sample by sample in
    # the survivor loop by the model's own function; with ``prune_all``, not where the
    # closed form proves it passes at every sample (:func:`voltage_passes`)
    volt = surv & voltage_known(m)
    if prune_all:
        passes = volt & voltage_passes(profile.omega_l, m, cf.beta, M_peak)
        volt &= ~passes
        fails = _voltage_fails(profile, m, cf, volt)
        for k, v in (("M_volt_Nm", cf.M_volt), ("M_volt_lim_Nm", cf.M_volt_lim)):
            res[k][fails] = v[fails]
        volt &= ~fails
        surv &= ~fails
        pruned |= fails
        binned = _voltage_passes_binned(profile, m, cf, volt)
        volt &= ~binned
        st.update(
            voltage_passed=int(passes.sum() + binned.sum()),
            voltage_passed_bands=int(binned.sum()),
            voltage_failed=int(fails.sum()),
        )
    st.update(pruned=int(pruned.sum()), survivors=int(surv.sum()), voltage_sampled=int(volt.sum()))
    done = int(pruned.sum())
    if progress is not None:
        progress(done, n)
    tic2 = time.perf_counter()
    power = not (prune_all and mode == "net")  # a pool's net energy needs no P_el samples
    done = _score_survivors(profile, m, cf, surv, settings, mode, done, progress, volt, power)
    for k, v in (("M_volt_Nm", cf.M_volt), ("M_volt_lim_Nm", cf.M_volt_lim)):
        res[k][volt] = v[volt]
    _energy_columns(res, mo, m, r, cf, settings, mode)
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
    _score_exact(profile, mo, m, r, res, exact, settings, done, progress, st)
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
    cm: dict  # the moments of each pair's class (model.pair.class_moments)
    uniq: np.ndarray  # the classes' (η_dir, η_inv)
    beta: np.ndarray
    coef: np.ndarray  # (a, c, b) of M = a ω̇ + c ω + b L̂ per pair (Eq. 22)
    k_t1: np.ndarray
    Q: np.ndarray  # ∫ M² dt
    ok: np.ndarray  # treatable in closed form
    linear: np.ndarray  # k_t2 = 0
    M_rms: np.ndarray
    loss: np.ndarray  # (c0, c1, c2): copper + inverter loss = c0 + c1 |M| + c2 M² (k_t2 = 0)
    int_I2: np.ndarray  # ∫ I² dt: closed form where k_t2 = 0, from the samples for survivors
    int_abs_I: np.ndarray  # ∫ |I| dt where needed (k_i1 ≠ 0): from the samples, else 0/NaN
    E_pos: np.ndarray  # ∫ max(P_el, 0) dt (samples; NaN where not computed)
    E_braking: np.ndarray  # ∫ max(−P_el, 0) dt (samples; NaN where not computed)
    M_volt: np.ndarray  # |M| at the sample of least voltage margin (samples; else NaN)
    M_volt_lim: np.ndarray  # M_v there (samples; NaN where not computed)
    cand: dict = field(default_factory=dict)  # (class, damped) -> the peak's candidate samples


def _linear_current(x, k_t1, k_t2):
    """Eq. 8 applied to an integral of |M|: with k_t2 = 0 the law I = g⁻¹(|M|) is homogeneous
    of degree 1 (I = |M|/k_t1), so ∫ |I| dt = g⁻¹(∫ |M| dt) and ∫ I² dt = g⁻¹(g⁻¹(∫ M² dt))
    (tests/model/test_motor.py checks the homogeneity)."""
    return current_from_torque(x, k_t1, k_t2)


def _loss_polynomial(m: dict, scale: np.ndarray, linear: np.ndarray):
    """Copper plus inverter loss (Eq. 9, 12) of a linear-law motor as a polynomial in |M|,
    ``c0 + c1 |M| + c2 M²``, read off the model's own loss functions at |M| = 0, s, 2 s
    (s = ``scale``, the pair's RMS torque) and checked at 3 s: returns (n, 3) coefficients
    and where the check holds (a loss law that is no quadratic in I sends the pair to the
    exact path)."""
    s = np.where(np.isfinite(scale) & (scale > 0), scale, 1.0)

    def loss(x):
        I = _linear_current(x, m["k_t1"], m["k_t2"])  # Eq. 8
        P_cu = copper_loss(I, m["R_ohm"], m["d_r"])  # Eq. 9
        return P_cu + inverter_loss(I, m["k_i0"], m["k_i1"], m["k_i2"])  # Eq. 12

    p0, p1, p2, p3 = (loss(k * s) for k in (0.0, 1.0, 2.0, 3.0))
    c2 = (p2 - 2 * p1 + p0) / (2 * s * s)
    c1 = (p1 - p0) / s - c2 * s
    fit = p0 + 3 * s * c1 + 9 * s * s * c2
    good = linear & (np.abs(fit - p3) <= 1e-9 * (np.abs(p0) + np.abs(p3)))
    return np.stack([p0, c1, c2], axis=1), good


def _closed_forms(mo: ProfileMoments, m: dict, r: dict, settings: EvalSettings) -> _ClosedForms:
    """∫M², the RMS torque and the current integrals of every pair from the moments of the
    profile (module docstring), by the model's functions, and which pairs they are exact
    for (``ok``)."""
    t_c = mo.t_c
    # efficiency classes: L̂ = L/η̂ (Eq. 1-2) per distinct (η_dir, η_inv)
    cls, refl, uniq = mo.classes(r["eta_dir"], r["eta_inv"])
    cm = class_moments(refl, cls)

    beta = r["beta"]
    J = m["J_m_kgm2"] + r["J_r_kgm2"]
    a, c, b = torque_coefficients(beta, m["J_m_kgm2"], r["J_r_kgm2"], m["d_m"])  # Eq. 22
    k_t1, k_t2 = m["k_t1"], m["k_t2"]
    Q = torque_square_integral(a, c, b, mo, cm["dL"], cm["wL"], cm["LL"])  # ∫ M² dt
    scale = torque_square_scale(a, c, b, mo, cm["LL"])
    with np.errstate(invalid="ignore", divide="ignore"):
        ok = (
            np.all(np.isfinite(np.stack([m[k] for k in NEEDED])), axis=0)
            & np.isfinite(beta) & (beta > 0) & np.isfinite(J) & (k_t1 > 0)
            & np.all(np.isfinite(uniq), axis=1)[cls]
            & np.all(np.isfinite(cm["L_hat_u"]), axis=1)[cls]
            & (Q > 0) & (scale <= COND_MAX * Q)
        )  # fmt: skip
    if settings.idle_loss:  # the idle drag sign(ω)·T012 is no linear term: the exact path
        ok &= ~(np.nan_to_num(r["M_idle_Nm"]) > 0)
    linear = k_t2 == 0

    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        M_rms = np.sqrt(np.maximum(Q, 0.0) / t_c)  # Eq. 25
        I_Q = _linear_current(_linear_current(Q, k_t1, k_t2), k_t1, k_t2)  # ∫ I² dt
        int_I2 = np.where(linear, I_Q, np.nan)
        loss, good = _loss_polynomial(m, M_rms, linear)
    ok &= good | ~linear
    n = beta.size
    return _ClosedForms(
        cls=cls, L_hat_u=cm["L_hat_u"], cm=cm, uniq=uniq, beta=beta,
        coef=np.stack([a, c, b], axis=1), k_t1=k_t1, Q=Q, ok=ok, linear=linear, M_rms=M_rms,
        loss=loss, int_I2=int_I2,
        int_abs_I=np.where(m["k_i1"] == 0, 0.0, np.nan),  # ∫|I| needs the samples
        E_pos=np.full(n, np.nan), E_braking=np.full(n, np.nan),
        M_volt=np.full(n, np.nan), M_volt_lim=np.full(n, np.nan),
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
            cf.cand[(u, damped)] = K
            X = np.stack([profile.omega_l_dot[K], profile.omega_l[K], L_hat_u[u][K]])
            step = max(1, min(settings.chunk_values, CACHE_VALUES) // K.size)
            for s0 in range(0, sel.size, step):
                ss = sel[s0 : s0 + step]
                Mk = _torque(coef[ss], X)
                M_peak[ss] = np.maximum(Mk.max(axis=1), -Mk.min(axis=1))
    st.update(candidates_max=max(n_cand, default=0), t_hull_s=t_hull)
    return M_peak


def _closed_columns(profile, mo, m, r, n, settings, cf: _ClosedForms, M_peak, I_peak):
    """The result columns as far as the closed forms give them (own, writable arrays);
    the energy columns come from :func:`_energy_columns`."""
    res = limit_columns(profile, m, r, n, settings.inertia_ratio_max, mo)  # as score_pairs
    with np.errstate(invalid="ignore"):
        # Eq. 8 with k_t2 = 0 (homogeneous): I_RMS = g⁻¹(M_RMS); else from the samples
        I_rms = np.where(cf.linear, _linear_current(cf.M_rms, cf.k_t1, m["k_t2"]), np.nan)
    res.update({"M_rms_Nm": cf.M_rms, "I_rms_A": I_rms, "M_peak_Nm": M_peak, "I_peak_A": I_peak})
    # score_pairs' order; the voltage check (M_volt_*) needs the samples: the exact path
    for k in (
        "energy_J",
        *ENERGY_TERMS,
        "E_braking_J",
        "M_volt_Nm",
        "M_volt_lim_Nm",
        "t_overload_s",
    ):
        res[k] = np.full(n, np.nan)
    res["P_loss_mean_W"] = np.full(n, np.nan)
    return {k: np.array(v, dtype=float) for k, v in res.items()}  # own, writable columns


def _energy_columns(res, mo, m, r, cf: _ClosedForms, settings, mode) -> None:
    """The energy columns of ``res`` from the current integrals known so far, by the
    model's :func:`~mdsel.model.pair.energy_terms` (NaN where an integral is unknown)."""
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        E = energy_terms(mo, m, r, cf.cm, cf.int_I2, cf.int_abs_I, settings.idle_loss)
        for k in ENERGY_TERMS:
            res[k] = np.array(E[k], dtype=float)
        res["E_braking_J"] = cf.E_braking.copy()
        res["energy_J"] = np.array(E["E_net"] if mode == "net" else cf.E_pos, dtype=float)
        res["P_loss_mean_W"] = (res["E_copper_J"] + res["E_iron_J"]) / mo.t_c
        sampled = ~cf.linear & ~np.isnan(cf.int_I2)
        res["I_rms_A"][sampled] = np.sqrt(cf.int_I2[sampled] / mo.t_c)


def _classify(res: dict, settings: EvalSettings, cf: _ClosedForms, prune_all: bool = False):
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
    # (unless ``prune_all``: a pool's feasible pairs are wanted, not every margin)
    if not prune_all:
        pruned &= cf.linear
    exact = ~cf.ok | (near & ~pruned)
    pruned &= ~exact
    return pruned, exact, ~pruned & ~exact


def voltage_passes(omega_l: np.ndarray, m: dict, beta: np.ndarray, M_peak: np.ndarray):
    """Pairs whose peak |M| is below their voltage-limited torque at the top motor speed of
    the load speeds ``omega_l`` (by a relative ``BAND``): they pass ``voltage_torque`` at
    every sample of those speeds.

    Why: the model's envelope (:func:`mdsel.model.voltage.voltage_torque`) falls with
    |ω_m| when motoring — |V|² = (R I + E)² + (X I)² grows with |ω_m| at any I ≥ 0 (E and
    X grow), so its largest root I_v shrinks, and Eq. 6 up to its vertex and the cap M_max
    keep the order — and a generating sample's root (the resistive drop against E) is
    never below the motoring one at the same speed. So M_v(ω_m(t)) ≥ M_v,motoring(max
    |ω_m|) at every sample; β max|ω_l| is the largest β|ω_l(t)| to the bit (rounding is
    monotone). False where the envelope's data are unknown."""
    w_top = beta * float(np.max(np.abs(omega_l), initial=0.0))
    Mv = voltage_torque(
        w_top, m["k_e_Vs_rad"], m["R_ohm"], m["L_H"], m["pole_pairs"], m["V_DC_V"],
        m["k_t1"], m["k_t2"], m["M_max_eff_Nm"], motoring=True,
    )  # fmt: skip
    with np.errstate(invalid="ignore"):
        return M_peak <= Mv - BAND * (np.abs(Mv) + np.abs(M_peak))


def _voltage_passes_binned(profile: Profile, m: dict, cf: _ClosedForms, volt, bins: int = 16):
    """Pairs of ``volt`` that pass ``voltage_torque`` at every sample by
    :func:`voltage_passes` applied to each of ``bins`` equal spans of |ω_l|: within a
    band, the peak |M| over its samples (exact, over the hull vertices of its points, as
    :func:`_peak_torque`) below the envelope at the band's top speed."""
    out = np.zeros(volt.size, dtype=bool)
    if not volt.any():
        return out
    speed = np.abs(profile.omega_l)
    edges = np.linspace(0.0, float(speed.max(initial=0.0)), bins + 1)[1:-1]
    band_of = np.searchsorted(edges, speed)  # equal spans of |ω_l|
    bands = [b for b in (np.flatnonzero(band_of == j) for j in range(bins)) if b.size]
    damped = cf.coef[:, 1] != 0
    for u in range(len(cf.uniq)):
        for d in (False, True):
            sel = np.flatnonzero(volt & (cf.cls == u) & (damped == d))
            if not sel.size:
                continue
            ok = np.ones(sel.size, dtype=bool)
            for b in bands:
                F = np.column_stack(
                    [profile.omega_l_dot[b], cf.L_hat_u[u][b]] + ([profile.omega_l[b]] if d else [])
                )
                K = b[_candidates(F)]
                X = np.stack([profile.omega_l_dot[K], profile.omega_l[K], cf.L_hat_u[u][K]])
                peak = np.empty(sel.size)
                step = max(1, CACHE_VALUES // K.size)
                for s0 in range(0, sel.size, step):
                    Mk = _torque(cf.coef[sel[s0 : s0 + step]], X)
                    peak[s0 : s0 + step] = np.maximum(Mk.max(axis=1), -Mk.min(axis=1))
                mm = {k: m[k][sel] for k in VOLTAGE_COLS}
                ok &= voltage_passes(speed[b], mm, cf.beta[sel], peak)
            out[sel[ok]] = True
    return out


def _voltage_fails(profile: Profile, m: dict, cf: _ClosedForms, volt: np.ndarray):
    """Pairs of ``volt`` that fail ``voltage_torque`` at one of the candidate samples of
    their peak torque (``cf.cand``): the model's own check there (the torque samples are
    the exact path's bits), so the least margin over all samples is negative too — the
    pair is infeasible. Their ``cf.M_volt``, ``cf.M_volt_lim`` get (|M|, M_v) at that
    sample (a violation; not necessarily the least margin)."""
    out = np.zeros(volt.size, dtype=bool)
    damped = cf.coef[:, 1] != 0
    for (u, d), K in cf.cand.items():
        sel = np.flatnonzero(volt & (cf.cls == u) & (damped == d))
        if not sel.size:
            continue
        X = np.stack([profile.omega_l_dot[K], profile.omega_l[K], cf.L_hat_u[u][K]])
        step = max(1, CACHE_VALUES // K.size)
        for s0 in range(0, sel.size, step):
            ss = sel[s0 : s0 + step]
            M = _torque(cf.coef[ss], X)
            col = {k: m[k][ss, None] for k in VOLTAGE_COLS}
            omega_m = cf.beta[ss, None] * profile.omega_l[K]  # ω_m = β ω_l
            with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                v, lim = voltage_check(M, omega_m, col)
                bad = v > lim
            cf.M_volt[ss[bad]], cf.M_volt_lim[ss[bad]] = v[bad], lim[bad]
            out[ss[bad]] = True
    return out


def _score_survivors(
    profile, m, cf: _ClosedForms, surv, settings, mode, done, progress, volt, power=True
):
    """The per-sample integrals of the survivors, into ``cf``, and the voltage check of
    those of ``volt`` (the model's own, at the same torque samples); returns the pairs
    settled. ``power`` False: only the current integrals (no ``E_braking_J``)."""
    n, linear = cf.ok.size, cf.linear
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
                if not (power or volt[ss].any() or not lin or np.any(par["k_i1"] != 0)):
                    done += ss.size  # linear law, no ∫|I| wanted: all in closed form
                    continue
                M = _torque(cf.coef[ss], X)
                if volt[ss].any():  # M and ω_m = β ω_l are the exact path's bits
                    col = {k: m[k][ss, None] for k in VOLTAGE_COLS}
                    omega_m = cf.beta[ss, None] * profile.omega_l  # ω_m = β ω_l
                    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                        v, lim = voltage_check(M, omega_m, col)
                    sv = volt[ss]
                    cf.M_volt[ss[sv]], cf.M_volt_lim[ss[sv]] = v[sv], lim[sv]
                loss = cf.loss[ss] if lin else None
                if power:
                    out = _kernel(profile, M, par, cf.beta[ss], loss, mode)
                    cf.E_braking[ss] = out["E_braking_J"]
                else:
                    out = _current_integrals(profile, M, par, loss)
                if mode == "none":
                    cf.E_pos[ss] = out["E_pos"]
                if "int_abs_I" in out:
                    cf.int_abs_I[ss] = out["int_abs_I"]
                if not lin:
                    cf.int_I2[ss] = out["int_I2"]
                done += ss.size
                if progress is not None:
                    progress(done, n)
    return done


def _score_exact(profile, mo, m, r, res, exact, settings, done, progress, st) -> None:
    """The pairs of ``exact`` scored by the pair model (:func:`score_pairs`), into ``res``."""
    n = exact.size
    sel = np.flatnonzero(exact)
    st["exact"] = int(sel.size)
    step = max(1, settings.chunk_values // profile.n)
    for s0 in range(0, sel.size, step):
        ss = sel[s0 : s0 + step]
        ex = score_pairs(
            profile,
            {k: v[ss] for k, v in m.items()},
            {k: v[ss] for k, v in r.items()},
            settings,
            moments=mo,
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
    """Eq. 22 for a chunk, M = a ω̇ + c ω + b L̂, in the order of
    :func:`mdsel.model.axis.motor_torque` (the same bits): coef (k, 3) = (a, c, b) from
    :func:`~mdsel.model.axis.torque_coefficients`, X (3, n) = (ω̇, ω, L̂)."""
    M = coef[:, 0:1] * X[0]
    if np.any(coef[:, 1] != 0):  # c ω adds +0.0 where d_m = 0: skipped, same bits
        M += coef[:, 1:2] * X[1]
    M += coef[:, 2:3] * X[2]
    return M


def _integral(x: np.ndarray, w: np.ndarray) -> np.ndarray:
    """x @ w row by row, without BLAS (see above)."""
    return np.einsum("ij,j->i", x, w)


def _current_integrals(profile: Profile, M: np.ndarray, m: dict, loss) -> dict:
    """Of :func:`_kernel`'s integrals only ∫ I² dt (k_t2 ≠ 0: Eq. 8 sample by sample, the
    same bits) and ∫ |I| dt (where some k_i1 ≠ 0): what the net energy (Eq. 27) and I_RMS
    need when the braking energy is not wanted."""
    w = profile.w
    out = {}
    if loss is not None:  # linear law: ∫ I² dt is closed form
        if np.any(m["k_i1"] != 0):
            out["int_abs_I"] = _linear_current(_integral(np.abs(M), w), m["k_t1"], m["k_t2"])
        return out
    with np.errstate(invalid="ignore"):
        I = current_from_torque(M, m["k_t1"][:, None], m["k_t2"][:, None])  # Eq. 23
    I = np.where(np.isnan(I), np.inf, I)
    with np.errstate(invalid="ignore"):
        out["int_I2"] = _integral(I * I, w)  # ∫ I² dt, for I_RMS, Eq. 9, 12
        if np.any(m["k_i1"] != 0):
            out["int_abs_I"] = _integral(I, w)  # ∫ |I| dt (I ≥ 0), Eq. 12
    return out


def _kernel(profile: Profile, M: np.ndarray, m: dict, beta: np.ndarray, loss, mode: str):
    """Per-sample terms of Eq. 24/27 for a chunk of pairs with torque samples ``M``
    (chunk, n_t), overwriting ``M``'s memory as little as possible. ``loss`` (chunk, 3):
    the linear-law pairs' copper + inverter loss as c0 + c1 |M| + c2 M² (read off the
    model's loss functions, :func:`_loss_polynomial`); None: the current from Eq. 8 and
    the model's loss functions sample by sample (k_t2 ≠ 0)."""
    w = profile.w
    col = {k: v[:, None] for k, v in m.items()}
    out = {}
    omega_m = beta[:, None] * profile.omega_l  # ω_m = β ω_l
    if loss is not None:
        # P_el = M ω_m + c2 M² + c1 |M| + c0 + P_fe(ω_m)   (Eq. 9, 10, 12, 24)
        P = loss[:, 2:3] * M
        P += omega_m
        P *= M
        if np.any(m["k_i1"] != 0):
            absM = np.abs(M)
            out["int_abs_I"] = _linear_current(_integral(absM, w), m["k_t1"], m["k_t2"])
            absM *= loss[:, 1:2]
            P += absM
            del absM
        P += loss[:, 0:1]
    else:
        with np.errstate(invalid="ignore"):
            I = current_from_torque(M, col["k_t1"], col["k_t2"])  # Eq. 23
        I = np.where(np.isnan(I), np.inf, I)
        P_cu = copper_loss(I, col["R_ohm"], col["d_r"])  # Eq. 9
        P_inv = inverter_loss(I, col["k_i0"], col["k_i1"], col["k_i2"])  # Eq. 12
        with np.errstate(invalid="ignore"):
            out["int_I2"] = _integral(I * I, w)  # ∫ I² dt, for I_RMS, Eq. 9, 12
            out["int_abs_I"] = _integral(I, w)  # ∫ |I| dt (I ≥ 0), Eq. 12
        P = M * omega_m
        P += P_cu
        P += P_inv
        del P_cu, P_inv, I
    if np.any(m["k_f1"] != 0) or np.any(m["k_f2"] != 0):
        P += iron_loss(omega_m, col["k_f1"], col["k_f2"])  # Eq. 10-11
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
