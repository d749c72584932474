"""The lessons in a real Chromium: the preset menus name what a step loads, A and B (issue 20,
item 5): the preset's name for a design that is exactly a preset, the lesson's own name for one
that is not, on the full car's menu and on the quarter car's."""

from __future__ import annotations

import pytest
from dash.testing import errors as dash_errors
from test_app_browser import assert_no_console_errors, open_page, press_right, wait_until
from test_lessons_browser import press

from components.lessons import steps as lesson_steps
from components.page import ids

pytestmark = pytest.mark.browser

MENU_TEXT = """
const menu = document.getElementById(arguments[0]);
return menu ? menu.textContent.trim() : '';
"""
"""What a preset menu shows, its choice or its placeholder (`textContent`: the full car's menu
is hidden while the quarter-car tab is open)."""


def menu_text(duo, menu_id: str) -> str:
    return duo.driver.execute_script(MENU_TEXT, menu_id)


def wait_for_step(duo, number: int) -> None:
    wait_until(
        lambda: f"Step {number}:" in duo.driver.find_element("id", ids.LESSON_TEXT).text, f"step {number} did not open"
    )


def wait_for_name(duo, menu_id: str, name: str, what: str) -> None:
    try:
        wait_until(lambda: menu_text(duo, menu_id) == name, f"{what}: the menu does not say {name!r}")
    except dash_errors.TestingTimeoutError:
        raise AssertionError(f"{what}: the menu says {menu_text(duo, menu_id)!r}, not {name!r}") from None


def test_the_preset_menus_name_the_designs_steps_one_two_and_three_load(dash_duo):
    open_page(dash_duo)
    press(dash_duo, "n")
    wait_for_step(dash_duo, 1)
    wait_for_name(dash_duo, ids.QUARTER_PRESET, "quarter_car_skyhook", "step 1's A")
    press(dash_duo, "f")
    wait_for_name(dash_duo, ids.QUARTER_PRESET, "quarter_car_50", "step 1's B, flipped")

    press(dash_duo, "n")
    wait_for_step(dash_duo, 2)
    wait_for_name(dash_duo, ids.PRESET, "sedan", "step 2's A, the sedan as it is")
    press(dash_duo, "f")
    b_name = lesson_steps.step(2).b.label
    assert b_name == "sedan without heave-pitch coupling"
    wait_for_name(dash_duo, ids.PRESET, b_name, "step 2's B, flipped (no preset: the lesson's name)")
    press_right(dash_duo, "heave_stiffness")
    wait_for_name(dash_duo, ids.PRESET, f"{b_name} (edited)", "step 2's B, a rate moved")

    press(dash_duo, "n")
    wait_for_step(dash_duo, 3)
    wait_for_name(dash_duo, ids.PRESET, "sedan_decoupled_skyhook", "step 3's A")
    press(dash_duo, "f")
    wait_for_name(dash_duo, ids.PRESET, "sedan_skyhook", "step 3's B, flipped")
    # The menu names the preset without loading it again: choosing another preset still loads it.
    assert "(edited)" not in menu_text(dash_duo, ids.PRESET)
    assert_no_console_errors(dash_duo)
