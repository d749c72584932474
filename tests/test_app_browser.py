"""The app in a real headless Chromium (dash.testing's `dash_duo`), checked against the library.

One app server and one browser serve the whole module (see the `dash_duo` fixture below); each
test opens the page afresh, so no state carries from one test to the next. What a plot shows
is read from the graph in the page (`gd.data`) and compared with `vehicle_model` computed
here for the design the test expects.
"""

from __future__ import annotations

import base64
import dataclasses
import json
import math
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from dash.testing import errors as dash_testing_errors
from dash.testing.wait import until
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

import vehicle_model as vm
from components.full_car.settings import PLOT_TABS
from components.page.controls import slider_step
from components.page.design import DEFAULT_DESIGN, Design
from components.page.ids import plot_tab

pytestmark = pytest.mark.browser

TIMEOUT = 30.0  # an upper bound: a cold page takes 4-5 s on a quiet machine, 15-40 s on one shared by several test runs
"""Seconds to wait for the page to react; a slider move takes well under one."""

SEDAN = vm.presets["sedan"]  # the design a new page shows
SEDAN_RATES = dataclasses.asdict(SEDAN.suspension.to_modal_rates())
RATE_SPECS = {spec.name: spec for spec in vm.parameter_specs(vm.ModalRates)}

CHECKED_CURVES = (
    # (figure group, trace index, trace name, output, input) for the default view, road heave.
    ("body", 0, "heave", "body_heave", "heave"),
    ("body", 1, "pitch (cross)", "body_pitch", "heave"),
    ("driver", 0, "driver seat", "driver_accel", "heave"),
    ("suspension", 0, "heave", "susp_heave", "heave"),
    ("transfer", 0, "fore/aft due to heave", "fore_aft_transfer", "heave"),
    ("tires", 0, "tire 1 LF", "tire_load_1", "heave"),
)
"""A curve of every figure, each compared with the library after a change."""


# --- the page -------------------------------------------------------------------------------


def dom_id(component_id: str | dict) -> str:
    """The DOM id Dash gives a component id (a pattern-matching id is JSON with sorted keys)."""
    if isinstance(component_id, dict):
        return json.dumps(component_id, sort_keys=True, separators=(",", ":"))
    return component_id


def by_id(duo, component_id, selector: str | None = None):
    """The element of a component (or the first match of `selector` inside it)."""
    element = duo.driver.execute_script(
        "const el = document.getElementById(arguments[0]);"
        "return el && (arguments[1] ? el.querySelector(arguments[1]) : el);",
        dom_id(component_id),
        selector,
    )
    assert element is not None, f"no element {selector or ''} in #{dom_id(component_id)}"
    return element


def rate_slider(duo, name: str):
    """The handle of a modal-rate slider: arrow keys move it one step."""
    return by_id(duo, {"type": "rate", "name": name}, "[role=slider]")


def rate_value(duo, name: str) -> float:
    return float(rate_slider(duo, name).get_attribute("aria-valuenow"))


def wait_until(condition, message: str, timeout: float = TIMEOUT):
    return until(condition, timeout, poll=0.05, msg=message)


def open_page(duo, url: str | None = None) -> None:
    """Load the page (the app's home page unless `url` is given) and wait for its first round
    of callbacks: the share link is written once the page has read its URL."""
    duo.driver.get(url or duo.server_url)
    wait_until(lambda: all(plot(duo, group) for group in ("body", "tires")), "the figures were not drawn")
    wait_until(lambda: "?v=" in (share_link(duo) or ""), "the share link was not written")


def share_link(duo) -> str | None:
    return duo.driver.execute_script("const el = document.getElementById('share-link'); return el && el.value;")


def assert_no_console_errors(duo) -> None:
    errors = duo.get_logs()
    assert errors == [], f"browser console errors: {errors}"


def click_radio(duo, component_id: str, value: str) -> None:
    duo.driver.find_element(By.XPATH, f"//*[@id='{component_id}']//label[.//input[@value='{value}']]").click()


def checked_radio(duo, component_id: str) -> str:
    return by_id(duo, component_id, "input:checked").get_attribute("value")


# --- what the plots show --------------------------------------------------------------------

PLOT_SCRIPT = """
const root = document.getElementById(arguments[0]);
const gd = root && root.querySelector('.js-plotly-plot');
if (!gd || !gd.data || !gd.data.length) return null;
const plain = v => (v && v.bdata !== undefined) ? {dtype: v.dtype, bdata: v.bdata} : Array.from(v || []);
return {
    title: gd.layout.title && gd.layout.title.text,
    traces: gd.data.map(t => ({name: t.name, dash: t.line && t.line.dash, x: plain(t.x), y: plain(t.y)})),
};
"""


def as_array(values) -> np.ndarray:
    """A trace's x or y as sent: a base64 typed array ({dtype, bdata}) or a plain list."""
    if isinstance(values, dict):
        return np.frombuffer(base64.b64decode(values["bdata"]), dtype=np.dtype(values["dtype"])).astype(float)
    return np.array([np.nan if v is None else v for v in values], dtype=float)


PLOT_TAB_OF = {group: tab for tab, _label, groups in PLOT_TABS for group in groups}


def show_plot_tab(duo, group: str) -> None:
    """Open the plot tab that holds figure `group` (only the open tab's figures are drawn)."""
    tab = duo.driver.find_element(By.ID, plot_tab(PLOT_TAB_OF[group]))
    if "plot-tab--selected" not in (tab.get_attribute("class") or ""):
        tab.click()
        wait_until(
            lambda: duo.driver.execute_script(PLOT_SCRIPT, dom_id({"type": "figure", "name": group})) is not None,
            f"figure {group} was not drawn after opening its tab",
        )


def plot(duo, group: str) -> dict | None:
    """Title and traces (name, dash, x, y) of full-car figure `group` as drawn, or None."""
    show_plot_tab(duo, group)
    data = duo.driver.execute_script(PLOT_SCRIPT, dom_id({"type": "figure", "name": group}))
    if data is None:
        return None
    for trace in data["traces"]:
        trace["x"], trace["y"] = as_array(trace["x"]), as_array(trace["y"])
    return data


def library_magnitude(vehicle: vm.Vehicle, rates: dict, output: str, input: str, freq_hz) -> np.ndarray:
    """|H| of one channel of the design, from the library."""
    response = vm.frequency_response(vehicle, vm.ModalRates(**rates).to_suspension(), np.asarray(freq_hz))
    return np.abs(response[output, input])


def curve_mismatches(
    duo, rates: dict, vehicle: vm.Vehicle = SEDAN.vehicle, checks=CHECKED_CURVES, baseline: bool = False
) -> list[str]:
    """How the checked curves of the current design (or of the baseline) differ from the
    library's for `rates` and `vehicle`: empty when every one matches."""
    problems = []
    for group, index, name, output, input in checks:
        figure = plot(duo, group)
        traces = figure["traces"] if figure else []
        if baseline:
            found = [t for t in traces if t["name"] == f"{name} (baseline)"]
            trace = found[0] if found else None
        else:
            trace = traces[index] if index < len(traces) and traces[index]["name"] == name else None
        if trace is None:
            problems.append(f"{group}: no trace {name!r}{' (baseline)' if baseline else ''} at {index}")
            continue
        expected = library_magnitude(vehicle, rates, output, input, trace["x"])
        if trace["x"].size == 0 or not np.allclose(trace["y"], expected, rtol=1e-5, atol=0.0):
            error = np.nanmax(np.abs(trace["y"] / expected - 1)) if trace["x"].size else np.inf
            problems.append(f"{group} {name!r}: {output}/{input} off the library's by up to {error:.2e}")
    return problems


def plotted_curves_match(duo, rates: dict, **kwargs) -> bool:
    return not curve_mismatches(duo, rates, **kwargs)


def wait_for_curves(duo, rates: dict, message: str, **kwargs) -> None:
    try:
        wait_until(lambda: plotted_curves_match(duo, rates, **kwargs), message)
    except dash_testing_errors.TestingTimeoutError:
        pytest.fail(f"{message}: {'; '.join(curve_mismatches(duo, rates, **kwargs))}")


def press_right(duo, name: str, times: int = 1) -> dict:
    """Move a rate slider right by `times` steps; the sedan's rates with the new value."""
    before = rate_value(duo, name)
    handle = rate_slider(duo, name)
    for _ in range(times):
        handle.send_keys(Keys.ARROW_RIGHT)
    wait_until(lambda: rate_value(duo, name) > before, f"slider {name} did not move")
    return {**SEDAN_RATES, name: rate_value(duo, name)}


# --- the tests ------------------------------------------------------------------------------


def test_page_loads_without_console_errors(dash_duo):
    open_page(dash_duo)
    for group in ("body", "driver", "suspension", "transfer", "tires"):
        figure = plot(dash_duo, group)
        assert figure and figure["traces"] and figure["traces"][0]["x"].size > 50, f"figure {group} is empty"
    assert plot(dash_duo, "body")["title"] == "Body motion due to road heave"
    assert dash_duo.find_element("#design-status").text == "Design is stable."
    assert rate_value(dash_duo, "heave_stiffness") == pytest.approx(SEDAN_RATES["heave_stiffness"])
    number_box = by_id(dash_duo, {"type": "rate-box", "name": "heave_stiffness"})
    assert number_box.is_displayed()
    assert float(number_box.get_attribute("value")) == pytest.approx(SEDAN_RATES["heave_stiffness"])
    assert plotted_curves_match(dash_duo, SEDAN_RATES), "the first page does not show the sedan"
    assert_no_console_errors(dash_duo)


def test_slider_redraws_curves_with_library_values(dash_duo):
    open_page(dash_duo)
    before = plot(dash_duo, "body")["traces"][0]
    rates = press_right(dash_duo, "heave_stiffness")
    assert rates["heave_stiffness"] > SEDAN_RATES["heave_stiffness"]
    wait_for_curves(dash_duo, rates, "the curves do not show the library's response of the moved design")
    after = plot(dash_duo, "body")["traces"][0]
    assert not np.allclose(after["y"], library_magnitude(SEDAN.vehicle, SEDAN_RATES, "body_heave", "heave", after["x"]))
    # A stiffer heave spring raises the body heave resonance.
    assert after["x"][np.nanargmax(after["y"])] > before["x"][np.nanargmax(before["y"])]
    # The read-outs follow once the plots are drawn: the modes table, and the range of the
    # heave-pitch coupling, which is held inside the geometric mean of the rates it couples.
    modes = vm.modes(SEDAN.vehicle, vm.ModalRates(**rates).to_suspension()).set_index("name")
    heave_hz = f"{modes.at['body heave', 'natural_freq_hz']:.3f}"
    wait_until(lambda: heave_hz in by_id(dash_duo, "modes-table").text, "the modes table did not follow the move")
    # Its end is the last step of the slider inside 0.995 of the limit, so that 0 is a step too.
    reach = 0.995 * math.sqrt(rates["heave_stiffness"] * rates["pitch_stiffness"])
    step = slider_step(RATE_SPECS["heave_pitch_stiffness"])
    coupling = rate_slider(dash_duo, "heave_pitch_stiffness")
    wait_until(
        lambda: float(coupling.get_attribute("aria-valuemax")) == pytest.approx(step * (reach // step), rel=1e-12),
        "the coupling slider's range did not follow the rates it couples",
    )
    assert_no_console_errors(dash_duo)


def test_input_mode_switch_changes_titles_and_curves(dash_duo):
    open_page(dash_duo)
    click_radio(dash_duo, "input-mode", "roll")
    roll_checks = (
        ("body", 2, "roll", "body_roll", "roll"),
        ("driver", 0, "driver seat", "driver_accel", "roll"),
        ("suspension", 2, "roll", "susp_roll", "roll"),
        ("tires", 0, "tire 1 LF", "tire_load_1", "roll"),
    )
    wait_until(lambda: plot(dash_duo, "body")["title"] == "Body motion due to road roll", "body title unchanged")
    wait_for_curves(dash_duo, SEDAN_RATES, "the curves are not the response to road roll", checks=roll_checks)
    # The sedan is laterally symmetric: road roll moves no heave or pitch, and the plot says so.
    names = [t["name"] for t in plot(dash_duo, "body")["traces"]]
    assert names == ["heave (cross) ≡ 0", "pitch (cross) ≡ 0", "roll"]
    assert plot(dash_duo, "tires")["title"] == "Dynamic tire load due to road roll"
    assert plot(dash_duo, "driver")["title"] == "Driver vertical acceleration due to road roll"
    assert_no_console_errors(dash_duo)


def test_preset_applies_to_sliders_and_curves(dash_duo):
    open_page(dash_duo)
    dash_duo.select_dcc_dropdown("#preset-menu", value="sedan_skyhook")
    preset = vm.presets["sedan_skyhook"]
    rates = dataclasses.asdict(preset.suspension.to_modal_rates())
    assert rates["heave_absolute_damping"] > 0  # what sets this preset apart from the sedan
    for name in ("heave_absolute_damping", "pitch_absolute_damping", "roll_absolute_damping", "heave_stiffness"):
        wait_until(
            lambda name=name: math.isclose(rate_value(dash_duo, name), rates[name], rel_tol=1e-6),
            f"slider {name} does not show the preset's {rates[name]}",
        )
    wait_for_curves(dash_duo, rates, "the curves are not the preset's", vehicle=preset.vehicle)
    assert_no_console_errors(dash_duo)


def test_pin_baseline_adds_baseline_traces(dash_duo):
    open_page(dash_duo)
    dash_duo.find_element("#pin-baseline-button").click()
    wait_until(
        lambda: all(
            any(t["name"].endswith("(baseline)") for t in plot(dash_duo, g)["traces"])
            for g in ("body", "driver", "suspension", "transfer", "tires")
        ),
        "pinning added no baseline trace",
    )
    body = plot(dash_duo, "body")["traces"]
    baseline = [t for t in body if t["name"].endswith("(baseline)")]
    assert len(baseline) == len(body) // 2 and all(t["dash"] == "dash" for t in baseline)
    # The baseline stays while a slider moves the current design away from it.
    rates = press_right(dash_duo, "heave_stiffness", times=3)
    wait_for_curves(dash_duo, rates, "the current curves did not follow the slider")
    assert plotted_curves_match(dash_duo, SEDAN_RATES, baseline=True), "the baseline moved with the slider"
    assert dash_duo.find_element("#baseline-summary").text.strip(), "no summary of what changed"
    assert_no_console_errors(dash_duo)


def downloaded(duo, filename: str, timeout: float = TIMEOUT) -> Path:
    """Wait for a download to finish; the file (moved out of the download folder, so that the
    next download of the same name gets the same name)."""
    folder = Path(duo.download_path)
    path = folder / filename
    wait_until(lambda: path.exists() and not list(folder.glob("*.crdownload")), f"no download {filename}", timeout)
    time.sleep(0.05)
    moved = folder.parent / f"{time.monotonic_ns()}-{filename}"
    path.rename(moved)
    return moved


def test_csv_and_json_downloads_hold_the_design_shown(dash_duo):
    open_page(dash_duo)
    rates = press_right(dash_duo, "pitch_stiffness", times=2)
    wait_for_curves(dash_duo, rates, "the curves did not follow the slider")

    dash_duo.find_element("#download-csv-button").click()
    frame = pd.read_csv(downloaded(dash_duo, "ride-lab_curves_heave-input.csv"), comment="#")
    assert {column.split(":")[0] for column in frame.columns[1:]} == {"current"}
    for _group, _index, _name, output, input in CHECKED_CURVES:
        (column,) = [c for c in frame.columns if c.startswith(f"current:{output}/{input}:magnitude")]
        expected = library_magnitude(SEDAN.vehicle, rates, output, input, frame["freq_hz"].to_numpy())
        np.testing.assert_allclose(frame[column].to_numpy(), expected, rtol=1e-6)
    # The page drew the move itself (assets/live_curves.js) on a grid from its own eigenvalues,
    # which agree with LAPACK's to round-off: the same points and values to many digits.
    shown = plot(dash_duo, "body")["traces"][0]
    np.testing.assert_allclose(frame["freq_hz"].to_numpy(), shown["x"], rtol=1e-9)
    np.testing.assert_allclose(frame["current:body_heave/heave:magnitude [m/m]"].to_numpy(), shown["y"], rtol=1e-8)

    dash_duo.find_element("#download-json-button").click()
    design = json.loads(downloaded(dash_duo, "ride-lab_design.json").read_text())
    assert design["vehicle"] == pytest.approx(dataclasses.asdict(SEDAN.vehicle), rel=1e-12)
    assert design["modal_rates"] == pytest.approx(rates, rel=1e-6)
    assert design["modal_rates"]["pitch_stiffness"] == rate_value(dash_duo, "pitch_stiffness")
    assert_no_console_errors(dash_duo)


def test_malformed_upload_reports_and_keeps_the_design(dash_duo, tmp_path):
    open_page(dash_duo)
    rates = press_right(dash_duo, "roll_stiffness", times=2)
    wait_for_curves(dash_duo, rates, "the curves did not follow the slider")
    bad_files = {
        "truncated.json": '{"format": "ride-lab-design", "version": 1, "vehicle": {',
        "negative-mass.json": json.dumps(
            {
                "format": "ride-lab-design",
                "version": 1,
                "vehicle": {**dataclasses.asdict(SEDAN.vehicle), "sprung_mass": -1400.0},
                "modal_rates": SEDAN_RATES,
            }
        ),
    }
    for filename, text in bad_files.items():
        path = tmp_path / filename
        path.write_text(text)
        by_id(dash_duo, "design-upload", "input[type=file]").send_keys(str(path))
        wait_until(
            lambda filename=filename: f"Could not load {filename}" in dash_duo.find_element("#load-message").text,
            f"no error message for {filename}",
        )
        assert "error" in dash_duo.find_element("#load-message").get_attribute("class")
        assert "The design is unchanged" in dash_duo.find_element("#load-message").text
        time.sleep(0.3)  # anything the upload might (wrongly) have set off has landed by now
        assert rate_value(dash_duo, "roll_stiffness") == rates["roll_stiffness"]
        assert rate_value(dash_duo, "heave_stiffness") == pytest.approx(SEDAN_RATES["heave_stiffness"])
        assert plotted_curves_match(dash_duo, rates), f"the plots changed after uploading {filename}"
    assert_no_console_errors(dash_duo)


def test_shared_link_restores_design_and_view(dash_duo):
    open_page(dash_duo)
    history = dash_duo.driver.execute_script("return window.history.length;")
    rates = press_right(dash_duo, "heave_stiffness", times=2)
    click_radio(dash_duo, "input-mode", "pitch")
    wait_until(
        lambda: (
            f"heave_stiffness={rates['heave_stiffness']!r}" in share_link(dash_duo)
            and "input=pitch" in share_link(dash_duo)
        ),
        "the share link does not carry the design",
    )
    link = share_link(dash_duo)
    # The address bar carries the same link, without a history entry per slider step.
    wait_until(lambda: dash_duo.driver.current_url.endswith(link.split("?", 1)[1]), "the address bar lags the link")
    assert dash_duo.driver.execute_script("return window.history.length;") == history

    open_page(dash_duo, link)
    pitch_checks = (
        ("body", 1, "pitch", "body_pitch", "pitch"),
        ("driver", 0, "driver seat", "driver_accel", "pitch"),
        ("transfer", 1, "fore/aft due to pitch", "fore_aft_transfer", "pitch"),
    )
    wait_for_curves(dash_duo, rates, "the link's design is not plotted", checks=pitch_checks)
    assert rate_value(dash_duo, "heave_stiffness") == rates["heave_stiffness"]
    assert checked_radio(dash_duo, "input-mode") == "pitch"
    assert plot(dash_duo, "body")["title"] == "Body motion due to road pitch"
    assert "restored from the link" in dash_duo.find_element("#load-message").text

    # A hand-edited link that is wrong: a clear message, and the default design.
    open_page(dash_duo, dash_duo.server_url.rstrip("/") + "/?heave_stiffness=stiff")
    wait_until(lambda: "could not be read" in dash_duo.find_element("#load-message").text, "no message for a bad link")
    assert rate_value(dash_duo, "heave_stiffness") == pytest.approx(SEDAN_RATES["heave_stiffness"])
    assert plotted_curves_match(dash_duo, SEDAN_RATES)
    assert_no_console_errors(dash_duo)


def scorecard_value(duo, label: str) -> str | None:
    """The 'current' cell of one scorecard row, as shown."""
    return duo.driver.execute_script(
        """
        const rows = document.querySelectorAll('#road-scorecard tr');
        for (const row of rows) {
            const cells = row.querySelectorAll('td');
            if (cells.length > 1 && cells[0].textContent === arguments[0]) return cells[1].textContent;
        }
        return null;
        """,
        label,
    )


def library_scorecard(speed_kmh: float, coherence: str = "isotropic", design=DEFAULT_DESIGN) -> dict[str, str]:
    """A design's scorecard (by default the page's first) on a class C road, formatted as
    shown (3 digits)."""
    road = vm.Road.iso8608("C", speed=speed_kmh / 3.6, coherence=coherence)
    metrics = vm.ride_metrics(design.vehicle, design.suspension, road)
    shown = {
        "Driver acceleration, W_k weighted (a_w)": f"{metrics.weighted_accel_rms:.3g}",
        "Dynamic load coefficient LF": f"{metrics.dynamic_load_coefficient[0]:.3g}",
    }
    if coherence != "full":  # with identical tracks the LLTD is round-off, compared separately
        shown["Lateral load transfer difference"] = f"{metrics.lltd_rms:.3g}"
    return shown


def scorecard_matches(duo, expected: dict[str, str]) -> bool:
    return all(scorecard_value(duo, label) == value for label, value in expected.items())


def test_road_class_speed_and_coherence_change_the_scorecard(dash_duo):
    open_page(dash_duo)
    dash_duo.driver.find_element(
        By.XPATH, "//*[contains(@class, 'tab') and normalize-space()='Road & comfort']"
    ).click()
    wait_until(lambda: scorecard_matches(dash_duo, library_scorecard(90.0)), "the scorecard is not the library's")
    assert "uncomfortable" in dash_duo.find_element("#road-scorecard td.comfort").text
    # Faster on the same road: more of the road's roughness reaches the car each second.
    speed = by_id(dash_duo, {"type": "road", "name": "speed_kmh"}, "[role=slider]")
    speed.send_keys(Keys.ARROW_RIGHT)
    wait_until(lambda: scorecard_matches(dash_duo, library_scorecard(91.0)), "the speed did not change the scorecard")
    # Identical left and right tracks: no road roll or warp, so no lateral load transfer difference.
    click_radio(dash_duo, "road-coherence", "full")
    wait_until(
        lambda: scorecard_matches(dash_duo, library_scorecard(91.0, "full")), "coherence did not change the scorecard"
    )
    assert float(scorecard_value(dash_duo, "Lateral load transfer difference")) < 1e-3  # N, round-off of zero
    # A preset chosen while the road view is open reaches it (through the drawn-design gate).
    dash_duo.select_dcc_dropdown("#preset-menu", value="sedan_skyhook")
    skyhook = Design.from_preset(vm.presets["sedan_skyhook"])
    wait_until(
        lambda: scorecard_matches(dash_duo, library_scorecard(91.0, "full", skyhook)),
        "a preset chosen on the road tab did not reach the scorecard",
    )
    assert_no_console_errors(dash_duo)
