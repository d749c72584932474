"""Slider rows built from the library's parameter metadata (label, unit, range)."""

from __future__ import annotations

import math

from dash import dcc, html

import vehicle_model as vm

from . import ids

SLIDER_STEPS = 200
"""About this many steps across a slider, so an arrow key moves a rate by ~0.5 %."""


def nice_step(span: float) -> float:
    """A round step (1, 2 or 5 times a power of ten) near span / SLIDER_STEPS."""
    raw = span / SLIDER_STEPS
    if raw <= 0:
        return 1.0
    power = 10 ** math.floor(math.log10(raw))
    for factor in (1, 2, 5, 10):
        if raw <= factor * power:
            return factor * power
    return 10 * power


def slider_bounds(
    spec: vm.ParameterSpec, value: float, reach: tuple[float, float] | None = None
) -> tuple[float, float]:
    """The slider's range: `reach` (by default the spec's slider range), widened to include
    `value` (a loaded design may lie outside)."""
    low, high = reach if reach is not None else (spec.slider_min, spec.slider_max)
    return min(low, value), max(high, value)


def coupling_bounds(limit: float) -> tuple[float, float]:
    """Slider range of a coupling rate: strictly inside +/- the geometric mean of the rates it
    couples, so that no slider position is a design that is not positive (semi-)definite."""
    reach = 0.995 * limit
    return -reach, reach


def parameter_row(
    kind: str, spec: vm.ParameterSpec, value: float, bounds: tuple[float, float] | None = None
) -> html.Div:
    """A labelled slider with its unit and a number box, for field `spec.name`."""
    low, high = bounds if bounds is not None else slider_bounds(spec, value)
    control_id = ids.control(kind, spec.name)
    return html.Div(
        className="param-row",
        title=spec.description or None,
        children=[
            # One component for label and unit (the unit drawn from data-unit by the style sheet).
            html.Div(spec.label, className="param-label", **{"data-unit": f"[{spec.unit}]"}),
            dcc.Slider(
                id=control_id,
                min=low,
                max=high,
                step=nice_step(spec.slider_max - spec.slider_min),
                value=value,
                marks=None,
                updatemode="drag",
                allow_direct_input=True,
                className="param-slider",
            ),
        ],
    )


def parameter_rows(
    kind: str, specs: tuple[vm.ParameterSpec, ...], values: dict[str, float], names: tuple[str, ...]
) -> list:
    by_name = {spec.name: spec for spec in specs}
    return [parameter_row(kind, by_name[name], values[name]) for name in names]
