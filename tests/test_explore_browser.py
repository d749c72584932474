"""The road tab's exploration in a real headless Chromium: the Optimise panel (a background
run with progress, cancel, and its optimum loaded with the start pinned), its bad requests, and
the active / semi-active / passive comparison, each checked against the library run here."""

from __future__ import annotations

import dataclasses
import time

import pytest
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from test_app_browser import (
    SEDAN_RATES,
    assert_no_console_errors,
    by_id,
    library_scorecard,
    open_page,
    rate_value,
    scorecard_matches,
    scorecard_value,
    wait_until,
)

import vehicle_model as vm
from components.page import ids
from components.page.design import DEFAULT_DESIGN, Design
from components.page.formatting import format_number
from components.road.control_comparison import control_comparison
from components.road.optimise_panel import DEFAULT_FREE_RATES, DEFAULT_ITERATIONS, DEFAULT_LIMITS, DEFAULT_OBJECTIVE
from components.road.pareto_panel import DEFAULT_AXES as PARETO_AXES
from components.road.pareto_panel import PARETO_ITERATIONS
from vehicle_model.optimize import limit_in_words

pytestmark = pytest.mark.browser

ROAD = vm.Road.iso8608("C", speed=90.0 / 3.6)  # the road tab's default road
RUN_TIMEOUT = 60.0


def show_tab(duo, label: str) -> None:
    duo.driver.find_element(By.XPATH, f"//*[contains(@class, 'tab') and normalize-space()='{label}']").click()


def open_road_tab(duo) -> None:
    open_page(duo)
    show_tab(duo, "Road & comfort")
    wait_until(lambda: scorecard_value(duo, "Driver acceleration, W_k weighted (a_w)"), "no scorecard")


def retype(box, text: str, confirm: str) -> None:
    """Replace a box's text, confirmed by Enter or Tab (a chord's modifier holds for the rest of
    one `send_keys`, so the select-all goes alone)."""
    box.send_keys(Keys.CONTROL, "a")
    box.send_keys(text, confirm)


def text_of(duo, component_id) -> str:
    return by_id(duo, component_id).text


def run_and_watch(duo, until_done, timeout: float = RUN_TIMEOUT) -> list[str]:
    """Click Run and collect every progress text shown until `until_done()` holds."""
    by_id(duo, ids.OPTIMISE_RUN).click()
    seen, end = [], time.monotonic() + timeout
    while time.monotonic() < end:
        shown = text_of(duo, ids.OPTIMISE_PROGRESS_TEXT)
        if shown and (not seen or seen[-1] != shown):
            seen.append(shown)
        if until_done():
            return seen
        time.sleep(0.03)
    raise AssertionError(f"the run did not finish in {timeout} s; progress shown: {seen}")


def wait_for_comparison(duo, rates: vm.ModalRates) -> None:
    """Wait until the active / semi-active / passive table shows the drives of `rates` (so that
    its second or so of simulation is not cut short when the test's server stops)."""
    semi = control_comparison(Design(DEFAULT_DESIGN.vehicle, rates), ROAD).semi_active
    shown = format_number(semi.weighted_accel_rms, 3, resolution=1e-4)
    wait_until(
        lambda: shown in text_of(duo, ids.ROAD_CONTROL_COMPARISON), "the comparison is not the design's", timeout=30
    )


def test_an_optimisation_shows_progress_and_loads_its_optimum_with_the_start_as_baseline(dash_duo):
    open_road_tab(dash_duo)
    expected = vm.optimize(
        DEFAULT_DESIGN.vehicle, DEFAULT_DESIGN.rates, DEFAULT_FREE_RATES, ROAD, DEFAULT_OBJECTIVE, DEFAULT_LIMITS,
        max_iterations=DEFAULT_ITERATIONS,
    )  # fmt: skip
    seen = run_and_watch(dash_duo, lambda: "Loaded as the current design" in text_of(dash_duo, ids.OPTIMISE_REPORT))
    assert any("iteration" in s for s in seen), f"no progress shown: {seen}"
    report = text_of(dash_duo, ids.OPTIMISE_REPORT)
    objective = expected.optimum_metrics[DEFAULT_OBJECTIVE]
    assert f"→ {format_number(objective, 4)} m/s^2" in report
    for name in expected.active_constraints:
        assert limit_in_words(name, expected.constraints[name]) in report
    # The scorecard shows the optimum beside the start, pinned as the baseline.
    label = "Driver acceleration, W_k weighted (a_w)"
    optimum_aw = format_number(
        vm.ride_metrics(DEFAULT_DESIGN.vehicle, expected.optimum.to_suspension(), ROAD).weighted_accel_rms
    )
    start_aw = format_number(
        vm.ride_metrics(DEFAULT_DESIGN.vehicle, DEFAULT_DESIGN.suspension, ROAD).weighted_accel_rms
    )
    wait_until(lambda: scorecard_value(dash_duo, label) == optimum_aw, "the scorecard does not show the optimum")
    baseline = dash_duo.driver.execute_script(
        "for (const row of document.querySelectorAll('#road-scorecard tr')) {"
        "  const c = row.querySelectorAll('td');"
        "  if (c.length > 2 && c[0].textContent === arguments[0]) return c[2].textContent; }",
        label,
    )
    assert baseline == start_aw
    wait_for_comparison(dash_duo, expected.optimum)
    # The optimum is in the rate sliders, the rates not free as they were.
    show_tab(dash_duo, "Full car")  # the rate sliders are on the full-car tab
    for name, value in dataclasses.asdict(expected.optimum).items():
        assert rate_value(dash_duo, name) == pytest.approx(value, rel=1e-6, abs=1e-6), name
        if name not in DEFAULT_FREE_RATES:
            assert value == getattr(DEFAULT_DESIGN.rates, name)
    assert_no_console_errors(dash_duo)


def test_a_cancelled_run_changes_nothing_and_the_panel_can_run_again(dash_duo):
    open_road_tab(dash_duo)
    every_rate = by_id(dash_duo, ids.OPTIMISE_FREE_RATES).find_elements(By.CSS_SELECTOR, "input:not(:checked)")
    for box in every_rate:
        box.click()  # all 15 rates free: a long run
    iterations = by_id(dash_duo, ids.OPTIMISE_ITERATIONS)
    retype(iterations, str(vm.MAX_ITERATIONS), Keys.TAB)
    by_id(dash_duo, ids.OPTIMISE_RUN).click()
    wait_until(lambda: "iteration" in text_of(dash_duo, ids.OPTIMISE_PROGRESS_TEXT), "no progress", timeout=30)
    assert by_id(dash_duo, ids.OPTIMISE_RUN).get_attribute("disabled")
    by_id(dash_duo, ids.OPTIMISE_CANCEL).click()
    wait_until(lambda: not by_id(dash_duo, ids.OPTIMISE_RUN).get_attribute("disabled"), "Run not enabled again")
    time.sleep(1.0)  # a run not cancelled would have loaded a design by now or soon
    assert text_of(dash_duo, ids.OPTIMISE_REPORT) == ""
    show_tab(dash_duo, "Full car")
    assert rate_value(dash_duo, "heave_stiffness") == SEDAN_RATES["heave_stiffness"]
    assert_no_console_errors(dash_duo)


def test_bad_requests_are_named_in_the_page(dash_duo):
    open_road_tab(dash_duo)
    limit = by_id(dash_duo, ids.control(ids.OPTIMISE_LIMIT, "worst_dynamic_load_coefficient"))
    retype(limit, "lots", Keys.ENTER)
    seen = run_and_watch(dash_duo, lambda: "Not run" in text_of(dash_duo, ids.OPTIMISE_REPORT))
    assert "worst_dynamic_load_coefficient" in text_of(dash_duo, ids.OPTIMISE_REPORT)
    assert "must be a number" in text_of(dash_duo, ids.OPTIMISE_REPORT), seen
    retype(limit, "-1", Keys.TAB)
    run_and_watch(dash_duo, lambda: "allowed" in text_of(dash_duo, ids.OPTIMISE_REPORT))
    report = text_of(dash_duo, ids.OPTIMISE_REPORT)
    assert "limit on worst_dynamic_load_coefficient" in report and "-1" in report
    show_tab(dash_duo, "Full car")
    assert rate_value(dash_duo, "heave_damping") == SEDAN_RATES["heave_damping"]  # nothing loaded
    assert_no_console_errors(dash_duo)


def test_the_semi_active_column_shows_the_library_drives(dash_duo):
    open_road_tab(dash_duo)
    comparison = control_comparison(DEFAULT_DESIGN, ROAD)
    wait_until(lambda: "semi-active" in text_of(dash_duo, ids.ROAD_CONTROL_COMPARISON), "no comparison", timeout=30)
    cells = dash_duo.driver.execute_script(
        "return [...document.querySelectorAll('#road-control-comparison tr')].map("
        "  r => [...r.querySelectorAll('td,th')].map(c => c.textContent));"
    )
    assert cells[0][1:4] == ["active", "semi-active", "passive"]
    row = next(r for r in cells if r[0] == "W_k weighted driver acceleration a_w")
    drives = (comparison.active, comparison.semi_active, comparison.passive)
    assert row[1:4] == [format_number(m.weighted_accel_rms, 3, resolution=1e-4) for m in drives]
    assert "clipped skyhook" in text_of(dash_duo, ids.ROAD_CONTROL_COMPARISON)
    assert_no_console_errors(dash_duo)


def test_a_clicked_pareto_point_loads_its_design(dash_duo):
    open_road_tab(dash_duo)
    points = by_id(dash_duo, ids.PARETO_POINTS)
    retype(points, "3", Keys.TAB)
    limits = {k: v for k, v in DEFAULT_LIMITS.items() if k not in PARETO_AXES}
    expected = vm.pareto_front(
        DEFAULT_DESIGN.vehicle, DEFAULT_DESIGN.rates, DEFAULT_FREE_RATES, ROAD, PARETO_AXES, limits, n_points=3,
        max_iterations=PARETO_ITERATIONS,
    )  # fmt: skip
    by_id(dash_duo, ids.PARETO_RUN).click()
    wait_until(lambda: "non-dominated" in text_of(dash_duo, ids.PARETO_REPORT), "no front", timeout=RUN_TIMEOUT)
    assert f"{len(expected.x)} non-dominated designs" in text_of(dash_duo, ids.PARETO_REPORT)
    front = "#pareto-figure .scatterlayer .trace:nth-of-type(3) .point"  # after the two LQR lines
    wait_until(lambda: len(dash_duo.driver.find_elements(By.CSS_SELECTOR, front)) == len(expected.x), "front not drawn")
    drawn = dash_duo.driver.execute_script(
        "const gd = document.querySelector('#pareto-figure .js-plotly-plot');"
        "return gd._fullData.map(t => [t.name, Array.from(t.x || [])]);"
    )
    assert [name for name, _ in drawn][:2] == [
        f"LQR optimum, {a} quarter car (best linear active)" for a in ("front", "rear")
    ]
    assert drawn[2][1] == pytest.approx(expected.x.tolist())
    chosen = dataclasses.asdict(expected.designs[0])
    label = "Driver acceleration, W_k weighted (a_w)"
    shown = format_number(
        vm.ride_metrics(DEFAULT_DESIGN.vehicle, expected.designs[0].to_suspension(), ROAD).weighted_accel_rms
    )
    # Wait for the road view to settle (a redraw of the figure under the pointer swallows a
    # click), then click the front's first point.
    start = scorecard_value(dash_duo, label)
    wait_until(lambda: text_of(dash_duo, ids.ROAD_CONTROL_COMPARISON), "the road view did not settle", timeout=30)
    time.sleep(1.0)
    ActionChains(dash_duo.driver).move_to_element(
        dash_duo.driver.find_elements(By.CSS_SELECTOR, front)[0]
    ).click().perform()
    wait_until(
        lambda: scorecard_value(dash_duo, label) == shown, f"the clicked design is not the current one ({start})"
    )
    wait_for_comparison(dash_duo, expected.designs[0])
    show_tab(dash_duo, "Full car")
    for name, value in chosen.items():
        assert rate_value(dash_duo, name) == pytest.approx(value, rel=1e-6, abs=1e-6), name
    assert_no_console_errors(dash_duo)


def assert_meets(vehicle: vm.Vehicle, rates: vm.ModalRates, limits: dict[str, float]) -> None:
    """Every limit met by the design, as `ride_metrics` and its eigenvalues give its metrics."""
    suspension = rates.to_suspension()
    eigenvalues = vm.full_car_system(vehicle, suspension).eigen()[0]
    values = vm.metric_values(vm.design_numbers(vm.ride_metrics(vehicle, suspension, ROAD), eigenvalues))
    for name, limit in limits.items():
        assert vm.DESIGN_METRICS[name].satisfied(values[name], limit), (name, float(values[name]), limit)


def run_on_preset(duo, preset: str, limits: dict[str, str]) -> str:
    """Choose a preset, type each limit (the first confirmed by Enter, the rest by Tab) and
    press Run, as a user does; the report once the run is over."""
    open_road_tab(duo)
    duo.select_dcc_dropdown("#preset-menu", value=preset)
    expected = library_scorecard(90.0, design=Design.from_preset(vm.presets[preset]))
    del expected["Lateral load transfer difference"]  # written as the page writes numbers, not as "%.3g"
    wait_until(lambda: scorecard_matches(duo, expected), "the preset did not reach the road tab")
    for k, (name, text) in enumerate(limits.items()):
        retype(by_id(duo, ids.control(ids.OPTIMISE_LIMIT, name)), text, Keys.ENTER if k == 0 else Keys.TAB)
    finished = ("Loaded as the current design", "Infeasible", "Not run")
    run_and_watch(duo, lambda: any(s in text_of(duo, ids.OPTIMISE_REPORT) for s in finished))
    return text_of(duo, ids.OPTIMISE_REPORT)


def test_a_feasible_request_on_the_sedan_finds_a_design_that_meets_its_limits(dash_duo):
    """Issue 20, item 1: the sedan with worst DLC <= 0.25 and travel <= 15 mm was called
    infeasible, though a sedan with firmer dampers and some heave skyhook meets both (checked here)."""
    limits = {"worst_dynamic_load_coefficient": 0.25, "worst_suspension_travel_rms": 0.015}
    sedan = Design.from_preset(vm.presets["sedan"])
    firmer = {"heave_damping": 20e3, "pitch_damping": 14e3, "roll_damping": 12e3, "heave_absolute_damping": 15e3}
    known = dataclasses.replace(sedan.rates, **firmer)
    assert_meets(sedan.vehicle, known, limits)
    report = run_on_preset(dash_duo, "sedan", {n: format_number(v, 6) for n, v in limits.items()})
    assert "Loaded as the current design" in report, report
    assert "The start broke Worst dynamic load coefficient ≤ 0.25" in report, report
    show_tab(dash_duo, "Full car")
    optimum = dataclasses.replace(sedan.rates, **{n: rate_value(dash_duo, n) for n in DEFAULT_FREE_RATES})
    assert_meets(sedan.vehicle, optimum, {n: v * (1 + 1e-6) for n, v in limits.items()})  # slider round-off
    assert_no_console_errors(dash_duo)


def test_an_optimisation_of_a_preset_is_the_library_run_and_says_the_start_broke_a_limit(dash_duo):
    """Issue 20, item 3: sedan_skyhook with the default limits; its start breaks DLC <= 0.3."""
    skyhook = Design.from_preset(vm.presets["sedan_skyhook"])
    expected = vm.optimize(skyhook.vehicle, skyhook.rates, DEFAULT_FREE_RATES, ROAD, DEFAULT_OBJECTIVE, DEFAULT_LIMITS,
                           max_iterations=DEFAULT_ITERATIONS)  # fmt: skip
    start_dlc = max(vm.ride_metrics(skyhook.vehicle, skyhook.suspension, ROAD).dynamic_load_coefficient)
    assert start_dlc > DEFAULT_LIMITS["worst_dynamic_load_coefficient"] and expected.converged
    report = run_on_preset(dash_duo, "sedan_skyhook", {})
    assert f"{expected.iterations} iterations" in report and "converged" in report, report
    assert f"→ {format_number(expected.optimum_metrics[DEFAULT_OBJECTIVE], 4)} m/s^2" in report, report
    assert f"The start broke Worst dynamic load coefficient ≤ 0.3 ({format_number(start_dlc, 4)})" in report, report
    # The optimum, loaded, is drawn on the road tab: its numbers are the library's. (Waiting for
    # it also keeps the test from ending while the server still answers that redraw.)
    drawn = library_scorecard(90.0, design=Design(skyhook.vehicle, expected.optimum))
    del drawn["Lateral load transfer difference"]  # written as the page writes numbers, not as "%.3g"
    wait_until(lambda: scorecard_matches(dash_duo, drawn), "the road tab did not draw the optimum")
    assert_no_console_errors(dash_duo)
