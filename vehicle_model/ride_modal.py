r"""The r.m.s. integrals of `ride_metrics` for many designs from one eigendecomposition each.

With the state x = (q, q') and A = V diag(lambda) V^-1 (numpy's `eig`), the response of an
output row c to the modal road inputs is

    H_c(j w) = C_c V diag(g(w)) V^-1 B + D_c,    g_k(w) = 1 / (j w - lambda_k),

so a design costs one eigendecomposition and then, at each frequency, products with its 14
modes: no solve. The road enters through its rank-2 factor U (S_QR = U U^H,
`Road.modal_input_factor`) and the trapezoidal weights w_f of the design's grid through
sqrt(w_f) on U, so the integral of a channel's PSD is the plain sum of |Y|^2 over the grid and
both paths, with

    Y = [C V, D] [diag(g) V^-1 B; I] (sqrt(w) U):

one batched complex product per chunk of designs carries every integral. Only the channels
`_metrics_from_rms` reads are formed (18 rows for the 19 channels of the 27 it reads,
`metric_channels`): the corner compressions as inv(TF) times the modal `susp_*` rows, the
W_k-weighted driver acceleration from the driver's own row, with |W_k|^2 on its weights (W_k is
a real gain on a PSD). U is evaluated
once on the grid every design shares and only at each design's peak points besides
(`SharedGrid`).

Accuracy: the eigenvectors carry round-off of about n eps, which the modal sum amplifies by at
most the condition number kappa(V) = ||V||_1 ||V^-1||_1 (a few hundred for the cars of the
presets). A defective or nearly defective A (two modes merging, as at critical damping) has a
huge kappa(V) (4.7e8 where the skyhook sedan's heave mode turns overdamped): such a design is
not computed here (`MODAL_CONDITION_LIMIT`) but by the solve.
"""

from __future__ import annotations

import contextlib
import functools
from dataclasses import dataclass

import numpy as np

from .comfort import wk_weighting
from .full_car import OUTPUT_NAMES
from .linear_system import SecondOrderSystem
from .modal import inverse_modal_transform
from .parameters import Vehicle
from .ride import CORNER_COMPRESSION_NAMES, ROAD_RESPONSE_CHANNELS, _metrics_from_rms
from .road import Road

MODAL_CONDITION_LIMIT = 1e5
"""Largest kappa(V) = ||V||_1 ||V^-1||_1 a design's modal form is used at; above it the design
goes to the solve. The modal sum's relative error is at most about eps kappa(V) (measured:
6e-15 at the presets' kappa of a few hundred, 1.8e-8 at a defective A's 4.7e8, 4e-17 kappa),
so below the limit the r.m.s. values are within 2e-11 of the solve's."""

_DRIVER = OUTPUT_NAMES.index("driver_accel")
_WEIGHTED = ROAD_RESPONSE_CHANNELS.index("driver_accel_weighted")
_SUSP = [OUTPUT_NAMES.index(f"susp_{mode}") for mode in ("heave", "pitch", "roll", "warp")]
_CORNERS = [ROAD_RESPONSE_CHANNELS.index(name) for name in CORNER_COMPRESSION_NAMES]
_ACTUATORS = [OUTPUT_NAMES.index(f"actuator_force_{i}") for i in range(1, 5)]


@functools.lru_cache(maxsize=32)
def metric_channels(vehicle: Vehicle) -> tuple[int, ...]:
    """The channels (indices into `ROAD_RESPONSE_CHANNELS`) whose r.m.s. `_metrics_from_rms`
    reads, found by leaving each out in turn (a channel read turns some number NaN): a channel
    a new number reads is formed without a change here."""
    read = []
    for i in range(len(ROAD_RESPONSE_CHANNELS)):
        rms = np.ones(len(ROAD_RESPONSE_CHANNELS))
        rms[i] = np.nan
        if any(np.isnan(value).any() for value in _metrics_from_rms(rms, vehicle).values()):
            read.append(i)
    return tuple(read)


@functools.lru_cache(maxsize=32)
def row_channels(vehicle: Vehicle) -> tuple[int, ...]:
    """The channels given a row of Y: those `metric_channels` names, but the weighted driver
    acceleration by the driver's own row (its |W_k|^2 goes on the weights of that row's PSD)."""
    channels = set(metric_channels(vehicle))
    if _WEIGHTED in channels:
        channels = (channels - {_WEIGHTED}) | {_DRIVER}
    return tuple(sorted(channels))


def state_matrices(mass: np.ndarray, damping: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """The state matrices A (n, 2 n_dof, 2 n_dof) of x = (q, q') for the stacks (n, n_dof, n_dof)."""
    n_dof = mass.shape[0]
    mass_inv = np.linalg.inv(mass)
    state = np.zeros((damping.shape[0], 2 * n_dof, 2 * n_dof))
    state[:, :n_dof, n_dof:] = np.eye(n_dof)
    state[:, n_dof:, :n_dof] = -mass_inv @ stiffness
    state[:, n_dof:, n_dof:] = -mass_inv @ damping
    return state


def modal_condition(vectors: np.ndarray, inverse: np.ndarray) -> np.ndarray:
    """kappa_1(V) = ||V||_1 ||V^-1||_1 of each eigenvector matrix of the stack, shape (n,)."""
    return np.abs(vectors).sum(axis=-2).max(axis=-1) * np.abs(inverse).sum(axis=-2).max(axis=-1)


def eigenvector_inverses(vectors: np.ndarray) -> np.ndarray:
    """V^-1 of each matrix of the stack; NaN for one that is singular to working precision (its
    condition is then NaN, above any limit, and the design goes to the solve)."""
    try:
        return np.linalg.inv(vectors)
    except np.linalg.LinAlgError:
        inverses = np.full_like(vectors, np.nan)
        for k, matrix in enumerate(vectors):
            with contextlib.suppress(np.linalg.LinAlgError):
                inverses[k] = np.linalg.inv(matrix)
        return inverses


@functools.lru_cache(maxsize=32)
def _channel_map(vehicle: Vehicle) -> np.ndarray:
    """T (n_row, n_out): the rows of `row_channels` as combinations of the outputs of
    `OUTPUT_NAMES`: an output itself, a corner compression inv(TF) times the modal `susp_*`."""
    channels = row_channels(vehicle)
    corner = inverse_modal_transform(vehicle)
    rows = np.zeros((len(channels), len(OUTPUT_NAMES)))
    for row, channel in enumerate(channels):
        if channel in _CORNERS:
            rows[row, _SUSP] = corner[_CORNERS.index(channel)]
        else:
            rows[row, channel] = 1.0
    rows.setflags(write=False)
    return rows


def _channel_rows(
    vehicle: Vehicle,
    system: SecondOrderSystem,
    damping: np.ndarray,
    stiffness: np.ndarray,
    actuator_maps: np.ndarray | None,
) -> tuple[np.ndarray, np.ndarray]:
    """C (m, n_row, 2 n_dof) and D (n_row, n_in) of the state-space rows of `row_channels`, as
    `SecondOrderSystem.state_space` forms them: q'' = -M^-1 K q - M^-1 C q' + M^-1 F u feeds the
    acceleration outputs through."""
    mass_inv = np.linalg.inv(system.mass)
    accel = system.output_acceleration @ mass_inv
    c_out = np.concatenate(
        [system.output_displacement - accel @ stiffness, system.output_velocity - accel @ damping], axis=-1
    )  # (m, n_out, 2 n_dof)
    d_out = system.output_feedthrough + accel @ system.input_matrix
    n_dof = system.mass.shape[0]
    c_out[:, _ACTUATORS] = 0.0  # fa = Bc Sb q', per design; the shared maps hold zeros there
    if actuator_maps is not None:
        c_out[:, _ACTUATORS, n_dof:] = actuator_maps
    channel_map = _channel_map(vehicle)
    rows = channel_map @ c_out
    if actuator_maps is None:  # no actuator numbers without the maps
        rows[:, np.any(channel_map[:, _ACTUATORS], axis=1)] = np.nan
    return rows, channel_map @ d_out


def trapezoid_weights(freq_hz: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """w (..., n) with sum(w p) the trapezoidal integral of p over each sorted grid (..., n):
    half of each step on either end of it. Written into `out` if given."""
    weights = np.zeros_like(freq_hz) if out is None else out
    half_steps = 0.5 * np.diff(freq_hz, axis=-1)
    weights[..., 0] = 0.0
    weights[..., 1:] = half_steps
    weights[..., :-1] += half_steps
    return weights


@dataclass(frozen=True)
class SharedGrid:
    """The points every design's grid holds (the common part of `design_grids`), with the road's
    factor U (n, 4, 2) and |W_k| (n,) there: evaluated once for a batch."""

    freq_hz: np.ndarray
    factor: np.ndarray
    weighting: np.ndarray

    @classmethod
    def of(cls, vehicle: Vehicle, road: Road, freq_hz: np.ndarray) -> SharedGrid:
        return cls(freq_hz, road.modal_input_factor(vehicle, freq_hz), wk_weighting(freq_hz))

    def on_grids(
        self, vehicle: Vehicle, road: Road, freq_hz: np.ndarray, workspace: ModalWorkspace
    ) -> tuple[np.ndarray, np.ndarray]:
        """U (m, n, 4, 2) and |W_k| (m, n) on the sorted grids `freq_hz` (m, n), each holding
        every shared point: taken from here at those, evaluated only at a design's own points,
        written into `workspace`."""
        m = freq_hz.shape[0]
        flat = freq_hz.ravel()
        index = np.searchsorted(self.freq_hz, flat)
        np.minimum(index, self.freq_hz.size - 1, out=index)
        own = self.freq_hz[index] != flat
        own_hz = flat[own]
        factor = workspace.factor[:m].reshape(flat.size, *self.factor.shape[1:])
        np.take(self.factor, index, axis=0, out=factor)  # right at the shared points, overwritten at the others
        factor[own] = road.modal_input_factor(vehicle, own_hz)
        weighting = workspace.weighting[:m].reshape(flat.size)
        np.take(self.weighting, index, out=weighting)
        weighting[own] = wk_weighting(own_hz)
        return factor.reshape(*freq_hz.shape, *self.factor.shape[1:]), weighting.reshape(freq_hz.shape)


@dataclass(frozen=True)
class ModalWorkspace:
    """The large arrays of `modal_rms`, made once for a batch and reused by every chunk of at most
    `size` designs: a fresh array of a few MB costs its page faults each time it is made (a third
    of a chunk's time measured in one process, more in a Dask worker, where the heap is trimmed
    back to the system at every free)."""

    factor: np.ndarray  # U on the grids: (size, n_freq, n_in, 2) complex
    weighting: np.ndarray  # |W_k| on the grids: (size, n_freq)
    weights: np.ndarray  # the trapezoidal weights' roots sqrt(w): (size, n_freq)
    gains: np.ndarray  # g = 1 / (j w - lambda): (size, n_state, n_freq) complex
    stacked: np.ndarray  # [diag(g) V^-1 B; I] sqrt(w) U: (size, n_state + n_in, n_freq * 2) complex
    response: np.ndarray  # Y: (size, n_row, n_freq * 2) complex
    force_omega: np.ndarray  # w Y of the actuator forces: (size, 4, n_freq * 2) complex

    @classmethod
    def for_chunks(cls, vehicle: Vehicle, system: SecondOrderSystem, size: int, n_freq: int) -> ModalWorkspace:
        n_state, n_in, n_row = 2 * system.mass.shape[0], system.input_matrix.shape[1], len(row_channels(vehicle))
        return cls(
            np.empty((size, n_freq, n_in, 2), dtype=complex),
            np.empty((size, n_freq)),
            np.empty((size, n_freq)),
            np.empty((size, n_state, n_freq), dtype=complex),
            np.empty((size, n_state + n_in, 2 * n_freq), dtype=complex),
            np.empty((size, n_row, 2 * n_freq), dtype=complex),
            np.empty((size, len(_ACTUATORS), 2 * n_freq), dtype=complex),
        )


def modal_rms(
    vehicle: Vehicle,
    system: SecondOrderSystem,
    damping: np.ndarray,
    stiffness: np.ndarray,
    actuator_maps: np.ndarray | None,
    eigen: tuple[np.ndarray, np.ndarray, np.ndarray],
    freq_hz: np.ndarray,
    factor: np.ndarray,
    weighting: np.ndarray,
    workspace: ModalWorkspace,
) -> tuple[np.ndarray, np.ndarray]:
    """The r.m.s. of every channel of `ROAD_RESPONSE_CHANNELS` (m, n_channel; NaN for a channel
    no number reads) and the actuators' mean power E[-fa zs'] (m, 4) [W] of m designs with
    eigen = (lambda (m, 2 n_dof), V, V^-1 (m, 2 n_dof, 2 n_dof)), on their sorted grids
    `freq_hz` (m, n), given the road's factor U (m, n, 4, 2) and |W_k| (m, n) there."""
    values, vectors, inverse = eigen
    channels = row_channels(vehicle)
    c_rows, d_rows = _channel_rows(vehicle, system, damping, stiffness, actuator_maps)
    m, n = freq_hz.shape
    n_dof = system.mass.shape[0]
    n_state = 2 * system.mass.shape[0]
    stacked = workspace.stacked[:m]  # the right-hand factor of Y, filled in place
    scaled = stacked[:, n_state:]  # sqrt(w) U, (m, n_in, n * 2): each input's frequencies and paths contiguous
    root_weights = np.sqrt(trapezoid_weights(freq_hz, out=workspace.weights[:m]), out=workspace.weights[:m])
    np.multiply(factor.transpose(0, 2, 1, 3), root_weights[:, None, :, None], out=scaled.reshape(m, -1, n, 2))
    modal_input = inverse[:, :, n_dof:] @ np.linalg.solve(system.mass, system.input_matrix)  # V^-1 B (m, n_state, n_in)
    modal = np.matmul(modal_input, scaled, out=stacked[:, :n_state])  # (m, n_state, n * 2)
    gains = workspace.gains[:m]  # g = 1 / (j w - lambda), formed in place
    np.negative(values.real[:, :, None], out=gains.real)
    np.subtract(2 * np.pi * freq_hz[:, None, :], values.imag[:, :, None], out=gains.imag)
    np.reciprocal(gains, out=gains)
    modal.reshape(m, -1, n, 2)[...] *= gains[..., None]
    # Y = [C V, D] [diag(g) V^-1 B; I] sqrt(w) U: (m, row, n * 2), one product.
    left = np.concatenate([c_rows @ vectors, np.broadcast_to(d_rows, (m, *d_rows.shape))], axis=2)
    response = np.matmul(left, stacked, out=workspace.response[:m])
    parts = response.view(np.float64)  # (m, row, n * 4): real and imaginary parts of both paths
    variance = np.vecdot(parts, parts)  # sum of w |H U|^2 over the grid and paths (a BLAS dot per row)
    rms = np.full((m, len(ROAD_RESPONSE_CHANNELS)), np.nan)
    rms[:, list(channels)] = np.sqrt(np.maximum(variance, 0.0))
    if _WEIGHTED in metric_channels(vehicle):
        driver = parts[:, channels.index(_DRIVER)].reshape(m, n, 4)
        rms[:, _WEIGHTED] = np.sqrt(np.maximum(np.vecdot(np.vecdot(driver, driver), weighting**2), 0.0))
    return rms, _actuator_power(response, channels, freq_hz, workspace)


def _actuator_power(
    response: np.ndarray, channels: tuple[int, ...], freq_hz: np.ndarray, workspace: ModalWorkspace
) -> np.ndarray:
    """E[-fa_i zs_i'] [W] of each corner, shape (m, 4), from Y (m, row, n * 2): -sum over the grid
    and paths of Re(Y_fa conj(j w Y_zs)) = -w Im(Y_fa conj(Y_zs)) (the weights are in Y), as one
    complex dot product per corner; NaN without the actuator or corner rows."""
    m, n = freq_hz.shape
    if not set(_ACTUATORS + _CORNERS) <= set(channels):
        return np.full((m, 4), np.nan)
    force = response[:, _row_slice(channels, _ACTUATORS)]
    rate = response[:, _row_slice(channels, _CORNERS)]
    force_omega = workspace.force_omega[:m]  # w Y_fa
    np.multiply(force.reshape(m, 4, n, 2), (2 * np.pi * freq_hz)[:, None, :, None], out=force_omega.reshape(m, 4, n, 2))
    return 0.0 - np.vecdot(rate, force_omega).imag  # 0.0 - x: no -0.0 for a passive car


def _row_slice(channels: tuple[int, ...], wanted: list[int]) -> slice:
    """The rows of `wanted` channels among `channels`, consecutive there (a view, not a copy)."""
    first = channels.index(wanted[0])
    if list(channels[first : first + len(wanted)]) != wanted:
        raise RuntimeError(f"channels {wanted} are not consecutive in {channels}")
    return slice(first, first + len(wanted))
