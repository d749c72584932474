"""Typed values in a real Chromium: what is typed and confirmed is what the model uses.

Each test types into a number box as a person does (select, type, Enter or Tab) and checks
what the model then computes with: the curves drawn (against the library, computed here), the
page link and the read-outs; or, for a value that cannot be applied, the message under the box
and a design left as it was.
"""

from __future__ import annotations

import dataclasses
import urllib.parse

import pytest
from selenium.webdriver.common.keys import Keys
from test_app_browser import (
    SEDAN,
    SEDAN_RATES,
    assert_no_console_errors,
    by_id,
    open_page,
    rate_value,
    share_link,
    wait_for_curves,
    wait_until,
)

import vehicle_model as vm
from components.page import ids
from components.page.formatting import format_number

pytestmark = pytest.mark.browser


def box(duo, kind: str, name: str):
    return by_id(duo, ids.box(kind, name))


def message(duo, kind: str, name: str) -> str:
    return by_id(duo, ids.box_message(kind, name)).text


def type_into(duo, kind: str, name: str, text: str, confirm: str = Keys.ENTER) -> None:
    """Select the box's text and type `text`, key by key, then confirm (Enter or Tab)."""
    element = box(duo, kind, name)
    element.send_keys(Keys.CONTROL, "a")
    element.send_keys(Keys.BACKSPACE)
    for key in text:
        element.send_keys(key)
    element.send_keys(confirm)


def link_values(duo) -> dict[str, str]:
    return dict(urllib.parse.parse_qsl(urllib.parse.urlsplit(share_link(duo)).query))


def design_in_link(duo) -> dict[str, str]:
    """The design's fields as the page link gives them (not the open tabs, which the page's
    first round may still be writing)."""
    fields = {spec.name for cls in (vm.Vehicle, vm.ModalRates) for spec in vm.parameter_specs(cls)}
    return {key: value for key, value in link_values(duo).items() if key in fields}


def open_section(duo, title: str) -> None:
    duo.driver.execute_script(
        "for (const d of document.querySelectorAll('details.section')) {"
        "  if (d.querySelector('summary').textContent.startsWith(arguments[0])) d.open = true; }",
        title,
    )


def test_an_off_step_value_confirmed_with_enter_is_applied_exactly(dash_duo):
    open_page(dash_duo)
    type_into(dash_duo, ids.RATE, "heave_stiffness", "95123")
    rates = {**SEDAN_RATES, "heave_stiffness": 95123.0}
    wait_for_curves(dash_duo, rates, "the curves are not the library's for the typed heave stiffness")
    wait_until(lambda: link_values(dash_duo).get("heave_stiffness") == "95123.0", "the link lacks the typed value")
    assert rate_value(dash_duo, "heave_stiffness") == 95123.0
    # Leaving the box afterwards changes nothing: the box keeps what was typed.
    box(dash_duo, ids.RATE, "heave_stiffness").send_keys(Keys.TAB)
    assert box(dash_duo, ids.RATE, "heave_stiffness").get_attribute("value") == "95123"
    assert rate_value(dash_duo, "heave_stiffness") == 95123.0
    assert_no_console_errors(dash_duo)


def test_a_value_confirmed_with_tab_is_applied_and_the_ride_chips_follow(dash_duo):
    open_page(dash_duo)
    type_into(dash_duo, ids.RATE, "roll_damping", "4321", Keys.TAB)
    rates = {**SEDAN_RATES, "roll_damping": 4321.0}
    wait_until(lambda: link_values(dash_duo).get("roll_damping") == "4321.0", "Tab did not apply the typed value")
    assert rate_value(dash_duo, "roll_damping") == 4321.0
    # The roll damping ratio chip is the library's for the typed value.
    modes = vm.modes(SEDAN.vehicle, vm.ModalRates(**rates).to_suspension()).set_index("name")
    zeta = f"{modes.at['body roll', 'damping_ratio']:.2f}"
    chip = "return document.querySelector('#derived-quantities .chip[data-key=\"ζ roll\"]').textContent;"
    wait_until(lambda: dash_duo.driver.execute_script(chip) == zeta, "the roll damping chip is not the typed design's")


def test_a_large_value_typed_key_by_key_applies_only_when_confirmed_and_widens_the_slider(dash_duo):
    open_page(dash_duo)
    element = box(dash_duo, ids.RATE, "heave_stiffness")
    element.send_keys(Keys.CONTROL, "a")
    for key in "15000":  # a keystroke of 1500000 that is itself a valid value: not applied
        element.send_keys(key)
    assert rate_value(dash_duo, "heave_stiffness") == pytest.approx(SEDAN_RATES["heave_stiffness"])
    for key in "00":
        element.send_keys(key)
    element.send_keys(Keys.ENTER)
    rates = {**SEDAN_RATES, "heave_stiffness": 1.5e6}
    wait_until(lambda: rate_value(dash_duo, "heave_stiffness") == 1.5e6, "the typed value did not reach the slider")
    handle = by_id(dash_duo, ids.control(ids.RATE, "heave_stiffness"), "[role=slider]")
    assert float(handle.get_attribute("aria-valuemax")) >= 1.5e6, "the slider's range did not widen to the value"
    wait_for_curves(dash_duo, rates, "the curves are not the library's for the typed value")
    assert element.get_attribute("value") == "1500000"
    assert message(dash_duo, ids.RATE, "heave_stiffness") == ""
    # Beyond the usual range of real cars: applied, and the page says a unit slip is likely.
    type_into(dash_duo, ids.RATE, "heave_stiffness", "5e6")
    wait_until(lambda: rate_value(dash_duo, "heave_stiffness") == 5e6, "a far-out value was not applied")
    note = message(dash_duo, ids.RATE, "heave_stiffness")
    assert note.startswith("Applied, but Heave stiffness = 5e+06 N/m is far outside the usual range of real cars")


@pytest.mark.parametrize(
    ("text", "says"),
    [
        ("abc", "Heave damping must be between 0 and 3e10 N s/m; 'abc' is not a number"),
        ("-5", "Heave damping must be between 0 and 3e10 N s/m; -5 is outside"),
        ("", "Heave damping must be between 0 and 3e10 N s/m; the box is empty"),
        ("1e12", "Heave damping must be between 0 and 3e10 N s/m; 1e12 is outside"),
    ],
)
def test_a_value_that_cannot_be_applied_is_refused_in_words(dash_duo, text, says):
    open_page(dash_duo)
    before = design_in_link(dash_duo)
    type_into(dash_duo, ids.RATE, "heave_damping", text, Keys.TAB)
    wait_until(lambda: message(dash_duo, ids.RATE, "heave_damping") == says, f"no message for {text!r}")
    assert "refused" in box(dash_duo, ids.RATE, "heave_damping").find_element("xpath", "..").get_attribute("class")
    assert "None" not in message(dash_duo, ids.RATE, "heave_damping")
    assert rate_value(dash_duo, "heave_damping") == pytest.approx(SEDAN_RATES["heave_damping"]), "value lost"
    assert design_in_link(dash_duo) == before
    # Moving the slider clears the refusal and shows its value again.
    by_id(dash_duo, ids.control(ids.RATE, "heave_damping"), "[role=slider]").send_keys(Keys.ARROW_RIGHT)
    wait_until(lambda: message(dash_duo, ids.RATE, "heave_damping") == "", "the refusal stayed after a move")
    assert float(box(dash_duo, ids.RATE, "heave_damping").get_attribute("value")) == rate_value(
        dash_duo, "heave_damping"
    )
    assert_no_console_errors(dash_duo)


def test_couplings_reach_zero_and_refuse_a_value_beyond_their_limit(dash_duo):
    open_page(dash_duo, dash_duo.server_url + "/?heave_pitch_stiffness=12345&heave_pitch_damping=-800")
    wait_until(lambda: link_values(dash_duo).get("heave_pitch_stiffness") == "12345.0", "the link was not applied")
    type_into(dash_duo, ids.RATE, "heave_pitch_stiffness", "0")
    type_into(dash_duo, ids.RATE, "heave_pitch_damping", "0", Keys.TAB)
    wait_until(
        lambda: (
            link_values(dash_duo).get("heave_pitch_stiffness") == "0.0"
            and link_values(dash_duo).get("heave_pitch_damping") == "0.0"
        ),
        "decoupling by hand did not reach the model",
    )
    decoupled = {**SEDAN_RATES, "heave_pitch_stiffness": 0.0, "heave_pitch_damping": 0.0}
    wait_for_curves(dash_duo, decoupled, "the curves are not the library's for the decoupled design")
    # A coupling beyond the geometric mean of the rates it couples is refused, and says so.
    limit = (SEDAN_RATES["heave_stiffness"] * SEDAN_RATES["pitch_stiffness"]) ** 0.5
    type_into(dash_duo, ids.RATE, "heave_pitch_stiffness", "-5e6")
    wait_until(lambda: "-5e6 is outside" in message(dash_duo, ids.RATE, "heave_pitch_stiffness"), "no refusal")
    shown = message(dash_duo, ids.RATE, "heave_pitch_stiffness")
    assert f"{limit:.6g}" in shown and "geometric mean of Heave stiffness and Pitch stiffness" in shown
    assert rate_value(dash_duo, "heave_pitch_stiffness") == 0.0
    # Slider steps include zero: from zero, one step right and one left come back to zero.
    handle = by_id(dash_duo, ids.control(ids.RATE, "heave_pitch_stiffness"), "[role=slider]")
    handle.send_keys(Keys.ARROW_RIGHT)
    wait_until(lambda: rate_value(dash_duo, "heave_pitch_stiffness") > 0, "the coupling slider did not move")
    handle.send_keys(Keys.ARROW_LEFT)
    wait_until(lambda: rate_value(dash_duo, "heave_pitch_stiffness") == 0.0, "zero is not a step of the slider")


def test_every_kind_of_box_applies_or_refuses_the_same_way(dash_duo):
    open_page(dash_duo)
    open_section(dash_duo, "Vehicle")
    type_into(dash_duo, ids.VEHICLE, "sprung_mass", "1433.5")
    wait_until(lambda: link_values(dash_duo).get("sprung_mass") == "1433.5", "the vehicle box was not applied")
    type_into(dash_duo, ids.VEHICLE, "driver_x", "9")
    wait_until(lambda: "puts the driver off the car" in message(dash_duo, ids.VEHICLE, "driver_x"), "no refusal")
    assert message(dash_duo, ids.VEHICLE, "driver_x").startswith("Driver")
    open_section(dash_duo, "Conventional")
    type_into(dash_duo, ids.CONVENTIONAL, "damping_front", "1234.5")
    wait_until(
        lambda: (
            by_id(dash_duo, ids.control(ids.CONVENTIONAL, "damping_front"), "[role=slider]").get_attribute(
                "aria-valuenow"
            )
            == "1234.5"
        ),
        "the conventional box was not applied",
    )
    type_into(dash_duo, ids.CONVENTIONAL, "damping_rear", "lots")
    wait_until(lambda: "'lots' is not a number" in message(dash_duo, ids.CONVENTIONAL, "damping_rear"), "no refusal")


def test_the_quarter_car_and_road_speed_boxes_apply_what_is_typed(dash_duo):
    open_page(dash_duo)
    dash_duo.driver.find_element("xpath", "//*[contains(@class, 'tab') and normalize-space()='Quarter car']").click()
    type_into(dash_duo, ids.QUARTER, "absolute_damping", "2345.6")
    car = dataclasses.replace(vm.presets["quarter_car_25"].quarter_car, absolute_damping=2345.6)
    zeta = vm.quarter_car_modes(car).set_index("name").at["body", "damping_ratio"]
    wait_until(lambda: f"{zeta:.3f}" in by_id(dash_duo, ids.QUARTER_MODES).text, "the modes table ignored the box")
    # Under the preset menu, the page says the car drawn is none of the presets; a preset loads.
    note = by_id(dash_duo, ids.QUARTER_PRESET_NOTE)
    wait_until(lambda: note.text.startswith("Edited: the car drawn is none of the presets"), "no edited note")
    dash_duo.select_dcc_dropdown(f"#{ids.QUARTER_PRESET}", value="quarter_car_50")
    preset = vm.presets["quarter_car_50"].quarter_car
    wait_until(
        lambda: box(dash_duo, ids.QUARTER, "damping").get_attribute("value") == format_number(preset.damping, 6),
        "choosing a preset did not load it",
    )
    wait_until(lambda: note.text == "", "the note stayed for a preset")
    dash_duo.driver.find_element("xpath", "//*[contains(@class, 'tab') and normalize-space()='Road & comfort']").click()
    type_into(dash_duo, ids.ROAD, "speed_kmh", "700")
    wait_until(lambda: "700 is outside" in message(dash_duo, ids.ROAD, "speed_kmh"), "the speed did not say it refuses")
    # The library's bound of vm.Road.speed, 150 m/s, in km/h.
    assert message(dash_duo, ids.ROAD, "speed_kmh").endswith(" and 540 km/h; 700 is outside")
    type_into(dash_duo, ids.ROAD, "speed_kmh", "187.5")
    handle = by_id(dash_duo, ids.control(ids.ROAD, "speed_kmh"), "[role=slider]")
    wait_until(lambda: handle.get_attribute("aria-valuenow") == "187.5", "the speed box was not applied")
    assert message(dash_duo, ids.ROAD, "speed_kmh") == ""
    title = "return document.querySelector('#road-spectra-figure .gtitle').textContent;"
    wait_until(lambda: "at 188 km/h" in dash_duo.driver.execute_script(title), "the spectra are not at the speed")
    assert_no_console_errors(dash_duo)
