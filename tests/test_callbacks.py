"""Dash callbacks called as plain functions (full_car/design_loading.py, full_car/callbacks.py,
page/downloads.py).

`@callback` leaves each function callable as written. Pattern-matching ids are passed in a
shuffled order, so that a callback mapping values by position rather than by name fails.
`update_full_car` reads `dash.ctx.triggered`, which is set here through Dash's context
variable, in a copied context so that nothing leaks between tests.
"""

from __future__ import annotations

import base64
import contextvars
import dataclasses
import json
import math
import random

import numpy as np
import plotly.graph_objects as go
import pytest
from dash import no_update
from dash._callback_context import context_value
from dash._utils import AttributeDict
from dash.exceptions import PreventUpdate
from plotly.utils import PlotlyJSONEncoder

import vehicle_model as vm
from components.full_car import callbacks as full_car_callbacks
from components.full_car import design_loading
from components.full_car.layout import comparison_curves
from components.full_car.live import figures_key, live_model
from components.page import downloads, ids, upload
from components.page import inputs as page_inputs
from components.page.controls import slider_step
from components.page.design import (
    DEFAULT_DESIGN,
    MAX_FILE_BYTES,
    Design,
    View,
    design_from_dict,
    design_from_json,
    design_to_json,
)
from components.page.design_results import full_car_results
from components.page.figures import FIGURE_GROUPS, figure_spec, trace_specs
from components.page.payload import BadRequestPayload
from components.time.settings import NUMBER_CONTROLS, TimeSettings

RATE_SPECS = {spec.name: spec for spec in vm.parameter_specs(vm.ModalRates)}

SEDAN = DEFAULT_DESIGN
SKYHOOK = Design.from_preset(vm.presets["sedan_skyhook"])
DECOUPLED = Design.from_preset(vm.presets["sedan_decoupled_skyhook"])


def whole_figure(sent) -> go.Figure:
    """A whole figure `update_plots` sent (a plain dict, its arrays typed as the page gets
    them), read back as a figure object."""
    assert isinstance(sent, dict) and set(sent) == {"data", "layout"}, type(sent)
    return go.Figure(sent)


def shuffled_ids(kind: str, cls) -> list[dict]:
    names = [spec.name for spec in vm.parameter_specs(cls)]
    random.Random(kind).shuffle(names)
    return [ids.control(kind, name) for name in names]


RATE_IDS = shuffled_ids(ids.RATE, vm.ModalRates)
VEHICLE_IDS = shuffled_ids(ids.VEHICLE, vm.Vehicle)
CONVENTIONAL_IDS = shuffled_ids(ids.CONVENTIONAL, vm.ConventionalSuspension)


def named(control_ids: list[dict], values: list) -> dict:
    assert len(control_ids) == len(values)
    return {control_id["name"]: value for control_id, value in zip(control_ids, values, strict=True)}


def pending(design: Design, source: str = "upload", view: View | None = None) -> dict:
    """A pending-design store value, as the loading callbacks write it."""
    return {"design": design.to_dict(), "source": source, "view": dataclasses.asdict(view) if view else None}


def view_controls(view: View) -> list:
    """The five view control values of `view` (input, scale, phase, log10 range, tire unit)."""
    return [
        view.input_mode,
        view.scale,
        ["phase"] if view.show_phase else [],
        [math.log10(view.f_min_hz), math.log10(view.f_max_hz)],
        view.tire_load_unit,
    ]


def upload_contents(payload: bytes) -> str:
    return "data:application/json;base64," + base64.b64encode(payload).decode("ascii")


def with_trigger(prop_ids: list[str], func, *args):
    """Call `func(*args)` as Dash would after `prop_ids` changed."""

    def run():
        context_value.set(AttributeDict(triggered_inputs=[{"prop_id": p, "value": None} for p in prop_ids]))
        return func(*args)

    return contextvars.copy_context().run(run)


def slider_prop(kind: str, name: str) -> str:
    return json.dumps(ids.control(kind, name), sort_keys=True, separators=(",", ":")) + ".value"


# --- load_design: a pending design into the controls ---------------------------------------


def load(pending_data) -> tuple:
    return design_loading.load_design(pending_data, RATE_IDS, VEHICLE_IDS, CONVENTIONAL_IDS)


def split_load(result: tuple) -> dict:
    rates, rate_min, rate_max, vehicle, vehicle_min, vehicle_max, conventional, *view = result
    return {
        "rates": named(RATE_IDS, rates),
        "rate_min": named(RATE_IDS, rate_min),
        "rate_max": named(RATE_IDS, rate_max),
        "vehicle": named(VEHICLE_IDS, vehicle),
        "vehicle_min": named(VEHICLE_IDS, vehicle_min),
        "vehicle_max": named(VEHICLE_IDS, vehicle_max),
        "conventional": conventional,
        "view": view,
    }


@pytest.mark.parametrize("design", [SEDAN, SKYHOOK, DECOUPLED], ids=["sedan", "skyhook", "decoupled"])
def test_load_design_puts_every_value_in_its_control(design):
    out = split_load(load(pending(design)))
    assert out["rates"] == dataclasses.asdict(design.rates)
    assert out["vehicle"] == dataclasses.asdict(design.vehicle)
    assert Design.from_values(out["vehicle"], out["rates"]) == design
    for name, value in out["rates"].items():
        assert out["rate_min"][name] <= value <= out["rate_max"][name], name
    for name, value in out["vehicle"].items():
        assert out["vehicle_min"][name] <= value <= out["vehicle_max"][name], name
    assert out["view"] == [no_update] * 5, "a file carries no view: the view controls stay"


def test_load_design_sets_the_conventional_equivalent():
    out = split_load(load(pending(SKYHOOK)))
    conventional = named(CONVENTIONAL_IDS, out["conventional"])
    passive = dataclasses.replace(
        SKYHOOK.rates, heave_absolute_damping=0.0, pitch_absolute_damping=0.0, roll_absolute_damping=0.0
    ).to_suspension()
    expected = dataclasses.asdict(passive.to_conventional(SKYHOOK.vehicle))
    assert conventional.keys() == expected.keys()
    for name, value in expected.items():
        assert conventional[name] == pytest.approx(value, rel=1e-5), name
    # and those conventional values give back the design's modal stiffness and damping
    back = vm.ConventionalSuspension(**conventional).to_suspension(SKYHOOK.vehicle)
    np.testing.assert_allclose(back.stiffness, SKYHOOK.suspension.stiffness, rtol=1e-5, atol=1e-3)
    np.testing.assert_allclose(back.damping, SKYHOOK.suspension.damping, rtol=1e-5, atol=1e-3)


def test_load_design_leaves_conventional_controls_when_there_is_no_equivalent():
    assert split_load(load(pending(DECOUPLED)))["conventional"] == [no_update] * len(CONVENTIONAL_IDS)


def test_load_design_from_the_conventional_controls_leaves_them_alone():
    out = split_load(load(pending(SEDAN, source="conventional")))
    assert out["conventional"] == [no_update] * len(CONVENTIONAL_IDS)
    assert out["rates"] == dataclasses.asdict(SEDAN.rates)
    # and the vehicle's controls too (the conventional sliders keep it), so that the page
    # draws the new rates itself instead of the server redrawing for an unchanged vehicle
    for key in ("vehicle", "vehicle_min", "vehicle_max"):
        assert set(out[key].values()) == {no_update}, key


def test_load_design_of_a_preset_sets_the_vehicle():
    out = split_load(load(pending(SKYHOOK, source="preset")))
    assert out["vehicle"] == dataclasses.asdict(SKYHOOK.vehicle)


def test_load_design_sets_the_view_a_link_carries():
    view = View("warp", "db", True, 0.5, 20.0, "fraction")
    out = split_load(load(pending(SKYHOOK, source="link", view=view)))
    input_mode, scale, phase, freq_range, tire = out["view"]
    assert (input_mode, scale, phase, tire) == ("warp", "db", ["phase"], "fraction")
    np.testing.assert_allclose(freq_range, [math.log10(0.5), math.log10(20.0)], rtol=0, atol=1e-15)
    again = page_inputs.view_from_controls(*out["view"])
    assert again.f_min_hz == pytest.approx(0.5, rel=1e-14) and again.f_max_hz == pytest.approx(20.0, rel=1e-14)


SHORT_NARROW_CAR = dataclasses.replace(
    SEDAN.vehicle, cg_to_front=0.6, cg_to_rear=0.6, half_track_front=0.5, half_track_rear=0.5, driver_x=0.3,
    driver_y=-0.3,
)  # fmt: skip
"""Wheelbase 1.2 m, track 1.0 m: the seat sliders' usual reach (x up to 1.5 m, y to 0.6 m) is off this car."""


def assert_every_seat_position_is_on_the_car(vehicle: vm.Vehicle, low: dict, high: dict) -> None:
    for name in ("driver_x", "driver_y"):
        for position in np.linspace(low[name], high[name], 7):
            dataclasses.replace(vehicle, **{name: float(position)})  # raises if off the car


def test_load_design_keeps_the_seat_sliders_on_the_car():
    out = split_load(load(pending(Design(SHORT_NARROW_CAR, SEDAN.rates))))
    assert out["vehicle_max"]["driver_x"] == pytest.approx(0.6 + 0.6)  # a plus half the wheelbase
    assert out["vehicle_min"]["driver_y"] == pytest.approx(-0.5) and out["vehicle_max"]["driver_y"] == 0.5
    assert_every_seat_position_is_on_the_car(SHORT_NARROW_CAR, out["vehicle_min"], out["vehicle_max"])
    sedan = split_load(load(pending(SEDAN)))  # a car long and wide enough keeps the usual reach
    specs = {spec.name: spec for spec in vm.parameter_specs(vm.Vehicle)}
    assert sedan["vehicle_max"]["driver_x"] == specs["driver_x"].slider_max
    assert sedan["vehicle_min"]["driver_y"] == specs["driver_y"].slider_min


def test_load_design_widens_slider_ranges_to_fit_the_design():
    vehicle = dataclasses.replace(SEDAN.vehicle, sprung_mass=3500.0, unsprung_mass_front=10.0)
    rates = dataclasses.replace(SEDAN.rates, heave_stiffness=400e3, roll_damping=25e3)
    out = split_load(load(pending(Design(vehicle, rates))))
    assert out["vehicle_max"]["sprung_mass"] >= 3500.0 and out["vehicle_min"]["unsprung_mass_front"] <= 10.0
    assert out["rate_max"]["heave_stiffness"] >= 400e3 and out["rate_max"]["roll_damping"] >= 25e3


def test_load_design_coupling_ranges_stay_inside_the_limits():
    out = split_load(load(pending(SKYHOOK)))
    for name, limit in SKYHOOK.rates.coupling_limits().items():
        assert -limit < out["rate_min"][name] < 0 < out["rate_max"][name] < limit, name


def test_load_design_coupling_range_holds_a_valid_near_limit_design():
    limit = SEDAN.rates.coupling_limits()["heave_pitch_stiffness"]
    design = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_pitch_stiffness=0.999 * limit))
    out = split_load(load(pending(design)))
    assert out["rate_min"]["heave_pitch_stiffness"] <= 0.999 * limit <= out["rate_max"]["heave_pitch_stiffness"]


def test_load_design_without_a_pending_design_does_nothing():
    for empty in (None, {}):
        with pytest.raises(PreventUpdate):
            load(empty)


# --- upload_design -------------------------------------------------------------------------

TIME_IDS = [ids.control(ids.TIME, name) for name in TimeSettings().to_dict() if name not in NUMBER_CONTROLS]
TIME_BOX_IDS = [ids.box(ids.TIME, name) for name in NUMBER_CONTROLS]


def test_upload_design_loads_a_design_file():
    contents = upload_contents(design_to_json(SKYHOOK).encode())
    pending_data, time_values, box_texts, message, class_name = upload.upload_design(
        contents, "mine.json", TIME_IDS, TIME_BOX_IDS
    )
    # a file without time settings leaves the tab alone
    assert time_values == [no_update] * len(TIME_IDS) and box_texts == [no_update] * len(TIME_BOX_IDS)
    assert pending_data["source"] == "upload" and pending_data["view"] is None
    assert design_from_dict(pending_data["design"]) == SKYHOOK
    assert "mine.json" in message and "ok" in class_name


BAD_UPLOADS = {
    "not base64": "data:application/json;base64,!!not base64!!",
    "base64 with bad padding": "data:application/json;base64,eyJh",
    "no data part": "data:application/json;base64",
    "not JSON": upload_contents(b"format: ride-lab-design\nversion: 1\n"),
    "truncated JSON": upload_contents(design_to_json(SEDAN).encode()[:-10]),
    "binary": upload_contents(bytes(range(256))),
    "a JSON list": upload_contents(b"[]"),
    "wrong format": upload_contents(json.dumps({"format": "other", "version": 1}).encode()),
    "negative mass": upload_contents(
        design_to_json(SEDAN).replace('"sprung_mass": 1400.0', '"sprung_mass": -1').encode()
    ),
    "NaN": upload_contents(design_to_json(SEDAN).replace('"sprung_mass": 1400.0', '"sprung_mass": NaN').encode()),
    "huge integer": upload_contents(
        design_to_json(SEDAN).replace('"sprung_mass": 1400.0', '"sprung_mass": 1' + "0" * 400).encode()
    ),
    "too large": upload_contents(design_to_json(SEDAN).encode() + b" " * MAX_FILE_BYTES),
    "deeply nested": upload_contents(b"[" * 40_000 + b"]" * 40_000),
}


@pytest.mark.parametrize("case", list(BAD_UPLOADS))
def test_upload_design_reports_a_bad_file_and_changes_nothing(case):
    pending_data, time_values, box_texts, message, class_name = upload.upload_design(
        BAD_UPLOADS[case], "bad.json", TIME_IDS, TIME_BOX_IDS
    )
    assert time_values == [no_update] * len(TIME_IDS) and box_texts == [no_update] * len(TIME_BOX_IDS)
    assert pending_data is no_update
    assert message.startswith("Could not load bad.json: ") and message.endswith("The design is unchanged.")
    assert "error" in class_name
    assert len(message) < 500


def test_upload_design_ignores_an_empty_upload():
    for contents in (None, ""):
        with pytest.raises(PreventUpdate):
            upload.upload_design(contents, None, TIME_IDS, TIME_BOX_IDS)


# --- write_link and the downloads --------------------------------------------------------


def test_download_json_parses_back_to_the_design():
    download = downloads.download_json(1, SKYHOOK.to_dict())
    assert design_from_json(download["content"]) == SKYHOOK
    assert download["filename"].endswith(".json") and download["type"] == "application/json"


# --- apply_conventional --------------------------------------------------------------------

CONVENTIONAL = {
    "wheel_rate_front": 30e3,
    "wheel_rate_rear": 27e3,
    "anti_roll_front": 15e3,
    "anti_roll_rear": 2e3,
    "damping_front": 2000.0,
    "damping_rear": 1500.0,
}


def conventional_values(values: dict) -> list:
    return [values[control_id["name"]] for control_id in CONVENTIONAL_IDS]


def apply_conventional(values: dict | list, held: Design) -> dict:
    """apply_conventional with the controls holding design `held` (vehicle and rate sliders)."""
    vehicle, rates = dataclasses.asdict(held.vehicle), dataclasses.asdict(held.rates)
    return design_loading.apply_conventional(
        conventional_values(values) if isinstance(values, dict) else values,
        CONVENTIONAL_IDS,
        [vehicle[i["name"]] for i in VEHICLE_IDS],
        VEHICLE_IDS,
        [rates[i["name"]] for i in RATE_IDS],
        RATE_IDS,
    )


def test_apply_conventional_sets_the_librarys_modal_rates():
    result = apply_conventional(CONVENTIONAL, SKYHOOK)
    assert result["source"] == "conventional"
    design = design_from_dict(result["design"])
    assert design.vehicle == SKYHOOK.vehicle
    expected = vm.ConventionalSuspension(**CONVENTIONAL).to_suspension(SKYHOOK.vehicle)
    np.testing.assert_allclose(design.suspension.stiffness, expected.stiffness, rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(design.suspension.damping, expected.damping, rtol=1e-12, atol=1e-6)
    # absolute (skyhook) damping is not a conventional parameter: it stays
    np.testing.assert_array_equal(design.suspension.absolute_damping, SKYHOOK.suspension.absolute_damping)
    assert design.rates.heave_absolute_damping == SKYHOOK.rates.heave_absolute_damping > 0


def test_apply_conventional_does_nothing_when_the_controls_hold_the_design():
    out = split_load(load(pending(SEDAN)))
    with pytest.raises(PreventUpdate):
        apply_conventional(out["conventional"], SEDAN)


def test_apply_conventional_reads_the_car_from_the_controls():
    """The vehicle and skyhook of the controls, not of the design store: right after a vehicle
    change (whose redraw is in flight) or a preset, the controls already hold the new ones."""
    moved = Design(dataclasses.replace(SKYHOOK.vehicle, cg_to_front=0.95), SKYHOOK.rates)
    design = design_from_dict(apply_conventional(CONVENTIONAL, moved)["design"])
    assert design.vehicle == moved.vehicle
    expected = vm.ConventionalSuspension(**CONVENTIONAL).to_suspension(moved.vehicle)
    np.testing.assert_allclose(design.suspension.stiffness, expected.stiffness, rtol=1e-12, atol=1e-6)
    # a preset the controls have just taken: its own conventional equivalent sets nothing new
    out = split_load(load(pending(SKYHOOK, source="preset")))
    with pytest.raises(PreventUpdate):
        apply_conventional(out["conventional"], SKYHOOK)


@pytest.mark.parametrize("name, value", [("wheel_rate_front", -1.0), ("damping_rear", -5.0), ("wheel_rate_rear", 0.0)])
def test_apply_conventional_ignores_impossible_values(name, value):
    values = CONVENTIONAL | {name: value}
    with pytest.raises(PreventUpdate):
        apply_conventional(values, SEDAN)


def test_apply_conventional_accepts_a_zero_damper():
    values = {
        "wheel_rate_front": 22e3,
        "wheel_rate_rear": 25e3,
        "anti_roll_front": 12e3,
        "anti_roll_rear": 4e3,
        "damping_front": 0.0,
        "damping_rear": 7720.0,
    }
    result = apply_conventional(values, SEDAN)
    assert design_from_dict(result["design"]).rates.heave_damping > 0


# --- update_plots and update_readouts -----------------------------------------------------


def full_car_args(
    design: Design, view: View, baseline: Design | None = None, overlays=(), server_draw=None, shown=None
) -> tuple:
    """update_plots's arguments for the controls holding `design` in `view`: its inputs, then
    its states (the rate values, the controls' ids, and the design store: `shown`)."""
    rates, vehicle = dataclasses.asdict(design.rates), dataclasses.asdict(design.vehicle)
    return (
        [vehicle[i["name"]] for i in VEHICLE_IDS],
        *view_controls(view),
        baseline.to_dict() if baseline else None,
        list(overlays),
        server_draw,
        [rates[i["name"]] for i in RATE_IDS],
        RATE_IDS,
        VEHICLE_IDS,
        shown.to_dict() if shown else None,
    )


def test_a_view_change_redraws_whole_figures_with_the_baseline():
    view = View(scale="db")
    args = full_car_args(SKYHOOK, view, baseline=SEDAN, overlays=["sedan_warp_damped"])
    result = with_trigger([f"{ids.SCALE}.value"], full_car_callbacks.update_plots, *args)
    for sent in result["figures"]:
        figure = whole_figure(sent)
        names = [trace.name for trace in figure.data]
        assert any(name.endswith("(baseline)") for name in names)
        assert any(name.endswith("(sedan_warp_damped)") for name in names)
        assert figure.layout.yaxis.title.text.startswith("dB re 1 ")
    assert design_from_dict(result["design"]) == SKYHOOK
    assert result["status"] == "Design is stable." and result["status_class"] == "status ok"


def test_a_redraw_sends_the_live_model_of_the_figures_drawn():
    """With whole figures goes the recipe from which the page draws the next rate moves: for
    the design and view drawn, with the baseline's and overlays' extremes for the y ranges."""
    view = View(input_mode="roll", show_phase=True)
    args = full_car_args(SKYHOOK, view, baseline=SEDAN, overlays=["sedan_warp_damped"])
    result = with_trigger([f"{ids.SHOW_PHASE}.value"], full_car_callbacks.update_plots, *args)
    others = comparison_curves(view, SEDAN, ("sedan_warp_damped",))
    key = figures_key(view, SEDAN, ("sedan_warp_damped",))
    assert result["live"] == live_model(SKYHOOK, view, others, key)
    assert result["figures_key"] == key, "what the figures were drawn for comes with them"
    assert design_from_dict(result["live"]["design"]) == SKYHOOK
    for group, figure in zip(FIGURE_GROUPS, map(whole_figure, result["figures"]), strict=True):
        recipe = result["live"]["figures"][group]
        assert len(recipe["traces"]) == len(trace_specs(figure_spec(group, view), view)) < len(figure.data), group


def test_a_move_the_page_hands_over_is_drawn_whole():
    """A rate move the page could not draw itself (here: to an unstable design) comes as a new
    server-draw request; the server draws whole figures, whose titles say what is wrong, and
    sends no live model (every move is then the server's until the design is stable again)."""
    unstable = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_absolute_damping=-20000.0))
    request = {"reason": "not clearly stable", "at": 1}
    result = with_trigger(
        [f"{ids.SERVER_DRAW}.data"],
        full_car_callbacks.update_plots,
        *full_car_args(unstable, View(), server_draw=request),
    )
    assert all("unstable" in whole_figure(figure).layout.title.text for figure in result["figures"])
    assert "unstable" in result["status"] and "error" in result["status_class"]
    assert design_from_dict(result["design"]) == unstable
    assert result["live"] is None


def test_a_vehicle_move_that_keeps_the_labels_sends_the_live_model_alone():
    """The page draws it from the new vehicle's model, as it draws a rate move."""
    heavier = Design(dataclasses.replace(SKYHOOK.vehicle, sprung_mass=1500.0), SKYHOOK.rates)
    view = View(tire_load_unit="fraction")  # a divisor that moves with the vehicle
    args = full_car_args(heavier, view, baseline=SEDAN, shown=SKYHOOK)
    result = with_trigger([slider_prop(ids.VEHICLE, "sprung_mass")], full_car_callbacks.update_plots, *args)
    assert all(figure is no_update for figure in result["figures"])
    assert result["design"] is no_update and result["status"] is no_update
    others = comparison_curves(view, SEDAN)
    expected = live_model(heavier, view, others, figures_key(view, SEDAN))
    assert result["live"] == {**expected, "figures_drawn": False}
    assert result["figures_key"] is no_update, "the figures shown stay those drawn"


def test_a_vehicle_move_that_changes_a_label_redraws_whole_figures():
    """Moving the CG to mid-wheelbase on a car with equal wheels makes pitch due to heave
    exactly zero: its legend says so, which only a whole figure redraws."""
    even = dataclasses.replace(
        SEDAN.vehicle, cg_to_front=1.3, cg_to_rear=1.35, unsprung_mass_rear=40.0, tire_rate_rear=200e3
    )
    uncoupled = dataclasses.replace(SEDAN.rates, heave_pitch_stiffness=0.0, heave_pitch_damping=0.0)
    before, after = Design(even, uncoupled), Design(dataclasses.replace(even, cg_to_rear=1.3), uncoupled)
    args = full_car_args(after, View(), shown=before)
    result = with_trigger([slider_prop(ids.VEHICLE, "cg_to_rear")], full_car_callbacks.update_plots, *args)
    assert "≡ 0" in whole_figure(result["figures"][0]).data[1].name
    assert result["live"]["figures_drawn"] is True
    # without the design drawn (a hand-made request) a vehicle move is drawn whole too
    args = full_car_args(after, View())
    result = with_trigger([slider_prop(ids.VEHICLE, "cg_to_rear")], full_car_callbacks.update_plots, *args)
    assert all(whole_figure(figure) for figure in result["figures"])


def test_update_plots_reports_a_design_it_cannot_build():
    rates = dataclasses.asdict(SEDAN.rates)
    rates["heave_stiffness"] = 1000.0  # the heave-pitch coupling is now beyond its limit
    args = list(full_car_args(SEDAN, View(), server_draw={"reason": "out of its block", "at": 2}))
    args[9] = [rates[i["name"]] for i in RATE_IDS]  # the rates, a State
    result = with_trigger([f"{ids.SERVER_DRAW}.data"], full_car_callbacks.update_plots, *args)
    assert result["status"].startswith("Not applied: ") and "positive definite" in result["status"]
    assert "error" in result["status_class"]
    assert all(figure is no_update for figure in result["figures"])
    assert result["design"] is no_update, "the design store keeps the last good design"
    assert result["live"] is None, "the page draws no move from figures that no longer match the controls"
    assert result["figures_key"] is no_update


def readouts(design: Design, baseline: Design | None = None, preset: str | None = "sedan") -> dict:
    """update_readouts of `design` drawn in the default view, the menu showing `preset`."""
    return full_car_callbacks.update_readouts(
        design.to_dict(), baseline.to_dict() if baseline else None, preset, *view_controls(View())
    )


def test_readouts_of_a_move_the_page_drew_solve_no_response():
    """The read-outs that follow a move drawn in the page need the modes, not the response
    (the page drew it): the server solves no frequency response for them, and solves it, the
    library's numbers, once a figure or a baseline comparison asks."""
    design = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_stiffness=31_234.5))
    readouts(design)
    results = full_car_results(design, View().f_min_hz, View().f_max_hz)
    assert "response" not in vars(results), "the read-outs solved the frequency response"
    response = results.response
    expected = vm.frequency_response(design.vehicle, design.suspension, response.freq_hz)
    np.testing.assert_allclose(response.values, expected.values, rtol=1e-12)


def test_readouts_move_coupling_ranges_with_the_rates():
    softer = Design(SKYHOOK.vehicle, dataclasses.replace(SKYHOOK.rates, heave_stiffness=30e3))
    result = readouts(softer)
    limits = softer.rates.coupling_limits()
    assert limits["heave_pitch_stiffness"] < SKYHOOK.rates.coupling_limits()["heave_pitch_stiffness"]
    for name, low, high in zip(
        full_car_callbacks.COUPLING_FIELDS, result["coupling_min"], result["coupling_max"], strict=True
    ):
        assert -limits[name] < low < high < limits[name], name
        # The end is the slider's last step inside 0.995 of the limit: zero and round values are steps.
        step = slider_step(RATE_SPECS[name])
        assert 0.995 * limits[name] - step < high <= 0.995 * limits[name] and low == -high
        assert (high / step) == pytest.approx(round(high / step), abs=1e-9), name
    assert set(full_car_callbacks.COUPLING_FIELDS) == set(limits)


def test_readouts_move_the_seat_ranges_with_the_car():
    result = readouts(Design(SHORT_NARROW_CAR, SEDAN.rates))
    low = dict(zip(full_car_callbacks.SEAT_FIELDS, result["seat_min"], strict=True))
    high = dict(zip(full_car_callbacks.SEAT_FIELDS, result["seat_max"], strict=True))
    assert set(full_car_callbacks.SEAT_FIELDS) == {"driver_x", "driver_y"}
    assert high["driver_x"] == pytest.approx(1.2) and low["driver_y"] == pytest.approx(-0.5)
    assert_every_seat_position_is_on_the_car(SHORT_NARROW_CAR, low, high)


def test_readouts_keep_a_loaded_coupling_inside_its_slider():
    """A design from a file may sit closer to its limit than the slider reaches."""
    rates = SEDAN.rates
    near = 0.999 * rates.coupling_limits()["roll_warp_stiffness"]
    design = Design(SEDAN.vehicle, dataclasses.replace(rates, roll_warp_stiffness=near))
    result = readouts(design)
    k = full_car_callbacks.COUPLING_FIELDS.index("roll_warp_stiffness")
    assert result["coupling_min"][k] < near <= result["coupling_max"][k]


def test_readouts_show_the_modes_and_ride_frequencies_of_the_design_drawn():
    result = readouts(SKYHOOK)
    text = json.dumps(result["modes"].to_plotly_json(), cls=PlotlyJSONEncoder)
    modes = full_car_results(SKYHOOK, 0.1, 100.0).modes
    for freq in modes.natural_freq_hz:
        assert f"{freq:.3f}" in text
    ride = vm.ride_frequencies(SKYHOOK.vehicle, SKYHOOK.suspension)
    derived = json.dumps(result["derived"].to_plotly_json(), cls=PlotlyJSONEncoder)
    assert f"{ride.front_hz:.2f}" in derived and f"{ride.rear_hz:.2f}" in derived
    assert result["baseline"] is None


def test_readouts_compare_with_a_pinned_baseline():
    result = readouts(SKYHOOK, baseline=SEDAN)
    summary = json.dumps(result["baseline"].to_plotly_json(), cls=PlotlyJSONEncoder)
    assert "body heave" in summary.lower() and " dB" in summary


def test_readouts_of_a_coupled_design_say_it_has_no_conventional_equivalent():
    coupled = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_pitch_stiffness=5e3))
    assert "no conventional equivalent" in readouts(coupled)["equivalent"]
    assert readouts(SEDAN)["equivalent"].startswith("Conventional equivalent: front wheel rate 22000 N/m; ")


def test_readouts_wait_for_a_view_that_shows_something():
    controls = view_controls(View())
    controls[3] = [1.0, 1.0]
    with pytest.raises(PreventUpdate):
        full_car_callbacks.update_readouts(SEDAN.to_dict(), None, "sedan", *controls)


def test_readouts_reject_a_store_that_holds_no_design():
    with pytest.raises(BadRequestPayload, match="drawn-design-store"):
        full_car_callbacks.update_readouts({"not": "a design"}, None, "sedan", *view_controls(View()))


def test_view_controls_round_trip():
    view = View("warp", "db", True, 0.25, 40.0, "fraction")
    again = page_inputs.view_from_controls(*page_inputs.view_to_controls(view))
    assert (again.input_mode, again.scale, again.show_phase, again.tire_load_unit) == ("warp", "db", True, "fraction")
    assert again.f_min_hz == pytest.approx(0.25, rel=1e-14) and again.f_max_hz == pytest.approx(40.0, rel=1e-14)
