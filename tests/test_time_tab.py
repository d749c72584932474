"""The time-response tab without a browser: its settings and their messages, the figures and
the car picture's frames, the metrics and the CSV, each against the library computed here or
against a result derived independently (a limit, a physical law)."""

from __future__ import annotations

import dataclasses
import io
import json

import numpy as np
import pandas as pd
import pytest
from dash import no_update
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.page import ids
from components.page.car_picture import car_traces
from components.page.design import Design
from components.page.payload import BadRequestPayload
from components.quarter_car.settings import QUARTER_FIELDS
from components.time.figures import (
    CURSOR_NAME,
    MAX_FRAMES,
    NOT_PHYSICAL_NAME,
    TIME_FIGURES,
    car_frames,
    car_motion,
    force_velocity_figure,
    frame_ys,
    time_figure,
    typed_values,
)
from components.time.runs import linear_runs, metric_values, runs_csv, semi_active_run
from components.time.settings import NUMBER_CONTROLS, SettingError, TimeSettings
from components.time.tab import (
    FIGURE_NAMES,
    messages_for,
    settings_of_controls,
    time_outputs,
    update_time_view,
)

SKYHOOK = Design.from_preset(vm.presets["sedan_skyhook"])
SEDAN = Design.from_preset(vm.presets["sedan"])


def simulate(design: Design, event, speed_kmh: float, **kwargs) -> vm.TimeResponse:
    return vm.simulate(design.vehicle, design.suspension, event, speed_kmh / 3.6, **kwargs)


# --- settings ---------------------------------------------------------------------------------


def test_default_settings_are_the_issue_bump_and_the_library_objects_they_name():
    spec = TimeSettings().run_spec(SEDAN.vehicle)
    assert spec.event == vm.CosineBump(height=0.05, length=0.5, side="both")
    assert spec.speed_mps == pytest.approx(30 / 3.6)
    assert spec.control == ()
    semi = spec.semi_active[0]
    assert (semi.law, semi.min_damping_front, semi.max_damping_rear) == ("clipped_skyhook", 200.0, 8000.0)


@pytest.mark.parametrize(
    ("changes", "control", "words"),
    [
        (
            {"height_mm": -10.0},
            "height_mm",
            "Height (pothole: depth) -10 mm is out of range: allowed 0.1 to 500 mm",
        ),
        ({"event": "hump", "height_mm": 400.0, "length_m": 0.6}, "height_mm", "too high for a circular arc"),
        ({"event": "step", "height_mm": 0.0}, "height_mm", "no step"),
        ({"sample_rate_hz": 2000.0, "duration_s": 110.0}, "duration_s", "allowed at most 200000 per simulation"),
        ({"duration_s": 500.0}, "duration_s", "duration [s] = 500 is out of range"),
        ({"speed_kmh": 0.0}, "speed_kmh", "Speed 0 km/h is out of range: allowed 1.8 to 252 km/h"),
        ({"semi_min_front": 9000.0}, "semi_min_front", "exceeds max_damping_front"),
        ({"event": "random", "road_length_m": 20.0, "duration_s": 3.0}, "road_length_m", "too short"),
        ({"actuator": "limited", "limit_rear_N": 0.0}, "limit_rear_N", "Force limit, rear 0 N is out of range"),
        ({"bump_stop": True, "rattle_front_mm": 0.0}, "rattle_front_mm", "Rattle space, front 0 mm is out of range"),
    ],
)
def test_a_refused_value_is_explained_under_its_control_in_the_page_units(changes, control, words):
    settings = dataclasses.replace(TimeSettings(), **changes)
    with pytest.raises(SettingError) as caught:
        settings.run_spec(SEDAN.vehicle)
    assert caught.value.control == control
    assert words in str(caught.value)


def test_the_page_range_of_a_millimetre_box_is_the_library_range_in_millimetres():
    spec = NUMBER_CONTROLS["height_mm"].spec(vm.CosineBump)
    low_mm = spec.low * 1e3
    inside = dataclasses.replace(TimeSettings(), height_mm=low_mm * 1.01)
    assert inside.run_spec(SEDAN.vehicle).event.height == pytest.approx(spec.low * 1.01)
    with pytest.raises(SettingError):
        dataclasses.replace(TimeSettings(), height_mm=low_mm * 0.99).run_spec(SEDAN.vehicle)


def test_settings_round_trip_through_their_dict_and_refuse_unknown_fields():
    settings = TimeSettings(event="pothole", side="left", height_mm=30, semi=False, bump_stop=True)
    assert TimeSettings.from_dict(settings.to_dict()) == settings
    with pytest.raises(SettingError, match="unknown time-response setting"):
        TimeSettings.from_dict({"height": 3})
    with pytest.raises(SettingError, match="event must be one of"):
        TimeSettings.from_dict({"event": "crater"})


def controls_of(settings: TimeSettings) -> tuple[list, list]:
    """The values and ids the tab's controls send for `settings`, as the page sends them."""
    values, control_ids = [], []
    for name, value in settings.to_dict().items():
        control_ids.append(ids.control(ids.TIME, name))
        if name in NUMBER_CONTROLS:
            values.append(f"{value:g}")
        elif isinstance(value, bool):
            values.append(["on"] if value else [])
        else:
            values.append(value)
    return values, control_ids


def page_controls(settings: TimeSettings) -> tuple[list, list, list, list]:
    """The menus' and switches' values and ids, then the boxes' texts and ids, for `settings`,
    as the page sends them (`SETTING_STATES`)."""
    values, control_ids = controls_of(settings)
    boxes = [k for k, cid in enumerate(control_ids) if cid["name"] in NUMBER_CONTROLS]
    others = [k for k in range(len(control_ids)) if k not in boxes]
    return (
        [values[k] for k in others],
        [control_ids[k] for k in others],
        [values[k] for k in boxes],
        [ids.box(ids.TIME, control_ids[k]["name"]) for k in boxes],
    )


def view(values: list, control_ids: list, message_ids: list | None = None) -> tuple:
    """`update_time_view` of the controls `values`, `control_ids` (in the order of
    `controls_of`), as the page sends them: the boxes apart; the messages in `control_ids`' order."""
    by_name = dict(zip((cid["name"] for cid in control_ids), values, strict=True))
    settings_values, settings_ids, box_texts, box_ids = page_controls(TimeSettings())
    settings_values = [by_name[cid["name"]] for cid in settings_ids]
    box_texts = [by_name[cid["name"]] for cid in box_ids]
    return update_time_view(
        "time",
        None,
        None,
        settings_values,
        None,
        None,
        "auto",
        "current",
        settings_ids,
        box_texts,
        box_ids,
        message_ids or [ids.box_message(ids.TIME, cid["name"]) for cid in control_ids],
        SEDAN.to_dict(),
        None,
    )


def test_the_page_sends_the_boxes_apart_and_they_read_back_as_the_settings():
    settings = TimeSettings(event="pothole", side="right", height_mm=80, semi=False)
    values, control_ids, box_texts, box_ids = page_controls(settings)
    assert box_ids and all(cid["type"] == ids.box_type(ids.TIME) for cid in box_ids)
    assert settings_of_controls(values, control_ids, box_texts, box_ids) == settings
    with pytest.raises(BadRequestPayload, match="each once"):
        settings_of_controls(values, control_ids)  # the boxes missing


def test_the_controls_read_back_as_the_settings_and_text_that_is_no_number_is_explained():
    settings = TimeSettings(event="ramp", height_mm=-40, length_m=2, speed_kmh=50, semi_law="groundhook")
    values, control_ids = controls_of(settings)
    assert settings_of_controls(values, control_ids) == settings
    values[control_ids.index(ids.control(ids.TIME, "length_m"))] = "two"
    with pytest.raises(SettingError) as caught:
        settings_of_controls(values, control_ids)
    assert caught.value.control == "length_m"
    messages = messages_for(control_ids, [caught.value])
    assert [m for m in messages if m] == ["Length: 'two' is not a number"]
    assert messages[control_ids.index(ids.control(ids.TIME, "length_m"))]


def test_a_bad_value_changes_nothing_on_the_page_and_says_why_under_its_box():
    settings = dataclasses.replace(TimeSettings(), height_mm=-5.0)
    values, control_ids = controls_of(settings)
    out = view(values, control_ids)
    n = len(FIGURE_NAMES)
    assert all(o is no_update for o in out[: 2 * n + 3])  # figures, animate, record, table, frames
    messages = out[-1]
    assert messages[control_ids.index(ids.control(ids.TIME, "height_mm"))].startswith("Height")
    assert sum(bool(m) for m in messages) == 1


def test_every_wrong_box_says_what_is_wrong_at_once():
    """An empty speed box, a duration the tab cannot run and a bump too high: each refused under
    its own box in one answer, the others silent, and nothing drawn."""
    values, control_ids = controls_of(TimeSettings())
    position = {cid["name"]: k for k, cid in enumerate(control_ids)}
    values[position["speed_kmh"]] = ""
    values[position["duration_s"]] = "1000"
    values[position["height_mm"]] = "800"
    out = view(values, control_ids)
    assert all(o is no_update for o in out[: 2 * len(FIGURE_NAMES) + 3])
    messages = dict(zip(position, out[-1], strict=True))
    assert messages["speed_kmh"] == "Speed: type a number"
    assert "duration" in messages["duration_s"] and "1000" in messages["duration_s"]
    assert "800 mm is out of range: allowed 0.1 to 500 mm" in messages["height_mm"]
    assert {name for name, text in messages.items() if text} == {"height_mm", "speed_kmh", "duration_s"}
    # a rule between two boxes (least above most) is said under one of them, once
    values, _ = controls_of(TimeSettings())
    values[position["semi_min_front"]] = "9000"
    out = view(values, control_ids)
    assert [name for name, text in zip(position, out[-1], strict=True) if text] == ["semi_min_front"]


# --- figures ---------------------------------------------------------------------------------


def traces_named(figure: dict, label: str) -> list[dict]:
    return [t for t in figure["data"] if t["name"] == label and t.get("y") is not None and t["y"] != [None]]


def test_each_plot_draws_the_library_samples_of_each_run_and_a_time_cursor_per_axis():
    event = vm.CosineBump(height=0.05, length=0.5)
    current, baseline = simulate(SKYHOOK, event, 30), simulate(SEDAN, event, 30)
    runs = {"current": current, "baseline": baseline}
    figure = time_figure("motion", runs)
    heave = traces_named(figure, "heave")
    assert [t["line"].get("dash") for t in heave] == [None, "dash"]
    np.testing.assert_allclose(typed_values(heave[0]["y"]), current["body_heave"] * 1e3, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(typed_values(heave[1]["y"]), baseline["body_heave"] * 1e3, rtol=1e-6, atol=1e-6)
    assert heave[0]["dx"] == pytest.approx(1 / 500)
    for name in TIME_FIGURES:
        layout = time_figure(name, runs)["layout"]
        axes = {key for key in layout if key.startswith("xaxis")}
        cursors = [s for s in layout["shapes"] if s.get("name") == CURSOR_NAME]
        assert len(cursors) == len(axes), name


def test_tire_plots_mark_the_static_load_zero_and_where_the_result_stops_being_physical():
    event = vm.CosineBump(height=0.05, length=0.5)
    response = simulate(SEDAN, event, 30)
    figure = time_figure("tires", {"current": response})
    lines = {round(s["y0"], 6) for s in figure["layout"]["shapes"] if s["type"] == "line" and s["y0"] == s["y1"]}
    # The static load of each tire, from the car's weight split by its centre of gravity.
    v, g = SEDAN.vehicle, 9.81
    front = v.sprung_mass * g * v.cg_to_rear / (v.cg_to_front + v.cg_to_rear) / 2 + v.unsprung_mass_front * g
    rear = v.sprung_mass * g * v.cg_to_front / (v.cg_to_front + v.cg_to_rear) / 2 + v.unsprung_mass_rear * g
    assert any(abs(level - front) < 0.02 * front for level in lines) and 0.0 in lines
    assert any(abs(level - rear) < 0.02 * rear for level in lines)
    # A tire's total load first drops below zero: shaded from that sample on.
    loads = np.column_stack([response.total_tire_load(i) for i in range(1, 5)])
    first = response.time_s[np.argmax((loads < 0).any(axis=1))]
    shaded = [t for t in figure["data"] if t["name"] == NOT_PHYSICAL_NAME and t["x"]]
    assert len(shaded) == 4 and all(min(t["x"]) == pytest.approx(first) for t in shaded)
    assert all(max(t["x"]) == pytest.approx(3.0) for t in shaded)
    assert "not physical past here" in figure["layout"]["title"]["text"]
    calm = simulate(SEDAN, vm.CosineBump(height=0.01, length=2.0), 30)
    assert calm.physical_until_s is None
    assert not [t for t in time_figure("tires", {"current": calm})["data"] if t["name"] == NOT_PHYSICAL_NAME and t["x"]]


def test_travel_plots_draw_the_rattle_space_of_the_bump_stop():
    stop = vm.BumpStop(rattle_space_front=0.03, rattle_space_rear=0.05)
    response = simulate(SEDAN, vm.CosineBump(), 30, control=stop)
    figure = time_figure("travel", {"current": response}, response.rattle_space)
    levels = sorted({s["y0"] for s in figure["layout"]["shapes"] if s["type"] == "line" and s["y0"] == s["y1"]})
    assert levels == pytest.approx([-50.0, -30.0, 30.0, 50.0])


def test_the_force_velocity_plot_shows_a_damper_that_only_dissipates_beside_the_force_asked_for():
    response = simulate(SKYHOOK, vm.CosineBump(), 30, control=vm.SemiActive())
    figure = force_velocity_figure(response)
    given = [t for t in figure["data"] if "given by the damper" in t["name"]]
    asked = [t for t in figure["data"] if "asked for" in t["name"]]
    assert len(given) == len(asked) == 4
    for trace in given:
        power = typed_values(trace["x"]).astype(float) * typed_values(trace["y"])
        assert power.min() >= -1e-9 * np.abs(power).max()  # f zs' >= 0: it never puts energy in
    # Where the skyhook law asks for a force the damper cannot give (f zs' < 0), the two part.
    rate, demand = typed_values(asked[0]["x"]), typed_values(asked[0]["y"])
    assert np.any(rate * demand < 0)
    assert "No semi-active variant" in str(force_velocity_figure(None)["layout"]["annotations"])


# --- the car picture ---------------------------------------------------------------------------


def test_the_picture_wheels_end_on_a_kerb_where_the_road_is():
    """A kerb step under both sides: once the motion has died out the wheels, the body and the
    road have all risen by the step (z down: -h), so the wheel displacement zu = zb - zs is -h."""
    h = 0.04
    response = simulate(SEDAN, vm.Step(height=h), 20, duration_s=6.0)
    motion = car_motion(SEDAN.vehicle, response)
    np.testing.assert_allclose(motion.wheel_m[-1], -h, atol=2e-5)
    np.testing.assert_allclose(motion.road_m[-1], -h, atol=1e-12)
    assert motion.body_heave_m[-1] == pytest.approx(-h, abs=2e-5)
    # Before the kerb reaches the front wheels nothing has moved.
    np.testing.assert_allclose(motion.wheel_m[0], 0.0, atol=1e-12)


def test_the_picture_wheels_follow_the_tire_deflection_at_every_sample():
    """By the tires instead of the body: a tire's dynamic load is kt (zu - zr), so the wheel is
    at zu = zr + load / kt (conventions: tire compression zt = zu - zr), over a pothole."""
    response = simulate(SEDAN, vm.CosinePothole(depth=0.05, length=0.6, side="left"), 30)
    motion = car_motion(SEDAN.vehicle, response)
    v = SEDAN.vehicle
    rates = np.array([v.tire_rate_front, v.tire_rate_front, v.tire_rate_rear, v.tire_rate_rear])
    loads = np.column_stack([response[f"tire_load_{i}"] for i in range(1, 5)])
    np.testing.assert_allclose(motion.wheel_m, motion.road_m + loads / rates, atol=1e-9)
    assert np.abs(motion.wheel_m).max() > 0.01


def test_the_frames_are_the_car_picture_of_each_frame_with_fixed_x():
    response = simulate(SEDAN, vm.CosinePothole(depth=0.05, length=0.6), 30)
    frames = car_frames(SEDAN.vehicle, response, "current", exaggeration=5.0)
    assert frames["exaggeration"] == 5.0 and "5× their size" in frames["figure"]["layout"]["title"]["text"]
    times = np.array(frames["time_s"])
    assert times[0] == 0 and times[-1] == pytest.approx(3.0) and np.all(np.diff(times) > 0)
    assert len(times) == 76  # 25 a second over 3 s, both ends
    samples = np.rint(times * 500).astype(int)
    motion = car_motion(SEDAN.vehicle, response, samples)
    for frame in (0, 20, 75):
        traces = car_traces(SEDAN.vehicle, motion, frame, 5.0)
        for shown, drawn in zip(frame_ys(frames, frame), traces, strict=True):
            np.testing.assert_allclose(shown, drawn["y"], atol=1e-6)
        assert [t["x"] for t in traces] == [t["x"] for t in frames["figure"]["data"]]
    long = simulate(SEDAN, vm.RandomRoad.iso8608("C", length=2000), 90, duration_s=60, sample_rate_hz=250)
    assert len(car_frames(SEDAN.vehicle, long, "current")["time_s"]) == MAX_FRAMES


# --- metrics and CSV ---------------------------------------------------------------------------


def test_the_metrics_table_holds_the_library_metrics_of_each_run():
    settings = TimeSettings()
    spec = settings.run_spec(SKYHOOK.vehicle)
    runs = linear_runs(SKYHOOK, SEDAN, spec)
    runs["semi"] = semi_active_run(SKYHOOK, spec)
    _figures, table, _frames = time_outputs(
        {"current": SKYHOOK, "baseline": SEDAN, "semi": SKYHOOK}, runs, settings, "semi", None
    )
    text = str(table)
    for role, design, control in (
        ("current", SKYHOOK, None),
        ("baseline", SEDAN, None),
        ("semi", SKYHOOK, spec.semi_active),
    ):
        metrics = vm.event_metrics(simulate(design, spec.event, 30, control=control))
        values = metric_values(metrics)
        assert values["weighted_accel_rms"] == pytest.approx(metrics.weighted_accel_rms)
        assert f"{values['vdv']:.4g}" in text, role
    # The passive baseline has no actuator: its force and power are zero.
    assert metric_values(vm.event_metrics(runs["baseline"]))["worst_actuator_force"] == 0.0


def test_the_csv_holds_every_channel_of_every_run_as_the_library_computes_it():
    settings = TimeSettings(event="hump", height_mm=75, length_m=3.7, speed_kmh=25, duration_s=2.0)
    spec = settings.run_spec(SKYHOOK.vehicle)
    runs = linear_runs(SKYHOOK, None, spec)
    runs["semi"] = semi_active_run(SKYHOOK, spec)
    table = pd.read_csv(io.StringIO(runs_csv(runs, "hump")), comment="#")
    assert list(table.columns) == ["run", "time_s", *vm.TIME_CHANNELS]
    hump = vm.SpeedHump(height=0.075, length=3.7)
    for role, control in (("current", None), ("semi", spec.semi_active)):
        expected = simulate(SKYHOOK, hump, 25, duration_s=2.0, control=control).to_frame()
        rows = table[table.run == role].drop(columns="run").reset_index(drop=True)
        assert len(rows) == 1001
        np.testing.assert_allclose(rows.to_numpy(float), expected.to_numpy(float), rtol=1e-8, atol=1e-12)


# --- the page link and the design file -----------------------------------------------------------


def test_the_page_link_carries_the_time_settings_that_differ_from_the_defaults():
    from components.page.link import PageState, page_from_query, page_to_query, time_from_query
    from components.page.link_callbacks import apply_link

    settings = TimeSettings(event="sweep", sweep_mode="warp", sweep_end_hz=12.5, road_number=7, semi=False)
    query = page_to_query(PageState(time=settings, tab="time"))
    assert "t.event=sweep" in query and "t.semi=0" in query and "t.height_mm" not in query
    page, missing = page_from_query(query, tuple(vm.full_car_presets), tuple(vm.quarter_car_presets))
    assert page.time == settings and page.tab == "time" and missing == []
    assert time_from_query(page_to_query(PageState())) == TimeSettings()
    from components.page.design import DesignFormatError

    for bad in ("?t.event=crater", "?t.speed_kmh=fast", "?t.semi=yes", "?t.nothing=1"):
        with pytest.raises(DesignFormatError):
            time_from_query(bad)
    _values, control_ids, _texts, box_ids = page_controls(TimeSettings())
    quarter_ids = [ids.control(ids.QUARTER, name) for name in QUARTER_FIELDS]
    shown = apply_link(query, False, quarter_ids, control_ids, box_ids)
    assert settings_of_controls(shown["time"], control_ids, shown["time_boxes"], box_ids) == settings
    refused = apply_link("?t.event=crater", False, quarter_ids, control_ids, box_ids)
    assert refused["time"] == [no_update] * len(control_ids) and "time-response" in refused["message"]
    assert refused["time_boxes"] == [no_update] * len(box_ids)
    untouched = apply_link(page_to_query(PageState()), False, quarter_ids, control_ids, box_ids)
    assert untouched["time"] == [no_update] * len(control_ids)  # a link without t.NAME leaves the tab alone
    assert untouched["time_boxes"] == [no_update] * len(box_ids)


def test_the_design_file_carries_the_event_and_control_and_loading_it_sets_the_tab():
    import base64

    from components.page.design import design_from_json
    from components.page.downloads import download_json
    from components.page.upload import upload_design

    settings = TimeSettings(event="pothole", side="right", height_mm=80, actuator="limited", limit_front_N=600)
    content = download_json(1, SKYHOOK.to_dict(), *page_controls(settings))["content"]
    assert design_from_json(content) == SKYHOOK
    upload = "data:application/json;base64," + base64.b64encode(content.encode()).decode()
    _defaults, control_ids, _texts, box_ids = page_controls(TimeSettings())
    pending, shown, boxes, _message, _class = upload_design(upload, "mine.json", control_ids, box_ids)
    assert settings_of_controls(shown, control_ids, boxes, box_ids) == settings
    assert pending["design"] == SKYHOOK.to_dict()
    plain = "data:application/json;base64," + base64.b64encode(json.dumps(SEDAN.to_dict()).encode()).decode()
    _pending, shown, boxes, _message, _class = upload_design(plain, "plain.json", control_ids, box_ids)
    # a file without time settings leaves the tab alone
    assert shown == [no_update] * len(control_ids) and boxes == [no_update] * len(box_ids)
    bad = json.dumps({**SEDAN.to_dict(), "time_response": {"event": "crater"}}).encode()
    pending, shown, boxes, message, class_name = upload_design(
        "data:application/json;base64," + base64.b64encode(bad).decode(), "bad.json", control_ids, box_ids
    )
    assert pending["design"] == SEDAN.to_dict() and shown == [no_update] * len(control_ids)
    assert boxes == [no_update] * len(box_ids)
    assert "time-response settings were not applied" in message and "warning" in class_name


def test_the_link_carries_only_time_settings_the_tab_can_run():
    """A duration of 1000 s is a number but no run (the tab refuses it under its box): the link
    keeps what it had, so that it never reopens to a refused setting; 5 s reaches it."""
    from test_page_link import EVERYTHING
    from test_page_link import write as write_page

    def write(settings: TimeSettings) -> str:
        return write_page(EVERYTHING, time_controls=page_controls(settings))[0]

    assert "t.duration_s=5" in write(TimeSettings(duration_s=5.0))
    for refused in (TimeSettings(duration_s=1000.0), TimeSettings(semi_min_front=9000.0)):
        with pytest.raises(PreventUpdate):
            write(refused)
