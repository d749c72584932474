r"""The reference frontier: the best any linear active suspension of one corner can do on a road.

The quarter car of a corner of the `Vehicle`: the sprung mass that corner carries statically
(front ms b / 2w, rear ms a / 2w), the corner's unsprung mass and tire rate. Its suspension
force u (compression positive, as every corner force) may be any linear function of the full
state x = (zs, zb', zt, zu'), suspension compression zs = zb - zu and tire compression
zt = zu - zr (z down)::

    zs' = zb' - zu'      M zb'' = -u      zt' = zu' - zr'      m zu'' = u - kT zt

The road is the ISO 8608 profile with waviness w = 2 at speed V: its displacement PSD
Gd0 (n / n0)^-2 makes the road's vertical velocity zr' white noise of one-sided PSD
4 pi^2 Gd0 n0^2 V [m^2/s^2/Hz] (two-sided intensity q = 2 pi^2 Gd0 n0^2 V), so the problem is
an LQR problem with white process noise (Hrovat's). The gain minimising

    J = E[zb''^2] + rho_load E[DLC^2] + rho_travel E[zs^2],   DLC = kT zt / F_static,

over every stabilising linear state feedback is K = R^-1 B^T P, P from the algebraic Riccati
equation (`scipy.linalg.solve_continuous_are`); zb'' = -u / M makes the acceleration term the
control weight R = 1 / M^2. The closed-loop variances come from the Lyapunov equation
Acl X + X Acl^T + q G G^T = 0 over all frequencies. Sweeping rho_load traces body acceleration
against road holding (and travel, for the chosen rho_travel); no passive or skyhook setting of
the same quarter car (a particular state feedback: u = k zs + c zs' + b zb') can have a
smaller J for the same weights, which is what the frontier means. With travel all but free
(the default rho_travel), no such design has less acceleration at the same road holding.

The frontier optimises the unweighted body acceleration. `weighted_accel_rms` gives the ISO
2631-1 W_k-weighted r.m.s. of the same designs, integrated over `RIDE_BAND_HZ` (a reference
for a_w plots, not an optimum of a_w).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
import scipy.linalg

from .comfort import wk_weighting
from .parameters import STANDARD_GRAVITY, Vehicle
from .ride import RIDE_BAND_HZ
from .road import ISO8608_WAVINESS, REFERENCE_SPATIAL_FREQ, Road
from .validation import check_number

AXLES: tuple[str, ...] = ("front", "rear")

STATE_NAMES: tuple[str, ...] = ("zs", "zb_dot", "zt", "zu_dot")
"""Quarter-car state: suspension compression [m], body velocity [m/s], tire compression [m],
wheel velocity [m/s] (z down)."""

DEFAULT_ROAD_HOLDING_WEIGHTS = np.geomspace(0.1, 1e4, 21)
"""rho_load [(m/s^2)^2] of the frontier by default: from comfort first to road holding first."""

DEFAULT_TRAVEL_WEIGHT = 0.01
"""rho_travel [1/s^4] by default: travel all but free (1 m of r.m.s. travel costs as much as
0.1 m/s^2 of acceleration), so the frontier bounds the acceleration of every linear design at
its road holding whatever its travel; `travel_rms` says how much travel that takes. A larger
weight gives designs with less travel, which then bound only designs with no more travel."""

_WEIGHTED_POINTS = 4000


@dataclass(frozen=True)
class CornerQuarterCar:
    """The quarter car of one axle's corner: the sprung mass it carries, its wheel and tire."""

    axle: str
    sprung_mass: float
    """Sprung mass on this corner [kg]: ms b / 2w at the front, ms a / 2w at the rear."""
    unsprung_mass: float
    """Unsprung mass of the corner [kg]."""
    tire_rate: float
    """Tire rate [N/m]."""

    @property
    def static_load(self) -> float:
        """Static tire load (M + m) g [N], equal to `static_tire_loads` of the vehicle's corner."""
        return (self.sprung_mass + self.unsprung_mass) * STANDARD_GRAVITY

    def matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A (4, 4), B (4, 1) for the force u, G (4, 1) for the road velocity zr', on `STATE_NAMES`."""
        big, small, kt = self.sprung_mass, self.unsprung_mass, self.tire_rate
        a = np.array([[0.0, 1.0, 0.0, -1.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, -kt / small, 0.0]])
        b = np.array([[0.0], [-1.0 / big], [0.0], [1.0 / small]])
        g = np.array([[0.0], [0.0], [-1.0], [0.0]])
        return a, b, g

    def passive_gain(self, spring_rate: float, damping: float, absolute_damping: float = 0.0) -> np.ndarray:
        """The gain K (1, 4), u = -K x, of a spring k, a relative damper c and a skyhook damper b:
        u = k zs + c (zb' - zu') + b zb'."""
        k, c, b = spring_rate, damping, absolute_damping
        return -np.array([[k, c + b, 0.0, -c]])


def corner_quarter_car(vehicle: Vehicle, axle: str) -> CornerQuarterCar:
    """The quarter car of the front or rear corner of `vehicle`."""
    if axle not in AXLES:
        raise ValueError(f"axle = {axle!r}: allowed {', '.join(AXLES)}")
    share = vehicle.cg_to_rear if axle == "front" else vehicle.cg_to_front
    return CornerQuarterCar(
        axle=axle,
        sprung_mass=vehicle.sprung_mass * share / (2 * vehicle.wheelbase),
        unsprung_mass=vehicle.unsprung_mass_front if axle == "front" else vehicle.unsprung_mass_rear,
        tire_rate=vehicle.tire_rate_front if axle == "front" else vehicle.tire_rate_rear,
    )


def road_velocity_intensity(road: Road) -> float:
    """Two-sided intensity q [m^2/s] of the white road velocity zr' of an ISO 8608 road with
    waviness 2: E[zr'(t) zr'(t + tau)] = q delta(tau), q = 2 pi^2 Gd0 n0^2 V."""
    if road.waviness != ISO8608_WAVINESS:
        raise ValueError(
            f"Road.waviness = {road.waviness:g}: the LQR frontier needs a white road velocity, waviness "
            f"{ISO8608_WAVINESS:g} (allowed only {ISO8608_WAVINESS:g})"
        )
    return 2 * math.pi**2 * road.roughness * REFERENCE_SPATIAL_FREQ**2 * road.speed


def closed_loop_rms(car: CornerQuarterCar, gain: np.ndarray, road: Road) -> dict[str, float]:
    """R.m.s. body acceleration [m/s^2], tire load [N], DLC [-] and travel [m] of the quarter car
    under u = -K x on `road`, over all frequencies, from the Lyapunov equation. Raises
    `ValueError` if the closed loop is not stable."""
    a, b, g = car.matrices()
    k = np.asarray(gain, dtype=float).reshape(1, 4)
    closed = a - b @ k
    if not np.all(np.linalg.eigvals(closed).real < 0):
        raise ValueError(f"the closed loop with gain {k.ravel().tolist()} is not stable")
    covariance = scipy.linalg.solve_continuous_lyapunov(closed, -road_velocity_intensity(road) * (g @ g.T))
    outputs = _output_rows(car, k)
    rms = np.sqrt(np.maximum(np.einsum("ij,jk,ik->i", outputs, covariance, outputs), 0.0))
    return {
        "accel_rms": float(rms[0]),
        "tire_load_rms": float(rms[1]),
        "dynamic_load_coefficient": float(rms[1] / car.static_load),
        "travel_rms": float(rms[2]),
    }


def _output_rows(car: CornerQuarterCar, gain: np.ndarray) -> np.ndarray:
    """Rows (3, 4) giving body acceleration zb'' = K x / M, tire load kT zt and travel zs."""
    return np.vstack([gain / car.sprung_mass, [[0.0, 0.0, car.tire_rate, 0.0]], [[1.0, 0.0, 0.0, 0.0]]])


def closed_loop_response(car: CornerQuarterCar, gain: np.ndarray, freq_hz: np.ndarray) -> np.ndarray:
    """Complex responses (n_freq, 3) of body acceleration, tire load and travel per unit road
    velocity [m/s], C (j w I - Acl)^-1 G."""
    a, b, g = car.matrices()
    k = np.asarray(gain, dtype=float).reshape(1, 4)
    s = 2j * np.pi * np.asarray(freq_hz, dtype=float)[:, None, None]
    x = np.linalg.solve(s * np.eye(4) - (a - b @ k), np.broadcast_to(g, (s.shape[0], 4, 1)))
    return (_output_rows(car, k) @ x)[..., 0]


def lqr_gain(car: CornerQuarterCar, road_holding_weight: float, travel_weight: float) -> np.ndarray:
    """The LQR gain K (1, 4) minimising J (module docstring) for weights rho_load [(m/s^2)^2]
    and rho_travel [1/s^4], both > 0 (with either zero the Riccati equation has no stabilising
    solution: the wheel hop or the body's drift would go uncontrolled)."""
    rho_load = check_number("road_holding_weight rho_load [(m/s^2)^2]", road_holding_weight, 0.0, 1e12)
    rho_travel = check_number("travel_weight rho_travel [1/s^4]", travel_weight, 0.0, 1e12)
    a, b, _ = car.matrices()
    q = np.diag([rho_travel, 0.0, rho_load * (car.tire_rate / car.static_load) ** 2, 0.0])
    r = np.array([[1.0 / car.sprung_mass**2]])
    p = scipy.linalg.solve_continuous_are(a, b, q, r)
    return np.linalg.solve(r, b.T @ p)


@dataclass(frozen=True, eq=False)
class LQRFrontier:
    """The LQR-optimal quarter car of one corner on one road, for each road-holding weight.

    Arrays have shape (n,) per weight; `gains` (n, 4), u = -K x on `STATE_NAMES`.
    """

    car: CornerQuarterCar
    road: Road
    road_holding_weights: np.ndarray
    travel_weight: float
    gains: np.ndarray
    accel_rms: np.ndarray
    """R.m.s. body acceleration [m/s^2] (the optimised comfort measure), all frequencies."""
    weighted_accel_rms: np.ndarray
    """W_k-weighted r.m.s. body acceleration [m/s^2] over `RIDE_BAND_HZ`, of the same designs."""
    tire_load_rms: np.ndarray
    dynamic_load_coefficient: np.ndarray
    travel_rms: np.ndarray
    """R.m.s. suspension travel [m]."""

    def to_frame(self) -> pd.DataFrame:
        """One row per weight: the weight, the four r.m.s. values and the DLC."""
        frame = pd.DataFrame(
            {
                "road_holding_weight": self.road_holding_weights,
                "accel_rms": self.accel_rms,
                "weighted_accel_rms": self.weighted_accel_rms,
                "tire_load_rms": self.tire_load_rms,
                "dynamic_load_coefficient": self.dynamic_load_coefficient,
                "travel_rms": self.travel_rms,
            }
        )
        frame.attrs["units"] = {"road_holding_weight": "(m/s^2)^2", "accel_rms": "m/s^2",
                                "weighted_accel_rms": "m/s^2", "tire_load_rms": "N",
                                "dynamic_load_coefficient": "-", "travel_rms": "m"}  # fmt: skip
        return frame

    def __repr__(self) -> str:
        c = self.car
        return (
            f"LQRFrontier({c.axle} corner: M {c.sprung_mass:.0f} kg, m {c.unsprung_mass:.0f} kg, "
            f"kT {c.tire_rate / 1e3:.0f} kN/m; class {self.road.road_class} road at {self.road.speed_kmh:.0f} km/h; "
            f"{len(self.gains)} weights: accel {self.accel_rms.min():.3g} to {self.accel_rms.max():.3g} m/s^2, "
            f"DLC {self.dynamic_load_coefficient.min():.3g} to {self.dynamic_load_coefficient.max():.3g})"
        )


def weighted_accel_rms(car: CornerQuarterCar, gain: np.ndarray, road: Road, band_hz: tuple[float, float]) -> float:
    """W_k-weighted r.m.s. body acceleration [m/s^2] of the closed loop, over `band_hz`."""
    freq = np.geomspace(band_hz[0], band_hz[1], _WEIGHTED_POINTS)
    accel = closed_loop_response(car, gain, freq)[:, 0]
    velocity_psd = 2 * road_velocity_intensity(road)  # one-sided [m^2/s^2/Hz]
    return float(np.sqrt(np.trapezoid(np.abs(wk_weighting(freq) * accel) ** 2 * velocity_psd, freq)))


def lqr_frontier(
    vehicle: Vehicle,
    road: Road,
    axle: str = "front",
    road_holding_weights: object = None,
    travel_weight: float = DEFAULT_TRAVEL_WEIGHT,
) -> LQRFrontier:
    """The LQR frontier of the `axle` corner of `vehicle` on `road` (waviness 2), one design per
    weight of `road_holding_weights` (default `DEFAULT_ROAD_HOLDING_WEIGHTS`, at most 200)."""
    car = corner_quarter_car(vehicle, axle)
    road_velocity_intensity(road)  # checks the waviness
    weights = DEFAULT_ROAD_HOLDING_WEIGHTS if road_holding_weights is None else road_holding_weights
    try:
        weights = np.atleast_1d(np.asarray(weights, dtype=float))
    except (TypeError, ValueError):
        raise ValueError(f"road_holding_weights must be an array of numbers, got {road_holding_weights!r}") from None
    if weights.ndim != 1 or not 1 <= weights.size <= 200:
        raise ValueError(f"road_holding_weights must hold 1 to 200 weights, got shape {weights.shape}")
    gains = np.vstack([lqr_gain(car, float(w), travel_weight) for w in weights])
    rms = [closed_loop_rms(car, k, road) for k in gains]
    return LQRFrontier(
        car=car,
        road=road,
        road_holding_weights=weights,
        travel_weight=float(travel_weight),
        gains=gains,
        accel_rms=np.array([r["accel_rms"] for r in rms]),
        weighted_accel_rms=np.array([weighted_accel_rms(car, k, road, RIDE_BAND_HZ) for k in gains]),
        tire_load_rms=np.array([r["tire_load_rms"] for r in rms]),
        dynamic_load_coefficient=np.array([r["dynamic_load_coefficient"] for r in rms]),
        travel_rms=np.array([r["travel_rms"] for r in rms]),
    )
