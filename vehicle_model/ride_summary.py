"""The numbers a designer thinks in: ride frequencies, body-mode damping, static deflection."""

from __future__ import annotations

import math

import numpy as np

from .full_car import full_car_system
from .modal import body_corner_jacobian
from .parameters import STANDARD_GRAVITY, Vehicle
from .suspension import Suspension


def axle_wheel_rates(vehicle: Vehicle, suspension: Suspension) -> tuple[float, float]:
    """Per-wheel vertical rate [N/m] of the front and of the rear axle when both wheels of
    that axle move together and the other axle stays put (anti-roll bars do not act)."""
    stiffness = suspension.corner_matrices(vehicle).stiffness
    front = stiffness[:2, :2].sum() / 2
    rear = stiffness[2:, 2:].sum() / 2
    return float(front), float(rear)


def ride_frequencies(vehicle: Vehicle, suspension: Suspension) -> dict[str, float]:
    """Front and rear ride frequencies [Hz] and their ratio (front / rear).

    The classic corner estimate: the sprung mass carried by one wheel,
    ms b / (2 w) front and ms a / (2 w) rear, on the ride rate, the wheel rate in series with
    the tire rate. Keys: `front_hz`, `rear_hz`, `front_to_rear_ratio`.
    """
    w = vehicle.wheelbase
    masses = (
        vehicle.sprung_mass * vehicle.cg_to_rear / (2 * w),
        vehicle.sprung_mass * vehicle.cg_to_front / (2 * w),
    )
    tires = (vehicle.tire_rate_front, vehicle.tire_rate_rear)
    frequencies = []
    for wheel_rate, tire_rate, mass in zip(axle_wheel_rates(vehicle, suspension), tires, masses, strict=True):
        ride_rate = wheel_rate * tire_rate / (wheel_rate + tire_rate) if wheel_rate > 0 else 0.0
        frequencies.append(math.sqrt(max(ride_rate, 0.0) / mass) / (2 * math.pi))
    front, rear = frequencies
    return {"front_hz": front, "rear_hz": rear, "front_to_rear_ratio": front / rear if rear > 0 else math.inf}


def static_compression(vehicle: Vehicle, mass: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """The suspension compression zs [m] at corners 1..4 under the car's own weight, for the
    mass matrix (7, 7) and stiffness matrices (..., 7, 7) of the 7-DOF car: K q = g (ms, 0, 0,
    mu_1..mu_4) (z down, the body's weight at its CG, each wheel's at the wheel), zs = J q_body
    - zu. Shape (..., 4)."""
    weight = STANDARD_GRAVITY * np.diag(mass) * np.array([1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0])
    stack = np.asarray(stiffness)
    q = np.linalg.solve(stack, np.broadcast_to(weight, stack.shape[:-1])[..., None])[..., 0]
    return q[..., :3] @ body_corner_jacobian(vehicle).T - q[..., 3:]


def static_deflection(vehicle: Vehicle, suspension: Suspension) -> np.ndarray:
    """How far each corner's suspension is compressed by the car's own weight [m], corners 1..4
    (LF, RF, RR, LR), shape (4,): the sag a spring must be built with. For wheel rates k_f, k_r
    it is ms g b / (2 w k_f) at the front and ms g a / (2 w k_r) at the rear (anti-roll bars
    take no part: the weight loads left and right alike); for one mass on one spring it is
    g / (2 pi f)^2, 0.25 m at 1 Hz."""
    system = full_car_system(vehicle, suspension)
    return static_compression(vehicle, system.mass, system.stiffness)


def body_ride_frequencies(mass: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """The undamped natural frequencies [Hz] of the body modes, lowest first, for the mass matrix
    (7, 7, diagonal) and stiffness matrices (..., 7, 7) of the 7-DOF car: the three lowest of
    K q = w^2 M q (the wheels' four lie far above, on their tires). The ride frequencies a designer
    sets with the springs, whatever the damping; shape (..., 3)."""
    scale = 1.0 / np.sqrt(np.diag(mass))
    symmetric = np.asarray(stiffness) * scale[:, None] * scale[None, :]  # M^-1/2 K M^-1/2
    squares = np.linalg.eigvalsh(symmetric)[..., :3]
    return np.sqrt(np.maximum(squares, 0.0)) / (2 * np.pi)
