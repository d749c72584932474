"""Frequency grids for Bode plots: log-spaced, with extra points where the peaks are."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from .validation import check_number


def resonance_grid(
    f_min_hz: float,
    f_max_hz: float,
    *,
    n_base: int = 240,
    resonances: Iterable[tuple[float, float]] = (),
    n_per_peak: int = 24,
) -> np.ndarray:
    """Sorted frequencies [Hz] in [f_min_hz, f_max_hz]: `n_base` log-spaced points plus
    `n_per_peak` points around each (natural_freq_hz, damping_ratio) resonance.

    A lightly damped peak has a half-power width of about 2 zeta f, so points are spread over
    a few widths on either side, densest at the peak: its height is then read within a
    fraction of a percent however small zeta is (zeta is floored at 1e-4).
    """
    f_min = check_number("f_min_hz", f_min_hz, 0.0, np.inf)
    f_max = check_number("f_max_hz", f_max_hz, f_min, np.inf)
    grids = [np.geomspace(f_min, f_max, n_base)]
    # Offsets in half-widths, spaced like sinh so the peak itself is sampled densely.
    offsets = np.sinh(np.linspace(-3.0, 3.0, n_per_peak)) / np.sinh(3.0) * 4.0
    for natural_hz, ratio in resonances:
        if not (np.isfinite(natural_hz) and natural_hz > 0) or not np.isfinite(ratio) or ratio >= 1:
            continue  # overdamped or degenerate: no peak to resolve
        zeta = max(float(ratio), 1e-4)
        peak_hz = natural_hz * np.sqrt(max(1 - 2 * zeta**2, 0.0)) or natural_hz
        grids.append(peak_hz * (1 + offsets * zeta))
    grid = np.concatenate(grids)
    grid = grid[(grid >= f_min) & (grid <= f_max)]
    return np.unique(grid)
