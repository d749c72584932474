"""Hand-made requests to Dash's update endpoint, and extreme but legal designs, through Flask's
test client (no browser, no server process).

A valid body for the full-car update callback is built from the served layout and callbacks by
the load test's driver (`benchmarks/load_driver.py`), then mutated: every body no page of this
app sends is answered 400 (a huge one 413), never 500, and a valid request still works after it.
"""

from __future__ import annotations

import copy
import gzip
import json
import sys
from pathlib import Path

import numpy as np
import pytest

import vehicle_model as vm
from components.page import ids, payload

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import load_driver

from app import app

HANDED_OVER = f"{ids.SERVER_DRAW}.data"
"""The trigger of a rate move the page hands to the server (it draws the others itself)."""


@pytest.fixture(scope="module")
def client():
    return app.server.test_client()


@pytest.fixture(scope="module")
def body(client) -> dict:
    layout = client.get("/_dash-layout").get_json()
    dependencies = client.get("/_dash-dependencies").get_json()
    return load_driver.Page(layout, dependencies).initial_body()


def post(client, data: dict | bytes, headers: dict | None = None):
    raw = data if isinstance(data, bytes) else json.dumps(data).encode()
    return client.post(load_driver.UPDATE_PATH, data=raw, content_type="application/json", headers=headers)


def group(body: dict, key: str, kind: str, prop: str = "value") -> list[dict]:
    """The expanded ALL group of property `prop` of control type `kind` in the body's inputs or state."""
    (found,) = [
        g
        for g in body[key]
        if isinstance(g, list) and g and g[0]["id"].get("type") == kind and g[0]["property"] == prop
    ]
    return found


def set_value(component_id, prop, value):
    def mutate(b):
        load_driver.set_input(b, component_id, prop, value)

    return mutate


def rename_rate(b):
    for entry in (group(b, "state", ids.RATE)[0], group(b, "state", ids.RATE, "id")[0]):
        entry["id"] = ids.control(ids.RATE, "bogus")
    group(b, "state", ids.RATE, "id")[0]["value"] = ids.control(ids.RATE, "bogus")


def rename_rate_state_only(b):
    group(b, "state", ids.RATE, "id")[0]["value"] = ids.control(ids.RATE, "bogus")


def reorder_rate_values(b):
    """The rate sliders' values listed in another order than their ids (one ALL pattern, two
    properties): the values could no longer be told apart by name."""
    values = group(b, "state", ids.RATE)
    values.append(values.pop(0))


def drop_rate(b):
    group(b, "state", ids.RATE).pop()


def rate_value(value):
    def mutate(b):
        group(b, "state", ids.RATE)[0]["value"] = value

    return mutate


def drop_key(key):
    return lambda b: b.pop(key)


HOSTILE = {
    "freq-range null": set_value(ids.FREQ_RANGE, "value", None),
    "freq-range of three": set_value(ids.FREQ_RANGE, "value", [-1, 1, 2]),
    "freq-range beyond the slider": set_value(ids.FREQ_RANGE, "value", [-1, 400]),
    "freq-range of text": set_value(ids.FREQ_RANGE, "value", ["a", "b"]),
    "unknown overlay preset": set_value(ids.OVERLAYS, "value", ["no_such_car"]),
    "overlays not a list": set_value(ids.OVERLAYS, "value", "sedan"),
    "overlay unhashable": set_value(ids.OVERLAYS, "value", [["sedan"]]),
    "baseline-store not a design": set_value(ids.BASELINE, "data", {"x": 1}),
    "baseline-store a list": set_value(ids.BASELINE, "data", [1, 2]),
    "show-phase as a string": set_value(ids.SHOW_PHASE, "value", "phase"),
    "show-phase unknown item": set_value(ids.SHOW_PHASE, "value", ["phase", "x"]),
    "unknown input mode": set_value(ids.INPUT_MODE, "value", "yaw"),
    "input mode unhashable": set_value(ids.INPUT_MODE, "value", {"a": 1}),
    "unknown scale": set_value(ids.SCALE, "value", "linear"),
    "unknown tire unit": set_value(ids.TIRE_LOAD_UNIT, "value", "kg"),
    "rate control not a rate": rename_rate,
    "rate id state not a rate": rename_rate_state_only,
    "rate values and ids in different orders": reorder_rate_values,
    "rate value missing": drop_rate,
    "rate value as text": rate_value("94000"),
    "rate value as a list": rate_value([1]),
    "no state": drop_key("state"),
    "no inputs": drop_key("inputs"),
    "no outputs": drop_key("outputs"),
    "unknown output": lambda b: b.update(output="nowhere.children"),
    "output not text": lambda b: b.update(output=["x"]),
    "changedPropIds not strings": lambda b: b.update(changedPropIds=[{"a": 1}]),
    "inputs not a list": lambda b: b.update(inputs={"a": 1}),
}


@pytest.mark.parametrize("case", HOSTILE)
def test_hostile_update_is_a_bad_request(client, body, case):
    hostile = load_driver.with_changed(copy.deepcopy(body), [HANDED_OVER])
    HOSTILE[case](hostile)
    response = post(client, hostile)
    assert response.status_code == 400, response.data[:300]
    assert response.data.startswith(b"Bad request: ")
    assert len(response.data) < 500
    assert_valid_request_works(client, body)


@pytest.mark.parametrize(
    "raw",
    [b"not json", b"[1, 2]", b"null", b'"text"', b"[" * 100_000 + b"]" * 100_000],
    ids=["not JSON", "a list", "null", "a string", "nested deeply"],
)
def test_body_not_a_request_is_a_bad_request(client, body, raw):
    assert post(client, raw).status_code == 400
    assert_valid_request_works(client, body)


def gzipped(body: dict, padding: int = 0) -> bytes:
    return gzip.compress(json.dumps(body).encode() + b" " * padding)


def test_compressed_request_is_answered_like_a_plain_one(client, body):
    move = load_driver.with_changed(copy.deepcopy(body), [HANDED_OVER])
    plain = post(client, move)
    compressed = post(client, gzipped(move), headers={"Content-Encoding": "gzip"})
    assert plain.status_code == compressed.status_code == 200
    assert compressed.get_json() == plain.get_json()


@pytest.mark.parametrize(
    ("tamper", "reason"),
    [
        (lambda data: data[: len(data) // 2], "cut short"),
        (lambda data: data + b"trailing", "followed by other bytes"),
        (lambda data: b"not gzip", "not gzip"),
    ],
    ids=["cut short", "trailing bytes", "not gzip"],
)
def test_broken_compressed_body_is_a_bad_request(client, body, tamper, reason):
    move = load_driver.with_changed(copy.deepcopy(body), [HANDED_OVER])
    response = post(client, tamper(gzipped(move)), headers={"Content-Encoding": "gzip"})
    assert response.status_code == 400 and reason in response.get_data(as_text=True)
    assert_valid_request_works(client, body)


def test_compressed_body_that_inflates_past_the_limit_is_a_bad_request(client, body):
    """A few kB on the wire that would unpack into 5 MB."""
    move = load_driver.with_changed(copy.deepcopy(body), [HANDED_OVER])
    bomb = gzipped(move, padding=5_000_000)
    assert len(bomb) < 20_000
    response = post(client, bomb, headers={"Content-Encoding": "gzip"})
    assert response.status_code == 400 and "inflates to more than" in response.get_data(as_text=True)
    assert_valid_request_works(client, body)


def test_huge_body_is_too_large(client, body):
    huge = load_driver.with_changed(copy.deepcopy(body), [HANDED_OVER])
    huge["padding"] = "x" * 2_000_000
    assert post(client, huge).status_code == 413
    assert_valid_request_works(client, body)


def test_out_of_range_number_box_is_reported_in_the_page(client, body):
    """A value a person can type: reported in the page, the design store left as it is."""
    typed = load_driver.with_changed(copy.deepcopy(body), [HANDED_OVER])
    group(typed, "state", ids.RATE)[0]["value"] = -5.0
    response = post(client, typed)
    assert response.status_code == 200
    out = response.get_json()["response"]
    assert out[ids.DESIGN_STATUS]["children"].startswith("Not applied: ")
    assert out[ids.DESIGN_STATUS]["className"] == "status error"
    assert ids.DESIGN not in out


def test_other_callbacks_reject_unknown_choices(client):
    """The same checks guard the other callbacks: an unknown preset name, a store of the wrong shape."""
    dependencies = client.get("/_dash-dependencies").get_json()
    by_output = {cb["output"]: cb for cb in dependencies}
    preset_cb = by_output[f"..{ids.PENDING_DESIGN}.data...{ids.PRESET}.value.."]
    bad_preset = {
        "output": preset_cb["output"],
        "outputs": [{"id": ids.PENDING_DESIGN, "property": "data"}, {"id": ids.PRESET, "property": "value"}],
        "inputs": [
            {"id": ids.PRESET, "property": "value", "value": "no_such_car"},
            {"id": ids.RESET, "property": "n_clicks", "value": None},
        ],
        "changedPropIds": [f"{ids.PRESET}.value"],
    }
    assert post(client, bad_preset).status_code == 400
    bad_preset["inputs"][0]["value"] = "sedan"
    assert post(client, bad_preset).status_code == 200


def assert_valid_request_works(client, body):
    valid = load_driver.with_changed(copy.deepcopy(body), [HANDED_OVER])
    response = post(client, valid)
    assert response.status_code == 200
    assert response.get_json()["response"][ids.DESIGN]["data"]["format"] == "ride-lab-design"
    assert response.get_json()["response"][ids.LIVE_MODEL]["data"]["design"]["format"] == "ride-lab-design"


# --- extreme but legal designs ------------------------------------------------------------------


def _rates(body: dict) -> dict:
    return {item["id"]["name"]: item["value"] for item in group(body, "state", ids.RATE)}


def zero_damping(rates, _vehicle):
    for name in rates:
        if "damping" in name:
            rates[name] = 0.0


def stiff_tires(_rates, vehicle):
    spec = {s.name: s for s in vm.parameter_specs(vm.Vehicle)}
    for name in ("tire_rate_front", "tire_rate_rear"):
        vehicle[name] = spec[name].high


def coupling_at_the_edge(rates, _vehicle):
    limits = vm.ModalRates(**rates).coupling_limits()
    for name, limit in limits.items():
        rates[name] = 0.999 * limit


def overdamped(rates, _vehicle):
    rates.update(heave_absolute_damping=3e6, pitch_absolute_damping=5e6, roll_absolute_damping=2e6)


def damping_at_its_top(rates, _vehicle):
    """Every relative and absolute damping rate at the top of its allowed range."""
    for spec in vm.parameter_specs(vm.ModalRates):
        if spec.name.endswith("_damping") and spec.high < np.inf:
            rates[spec.name] = spec.high


def unstable(rates, _vehicle):
    rates.update(heave_absolute_damping=-20_000.0)


EXTREME = {
    "zero damping": zero_damping,
    "stiffest tires": stiff_tires,
    "coupling at 0.999 of its limit": coupling_at_the_edge,
    "overdamped": overdamped,
    "damping at its top": damping_at_its_top,
    "negative absolute damping": unstable,
}


def _set_design(body: dict, change) -> dict:
    design = copy.deepcopy(body)
    rates = _rates(design)
    vehicle = {item["id"]["name"]: item["value"] for item in group(design, "inputs", ids.VEHICLE)}
    change(rates, vehicle)
    for item in group(design, "state", ids.RATE):
        item["value"] = rates[item["id"]["name"]]
    for item in group(design, "inputs", ids.VEHICLE):
        item["value"] = vehicle[item["id"]["name"]]
    return design


@pytest.mark.parametrize("case", EXTREME)
@pytest.mark.parametrize("trigger", [HANDED_OVER, f"{ids.SCALE}.value"], ids=["handed over", "view change"])
@pytest.mark.filterwarnings("ignore::vehicle_model.UnitSlipWarning")  # these designs are far outside real cars
def test_extreme_design_gives_finite_plots_or_an_unstable_state(client, body, case, trigger):
    extreme = _set_design(body, EXTREME[case])
    response = post(client, load_driver.with_changed(extreme, [trigger]))
    assert response.status_code == 200, response.data[:300]
    out = response.get_json()["response"]
    status = out[ids.DESIGN_STATUS]["children"]
    assert not status.startswith("Not applied"), status
    if case == "negative absolute damping":
        assert "unstable" in status and out[ids.DESIGN_STATUS]["className"] == "status error"
    for group_name in ("body", "driver", "suspension", "transfer", "tires"):
        figure = out[load_driver.stringify_id(ids.figure(group_name))]["figure"]
        for index, trace in enumerate(figure["data"]):
            x, y = load_driver.figure_trace(figure, index)
            assert np.all(np.isfinite(x))
            assert not np.any(np.isinf(y)), (group_name, index)
            # NaN only as the gaps of a cross term that is zero but for round-off
            assert np.all(np.isfinite(y)) or "(cross)" in trace.get("name", "")


def test_design_that_cannot_be_analysed_is_reported(client, body, monkeypatch):
    """A failure of the analysis for a legal design is reported in the page, not a 500."""
    from components.full_car import callbacks as full_car_callbacks

    def fail(*_args, **_kwargs):
        raise np.linalg.LinAlgError("Singular matrix")

    monkeypatch.setattr(full_car_callbacks, "full_car_results", fail)
    response = post(client, load_driver.with_changed(copy.deepcopy(body), [HANDED_OVER]))
    assert response.status_code == 200
    status = response.get_json()["response"][ids.DESIGN_STATUS]["children"]
    assert status == "Not applied: the design cannot be analysed: Singular matrix"


def _clear_baseline_body(output_property: str) -> tuple[dict, dict]:
    """A body of the baseline buttons' callback (Clear pressed), whose one output is declared
    allow_duplicate."""
    app.server.test_client().get("/_dash-dependencies")
    (key,) = [k for k in app.callback_map if k.startswith(f"{ids.BASELINE}.data@")]
    tag = key[key.index("@") :]
    body = {
        "output": key,
        "outputs": {"id": ids.BASELINE, "property": output_property.replace("TAG", tag)},
        "inputs": [
            {"id": ids.PIN_BASELINE, "property": "n_clicks", "value": None},
            {"id": ids.CLEAR_BASELINE, "property": "n_clicks", "value": 1},
        ],
        "state": [{"id": ids.DESIGN, "property": "data", "value": None}],
        "changedPropIds": [f"{ids.CLEAR_BASELINE}.n_clicks"],
    }
    return body, app.callback_map


def test_a_duplicate_output_must_carry_its_callbacks_own_tag():
    payload.check_update_request(*_clear_baseline_body("dataTAG"))
    for wrong in ("data", "data@", "data@someone-elses-tag", "dataTAG@more"):
        with pytest.raises(payload.BadRequestPayload, match="do not match the callback"):
            payload.check_update_request(*_clear_baseline_body(wrong))
