"""The animated modes' callbacks: a click on a modes table (assets/mode_animation.js writes
the choice store) draws that mode's frames (components/modes/animation.py), which the page
then plays in a loop; the full car's follows the drawn design while a mode is shown, the
quarter car's follows its tab's controls."""

from __future__ import annotations

from dash import ClientsideFunction, Input, Output, State, callback, clientside_callback
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.modes.animation import full_car_mode_figure, quarter_car_mode_figure
from components.page import ids, payload
from components.page.inputs import control, design_in_store
from components.page.pass_on import pass_on_while_chosen
from components.quarter_car.tab import quarter_car_of_controls

SHOWN = {"display": "block"}


def chosen_mode(data, store: str) -> str | None:
    """The mode name a choice store holds, or None; `BadRequestPayload` for anything else."""
    if data is None:
        return None
    if not isinstance(data, dict) or not isinstance(data.get("mode"), str) or len(data["mode"]) > 40:
        raise payload.BadRequestPayload(f"{store} does not hold a mode's name")
    return data["mode"]


def _drawn(figure: dict, text: str) -> dict:
    return {"figure": figure, "style": SHOWN, "caption": text}


def _not_drawn(error: ValueError) -> dict:
    return {"figure": {"data": [], "layout": {}}, "style": {"display": "none"}, "caption": f"Not animated: {error}"}


# pass_on_mode_design (docs/data-flow.md): a design drawn while no mode is shown costs no request.
pass_on_while_chosen(ids.MODE_DESIGN, ids.MODE_CHOICE, "data")


@callback(
    output={
        "figure": Output(ids.MODE_FIGURE, "figure"),
        "style": Output(ids.MODE_FIGURE, "style"),
        "caption": Output(ids.MODE_CAPTION, "children"),
    },
    inputs=[Input(ids.MODE_CHOICE, "data"), Input(ids.MODE_DESIGN, "data")],
    state=[State(ids.DRAWN_DESIGN, "data")],
    prevent_initial_call=True,
)
def animate_full_car_mode(choice, _followed, drawn):
    """The clicked mode of the drawn design, animated."""
    name = chosen_mode(choice, ids.MODE_CHOICE)
    if name is None:
        raise PreventUpdate
    design = design_in_store(drawn, ids.DRAWN_DESIGN)
    try:
        return _drawn(*full_car_mode_figure(design.vehicle, vm.modes(design.vehicle, design.suspension), name))
    except ValueError as error:
        return _not_drawn(error)


@callback(
    output={
        "figure": Output(ids.QUARTER_MODE_FIGURE, "figure"),
        "style": Output(ids.QUARTER_MODE_FIGURE, "style"),
        "caption": Output(ids.QUARTER_MODE_CAPTION, "children"),
    },
    inputs=[Input(ids.QUARTER_MODE_CHOICE, "data"), control(ids.QUARTER, "value")],
    state=[control(ids.QUARTER, "id", State)],
    prevent_initial_call=True,
)
def animate_quarter_car_mode(choice, values, control_ids):
    """The clicked mode of the quarter car in the tab's controls, animated."""
    name = chosen_mode(choice, ids.QUARTER_MODE_CHOICE)
    if name is None:
        raise PreventUpdate
    try:
        car = quarter_car_of_controls(values, control_ids)
        return _drawn(*quarter_car_mode_figure(vm.quarter_car_modes(car), name))
    except ValueError as error:
        return _not_drawn(error)


# play_mode: in the browser (assets/mode_animation.js), once the new frames are drawn.
for figure_id, player_id in ((ids.MODE_FIGURE, ids.MODE_PLAYER), (ids.QUARTER_MODE_FIGURE, ids.QUARTER_MODE_PLAYER)):
    clientside_callback(
        ClientsideFunction(namespace="modeAnimation", function_name="play"),
        Output(player_id, "data"),
        Input(figure_id, "figure"),
        State(figure_id, "id"),
        prevent_initial_call=True,
    )
