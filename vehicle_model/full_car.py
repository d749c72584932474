r"""Assembly of the 7 degree-of-freedom full-vehicle ride model.

Seen from above (x forward, y right) and from the side (z down), SAE axes::

          1 LF --- tf --- + --- tf --- 2 RF           body: heave H [m, down +]
                          |                                 pitch P [rad, nose up +]
                          a                                 roll  R [rad, right side down +]
                          |
                         CG -----> y                 wheels: zu1..zu4 [m, down +]
                          |                          road:   zr1..zr4 [m, down +; a bump is -]
                          b
                          |
          4 LR --- tr --- + --- tr --- 3 RR

        body   ===========================     corner force f_i (compression +)
                 |  Kc, Cc, Bc  |              pushes the body up and the wheel down
        wheel  [mu]           [mu]
                 |  kt          |              tire load F_i = kt (zu_i - zr_i)
        road   ~~~~~~~~~~~~~~~~~~~~~~~~~~~

With q = (H, P, R, zu1..zu4), S = [J, -I4], Sb = [J, 0], U = [0, I4]:

    M q'' + (S^T Cc S + S^T Bc Sb) q' + (S^T Kc S + U^T KT U) q = U^T KT inv(TF) QR

where QR = (HR, PR, RR, WR) is the modal road input. The absolute damping term S^T Bc Sb is
not symmetric: the actuator reacts on the wheel, never on the ground.
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

import numpy as np

from .linear_system import SecondOrderSystem, StateSpace
from .modal import (
    MODAL_NAMES,
    MODAL_UNITS,
    body_corner_jacobian,
    inverse_modal_transform,
    modal_to_corner_matrix,
    modal_transform,
)
from .parameters import Vehicle
from .response import FrequencyResponse, system_response
from .suspension import MODAL_RATE_FIELDS, CornerMatrices, Suspension, modal_rate_matrices

COORDINATE_NAMES: tuple[str, ...] = ("H", "P", "R", "zu1", "zu2", "zu3", "zu4")

INPUT_NAMES: tuple[str, ...] = MODAL_NAMES
"""Road input modes: heave [m], pitch [rad], roll [rad], warp [rad]."""

OUTPUT_UNITS: dict[str, str] = {
    "body_heave": "m",
    "body_pitch": "rad",
    "body_roll": "rad",
    "driver_accel": "m/s^2",
    **{f"susp_{mode}": MODAL_UNITS[mode] for mode in MODAL_NAMES},
    **{f"tire_{mode}": MODAL_UNITS[mode] for mode in MODAL_NAMES},
    **{f"tire_load_{corner}": "N" for corner in range(1, 5)},
    "fore_aft_transfer": "N",
    "lltd": "N",
    **{f"actuator_force_{corner}": "N" for corner in range(1, 5)},
}
"""Every output channel of the full car, with its unit (per unit of the input's unit)."""

OUTPUT_NAMES: tuple[str, ...] = tuple(OUTPUT_UNITS)

OUTPUT_LABELS: dict[str, str] = {
    "body_heave": "Body heave",
    "body_pitch": "Body pitch",
    "body_roll": "Body roll",
    "driver_accel": "Driver vertical acceleration",
    **{f"susp_{mode}": f"Suspension {mode} compression" for mode in MODAL_NAMES},
    **{f"tire_{mode}": f"Tire {mode} compression" for mode in MODAL_NAMES},
    **{f"tire_load_{i}": f"Tire load {i} ({name})" for i, name in enumerate(("LF", "RF", "RR", "LR"), start=1)},
    "fore_aft_transfer": "Fore/aft load transfer (to the rear axle)",
    "lltd": "Lateral load transfer difference (front - rear)",
    **{
        f"actuator_force_{i}": f"Actuator force {i} ({name})"
        for i, name in enumerate(("LF", "RF", "RR", "LR"), start=1)
    },
}

FORE_AFT_WEIGHTS = np.array([-0.5, -0.5, 0.5, 0.5])
"""((F3 + F4) - (F1 + F2)) / 2: load gained by the rear axle."""

LLTD_WEIGHTS = np.array([-0.5, 0.5, -0.5, 0.5])
"""(F2 - F1)/2 - (F3 - F4)/2: lateral load transfer at the front minus that at the rear."""


def mass_matrix(vehicle: Vehicle) -> np.ndarray:
    """M = diag(ms, Iyy, Ixx, mu1..mu4), shape (7, 7)."""
    return np.diag([vehicle.sprung_mass, vehicle.pitch_inertia, vehicle.roll_inertia, *vehicle.unsprung_masses])


def full_car_system(vehicle: Vehicle, suspension: Suspension) -> SecondOrderSystem:
    """The equations of motion and every named output channel as one `SecondOrderSystem`."""
    return _assemble(vehicle, suspension.corner_matrices(vehicle))


def _suspension_share(vehicle: Vehicle, corner: CornerMatrices) -> tuple[np.ndarray, np.ndarray]:
    """The suspension's damping S^T Cc S + S^T Bc Sb and stiffness S^T Kc S, each (7, 7)."""
    jacobian = body_corner_jacobian(vehicle)
    compression = np.hstack([jacobian, -np.eye(4)])  # zs = S q
    body_at_corners = np.hstack([jacobian, np.zeros((4, 4))])  # zb = Sb q
    damping = compression.T @ corner.damping @ compression + compression.T @ corner.absolute_damping @ body_at_corners
    return damping, compression.T @ corner.stiffness @ compression


RATE_DEPENDENT_OUTPUTS = tuple(f"actuator_force_{corner}" for corner in range(1, 5))
"""The outputs whose maps hold a rate (the actuator forces, Bc Sb): every other output map of
the full car is the same for every suspension (`rate_terms` leaves these at zero)."""


def actuator_force_map(vehicle: Vehicle, corner: CornerMatrices) -> np.ndarray:
    """Bc Sb, shape (4, 7): the actuator (absolute damping) force at each corner per unit of
    the coordinate rates q' (fa = Bc zb', compression positive like every corner force)."""
    return corner.absolute_damping @ np.hstack([body_corner_jacobian(vehicle), np.zeros((4, 4))])


def _assemble(vehicle: Vehicle, corner: CornerMatrices) -> SecondOrderSystem:
    """`full_car_system` for the suspension's corner matrices, unchecked (see `rate_terms`)."""
    jacobian = body_corner_jacobian(vehicle)
    tf, tf_inv = modal_transform(vehicle), inverse_modal_transform(vehicle)
    compression = np.hstack([jacobian, -np.eye(4)])  # zs = S q
    wheels = np.hstack([np.zeros((4, 3)), np.eye(4)])  # zu = U q
    tire_rates = np.diag(vehicle.tire_rates)

    damping, suspension_stiffness = _suspension_share(vehicle, corner)
    stiffness = suspension_stiffness + wheels.T @ tire_rates @ wheels
    road_to_force = wheels.T @ tire_rates @ tf_inv

    # Each output y = Cq q + Cv q' + Ca q'' + Du u; rows in the order of OUTPUT_NAMES.
    n_dof = 7
    zeros_q, zeros_u = np.zeros((1, n_dof)), np.zeros((1, 4))
    body = np.eye(n_dof)[:3]
    driver_row = np.array([[1.0, -vehicle.driver_x, vehicle.driver_y, 0, 0, 0, 0]])
    tire_load_q = tire_rates @ wheels  # F = KT (zu - zr) = KT U q - KT inv(TF) QR
    tire_load_u = -tire_rates @ tf_inv
    transfer = np.vstack([FORE_AFT_WEIGHTS, LLTD_WEIGHTS])

    rows = [
        # (Cq, Ca, Du)
        (body, np.zeros((3, n_dof)), np.zeros((3, 4))),
        (zeros_q, driver_row, zeros_u),
        (tf @ compression, np.zeros((4, n_dof)), np.zeros((4, 4))),
        (tf @ wheels, np.zeros((4, n_dof)), -np.eye(4)),  # QT = TF (zu - zr) = TF U q - QR
        (tire_load_q, np.zeros((4, n_dof)), tire_load_u),
        (transfer @ tire_load_q, np.zeros((2, n_dof)), transfer @ tire_load_u),
        (np.zeros((4, n_dof)), np.zeros((4, n_dof)), np.zeros((4, 4))),  # actuator force: velocity only
    ]
    output_displacement = np.vstack([r[0] for r in rows])
    output_acceleration = np.vstack([r[1] for r in rows])
    output_feedthrough = np.vstack([r[2] for r in rows])
    output_velocity = np.zeros_like(output_displacement)
    output_velocity[-4:] = actuator_force_map(vehicle, corner)
    assert output_displacement.shape[0] == len(OUTPUT_NAMES)
    return SecondOrderSystem(
        mass=mass_matrix(vehicle),
        damping=damping,
        stiffness=stiffness,
        input_matrix=road_to_force,
        output_displacement=output_displacement,
        output_velocity=output_velocity,
        output_acceleration=output_acceleration,
        output_feedthrough=output_feedthrough,
        coordinate_names=COORDINATE_NAMES,
        input_names=INPUT_NAMES,
        output_names=OUTPUT_NAMES,
    )


class RateTerms(NamedTuple):
    """The full car as an affine function of its modal rates p (the `ModalRates` fields):

        stiffness = base.stiffness + sum_k p_k stiffness[k]
        damping   = base.damping   + sum_k p_k damping[k]

    `base` is the car with no suspension (its tires only); every other matrix of the system
    (mass, road input, outputs) does not depend on the rates, except the rows of the
    `actuator_force_*` outputs, which are Bc Sb (`actuator_force_map`): zero in `base`, so a
    client that redraws from these terms must not draw those channels. Each term is (7, 7),
    keyed by rate name. What a client needs to redraw the response itself as a rate moves.
    """

    base: SecondOrderSystem
    stiffness: dict[str, np.ndarray]
    damping: dict[str, np.ndarray]


def rate_terms(vehicle: Vehicle) -> RateTerms:
    """The `RateTerms` of `vehicle`: each rate's contribution is the suspension's share of the
    matrices with that rate alone at 1 (the assembly is linear in the suspension's matrices).
    Computed apart from the tires, so that no term carries their round-off: a response that is
    exactly zero by symmetry stays zero to round-off when the terms are summed."""

    def corner_matrices(rates: dict[str, float]) -> CornerMatrices:
        return CornerMatrices(*(modal_to_corner_matrix(vehicle, matrix) for matrix in modal_rate_matrices(rates)))

    base = _assemble(vehicle, corner_matrices({}))
    stiffness, damping = {}, {}
    for name in MODAL_RATE_FIELDS:
        damping[name], stiffness[name] = _suspension_share(vehicle, corner_matrices({name: 1.0}))
    return RateTerms(base, stiffness, damping)


def frequency_response(
    vehicle: Vehicle, suspension: Suspension, freq_hz: object, *, allow_unstable: bool = False
) -> FrequencyResponse:
    """Complex responses of every output channel to each road input mode, at `freq_hz` [Hz].

    One batched solve over all frequencies. Index the result by name:
    `fr["body_pitch", "heave"]` is the body pitch [rad] per metre of road heave, shape
    (n_freq,). Raises `UnstableDesignError` for an unstable design unless `allow_unstable`.
    """
    return system_response(
        full_car_system(vehicle, suspension),
        freq_hz,
        OUTPUT_UNITS,
        dict(MODAL_UNITS),
        allow_unstable=allow_unstable,
        design=(vehicle, suspension),
    )


def state_space(vehicle: Vehicle, suspension: Suspension, name: str | None = None) -> StateSpace:
    """A, B, C, D of the full car for x = (q, q'), u = (HR, PR, RR, WR), y = every channel in
    `OUTPUT_NAMES`, with the names of each, for python-control or `scipy.signal`.

    `name` names the system (its python-control plots' titles); by default the name of the
    preset the design is (`vm.presets`), else "full_car".
    """
    from .presets import design_name  # the presets are built from this module's model

    space = full_car_system(vehicle, suspension).state_space()
    return dataclasses.replace(space, name=name or design_name(vehicle, suspension) or "full_car")
