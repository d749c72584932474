r"""Road events in the time domain: bumps, potholes, kerbs, ramps, humps, a rig sweep, random
and measured roads, each a validated value object.

Distance x [m] is measured along the road from where the front axle is at t = 0 (the rear
axle is then at x = -w); the car drives at a constant speed V, so the front wheels are at
x = V t and the rear wheels at V t - w: the rear sees the front profile w / V later.
Elevations are given up-positive (a bump of height h is +h), and every profile returned is
the road displacement zr under the wheels, z **down** (a bump is negative), as in the model::

    left path  (corners 1 LF, 4 LR)      zr1(t) = zL(V t)    zr4(t) = zL(V t - w)
    right path (corners 2 RF, 3 RR)      zr2(t) = zR(V t)    zr3(t) = zR(V t - w)

Every event has `corner_profiles(vehicle, speed, time_s)`, shape (n_time, 4), the zr of
corners 1..4 [m]. A single event (bump, pothole, step, ramp, hump) lies under the left path,
the right path or both (`side`), so one side excites roll and warp. `RigSweep` is a four-post
rig: its posts move the four corners in one road mode, whatever the speed. `RandomRoad` is a
realization of an ISO 8608 road (`vm.Road`) and `MeasuredProfile` a road of the user's own;
`EventOnRoad` lays an event on either.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
import os
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from .modal import MODAL_NAMES, MODAL_UNITS, inverse_modal_transform
from .parameters import Vehicle, parameter, validate_fields
from .renames import renamed, renamed_keywords
from .road import COHERENCE_MODELS, ISO8608_WAVINESS, ROAD_CLASSES, Road
from .validation import check_number

SIDES: tuple[str, ...] = ("both", "left", "right")
"""Which wheel paths an event lies under."""

RANDOM_ROAD_SPATIAL_BAND: tuple[float, float] = (0.011, 20.0)
"""Spatial frequencies [cycles/m] a `RandomRoad` realization holds: from ISO 8608's lowest
(0.011, a 90 m wavelength) to 20 (5 cm, shorter than a tire's contact patch). A simulation
sees them up to the Nyquist frequency of its sample spacing, V / (2 fs)."""

MAX_ROAD_LENGTH_M = 20_000.0
"""The longest measured road [m]."""

MAX_RANDOM_ROAD_LENGTH_M = 10_000.0
"""The longest random road [m]: at most 3.2 million points synthesized."""

DEFAULT_RANDOM_ROAD_LENGTH_M = 500.0
"""The shortest `RandomRoad` whose length follows the run (`length` None) [m]."""

MAX_PROFILE_POINTS = 1_000_000
"""The most rows a measured profile may have."""

EVENT_HEIGHT_RANGE_M: tuple[float, float] = (1e-4, 0.5)
"""Allowed height (or depth) of a bump, pothole, kerb, ramp or hump [m]: from a tenth of a
millimetre (below it a profile is the road's texture, not an event) to half a metre (beyond
it the car would ground its body; the linear model would still answer, about no road)."""

EVENT_LENGTH_RANGE_M: tuple[float, float] = (0.05, 100.0)
"""Allowed length of a bump, pothole, ramp or hump [m]: from 5 cm (shorter than a tire's
contact patch, where the point-contact tire stops describing it) to 100 m (a hill, not an
event)."""

MAX_EVENT_START_M = 1000.0
"""The farthest an event may start ahead of the front axle [m]."""

_FINE_GRID_FACTOR = 8
"""A random road is synthesized on a grid of 2 x this many points per wavelength of its shortest
line, then interpolated linearly at the simulation's positions."""


class RoadInput(Protocol):
    """What `simulate` needs of an event: the road under the four wheels at given instants."""

    def corner_profiles(self, vehicle: Vehicle, speed: float, time_s: np.ndarray) -> np.ndarray:
        """zr of corners 1..4 [m, down +], shape (n_time, 4)."""
        ...


def _check_side(owner: object, side: object) -> None:
    if side not in SIDES:
        raise ValueError(f"{type(owner).__name__}.side = {side!r} is not a side: allowed {', '.join(SIDES)}")


class _TrackEvent:
    """An event given as two wheel-path profiles; the corners follow from the speed and wheelbase."""

    def track_profiles(self, x: np.ndarray, vehicle: Vehicle, sample_spacing: float) -> np.ndarray:
        """zr [m, down +] of the left and right paths at distances `x`, shape (n, 2)."""
        raise NotImplementedError

    def check_reach(self, vehicle: Vehicle, travel: float) -> None:
        """Raise `ValueError` if the road ends before the car has driven `travel` [m]."""

    def for_travel(self, vehicle: Vehicle, travel: float) -> _TrackEvent:
        """The event as driven for `travel` [m]: itself, unless its length follows the run."""
        return self

    def corner_profiles(self, vehicle: Vehicle, speed: float, time_s: np.ndarray) -> np.ndarray:
        """zr of corners 1..4 [m, down +], shape (n_time, 4), at `time_s` [s]."""
        time_s = np.asarray(time_s, dtype=float)
        spacing = speed * (time_s[1] - time_s[0]) if time_s.size > 1 else speed
        travel = speed * float(time_s[-1])
        event = self.for_travel(vehicle, travel)
        event.check_reach(vehicle, travel)
        front = event.track_profiles(speed * time_s, vehicle, spacing)
        rear = event.track_profiles(speed * time_s - vehicle.wheelbase, vehicle, spacing)
        return np.column_stack([front[:, 0], front[:, 1], rear[:, 1], rear[:, 0]])


class _SingleEvent(_TrackEvent):
    """A shape of elevation e(s) on 0 <= s <= `length` (or a level beyond it), `start` ahead
    of the front axle, under the paths `side` names."""

    start: float
    side: str

    def elevation(self, s: np.ndarray) -> np.ndarray:
        """Elevation [m, up +] at `s` from the event's start."""
        raise NotImplementedError

    def track_profiles(self, x: np.ndarray, vehicle: Vehicle, sample_spacing: float) -> np.ndarray:
        zr = -self.elevation(np.asarray(x, dtype=float) - self.start)
        left = zr if self.side in ("both", "left") else np.zeros_like(zr)
        right = zr if self.side in ("both", "right") else np.zeros_like(zr)
        return np.column_stack([left, right])


def _cosine(s: np.ndarray, length: float) -> np.ndarray:
    """(1 - cos(2 pi s / L)) / 2 on 0 <= s <= L, else 0: a raised cosine of unit height."""
    inside = (s >= 0) & (s <= length)
    return np.where(inside, 0.5 * (1 - np.cos(2 * np.pi * np.clip(s, 0, length) / length)), 0.0)


def _start() -> float:
    return parameter(
        "Distance ahead of the front axle at t = 0",
        "m",
        (0.0, 20.0),
        low_inclusive=True,
        high=MAX_EVENT_START_M,
        default=1.0,
    )


def _size(label: str, slider: tuple[float, float], default: float) -> float:
    """A positive height or depth [m], allowed in `EVENT_HEIGHT_RANGE_M`."""
    low, high = EVENT_HEIGHT_RANGE_M
    return parameter(label, "m", slider, low=low, high=high, low_inclusive=True, default=default)


def _length(label: str, slider: tuple[float, float], default: float) -> float:
    """An event's length [m], allowed in `EVENT_LENGTH_RANGE_M`."""
    low, high = EVENT_LENGTH_RANGE_M
    return parameter(label, "m", slider, low=low, high=high, low_inclusive=True, default=default)


def _rise(label: str) -> float:
    """A signed height [m] (up +, down -), within the largest of `EVENT_HEIGHT_RANGE_M` either way."""
    limit = EVENT_HEIGHT_RANGE_M[1]
    return parameter(label, "m", (-0.15, 0.15), low=-limit, high=limit, low_inclusive=True, default=0.05)


def _check_rise(event: object, noun: str) -> None:
    if event.height == 0:
        limit = EVENT_HEIGHT_RANGE_M[1]
        name = type(event).__name__
        raise ValueError(f"{name}.height = 0 m is no {noun}: allowed [{-limit:g}, {limit:g}] m except 0")


@renamed(height_m="height", length_m="length", start_m="start")
@dataclass(frozen=True)
class CosineBump(_SingleEvent):
    """A raised-cosine bump: elevation (h/2)(1 - cos(2 pi s / L)) on 0 <= s <= L."""

    height: float = _size("Bump height", (0.005, 0.15), default=0.05)
    length: float = _length("Bump length", (0.1, 10.0), default=0.5)
    side: str = "both"
    start: float = _start()

    def __post_init__(self) -> None:
        validate_fields(self)
        _check_side(self, self.side)

    def elevation(self, s: np.ndarray) -> np.ndarray:
        return self.height * _cosine(s, self.length)


@renamed(depth_m="depth", length_m="length", start_m="start")
@dataclass(frozen=True)
class CosinePothole(_SingleEvent):
    """A raised-cosine pothole: elevation -(d/2)(1 - cos(2 pi s / L)) on 0 <= s <= L."""

    depth: float = _size("Pothole depth", (0.005, 0.15), default=0.05)
    length: float = _length("Pothole length", (0.1, 10.0), default=0.5)
    side: str = "both"
    start: float = _start()

    def __post_init__(self) -> None:
        validate_fields(self)
        _check_side(self, self.side)

    def elevation(self, s: np.ndarray) -> np.ndarray:
        return -self.depth * _cosine(s, self.length)


@renamed(height_m="height", start_m="start")
@dataclass(frozen=True)
class Step(_SingleEvent):
    """A kerb: the road rises by `height` at s = 0 (falls, for a negative height). Sampled,
    it is a ramp one sample spacing long, the shortest the simulation can take."""

    height: float = _rise("Step height (up +, down -)")
    side: str = "both"
    start: float = _start()

    def __post_init__(self) -> None:
        validate_fields(self)
        _check_rise(self, "step")
        _check_side(self, self.side)

    def elevation(self, s: np.ndarray) -> np.ndarray:
        return np.where(s >= 0, self.height, 0.0)


@renamed(height_m="height", length_m="length", start_m="start")
@dataclass(frozen=True)
class Ramp(_SingleEvent):
    """A ramp: the road rises linearly by `height` over `length`, then stays there."""

    height: float = _rise("Ramp rise (up +, down -)")
    length: float = _length("Ramp length", (0.1, 10.0), default=1.0)
    side: str = "both"
    start: float = _start()

    def __post_init__(self) -> None:
        validate_fields(self)
        _check_rise(self, "ramp")
        _check_side(self, self.side)

    def elevation(self, s: np.ndarray) -> np.ndarray:
        return self.height * np.clip(s / self.length, 0.0, 1.0)


@renamed(height_m="height", length_m="length", start_m="start")
@dataclass(frozen=True)
class SpeedHump(_SingleEvent):
    """A round-top speed hump: a circular-arc segment `length` long and `height` high (the
    common round-top road hump is 3.7 m long and 50-100 mm high). The arc's radius is
    R = (L^2 / 4 + h^2) / (2 h)."""

    height: float = _size("Hump height", (0.025, 0.15), default=0.075)
    length: float = _length("Hump length", (1.0, 10.0), default=3.7)
    side: str = "both"
    start: float = _start()

    def __post_init__(self) -> None:
        validate_fields(self)
        if self.height >= self.length / 2:
            raise ValueError(
                f"SpeedHump.height = {self.height:g} m is too high for a circular arc {self.length:g} m "
                f"long: allowed below length / 2 = {self.length / 2:g} m"
            )
        _check_side(self, self.side)

    def elevation(self, s: np.ndarray) -> np.ndarray:
        h, half = self.height, self.length / 2
        radius = (half**2 + h**2) / (2 * h)
        offset = np.clip(s - half, -half, half)
        return np.where((s >= 0) & (s <= self.length), np.sqrt(radius**2 - offset**2) - (radius - h), 0.0)


@dataclass(frozen=True)
class RigSweep:
    """A four-post rig's exponential swept sine in one road mode: the input of mode `mode` is
    a sin(phi(t)), phi = 2 pi f0 T / ln(f1/f0) (exp(t ln(f1/f0) / T) - 1), sweeping from
    `start_hz` to `end_hz` over `sweep_s`; then the posts stop where they are (the phase is
    held, so the input keeps its last value: no step). Equal `start_hz` and `end_hz` give a
    single frequency, phi = 2 pi f0 t (the sweep's limit). The speed plays no part.
    `amplitude` is in m for heave, rad for pitch, roll and warp."""

    mode: str = "heave"
    amplitude: float = parameter("Sweep amplitude", "m or rad", (1e-4, 0.05), high=0.2, default=0.01)
    start_hz: float = parameter("Sweep start frequency", "Hz", (0.2, 30.0), high=200.0, default=0.5)
    end_hz: float = parameter("Sweep end frequency", "Hz", (0.2, 30.0), high=200.0, default=20.0)
    sweep_s: float = parameter("Sweep duration", "s", (1.0, 60.0), high=600.0, default=10.0)

    def __post_init__(self) -> None:
        validate_fields(self)
        if self.mode not in MODAL_NAMES:
            raise ValueError(f"RigSweep.mode = {self.mode!r} is not a road mode: allowed {', '.join(MODAL_NAMES)}")

    @property
    def unit(self) -> str:
        return MODAL_UNITS[self.mode]

    def modal_input(self, time_s: np.ndarray) -> np.ndarray:
        """The input of `mode` [m or rad] at `time_s` [s], shape (n_time,)."""
        rate = math.log(self.end_hz / self.start_hz) / self.sweep_s
        t = np.clip(np.asarray(time_s, dtype=float), 0.0, self.sweep_s)  # held past the sweep
        phase = 2 * np.pi * self.start_hz * (np.expm1(rate * t) / rate if rate != 0 else t)
        return self.amplitude * np.sin(phase)

    def corner_profiles(self, vehicle: Vehicle, speed: float, time_s: np.ndarray) -> np.ndarray:
        column = inverse_modal_transform(vehicle)[:, MODAL_NAMES.index(self.mode)]
        return np.outer(self.modal_input(time_s), column)


@renamed(roughness_m3="roughness", length_m="length")
@dataclass(frozen=True)
class RandomRoad(_TrackEvent):
    """A reproducible realization of an ISO 8608 random road, `length` long, from `seed`.

    Spectral synthesis with random phases (amplitudes from the spectrum, the usual method for
    road profiles): on the lines n_k = k / L within `RANDOM_ROAD_SPATIAL_BAND`, the left path is
    sum_k A_k cos(2 pi n_k s + phi_k), A_k = sqrt(2 Gd(n_k) / L), and the right path
    sum_k A_k (rho_k cos(2 pi n_k s + phi_k) + sqrt(1 - rho_k^2) cos(2 pi n_k s + psi_k)),
    with rho the left/right coherence of `vm.Road` (`coherence`) at the vehicle's mean track
    tf + tr; phi, psi uniform from `seed`. So its spectrum is Gd and its left/right coherence
    rho, and the same seed gives the same road. The realization is periodic over L; the car
    starts with its rear axle at the road's start and must not drive past its end. A simulation
    sees the lines below the Nyquist frequency of its sample spacing.

    `length` None (the default) follows the run: `DEFAULT_RANDOM_ROAD_LENGTH_M`, or as long
    as the run needs (the distance driven plus the wheelbase, to the metre above) if it needs
    more. The realization depends on L, so give `length` to drive the same road in runs of
    different lengths beyond that default.
    """

    roughness: float = parameter(
        "Road roughness Gd(n0)", "m^3", (16e-6, 16384e-6), default=ROAD_CLASSES["C"], description="ISO 8608"
    )
    length: float | None = parameter("Road length", "m", (10.0, 5000.0), high=MAX_RANDOM_ROAD_LENGTH_M, default=None)
    seed: int = 0
    waviness: float = parameter("Road waviness w", "-", (1.5, 3.0), low=1.0, high=4.0, default=ISO8608_WAVINESS)
    coherence: str = "isotropic"

    def __post_init__(self) -> None:
        validate_fields(self, optional=("length",))
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer)) or self.seed < 0:
            raise ValueError(f"RandomRoad.seed = {self.seed!r} must be an integer >= 0")
        if self.coherence not in COHERENCE_MODELS:
            raise ValueError(
                f"RandomRoad.coherence = {self.coherence!r} is not a coherence model: "
                f"allowed {', '.join(COHERENCE_MODELS)}"
            )

    @classmethod
    def iso8608(cls, road_class: str, length: float | None = None, seed: int = 0, **kwargs: object) -> RandomRoad:
        """A realization of the road of ISO 8608 class `road_class` ('A'..'H', its geometric mean)."""
        roughness = Road.iso8608(road_class, speed=10.0).roughness  # validates the class
        kwargs = renamed_keywords(cls, kwargs)
        length = kwargs.pop("length", length)  # type: ignore[assignment]
        return cls(roughness=roughness, length=length, seed=seed, **kwargs)  # type: ignore[arg-type]

    def road(self, speed: float) -> Road:
        """The `vm.Road` this is a realization of, driven at `speed` (for `ride_metrics`)."""
        return Road(self.roughness, speed, self.waviness, self.coherence)

    def lines(self, max_spatial_freq: float = RANDOM_ROAD_SPATIAL_BAND[1]) -> np.ndarray:
        """The line numbers k (n_k = k / length) of the realization up to `max_spatial_freq`
        (of a road `DEFAULT_RANDOM_ROAD_LENGTH_M` long if `length` is None)."""
        length = DEFAULT_RANDOM_ROAD_LENGTH_M if self.length is None else self.length
        low, high = RANDOM_ROAD_SPATIAL_BAND
        first = max(math.ceil(low * length), 1)
        last = math.floor(min(high, max_spatial_freq) * length * (1 - 1e-12))
        return np.arange(first, last + 1)

    def for_travel(self, vehicle: Vehicle, travel: float) -> RandomRoad:
        """This road with its length fixed for a run of `travel` [m] (itself if it has one).
        A run within `DEFAULT_RANDOM_ROAD_LENGTH_M` drives the same road whatever its length."""
        if self.length is not None:
            return self
        length = max(DEFAULT_RANDOM_ROAD_LENGTH_M, math.ceil(travel + vehicle.wheelbase))
        return dataclasses.replace(self, length=float(length))

    def check_reach(self, vehicle: Vehicle, travel: float) -> None:
        needed = travel + vehicle.wheelbase
        if self.length is not None and needed > self.length:
            raise ValueError(
                f"RandomRoad.length = {self.length:g} m is too short: the car covers {needed:g} m "
                "(distance driven plus the wheelbase); allowed length >= that"
            )

    def track_profiles(self, x: np.ndarray, vehicle: Vehicle, sample_spacing: float) -> np.ndarray:
        if self.length is None:
            raise ValueError("RandomRoad.length is None: fix the length first, for_travel(vehicle, travel)")
        all_lines = self.lines()
        rng = np.random.default_rng(self.seed)
        phases = 2 * np.pi * rng.random((2, all_lines.size))  # drawn for every line: one road per seed
        keep = all_lines < self.length / (2 * sample_spacing)
        k, phi, psi = all_lines[keep], phases[0, keep], phases[1, keep]
        s = np.asarray(x, dtype=float) + vehicle.wheelbase  # the rear axle starts at the road's start
        if k.size == 0:  # a sample spacing too coarse for any line
            return np.zeros((s.size, 2))
        n = k / self.length
        amplitude = np.sqrt(2 * self.road(1.0).spatial_psd(n) / self.length)
        rho = self.road(1.0).track_coherence(n, vehicle.half_track_front + vehicle.half_track_rear)
        # 2 x _FINE_GRID_FACTOR points per wavelength of the shortest line kept, and no more
        n_grid = 2 * _FINE_GRID_FACTOR * int(k[-1]) + 2
        spectra = np.zeros((2, n_grid // 2 + 1), dtype=complex)
        spectra[0, k] = amplitude * np.exp(1j * phi)
        spectra[1, k] = amplitude * (rho * np.exp(1j * phi) + np.sqrt(1 - rho**2) * np.exp(1j * psi))
        tracks = np.fft.irfft(spectra * (n_grid / 2), n_grid, axis=1)  # sum_k A_k cos(2 pi k j / N + phase)
        grid = np.arange(n_grid + 1) * (self.length / n_grid)
        periodic = np.concatenate([tracks, tracks[:, :1]], axis=1)
        elevation = np.column_stack([np.interp(s, grid, periodic[0]), np.interp(s, grid, periodic[1])])
        return -elevation


@renamed(
    distance_m="distance", elevation_left_m="elevation_left", elevation_right_m="elevation_right", length_m="length"
)
@dataclass(frozen=True, eq=False)
class MeasuredProfile(_TrackEvent):
    """A measured road: distance [m] and elevation [m, up +] of the left and right paths.

    distance : ndarray, shape (n,), strictly increasing, finite, at most `MAX_ROAD_LENGTH_M`
    long and `MAX_PROFILE_POINTS` points. elevation_left, elevation_right : shape (n,).
    For one track give the same elevation to both (`from_csv` does). The profile's first point
    is under the rear axle at t = 0; it is resampled at the simulation's positions by linear
    interpolation (content shorter than two sample spacings is not resolved there).
    """

    distance: np.ndarray
    elevation_left: np.ndarray
    elevation_right: np.ndarray

    def __post_init__(self) -> None:
        arrays = {}
        for name in ("distance", "elevation_left", "elevation_right"):
            try:
                value = np.array(getattr(self, name), dtype=float)
            except (TypeError, ValueError):
                raise ValueError(f"MeasuredProfile.{name} must be an array of numbers [m]") from None
            if value.ndim != 1 or not 2 <= value.size <= MAX_PROFILE_POINTS:
                raise ValueError(
                    f"MeasuredProfile.{name} must be 1-D with 2 to {MAX_PROFILE_POINTS} points, got shape {value.shape}"
                )
            bad = np.flatnonzero(~np.isfinite(value))
            if bad.size:
                raise ValueError(f"MeasuredProfile.{name}[{bad[0]}] = {float(value[bad[0]])!r} is not finite")
            value.setflags(write=False)
            arrays[name] = value
        if not arrays["distance"].size == arrays["elevation_left"].size == arrays["elevation_right"].size:
            raise ValueError("MeasuredProfile: distance and the elevations must have the same length")
        steps = np.diff(arrays["distance"])
        if np.any(steps <= 0):
            i = int(np.flatnonzero(steps <= 0)[0])
            raise ValueError(
                f"MeasuredProfile.distance must increase strictly: row {i + 1} ({arrays['distance'][i + 1]:g} m) "
                f"follows {arrays['distance'][i]:g} m"
            )
        span = float(arrays["distance"][-1] - arrays["distance"][0])
        check_number("MeasuredProfile length (last minus first distance) [m]", span, 0.0, MAX_ROAD_LENGTH_M)
        for name, value in arrays.items():
            object.__setattr__(self, name, value)

    @classmethod
    def from_csv(cls, source: str | os.PathLike | io.TextIOBase) -> MeasuredProfile:
        """Read a CSV with a header: `distance_m` and either `elevation_m` (one track, for both
        paths) or `elevation_left_m` and `elevation_right_m`."""
        if isinstance(source, (str, os.PathLike)):
            with open(source, newline="") as handle:
                rows = list(csv.reader(handle))
        else:
            rows = list(csv.reader(source))
        if not rows:
            raise ValueError("the measured profile CSV is empty: expected a header and rows")
        header = [name.strip() for name in rows[0]]
        if len(rows) - 1 > MAX_PROFILE_POINTS:
            raise ValueError(f"the measured profile has {len(rows) - 1} rows: allowed at most {MAX_PROFILE_POINTS}")
        columns = {}
        for name in ("distance_m", "elevation_m", "elevation_left_m", "elevation_right_m"):
            if name in header:
                j = header.index(name)
                try:
                    columns[name] = [float(row[j]) for row in rows[1:]]
                except (ValueError, IndexError):
                    raise ValueError(f"the measured profile's column {name} holds a non-number") from None
        if "distance_m" not in columns:
            raise ValueError(f"the measured profile CSV needs a distance_m column; got {', '.join(header)}")
        if "elevation_left_m" in columns and "elevation_right_m" in columns:
            left, right = columns["elevation_left_m"], columns["elevation_right_m"]
        elif "elevation_m" in columns:
            left = right = columns["elevation_m"]
        else:
            raise ValueError(
                "the measured profile CSV needs elevation_m (one track) or elevation_left_m and elevation_right_m"
            )
        return cls(np.array(columns["distance_m"]), np.array(left), np.array(right))

    @property
    def length(self) -> float:
        return float(self.distance[-1] - self.distance[0])

    def __repr__(self) -> str:
        one = np.array_equal(self.elevation_left, self.elevation_right)
        span = max(np.ptp(self.elevation_left), np.ptp(self.elevation_right))
        return (
            f"<MeasuredProfile {self.distance.size} points over {self.length:g} m, "
            f"{'one track' if one else 'left and right tracks'}, elevation span {span * 1e3:.1f} mm>"
        )

    def check_reach(self, vehicle: Vehicle, travel: float) -> None:
        needed = travel + vehicle.wheelbase
        if needed > self.length:
            raise ValueError(
                f"the measured profile is {self.length:g} m long, too short: the car covers {needed:g} m "
                "(distance driven plus the wheelbase)"
            )

    def track_profiles(self, x: np.ndarray, vehicle: Vehicle, sample_spacing: float) -> np.ndarray:
        d = np.asarray(x, dtype=float) + vehicle.wheelbase + self.distance[0]
        left = np.interp(d, self.distance, self.elevation_left)
        right = np.interp(d, self.distance, self.elevation_right)
        return -np.column_stack([left, right])


SingleEvent = CosineBump | CosinePothole | Step | Ramp | SpeedHump


@dataclass(frozen=True, eq=False)
class EventOnRoad(_TrackEvent):
    """An event (bump, pothole, step, ramp, hump) laid on a random or measured road: their
    elevations add."""

    road: RandomRoad | MeasuredProfile
    event: SingleEvent

    def __post_init__(self) -> None:
        if not isinstance(self.road, (RandomRoad, MeasuredProfile)):
            raise ValueError(f"EventOnRoad.road must be a RandomRoad or MeasuredProfile: {type(self.road).__name__}")
        if not isinstance(self.event, (CosineBump, CosinePothole, Step, Ramp, SpeedHump)):
            raise ValueError(
                f"EventOnRoad.event must be a bump, pothole, step, ramp or hump, got {type(self.event).__name__}"
            )

    def for_travel(self, vehicle: Vehicle, travel: float) -> EventOnRoad:
        road = self.road.for_travel(vehicle, travel)
        return self if road is self.road else dataclasses.replace(self, road=road)

    def check_reach(self, vehicle: Vehicle, travel: float) -> None:
        self.road.check_reach(vehicle, travel)

    def track_profiles(self, x: np.ndarray, vehicle: Vehicle, sample_spacing: float) -> np.ndarray:
        return self.road.track_profiles(x, vehicle, sample_spacing) + self.event.track_profiles(
            x, vehicle, sample_spacing
        )


EVENT_TYPES: tuple[type, ...] = (
    CosineBump,
    CosinePothole,
    Step,
    Ramp,
    SpeedHump,
    RigSweep,
    RandomRoad,
    MeasuredProfile,
    EventOnRoad,
)
"""Every kind of event `simulate` takes."""
