"""The lessons: the thesis's findings as an ordered list of guided comparisons, as data.

Each step names two designs, A (loaded as the current design) and B (pinned as the baseline),
each a preset with some of its rates multiplied by a factor; the view it opens; and the
library's verdict function that decides its claim from A and B (`vehicle_model.verdicts`).
Its text says what to look at and why, in words only: every number on the page comes from the
model (a test checks that no step's text holds a digit).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import vehicle_model as vm
from components.page.design import Design
from components.page.tabs import BY_ID, FULL, QUARTER, QUARTER_CAR, ROAD


class LessonDesign(vm.LessonDesign):
    """The library's lesson design (`vm.lessons`), whose full car is the page's `Design`."""

    def full_car(self) -> Design:
        return Design(vm.full_car_presets[self.preset].vehicle, self.rates())


def _lesson(key: str) -> dict:
    """A step's designs, verdict and road from the library's lesson `key` (`vm.LESSONS`)."""
    lesson = vm.LESSONS[key]
    designs = {name: LessonDesign(**vars(getattr(lesson, name))) for name in ("a", "b")}
    return {**designs, "verdict": lesson.verdict, "uses_road": lesson.uses_road}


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
        view=LessonView(QUARTER),
        **_lesson("skyhook"),
    ),
    LessonStep(
        "Modes, and the pitch and bounce centres",
        "Design A is the sedan as it is; design B is the sedan with its heave-pitch coupling rates "
        "removed. Read the modes table: the coupling mixes heave and pitch, so a road heave pitches the "
        "body and the nodes of the body modes move. Olley's flat ride is about where these centres lie; "
        "move the heave-pitch coupling stiffness and watch them.",
        view=LessonView(FULL, "heave", "body"),
        **_lesson("coupling"),
        offers_search=True,
    ),
    LessonStep(
        "Finding one: decoupling heave and pitch",
        "Both designs have absolute body damping; design A also has heave and pitch decoupled. The "
        "thesis says this improves body isolation and reduces the fore and aft transfer of tire load "
        "on an uneven road. The verdict is taken on the road of the road tab: change it to see whether "
        "the finding depends on the road.",
        view=LessonView(FULL, "heave", "transfer"),
        **_lesson("decoupling"),
        offers_search=True,
    ),
    LessonStep(
        "Finding two: absolute roll damping and the load transfer difference",
        "Design A adds absolute roll damping to the passive sedan, design B. It should calm the body's "
        "roll, but the thesis warns that it raises the effect of road disturbances on the difference "
        "between the front and rear lateral load transfer, which steers the car towards under- or "
        "oversteer.",
        view=LessonView(FULL, "roll", "transfer"),
        **_lesson("roll_damping"),
        offers_search=True,
    ),
    LessonStep(
        "Finding three: road warp wants relative damping",
        "A warp input twists the road under the car without moving the body much, so damping the body "
        "against the sky does little for it. Design A has more relative warp damping, design B absolute "
        "body damping. Compare the load transfer and the driver's acceleration under road warp.",
        view=LessonView(FULL, "warp", "transfer"),
        **_lesson("warp"),
        offers_search=True,
    ),
    LessonStep(
        "Active against semi-active",
        "Design A is an active skyhook car with its relative dampers lowered; design B is the passive "
        "sedan. A semi-active damper follows the same skyhook law but can only dissipate: where the law "
        "asks it to push, it gives its least damping. The verdict drives all three over the same "
        "stretch of the road tab's road and says how much of the active car's comfort gain it keeps.",
        view=LessonView(ROAD),
        **_lesson("semi_active"),
    ),
)
"""The lessons in order; the page numbers them from one (`step_number`)."""

STEP_NUMBERS: tuple[int, ...] = tuple(range(1, len(STEPS) + 1))


def step(number: int) -> LessonStep:
    """Step `number` (from one); `ValueError` for any other."""
    if number not in STEP_NUMBERS:
        raise ValueError(f"lesson step = {number!r}: allowed {STEP_NUMBERS[0]} to {STEP_NUMBERS[-1]}")
    return STEPS[number - 1]
