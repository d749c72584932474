"""Design loading: everything that loads a design writes the pending-design store, and one
callback moves it into the controls, whose values then define the design.

Writers of the pending design: a preset or Reset (`load_named_design`), the conventional
sliders (`apply_conventional`), an uploaded file (page/upload.py), a shared link
(page/link_callbacks.py), a lesson, an optimum and an explored design. Its one reader is
`load_design`. What follows a control's move is in docs/data-flow.md.
"""

from __future__ import annotations

import dataclasses

from dash import Input, Output, State, callback, ctx, no_update
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.full_car.layout import conventional_values, rate_bounds, vehicle_bounds
from components.full_car.settings import FULL_CAR_PRESETS
from components.page import ids, payload
from components.page.design import (
    DEFAULT_DESIGN,
    DEFAULT_PRESET,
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
    control(ids.CONVENTIONAL, "value"),
    control(ids.CONVENTIONAL, "id", State),
    control(ids.VEHICLE, "value", State),
    control(ids.VEHICLE, "id", State),
    control(ids.RATE, "value", State),
    control(ids.RATE, "id", State),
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
    if same_rates(design.rates, current.rates):
        raise PreventUpdate  # the controls already hold this design (it was just loaded)
    return pending_design(design, "conventional")


@callback(
    control(ids.RATE, "value", Output),
    control(ids.RATE, "min", Output),
    control(ids.RATE, "max", Output),
    control(ids.VEHICLE, "value", Output),
    control(ids.VEHICLE, "min", Output),
    control(ids.VEHICLE, "max", Output),
    control(ids.CONVENTIONAL, "value", Output),
    *[Output(i.component_id, i.component_property) for i in VIEW_INPUTS],
    Input(ids.PENDING_DESIGN, "data"),
    control(ids.RATE, "id", State),
    control(ids.VEHICLE, "id", State),
    control(ids.CONVENTIONAL, "id", State),
    prevent_initial_call=True,
)
def load_design(pending, rate_ids, vehicle_ids, conventional_ids):
    """Move a pending design (and view) into the controls, widening slider ranges to fit."""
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
