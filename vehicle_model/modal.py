"""The modal transformation TF between corner quantities and heave, pitch, roll and warp.

Corners are numbered 1..4 clockwise from above starting at the left front (LF, RF, RR, LR).
For any four corner quantities z (road, suspension or tire compression, wheel displacement),
`TF @ z` gives (heave [m], pitch [rad], roll [rad], warp [rad]) (seed eq. 13).
"""

from __future__ import annotations

import numpy as np

from .corners import CORNER_NAMES as CORNER_NAMES
from .parameters import Vehicle

MODAL_NAMES: tuple[str, str, str, str] = ("heave", "pitch", "roll", "warp")
"""The four modal coordinates, in the order of every 4x4 modal matrix."""

MODAL_UNITS: dict[str, str] = {"heave": "m", "pitch": "rad", "roll": "rad", "warp": "rad"}


def modal_transform(vehicle: Vehicle) -> np.ndarray:
    """TF, shape (4, 4): modal = TF @ corner."""
    a, b = vehicle.cg_to_front, vehicle.cg_to_rear
    w, q = vehicle.wheelbase, vehicle.track_moment
    return np.array(
        [
            [b / (2 * w), b / (2 * w), a / (2 * w), a / (2 * w)],
            [-1 / (2 * w), -1 / (2 * w), 1 / (2 * w), 1 / (2 * w)],
            [-b / (2 * q), b / (2 * q), a / (2 * q), -a / (2 * q)],
            [-b / (2 * q), b / (2 * q), -a / (2 * q), a / (2 * q)],
        ]
    )


def inverse_modal_transform(vehicle: Vehicle) -> np.ndarray:
    """inv(TF), shape (4, 4): corner = inv(TF) @ modal. Column k is the unit road input of mode k."""
    return np.linalg.inv(modal_transform(vehicle))


def body_corner_jacobian(vehicle: Vehicle) -> np.ndarray:
    """J, shape (4, 3): body vertical displacement at the corners, zb = J @ (H, P, R)."""
    x = np.array(vehicle.corner_x)
    y = np.array(vehicle.corner_y)
    return np.column_stack([np.ones(4), -x, y])


def corner_to_modal_matrix(vehicle: Vehicle, corner_matrix: np.ndarray) -> np.ndarray:
    """Xm = inv(TF)^T Xc inv(TF): a corner rate matrix in modal coordinates (virtual work)."""
    tf_inv = inverse_modal_transform(vehicle)
    return tf_inv.T @ corner_matrix @ tf_inv


def modal_to_corner_matrix(vehicle: Vehicle, modal_matrix: np.ndarray) -> np.ndarray:
    """Xc = TF^T Xm TF: a modal rate matrix acting at the corners."""
    tf = modal_transform(vehicle)
    return tf.T @ modal_matrix @ tf


def unit_road_inputs(vehicle: Vehicle) -> dict[str, np.ndarray]:
    """Corner road displacements zr [m], shape (4,), of a unit road input in each mode:
    heave (1, 1, 1, 1), pitch (-a, -a, b, b), roll and warp the columns 3 and 4 of inv(TF)."""
    return dict(zip(MODAL_NAMES, inverse_modal_transform(vehicle).T, strict=True))
