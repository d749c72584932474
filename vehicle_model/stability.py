"""Stability of a design: active absolute damping can make a built design unstable."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


class UnstableDesignError(ValueError):
    """A design whose free response grows: its frequency response means nothing physical."""


@dataclass(frozen=True)
class Stability:
    """The verdict on a design's eigenvalues.

    `stable`: every eigenvalue has a negative real part (asymptotically stable).
    `marginal`: none grows, but some do not decay (an undamped mode); responses are finite
    except exactly at that mode's frequency.
    `max_real_part_per_s`: the largest eigenvalue real part [1/s].
    """

    stable: bool
    marginal: bool
    max_real_part_per_s: float
    growing_eigenvalues: tuple[complex, ...]

    @property
    def message(self) -> str:
        if self.stable:
            return "stable"
        if self.marginal:
            return "marginally stable: at least one mode has no damping"
        rates = ", ".join(f"{value:.4g}" for value in self.growing_eigenvalues)
        return f"unstable: eigenvalues with positive real part {rates} [1/s]"


def zero_tolerance(eigenvalues: np.ndarray) -> np.ndarray:
    """How close to zero [1/s] a real part counts as zero: 1e-9 of the largest |eigenvalue| (at
    least 1e-9), for each design of eigenvalues (..., n_state); shape (...)."""
    return 1e-9 * np.maximum(np.max(np.abs(eigenvalues), axis=-1), 1.0)


def decays(eigenvalues: np.ndarray) -> np.ndarray:
    """Whether every mode decays, for each design of eigenvalues (..., n_state): shape (...)."""
    return np.all(eigenvalues.real < -zero_tolerance(eigenvalues)[..., None], axis=-1)


def stability_of(eigenvalues: np.ndarray) -> Stability:
    """Classify eigenvalues [1/s]; real parts within `zero_tolerance` of zero count as zero."""
    tolerance = float(zero_tolerance(eigenvalues))
    real = eigenvalues.real
    growing = tuple(complex(v) for v in eigenvalues[real > tolerance])
    stable = bool(decays(eigenvalues))
    return Stability(
        stable=stable,
        marginal=not growing and not stable,
        max_real_part_per_s=float(np.max(real)),
        growing_eigenvalues=growing,
    )
