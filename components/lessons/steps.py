"""The lessons: the thesis's findings as an ordered list of guided comparisons, as data.

Each step names two designs, A (loaded as the current design) and B (pinned as the baseline),
each a preset with some of its rates multiplied by a factor; the view it opens; and the
library's verdict function that decides its claim from A and B (`vehicle_model.verdicts`).
Its text says what to look at and why, in words only: every number on the page comes from the
model (a test checks that no step's text holds a digit).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import vehicle_model as vm
from components.page.design import Design
from components.page.tabs import BY_ID, FULL, QUARTER, QUARTER_CAR, ROAD

ABSOLUTE_DAMPING = ("heave_absolute_damping", "pitch_absolute_damping", "roll_absolute_damping")


@dataclass(frozen=True)
class LessonDesign:
    """A preset, with each rate named in `rate_factors` multiplied by its factor (0 removes
    it): `ModalRates` fields for a full car, `QuarterCar` fields for a quarter car. A full car
    may take its absolute damping rates from another preset first (`absolute_damping_of`):
    the passive sedan with the skyhook sedan's body damping beside its full dampers."""

    preset: str
    rate_factors: Mapping[str, float] = field(default_factory=dict)
    absolute_damping_of: str | None = None

    def full_car(self) -> Design:
        rates = vm.full_car_presets[self.preset].suspension.to_modal_rates()
        if self.absolute_damping_of is not None:
            donor = vm.full_car_presets[self.absolute_damping_of].suspension.to_modal_rates()
            rates = dataclasses.replace(rates, **{name: getattr(donor, name) for name in ABSOLUTE_DAMPING})
        scaled = {name: getattr(rates, name) * factor for name, factor in self.rate_factors.items()}
        return Design(vm.full_car_presets[self.preset].vehicle, dataclasses.replace(rates, **scaled))

    def quarter_car(self) -> vm.QuarterCar:
        car = vm.quarter_car_presets[self.preset].quarter_car
        return dataclasses.replace(car, **{n: getattr(car, n) * f for n, f in self.rate_factors.items()})


@dataclass(frozen=True)
class LessonView:
    """What a step opens: the tab (an id of `tabs.TABS`), and for the full car the road input,
    the plot tab (`full_car.settings.PLOT_TABS`) and the magnitude scale."""

    tab: str
    input_mode: str = "heave"
    plot_tab: str = "body"
    scale: str = "log"


@dataclass(frozen=True)
class LessonStep:
    title: str
    text: str
    a: LessonDesign
    b: LessonDesign
    view: LessonView
    verdict: Callable[..., vm.Verdict]
    """Takes A and B (quarter cars, or `vm.Car`), and a road for the random-road verdicts."""
    uses_road: bool = False
    """Whether the verdict is taken on the road of the road tab's controls."""
    offers_search: bool = False
    """Whether the page offers to look for a change of the car under which the claim holds
    (`vm.vehicle_where_it_holds`; not for a verdict too slow to ask some sixty times)."""

    @property
    def quarter(self) -> bool:
        return BY_ID[self.view.tab].car == QUARTER_CAR


STEPS: tuple[LessonStep, ...] = (
    LessonStep(
        "The quarter car: relative against absolute damping",
        "Design A damps the body against the sky, design B across the suspension. Compare the body "
        "curves at the body resonance and above it: relative damping lowers the peak only by passing "
        "road motion through to the body, absolute damping does not. At the wheel-hop frequency the "
        "curves meet: no damper between body and wheel can change the body's motion there.",
        LessonDesign("quarter_car_skyhook"),
        LessonDesign("quarter_car_50"),
        LessonView(QUARTER),
        vm.skyhook_verdict,
    ),
    LessonStep(
        "Modes, and the pitch and bounce centres",
        "Design A is the sedan as it is; design B is the sedan with its heave-pitch coupling rates "
        "removed. Read the modes table: the coupling mixes heave and pitch, so a road heave pitches the "
        "body and the nodes of the body modes move. Olley's flat ride is about where these centres lie; "
        "move the heave-pitch coupling stiffness and watch them.",
        LessonDesign("sedan"),
        LessonDesign("sedan", {"heave_pitch_stiffness": 0.0, "heave_pitch_damping": 0.0}),
        LessonView(FULL, "heave", "body"),
        vm.coupling_verdict,
        offers_search=True,
    ),
    LessonStep(
        "Finding one: decoupling heave and pitch",
        "Both designs have absolute body damping; design A also has heave and pitch decoupled. The "
        "thesis says this improves body isolation and reduces the fore and aft transfer of tire load "
        "on an uneven road. The verdict is taken on the road of the road tab: change it to see whether "
        "the finding depends on the road.",
        LessonDesign("sedan_decoupled_skyhook"),
        LessonDesign("sedan_skyhook"),
        LessonView(FULL, "heave", "transfer"),
        vm.decoupling_verdict,
        uses_road=True,
        offers_search=True,
    ),
    LessonStep(
        "Finding two: absolute roll damping and the load transfer difference",
        "Design A adds absolute roll damping to the passive sedan, design B. It should calm the body's "
        "roll, but the thesis warns that it raises the effect of road disturbances on the difference "
        "between the front and rear lateral load transfer, which steers the car towards under- or "
        "oversteer.",
        LessonDesign(
            "sedan", {"heave_absolute_damping": 0.0, "pitch_absolute_damping": 0.0}, absolute_damping_of="sedan_skyhook"
        ),
        LessonDesign("sedan"),
        LessonView(FULL, "roll", "transfer"),
        vm.roll_damping_verdict,
        uses_road=True,
        offers_search=True,
    ),
    LessonStep(
        "Finding three: road warp wants relative damping",
        "A warp input twists the road under the car without moving the body much, so damping the body "
        "against the sky does little for it. Design A has more relative warp damping, design B absolute "
        "body damping. Compare the load transfer and the driver's acceleration under road warp.",
        LessonDesign("sedan_warp_damped"),
        LessonDesign("sedan", absolute_damping_of="sedan_skyhook"),
        LessonView(FULL, "warp", "transfer"),
        vm.warp_verdict,
        offers_search=True,
    ),
    LessonStep(
        "Active against semi-active",
        "Design A is an active skyhook car with its relative dampers lowered; design B is the passive "
        "sedan. A semi-active damper follows the same skyhook law but can only dissipate: where the law "
        "asks it to push, it gives its least damping. The verdict drives all three over the same "
        "stretch of the road tab's road and says how much of the active car's comfort gain it keeps.",
        LessonDesign("sedan_skyhook"),
        LessonDesign("sedan"),
        LessonView(ROAD),
        vm.semi_active_verdict,
        uses_road=True,
    ),
)
"""The lessons in order; the page numbers them from one (`step_number`)."""

STEP_NUMBERS: tuple[int, ...] = tuple(range(1, len(STEPS) + 1))


def step(number: int) -> LessonStep:
    """Step `number` (from one); `ValueError` for any other."""
    if number not in STEP_NUMBERS:
        raise ValueError(f"lesson step = {number!r}: allowed {STEP_NUMBERS[0]} to {STEP_NUMBERS[-1]}")
    return STEPS[number - 1]
