"""Number boxes: a value typed beside a slider is applied exactly as typed, or refused in words.

Every slider row (`controls.parameter_row`) has a box. The slider holds the value the model
uses; the box shows it (in the page, as the slider moves) and takes typed values. Keystrokes
are not applied: Enter or leaving the box (Tab, a click elsewhere) confirms the box, and the
server then either moves the slider to the typed value, off its steps and beyond its range up
to the parameter's physical bounds (the range widens), or leaves everything as it was, marks
the box as refused and says why under it, in the user's terms.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from typing import Any

import flask
from dash import ALL, MATCH, ClientsideFunction, Input, Output, State, callback, clientside_callback, ctx, no_update
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.page import ids, payload
from components.page.controls import allowed, slider_bounds
from components.road.settings import ROAD_SPEED_SPEC, make_road


def _check_road(values: dict[str, float]) -> None:
    make_road("C", values["speed_kmh"], "isotropic")


BOX_KINDS: dict[str, tuple[tuple[vm.ParameterSpec, ...], Callable[[dict[str, float]], Any]]] = {
    ids.RATE: (vm.parameter_specs(vm.ModalRates), lambda values: vm.ModalRates(**values)),
    ids.VEHICLE: (vm.parameter_specs(vm.Vehicle), lambda values: vm.Vehicle(**values)),
    ids.CONVENTIONAL: (
        vm.parameter_specs(vm.ConventionalSuspension),
        lambda values: vm.ConventionalSuspension(**values),
    ),
    ids.QUARTER: (vm.parameter_specs(vm.QuarterCar), lambda values: vm.QuarterCar(**values)),
    ids.ROAD: ((ROAD_SPEED_SPEC,), _check_road),
}
"""Each kind of slider row: its fields' specs, and the library's check of a whole set of values
(which refuses what one field's range cannot: a coupling beyond its limit, a seat off the car)."""


class RefusedValue(ValueError):
    """A typed value that cannot be applied; the message says why, in the user's terms."""


def number_text(value: float) -> str:
    """A number as a message shows it: 3e10, not 3e+10; 0.5, not 5e-01."""
    text = f"{value:.6g}"
    mantissa, e, exponent = text.partition("e")
    return f"{mantissa}e{int(exponent)}" if e else text


def allowed_range(spec: vm.ParameterSpec) -> str:
    low, high = number_text(spec.low), number_text(spec.high)
    if spec.low_inclusive:
        return f"between {low} and {high} {spec.unit}"
    return f"greater than {low} and at most {high} {spec.unit}"


def typed_number(spec: vm.ParameterSpec, text: Any) -> float:
    """The number typed in the box of `spec`, or `RefusedValue` saying what is allowed."""
    must = f"{spec.label} must be {allowed_range(spec)}"
    if not isinstance(text, str) or not text.strip():
        raise RefusedValue(f"{must}; the box is empty")
    typed = text.strip()
    try:
        value = float(typed.replace(" ", ""))
    except ValueError:
        raise RefusedValue(f"{must}; {typed[:40]!r} is not a number") from None
    if not math.isfinite(value):
        raise RefusedValue(f"{must}; {typed[:40]!r} is not a finite number")
    if not allowed(spec, value):
        raise RefusedValue(f"{must}; {number_text(value)} is outside")
    return value


_LIBRARY_NAME = re.compile(r"^\w+\.(\w+)(?: \([^)]*\))?")


def in_user_terms(message: str, specs: tuple[vm.ParameterSpec, ...]) -> str:
    """The library's message with its field name ('Vehicle.driver_x (...)') as the label a
    person sees beside the slider."""
    labels = {spec.name: spec.label for spec in specs}
    return _LIBRARY_NAME.sub(lambda m: labels.get(m.group(1), m.group(0)), message, count=1)


def coupling_refusal(name: str, value: float, values: dict[str, float]) -> str | None:
    """Why modal rate `name` cannot take `value` (the others at `values`): a coupling rate at or
    beyond the geometric mean of the two rates it couples, typed or left there by a lower rate.
    None if every coupling stays inside its limit."""
    specs = {spec.name: spec for spec in BOX_KINDS[ids.RATE][0]}
    values = {**values, name: value}
    for coupling, (first, second) in vm.COUPLED_RATES.items():
        if name not in (coupling, first, second):
            continue
        limit = math.sqrt(max(values[first], 0.0) * max(values[second], 0.0))
        if abs(values[coupling]) < limit or values[coupling] == 0.0:
            continue
        bound = (
            f"{specs[coupling].label} must lie strictly between -{number_text(limit)} and {number_text(limit)} "
            f"{specs[coupling].unit}, the geometric mean of {specs[first].label} and {specs[second].label}"
        )
        if name == coupling:
            return f"{bound}; {number_text(value)} is outside"
        return (
            f"{specs[name].label} = {number_text(value)} cannot be applied: {bound}, and it is "
            f"{number_text(values[coupling])}; lower the coupling first"
        )
    return None


def apply_typed(kind: str, name: str, text: Any, values: dict[str, float]) -> float:
    """The value the box of field `name` applies, with the other fields at `values`; or
    `RefusedValue`. What one field's range allows is checked here, the rest by the library.
    A value far outside the usual range of real cars is applied (`unusual_note` says so)."""
    specs, check = BOX_KINDS[kind]
    spec = {s.name: s for s in specs}[name]
    value = typed_number(spec, text)
    if kind == ids.RATE:
        refusal = coupling_refusal(name, value, values)
        if refusal:
            raise RefusedValue(refusal)
    try:
        check({**values, name: value})  # the page says what is unusual itself (unusual_note)
    except ValueError as error:
        reason = in_user_terms(str(error), specs)
        raise RefusedValue(f"{spec.label} = {number_text(value)} cannot be applied: {reason}") from None
    return value


def unusual_note(kind: str, name: str, value: float) -> str:
    """'' or, for a value far outside the usual range of real cars, what a person is told
    beside the applied value: the library's words, with the label (a unit slip is likely)."""
    specs = {spec.name: spec for spec in BOX_KINDS[kind][0]}
    message = vm.unusual_value_message("Box", specs[name], value)
    return f"Applied, but {in_user_terms(message, tuple(specs.values()))}." if message else ""


def page_reports_unit_slips(server: flask.Flask) -> None:
    """The page tells its users of unusual values itself (`unusual_note`); the library's
    warnings would only reach the server's log, or fail a request where warnings are errors.
    Off for each request, and back after it (a test client serves requests in its own thread)."""

    @server.before_request
    def _quiet() -> None:
        flask.g.unit_slip_warnings = vm.warn_of_unit_slips(False)

    @server.teardown_request
    def _restore(_error: BaseException | None) -> None:
        token = flask.g.pop("unit_slip_warnings", None)
        if token is not None:
            vm.restore_unit_slip_warnings(token)


def _register(kind: str) -> None:
    specs = {spec.name: spec for spec in BOX_KINDS[kind][0]}
    every = ids.control(kind, ALL)
    boxes = ids.box(kind, ALL)

    @callback(
        Output(every, "value", allow_duplicate=True),
        Output(every, "min", allow_duplicate=True),
        Output(every, "max", allow_duplicate=True),
        Output(boxes, "className", allow_duplicate=True),
        Output(ids.box_message(kind, ALL), "children"),
        Output(ids.box_message(kind, ALL), "className"),
        Input(boxes, "n_submit"),
        Input(boxes, "n_blur"),
        State(boxes, "value"),
        State(every, "value"),
        State(every, "min"),
        State(every, "max"),
        State(every, "id"),
        prevent_initial_call=True,
    )
    def confirm_box(_submits, _blurs, texts, values, lows, highs, control_ids):
        """Apply the value confirmed in one box (Enter, or leaving it), or refuse it in words."""
        names = payload.control_names(kind, control_ids, tuple(specs))
        if not isinstance(ctx.triggered_id, dict) or ctx.triggered_id.get("name") not in specs:
            raise PreventUpdate
        name = ctx.triggered_id["name"]
        index = names.index(name)
        if not isinstance(texts, list) or len(texts) != len(names):
            raise payload.BadRequestPayload(f"{kind} boxes: one value per box expected")
        current = payload.named_values(kind, control_ids, values, tuple(specs))
        unchanged = [no_update] * len(names)
        value_out, low_out, high_out = list(unchanged), list(unchanged), list(unchanged)
        classes, messages, message_classes = list(unchanged), list(unchanged), list(unchanged)
        try:
            value = apply_typed(kind, name, texts[index], current)
        except RefusedValue as refusal:
            classes[index], messages[index], message_classes[index] = "param-box refused", str(refusal), "box-message"
            return value_out, low_out, high_out, classes, messages, message_classes
        classes[index], messages[index] = "param-box", unusual_note(kind, name, value)
        message_classes[index] = "box-message note"
        if value != current[name]:
            reach = (
                payload.number_or_empty("slider min", lows[index]),
                payload.number_or_empty("slider max", highs[index]),
            )
            if None in reach:
                raise payload.BadRequestPayload(f"the {kind} slider {name} has no range")
            low, high = slider_bounds(specs[name], value, reach)
            value_out[index] = value
            low_out[index] = low if low != reach[0] else no_update
            high_out[index] = high if high != reach[1] else no_update
        return value_out, low_out, high_out, classes, messages, message_classes

    # show_slider_value (docs/data-flow.md): the box shows the slider's value as it moves, in
    # the page (no request while dragging).
    clientside_callback(
        ClientsideFunction(namespace="page", function_name="showSliderValue"),
        Output(ids.box(kind, MATCH), "value"),
        Output(ids.box(kind, MATCH), "className", allow_duplicate=True),
        Output(ids.box_message(kind, MATCH), "children", allow_duplicate=True),
        Input(ids.control(kind, MATCH), "value"),
        State(ids.box(kind, MATCH), "value"),
        prevent_initial_call="initial_duplicate",
    )


for _kind in BOX_KINDS:
    _register(_kind)
