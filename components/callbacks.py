"""Callbacks: thin translations between widgets and the pure functions of this package.

Data flows one way. Everything that loads a design (a preset, reset, an upload, a shared
link, the conventional sliders) writes it to the pending-design store; one callback moves
it into the controls; the controls define the design. A rate slider's move is drawn in the
page itself from the live model (assets/live_curves.js, components/live.py), with no request;
a vehicle slider's move gets the new car's live model from the server and is drawn the same
way; anything else (view, baseline, overlays, a move that changes a label, or one the page
hands over) has the server draw whole figures (`update_plots`). Tables and slider ranges
follow the design store in a second callback, after the plots.
"""

from __future__ import annotations

import base64
import binascii
import dataclasses
import json
import math

import numpy as np
from dash import ALL, ClientsideFunction, Input, Output, State, callback, clientside_callback, ctx, no_update
from dash.exceptions import PreventUpdate

import vehicle_model as vm

from . import ids, payload
from .comparison import peak_changes
from .design import (
    DEFAULT_DESIGN,
    DEFAULT_PRESET,
    RATE_FIELDS,
    VEHICLE_FIELDS,
    Design,
    DesignFormatError,
    View,
    design_from_json,
    design_to_json,
)
from .export import (
    QuarterCarReport,
    comparison_csv,
    full_car_compared,
    html_report,
    quarter_car_compared,
)
from .figures import FIGURE_GROUPS, QUARTER_CAR_SPEC, figure_labels, figure_spec
from .layout import (
    FULL_CAR_PRESETS,
    QUARTER_CAR_PRESETS,
    comparison_curves,
    conventional_values,
    design_curves,
    full_car_figures,
    quarter_baseline_note,
    quarter_car_figure,
    quarter_modes_table,
    rate_bounds,
    vehicle_bounds,
)
from .live import figures_key, live_model
from .results import full_car_results
from .road_view import make_road
from .tables import baseline_summary, conventional_equivalent, derived_quantities, design_status, full_car_modes_table


def _control(kind: str, prop: str, dependency=Input, **kwargs):
    return dependency({"type": kind, "name": ALL}, prop, **kwargs)


CONVENTIONAL_FIELDS = tuple(spec.name for spec in vm.parameter_specs(vm.ConventionalSuspension))
QUARTER_FIELDS = tuple(spec.name for spec in vm.parameter_specs(vm.QuarterCar))
ANALYSIS_ERRORS = (np.linalg.LinAlgError, RuntimeError, FloatingPointError, ZeroDivisionError)
"""What the library may raise for a legal design it cannot analyse (a singular or defective
system); reported in the page rather than failing the request."""


VIEW_INPUTS = [
    Input(ids.INPUT_MODE, "value"),
    Input(ids.SCALE, "value"),
    Input(ids.SHOW_PHASE, "value"),
    Input(ids.FREQ_RANGE, "value"),
    Input(ids.TIRE_LOAD_UNIT, "value"),
]
VIEW_STATES = [State(i.component_id, i.component_property) for i in VIEW_INPUTS]
VIEW_IDS = {i.component_id for i in VIEW_INPUTS}


def view_from_controls(input_mode: str, scale: str, phase: list | None, freq_range: list, tire_unit: str) -> View:
    """The view of the view controls: `BadRequestPayload` for a value no control sends,
    `ValueError` (`DesignFormatError`) for a range a person can set but that shows nothing."""
    low, high = payload.frequency_range(freq_range)
    return View(
        payload.choice("input-mode", input_mode, vm.MODAL_NAMES),
        payload.choice("magnitude-scale", scale, ("log", "db")),
        payload.phase_checked(phase),
        10.0**low,
        10.0**high,
        payload.choice("tire-load-unit", tire_unit, ("N", "fraction")),
    )


def _slider_position(log10_hz: float) -> float:
    """Snap to the frequency slider's 0.1 step where round-off alone is off it (log10 of
    10**0.3 is not exactly 0.3), so that a slider position survives the trip through a link."""
    step = round(log10_hz, 1)
    return step if abs(log10_hz - step) < 1e-9 else log10_hz


def view_to_controls(view: View) -> list:
    freq = [_slider_position(math.log10(view.f_min_hz)), _slider_position(math.log10(view.f_max_hz))]
    return [view.input_mode, view.scale, ["phase"] if view.show_phase else [], freq, view.tire_load_unit]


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
        if loaded.vehicle == design.vehicle and _same_rates(loaded.rates, design.rates, rtol=1e-9):
            return name
    return None


def _same_rates(a: vm.ModalRates, b: vm.ModalRates, rtol: float = 1e-5) -> bool:
    values_a, values_b = dataclasses.asdict(a), dataclasses.asdict(b)
    return all(math.isclose(values_a[k], values_b[k], rel_tol=rtol, abs_tol=1e-6) for k in values_a)


def _stored_design(data, name: str = "design-store") -> Design:
    return payload.stored_design(name, data)


def _baseline(data) -> Design | None:
    return payload.stored_design("baseline-store", data, required=False)


def _overlays(names) -> tuple[str, ...]:
    return payload.choices("preset-overlays", names, FULL_CAR_PRESETS)


@callback(
    output={
        "figures": [Output(ids.figure(group), "figure") for group in FIGURE_GROUPS],
        "animate": [Output(ids.figure(group), "animate") for group in FIGURE_GROUPS],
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
    page draws the next rate moves itself (assets/live_curves.js). A vehicle slider's move
    that leaves every title and legend as drawn gets the new vehicle's live model alone, and
    the page draws it too. The design store it writes sets off the tables and slider ranges
    (`update_readouts`)."""
    rates = payload.named_values(ids.RATE, rate_ids, rate_values, RATE_FIELDS)
    vehicle = payload.named_values(ids.VEHICLE, vehicle_ids, vehicle_values, VEHICLE_FIELDS)
    baseline, overlays = _baseline(baseline_data), _overlays(overlays)
    previous = payload.stored_design("design-store", shown, required=False)

    def not_applied(message: str) -> dict:
        # The figures stay as drawn, but no longer show what the controls say (a view, baseline
        # or overlay may have changed too): no live model, so the page hands every move to the
        # server until it draws again.
        unchanged = [no_update] * len(FIGURE_GROUPS)
        return {
            "figures": unchanged,
            "animate": unchanged,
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
                "animate": unchanged,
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
        "figures": [built[group] for group in FIGURE_GROUPS],
        "animate": [False] * len(FIGURE_GROUPS),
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


# A rate move, drawn in the page: assets/live_curves.js computes the new curves from the live
# model and patches the figures (drawn by dcc.Graph's animate, traces only), or hands the move
# to the server (`update_plots`) when it cannot draw it as the server would.
clientside_callback(
    ClientsideFunction(namespace="liveCurves", function_name="draw"),
    [Output(ids.figure(group), "figure", allow_duplicate=True) for group in FIGURE_GROUPS],
    [Output(ids.figure(group), "animate", allow_duplicate=True) for group in FIGURE_GROUPS],
    Output(ids.DESIGN, "data", allow_duplicate=True),
    Output(ids.DESIGN_STATUS, "children", allow_duplicate=True),
    Output(ids.DESIGN_STATUS, "className", allow_duplicate=True),
    _control(ids.RATE, "value"),
    Input(ids.LIVE_MODEL, "data"),
    _control(ids.RATE, "id", State),
    _control(ids.VEHICLE, "value", State),
    _control(ids.VEHICLE, "id", State),
    State(ids.SERVER_DRAW, "id"),  # where it hands a move over: set_props, not an output (a loop)
    State(ids.DRAWN_FIGURES, "data"),
    State({"type": ids.FIGURE, "name": ALL}, "figure"),  # the figures shown: their traces' meta ids
    prevent_initial_call=True,
)


# Plumbing, so it runs in the browser: pass the design on once its plots are drawn. dcc.Graph's
# animate draws in an animation frame; whatever the design store set off at once (tables, link,
# road view) would run first and hold the redraw back. The timeout covers a hidden page, which
# runs no animation frames.
clientside_callback(
    """
    function(design) {
        return new Promise(function(resolve) {
            var done = function() { resolve(design); };
            var timeout = setTimeout(done, 200);
            requestAnimationFrame(function() {
                requestAnimationFrame(function() { clearTimeout(timeout); setTimeout(done, 0); });
            });
        });
    }
    """,
    Output(ids.DRAWN_DESIGN, "data"),
    Input(ids.DESIGN, "data"),
    prevent_initial_call=True,
)


COUPLING_FIELDS = tuple(DEFAULT_DESIGN.rates.coupling_limits())
"""The coupling rates, whose slider ranges follow the rates they couple."""
SEAT_FIELDS = tuple(DEFAULT_DESIGN.vehicle.seat_limits())
"""The driver's position, whose slider ranges follow the car's wheelbase and track."""


@callback(
    output={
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
    },
    inputs=[Input(ids.DRAWN_DESIGN, "data")],
    state=[State(ids.BASELINE, "data"), State(ids.PRESET, "value"), *VIEW_STATES],
    prevent_initial_call=True,
)
def update_readouts(design_data, baseline_data, preset, *view_values):
    """What follows from the design drawn: the modes table, derived quantities, the baseline
    summary, the conventional equivalent, and the ranges of the coupling sliders (which follow
    the rates they couple) and of the seat sliders (which follow the car's size). A callback
    of its own, set off once the plots are drawn, so that neither its request nor rendering
    its outputs stands between a slider move and the redraw (`benchmarks/bench_slider_latency.py`)."""
    design, baseline = _stored_design(design_data, ids.DRAWN_DESIGN), _baseline(baseline_data)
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
        "preset_placeholder": f"{preset} (edited)" if edited else no_update,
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
    Output(ids.BASELINE, "data"),
    Input(ids.PIN_BASELINE, "n_clicks"),
    State(ids.DESIGN, "data"),
    prevent_initial_call=True,
)
def pin_baseline(_clicks, design_data):
    return _stored_design(design_data).to_dict()


@callback(
    Output(ids.BASELINE, "data", allow_duplicate=True), Input(ids.CLEAR_BASELINE, "n_clicks"), prevent_initial_call=True
)
def clear_baseline(_clicks):
    return None


PENDING_SOURCES = ("preset", "reset", "upload", "link", "conventional")


def pending_design(design: Design, source: str, view: View | None = None) -> dict:
    return {"design": design.to_dict(), "source": source, "view": dataclasses.asdict(view) if view else None}


@callback(
    Output(ids.PENDING_DESIGN, "data"),
    Output(ids.PRESET, "value"),
    Input(ids.PRESET, "value"),
    Input(ids.RESET, "n_clicks"),
    prevent_initial_call=True,
)
def load_named_design(name, _reset_clicks):
    """Load a preset chosen in the menu, or, on Reset, the default design in the default view.
    One callback, so that Reset showing "sedan" in the menu does not load the preset again over
    the view it resets."""
    if ctx.triggered_id == ids.RESET:
        return pending_design(DEFAULT_DESIGN, "reset", View()), DEFAULT_PRESET
    if name is None:  # the menu cleared because the design was edited (update_readouts)
        raise PreventUpdate
    name = payload.choice("preset-menu", name, FULL_CAR_PRESETS)
    return pending_design(Design.from_preset(FULL_CAR_PRESETS[name]), "preset"), no_update


@callback(
    Output(ids.PENDING_DESIGN, "data", allow_duplicate=True),
    Output(ids.LOAD_MESSAGE, "children"),
    Output(ids.LOAD_MESSAGE, "className"),
    Input(ids.UPLOAD, "contents"),
    State(ids.UPLOAD, "filename"),
    prevent_initial_call=True,
)
def upload_design(contents, filename):
    """Read an uploaded design file; a bad one is reported and changes nothing."""
    contents, filename = payload.text("design-upload", contents), payload.text("the file name", filename)
    if not contents:
        raise PreventUpdate
    try:
        _header, _, encoded = contents.partition(",")
        design = design_from_json(base64.b64decode(encoded, validate=True))
    except (DesignFormatError, ValueError, binascii.Error) as error:
        return no_update, f"Could not load {filename!s}: {error}. The design is unchanged.", "load-message error"
    return pending_design(design, "upload"), f"Loaded {filename}.", "load-message ok"


@callback(
    Output(ids.PENDING_DESIGN, "data", allow_duplicate=True),
    _control(ids.CONVENTIONAL, "value"),
    _control(ids.CONVENTIONAL, "id", State),
    _control(ids.VEHICLE, "value", State),
    _control(ids.VEHICLE, "id", State),
    _control(ids.RATE, "value", State),
    _control(ids.RATE, "id", State),
    prevent_initial_call=True,
)
def apply_conventional(values, control_ids, vehicle_values, vehicle_ids, rate_values, rate_ids):
    """Conventional parameters set the modal rates; absolute damping and the vehicle stay as
    the controls hold them (not the design store, which lags while the server redraws a
    vehicle change, and behind a preset the controls have just taken)."""
    named = payload.named_values(ids.CONVENTIONAL, control_ids, values, CONVENTIONAL_FIELDS)
    vehicle = payload.named_values(ids.VEHICLE, vehicle_ids, vehicle_values, VEHICLE_FIELDS)
    held = payload.named_values(ids.RATE, rate_ids, rate_values, RATE_FIELDS)
    try:
        current = Design.from_values(vehicle, held)
        conventional = vm.ConventionalSuspension(**named)
        rates = conventional.to_suspension(current.vehicle).to_modal_rates()
    except ValueError:  # the controls hold no design yet (a value out of range): nothing to set
        raise PreventUpdate from None
    absolute = {
        k: getattr(current.rates, k)
        for k in ("heave_absolute_damping", "pitch_absolute_damping", "roll_absolute_damping")
    }
    design = Design(current.vehicle, dataclasses.replace(rates, **absolute))
    if _same_rates(design.rates, current.rates):
        raise PreventUpdate  # the controls already hold this design (it was just loaded)
    return pending_design(design, "conventional")


@callback(
    _control(ids.RATE, "value", Output),
    _control(ids.RATE, "min", Output),
    _control(ids.RATE, "max", Output),
    _control(ids.VEHICLE, "value", Output),
    _control(ids.VEHICLE, "min", Output),
    _control(ids.VEHICLE, "max", Output),
    _control(ids.CONVENTIONAL, "value", Output),
    *[Output(i.component_id, i.component_property) for i in VIEW_INPUTS],
    Input(ids.PENDING_DESIGN, "data"),
    _control(ids.RATE, "id", State),
    _control(ids.VEHICLE, "id", State),
    _control(ids.CONVENTIONAL, "id", State),
    prevent_initial_call=True,
)
def load_design(pending, rate_ids, vehicle_ids, conventional_ids):
    """Move a pending design (and view) into the controls, widening slider ranges to fit."""
    if not pending:
        raise PreventUpdate
    if not isinstance(pending, dict) or pending.keys() != {"design", "source", "view"}:
        raise payload.BadRequestPayload("pending-design-store does not hold a pending design")
    source = payload.choice("the pending design's source", pending["source"], PENDING_SOURCES)
    design = _stored_design(pending["design"], "pending-design-store")
    view = payload.stored_view(pending["view"])
    payload.control_names(ids.RATE, rate_ids, RATE_FIELDS)
    payload.control_names(ids.VEHICLE, vehicle_ids, VEHICLE_FIELDS)
    payload.control_names(ids.CONVENTIONAL, conventional_ids, CONVENTIONAL_FIELDS)
    rates, vehicle = dataclasses.asdict(design.rates), dataclasses.asdict(design.vehicle)
    bounds, vehicle_ranges = rate_bounds(design.rates), vehicle_bounds(design.vehicle)
    conventional = conventional_values(design) if source != "conventional" else None
    # The conventional sliders keep the vehicle: leaving its controls alone leaves the move to
    # the page, which draws rate changes itself (a changed vehicle has the server redraw).
    unchanged_vehicle = [no_update] * len(vehicle_ids) if source == "conventional" else None
    return (
        [rates[i["name"]] for i in rate_ids],
        [bounds[i["name"]][0] for i in rate_ids],
        [bounds[i["name"]][1] for i in rate_ids],
        unchanged_vehicle or [vehicle[i["name"]] for i in vehicle_ids],
        unchanged_vehicle or [vehicle_ranges[i["name"]][0] for i in vehicle_ids],
        unchanged_vehicle or [vehicle_ranges[i["name"]][1] for i in vehicle_ids],
        [conventional[i["name"]] for i in conventional_ids] if conventional else [no_update] * len(conventional_ids),
        *(view_to_controls(view) if view else [no_update] * len(VIEW_INPUTS)),
    )


# A pure view update, so it runs in the browser: the address bar shows the design's query.
# Replacing the history entry (not pushing one, as writing dcc.Location's search does) keeps
# Back from stepping through every slider position, and sets off no server callback.
clientside_callback(
    """
    function(search) {
        if (search && window.location.search !== search) {
            window.history.replaceState(window.history.state, "", search);
        }
    }
    """,
    Input(ids.ADDRESS_QUERY, "data"),
    prevent_initial_call=True,
)


def _download_view(view_values: tuple) -> View:
    if len(view_values) != len(VIEW_INPUTS):
        raise payload.BadRequestPayload("the view controls are missing")
    try:
        return view_from_controls(*view_values)
    except ValueError:  # a frequency range that shows nothing: nothing to export
        raise PreventUpdate from None


def _csv_download(text: str, filename: str) -> dict:
    return {"content": text, "filename": filename, "type": "text/csv"}


@callback(
    Output(ids.DOWNLOAD_CSV, "data"),
    Input(ids.DOWNLOAD_CSV_BUTTON, "n_clicks"),
    State(ids.DESIGN, "data"),
    State(ids.BASELINE, "data"),
    State(ids.OVERLAYS, "value"),
    *VIEW_STATES,
    prevent_initial_call=True,
)
def download_csv(_clicks, design_data, baseline_data, overlays, *view_values):
    """The full car's designs compared: current, baseline and overlays (components/export.py)."""
    view = _download_view(view_values)
    design, baseline, overlays = _stored_design(design_data), _baseline(baseline_data), _overlays(overlays)
    designs = [
        full_car_compared("current", "current design", design, view),
        *([full_car_compared("baseline", "pinned baseline", baseline, view)] if baseline else []),
        *(full_car_compared(name, "overlay", Design.from_preset(FULL_CAR_PRESETS[name]), view) for name in overlays),
    ]
    fraction = view.tire_load_unit == "fraction"
    title = f"full car, road {view.input_mode} input, tire loads {'per static load' if fraction else 'in N'}"
    text = comparison_csv(title, [figure_spec(group, view) for group in FIGURE_GROUPS], designs)
    return _csv_download(text, f"ride-lab_curves_{view.input_mode}-input.csv")


@callback(
    Output(ids.DOWNLOAD_JSON, "data"),
    Input(ids.DOWNLOAD_JSON_BUTTON, "n_clicks"),
    State(ids.DESIGN, "data"),
    prevent_initial_call=True,
)
def download_json(_clicks, design_data):
    return {
        "content": design_to_json(_stored_design(design_data)),
        "filename": "ride-lab_design.json",
        "type": "application/json",
    }


QUARTER_VIEW_INPUTS = [
    Input(ids.QUARTER_SCALE, "value"),
    Input(ids.QUARTER_SHOW_PHASE, "value"),
    Input(ids.QUARTER_FREQ_RANGE, "value"),
]
QUARTER_STATES = [
    _control(ids.QUARTER, "value", State),
    _control(ids.QUARTER, "id", State),
    State(ids.QUARTER_BASELINE, "data"),
    State(ids.QUARTER_OVERLAYS, "value"),
    *(State(i.component_id, i.component_property) for i in QUARTER_VIEW_INPUTS),
]


def quarter_view(scale, phase, freq_range) -> View:
    """The quarter-car tab's own view: the road's displacement is its one input."""
    return view_from_controls("heave", scale, phase, freq_range, "N")


def _quarter_car(values, control_ids) -> vm.QuarterCar:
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


def _quarter_state(values, control_ids, baseline_data, overlays, scale, phase, freq_range) -> QuarterCarReport:
    """The quarter-car tab as it stands (`QUARTER_STATES`), for a download; `ValueError` for a
    box out of range or a band that shows nothing."""
    baseline, overlays = stored_quarter_baseline(baseline_data), chosen_quarter_overlays(overlays)
    return QuarterCarReport(
        _quarter_car(values, control_ids), quarter_view(scale, phase, freq_range), baseline, overlays
    )


ROAD_STATES = [State(ids.ROAD_CLASS, "value"), State(ids.ROAD_SPEED, "value"), State(ids.ROAD_COHERENCE, "value")]


def _report_road(road_class, speed_kmh, coherence) -> tuple[vm.Road | None, str]:
    """The road of the road tab's settings, or None and why the report has no road results."""
    road_class = payload.choice("road-class", road_class, vm.ROAD_CLASSES)
    coherence = payload.choice("road-coherence", coherence, vm.COHERENCE_MODELS)
    speed = payload.number_or_empty("road-speed-kmh", speed_kmh)
    if speed is None:
        return None, "the road tab's speed box is empty."
    try:
        return make_road(road_class, speed, coherence), ""
    except ValueError as error:
        return None, f"the road tab's settings are not applied ({error})."


@callback(
    Output(ids.DOWNLOAD_REPORT, "data"),
    Input(ids.DOWNLOAD_REPORT_BUTTON, "n_clicks"),
    State(ids.DESIGN, "data"),
    State(ids.BASELINE, "data"),
    State(ids.OVERLAYS, "value"),
    *VIEW_STATES,
    *ROAD_STATES,
    *QUARTER_STATES,
    prevent_initial_call=True,
)
def download_report(_clicks, design_data, baseline_data, overlays, *values):
    """The report of the page as it is: the full car in its view, the road tab's road, the quarter car."""
    n_view, n_road = len(VIEW_INPUTS), len(ROAD_STATES)
    view = _download_view(values[:n_view])
    road, road_problem = _report_road(*values[n_view : n_view + n_road])
    try:
        quarter, quarter_problem = _quarter_state(*values[n_view + n_road :]), ""
    except ValueError as error:
        quarter, quarter_problem = None, f"the quarter-car tab's settings are not applied ({error})."
    design, baseline, overlays = _stored_design(design_data), _baseline(baseline_data), _overlays(overlays)
    figures = full_car_figures(design, view, baseline, overlays)
    report = html_report(
        design,
        full_car_results(design, view.f_min_hz, view.f_max_hz),
        [figures[group] for group in FIGURE_GROUPS],
        baseline=baseline,
        overlays=overlays,
        presets={name: Design.from_preset(p) for name, p in FULL_CAR_PRESETS.items()},
        road=road,
        road_problem=road_problem,
        quarter=quarter,
        quarter_presets={name: p.quarter_car for name, p in QUARTER_CAR_PRESETS.items()},
        quarter_problem=quarter_problem,
    )
    return {"content": report, "filename": "ride-lab_report.html", "type": "text/html"}


EXPORTED_GRAPHS = [{"type": ids.FIGURE, "name": ALL}, ids.QUARTER_FIGURE, ids.TRADEOFF_FIGURE, ids.ROAD_SPECTRA]
"""Every graph of the page (`graph_config` configures them all)."""

# A pure view toggle, so it runs in the browser: the modebar camera of every graph exports PNG
# or SVG. dcc.Graph re-plots when its figure changes, not its config: the new config is kept
# in its props (for a graph drawn later, or drawn again) and handed to each graph already
# drawn with Plotly.react, plotly.js's own way to change the config of a plotted graph.
clientside_callback(
    """
    function(format, figureConfigs) {
        var rest = Array.prototype.slice.call(arguments, 2);
        var outputs = window.dash_clientside.callback_context.outputs_list;
        var configFor = function(config) {
            var options = Object.assign({}, (config || {}).toImageButtonOptions, {format: format});
            return Object.assign({}, config, {toImageButtonOptions: options});
        };
        var domId = function(id) {  // as Dash writes a component id into the page
            return typeof id === "string" ? id : JSON.stringify(id, Object.keys(id).sort());
        };
        var apply = function(output, config) {
            var root = document.getElementById(domId(output.id));
            var gd = root && root.querySelector(".js-plotly-plot");
            if (gd && gd._context && window.Plotly) {  // drawn: the camera reads the config Plotly holds
                var held = gd._context.toImageButtonOptions || {};
                if (held.format !== format) {
                    var plottedConfig = Object.assign({}, config, {typesetMath: gd._context.typesetMath});
                    Plotly.react(gd, gd.data, gd.layout, plottedConfig);
                }
            }
            return config;
        };
        var figures = figureConfigs.map(function(config, k) { return apply(outputs[0][k], configFor(config)); });
        return [figures].concat(rest.map(function(config, k) { return apply(outputs[k + 1], configFor(config)); }));
    }
    """,
    [Output(graph, "config") for graph in EXPORTED_GRAPHS],
    Input(ids.EXPORT_FORMAT, "value"),
    [State(graph, "config") for graph in EXPORTED_GRAPHS],
    prevent_initial_call=True,
)


# Plumbing, so it runs in the browser: while the quarter-car tab is open, the action bar's
# full-car actions are hidden (the tab has its own baseline and CSV), so that none of them
# seems to act on the quarter car.
clientside_callback(
    """
    function(tab) {
        var style = tab === "quarter" ? {display: "none"} : {};
        return Array.prototype.slice.call(window.dash_clientside.callback_context.outputs_list).map(function() {
            return style;
        });
    }
    """,
    [Output(action, "style") for action in ids.FULL_CAR_ACTIONS],
    Input(ids.TABS, "value"),
)


# --- the quarter-car tab -------------------------------------------------------------------


@callback(
    Output(ids.QUARTER_FIGURE, "figure"),
    Output(ids.QUARTER_MODES, "children"),
    Output(ids.QUARTER_BASELINE_NOTE, "children"),
    _control(ids.QUARTER, "value"),
    Input(ids.QUARTER_OVERLAYS, "value"),
    Input(ids.QUARTER_BASELINE, "data"),
    *QUARTER_VIEW_INPUTS,
    _control(ids.QUARTER, "id", State),
    prevent_initial_call=True,
)
def update_quarter_car(values, overlays, baseline_data, scale, phase, freq_range, control_ids):
    """The quarter car's figure in the tab's own view, with its own baseline, and its modes."""
    overlays, baseline = chosen_quarter_overlays(overlays), stored_quarter_baseline(baseline_data)
    try:
        car, view = _quarter_car(values, control_ids), quarter_view(scale, phase, freq_range)
    except ValueError:
        raise PreventUpdate from None
    figure = quarter_car_figure(car, view, overlays, baseline)
    return figure, quarter_modes_table(car), quarter_baseline_note(car, baseline)


@callback(
    Output(ids.QUARTER_BASELINE, "data"),
    Input(ids.QUARTER_PIN_BASELINE, "n_clicks"),
    _control(ids.QUARTER, "value", State),
    _control(ids.QUARTER, "id", State),
    prevent_initial_call=True,
)
def pin_quarter_baseline(_clicks, values, control_ids):
    try:
        return dataclasses.asdict(_quarter_car(values, control_ids))
    except ValueError:  # a box out of range: nothing to pin
        raise PreventUpdate from None


@callback(
    Output(ids.QUARTER_BASELINE, "data", allow_duplicate=True),
    Input(ids.QUARTER_CLEAR_BASELINE, "n_clicks"),
    prevent_initial_call=True,
)
def clear_quarter_baseline(_clicks):
    return None


@callback(
    Output(ids.QUARTER_DOWNLOAD_CSV, "data"),
    Input(ids.QUARTER_DOWNLOAD_CSV_BUTTON, "n_clicks"),
    *QUARTER_STATES,
    prevent_initial_call=True,
)
def download_quarter_csv(_clicks, *values):
    """The quarter car's curves compared: the car, its baseline and overlays (components/export.py)."""
    try:
        quarter = _quarter_state(*values)
    except ValueError:  # nothing to export
        raise PreventUpdate from None
    designs = [
        quarter_car_compared("current", "current quarter car", quarter.car, quarter.view),
        *(
            [quarter_car_compared("baseline", "pinned baseline", quarter.baseline, quarter.view)]
            if quarter.baseline
            else []
        ),
        *(
            quarter_car_compared(name, "overlay", QUARTER_CAR_PRESETS[name].quarter_car, quarter.view)
            for name in quarter.overlays
        ),
    ]
    text = comparison_csv("quarter car, road displacement input", [QUARTER_CAR_SPEC], designs)
    return _csv_download(text, "ride-lab_quarter-car_curves.csv")


@callback(
    _control(ids.QUARTER, "value", Output),
    Input(ids.QUARTER_PRESET, "value"),
    _control(ids.QUARTER, "id", State),
    prevent_initial_call=True,
)
def apply_quarter_preset(name, control_ids):
    name = payload.choice("quarter-preset-menu", name, QUARTER_CAR_PRESETS)
    payload.control_names(ids.QUARTER, control_ids, QUARTER_FIELDS)
    values = dataclasses.asdict(QUARTER_CAR_PRESETS[name].quarter_car)
    return [values[i["name"]] for i in control_ids]
