"""The full-car tab's plots and read-outs: whole figures drawn by the server (`update_plots`),
rate moves drawn in the page (assets/live_curves.js, from the live model of components/full_car/live.py),
the design passed on once drawn, the read-outs that follow it, and the pinned baseline.

A rate slider's move is drawn in the page itself, with no request; a vehicle slider's move
gets the new car's live model from the server and is drawn the same way; anything else (view,
baseline, overlays, a move that changes a label, or one the page hands over) has the server
draw whole figures. The read-outs follow the drawn-design store, after the plots. The stores
and hand-overs are laid out in docs/data-flow.md.
"""

from __future__ import annotations

import json

from dash import ClientsideFunction, Input, Output, State, callback, clientside_callback, ctx, no_update
from dash.exceptions import PreventUpdate

from components.full_car.layout import (
    comparison_curves,
    conventional_values,
    design_curves,
    full_car_figures,
    rate_bounds,
    vehicle_bounds,
)
from components.full_car.live import figures_key, live_model
from components.full_car.peak_changes import peak_changes
from components.full_car.settings import FULL_CAR_PRESETS
from components.full_car.tables import (
    baseline_summary,
    conventional_equivalent,
    derived_quantities,
    design_status,
    full_car_modes_table,
)
from components.page import ids, payload
from components.page.design import DEFAULT_DESIGN, RATE_FIELDS, VEHICLE_FIELDS, Design, View
from components.page.design_results import full_car_results
from components.page.figures import FIGURE_GROUPS, figure_labels, figure_spec, wire_figure
from components.page.inputs import ANALYSIS_ERRORS, VIEW_INPUTS, design_in_store, same_rates, view_from_controls
from components.page.inputs import control as _control  # the name the live-curves registration below uses


def _baseline_readout(current, baseline: Design | None, view: View):
    if baseline is None:
        return None
    baseline = full_car_results(baseline, view.f_min_hz, view.f_max_hz)
    rows = peak_changes(current, baseline, view.input_mode)
    if not rows:
        return "Baseline pinned; no response to compare (a design is unstable)."
    return baseline_summary(rows)


PRESET_DESIGNS = {name: Design.from_preset(preset) for name, preset in FULL_CAR_PRESETS.items()}


def preset_of(design: Design) -> str | None:
    """The full-car preset `design` is, to round-off, or None."""
    for name, loaded in PRESET_DESIGNS.items():
        if loaded.vehicle == design.vehicle and same_rates(loaded.rates, design.rates, rtol=1e-9):
            return name
    return None


def edited_name(preset: str) -> str:
    """What the preset menu says once the design loaded from `preset` is edited."""
    return f"{preset} (edited)"


def stored_baseline(data) -> Design | None:
    return payload.stored_design("baseline-store", data, required=False)


def chosen_overlays(names) -> tuple[str, ...]:
    return payload.choices("preset-overlays", names, FULL_CAR_PRESETS)


@callback(
    output={
        "figures": [Output(ids.figure(group), "figure") for group in FIGURE_GROUPS],
        "design": Output(ids.DESIGN, "data"),
        "status": Output(ids.DESIGN_STATUS, "children"),
        "status_class": Output(ids.DESIGN_STATUS, "className"),
        "live": Output(ids.LIVE_MODEL, "data"),
        "figures_key": Output(ids.DRAWN_FIGURES, "data"),
    },
    inputs=[
        _control(ids.VEHICLE, "value"),
        *VIEW_INPUTS,
        Input(ids.BASELINE, "data"),
        Input(ids.OVERLAYS, "value"),
        Input(ids.SERVER_DRAW, "data"),
    ],
    state=[
        _control(ids.RATE, "value", State),
        _control(ids.RATE, "id", State),
        _control(ids.VEHICLE, "id", State),
        State(ids.DESIGN, "data"),
    ],
    prevent_initial_call=True,
)
def update_plots(
    vehicle_values,
    input_mode,
    scale,
    phase,
    freq_range,
    tire_unit,
    baseline_data,
    overlays,
    _server_draw,
    rate_values,
    rate_ids,
    vehicle_ids,
    shown=None,
):
    """Draw whole figures of the design in the controls, after a change of view, baseline or
    overlays, and for a rate move the page handed over (`ids.SERVER_DRAW`: it failed a check,
    was not clearly stable or changed a legend). With them goes the live model from which the
    page draws the next rate moves itself (assets/live_curves.js, assets/live_drawing.js). A vehicle slider's move
    that leaves every title and legend as drawn gets the new vehicle's live model alone, and
    the page draws it too. The design store it writes sets off the tables and slider ranges
    (`update_readouts`)."""
    rates = payload.named_values(ids.RATE, rate_ids, rate_values, RATE_FIELDS)
    vehicle = payload.named_values(ids.VEHICLE, vehicle_ids, vehicle_values, VEHICLE_FIELDS)
    baseline, overlays = stored_baseline(baseline_data), chosen_overlays(overlays)
    previous = payload.stored_design("design-store", shown, required=False)

    def not_applied(message: str) -> dict:
        # The figures stay as drawn, but no longer show what the controls say (a view, baseline
        # or overlay may have changed too): no live model, so the page hands every move to the
        # server until it draws again.
        unchanged = [no_update] * len(FIGURE_GROUPS)
        return {
            "figures": unchanged,
            "design": no_update,
            "status": f"Not applied: {message}",
            "status_class": "status error",
            "live": None,
            "figures_key": no_update,  # the figures stay, and so does what they were drawn for
        }

    try:
        design = Design.from_values(vehicle, rates)
        view = view_from_controls(input_mode, scale, phase, freq_range, tire_unit)
    except ValueError as error:
        return not_applied(str(error))
    try:
        results = full_car_results(design, view.f_min_hz, view.f_max_hz)
        key = figures_key(view, baseline, overlays)
        live = live_model(design, view, comparison_curves(view, baseline, overlays), key)
        if live is not None and _vehicle_moved_alone() and _same_labels(view, design, previous):
            unchanged = [no_update] * len(FIGURE_GROUPS)
            return {
                "figures": unchanged,
                "design": no_update,  # the page writes it once it has drawn the design
                "status": no_update,
                "status_class": no_update,
                "live": {**live, "figures_drawn": False},
                "figures_key": no_update,
            }
        built = full_car_figures(design, view, baseline, overlays)
    except ANALYSIS_ERRORS as error:
        return not_applied(f"the design cannot be analysed: {error}")
    status, status_class = design_status(results.stability)
    return {
        "figures": [wire_figure(built[group]) for group in FIGURE_GROUPS],
        "design": design.to_dict(),
        "status": status,
        "status_class": status_class,
        "live": live,
        "figures_key": key,  # with the figures: an answer the renderer drops leaves the old key
    }


def _vehicle_moved_alone() -> bool:
    """Whether what set `update_plots` off is a vehicle control and nothing else."""
    triggers = [t["prop_id"].rsplit(".", 1)[0] for t in ctx.triggered]
    return bool(triggers) and all(t.startswith("{") and json.loads(t).get("type") == ids.VEHICLE for t in triggers)


def _same_labels(view: View, design: Design, previous: Design | None) -> bool:
    """Whether the figures drawn for `previous` have the titles and legend names `design`'s
    would: the page's patches redraw the traces only, and leave the text as drawn."""
    if previous is None:
        return False
    try:
        drawn = design_curves(previous, view)
    except ANALYSIS_ERRORS:
        return False
    current = design_curves(design, view)
    specs = [figure_spec(group, view) for group in FIGURE_GROUPS]
    return all(figure_labels(spec, view, current) == figure_labels(spec, view, drawn) for spec in specs)


# The page's drawing (assets/live_drawing.js): a rate slider's moves are drawn by the page as they
# come, outside Dash (Plotly.animate, traces only); this callback arms that drawing with the ids
# it reads (its first call), passes it each new live model (which it may hand to the server
# instead) and each rate value Dash gets (a move's end, or a value a callback set: the page
# draws it even with the sliders' tab closed), and, once the sliders rest (`ids.PAGE_DRAWN`),
# writes what the page drew into the figures, the design store and the status line, or hands
# the move to the server (`update_plots`) when the page cannot draw it as the server would.
clientside_callback(
    ClientsideFunction(namespace="liveCurves", function_name="draw"),
    [Output(ids.figure(group), "figure", allow_duplicate=True) for group in FIGURE_GROUPS],
    Output(ids.DESIGN, "data", allow_duplicate=True),
    Output(ids.DESIGN_STATUS, "children", allow_duplicate=True),
    Output(ids.DESIGN_STATUS, "className", allow_duplicate=True),
    Input(ids.LIVE_MODEL, "data"),
    Input(ids.PAGE_DRAWN, "data"),
    _control(ids.RATE, "value"),  # a move's end, or a value set by a callback (a preset, a typed value)
    _control(ids.RATE, "id", State),
    _control(ids.VEHICLE, "value", State),
    _control(ids.VEHICLE, "id", State),
    State(ids.DRAWN_FIGURES, "data"),
    State(ids.LIVE_MODEL, "id"),  # the ids the page's drawing reads by itself between calls
    State(ids.PAGE_DRAWN, "id"),
    State(ids.DRAWN_FIGURES, "id"),
    State(ids.SERVER_DRAW, "id"),  # where it hands a move over: set_props, not an output (a loop)
    State(ids.PAGE_RULES, "data"),  # its rules (live.PAGE_DRAWING)
    prevent_initial_call="initial_duplicate",  # the first call arms the page's drawing
)


# pass_on_drawn_design (docs/data-flow.md), in the browser (assets/page_callbacks.js): the
# design passed on once its plots are drawn and no newer design has come since
# (`DRAWN_DESIGN_QUIET_MS`). dcc.Graph draws a new figure in an animation frame; whatever the
# design store set off at once (tables, link, road view) would run first and hold it back.
clientside_callback(
    ClientsideFunction(namespace="page", function_name="passOnDrawnDesign"),
    Output(ids.DRAWN_DESIGN, "data"),
    Input(ids.DESIGN, "data"),
    State(ids.PAGE_RULES, "data"),
    prevent_initial_call=True,
)


COUPLING_FIELDS = tuple(DEFAULT_DESIGN.rates.coupling_limits())
"""The coupling rates, whose slider ranges follow the rates they couple."""
SEAT_FIELDS = tuple(DEFAULT_DESIGN.vehicle.seat_limits())
"""The driver's position, whose slider ranges follow the car's wheelbase and track."""


READOUT_OUTPUTS = {
    "modes": Output(ids.MODES_TABLE, "children"),
    "derived": Output(ids.DERIVED, "children"),
    "baseline": Output(ids.BASELINE_SUMMARY, "children"),
    "equivalent": Output(ids.CONVENTIONAL_EQUIVALENT, "children"),
    "coupling_min": [Output(ids.control(ids.RATE, n), "min", allow_duplicate=True) for n in COUPLING_FIELDS],
    "coupling_max": [Output(ids.control(ids.RATE, n), "max", allow_duplicate=True) for n in COUPLING_FIELDS],
    "seat_min": [Output(ids.control(ids.VEHICLE, n), "min", allow_duplicate=True) for n in SEAT_FIELDS],
    "seat_max": [Output(ids.control(ids.VEHICLE, n), "max", allow_duplicate=True) for n in SEAT_FIELDS],
    "preset": Output(ids.PRESET, "value", allow_duplicate=True),
    "preset_placeholder": Output(ids.PRESET, "placeholder"),
}
"""What `update_readouts` writes, by its keys: sent with the page link in one request
(`readouts.follow_drawn_design`), which reads the baseline, the preset menu and the view."""


def update_readouts(design_data, baseline_data, preset, *view_values):
    """What follows from the design drawn: the modes table, derived quantities, the baseline
    summary, the conventional equivalent, and the ranges of the coupling sliders (which follow
    the rates they couple) and of the seat sliders (which follow the car's size). A callback
    of its own, set off once the plots are drawn and the design rests (`DRAWN_DESIGN_QUIET_MS`),
    so that neither its request nor rendering its outputs stands between a slider move and the
    redraw, nor between a drag's redraws (`benchmarks/bench_slider_latency.py`). Sent in one
    request with the page link (`readouts.follow_drawn_design`)."""
    design, baseline = design_in_store(design_data, ids.DRAWN_DESIGN), stored_baseline(baseline_data)
    try:
        view = view_from_controls(*view_values)
    except ValueError:  # the design store only follows a view that shows something
        raise PreventUpdate from None
    try:
        results = full_car_results(design, view.f_min_hz, view.f_max_hz)
        baseline_readout = _baseline_readout(results, baseline, view)
    except ANALYSIS_ERRORS:  # a stored design the plots could not draw either (a hand-made request)
        raise PreventUpdate from None
    bounds, vehicle_ranges = rate_bounds(design.rates), vehicle_bounds(design.vehicle)
    equivalent = conventional_values(design)
    edited = preset is not None and payload.choice("preset-menu", preset, FULL_CAR_PRESETS) != preset_of(design)
    return {
        # Once the design differs from the preset it was loaded from, the menu says so and
        # holds no choice, so that choosing that preset again reloads it.
        "preset": None if edited else no_update,
        "preset_placeholder": edited_name(preset) if edited else no_update,
        "modes": full_car_modes_table(results),
        "derived": derived_quantities(results),
        "baseline": baseline_readout,
        "equivalent": conventional_equivalent(equivalent),
        "coupling_min": [bounds[name][0] for name in COUPLING_FIELDS],
        "coupling_max": [bounds[name][1] for name in COUPLING_FIELDS],
        "seat_min": [vehicle_ranges[name][0] for name in SEAT_FIELDS],
        "seat_max": [vehicle_ranges[name][1] for name in SEAT_FIELDS],
    }


@callback(
    Output(ids.BASELINE, "data", allow_duplicate=True),
    Input(ids.PIN_BASELINE, "n_clicks"),
    Input(ids.CLEAR_BASELINE, "n_clicks"),
    State(ids.DESIGN, "data"),
    prevent_initial_call=True,
)
def pin_or_clear_baseline(_pins, _clears, design_data):
    """Pin the design shown as the baseline, or clear it: the buttons' one callback."""
    return None if ctx.triggered_id == ids.CLEAR_BASELINE else design_in_store(design_data).to_dict()
