"""Callback of the road view: live while its tab is open, idle otherwise (so that the
sweep never slows the Bode plots down)."""

from __future__ import annotations

from dash import Input, Output, State, callback, html, no_update
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.page import ids, payload
from components.page.background import MEMO_MANAGER
from components.page.design import RATE_FIELDS
from components.page.pass_on import pass_on_while_tab_open
from components.page.tabs import ROAD
from components.road.control_comparison import comparison_table, control_comparison
from components.road.layout import road_outputs
from components.road.settings import make_road

COMPARISON_POLL_MS = 300


def road_of_controls(road_class, speed_kmh, coherence) -> vm.Road:
    """The road of the road tab's controls: `BadRequestPayload` for a value no control sends,
    `ValueError` for a speed the road refuses, `TypeError` for no speed at all."""
    road_class = payload.choice("road-class", road_class, vm.ROAD_CLASSES)
    coherence = payload.choice("road-coherence", coherence, vm.COHERENCE_MODELS)
    return make_road(road_class, payload.number_or_empty("road-speed-kmh", speed_kmh), coherence)


# pass_on_road_design (docs/data-flow.md): the road view is handed the drawn design only while
# its tab is open (a preset chosen there).
pass_on_while_tab_open(ids.ROAD_DESIGN)


@callback(
    Output(ids.ROAD_SCORECARD, "children"),
    Output(ids.ROAD_SPECTRA, "figure"),
    Output(ids.TRADEOFF_FIGURE, "figure"),
    Output(ids.ROAD_STATUS, "children"),
    State(ids.TABS, "value"),
    State(ids.BASELINE, "data"),
    Input(ids.ROAD_CLASS, "value"),
    Input(ids.ROAD_SPEED, "value"),
    Input(ids.ROAD_COHERENCE, "value"),
    Input(ids.TRADEOFF_PARAMETER, "value"),
    Input(ids.ROAD_DESIGN, "data"),  # the drawn design or the baseline changed, or the tab opened
    State(ids.DESIGN, "data"),
    prevent_initial_call=True,
)
def update_road_view(tab, baseline_data, road_class, speed_kmh, coherence, parameter, _road_design, design_data):
    if payload.text("view-tabs", tab) != ROAD:
        raise PreventUpdate
    design = payload.stored_design("design-store", design_data)
    baseline = payload.stored_design("baseline-store", baseline_data, required=False)
    parameter = payload.choice("tradeoff-parameter", parameter, RATE_FIELDS)
    try:
        road = road_of_controls(road_class, speed_kmh, coherence)
    except (TypeError, ValueError) as error:
        return None, no_update, no_update, f"Not applied: {error}"
    return road_outputs(design, baseline, road, parameter)


@callback(
    Output(ids.ROAD_CONTROL_COMPARISON, "children"),
    State(ids.TABS, "value"),
    Input(ids.ROAD_CLASS, "value"),
    Input(ids.ROAD_SPEED, "value"),
    Input(ids.ROAD_COHERENCE, "value"),
    Input(ids.ROAD_DESIGN, "data"),
    State(ids.DESIGN, "data"),
    background=True,
    manager=MEMO_MANAGER,
    interval=COMPARISON_POLL_MS,
    running=[(Output(ids.ROAD_CONTROL_COMPARISON_STATUS, "children"), "Simulating the three drives…", "")],
    prevent_initial_call=True,
)
def update_control_comparison(tab, road_class, speed_kmh, coherence, _road_design, design_data):
    """The active / semi-active / passive drives: a background callback, so that its second or
    so of simulation never holds the scorecard and the plots back, nor a server's worker; its
    results are memoised on disk by design and road (`background.MEMO_MANAGER`)."""
    if payload.text("view-tabs", tab) != ROAD:
        raise PreventUpdate
    design = payload.stored_design("design-store", design_data)
    try:
        road = road_of_controls(road_class, speed_kmh, coherence)
        return comparison_table(control_comparison(design, road))
    except vm.UnstableDesignError as error:
        return html.P(f"No drive: {error}", className="status warn")
    except (TypeError, ValueError) as error:
        return html.P(f"Not applied: {error}", className="status warn")
