"""Machine level: the fewest distinct units that cover every axis, and what each extra unit buys.

Inputs are matrices over axes ``a = 0..A-1`` and candidate units ``u = 0..U-1`` (a unit is
one motor–reducer pair; direct drive is a unit whose reducer is ``None``):

* ``feasible[a, u]`` — unit ``u`` satisfies every constraint of axis ``a`` (Eq. 25–26);
* ``energy[a, u]`` — its energy per cycle [J] (Eq. 27; read only where feasible);
* ``unit_motor[u]``, ``unit_reducer[u]`` — part names, used to count motors and reducers.

The paper selects one *common* unit for all axes (Eq. 32); here the number of distinct parts
is the decision. What is counted (``count``):

``"units"``      distinct units (unit indices)
``"motors"``     distinct motor names
``"reducers"``   distinct reducer names; direct drive needs no reducer and counts nothing
``"parts"``      motors + reducers (direct drive adds its motor only)

Model
-----
Candidates are first merged into *columns* by what is counted (all units of one motor when
counting motors, ...: per axis the cheapest of them; exact, since they use the same parts).
A column needs at most two parts ``p1`` (unit / motor / reducer) and ``p2`` (reducer, in
"parts"). Binary ``y_g`` stocks part ``g``; continuous ``x_p ∈ [0, 1]`` exists only for the
feasible (axis, column) pairs ``p`` (sparse).

* Count stage (fewest parts): a set-cover MILP. Per axis ``a`` and second part ``q`` (or
  none), ``v_aq ∈ [0, 1]``: ``Σ_q v_aq = 1``, ``v_aq <= y_q``, ``v_aq <= Σ_{p1 usable with q on
  a} y_p1``. Exact once ``y`` is binary; for one part per column it is plain set cover over
  the axes.
* Energy stage (least energy with at most ``K`` parts), a p-median problem::

      min Σ_p c_p x_p   s.t.  Σ_{p ∈ a} x_p = 1,   Σ_{p ∈ a, p uses g} x_p <= y_g,   Σ_g y_g <= K

  with the strong per-axis linking (the sum over the axis's pairs of one part). ``x`` need not
  be integer: once ``y`` is binary, each axis takes its cheapest open column, an LP whose
  vertices are integral. The assignment is therefore read from ``y`` in closed form (ties:
  the lowest unit index), never from a possibly fractional ``x``.

Lexicographic order (``fewest_units`` without a cap): the count stage gives ``K_min``, then
the energy stage with ``K = K_min``. With a cap ``max_units=K`` the answer is the least energy
among assignments with *at most* ``K`` parts (which may use fewer).

Exact presolve (each reduction keeps at least one optimal solution of both stages, for every
K — proofs at each function):

1. merging units into columns by what is counted (``parts.collapse``);
2. dominated columns (``presolve.dominated_columns``, counts with one part per column) and, for
   "parts", pairs dominated by the direct drive of the same motor;
3. for the energy stage only: a best-improvement swap search over part sets gives an upper
   bound ``UB`` (a real solution); a Lagrangian relaxation (``bounds.Lagrangian``: the assignment
   rows and the linking of the second parts dualised, subgradient ascent in numpy) gives a
   lower bound and, for every part and pair, the bound with it forced in; what cannot be in
   any solution of value ``<= UB`` is removed. The rest goes to HiGHS through cvxpy,
   warm-started with the UB solution, and HiGHS proves optimality.

Measured on 200 axes × 5,040 units, 2 cores (``benchmarks/bench_milp.py``): HiGHS on the
whole energy-stage model (242,063 pairs) takes ~35 s with the per-axis linking and ~285 s with
the aggregated ``Σ_a x_au <= n_u y_u``; the count stage written as an x-model took ~170 s, as
set cover 0.4 s. With the presolve, the K_min energy stage hands HiGHS 200 pairs and
``fewest_units`` takes ~2 s in all. A single compiled model with a cvxpy Parameter for K
would keep every pair, so it is not used: each K of a trade-off gets its own reduced model.

Energy optimality: HiGHS stops when the primal-dual gap is below ``mip_rel_gap`` (default
1e-7) times the total machine energy Σ_a |min_u w_a E[a, u]|; every result keeps its statuses
and gap. The fixing itself is exact (it only removes what provably cannot beat UB, with a
1e-9 margin).

Layout
------
``parts``         input checks, columns, the part indexing shared with :mod:`mdsel.assign.pool`
``presolve``      exact dominance reductions
``local_search``  the upper bound (a swap search over part sets)
``bounds``        the Lagrangian lower bound and exact fixing
``exact``         HiGHS through cvxpy: the count stage and the reduced energy MILP
``energy``        the energy stage: local search → fixing → MILP
``assign``        :func:`fewest_units`
``sweep``         :func:`tradeoff`
"""

from mdsel.assign.milp.assign import fewest_units
from mdsel.assign.milp.exact import DEFAULT_MIP_REL_GAP
from mdsel.assign.milp.parts import COUNTS, Count
from mdsel.assign.milp.results import AssignmentResult, SweepPoint
from mdsel.assign.milp.sweep import tradeoff

__all__ = [
    "COUNTS",
    "DEFAULT_MIP_REL_GAP",
    "AssignmentResult",
    "Count",
    "SweepPoint",
    "fewest_units",
    "tradeoff",
]
