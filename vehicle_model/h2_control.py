r"""The H2 (LQ) optimal actuator forces of the full car, with and without road preview.

With the plant x' = A x + B u + d(t) of `active_plant` and the cost rate z^T z + u^T Rf u,
z = Cz x + Dz u (comfort, tire loads and travel, `cost_rows`), the optimal full state feedback
is u = -K x, K = R^-1 (B^T P + N^T), P from the algebraic Riccati equation with Q = Cz^T Cz,
N = Cz^T Dz, R = Dz^T Dz + Rf (`scipy.linalg.solve_continuous_are`). Without preview the gains are the optimum for road
velocities at the four corners that are white and unknown until they act, with a left/right
correlation that does not vary with frequency (on the isotropic road, see `road_shaping`): the
LQR a designer without preview builds. It is not the best a controller knowing only the car's
state can do on the road: the rear wheels meet the front wheels' road w / V later, which the
state's history holds (a controller that remembers it has the wheelbase preview), and even a
static gain that uses that correlation does better (4 % of the cost on the sedan,
`tests/test_active_independent.py`). With preview the result is the optimum over every
controller that knows the state and the road up to the sensor (the road beyond it is white,
independent of all that is known).

Preview (Bender 1968; Tomizuka 1976; Hac 1992 for the wheelbase). The road velocity a wheel
path has at a point is d = E_j w(t - D_j) at the wheels it reaches D_j after the point:
the front wheels at D_f = L / V after a sensor L ahead of the front axle, the rear wheels
at D_r = D_f + w / V. A controller that knows the road at the sensor knows every disturbance
that arrives within D_j ahead, and the optimum is then the same feedback plus a feedforward of
the road already seen::

    u = -K x - R^-1 B^T lambda(t),   lambda(t) = sum_j int_0^D_j exp(Acl^T tau) P E_j w(t + tau - D_j) dtau

(Acl = A - B K), which in the frequency domain, per unit road velocity at the sensor, is the
exact (delay-free, no Pade) transfer function

    F(s) = -R^-1 B^T (s I + Acl^T)^-1 sum_j (exp(Acl^T D_j) - exp(-s D_j) I) P E_j.

`preview_distance` None: no preview; 0: wheelbase preview (the sensor is the front axle: the
rear wheels' road is known w / V ahead, the front wheels' not at all); L > 0: the road is
known from L ahead of the front axle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from .active_plant import ActivePlant
from .parameters import static_tire_loads
from .validation import check_number

COMFORT_MEASURES: tuple[str, ...] = ("weighted", "unweighted")
"""The comfort term of the cost: the driver's W_k-weighted acceleration (a_w), or unweighted."""


@dataclass(frozen=True)
class ActiveWeights:
    """Weights of the cost E[a^2] + rho_load mean_i E[DLC_i^2] + rho_travel mean_i E[zs_i^2]
    + rho_force mean_i E[u_i^2], a the driver's acceleration (`comfort` one of `COMFORT_MEASURES`),
    DLC_i = F_i / F_static,i the dynamic load coefficient, zs_i the corner travel [m], u_i the
    actuator force [N], means over the four corners. Units: road_holding (m/s^2)^2, travel 1/s^4,
    force (m/s^2)^2/N^2 = 1/kg^2."""

    road_holding: float = 1.0
    travel: float = 1.0
    force: float = 1e-8
    """By default 1 kN of r.m.s. force costs as much as 0.1 m/s^2 of a_w: small, but enough to
    keep the forces out of the band above W_k's 100 Hz, where comfort would not charge for them."""
    comfort: str = "weighted"

    def __post_init__(self) -> None:
        check_number("road_holding weight rho_load [(m/s^2)^2]", self.road_holding, 0.0, 1e12)
        check_number("travel weight rho_travel [1/s^4]", self.travel, 0.0, 1e12)
        check_number("force weight rho_force [1/kg^2]", self.force, 0.0, 1.0)
        if self.comfort not in COMFORT_MEASURES:
            raise ValueError(f"comfort = {self.comfort!r}: allowed {', '.join(COMFORT_MEASURES)}")


def check_weights(weights: object, name: str = "weights") -> ActiveWeights:
    """`weights` if it is an `ActiveWeights` (None: the default ones), else `ValueError` saying
    how to make one (a dict of weights is spelled out as the call that takes it)."""
    if weights is None:
        return ActiveWeights()
    if isinstance(weights, ActiveWeights):
        return weights
    example = "vm.ActiveWeights(road_holding=10.0, travel=1.0)"
    if isinstance(weights, dict):
        example = "vm.ActiveWeights(" + ", ".join(f"{key}={value!r}" for key, value in weights.items()) + ")"
    raise ValueError(f"{name} must be an ActiveWeights, such as {example}; got {weights!r}")


def cost_rows(plant: ActivePlant, weights: ActiveWeights) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cz (9, n), Dz (9, 4) and Rf (4, 4) of the cost rate z^T z + u^T Rf u."""
    comfort = "driver_accel_weighted" if weights.comfort == "weighted" else "driver_accel"
    static = static_tire_loads(plant.vehicle).per_corner
    loads = [f"tire_load_{i}" for i in range(1, 5)]
    travel = [f"susp_compression_{i}" for i in range(1, 5)]
    c_comfort, d_comfort = plant.channel_matrices((comfort,))
    c_load, d_load = plant.channel_matrices(tuple(loads))
    c_travel, d_travel = plant.channel_matrices(tuple(travel))
    load_scale = np.sqrt(weights.road_holding / 4) / static[:, None]
    travel_scale = np.sqrt(weights.travel / 4)
    cz = np.vstack([c_comfort, load_scale * c_load, travel_scale * c_travel])
    dz = np.vstack([d_comfort, load_scale * d_load, travel_scale * d_travel])
    return cz, dz, np.eye(4) * weights.force / 4


@dataclass(frozen=True, eq=False)
class H2Design:
    """The optimal gains on one plant, and where the road reaches the wheels.

    gain K (4, n): u = -K x on the plant's states. riccati P (n, n). arrivals: per axle
    ('front', 'rear'), (delay D_j [s] after the sensor, E_j (n, 2) per unit road velocity of
    the left and right paths, known ahead: bool)."""

    plant: ActivePlant
    weights: ActiveWeights
    gain: np.ndarray
    riccati: np.ndarray
    control_weight: np.ndarray
    arrivals: tuple[tuple[float, np.ndarray, bool], ...]

    @property
    def closed_loop_matrix(self) -> np.ndarray:
        """Acl = A - B K on the design road (with the shaping filter's cut-off)."""
        return self.plant.A + self.plant.road_leak - self.plant.B @ self.gain

    @property
    def has_preview(self) -> bool:
        return any(known for _, _, known in self.arrivals)

    def path_response(self, freq_hz: np.ndarray, *, exact_road: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """The state x (n_freq, n, 2) and actuator forces u (n_freq, 4, 2) per unit road velocity
        [m/s] of the left and right paths at the sensor (the front axle without look-ahead), on
        the ISO road itself (`exact_road`, white velocity: the road's warp level a pure integral)
        or on the design road (with the shaping filter's cut-off). The controller (K and the
        preview feedforward F(s)) is the same on both.

        In the eigenvectors of Acl = V diag(lam) V^-1 every inverse is diagonal: (s I - Acl)^-1 =
        V diag(1 / (s - lam)) V^-1 and (s I + Acl^T)^-1 = V^-T diag(1 / (s + lam)) V^T, with
        V^T exp(Acl^T D) = diag(exp(lam D)) V^T, so F(s) is a sum over the modes.
        """
        s = 2j * np.pi * np.asarray(freq_hz, dtype=float)[:, None, None]
        values, vectors = np.linalg.eig(self.closed_loop_matrix)
        inverse = np.linalg.inv(vectors)
        modal = values[None, :, None]
        rhs = sum(np.exp(-s * delay) * (inverse @ e) for delay, e, _ in self.arrivals)  # (n_freq, n, 2)
        feedforward = np.zeros((s.shape[0], 4, 2), dtype=complex)
        known = [(delay, vectors.T @ self.riccati @ e) for delay, e, seen in self.arrivals if seen]
        if known:
            # (exp(lam D) - exp(-s D)) / (s + lam): finite as s -> -lam (never, every Re lam < 0).
            adjoint = sum((np.exp(modal * delay) - np.exp(-s * delay)) * part for delay, part in known) / (s + modal)
            feedforward = -np.linalg.solve(self.control_weight, self.plant.B.T) @ inverse.T @ adjoint
            rhs = rhs + (inverse @ self.plant.B) @ feedforward
        x = vectors @ (rhs / (s - modal))
        if exact_road:
            # Without the leak p q^T: (sI - Acl + p q^T)^-1 = X - X p q^T X / (1 + q^T X p), X = (sI - Acl)^-1.
            rows, columns = self.plant.road_leak_factors
            x_rows = vectors @ ((inverse @ rows)[None, :, None] / (s - modal))  # X p, (n_freq, n, 1)
            scale = 1 + np.einsum("i,fi->f", columns, x_rows[..., 0])
            x = x - x_rows * (columns @ x)[:, None, :] / scale[:, None, None]
        return x, feedforward - self.gain @ x


def h2_design(
    plant: ActivePlant, weights: ActiveWeights, wheelbase_delay_s: float, preview_delay_s: float | None
) -> H2Design:
    """The optimal design on `plant`; `preview_delay_s` None (no preview) or the time [s] the
    sensor's road takes to reach the front wheels (0: wheelbase preview only)."""
    cz, dz, force = cost_rows(plant, weights)
    q, r, cross = cz.T @ cz, dz.T @ dz + force, cz.T @ dz
    try:
        p = scipy.linalg.solve_continuous_are(plant.A + plant.road_leak, plant.B, q, r, s=cross)
    except (np.linalg.LinAlgError, ValueError) as error:
        raise ValueError(
            f"no optimal controller for weights {weights}: the Riccati equation has no stabilising "
            f"solution ({error}); give every weight > 0, the force weight at least 1e-11 1/kg^2"
        ) from None
    gain = np.linalg.solve(r, plant.B.T @ p + cross.T)
    if not np.all(np.linalg.eigvals(plant.A + plant.road_leak - plant.B @ gain).real < 0):
        raise ValueError(f"no stabilising optimal controller for weights {weights}: give every weight > 0")
    lead = 0.0 if preview_delay_s is None else float(preview_delay_s)
    arrivals = (
        (lead, plant.path_input("front"), preview_delay_s is not None and lead > 0),
        (lead + wheelbase_delay_s, plant.path_input("rear"), preview_delay_s is not None),
    )
    return H2Design(plant, weights, gain, p, r, arrivals)
