"""Stability of a design: active absolute damping can make a built design unstable."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from .unit_slips import unit_slip_note


class UnstableDesignError(ValueError):
    """A design whose free response grows: its frequency response means nothing physical."""


@dataclass(frozen=True)
class Stability:
    """The verdict on a design's eigenvalues.

    `stable`: every eigenvalue has a negative real part (asymptotically stable).
    `marginal`: none grows, but some do not decay (an undamped mode); responses are finite
    except exactly at that mode's frequency.
    `max_real_part_per_s`: the largest eigenvalue real part [1/s].
    `note`: which of the design's values are far outside the usual range of real cars (a likely
    unit slip: for a design that is not stable a likely cause, for a stable one a reason its
    numbers describe no real car); '' if none is.
    """

    stable: bool
    marginal: bool
    max_real_part_per_s: float
    growing_eigenvalues: tuple[complex, ...]
    note: str = ""

    @property
    def message(self) -> str:
        if self.stable:
            return "stable" + self.note
        if self.marginal:
            return "marginally stable: at least one mode has no damping" + self.note
        rates = ", ".join(f"{value:.4g}" for value in self.growing_eigenvalues)
        return f"unstable: eigenvalues with positive real part {rates} [1/s]" + self.note


STABLE_NOTE_LEAD = "but its numbers may describe no real car: it holds"
"""How the note of a stable design with an unusual value begins."""

ZERO_TOLERANCE = 1e-9
"""A real part counts as zero within this fraction of the largest |eigenvalue|: round-off of
the eigen-solve, not a decay."""

EIGENVALUE_SCALE_FLOOR_PER_S = 1.0
"""The smallest |eigenvalue| scale [1/s] `ZERO_TOLERANCE` is taken of: a system of tiny
eigenvalues still has an absolute tolerance."""


def zero_tolerance(eigenvalues: np.ndarray) -> np.ndarray:
    """How close to zero [1/s] a real part counts as zero: `ZERO_TOLERANCE` of the largest
    |eigenvalue| (at least `EIGENVALUE_SCALE_FLOOR_PER_S`), for each design of eigenvalues
    (..., n_state); shape (...)."""
    return ZERO_TOLERANCE * np.maximum(np.max(np.abs(eigenvalues), axis=-1), EIGENVALUE_SCALE_FLOOR_PER_S)


def decays(eigenvalues: np.ndarray) -> np.ndarray:
    """Whether every mode decays, for each design of eigenvalues (..., n_state): shape (...)."""
    return np.all(eigenvalues.real < -zero_tolerance(eigenvalues)[..., None], axis=-1)


def stability_of(eigenvalues: np.ndarray, design: Iterable[Any] = ()) -> Stability:
    """Classify eigenvalues [1/s]; real parts within `zero_tolerance` of zero count as zero.
    `design` is the parameter objects the system was built from, for the `note`."""
    tolerance = float(zero_tolerance(eigenvalues))
    real = eigenvalues.real
    growing = tuple(complex(v) for v in eigenvalues[real > tolerance])
    stable = bool(decays(eigenvalues))
    return Stability(
        stable=stable,
        marginal=not growing and not stable,
        max_real_part_per_s=float(np.max(real)),
        growing_eigenvalues=growing,
        note=unit_slip_note(design) if not stable else unit_slip_note(design, STABLE_NOTE_LEAD),
    )
