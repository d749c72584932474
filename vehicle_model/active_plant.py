r"""The full car with a force actuator at each corner, in the coordinates optimal control needs.

The actuator force u_i at corner i acts between body and wheel beside the design's springs
(compression positive, like every corner force: it pushes the body up and the wheel down), so
the corner force is f = Kc zs + u; the springs carry the static weight, the actuators give
every other force (they replace the dampers and the skyhook). With J the body-corner jacobian
(`body_corner_jacobian`), Mb = diag(ms, Iyy, Ixx), m the wheel masses and KT the tire rates::

    zs' = J v - zu'          Mb v' = -J^T (Kc zs + u)          v = (H', P', R')
    zt' = zu' - zr'          m zu'' = Kc zs + u - KT zt

The state is relative, x = (zs1..4, zt1..4, H', P', R', zu1'..zu4', the 8 states of W_k), 23
states, so that a road that rises, pitches or rolls as a plane moves the car with it and no
force: no feedback can act on the road's own level. The road enters through its vertical
velocity zr' at each corner, which for an ISO 8608 road of waviness 2 is white noise
(`road_shaping`). One combination of the positions is the road's own: the body cannot warp, so
warp(zs + zt) = -warp(zr), the road's warp level, which with white velocity is a random walk
(a mode at s = 0 that no feedback moves, and no stationary optimum); the shaping filter's low
cut-off lets it leak away for the design (`road_leak`, the only place the cut-off enters). The
W_k states (`wk_state_space`, the exact rational W_k of ISO 2631-1) filter the driver's
acceleration, so that comfort weighted by W_k is a quadratic form of the state and the optimum
is the optimum of a_w itself.

`ActivePlant.rows` gives each output as y = C x + D u: the driver's acceleration (unweighted
and W_k weighted), the dynamic tire loads, the corner compressions and their rates, and the
actuator forces.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .comfort import wk_state_space
from .modal import body_corner_jacobian
from .parameters import Vehicle
from .suspension import Suspension

N_CORNERS = 4
STATE_NAMES: tuple[str, ...] = (
    *(f"zs{i}" for i in range(1, 5)),
    *(f"zt{i}" for i in range(1, 5)),
    "d(H)/dt",
    "d(P)/dt",
    "d(R)/dt",
    *(f"d(zu{i})/dt" for i in range(1, 5)),
    *(f"wk{i}" for i in range(1, 9)),
)
"""The state of `ActivePlant`: suspension and tire compressions [m], body heave [m/s], pitch and
roll [rad/s] rates, wheel velocities [m/s] (z down), then the W_k filter's states."""

COMPRESSION = slice(0, 4)
TIRE = slice(4, 8)
BODY_RATE = slice(8, 11)
WHEEL_RATE = slice(11, 15)
WK = slice(15, 23)

PATH_CORNERS = {"front": (0, 1), "rear": (3, 2)}
"""The corners (0-based) the left and right wheel paths run under, on each axle: LF, RF in front;
LR, RR behind (corner 4 is the left rear)."""


@dataclass(frozen=True, eq=False)
class ActivePlant:
    """x' = A x + B u + E zr', on `STATE_NAMES`; u the four actuator forces [N], zr' the four
    corner road velocities [m/s]. A (23, 23), B (23, 4), E (23, 4). `road_leak` is what the
    shaping filter's low cut-off adds to A (`road_shaping.ROAD_CUTOFF_SPATIAL_FREQ`): the
    optimal gains are computed on A + road_leak, where the road's level is stationary."""

    vehicle: Vehicle
    A: np.ndarray
    B: np.ndarray
    E: np.ndarray
    road_leak_factors: tuple[np.ndarray, np.ndarray]
    """(p, q), each (23,): `road_leak` = p q^T (it has rank one)."""
    rows: dict[str, tuple[np.ndarray, np.ndarray]]
    """Each output channel as (C (23,), D (4,)): y = C x + D u."""

    @property
    def road_leak(self) -> np.ndarray:
        rows, columns = self.road_leak_factors
        return np.outer(rows, columns)

    def path_input(self, axle: str) -> np.ndarray:
        """E for the road velocities of the left and right wheel paths under `axle`, (23, 2)."""
        return self.E[:, list(PATH_CORNERS[axle])]

    def channel_matrices(self, channels: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
        """C (n, 23) and D (n, 4) of `channels`."""
        return (np.vstack([self.rows[c][0] for c in channels]), np.vstack([self.rows[c][1] for c in channels]))


def active_plant(vehicle: Vehicle, suspension: Suspension, road_cutoff_per_s: float) -> ActivePlant:
    """The car of `vehicle` on the springs of `suspension` (its stiffness only) with an actuator
    at each corner, and the W_k filter of the driver's acceleration; the road's level leaks away
    at `road_cutoff_per_s` [1/s] in `road_leak` (2 pi n_c V, `road_shaping`)."""
    jacobian = body_corner_jacobian(vehicle)
    springs = suspension.corner_matrices(vehicle).stiffness
    body_mass = np.diag([vehicle.sprung_mass, vehicle.pitch_inertia, vehicle.roll_inertia])
    wheel_mass = np.diag(vehicle.unsprung_masses)
    tire_rates = np.diag(vehicle.tire_rates)
    wk_a, wk_b, wk_c, _ = wk_state_space()  # strictly proper: no feedthrough

    n = len(STATE_NAMES)
    a, b, e = np.zeros((n, n)), np.zeros((n, N_CORNERS)), np.zeros((n, N_CORNERS))
    eye = np.eye(N_CORNERS)
    a[COMPRESSION, BODY_RATE] = jacobian
    a[COMPRESSION, WHEEL_RATE] = -eye
    a[TIRE, WHEEL_RATE] = eye
    e[TIRE] = -eye
    # The body cannot warp, so warp(zs + zt) = -warp(zr): the road's warp level. The cut-off lets
    # it leak away, warp(zs + zt)' = ... - alpha warp(zs + zt), through zt (as the road's would).
    warp = np.linalg.svd(jacobian.T)[2][-1]  # the corner pattern J^T annihilates, |warp| = 1
    leak_rows, leak_columns = np.zeros(n), np.zeros(n)
    leak_rows[TIRE] = -road_cutoff_per_s * warp
    leak_columns[COMPRESSION] = leak_columns[TIRE] = warp
    body_per_force = -np.linalg.solve(body_mass, jacobian.T)  # v' per unit corner force, (3, 4)
    wheel_per_force = np.linalg.inv(wheel_mass)
    a[BODY_RATE, COMPRESSION] = body_per_force @ springs
    b[BODY_RATE] = body_per_force
    a[WHEEL_RATE, COMPRESSION] = wheel_per_force @ springs
    a[WHEEL_RATE, TIRE] = -wheel_per_force @ tire_rates
    b[WHEEL_RATE] = wheel_per_force

    driver = np.array([1.0, -vehicle.driver_x, vehicle.driver_y])
    accel_x, accel_u = driver @ a[BODY_RATE], driver @ b[BODY_RATE]
    a[WK, WK] = wk_a
    a[WK] += wk_b @ accel_x[None, :]
    b[WK] = wk_b @ accel_u[None, :]

    zero_x, zero_u = np.zeros(n), np.zeros(N_CORNERS)
    rows: dict[str, tuple[np.ndarray, np.ndarray]] = {
        "driver_accel": (accel_x, accel_u),
        "driver_accel_weighted": (np.concatenate([np.zeros(WK.start), wk_c[0]]), zero_u),
    }
    for i in range(N_CORNERS):
        tire = zero_x.copy()
        tire[TIRE.start + i] = vehicle.tire_rates[i]
        compression = zero_x.copy()
        compression[COMPRESSION.start + i] = 1.0
        rows[f"tire_load_{i + 1}"] = (tire, zero_u)
        rows[f"susp_compression_{i + 1}"] = (compression, zero_u)
        rows[f"susp_rate_{i + 1}"] = (a[COMPRESSION.start + i].copy(), zero_u)
        rows[f"actuator_force_{i + 1}"] = (zero_x, eye[i])
    return ActivePlant(vehicle=vehicle, A=a, B=b, E=e, road_leak_factors=(leak_rows, leak_columns), rows=rows)
