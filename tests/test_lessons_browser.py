"""The lessons in a real Chromium: a step loads its designs and view, its verdict shows the
library's numbers for what is on screen, the keys step and flip, and a link opens a step."""

from __future__ import annotations

import dataclasses

import pytest
from selenium.webdriver.common.action_chains import ActionChains
from test_app_browser import (
    assert_no_console_errors,
    by_id,
    checked_radio,
    open_page,
    press_right,
    rate_value,
    wait_for_curves,
    wait_until,
)
from test_page_state_browser import selected_tab, slider_value, text_of

import vehicle_model as vm
from components.lessons import steps as lesson_steps
from components.page import ids
from components.page.formatting import format_number
from components.quarter_car.settings import QUARTER_FIELDS
from components.road.settings import DEFAULT_ROAD, make_road

pytestmark = pytest.mark.browser

ROAD = make_road(DEFAULT_ROAD["road_class"], DEFAULT_ROAD["speed_kmh"], DEFAULT_ROAD["coherence"])
TRANSFER = (("transfer", 0, "fore/aft due to heave", "fore_aft_transfer", "heave"),)
"""A curve the load-transfer tab shows whatever the road input."""

VERDICT_ROWS = """
const rows = document.querySelectorAll('#lesson-verdict table tbody tr');
return Array.from(rows).map(r => Array.from(r.cells).map(c => c.innerText));
"""


def shown_numbers(duo) -> dict[str, str]:
    """The verdict table as the page shows it: label -> value."""
    return {row[0]: row[1] for row in duo.driver.execute_script(VERDICT_ROWS)}


def library_numbers(number: int, a, b) -> dict[str, str]:
    """The verdict of step `number` computed here through the library, formatted as the page does."""
    lesson = lesson_steps.step(number)
    if not lesson.quarter:
        a, b = (vm.Car(d.vehicle, d.rates.to_suspension()) for d in (a, b))
    verdict = lesson.verdict(a, b, ROAD) if lesson.uses_road else lesson.verdict(a, b)
    return {n.label: format_number(n.value, 4) for n in verdict.numbers}


def press(duo, key: str) -> None:
    """Press a key with the focus on the page, not in a box."""
    duo.driver.find_element("css selector", "h1").click()
    ActionChains(duo.driver).send_keys(key).perform()


def open_step_by_keys(duo, number: int) -> None:
    """Press Next until step `number` is open, one step at a time (each press reads the step shown)."""
    for shown in range(1, number + 1):
        press(duo, "n")
        wait_until(lambda shown=shown: f"Step {shown}:" in text_of(duo, ids.LESSON_TEXT), f"step {shown} did not open")


def rates_of(duo) -> dict:
    return {name: rate_value(duo, name) for name in dataclasses.asdict(vm.presets["sedan"].suspension.to_modal_rates())}


def holds_rates(duo, design) -> bool:
    expected = dataclasses.asdict(design.rates)
    return all(abs(v - expected[k]) <= 1e-6 * max(1.0, abs(expected[k])) for k, v in rates_of(duo).items())


def test_a_step_loads_a_and_b_and_its_view_and_shows_the_librarys_verdict(dash_duo):
    open_page(dash_duo)
    open_step_by_keys(dash_duo, 3)
    lesson = lesson_steps.step(3)
    a, b = lesson.a.full_car(), lesson.b.full_car()
    wait_until(lambda: holds_rates(dash_duo, a), "the rate sliders do not hold design A")
    assert selected_tab(dash_duo, ids.TABS) == "Full car"
    assert selected_tab(dash_duo, ids.PLOT_TABS) == "Load transfer"
    assert checked_radio(dash_duo, ids.INPUT_MODE) == lesson.view.input_mode
    wait_for_curves(dash_duo, dataclasses.asdict(a.rates), "the curves are not design A's", checks=TRANSFER)
    wait_for_curves(
        dash_duo, dataclasses.asdict(b.rates), "the baseline is not design B", checks=TRANSFER, baseline=True
    )
    expected = library_numbers(3, a, b)
    wait_until(lambda: shown_numbers(dash_duo) == expected, "the verdict's numbers are not the library's")
    verdict = lesson.verdict(vm.Car(a.vehicle, a.suspension), vm.Car(b.vehicle, b.suspension), ROAD)
    assert verdict.wording in text_of(dash_duo, ids.LESSON_VERDICT)

    # A rate changed while in the step: the verdict follows the design on screen.
    rates = press_right(dash_duo, "heave_absolute_damping", times=4)
    moved = dataclasses.replace(a, rates=vm.ModalRates(**{**dataclasses.asdict(a.rates), **rates_of(dash_duo)}))
    assert moved.rates.heave_absolute_damping == rates["heave_absolute_damping"]
    changed = library_numbers(3, moved, b)
    assert changed != expected
    wait_until(lambda: shown_numbers(dash_duo) == changed, "the verdict did not follow the rate")

    # The flip key: B becomes the current design and the moved A the baseline; the step says so,
    # and its verdict still judges the moved A against B.
    press(dash_duo, "f")
    wait_until(lambda: holds_rates(dash_duo, b), "flip did not make B the current design")
    wait_for_curves(dash_duo, dataclasses.asdict(moved.rates), "flip did not pin A", checks=TRANSFER, baseline=True)
    wait_until(lambda: "Flipped:" in text_of(dash_duo, ids.LESSON_TEXT), "the step does not say A and B are flipped")
    wait_until(lambda: "(flipped)" in text_of(dash_duo, ids.LESSON_VERDICT), "the verdict does not say it is flipped")
    assert shown_numbers(dash_duo) == changed, "the flip changed the verdict of the step's A against its B"
    # B, now the current design, moved: the verdict follows it, still as B
    press_right(dash_duo, "heave_absolute_damping", times=2)
    moved_b = dataclasses.replace(b, rates=vm.ModalRates(**{**dataclasses.asdict(b.rates), **rates_of(dash_duo)}))
    wait_until(
        lambda: shown_numbers(dash_duo) == library_numbers(3, moved, moved_b), "the flipped verdict did not follow B"
    )
    assert_no_console_errors(dash_duo)


def test_keys_do_nothing_while_typing_in_a_box(dash_duo):
    open_page(dash_duo)
    open_step_by_keys(dash_duo, 2)
    box = by_id(dash_duo, ids.box(ids.RATE, "heave_stiffness"))
    box.click()
    box.send_keys("nn")  # had they moved on to step 4, the "p" below would open step 3
    assert box.get_attribute("value").endswith("nn")  # the box got the keys
    press(dash_duo, "p")
    wait_until(lambda: "Step 1:" in text_of(dash_duo, ids.LESSON_TEXT), "a key typed in a box moved the step")


def test_the_quarter_car_step_uses_its_own_tab_and_baseline(dash_duo):
    open_page(dash_duo)
    dash_duo.driver.find_element("css selector", f"#{ids.LESSON_MENU}").click()
    dash_duo.driver.find_element("xpath", "//*[contains(text(), '1. The quarter car')]").click()
    wait_until(lambda: "Step 1:" in text_of(dash_duo, ids.LESSON_TEXT), "step 1 did not open")
    wait_until(lambda: selected_tab(dash_duo, ids.TABS) == "Quarter car", "the quarter-car tab did not open")
    lesson = lesson_steps.step(1)
    a, b = lesson.a.quarter_car(), lesson.b.quarter_car()
    wait_until(
        lambda: all(
            slider_value(dash_duo, {"type": ids.QUARTER, "name": n}) == pytest.approx(getattr(a, n))
            for n in QUARTER_FIELDS
        ),
        "the quarter car's sliders do not hold design A",
    )
    expected = library_numbers(1, a, b)
    wait_until(lambda: shown_numbers(dash_duo) == expected, "the quarter car's verdict is not the library's")
    press(dash_duo, "f")
    wait_until(
        lambda: all(
            slider_value(dash_duo, {"type": ids.QUARTER, "name": n}) == pytest.approx(getattr(b, n))
            for n in QUARTER_FIELDS
        ),
        "flip did not make the quarter car B the current design",
    )
    wait_until(lambda: "(flipped)" in text_of(dash_duo, ids.LESSON_VERDICT), "the verdict does not say it is flipped")
    assert shown_numbers(dash_duo) == expected, "the flip changed the verdict of the step's A against its B"


def test_a_link_to_a_step_opens_that_step(dash_duo):
    open_page(dash_duo, dash_duo.server_url.rstrip("/") + "/?lesson=4")
    wait_until(lambda: "Step 4:" in text_of(dash_duo, ids.LESSON_TEXT), "the link did not open step 4")
    lesson = lesson_steps.step(4)
    a, b = lesson.a.full_car(), lesson.b.full_car()
    wait_until(lambda: holds_rates(dash_duo, a), "the link's step did not load design A")
    assert checked_radio(dash_duo, ids.INPUT_MODE) == "roll"
    wait_until(lambda: shown_numbers(dash_duo) == library_numbers(4, a, b), "the verdict is not the library's")
    wait_until(lambda: "lesson=4" in (dash_duo.driver.current_url or ""), "the address does not carry the step")
    assert_no_console_errors(dash_duo)
