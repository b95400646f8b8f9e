"""The serial transmission chain of Sec. 2.1 (Fig. 2, Eq. 3-4).

N blocks connect node 1 (the reducer output, θ_1 = θ_l) to node N+1 (the end-effector,
θ_{N+1} = p). Block i has a transmission ratio τ_i(θ_i) = θ̇_{i+1}/θ̇_i, an inertia J_i(θ_i)
reduced to θ_i, a potential V_i(θ_i) (given through dV_i/dθ_i) and efficiencies η_i,dir,
η_i,inv. Its equilibrium, applied from the end-effector (C_{N+1} = C_p) backwards, gives
the load torque C_1 = L:

    C_i = J_i θ̈_i + ½ dJ_i/dθ_i θ̇_i² + dV_i/dθ_i + τ_i C_{i+1} / η̂_i        (Eq. 3)
    η̂_i = η_i,dir if C_{i+1} θ̇_{i+1} > 0,  1/η_i,inv if C_{i+1} θ̇_{i+1} < 0  (Eq. 4)

The sign of that power is read by ``mdsel.model.reducer.power_sign``: at a sample where
node i+1 is at rest but accelerating (the last instant of a move, or the first), it is
the sign on the side of the move (one-sided, issue 20); where the power is zero otherwise
the direct efficiency is used (then τ_i C_{i+1}/η̂_i is zero or the node is at rest).

Every parameter is a constant or a callable of θ_i (vectorised, SI). Units follow each
node's coordinate: a rotary node has θ [rad], C [N·m], J [kg·m²]; a linear one p [m],
C [N], J is a mass [kg]; τ then has the matching unit (m/rad for a drum of radius r).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from mdsel.model.reducer import eta_hat, power_sign

Param = float | Callable[[np.ndarray], np.ndarray]


def evaluate(param: Param, theta: np.ndarray) -> np.ndarray:
    """A constant or a callable parameter at positions ``theta``, broadcast to its shape."""
    theta = np.asarray(theta, dtype=float)
    value = param(theta) if callable(param) else param
    return np.broadcast_to(np.asarray(value, dtype=float), theta.shape)


def derivative(param: Param, dparam: Param | None, theta: np.ndarray) -> np.ndarray:
    """d(param)/dθ: ``dparam`` if given, 0 for a constant, else a central difference."""
    theta = np.asarray(theta, dtype=float)
    if dparam is not None:
        return evaluate(dparam, theta)
    if not callable(param):
        return np.zeros_like(theta)
    h = 1e-6 * np.maximum(1.0, np.abs(theta))
    return (evaluate(param, theta + h) - evaluate(param, theta - h)) / (2.0 * h)


@dataclass(frozen=True)
class Block:
    """Block i of the chain, between node i and node i+1.

    Parameters
    ----------
    tau : τ_i(θ_i) = θ̇_{i+1}/θ̇_i [node i+1 unit per node i unit, e.g. m/rad]
    J : J_i(θ_i), inertia reduced to θ_i [kg·m² (rotary) or kg (linear)]
    dJ : dJ_i/dθ_i [kg·m²/rad or kg/m]; None: 0 for a constant J, central difference
        for a callable
    dV : dV_i/dθ_i, the generalised force of the potential (e.g. gravity) [N·m or N]
    eta_dir : η_i,dir, efficiency for power flowing towards the end-effector [-]
    eta_inv : η_i,inv, efficiency for power flowing back [-]
    dtau : dτ_i/dθ_i (for θ̈_{i+1} in forward kinematics); None as for ``dJ``
    theta_next : position map θ_{i+1}(θ_i); None: τ θ_i for a constant τ, ∫ τ θ̇_i dt
        (from 0 at t = 0) for a callable one
    """

    tau: Param = 1.0
    J: Param = 0.0
    dJ: Param | None = None
    dV: Param = 0.0
    eta_dir: Param = 1.0
    eta_inv: Param = 1.0
    dtau: Param | None = None
    theta_next: Callable[[np.ndarray], np.ndarray] | None = None

    def __post_init__(self):
        for name in ("eta_dir", "eta_inv"):
            value = getattr(self, name)
            if not callable(value) and not (0.0 < value <= 1.0):
                raise ValueError(f"{name} must be in (0, 1], got {value!r}")
        if not callable(self.tau) and not math.isfinite(self.tau):
            raise ValueError(f"tau must be finite, got {self.tau!r}")


class NodeState(NamedTuple):
    """Kinematic state of one node: θ_i [rad or m], θ̇_i [/s], θ̈_i [/s²]."""

    theta: np.ndarray
    theta_dot: np.ndarray
    theta_ddot: np.ndarray


def _state(theta, theta_dot, theta_ddot) -> NodeState:
    a = [np.asarray(x, dtype=float) for x in (theta, theta_dot, theta_ddot)]
    shape = np.broadcast_shapes(*(x.shape for x in a))
    return NodeState(*(np.broadcast_to(x, shape).astype(float) for x in a))


def forward_kinematics(
    blocks: Sequence[Block], theta, theta_dot, theta_ddot, t=None
) -> list[NodeState]:
    """Node states 1 … N+1 from the reducer-output motion θ_1(t) [rad], θ̇_1, θ̈_1.

    θ̇_{i+1} = τ_i θ̇_i, θ̈_{i+1} = τ_i θ̈_i + dτ_i/dθ_i θ̇_i². ``t`` [s] is needed only to
    integrate θ_{i+1} for a callable τ without ``theta_next``.
    """
    states = [_state(theta, theta_dot, theta_ddot)]
    for i, b in enumerate(blocks):
        th, w, a = states[-1]
        tau = evaluate(b.tau, th)
        if b.theta_next is not None:
            th_next = evaluate(b.theta_next, th)
        elif not callable(b.tau):
            th_next = tau * th
        elif t is None:
            raise ValueError(f"block {i + 1}: a callable tau needs theta_next or the times t")
        else:  # cumulative trapezoid of θ̇_{i+1}
            t = np.asarray(t, dtype=float)
            v = tau * w
            th_next = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
        dtau = derivative(b.tau, b.dtau, th)
        states.append(NodeState(th_next, tau * w, tau * a + dtau * w * w))
    return states


def inverse_kinematics(blocks: Sequence[Block], p, p_dot, p_ddot) -> list[NodeState]:
    """Node states 1 … N+1 from the end-effector motion p(t) [m or rad], ṗ, p̈.

    Only for constant ratios (θ_i = θ_{i+1}/τ_i); position-dependent chains are driven
    from the reducer output with :func:`forward_kinematics`.
    """
    states = [_state(p, p_dot, p_ddot)]
    for i in range(len(blocks) - 1, -1, -1):
        tau = blocks[i].tau
        if callable(tau) or tau == 0.0:
            raise ValueError(
                f"block {i + 1}: inverse kinematics needs a constant, nonzero tau; "
                "use forward_kinematics for a position-dependent ratio"
            )
        states.insert(0, NodeState(*(x / tau for x in states[0])))
    return states


def chain_torques(blocks: Sequence[Block], states: Sequence[NodeState], C_p=0.0):
    """Node torques [C_1, …, C_{N+1}] by Eq. 3-4, from C_{N+1} = C_p backwards.

    Parameters
    ----------
    blocks : the N blocks, block 1 at the reducer output
    states : the N+1 node states (from :func:`forward_kinematics` or
        :func:`inverse_kinematics`)
    C_p : external load on the end-effector, constant or array [N·m or N]
    """
    if len(states) != len(blocks) + 1:
        raise ValueError(f"{len(blocks)} blocks need {len(blocks) + 1} node states")
    C = [np.broadcast_to(np.asarray(C_p, dtype=float), states[-1].theta.shape).astype(float)]
    for i in range(len(blocks) - 1, -1, -1):
        b = blocks[i]
        th, w, a = states[i]
        nxt = states[i + 1]
        power = power_sign(C[0], nxt.theta_dot, nxt.theta_ddot)  # sign of C_{i+1} θ̇_{i+1}
        eta_dir, eta_inv = evaluate(b.eta_dir, th), evaluate(b.eta_inv, th)
        eta_i = eta_hat(power, eta_dir, eta_inv)  # Eq. 4 (one-sided at rest, else direct)
        C_i = evaluate(b.J, th) * a + 0.5 * derivative(b.J, b.dJ, th) * w * w  # Eq. 3
        C_i = C_i + evaluate(b.dV, th) + evaluate(b.tau, th) * C[0] / eta_i  # Eq. 3
        C.insert(0, C_i)
    return C


def load_torque(blocks: Sequence[Block], states: Sequence[NodeState], C_p=0.0) -> np.ndarray:
    """Load torque at the reducer output, L = C_1 (Eq. 3 applied backwards) [N·m]."""
    return chain_torques(blocks, states, C_p)[0]


__all__ = [
    "Block",
    "NodeState",
    "chain_torques",
    "derivative",
    "evaluate",
    "forward_kinematics",
    "inverse_kinematics",
    "load_torque",
]
