"""The quarter-car tab: its layout and its callbacks (its downloads are with the page's
others, in page/downloads.py).

The tab has its own controls, view, overlays and pinned baseline (`ids.QUARTER_BASELINE`),
apart from the full car's; the page link carries them too (page/link_callbacks.py).
"""

from __future__ import annotations

import dataclasses

import plotly.graph_objects as go
from dash import Input, Output, State, callback, ctx, dcc, html
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.full_car.tables import modes_table
from components.modes.animation import quarter_car_mode_panel
from components.page import ids, payload
from components.page.baselines import baseline_sentence
from components.page.controls import frequency_range, magnitude_scale, parameter_rows, phase_switch
from components.page.design import View
from components.page.design_results import quarter_car_results
from components.page.figures import QUARTER_CAR_SPEC, Curves, bode_figure
from components.page.graphs import graph_config
from components.page.inputs import control, view_from_controls
from components.quarter_car.settings import DEFAULT_QUARTER_CAR, QUARTER_CAR_PRESETS, QUARTER_FIELDS, QUARTER_SPECS


def quarter_car_figure(
    car: vm.QuarterCar, view: View, overlays: tuple[str, ...] = (), baseline: vm.QuarterCar | None = None
):
    """The quarter car's Bode figure: the car, then the pinned quarter car dashed, then overlays."""

    def curves(quarter_car: vm.QuarterCar) -> Curves:
        response, _ = quarter_car_results(quarter_car, view.f_min_hz, view.f_max_hz)
        return Curves(response, status="unstable" if response is None else "stable")

    extra = tuple((name, curves(QUARTER_CAR_PRESETS[name].quarter_car)) for name in overlays)
    figure = bode_figure(QUARTER_CAR_SPEC, view, curves(car), None if baseline is None else curves(baseline), extra)
    return go.Figure(figure)  # one figure per move: the full car's plain dicts matter, this one not


def quarter_baseline_note(car: vm.QuarterCar, baseline: vm.QuarterCar | None) -> str:
    """Which quarter car the tab's baseline is, in words."""
    presets = {name: [p.quarter_car] for name, p in QUARTER_CAR_PRESETS.items()}
    return baseline_sentence([car], None if baseline is None else [baseline], presets, "this tab")


def quarter_modes_table(car: vm.QuarterCar) -> dcc.Markdown:
    _, modes = quarter_car_results(car, 0.1, 100.0)
    return modes_table(
        modes, ("body", "wheel"), {"body": "body [m]", "wheel": "wheel [m]"}, choice_store=ids.QUARTER_MODE_CHOICE
    )


QUARTER_VIEW = View()
"""The quarter-car tab's first view (its own controls, apart from the full car's)."""


def quarter_actions() -> html.Div:
    """The quarter-car tab's own bar: its baseline and its CSV (the page's action bar hides
    its full-car actions while this tab is open)."""
    return html.Div(
        className="quarter-actions",
        children=[
            html.Button("Pin as baseline", id=ids.QUARTER_PIN_BASELINE, className="button primary"),
            html.Button("Clear baseline", id=ids.QUARTER_CLEAR_BASELINE, className="button"),
            html.Button(
                "CSV", id=ids.QUARTER_DOWNLOAD_CSV_BUTTON, className="button", title="Download the quarter car's curves"
            ),
            html.Span(quarter_baseline_note(DEFAULT_QUARTER_CAR, None), id=ids.QUARTER_BASELINE_NOTE, className="note"),
            dcc.Download(id=ids.QUARTER_DOWNLOAD_CSV),
            dcc.Store(id=ids.QUARTER_BASELINE, data=None),
        ],
    )


def quarter_view_controls(view: View) -> html.Div:
    return html.Div(
        className="view-controls",
        children=[
            magnitude_scale(ids.QUARTER_SCALE, view),
            phase_switch(ids.QUARTER_SHOW_PHASE, view),
            frequency_range(ids.QUARTER_FREQ_RANGE, view),
            dcc.Checklist(
                id=ids.QUARTER_OVERLAYS,
                options=[{"label": f"overlay {name}", "value": name} for name in QUARTER_CAR_PRESETS],
                value=[],
                inline=True,
                className="radio",
            ),
        ],
    )


def layout(view: View = QUARTER_VIEW) -> html.Div:
    car = DEFAULT_QUARTER_CAR
    values = dataclasses.asdict(car)
    return html.Div(
        className="workspace",
        children=[
            html.Aside(
                className="controls",
                children=[
                    dcc.Dropdown(
                        id=ids.QUARTER_PRESET,
                        options=[
                            {"label": name, "value": name, "title": p.description}
                            for name, p in QUARTER_CAR_PRESETS.items()
                        ],
                        value="quarter_car_25",
                        clearable=False,
                    ),
                    html.P(id=ids.QUARTER_PRESET_NOTE, className="note"),
                    html.P(
                        "The thesis's Chapter 1 quarter car (Malek 1985, Fig. 1.6): damping as a fraction of 2√(kM), "
                        "relative across the suspension or absolute (skyhook, Fig. 1.11).",
                        className="note",
                    ),
                    *parameter_rows(ids.QUARTER, QUARTER_SPECS, values, tuple(values)),
                ],
            ),
            html.Main(
                className="plots",
                children=[
                    quarter_actions(),
                    quarter_view_controls(view),
                    dcc.Graph(
                        id=ids.QUARTER_FIGURE, figure=quarter_car_figure(car, view), config=graph_config("quarter-car")
                    ),
                    html.H3("Natural modes"),
                    html.Div(id=ids.QUARTER_MODES, children=quarter_modes_table(car)),
                    quarter_car_mode_panel(),
                ],
            ),
        ],
    )


# --- what the tab's controls hold ---------------------------------------------------------

QUARTER_VIEW_INPUTS = [
    Input(ids.QUARTER_SCALE, "value"),
    Input(ids.QUARTER_SHOW_PHASE, "value"),
    Input(ids.QUARTER_FREQ_RANGE, "value"),
]


def quarter_view(scale, phase, freq_range) -> View:
    """The quarter-car tab's own view: the road's displacement is its one input."""
    return view_from_controls("heave", scale, phase, freq_range, "N")


def quarter_car_of_controls(values, control_ids) -> vm.QuarterCar:
    """The quarter car of the tab's controls; `ValueError` for a value out of its range."""
    return vm.QuarterCar(**payload.named_values(ids.QUARTER, control_ids, values, QUARTER_FIELDS))


def stored_quarter_baseline(data) -> vm.QuarterCar | None:
    """The pinned quarter car the store holds, or None."""
    if data is None:
        return None
    if not isinstance(data, dict) or set(data) != set(QUARTER_FIELDS):
        raise payload.BadRequestPayload("quarter-baseline-store does not hold a quarter car")
    numbers = {name: payload.number_or_empty(f"quarter-baseline-store {name}", data[name]) for name in QUARTER_FIELDS}
    try:
        return vm.QuarterCar(**numbers)
    except (TypeError, ValueError) as error:
        raise payload.BadRequestPayload(f"quarter-baseline-store does not hold a quarter car: {error}") from None


def chosen_quarter_overlays(names) -> tuple[str, ...]:
    return payload.choices("quarter-overlays", names, QUARTER_CAR_PRESETS)


# --- the tab's callbacks --------------------------------------------------------------------


@callback(
    Output(ids.QUARTER_FIGURE, "figure"),
    Output(ids.QUARTER_MODES, "children"),
    Output(ids.QUARTER_BASELINE_NOTE, "children"),
    Output(ids.QUARTER_PRESET_NOTE, "children"),
    control(ids.QUARTER, "value"),
    Input(ids.QUARTER_OVERLAYS, "value"),
    Input(ids.QUARTER_BASELINE, "data"),
    *QUARTER_VIEW_INPUTS,
    control(ids.QUARTER, "id", State),
    prevent_initial_call=True,
)
def update_quarter_car(values, overlays, baseline_data, scale, phase, freq_range, control_ids):
    """The quarter car's figure in the tab's own view, with its own baseline, and its modes;
    under the preset menu, whether the car drawn is one of the presets."""
    overlays, baseline = chosen_quarter_overlays(overlays), stored_quarter_baseline(baseline_data)
    try:
        car, view = quarter_car_of_controls(values, control_ids), quarter_view(scale, phase, freq_range)
    except ValueError:
        raise PreventUpdate from None
    figure = quarter_car_figure(car, view, overlays, baseline)
    return figure, quarter_modes_table(car), quarter_baseline_note(car, baseline), quarter_preset_note(car)


def quarter_preset_note(car: vm.QuarterCar) -> str:
    """Said under the preset menu when the car drawn is none of the presets. It reads the car
    alone, never the menu: a note written from the menu's value (or writing it) would race with
    a preset chosen while an older car is being drawn."""
    if any(p.quarter_car == car for p in QUARTER_CAR_PRESETS.values()):
        return ""
    return "Edited: the car drawn is none of the presets (choose one to load it)."


@callback(
    Output(ids.QUARTER_BASELINE, "data"),
    Input(ids.QUARTER_PIN_BASELINE, "n_clicks"),
    Input(ids.QUARTER_CLEAR_BASELINE, "n_clicks"),
    control(ids.QUARTER, "value", State),
    control(ids.QUARTER, "id", State),
    prevent_initial_call=True,
)
def pin_or_clear_quarter_baseline(_pins, _clears, values, control_ids):
    """Pin the quarter car of the controls as the baseline, or clear it."""
    if ctx.triggered_id == ids.QUARTER_CLEAR_BASELINE:
        return None
    try:
        return dataclasses.asdict(quarter_car_of_controls(values, control_ids))
    except ValueError:  # a box out of range: nothing to pin
        raise PreventUpdate from None


@callback(
    control(ids.QUARTER, "value", Output),
    Input(ids.QUARTER_PRESET, "value"),
    control(ids.QUARTER, "id", State),
    prevent_initial_call=True,
)
def apply_quarter_preset(name, control_ids):
    name = payload.choice("quarter-preset-menu", name, QUARTER_CAR_PRESETS)
    payload.control_names(ids.QUARTER, control_ids, QUARTER_FIELDS)
    values = dataclasses.asdict(QUARTER_CAR_PRESETS[name].quarter_car)
    return [values[i["name"]] for i in control_ids]
