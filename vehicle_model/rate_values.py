"""The modal rates by name, and arrays of values for one of them, checked against its bounds:
what the trade-off sweep, the design sweeps and the optimiser take from their callers."""

from __future__ import annotations

import numpy as np

from .parameters import ParameterSpec, parameter_specs
from .suspension import ModalRates
from .validation import check_number


def rate_spec(parameter: str) -> ParameterSpec:
    """The `ParameterSpec` of the `ModalRates` field `parameter`; a ValueError lists the fields."""
    specs = {spec.name: spec for spec in parameter_specs(ModalRates)}
    if parameter not in specs:
        raise ValueError(f"parameter = {parameter!r} is not a ModalRates field: allowed {', '.join(specs)}")
    return specs[parameter]


def check_rate_values(spec: ParameterSpec, values: object) -> np.ndarray:
    """`values` as a non-empty 1-D float array within `spec`'s bounds, or a ValueError naming the
    rate, its unit and the first value out of range."""
    try:
        array = np.atleast_1d(np.asarray(values, dtype=float))
    except (TypeError, ValueError):
        raise ValueError(f"values of {spec.name} must be an array of numbers in {spec.unit}, got {values!r}") from None
    if array.ndim != 1 or array.size == 0:
        raise ValueError(f"values of {spec.name} must be a non-empty 1-D array, got shape {array.shape}")
    below = array < spec.low if spec.low_inclusive else array <= spec.low
    bad = ~np.isfinite(array) | below | (array > spec.high)
    if np.any(bad):
        check_number(f"{spec.name} ({spec.label} [{spec.unit}])", float(array[bad][0]), spec.low, spec.high,
                     low_inclusive=spec.low_inclusive)  # fmt: skip
    return array
