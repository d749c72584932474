"""Design loading: one callback, `load_design`, moves every design the page loads into the
controls, whose values then define the design.

It takes a preset or Reset (`DESIGN_CHOICE`, from the menu in the browser), a conventional
slider's move, and the pending-design store, which the loaders of other parts of the page write
(an uploaded file, a shared link, a lesson, an optimum, an explored design). What follows a
control's move is in docs/data-flow.md.
"""

from __future__ import annotations

import dataclasses

from dash import ClientsideFunction, Input, Output, State, callback, clientside_callback, ctx, no_update
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.full_car.layout import conventional_values, rate_bounds, vehicle_bounds
from components.full_car.settings import FULL_CAR_PRESETS
from components.page import ids, payload
from components.page.design import (
    DEFAULT_DESIGN,
    RATE_FIELDS,
    VEHICLE_FIELDS,
    Design,
    View,
)
from components.page.inputs import (
    PENDING_SOURCES,
    VIEW_INPUTS,
    control,
    design_in_store,
    pending_design,
    same_rates,
    view_to_controls,
)

CONVENTIONAL_FIELDS = tuple(spec.name for spec in vm.parameter_specs(vm.ConventionalSuspension))


def chosen_design(choice) -> dict:
    """The pending design of a choice in the preset menu or of Reset (`ids.DESIGN_CHOICE`):
    the preset; on Reset, the default design in the default view."""
    if not isinstance(choice, dict) or choice.keys() != {"preset", "reset"} or not isinstance(choice["reset"], bool):
        raise payload.BadRequestPayload("design-choice-store does not hold a preset choice")
    if choice["reset"]:
        return pending_design(DEFAULT_DESIGN, "reset", View())
    name = payload.choice("preset-menu", choice["preset"], FULL_CAR_PRESETS)
    return pending_design(Design.from_preset(FULL_CAR_PRESETS[name]), "preset")


def conventional_design(values, control_ids, vehicle_values, vehicle_ids, rate_values, rate_ids) -> dict:
    """The pending design of a conventional slider's move: conventional parameters set the
    modal rates; absolute damping and the vehicle stay as the controls hold them (not the design
    store, which lags while the server redraws a vehicle change). `PreventUpdate` when the
    controls already hold that design, or hold no design (a value out of range)."""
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
    if same_rates(design.rates, current.rates):
        raise PreventUpdate  # the controls already hold this design (it was just loaded)
    return pending_design(design, "conventional")


def controls_of_pending(pending, rate_ids, vehicle_ids, conventional_ids) -> tuple:
    """What the controls of `CONTROL_OUTPUTS` take from a pending design (and view), slider
    ranges widened to fit."""
    if not pending:
        raise PreventUpdate
    if not isinstance(pending, dict) or pending.keys() != {"design", "source", "view"}:
        raise payload.BadRequestPayload("pending-design-store does not hold a pending design")
    source = payload.choice("the pending design's source", pending["source"], PENDING_SOURCES)
    design = design_in_store(pending["design"], "pending-design-store")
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


CONTROL_OUTPUTS = [
    control(ids.RATE, "value", Output),
    control(ids.RATE, "min", Output),
    control(ids.RATE, "max", Output),
    control(ids.VEHICLE, "value", Output),
    control(ids.VEHICLE, "min", Output),
    control(ids.VEHICLE, "max", Output),
    control(ids.CONVENTIONAL, "value", Output),
    *[Output(i.component_id, i.component_property) for i in VIEW_INPUTS],
]


@callback(
    *CONTROL_OUTPUTS,
    Input(ids.PENDING_DESIGN, "data"),
    Input(ids.DESIGN_CHOICE, "data"),
    control(ids.CONVENTIONAL, "value"),  # also an output: a callback does not set itself off
    control(ids.CONVENTIONAL, "id", State),
    control(ids.VEHICLE, "value", State),
    control(ids.VEHICLE, "id", State),
    control(ids.RATE, "value", State),
    control(ids.RATE, "id", State),
    prevent_initial_call=True,
)
def load_design(pending, choice, conventional, conventional_ids, vehicle_values, vehicle_ids, rate_values, rate_ids):
    """The one door through which a design reaches the controls, in one request: a preset or
    Reset (`DESIGN_CHOICE`), a conventional slider's move, or a pending design (an upload, a
    link, a lesson, an optimum, an explored design)."""
    trigger = ctx.triggered_id
    if trigger == ids.DESIGN_CHOICE:
        pending = chosen_design(choice)
    elif isinstance(trigger, dict) and trigger.get("type") == ids.CONVENTIONAL:
        pending = conventional_design(
            conventional, conventional_ids, vehicle_values, vehicle_ids, rate_values, rate_ids
        )
    return controls_of_pending(pending, rate_ids, vehicle_ids, conventional_ids)


# choose_design (docs/data-flow.md):
# In the browser, so that the menu cleared by an edit (`update_readouts`) costs no request: a
# preset chosen, or Reset (which shows the default preset in the menu, from the same callback
# so that it does not load that preset again over the view it resets), becomes `DESIGN_CHOICE`.
clientside_callback(
    ClientsideFunction(namespace="page", function_name="chooseDesign"),
    Output(ids.DESIGN_CHOICE, "data"),
    Output(ids.PRESET, "value"),
    Input(ids.PRESET, "value"),
    Input(ids.RESET, "n_clicks"),
    State(ids.PAGE_RULES, "data"),
    prevent_initial_call=True,
)
