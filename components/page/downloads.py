"""The page's downloads and image export: the full car's CSV, design JSON and HTML report,
the quarter-car tab's CSV, the PNG/SVG switch of every graph's camera, and the hiding of the
full-car actions while the quarter-car tab is open. The files themselves are built by the pure
functions of components/page/files.py; these callbacks only read the page for them.
"""

from __future__ import annotations

import plotly.graph_objects as go
from dash import ALL, ClientsideFunction, Input, Output, State, callback, clientside_callback
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.full_car.callbacks import chosen_overlays, stored_baseline
from components.full_car.layout import full_car_figures
from components.full_car.settings import FULL_CAR_PRESETS
from components.page import ids, payload
from components.page.design import Design, View
from components.page.design_file import design_file_text
from components.page.design_results import full_car_results
from components.page.figures import FIGURE_GROUPS, QUARTER_CAR_SPEC, figure_spec
from components.page.files import (
    QuarterCarReport,
    comparison_csv,
    full_car_compared,
    html_report,
    quarter_car_compared,
)
from components.page.inputs import VIEW_INPUTS, VIEW_STATES, control, design_in_store, view_from_controls
from components.quarter_car.settings import QUARTER_CAR_PRESETS
from components.quarter_car.tab import (
    QUARTER_VIEW_INPUTS,
    chosen_quarter_overlays,
    quarter_car_of_controls,
    quarter_view,
    stored_quarter_baseline,
)
from components.road.callbacks import road_of_controls
from components.time.settings import SettingError
from components.time.tab import SETTING_STATES, settings_of_controls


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
    """The full car's designs compared: current, baseline and overlays (components/page/files.py)."""
    view = _download_view(view_values)
    design, baseline, overlays = design_in_store(design_data), stored_baseline(baseline_data), chosen_overlays(overlays)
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
    *SETTING_STATES,
    prevent_initial_call=True,
)
def download_json(_clicks, design_data, time_values=None, time_ids=None, box_texts=(), box_ids=()):
    """The design file; with the time tab's event and control (`time_response`) when they read."""
    settings = None
    if time_ids:
        try:
            settings = settings_of_controls(time_values, time_ids, box_texts, box_ids)
        except SettingError:  # a box holding text that is no number: the file leaves the tab out
            settings = None
    return {
        "content": design_file_text(design_in_store(design_data), settings),
        "filename": "ride-lab_design.json",
        "type": "application/json",
    }


QUARTER_STATES = [
    control(ids.QUARTER, "value", State),
    control(ids.QUARTER, "id", State),
    State(ids.QUARTER_BASELINE, "data"),
    State(ids.QUARTER_OVERLAYS, "value"),
    *(State(i.component_id, i.component_property) for i in QUARTER_VIEW_INPUTS),
]


def quarter_state(values, control_ids, baseline_data, overlays, scale, phase, freq_range) -> QuarterCarReport:
    """The quarter-car tab as it stands (`QUARTER_STATES`), for a download; `ValueError` for a
    box out of range or a band that shows nothing."""
    baseline, overlays = stored_quarter_baseline(baseline_data), chosen_quarter_overlays(overlays)
    return QuarterCarReport(
        quarter_car_of_controls(values, control_ids), quarter_view(scale, phase, freq_range), baseline, overlays
    )


ROAD_STATES = [State(ids.ROAD_CLASS, "value"), State(ids.ROAD_SPEED, "value"), State(ids.ROAD_COHERENCE, "value")]


def _report_road(road_class, speed_kmh, coherence) -> tuple[vm.Road | None, str]:
    """The road of the road tab's settings, or None and why the report has no road results."""
    try:
        return road_of_controls(road_class, speed_kmh, coherence), ""
    except TypeError:
        return None, "the road tab's speed box is empty."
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
        quarter, quarter_problem = quarter_state(*values[n_view + n_road :]), ""
    except ValueError as error:
        quarter, quarter_problem = None, f"the quarter-car tab's settings are not applied ({error})."
    design, baseline, overlays = design_in_store(design_data), stored_baseline(baseline_data), chosen_overlays(overlays)
    figures = full_car_figures(design, view, baseline, overlays)
    report = html_report(
        design,
        full_car_results(design, view.f_min_hz, view.f_max_hz),
        [go.Figure(figures[group]) for group in FIGURE_GROUPS],  # figures.bode_figure: plain dicts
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


EXPORTED_GRAPHS = [
    {"type": ids.FIGURE, "name": ALL},
    ids.QUARTER_FIGURE,
    ids.TRADEOFF_FIGURE,
    ids.ROAD_SPECTRA,
    ids.time_figure(ALL),
    ids.TIME_CAR,
]
"""Every graph of the page (`graph_config` configures them all)."""

# set_export_format, in the browser (assets/page_callbacks.js): the modebar camera of every
# graph exports PNG or SVG, a pure view toggle.
clientside_callback(
    ClientsideFunction(namespace="page", function_name="setExportFormat"),
    [Output(graph, "config") for graph in EXPORTED_GRAPHS],
    Input(ids.EXPORT_FORMAT, "value"),
    [State(graph, "config") for graph in EXPORTED_GRAPHS],
    prevent_initial_call=True,
)


# hide_full_car_actions, in the browser: the action bar's full-car actions are hidden while a
# tab of the quarter car is open (it has its own baseline and CSV), so that none of them seems
# to act on the quarter car (the page rules list the full car's tabs, from tabs.TABS).
clientside_callback(
    ClientsideFunction(namespace="page", function_name="hideFullCarActions"),
    [Output(action, "style") for action in ids.FULL_CAR_ACTIONS],
    Input(ids.TABS, "value"),
    State(ids.PAGE_RULES, "data"),
)


# --- the quarter-car tab's CSV -------------------------------------------------------------


@callback(
    Output(ids.QUARTER_DOWNLOAD_CSV, "data"),
    Input(ids.QUARTER_DOWNLOAD_CSV_BUTTON, "n_clicks"),
    *QUARTER_STATES,
    prevent_initial_call=True,
)
def download_quarter_csv(_clicks, *values):
    """The quarter car's curves compared: the car, its baseline and overlays (components/page/files.py)."""
    try:
        quarter = quarter_state(*values)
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
