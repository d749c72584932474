"""Callback of the road view: live while its tab is open, idle otherwise (so that the
sweep never slows the Bode plots down)."""

from __future__ import annotations

from dash import Input, Output, callback, no_update
from dash.exceptions import PreventUpdate

from . import ids
from .design import Design
from .road_view import make_road, road_outputs

ROAD_TAB = "road"


def _design(data) -> Design | None:
    return Design.from_values(data["vehicle"], data["modal_rates"]) if data else None


@callback(
    Output(ids.ROAD_SCORECARD, "children"),
    Output(ids.ROAD_SPECTRA, "figure"),
    Output(ids.TRADEOFF_FIGURE, "figure"),
    Output(ids.ROAD_STATUS, "children"),
    Input(ids.TABS, "value"),
    Input(ids.DESIGN, "data"),
    Input(ids.BASELINE, "data"),
    Input(ids.ROAD_CLASS, "value"),
    Input(ids.ROAD_SPEED, "value"),
    Input(ids.ROAD_COHERENCE, "value"),
    Input(ids.TRADEOFF_PARAMETER, "value"),
)
def update_road_view(tab, design_data, baseline_data, road_class, speed_kmh, coherence, parameter):
    if tab != ROAD_TAB:
        raise PreventUpdate
    try:
        road = make_road(road_class, speed_kmh, coherence)
    except (TypeError, ValueError) as error:
        return None, no_update, no_update, f"Not applied: {error}"
    return road_outputs(_design(design_data), _design(baseline_data), road, parameter)
