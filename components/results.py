"""Everything the page shows about one design, computed once and cached by design."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pandas as pd

import vehicle_model as vm

from .design import Design

CACHE_SIZE = 64
"""Designs kept per server process; the cache is bounded, so memory is too."""

BASE_POINTS = 160
POINTS_PER_PEAK = 16
"""Points per curve: log-spaced ones plus some at each of the seven peaks, about 270 in all.
Enough to read a peak's height within a fraction of a percent; fewer points redraw faster."""


@dataclass(frozen=True, eq=False)
class DesignResults:
    """The library's answers for one design over one frequency band.

    `response` is None when the design is unstable (there is no meaningful response).
    """

    design: Design
    response: vm.FrequencyResponse | None
    modes: pd.DataFrame
    stability: vm.Stability
    static_loads_n: np.ndarray

    # Read-outs only the tables show: computed when first asked for, not on a slider's way to the plots.
    @functools.cached_property
    def ride(self) -> dict[str, float]:
        return vm.ride_frequencies(self.design.vehicle, self.design.suspension)

    @functools.cached_property
    def centres(self) -> dict[str, float]:
        return vm.body_mode_nodes(self.modes)  # from the modes above: no second eigen-solve


@functools.lru_cache(maxsize=CACHE_SIZE)
def full_car_results(design: Design, f_min_hz: float, f_max_hz: float) -> DesignResults:
    """All channels from one batched solve, on a grid dense near this design's peaks."""
    vehicle, suspension = design.vehicle, design.suspension
    modes = vm.modes(vehicle, suspension)
    stability = modes.attrs["stability"]
    response = None
    if stability.stable or stability.marginal:
        grid = vm.resonance_grid(
            f_min_hz,
            f_max_hz,
            n_base=BASE_POINTS,
            resonances=zip(modes.natural_freq_hz, modes.damping_ratio, strict=True),
            n_per_peak=POINTS_PER_PEAK,
        )
        response = vm.frequency_response(vehicle, suspension, grid)
    return DesignResults(
        design=design,
        response=response,
        modes=modes,
        stability=stability,
        static_loads_n=np.array(vm.static_tire_loads(vehicle)),
    )


@functools.lru_cache(maxsize=CACHE_SIZE)
def quarter_car_results(
    car: vm.QuarterCar, f_min_hz: float, f_max_hz: float
) -> tuple[vm.FrequencyResponse | None, pd.DataFrame]:
    """The quarter car's response (None if unstable) and modes."""
    modes = vm.quarter_car_modes(car)
    stability = modes.attrs["stability"]
    if not (stability.stable or stability.marginal):
        return None, modes
    grid = vm.resonance_grid(
        f_min_hz, f_max_hz, resonances=zip(modes.natural_freq_hz, modes.damping_ratio, strict=True)
    )
    return vm.quarter_car_response(car, grid), modes
