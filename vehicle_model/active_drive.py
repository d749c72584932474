r"""The optimal active car driven over a road in the time domain: `optimal_active_drive`.

The closed loop (`OptimalActive.state_space`) is discretised by a first-order hold, exact for a
road and feedforward forces linear between samples (as `simulate` does for a linear design),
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
import pandas as pd
import scipy.signal

from .active_plant import PATH_CORNERS
from .comfort import wk_state_space
from .full_car import OUTPUT_NAMES, OUTPUT_UNITS
from .modal import body_corner_jacobian, modal_transform
from .optimal_active import OptimalActive
from .road_events import RoadInput
from .time_response import MAX_SAMPLES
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
) -> pd.DataFrame:
    """The controller's car driven over `event` at its road's speed from rest, for `duration_s`
    [s] at `sample_rate_hz` [Hz]: one row per sample, `time_s`, every channel of `OUTPUT_NAMES`,
    `driver_accel_weighted` (W_k), and per corner `susp_compression_i` [m], `preview_force_i` [N]
    (the feedforward part of the actuator force) and `actuator_power_i` = -u_i zs_i' [W]; units
    in `frame.attrs["units"]`."""
    duration = check_number("duration_s [s]", duration_s, 0.0, 120.0)
    rate = check_number("sample_rate_hz [Hz]", sample_rate_hz, 50.0, 5000.0, low_inclusive=True)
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
    a, b, c, d, _ = scipy.signal.cont2discrete((space.A, space.B, space.C, space.D), sample_s, method="foh")
    time_s = time_all[:n]
    _, outputs, states = scipy.signal.dlsim((a, b, c, d, sample_s), inputs, t=time_s)
    wk = scipy.signal.cont2discrete(wk_state_space(), sample_s, method="foh")
    _, weighted, _ = scipy.signal.dlsim((*wk[:4], sample_s), outputs[:, OUTPUT_NAMES.index("driver_accel")], t=time_s)
    compression_map = np.hstack([body_corner_jacobian(vehicle), -np.eye(4)])  # zs = S q
    compression, rate_of = states[:, :7] @ compression_map.T, states[:, 7:14] @ compression_map.T
    forces = outputs[:, [OUTPUT_NAMES.index(f"actuator_force_{i}") for i in range(1, 5)]]
    columns = {
        "time_s": time_s,
        **{name: outputs[:, k] for k, name in enumerate(OUTPUT_NAMES)},
        "driver_accel_weighted": weighted[:, 0],
        **{f"susp_compression_{i + 1}": compression[:, i] for i in range(4)},
        **{f"preview_force_{i + 1}": feedforward[:, i] for i in range(4)},
        **{f"actuator_power_{i + 1}": -forces[:, i] * rate_of[:, i] for i in range(4)},
    }
    frame = pd.DataFrame(columns)
    frame.attrs["units"] = {
        "time_s": "s",
        **OUTPUT_UNITS,
        "driver_accel_weighted": "m/s^2",
        **{f"susp_compression_{i}": "m" for i in range(1, 5)},
        **{f"preview_force_{i}": "N" for i in range(1, 5)},
        **{f"actuator_power_{i}": "W" for i in range(1, 5)},
    }
    return frame
