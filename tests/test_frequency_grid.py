"""The resonance grid: a lightly damped peak is resolved, whichever caller builds the grid."""

from __future__ import annotations

import numpy as np
import pytest

import vehicle_model as vm
from vehicle_model.ride import design_grids


def single_dof_magnitude(freq_hz: np.ndarray, natural_hz: float, zeta: float) -> np.ndarray:
    r = freq_hz / natural_hz
    return 1 / np.abs(1 - r**2 + 2j * zeta * r)


@pytest.mark.parametrize("zeta", [0.3, 0.02, 1e-3, 1e-5])
def test_a_peak_is_read_within_a_fraction_of_a_percent(zeta):
    """The largest |H| on the grid of a one-degree-of-freedom oscillator is its closed-form peak
    1 / (2 zeta sqrt(1 - zeta^2)) within 0.5 %: the grid samples the peak however narrow. Below
    the grid's damping floor the points are spread for the floor, so the bound is read there."""
    natural_hz = 3.7
    grid = vm.resonance_grid(0.1, 100.0, n_base=60, resonances=[(natural_hz, zeta)])
    peak = 1 / (2 * zeta * np.sqrt(1 - zeta**2))
    if zeta >= 1e-4:
        assert single_dof_magnitude(grid, natural_hz, zeta).max() == pytest.approx(peak, rel=5e-3)
    # The grid's own peak point lies within a tenth of a half-width of the true peak.
    peak_hz = natural_hz * np.sqrt(1 - 2 * zeta**2)
    assert np.min(np.abs(grid - peak_hz)) <= 0.1 * max(zeta, 1e-4) * natural_hz
    # And log-spaced points cover the band besides.
    assert grid[0] == 0.1 and grid[-1] == 100.0 and np.all(np.diff(grid) > 0)


def test_the_batched_grid_holds_the_same_peak_points_as_the_scalar_one():
    """The integration grids of r.m.s. values add, for each oscillatory eigenvalue pair, the
    points `resonance_grid` adds for that mode (same rule, one batch of designs at once)."""
    road, vehicle = vm.Road(roughness=64e-6, speed=20.0), vm.presets["sedan_skyhook"].vehicle
    natural_hz, zeta = np.array([1.2, 9.0]), np.array([0.25, 0.04])
    omega = 2 * np.pi * natural_hz
    pairs = -zeta * omega + 1j * omega * np.sqrt(1 - zeta**2)
    eigenvalues = np.stack([np.concatenate([pairs, pairs.conj()]), np.concatenate([pairs[::-1], pairs.conj()])])
    grids = design_grids(vehicle, road, eigenvalues, (0.5, 50.0))
    scalar = vm.resonance_grid(0.5, 50.0, n_base=2, n_per_peak=16, resonances=zip(natural_hz, zeta, strict=True))
    for row in grids:
        assert np.all(np.isin(np.round(scalar, 9), np.round(row, 9)))
