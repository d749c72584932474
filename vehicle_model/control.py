r"""Control beyond the linear model: semi-active dampers, actuator saturation, bump stops.

Each element changes the corner force of the design, f = Kc zs + Cc zs' + fa, at the four
corners (compression positive: pushes the body up and the wheel down):

- `SemiActive`: a continuously variable damper per corner **replaces the absolute (skyhook)
  force** fa = Bc zb' of the design; the springs and the relative dampers Cc stay beside it
  (the design choice this product makes: the variable damper is added to the passive one, so
  the semi-active car with the damper at its minimum is the design's passive part plus that
  minimum). The damper can only give f = c zs' with c_min <= c <= c_max, which never puts
  energy into the car (f zs' >= 0). The law asks for a demand d per corner:
  skyhook d = (Bc zb')_i, the design's own absolute damping force; groundhook d = -g zu'_i,
  a damper from the wheel to the ground. Clipped: where d zs' > 0 the damper gives
  c = clip(d / zs', c_min, c_max), else c_min; on/off: c_max where d zs' > 0, else c_min.
- `ActuatorLimit`: the design's active force, saturated at +/- a limit per axle.
- `BumpStop`: past a rattle space r per axle, in compression or extension, a spring of
  stiffness k_stop acts on the excess, f = k_stop (|zs| - r) sign(zs); every engagement is counted.

`simulate(..., control=...)` takes one of these or a tuple of them (at most one damper law,
SemiActive or ActuatorLimit, and at most one BumpStop).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .parameters import parameter, validate_fields
from .renames import renamed

SEMI_ACTIVE_LAWS: tuple[str, ...] = ("clipped_skyhook", "on_off_skyhook", "groundhook")
"""The demand and how the damper follows it; see the module docstring."""


def _per_corner(front: float, rear: float) -> np.ndarray:
    return np.array([front, front, rear, rear])


@renamed(
    min_damping_front_Nspm="min_damping_front",
    max_damping_front_Nspm="max_damping_front",
    min_damping_rear_Nspm="min_damping_rear",
    max_damping_rear_Nspm="max_damping_rear",
    groundhook_front_Nspm="groundhook_front",
    groundhook_rear_Nspm="groundhook_rear",
)
@dataclass(frozen=True)
class SemiActive:
    """A continuously variable damper per corner between `min_damping_*` and `max_damping_*`
    [N s/m] per axle, following `law` (one of `SEMI_ACTIVE_LAWS`); `groundhook_*` [N s/m] is
    the wheel-to-ground damping the groundhook law asks for (unused by the skyhook laws)."""

    law: str = "clipped_skyhook"
    min_damping_front: float = parameter(
        "Semi-active damping, minimum, front", "N s/m", (0.0, 5000.0), low_inclusive=True, default=200.0
    )
    max_damping_front: float = parameter(
        "Semi-active damping, maximum, front", "N s/m", (0.0, 20000.0), low_inclusive=True, default=8000.0
    )
    min_damping_rear: float = parameter(
        "Semi-active damping, minimum, rear", "N s/m", (0.0, 5000.0), low_inclusive=True, default=200.0
    )
    max_damping_rear: float = parameter(
        "Semi-active damping, maximum, rear", "N s/m", (0.0, 20000.0), low_inclusive=True, default=8000.0
    )
    groundhook_front: float = parameter(
        "Groundhook damping, front", "N s/m", (0.0, 10000.0), low_inclusive=True, default=0.0
    )
    groundhook_rear: float = parameter(
        "Groundhook damping, rear", "N s/m", (0.0, 10000.0), low_inclusive=True, default=0.0
    )

    def __post_init__(self) -> None:
        validate_fields(self)
        if self.law not in SEMI_ACTIVE_LAWS:
            raise ValueError(f"SemiActive.law = {self.law!r} is not a law: allowed {', '.join(SEMI_ACTIVE_LAWS)}")
        for axle in ("front", "rear"):
            low, high = getattr(self, f"min_damping_{axle}"), getattr(self, f"max_damping_{axle}")
            if low > high:
                raise ValueError(
                    f"SemiActive.min_damping_{axle} = {low:g} N s/m exceeds max_damping_{axle} "
                    f"= {high:g}: allowed [0, {high:g}] N s/m"
                )

    @cached_property
    def min_damping(self) -> np.ndarray:
        """c_min at corners 1..4 [N s/m], shape (4,)."""
        return _per_corner(self.min_damping_front, self.min_damping_rear)

    @cached_property
    def max_damping(self) -> np.ndarray:
        """c_max at corners 1..4 [N s/m], shape (4,)."""
        return _per_corner(self.max_damping_front, self.max_damping_rear)

    @cached_property
    def groundhook(self) -> np.ndarray:
        return _per_corner(self.groundhook_front, self.groundhook_rear)

    def force(self, demand: np.ndarray, rate: np.ndarray) -> np.ndarray:
        """The damper force [N] for the demand and compression rate zs' [m/s], same shapes (..., 4)."""
        low, high = self.min_damping, self.max_damping
        if self.law == "on_off_skyhook":
            return np.where(demand * rate > 0, high, low) * rate
        # The damping the demand asks for, d / zs'; negative where the damper cannot give it,
        # and clipping to [c_min, c_max] (c_min >= 0) then gives c_min there, as the law says.
        # Where zs' = 0 the force is 0 whatever the damping.
        asked = demand * rate / np.maximum(rate * rate, 1e-300)
        return np.minimum(np.maximum(asked, low), high) * rate

    def switching(self, demand: np.ndarray, rate: np.ndarray) -> np.ndarray:
        """Values whose signs select the piece of `force` that is linear in (demand, rate), shape
        (..., 12) or (..., 8) for demands and rates (..., 4): the force has a kink (clipped) or a jump
        (on/off) where one changes sign. Clipped: zs', d - c_min zs', d - c_max zs'; on/off: zs', d."""
        if self.law == "on_off_skyhook":
            return np.concatenate([rate, demand], axis=-1)
        return np.concatenate([rate, demand - self.min_damping * rate, demand - self.max_damping * rate], axis=-1)


@renamed(max_force_front_N="max_force_front", max_force_rear_N="max_force_rear")
@dataclass(frozen=True)
class ActuatorLimit:
    """The design's active force saturated at +/- `max_force_*` [N] per corner, front and rear."""

    max_force_front: float = parameter("Actuator force limit, front", "N", (50.0, 5000.0), default=1000.0)
    max_force_rear: float = parameter("Actuator force limit, rear", "N", (50.0, 5000.0), default=1000.0)

    def __post_init__(self) -> None:
        validate_fields(self)

    @cached_property
    def limit(self) -> np.ndarray:
        return _per_corner(self.max_force_front, self.max_force_rear)

    def force(self, demand: np.ndarray, rate: np.ndarray) -> np.ndarray:
        return np.clip(demand, -self.limit, self.limit)

    def switching(self, demand: np.ndarray, rate: np.ndarray) -> np.ndarray:
        """Values whose signs select the linear piece of `force` (saturated or not), shape (..., 8)."""
        return np.concatenate([demand - self.limit, demand + self.limit], axis=-1)


@renamed(rattle_space_front_m="rattle_space_front", rattle_space_rear_m="rattle_space_rear", stiffness_Npm="stiffness")
@dataclass(frozen=True)
class BumpStop:
    """A stop past `rattle_space_*` [m] of suspension travel from the static position, in
    compression and extension alike, of stiffness `stiffness` [N/m] on the excess."""

    rattle_space_front: float = parameter("Rattle space, front", "m", (0.01, 0.2), default=0.08)
    rattle_space_rear: float = parameter("Rattle space, rear", "m", (0.01, 0.2), default=0.08)
    stiffness: float = parameter("Bump stop stiffness", "N/m", (1e4, 1e6), default=2e5)

    def __post_init__(self) -> None:
        validate_fields(self)

    @cached_property
    def rattle_space(self) -> np.ndarray:
        """r at corners 1..4 [m], shape (4,)."""
        return _per_corner(self.rattle_space_front, self.rattle_space_rear)

    def force(self, compression: np.ndarray) -> np.ndarray:
        """The stop's force [N] (compression +) at suspension compressions zs [m], shape (..., 4)."""
        excess = np.maximum(np.abs(compression) - self.rattle_space, 0.0)
        return self.stiffness * excess * np.sign(compression)

    def switching(self, compression: np.ndarray) -> np.ndarray:
        """Values whose signs say whether the stop is engaged (its force has a kink there), (..., 8)."""
        return np.concatenate([compression - self.rattle_space, compression + self.rattle_space], axis=-1)


DamperLaw = SemiActive | ActuatorLimit


def split_control(control: object) -> tuple[DamperLaw | None, BumpStop | None]:
    """The damper law and the bump stop of `control` (None, one element, or a tuple of them)."""
    items = () if control is None else control if isinstance(control, (tuple, list)) else (control,)
    law: DamperLaw | None = None
    stop: BumpStop | None = None
    for item in items:
        if isinstance(item, (SemiActive, ActuatorLimit)):
            if law is not None:
                raise ValueError("control: give at most one damper law (SemiActive or ActuatorLimit)")
            law = item
        elif isinstance(item, BumpStop):
            if stop is not None:
                raise ValueError("control: give at most one BumpStop")
            stop = item
        else:
            raise ValueError(
                f"control must be SemiActive, ActuatorLimit, BumpStop or a tuple of them, got {type(item).__name__}"
            )
    return law, stop
