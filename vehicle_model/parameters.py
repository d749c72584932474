"""Parameters as frozen dataclasses whose fields carry unit, label and slider range as metadata.

Every parameter class here validates itself when built, so an object that exists is a
valid one. The app builds its controls from `parameter_specs(cls)`.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from .corners import CORNER_NAMES, corner_array
from .display import html_summary, quantity, summary
from .unit_slips import DAMPER_LEAST_NONZERO, unusual_value_message, warn_if_unusual
from .validation import check_number

INF = math.inf
PHYSICAL_REACH = 1e6
"""How far beyond its slider range a parameter may go, as a factor on the slider's reach."""


@dataclass(frozen=True)
class ParameterSpec:
    """What a control for one parameter needs to know.

    `low`/`high` are the physically allowed bounds (`low` exclusive unless `low_inclusive`);
    `slider_min`/`slider_max` a sensible range for exploring designs of a passenger car;
    `usual_min`/`usual_max` the range of real cars, wider than the slider's, outside which a
    value draws a warning of a likely unit slip (`vehicle_model.unit_slips`); infinite where
    other checks already catch a slip (couplings, the seat position).
    """

    name: str
    label: str
    unit: str
    low: float
    high: float
    low_inclusive: bool
    slider_min: float
    slider_max: float
    description: str = ""
    usual_min: float = -INF
    usual_max: float = INF
    usual_least_nonzero: float = 0.0
    """The least magnitude a nonzero value has on real cars: a damper is off (0) or gives at
    least tens of N s/m, so 2.2 N s/m (kN s/m typed as N s/m) is a likely slip though in range."""


def parameter(
    label: str,
    unit: str,
    slider: tuple[float, float],
    *,
    low: float = 0.0,
    high: float = INF,
    low_inclusive: bool = False,
    default: Any = dataclasses.MISSING,
    description: str = "",
    bounded: bool = True,
    usual: tuple[float, float] = (-INF, INF),
    usual_least_nonzero: float = 0.0,
) -> Any:
    """A dataclass field with its label, unit, allowed range and slider range as metadata.

    Unless `high` (or an infinite `low`) is given, or `bounded` is False, the allowed range
    stops at `PHYSICAL_REACH` (a million) times the slider's reach, and a positive quantity
    at the slider's low end divided by it: beyond that a value describes no vehicle and only
    overflows the model (a sprung mass of 1e308 or 1e-300 kg). `usual` is the range of real
    cars (see `ParameterSpec`); it must hold the slider range. `usual_least_nonzero`: see
    `ParameterSpec`.
    """
    if not usual[0] <= slider[0] <= slider[1] <= usual[1]:
        raise ValueError(f"{label}: the usual range {usual} must hold the slider range {slider}")
    reach = PHYSICAL_REACH * max(abs(slider[0]), abs(slider[1]))
    if bounded and high == INF:
        high = reach
    if bounded and low == -INF:
        low = -reach
    if bounded and low == 0.0 and not low_inclusive and slider[0] > 0:
        low, low_inclusive = slider[0] / PHYSICAL_REACH, True
    metadata = {
        "label": label,
        "unit": unit,
        "low": low,
        "high": high,
        "low_inclusive": low_inclusive,
        "slider": slider,
        "description": description,
        "usual": usual,
        "usual_least_nonzero": usual_least_nonzero,
    }
    return dataclasses.field(default=default, metadata=metadata)


def damper_parameter(label: str, slider: tuple[float, float], usual_max: float, **kwargs: Any) -> Any:
    """A damper [N s/m]: 0 (none) or, on real cars, at least `DAMPER_LEAST_NONZERO`, up to `usual_max`."""
    return parameter(label, "N s/m", slider, low_inclusive=True, usual=(0.0, usual_max),
                     usual_least_nonzero=DAMPER_LEAST_NONZERO, **kwargs)  # fmt: skip


def parameter_specs(cls_or_instance: Any) -> tuple[ParameterSpec, ...]:
    """The `ParameterSpec` of every field declared with `parameter`, in declaration order."""
    return _specs_of(cls_or_instance if isinstance(cls_or_instance, type) else type(cls_or_instance))


@functools.cache
def _specs_of(cls: type) -> tuple[ParameterSpec, ...]:
    specs = []
    for field in dataclasses.fields(cls):
        meta = field.metadata
        if "unit" not in meta:
            continue
        specs.append(
            ParameterSpec(
                name=field.name,
                label=meta["label"],
                unit=meta["unit"],
                low=meta["low"],
                high=meta["high"],
                low_inclusive=meta["low_inclusive"],
                slider_min=meta["slider"][0],
                slider_max=meta["slider"][1],
                description=meta["description"],
                usual_min=meta["usual"][0],
                usual_max=meta["usual"][1],
                usual_least_nonzero=meta["usual_least_nonzero"],
            )
        )
    return tuple(specs)


def validate_fields(instance: Any, optional: tuple[str, ...] = ()) -> None:
    """Check every `parameter` field against its allowed range; store it as a float. The fields
    named in `optional` may also be None (a value the object works out itself)."""
    for spec in parameter_specs(instance):
        if spec.name in optional and getattr(instance, spec.name) is None:
            continue
        value = check_number(
            f"{type(instance).__name__}.{spec.name} ({spec.label} [{spec.unit}])",
            getattr(instance, spec.name),
            spec.low,
            spec.high,
            low_inclusive=spec.low_inclusive,
        )
        object.__setattr__(instance, spec.name, value)


def warn_of_unusual_values(instance: Any) -> None:
    """Warn of each field outside its usual range (a likely unit slip): the last step of
    building a parameter object, so that only an object that exists warns."""
    for spec in parameter_specs(instance):
        warn_if_unusual(type(instance).__name__, spec, getattr(instance, spec.name))


class ParameterSet:
    """What every parameter class (a frozen dataclass) can do: `replace` and `unusual_values`."""

    def replace(self, **changes: Any) -> Any:
        """A copy with the named fields changed, validated as any new object is:
        `vehicle.replace(sprung_mass=1500.0)`. Raises `ValueError` for an unknown field."""
        names = [field.name for field in dataclasses.fields(self)]  # type: ignore[arg-type]
        unknown = [name for name in changes if name not in names]
        if unknown:
            raise ValueError(
                f"{type(self).__name__} has no field {', '.join(map(repr, unknown))}: allowed {', '.join(names)}"
            )
        return dataclasses.replace(self, **changes)  # type: ignore[type-var]

    def unusual_values(self) -> list[str]:
        """A sentence for each field outside its usual range (a likely unit slip); [] if none."""
        owner = type(self).__name__
        messages = (unusual_value_message(owner, spec, getattr(self, spec.name)) for spec in parameter_specs(self))
        return [message for message in messages if message is not None]


@dataclass(frozen=True)
class Vehicle(ParameterSet):
    """A car on its suspension: the rigid sprung mass, four unsprung masses, four tire springs.

    SI units throughout; masses and rates of the wheels and tires are per wheel. The driver's
    seat is located from the sprung mass centre of gravity, `driver_x` forward and `driver_y`
    to the right (SAE axes).
    """

    sprung_mass: float = parameter("Sprung mass", "kg", (400.0, 3000.0), usual=(100.0, 10e3))
    pitch_inertia: float = parameter("Pitch inertia", "kg m^2", (500.0, 6000.0), usual=(50.0, 50e3))
    roll_inertia: float = parameter("Roll inertia", "kg m^2", (150.0, 1500.0), usual=(15.0, 15e3))
    cg_to_front: float = parameter("CG to front axle, a", "m", (0.6, 2.0), usual=(0.2, 5.0))
    cg_to_rear: float = parameter("CG to rear axle, b", "m", (0.6, 2.0), usual=(0.2, 5.0))
    half_track_front: float = parameter("Front half track", "m", (0.5, 1.0), usual=(0.25, 2.0))
    half_track_rear: float = parameter("Rear half track", "m", (0.5, 1.0), usual=(0.25, 2.0))
    unsprung_mass_front: float = parameter("Front unsprung mass, per wheel", "kg", (15.0, 120.0), usual=(3.0, 500.0))
    unsprung_mass_rear: float = parameter("Rear unsprung mass, per wheel", "kg", (15.0, 120.0), usual=(3.0, 500.0))
    tire_rate_front: float = parameter("Front tire rate, per wheel", "N/m", (100e3, 600e3), usual=(20e3, 5e6))
    tire_rate_rear: float = parameter("Rear tire rate, per wheel", "N/m", (100e3, 600e3), usual=(20e3, 5e6))
    driver_x: float = parameter(
        "Driver position forward of CG", "m", (-1.0, 1.5), low=-INF, description="measured forward from the CG"
    )
    driver_y: float = parameter(
        "Driver position right of CG", "m", (-0.6, 0.6), low=-INF, description="measured to the right from the CG"
    )

    def __post_init__(self) -> None:
        validate_fields(self)
        limits = self.seat_limits()
        rear_limit, front_limit = limits["driver_x"]
        if not rear_limit <= self.driver_x <= front_limit:
            raise ValueError(
                f"Vehicle.driver_x = {self.driver_x:g} m puts the driver off the car: allowed "
                f"[{rear_limit:g}, {front_limit:g}] m (the wheelbase plus half a wheelbase of overhang)"
            )
        left_limit, right_limit = limits["driver_y"]
        if not left_limit <= self.driver_y <= right_limit:
            raise ValueError(
                f"Vehicle.driver_y = {self.driver_y:g} m puts the driver outside the track: "
                f"allowed [{left_limit:g}, {right_limit:g}] m"
            )
        warn_of_unusual_values(self)

    def seat_limits(self) -> dict[str, tuple[float, float]]:
        """Where the driver's seat may be [m], (lowest, highest) of `driver_x` and `driver_y`:
        on the car, within the wider track, and no further outside the wheelbase than half the
        wheelbase (an overhang longer than that cannot carry a seat)."""
        overhang = 0.5 * self.wheelbase
        half_width = max(self.half_track_front, self.half_track_rear)
        return {
            "driver_x": (-(self.cg_to_rear + overhang), self.cg_to_front + overhang),
            "driver_y": (-half_width, half_width),
        }

    @property
    def wheelbase(self) -> float:
        """Wheelbase w = a + b [m]."""
        return self.cg_to_front + self.cg_to_rear

    @property
    def track_moment(self) -> float:
        """q = b tf + a tr [m^2], the denominator of the roll and warp rows of TF."""
        return self.cg_to_rear * self.half_track_front + self.cg_to_front * self.half_track_rear

    @property
    def corner_x(self) -> tuple[float, float, float, float]:
        """Longitudinal position of corners 1..4 (LF, RF, RR, LR), forward of the CG [m]."""
        a, b = self.cg_to_front, self.cg_to_rear
        return (a, a, -b, -b)

    @property
    def corner_y(self) -> tuple[float, float, float, float]:
        """Lateral position of corners 1..4 (LF, RF, RR, LR), right of the CG [m]."""
        tf, tr = self.half_track_front, self.half_track_rear
        return (-tf, tf, tr, -tr)

    @property
    def unsprung_masses(self) -> tuple[float, float, float, float]:
        """Unsprung mass at corners 1..4 [kg]."""
        return (self.unsprung_mass_front,) * 2 + (self.unsprung_mass_rear,) * 2

    @property
    def tire_rates(self) -> tuple[float, float, float, float]:
        """Tire rate at corners 1..4 [N/m]."""
        return (self.tire_rate_front,) * 2 + (self.tire_rate_rear,) * 2


STANDARD_GRAVITY = 9.80665
"""Standard acceleration of gravity [m/s^2]."""


@dataclass(frozen=True)
class StaticTireLoads:
    """The static normal load of each tire [N]: the sprung weight shared by the axles in
    proportion to the CG position, plus each wheel's own weight.

    `front` and `rear` are per tire; `per_corner` is the four, shape (4,), in corner order 1..4
    (LF, RF, RR, LR), and the object itself reads as those four (`np.array(loads)`, `loads[2]`,
    unpacking), as the tuple it once was.
    """

    front: float
    rear: float

    @property
    def per_corner(self) -> np.ndarray:
        return corner_array([self.front, self.front, self.rear, self.rear])

    @property
    def total(self) -> float:
        """The car's weight [N]."""
        return 2 * (self.front + self.rear)

    @property
    def front_share(self) -> float:
        """The front axle's share of the weight (0..1)."""
        return 2 * self.front / self.total

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> np.ndarray:
        return np.array(self.per_corner, dtype=dtype)

    def __len__(self) -> int:
        return 4

    def __iter__(self) -> Iterator[float]:
        return iter(self.per_corner.tolist())

    def __getitem__(self, corner: int) -> float:
        return float(self.per_corner[corner])

    def _lines(self) -> list[tuple[str, str]]:
        return [
            ("per tire", f"front {quantity(self.front, 'N')}, rear {quantity(self.rear, 'N')}"),
            ("total", f"{quantity(self.total, 'N')}, {self.front_share:.1%} on the front axle"),
        ]

    def __repr__(self) -> str:
        return summary("StaticTireLoads", "static load of each tire", self._lines())

    def _repr_html_(self) -> str:
        table = pd.DataFrame({"corner": CORNER_NAMES, "load [N]": self.per_corner})
        return html_summary("StaticTireLoads", "static load of each tire", self._lines(), table)


def static_tire_loads(vehicle: Vehicle) -> StaticTireLoads:
    """The `StaticTireLoads` of `vehicle`: front ms g b / (2 w) + mu_f g and rear
    ms g a / (2 w) + mu_r g per tire [N]."""
    g, w = STANDARD_GRAVITY, vehicle.wheelbase
    front = vehicle.sprung_mass * g * vehicle.cg_to_rear / (2 * w) + vehicle.unsprung_mass_front * g
    rear = vehicle.sprung_mass * g * vehicle.cg_to_front / (2 * w) + vehicle.unsprung_mass_rear * g
    return StaticTireLoads(front, rear)
