"""What a link, a reset and the preset menu promise, in a real Chromium."""

from __future__ import annotations

import dataclasses

import pytest
from selenium.webdriver.common.by import By
from test_app_browser import (
    SEDAN_RATES,
    assert_no_console_errors,
    by_id,
    checked_radio,
    click_radio,
    open_page,
    plot,
    press_right,
    share_link,
    wait_for_curves,
    wait_until,
)

import vehicle_model as vm
from components.page import ids
from components.page.design import Design, View
from components.page.link import PageState, RoadSettings, page_to_query
from components.page.tabs import TAB_IDS as TABS
from components.quarter_car.settings import DEFAULT_QUARTER_CAR

pytestmark = pytest.mark.browser

SKYHOOK = Design.from_preset(vm.presets["sedan_skyhook"])
PAGE = PageState(
    design=SKYHOOK,
    view=View("pitch", "log", False, 0.1, 100.0, "fraction"),
    baseline=Design(SKYHOOK.vehicle, dataclasses.replace(SKYHOOK.rates, heave_damping=4321.0)),
    overlays=("sedan_warp_damped",),
    tab="road",
    plot_tab="suspension",
    road=RoadSettings("D", 72.0, "independent", "roll_absolute_damping"),
    quarter_car=dataclasses.replace(DEFAULT_QUARTER_CAR, absolute_damping=2500.0),
    quarter_view=View(scale="db"),
    quarter_baseline=DEFAULT_QUARTER_CAR,
    quarter_overlays=("quarter_car_50",),
)


def text_of(duo, component_id: str) -> str:
    """The text of an element, '' while the page has not drawn it."""
    return duo.driver.execute_script(
        "const el = document.getElementById(arguments[0]); return el ? el.innerText : '';", component_id
    )


def selected_tab(duo, tabs_id: str) -> str:
    return duo.driver.execute_script(
        "return document.querySelector('#' + arguments[0] + ' .tab--selected').innerText;", tabs_id
    )


def slider_value(duo, component_id) -> float:
    return float(by_id(duo, component_id, "[role=slider]").get_attribute("aria-valuenow"))


def trace_names(duo, group: str) -> list[str]:
    return duo.driver.execute_script(
        "const gd = document.getElementById(arguments[0]).querySelector('.js-plotly-plot');"
        "return gd && gd.data ? gd.data.map(t => t.name) : [];",
        f'{{"name":"{group}","type":"figure"}}',
    )


def dropdown_text(duo, component_id: str) -> str:
    return by_id(duo, component_id).text


def test_a_link_opened_in_a_fresh_page_restores_everything(dash_duo):
    dash_duo.driver.get(dash_duo.server_url.rstrip("/") + "/" + page_to_query(PAGE))
    wait_until(lambda: "restored" in text_of(dash_duo, ids.LOAD_MESSAGE), "the link was not applied")
    wait_until(lambda: selected_tab(dash_duo, ids.TABS) == "Road & comfort", "the open tab was not restored")
    assert dropdown_text(dash_duo, ids.ROAD_CLASS) == "class D"
    assert slider_value(dash_duo, ids.ROAD_SPEED) == 72.0
    assert checked_radio(dash_duo, ids.ROAD_COHERENCE) == "independent"
    assert "Absolute roll damping" in dropdown_text(dash_duo, ids.TRADEOFF_PARAMETER)
    assert "sedan_warp_damped" in dropdown_text(dash_duo, ids.OVERLAYS)
    # The full car: its design, view, plot tab and a baseline drawn beside it.
    dash_duo.driver.find_element(By.XPATH, "//*[contains(@class, 'tab') and normalize-space()='Full car']").click()
    assert checked_radio(dash_duo, ids.INPUT_MODE) == "pitch"
    assert checked_radio(dash_duo, ids.TIRE_LOAD_UNIT) == "fraction"
    assert selected_tab(dash_duo, ids.PLOT_TABS) == "Suspension"
    rates = dataclasses.asdict(SKYHOOK.rates)
    checks = (("body", 1, "pitch", "body_pitch", "pitch"),)
    wait_for_curves(dash_duo, rates, "the design is not the link's", checks=checks)
    baseline = {**rates, "heave_damping": 4321.0}
    wait_for_curves(dash_duo, baseline, "the baseline is not the link's", checks=checks, baseline=True)
    assert any(name.startswith("sedan_warp_damped") for name in trace_names(dash_duo, "body"))
    # The quarter car's design.
    dash_duo.driver.find_element(By.XPATH, "//*[contains(@class, 'tab') and normalize-space()='Quarter car']").click()
    assert slider_value(dash_duo, ids.control(ids.QUARTER, "absolute_damping")) == 2500.0
    assert checked_radio(dash_duo, ids.QUARTER_SCALE) == "db"
    quarter_names = (
        "const gd = document.getElementById(arguments[0]).querySelector('.js-plotly-plot');"
        "return gd && gd.data ? gd.data.map(t => t.name) : [];"
    )
    wait_until(
        lambda: (
            any("baseline" in (n or "") for n in dash_duo.driver.execute_script(quarter_names, ids.QUARTER_FIGURE))
            and any(
                "quarter_car_50" in (n or "") for n in dash_duo.driver.execute_script(quarter_names, ids.QUARTER_FIGURE)
            )
        ),
        "the quarter car's baseline and overlay were not restored",
    )
    # The page's own link is the one it was opened with, but for the tabs now open (checking
    # the body curves opened the body plots).
    now = page_to_query(dataclasses.replace(PAGE, tab="quarter", plot_tab="body"))
    wait_until(lambda: share_link(dash_duo).endswith(now), f"the page's link is not {now}: {share_link(dash_duo)}")
    assert_no_console_errors(dash_duo)


def test_a_bad_link_keeps_its_address_and_names_the_wrong_field(dash_duo):
    url = dash_duo.server_url.rstrip("/") + "/?heave_stiffness=94000&tab=garage"
    dash_duo.driver.get(url)
    wait_until(lambda: "could not be read" in text_of(dash_duo, ids.LOAD_MESSAGE), "the bad link was not reported")
    assert (
        f"link parameter 'tab' must be one of {', '.join(TABS)}, got 'garage'" in by_id(dash_duo, ids.LOAD_MESSAGE).text
    )
    wait_until(lambda: plot(dash_duo, "body"), "the page did not draw the default design")
    assert dash_duo.driver.current_url == url, "the address the user opened was replaced"
    shown = dash_duo.server_url.rstrip("/") + "/" + page_to_query(PageState())  # the default design it shows
    wait_until(lambda: share_link(dash_duo) == shown, f"the link box is not the page's own: {share_link(dash_duo)}")


def test_reset_returns_the_design_and_the_view_in_one_step(dash_duo):
    open_page(dash_duo)
    click_radio(dash_duo, ids.INPUT_MODE, "roll")
    click_radio(dash_duo, ids.SCALE, "db")
    press_right(dash_duo, "heave_stiffness", 3)
    wait_until(lambda: "(edited)" in dropdown_text(dash_duo, ids.PRESET), "the menu does not say the design is edited")
    by_id(dash_duo, ids.RESET).click()
    wait_until(lambda: checked_radio(dash_duo, ids.INPUT_MODE) == "heave", "Reset left the input mode")
    assert checked_radio(dash_duo, ids.SCALE) == "log"
    wait_for_curves(dash_duo, SEDAN_RATES, "Reset did not bring the default design back")
    wait_until(lambda: dropdown_text(dash_duo, ids.PRESET) == "sedan", "the menu does not show the preset")


def test_choosing_the_same_preset_again_after_an_edit_reloads_it(dash_duo):
    open_page(dash_duo)
    dash_duo.select_dcc_dropdown(f"#{ids.PRESET}", value="sedan_skyhook")
    skyhook = dataclasses.asdict(SKYHOOK.rates)
    wait_for_curves(dash_duo, skyhook, "the preset was not loaded")
    moved = press_right(dash_duo, "heave_absolute_damping", 2)
    assert moved["heave_absolute_damping"] != skyhook["heave_absolute_damping"]
    wait_until(lambda: dropdown_text(dash_duo, ids.PRESET) == "sedan_skyhook (edited)", "the menu says nothing")
    dash_duo.select_dcc_dropdown(f"#{ids.PRESET}", value="sedan_skyhook")
    wait_for_curves(dash_duo, skyhook, "choosing the preset again did not reload it")
    wait_until(lambda: dropdown_text(dash_duo, ids.PRESET) == "sedan_skyhook", "the menu still says edited")
    assert_no_console_errors(dash_duo)
