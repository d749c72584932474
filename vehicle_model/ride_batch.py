r"""Ride metrics of many designs of one vehicle on one road, in batched numpy.

The designs share the mass matrix, the road input and the output maps; they differ in the
damping and stiffness matrices, stacked (n, 7, 7). Every design is integrated on its own
`design_grids` row (the common grid plus points at its own peaks), exactly as `ride_metrics`
integrates it, so a batch agrees with a loop over `ride_metrics` to round-off.

A chunk of designs is decomposed at once (`numpy.linalg.eig` of the state matrices); then
every frequency of a design is a product with its 14 modes (`ride_modal`), not a solve, and
the integrals over the grid are one batched complex product per chunk. A design whose
eigenvectors are ill-conditioned (A defective or nearly so: two modes merging, as at critical
damping; `MODAL_CONDITION_LIMIT`) is computed instead by solving the dynamic stiffness
s^2 M + s C + K at each frequency (`_solved_numbers`), with the road's rank-2 factor U
(S_QR = U U^H, `Road.modal_input_factor`) and the channels, r.m.s. integrals and numbers of
the very functions `ride_metrics` uses (`ride._channel_transfer`, `integrate_rms`,
`ride._metrics_from_rms`). Chunks hold about `CHUNK_PAIRS` (design, frequency) pairs, about
2 kB each in arrays reused from chunk to chunk (`ModalWorkspace`).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from threadpoolctl import ThreadpoolController

from .full_car import OUTPUT_NAMES, RATE_DEPENDENT_OUTPUTS, RateTerms, actuator_force_map, full_car_system, rate_terms
from .linear_system import SecondOrderSystem
from .modal import modal_to_corner_matrix
from .parameters import Vehicle
from .ride import (
    RIDE_BAND_HZ,
    ROAD_RESPONSE_CHANNELS,
    _base_grid,
    _channel_transfer,
    _check_band,
    _metrics_from_rms,
    actuator_power_mean,
    design_grids,
    integrate_rms,
    lightly_damped,
)
from .ride_modal import (
    MODAL_CONDITION_LIMIT,
    ModalWorkspace,
    SharedGrid,
    eigenvector_inverses,
    modal_condition,
    modal_rms,
    state_matrices,
)
from .ride_summary import body_ride_frequencies, static_compression
from .road import Road
from .stability import decays
from .suspension import (
    COUPLED_RATES,
    MODAL_RATE_FIELDS,
    CornerMatrices,
    ModalRates,
    Suspension,
    modal_rate_matrices,
)

_ACTUATOR_OUTPUTS = [OUTPUT_NAMES.index(name) for name in RATE_DEPENDENT_OUTPUTS]

CHUNK_PAIRS = 16384
"""(design, frequency) pairs of one chunk (about 45 designs): each chunk costs about 4 ms of
numpy calls whatever its size, so smaller ones spend more on the calls than on the designs;
larger ones were no faster (measured from 2 to 90 designs a chunk)."""


@dataclass(frozen=True, eq=False)
class BatchRide:
    """The numbers of `RideMetrics` for n designs, from `batch_ride`.

    eigenvalues : complex ndarray, shape (n, 14) [1/s]
    stable : bool ndarray, shape (n,): every mode decays (as `stability_of` judges it).
    numbers : dict of ndarray, keyed like the fields of `RideMetrics` (`weighted_accel_rms`,
        `dynamic_load_coefficient`, ...), shape (n,) or (n, 4) per tire / corner; NaN where
        the design is not stable.
    """

    eigenvalues: np.ndarray
    stable: np.ndarray
    numbers: dict[str, np.ndarray]

    def __repr__(self) -> str:
        return (
            f"BatchRide({self.stable.size} designs, {int(self.stable.sum())} stable; numbers {', '.join(self.numbers)})"
        )


@functools.lru_cache(maxsize=32)
def _terms(vehicle: Vehicle) -> RateTerms:
    """`rate_terms(vehicle)`, once it is checked that no output map depends on the rates (the
    batch shares the car's output maps; an output whose map held a rate would come out wrong)."""
    terms = rate_terms(vehicle)
    rates = {name: 0.0 if name in COUPLED_RATES else 1.0 for name in MODAL_RATE_FIELDS}  # a valid design
    some_design = Suspension(*modal_rate_matrices(rates))
    system = full_car_system(vehicle, some_design)
    shared = [i for i, name in enumerate(OUTPUT_NAMES) if name not in RATE_DEPENDENT_OUTPUTS]  # no metric uses the rest
    for name in ("output_displacement", "output_velocity", "output_acceleration", "output_feedthrough"):
        if not np.allclose(getattr(system, name)[shared], getattr(terms.base, name)[shared], rtol=1e-12, atol=0.0):
            raise RuntimeError(f"the full car's {name} depends on the modal rates: batch_ride cannot share it")
    return terms


def rate_row(rates: ModalRates) -> np.ndarray:
    """The field values of `rates` as one row (15,), in `MODAL_RATE_FIELDS` order."""
    return np.array([getattr(rates, name) for name in MODAL_RATE_FIELDS])


def row_design(row: np.ndarray) -> ModalRates:
    """The `ModalRates` of one row (15,); raises its `ValueError` if the row is no valid design."""
    return ModalRates(**dict(zip(MODAL_RATE_FIELDS, np.asarray(row, dtype=float).tolist(), strict=True)))


def rate_stacks(vehicle: Vehicle, rates: np.ndarray) -> tuple[SecondOrderSystem, np.ndarray, np.ndarray]:
    """The car without suspension, and the damping and stiffness stacks (n, 7, 7) of the designs
    whose `ModalRates` field values are the rows of `rates` (n, 15), in `MODAL_RATE_FIELDS` order.
    The assembly is linear in the rates (`rate_terms`); the rows are not checked here."""
    terms = _terms(vehicle)
    damping_terms = np.stack([terms.damping[name] for name in MODAL_RATE_FIELDS])
    stiffness_terms = np.stack([terms.stiffness[name] for name in MODAL_RATE_FIELDS])
    damping = terms.base.damping + np.einsum("nk,kij->nij", rates, damping_terms)
    stiffness = terms.base.stiffness + np.einsum("nk,kij->nij", rates, stiffness_terms)
    return terms.base, damping, stiffness


@functools.lru_cache(maxsize=32)
def _actuator_terms(vehicle: Vehicle) -> np.ndarray:
    """Each rate's share of the actuator force map Bc Sb (`actuator_force_map`), (15, 4, 7):
    the map is linear in the rates, and only the absolute damping rates have a share."""
    maps = []
    for name in MODAL_RATE_FIELDS:
        corner = CornerMatrices(
            *(modal_to_corner_matrix(vehicle, matrix) for matrix in modal_rate_matrices({name: 1.0}))
        )
        maps.append(actuator_force_map(vehicle, corner))
    return np.stack(maps)


def actuator_force_maps(vehicle: Vehicle, rates: np.ndarray) -> np.ndarray:
    """The actuator force maps Bc Sb (n, 4, 7) of the designs whose rate rows are `rates` (n, 15)."""
    return np.einsum("nk,kij->nij", rates, _actuator_terms(vehicle))


def rates_ride(vehicle: Vehicle, rates: np.ndarray, road: Road, *, band_hz: object = RIDE_BAND_HZ) -> BatchRide:
    """`batch_ride` of the designs whose rate rows are `rates` (n, 15), actuator channels included."""
    system, damping, stiffness = rate_stacks(vehicle, rates)
    maps = actuator_force_maps(vehicle, rates)
    return batch_ride(vehicle, system, damping, stiffness, road, band_hz=band_hz, actuator_force_maps=maps)


def batch_ride(
    vehicle: Vehicle,
    system: SecondOrderSystem,
    damping: np.ndarray,
    stiffness: np.ndarray,
    road: Road,
    *,
    band_hz: object = RIDE_BAND_HZ,
    actuator_force_maps: np.ndarray | None = None,
) -> BatchRide:
    """`ride_metrics` numbers of the designs `system` with damping and stiffness taken from the
    stacks `damping`, `stiffness` (n, 7, 7); every other matrix of `system` is shared, except
    the actuator force maps (n, 4, 7), which depend on the design: without them the actuator
    numbers (`actuator_force_rms`, `actuator_power_mean`) are NaN."""
    with _blas_controller().limit(limits=1, user_api="blas"):
        return _batch_ride(vehicle, system, damping, stiffness, road, _check_band(band_hz), actuator_force_maps)


@functools.cache
def _blas_controller() -> ThreadpoolController:
    """The BLAS libraries loaded (numpy's and scipy's), found once. `batch_ride` runs them on one
    thread: its products are small (18 x 14 by 714 per design), and OpenBLAS's threads cost
    more than they share out (that product took 7x the CPU time on two threads as on one, on a
    loaded 2-core machine); a cluster's workers are single-threaded already."""
    return ThreadpoolController()


def _batch_ride(
    vehicle: Vehicle,
    system: SecondOrderSystem,
    damping: np.ndarray,
    stiffness: np.ndarray,
    road: Road,
    band: tuple[float, float],
    actuator_force_maps: np.ndarray | None,
) -> BatchRide:
    n_design, n_state = damping.shape[0], 2 * system.mass.shape[0]
    template = _metrics_from_rms(np.zeros(len(ROAD_RESPONSE_CHANNELS)), vehicle)  # the keys and their shapes
    template["actuator_power_mean"] = np.zeros(4)  # from a cross-spectrum, not an r.m.s.
    numbers = {key: np.full((n_design, *np.shape(value)), np.nan) for key, value in template.items()}
    eigenvalues = np.empty((n_design, n_state), dtype=complex)
    shared = SharedGrid.of(vehicle, road, _base_grid(vehicle, road, band))  # on every design's grid
    n_freq = design_grids(vehicle, road, np.zeros((1, n_state)), band).shape[1]  # the same for every design
    size = max(1, CHUNK_PAIRS // n_freq)
    workspace = ModalWorkspace.for_chunks(vehicle, system, min(size, n_design), n_freq)
    for start in range(0, n_design, size):
        rows = slice(start, min(start + size, n_design))
        values, vectors = np.linalg.eig(state_matrices(system.mass, damping[rows], stiffness[rows]))
        eigenvalues[rows] = values
        inverse = eigenvector_inverses(vectors)
        stable = decays(values)
        modal = stable & (modal_condition(vectors, inverse) <= MODAL_CONDITION_LIMIT)
        light = lightly_damped(values).any(axis=1)
        maps = None if actuator_force_maps is None else actuator_force_maps[rows]
        # Designs with a lightly damped mode have longer grids (its flank points): their own pass.
        for group in (modal & ~light, modal & light):
            if not group.any():
                continue
            values_m, vectors_m, inverse_m, damping_m, stiffness_m, maps_m = (
                _rows_of(array, group) for array in (values, vectors, inverse, damping[rows], stiffness[rows], maps)
            )
            freq = design_grids(vehicle, road, values_m, band)
            space = (workspace if freq.shape[1] == n_freq
                     else ModalWorkspace.for_chunks(vehicle, system, freq.shape[0], freq.shape[1]))  # fmt: skip
            factor, weighting = shared.on_grids(vehicle, road, freq, space)
            rms, power = modal_rms(vehicle, system, damping_m, stiffness_m, maps_m, (values_m, vectors_m, inverse_m),
                                   freq, factor, weighting, space)  # fmt: skip
            _store(numbers, start + np.flatnonzero(group), {**_metrics_from_rms(rms, vehicle),
                                                           "actuator_power_mean": power})  # fmt: skip
        for k in np.flatnonzero(stable & ~modal):  # A defective or nearly: the modal sum would lose digits
            one = np.array([start + k])
            chunk = _solved_numbers(vehicle, system, damping[one], stiffness[one], values[k : k + 1], road, band,
                                    None if maps is None else maps[k : k + 1])  # fmt: skip
            _store(numbers, one, chunk)
    stable = decays(eigenvalues)
    stable_rows = np.flatnonzero(stable)
    numbers["static_deflection"] = np.full((n_design, 4), np.nan)
    numbers["static_deflection"][stable_rows] = static_compression(vehicle, system.mass, stiffness[stable_rows])
    numbers["body_ride_frequencies_hz"] = np.full((n_design, 3), np.nan)
    numbers["body_ride_frequencies_hz"][stable_rows] = body_ride_frequencies(system.mass, stiffness[stable_rows])
    return BatchRide(eigenvalues, stable, numbers)


def _rows_of(array: np.ndarray | None, rows: np.ndarray) -> np.ndarray | None:
    """array[rows] for a boolean `rows`, or `array` itself where every row is taken (a view: a
    chunk's copies of its stacks cost page faults for nothing)."""
    return array if array is None or rows.all() else array[rows]


def _store(numbers: dict[str, np.ndarray], rows: np.ndarray, chunk: dict[str, np.ndarray]) -> None:
    for key, value in chunk.items():
        numbers[key][rows] = value


def _solved_numbers(
    vehicle: Vehicle,
    system: SecondOrderSystem,
    damping: np.ndarray,
    stiffness: np.ndarray,
    eigenvalues: np.ndarray,
    road: Road,
    band: tuple[float, float],
    actuator_maps: np.ndarray | None,
) -> dict[str, np.ndarray]:
    """The numbers of m designs by a solve of the dynamic stiffness at each (design, frequency)
    pair, about 10 kB of arrays a pair: for the designs the modal form would get wrong."""
    freq = design_grids(vehicle, road, eigenvalues, band)  # (m, n_freq)
    omega = (2 * np.pi * freq)[:, :, None, None]
    dynamic_stiffness = np.empty((*freq.shape, *system.mass.shape), dtype=complex)  # (m, n_freq, 7, 7)
    dynamic_stiffness.real = stiffness[:, None] - omega**2 * system.mass
    dynamic_stiffness.imag = omega * damping[:, None]
    # The road enters through its rank-2 factor U (S_QR = U U^H): two right-hand sides, not four.
    factor = road.modal_input_factor(vehicle, freq.ravel()).reshape(*freq.shape, 4, 2)
    displacement = np.linalg.solve(dynamic_stiffness, _real_times(system.input_matrix, factor))  # (m, n_freq, 7, 2)
    h = _outputs(system, displacement, 1j * omega)
    h += _real_times(system.output_feedthrough, factor)
    # The shared output maps leave the actuator forces at zero: fa = Bc Sb q', per design.
    h[..., _ACTUATOR_OUTPUTS, :] = (
        np.nan if actuator_maps is None else np.einsum("mij,mfjk->mfik", actuator_maps, displacement) * (1j * omega)
    )
    y = _channel_transfer(h, vehicle, freq)  # (m, n_freq, n_channel, 2)
    parts = y.view(np.float64)  # real and imaginary parts side by side
    psd = np.einsum("...j,...j->...", parts, parts)  # sum over both paths of |H U|^2: diag(H S_QR H^H)
    numbers = _metrics_from_rms(integrate_rms(psd, freq[..., None]), vehicle)
    # With the factor U in H, the paths' cross-spectrum is the identity: S_{fa, zs'} = (H U)(H U)^H.
    numbers["actuator_power_mean"] = actuator_power_mean(y, np.eye(2), freq)
    return numbers


def _real_times(matrix: np.ndarray, z: np.ndarray) -> np.ndarray:
    """matrix @ z for a real matrix (n_out, n) and a complex stack z (..., n, k), as one real
    product on z's real and imaginary parts side by side (numpy would otherwise make the matrix
    complex and multiply zeros)."""
    parts = np.ascontiguousarray(z).view(np.float64)  # (..., n, 2 k)
    return (matrix @ parts).view(complex)


def _outputs(system: SecondOrderSystem, displacement: np.ndarray, s: np.ndarray) -> np.ndarray:
    """(Cq + s Cv + s^2 Ca) q for displacements (m, n_freq, n_dof, n_rhs) at s (m, n_freq, 1, 1);
    the velocity and acceleration maps only through their rows that are not zero (the full car
    has one acceleration output and no velocity output)."""
    result = _real_times(system.output_displacement, displacement)  # (m, n_freq, n_out, n_rhs)
    for power, matrix in ((1, system.output_velocity), (2, system.output_acceleration)):
        rows = np.flatnonzero(np.any(matrix, axis=1))
        if rows.size:
            result[..., rows, :] += _real_times(matrix[rows], displacement) * s**power
    return result
