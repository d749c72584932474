"""Pictures for slides: every plot of the open tab in one zip, with the design beside them,
and the modebar camera's picture; both 16:9, each standing alone in a lecture: its subtitle
names the design, the baseline drawn beside it (and on the time tab the event), no panel is
empty, and the files are named by tab and design.

The server says what goes on the slides (the figures, exactly as it draws them, the names and
the design's file); the page makes the pictures and the zip (assets/slides.js: a slide-sized
copy of each figure with larger fonts and lines, never the figure on screen; the zip written by
the vendored fflate, assets/vendor/README.md).

    zip button    --> prepare_slide_deck --\
                                            +--> EXPORT_READY --> slides.export (browser)
    camera click  --> EXPORT_REQUEST  --> name_slide --/
"""

from __future__ import annotations

import dataclasses
import json
import re

import numpy as np
import plotly.io.json
from dash import ClientsideFunction, Input, Output, State, callback, clientside_callback
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.full_car.callbacks import chosen_overlays, edited_name, preset_of, stored_baseline
from components.full_car.layout import full_car_figures
from components.full_car.settings import FULL_CAR_PRESETS
from components.page import ids, payload
from components.page.design import RATE_FIELDS, Design, design_to_json
from components.page.downloads import QUARTER_STATES, ROAD_STATES, quarter_state
from components.page.graphs import IMAGE_FORMATS, slide_options
from components.page.inputs import VIEW_STATES, design_in_store, view_from_controls
from components.page.tabs import BY_ID, FULL, QUARTER_CAR, ROAD, TAB_IDS, TIME
from components.quarter_car.settings import QUARTER_CAR_PRESETS
from components.quarter_car.tab import quarter_car_figure
from components.road.callbacks import road_of_controls
from components.road.layout import road_outputs
from components.time.figures import TIME_FIGURES
from components.time.runs import linear_runs, semi_active_run
from components.time.settings import EVENT_KINDS
from components.time.tab import SETTING_STATES, setting_errors, settings_of_controls, time_outputs

NAME_STATES = [State(ids.PRESET, "placeholder"), State(ids.BASELINE, "data")]
"""What names the design on a slide as the page does: the preset menu, and the baseline pinned."""


def design_label(design: Design, menu_placeholder=None) -> str:
    """The design as the page names it: its preset, the preset it was loaded from and then
    edited (as the preset menu says), or none."""
    preset = preset_of(design)
    if preset:
        return preset
    edited = [edited_name(name) for name in FULL_CAR_PRESETS]
    return menu_placeholder if menu_placeholder in edited else "custom (no preset)"


def quarter_car_label(car: vm.QuarterCar) -> str:
    for name, preset in QUARTER_CAR_PRESETS.items():
        if preset.quarter_car == car:
            return name
    return "custom (no preset)"


def caption(label: str, baseline_label: str | None = None, *more: str, what: str = "design") -> str:
    """A slide's subtitle: the design (or quarter car), the baseline drawn beside it, and what
    else sets the plots."""
    parts = [f"{what}: {label}", *([f"baseline: {baseline_label}"] if baseline_label else []), *more]
    return " · ".join(parts)


def design_caption(design: Design, menu_placeholder, baseline: Design | None, *more: str) -> str:
    return caption(design_label(design, menu_placeholder), baseline and design_label(baseline), *more)


def quarter_caption(shown) -> str:
    baseline = shown.baseline and quarter_car_label(shown.baseline)
    return caption(quarter_car_label(shown.car), baseline, what="quarter car")


def file_stem(tab: str, label: str) -> str:
    """The start of every file name of a tab's slides: the tab and the design, so that the
    files of several zips unpacked in one folder say what they are and never collide."""
    return f"ride-lab_{tab}_{re.sub(r'[^a-z0-9]+', '-', label.lower()).strip('-')}"


def _format(value) -> str:
    return payload.choice("export-format", value, IMAGE_FORMATS)


def _plain(figure) -> dict:
    """A figure as JSON-ready data (a go.Figure, or a dict that may hold numpy arrays)."""
    return json.loads(plotly.io.json.to_json_plotly(figure))


def event_caption(settings) -> str:
    return f"{EVENT_KINDS[settings.event][0]} at {settings.speed_kmh:g} km/h"


def _drives_nothing(runs: dict, name: str) -> bool:
    """Whether every line of time figure `name` is exactly zero in every run (the actuator of
    cars that have none)."""
    _title, _columns, panels = TIME_FIGURES[name]
    return all(not np.any(r[c]) for r in runs.values() for p in panels for c, _label, _f in p.lines)


def time_slide_figures(
    design: Design, baseline: Design | None, values, control_ids, box_texts=(), box_ids=()
) -> tuple[dict, str]:
    """(figures by name, the event's caption) of the time tab as it stands, the semi-active
    run computed if the tab asks for it; without the actuator plot of cars with no actuator
    and the semi-active dampers' plot without a semi-active run (both would be empty).
    ValueError for a setting the tab cannot apply."""
    errors = setting_errors(values, control_ids, design.vehicle, box_texts, box_ids)
    if errors:
        raise ValueError("; ".join(str(error) for error in errors))
    settings = settings_of_controls(values, control_ids, box_texts, box_ids)
    spec = settings.run_spec(design.vehicle)
    runs = linear_runs(design, baseline, spec)
    if spec.semi_active is not None:
        runs["semi"] = semi_active_run(design, spec)
    figures, _table, _frames = time_outputs({"current": design}, runs, settings, "current", None)
    if "semi" not in runs:
        del figures["force_velocity"]
    if _drives_nothing(runs, "actuator"):
        del figures["actuator"]
    return figures, event_caption(settings)


@callback(
    output=Output(ids.EXPORT_READY, "data"),
    inputs={"_clicks": Input(ids.SLIDES_BUTTON, "n_clicks")},
    state={
        "tab": State(ids.TABS, "value"),
        "image_format": State(ids.EXPORT_FORMAT, "value"),
        "design": State(ids.DESIGN, "data"),
        "names": NAME_STATES,
        "overlays": State(ids.OVERLAYS, "value"),
        "view": VIEW_STATES,
        "road": ROAD_STATES,
        "parameter": State(ids.TRADEOFF_PARAMETER, "value"),
        "quarter": QUARTER_STATES,
        "time": SETTING_STATES,
    },
    prevent_initial_call=True,
)
def prepare_slide_deck(_clicks, tab, image_format, design, names, overlays, view, road, parameter, quarter, time):
    """Every plot of the open tab as the server draws it (no empty panel), with the design's
    file, the slides' caption and the files' names."""
    tab = payload.choice("view-tabs", tab, TAB_IDS)
    menu_placeholder, baseline = payload.text("preset-menu", names[0]), stored_baseline(names[1])
    design = design_in_store(design)
    more = ()
    if BY_ID[tab].car == QUARTER_CAR:
        try:
            shown = quarter_state(*quarter)
        except ValueError as error:
            return {"error": f"No slides: the quarter-car tab's settings are not applied ({error})."}
        figures = {"quarter-car": quarter_car_figure(shown.car, shown.view, shown.overlays, shown.baseline)}
        stem = file_stem(tab, quarter_car_label(shown.car))
        files = {f"{stem}_quarter-car.json": json.dumps(dataclasses.asdict(shown.car), indent=2)}
        name = quarter_caption(shown)
    else:
        if tab == FULL:
            try:
                shown_view = view_from_controls(*view)
            except ValueError as error:
                return {"error": f"No slides: the view is not applied ({error})."}
            figures = full_car_figures(design, shown_view, baseline, chosen_overlays(overlays), leave_out_empty=True)
        elif tab == ROAD:
            try:
                chosen_road = road_of_controls(*road)
            except (TypeError, ValueError) as error:
                return {"error": f"No slides: the road tab's settings are not applied ({error})."}
            parameter = payload.choice("tradeoff-parameter", parameter, RATE_FIELDS)
            _card, spectra, tradeoff, _status = road_outputs(design, baseline, chosen_road, parameter)
            figures = {"tradeoff": tradeoff, "road-spectra": spectra}
        else:
            try:
                figures, event = time_slide_figures(design, baseline, *time)
            except ValueError as error:  # a SettingError too
                return {"error": f"No slides: the time tab's settings are not applied ({error})."}
            except vm.UnstableDesignError as error:
                return {"error": f"No slides: no time response ({error})."}
            more = (event,)
        stem = file_stem(tab, design_label(design, menu_placeholder))
        files = {f"{stem}_design.json": design_to_json(design)}
        name = design_caption(design, menu_placeholder, baseline, *more)
    return {
        "kind": "deck",
        "format": _format(image_format),
        "slide": slide_options(),
        "name": name,
        "figures": {f"{stem}_{key.replace('_', '-')}": _plain(figure) for key, figure in figures.items()},
        "files": files,
        "filename": f"{stem}_slides.zip",
    }


@callback(
    Output(ids.EXPORT_READY, "data", allow_duplicate=True),
    Input(ids.EXPORT_REQUEST, "data"),
    State(ids.TABS, "value"),
    State(ids.DESIGN, "data"),
    *NAME_STATES,
    *QUARTER_STATES,
    *SETTING_STATES,
    prevent_initial_call=True,
)
def name_slide(request, tab, design, menu_placeholder, baseline, *tab_states):
    """A camera's picture (assets/slides.js asks, naming its graph): its caption, as the zip's."""
    if request is None:  # the store as the page starts
        raise PreventUpdate
    if not isinstance(request, dict) or not isinstance(request.get("graph"), str) or len(request["graph"]) > 200:
        raise payload.BadRequestPayload("export-request-store does not name a graph")
    tab = payload.choice("view-tabs", tab, TAB_IDS)
    quarter, time_states = tab_states[: len(QUARTER_STATES)], tab_states[len(QUARTER_STATES) :]
    if BY_ID[tab].car == QUARTER_CAR:
        try:
            name = quarter_caption(quarter_state(*quarter))
        except ValueError:
            name = "quarter car: settings not applied"
        return {"kind": "camera", "graph": request["graph"], "name": name}
    design, menu_placeholder = design_in_store(design), payload.text("preset-menu", menu_placeholder)
    more = ()
    if tab == TIME and not setting_errors(*time_states[:2], design.vehicle, *time_states[2:]):
        more = (event_caption(settings_of_controls(*time_states)),)
    name = design_caption(design, menu_placeholder, stored_baseline(baseline), *more)
    return {"kind": "camera", "graph": request["graph"], "name": name}


# export_slides: in the browser (assets/slides.js): the pictures, the zip and the download.
clientside_callback(
    ClientsideFunction(namespace="slides", function_name="export"),
    Output(ids.EXPORT_DONE, "data"),
    Input(ids.EXPORT_READY, "data"),
    prevent_initial_call=True,
)
