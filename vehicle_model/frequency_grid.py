"""Frequency grids for Bode plots: log-spaced, with extra points where the peaks are.

A lightly damped peak has a half-power width of about 2 zeta f, so the points around a peak
are spread over a few widths on either side, densest at the peak: its height is then read
within a fraction of a percent however small zeta is. `peak_points` is that rule, for one
resonance or a batch of them; the page's live drawing (components/live.py) is sent its
constants rather than keeping its own.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from .validation import check_number

PEAK_DAMPING_FLOOR = 1e-4
"""Smallest damping ratio a peak's points are spread for: an undamped mode still gets a
finite width."""

PEAK_OFFSETS_HALF_WIDTH = 3.0
"""The offsets are sinh(u) for u evenly spaced over [-3, 3], rescaled: this bound sets how much
denser they are at the peak than at the ends."""

PEAK_REACH_HALF_WIDTHS = 4.0
"""How far from the peak the outermost points lie, in half-power half-widths (zeta f)."""


def peak_offsets(n_per_peak: int) -> np.ndarray:
    """Offsets (n_per_peak,) of a peak's points in half-widths: f = f_peak (1 + offset zeta),
    spaced like sinh so the peak itself is sampled densely."""
    u = np.linspace(-PEAK_OFFSETS_HALF_WIDTH, PEAK_OFFSETS_HALF_WIDTH, n_per_peak)
    return np.sinh(u) / np.sinh(PEAK_OFFSETS_HALF_WIDTH) * PEAK_REACH_HALF_WIDTHS


def peak_points(natural_hz: np.ndarray, damping_ratio: np.ndarray, n_per_peak: int) -> np.ndarray:
    """Frequencies [Hz] around the peaks of resonances with `natural_hz` and `damping_ratio`
    (both shape (...), damping ratio at most 1), shape (..., n_per_peak), unsorted and unclipped.

    The peak of |H| lies at f_n sqrt(1 - 2 zeta^2) (f_n when that is zero); zeta is floored at
    `PEAK_DAMPING_FLOOR`.
    """
    natural_hz = np.asarray(natural_hz, dtype=float)
    zeta = np.maximum(np.asarray(damping_ratio, dtype=float), PEAK_DAMPING_FLOOR)
    peak_hz = natural_hz * np.sqrt(np.maximum(1 - 2 * zeta**2, 0.0))
    peak_hz = np.where(peak_hz > 0, peak_hz, natural_hz)
    return peak_hz[..., None] * (1 + peak_offsets(n_per_peak) * zeta[..., None])


def resonance_grid(
    f_min_hz: float,
    f_max_hz: float,
    *,
    n_base: int = 240,
    resonances: Iterable[tuple[float, float]] = (),
    n_per_peak: int = 24,
) -> np.ndarray:
    """Sorted frequencies [Hz] in [f_min_hz, f_max_hz]: `n_base` log-spaced points plus
    `n_per_peak` points around each (natural_freq_hz, damping_ratio) resonance (`peak_points`).
    """
    f_min = check_number("f_min_hz", f_min_hz, 0.0, np.inf)
    f_max = check_number("f_max_hz", f_max_hz, f_min, np.inf)
    peaks = [
        (float(natural_hz), float(ratio))
        for natural_hz, ratio in resonances
        # overdamped or degenerate: no peak to resolve
        if np.isfinite(natural_hz) and natural_hz > 0 and np.isfinite(ratio) and ratio < 1
    ]
    grids = [np.geomspace(f_min, f_max, n_base)]
    if peaks:
        natural_hz, ratio = np.array(peaks).T
        grids.append(peak_points(natural_hz, ratio, n_per_peak).ravel())
    grid = np.concatenate(grids)
    grid = grid[(grid >= f_min) & (grid <= f_max)]
    return np.unique(grid)
