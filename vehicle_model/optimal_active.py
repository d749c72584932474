r"""The best any active suspension can do on this car and this road: `optimal_active`.

An actuator at each corner (between body and wheel, beside the design's springs, which carry the
weight; it replaces the dampers and the skyhook) gives the H2-optimal force (`h2_control`) for
the cost E[a^2] + rho_load mean E[DLC^2] + rho_travel mean E[zs^2] + rho_force mean E[u^2] of
`ActiveWeights`: comfort as the driver's W_k-weighted acceleration (the W_k filter's states in
the plant, `active_plant`), road holding as the dynamic tire loads, suspension travel, and a
small force penalty. Full state feedback, without preview (`preview_distance=None`), with the
rear wheels' road known from the front wheels' (0), or with the road known from
`preview_distance` [m] ahead of the front axle. With preview it is the best any controller with
that knowledge can do; without preview it is the LQR that takes the rear wheels' road as unknown,
a reference that a gain using the wheelbase delay can beat a little (`h2_control`).

The metrics are integrated over `band_hz` (`RIDE_BAND_HZ` by default, as `ride_metrics`) in
the frequency domain on the ISO 8608 road itself: the road's PSD, its left/right coherence and
the wheelbase delay exactly (`road_shaping`), so that they lie on the same axes as the
`ride_metrics` of any passive, skyhook or semi-active design. The actuator's mean power
E[-u zs'] comes from the cross-spectrum of force and compression rate, as `ride_metrics` has it.

The closed loop (`OptimalActive.state_space`) is the full car's own state (q, q') with the W_k
states, its inputs the modal road displacements (and, with preview, the feedforward forces),
its outputs every channel of the car: `ride_metrics(vehicle, controller, road)` takes it without
preview, `vm.optimal_active_drive` drives it over any road in time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .active_closed_loop import ClosedLoopSystem, closed_loop_state_space, springs_only
from .active_plant import STATE_NAMES, active_plant
from .comfort import comfort_reaction
from .corners import CORNER_NAMES, corner_array
from .display import html_summary, quantities, quantity, summary
from .full_car import full_car_system
from .h2_control import ActiveWeights, H2Design, check_weights, h2_design
from .linear_system import StateSpace
from .parameters import Vehicle, static_tire_loads
from .ride import CONTACT_LOSS_LIMIT, RIDE_BAND_HZ, _check_band, contact_loss_share, contact_loss_words, design_grids
from .road import Road
from .road_shaping import check_white_velocity, path_velocity_csd, road_cutoff_per_s
from .suspension import Suspension
from .validation import check_number

MAX_PREVIEW_DISTANCE = 20.0
"""The longest look-ahead [m] `optimal_active` takes."""

_POINTS_PER_RIPPLE = 8
_MAX_UNIFORM_POINTS = 6000
_CORNER_CHANNELS = ("tire_load", "susp_compression", "susp_rate", "actuator_force")
METRIC_CHANNELS: tuple[str, ...] = (
    "driver_accel",
    "driver_accel_weighted",
    *(f"{stem}_{i}" for stem in _CORNER_CHANNELS for i in range(1, 5)),
)


def preview_time_s(road: Road, preview_distance: float | None) -> float | None:
    """The time [s] the road takes from the sensor to the front wheels, or None (no preview)."""
    if preview_distance is None:
        return None
    distance = check_number("preview_distance [m]", preview_distance, 0.0, MAX_PREVIEW_DISTANCE, low_inclusive=True)
    return distance / road.speed


def metric_grid(vehicle: Vehicle, road: Road, design: H2Design, band: tuple[float, float]) -> np.ndarray:
    """The frequencies [Hz] the metrics are integrated on: `design_grids` of the closed loop (log
    spacing, the wheelbase ripple, each mode's peak and the flanks of each lightly damped one,
    as `ride_metrics`), and a uniform grid following the ripple of the longest delay (the rear
    wheels' from the sensor), 8 points a period."""
    eigenvalues = np.linalg.eigvals(design.closed_loop_matrix)
    base = design_grids(vehicle, road, eigenvalues[None, :], band)[0]
    longest_s = max(delay for delay, _, _ in design.arrivals)
    n_uniform = min(math.ceil((band[1] - band[0]) * longest_s * _POINTS_PER_RIPPLE) + 1, _MAX_UNIFORM_POINTS)
    return np.unique(np.concatenate([base, np.linspace(*band, max(n_uniform, 2))]))


def channel_spectra(design: H2Design, road: Road, freq_hz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """PSDs (n_freq, len(METRIC_CHANNELS)) on the ISO road, and the cross-spectra
    Re S_{u_i, zs_i'} (n_freq, 4) of each actuator force with its corner's compression rate."""
    x, u = design.path_response(freq_hz)
    c, d = design.plant.channel_matrices(METRIC_CHANNELS)
    y = c @ x + d @ u  # (n_freq, n_channel, 2) per unit road velocity of the two paths
    weighted = y @ path_velocity_csd(road, design.plant.vehicle, freq_hz)
    psd = np.einsum("fik,fik->fi", weighted, y.conj()).real
    force = [METRIC_CHANNELS.index(f"actuator_force_{i}") for i in range(1, 5)]
    rate = [METRIC_CHANNELS.index(f"susp_rate_{i}") for i in range(1, 5)]
    cross = np.einsum("fik,fik->fi", weighted[:, force], y[:, rate].conj()).real
    return psd, cross


@dataclass(frozen=True, eq=False)
class OptimalActive:
    """The H2-optimal active suspension of one car on one road, for one set of weights.

    A per-corner quantity is an array, shape (4,), corners 1..4 (LF, RF, RR, LR). `gain` (4, 23)
    is K of u = -K x on `state_names` (`active_plant.STATE_NAMES`); with preview the forces add
    the feedforward of the road already seen (`h2_control`). R.m.s. values over `band_hz` on
    the ISO road (the frequency domain, as `ride_metrics`).
    """

    vehicle: Vehicle
    suspension: Suspension
    """The design whose springs stay (its dampers and skyhook are replaced by the actuators)."""
    road: Road
    weights: ActiveWeights
    preview_distance: float | None
    """None: no preview; 0: the rear wheels' road known from the front wheels'; L [m]: the road
    known from L ahead of the front axle."""
    band_hz: tuple[float, float]
    design: H2Design
    weighted_accel_rms: float
    """ISO 2631-1 W_k-weighted r.m.s. driver acceleration a_w [m/s^2]."""
    driver_accel_rms: float
    """Unweighted r.m.s. driver acceleration [m/s^2]."""
    tire_load_rms: np.ndarray
    """R.m.s. dynamic tire load [N]."""
    dynamic_load_coefficient: np.ndarray
    suspension_travel_rms: np.ndarray
    """R.m.s. suspension compression [m]."""
    actuator_force_rms: np.ndarray
    """R.m.s. actuator force [N] (beyond the springs' force)."""
    actuator_power_mean: np.ndarray
    """Mean power E[-u zs'] each actuator delivers [W]: > 0 supplied, < 0 absorbed."""

    @property
    def gain(self) -> np.ndarray:
        return self.design.gain

    @property
    def state_names(self) -> tuple[str, ...]:
        return STATE_NAMES

    @property
    def comfort(self) -> str:
        """ISO 2631-1 Annex C reaction to `weighted_accel_rms`."""
        return comfort_reaction(self.weighted_accel_rms)

    @property
    def contact_loss_share(self) -> np.ndarray:
        """Gaussian share of time each tire is without load, Phi(-1/DLC) (`vm.contact_loss_share`)."""
        return corner_array(contact_loss_share(self.dynamic_load_coefficient))

    @property
    def contact_loss_corners(self) -> tuple[int, ...]:
        """The corners (1..4) whose tire is without load more than `CONTACT_LOSS_LIMIT` of the time:
        there the linear model (tires always on the road) does not hold, as in `RideMetrics`."""
        return tuple(int(i) + 1 for i in np.flatnonzero(self.contact_loss_share > CONTACT_LOSS_LIMIT))

    @property
    def overall_dynamic_load_coefficient(self) -> float:
        """sqrt(mean_i DLC_i^2): the road holding the cost weighs."""
        return float(np.sqrt(np.mean(self.dynamic_load_coefficient**2)))

    @property
    def overall_suspension_travel_rms(self) -> float:
        """sqrt(mean_i E[zs_i^2]) [m]: the travel the cost weighs."""
        return float(np.sqrt(np.mean(self.suspension_travel_rms**2)))

    @property
    def actuator_power_total_mean(self) -> float:
        """Mean power of the four actuators together [W]."""
        return float(self.actuator_power_mean.sum())

    def state_space(self) -> StateSpace:
        """The closed loop (`closed_loop_state_space`), for `.to_control()`, `.to_scipy()`. With
        preview its inputs are the modal road displacements and `PREVIEW_FORCE_NAMES`: the
        feedforward forces, which depend on the road ahead (`vm.optimal_active_drive` computes
        them for an event and drives the loop)."""
        preview = self.preview_distance is not None
        return closed_loop_state_space(
            self.vehicle, self.suspension, self.design, "optimal_active", preview_inputs=preview
        )

    def ride_system(self, vehicle: Vehicle) -> ClosedLoopSystem:
        """The closed loop as `ride_metrics(vehicle, controller, road)` takes it (no preview: a
        preview controller's forces use the road ahead, which the modal road inputs' spectra do
        not carry; its own metrics are this object's, `ValueError` says so)."""
        if self.preview_distance is not None:
            raise ValueError(
                "ride_metrics takes a controller without preview: this one's forces use the road ahead of the "
                "wheels; its metrics on the road are its own (weighted_accel_rms, ...), computed with the preview"
            )
        if vehicle != self.vehicle:
            raise ValueError("this controller was designed for another vehicle: give ride_metrics its own vehicle")
        passive = full_car_system(self.vehicle, springs_only(self.suspension))
        return ClosedLoopSystem(self.state_space(), passive.mass, passive.stiffness)

    def unusual_values(self) -> list[str]:
        return self.suspension.unusual_values()

    def _preview_words(self) -> str:
        if self.preview_distance is None:
            return "no preview"
        if self.preview_distance == 0:
            return f"wheelbase preview ({self.vehicle.wheelbase:.3g} m)"
        return f"preview {self.preview_distance:g} m ahead of the front axle and the wheelbase"

    def _summary(self) -> tuple[str, str, list[tuple[str, str]]]:
        w = self.weights
        return (
            "OptimalActive",
            f"a_w = {quantity(self.weighted_accel_rms, 'm/s^2')} ({self.comfort}), {self._preview_words()}",
            [
                ("road", str(self.road)),
                ("weights", f"road holding {w.road_holding:g}, travel {w.travel:g}, force {w.force:g} "
                            f"({w.comfort} comfort)"),
                ("DLC", f"{quantities(self.dynamic_load_coefficient)} (LF, RF, RR, LR)"),
                ("contact loss", contact_loss_words(self.contact_loss_share, self.contact_loss_corners)),
                ("travel r.m.s.", quantities(1e3 * self.suspension_travel_rms, "mm")),
                ("actuators", f"force r.m.s. {quantities(self.actuator_force_rms, 'N')}, "
                              f"mean power {quantity(self.actuator_power_total_mean, 'W')} in all"),
                ("more", ".scorecard() is every number as a table; .state_space() the closed loop"),
            ],
        )  # fmt: skip

    def __repr__(self) -> str:
        return summary(*self._summary())

    def _repr_html_(self) -> str:
        title, headline, lines = self._summary()
        return html_summary(title, headline, lines[:2], self.scorecard())

    def scorecard(self) -> pd.DataFrame:
        """One row per number: `metric`, `label`, `value`, `unit`."""
        rows: list[tuple[str, str, float, str]] = [
            ("weighted_accel_rms", "Driver acceleration, W_k weighted (a_w)", self.weighted_accel_rms, "m/s^2"),
            ("driver_accel_rms", "Driver acceleration, unweighted", self.driver_accel_rms, "m/s^2"),
        ]
        for i, corner in enumerate(CORNER_NAMES):
            rows.append((f"tire_load_rms_{i + 1}", f"Dynamic tire load {corner}", self.tire_load_rms[i], "N"))
            rows.append((f"dlc_{i + 1}", f"Dynamic load coefficient {corner}", self.dynamic_load_coefficient[i], "-"))
            rows.append(
                (f"suspension_travel_rms_{i + 1}", f"Suspension travel {corner}", self.suspension_travel_rms[i], "m")
            )
            rows.append((f"actuator_force_rms_{i + 1}", f"Actuator force {corner}", self.actuator_force_rms[i], "N"))
        rows.append(("actuator_power_mean", "Actuator mean power, all four", self.actuator_power_total_mean, "W"))
        return pd.DataFrame(rows, columns=["metric", "label", "value", "unit"])


def optimal_active(
    vehicle: Vehicle,
    suspension: Suspension,
    road: Road,
    weights: ActiveWeights | None = None,
    *,
    preview_distance: float | None = None,
    band_hz: object = RIDE_BAND_HZ,
) -> OptimalActive:
    """The H2-optimal active suspension of `vehicle` on the springs of `suspension`, on `road`
    (ISO 8608, waviness 2), for `weights` (default `ActiveWeights()`), without preview
    (`preview_distance` None), with wheelbase preview (0) or with the road known from
    `preview_distance` [m] ahead of the front axle (at most `MAX_PREVIEW_DISTANCE`)."""
    weights = check_weights(weights)
    band = _check_band(band_hz)
    lead_s = preview_time_s(road, preview_distance)
    check_white_velocity(road)
    plant = active_plant(vehicle, suspension, road_cutoff_per_s(road))
    design = h2_design(plant, weights, road.wheelbase_delay(vehicle), lead_s)
    return evaluate(vehicle, suspension, road, design, preview_distance, band)


def evaluate(
    vehicle: Vehicle,
    suspension: Suspension,
    road: Road,
    design: H2Design,
    preview_distance: float | None,
    band: tuple[float, float],
) -> OptimalActive:
    """The `OptimalActive` of `design` on `road`: every metric over `band` [Hz]."""
    check_white_velocity(road)
    freq = metric_grid(vehicle, road, design, band)
    psd, cross = channel_spectra(design, road, freq)
    rms = dict(zip(METRIC_CHANNELS, np.sqrt(np.maximum(np.trapezoid(psd, freq, axis=0), 0.0)), strict=True))

    def four(stem: str) -> np.ndarray:
        return corner_array([rms[f"{stem}_{i}"] for i in range(1, 5)])

    tire = four("tire_load")
    return OptimalActive(
        vehicle=vehicle,
        suspension=suspension,
        road=road,
        weights=design.weights,
        preview_distance=None if preview_distance is None else float(preview_distance),
        band_hz=band,
        design=design,
        weighted_accel_rms=float(rms["driver_accel_weighted"]),
        driver_accel_rms=float(rms["driver_accel"]),
        tire_load_rms=tire,
        dynamic_load_coefficient=corner_array(tire / static_tire_loads(vehicle).per_corner),
        suspension_travel_rms=four("susp_compression"),
        actuator_force_rms=four("actuator_force"),
        actuator_power_mean=corner_array(0.0 - np.trapezoid(cross, freq, axis=0)),
    )
