r"""Ride metrics of many designs of one vehicle on one road, in batched numpy.

The designs share the mass matrix, the road input and the output maps; they differ in the
damping and stiffness matrices, stacked (n, 7, 7). Every design is integrated on its own
`design_grids` row (the common grid plus points at its own peaks), exactly as `ride_metrics`
integrates it, so a batch agrees with a loop over `ride_metrics` to round-off. The dynamic
stiffness s^2 M + s C + K of every (design, frequency) pair is solved in one call per chunk;
chunks hold about `CHUNK_PAIRS` pairs, which bounds the memory (about 10 kB a pair) and keeps
the arrays small enough to stay in cache (larger chunks are slower per design, not faster).

The road's input cross-spectrum has rank 2 (two wheel paths), so the batch solves for its
factor U (S_QR = U U^H, `Road.modal_input_factor`) and takes the output PSDs as |H U|^2: the
same numbers as diag(H S_QR H^H) with half the work. The channels, r.m.s. integrals and the
numbers of `RideMetrics` come from the very functions `ride_metrics` uses
(`ride._channel_transfer`, `integrate_rms`, `ride._metrics_from_rms`), so a new channel or
number added there reaches the batch too.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from .full_car import OUTPUT_NAMES, RATE_DEPENDENT_OUTPUTS, RateTerms, actuator_force_map, full_car_system, rate_terms
from .linear_system import SecondOrderSystem
from .modal import modal_to_corner_matrix
from .parameters import Vehicle
from .ride import (
    RIDE_BAND_HZ,
    ROAD_RESPONSE_CHANNELS,
    _channel_transfer,
    _check_band,
    _metrics_from_rms,
    actuator_power_mean,
    design_grids,
    integrate_rms,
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

CHUNK_PAIRS = 4096
"""(design, frequency) pairs solved in one batched call."""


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


def state_eigenvalues(mass: np.ndarray, damping: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """Eigenvalues [1/s] of the state matrix of each design of the stacks (n, n_dof, n_dof): (n, 2 n_dof)."""
    n_dof = mass.shape[0]
    mass_inv = np.linalg.inv(mass)
    top = np.broadcast_to(np.hstack([np.zeros((n_dof, n_dof)), np.eye(n_dof)]), (damping.shape[0], n_dof, 2 * n_dof))
    state = np.concatenate([top, np.concatenate([-mass_inv @ stiffness, -mass_inv @ damping], axis=2)], axis=1)
    return np.linalg.eigvals(state)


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
    band = _check_band(band_hz)
    eigenvalues = state_eigenvalues(system.mass, damping, stiffness)
    stable = decays(eigenvalues)
    template = _metrics_from_rms(np.zeros(len(ROAD_RESPONSE_CHANNELS)), vehicle)  # the keys and their shapes
    template["actuator_power_mean"] = np.zeros(4)  # from a cross-spectrum, not an r.m.s.: see _chunk_numbers
    numbers = {key: np.full((eigenvalues.shape[0], *np.shape(value)), np.nan) for key, value in template.items()}
    stable_rows = np.flatnonzero(stable)
    if stable_rows.size:
        n_freq = design_grids(vehicle, road, eigenvalues[:1], band).shape[1]  # the same for every design
        size = max(1, CHUNK_PAIRS // n_freq)
        for start in range(0, stable_rows.size, size):
            rows = stable_rows[start : start + size]
            maps = None if actuator_force_maps is None else actuator_force_maps[rows]
            chunk = _chunk_numbers(vehicle, system, damping[rows], stiffness[rows], eigenvalues[rows], road, band, maps)
            for key, value in chunk.items():
                numbers[key][rows] = value
    numbers["static_deflection"] = np.full((eigenvalues.shape[0], 4), np.nan)
    numbers["static_deflection"][stable_rows] = static_compression(vehicle, system.mass, stiffness[stable_rows])
    numbers["body_ride_frequencies_hz"] = np.full((eigenvalues.shape[0], 3), np.nan)
    numbers["body_ride_frequencies_hz"][stable_rows] = body_ride_frequencies(system.mass, stiffness[stable_rows])
    return BatchRide(eigenvalues, stable, numbers)


def _chunk_numbers(
    vehicle: Vehicle,
    system: SecondOrderSystem,
    damping: np.ndarray,
    stiffness: np.ndarray,
    eigenvalues: np.ndarray,
    road: Road,
    band: tuple[float, float],
    actuator_maps: np.ndarray | None,
) -> dict[str, np.ndarray]:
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
