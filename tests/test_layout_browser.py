"""The page's layout in a real headless Chromium: usable in a 1280x720 window and at 150 %
browser zoom, and figures whose legends never cover an axis title.

A browser zoom of 150 % is a window of 1/1.5 as many CSS pixels at a device pixel ratio of
1.5 (the page reflows, as it does when a person zooms); the window sizes are set through the
DevTools protocol, exactly, rather than by resizing the browser's window. What is measured is
the elements' boxes as laid out (getBoundingClientRect).
"""

from __future__ import annotations

import json

import pytest
from dash.testing.wait import until
from selenium.webdriver.common.by import By

from components.full_car.settings import FULL_CAR_PRESETS, PLOT_TABS
from components.page import ids

pytestmark = pytest.mark.browser

TIMEOUT = 30.0  # an upper bound: a cold page takes 4-5 s on a quiet machine, 15-40 s on one shared by several test runs
WINDOWS = {  # CSS pixels wide and high, device pixel ratio
    "1280x720": (1280, 720, 1.0),
    "1600x1000 at 150 %": (1067, 667, 1.5),
    "1280x720 at 150 %": (853, 480, 1.5),
}
TOP_TABS = ("Full car", "Quarter car", "Road & comfort")
TALL_ENOUGH = 0.9
"""Of the window's height, that a controls column which scrolls must have (it sticks to the
top of the window as the page scrolls, so it can have all of it)."""
MIN_CONTROLS_WIDTH_PX = 260


def set_window(duo, width: int, height: int, scale: float) -> None:
    duo.driver.execute_cdp_cmd(
        "Emulation.setDeviceMetricsOverride",
        {"width": width, "height": height, "deviceScaleFactor": scale, "mobile": False},
    )


@pytest.fixture
def window(dash_duo, request):
    """The page opened afresh in the window of `request.param`; the browser's own window after."""
    set_window(dash_duo, *WINDOWS[request.param])
    dash_duo.driver.get(dash_duo.server_url)
    until(lambda: figures_drawn(dash_duo), TIMEOUT, msg="the figures were not drawn")
    yield dash_duo
    dash_duo.driver.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})


def figures_drawn(duo) -> bool:
    return duo.driver.execute_script(
        "return [...document.querySelectorAll('.js-plotly-plot')].some(gd => gd.offsetParent && gd.data"
        " && gd.data.length && gd._fullLayout);"
    )


def open_tab(duo, label: str) -> None:
    duo.driver.find_element(By.XPATH, f"//*[contains(@class, 'tab') and normalize-space()='{label}']").click()
    until(lambda: figures_drawn(duo), TIMEOUT, msg=f"no figure drawn on the {label} tab")


LAYOUT_SCRIPT = """
const width = document.documentElement.clientWidth, height = window.innerHeight;
const shown = el => el.offsetParent !== null;
const box = el => { const r = el.getBoundingClientRect(); return {left: r.left, right: r.right, top: r.top}; };
// What a person can reach of an element: the element itself, or the box that scrolls it sideways.
const reach = el => {
    for (let node = el.parentElement; node; node = node.parentElement) {
        if (['auto', 'scroll'].includes(getComputedStyle(node).overflowX)) return node;
    }
    return el;
};
const workspace = [...document.querySelectorAll('.workspace')].find(shown);
const controls = workspace && workspace.querySelector('.controls');
const content = [...document.querySelectorAll('.plots, .road-view')].find(shown);
const parts = [...content.querySelectorAll('.js-plotly-plot, table, .view-controls')].filter(shown);
return {
    width: width,
    height: height,
    page_scroll_width: document.documentElement.scrollWidth,
    content_right: box(content).right,
    parts: parts.map(el => ({what: el.className.baseVal === undefined ? (el.id || el.className || el.tagName) :
                                    el.tagName, right: box(reach(el)).right})),
    controls: controls && {
        width: controls.getBoundingClientRect().width,
        client_height: controls.clientHeight,
        scroll_height: controls.scrollHeight,
    },
};
"""


@pytest.mark.parametrize("window", list(WINDOWS), indirect=True)
def test_every_tab_fits_the_window_and_the_controls_have_its_height(window):
    """Nothing is cut off at the right (the plots, every figure and table, within reach), and
    the controls column is a column: as wide as its sliders need, and if it scrolls, as tall
    as the window, not a short box under the header."""
    for tab in TOP_TABS:
        open_tab(window, tab)
        measured = window.driver.execute_script(LAYOUT_SCRIPT)
        width = measured["width"]
        assert measured["page_scroll_width"] <= width + 1, f"{tab}: the page scrolls sideways"
        assert measured["content_right"] <= width + 1, f"{tab}: the plot panel ends past the window"
        for part in measured["parts"]:
            assert part["right"] <= width + 1, f"{tab}: {part['what']} ends at {part['right']:.0f} of {width} px"
        controls = measured["controls"]
        if controls is None:
            continue  # the road tab has its controls in a row above its read-outs
        assert controls["width"] >= MIN_CONTROLS_WIDTH_PX, f"{tab}: controls {controls['width']:.0f} px wide"
        if controls["scroll_height"] > controls["client_height"]:
            assert controls["client_height"] >= TALL_ENOUGH * measured["height"], (
                f"{tab}: the controls scroll in a box {controls['client_height']} px high, "
                f"in a window {measured['height']} px high"
            )


OVERLAP_SCRIPT = """
const gd = arguments[0];
const rects = selector => [...gd.querySelectorAll(selector)]
    .map(el => ({what: selector, text: (el.textContent || '').slice(0, 40), r: el.getBoundingClientRect()}))
    .filter(item => item.r.width > 0 && item.r.height > 0);
const overlap = (a, b) => Math.min(a.r.right, b.r.right) - Math.max(a.r.left, b.r.left) > 1
    && Math.min(a.r.bottom, b.r.bottom) - Math.max(a.r.top, b.r.top) > 1;
const legends = rects('g.legend');
const titles = rects('.g-xtitle, .g-ytitle').concat(rects('.xtick text'));
const clashes = [];
for (const legend of legends) {
    for (const title of titles) { if (overlap(legend, title)) clashes.push(['legend', title.what, title.text]); }
}
for (const title of rects('.g-gtitle')) {  // the figure's title against the axis titles
    for (const axis of rects('.g-ytitle')) { if (overlap(title, axis)) clashes.push(['title', axis.text]); }
}
return {legends: legends.length, clashes: clashes,
        entries: [...gd.querySelectorAll('.legendtext')].map(el => el.textContent)};
"""


def shown_figures(duo) -> list:
    return duo.driver.execute_script(
        "return [...document.querySelectorAll('.js-plotly-plot')].filter(gd => gd.offsetParent && gd._fullLayout);"
    )


def assert_no_overlaps(duo, where: str, keys: tuple[str, ...] = ()) -> int:
    """No figure on view has a legend over an axis title or tick label, or an axis title over
    its title, and each legend has an entry for each of `keys` (the designs beside the current
    one); the number of figures checked."""
    figures = shown_figures(duo)
    for gd in figures:
        found = duo.driver.execute_script(OVERLAP_SCRIPT, gd)
        title = duo.driver.execute_script("return arguments[0]._fullLayout.title.text", gd)
        assert found["legends"] >= 1, f"{where}: {title} has no legend"
        assert found["clashes"] == [], f"{where}: {title}: {found['clashes']}"
        assert set(keys) <= set(found["entries"]), f"{where}: {title}: legend {found['entries']}"
    return len(figures)


def trace_names(duo, group: str) -> list[str]:
    return duo.driver.execute_script(
        "const el = document.getElementById(arguments[0]); const gd = el && el.querySelector('.js-plotly-plot');"
        "return gd && gd.data ? gd.data.map(t => t.name) : [];",
        json.dumps({"name": group, "type": ids.FIGURE}, sort_keys=True, separators=(",", ":")),
    )


@pytest.mark.parametrize("window", ["1280x720", "1600x1000 at 150 %"], indirect=True)
def test_legends_never_cover_an_axis_title(window):
    """With the most a legend holds (a baseline, two overlays, the phase row), in every figure
    of every tab: the legend sits below the axis titles, and the axis titles clear the title."""
    duo = window
    before = len(trace_names(duo, "body"))
    duo.find_element(f"#{ids.PIN_BASELINE}").click()
    overlays = [name for name in FULL_CAR_PRESETS if name != "sedan"][:2]
    # As the overlay menu sets its value (a multi-value menu is awkward to drive by clicks).
    duo.driver.execute_script(
        "window.dash_clientside.set_props(arguments[0], {value: arguments[1]});", ids.OVERLAYS, overlays
    )
    duo.driver.find_element(By.CSS_SELECTOR, f"#{ids.SHOW_PHASE} input").click()
    expected = ["heave (baseline)", *(f"heave ({name})" for name in overlays)]

    def drawn() -> bool:  # every design, with its phase
        names = trace_names(duo, "body")
        return all(name in names for name in expected) and len(names) >= 2 * 4 * before

    until(drawn, TIMEOUT, msg="the comparisons were not drawn")
    checked = 0
    for value, _label, _groups in PLOT_TABS:
        duo.driver.find_element(By.ID, ids.plot_tab(value)).click()
        until(lambda: figures_drawn(duo), TIMEOUT, msg=f"plot tab {value} was not drawn")
        checked += assert_no_overlaps(duo, f"full car, {value}", ("baseline", *overlays))
    open_tab(duo, "Quarter car")
    for box in duo.driver.find_elements(By.CSS_SELECTOR, f"#{ids.QUARTER_OVERLAYS} input"):
        box.click()
    checked += assert_no_overlaps(duo, "quarter car")
    open_tab(duo, "Road & comfort")
    until(lambda: len(shown_figures(duo)) == 2, TIMEOUT, msg="the road figures were not drawn")
    until(
        lambda: duo.driver.execute_script(
            "return [...document.querySelectorAll('.road-view .js-plotly-plot')].filter(gd => gd.offsetParent)"
            ".every(gd => gd.data && gd.data.some(t => (t.name || '').includes('baseline')));"
        ),
        TIMEOUT,
        msg="the road figures do not show the baseline",
    )
    checked += assert_no_overlaps(duo, "road")
    assert checked >= 2 + 3, "not every figure was checked"
    assert duo.get_logs() == [], "browser console errors"


def validity_warning(duo) -> str:
    return duo.driver.execute_script(
        "const el = document.querySelector('#road-scorecard .road-validity'); return el ? el.textContent : '';"
    )


@pytest.mark.parametrize("window", ["1280x720"], indirect=True)
def test_the_road_tab_says_beside_the_numbers_when_they_are_not_physical(window):
    """On class C at 90 km/h the sedan's tires stay loaded (no warning); on class E every tire
    would be without load for more than 0.1 % of the time, and the scorecard says so above its
    numbers, and marks them; back on class C the warning goes."""
    duo = window
    open_tab(duo, "Road & comfort")
    until(lambda: duo.driver.execute_script("return !!document.querySelector('#road-scorecard table')"), TIMEOUT)
    assert validity_warning(duo) == ""
    duo.select_dcc_dropdown(f"#{ids.ROAD_CLASS}", value="class E")
    until(lambda: "Not physical" in validity_warning(duo), TIMEOUT, msg="no warning on a class E road")
    warning = validity_warning(duo)
    assert "tires LF, RF, RR, LR would be without load" in warning and "more than 0.1 %" in warning
    flagged = duo.driver.execute_script(
        "return [...document.querySelectorAll('#road-scorecard td.not-physical')]"
        ".map(td => td.parentElement.cells[0].textContent);"
    )
    assert flagged == [f"Time without load {corner}" for corner in ("LF", "RF", "RR", "LR")]
    duo.select_dcc_dropdown(f"#{ids.ROAD_CLASS}", value="class C")
    until(lambda: validity_warning(duo) == "", TIMEOUT, msg="the warning stayed on a class C road")
    assert duo.get_logs() == [], "browser console errors"
