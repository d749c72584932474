"""Pictures for slides: every plot of the open tab in one zip, with the design beside them,
and the modebar camera's picture; both 16:9, with the design's name in the title.

The server says what goes on the slides (the figures, exactly as it draws them, the design's
name and its file); the page makes the pictures and the zip (assets/slides.js: a slide-sized
copy of each figure with larger fonts and lines, never the figure on screen).

    zip button    --> prepare_slide_deck --\
                                            +--> EXPORT_READY --> slides.export (browser)
    camera click  --> EXPORT_REQUEST  --> name_slide --/
"""

from __future__ import annotations

import dataclasses
import json

import plotly.io.json
from dash import ClientsideFunction, Input, Output, State, callback, clientside_callback
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.full_car.callbacks import chosen_overlays, preset_of, stored_baseline
from components.full_car.layout import full_car_figures
from components.page import ids, payload
from components.page.design import RATE_FIELDS, Design, design_to_json
from components.page.downloads import QUARTER_STATES, ROAD_STATES, quarter_state
from components.page.graphs import IMAGE_FORMATS, slide_options
from components.page.inputs import VIEW_STATES, design_in_store, view_from_controls
from components.page.tabs import BY_ID, FULL, QUARTER_CAR, TAB_IDS
from components.quarter_car.settings import QUARTER_CAR_PRESETS
from components.quarter_car.tab import quarter_car_figure
from components.road.callbacks import road_of_controls
from components.road.layout import road_outputs


def design_name(design: Design) -> str:
    """The design's name on a slide: its preset's, or that it is none of them."""
    preset = preset_of(design)
    return f"design: {preset}" if preset else "design: custom (no preset)"


def quarter_car_name(car: vm.QuarterCar) -> str:
    for name, preset in QUARTER_CAR_PRESETS.items():
        if preset.quarter_car == car:
            return f"quarter car: {name}"
    return "quarter car: custom (no preset)"


def _format(value) -> str:
    return payload.choice("export-format", value, IMAGE_FORMATS)


def _plain(figure) -> dict:
    """A figure as JSON-ready data (a go.Figure, or a dict that may hold numpy arrays)."""
    return json.loads(plotly.io.json.to_json_plotly(figure))


@callback(
    output=Output(ids.EXPORT_READY, "data"),
    inputs={"_clicks": Input(ids.SLIDES_BUTTON, "n_clicks")},
    state={
        "tab": State(ids.TABS, "value"),
        "image_format": State(ids.EXPORT_FORMAT, "value"),
        "design": State(ids.DESIGN, "data"),
        "baseline": State(ids.BASELINE, "data"),
        "overlays": State(ids.OVERLAYS, "value"),
        "view": VIEW_STATES,
        "road": ROAD_STATES,
        "parameter": State(ids.TRADEOFF_PARAMETER, "value"),
        "quarter": QUARTER_STATES,
    },
    prevent_initial_call=True,
)
def prepare_slide_deck(_clicks, tab, image_format, design, baseline, overlays, view, road, parameter, quarter):
    """Every plot of the open tab as the server draws it, named as its camera names it, with
    the design's file and name."""
    tab = payload.choice("view-tabs", tab, TAB_IDS)
    design, baseline = design_in_store(design), stored_baseline(baseline)
    if BY_ID[tab].car == QUARTER_CAR:
        try:
            shown = quarter_state(*quarter)
        except ValueError as error:
            return {"error": f"No slides: the quarter-car tab's settings are not applied ({error})."}
        figures = {"quarter-car": quarter_car_figure(shown.car, shown.view, shown.overlays, shown.baseline)}
        name = quarter_car_name(shown.car)
        files = {"ride-lab_quarter-car.json": json.dumps(dataclasses.asdict(shown.car), indent=2)}
    else:
        if tab == FULL:
            try:
                shown_view = view_from_controls(*view)
            except ValueError as error:
                return {"error": f"No slides: the view is not applied ({error})."}
            figures = full_car_figures(design, shown_view, baseline, chosen_overlays(overlays))
        else:
            try:
                chosen_road = road_of_controls(*road)
            except (TypeError, ValueError) as error:
                return {"error": f"No slides: the road tab's settings are not applied ({error})."}
            parameter = payload.choice("tradeoff-parameter", parameter, RATE_FIELDS)
            _card, spectra, tradeoff, _status = road_outputs(design, baseline, chosen_road, parameter)
            figures = {"tradeoff": tradeoff, "road-spectra": spectra}
        name = design_name(design)
        files = {"ride-lab_design.json": design_to_json(design)}
    return {
        "kind": "deck",
        "format": _format(image_format),
        "slide": slide_options(),
        "name": name,
        "figures": {f"ride-lab_{key}": _plain(figure) for key, figure in figures.items()},
        "files": files,
        "filename": f"ride-lab_{tab}-slides.zip",
    }


@callback(
    Output(ids.EXPORT_READY, "data", allow_duplicate=True),
    Input(ids.EXPORT_REQUEST, "data"),
    State(ids.TABS, "value"),
    State(ids.DESIGN, "data"),
    *QUARTER_STATES,
    prevent_initial_call=True,
)
def name_slide(request, tab, design, *quarter):
    """A camera's picture (assets/slides.js asks, naming its graph): the design's name to put on it."""
    if request is None:  # the store as the page starts
        raise PreventUpdate
    if not isinstance(request, dict) or not isinstance(request.get("graph"), str) or len(request["graph"]) > 200:
        raise payload.BadRequestPayload("export-request-store does not name a graph")
    tab = payload.choice("view-tabs", tab, TAB_IDS)
    if BY_ID[tab].car == QUARTER_CAR:
        try:
            name = quarter_car_name(quarter_state(*quarter).car)
        except ValueError:
            name = "quarter car: settings not applied"
    else:
        name = design_name(design_in_store(design))
    return {"kind": "camera", "graph": request["graph"], "name": name}


# export_slides: in the browser (assets/slides.js): the pictures, the zip and the download.
clientside_callback(
    ClientsideFunction(namespace="slides", function_name="export"),
    Output(ids.EXPORT_DONE, "data"),
    Input(ids.EXPORT_READY, "data"),
    prevent_initial_call=True,
)
