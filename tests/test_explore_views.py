"""The road tab's exploration views off the page: the sweep's box and validity filter, the
stores and clicks that load a design, the selection's ranges, the LQR frontier on the plots and
the axis framing, and the Optimise panel's reading of its boxes and its report. Each is checked
against a rule stated here (a coupled block is definite when c^2 < a b; a range is a min and a
max) or against the library's own objects, not against the page's output."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pandas as pd
import pytest

import vehicle_model as vm
from components.page import ids
from components.page.design import DEFAULT_DESIGN, Design
from components.page.formatting import format_number
from components.page.inputs import pending_design
from components.road.explore_callbacks import load_pareto_point, load_sweep_point, summarise_selection
from components.road.layout import road_metrics, road_sweep, tradeoff_figure
from components.road.lqr_reference import LQR_WEIGHTS, focus_ranges, lqr_frontiers
from components.road.optimise_callbacks import run_optimisation
from components.road.optimise_panel import (
    DEFAULT_FREE_RATES,
    DEFAULT_ITERATIONS,
    DEFAULT_LIMITS,
    DEFAULT_OBJECTIVE,
    check_iterations,
    optimisation_report,
    parse_limits,
)
from components.road.pareto_panel import front_to_store, pareto_figure, road_from_store, road_to_store
from components.road.sweep_panel import (
    MAX_DESIGNS,
    check_designs,
    stored_design,
    sweep_box,
    sweep_to_store,
    valid_designs,
)
from vehicle_model.optimize import limit_in_words

ROAD = vm.Road.iso8608("C", speed=25.0)
RATES = DEFAULT_DESIGN.rates
LIMIT_IDS = [ids.control(ids.OPTIMISE_LIMIT, name) for name in vm.DESIGN_METRICS]


def test_the_sweep_box_is_half_to_twice_a_rate_and_a_zero_rate_up_to_its_slider():
    box = sweep_box(RATES, ("heave_damping", "heave_absolute_damping", "heave_pitch_damping"))
    assert box["heave_damping"] == (0.5 * RATES.heave_damping, 2 * RATES.heave_damping)
    spec = {s.name: s for s in vm.parameter_specs(vm.ModalRates)}["heave_absolute_damping"]
    assert box["heave_absolute_damping"] == (0.0, spec.slider_max)
    half = 0.5 * math.sqrt(RATES.heave_damping * RATES.pitch_damping)
    assert box["heave_pitch_damping"] == pytest.approx(
        (RATES.heave_pitch_damping - half, RATES.heave_pitch_damping + half)
    )


def test_valid_designs_keeps_exactly_the_rows_whose_coupled_block_is_definite():
    a, b = RATES.heave_damping, RATES.pitch_damping
    limit = math.sqrt(a * b)
    couplings = np.array([0.0, 0.5, 0.99, 1.01, 2.0, -0.99, -1.01]) * limit
    frame = pd.DataFrame({"heave_pitch_damping": couplings})
    kept = valid_designs(frame, RATES)["heave_pitch_damping"].to_numpy()
    assert np.array_equal(kept, couplings[couplings**2 < a * b])  # the 2x2 block [[a, c], [c, b]] is definite


def test_a_clicked_sweep_point_loads_that_row_with_the_other_rates_of_the_base():
    designs = vm.latin_hypercube_designs(sweep_box(RATES, ("heave_damping", "roll_absolute_damping")), 12)
    sweep = vm.design_sweep(DEFAULT_DESIGN.vehicle, designs, ROAD, base=RATES)
    stored = sweep_to_store(sweep, DEFAULT_DESIGN, road_to_store(ROAD), 12)
    pending = load_sweep_point({"points": [{"customdata": 7, "curveNumber": 0}]}, stored)
    assert pending["source"] == "explore"
    loaded = dataclasses.asdict(
        Design.from_values(pending["design"]["vehicle"], pending["design"]["modal_rates"]).rates
    )
    assert loaded == dataclasses.asdict(sweep.design(7))
    assert loaded["heave_damping"] == designs["heave_damping"][7] and loaded["warp_stiffness"] == RATES.warp_stiffness
    assert stored_design(stored, 7).vehicle == DEFAULT_DESIGN.vehicle
    # The selection's ranges: the smallest and largest value of each rate over the rows picked.
    text = summarise_selection({"points": [{"customdata": i} for i in (1, 4, 9)]}, stored)
    picked = designs.iloc[[1, 4, 9]]
    assert text.startswith("3 designs selected")
    low, high = picked["heave_damping"].min(), picked["heave_damping"].max()
    assert f"Heave damping {format_number(low, 4)} to {format_number(high, 4)} N s/m" in text


def test_a_clicked_pareto_point_loads_its_design_and_a_marker_loads_nothing():
    designs = tuple(dataclasses.replace(RATES, heave_damping=value) for value in (3000.0, 5000.0, 8000.0))
    front = vm.ParetoFront("worst_dynamic_load_coefficient", "weighted_accel_rms", np.array([0.3, 0.27, 0.25]),
                           np.array([0.8, 0.85, 0.9]), designs, (), {})  # fmt: skip
    stored = front_to_store(front, DEFAULT_DESIGN, ROAD, ("heave_damping",))
    pending = load_pareto_point({"points": [{"customdata": 1}]}, stored)
    assert pending["design"]["modal_rates"]["heave_damping"] == 5000.0
    from dash.exceptions import PreventUpdate

    with pytest.raises(PreventUpdate):
        load_pareto_point({"points": [{"curveNumber": 3, "x": 0.2}]}, stored)  # the current design's star
    assert road_from_store(stored["road"]) == ROAD


def test_the_lqr_frontiers_are_the_library_s_and_drawn_as_such_on_the_plots():
    front, rear = lqr_frontiers(DEFAULT_DESIGN.vehicle, ROAD)
    expected = vm.lqr_frontier(DEFAULT_DESIGN.vehicle, ROAD, "rear", road_holding_weights=LQR_WEIGHTS)
    assert np.array_equal(rear.weighted_accel_rms, expected.weighted_accel_rms)
    current = road_metrics(DEFAULT_DESIGN, ROAD)
    figure = tradeoff_figure(road_sweep(DEFAULT_DESIGN, ROAD, "heave_damping"), current, None, (front, rear))
    lines = {t.name: t for t in figure.data if t.name.startswith("LQR")}
    rear_line = lines["LQR optimum, rear quarter car (best linear active)"]
    assert np.array_equal(rear_line.x, expected.dynamic_load_coefficient)
    assert np.array_equal(rear_line.y, expected.weighted_accel_rms)
    # The Pareto plot draws them only where its axes are the frontier's.
    stored = {"x_metric": "worst_dynamic_load_coefficient", "y_metric": "weighted_accel_rms", "x": [0.26], "y": [0.9]}
    assert sum(t.name.startswith("LQR") for t in pareto_figure(stored, [], (front, rear)).data) == 2
    stored = {**stored, "x_metric": "body_pitch_rms"}
    assert not any(t.name.startswith("LQR") for t in pareto_figure(stored, [], (front, rear)).data)


def test_the_pareto_axes_are_titled_in_words_not_code_names():
    stored = {"x_metric": "worst_dynamic_load_coefficient", "y_metric": "weighted_accel_rms", "x": [0.26], "y": [0.9]}
    layout = pareto_figure(stored, [], ()).layout
    assert layout.xaxis.title.text == "worst DLC [-]" and layout.yaxis.title.text == "a_w (W_k) [m/s^2]"
    titles = " ".join(t for t in (layout.title.text, layout.xaxis.title.text, layout.yaxis.title.text))
    assert "_" not in titles.replace("a_w", "").replace("W_k", "")


def test_focus_ranges_frame_every_design_and_the_frontier_over_their_span():
    front, _ = lqr_frontiers(DEFAULT_DESIGN.vehicle, ROAD)
    x, y = np.array([0.25, 0.27]), np.array([0.85, 0.9])
    (x0, x1), (y0, y1) = focus_ranges(x, y, (front,), "dynamic_load_coefficient")
    assert x0 < 0.25 and x1 > 0.27 and x1 - x0 < 0.1  # the designs, not the frontier's whole 0.1-0.8 span
    order = np.argsort(front.dynamic_load_coefficient)
    at_ends = np.interp([x0, x1], front.dynamic_load_coefficient[order], front.weighted_accel_rms[order])
    assert y0 <= min(0.85, *at_ends) and y1 >= max(0.9, *at_ends)


def test_the_optimise_boxes_are_read_and_bad_text_is_named():
    values = ["" for _ in LIMIT_IDS]
    values[list(vm.DESIGN_METRICS).index("worst_dynamic_load_coefficient")] = " 0.25 "
    assert parse_limits(LIMIT_IDS, values) == {"worst_dynamic_load_coefficient": 0.25}
    values[0] = "soft"
    with pytest.raises(ValueError, match=r"limit on weighted_accel_rms .* must be a number, got 'soft'"):
        parse_limits(LIMIT_IDS, values)
    with pytest.raises(ValueError, match=rf"allowed 1 to {vm.MAX_ITERATIONS}"):
        check_iterations(vm.MAX_ITERATIONS + 1)
    with pytest.raises(ValueError, match="whole number"):
        check_iterations(2.5)
    with pytest.raises(ValueError, match=rf"allowed 1 to {MAX_DESIGNS}"):
        check_designs(MAX_DESIGNS + 1)


def test_the_report_says_what_changed_and_which_limits_bind():
    limits = {"worst_dynamic_load_coefficient": 0.26}
    result = vm.optimize(DEFAULT_DESIGN.vehicle, RATES, ["heave_absolute_damping"], ROAD, "weighted_accel_rms", limits,
                         max_iterations=20)  # fmt: skip
    text = str(optimisation_report(result).to_plotly_json())
    assert "Absolute heave damping 0 →" in text
    for name in result.active_constraints:
        assert limit_in_words(name, limits[name]) in text
    assert ("Binding limits: none." in text) == (not result.active_constraints)


def test_the_report_says_which_limits_the_start_broke_in_digits_that_show_it():
    limits = {"worst_dynamic_load_coefficient": 0.27}
    result = vm.optimize(DEFAULT_DESIGN.vehicle, RATES, ["heave_absolute_damping"], ROAD, "weighted_accel_rms", limits,
                         max_iterations=20)  # fmt: skip
    assert "The start broke" not in str(optimisation_report(result).to_plotly_json())  # the sedan meets 0.27 (0.262)
    # The same result, as if its start had been a hair past the limit and the optimum worse than it.
    barely = {**result.start_metrics, "worst_dynamic_load_coefficient": 0.2700012, "weighted_accel_rms": 0.1}
    text = str(optimisation_report(dataclasses.replace(result, start_metrics=barely)).to_plotly_json())
    assert "The start broke Worst dynamic load coefficient ≤ 0.27 (0.270001)." in text
    assert "meeting it is why a_w (W_k) is worse than the start's" in text


@pytest.mark.parametrize("preset", ["sedan", "sedan_skyhook"])
def test_the_page_run_is_the_library_run_with_the_same_inputs(preset):
    """Issue 20, item 3: the Optimise panel's callback, with its default boxes on the road tab's
    default road, against `vm.optimize` called with its own defaults on the design as the page
    holds it: the same optimum in the same number of iterations."""
    design = Design.from_preset(vm.presets[preset])
    road = vm.Road.iso8608("C", speed=90.0 / 3.6)
    expected = vm.optimize(design.vehicle, design.rates, DEFAULT_FREE_RATES, road, DEFAULT_OBJECTIVE, DEFAULT_LIMITS)
    boxes = [format_number(DEFAULT_LIMITS[n], 6) if n in DEFAULT_LIMITS else "" for n in vm.DESIGN_METRICS]
    shown = []
    pending, baseline, report = run_optimisation(
        shown.append, 1, DEFAULT_OBJECTIVE, LIMIT_IDS, boxes, list(DEFAULT_FREE_RATES), DEFAULT_ITERATIONS,
        design.to_dict(), "C", 90.0, "isotropic",
    )  # fmt: skip
    assert pending == pending_design(Design(design.vehicle, expected.optimum), "optimum")
    assert baseline == design.to_dict()
    assert shown[-1][2] == f"done: {expected.iterations} iterations"
    assert str(report.to_plotly_json()) == str(optimisation_report(expected).to_plotly_json())


def test_the_panel_runs_the_limits_its_boxes_show():
    """The buildable limits are boxes of the panel, filled with the library's defaults; a box
    cleared is no limit, not a default kept out of sight."""
    assert {n: DEFAULT_LIMITS[n] for n in vm.BUILDABLE_LIMITS} == vm.BUILDABLE_LIMITS
    design = Design.from_preset(vm.presets["sedan"])
    cleared = set(vm.BUILDABLE_LIMITS)
    boxes = [format_number(DEFAULT_LIMITS[n], 6) if n in DEFAULT_LIMITS and n not in cleared else ""
             for n in vm.DESIGN_METRICS]  # fmt: skip
    pending, _, _ = run_optimisation(
        lambda _: None, 1, DEFAULT_OBJECTIVE, LIMIT_IDS, boxes, list(DEFAULT_FREE_RATES), 5,
        design.to_dict(), "C", 90.0, "isotropic",
    )  # fmt: skip
    road = vm.Road.iso8608("C", speed=90.0 / 3.6)
    shown = {n: v for n, v in DEFAULT_LIMITS.items() if n not in cleared}
    expected = vm.optimize(design.vehicle, design.rates, DEFAULT_FREE_RATES, road, DEFAULT_OBJECTIVE, shown,
                           max_iterations=5, buildable=False)  # fmt: skip
    assert set(expected.constraints) == set(shown)
    assert pending == pending_design(Design(design.vehicle, expected.optimum), "optimum")
