"""Slider rows built from the library's parameter metadata (label, unit, range), and the view
controls (scale, phase, band) that the full-car and quarter-car tabs share."""

from __future__ import annotations

import math

from dash import dcc, html

import vehicle_model as vm
from components.page import ids
from components.page.design import View
from vehicle_model import check_number

PAGE_DRAWN_KINDS = (ids.RATE,)
"""Slider kinds whose moves the page draws by itself (assets/live_curves.js): Dash gets their
value once a move ends (the pointer up, each key press), not at every step of a drag."""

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


def slider_step(spec: vm.ParameterSpec) -> float:
    """The step of the slider of `spec`: the same for the whole life of the page."""
    return nice_step(spec.slider_max - spec.slider_min)


def on_grid(value: float, step: float, rounding=math.floor) -> float:
    """`value` moved to a whole number of `step`s (down by default, up with `math.ceil`), so that
    a slider whose ends lie on the grid of its step stops at zero and at round numbers."""
    return rounding(value / step) * step


def slider_bounds(
    spec: vm.ParameterSpec, value: float, reach: tuple[float, float] | None = None
) -> tuple[float, float]:
    """The slider's range: `reach` (by default the spec's slider range), widened to include
    `value` (a loaded or typed value may lie outside). A widened end lies on the step's grid,
    so the positions a drag visits stay round numbers."""
    low, high = reach if reach is not None else (spec.slider_min, spec.slider_max)
    step = slider_step(spec)
    if value < low:
        low = on_grid(value, step)
        low = low if allowed(spec, low) else value
    if value > high:
        high = on_grid(value, step, math.ceil)
        high = high if allowed(spec, high) else value
    return low, high


def allowed(spec: vm.ParameterSpec, value: float) -> bool:
    """Whether `value` lies in the physical range of `spec`, by the library's own check."""
    try:
        check_number(spec.name, value, spec.low, spec.high, low_inclusive=spec.low_inclusive)
    except ValueError:
        return False
    return True


def coupling_bounds(limit: float, step: float | None = None) -> tuple[float, float]:
    """Range of a coupling rate: strictly inside +/- the geometric mean of the rates it couples,
    so that no position is a design that is not positive (semi-)definite; for a slider, on the
    grid of its `step`, so that zero and round values are positions of it."""
    reach = 0.995 * limit
    if step is not None and on_grid(reach, step) > 0:  # a limit under one step keeps its own end
        reach = on_grid(reach, step)
    return -reach, reach


def parameter_row(
    kind: str, spec: vm.ParameterSpec, value: float, bounds: tuple[float, float] | None = None
) -> html.Div:
    """A labelled slider with its unit, a number box and the line that explains a refused entry,
    for field `spec.name`. The slider holds the value the model uses; the box shows it and takes
    typed values, applied exactly when confirmed (components/page/number_boxes.py)."""
    low, high = bounds if bounds is not None else slider_bounds(spec, value)
    return html.Div(
        className="param-row",
        title=spec.description or None,
        children=[
            # One component for label and unit (the unit drawn from data-unit by the style sheet).
            html.Div(spec.label, className="param-label", **{"data-unit": f"[{spec.unit}]"}),
            html.Div(
                className="param-inputs",
                children=[
                    dcc.Slider(
                        id=ids.control(kind, spec.name),
                        min=low,
                        max=high,
                        step=slider_step(spec),
                        value=value,
                        marks=None,
                        updatemode="mouseup" if kind in PAGE_DRAWN_KINDS else "drag",
                        # The slider's own box applies only values on its steps, inside its range.
                        allow_direct_input=False,
                        className="param-slider",
                    ),
                    dcc.Input(
                        id=ids.box(kind, spec.name),
                        type="text",
                        inputMode="decimal",
                        value="",  # filled from the slider (page/number_boxes.py), in one format
                        debounce=False,  # the value is read when Enter or leaving the box confirms it
                        autoComplete="off",
                        className="param-box",
                    ),
                ],
            ),
            html.Div(id=ids.box_message(kind, spec.name), className="box-message"),
        ],
    )


def parameter_rows(
    kind: str, specs: tuple[vm.ParameterSpec, ...], values: dict[str, float], names: tuple[str, ...]
) -> list:
    by_name = {spec.name: spec for spec in specs}
    return [parameter_row(kind, by_name[name], values[name]) for name in names]


def radio(component_id: str, options: list[tuple[str, str]], value: str) -> dcc.RadioItems:
    """A row of radio buttons: (value, label) options."""
    return dcc.RadioItems(
        id=component_id,
        options=[{"label": label, "value": v} for v, label in options],
        value=value,
        inline=True,
        className="radio",
    )


def magnitude_scale(component_id: str, view: View) -> html.Div:
    return html.Div(
        [
            html.Span("Magnitude", className="control-label"),
            radio(component_id, [("log", "log |H|"), ("db", "dB")], view.scale),
        ]
    )


def phase_switch(component_id: str, view: View) -> dcc.Checklist:
    return dcc.Checklist(
        id=component_id,
        options=[{"label": "phase", "value": "phase"}],
        value=["phase"] if view.show_phase else [],
        inline=True,
        className="radio",
    )


def frequency_range(component_id: str, view: View) -> html.Div:
    """The band plotted, on a slider of log10 frequency [Hz]."""
    return html.Div(
        className="freq-range",
        children=[
            html.Span("Frequency [Hz]", className="control-label"),
            dcc.RangeSlider(
                id=component_id,
                min=-2,
                max=3,
                step=0.1,
                value=[math.log10(view.f_min_hz), math.log10(view.f_max_hz)],
                marks={k: f"{10.0**k:g}" for k in range(-2, 4)},
                allow_direct_input=False,
            ),
        ],
    )
