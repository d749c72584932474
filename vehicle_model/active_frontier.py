r"""The frontier: the optimal active suspension of the full car over a sweep of weights.

Each point is an `optimal_active` design; together they trade the W_k-weighted comfort a_w of
this car against its road holding (`trade="road_holding"`: rho_load swept, sqrt(mean_i DLC_i^2)
the road holding) or its suspension travel (`trade="travel"`: rho_travel swept,
sqrt(mean_i E[zs_i^2]) the travel). A point minimises a_w^2 + rho (its measure)^2 + the other
terms of the cost among the controllers with its information. With preview (the wheelbase or
more) that is every controller that knows the car's state and the road up to the sensor: no
design of the same car on the same road that does not look further ahead, passive, skyhook,
semi-active or active, can have both less a_w and less of that measure than a point (with no
more of the terms the point's cost also weighs: travel, force), which is what a frontier means;
the wheelbase-preview frontier bounds every design that does not look ahead (the state's
history holds the front wheels' road). Without preview the points are the LQR designed as if
the rear wheels' road were unknown (`h2_control`): a reference, not a bound, since a static
gain that uses the delay's correlation can lie a little beyond it (2.7 % less a_w at the same
road holding on the sedan, `tests/test_active_independent.py`).

The results are cached by design, road, weights and preview (`functools.lru_cache`): the page
redraws the frontier only when one of them changes.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from .active_plant import active_plant
from .display import html_summary, summary
from .h2_control import ActiveWeights, check_weights, h2_design
from .optimal_active import OptimalActive, evaluate, preview_time_s
from .parameters import Vehicle
from .ride import RIDE_BAND_HZ, _check_band
from .road import Road
from .road_shaping import check_white_velocity, road_cutoff_per_s
from .suspension import Suspension

TRADES: tuple[str, ...] = ("road_holding", "travel")
"""What the frontier trades comfort against."""

DEFAULT_FRONTIER_WEIGHTS: dict[str, np.ndarray] = {
    "road_holding": np.geomspace(0.03, 3e3, 20),
    "travel": np.geomspace(1.0, 1e6, 20),
}
"""The swept weight of each trade by default: rho_load [(m/s^2)^2] or rho_travel [1/s^4], from
comfort first to the other measure first."""

DEFAULT_FRONTIER_BASE = ActiveWeights(road_holding=10.0, travel=1e-2)
"""The weights that are not swept: travel all but free (1 m r.m.s. costs as much as 0.1 m/s^2
of a_w) on the road-holding frontier; road holding 10 (a DLC of 0.1 costs as much as 0.32
m/s^2, about where passive designs sit) on the travel frontier."""

MAX_FRONTIER_POINTS = 200


@dataclass(frozen=True, eq=False)
class ActiveFrontier:
    """The optimal active designs along one trade. Arrays have one row per point (n,), per-corner
    ones (n, 4) in corner order LF, RF, RR, LR; `points` the `OptimalActive` designs."""

    road: Road
    trade: str
    preview_distance: float | None
    swept_weights: np.ndarray
    points: tuple[OptimalActive, ...]

    def _stack(self, name: str) -> np.ndarray:
        return np.array([getattr(point, name) for point in self.points])

    @property
    def weighted_accel_rms(self) -> np.ndarray:
        """a_w [m/s^2] at each point."""
        return self._stack("weighted_accel_rms")

    @property
    def dynamic_load_coefficient(self) -> np.ndarray:
        return self._stack("dynamic_load_coefficient")

    @property
    def overall_dynamic_load_coefficient(self) -> np.ndarray:
        """sqrt(mean_i DLC_i^2) at each point."""
        return self._stack("overall_dynamic_load_coefficient")

    @property
    def suspension_travel_rms(self) -> np.ndarray:
        return self._stack("suspension_travel_rms")

    @property
    def overall_suspension_travel_rms(self) -> np.ndarray:
        """sqrt(mean_i E[zs_i^2]) [m] at each point."""
        return self._stack("overall_suspension_travel_rms")

    @property
    def actuator_force_rms(self) -> np.ndarray:
        return self._stack("actuator_force_rms")

    @property
    def actuator_power_total_mean(self) -> np.ndarray:
        return self._stack("actuator_power_total_mean")

    @property
    def traded(self) -> np.ndarray:
        """The measure comfort is traded against: overall DLC [-] or overall travel [m]."""
        name = "overall_dynamic_load_coefficient" if self.trade == "road_holding" else "overall_suspension_travel_rms"
        return self._stack(name)

    def traded_of(self, metrics: object) -> float:
        """The measure this frontier trades, for any design's metrics (`RideMetrics`,
        `SimulatedRideMetrics`, `OptimalActive`: anything with per-corner
        `dynamic_load_coefficient` and `suspension_travel_rms`), as the frontier's cost weighs
        it: sqrt(mean_i DLC_i^2) or sqrt(mean_i E[zs_i^2]) [m]. With `weighted_accel_rms_at` it
        says how far a design is from the best active one at its own road holding (or travel)."""
        name = "dynamic_load_coefficient" if self.trade == "road_holding" else "suspension_travel_rms"
        return float(np.sqrt(np.mean(np.asarray(getattr(metrics, name)) ** 2)))

    def weighted_accel_rms_at(self, traded: object) -> np.ndarray:
        """The frontier's a_w [m/s^2] at `traded` (overall DLC or travel [m], as `traded`), by
        interpolation between its points in log-log (NaN outside the points' range)."""
        order = np.argsort(self.traded)
        x, y = np.log(self.traded[order]), np.log(self.weighted_accel_rms[order])
        wanted = np.log(np.asarray(traded, dtype=float))
        return np.where((wanted >= x[0]) & (wanted <= x[-1]), np.exp(np.interp(wanted, x, y)), np.nan)

    def to_frame(self) -> pd.DataFrame:
        """One row per point: the swept weight, a_w, the traded measure, per-corner DLC and travel,
        force and power, and the worst tire's share of time without load (beyond
        `CONTACT_LOSS_LIMIT` the point is not physical: the linear model keeps the tires on the
        road); units in `frame.attrs["units"]`."""
        frame = pd.DataFrame(
            {
                "swept_weight": self.swept_weights,
                "weighted_accel_rms": self.weighted_accel_rms,
                "overall_dynamic_load_coefficient": self.overall_dynamic_load_coefficient,
                "overall_suspension_travel_rms": self.overall_suspension_travel_rms,
                **{f"dlc_{i + 1}": self.dynamic_load_coefficient[:, i] for i in range(4)},
                **{f"suspension_travel_rms_{i + 1}": self.suspension_travel_rms[:, i] for i in range(4)},
                "worst_actuator_force_rms": self.actuator_force_rms.max(axis=1),
                "worst_contact_loss_share": self._stack("contact_loss_share").max(axis=1),
                "actuator_power_total_mean": self.actuator_power_total_mean,
            }
        )
        weight_unit = "(m/s^2)^2" if self.trade == "road_holding" else "1/s^4"
        frame.attrs["units"] = {
            "swept_weight": weight_unit,
            "weighted_accel_rms": "m/s^2",
            "overall_suspension_travel_rms": "m",
            **{f"suspension_travel_rms_{i + 1}": "m" for i in range(4)},
            "worst_actuator_force_rms": "N",
            "actuator_power_total_mean": "W",
        }
        return frame

    def _summary(self) -> tuple[str, str, list[tuple[str, str]]]:
        preview = self.points[0]._preview_words()
        unit = "" if self.trade == "road_holding" else " m"
        return (
            "ActiveFrontier",
            f"{len(self.points)} optimal active designs, comfort against {self.trade.replace('_', ' ')}, {preview}",
            [
                ("road", str(self.road)),
                ("a_w", f"{self.weighted_accel_rms.min():.3g} to {self.weighted_accel_rms.max():.3g} m/s^2"),
                (self.trade.replace("_", " "), f"{self.traded.min():.3g} to {self.traded.max():.3g}{unit} (overall)"),
                ("more", ".to_frame() is every point; .points the designs"),
            ],
        )

    def __repr__(self) -> str:
        return summary(*self._summary())

    def _repr_html_(self) -> str:
        title, headline, lines = self._summary()
        return html_summary(title, headline, lines[:1], self.to_frame())


def active_frontier(
    vehicle: Vehicle,
    suspension: Suspension,
    road: Road,
    *,
    trade: str = "road_holding",
    weights: object = None,
    base: ActiveWeights = DEFAULT_FRONTIER_BASE,
    preview_distance: float | None = None,
    band_hz: object = RIDE_BAND_HZ,
) -> ActiveFrontier:
    """The frontier of `vehicle` on the springs of `suspension` on `road`: one `optimal_active`
    design per weight of `weights` (the swept rho of `trade`, default `DEFAULT_FRONTIER_WEIGHTS`,
    at most `MAX_FRONTIER_POINTS`), the other weights from `base`."""
    if trade not in TRADES:
        raise ValueError(f"trade = {trade!r}: allowed {', '.join(TRADES)}")
    base = check_weights(base, "base")
    swept = DEFAULT_FRONTIER_WEIGHTS[trade] if weights is None else weights
    try:
        swept = np.atleast_1d(np.asarray(swept, dtype=float))
    except (TypeError, ValueError):
        raise ValueError(f"weights must be an array of numbers, got {weights!r}") from None
    if swept.ndim != 1 or not 1 <= swept.size <= MAX_FRONTIER_POINTS:
        raise ValueError(f"weights must hold 1 to {MAX_FRONTIER_POINTS} weights, got shape {swept.shape}")
    return _cached_frontier(
        vehicle, suspension, road, trade, tuple(swept.tolist()), base, preview_distance, _check_band(band_hz)
    )


@functools.lru_cache(maxsize=64)
def _cached_frontier(
    vehicle: Vehicle,
    suspension: Suspension,
    road: Road,
    trade: str,
    swept: tuple[float, ...],
    base: ActiveWeights,
    preview_distance: float | None,
    band: tuple[float, float],
) -> ActiveFrontier:
    check_white_velocity(road)
    lead_s = preview_time_s(road, preview_distance)
    plant = active_plant(vehicle, suspension, road_cutoff_per_s(road))
    points = tuple(
        evaluate(
            vehicle,
            suspension,
            road,
            h2_design(plant, replace(base, **{trade: weight}), road.wheelbase_delay(vehicle), lead_s),
            preview_distance,
            band,
        )
        for weight in swept
    )
    return ActiveFrontier(road, trade, preview_distance, np.array(swept), points)
