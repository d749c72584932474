r"""Design sweeps: the metrics of many designs, batched in numpy, on one process or a Dask cluster.

A sweep is a pandas DataFrame of `ModalRates` values, one row a design (`grid_designs` and
`latin_hypercube_designs` build one); columns it leaves out are taken from a `base` design.
`design_sweep` returns, for every row, `stable` and every metric of `DESIGN_METRICS`, computed
by `batch_ride` (the same numbers as a loop over `ride_metrics`, to round-off).

For sweeps that outgrow one machine, the same call runs on a Dask cluster: give it a
`dask.distributed` client (the frame is cut into partitions, one task each: by default two
tasks per thread of the client's workers, `partition_size`) or a Dask DataFrame (each of its
partitions is one task; the result is a lazy Dask DataFrame). Dask is optional (the `sweep`
extra) and imported only by those paths' callers.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import scipy.stats

from .design_metrics import DESIGN_METRICS, metric_values
from .parameters import Vehicle
from .rate_values import check_rate_values, rate_spec
from .ride import RIDE_BAND_HZ, _check_band
from .ride_batch import rates_ride, row_design
from .road import Road
from .suspension import COUPLED_RATES, MODAL_RATE_FIELDS, ModalRates, Suspension
from .unit_slips import unit_slip_warnings
from .validation import DEFINITE_MARGIN, check_number

MAX_LOCAL_DESIGNS = 100_000
"""Most designs one `design_sweep` computes on this process (a few minutes on one core)."""

MAX_CLUSTER_DESIGNS = 10_000_000
"""Most designs one `design_sweep` sends to a Dask client, and most rows a helper builds."""

PARTITION_DESIGNS = 2_000
"""The most designs per task when a pandas frame is sent to a Dask client (a task's memory)."""

MIN_PARTITION_DESIGNS = 50
"""The fewest designs per task by default: a task costs the scheduler and the transfer a few
milliseconds, as much as a design's work, so smaller tasks would spend more on the cluster than
on the designs."""

TASKS_PER_THREAD = 2
"""Tasks per worker thread by default: every thread busy, and a thread that finishes early
takes another task instead of waiting for the slowest."""


@dataclass(frozen=True, eq=False)
class DesignSweep:
    """The metrics of every design of a sweep, from `design_sweep`.

    frame : DataFrame, one row per design (the index of the designs given): the swept rates,
        `stable`, then one column per metric of `DESIGN_METRICS` (ride metrics NaN where not
        stable); units in `frame.attrs["units"]`.
    rates : the swept `ModalRates` fields (the columns of the designs given).
    base : the design the other rates are taken from.
    """

    frame: pd.DataFrame
    rates: tuple[str, ...]
    base: ModalRates
    road: Road

    def design(self, label: Any) -> ModalRates:
        """The `ModalRates` of the design in row `label` of `frame`."""
        row = self.frame.loc[label, list(self.rates)]
        return ModalRates(**{**vars(self.base), **{name: float(row[name]) for name in self.rates}})

    def __repr__(self) -> str:
        n, stable = len(self.frame), int(self.frame["stable"].sum())
        comfort = self.frame["weighted_accel_rms"]
        span = f"; a_w {comfort.min():.3g} to {comfort.max():.3g} m/s^2" if stable else ""
        return (
            f"DesignSweep({n} designs over {', '.join(self.rates)} on a class {self.road.road_class} road at "
            f"{self.road.speed_kmh:.0f} km/h: {stable} stable{span})"
        )


def _base_rates(base: ModalRates | Suspension | None) -> ModalRates | None:
    if base is None or isinstance(base, ModalRates):
        return base
    if isinstance(base, Suspension):
        return base.to_modal_rates()
    raise ValueError(f"base must be a ModalRates, a Suspension or None, got {type(base).__name__}")


def _swept_columns(columns: Any, base: ModalRates | None) -> tuple[str, ...]:
    names = tuple(str(c) for c in columns)
    unknown = [c for c in names if c not in MODAL_RATE_FIELDS]
    if unknown:
        raise ValueError(
            f"designs column(s) {', '.join(unknown)} are not ModalRates fields: allowed {', '.join(MODAL_RATE_FIELDS)}"
        )
    if not names:
        raise ValueError("designs must have at least one ModalRates column")
    missing = [name for name in MODAL_RATE_FIELDS if name not in names]
    if missing and base is None:
        raise ValueError(
            f"designs lack the column(s) {', '.join(missing)}: give them or a base design to take them from"
        )
    return names


def _rate_rows(designs: pd.DataFrame, base: ModalRates | None) -> np.ndarray:
    """The rows of `designs` completed from `base`, shape (n, 15), each a valid `ModalRates`
    (its own checks: bounds, coupling limits), or `ValueError` naming the first bad row."""
    defaults = vars(base) if base is not None else {}
    rows = np.empty((len(designs), len(MODAL_RATE_FIELDS)))
    for k, name in enumerate(MODAL_RATE_FIELDS):
        try:
            rows[:, k] = designs[name].to_numpy(dtype=float) if name in designs else defaults[name]
        except (TypeError, ValueError):
            raise ValueError(f"designs column {name} must hold numbers in {rate_spec(name).unit}") from None
    suspect = ~_clearly_valid(rows)
    for label, row in zip(designs.index[suspect], rows[suspect], strict=True):
        try:
            row_design(row)
        except ValueError as error:
            raise ValueError(f"designs row {label!r} is not a valid design: {error}") from None
    return rows


SCREEN_MARGIN = 1e3
"""How far inside the limits of `ModalRates` a row must lie for `_clearly_valid`: its stiffness
blocks' smallest eigenvalue above 1e3 times the definiteness margin `ModalRates` applies
(`DEFINITE_MARGIN` of the largest rate, so round-off cannot tip a row either way), each damping
coupling within 1 - 1e-9 of the geometric mean of the rates it couples."""


def _clearly_valid(rows: np.ndarray) -> np.ndarray:
    """Whether each rate row (n, 15) is a valid `ModalRates` by a margin (`SCREEN_MARGIN`), shape
    (n,): every rate within its allowed range, every 2x2 block of the modal stiffness clearly
    positive definite and of the damping clearly semi-definite. A row this passes is one
    `ModalRates` accepts; the others are left to `ModalRates` itself, for its verdict and its
    message (its checks, one row at a time, cost more than the row's ride numbers)."""
    column = {name: rows[:, k] for k, name in enumerate(MODAL_RATE_FIELDS)}
    valid = np.all(np.isfinite(rows), axis=1)
    for name, values in column.items():
        spec = rate_spec(name)
        valid &= (values >= spec.low if spec.low_inclusive else values > spec.low) & (values <= spec.high)
    largest = {
        kind: np.max([np.abs(column[rate]) for coupling, pair in COUPLED_RATES.items() if coupling.endswith(kind)
                      for rate in pair], axis=0)
        for kind in ("stiffness", "damping")
    }  # fmt: skip
    for coupling, (a, b) in COUPLED_RATES.items():
        x, y, c = column[a], column[b], column[coupling]
        if coupling.endswith("stiffness"):  # definite: the block's smallest eigenvalue, in closed form
            smallest = 0.5 * (x + y) - np.hypot(0.5 * (x - y), c)
            valid &= smallest > SCREEN_MARGIN * DEFINITE_MARGIN * largest["stiffness"]
        else:  # semi-definite: c^2 <= x y, with rates >= 0 (their ranges)
            valid &= (c == 0) | (np.abs(c) < (1 - SCREEN_MARGIN * 1e-12) * np.sqrt(np.maximum(x * y, 0.0)))
    return valid


def _sweep_frame(
    designs: pd.DataFrame, vehicle: Vehicle, road: Road, base: ModalRates | None, band_hz: tuple[float, float]
) -> pd.DataFrame:
    """The result frame of one partition of designs: the swept columns, `stable`, every metric."""
    rows = _rate_rows(designs, base)
    batch = rates_ride(vehicle, rows, road, band_hz=band_hz)
    values = metric_values({**batch.numbers, "eigenvalues": batch.eigenvalues})
    frame = designs.astype(float).copy()
    frame["stable"] = batch.stable
    for name, value in values.items():
        frame[name] = value
    return frame


def _units(rates: tuple[str, ...]) -> dict[str, str]:
    specs = {name: rate_spec(name).unit for name in rates}
    return {**specs, "stable": "-", **{name: m.unit for name, m in DESIGN_METRICS.items()}}


@unit_slip_warnings(False)  # the designs it tries are its own, not the user's input
def design_sweep(
    vehicle: Vehicle,
    designs: Any,
    road: Road,
    *,
    base: ModalRates | Suspension | None = None,
    band_hz: object = RIDE_BAND_HZ,
    client: Any = None,
    max_designs: int | None = None,
    partition_designs: int | None = None,
) -> Any:
    """Stability and every metric of `DESIGN_METRICS` for each design of `designs` on `road`.

    Parameters
    ----------
    designs : pandas DataFrame or Dask DataFrame
        One row per design, columns `ModalRates` fields; the fields it leaves out come from `base`.
    base : ModalRates or Suspension, optional
        Needed when `designs` does not hold all 15 rates.
    client : dask.distributed.Client, optional
        Compute the partitions of a pandas `designs` on this client's workers.
    max_designs : int, optional
        Refuse more designs than this; at most `MAX_LOCAL_DESIGNS` here, `MAX_CLUSTER_DESIGNS`
        with a client (the default is that bound).
    partition_designs : int, optional
        Designs per task on a client; by default `TASKS_PER_THREAD` tasks for each thread the
        client's workers have (`worker_threads`), each of `MIN_PARTITION_DESIGNS` to
        `PARTITION_DESIGNS` designs.

    Returns
    -------
    DesignSweep for a pandas `designs`; for a Dask DataFrame, a lazy Dask DataFrame with the
    columns of `DesignSweep.frame` (call `.compute()`).

    Raises `ValueError` for an unknown column, a missing rate without `base`, a row that is
    not a valid design (naming it), or too many designs.
    """
    rates_base = _base_rates(base)
    band = _check_band(band_hz)
    is_dask = hasattr(designs, "map_partitions") and hasattr(designs, "npartitions")
    if not (is_dask or isinstance(designs, pd.DataFrame)):
        raise ValueError(f"designs must be a pandas or Dask DataFrame, got {type(designs).__name__}")
    columns = _swept_columns(designs.columns, rates_base)
    if is_dask:
        meta = pd.DataFrame({**{c: pd.Series(dtype=float) for c in columns}, "stable": pd.Series(dtype=bool),
                             **{m: pd.Series(dtype=float) for m in DESIGN_METRICS}})  # fmt: skip
        return designs.map_partitions(_sweep_frame, vehicle, road, rates_base, band, meta=meta)
    bound = MAX_LOCAL_DESIGNS if client is None else MAX_CLUSTER_DESIGNS
    limit = bound if max_designs is None else int(check_number("max_designs", max_designs, 0, bound))
    if len(designs) == 0:
        raise ValueError("designs has no rows: give at least one design")
    if len(designs) > limit:
        raise ValueError(
            f"designs has {len(designs)} rows: at most {limit} designs per request (the bound here is {bound})"
        )
    if client is None:
        frame = _sweep_frame(designs, vehicle, road, rates_base, band)
    else:
        size = partition_size(len(designs), worker_threads(client), partition_designs)
        parts = [designs.iloc[i : i + size] for i in range(0, len(designs), size)] or [designs]
        futures = client.map(_sweep_frame, parts, vehicle=vehicle, road=road, base=rates_base, band_hz=band, pure=False)
        frame = pd.concat(client.gather(futures))
    frame.attrs["units"] = _units(columns)
    resolved = (
        rates_base
        if rates_base is not None
        else ModalRates(**{n: float(designs[n].iloc[0]) for n in MODAL_RATE_FIELDS})
    )
    return DesignSweep(frame=frame, rates=columns, base=resolved, road=road)


def worker_threads(client: Any) -> int:
    """How many threads the workers of a `dask.distributed` client have in all (at least 1)."""
    workers = client.scheduler_info().get("workers", {})
    return max(1, sum(int(worker.get("nthreads", 1)) for worker in workers.values()))


def partition_size(n_designs: int, threads: int, partition_designs: object = None) -> int:
    """Designs per task for `n_designs` on `threads` worker threads: `partition_designs` if
    given, else `TASKS_PER_THREAD` tasks per thread, within [MIN_PARTITION_DESIGNS,
    PARTITION_DESIGNS] designs each."""
    if partition_designs is not None:
        return int(check_number("partition_designs", partition_designs, 0, MAX_LOCAL_DESIGNS))
    share = math.ceil(n_designs / (TASKS_PER_THREAD * threads))
    return min(PARTITION_DESIGNS, max(MIN_PARTITION_DESIGNS, share))


def grid_designs(values: Mapping[str, object]) -> pd.DataFrame:
    """Every combination of the given values of some `ModalRates` fields, one row each.

    `values` maps a field to a 1-D array of values in its unit (each within its allowed range).
    """
    if not isinstance(values, Mapping) or not values:
        raise ValueError("values must map at least one ModalRates field to an array of values")
    arrays = {name: check_rate_values(rate_spec(name), v) for name, v in values.items()}
    size = int(np.prod([a.size for a in arrays.values()], dtype=float))
    if size > MAX_CLUSTER_DESIGNS:
        raise ValueError(f"the grid has {size} designs: at most {MAX_CLUSTER_DESIGNS}")
    return pd.DataFrame(list(itertools.product(*arrays.values())), columns=list(arrays))


def latin_hypercube_designs(ranges: Mapping[str, tuple[float, float]], n: int, *, seed: int | None = 0) -> pd.DataFrame:
    """`n` designs spread over the box `ranges` (field -> (low, high), in its unit) by a Latin
    hypercube: each field's range cut into `n` equal strata, each stratum used once."""
    if not isinstance(ranges, Mapping) or not ranges:
        raise ValueError("ranges must map at least one ModalRates field to (low, high)")
    count = int(check_number("n (number of designs)", n, 0, MAX_CLUSTER_DESIGNS))
    lows, highs = [], []
    for name, bounds in ranges.items():
        spec = rate_spec(name)
        try:
            low, high = (float(x) for x in bounds)
        except (TypeError, ValueError):
            raise ValueError(f"ranges[{name!r}] must be (low, high) in {spec.unit}, got {bounds!r}") from None
        check_rate_values(spec, [low, high])
        if not high > low:
            raise ValueError(f"ranges[{name!r}] = ({low:g}, {high:g}): high must exceed low")
        lows.append(low)
        highs.append(high)
    unit = scipy.stats.qmc.LatinHypercube(d=len(ranges), seed=seed).random(count)
    return pd.DataFrame(scipy.stats.qmc.scale(unit, lows, highs), columns=list(ranges))
