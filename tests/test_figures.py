"""Bode figures as pure functions (components.page.figures): what each trace is, and that its
numbers are the library's.

Each trace is checked against `vm.frequency_response` evaluated afresh at the trace's own x,
so the figure cannot pass by agreeing with itself. The expected channel of every trace is
spelled out here, not read from `figure_spec`.
"""

from __future__ import annotations

import base64
import dataclasses
import functools
import json
import math

import numpy as np
import plotly.graph_objects as go
import plotly.io
import pytest
from plotly.subplots import make_subplots

import vehicle_model as vm
from components.full_car.layout import design_curves
from components.page.design import DEFAULT_DESIGN, Design, View
from components.page.design_results import full_car_results
from components.page.figures import (
    BASELINE_DASH,
    FIGURE_GROUPS,
    HORIZONTAL_SPACING,
    OVERLAY_DASHES,
    QUARTER_CAR_SPEC,
    ROW_HEIGHTS,
    VERTICAL_SPACING,
    Curves,
    axis_extremes,
    axis_kinds,
    bode_figure,
    figure_spec,
    subplot_grid,
    wire_figure,
    y_ranges,
)

SEDAN = DEFAULT_DESIGN
SKYHOOK = Design.from_preset(vm.presets["sedan_skyhook"])
UNSTABLE = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_absolute_damping=-20000.0))

VIEWS = {  # every input mode, both scales, phase on and off, both tire load units, two bands
    "default": View(),
    "pitch-db-phase": View(input_mode="pitch", scale="db", show_phase=True),
    "roll-fraction-phase": View(input_mode="roll", show_phase=True, tire_load_unit="fraction"),
    "warp-db-fraction-narrow": View(
        input_mode="warp", scale="db", tire_load_unit="fraction", f_min_hz=0.5, f_max_hz=30.0
    ),
}


def expected_channels(group: str, mode: str) -> list[tuple[str, str]]:
    """(output, input) of the current design's traces, in the documented order."""
    if group == "body":
        return [("body_heave", mode), ("body_pitch", mode), ("body_roll", mode)]
    if group == "driver":
        return [("driver_accel", mode)]
    if group == "suspension":
        return [(f"susp_{k}", mode) for k in ("heave", "pitch", "roll", "warp")]
    if group == "transfer":  # fixed inputs, whatever the selected mode
        return [("fore_aft_transfer", "heave"), ("fore_aft_transfer", "pitch"), ("lltd", "roll"), ("lltd", "warp")]
    if group == "tires":
        return [(f"tire_load_{i}", mode) for i in range(1, 5)]
    raise AssertionError(group)


def zero_by_symmetry(output: str, input: str) -> bool:
    """For a laterally symmetric car, heave/pitch and roll/warp do not excite each other."""
    if not output.startswith(("body_", "susp_")):
        return False
    return (output.split("_")[1] in ("heave", "pitch")) != (input in ("heave", "pitch"))


def expected_label(output: str, input: str) -> str:
    """The legend label of a channel (before any "≡ 0" or design suffix)."""
    if output.startswith(("body_", "susp_")):
        mode = output.split("_")[1]
        return mode if mode == input else f"{mode} (cross)"
    if output == "driver_accel":
        return "driver seat"
    if output == "fore_aft_transfer":
        return f"fore/aft due to {input}"
    if output == "lltd":
        return f"LLTD due to {input}"
    corner = int(output[-1])
    return f"tire {corner} {('LF', 'RF', 'RR', 'LR')[corner - 1]}"


def expected_traces(group: str, view: View) -> list[tuple[str, str, str]]:
    """(output, input, quantity) of each current-design trace."""
    quantities = ("magnitude", "phase") if view.show_phase else ("magnitude",)
    return [(o, i, q) for o, i in expected_channels(group, view.input_mode) for q in quantities]


def library_values(design: Design, output: str, input: str, quantity: str, view: View, freq_hz) -> np.ndarray:
    """What the figure should show, straight from the library at `freq_hz`."""
    values = vm.frequency_response(design.vehicle, design.suspension, freq_hz)[output, input]
    if quantity == "phase":
        return vm.phase_deg(values)
    magnitude = np.abs(values)
    if output.startswith("tire_load_") and view.tire_load_unit == "fraction":
        magnitude = magnitude / vm.static_tire_loads(design.vehicle)[int(output[-1]) - 1]
    return 20 * np.log10(magnitude) if view.scale == "db" else magnitude


def curves_of(design: Design, view: View) -> Curves:
    return design_curves(design, view)


def figure_of(group: str, view: View, design: Design = SEDAN, **kwargs) -> go.Figure:
    """The figure of one design (cached, since building one takes tens of ms: do not mutate)."""
    if not kwargs:
        return _plain_figure(group, view, design)
    return go.Figure(bode_figure(figure_spec(group, view), view, curves_of(design, view), **kwargs))


@functools.cache
def _plain_figure(group: str, view: View, design: Design) -> go.Figure:
    return go.Figure(bode_figure(figure_spec(group, view), view, curves_of(design, view)))


def arrays(trace) -> tuple[np.ndarray, np.ndarray]:
    return np.asarray(trace.x, dtype=float), np.asarray(trace.y, dtype=float)


def yaxis_title(figure: go.Figure, trace) -> str:
    name = "yaxis" + trace.yaxis[1:]
    return figure.layout[name].title.text


# --- traces and their numbers ------------------------------------------------------------


@pytest.mark.parametrize("view_name", list(VIEWS))
@pytest.mark.parametrize("group", FIGURE_GROUPS)
def test_traces_are_the_documented_channels_with_the_librarys_numbers(group, view_name):
    view = VIEWS[view_name]
    figure = figure_of(group, view)
    expected = expected_traces(group, view)
    assert len(figure.data) == len(expected)
    for trace, (output, input, quantity) in zip(figure.data, expected, strict=True):
        x, y = arrays(trace)
        assert x.size > 100 and np.all(np.diff(x) > 0)
        assert math.isclose(x[0], view.f_min_hz) and math.isclose(x[-1], view.f_max_hz)
        label = f"{group}: {output}/{input} {quantity}"
        assert trace.name.removesuffix(" ≡ 0") == expected_label(output, input), label
        if zero_by_symmetry(output, input):
            assert np.all(np.isnan(y)), f"{label}: an exact zero is left out, not drawn as round-off"
            assert "≡ 0" in trace.name, label
            continue
        assert "≡ 0" not in trace.name, label
        assert np.all(np.isfinite(y)), label
        np.testing.assert_allclose(
            y, library_values(SEDAN, output, input, quantity, view, x), rtol=1e-10, err_msg=label
        )
        is_phase = quantity == "phase"
        assert (yaxis_title(figure, trace) == "phase [deg]") == is_phase, label
        assert trace.showlegend is not is_phase


@pytest.mark.parametrize("group", FIGURE_GROUPS)
def test_magnitude_and_phase_go_to_their_own_rows(group):
    view = VIEWS["pitch-db-phase"]
    figure = figure_of(group, view)
    n_panels = len(figure_spec(group, view).panels)
    magnitude_axes = {f"y{k if k > 1 else ''}" for k in range(1, n_panels + 1)}
    for trace, (_, _, quantity) in zip(figure.data, expected_traces(group, view), strict=True):
        assert (trace.yaxis in magnitude_axes) == (quantity == "magnitude")


def test_log_scale_shows_h_and_db_scale_shows_20_log10_h():
    log_view, db_view = View(), View(scale="db")
    log_trace = figure_of("driver", log_view).data[0]
    db_trace = figure_of("driver", db_view).data[0]
    x, h = arrays(log_trace)
    np.testing.assert_array_equal(arrays(db_trace)[0], x)
    np.testing.assert_allclose(arrays(db_trace)[1], 20 * np.log10(h), rtol=1e-12)
    raw = vm.frequency_response(SEDAN.vehicle, SEDAN.suspension, x)["driver_accel", "heave"]
    np.testing.assert_allclose(h, np.abs(raw), rtol=1e-12)


def test_tire_loads_as_a_fraction_of_the_static_load():
    in_newtons = figure_of("tires", View(input_mode="pitch"))
    fraction = figure_of("tires", View(input_mode="pitch", tire_load_unit="fraction"))
    static = vm.static_tire_loads(SEDAN.vehicle)
    assert static[0] == static[1] != static[2] == static[3]
    for corner, (n_trace, f_trace) in enumerate(zip(in_newtons.data, fraction.data, strict=True)):
        np.testing.assert_allclose(arrays(f_trace)[1], arrays(n_trace)[1] / static[corner], rtol=1e-12)
    assert fraction.layout.yaxis.title.text == "|H| [1/rad]"
    assert in_newtons.layout.yaxis.title.text == "|H| [N/rad]"
    assert "static" in fraction.layout.title.text


def test_phase_traces_only_when_asked():
    assert all(trace.yaxis == "y" for trace in figure_of("driver", View()).data)
    with_phase = figure_of("driver", View(show_phase=True))
    assert len(with_phase.data) == 2
    assert with_phase.layout.yaxis2.title.text == "phase [deg]"
    x, phase = arrays(with_phase.data[1])
    np.testing.assert_allclose(phase, library_values(SEDAN, "driver_accel", "heave", "phase", View(), x), rtol=1e-10)
    assert np.ptp(phase) > 90.0  # a phase curve, not a copy of the magnitude


# --- axes ----------------------------------------------------------------------------------

AXIS_TITLES = {
    ("body", "heave", "log"): ["|H| [m/m]", "|H| [rad/m]"],
    ("body", "roll", "db"): ["dB re 1 m/rad", "dB re 1 rad/rad"],
    ("driver", "heave", "log"): ["|H| [(m/s^2)/m]"],
    ("driver", "warp", "db"): ["dB re 1 (m/s^2)/rad"],
    ("suspension", "pitch", "log"): ["|H| [m/rad]", "|H| [rad/rad]"],
    ("transfer", "roll", "log"): ["|H| [N/m]", "|H| [N/rad]", "|H| [N/rad]"],
    ("transfer", "heave", "db"): ["dB re 1 N/m", "dB re 1 N/rad", "dB re 1 N/rad"],
    ("tires", "heave", "log"): ["|H| [N/m]"],
}


@pytest.mark.parametrize("key", list(AXIS_TITLES), ids=lambda key: "-".join(key))
def test_axis_titles_carry_units(key):
    group, mode, scale = key
    view = View(input_mode=mode, scale=scale, show_phase=True)
    figure = figure_of(group, view)
    n = len(AXIS_TITLES[key])
    titles = [figure.layout[f"yaxis{k if k > 1 else ''}"].title.text for k in range(1, n + 1)]
    assert titles == AXIS_TITLES[key]
    for k in range(1, n + 1):
        assert figure.layout[f"yaxis{n + k}"].title.text == "phase [deg]"
        assert figure.layout[f"xaxis{n + k}"].title.text == "frequency [Hz]"
        assert figure.layout[f"yaxis{k if k > 1 else ''}"].type == ("log" if scale == "log" else "linear")


@pytest.mark.parametrize("group", FIGURE_GROUPS)
def test_frequency_axes_are_logarithmic_over_the_view(group):
    view = View(f_min_hz=0.2, f_max_hz=50.0)
    figure = figure_of(group, view)
    xaxes = [name for name in figure.layout if name.startswith("xaxis")]
    assert len(xaxes) == len(figure_spec(group, view).panels)
    for name in xaxes:
        axis = figure.layout[name]
        assert axis.type == "log"
        assert axis.title.text == "frequency [Hz]"
        np.testing.assert_allclose(axis.range, [math.log10(0.2), math.log10(50.0)])


@pytest.mark.parametrize("group", FIGURE_GROUPS)
def test_every_axis_draws_its_tick_labels_unmeasured(group):
    """Plotly measures each tick label at every whole redraw unless told to draw it where it
    falls: every axis of every figure, with the phase row too, says so (as plotly reads it)."""
    figure = figure_of(group, View(show_phase=True))
    axes = [name for name in figure.layout if name.startswith(("xaxis", "yaxis"))]
    assert len(axes) == 4 * len(figure_spec(group, View(show_phase=True)).panels)
    assert all(figure.layout[name].ticklabeloverflow == "allow" for name in axes)


def test_channel_units_in_every_magnitude_title():
    """Whatever the group and mode, a magnitude axis names the library's unit of its channels."""
    for group in FIGURE_GROUPS:
        for mode in vm.MODAL_NAMES:
            view = View(input_mode=mode)
            figure = figure_of(group, view)
            for trace, (output, input, _) in zip(figure.data, expected_traces(group, view), strict=True):
                unit = vm.channel_unit(vm.OUTPUT_UNITS[output], vm.MODAL_UNITS[input])
                assert yaxis_title(figure, trace) == f"|H| [{unit}]"


@pytest.mark.parametrize("rows", [1, 2])
@pytest.mark.parametrize("cols", [1, 2, 3])
def test_subplot_grid_lays_out_as_plotlys_make_subplots(rows, cols):
    """The grid is built as a dict for speed; Plotly's own make_subplots, with the same
    spacings, shared x axes and titles, is the reference."""
    titles = [f"panel {c}" for c in range(cols)]
    reference = make_subplots(
        rows=rows,
        cols=cols,
        shared_xaxes=True,
        subplot_titles=titles,
        vertical_spacing=VERTICAL_SPACING,
        horizontal_spacing=HORIZONTAL_SPACING,
        row_heights=list(ROW_HEIGHTS) if rows == 2 else None,
    ).to_plotly_json()["layout"]
    built = go.Figure({"layout": subplot_grid(rows, cols, titles)}).to_plotly_json()["layout"]
    axes = sorted(key for key in reference if key.startswith(("xaxis", "yaxis")))
    assert sorted(key for key in built if key.startswith(("xaxis", "yaxis"))) == axes
    for key in axes:
        assert built[key].keys() == reference[key].keys(), key
        for prop, value in reference[key].items():
            assert built[key][prop] == (pytest.approx(value, abs=1e-12) if prop == "domain" else value), (key, prop)
    assert len(built["annotations"]) == len(reference["annotations"]) == cols
    for ours, theirs in zip(built["annotations"], reference["annotations"], strict=True):
        assert ours.keys() == theirs.keys()
        for prop, value in theirs.items():
            assert ours[prop] == (pytest.approx(value, abs=1e-12) if prop in ("x", "y") else value), prop


# --- baseline and overlays ---------------------------------------------------------------


@pytest.mark.parametrize("group", FIGURE_GROUPS)
def test_baseline_traces_follow_dashed_muted_and_named(group):
    view = VIEWS["pitch-db-phase"]
    figure = figure_of(group, view, SKYHOOK, baseline=curves_of(SEDAN, view))
    n = len(expected_traces(group, view))
    assert len(figure.data) == 2 * n + 1  # and the baseline's legend entry
    current, baseline, (key,) = figure.data[:n], figure.data[n : 2 * n], figure.data[2 * n :]
    assert key.name == "baseline" and key.line.dash == BASELINE_DASH and key.showlegend
    for now, base, (output, input, quantity) in zip(current, baseline, expected_traces(group, view), strict=True):
        assert "(baseline)" not in now.name and now.line.dash is None
        assert base.name.endswith(" (baseline)")
        assert base.name.removesuffix(" (baseline)").replace(" ≡ 0", "") == now.name.replace(" ≡ 0", "")
        # Dashed, in the colour of its channel: which curve of the baseline is which reads at a glance.
        assert base.line.dash == BASELINE_DASH and base.line.color == now.line.color
        assert not base.showlegend and base.legendgroup == key.legendgroup
        assert base.line.width < now.line.width and base.opacity < now.opacity
        assert base.yaxis == now.yaxis and base.xaxis == now.xaxis
        if zero_by_symmetry(output, input):
            continue
        for design, trace in ((SKYHOOK, now), (SEDAN, base)):
            x, y = arrays(trace)
            np.testing.assert_allclose(y, library_values(design, output, input, quantity, view, x), rtol=1e-10)


def test_overlays_follow_the_baseline_each_with_its_own_dash():
    view = View()
    overlays = (("sedan_skyhook", curves_of(SKYHOOK, view)), ("sedan", curves_of(SEDAN, view)))
    figure = figure_of("driver", view, UNSTABLE, baseline=curves_of(SEDAN, view), overlays=overlays)
    assert [t.name for t in figure.data] == [
        "driver seat",
        "driver seat (baseline)",
        "driver seat (sedan_skyhook)",
        "driver seat (sedan)",
        "baseline",
        "sedan_skyhook",
        "sedan",
    ]
    assert [t.line.dash for t in figure.data[2:4]] == list(OVERLAY_DASHES[:2])
    assert [t.line.dash for t in figure.data[4:]] == [BASELINE_DASH, *OVERLAY_DASHES[:2]]  # their legend entries
    x, y = arrays(figure.data[2])
    np.testing.assert_allclose(y, library_values(SKYHOOK, "driver_accel", "heave", "magnitude", view, x), rtol=1e-10)
    assert arrays(figure.data[0])[0].size == 0  # the unstable current design draws nothing


# --- y ranges and names the page's own redraws rely on -------------------------------------


def test_a_cross_term_that_becomes_zero_is_named_so():
    """Moving a slider can make pitch due to heave exactly zero (a fore/aft symmetric car); the
    legend then says so (the page hands such a move to the server, assets/live_curves.js)."""
    view = View()
    spec = figure_spec("body", view)
    zero = go.Figure(bode_figure(spec, view, curves_of(fore_aft_symmetric_car(0.0), view)))
    assert zero.data[1].name == "pitch (cross) ≡ 0"
    coupled = go.Figure(bode_figure(spec, view, curves_of(fore_aft_symmetric_car(0.3), view)))
    assert coupled.data[1].name == "pitch (cross)"


@pytest.mark.parametrize("view_name", list(VIEWS))
@pytest.mark.parametrize("group", FIGURE_GROUPS)
def test_y_ranges_hold_every_design_drawn(group, view_name):
    """Each y axis's range is explicit (a rate move redraws the traces only, which does not
    autorange) and holds every finite value of the current design's and the baseline's curves."""
    view = VIEWS[view_name]
    spec = figure_spec(group, view)
    current, baseline = curves_of(SKYHOOK, view), curves_of(SEDAN, view)
    ranges = y_ranges(spec, view, current, [baseline])
    full = figure_of(group, view, SKYHOOK, baseline=baseline)
    for trace in full.data:
        axis = "yaxis" + trace.yaxis[1:]
        _x, y = arrays(trace)
        y = y[np.isfinite(y)]
        if full.layout[axis].range is None:  # nothing finite on the axis: autoranged
            assert axis not in ranges and y.size == 0
            continue
        low, high = full.layout[axis].range
        assert list(full.layout[axis].range) == ranges[axis]
        if full.layout[axis].type == "log":
            y = np.log10(y[y > 0])
        assert np.all((low <= y) & (y <= high)), (axis, trace.name)


def test_axis_extremes_leave_out_an_axis_with_nothing_finite():
    view = View()
    spec = figure_spec("body", view)
    assert axis_extremes(spec, view, []) == {}
    assert axis_extremes(spec, view, [curves_of(UNSTABLE, view)]) == {}
    extremes = axis_extremes(spec, view, [curves_of(SEDAN, view)])
    assert set(extremes) == set(axis_kinds(spec, view)) == {"yaxis", "yaxis2"}
    low, high = extremes["yaxis"]
    assert low < 0 < high  # log10 of |body heave / road heave|: below and above 1


# --- unstable designs --------------------------------------------------------------------


def test_negative_absolute_damping_makes_the_design_unstable():
    results = full_car_results(UNSTABLE, 0.1, 100.0)
    assert not results.stability.stable and not results.stability.marginal
    assert results.response is None


@pytest.mark.parametrize("view_name", list(VIEWS))
@pytest.mark.parametrize("group", FIGURE_GROUPS)
def test_unstable_design_draws_empty_traces_and_says_so(group, view_name):
    view = VIEWS[view_name]
    figure = figure_of(group, view, UNSTABLE)
    assert len(figure.data) == len(expected_traces(group, view))
    for trace in figure.data:
        x, y = arrays(trace)
        assert x.size == 0 and y.size == 0
        assert np.all(np.isfinite(x)) and np.all(np.isfinite(y))
    assert "unstable" in figure.layout.title.text
    assert "no frequency response" in figure.layout.title.text
    figure.to_json()  # still a valid figure


def test_a_stable_design_has_no_instability_in_its_title():
    for group in FIGURE_GROUPS:
        title = figure_of(group, View()).layout.title.text
        assert "unstable" not in title and "no frequency response" not in title


def test_unstable_baseline_is_empty_while_the_current_design_is_drawn():
    view = View()
    figure = figure_of("body", view, SEDAN, baseline=curves_of(UNSTABLE, view))
    assert all(arrays(t)[1].size > 0 for t in figure.data[:3])
    assert all(arrays(t)[1].size == 0 for t in figure.data[3:6])  # then the baseline's legend entry
    assert "unstable" not in figure.layout.title.text


# --- exact-zero and real cross terms ----------------------------------------------------


def fore_aft_symmetric_car(coupling_fraction: float) -> Design:
    """A car symmetric fore/aft (a = b, equal wheels and tires): pitch due to heave is exactly
    zero unless the heave-pitch coupling stiffness (a fraction of its limit) couples them."""
    vehicle = dataclasses.replace(
        SEDAN.vehicle, cg_to_front=1.3, cg_to_rear=1.3, unsprung_mass_rear=40.0, tire_rate_rear=200e3
    )
    rates = dataclasses.replace(SEDAN.rates, heave_pitch_stiffness=0.0, heave_pitch_damping=0.0)
    limit = rates.coupling_limits()["heave_pitch_stiffness"]
    return Design(vehicle, dataclasses.replace(rates, heave_pitch_stiffness=coupling_fraction * limit))


def test_roll_due_to_heave_is_left_out_and_labelled_zero():
    figure = figure_of("body", View())
    roll = figure.data[2]
    assert roll.name == "roll (cross) ≡ 0"
    assert np.all(np.isnan(arrays(roll)[1]))
    raw = vm.frequency_response(SEDAN.vehicle, SEDAN.suspension, arrays(roll)[0])
    assert np.max(np.abs(raw["body_roll", "heave"])) < 1e-12 * np.max(np.abs(raw["body_roll", "roll"]))


def test_pitch_due_to_heave_of_the_sedan_is_drawn():
    pitch = figure_of("body", View()).data[1]
    assert pitch.name == "pitch (cross)"
    x, y = arrays(pitch)
    assert np.all(np.isfinite(y)) and np.max(y) > 1e-3  # rad per m of road heave
    np.testing.assert_allclose(y, library_values(SEDAN, "body_pitch", "heave", "magnitude", View(), x), rtol=1e-10)


def test_coupling_draws_a_cross_term_that_symmetry_zeroes():
    view = View(show_phase=True)
    uncoupled = figure_of("body", view, fore_aft_symmetric_car(0.0))
    assert uncoupled.data[2].name == "pitch (cross) ≡ 0"
    assert np.all(np.isnan(arrays(uncoupled.data[2])[1])) and np.all(np.isnan(arrays(uncoupled.data[3])[1]))

    coupled_design = fore_aft_symmetric_car(0.3)
    coupled = figure_of("body", view, coupled_design)
    assert coupled.data[2].name == "pitch (cross)"
    for index, quantity in ((2, "magnitude"), (3, "phase")):
        x, y = arrays(coupled.data[index])
        assert np.all(np.isfinite(y))
        expected = library_values(coupled_design, "body_pitch", "heave", quantity, view, x)
        np.testing.assert_allclose(y, expected, rtol=1e-10)
    assert np.max(arrays(coupled.data[2])[1]) > 1e-3


def test_cross_terms_in_db_are_gaps_not_minus_thousands_of_db():
    figure = figure_of("suspension", View(input_mode="warp", scale="db"))
    for trace in figure.data:
        y = arrays(trace)[1]
        finite = y[np.isfinite(y)]
        assert finite.size == 0 or finite.min() > -400.0


# --- quarter car and specs ----------------------------------------------------------------


def test_quarter_car_figure_shows_the_librarys_response():
    car = vm.presets["quarter_car_25"].quarter_car
    view = View(scale="db", show_phase=True)
    freq = vm.resonance_grid(0.1, 100.0, resonances=[(1.2, 0.25), (11.0, 0.1)])
    response = vm.quarter_car_response(car, freq)
    figure = go.Figure(bode_figure(QUARTER_CAR_SPEC, view, Curves(response)))
    outputs = [channel.output for panel in QUARTER_CAR_SPEC.panels for channel in panel.channels]
    assert len(figure.data) == 2 * len(outputs)
    for k, output in enumerate(outputs):
        magnitude, phase = figure.data[2 * k], figure.data[2 * k + 1]
        np.testing.assert_array_equal(arrays(magnitude)[0], freq)
        np.testing.assert_allclose(arrays(magnitude)[1], 20 * np.log10(np.abs(response[output, "road"])), rtol=1e-12)
        np.testing.assert_allclose(arrays(phase)[1], vm.phase_deg(response[output, "road"]), rtol=1e-12)


def test_unknown_figure_group_is_refused():
    with pytest.raises(ValueError, match="unknown figure group"):
        figure_spec("comfort", View())


def test_uirevision_keeps_zoom_across_slider_moves_but_not_view_changes():
    a = figure_of("body", View()).layout.uirevision
    assert figure_of("body", View(), SKYHOOK).layout.uirevision == a
    assert figure_of("body", View(scale="db")).layout.uirevision != a
    assert figure_of("body", View(input_mode="roll")).layout.uirevision != a


def test_a_sent_figure_carries_the_models_numbers_exactly():
    """figures.wire_figure sends every trace's arrays as float64 typed arrays: decoded as
    Plotly.js decodes them (little-endian float64 from base64), the numbers are the figure's
    to the last bit, NaN gaps included, and the rest of each trace is as built."""
    view = View(show_phase=True)
    built = bode_figure(figure_spec("body", view), view, curves_of(SEDAN, view))
    sent = json.loads(plotly.io.to_json(wire_figure(built)))
    for trace, wire in zip(built["data"], sent["data"], strict=True):
        for key in ("x", "y"):
            if not isinstance(trace.get(key), np.ndarray):
                continue
            assert wire[key]["dtype"] == "f8"
            decoded = np.frombuffer(base64.b64decode(wire[key]["bdata"]), dtype="<f8")
            np.testing.assert_array_equal(decoded, trace[key])
        assert set(wire) == set(trace)
    assert sent["layout"]["title"] == built["layout"]["title"]
    assert any(np.isnan(trace["y"]).any() for trace in built["data"] if "y" in trace)
