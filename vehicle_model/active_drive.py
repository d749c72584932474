r"""The optimal active car driven over a road in the time domain: `optimal_active_drive`.

The closed loop (`OptimalActive.state_space`) is integrated exactly for a road and feedforward
forces linear between samples (the first-order hold of `simulate`, `time_response.foh_simulate`),
and driven by the corner roads of any `RoadInput` (an event, a `RandomRoad` realization, a
measured profile) at the controller's speed. With preview its feedforward forces come first
(`preview_force`), from the road ahead of each axle:

    u_ff(t) = sum_j int_0^D_j K_j(tau) zr_j'(t + tau) dtau,   K_j(tau) = -R^-1 B^T exp(Acl^T tau) P E_j

with zr_j' the road velocity of the left and right paths under axle j and D_j how far ahead it
is known (`h2_control`). In the eigenvectors of Acl the kernel is a sum of exponentials, and
with the road linear between samples each sample interval's integral is exact:
int_{k h}^{(k+1) h} exp(lam tau) dtau = exp(lam k h) (exp(lam h) - 1) / lam, the sum over the
window one backward recursion per mode (`scipy.signal.lfilter`). The time-domain drive is thus
an independent route to the preview controller's metrics (tested against them).
"""

from __future__ import annotations

import math

import numpy as np
import scipy.signal

from .active_closed_loop import PREVIEW_FORCE_NAMES
from .active_plant import PATH_CORNERS
from .full_car import OUTPUT_NAMES
from .modal import body_corner_jacobian, modal_transform
from .optimal_active import OptimalActive
from .parameters import static_tire_loads
from .road_events import RoadInput
from .time_response import (
    MAX_DURATION_S,
    MAX_SAMPLES,
    SAMPLE_RATE_RANGE_HZ,
    TIME_CHANNEL_UNITS,
    TIME_CHANNELS,
    TimeResponse,
    foh_simulate,
    wk_filter,
)
from .validation import check_number


def preview_force(controller: OptimalActive, corner_road: np.ndarray, sample_s: float, n_samples: int) -> np.ndarray:
    """The feedforward forces u_ff [N], shape (n_samples, 4), at t_i = i `sample_s`, from the
    road under the corners zr [m, z down], shape (n_road, 4), sampled at the same instants
    (linear between samples) at least as far as the last sample plus the longest preview.
    Zero for a controller without preview."""
    design = controller.design
    longest = max(delay for delay, _, known in design.arrivals if known) if design.has_preview else 0.0
    needed = n_samples + math.floor(longest / sample_s) + 1
    if corner_road.shape[0] < needed:
        raise ValueError(f"the road must be known {needed} samples ahead, {longest:.3g} s past the last sample")
    forces = np.zeros((n_samples, 4), dtype=complex)
    if not design.has_preview:
        return forces.real
    values, vectors = np.linalg.eig(design.closed_loop_matrix)
    to_force = -np.linalg.solve(design.control_weight, design.plant.B.T) @ np.linalg.inv(vectors).T
    slopes = np.diff(corner_road, axis=0) / sample_s  # the road velocity on each sample interval
    step = np.exp(values * sample_s)
    for axle, (delay, e, known) in zip(("front", "rear"), design.arrivals, strict=True):
        if not known:
            continue
        drive = slopes[:, list(PATH_CORNERS[axle])] @ (vectors.T @ design.riccati @ e).T  # (n_road - 1, n)
        whole = math.floor(delay / sample_s)
        rest = delay - whole * sample_s
        window = np.zeros((n_samples, values.size), dtype=complex)
        for m, (lam, r) in enumerate(zip(values, step, strict=True)):
            ahead = scipy.signal.lfilter([1.0], [1.0, -r], drive[::-1, m])[::-1]  # sum_k r^k drive[i + k]
            full = ahead[:n_samples] - r**whole * ahead[whole : whole + n_samples]
            window[:, m] = (
                full * (r - 1) / lam + r**whole * drive[whole : whole + n_samples, m] * np.expm1(lam * rest) / lam
            )
        forces += window @ to_force.T
    return forces.real


def optimal_active_drive(
    controller: OptimalActive, event: RoadInput, *, duration_s: float, sample_rate_hz: float = 1000.0
) -> TimeResponse:
    """The controller's car driven over `event` at its road's speed for `duration_s` [s] at
    `sample_rate_hz` [Hz], from rest in static equilibrium on the road under its wheels at
    t = 0 (as `simulate`): a `TimeResponse` with every channel of `TIME_CHANNELS` (the actuator
    force asked for is the force given: the actuators do not saturate) and, after them,
    `PREVIEW_FORCE_NAMES` (the feedforward part of each actuator force, zero without preview),
    so that `event_metrics` takes it beside a design's or a semi-active one's."""
    duration = check_number("duration_s [s]", duration_s, 0.0, MAX_DURATION_S)
    rate = check_number("sample_rate_hz [Hz]", sample_rate_hz, *SAMPLE_RATE_RANGE_HZ, low_inclusive=True)
    sample_s = 1.0 / rate
    n = math.floor(duration * rate) + 1
    if n > MAX_SAMPLES:
        raise ValueError(f"{n} samples asked for (duration_s x sample_rate_hz + 1): allowed at most {MAX_SAMPLES}")
    vehicle, speed = controller.vehicle, controller.road.speed
    longest = max(delay for delay, _, _ in controller.design.arrivals)
    time_all = np.arange(n + math.ceil(longest * rate) + 2) * sample_s
    road = event.corner_profiles(vehicle, speed, time_all)
    feedforward = preview_force(controller, road, sample_s, n)
    space = controller.state_space()
    inputs = road[:n] @ modal_transform(vehicle).T
    if controller.preview_distance is not None:
        inputs = np.hstack([inputs, feedforward])
    at_rest = -np.linalg.solve(space.A, space.B @ inputs[0])  # x' = 0 under the first inputs
    states = foh_simulate(space.A, space.B, inputs, sample_s, at_rest)
    outputs = states @ space.C.T + inputs @ space.D.T
    compression_map = np.hstack([body_corner_jacobian(vehicle), -np.eye(4)])  # zs = S q
    compression, compression_rate = states[:, :7] @ compression_map.T, states[:, 7:14] @ compression_map.T
    forces = outputs[:, [OUTPUT_NAMES.index(f"actuator_force_{i}") for i in range(1, 5)]]
    values = np.hstack(
        [
            outputs,
            wk_filter(outputs[:, OUTPUT_NAMES.index("driver_accel")], rate)[:, None],
            compression,
            compression_rate,
            forces,  # asked for = given
            -forces * compression_rate,
            np.zeros_like(forces),  # no bump stop
            road[:n],
            feedforward,
        ]
    )
    static = static_tire_loads(vehicle).per_corner
    loads = outputs[:, [OUTPUT_NAMES.index(f"tire_load_{i}") for i in range(1, 5)]] + static
    time_s = time_all[:n]
    contact = tuple(float(time_s[np.argmax(col < 0)]) if np.any(col < 0) else None for col in loads.T)
    return TimeResponse(
        time_s=time_s,
        values=values,
        channels=(*TIME_CHANNELS, *PREVIEW_FORCE_NAMES),
        units={**TIME_CHANNEL_UNITS, **dict.fromkeys(PREVIEW_FORCE_NAMES, "N")},
        speed=speed,
        event=event,
        control=controller,
        static_tire_load=static,
        contact_loss_s=contact,
        bump_stop_engagements=(0, 0, 0, 0),
        rattle_space=None,
        substeps=None,
    )
