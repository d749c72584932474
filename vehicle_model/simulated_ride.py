r"""Ride on a random road in the time domain: the metrics of a design with nonlinear control.

`ride_metrics` computes comfort, road holding, travel and actuator cost in the frequency domain,
which holds for linear designs only. A semi-active damper, a saturating actuator or a bump stop
is nonlinear, so `simulated_ride_metrics` drives the car over a realization of the same road
(`RandomRoad`, random phases, same roughness, waviness and left/right coherence) with
`simulate` and takes the statistics of the record after a settling time. For a linear design it
agrees with `ride_metrics` over the band the realization holds (tested), which is what makes
the comparison of active, semi-active and passive on one road honest.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .comfort import comfort_reaction
from .corners import CORNER_NAMES, corner_array
from .display import html_summary, quantities, quantity, summary
from .parameters import Vehicle
from .renames import renamed
from .road import Road
from .road_events import RandomRoad
from .suspension import Suspension
from .time_response import simulate
from .validation import check_number


@renamed(actuator_power_mean_total="actuator_power_total_mean")
@dataclass(frozen=True, eq=False)
class SimulatedRideMetrics:
    """Statistics of one simulated drive on a random road; a per-corner quantity is an array,
    shape (4,), in corner order 1..4 (LF, RF, RR, LR)."""

    road: Road
    control: object
    record_s: float
    """Length of the record the statistics are taken over [s] (after `settle_s`)."""
    settle_s: float
    seed: int
    band_hz: tuple[float, float]
    """The temporal band [Hz] the realization's lines cover at this speed and sample rate: compare
    with `ride_metrics(..., band_hz=band_hz)`."""
    weighted_accel_rms: float
    driver_accel_rms: float
    comfort: str
    tire_load_rms: np.ndarray
    dynamic_load_coefficient: np.ndarray
    suspension_travel_rms: np.ndarray
    actuator_force_rms: np.ndarray
    actuator_power_mean: np.ndarray
    """Mean of -fa zs' [W]: > 0 supplied on balance, < 0 absorbed."""

    @property
    def actuator_power_total_mean(self) -> float:
        """Mean power of the four actuators together [W]."""
        return float(self.actuator_power_mean.sum())

    def _summary(self) -> tuple[str, str, list[tuple[str, str]]]:
        control = "linear design" if self.control is None else type(self.control).__name__
        return (
            "SimulatedRideMetrics",
            f"a_w = {quantity(self.weighted_accel_rms, 'm/s^2')} ({self.comfort}), {control}",
            [
                ("road", f"{self.road}; {self.record_s:g} s record after {self.settle_s:g} s, seed {self.seed}"),
                ("DLC", f"{quantities(self.dynamic_load_coefficient)} (LF, RF, RR, LR)"),
                ("actuators", f"mean power {quantity(self.actuator_power_total_mean, 'W')} in all"),
            ],
        )

    def __repr__(self) -> str:
        return summary(*self._summary())

    def _repr_html_(self) -> str:
        """The summary and its numbers, one row each (corners 1..4 as LF, RF, RR, LR)."""
        rows = [
            ("weighted_accel_rms", self.weighted_accel_rms, "m/s^2"),
            ("driver_accel_rms", self.driver_accel_rms, "m/s^2"),
        ]
        for name, unit in (
            ("tire_load_rms", "N"),
            ("dynamic_load_coefficient", "-"),
            ("suspension_travel_rms", "m"),
            ("actuator_force_rms", "N"),
            ("actuator_power_mean", "W"),
        ):
            rows += [
                (f"{name}_{i + 1} ({corner})", getattr(self, name)[i], unit) for i, corner in enumerate(CORNER_NAMES)
            ]
        title, headline, lines = self._summary()
        return html_summary(title, headline, lines[:1], pd.DataFrame(rows, columns=["metric", "value", "unit"]))


def simulated_ride_metrics(
    vehicle: Vehicle,
    suspension: Suspension,
    road: Road,
    *,
    control: object = None,
    record_s: float = 30.0,
    settle_s: float = 5.0,
    sample_rate_hz: float = 500.0,
    seed: int = 0,
) -> SimulatedRideMetrics:
    """Comfort, road holding, travel and actuator cost of the design (with `control`, see
    `simulate`) on a realization of `road` from `seed`, over `record_s` [s] after `settle_s` [s]
    (the start from rest and the W_k filter's transient die out in it)."""
    record = check_number("record_s [s]", record_s, 1.0, 100.0, low_inclusive=True)
    settle = check_number("settle_s [s]", settle_s, 0.0, 20.0, low_inclusive=True)
    duration = settle + record
    length = math.ceil(road.speed * duration + vehicle.wheelbase + 1.0)
    realization = RandomRoad(
        roughness=road.roughness, length=length, seed=seed, waviness=road.waviness, coherence=road.coherence
    )
    response = simulate(
        vehicle, suspension, realization, road.speed, duration_s=duration, sample_rate_hz=sample_rate_hz,
        control=control,
    )  # fmt: skip
    keep = response.time_s >= settle

    def rms(channel: str) -> float:
        return float(np.sqrt(np.mean(response[channel][keep] ** 2)))

    def four(stem: str, statistic=rms) -> np.ndarray:
        return corner_array([statistic(f"{stem}_{i}") for i in range(1, 5)])

    tire = four("tire_load")
    lines = realization.lines(sample_rate_hz / (2 * road.speed))
    band = (float(lines[0] / length * road.speed), float(lines[-1] / length * road.speed))
    weighted = rms("driver_accel_weighted")
    return SimulatedRideMetrics(
        road=road,
        control=control,
        record_s=record,
        settle_s=settle,
        seed=seed,
        band_hz=band,
        weighted_accel_rms=weighted,
        driver_accel_rms=rms("driver_accel"),
        comfort=comfort_reaction(weighted),
        tire_load_rms=tire,
        dynamic_load_coefficient=corner_array(tire / response.static_tire_load),
        suspension_travel_rms=four("susp_compression"),
        actuator_force_rms=four("actuator_force"),
        actuator_power_mean=four("actuator_power", lambda c: float(np.mean(response[c][keep]))),
    )
