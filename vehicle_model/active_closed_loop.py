r"""The optimal active car's closed loop in the full car's own coordinates.

The controller's gain acts on the relative state of `active_plant`; here it is written on the
full car's state (q, q') and the W_k states, with the modal road displacements as inputs (the
tire compressions zt = zu - zr take the road in, so the forces feed it through): the state
space `to_control`, `to_scipy` and `ride_metrics` take, and `optimal_active_drive` drives.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .active_plant import BODY_RATE, COMPRESSION, STATE_NAMES, TIRE, WHEEL_RATE, WK
from .comfort import wk_state_space
from .full_car import COORDINATE_NAMES, INPUT_NAMES, OUTPUT_NAMES, full_car_system
from .h2_control import H2Design
from .linear_system import StateSpace
from .modal import body_corner_jacobian, inverse_modal_transform
from .parameters import Vehicle
from .suspension import Suspension


def springs_only(suspension: Suspension) -> Suspension:
    """The design's springs (its modal stiffness) with no damper and no skyhook."""
    return Suspension(stiffness=suspension.stiffness, damping=np.zeros((4, 4)))


@dataclass(frozen=True, eq=False)
class ClosedLoopSystem:
    """The closed loop as `ride_metrics` takes it: responses to the four modal road inputs, the
    eigenvalues, and the mass and stiffness (springs and tires) of the static numbers."""

    space: StateSpace
    mass: np.ndarray
    stiffness: np.ndarray

    def frequency_response(self, freq_hz: np.ndarray) -> np.ndarray:
        """Complex H(j 2 pi f), shape (n_freq, n_out, 4), from one batched solve."""
        s = 2j * np.pi * np.asarray(freq_hz, dtype=float)[:, None, None]
        n = self.space.A.shape[0]
        inputs = np.broadcast_to(self.space.B, (s.shape[0], *self.space.B.shape))
        x = np.linalg.solve(s * np.eye(n) - self.space.A, inputs)
        return self.space.C @ x + self.space.D

    def eigen(self) -> tuple[np.ndarray, None]:
        return np.linalg.eigvals(self.space.A), None


PREVIEW_FORCE_NAMES: tuple[str, ...] = tuple(f"preview_force_{i}" for i in range(1, 5))
"""The inputs of a preview controller's closed loop beside the road: the feedforward forces [N]."""


def closed_loop_state_space(
    vehicle: Vehicle, suspension: Suspension, design: H2Design, name: str, *, preview_inputs: bool = False
) -> StateSpace:
    """The closed loop in the full car's own coordinates, x = (q, q', W_k states), u = (HR, PR,
    RR, WR) the modal road displacements, y = every channel of `OUTPUT_NAMES` (the actuator
    forces the optimal ones): what `to_control`, `to_scipy` and `ride_metrics` take. With
    `preview_inputs` the inputs go on with `PREVIEW_FORCE_NAMES`, the feedforward forces of the
    road ahead (`active_drive.preview_force`), added to the feedback's at each corner."""
    passive = full_car_system(vehicle, springs_only(suspension))
    road_of_input = inverse_modal_transform(vehicle)  # zr = inv(TF) QR
    n_dof, n_wk = 7, WK.stop - WK.start
    n = 2 * n_dof + n_wk
    # The plant's state from (q, q', W_k) and the road input: zs = S q, zt = zu - zr, zr = inv(TF) QR.
    to_plant, from_road = np.zeros((len(STATE_NAMES), n)), np.zeros((len(STATE_NAMES), 4))
    to_plant[COMPRESSION, :n_dof] = np.hstack([body_corner_jacobian(vehicle), -np.eye(4)])
    to_plant[TIRE, 3:7] = np.eye(4)
    from_road[TIRE] = -road_of_input
    to_plant[BODY_RATE, 7:10] = np.eye(3)
    to_plant[WHEEL_RATE, 10:14] = np.eye(4)
    to_plant[WK, 2 * n_dof :] = np.eye(n_wk)
    force_x, force_u = -design.gain @ to_plant, -design.gain @ from_road  # u = force_x X + force_u QR
    if preview_inputs:  # u = force_x X + force_u QR + u_ff
        force_u = np.hstack([force_u, np.eye(4)])

    # M q'' = -K q - C q' + F QR - S^T u (a corner force pushes the body up and the wheel down).
    corner_to_dof = -np.hstack([body_corner_jacobian(vehicle), -np.eye(4)]).T
    mass_inv = np.linalg.inv(passive.mass)
    passive_x = np.hstack([-passive.stiffness, -passive.damping, np.zeros((n_dof, n_wk))])
    accel_x = mass_inv @ (passive_x + corner_to_dof @ force_x)
    road_input = np.hstack([passive.input_matrix, np.zeros((n_dof, force_u.shape[1] - 4))])
    accel_u = mass_inv @ (road_input + corner_to_dof @ force_u)
    wk_a, wk_b, _, _ = wk_state_space()
    driver = np.array([1.0, -vehicle.driver_x, vehicle.driver_y])
    a = np.zeros((n, n))
    a[:n_dof, n_dof : 2 * n_dof] = np.eye(n_dof)
    a[n_dof : 2 * n_dof] = accel_x
    a[2 * n_dof :] = wk_b @ (driver @ accel_x[:3])[None, :]
    a[2 * n_dof :, 2 * n_dof :] += wk_a
    b = np.vstack([np.zeros((n_dof, force_u.shape[1])), accel_u, wk_b @ (driver @ accel_u[:3])[None, :]])
    positions = np.hstack([passive.output_displacement, passive.output_velocity, np.zeros((len(OUTPUT_NAMES), n_wk))])
    c = positions + passive.output_acceleration @ accel_x
    feedthrough = np.hstack([passive.output_feedthrough, np.zeros((len(OUTPUT_NAMES), force_u.shape[1] - 4))])
    d = feedthrough + passive.output_acceleration @ accel_u
    actuators = [OUTPUT_NAMES.index(f"actuator_force_{i}") for i in range(1, 5)]
    c[actuators], d[actuators] = force_x, force_u
    states = (*COORDINATE_NAMES, *(f"d({q})/dt" for q in COORDINATE_NAMES), *STATE_NAMES[WK])
    inputs = (*INPUT_NAMES, *PREVIEW_FORCE_NAMES) if preview_inputs else INPUT_NAMES
    return StateSpace(a, b, c, d, states, inputs, OUTPUT_NAMES, name)
