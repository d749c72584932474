"""The time-response tab in a real headless Chromium (one app and browser for the module):
an event drawn, the picture playing in step with the plots' time cursor, a design change
redrawing it, the semi-active variant, a refused value and the CSV export, each checked
against `vm.simulate` computed here."""

from __future__ import annotations

import base64
import time

import numpy as np
import pandas as pd
import pytest
from selenium.webdriver.common.keys import Keys
from test_app_browser import assert_no_console_errors, by_id, dom_id, downloaded, wait_until

import vehicle_model as vm
from components.page import ids
from components.page.design import Design

pytestmark = pytest.mark.browser

SEDAN = Design.from_preset(vm.presets["sedan"])
SKYHOOK = Design.from_preset(vm.presets["sedan_skyhook"])
BUMP = vm.CosineBump(height=0.05, length=0.5)  # the tab's first event, at 30 km/h
TIMEOUT = 45.0  # a loaded machine of two cores shared by several test runs

GRAPH_SCRIPT = """
const root = document.getElementById(arguments[0]);
const gd = root && root.querySelector('.js-plotly-plot');
if (!gd || !gd.data || !gd.data.length) return null;
const values = (a) => a && a.bdata ? {bdata: a.bdata, dtype: a.dtype} : (a ? Array.from(a) : null);
return {
    data: gd.data.map(t => ({name: t.name, group: t.legendgroup, y: values(t.y), dash: (t.line || {}).dash})),
    cursors: (gd.layout.shapes || []).filter(s => s.name === 'time cursor').map(s => s.x0),
    // How far [px] each cursor is drawn from where its x0 says (the player slides the paths).
    misdrawn: (gd.layout.shapes || []).map((s, k) => [s, k]).filter(([s]) => s.name === 'time cursor').map(([s, k]) => {
        const axis = gd._fullLayout[s.xref.replace('x', 'xaxis')];
        const box = gd.querySelector('.shapelayer path[data-index="' + k + '"]').getBoundingClientRect();
        const left = gd.getBoundingClientRect().left;
        return Math.abs(box.left + box.width / 2 - left - axis._offset - axis.l2p(s.x0));
    }),
};
"""


def graph(duo, component_id) -> dict | None:
    return duo.driver.execute_script(GRAPH_SCRIPT, dom_id(component_id))


def numbers(values) -> np.ndarray:
    if isinstance(values, dict):  # Plotly keeps a typed array it was sent as its spec
        return np.frombuffer(base64.b64decode(values["bdata"]), dtype="<f4").astype(float)
    return np.asarray(values, dtype=float)


def trace(figure: dict, name: str, group: str = "current") -> np.ndarray | None:
    for t in figure["data"]:
        if t["name"] == name and t["group"] == group and t["y"] is not None:
            return numbers(t["y"])
    return None


def drawn_like(duo, figure: str, name: str, expected: np.ndarray, group: str = "current") -> bool:
    shown = graph(duo, ids.time_figure(figure))
    values = shown and trace(shown, name, group)
    return values is not None and values.shape == expected.shape and np.allclose(values, expected, rtol=1e-5, atol=1e-4)


def wait_drawn(duo, figure: str, name: str, expected: np.ndarray, message: str, group: str = "current") -> None:
    wait_until(lambda: drawn_like(duo, figure, name, expected, group), message, timeout=TIMEOUT)


def simulate(design: Design, event=BUMP, speed_kmh: float = 30.0, control=None) -> vm.TimeResponse:
    return vm.simulate(design.vehicle, design.suspension, event, speed_kmh / 3.6, control=control)


def type_into(duo, name: str, text: str, key=Keys.ENTER) -> None:
    box = by_id(duo, ids.box(ids.TIME, name))
    box.send_keys(Keys.CONTROL, "a")  # as a person replaces a value (Selenium's clear() leaves React's value)
    box.send_keys(text, key)


@pytest.fixture(scope="module")
def time_page(dash_duo):
    dash_duo.driver.get(dash_duo.server_url + "/?tab=time")
    heave = simulate(SEDAN)["body_heave"] * 1e3
    wait_drawn(dash_duo, "motion", "heave", heave, "the time tab did not draw the bump")
    return dash_duo


def test_the_event_is_drawn_as_the_library_simulates_it(time_page):
    duo = time_page
    response = simulate(SEDAN)
    shown = graph(duo, ids.time_figure("tires"))
    np.testing.assert_allclose(trace(shown, "tire 3 RR"), response.total_tire_load(3), rtol=1e-5, atol=0.05)
    weighted = graph(duo, ids.time_figure("driver"))
    np.testing.assert_allclose(trace(weighted, "W_k weighted"), response["driver_accel_weighted"], atol=1e-4)
    assert "cosine bump at 30 km/h" in by_id(duo, ids.TIME_STATUS).text
    assert_no_console_errors(duo)


def test_the_semi_active_variant_is_drawn_and_tabled(time_page):
    duo = time_page
    semi = simulate(SEDAN, control=vm.SemiActive())
    wait_drawn(duo, "motion", "heave", semi["body_heave"] * 1e3, "no semi-active variant drawn", group="semi")
    header = by_id(duo, ids.TIME_METRICS).text
    assert "semi-active variant" in header
    metrics = vm.event_metrics(semi)
    assert f"{metrics.vdv:.4g}" in header
    forces = graph(duo, ids.time_figure("force_velocity"))
    assert any("given by the damper" in t["name"] for t in forces["data"])


def wheel_at(response: vm.TimeResponse, design: Design, t: float) -> float:
    """The right front wheel's height [m, up +] at the sample of time `t`: zu = zb - zs."""
    k = round(t * 500)
    body = np.array([response["body_heave"][k], response["body_pitch"][k], response["body_roll"][k]])
    return -((vm.body_corner_jacobian(design.vehicle) @ body)[1] - response["susp_compression_2"][k])


def wheel_shown(duo, car: dict) -> float:
    """The right front wheel's height [m, up +] the car picture draws, its exaggeration taken out."""
    title = duo.driver.execute_script(
        "return document.getElementById(arguments[0]).querySelector('.gtitle').textContent;", dom_id(ids.TIME_CAR)
    )
    exaggeration = float(title.split("drawn ")[1].split("×")[0])
    wheel = next(d for d in car["data"] if d["name"] == "side wheel RF")
    at_rest = 0.31  # car_picture.WHEEL_RADIUS_M: a wheel at rest is centred a radius up
    return ((max(wheel["y"]) + min(wheel["y"])) / 2 - at_rest) / exaggeration


def test_the_picture_plays_in_step_with_the_time_cursor(time_page):
    duo = time_page
    frame = lambda: int(duo.driver.execute_script("return Number(document.body.dataset.timeFrame || -1);"))  # noqa: E731
    by_id(duo, ids.TIME_PLAY).click()
    wait_until(lambda: frame() > 3, "the picture did not play", timeout=TIMEOUT)
    by_id(duo, ids.TIME_PAUSE).click()
    time.sleep(0.3)
    shown = frame()
    time.sleep(0.5)
    assert frame() == shown, "pause did not stop the picture"
    motion, car = graph(duo, ids.time_figure("motion")), graph(duo, ids.TIME_CAR)
    t = float(by_id(duo, ids.TIME_CLOCK).text.split()[0])
    assert motion["cursors"] and all(c == pytest.approx(t, abs=1e-9) for c in motion["cursors"])
    assert t > 0.01 and max(motion["misdrawn"]) < 1.0, motion["misdrawn"]  # drawn where it says
    # The picture shows the sample at the cursor: the near front wheel drawn at its height.
    assert wheel_shown(duo, car) == pytest.approx(wheel_at(simulate(SEDAN), SEDAN, t), abs=1e-4)
    # Scrubbing moves the cursor and the picture with no request.
    scrub = by_id(duo, ids.TIME_SCRUB)
    duo.driver.execute_script(
        "arguments[0].value = '500'; arguments[0].dispatchEvent(new Event('input', {bubbles: true}));", scrub
    )
    wait_until(lambda: abs(graph(duo, ids.time_figure("travel"))["cursors"][0] - 1.5) < 0.05, "scrub did not move")
    assert max(graph(duo, ids.time_figure("travel"))["misdrawn"]) < 1.0


ANIMATED = """
const gd = document.getElementById(arguments[0]).querySelector('.js-plotly-plot');
window.__timeAnimated = 0;
gd.on('plotly_animated', () => { window.__timeAnimated += 1; });
"""


def test_a_design_change_redraws_the_tab(time_page):
    duo = time_page
    duo.driver.execute_script(ANIMATED, dom_id(ids.time_figure("actuator")))
    duo.select_dcc_dropdown(f"#{ids.PRESET}", value="sedan_skyhook")
    skyhook = simulate(SKYHOOK)
    wait_drawn(duo, "actuator", "1 LF", skyhook["actuator_force_1"], "the preset did not redraw the tab")
    assert np.abs(skyhook["actuator_force_1"]).max() > 100  # the skyhook actuator pushes
    # Drawn as a patch of its traces (Plotly.animate), not as a whole figure.
    assert duo.driver.execute_script("return window.__timeAnimated;") >= 1


def test_a_refused_value_is_explained_and_changes_nothing(time_page):
    duo = time_page
    semi = simulate(SKYHOOK, control=vm.SemiActive())  # the design the previous test loaded
    wait_drawn(duo, "motion", "heave", semi["body_heave"] * 1e3, "no semi-active variant drawn", group="semi")
    before = graph(duo, ids.time_figure("motion"))
    type_into(duo, "height_mm", "-20")
    message = by_id(duo, ids.box_message(ids.TIME, "height_mm"))
    wait_until(lambda: "out of range" in message.text, "no message under the height box")
    assert graph(duo, ids.time_figure("motion"))["data"] == before["data"]
    type_into(duo, "height_mm", "30", Keys.TAB)
    wait_until(lambda: message.text == "", "the message stayed")


def test_the_csv_export_holds_the_runs_as_the_library_computes_them(time_page):
    duo = time_page
    type_into(duo, "height_mm", "40")
    design = SKYHOOK  # the design the previous test loaded
    bump = vm.CosineBump(height=0.04, length=0.5)
    wait_drawn(duo, "motion", "heave", simulate(design, bump)["body_heave"] * 1e3, "the 40 mm bump was not drawn")
    by_id(duo, ids.TIME_DOWNLOAD_CSV_BUTTON).click()
    table = pd.read_csv(downloaded(duo, "ride-lab_time_bump.csv"), comment="#")
    assert set(table.run) == {"current", "semi"}
    for role, control in (("current", None), ("semi", vm.SemiActive())):
        expected = simulate(design, bump, control=control).to_frame()
        rows = table[table.run == role].drop(columns="run").reset_index(drop=True)
        np.testing.assert_allclose(rows.to_numpy(float), expected.to_numpy(float), rtol=1e-8, atol=1e-12)


def test_each_time_plot_exports_the_image_format_chosen(time_page):
    from test_exports_browser import assert_png, assert_svg, export_image

    duo = time_page
    assert_png(export_image(duo, ids.time_figure("tires"), "ride-lab_time-tires.png"), "the tire plot")
    duo.driver.find_element("xpath", f"//*[@id='{ids.EXPORT_FORMAT}']//label[.//input[@value='svg']]").click()
    assert_svg(export_image(duo, ids.time_figure("motion"), "ride-lab_time-motion.svg"), "the body plot")
    assert_svg(export_image(duo, ids.TIME_CAR, "ride-lab_time-car.svg"), "the car picture")


def test_after_a_change_the_picture_shows_the_new_run_at_the_cursor(time_page):
    duo = time_page
    scrub = by_id(duo, ids.TIME_SCRUB)
    duo.driver.execute_script(
        "arguments[0].value = '67'; arguments[0].dispatchEvent(new Event('input', {bubbles: true}));", scrub
    )
    type_into(duo, "height_mm", "35")
    bump = vm.CosineBump(height=0.035, length=0.5)
    response = simulate(SKYHOOK, bump)  # the design an earlier test loaded
    wait_drawn(duo, "motion", "heave", response["body_heave"] * 1e3, "the 35 mm bump was not drawn")
    t = float(by_id(duo, ids.TIME_CLOCK).text.split()[0])
    assert t == pytest.approx(0.2, abs=1e-9)  # the frame at or before 0.201 s (25 a second)
    expected = wheel_at(response, SKYHOOK, t)
    assert abs(expected) > 1e-3  # the wheel is off its rest position then
    wait_until(
        lambda: abs(wheel_shown(duo, graph(duo, ids.TIME_CAR)) - expected) < 1e-4,
        "the picture does not show the new run at the cursor",
    )
    assert max(graph(duo, ids.time_figure("tires"))["misdrawn"]) < 1.0
    # The semi-active run of the new bump follows; wait for it, so the server is not stopped mid-run.
    semi = simulate(SKYHOOK, bump, control=vm.SemiActive())
    wait_drawn(duo, "motion", "heave", semi["body_heave"] * 1e3, "the 35 mm bump's semi-active run", group="semi")
