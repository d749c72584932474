r"""The car on a road event in time: `simulate`.

Linear designs (no `control`) are integrated exactly for a road input that is linear between
samples (first-order hold): with h the sample spacing and

    expm([[A h, B h, 0], [0, 0, I], [0, 0, 0]]) = [[Phi, G0, G1], [0, I, I], [0, 0, I]],
    x[k+1] = Phi x[k] + G0 u[k] + G1 (u[k+1] - u[k])

the state at every sample is the exact solution of x' = A x + B u (no integration error, at
any sample rate). With `control` the corner forces are nonlinear in the state: the design's
passive part (springs, relative dampers, tires) stays linear and the controlled force f
enters as an input, x' = A_p x + B_p u + B_f f(x); this is integrated by the classical
fourth-order Runge-Kutta method on substeps of the sample spacing short enough that
|lambda| h_sub <= 0.15 for the fastest mode of the stiffest linear system the control can
make. A clip, a saturation or a bump stop's contact puts a kink in the force, and on a step
that straddles one the method loses its order (the error is then set by the kink, not by the
step), so every step is cut at the switches it crosses, located (`switched_rk4`). Checked in
the tests: the clipped skyhook at 500 Hz agrees to 1e-4 of the peak with an independent
integration (the equations assembled by hand, scipy's DOP853 at a tolerance of 1e-11), and the
clipped laws, saturation and a stiff bump stop agree with a halved substep to 1e-4 of the peak
(1e-6 to 3e-5 measured on a bump, a hump and a random road). The on/off law switches its force
discontinuously; it takes substeps half as long and agrees with a halved substep to 1e-2 of the
peak in displacements and loads, and to 3e-2 in the accelerations, which jump with the force at
every switch (a sample next to a switch differs by the jump).

The car starts at rest in static equilibrium on the road under its wheels at t = 0.
The ISO 2631-1 W_k weighted driver acceleration is the analogue W_k filter (its rational form,
`vm.wk_transfer_function`) discretised the same exact way and run over the driver's
acceleration (linear between samples: within 0.5 % of |W_k| up to fs / 25), from rest.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
import scipy.linalg
import scipy.signal

from .comfort import wk_transfer_function
from .control import BumpStop, SemiActive, split_control
from .corners import corner_array
from .display import html_summary, name_list, quantity, summary
from .full_car import OUTPUT_LABELS, OUTPUT_NAMES, OUTPUT_UNITS, full_car_system
from .modal import (
    CORNER_NAMES,
    body_corner_jacobian,
    corner_to_modal_matrix,
    modal_to_corner_matrix,
    modal_transform,
)
from .parameters import Vehicle, static_tire_loads
from .renames import renamed, renamed_module_attributes
from .road import speed_in_mps
from .road_events import EVENT_TYPES, RoadInput
from .stability import UnstableDesignError, stability_of
from .suspension import Suspension
from .switched_rk4 import integrate_switched
from .validation import check_number

MAX_SAMPLES = 200_000
"""The most samples one simulation may have (duration x sample rate + 1): about 0.1 s of work
for a linear design and 10 s for a controlled one, so no request can tie up a server."""

MAX_DURATION_S = 120.0
SAMPLE_RATE_RANGE_HZ: tuple[float, float] = (50.0, 5000.0)
SIMULATION_SPEED_RANGE: tuple[float, float] = (0.5, 70.0)
"""The speeds [m/s] `simulate` takes."""

_RK4_STEP = 0.15
"""|lambda| h_sub of the fastest mode on a Runge-Kutta substep."""

_RK4_STEP_SWITCHING = 0.075
"""The same for the on/off law, whose force jumps: there the method is only first order."""

_CORNERS = range(1, 5)
TIME_CHANNEL_UNITS: dict[str, str] = {
    **OUTPUT_UNITS,
    "driver_accel_weighted": "m/s^2",
    **{f"susp_compression_{i}": "m" for i in _CORNERS},
    **{f"susp_rate_{i}": "m/s" for i in _CORNERS},
    **{f"actuator_demand_{i}": "N" for i in _CORNERS},
    **{f"actuator_power_{i}": "W" for i in _CORNERS},
    **{f"bump_stop_force_{i}": "N" for i in _CORNERS},
    **{f"road_{i}": "m" for i in _CORNERS},
}
"""Every channel of a `TimeResponse`, with its unit."""

TIME_CHANNELS: tuple[str, ...] = tuple(TIME_CHANNEL_UNITS)

_CORNER_LABELS = {
    "susp_compression": "Suspension compression",
    "susp_rate": "Suspension compression rate",
    "actuator_demand": "Actuator force asked for",
    "actuator_power": "Actuator power (supplied +)",
    "bump_stop_force": "Bump stop force",
    "road": "Road under wheel (down +)",
}

TIME_CHANNEL_LABELS: dict[str, str] = {
    **OUTPUT_LABELS,
    "driver_accel_weighted": "Driver vertical acceleration, ISO 2631-1 W_k weighted",
    **{
        f"{stem}_{i}": f"{label} {i} ({corner})"
        for stem, label in _CORNER_LABELS.items()
        for i, corner in enumerate(CORNER_NAMES, start=1)
    },
}


@renamed(speed_mps="speed", rattle_space_m="rattle_space")
@dataclass(frozen=True, eq=False)
class TimeResponse:
    """Every channel of the car against time on one event, indexed by channel name.

    time_s : ndarray, shape (n_time,)
    values : ndarray, shape (n_time, n_channel), channels in the order of `channels`
        (`TIME_CHANNELS`: those of `frequency_response` plus the W_k weighted driver
        acceleration, corner compressions and rates, the actuator force asked for, actuator
        power -fa zs' [W, supplied +], bump stop forces and the road under each wheel, z down).
    `resp["body_pitch"]` is one channel, shape (n_time,).

    The linear model keeps every tire on the road: `contact_loss_s[i]` is the first instant
    tire i's total load (static plus dynamic) is below zero, or None; past `physical_until_s`
    the results are not physical.
    """

    time_s: np.ndarray
    values: np.ndarray
    channels: tuple[str, ...]
    units: dict[str, str]
    speed: float
    """[m/s]"""
    event: object
    control: object
    static_tire_load: np.ndarray
    """Static load of tires 1..4 [N], shape (4,)."""
    contact_loss_s: tuple[float | None, ...]
    bump_stop_engagements: tuple[int, ...]
    """How many times each corner's travel went past its rattle space (0 without a BumpStop)."""
    rattle_space: np.ndarray | None
    """The BumpStop's rattle space at corners 1..4 [m], shape (4,), if one was given."""
    substeps: int | None
    """Runge-Kutta substeps per sample with a control; None: the exact first-order hold."""

    def _index(self, channel: str) -> int:
        if channel not in self.channels:
            raise KeyError(f"unknown channel {channel!r}: allowed {', '.join(self.channels)}")
        return self.channels.index(channel)

    def __getitem__(self, channel: str) -> np.ndarray:
        return self.values[:, self._index(channel)]

    @property
    def sample_rate_hz(self) -> float:
        return float((self.time_s.size - 1) / (self.time_s[-1] - self.time_s[0]))

    @property
    def physical_until_s(self) -> float | None:
        """The first instant a tire would need a negative load, or None if none does."""
        lost = [t for t in self.contact_loss_s if t is not None]
        return min(lost) if lost else None

    def total_tire_load(self, corner: int) -> np.ndarray:
        """Static plus dynamic load on tire `corner` (1..4) [N], shape (n_time,)."""
        return self.static_tire_load[corner - 1] + self[f"tire_load_{corner}"]

    def to_frame(self) -> pd.DataFrame:
        """One row per sample: `time_s`, then every channel; units in `frame.attrs["units"]`."""
        frame = pd.DataFrame({"time_s": self.time_s, **{c: self.values[:, i] for i, c in enumerate(self.channels)}})
        frame.attrs["units"] = {"time_s": "s", **self.units}
        return frame

    def _summary(self) -> tuple[str, str, list[tuple[str, str]]]:
        peak = float(np.max(np.abs(self["driver_accel"])))
        until = self.physical_until_s
        contact = (
            "all tires keep contact" if until is None else f"a tire lifts off at {until:.3f} s (not physical after)"
        )
        control = "linear design" if self.control is None else type(self.control).__name__
        return (
            "TimeResponse",
            f"{type(self.event).__name__} at {self.speed:g} m/s, {control}",
            [
                ("samples", f"{self.time_s.size} over {self.time_s[-1]:g} s at {self.sample_rate_hz:g} Hz"),
                ("channels", f"{name_list(self.channels)}; resp[channel] is one"),
                ("driver accel", f"peak {quantity(peak, 'm/s^2', 3)}"),
                ("contact", contact),
            ],
        )

    def __repr__(self) -> str:
        return summary(*self._summary())

    def _repr_html_(self) -> str:
        """The summary and each channel's peak |x| and r.m.s. with its unit."""
        title, headline, lines = self._summary()
        table = pd.DataFrame(
            {
                "channel": self.channels,
                "peak |x|": np.max(np.abs(self.values), axis=0),
                "r.m.s.": np.sqrt(np.mean(self.values**2, axis=0)),
                "unit": [self.units[c] for c in self.channels],
            }
        )
        return html_summary(title, headline, [line for line in lines if line[0] != "channels"], table)


def _foh_matrices(a: np.ndarray, b: np.ndarray, step_s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Phi, G0, G1 of the exact first-order-hold discretisation (module docstring)."""
    n, m = b.shape
    block = np.zeros((n + 2 * m, n + 2 * m))
    block[:n, :n] = a * step_s
    block[:n, n : n + m] = b * step_s
    block[n : n + m, n + m :] = np.eye(m)
    exponential = scipy.linalg.expm(block)
    return exponential[:n, :n], exponential[:n, n : n + m], exponential[:n, n + m :]


def foh_simulate(a: np.ndarray, b: np.ndarray, u: np.ndarray, step_s: float, x0: np.ndarray) -> np.ndarray:
    """States of x' = A x + B u at every sample, shape (n_time, n_state), for inputs `u`
    (n_time, n_in) linear between samples spaced `step_s` [s], from `x0`: exact."""
    return _foh_run(*_foh_matrices(a, b, step_s), u, x0)


def _foh_run(phi: np.ndarray, g0: np.ndarray, g1: np.ndarray, u: np.ndarray, x0: np.ndarray) -> np.ndarray:
    drive = u[:-1] @ g0.T + np.diff(u, axis=0) @ g1.T
    states = np.empty((u.shape[0], phi.shape[0]))
    states[0] = x = x0
    phi_t = phi.T
    for k in range(u.shape[0] - 1):
        x = x @ phi_t + drive[k]
        states[k + 1] = x
    return states


def wk_filter(accel: np.ndarray, sample_rate_hz: float) -> np.ndarray:
    """The ISO 2631-1 W_k weighted acceleration of `accel` (n_time,) sampled at `sample_rate_hz`,
    from rest (the car stood still before t = 0), shape (n_time,)."""
    (phi, g0, g1), c, d = _wk_discrete(float(sample_rate_hz))
    states = _foh_run(phi, g0, g1, accel[:, None], np.zeros(phi.shape[0]))
    return states @ c + d * accel


@functools.lru_cache(maxsize=8)
def _wk_discrete(sample_rate_hz: float) -> tuple[tuple[np.ndarray, ...], np.ndarray, float]:
    a, b, c, d = scipy.signal.tf2ss(*wk_transfer_function())
    return _foh_matrices(a, b, 1.0 / sample_rate_hz), c[0], float(d[0, 0])


def _check_event(event: object) -> None:
    if not callable(getattr(event, "corner_profiles", None)):
        allowed = ", ".join(t.__name__ for t in EVENT_TYPES)
        raise ValueError(
            f"event must be one of {allowed}, or follow the RoadInput protocol (a method "
            f"corner_profiles(vehicle, speed, time_s)); got {type(event).__name__}"
        )


def _road_under_wheels(event: RoadInput, vehicle: Vehicle, speed: float, time_s: np.ndarray) -> np.ndarray:
    """`event.corner_profiles`, checked: shape (n_time, 4), finite [m]."""
    zr = np.asarray(event.corner_profiles(vehicle, speed, time_s), dtype=float)
    name = f"{type(event).__name__}.corner_profiles"
    if zr.shape != (time_s.size, 4):
        raise ValueError(f"{name} returned shape {zr.shape}: allowed ({time_s.size}, 4), zr of corners 1..4 [m]")
    if not np.all(np.isfinite(zr)):
        raise ValueError(f"{name} returned a value that is not finite: every zr must be a finite number [m]")
    return zr


def sample_times(duration_s: float, sample_rate_hz: float) -> np.ndarray:
    """0, 1/fs, ..., duration [s]; `ValueError` past `MAX_SAMPLES`."""
    duration = check_number("duration_s [s]", duration_s, 0.0, MAX_DURATION_S)
    rate = check_number("sample_rate_hz [Hz]", sample_rate_hz, *SAMPLE_RATE_RANGE_HZ, low_inclusive=True)
    n_samples = math.floor(duration * rate + 1e-9) + 1
    if n_samples > MAX_SAMPLES:
        raise ValueError(
            f"duration_s x sample_rate_hz = {duration:g} s x {rate:g} Hz asks for {n_samples} samples: "
            f"allowed at most {MAX_SAMPLES} per simulation"
        )
    if n_samples < 3:
        raise ValueError(f"duration_s = {duration:g} s gives {n_samples} samples at {rate:g} Hz: allowed >= 3")
    return np.arange(n_samples) / rate


class _ControlledCar:
    """The passive part of the design as a state space plus the controlled corner force."""

    def __init__(self, vehicle: Vehicle, suspension: Suspension, law: object, stop: BumpStop | None) -> None:
        passive = Suspension(suspension.stiffness, suspension.damping)
        system = full_car_system(vehicle, passive)
        self.space = system.state_space()
        n = system.mass.shape[0]
        jacobian = body_corner_jacobian(vehicle)
        self.compression = np.hstack([jacobian, -np.eye(4)])  # zs = S q
        self.body = np.hstack([jacobian, np.zeros((4, 4))])  # zb = Sb q
        self.wheels = np.hstack([np.zeros((4, 3)), np.eye(4)])  # zu = U q
        generalized = -np.linalg.solve(system.mass, self.compression.T)  # q'' per unit corner force
        self.force_input = np.vstack([np.zeros((n, 4)), generalized])  # B_f
        self.force_output = system.output_acceleration @ generalized  # D_f: accelerations feel f
        self.absolute = modal_to_corner_matrix(vehicle, suspension.absolute_damping)  # Bc
        self.law, self.stop, self.n = law, stop, n
        if isinstance(law, SemiActive) and law.law == "groundhook":
            demand_map = -law.groundhook[:, None] * np.hstack([np.zeros((4, n)), self.wheels])
        else:
            demand_map = np.hstack([np.zeros((4, n)), self.absolute @ self.body])
        # One product of the state gives what the control reads: demand, zs' and zs.
        self.reads = np.vstack([demand_map, np.hstack([np.zeros((4, n)), self.compression]),
                                np.hstack([self.compression, np.zeros((4, n))])])  # fmt: skip

    def forces(self, state: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(demand, actuator force, bump stop force), each (..., 4), at states (..., 14)."""
        read = state @ self.reads.T
        demand, rate, compression = read[..., :4], read[..., 4:8], read[..., 8:]
        actuator = demand if self.law is None else self.law.force(demand, rate)
        stop = np.zeros_like(demand) if self.stop is None else self.stop.force(compression)
        return demand, actuator, stop

    def fastest_rate(self, vehicle: Vehicle, suspension: Suspension) -> float:
        """|lambda| of the fastest mode of the stiffest linear car the control can make [1/s]."""
        extra_damping = np.zeros((4, 4))
        if isinstance(self.law, SemiActive):
            extra_damping = np.diag(self.law.max_damping + self.law.groundhook)
        extra_stiffness = np.zeros((4, 4)) if self.stop is None else self.stop.stiffness * np.eye(4)
        stiff = Suspension(
            suspension.stiffness + corner_to_modal_matrix(vehicle, extra_stiffness),
            suspension.damping + corner_to_modal_matrix(vehicle, extra_damping),
            np.zeros((4, 4)) if isinstance(self.law, SemiActive) else suspension.absolute_damping,
        )
        return float(np.max(np.abs(full_car_system(vehicle, stiff).eigen()[0])))

    def force(self, read: np.ndarray) -> np.ndarray:
        """The controlled corner force [N], (4,), from what the control reads (`reads` @ state)."""
        force = read[:4] if self.law is None else self.law.force(read[:4], read[4:8])
        return force if self.stop is None else force + self.stop.force(read[8:])

    def switching(self) -> tuple[np.ndarray, np.ndarray]:
        """(G, g0): the values G x + g0 whose signs select the smooth piece of `force` (the laws'
        `switching`, affine in what they read, taken as a matrix on the state)."""

        def values(read: np.ndarray) -> np.ndarray:
            parts = [] if self.law is None else [self.law.switching(read[:4], read[4:8])]
            return np.concatenate(parts + ([] if self.stop is None else [self.stop.switching(read[8:])]))

        offset = values(np.zeros(self.reads.shape[0]))
        on_reads = np.column_stack([values(unit) - offset for unit in np.eye(self.reads.shape[0])])
        return on_reads @ self.reads, offset

    def simulate(self, u: np.ndarray, step_s: float, x0: np.ndarray, substeps: int) -> np.ndarray:
        """States at every sample by RK4 on `substeps` per sample, inputs linear between samples,
        with the switching instants of the control located (`switched_rk4`)."""
        drive = u @ self.space.B.T  # B u, linear between samples like u
        force = self.force if self.stop is not None or self.law is None else self._law_force
        return integrate_switched(self.space.A, drive, self.force_input, self.reads, force, self.switching(),
                                  step_s, x0, substeps)  # fmt: skip

    def _law_force(self, read: np.ndarray) -> np.ndarray:
        return self.law.force(read[:4], read[4:8])


def simulate(
    vehicle: Vehicle,
    suspension: Suspension,
    event: RoadInput,
    speed: float | None = None,
    *,
    speed_kmh: float | None = None,
    duration_s: float = 3.0,
    sample_rate_hz: float = 500.0,
    control: object = None,
    substeps: int | None = None,
) -> TimeResponse:
    """The car driven over `event` at `speed` [m/s] or `speed_kmh` [km/h] (give one of the two,
    as to `vm.Road.iso8608`) for `duration_s` [s], sampled at `sample_rate_hz` [Hz].

    Parameters
    ----------
    event : one of `vm.road_events.EVENT_TYPES`, or any `RoadInput`
        A bump, pothole, step, ramp, speed hump, rig sweep, random or measured road, or an
        object of the user's with `corner_profiles(vehicle, speed, time_s)` -> zr of
        corners 1..4 [m, down +], shape (n_time, 4).
    control : SemiActive, ActuatorLimit, BumpStop or a tuple of them, optional
        None simulates the linear design exactly; see `vm.control`.
    substeps : int, optional
        Runge-Kutta substeps per sample with `control` (by default from the fastest mode; a
        linear design needs none).

    Raises `ValueError` for bad input (at most `MAX_SAMPLES` samples) and
    `UnstableDesignError` for a design with a growing mode.
    """
    _check_event(event)
    speed = speed_in_mps(speed, speed_kmh, SIMULATION_SPEED_RANGE, low_inclusive=True)
    time_s = sample_times(duration_s, sample_rate_hz)
    if substeps is not None and (isinstance(substeps, bool) or not isinstance(substeps, int) or
                                 not 1 <= substeps <= 1000):  # fmt: skip
        raise ValueError(f"substeps = {substeps!r} must be an integer in [1, 1000]")
    law, stop = split_control(control)
    full = full_car_system(vehicle, suspension)
    verdict = stability_of(full.eigen()[0])
    if not (verdict.stable or verdict.marginal):
        raise UnstableDesignError(f"the design is {verdict.message}; its time response grows without bound")
    zr = _road_under_wheels(event, vehicle, speed, time_s)
    u = zr @ modal_transform(vehicle).T  # modal road inputs QR = TF zr
    car = _ControlledCar(vehicle, suspension, law, stop)
    n = car.n
    q0 = np.linalg.solve(full.stiffness, full.input_matrix @ u[0])  # static equilibrium, at rest
    x0 = np.concatenate([q0, np.zeros(n)])
    step = 1.0 / sample_rate_hz
    if law is None and stop is None:
        space = full.state_space()
        states = foh_simulate(space.A, space.B, u, step, x0)
        outputs = states @ space.C.T + u @ space.D.T
        demand = actuator = car.forces(states)[0]
        stop_force = np.zeros_like(actuator)
        substeps = None
    else:
        if substeps is None:
            switching = isinstance(law, SemiActive) and law.law == "on_off_skyhook"
            reach = _RK4_STEP_SWITCHING if switching else _RK4_STEP
            substeps = max(1, math.ceil(car.fastest_rate(vehicle, suspension) * step / reach))
        states = car.simulate(u, step, x0, substeps)
        demand, actuator, stop_force = car.forces(states)
        space = car.space
        outputs = states @ space.C.T + u @ space.D.T + (actuator + stop_force) @ car.force_output.T
        outputs[:, [OUTPUT_NAMES.index(f"actuator_force_{i}") for i in _CORNERS]] = actuator

    compression = states[:, :n] @ car.compression.T
    rate = states[:, n:] @ car.compression.T
    columns = [
        outputs,
        wk_filter(outputs[:, OUTPUT_NAMES.index("driver_accel")], sample_rate_hz)[:, None],
        compression,
        rate,
        demand,
        -actuator * rate,
        stop_force,
        zr,
    ]
    values = np.hstack(columns)
    static = static_tire_loads(vehicle)
    loads = outputs[:, [OUTPUT_NAMES.index(f"tire_load_{i}") for i in _CORNERS]] + np.array(static)
    contact = tuple(float(time_s[np.argmax(col < 0)]) if np.any(col < 0) else None for col in loads.T)
    engagements = (0, 0, 0, 0)
    if stop is not None:
        engaged = np.abs(compression) > stop.rattle_space
        engagements = tuple(int(np.count_nonzero(np.diff(col.astype(int)) == 1) + col[0]) for col in engaged.T)
    return TimeResponse(
        time_s=time_s,
        values=values,
        channels=TIME_CHANNELS,
        units=TIME_CHANNEL_UNITS,
        speed=speed,
        event=event,
        control=control,
        static_tire_load=static.per_corner,
        contact_loss_s=contact,
        bump_stop_engagements=engagements,
        rattle_space=None if stop is None else corner_array(stop.rattle_space),
        substeps=substeps,
    )


__getattr__ = renamed_module_attributes(__name__, {"SPEED_RANGE_MPS": "SIMULATION_SPEED_RANGE"}, globals())
