"""Named designs, each with a line on what it teaches.

`full_car_presets` maps a name to a `FullCarPreset` (a vehicle and its suspension),
`quarter_car_presets` to a `QuarterCarPreset` (the seed's Chapter 1 quarter car); `presets`
holds both, each preset saying which it is in `kind`. An unknown name raises a `KeyError`
listing the valid ones.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pandas as pd

from .display import html_summary, summary
from .parameters import Vehicle
from .quarter_car import QuarterCar
from .suspension import Suspension


class _Named:
    """A preset prints as its name and description; its numbers are one attribute away."""

    name: str
    description: str
    holds: ClassVar[str]

    def __repr__(self) -> str:
        return summary(f"{type(self).__name__} {self.name!r}", self.description, [("numbers", self.holds)])

    def _repr_html_(self) -> str:
        return html_summary(f"{type(self).__name__} {self.name!r}", self.description, [("numbers", self.holds)])


@dataclass(frozen=True, repr=False)
class FullCarPreset(_Named):
    name: str
    description: str
    vehicle: Vehicle
    suspension: Suspension
    kind: ClassVar[str] = "full_car"
    holds: ClassVar[str] = ".vehicle, .suspension"


@dataclass(frozen=True, repr=False)
class QuarterCarPreset(_Named):
    name: str
    description: str
    quarter_car: QuarterCar
    kind: ClassVar[str] = "quarter_car"
    holds: ClassVar[str] = ".quarter_car"


class PresetCatalogue(dict):
    """Presets by name; an unknown name raises a `KeyError` that lists the valid ones. It
    prints as the presets' names and descriptions (each preset's numbers are in its own
    attributes)."""

    def __missing__(self, name: object) -> FullCarPreset | QuarterCarPreset:
        close = difflib.get_close_matches(str(name).lower(), list(self), n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise KeyError(f"unknown preset {name!r}{hint}: allowed {', '.join(self)}")

    def __repr__(self) -> str:
        lines = [(name, preset.description) for name, preset in self.items()]
        return summary("PresetCatalogue", f"{len(self)} presets; catalogue[name] is one", lines)

    def _repr_html_(self) -> str:
        table = pd.DataFrame(
            {
                "name": list(self),
                "kind": [preset.kind for preset in self.values()],
                "description": [preset.description for preset in self.values()],
            }
        )
        return html_summary("PresetCatalogue", f"{len(self)} presets; catalogue[name] is one", [], table)


SEDAN = Vehicle(
    sprung_mass=1400.0,
    pitch_inertia=2100.0,
    roll_inertia=460.0,
    cg_to_front=1.15,
    cg_to_rear=1.45,
    half_track_front=0.74,
    half_track_rear=0.72,
    unsprung_mass_front=40.0,
    unsprung_mass_rear=45.0,
    tire_rate_front=200e3,
    tire_rate_rear=200e3,
    driver_x=0.3,
    driver_y=-0.37,
)
"""A representative mid-size sedan (not the thesis's lost Table 4.1)."""

SEDAN_PASSIVE = Suspension.from_corners(
    SEDAN,
    wheel_rate_front=22e3,
    wheel_rate_rear=25e3,
    anti_roll_front=12e3,
    anti_roll_rear=4e3,
    damping_front=1800.0,
    damping_rear=1700.0,
)

SKYHOOK_RELATIVE_DAMPING_SHARE = 0.5
"""The share of the passive relative damping that the sedan's skyhook designs keep: skyhook
pays off only when relative damping is lowered with it (the thesis's quarter car pairs 25 %
relative with 50 % absolute damping); on top of the full passive dampers it damps the body
modes but leaves the high-frequency path through the dampers, and comfort barely changes."""

SEDAN_ABSOLUTE_DAMPING = np.diag([12000.0, 22000.0, 7500.0, 0.0])
"""Absolute heave [N s/m], pitch and roll [N m s/rad] damping that bring the body modes of
the sedan, on its relative damping lowered to `SKYHOOK_RELATIVE_DAMPING_SHARE`, to a damping
ratio of about 0.65 to 0.7, coupled or decoupled."""

SEDAN_SKYHOOK_RELATIVE_DAMPING = SKYHOOK_RELATIVE_DAMPING_SHARE * SEDAN_PASSIVE.damping


def _decoupled_heave_pitch(matrix: np.ndarray) -> np.ndarray:
    decoupled = matrix.copy()
    decoupled[0, 1] = decoupled[1, 0] = 0.0
    return decoupled


def _with_warp_damping(matrix: np.ndarray, factor: float) -> np.ndarray:
    changed = matrix.copy()
    changed[3, 3] *= factor
    return changed


SEEDS_QUARTER_CAR = {"sprung_mass": 1400.0, "unsprung_mass": 140.0, "spring_rate": 80e3, "tire_rate": 3200e3}
"""The seed's Fig. 1.6: M = 1400 kg, m = 140 kg, k = 80 kN/m, kT = 3200 kN/m."""


_PRESETS: tuple[FullCarPreset | QuarterCarPreset, ...] = (
    FullCarPreset(
        "sedan",
        "A mid-size sedan on conventional springs, anti-roll bars and dampers: the passive reference.",
        SEDAN,
        SEDAN_PASSIVE,
    ),
    FullCarPreset(
        "sedan_skyhook",
        "The sedan with absolute (skyhook) body damping in heave, pitch and roll and its relative damping "
        "halved: body modes at about 0.7 damping, better comfort paid for in tire load variation.",
        SEDAN,
        Suspension.from_modal(SEDAN_PASSIVE.stiffness, SEDAN_SKYHOOK_RELATIVE_DAMPING, SEDAN_ABSOLUTE_DAMPING),
    ),
    FullCarPreset(
        "sedan_decoupled_skyhook",
        "Heave and pitch actively decoupled (coupling rates zeroed, modal rates kept) with skyhook, the "
        "thesis's choice: body pitch due to road heave all but vanishes; compare the fore/aft load transfer.",
        SEDAN,
        Suspension.from_modal(
            _decoupled_heave_pitch(SEDAN_PASSIVE.stiffness),
            _decoupled_heave_pitch(SEDAN_SKYHOOK_RELATIVE_DAMPING),
            SEDAN_ABSOLUTE_DAMPING,
        ),
    ),
    FullCarPreset(
        "sedan_warp_damped",
        "The passive sedan with three times the relative warp damping: under a road warp input this "
        "beats absolute damping.",
        SEDAN,
        Suspension.from_modal(SEDAN_PASSIVE.stiffness, _with_warp_damping(SEDAN_PASSIVE.damping, 3.0)),
    ),
    QuarterCarPreset(
        "quarter_car_25",
        "The thesis's quarter car (Fig. 1.6) at 25 % critical body damping: a sharp body resonance.",
        QuarterCar.with_damping_ratios(**SEEDS_QUARTER_CAR, damping_ratio=0.25),
    ),
    QuarterCarPreset(
        "quarter_car_50",
        "The same quarter car at 50 % damping: a lower body peak, paid for with worse isolation above it.",
        QuarterCar.with_damping_ratios(**SEEDS_QUARTER_CAR, damping_ratio=0.5),
    ),
    QuarterCarPreset(
        "quarter_car_skyhook",
        "The quarter car at 25 % relative damping plus a 50 % absolute (skyhook) damper (Fig. 1.11): "
        "the body peak goes without the high-frequency penalty.",
        QuarterCar.with_damping_ratios(**SEEDS_QUARTER_CAR, damping_ratio=0.25, absolute_damping_ratio=0.5),
    ),
)

presets: PresetCatalogue = PresetCatalogue((p.name, p) for p in _PRESETS)
"""Every named design, by name; `presets["sedan"]` is the default. Filter on `preset.kind`
('full_car' or 'quarter_car'), or use the two catalogues below."""

full_car_presets: PresetCatalogue = PresetCatalogue((p.name, p) for p in _PRESETS if isinstance(p, FullCarPreset))
"""The full-car presets (vehicle and suspension), by name."""

quarter_car_presets: PresetCatalogue = PresetCatalogue((p.name, p) for p in _PRESETS if isinstance(p, QuarterCarPreset))
"""The quarter-car presets, by name."""


def design_name(vehicle: Vehicle, suspension: Suspension) -> str | None:
    """The name of the full-car preset that is exactly this design, or None."""
    for preset in full_car_presets.values():
        if preset.vehicle == vehicle and preset.suspension == suspension:
            return preset.name
    return None
