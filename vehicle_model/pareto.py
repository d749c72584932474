r"""Pareto fronts of two design metrics, by a sequence of constrained optimisations.

The epsilon-constraint method: optimise each metric alone (the two ends of the front), then
optimise the second metric with the first held to limits spaced evenly between its values at
the two ends, each run starting from the optimum before it. The designs found that no other
found design beats in both metrics are the front.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .design_metrics import DESIGN_METRICS, check_limits, metric
from .optimize import InfeasibleRequestError, OptimizationResult, optimize
from .parameters import Vehicle
from .ride import RIDE_BAND_HZ
from .road import Road
from .suspension import ModalRates, Suspension
from .unit_slips import unit_slip_warnings

MAX_PARETO_POINTS = 25
"""Most optimisations one `pareto_front` may run (each up to its `max_iterations`)."""


@dataclass(frozen=True, eq=False)
class ParetoFront:
    """The non-dominated designs of two metrics, sorted by the first.

    x, y : ndarray, shape (n,): the two metrics of each design, in their units.
    designs : the n designs; `results` the optimisation that found each.
    """

    x_metric: str
    y_metric: str
    x: np.ndarray
    y: np.ndarray
    designs: tuple[ModalRates, ...]
    results: tuple[OptimizationResult, ...]
    constraints: dict[str, float]

    def to_frame(self) -> pd.DataFrame:
        """One row per design: both metrics, then every metric of `DESIGN_METRICS` at it."""
        frame = pd.DataFrame([r.optimum_metrics for r in self.results])
        frame.attrs["units"] = {name: m.unit for name, m in DESIGN_METRICS.items()}
        return frame

    def __repr__(self) -> str:
        if not len(self.x):
            return f"ParetoFront({self.x_metric} vs {self.y_metric}: no design found)"
        ux, uy = DESIGN_METRICS[self.x_metric].unit, DESIGN_METRICS[self.y_metric].unit
        return (
            f"ParetoFront({self.x_metric} vs {self.y_metric}: {len(self.x)} designs, "
            f"{self.x_metric} {self.x.min():.4g} to {self.x.max():.4g} {ux}, "
            f"{self.y_metric} {self.y.min():.4g} to {self.y.max():.4g} {uy})"
        )


def non_dominated(x: np.ndarray, y: np.ndarray, x_sense: float = 1.0, y_sense: float = 1.0) -> np.ndarray:
    """Indices of the points no other point beats in both coordinates, sorted by x.

    A point is beaten if another is at least as good in both and better in one; `x_sense`,
    `y_sense` are +1 where lower is better, -1 where higher is."""
    a, b = x_sense * np.asarray(x, dtype=float), y_sense * np.asarray(y, dtype=float)
    keep = []
    for i in range(a.size):
        beaten = (a <= a[i]) & (b <= b[i]) & ((a < a[i]) | (b < b[i]))
        if not np.any(beaten):
            keep.append(i)
    keep = np.array(keep, dtype=int)
    _, first = np.unique(np.column_stack([a[keep], b[keep]]), axis=0, return_index=True)  # one of equal points
    keep = keep[np.sort(first)]
    return keep[np.argsort(a[keep], kind="stable")]


@unit_slip_warnings(False)  # the designs it tries are its own, not the user's input
def pareto_front(
    vehicle: Vehicle,
    start: ModalRates | Suspension,
    free_rates: Sequence[str],
    road: Road,
    metrics: tuple[str, str],
    constraints: Mapping[str, float] | None = None,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    *,
    n_points: int = 7,
    max_iterations: int = 60,
    band_hz: object = RIDE_BAND_HZ,
    progress: Callable[[int, int], None] | None = None,
) -> ParetoFront:
    """The trade-off between two metrics over `free_rates`, e.g. ('weighted_accel_rms',
    'worst_dynamic_load_coefficient'): up to `n_points` (3 to `MAX_PARETO_POINTS`) optimisations.

    `constraints` and `bounds` hold for every design of the front, as in `optimize`.
    `progress(done, total)` is called after each optimisation (an exception it raises ends
    the run and propagates, how a caller cancels). Raises
    `ValueError` as `optimize` does, for two equal metrics or a metric also constrained, and
    `InfeasibleRequestError` if not even the ends can be found.
    """
    if isinstance(metrics, str) or len(metrics) != 2:
        raise ValueError(f"metrics must name two metrics, got {metrics!r}")
    x_name, y_name = (metric(name).name for name in metrics)
    if x_name == y_name:
        raise ValueError(f"metrics must differ: both are {x_name!r}")
    limits = check_limits(constraints)
    both = [name for name in (x_name, y_name) if name in limits]
    if both:
        raise ValueError(f"{', '.join(both)} is on an axis of the front and so may not be constrained too")
    if isinstance(n_points, bool) or not isinstance(n_points, int) or not 3 <= n_points <= MAX_PARETO_POINTS:
        raise ValueError(f"n_points = {n_points!r}: allowed an integer in [3, {MAX_PARETO_POINTS}]")

    done = 0

    def run(begin: ModalRates | Suspension, objective: str, extra: dict[str, float]) -> OptimizationResult:
        nonlocal done
        try:
            return optimize(vehicle, begin, free_rates, road, objective, {**limits, **extra}, bounds,
                            max_iterations=max_iterations, band_hz=band_hz)  # fmt: skip
        finally:
            done += 1
            if progress is not None:
                progress(done, n_points)

    best_x = run(start, x_name, {})
    best_y = run(start, y_name, {})
    results = [best_x, best_y]
    x_low, x_high = best_x.optimum_metrics[x_name], best_y.optimum_metrics[x_name]
    # Walk from the y-optimal end towards the x-optimal one, each run starting from the last.
    previous = best_y
    for limit in np.linspace(x_high, x_low, n_points)[1:-1]:
        if not (math.isfinite(limit) and limit > metric(x_name).limit_range[0]):
            continue
        try:
            previous = run(previous.optimum, y_name, {x_name: float(limit)})
        except InfeasibleRequestError:
            continue  # a limit the local search could not meet from here: that point is left out
        results.append(previous)
    x = np.array([r.optimum_metrics[x_name] for r in results])
    y = np.array([r.optimum_metrics[y_name] for r in results])
    sense = [1.0 if metric(n).better == "lower" else -1.0 for n in (x_name, y_name)]
    keep = non_dominated(x, y, *sense)
    chosen = tuple(results[i] for i in keep)
    return ParetoFront(x_name, y_name, x[keep], y[keep], tuple(r.optimum for r in chosen), chosen, limits)
