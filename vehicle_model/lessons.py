"""The lessons of the lab (the thesis's findings) as designs and verdicts a notebook can rerun.

Each lesson compares two designs, A and B, each a preset with some of its rates multiplied by
a factor, and decides its claim with a verdict of `vehicle_model.verdicts`::

    verdict = vm.LESSONS["decoupling"].run(vm.Road.iso8608("C", speed_kmh=80))
    verdict.holds, verdict["aw_A"], verdict["aw_B"], verdict.keys()

`LESSONS` holds them in the page's order, by a short key; `Lesson.designs()` gives A and B
(quarter cars, or `Car`), `Lesson.run(road)` the verdict (the road for the random-road ones).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from .presets import full_car_presets, quarter_car_presets
from .quarter_car import QuarterCar
from .road import Road
from .suspension import ModalRates
from .verdicts import (
    Car,
    Verdict,
    coupling_verdict,
    decoupling_verdict,
    roll_damping_verdict,
    semi_active_verdict,
    skyhook_verdict,
    warp_verdict,
)

ABSOLUTE_DAMPING = ("heave_absolute_damping", "pitch_absolute_damping", "roll_absolute_damping")
"""The absolute (skyhook) damping rates a design may take from another preset."""


@dataclass(frozen=True)
class LessonDesign:
    """A preset, with each rate named in `rate_factors` multiplied by its factor (0 removes
    it): `ModalRates` fields for a full car, `QuarterCar` fields for a quarter car. A full car
    may take its absolute damping rates from another preset first (`absolute_damping_of`):
    the passive sedan with the skyhook sedan's body damping beside its full dampers."""

    preset: str
    rate_factors: Mapping[str, float] = field(default_factory=dict)
    absolute_damping_of: str | None = None

    @property
    def quarter(self) -> bool:
        return self.preset in quarter_car_presets

    def rates(self) -> ModalRates:
        """The full car's modal rates."""
        rates = full_car_presets[self.preset].suspension.to_modal_rates()
        if self.absolute_damping_of is not None:
            donor = full_car_presets[self.absolute_damping_of].suspension.to_modal_rates()
            rates = dataclasses.replace(rates, **{name: getattr(donor, name) for name in ABSOLUTE_DAMPING})
        scaled = {name: getattr(rates, name) * factor for name, factor in self.rate_factors.items()}
        return dataclasses.replace(rates, **scaled)

    def car(self) -> Car:
        """The full car: its preset's vehicle on `rates()`."""
        return Car(full_car_presets[self.preset].vehicle, self.rates().to_suspension())

    def quarter_car(self) -> QuarterCar:
        car = quarter_car_presets[self.preset].quarter_car
        return dataclasses.replace(car, **{n: getattr(car, n) * f for n, f in self.rate_factors.items()})


@dataclass(frozen=True)
class Lesson:
    """Two designs and the verdict that decides the lesson's claim from them."""

    key: str
    a: LessonDesign
    b: LessonDesign
    verdict: Callable[..., Verdict]
    """Takes A and B (quarter cars, or `Car`), and a road for the random-road verdicts."""
    uses_road: bool = False
    """Whether the verdict is taken on a road (`run`'s)."""

    def designs(self) -> tuple[QuarterCar, QuarterCar] | tuple[Car, Car]:
        if self.a.quarter:
            return self.a.quarter_car(), self.b.quarter_car()
        return self.a.car(), self.b.car()

    def run(self, road: Road | None = None) -> Verdict:
        """The verdict on A and B; on `road` if the lesson takes one (its verdict's default road
        if None)."""
        a, b = self.designs()
        return self.verdict(a, b, road) if self.uses_road and road is not None else self.verdict(a, b)


LESSONS: dict[str, Lesson] = {
    lesson.key: lesson
    for lesson in (
        Lesson("skyhook", LessonDesign("quarter_car_skyhook"), LessonDesign("quarter_car_50"), skyhook_verdict),
        Lesson(
            "coupling",
            LessonDesign("sedan"),
            LessonDesign("sedan", {"heave_pitch_stiffness": 0.0, "heave_pitch_damping": 0.0}),
            coupling_verdict,
        ),
        Lesson(
            "decoupling",
            LessonDesign("sedan_decoupled_skyhook"),
            LessonDesign("sedan_skyhook"),
            decoupling_verdict,
            uses_road=True,
        ),
        Lesson(
            "roll_damping",
            LessonDesign(
                "sedan",
                {"heave_absolute_damping": 0.0, "pitch_absolute_damping": 0.0},
                absolute_damping_of="sedan_skyhook",
            ),
            LessonDesign("sedan"),
            roll_damping_verdict,
            uses_road=True,
        ),
        Lesson(
            "warp",
            LessonDesign("sedan_warp_damped"),
            LessonDesign("sedan", absolute_damping_of="sedan_skyhook"),
            warp_verdict,
        ),
        Lesson(
            "semi_active",
            LessonDesign("sedan_skyhook"),
            LessonDesign("sedan"),
            semi_active_verdict,
            uses_road=True,
        ),
    )
}
"""The lessons in the page's order, by key."""
