r"""The 2 degree-of-freedom quarter car of the seed's Chapter 1, for teaching.

Absolute damper b (skyhook, seed Fig. 1.11) and suspension spring k with relative damper c
(seed Fig. 1.6); the tire is a spring kT, always in contact; z is positive down::

    ======= skyhook: force -b zb' on the body, reacting on the wheel
     [ M ]  zb
      | |
      k c
      | |
     [ m ]  zu
       |
       kT
       |
    ~~~~~~~ zr  road

    M zb'' + c (zb' - zu') + b zb' + k (zb - zu) = 0
    m zu'' - c (zb' - zu') - b zb' - k (zb - zu) + kT (zu - zr) = 0
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .linear_system import SecondOrderSystem
from .modes import system_modes
from .parameters import ParameterSet, damper_parameter, parameter, validate_fields, warn_of_unusual_values
from .response import FrequencyResponse, system_response

QUARTER_CAR_OUTPUT_UNITS: dict[str, str] = {
    "body_heave": "m",
    "body_accel": "m/s^2",
    "wheel_heave": "m",
    "susp_travel": "m",
    "tire_load": "N",
}
"""Outputs per metre of road displacement: body and wheel displacement, body acceleration,
suspension compression zb - zu and dynamic tire load kT (zu - zr)."""

QUARTER_CAR_INPUT_UNITS: dict[str, str] = {"road": "m"}


@dataclass(frozen=True)
class QuarterCar(ParameterSet):
    """Body mass on a spring and damper, on a wheel mass, on a tire spring (SI units)."""

    sprung_mass: float = parameter("Body mass M", "kg", (100.0, 3000.0), usual=(20.0, 10e3))
    unsprung_mass: float = parameter("Wheel mass m", "kg", (10.0, 400.0), usual=(2.0, 2000.0))
    spring_rate: float = parameter("Suspension spring k", "N/m", (5e3, 300e3), usual=(500.0, 3e6))
    tire_rate: float = parameter("Tire spring kT", "N/m", (100e3, 6000e3), usual=(10e3, 6e7))
    damping: float = damper_parameter("Relative damper c", (0.0, 30e3), 3e5)
    absolute_damping: float = parameter(
        "Absolute (skyhook) damper b", "N s/m", (0.0, 30e3), low=-math.inf, default=0.0, usual=(-3e5, 3e5)
    )

    def __post_init__(self) -> None:
        validate_fields(self)
        warn_of_unusual_values(self)

    @classmethod
    def with_damping_ratios(
        cls,
        *,
        sprung_mass: float,
        unsprung_mass: float,
        spring_rate: float,
        tire_rate: float,
        damping_ratio: float,
        absolute_damping_ratio: float = 0.0,
    ) -> QuarterCar:
        """Dampers given as fractions of the body's critical damping 2 sqrt(k M) (the body on
        its spring with the wheel held), as the seed quotes them."""
        critical = 2 * math.sqrt(spring_rate * sprung_mass)
        return cls(
            sprung_mass=sprung_mass,
            unsprung_mass=unsprung_mass,
            spring_rate=spring_rate,
            tire_rate=tire_rate,
            damping=damping_ratio * critical,
            absolute_damping=absolute_damping_ratio * critical,
        )

    @property
    def body_critical_damping(self) -> float:
        """2 sqrt(k M) [N s/m]."""
        return 2 * math.sqrt(self.spring_rate * self.sprung_mass)

    @property
    def body_damping_ratio(self) -> float:
        """Relative damper as a fraction of the body's critical damping [-]."""
        return self.damping / self.body_critical_damping

    @property
    def absolute_damping_ratio(self) -> float:
        """Absolute damper as a fraction of the body's critical damping [-]."""
        return self.absolute_damping / self.body_critical_damping


def quarter_car_system(car: QuarterCar) -> SecondOrderSystem:
    """The equations of motion above, with q = (zb, zu) and input zr."""
    k, c, b, kt = car.spring_rate, car.damping, car.absolute_damping, car.tire_rate
    return SecondOrderSystem(
        mass=np.diag([car.sprung_mass, car.unsprung_mass]),
        damping=np.array([[c + b, -c], [-c - b, c]]),
        stiffness=np.array([[k, -k], [-k, k + kt]]),
        input_matrix=np.array([[0.0], [kt]]),
        output_displacement=np.array([[1.0, 0], [0, 0], [0, 1], [1, -1], [0, kt]]),
        output_velocity=np.zeros((5, 2)),
        output_acceleration=np.array([[0.0, 0], [1, 0], [0, 0], [0, 0], [0, 0]]),
        output_feedthrough=np.array([[0.0], [0], [0], [0], [-kt]]),
        coordinate_names=("zb", "zu"),
        input_names=tuple(QUARTER_CAR_INPUT_UNITS),
        output_names=tuple(QUARTER_CAR_OUTPUT_UNITS),
    )


def quarter_car_response(car: QuarterCar, freq_hz: object, *, allow_unstable: bool = False) -> FrequencyResponse:
    """Responses to road displacement: `fr["body_heave", "road"]` is the body transmissibility
    (seed Fig. 1.7), `fr["tire_load", "road"]` the tire load variation [N/m] (Fig. 1.8)."""
    return system_response(
        quarter_car_system(car),
        freq_hz,
        QUARTER_CAR_OUTPUT_UNITS,
        QUARTER_CAR_INPUT_UNITS,
        allow_unstable=allow_unstable,
        design=(car,),
    )


def quarter_car_modes(car: QuarterCar) -> pd.DataFrame:
    """The body mode and the wheel hop mode, with the columns of `modes`; shape columns
    `body` and `wheel` [m], scaled so the dominant one is 1."""
    return system_modes(quarter_car_system(car), np.eye(2), ("body", "wheel hop"), ("body", "wheel"), (car,))
