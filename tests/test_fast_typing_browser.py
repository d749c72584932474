"""Values typed at machine speed (a barcode reader, a paste, a test robot, a fast typist) are
the values applied, confirmed with Enter or Tab, in every kind of number box.

The race they pin down: dcc.Input's debounce put the caret back after each key with a
timer; a timer that fired after the next key had arrived moved the caret back one place, and
the key after it went in there ("0.25" became "025." or "0.52", "-60" became "-06"). Chromium
runs waiting key presses before timers, so on a busy page timers fire late. `hold_timers`
makes that happen every time: a page timer with no delay fires only as the second key after
it is pressed (or 300 ms later).
"""

from __future__ import annotations

import pytest
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from test_app_browser import by_id, open_page, rate_value, wait_until

from components.page import ids

pytestmark = pytest.mark.browser

TRIES = 20

HOLD_TIMERS = """
if (!window.heldTimers) {
    var original = window.setTimeout, held = [];
    window.heldTimers = held;
    window.setTimeout = function (fn, ms) {
        if (ms || typeof fn !== 'function') { return original.apply(window, arguments); }
        var args = [].slice.call(arguments, 2), timer = {keys: 0};
        timer.run = function () {
            var at = held.indexOf(timer);
            if (at >= 0) { held.splice(at, 1); fn.apply(window, args); }
        };
        held.push(timer);
        return original(timer.run, 300);
    };
    document.addEventListener('keydown', function () {
        held.slice().forEach(function (timer) { timer.keys += 1; if (timer.keys >= 2) { timer.run(); } });
    }, true);
}
"""


def hold_timers(duo) -> None:
    duo.driver.execute_script(HOLD_TIMERS)


def show_tab(duo, label: str) -> None:
    duo.driver.find_element(By.XPATH, f"//*[contains(@class, 'tab') and normalize-space()='{label}']").click()


def type_fast(box, text: str, confirm: str) -> None:
    """Select the box's text, then type `text` and the confirming key in one burst (as a paste or
    a barcode reader gives them); the select-all goes alone (a chord's modifier holds for the
    rest of one `send_keys`)."""
    box.send_keys(Keys.CONTROL, "a")
    box.send_keys(text, confirm)


def tries(*texts: str, count: int = TRIES):
    """`count` entries of (text, confirming key), the texts in turn, Enter and Tab in turn."""
    return [(texts[i % len(texts)], (Keys.ENTER, Keys.TAB)[(i // len(texts)) % 2]) for i in range(count)]


def key_name(confirm: str) -> str:
    return "Enter" if confirm == Keys.ENTER else "Tab"


@pytest.fixture
def page(dash_duo):
    open_page(dash_duo)
    hold_timers(dash_duo)
    return dash_duo


def test_a_full_car_rate_typed_fast_is_the_rate_applied(page):
    for text, confirm in tries("12345", "95123", "0.25e5"):
        type_fast(by_id(page, ids.box(ids.RATE, "heave_stiffness")), text, confirm)
        wait_until(
            lambda text=text: rate_value(page, "heave_stiffness") == float(text),
            f"{text!r} typed fast and confirmed with {key_name(confirm)} was not the heave stiffness applied: "
            f"{by_id(page, ids.box(ids.RATE, 'heave_stiffness')).get_attribute('value')!r} in the box",
        )
        assert by_id(page, ids.box(ids.RATE, "heave_stiffness")).get_attribute("value") == text


def test_an_optimiser_limit_typed_fast_is_the_limit_read(page):
    show_tab(page, "Road & comfort")
    limit = ids.control(ids.OPTIMISE_LIMIT, "worst_dynamic_load_coefficient")
    for text, confirm in tries("0.25", "-60", "12345"):
        type_fast(by_id(page, limit), text, confirm)
        typed = by_id(page, limit).get_attribute("value")
        assert typed == text, f"{text!r} typed fast and confirmed with {key_name(confirm)} left {typed!r}"


def test_a_time_setting_typed_fast_is_the_setting_the_tab_runs(page):
    show_tab(page, "Time response")
    status = by_id(page, ids.TIME_STATUS)
    wait_until(lambda: "at 30 km/h" in status.text, "the time tab did not draw its first run")
    for text, confirm in tries("25.5", "61", "33.75", count=12):
        type_fast(by_id(page, ids.box(ids.TIME, "speed_kmh")), text, confirm)
        wait_until(
            lambda text=text: f"at {text} km/h" in status.text,
            f"{text!r} typed fast and confirmed with {key_name(confirm)} was not the speed the tab ran: "
            f"{status.text!r}, {by_id(page, ids.box(ids.TIME, 'speed_kmh')).get_attribute('value')!r} in the box",
        )
        assert by_id(page, ids.box(ids.TIME, "speed_kmh")).get_attribute("value") == text
