r"""The named numbers a design can be optimised for or constrained by: one table, `DESIGN_METRICS`.

Each entry says how its value is read off the numbers of a design: the fields of `RideMetrics`
(`weighted_accel_rms`, `dynamic_load_coefficient`, ...; per tire or corner arrays have a last
axis of 4) and the design's eigenvalues (key `eigenvalues`, last axis 14). The same readers
serve one design (`metric_values(design_numbers(metrics, eigenvalues))`) and a batch
(`metric_values(batch.numbers | {"eigenvalues": batch.eigenvalues})`).

Mode-based metrics:

- `min_body_damping_ratio`: the smallest damping ratio -Re(lambda) / |lambda| of the body modes,
  taken as the six eigenvalues of smallest magnitude (three modes, a complex pair or two real
  roots each: the body modes of a car lie well below wheel hop). A real root counts as 1
  (an overdamped mode is damped enough).
- `stability_margin_per_s`: -max Re(lambda) [1/s], the decay rate of the slowest mode;
  negative for an unstable design.
- `min_body_frequency_hz`, `max_body_frequency_hz`: the lowest and highest undamped natural
  frequency of the three body modes (`RideMetrics.body_ride_frequencies_hz`): the ride
  frequencies the springs set, whatever the damping (an overdamped mode has one too).

Buildability: `worst_static_deflection` is the largest corner's sag under the car's weight
(`static_deflection`, a field of `RideMetrics`). An optimiser free to soften the springs finds
comfort in a car that cannot be built (112 -> 40 kN/m of heave stiffness: 0.32 m of sag), so
`BUILDABLE_LIMITS` are the limits that keep a design a car:

- `worst_static_deflection <= 0.25 m`: g / (2 pi f)^2 = 0.25 m is the sag of a 1 Hz ride
  frequency, the softest passenger cars have (comfort saloons 1.0-1.2 Hz, the sedan preset
  0.17 m). The sag is also how much the car sinks per unit of load share: at 0.25 m, a 30 %
  payload (four people and luggage in a 1400 kg car) lowers it 7.5 cm, most of the 8-10 cm of
  bump travel a car has; at the optimiser's 0.32 m, 10 cm: the car sits on its bump stops.
- `min_body_frequency_hz >= 0.8`: below it the body floats toward the 0.1-0.5 Hz band where
  ISO 2631-1 (Annex D) places motion sickness, and roll and pitch under the driver's inputs
  (braking, cornering: not modelled here) grow as 1 / f^2.

Adding a metric is adding a row: a `DesignMetric` whose `components` reader takes the numbers
mapping.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

import numpy as np

from .ride import RideMetrics
from .validation import check_number

Numbers = Mapping[str, np.ndarray]


@dataclass(frozen=True)
class DesignMetric:
    """One named metric: how to read it and which limits on it make sense.

    `better` is 'lower' (an objective is minimised, a constraint is an upper limit) or
    'higher' (maximised, a lower limit). A constraint's limit must lie in `limit_range`
    (low exclusive, high inclusive), in `unit`. `components` reads the smooth pieces the
    metric is the worst of, shape (..., k): the four tires' DLC for the worst DLC, one piece
    for a plain number; the metric is their max ('lower') or min ('higher'). An optimiser
    constrains each piece, since the worst of several has kinks where two pieces cross.
    """

    name: str
    label: str
    unit: str
    better: str
    limit_range: tuple[float, float]
    components: Callable[[Numbers], np.ndarray]
    short_label: str
    """A few words for an axis title or a message, where `label` would crowd it."""

    def __repr__(self) -> str:
        return f"DesignMetric({self.name}: {self.label} [{self.unit}], {self.better} is better)"

    def value(self, numbers: Numbers) -> np.ndarray:
        """The metric for the design(s) whose numbers are `numbers`, shape (...)."""
        pieces = self.components(numbers)
        return np.max(pieces, axis=-1) if self.better == "lower" else np.min(pieces, axis=-1)

    def check_limit(self, limit: object) -> float:
        """`limit` as a float, or `ValueError` naming this metric and the allowed range."""
        return check_number(f"limit on {self.name} ({self.label} [{self.unit}])", limit, *self.limit_range)

    def satisfied(self, value: np.ndarray, limit: float) -> np.ndarray:
        """Whether `value` meets `limit` (<= for 'lower', >= for 'higher'); NaN never does."""
        value = np.asarray(value, dtype=float)
        return value <= limit if self.better == "lower" else value >= limit

    def describe(self, limit: float) -> str:
        """E.g. 'worst_dynamic_load_coefficient <= 0.25'."""
        return f"{self.name} {'<=' if self.better == 'lower' else '>='} {limit:g}"


def _pieces(key: str) -> Callable[[Numbers], np.ndarray]:
    return lambda numbers: np.asarray(numbers[key], dtype=float)


def _field(key: str) -> Callable[[Numbers], np.ndarray]:
    return lambda numbers: np.asarray(numbers[key], dtype=float)[..., None]


def _total(key: str) -> Callable[[Numbers], np.ndarray]:
    return lambda numbers: np.sum(np.asarray(numbers[key], dtype=float), axis=-1, keepdims=True)


def _body_eigenvalues(numbers: Numbers) -> np.ndarray:
    """The six eigenvalues of smallest magnitude (the body modes), shape (..., 6)."""
    lam = np.asarray(numbers["eigenvalues"])
    order = np.argsort(np.abs(lam), axis=-1, kind="stable")[..., :6]
    return np.take_along_axis(lam, order, axis=-1)


def _body_damping_ratios(numbers: Numbers) -> np.ndarray:
    body = _body_eigenvalues(numbers)
    real_root = np.abs(body.imag) <= 1e-9 * np.maximum(np.abs(body), 1.0)
    return np.where(real_root, 1.0, -body.real / np.maximum(np.abs(body), 1e-300))


def _decay_rates(numbers: Numbers) -> np.ndarray:
    return -np.asarray(numbers["eigenvalues"]).real


DESIGN_METRICS: dict[str, DesignMetric] = {
    metric.name: metric
    for metric in (
        DesignMetric("weighted_accel_rms", "Driver acceleration, W_k weighted (a_w)", "m/s^2", "lower", (0.0, 100.0),
                     _field("weighted_accel_rms"), "a_w (W_k)"),
        DesignMetric("driver_accel_rms", "Driver acceleration, unweighted", "m/s^2", "lower", (0.0, 100.0),
                     _field("driver_accel_rms"), "driver accel. r.m.s."),
        DesignMetric("worst_dynamic_load_coefficient", "Worst dynamic load coefficient", "-", "lower", (0.0, 10.0),
                     _pieces("dynamic_load_coefficient"), "worst DLC"),
        DesignMetric("worst_suspension_travel_rms", "Worst r.m.s. suspension travel", "m", "lower", (0.0, 1.0),
                     _pieces("suspension_travel_rms"), "worst travel r.m.s."),
        DesignMetric("body_heave_rms", "Body heave r.m.s.", "m", "lower", (0.0, 1.0), _field("body_heave_rms"),
                     "heave r.m.s."),
        DesignMetric("body_pitch_rms", "Body pitch r.m.s.", "rad", "lower", (0.0, 1.0), _field("body_pitch_rms"),
                     "pitch r.m.s."),
        DesignMetric("body_roll_rms", "Body roll r.m.s.", "rad", "lower", (0.0, 1.0), _field("body_roll_rms"),
                     "roll r.m.s."),
        DesignMetric("worst_actuator_force_rms", "Worst r.m.s. actuator (absolute damping) force", "N", "lower",
                     (0.0, 1e5), _pieces("actuator_force_rms"), "worst actuator force r.m.s."),
        DesignMetric("actuator_power_mean", "Mean actuator power, all four (> 0 supplied)", "W", "lower",
                     (-1e5, 1e5), _total("actuator_power_mean"), "mean actuator power"),
        DesignMetric("min_body_damping_ratio", "Smallest damping ratio of the body modes", "-", "higher", (0.0, 1.0),
                     _body_damping_ratios, "least body damping ratio"),
        DesignMetric("stability_margin_per_s", "Stability margin: decay rate of the slowest mode", "1/s", "higher",
                     (0.0, 1000.0), _decay_rates, "stability margin"),
        DesignMetric("worst_static_deflection", "Largest static suspension deflection (sag under the car's weight)",
                     "m", "lower", (0.0, 10.0), _pieces("static_deflection"), "worst static sag"),
        DesignMetric("min_body_frequency_hz", "Lowest undamped natural frequency of the body modes", "Hz", "higher",
                     (0.0, 100.0), _pieces("body_ride_frequencies_hz"), "lowest body frequency"),
        DesignMetric("max_body_frequency_hz", "Highest undamped natural frequency of the body modes", "Hz", "lower",
                     (0.0, 100.0), _pieces("body_ride_frequencies_hz"), "highest body frequency"),
    )
}  # fmt: skip
"""Every metric an objective or a constraint may name."""

BUILDABLE_LIMITS: dict[str, float] = {"worst_static_deflection": 0.25, "min_body_frequency_hz": 0.8}
"""Limits that keep a design a car that can be built (the module docstring says why)."""


def metric(name: object) -> DesignMetric:
    """The `DesignMetric` called `name`, or `ValueError` listing the allowed names."""
    if not isinstance(name, str) or name not in DESIGN_METRICS:
        raise ValueError(f"unknown metric {name!r}: allowed {', '.join(DESIGN_METRICS)}")
    return DESIGN_METRICS[name]


def check_limits(limits: Mapping[str, object] | None) -> dict[str, float]:
    """Constraint limits by metric name, each checked against its metric's `limit_range`."""
    if limits is None:
        return {}
    if not isinstance(limits, Mapping):
        raise ValueError(f"constraints must map metric names to limits, got {type(limits).__name__}")
    return {metric(name).name: metric(name).check_limit(value) for name, value in limits.items()}


def metric_values(numbers: Numbers, names: Iterable[str] = DESIGN_METRICS) -> dict[str, np.ndarray]:
    """The value of each named metric for the design(s) whose numbers are `numbers`."""
    return {name: metric(name).value(numbers) for name in names}


def design_numbers(metrics: RideMetrics, eigenvalues: np.ndarray) -> dict[str, np.ndarray]:
    """The numbers mapping of one design, from its `ride_metrics` and its eigenvalues [1/s]."""
    numbers = {
        name: np.asarray(value, dtype=float)
        for name, value in vars(metrics).items()
        if isinstance(value, (float, np.ndarray))
        or (isinstance(value, tuple) and all(isinstance(v, float) for v in value))
    }
    numbers["eigenvalues"] = np.asarray(eigenvalues)
    return numbers
