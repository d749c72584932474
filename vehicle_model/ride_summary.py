"""The numbers a designer thinks in: ride frequencies and body-mode damping."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import pandas as pd

from .display import html_summary, quantity, summary
from .parameters import Vehicle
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
