"""The time-response tab: the car on a road event in time (layout and callbacks).

The current design, the pinned baseline and the semi-active variant on one event: the
linear runs are drawn at once (`update_time_view`); the semi-active run, nonlinear and slower,
follows (`draw_semi_active`), the page saying meanwhile that it is on its way. The car
picture's frames go to the page once per redraw, and the player (assets/time_player.js) runs
them in step with the plots' time cursor with no request. docs/data-flow.md has the stores.
"""

from __future__ import annotations

import time
from typing import Any

from dash import ALL, ClientsideFunction, Input, Output, State, callback, clientside_callback, dcc, html, no_update
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.page import ids, payload
from components.page.design import Design
from components.page.graphs import TRACE_ONLY_ANIMATION, graph_config
from components.page.tabs import TIME
from components.time import figure_patches
from components.time.figures import (
    RUN_LABELS,
    TIME_FIGURES,
    car_frames,
    force_velocity_figure,
    plot_stride,
    time_figure,
)
from components.time.runs import (
    PROGRESS_AFTER_S,
    expected_semi_active_s,
    linear_runs,
    metrics_table,
    runs_csv,
    semi_active_held,
    semi_active_run,
)
from components.time.settings import (
    CHOICES,
    DEFAULT_SETTINGS,
    EVENT_KINDS,
    NUMBER_CONTROLS,
    SWITCHES,
    SettingError,
    TimeSettings,
)

FIGURE_NAMES = (*TIME_FIGURES, "force_velocity")
EXAGGERATIONS = ("auto", "1", "2", "5", "10", "20", "50")
PLAYBACK_SPEEDS = (("0.1", "0.1×"), ("0.25", "¼×"), ("0.5", "½×"), ("1", "1×"))

CHOICE_LABELS = {
    "event": [(k, label) for k, (label, _cls) in EVENT_KINDS.items()],
    "side": [("both", "both sides"), ("left", "left side"), ("right", "right side")],
    "sweep_mode": [(m, m) for m in vm.MODAL_NAMES],
    "road_class": [(c, f"class {c}") for c in vm.ROAD_CLASSES],
    "sample_rate_hz": [(r, f"{r:g} Hz") for r in CHOICES["sample_rate_hz"]],
    "actuator": [("design", "as designed"), ("limited", "force-limited")],
    "semi_law": [
        ("clipped_skyhook", "clipped skyhook"),
        ("on_off_skyhook", "on/off skyhook"),
        ("groundhook", "groundhook"),
    ],
}
CHOICE_TITLES = {
    "event": "Event",
    "side": "Under",
    "sweep_mode": "Rig mode",
    "road_class": "Road",
    "sample_rate_hz": "Sample rate",
    "actuator": "Actuator",
    "semi_law": "Law",
}
SWITCH_LABELS = {"semi": "draw the semi-active variant", "bump_stop": "bump stops (all runs)"}

GROUPS = (
    ("Event", ("event", "side", "height_mm", "length_m")),
    ("Rig sweep", ("sweep_mode", "sweep_amplitude_mm", "sweep_start_hz", "sweep_end_hz")),
    ("Random road", ("road_class", "road_length_m", "road_number")),
    ("Drive", ("speed_kmh", "duration_s", "sample_rate_hz")),
    ("Actuator (current and baseline)", ("actuator", "limit_front_N", "limit_rear_N")),
    ("Semi-active variant", ("semi", "semi_law", "semi_min_front", "semi_max_front", "semi_min_rear", "semi_max_rear")),
    ("Rattle space", ("bump_stop", "rattle_front_mm", "rattle_rear_mm", "stop_stiffness_kNpm")),
)
"""The tab's controls in boxes, each name a `TimeSettings` field."""
GROUP_EVENTS = {
    "Event": ("bump", "pothole", "step", "ramp", "hump"),
    "Rig sweep": ("sweep",),
    "Random road": ("random",),
}
"""The event groups, shown only for the events they set."""


def box_text(value: float) -> str:
    return f"{value:g}"


def _setting_control(name: str, settings: TimeSettings) -> html.Div:
    value = getattr(settings, name)
    cid = ids.control(ids.TIME, name)
    if name in NUMBER_CONTROLS:
        box = NUMBER_CONTROLS[name]
        widget = dcc.Input(
            id=ids.box(ids.TIME, name),
            type="text",
            inputMode="decimal",
            value=box_text(value),
            # Read when Enter or leaving the box confirms it (`CONFIRMED`). Not debounced:
            # dcc.Input's debounce puts the caret back with a timer, and keys typed faster
            # than it fires go in swapped ("0.52" for "0.25").
            debounce=False,
            autoComplete="off",
            className="param-box time-box",
        )
        label = f"{box.label}" + (f" [{box.unit}]" if box.unit else "")
    elif name in SWITCHES:
        widget = dcc.Checklist(
            id=cid,
            options=[{"label": SWITCH_LABELS[name], "value": "on"}],
            value=["on"] if value else [],
            className="radio",
        )
        label = ""
    else:
        options = [{"label": text, "value": v} for v, text in CHOICE_LABELS[name]]
        widget = dcc.Dropdown(id=cid, options=options, value=value, clearable=False, className="time-menu")
        label = CHOICE_TITLES[name]
    return html.Div(
        className="time-control",
        children=[
            html.Span(label, className="control-label"),
            widget,
            html.Div(id=ids.box_message(ids.TIME, name), className="box-message"),
        ],
    )


def layout(settings: TimeSettings = DEFAULT_SETTINGS) -> html.Div:
    """The tab: its settings, the status, the metrics table, the car picture and its player,
    then the plots. Filled in by `update_time_view` when the tab is opened."""
    groups = [
        html.Fieldset(
            id=ids.time_group(title),
            className="time-group",
            children=[html.Legend(title), *[_setting_control(name, settings) for name in names]],
        )
        for title, names in GROUPS
    ]
    player = html.Div(
        className="time-player",
        children=[
            html.Button("Play", id=ids.TIME_PLAY, className="button primary"),
            html.Button("Pause", id=ids.TIME_PAUSE, className="button"),
            dcc.Input(id=ids.TIME_SCRUB, type="range", min=0, max=1000, step=1, value=0, className="time-scrub"),
            html.Span("0.000 s", id=ids.TIME_CLOCK, className="time-clock"),
            html.Span("speed", className="control-label"),
            dcc.RadioItems(
                id=ids.TIME_PLAYBACK,
                options=[{"label": t, "value": v} for v, t in PLAYBACK_SPEEDS],
                value="0.25",
                inline=True,
                className="radio",
            ),
            html.Span("picture", className="control-label"),
            dcc.RadioItems(
                id=ids.TIME_ANIMATED,
                options=[{"label": RUN_LABELS[r], "value": r} for r in RUN_LABELS],
                value="current",
                inline=True,
                className="radio",
            ),
            html.Span("exaggeration", className="control-label"),
            dcc.Dropdown(
                id=ids.TIME_EXAGGERATION,
                options=[{"label": e if e == "auto" else f"{e}×", "value": e} for e in EXAGGERATIONS],
                value="auto",
                clearable=False,
                className="time-menu",
            ),
        ],
    )
    return html.Div(
        className="time-view",
        children=[
            dcc.Store(id=ids.TIME_DESIGN),
            dcc.Store(id=ids.TIME_FRAMES),
            dcc.Store(id=ids.TIME_SEMI_REQUEST),
            dcc.Store(id=ids.TIME_PLAYER),
            dcc.Store(id=ids.TIME_DRAWN),
            html.Div(className="time-settings", children=groups),
            html.Div(
                className="time-actions",
                children=[
                    html.Button("Time histories CSV", id=ids.TIME_DOWNLOAD_CSV_BUTTON, className="button"),
                    dcc.Download(id=ids.TIME_DOWNLOAD_CSV),
                ],
            ),
            html.Div(id=ids.TIME_STATUS, className="status"),
            html.Div(id=ids.TIME_PROGRESS, className="time-progress", style={"display": "none"}),
            html.Div(
                className="time-top",
                children=[
                    html.Div(id=ids.TIME_METRICS, className="time-metrics-box"),
                    html.Div(
                        [dcc.Graph(id=ids.TIME_CAR, config=graph_config("time-car", size=None)), player],
                        className="time-car-box",
                    ),
                ],
            ),
            html.Div(
                className="time-grid",
                children=[
                    dcc.Graph(
                        id=ids.time_figure(name),
                        config=graph_config(f"time-{name}", size=None),
                        animate=False,
                        animation_options=TRACE_ONLY_ANIMATION,  # for a patch (time/figure_patches.py)
                        className=f"time-figure time-figure-{name}",
                    )
                    for name in FIGURE_NAMES
                ],
            ),
            html.P(
                className="note",
                children=(
                    "The car starts at rest on a level road; the event is 1 m ahead of the front wheels. Linear "
                    "runs are exact for a road linear between samples; the semi-active variant replaces the "
                    "design's skyhook force by a variable damper between its limits (the springs and passive "
                    "dampers stay). The linear model keeps every tire on the road: past the first instant a tire "
                    "load would be negative, the results are not what the car would do."
                ),
            ),
        ],
    )


# --- the settings of the controls -----------------------------------------------------------

SETTING_NAMES = (*NUMBER_CONTROLS, *CHOICES, *SWITCHES)
BOX_TYPE = ids.box_type(ids.TIME)
CONTROLS = ids.control(ids.TIME, ALL)
"""The menus and switches, applied as they are chosen (their "value")."""
BOXES = ids.box(ids.TIME, ALL)
"""The number boxes, applied when Enter or leaving the box confirms them (`CONFIRMED`)."""
CONFIRMED = [Input(BOXES, "n_submit"), Input(BOXES, "n_blur")]
"""What applies a number box: a box's "value" changes with every key."""
SETTING_STATES = [State(CONTROLS, "value"), State(CONTROLS, "id"), State(BOXES, "value"), State(BOXES, "id")]
"""The tab's settings as the page holds them, the arguments of `settings_of_controls`."""


def setting_names(control_ids: Any, complete: bool = True) -> list[str]:
    """The setting names of the time tab's controls and boxes (`CONTROLS`, `BOXES`), each once;
    every setting's if `complete`. `BadRequestPayload` for an id of no control of the tab."""
    if not isinstance(control_ids, list):
        raise payload.BadRequestPayload("the time tab's control ids must be a list")
    names = []
    for control_id in control_ids:
        if (
            not isinstance(control_id, dict)
            or control_id.keys() != {"type", "name"}
            or control_id["type"] not in (ids.TIME, BOX_TYPE)
            or control_id["name"] not in SETTING_NAMES
            or control_id["name"] in names
        ):
            raise payload.BadRequestPayload(f"not the id of a time-tab control: {control_id!r:.80}")
        names.append(control_id["name"])
    if complete and len(names) != len(SETTING_NAMES):
        raise payload.BadRequestPayload(f"the time tab's controls must be {', '.join(SETTING_NAMES)}, each once")
    return names


def _joined(values, control_ids, box_texts, box_ids) -> tuple[list, list]:
    """The menus' and switches' values and ids followed by the boxes' (the page sends them apart)."""
    if not all(isinstance(group, (list, tuple)) for group in (values, control_ids, box_texts, box_ids)):
        raise payload.BadRequestPayload("the time tab's controls are missing")
    return [*values, *box_texts], [*control_ids, *box_ids]


def settings_of_controls(values: list, control_ids: list, box_texts=(), box_ids=()) -> TimeSettings:
    """The tab's settings from its controls (`SETTING_STATES`: the menus' and switches' values
    and ids, then the boxes'); `SettingError` under the control at fault, `BadRequestPayload`
    for what no control sends."""
    values, control_ids = _joined(values, control_ids, box_texts, box_ids)
    names = setting_names(control_ids)
    if len(values) != len(names):
        raise payload.BadRequestPayload("the time tab's controls are missing")
    given = {}
    for name, value in zip(names, values, strict=True):
        if name in NUMBER_CONTROLS:
            given[name] = _number(name, value)
        elif name in SWITCHES:
            given[name] = payload.choices(name, value, ("on",)) == ("on",)
        else:
            allowed = CHOICES[name]
            if name == "sample_rate_hz":
                if isinstance(value, bool) or not isinstance(value, (int, float)) or float(value) not in allowed:
                    raise payload.BadRequestPayload("sample_rate_hz must be one of the menu's rates")
                given[name] = float(value)
            else:
                given[name] = payload.choice(name, value, allowed)
    return TimeSettings(**given)


def _number(name: str, text) -> float:
    box = NUMBER_CONTROLS[name]
    if text is None or (isinstance(text, str) and not text.strip()):
        raise SettingError(name, f"{box.label}: type a number")
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):
        raise payload.BadRequestPayload(f"{name} must be text")
    try:
        value = float(text)
    except ValueError:
        raise SettingError(name, f"{box.label}: {payload_text(text)} is not a number") from None
    if value != value or value in (float("inf"), float("-inf")):
        raise SettingError(name, f"{box.label}: {payload_text(text)} is not a finite number")
    if box.integer:
        if value != int(value):
            raise SettingError(name, f"{box.label} must be a whole number, got {value:g}")
        return int(value)
    return value


def control_values(settings: TimeSettings, control_ids: list) -> list:
    """What each control or box (`control_ids`) shows for `settings`: the inverse of
    `settings_of_controls`."""
    values = settings.to_dict()
    shown = []
    for name in setting_names(control_ids, complete=False):
        value = values[name]
        if name in NUMBER_CONTROLS:
            shown.append(box_text(value))
        elif name in SWITCHES:
            shown.append(["on"] if value else [])
        else:
            shown.append(value)
    return shown


def payload_text(text) -> str:
    shown = str(text)
    return repr(shown if len(shown) <= 20 else shown[:17] + "...")


def setting_errors(
    values: list, control_ids: list, vehicle: vm.Vehicle, box_texts=(), box_ids=()
) -> list[SettingError]:
    """Every control's refusal, not only the first: the settings are checked as the tab runs
    them (`run_spec`), and each control at fault is set to its default and the rest checked
    again, so that two wrong boxes each say what is wrong. Empty when the tab can run them."""
    values, control_ids = _joined(values, control_ids, box_texts, box_ids)
    names = setting_names(control_ids)
    errors: list[SettingError] = []
    while True:
        try:
            settings_of_controls(values, control_ids).run_spec(vehicle)
            return errors
        except SettingError as error:
            if error.control in {e.control for e in errors}:
                return errors  # refused at its default too: a rule between controls, said once
            errors.append(error)
            if error.control not in names:
                return errors
            at = names.index(error.control)
            values[at] = control_values(DEFAULT_SETTINGS, control_ids)[at]


def messages_for(message_ids: list, errors: list[SettingError]) -> list[str]:
    """The message line under each control (`message_ids`, named by setting): its error's,
    empty elsewhere."""
    by_control = {error.control: str(error) for error in errors}
    return [by_control.get(cid["name"], "") for cid in message_ids]


# --- the callbacks --------------------------------------------------------------------------

PASS_ON_QUIET_MS = 150
"""In a drag, the time tab is passed a new design at most this often (and the last one)."""

# pass_on_time_design (docs/data-flow.md):
# Plumbing, so it runs in the browser (assets/page_callbacks.js, with rideLabTime.passOn of
# assets/time_player.js): pass a design
# change on to this tab only while it is open, so that a slider move elsewhere costs no
# simulation. From the design store itself, not the drawn design (which waits for the full-car
# plots, not shown here, and for the drag to pause): a key press redraws the tab at once. The
# tab reads the design itself when it opens.
clientside_callback(
    ClientsideFunction(namespace="page", function_name="passOnTimeDesign"),
    Output(ids.TIME_DESIGN, "data"),
    Input(ids.DESIGN, "data"),
    Input(ids.TABS, "value"),
    Input(ids.BASELINE, "data"),
    State(ids.PAGE_RULES, "data"),
    prevent_initial_call=True,
)

FIGURE_OUTPUTS = [
    *[Output(ids.time_figure(name), "figure", allow_duplicate=True) for name in FIGURE_NAMES],
    *[Output(ids.time_figure(name), "animate", allow_duplicate=True) for name in FIGURE_NAMES],
    Output(ids.TIME_DRAWN, "data", allow_duplicate=True),
]
"""Each figure (whole, or a patch of what changed: time/figure_patches.py), whether dcc.Graph draws it by
animate (a patch) or anew, and the record of what was sent."""


def _exaggeration(value) -> float | None:
    value = payload.choice("time-exaggeration", value, EXAGGERATIONS)
    return None if value == "auto" else float(value)


def time_outputs(
    designs: dict, runs: dict, settings: TimeSettings, animated: str, exaggeration: float | None, drawn=None
):
    """(figures by name, metrics table, frames) of `runs`, the designs by run in `designs`; the
    picture shows the run `animated` if there is one, else the current design. A semi-active
    run the settings ask for and `runs` lack is on its way: its traces are left empty. `drawn`,
    the page's `TIME_DRAWN` store: its axis ranges are kept where they still suit."""
    rattle = runs["current"].rattle_space
    semi_pending = settings.semi and "semi" not in runs
    pending = ("semi",) if semi_pending else ()
    held = figure_patches.held_ranges(drawn)
    figures = {name: time_figure(name, runs, rattle, pending, held.get(name)) for name in TIME_FIGURES}
    figures["force_velocity"] = force_velocity_figure(runs.get("semi"), semi_pending, held.get("force_velocity"))
    role = animated if animated in runs else "current"
    frames = car_frames(designs[role].vehicle, runs[role], role, exaggeration)
    return figures, metrics_table(runs, semi_pending), frames


def figure_outputs(figures: dict, drawn) -> list:
    """The values of `FIGURE_OUTPUTS` that take the page from the figures of record `drawn` (its
    `TIME_DRAWN` store) to `figures`."""
    sent, animate, records = figure_patches.update_all(figures, drawn)
    return [*sent, *animate, records]


def _designs(design: Design, baseline: Design | None) -> dict:
    """The design of each run: the semi-active variant is the current design's."""
    return {"current": design, "semi": design, **({"baseline": baseline} if baseline is not None else {})}


def _drawn_note(runs: dict, event: str) -> str:
    n = runs["current"].time_s.size
    stride = plot_stride(n)
    note = f" Plots show one sample in {stride} of {n}." if stride > 1 else ""
    unphysical = [RUN_LABELS[r] for r, resp in runs.items() if resp.physical_until_s is not None]
    lifted = (
        f" A tire lifts off in: {', '.join(unphysical)} (not physical past the shaded instant)." if unphysical else ""
    )
    return f"The {EVENT_KINDS[event][0]} at {runs['current'].speed * 3.6:g} km/h, {n} samples.{note}{lifted}"


@callback(
    *FIGURE_OUTPUTS,
    Output(ids.TIME_METRICS, "children", allow_duplicate=True),
    Output(ids.TIME_FRAMES, "data", allow_duplicate=True),
    Output(ids.TIME_STATUS, "children", allow_duplicate=True),
    Output(ids.TIME_PROGRESS, "children"),
    Output(ids.TIME_SEMI_REQUEST, "data"),
    Output(ids.box_message(ids.TIME, ALL), "children"),
    State(ids.TABS, "value"),
    State(ids.BASELINE, "data"),
    Input(ids.TIME_DESIGN, "data"),  # the design or the baseline changed, or the tab opened
    Input(CONTROLS, "value"),
    *CONFIRMED,
    Input(ids.TIME_EXAGGERATION, "value"),
    Input(ids.TIME_ANIMATED, "value"),
    *SETTING_STATES[1:],
    State(ids.box_message(ids.TIME, ALL), "id"),
    State(ids.DESIGN, "data"),
    State(ids.TIME_DRAWN, "data"),
    prevent_initial_call=True,
)
def update_time_view(
    tab,
    baseline_data,
    _time_design,
    values,
    _submits,
    _blurs,
    exaggeration,
    animated,
    control_ids,
    box_texts,
    box_ids,
    message_ids,
    design_data,
    drawn,
):
    """Draw the linear runs at once; ask `draw_semi_active` for the semi-active one unless it is
    at hand. A value the tab cannot apply is explained under its control and changes nothing."""
    if payload.text("view-tabs", tab) != TIME:
        raise PreventUpdate
    design = payload.stored_design("design-store", design_data)
    baseline = payload.stored_design("baseline-store", baseline_data, required=False)
    exaggeration = _exaggeration(exaggeration)
    animated = payload.choice("time-animated", animated, RUN_LABELS)
    payload.control_names(ids.box_message(ids.TIME, ALL)["type"], message_ids, SETTING_NAMES)
    nothing = [no_update] * (len(FIGURE_OUTPUTS) + 3)
    errors = setting_errors(values, control_ids, design.vehicle, box_texts, box_ids)
    if errors:
        return *nothing, "", no_update, messages_for(message_ids, errors)
    settings = settings_of_controls(values, control_ids, box_texts, box_ids)
    spec = settings.run_spec(design.vehicle)
    try:
        runs = linear_runs(design, baseline, spec)
    except vm.UnstableDesignError as error:
        return *nothing[:-1], f"No time response: {error}", "", None, messages_for(message_ids, [])
    request, progress = None, ""
    if spec.semi_active is not None:
        if semi_active_held(design, spec):
            runs["semi"] = semi_active_run(design, spec)
        else:
            expected = expected_semi_active_s(spec)
            request = {
                "design": design.to_dict(),
                "baseline": baseline_data,
                "settings": settings.to_dict(),
                "exaggeration": exaggeration,
                "animated": animated,
            }
            progress = _progress(expected)
    figures, table, frames = time_outputs(_designs(design, baseline), runs, settings, animated, exaggeration, drawn)
    status = _drawn_note(runs, settings.event)
    if request is not None:
        status += " Computing the semi-active variant…"
    return *figure_outputs(figures, drawn), table, frames, status, progress, request, messages_for(message_ids, [])


def _progress(expected_s: float) -> list:
    """What the page shows while the semi-active run computes: its expected time, and a moving
    bar if that is over `PROGRESS_AFTER_S`."""
    children = [html.Span(f"Semi-active variant (nonlinear, integrated step by step): about {expected_s:.1f} s…")]
    if expected_s > PROGRESS_AFTER_S:
        children.append(html.Div(className="time-progress-bar", children=html.Div(className="time-progress-fill")))
    return children


@callback(
    *FIGURE_OUTPUTS,
    Output(ids.TIME_METRICS, "children", allow_duplicate=True),
    Output(ids.TIME_FRAMES, "data", allow_duplicate=True),
    Output(ids.TIME_STATUS, "children", allow_duplicate=True),
    Input(ids.TIME_SEMI_REQUEST, "data"),
    State(ids.TIME_DRAWN, "data"),
    running=[(Output(ids.TIME_PROGRESS, "style"), {"display": "block"}, {"display": "none"})],
    prevent_initial_call=True,
)
def draw_semi_active(request, drawn):
    """The semi-active run drawn beside the linear ones once it is computed (a patch of its
    traces, the linear ones left as drawn)."""
    if request is None:
        raise PreventUpdate
    if not isinstance(request, dict) or set(request) != {"design", "baseline", "settings", "exaggeration", "animated"}:
        raise payload.BadRequestPayload("time-semi-request is not a request of this page")
    design = payload.stored_design("time-semi-request design", request["design"])
    baseline = payload.stored_design("time-semi-request baseline", request["baseline"], required=False)
    exaggeration = request["exaggeration"]
    if exaggeration is not None:
        exaggeration = _exaggeration(box_text(payload.number_or_empty("exaggeration", exaggeration)))
    animated = payload.choice("time-animated", request["animated"], RUN_LABELS)
    try:
        settings = TimeSettings.from_dict(request["settings"])
        spec = settings.run_spec(design.vehicle)
    except (SettingError, TypeError) as error:
        raise payload.BadRequestPayload(f"time-semi-request settings: {error}") from None
    started = time.perf_counter()
    runs = linear_runs(design, baseline, spec)
    runs["semi"] = semi_active_run(design, spec)
    took = time.perf_counter() - started
    figures, table, frames = time_outputs(_designs(design, baseline), runs, settings, animated, exaggeration, drawn)
    status = _drawn_note(runs, settings.event) + f" Semi-active variant computed in {took:.2f} s."
    # The picture shows another run than the semi-active one: its frames are as sent.
    frames = frames if frames["role"] == "semi" else no_update
    return *figure_outputs(figures, drawn), table, frames, status


# show_event_groups:
# A pure view toggle, so it runs in the browser: only the boxes of the chosen event are shown.
clientside_callback(
    ClientsideFunction(namespace="page", function_name="showEventGroups"),
    [Output(ids.time_group(title), "style") for title in GROUP_EVENTS],
    Input(ids.control(ids.TIME, "event"), "value"),
    State(ids.PAGE_RULES, "data"),
)

# time_player_load, time_player_controls: the player (assets/time_player.js) takes the frames
# when they change, and the buttons, scrub bar and speed as they are used: all in the page.
clientside_callback(
    ClientsideFunction(namespace="timePlayer", function_name="load"),
    Output(ids.TIME_CAR, "figure"),
    Input(ids.TIME_FRAMES, "data"),
    prevent_initial_call=True,
)
clientside_callback(
    ClientsideFunction(namespace="timePlayer", function_name="command"),
    Output(ids.TIME_PLAYER, "data"),
    Input(ids.TIME_PLAY, "n_clicks"),
    Input(ids.TIME_PAUSE, "n_clicks"),
    Input(ids.TIME_PLAYBACK, "value"),
)


@callback(
    Output(ids.TIME_DOWNLOAD_CSV, "data"),
    Input(ids.TIME_DOWNLOAD_CSV_BUTTON, "n_clicks"),
    *SETTING_STATES,
    State(ids.DESIGN, "data"),
    State(ids.BASELINE, "data"),
    prevent_initial_call=True,
)
def download_time_csv(_clicks, values, control_ids, box_texts, box_ids, design_data, baseline_data):
    """The time histories of the runs drawn, one tidy CSV (time/runs.py `runs_csv`)."""
    design = payload.stored_design("design-store", design_data)
    baseline = payload.stored_design("baseline-store", baseline_data, required=False)
    try:
        settings = settings_of_controls(values, control_ids, box_texts, box_ids)
        spec = settings.run_spec(design.vehicle)
        runs = linear_runs(design, baseline, spec)
    except (SettingError, vm.UnstableDesignError):
        raise PreventUpdate from None
    if spec.semi_active is not None:
        runs["semi"] = semi_active_run(design, spec)
    title = f"{EVENT_KINDS[settings.event][0]} at {settings.speed_kmh:g} km/h"
    return {"content": runs_csv(runs, title), "filename": f"ride-lab_time_{settings.event}.csv", "type": "text/csv"}
