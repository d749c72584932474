"""The numbers a designer thinks in: ride frequencies and body-mode damping."""

from __future__ import annotations

import math

from .parameters import Vehicle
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
