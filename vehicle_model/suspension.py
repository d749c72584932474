"""The fully interconnected suspension: modal stiffness, relative and absolute damping.

A `Suspension` holds three 4x4 modal matrices over (heave, pitch, roll, warp):

- `stiffness` K: symmetric, positive definite [N/m, N/rad, N m/rad];
- `damping` C, relative (across the suspension): symmetric, positive semi-definite;
- `absolute_damping` B, feedback of the body's absolute vertical velocity (skyhook):
  any finite matrix, since it is active; whether the result is stable is a separate check.

The corner force (compression positive) is f = Kc zs + Cc zs' + Bc zb', with Xc = TF^T Xm TF.
Two other ways to describe the same thing, with conversions both ways:

- `ModalRates`: the scalar rates a designer moves (laterally symmetric car: heave-pitch and
  roll-warp blocks);
- `ConventionalSuspension`: wheel rates, anti-roll bars and dampers, front and rear.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from .modal import MODAL_NAMES, corner_to_modal_matrix, modal_to_corner_matrix
from .parameters import (
    INF,
    ParameterSet,
    Vehicle,
    damper_parameter,
    parameter,
    parameter_specs,
    validate_fields,
    warn_of_unusual_values,
)
from .unit_slips import DAMPER_LEAST_NONZERO, unusual_value_message
from .validation import check_definite, check_matrix, check_symmetric


class CornerMatrices(NamedTuple):
    """The suspension's matrices acting on the four corners (LF, RF, RR, LR), each (4, 4)."""

    stiffness: np.ndarray
    damping: np.ndarray
    absolute_damping: np.ndarray


@dataclass(frozen=True, eq=False)
class Suspension(ParameterSet):
    """Modal stiffness K, relative damping C and absolute damping B, each shape (4, 4).

    Order (heave, pitch, roll, warp). Units: heave rows/columns in N/m and N s/m, pitch, roll
    and warp in N m/rad and N m s/rad, heave-pitch coupling in N/rad and N s/rad. The arrays
    are read-only; equality and hashing go by value, so a design can key a cache.
    """

    stiffness: np.ndarray
    damping: np.ndarray
    absolute_damping: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((4, 4)))

    def __post_init__(self) -> None:
        stiffness = check_matrix("Suspension stiffness K", self.stiffness, (4, 4))
        damping = check_matrix("Suspension damping C", self.damping, (4, 4))
        absolute = check_matrix("Suspension absolute_damping B", self.absolute_damping, (4, 4))
        check_symmetric("Suspension stiffness K", stiffness, MODAL_NAMES)
        check_definite("Suspension stiffness K", stiffness, MODAL_NAMES, semi=False)
        check_symmetric("Suspension damping C", damping, MODAL_NAMES)
        check_definite("Suspension damping C", damping, MODAL_NAMES, semi=True)
        object.__setattr__(self, "stiffness", stiffness)
        object.__setattr__(self, "damping", damping)
        object.__setattr__(self, "absolute_damping", absolute)

    def _key(self) -> bytes:
        return self.stiffness.tobytes() + self.damping.tobytes() + self.absolute_damping.tobytes()

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Suspension) and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())

    def __repr__(self) -> str:
        # Shown without the round-off of a conversion (12 significant digits, as `to_modal_rates` reads them).
        matrices = (_without_round_off(m).tolist() for m in (self.stiffness, self.damping, self.absolute_damping))
        return "Suspension(stiffness={}, damping={}, absolute_damping={})".format(*matrices)

    @classmethod
    def from_modal(cls, stiffness: Any, damping: Any, absolute_damping: Any = None) -> Suspension:
        """Build from the three modal matrices; `absolute_damping` defaults to none (passive)."""
        if absolute_damping is None:
            absolute_damping = np.zeros((4, 4))
        return cls(stiffness=stiffness, damping=damping, absolute_damping=absolute_damping)

    @classmethod
    def from_corners(
        cls,
        vehicle: Vehicle,
        *,
        wheel_rate_front: float,
        wheel_rate_rear: float,
        anti_roll_front: float = 0.0,
        anti_roll_rear: float = 0.0,
        damping_front: float,
        damping_rear: float,
        absolute_damping: Any = None,
    ) -> Suspension:
        """Build from a conventional suspension (per wheel, at the wheel); `absolute_damping`
        is an optional modal 4x4 matrix added on top."""
        conventional = ConventionalSuspension(
            wheel_rate_front=wheel_rate_front,
            wheel_rate_rear=wheel_rate_rear,
            anti_roll_front=anti_roll_front,
            anti_roll_rear=anti_roll_rear,
            damping_front=damping_front,
            damping_rear=damping_rear,
        )
        return conventional.to_suspension(vehicle, absolute_damping)

    def unusual_values(self) -> list[str]:
        """A sentence for each diagonal rate outside the usual range of its `ModalRates` field."""
        specs = {spec.name: spec for spec in parameter_specs(ModalRates)}
        diagonals = {
            **{f"{mode}_stiffness": self.stiffness[i, i] for i, mode in enumerate(MODAL_NAMES)},
            **{f"{mode}_damping": self.damping[i, i] for i, mode in enumerate(MODAL_NAMES)},
            **{f"{mode}_absolute_damping": self.absolute_damping[i, i] for i, mode in enumerate(MODAL_NAMES[:3])},
        }
        messages = (unusual_value_message("Suspension", specs[name], value) for name, value in diagonals.items())
        return [message for message in messages if message is not None]

    def corner_matrices(self, vehicle: Vehicle) -> CornerMatrices:
        """Kc, Cc, Bc = TF^T Xm TF for this vehicle's geometry."""
        return CornerMatrices(
            modal_to_corner_matrix(vehicle, self.stiffness),
            modal_to_corner_matrix(vehicle, self.damping),
            modal_to_corner_matrix(vehicle, self.absolute_damping),
        )

    def to_conventional(self, vehicle: Vehicle) -> ConventionalSuspension:
        """The wheel rates, anti-roll bars and dampers that give this design on `vehicle`.

        Raises `ValueError` if the design has interconnection a conventional suspension
        cannot make (front-rear coupling at the corners, damper interconnection, absolute
        damping), naming the first offending corner entry.
        """
        corners = self.corner_matrices(vehicle)
        if np.any(self.absolute_damping != 0):
            raise ValueError("a design with absolute (skyhook) damping has no conventional equivalent")
        return ConventionalSuspension(
            **_axle_rates(corners.stiffness, "stiffness", "wheel_rate", "anti_roll"),
            **_axle_rates(corners.damping, "damping", "damping", None),
        )

    def to_modal_rates(self) -> ModalRates:
        """The scalar modal rates; raises `ValueError` if the design couples the heave-pitch
        block with the roll-warp block (which `ModalRates` cannot express)."""
        for label, matrix in (("stiffness", self.stiffness), ("damping", self.damping)):
            _check_block_diagonal(label, matrix)
        b = self.absolute_damping
        off_diagonal = b - np.diag(np.diag(b))
        if np.any(np.abs(off_diagonal) > 1e-9 * max(float(np.max(np.abs(b))), 1.0)) or b[3, 3] != 0:
            raise ValueError(
                "ModalRates holds only absolute heave, pitch and roll damping: this design has "
                f"absolute damping {b.tolist()}"
            )
        k, c, b = (_without_round_off(matrix) for matrix in (self.stiffness, self.damping, b))
        return ModalRates(
            heave_stiffness=k[0, 0], pitch_stiffness=k[1, 1], roll_stiffness=k[2, 2], warp_stiffness=k[3, 3],
            heave_pitch_stiffness=k[0, 1], roll_warp_stiffness=k[2, 3],
            heave_damping=c[0, 0], pitch_damping=c[1, 1], roll_damping=c[2, 2], warp_damping=c[3, 3],
            heave_pitch_damping=c[0, 1], roll_warp_damping=c[2, 3],
            heave_absolute_damping=b[0, 0], pitch_absolute_damping=b[1, 1], roll_absolute_damping=b[2, 2],
        )  # fmt: skip


ROUND_OFF = 1e-12
"""Relative size, on a matrix's largest entry, of what the conversions between corner and modal
matrices leave as round-off (about 1e-16 per operation, with margin)."""


def _without_round_off(matrix: np.ndarray) -> np.ndarray:
    """`matrix` with the round-off of a conversion taken out, so that round inputs read back
    round (20000, not 19999.999999999993): entries within `ROUND_OFF` of the largest entry
    become 0, the rest keep 12 significant digits (a change of at most 5e-13 of each)."""
    scale = float(np.max(np.abs(matrix)))
    cleaned = np.array([float(f"{x:.12g}") for x in matrix.ravel()]).reshape(matrix.shape)
    return np.where(np.abs(matrix) <= ROUND_OFF * scale, 0.0, cleaned)


def _check_block_diagonal(label: str, matrix: np.ndarray) -> None:
    tolerance = 1e-9 * max(float(np.max(np.abs(matrix))), 1.0)
    for i in (0, 1):
        for j in (2, 3):
            if abs(matrix[i, j]) > tolerance:
                raise ValueError(
                    f"the {label} couples {MODAL_NAMES[i]} with {MODAL_NAMES[j]} ([{i}, {j}] = {matrix[i, j]:g}): "
                    "only heave-pitch and roll-warp coupling can be expressed as ModalRates"
                )


def _axle_rates(corner: np.ndarray, label: str, rate_name: str, bar_name: str | None) -> dict[str, float]:
    """Read per-wheel rates (and anti-roll bar rates) off a conventional corner matrix.

    Entries within a relative 1e-6 of the conventional pattern count as on it, so that a
    design whose rates were rounded for display still reads as conventional."""
    tolerance = 1e-6 * max(float(np.max(np.abs(corner))), 1.0)
    allowed_pairs = {(0, 1), (2, 3)} if bar_name else set()
    for i in range(4):
        for j in range(i + 1, 4):
            if (i, j) not in allowed_pairs and abs(corner[i, j]) > tolerance:
                raise ValueError(
                    f"the corner {label} matrix connects corners {i + 1} and {j + 1} "
                    f"([{i}, {j}] = {corner[i, j]:g}): a conventional suspension cannot"
                )
    for axle, (i, j) in (("front", (0, 1)), ("rear", (2, 3))):
        if abs(corner[i, i] - corner[j, j]) > tolerance:
            raise ValueError(
                f"the {axle} corner {label} differs left to right ({corner[i, i]:g} vs {corner[j, j]:g}): "
                "a conventional suspension is left-right symmetric"
            )
    corner = _without_round_off(corner)
    rates = {}
    for axle, (i, j) in (("front", (0, 1)), ("rear", (2, 3))):
        bar = 0.0 - corner[i, j] if bar_name else 0.0  # 0.0 - 0.0 is +0.0, where -0.0 would print
        rates[f"{rate_name}_{axle}"] = corner[i, i] - bar
        if bar_name:
            rates[f"{bar_name}_{axle}"] = bar
    return rates


@dataclass(frozen=True)
class ConventionalSuspension(ParameterSet):
    """Wheel rates, anti-roll bars (N/m at the wheel, on the difference of an axle's two
    compressions) and dampers, all per wheel."""

    wheel_rate_front: float = parameter("Front wheel rate", "N/m", (5e3, 80e3), usual=(500.0, 1e6))
    wheel_rate_rear: float = parameter("Rear wheel rate", "N/m", (5e3, 80e3), usual=(500.0, 1e6))
    anti_roll_front: float = parameter(
        "Front anti-roll bar, at the wheel", "N/m", (0.0, 50e3), low_inclusive=True, usual=(0.0, 1e6)
    )
    anti_roll_rear: float = parameter(
        "Rear anti-roll bar, at the wheel", "N/m", (0.0, 50e3), low_inclusive=True, usual=(0.0, 1e6)
    )
    damping_front: float = damper_parameter("Front damper", (0.0, 8000.0), 1e5)
    damping_rear: float = damper_parameter("Rear damper", (0.0, 8000.0), 1e5)

    def __post_init__(self) -> None:
        validate_fields(self)
        warn_of_unusual_values(self)

    def corner_matrices(self) -> tuple[np.ndarray, np.ndarray]:
        """Kc and Cc at the corners (LF, RF, RR, LR), each shape (4, 4)."""
        kf, kr = self.wheel_rate_front, self.wheel_rate_rear
        af, ar = self.anti_roll_front, self.anti_roll_rear
        stiffness = np.array(
            [[kf + af, -af, 0, 0], [-af, kf + af, 0, 0], [0, 0, kr + ar, -ar], [0, 0, -ar, kr + ar]], dtype=float
        )
        damping = np.diag([self.damping_front, self.damping_front, self.damping_rear, self.damping_rear])
        return stiffness, damping

    def to_suspension(self, vehicle: Vehicle, absolute_damping: Any = None) -> Suspension:
        """The modal matrices Xm = inv(TF)^T Xc inv(TF) of this suspension on `vehicle`."""
        stiffness, damping = self.corner_matrices()
        return Suspension.from_modal(
            corner_to_modal_matrix(vehicle, stiffness), corner_to_modal_matrix(vehicle, damping), absolute_damping
        )


def _coupling(label: str, unit: str, slider: tuple[float, float]) -> Any:
    return parameter(
        label,
        unit,
        slider,
        low=-INF,
        bounded=False,
        description="limited by the geometric mean of the rates it couples",
    )


def _rate(
    label: str,
    unit: str,
    slider: tuple[float, float],
    usual: tuple[float, float],
    *,
    zero_allowed: bool = False,
    least_nonzero: float = 0.0,
) -> Any:
    return parameter(label, unit, slider, low_inclusive=zero_allowed, usual=usual, usual_least_nonzero=least_nonzero)


def _damping_rate(label: str, unit: str, slider: tuple[float, float], usual: tuple[float, float]) -> Any:
    """A modal damping rate: 0 (none) or, on real cars, at least `DAMPER_LEAST_NONZERO`."""
    return _rate(label, unit, slider, usual, zero_allowed=True, least_nonzero=DAMPER_LEAST_NONZERO)


def _absolute(label: str, unit: str, slider: tuple[float, float], usual_magnitude: float) -> Any:
    return parameter(
        label,
        unit,
        slider,
        low=-INF,
        description="skyhook: active, may destabilise",
        usual=(-usual_magnitude, usual_magnitude),
    )


@dataclass(frozen=True)
class ModalRates(ParameterSet):
    """The scalar rates of a laterally symmetric, fully interconnected suspension.

    Each field is one entry of a modal matrix: the diagonal rates, the heave-pitch and
    roll-warp coupling rates, and absolute body damping in heave, pitch and roll.
    """

    # The usual ranges hold every design the conventional sliders make on every car the
    # vehicle sliders make (a wheel rate of 80 kN/m at a half track of 1 m is a roll
    # stiffness of 1.8e6 N m/rad), with room to spare.
    heave_stiffness: float = _rate("Heave stiffness", "N/m", (20e3, 300e3), (2e3, 2e6))
    pitch_stiffness: float = _rate("Pitch stiffness", "N m/rad", (30e3, 500e3), (1e3, 2e7))
    roll_stiffness: float = _rate("Roll stiffness", "N m/rad", (15e3, 300e3), (500.0, 2e7))
    warp_stiffness: float = _rate("Warp stiffness", "N m/rad", (15e3, 300e3), (500.0, 2e7))
    heave_pitch_stiffness: float = _coupling("Heave-pitch coupling stiffness", "N/rad", (-150e3, 150e3))
    roll_warp_stiffness: float = _coupling("Roll-warp coupling stiffness", "N m/rad", (-150e3, 150e3))
    heave_damping: float = _damping_rate("Heave damping", "N s/m", (0.0, 30e3), (0.0, 5e5))
    pitch_damping: float = _damping_rate("Pitch damping", "N m s/rad", (0.0, 50e3), (0.0, 2e6))
    roll_damping: float = _damping_rate("Roll damping", "N m s/rad", (0.0, 20e3), (0.0, 1e6))
    warp_damping: float = _damping_rate("Warp damping", "N m s/rad", (0.0, 20e3), (0.0, 1e6))
    heave_pitch_damping: float = _coupling("Heave-pitch coupling damping", "N s/rad", (-20e3, 20e3))
    roll_warp_damping: float = _coupling("Roll-warp coupling damping", "N m s/rad", (-10e3, 10e3))
    heave_absolute_damping: float = _absolute("Absolute heave damping", "N s/m", (0.0, 30e3), 5e5)
    pitch_absolute_damping: float = _absolute("Absolute pitch damping", "N m s/rad", (0.0, 50e3), 2e6)
    roll_absolute_damping: float = _absolute("Absolute roll damping", "N m s/rad", (0.0, 20e3), 1e6)

    def __post_init__(self) -> None:
        validate_fields(self)
        self.to_suspension()  # the matrix checks name the coupling rate that is too large
        warn_of_unusual_values(self)

    def coupling_limits(self) -> dict[str, float]:
        """The largest magnitude each coupling rate may have, the geometric mean of the two
        rates it couples (a design at or beyond it is not positive definite)."""
        return {
            coupling: float(np.sqrt(getattr(self, a) * getattr(self, b))) for coupling, (a, b) in COUPLED_RATES.items()
        }

    def to_suspension(self) -> Suspension:
        stiffness, damping, absolute = modal_rate_matrices(dataclasses.asdict(self))
        return Suspension(stiffness=stiffness, damping=damping, absolute_damping=absolute)


def modal_rate_matrices(rates: Mapping[str, float]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The modal stiffness K, relative damping C and absolute damping B, each (4, 4), of named
    `ModalRates` field values (a missing one counts as zero). A linear map and nothing more:
    no checks, so that it also gives each rate's own contribution (one rate at 1, the rest 0)."""
    unknown = sorted(set(rates) - set(MODAL_RATE_FIELDS))
    if unknown:
        raise ValueError(f"unknown modal rate(s) {', '.join(unknown)}: allowed {', '.join(MODAL_RATE_FIELDS)}")
    r = {name: float(rates.get(name, 0.0)) for name in MODAL_RATE_FIELDS}

    def blocks(kind: str) -> np.ndarray:
        hp, rw = r[f"heave_pitch_{kind}"], r[f"roll_warp_{kind}"]
        heave, pitch, roll, warp = (r[f"{mode}_{kind}"] for mode in MODAL_NAMES)
        return np.array([[heave, hp, 0, 0], [hp, pitch, 0, 0], [0, 0, roll, rw], [0, 0, rw, warp]], dtype=float)

    absolute = np.diag([r["heave_absolute_damping"], r["pitch_absolute_damping"], r["roll_absolute_damping"], 0.0])
    return blocks("stiffness"), blocks("damping"), absolute


MODAL_RATE_FIELDS: tuple[str, ...] = tuple(field.name for field in dataclasses.fields(ModalRates))

COUPLED_RATES: dict[str, tuple[str, str]] = {
    f"{a}_{b}_{kind}": (f"{a}_{kind}", f"{b}_{kind}")
    for kind in ("stiffness", "damping")
    for a, b in (("heave", "pitch"), ("roll", "warp"))
}
"""Each coupling rate of `ModalRates` and the two rates whose 2x2 block it couples."""
