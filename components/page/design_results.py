"""Everything the page shows about one design, computed once and cached by design."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pandas as pd

import vehicle_model as vm
from components.page.design import Design

CACHE_SIZE = 64
"""Designs kept per server process; the cache is bounded, so memory is too."""

BASE_POINTS = 160
POINTS_PER_PEAK = 16
"""Points per curve: log-spaced ones plus some at each of the seven peaks, about 270 in all.
Enough to read a peak's height within a fraction of a percent; fewer points redraw faster."""


@dataclass(frozen=True, eq=False)
class DesignResults:
    """The library's answers for one design over one frequency band (`f_min_hz`..`f_max_hz`).

    `response` is None when the design is unstable (there is no meaningful response).
    """

    design: Design
    f_min_hz: float
    f_max_hz: float
    modes: pd.DataFrame
    stability: vm.Stability
    static_loads_n: np.ndarray

    # Computed when first asked for: the read-outs that follow a move the page drew (the modes
    # table, derived quantities) need the modes only, and the response is most of the cost.
    @functools.cached_property
    def response(self) -> vm.FrequencyResponse | None:
        """All channels from one batched solve, on a grid dense near this design's peaks."""
        if not (self.stability.stable or self.stability.marginal):
            return None
        grid = vm.resonance_grid(
            self.f_min_hz,
            self.f_max_hz,
            n_base=BASE_POINTS,
            resonances=zip(self.modes.natural_freq_hz, self.modes.damping_ratio, strict=True),
            n_per_peak=POINTS_PER_PEAK,
        )
        return vm.frequency_response(self.design.vehicle, self.design.suspension, grid)

    # Read-outs only the tables show: computed when first asked for, not on a slider's way to the plots.
    @functools.cached_property
    def ride(self) -> dict[str, float]:
        return vm.ride_frequencies(self.design.vehicle, self.design.suspension)

    @functools.cached_property
    def centres(self) -> dict[str, float]:
        return vm.body_mode_nodes(self.modes)  # from the modes above: no second eigen-solve


@functools.lru_cache(maxsize=CACHE_SIZE)
def full_car_results(design: Design, f_min_hz: float, f_max_hz: float) -> DesignResults:
    """The design's modes and stability now, its response when first asked for (cached with
    them, so a design's response is solved once per process while it stays in the cache)."""
    modes = vm.modes(design.vehicle, design.suspension)
    return DesignResults(
        design=design,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        modes=modes,
        stability=modes.attrs["stability"],
        static_loads_n=np.array(vm.static_tire_loads(design.vehicle)),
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
