r"""The closed loop's variances in the time domain, for checking the frequency-domain metrics.

On the design road (white path velocities of two-sided intensity q and a constant left/right
correlation c, `road_shaping.constant_path_correlation`, with the shaping filter's cut-off) the
output covariance is q int_0^inf y(t) C y(t)^T dt, C = [[1, c], [c, 1]], y(t) the response to a
unit impulse of the road velocity at the sensor. The impulse reaches the front wheels at D_f and
the rear wheels at D_r = D_f + w / V; the delays are followed exactly.

- No preview: g(t) = exp(Acl t) E_f + [t >= T] exp(Acl (t - T)) E_r, so the covariance is
  X_ff + X_rr + exp(Acl T) Y + (exp(Acl T) Y)^T, each from a Lyapunov (Sylvester) equation:
  Acl X_ff + X_ff Acl^T + E_f C E_f^T = 0, the same with E_r, and Acl Y + Y Acl^T + E_f C E_r^T = 0.
- Preview: before the last arrival the feedforward u = -R^-1 B^T lambda(t) acts, with
  lambda(t) = sum over the known arrivals still to come of exp(Acl^T (D_j - t)) P E_j, and the
  state is g(t) = sum_{arrived} exp(Acl (t - D_j)) E_j - sum_j L(min(t, D_j)) ... in closed form
  with L(t) = int_0^t exp(Acl s) B R^-1 B^T exp(Acl^T s) ds = L_inf - exp(Acl t) L_inf exp(Acl^T t)
  (Lyapunov again); the integral over [0, D_r] is by composite Gauss-Legendre quadrature
  (graded towards the arrivals, where the fast modes act), the tail after D_r by a Lyapunov
  equation. Independent of the frequency-domain path (no transfer function, no frequency grid).
"""

from __future__ import annotations

import itertools

import numpy as np
import scipy.linalg

from .h2_control import H2Design
from .lqr import road_velocity_intensity
from .road import Road
from .road_shaping import constant_path_correlation

_PANELS = 48
_NODES = 8


def _expm_at(values: np.ndarray, vectors: np.ndarray, inverse: np.ndarray, times: np.ndarray) -> np.ndarray:
    """exp(A t) for each t of `times`, shape (n_t, n, n), from A = V diag(values) V^-1."""
    return ((vectors[None] * np.exp(values[None, None, :] * times[:, None, None])) @ inverse).real


def _nodes(start: float, stop: float) -> tuple[np.ndarray, np.ndarray]:
    """Composite Gauss-Legendre nodes and weights on [start, stop], panels graded geometrically
    towards both ends."""
    if stop <= start:
        return np.zeros(0), np.zeros(0)
    half = (stop - start) / 2
    edges = np.geomspace(1e-9 * half, half, _PANELS // 2)
    edges = np.unique(np.concatenate([start + np.r_[0.0, edges], stop - np.r_[0.0, edges]]))
    x, w = np.polynomial.legendre.leggauss(_NODES)
    mid, width = (edges[1:] + edges[:-1]) / 2, (edges[1:] - edges[:-1]) / 2
    return (mid[:, None] + width[:, None] * x).ravel(), (width[:, None] * w).ravel()


def output_covariance(design: H2Design, road: Road, outputs: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """Covariance (n_out, n_out) of y = C x + D u, `outputs` = (C, D), over all frequencies on the
    design road. `ValueError` for the isotropic coherence (`constant_path_correlation`)."""
    correlation = constant_path_correlation(road)
    noise = road_velocity_intensity(road) * np.array([[1.0, correlation], [correlation, 1.0]])
    acl = design.closed_loop_matrix
    c_out, d_out = outputs
    feedback_rows = c_out - d_out @ design.gain
    arrivals = sorted(design.arrivals, key=lambda arrival: arrival[0])
    last = arrivals[-1][0]

    def lyapunov(source: np.ndarray) -> np.ndarray:
        return scipy.linalg.solve_continuous_lyapunov(acl, -source)

    if not design.has_preview:
        (_, front, _), (delay, rear, _) = arrivals
        cross = scipy.linalg.solve_sylvester(acl, acl.T, -front @ noise @ rear.T)
        shifted = scipy.linalg.expm(acl * delay) @ cross
        state = lyapunov(front @ noise @ front.T) + lyapunov(rear @ noise @ rear.T) + shifted + shifted.T
        return feedback_rows @ state @ feedback_rows.T

    values, vectors = np.linalg.eig(acl)
    inverse = np.linalg.inv(vectors)
    control = design.plant.B @ np.linalg.solve(design.control_weight, design.plant.B.T)
    control_gramian = lyapunov(control)
    feedforward_rows = -d_out @ np.linalg.solve(design.control_weight, design.plant.B.T)

    def response(times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """State g (n_t, n, 2) and adjoint lambda (n_t, n, 2) of the impulse at `times`."""
        state = np.zeros((times.size, acl.shape[0], 2))
        adjoint = np.zeros_like(state)
        for delay, e, known in arrivals:
            arrived = times >= delay
            state[arrived] += _expm_at(values, vectors, inverse, times[arrived] - delay) @ e
            if not known:
                continue
            now = np.minimum(times, delay)
            propagate = _expm_at(values, vectors, inverse, np.maximum(times - delay, 0.0))
            forward = _expm_at(values, vectors, inverse, now)
            gramian = control_gramian - forward @ control_gramian @ forward.transpose(0, 2, 1)  # L(min(t, D))
            back = _expm_at(values, vectors, inverse, delay - now).transpose(0, 2, 1)  # exp(Acl^T (D - t))
            state -= propagate @ gramian @ back @ (design.riccati @ e)
            adjoint[~arrived] += back[~arrived] @ (design.riccati @ e)
        return state, adjoint

    times, weights = _all_nodes([delay for delay, _, _ in arrivals])
    state, adjoint = response(times)
    y = feedback_rows @ state + feedforward_rows @ adjoint
    before = np.einsum("t,tik,kl,tjl->ij", weights, y, noise, y)
    end_state, _ = response(np.array([last]))
    tail = lyapunov(end_state[0] @ noise @ end_state[0].T)
    return before + feedback_rows @ tail @ feedback_rows.T


def _all_nodes(delays: list[float]) -> tuple[np.ndarray, np.ndarray]:
    """Quadrature nodes and weights on [0, the last delay], panels graded towards each delay."""
    edges = [0.0, *delays]
    parts = [_nodes(a, b) for a, b in itertools.pairwise(edges)]
    return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
