"""The numbers a designer thinks in: ride frequencies, body-mode damping, static deflection."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pandas as pd

from .corners import corner_array
from .display import html_summary, quantity, summary
from .full_car import full_car_system
from .modal import body_corner_jacobian
from .parameters import STANDARD_GRAVITY, Vehicle
from .renames import RenamedKeys
from .suspension import Suspension


def axle_wheel_rates(vehicle: Vehicle, suspension: Suspension) -> tuple[float, float]:
    """Per-wheel vertical rate [N/m] of the front and of the rear axle when both wheels of
    that axle move together and the other axle stays put (anti-roll bars do not act)."""
    stiffness = suspension.corner_matrices(vehicle).stiffness
    front = stiffness[:2, :2].sum() / 2
    rear = stiffness[2:, 2:].sum() / 2
    return float(front), float(rear)


@dataclass(frozen=True)
class RideFrequencies(RenamedKeys):
    """Front and rear ride frequencies [Hz] and their ratio (front / rear), the classic corner
    estimate (see `ride_frequencies`)."""

    front_hz: float
    rear_hz: float
    front_to_rear_ratio: float
    _renamed_keys: ClassVar[dict[str, str]] = {name: name for name in ("front_hz", "rear_hz", "front_to_rear_ratio")}

    def _lines(self) -> list[tuple[str, str]]:
        return [("front", quantity(self.front_hz, "Hz", 3)), ("rear", quantity(self.rear_hz, "Hz", 3))]

    def __repr__(self) -> str:
        return summary("RideFrequencies", f"front / rear = {self.front_to_rear_ratio:.3g}", self._lines())

    def _repr_html_(self) -> str:
        table = pd.DataFrame({"axle": ["front", "rear"], "ride frequency [Hz]": [self.front_hz, self.rear_hz]})
        return html_summary("RideFrequencies", f"front / rear = {self.front_to_rear_ratio:.3g}", [], table)


def ride_frequencies(vehicle: Vehicle, suspension: Suspension) -> RideFrequencies:
    """Front and rear ride frequencies [Hz] and their ratio (front / rear).

    The classic corner estimate: the sprung mass carried by one wheel,
    ms b / (2 w) front and ms a / (2 w) rear, on the ride rate, the wheel rate in series with
    the tire rate.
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
    return RideFrequencies(front, rear, front / rear if rear > 0 else math.inf)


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
    return corner_array(static_compression(vehicle, system.mass, system.stiffness))


def body_ride_frequencies(mass: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """The undamped natural frequencies [Hz] of the body modes, lowest first, for the mass matrix
    (7, 7, diagonal) and stiffness matrices (..., 7, 7) of the 7-DOF car: the three lowest of
    K q = w^2 M q (the wheels' four lie far above, on their tires). The ride frequencies a designer
    sets with the springs, whatever the damping; shape (..., 3)."""
    scale = 1.0 / np.sqrt(np.diag(mass))
    symmetric = np.asarray(stiffness) * scale[:, None] * scale[None, :]  # M^-1/2 K M^-1/2
    squares = np.linalg.eigvalsh(symmetric)[..., :3]
    return np.sqrt(np.maximum(squares, 0.0)) / (2 * np.pi)
