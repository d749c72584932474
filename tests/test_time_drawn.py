"""The time tab's redraws by patch (components/time/figure_patches.py): a patch applied to the figure the
page holds must give exactly the whole figure built for the new design, with only what changed
in it; anything else must go whole. And the steady axis ranges: each holds what it draws."""

from __future__ import annotations

import copy
import dataclasses

import numpy as np
import pytest
from dash import Patch, no_update

import vehicle_model as vm
from components.page.design import Design
from components.page.payload import BadRequestPayload
from components.time import figure_patches
from components.time.figures import HOLD_SHARE, TIME_FIGURES, steady_range, time_figure, typed_values
from components.time.runs import linear_runs, semi_active_run
from components.time.settings import TimeSettings
from components.time.tab import figure_outputs, time_outputs

SKYHOOK = Design.from_preset(vm.presets["sedan_skyhook"])
SEDAN = Design.from_preset(vm.presets["sedan"])
SETTINGS = TimeSettings()


def applied(figure: dict, patch: Patch) -> dict:
    """`figure` with the patch's operations done as Dash's renderer does them (Assign only: the
    one operation figure_patches sends)."""
    out = copy.deepcopy(figure)
    for op in patch.to_plotly_json()["operations"]:
        assert op["operation"] == "Assign"
        *path, last = op["location"]
        target = out
        for key in path:
            target = target[key]
        target[last] = op["params"]["value"]
    return out


def drawn(design: Design, baseline: Design | None, settings: TimeSettings = SETTINGS, semi: bool = False) -> dict:
    """The tab's figures for `design`, as `update_time_view` builds them (semi-active pending
    unless `semi`), and the page's record of them."""
    spec = settings.run_spec(design.vehicle)
    runs = linear_runs(design, baseline, spec)
    if semi:
        runs["semi"] = semi_active_run(design, spec)
    designs = {"current": design, "semi": design, "baseline": baseline}
    figures, _table, _frames = time_outputs(designs, runs, settings, "current", None)
    return figures


def test_a_new_design_patches_only_its_own_traces_and_the_patched_figure_is_the_whole_one():
    before = drawn(SEDAN, SEDAN)
    record = {name: figure_patches.record(figure) for name, figure in before.items()}
    after = drawn(SKYHOOK, SEDAN, semi=False)  # the semi-active run still computing
    # The whole figures the page would have been sent, with the drawn ranges held:
    sent, animate, records = figure_patches.update_all(after, record)
    for name, update, animated in zip(after, sent, animate, strict=True):
        if update is no_update:
            assert after[name] == before[name], name
            continue
        assert isinstance(update, Patch) and animated is True, name
        assert applied(before[name], update) == after[name], name
        assert records[name] == figure_patches.record(after[name])
        touched = {op["location"][1] for op in update.to_plotly_json()["operations"] if op["location"][0] == "data"}
        groups = {after[name]["data"][k].get("legendgroup") for k in touched}
        assert groups <= {"current", None}, (name, groups)  # the baseline's traces stay as drawn
    # The motion figure's current heave is the library's, patched in:
    heave = next(t for t in after["motion"]["data"] if t["name"] == "heave" and t["legendgroup"] == "current")
    expected = vm.simulate(SKYHOOK.vehicle, SKYHOOK.suspension, vm.CosineBump(), 30 / 3.6)["body_heave"] * 1e3
    np.testing.assert_allclose(typed_values(heave["y"]), expected, rtol=1e-6, atol=1e-6)


def test_the_semi_active_run_arriving_patches_its_traces_into_the_slots_left_for_it():
    pending = drawn(SKYHOOK, None)
    record = {name: figure_patches.record(figure) for name, figure in pending.items()}
    arrived = drawn(SKYHOOK, None, semi=True)
    sent, animate, _records = figure_patches.update_all(arrived, record)
    for name, update, animated in zip(arrived, sent, animate, strict=True):
        if name == "tires" and not isinstance(update, Patch):
            continue  # its title says a tire lifts off, which the semi-active run may add
        assert isinstance(update, Patch) and animated is True, name
        assert applied(pending[name], update) == arrived[name], name
        touched = {op["location"][1] for op in update.to_plotly_json()["operations"] if op["location"][0] == "data"}
        assert touched and all(arrived[name]["data"][k].get("legendgroup", "semi") == "semi" for k in touched)


def test_what_changes_more_than_numbers_goes_whole():
    before = drawn(SKYHOOK, None)
    record = {name: figure_patches.record(figure) for name, figure in before.items()}
    with_baseline = drawn(SKYHOOK, SEDAN)  # more traces
    sent, animate, _ = figure_outputs_of(with_baseline, record)
    for name in TIME_FIGURES:  # (the force-velocity plot draws the semi-active run alone)
        assert sent[name] is with_baseline[name], name
    assert animate[: len(TIME_FIGURES)] == [False] * len(TIME_FIGURES)
    other_stop = dataclasses.replace(SETTINGS, bump_stop=True)  # rattle-space marks on the travel plot
    sent, animate, _ = figure_outputs_of(drawn(SKYHOOK, None, other_stop), record)
    assert sent["travel"] is not no_update and not isinstance(sent["travel"], Patch)
    # Nothing drawn yet: whole figures.
    sent, animate, _ = figure_patches.update_all(before, None)
    assert animate == [False] * len(sent)


def figure_outputs_of(figures: dict, record: dict):
    sent, animate, records = figure_patches.update_all(figures, record)
    return dict(zip(figures, sent, strict=True)), animate, records


def test_the_outputs_carry_a_patch_an_animate_flag_and_the_record_per_figure():
    figures = drawn(SEDAN, None)
    first = figure_outputs(figures, None)
    n = len(figures)
    assert first[:n] == list(figures.values()) and first[n : 2 * n] == [False] * n
    again = figure_outputs(figures, first[-1])
    assert again[: 2 * n] == [no_update] * (2 * n)  # nothing changed: nothing sent


@pytest.mark.parametrize(
    "drawn_store",
    [
        "a text",
        {"motion": {"skeleton": 1, "arrays": [], "ranges": {}}},
        {"motion": {"skeleton": "s", "arrays": [[1]], "ranges": {}}},
        {"motion": {"skeleton": "s", "arrays": [], "ranges": {"yaxis": [2, 1]}}},
        {"motion": {"skeleton": "s", "arrays": [], "ranges": {"yaxis": ["a", 1]}}},
        {"motion": {"skeleton": "s", "arrays": []}},
    ],
)
def test_a_drawn_store_this_page_never_writes_is_refused(drawn_store):
    figures = drawn(SEDAN, None)
    with pytest.raises(BadRequestPayload):
        figure_patches.held_ranges(drawn_store)
        figure_patches.update_all(figures, drawn_store)


# --- steady axis ranges ---------------------------------------------------------------------------


@pytest.mark.parametrize("peak", [3e-4, 0.0123, 0.99, 1.0, 7.3, 480.0, 2.5e4])
def test_a_steady_range_holds_its_curve_and_is_a_round_half_span(peak):
    curve = peak * np.sin(np.linspace(0, 7, 500))
    low, high = steady_range([curve])
    half = (high - low) / 2
    assert low == -high and np.abs(curve).max() < half
    mantissa = half / 10 ** np.floor(np.log10(half) + 1e-12)
    assert any(np.isclose(mantissa, m) for m in (1, 2, 3, 5, 10))
    assert np.abs(curve).max() >= half / 2.5  # the next round value down would not hold it


def test_a_held_range_is_kept_while_it_holds_the_curves_and_they_reach_enough_of_it():
    held = [-50.0, 50.0]
    assert steady_range([np.array([0.0, 30.0])], held=held) == held
    assert steady_range([np.array([0.0, 50.0 * HOLD_SHARE * 1.01])], held=held) == held
    assert steady_range([np.array([0.0, 60.0])], held=held) != held  # out of it
    assert steady_range([np.array([0.0, 50.0 * HOLD_SHARE * 0.8])], held=held) != held  # too small in it
    assert steady_range([np.array([3000.0, 3100.0])], 3000.0, least=3000.0, held=held) != held  # another centre


def test_every_time_plot_range_holds_its_curves_and_the_tire_plots_show_zero():
    spec = SETTINGS.run_spec(SKYHOOK.vehicle)
    runs = linear_runs(SKYHOOK, SEDAN, spec)
    for name, (_title, _columns, panels) in TIME_FIGURES.items():
        figure = time_figure(name, runs)
        layout = figure["layout"]
        for trace in figure["data"]:
            if not isinstance(trace.get("y"), dict) or not trace["y"]["bdata"]:
                continue
            axis = "yaxis" + trace["yaxis"][1:]
            low, high = layout[axis]["range"]
            values = typed_values(trace["y"])
            assert low < values.min() and values.max() < high, (name, trace["name"])
            if name == "tires":
                assert low < 0.0  # the lift-off line is in view
        assert len([k for k in layout if k.startswith("yaxis")]) == len(panels)
