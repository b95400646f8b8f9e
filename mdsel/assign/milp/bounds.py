"""Lower bounds of the energy stage: a Lagrangian relaxation, and exact fixing against an
upper bound."""

from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sp

from mdsel.assign.milp.parts import MOTOR, REDUCER


def greedy(values: np.ndarray, kinds: np.ndarray, caps: dict, total_less=0, kind_less=None):
    """Parts to open in the relaxed problem: the most negative values within the caps (a cap
    on the total and per kind is a laminar matroid, for which greedy is optimal).
    ``total_less``/``kind_less`` tighten the caps by one (room for a forced part)."""
    cand = np.flatnonzero(values < 0)
    cand = cand[np.argsort(values[cand], kind="stable")]
    T: int | None = caps.get("total")
    T = None if T is None else T - total_less
    kc: dict[int, int | None] = {k: caps.get(k) for k in (MOTOR, REDUCER)}
    less = None if kind_less is None else kc[kind_less]
    if kind_less is not None and less is not None:
        kc[kind_less] = less - 1
    if (T is not None and T < 0) or any(v is not None and v < 0 for v in kc.values()):
        return None  # no room for the forced part
    if kc[MOTOR] is None and kc[REDUCER] is None:
        return cand if T is None else cand[:T]
    out: list[int] = []
    used = {MOTOR: 0, REDUCER: 0}
    for g in cand:
        if T is not None and len(out) >= T:
            break
        k = int(kinds[g])
        cap = kc[k]
        if cap is None or used[k] < cap:
            out.append(int(g))
            used[k] += 1
    return np.asarray(out, dtype=np.int64)


class Lagrangian:
    """Lagrangian relaxation of the energy stage: bounds, and exact fixing against a UB.

    Relaxed: the assignment rows ``Σ_{p∈a} x_p = 1`` (multipliers λ_a, free) and the linking
    of the second parts ``Σ_{p∈a, p2(p)=r} x_p <= y_r`` (σ_ar >= 0). Kept: per axis and first
    part g, ``Σ_{p∈a, p1(p)=g} x_p <= y_g`` (columns needing no first part share one
    always-open pseudo part, which is valid: at most one pair per axis), the caps, y binary.
    The subproblem separates by part::

        L(λ, σ) = Σ_a λ_a + V_free + min_{S within the caps} Σ_{g ∈ S} V_g
        V_g = Σ_a min(0, min_{c: p1(c)=g} D[a, c] − λ_a + σ_{a, p2(c)})   (first parts)
        V_r = −Σ_a σ_ar                                                   (second parts)

    Weak duality: L(λ, σ) <= the optimum for every λ and σ >= 0 (the subproblem has the
    integrality property, so max L is the LP bound of the model). Forcing part g open gives
    the bound ``L_g`` (the best selection that contains g); forcing pair (a, c) open also
    forces its parts and replaces the axis's term, adding ``R_ac − min(0, V_{a, p1(c)})``.
    A pair whose forced bound exceeds UB (the value of a known solution) is in no solution of
    value <= UB, hence in no optimal solution: it is removed. Rounds repeat on the reduced
    matrix; every solution of value <= UB survives each round, so the optimum is kept.
    """

    def __init__(self, D, p1, p2, kinds, caps):
        self.n = D.shape[0]
        self.G = len(kinds)
        self.kinds, self.caps = kinds, caps
        self.is_p2 = np.zeros(self.G, bool)
        self.is_p2[p2[p2 >= 0]] = True
        self._set(D, p1, p2, np.arange(D.shape[1]))

    def _set(self, D, p1, p2, col_id):
        G = self.G
        key = np.where(p1 >= 0, p1, G)  # G: the pseudo part of columns needing no first part
        o = np.argsort(key, kind="stable")
        self.D, self.p1, self.p2, self.col_id = D[:, o], p1[o], p2[o], col_id[o]
        k = key[o]
        C = len(k)
        self.starts = np.flatnonzero(np.r_[True, k[1:] != k[:-1]]) if C else np.zeros(0, int)
        self.seg_part = k[self.starts]
        self.seg_of_col = np.repeat(np.arange(len(self.starts)), np.diff(np.r_[self.starts, C]))
        self.singleton = len(self.starts) == C
        self.has_p2 = bool((p2 >= 0).any())
        if self.has_p2:
            p2i = np.where(p2[o] >= 0, p2[o], G)
            self.P2 = sp.csr_matrix((np.ones(C), (np.arange(C), p2i)), shape=(C, G + 1))
            self.p2i = p2i

    def evaluate(self, lam, sig):
        G = self.G
        Rp = self.D - lam[:, None]
        if self.has_p2:
            Rp += np.c_[sig, np.zeros(self.n)][:, self.p2i]
        V = Rp if self.singleton else np.minimum.reduceat(Rp, self.starts, axis=1)
        seg_val = np.minimum(V, 0.0).sum(axis=0)
        free_seg = self.seg_part == G
        val = np.zeros(G)
        val[self.seg_part[~free_seg]] = seg_val[~free_seg]
        if self.has_p2:
            val -= sig.sum(axis=0)  # σ is zero outside the second parts
        free_val = float(seg_val[free_seg].sum())
        sel = greedy(val, self.kinds, self.caps)
        L = float(lam.sum() + free_val + val[sel].sum())
        return {
            "L": L,
            "Rp": Rp,
            "V": V,
            "val": val,
            "sel": sel,
            "free_val": free_val,
            "base": float(lam.sum() + free_val),
        }

    def subgradient(self, ev):
        open_part = np.r_[np.zeros(self.G, bool), True]
        open_part[ev["sel"]] = True
        open_seg = open_part[self.seg_part]
        V = ev["V"]
        g_lam = 1.0 - (V[:, open_seg] < 0).sum(axis=1)
        g_sig = None
        if self.has_p2:
            Vx = V[:, self.seg_of_col] if not self.singleton else V
            x = (ev["Rp"] <= Vx) & (Vx < 0) & open_seg[self.seg_of_col][None, :]
            g_sig = np.asarray(self.P2.T @ x.T.astype(float)).T[:, : self.G].copy()
            g_sig -= open_part[None, : self.G]
            g_sig[:, ~self.is_p2] = 0.0
        return g_lam, g_sig

    def pair_bounds(self, ev):
        """Forced bound of every working pair (n, C_work)."""
        G, val = self.G, ev["val"]
        Lg = np.full(G + 1, np.inf)
        Lg[G] = ev["L"]
        Lg[ev["sel"]] = ev["L"]
        not_sel = np.ones(G, bool)
        not_sel[ev["sel"]] = False
        for k in (MOTOR, REDUCER):
            mask = not_sel & (self.kinds == k)
            if not mask.any():
                continue
            sel_k = greedy(val, self.kinds, self.caps, total_less=1, kind_less=k)
            if sel_k is not None:
                Lg[:G][mask] = ev["base"] + val[sel_k].sum() + val[mask]
        p1i = np.where(self.p1 >= 0, self.p1, G)
        part_b = Lg[p1i]
        if self.has_p2:
            part_b = np.maximum(part_b, Lg[self.p2i])
        V = ev["V"] if self.singleton else ev["V"][:, self.seg_of_col]
        return part_b[None, :] + (ev["Rp"] - np.minimum(V, 0.0))

    def shrink(self, keep_pair):
        D = np.where(keep_pair, self.D, np.inf)
        alive = np.isfinite(D).any(axis=0)
        self._set(D[:, alive], self.p1[alive], self.p2[alive], self.col_id[alive])

    def run(
        self, UB, lam, sig, n_cols, max_iter=3000, fix_every=25, patience=150, time_budget_s=None,
        stop_gap=0.0,
    ):  # fmt: skip
        """Subgradient ascent (Polyak steps towards UB, halved after 50 steps without
        progress), shrinking the working matrix every ``fix_every`` steps; stops when L
        reaches UB (within ``stop_gap``: UB is then proven that close to the optimum), after
        ``patience`` steps without real progress, or at the budget.
        Returns (best L, λ, σ, kept pairs as an (n, n_cols) mask over the original columns)."""
        t_end = None if time_budget_s is None else time.perf_counter() + time_budget_s
        tol = 1e-9 * (1.0 + abs(UB))
        stop = max(tol, float(stop_gap))
        best = (-np.inf, lam.copy(), sig.copy())
        theta, stall, last_progress, ref = 2.0, 0, 0, -np.inf
        for it in range(max_iter):
            ev = self.evaluate(lam, sig)
            if ev["L"] > best[0]:
                best, stall = (ev["L"], lam.copy(), sig.copy()), 0
            else:
                stall += 1
                if stall >= 50:
                    theta, stall = theta / 2, 0
            if best[0] > ref + 1e-6 * (UB - ref if np.isfinite(ref) else 1.0):
                ref, last_progress = best[0], it
            if (
                UB - best[0] <= stop
                or theta < 1e-5
                or it - last_progress > patience
                or (t_end is not None and time.perf_counter() > t_end)
            ):
                break
            if (it + 1) % fix_every == 0:
                ev_b = self.evaluate(best[1], best[2])
                self.shrink(self.pair_bounds(ev_b) <= UB + tol)
                continue
            g_lam, g_sig = self.subgradient(ev)
            gg = float(g_lam @ g_lam) + (float((g_sig**2).sum()) if g_sig is not None else 0)
            if gg == 0.0:  # the relaxed solution is feasible and complementary: L is exact
                break
            step = theta * (UB - ev["L"]) / gg
            lam = lam + step * g_lam
            if g_sig is not None:
                sig = np.maximum(sig + step * g_sig, 0.0)
        self.iterations = it + 1
        _, lam, sig = best
        ev = self.evaluate(lam, sig)
        keep = np.isfinite(self.D) & (self.pair_bounds(ev) <= UB + tol)
        full = np.zeros((self.n, n_cols), dtype=bool)
        full[:, self.col_id] = keep
        return ev["L"], lam, sig, full
