r"""The comfort / road-holding trade-off: sweep one modal rate, in one batched computation.

The equations of motion are linear in each rate of `ModalRates`: a rate enters one entry (or
a symmetric pair) of one modal matrix, which maps to the 7-DOF damping or stiffness matrix
through TF and the kinematic maps S, Sb. So for the values v_k of the swept rate::

    C(v_k) = C(v0) + (v_k - v0) dC/dv,     K(v_k) = K(v0) + (v_k - v0) dK/dv

with dC/dv, dK/dv the difference of two assembled designs divided by their difference in v
(exact: the assembly is linear). The stacks C(v_k), K(v_k) go to `batch_ride`, which
solves every (value, frequency) pair in batched calls and integrates each value on its own
grid with the same quadrature as `ride_metrics`.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .display import html_summary, quantity, summary
from .full_car import full_car_system
from .parameters import Vehicle
from .rate_values import check_rate_values, rate_spec
from .ride import RIDE_BAND_HZ
from .ride_batch import batch_ride
from .road import Road
from .suspension import ModalRates, Suspension


@dataclass(frozen=True, eq=False)
class TradeoffSweep:
    """Comfort and road holding as one `ModalRates` field takes each of `values`.

    values : ndarray, shape (n,) [`unit`]; per-value arrays have shape (n,), per-tire arrays
    (n, 4) in corner order LF, RF, RR, LR. Where `stable` is False (a design with a mode
    that does not decay) every metric is NaN.
    """

    parameter: str
    label: str
    unit: str
    values: np.ndarray
    current_value: float
    stable: np.ndarray
    weighted_accel_rms: np.ndarray
    """ISO 2631-1 W_k-weighted r.m.s. driver acceleration a_w [m/s^2]."""
    driver_accel_rms: np.ndarray
    tire_load_rms: np.ndarray
    """R.m.s. dynamic tire load [N], shape (n, 4)."""
    dynamic_load_coefficient: np.ndarray
    suspension_travel_rms: np.ndarray
    road: Road

    @property
    def worst_dynamic_load_coefficient(self) -> np.ndarray:
        """The largest of the four tires' DLC for each value, shape (n,)."""
        return np.max(self.dynamic_load_coefficient, axis=1)

    def __repr__(self) -> str:
        return summary(*self._summary())

    def _repr_html_(self) -> str:
        title, headline, lines = self._summary()
        columns = [self.parameter, "stable", "weighted_accel_rms", "worst_dlc"]
        return html_summary(title, headline, lines, self.to_frame()[columns])

    def _summary(self) -> tuple[str, str, list[tuple[str, str]]]:
        lines = [
            ("road", str(self.road)),
            ("current", quantity(self.current_value, self.unit)),
            ("stable", f"{int(np.sum(self.stable))} of {self.values.size} values"),
        ]
        if np.any(self.stable):
            best_comfort = int(np.nanargmin(self.weighted_accel_rms))
            best_grip = int(np.nanargmin(self.worst_dynamic_load_coefficient))
            lines += [
                ("lowest a_w", f"{quantity(self.weighted_accel_rms[best_comfort], 'm/s^2')} "
                 f"at {quantity(self.values[best_comfort], self.unit)}"),
                ("lowest worst DLC", f"{quantity(self.worst_dynamic_load_coefficient[best_grip])} "
                 f"at {quantity(self.values[best_grip], self.unit)}"),
            ]  # fmt: skip
        span = f"{quantity(self.values.min())}..{quantity(self.values.max(), self.unit)}"
        return "TradeoffSweep", f"{self.parameter} ({self.label}) over {self.values.size} values, {span}", lines

    def to_frame(self) -> pd.DataFrame:
        """One row per value: the value, `stable`, a_w, unweighted r.m.s., and per-tire DLC and load."""
        columns = {
            self.parameter: self.values,
            "stable": self.stable,
            "weighted_accel_rms": self.weighted_accel_rms,
            "driver_accel_rms": self.driver_accel_rms,
            "worst_dlc": self.worst_dynamic_load_coefficient,
        }
        for i in range(4):
            columns[f"tire_load_rms_{i + 1}"] = self.tire_load_rms[:, i]
            columns[f"dlc_{i + 1}"] = self.dynamic_load_coefficient[:, i]
            columns[f"suspension_travel_rms_{i + 1}"] = self.suspension_travel_rms[:, i]
        frame = pd.DataFrame(columns)
        frame.attrs["units"] = {self.parameter: self.unit, "weighted_accel_rms": "m/s^2", "driver_accel_rms": "m/s^2"}
        return frame


def _perturbed(rates: ModalRates, parameter: str) -> tuple[ModalRates, float]:
    """A valid design differing from `rates` only in `parameter`, and the difference."""
    value = getattr(rates, parameter)
    step = 1e-3 * max(abs(value), 1.0)
    # Moving a coupling rate towards zero, or any other rate up, keeps a valid design valid.
    towards_zero = -step if value > 0 else step
    last: ValueError | None = None
    for delta in (towards_zero, step, -step):
        try:
            return dataclasses.replace(rates, **{parameter: value + delta}), delta
        except ValueError as error:
            last = error
    raise ValueError(f"{parameter} cannot be varied from this design: {last}")


def _check_definite(rates: ModalRates, parameter: str, values: np.ndarray, other: ModalRates, step: float) -> None:
    """Raise ModalRates' own `ValueError` for the first value that makes a modal matrix indefinite."""
    base, moved = rates.to_suspension(), other.to_suspension()
    delta = (values - getattr(rates, parameter))[:, None, None]
    for name, semi in (("stiffness", False), ("damping", True)):
        slope = (getattr(moved, name) - getattr(base, name)) / step
        if not np.any(slope):
            continue
        matrices = getattr(base, name) + delta * slope
        smallest = np.linalg.eigvalsh(matrices)[:, 0]
        scale = np.max(np.abs(np.diagonal(matrices, axis1=1, axis2=2)), axis=1)
        bad = smallest < -1e-12 * scale if semi else smallest <= 1e-12 * scale
        if np.any(bad):
            value = float(values[bad][0])
            try:
                dataclasses.replace(rates, **{parameter: value})  # ModalRates names the broken limit
            except ValueError as error:
                raise ValueError(f"{parameter} = {value:g} is not allowed for this design: {error}") from None
            raise ValueError(f"{parameter} = {value:g} makes the modal {name} matrix indefinite")


def tradeoff_sweep(
    vehicle: Vehicle,
    design: ModalRates | Suspension,
    parameter: str,
    values: object,
    road: Road,
    *,
    band_hz: object = RIDE_BAND_HZ,
) -> TradeoffSweep:
    """Weighted comfort r.m.s. and tire-load r.m.s. of `design` with `parameter` set to each of `values`.

    Parameters
    ----------
    design : ModalRates or Suspension
        The current design (a `Suspension` must be expressible as `ModalRates`).
    parameter : str
        A `ModalRates` field, e.g. 'heave_absolute_damping'.
    values : array_like, shape (n,)
        Values of that field, in its unit, each within its allowed range.

    Raises `ValueError` for an unknown parameter or a value out of range or one that makes a
    modal matrix indefinite. Unstable values give NaN metrics and `stable` False.
    """
    spec = rate_spec(parameter)
    rates = design.to_modal_rates() if isinstance(design, Suspension) else design
    if not isinstance(rates, ModalRates):
        raise ValueError(f"design must be a ModalRates or a Suspension, got {type(design).__name__}")
    vals = check_rate_values(spec, values)
    other, step = _perturbed(rates, parameter)
    _check_definite(rates, parameter, vals, other, step)

    base = full_car_system(vehicle, rates.to_suspension())
    moved = full_car_system(vehicle, other.to_suspension())
    delta = (vals - getattr(rates, parameter))[:, None, None]
    damping = base.damping + delta * (moved.damping - base.damping) / step  # (n, 7, 7)
    stiffness = base.stiffness + delta * (moved.stiffness - base.stiffness) / step

    batch = batch_ride(vehicle, base, damping, stiffness, road, band_hz=band_hz)
    numbers = batch.numbers
    return TradeoffSweep(
        parameter=parameter,
        label=spec.label,
        unit=spec.unit,
        values=vals,
        current_value=float(getattr(rates, parameter)),
        stable=batch.stable,
        weighted_accel_rms=numbers["weighted_accel_rms"],
        driver_accel_rms=numbers["driver_accel_rms"],
        tire_load_rms=numbers["tire_load_rms"],
        dynamic_load_coefficient=numbers["dynamic_load_coefficient"],
        suspension_travel_rms=numbers["suspension_travel_rms"],
        road=road,
    )
