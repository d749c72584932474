"""Animated modes, presentation mode and slides in a real headless Chromium (dash.testing's
`dash_duo`, one app and browser for the module): the frames drawn are checked against the
library's mode shapes computed here and the sizes against those before the switch (the slide
zips: tests/test_slides_browser.py)."""

from __future__ import annotations

import cmath
import struct
import time

import numpy as np
import pytest
from selenium.webdriver.common.by import By
from test_app_browser import (
    SEDAN,
    assert_no_console_errors,
    by_id,
    click_radio,
    dom_id,
    open_page,
    press_right,
    share_link,
    show_plot_tab,
    wait_until,
)
from test_exports_browser import QUARTER_25, export_image, graph_script, open_quarter_tab

import vehicle_model as vm
from components.modes.animation import FRAMES_PER_CYCLE, LARGEST_M
from components.page import ids
from components.page.car_picture import BODY_FLOOR_ABOVE_WHEEL_M, WHEEL_RADIUS_M

pytestmark = pytest.mark.browser

FRAMES_SCRIPT = (
    "return gd._transitionData._frames.map(f => ({name: f.name,"
    " data: f.data.map(t => ({name: t.name, x: Array.from(t.x), y: Array.from(t.y)}))}));"
)


def click_mode(duo, table_id: str, name: str) -> None:
    row = duo.driver.find_element(By.XPATH, f"//*[@id='{table_id}']//tbody/tr[td[1][normalize-space()='{name}']]")
    duo.driver.execute_script("arguments[0].scrollIntoView({block: 'center'});", row)
    row.click()


def animation_frames(duo, figure_id: str, title_start: str) -> list[dict]:
    def drawn():
        title = graph_script(duo, figure_id, "return gd.layout.title && gd.layout.title.text;")
        return title and title.startswith(title_start) and graph_script(duo, figure_id, FRAMES_SCRIPT)

    wait_until(drawn, f"no animation of {title_start} was drawn")
    return graph_script(duo, figure_id, FRAMES_SCRIPT)


def centre_up_m(frame: dict, name: str) -> float:
    (trace,) = [t for t in frame["data"] if t["name"] == name]
    return float(np.mean(trace["y"][:-1]) - WHEEL_RADIUS_M)


def drawn_y(duo, figure_id: str, name: str) -> list[float]:
    return graph_script(duo, figure_id, f"return Array.from(gd.data.find(t => t.name === {name!r}).y);")


def exaggeration_of(duo, figure_id: str) -> float:
    title = graph_script(duo, figure_id, "return gd.layout.title.text;")
    return float(title.split("displacements drawn ")[1].split("×")[0])


def test_a_clicked_full_car_mode_moves_the_wheels_as_its_shape_says_and_stops(dash_duo):
    open_page(dash_duo)
    name = "wheel hop heave"
    click_mode(dash_duo, ids.MODES_TABLE, name)
    frames = animation_frames(dash_duo, ids.MODE_FIGURE, name)
    assert len(frames) == FRAMES_PER_CYCLE

    # The library's shape, its wheels at the corners solved from TF, at each frame's phase.
    vehicle = SEDAN.vehicle
    row = vm.modes(vehicle, SEDAN.suspension).set_index("name").loc[name]
    corners = np.linalg.solve(
        vm.modal_transform(vehicle), [row["wheel_heave"], row["wheel_pitch"], row["wheel_roll"], row["wheel_warp"]]
    )
    body = np.array([row["body_heave"], row["body_pitch"], row["body_roll"]])
    phases = 2 * np.pi * np.arange(FRAMES_PER_CYCLE) / FRAMES_PER_CYCLE
    rigid = np.column_stack([np.ones(4), -np.array(vehicle.corner_x), np.array(vehicle.corner_y)])
    largest = max(
        np.abs(np.outer(np.exp(1j * phases), corners).real).max(),
        np.abs(np.outer(np.exp(1j * phases), rigid @ body).real).max(),
    )
    drawn_per_m = exaggeration_of(dash_duo, ids.MODE_FIGURE) * LARGEST_M / largest
    for frame, phase in zip(frames, phases, strict=True):
        for corner, corner_name in enumerate(vm.CORNER_NAMES):
            expected = -drawn_per_m * (corners[corner] * cmath.exp(1j * phase)).real
            assert centre_up_m(frame, f"side wheel {corner_name}") == pytest.approx(expected, abs=1e-6)

    caption = by_id(dash_duo, ids.MODE_CAPTION).text
    assert f"{row['damped_freq_hz']:.4g} Hz damped" in caption and "slowed" in caption

    # It plays: the wheels drawn move; Stop holds them; Play moves them again.
    def moving() -> bool:
        first = drawn_y(dash_duo, ids.MODE_FIGURE, "side wheel RF")
        time.sleep(0.25)
        return drawn_y(dash_duo, ids.MODE_FIGURE, "side wheel RF") != first

    wait_until(moving, "the animation does not play")
    buttons = {
        b.text: b for b in dash_duo.driver.find_elements(By.CSS_SELECTOR, f"#{ids.MODE_FIGURE} .updatemenu-button")
    }
    buttons["Stop"].click()
    time.sleep(0.3)
    assert not moving(), "Stop did not stop the animation"
    buttons["Play"].click()
    wait_until(moving, "Play did not start the animation again")
    assert_no_console_errors(dash_duo)


def test_the_animated_mode_follows_the_design_as_a_rate_moves(dash_duo):
    open_page(dash_duo)
    click_mode(dash_duo, ids.MODES_TABLE, "body pitch")
    animation_frames(dash_duo, ids.MODE_FIGURE, "body pitch")
    before = graph_script(dash_duo, ids.MODE_FIGURE, "return gd.layout.title.text;")
    rates = press_right(dash_duo, "pitch_stiffness", times=5)
    modes = vm.modes(SEDAN.vehicle, vm.ModalRates(**rates).to_suspension()).set_index("name")
    expected = f"body pitch mode, {modes.at['body pitch', 'damped_freq_hz']:.3f} Hz"
    assert not before.startswith(expected), "the rate moved too little to change the frequency shown"
    wait_until(
        lambda: graph_script(dash_duo, ids.MODE_FIGURE, "return gd.layout.title.text;").startswith(expected),
        f"the animation did not follow the design to {expected}",
    )
    assert_no_console_errors(dash_duo)


def test_a_clicked_quarter_car_mode_moves_body_and_wheel_as_its_shape_says(dash_duo):
    open_page(dash_duo)
    open_quarter_tab(dash_duo)
    name = "wheel hop"
    click_mode(dash_duo, ids.QUARTER_MODES, name)
    frames = animation_frames(dash_duo, ids.QUARTER_MODE_FIGURE, name)
    row = vm.quarter_car_modes(QUARTER_25).set_index("name").loc[name]
    phases = 2 * np.pi * np.arange(FRAMES_PER_CYCLE) / FRAMES_PER_CYCLE
    largest = max(
        np.abs((row["body"] * np.exp(1j * phases)).real).max(), np.abs((row["wheel"] * np.exp(1j * phases)).real).max()
    )
    drawn_per_m = exaggeration_of(dash_duo, ids.QUARTER_MODE_FIGURE) * LARGEST_M / largest
    floor = BODY_FLOOR_ABOVE_WHEEL_M + 2 * WHEEL_RADIUS_M
    for frame, phase in zip(frames, phases, strict=True):
        (body_trace,) = [t for t in frame["data"] if t["name"] == "quarter body"]
        turn = cmath.exp(1j * phase)
        assert body_trace["y"][0] - floor == pytest.approx(-drawn_per_m * (row["body"] * turn).real, abs=1e-6)
        assert centre_up_m(frame, "quarter wheel") == pytest.approx(-drawn_per_m * (row["wheel"] * turn).real, abs=1e-6)
    assert_no_console_errors(dash_duo)


SIZES_SCRIPT = """
const gd = document.getElementById(arguments[0]).querySelector('.js-plotly-plot');
const line = gd.querySelector('.scatterlayer .js-line');
return {
    label: parseFloat(getComputedStyle(document.querySelector('.param-label')).fontSize),
    font: gd._fullLayout.font.size,
    title: gd._fullLayout.title.font.size,
    height: gd._fullLayout.height,
    line: parseFloat(getComputedStyle(line).strokeWidth),
    actions: getComputedStyle(document.querySelector('.action-bar')).display,
    page: document.getElementById('page').className,
};
"""


def sizes(duo) -> dict:
    return duo.driver.execute_script(SIZES_SCRIPT, dom_id(ids.figure("body")))


def switch_presentation(duo) -> None:
    by_id(duo, ids.PRESENTATION, "input").click()


def test_presentation_mode_enlarges_the_page_is_carried_by_the_link_and_undoes_itself(dash_duo):
    open_page(dash_duo)
    show_plot_tab(dash_duo, "body")
    before = sizes(dash_duo)
    assert before["page"] == "page" and before["actions"] != "none"
    switch_presentation(dash_duo)
    # The fonts and the plot's height are relaid out in turn: wait for both.
    wait_until(
        lambda: (lambda s: s["font"] > before["font"] and s["height"] > before["height"])(sizes(dash_duo)),
        "the figure's fonts and height did not grow",
    )
    now = sizes(dash_duo)
    assert now["page"] == "page presenting" and now["actions"] == "none"
    assert now["label"] > 1.2 * before["label"] and now["title"] > 1.2 * before["title"]
    assert now["height"] > before["height"] and now["line"] > before["line"]
    time.sleep(1)  # the page keeps looking for graphs to scale: it must not scale one twice
    assert sizes(dash_duo)["font"] == now["font"]
    wait_until(lambda: "present=1" in (share_link(dash_duo) or ""), "the link does not carry presentation mode")

    dash_duo.driver.get(share_link(dash_duo))  # a fresh page from the link
    page_class = "const page = document.getElementById(arguments[0]); return page && page.className;"
    wait_until(
        lambda: dash_duo.driver.execute_script(page_class, ids.PAGE) == "page presenting", "the link did not present"
    )
    wait_until(
        lambda: graph_script(dash_duo, ids.figure("body"), "return gd._fullLayout.font.size;") == now["font"],
        "the linked page's figure was not scaled",
    )
    assert by_id(dash_duo, ids.PRESENTATION, "input").is_selected()

    switch_presentation(dash_duo)
    wait_until(lambda: sizes(dash_duo)["font"] == before["font"], "leaving presentation mode kept the large fonts")
    back = sizes(dash_duo)
    assert {k: back[k] for k in ("label", "title", "height", "line", "page")} == {
        k: before[k] for k in ("label", "title", "height", "line", "page")
    }
    assert_no_console_errors(dash_duo)


def png_size(image: bytes) -> tuple[int, int]:
    assert image.startswith(b"\x89PNG\r\n"), image[:16]
    return struct.unpack(">II", image[16:24])


def test_the_camera_exports_a_full_hd_slide_with_the_designs_name(dash_duo):
    open_page(dash_duo)
    show_plot_tab(dash_duo, "body")
    assert png_size(export_image(dash_duo, ids.figure("body"), "ride-lab_body.png")) == (1920, 1080)
    click_radio(dash_duo, ids.EXPORT_FORMAT, "svg")
    wait_until(
        lambda: graph_script(dash_duo, ids.figure("body"), "return gd._context.toImageButtonOptions.format;") == "svg",
        "the camera still says PNG",
    )
    svg = export_image(dash_duo, ids.figure("body"), "ride-lab_body.svg").decode()
    assert "design: sedan" in svg and 'width="1280"' in svg and 'height="720"' in svg
    click_radio(dash_duo, ids.EXPORT_FORMAT, "png")
    assert_no_console_errors(dash_duo)
