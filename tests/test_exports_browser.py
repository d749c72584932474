"""Image export, the modebar and the quarter-car tab's own view, baseline and CSV, in a real
headless Chromium (dash.testing's `dash_duo`, one app and browser for the module), checked
against the library computed here."""

from __future__ import annotations

import io

import numpy as np
import pandas as pd
import pytest
from selenium.webdriver.common.by import By
from test_app_browser import (
    PLOT_SCRIPT,
    SEDAN,
    SEDAN_RATES,
    as_array,
    assert_no_console_errors,
    by_id,
    checked_radio,
    click_radio,
    dom_id,
    downloaded,
    library_magnitude,
    open_page,
    plot,
    show_plot_tab,
    wait_until,
)

import vehicle_model as vm
from components.page import ids
from components.page.graphs import slide_options

pytestmark = pytest.mark.browser

QUARTER_25 = vm.presets["quarter_car_25"].quarter_car  # the quarter car a new page shows
QUARTER_50 = vm.presets["quarter_car_50"].quarter_car


def open_tab(duo, label: str) -> None:
    duo.driver.find_element(By.XPATH, f"//*[contains(@class, 'tab') and normalize-space()='{label}']").click()


def graph_script(duo, component_id, script: str):
    """Run `script` with `gd`, the plotted graph of a dcc.Graph (null while it is not drawn)."""
    return duo.driver.execute_script(
        "const root = document.getElementById(arguments[0]);"
        "const gd = root && root.querySelector('.js-plotly-plot');"
        "if (!gd || !gd._context || !gd.data || !gd.data.length) return null;" + script,
        dom_id(component_id),
    )


def modebar_titles(duo, component_id) -> list[str] | None:
    return graph_script(
        duo, component_id, "return Array.from(gd.querySelectorAll('.modebar-btn')).map(b => b.dataset.title);"
    )


def export_image(duo, component_id, filename: str) -> bytes:
    """Press the graph's modebar camera; the file it downloads."""
    wait_until(lambda: modebar_titles(duo, component_id), f"{dom_id(component_id)} was not drawn")
    graph_script(
        duo, component_id, "gd.querySelector('.modebar-btn[data-title^=\"Download plot\"]').click(); return true;"
    )
    image = downloaded(duo, filename).read_bytes()
    # Plotly's "Taking snapshot" note lies over the plot tabs until it fades: wait it out.
    notes = "return document.querySelectorAll('.plotly-notifier .notifier-note').length;"
    wait_until(lambda: duo.driver.execute_script(notes) == 0, "Plotly's snapshot note did not fade", timeout=10)
    return image


def assert_svg(image: bytes, what: str) -> None:
    assert image.lstrip().startswith(b"<svg") and b"</svg>" in image, f"{what} is not an SVG: {image[:60]!r}"


def assert_png(image: bytes, what: str) -> None:
    assert image.startswith(b"\x89PNG\r\n"), f"{what} is not a PNG: {image[:60]!r}"


def quarter_plot(duo) -> dict | None:
    data = duo.driver.execute_script(PLOT_SCRIPT, ids.QUARTER_FIGURE)
    if data is None:
        return None
    for trace in data["traces"]:
        trace["x"], trace["y"] = as_array(trace["x"]), as_array(trace["y"])
    return data


def quarter_trace(duo, name: str) -> dict | None:
    figure = quarter_plot(duo)
    found = [t for t in (figure["traces"] if figure else []) if t["name"] == name]
    return found[0] if found else None


def quarter_matches(duo, name: str, car: vm.QuarterCar, output: str, db: bool = False) -> bool:
    """Whether trace `name` of the quarter figure is |H| of `car` (in dB if `db`), from the library."""
    trace = quarter_trace(duo, name)
    if trace is None or trace["x"].size < 50:
        return False
    magnitude = np.abs(vm.quarter_car_response(car, trace["x"])[output, "road"])
    expected = 20 * np.log10(magnitude) if db else magnitude
    return bool(np.allclose(trace["y"], expected, rtol=1e-6, atol=1e-9))


def y_axis_type(duo, component_id) -> str | None:
    return graph_script(duo, component_id, "return gd._fullLayout.yaxis.type;")


def open_quarter_tab(duo) -> None:
    open_tab(duo, "Quarter car")
    wait_until(lambda: quarter_matches(duo, "body / road", QUARTER_25, "body_heave"), "the quarter car was not drawn")


# --- image export ---------------------------------------------------------------------------


def test_svg_switch_reaches_every_figure_already_drawn(dash_duo):
    open_page(dash_duo)
    body = ids.figure("body")
    show_plot_tab(dash_duo, "body")
    assert_png(export_image(dash_duo, body, "ride-lab_body.png"), "the body figure before the switch")
    open_tab(dash_duo, "Road & comfort")
    wait_until(lambda: modebar_titles(dash_duo, ids.TRADEOFF_FIGURE), "the trade-off figure was not drawn")
    wait_until(lambda: modebar_titles(dash_duo, ids.ROAD_SPECTRA), "the road spectra were not drawn")
    click_radio(dash_duo, ids.EXPORT_FORMAT, "svg")
    # The road tab's figures were drawn before the switch: their camera now exports SVG.
    assert_svg(export_image(dash_duo, ids.TRADEOFF_FIGURE, "ride-lab_tradeoff.svg"), "the trade-off figure")
    assert_svg(export_image(dash_duo, ids.ROAD_SPECTRA, "ride-lab_road-spectra.svg"), "the road spectra")
    open_quarter_tab(dash_duo)
    assert_svg(export_image(dash_duo, ids.QUARTER_FIGURE, "ride-lab_quarter-car.svg"), "the quarter-car figure")
    # Back to PNG while the quarter figure is on screen, then to SVG again.
    click_radio(dash_duo, ids.EXPORT_FORMAT, "png")
    assert_png(export_image(dash_duo, ids.QUARTER_FIGURE, "ride-lab_quarter-car.png"), "the quarter-car figure")
    click_radio(dash_duo, ids.EXPORT_FORMAT, "svg")
    open_tab(dash_duo, "Full car")
    show_plot_tab(dash_duo, "body")
    assert_svg(export_image(dash_duo, body, "ride-lab_body.svg"), "the body figure")
    show_plot_tab(dash_duo, "tires")
    assert_svg(export_image(dash_duo, ids.figure("tires"), "ride-lab_tires.svg"), "the tires figure")
    assert_no_console_errors(dash_duo)


def test_svg_switch_reaches_the_figure_on_screen(dash_duo):
    """The figure shown when the switch changes, with nothing drawn since."""
    open_page(dash_duo)
    body = ids.figure("body")
    show_plot_tab(dash_duo, "body")
    wait_until(lambda: modebar_titles(dash_duo, body), "the body figure was not drawn")
    events = "return Object.keys((gd._ev && gd._ev._events) || {}).sort();"  # dcc.Graph's, for its props
    bound = graph_script(dash_duo, body, events)
    click_radio(dash_duo, ids.EXPORT_FORMAT, "svg")
    wait_until(lambda: "Download plot" in modebar_titles(dash_duo, body), "the camera still says PNG")
    assert_svg(export_image(dash_duo, body, "ride-lab_body.svg"), "the body figure")
    assert graph_script(dash_duo, body, "return gd._context.toImageButtonOptions;") == {
        "format": "svg",
        "filename": "ride-lab_body",
        "width": 1280,
        "height": 720,
        "slide": slide_options(),
    }
    assert "plotly_relayout" in bound and graph_script(dash_duo, body, events) == bound, "events lost in the switch"
    assert_no_console_errors(dash_duo)


def test_no_graph_offers_to_share_the_chart_with_a_cloud(dash_duo):
    open_page(dash_duo)
    titles = {}
    for group in ("body", "suspension", "transfer", "tires"):
        show_plot_tab(dash_duo, group)
        titles[group] = modebar_titles(dash_duo, ids.figure(group))
    open_quarter_tab(dash_duo)
    titles["quarter"] = modebar_titles(dash_duo, ids.QUARTER_FIGURE)
    open_tab(dash_duo, "Road & comfort")
    for graph in (ids.TRADEOFF_FIGURE, ids.ROAD_SPECTRA):
        wait_until(lambda graph=graph: modebar_titles(dash_duo, graph), f"{graph} was not drawn")
        titles[graph] = modebar_titles(dash_duo, graph)
    for name, found in titles.items():
        assert found and any(t.startswith("Download plot") for t in found), f"{name}: no camera in {found}"
        assert not [t for t in found if "share" in t.lower() or "cloud" in t.lower()], f"{name}: {found}"
        assert not [t for t in found if "chart studio" in t.lower() or "plotly" in t.lower()], f"{name}: {found}"
    assert_no_console_errors(dash_duo)


# --- the quarter-car tab --------------------------------------------------------------------


def test_quarter_tabs_db_switch_changes_the_quarter_figure_alone(dash_duo):
    open_page(dash_duo)
    open_quarter_tab(dash_duo)
    click_radio(dash_duo, ids.QUARTER_SCALE, "db")
    wait_until(
        lambda: quarter_matches(dash_duo, "tire load / road", QUARTER_25, "tire_load", db=True),
        "the quarter figure is not in dB",
    )
    assert y_axis_type(dash_duo, ids.QUARTER_FIGURE) == "linear"
    open_tab(dash_duo, "Full car")
    assert checked_radio(dash_duo, ids.SCALE) == "log"
    body = plot(dash_duo, "body")["traces"][0]
    assert y_axis_type(dash_duo, ids.figure("body")) == "log"
    expected = library_magnitude(SEDAN.vehicle, SEDAN_RATES, "body_heave", "heave", body["x"])
    np.testing.assert_allclose(body["y"], expected, rtol=1e-6)
    # And the other way: the full car in dB, the quarter car as its own switch says.
    click_radio(dash_duo, ids.SCALE, "log")
    click_radio(dash_duo, "show-phase", "phase")
    open_tab(dash_duo, "Quarter car")
    wait_until(lambda: quarter_plot(dash_duo) is not None, "the quarter figure was not drawn again")
    assert checked_radio(dash_duo, ids.QUARTER_SCALE) == "db"
    assert not by_id(dash_duo, ids.QUARTER_SHOW_PHASE, "input").is_selected()
    assert quarter_matches(dash_duo, "body / road", QUARTER_25, "body_heave", db=True)
    assert len(quarter_plot(dash_duo)["traces"]) == 3, "the quarter figure shows no phase row"
    assert_no_console_errors(dash_duo)


def full_car_actions_shown(duo) -> list[bool]:
    return [by_id(duo, action).is_displayed() for action in ids.FULL_CAR_ACTIONS]


def test_quarter_tab_pins_and_clears_its_own_baseline(dash_duo):
    open_page(dash_duo)
    assert all(full_car_actions_shown(dash_duo))
    open_quarter_tab(dash_duo)
    wait_until(lambda: not any(full_car_actions_shown(dash_duo)), "the full-car actions show on the quarter tab")
    assert by_id(dash_duo, ids.DOWNLOAD_REPORT_BUTTON).is_displayed(), "the report covers every tab"
    dash_duo.find_element(f"#{ids.QUARTER_PIN_BASELINE}").click()
    dash_duo.select_dcc_dropdown(f"#{ids.QUARTER_PRESET}", value="quarter_car_50")
    wait_until(
        lambda: (
            quarter_matches(dash_duo, "body / road", QUARTER_50, "body_heave")
            and quarter_matches(dash_duo, "body / road (baseline)", QUARTER_25, "body_heave")
        ),
        "the quarter figure does not show the new car over its baseline",
    )
    assert quarter_trace(dash_duo, "body / road (baseline)")["dash"] == "dash"
    assert "quarter_car_25" in by_id(dash_duo, ids.QUARTER_BASELINE_NOTE).text
    open_tab(dash_duo, "Full car")
    wait_until(lambda: all(full_car_actions_shown(dash_duo)), "the full-car actions did not come back")
    names = [t["name"] for t in plot(dash_duo, "body")["traces"]]
    assert not [n for n in names if "baseline" in n], "the quarter car's pin pinned the full car"
    open_tab(dash_duo, "Quarter car")
    wait_until(lambda: quarter_trace(dash_duo, "body / road (baseline)") is not None, "the pin did not last")
    dash_duo.find_element(f"#{ids.QUARTER_CLEAR_BASELINE}").click()
    wait_until(lambda: quarter_trace(dash_duo, "body / road (baseline)") is None, "the baseline was not cleared")
    assert quarter_matches(dash_duo, "body / road", QUARTER_50, "body_heave")
    assert "No baseline" in by_id(dash_duo, ids.QUARTER_BASELINE_NOTE).text
    assert_no_console_errors(dash_duo)


def test_quarter_tab_downloads_its_own_curves(dash_duo):
    open_page(dash_duo)
    open_quarter_tab(dash_duo)
    dash_duo.find_element(f"#{ids.QUARTER_PIN_BASELINE}").click()
    dash_duo.select_dcc_dropdown(f"#{ids.QUARTER_PRESET}", value="quarter_car_50")
    wait_until(lambda: quarter_matches(dash_duo, "body / road", QUARTER_50, "body_heave"), "the preset was not drawn")
    wait_until(lambda: quarter_trace(dash_duo, "body / road (baseline)") is not None, "no baseline trace")
    dash_duo.find_element(f"#{ids.QUARTER_DOWNLOAD_CSV_BUTTON}").click()
    text = downloaded(dash_duo, "ride-lab_quarter-car_curves.csv").read_text()
    frame = pd.read_csv(io.StringIO(text), comment="#")
    outputs = ("body_heave", "tire_load", "susp_travel")
    assert {c.split(":")[0] for c in frame.columns[1:]} == {"current", "baseline"}
    for name, car in (("current", QUARTER_50), ("baseline", QUARTER_25)):
        response = vm.quarter_car_response(car, frame["freq_hz"].to_numpy())
        for output in outputs:
            (column,) = [c for c in frame.columns if c.startswith(f"{name}:{output}/road:magnitude")]
            np.testing.assert_allclose(frame[column], np.abs(response[output, "road"]), rtol=1e-10)
    # What the figure shows is what the file holds: the current car's body curve, point for point.
    shown = quarter_trace(dash_duo, "body / road")
    on_grid = np.interp(shown["x"], frame["freq_hz"], frame["current:body_heave/road:magnitude [m/m]"])
    np.testing.assert_allclose(on_grid, shown["y"], rtol=1e-9)
    assert_no_console_errors(dash_duo)


def test_report_holds_the_road_tabs_settings_and_the_quarter_tabs_car(dash_duo):
    open_page(dash_duo)
    open_tab(dash_duo, "Road & comfort")
    click_radio(dash_duo, ids.ROAD_COHERENCE, "independent")
    wait_until(
        lambda: "independent" in (by_id(dash_duo, ids.ROAD_COHERENCE, "input:checked").get_attribute("value")), ""
    )
    open_tab(dash_duo, "Quarter car")
    dash_duo.select_dcc_dropdown(f"#{ids.QUARTER_PRESET}", value="quarter_car_50")
    wait_until(lambda: quarter_matches(dash_duo, "body / road", QUARTER_50, "body_heave"), "the preset was not drawn")
    open_tab(dash_duo, "Full car")
    dash_duo.find_element(f"#{ids.PIN_BASELINE}").click()
    wait_until(lambda: any("(baseline)" in t["name"] for t in plot(dash_duo, "body")["traces"]), "no baseline drawn")
    dash_duo.find_element(f"#{ids.DOWNLOAD_REPORT_BUTTON}").click()
    report = downloaded(dash_duo, "ride-lab_report.html").read_text()
    road = vm.Road.iso8608("C", speed=90.0 / 3.6, coherence="independent")
    metrics = vm.ride_metrics(SEDAN.vehicle, SEDAN.suspension, road)
    assert "class C road at 90 km/h, left/right coherence independent" in report
    cell = report.split("Driver acceleration, W_k weighted (a_w)</td><td>", 1)[1].split("<", 1)[0]
    assert float(cell) == pytest.approx(metrics.weighted_accel_rms, rel=5e-3)
    assert "preset sedan as loaded); it equals the current design" in report
    assert "<h2>Quarter car</h2>" in report and f"<td>Relative damper c</td><td>{QUARTER_50.damping:.6g}</td>" in report
    assert_no_console_errors(dash_duo)
