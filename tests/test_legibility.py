"""Legible read-outs: numbers as a person reads them, colours and line styles that tell the
curves apart, the page's terms explained, and a warning where the linear road model stops
describing the car.

The expected numbers are worked out here independently (the Gaussian share of time without
load from `math.erfc`, the sedan's conventional parameters from tests/reference.py, the
channels' units from the conventions page), not read back from the code under test.
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
from pathlib import Path

import numpy as np
import plotly.graph_objects as go
import pytest
from dash import html
from hypothesis import given
from hypothesis import strategies as st
from plotly.utils import PlotlyJSONEncoder
from reference import SEDAN_CORNERS

import vehicle_model as vm
from components.full_car import callbacks as full_car_callbacks
from components.full_car.layout import full_car_figures
from components.full_car.peak_changes import PeakChange, peak_changes
from components.full_car.settings import FULL_CAR_PRESETS
from components.full_car.tables import baseline_summary, conventional_equivalent, full_car_modes_table
from components.page import inputs as page_inputs
from components.page.design import DEFAULT_DESIGN, Design, View
from components.page.design_results import full_car_results
from components.page.figures import BASELINE_DASH, FIGURE_GROUPS, OVERLAY_DASHES
from components.page.formatting import format_fixed, format_number
from components.page.shell import serve_layout
from components.page.theme import COLORS
from components.quarter_car.settings import QUARTER_CAR_PRESETS
from components.quarter_car.tab import quarter_car_figure, quarter_modes_table
from components.road import layout as road_layout

SEDAN = DEFAULT_DESIGN
SKYHOOK = Design.from_preset(vm.presets["sedan_skyhook"])
COMPONENTS = Path(__file__).resolve().parents[1] / "components"


def page_text(component) -> str:
    """Everything a component tree shows or says on hover, as JSON text."""
    return json.dumps(component, cls=PlotlyJSONEncoder, ensure_ascii=False)


def texts_of(component) -> list[str]:
    """The strings in a component tree (children and title attributes), depth first."""
    found = []
    if isinstance(component, str):
        return [component]
    if isinstance(component, list | tuple):
        for child in component:
            found += texts_of(child)
        return found
    title = getattr(component, "title", None)
    if isinstance(title, str):
        found.append(title)
    children = getattr(component, "children", None)
    return found + (texts_of(children) if children is not None else [])


# --- the formatting rule ------------------------------------------------------------------


@pytest.mark.parametrize(
    ("value", "options", "shown"),
    [
        (213909.99999999997, {}, "214000"),
        (213909.99999999997, {"digits": 6}, "213910"),
        (5291.5026221, {"digits": 4}, "5292"),
        (-0.0, {}, "0"),
        (-1e-17, {"resolution": 1e-3}, "0"),
        (100 * 3.71e-59, {"resolution": 1e-3}, "0"),  # a share of time, in %
        (0.00681, {"resolution": 1e-3}, "0.007"),
        (-0.04, {"resolution": 0.1, "signed": True}, "0"),  # a change in dB: never "-0.0"
        (6.0206, {"resolution": 0.1, "signed": True}, "+6"),
        (-3.14159, {"resolution": 0.1, "signed": True}, "-3.1"),
        (0.902, {}, "0.902"),
        (1.5, {}, "1.5"),
        (2.14e9, {}, "2.14e9"),
        (-1.234e-7, {}, "-1.23e-7"),
        (999.7, {}, "1000"),
        (float("nan"), {}, "–"),
        (float("-inf"), {}, "-∞"),
    ],
)
def test_numbers_are_shown_to_significant_figures_without_round_off(value, options, shown):
    assert format_number(value, **options) == shown


@given(
    st.floats(min_value=-1e12, max_value=1e12, allow_nan=False).filter(lambda v: abs(v) > 1e-12),
    st.integers(1, 8),
)
def test_a_shown_number_reads_back_within_half_its_last_digit(value, digits):
    """The text is the value to `digits` significant figures: reading it back is off by at
    most half a unit in the last place (relative 0.5 * 10**(1 - digits))."""
    shown = format_number(value, digits)
    assert not shown.startswith("-0") or shown.startswith("-0.")
    assert float(shown) == pytest.approx(value, rel=0.5 * 10.0 ** (1 - digits) * (1 + 1e-9))


@given(st.floats(min_value=1e-3, max_value=1e3), st.sampled_from([1e-4, 1e-3, 1e-2]))
def test_a_fine_resolution_does_not_round_twice(value, resolution):
    """Where the resolution is finer than the last significant digit, the number is what %g
    writes (rounding first to the resolution, then to the digits, could move the last digit)."""
    if resolution <= 10.0 ** (math.floor(math.log10(value)) - 2):
        assert float(format_number(value, 3, resolution=resolution)) == float(f"{value:.3g}")


def test_a_column_of_fixed_decimals_never_shows_minus_zero():
    assert format_fixed(-0.0001, 3) == "0.000"
    assert format_fixed(11.0519, 3) == "11.052"
    assert format_fixed(-0.25, 2) == "-0.25"


@pytest.mark.parametrize(("options", "match"), [({"digits": 0}, "digits"), ({"resolution": -1.0}, "resolution")])
def test_a_format_that_shows_nothing_is_refused(options, match):
    with pytest.raises(ValueError, match=match):
        format_number(1.0, **options)


def test_the_road_scorecard_shows_a_share_of_time_of_3e_59_as_0():
    value, unit = road_layout._display("contact_loss_1", 3.71e-61, "-")  # 3.71e-59 %
    assert (value, unit) == ("0", "% of time")
    assert road_layout._display("dlc_1", -0.0, "-")[0] == "0"


def test_the_scorecard_on_a_smooth_road_shows_no_round_off():
    """On a class A road the sedan's tires are unloaded for a Gaussian tail of ~1e-86 of the
    time (less than any clock could measure): the page says 0, not 3.79e-84 %."""
    road = vm.Road.iso8608("A", speed=90 / 3.6)
    metrics = vm.ride_metrics(SEDAN.vehicle, SEDAN.suspension, road)
    assert 0 < max(metrics.contact_loss_share) < 1e-20
    card = road_layout.scorecard(metrics, None)
    cells = {row.children[0].children: row.children[1].children for row in card.children[-2].children[1].children}
    for corner in vm.CORNER_NAMES:
        assert cells[f"Time without load {corner}"] == "0"
    assert not any(re.search(r"e-\d\d", text) for text in cells.values())


def test_the_conventional_equivalent_uses_labels_and_units():
    """The sedan's modal rates are those of its conventional suspension (tests/reference.py):
    the line says each one by its label, with its unit, to four significant figures."""
    text = full_car_callbacks.update_readouts(SEDAN.to_dict(), None, "sedan", *page_inputs.view_to_controls(View()))[
        "equivalent"
    ]
    assert "_" not in text  # no field names
    expected = {
        "front wheel rate": (SEDAN_CORNERS["wheel_rate_front"], "N/m"),
        "rear wheel rate": (SEDAN_CORNERS["wheel_rate_rear"], "N/m"),
        "front anti-roll bar, at the wheel": (SEDAN_CORNERS["anti_roll_front"], "N/m"),
        "rear anti-roll bar, at the wheel": (SEDAN_CORNERS["anti_roll_rear"], "N/m"),
        "front damper": (SEDAN_CORNERS["damping_front"], "N s/m"),
        "rear damper": (SEDAN_CORNERS["damping_rear"], "N s/m"),
    }
    for label, (value, unit) in expected.items():
        found = re.search(rf"{re.escape(label)} (\S+) {re.escape(unit)}(;|\.$)", text)
        assert found, f"{label} [{unit}] not in {text!r}"
        assert float(found.group(1)) == pytest.approx(value, rel=5e-4)
    assert conventional_equivalent(None).startswith("The current modal design has no conventional equivalent")


def test_the_baseline_peak_table_has_units_and_no_minus_zero_db():
    """A baseline a hair's breadth from the current design changes no peak: "0 dB", never
    "-0.0 dB"; each height carries its channel's unit (output unit per input unit)."""
    current = full_car_results(SEDAN, 0.1, 100.0)
    nudged = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_damping=SEDAN.rates.heave_damping * 1.000001))
    rows = peak_changes(current, full_car_results(nudged, 0.1, 100.0), "roll")
    units = {row.label: row.unit for row in rows}
    assert units["body roll / road roll"] == "rad/rad"
    assert units["driver accel / road roll"] == "(m/s^2)/rad"
    assert units["fore/aft transfer / road heave"] == "N/m"
    assert units["LLTD / road roll"] == "N/rad"
    table = baseline_summary(rows).children[0].children
    assert "-0" not in table
    lines = table.splitlines()[2:]
    assert len(lines) == len(rows)
    for line, row in zip(lines, rows, strict=True):
        cells = [cell.strip() for cell in line.strip("|").split("|")]
        assert cells[1].split(" @ ")[0].endswith(f" {row.unit}") and cells[2].split(" @ ")[0].endswith(f" {row.unit}")
        assert cells[3] in ("0 dB", "+0.1 dB", "-0.1 dB")


def test_a_peak_change_is_the_ratio_in_db():
    table = baseline_summary([PeakChange("heave", "m/m", (1.3, 0.5), (1.2, 1.0))]).children[0].children
    assert "-6 dB" in table  # 20 log10(0.5) = -6.02


# --- colours and line styles -----------------------------------------------------------------

ALL_VIEWS = [
    View(input_mode=mode, show_phase=phase, scale=scale)
    for mode in vm.MODAL_NAMES
    for phase, scale in ((False, "log"), (True, "db"))
]


def panels_of(figure: go.Figure) -> dict[tuple[str, str], list]:
    """The traces of each subplot (x axis, y axis)."""
    panels: dict[tuple[str, str], list] = {}
    for trace in figure.data:
        panels.setdefault((trace.xaxis or "x", trace.yaxis or "y"), []).append(trace)
    return panels


DESIGN_SUFFIXES = tuple(f" ({name})" for name in ("baseline", *vm.presets))


def channel_of(name: str) -> str:
    """The channel a trace's legend name is of, without its design and "≡ 0" marks."""
    for suffix in DESIGN_SUFFIXES:
        name = name.removesuffix(suffix)
    return name.replace(" ≡ 0", "")


def assert_colours_tell_channels_apart(figure: go.Figure) -> None:
    """In each panel: one colour per channel, never shared with another channel or with a
    legend entry that stands for a line style; and no two curves with the same colour and dash."""
    for axes, traces in panels_of(figure).items():
        drawn = [t for t in traces if t.hoverinfo != "skip"]  # not the legend entries of line styles
        keys = [t for t in traces if t not in drawn]
        colours: dict[str, set[str]] = {}
        for trace in drawn:
            colour = trace.line.color if trace.mode == "lines" else trace.marker.color
            if isinstance(colour, str):
                colours.setdefault(colour, set()).add(channel_of(trace.name))
        repeated = {colour: names for colour, names in colours.items() if len(names) > 1}
        assert not repeated, f"{figure.layout.title.text} {axes}: one colour for several channels {repeated}"
        for key in keys:
            assert key.line.color not in colours, f"a legend key in the colour of a channel: {key.name}"
        styles = [(t.line.color, t.line.dash, t.yaxis) for t in drawn + keys if t.mode == "lines"]
        phases = {t.yaxis for t in drawn}  # magnitude and phase of a channel are on different axes
        assert len(styles) == len(set(styles)) or len(phases) > 1, f"{axes}: two curves look alike"


@pytest.mark.parametrize("view", ALL_VIEWS, ids=lambda v: f"{v.input_mode}-{v.scale}-{v.show_phase}")
def test_full_car_baseline_is_dashed_in_its_channels_colour_and_no_colour_repeats(view):
    figures = full_car_figures(SKYHOOK, view, SEDAN, ("sedan", "sedan_decoupled_skyhook"))
    for group in FIGURE_GROUPS:
        figure = go.Figure(figures[group])
        assert_colours_tell_channels_apart(figure)
        current = {t.name: t for t in figure.data if t.line.dash is None and len(t.x)}
        baseline = [t for t in figure.data if t.name.endswith(" (baseline)")]
        assert baseline, group
        for trace in baseline:
            own = next(t for name, t in current.items() if channel_of(name) == channel_of(trace.name))
            assert trace.line.dash == "dash" and trace.line.color == own.line.color, trace.name


def test_the_quarter_car_overlays_keep_each_panels_colour():
    view = View(show_phase=True)
    figure = quarter_car_figure(QUARTER_CAR_PRESETS["quarter_car_25"].quarter_car, view, tuple(QUARTER_CAR_PRESETS))
    assert_colours_tell_channels_apart(figure)


@pytest.fixture(scope="module")
def road_figures():
    road = vm.Road.iso8608("C", speed=90 / 3.6)
    return road_layout.road_outputs(SKYHOOK, SEDAN, road, "heave_damping")


def test_road_spectra_baseline_is_dashed_in_its_channels_colour(road_figures):
    _card, spectra, tradeoff, _status = road_figures
    assert_colours_tell_channels_apart(spectra)
    assert_colours_tell_channels_apart(tradeoff)
    for trace in spectra.data:
        if trace.name.endswith(" (baseline)"):
            current = next(t for t in spectra.data if t.name == trace.name.removesuffix(" (baseline)"))
            assert trace.line.dash == "dash" and trace.line.color == current.line.color
            assert trace.legend == current.legend  # each panel's legend is its own
    # Each panel has a legend under it, so that its colours are read there and nowhere else.
    legends = {trace.legend or "legend" for trace in spectra.data}
    assert legends == {"legend", "legend2", "legend3"}


def test_palette_colours_and_line_styles_are_distinct():
    """Colours tell channels apart, line styles designs: the current design solid, the
    baseline and each overlay (as many as there are presets) a style of its own, none a long
    dash alone (which a legend's 40 px sample shows as a solid line)."""
    assert len(set(COLORS)) == len(COLORS)
    styles = (BASELINE_DASH, *OVERLAY_DASHES)
    assert len(set(styles)) == len(styles) and len(OVERLAY_DASHES) >= len(FULL_CAR_PRESETS)
    assert not {"solid", "longdash", None} & set(styles)


# --- the page's terms explained --------------------------------------------------------------

LLTD_WORDS = ("front axle", "minus the rear", "N per unit", "not the front axle's share", "%")


def test_lltd_is_explained_where_it_is_shown():
    """The thesis's LLTD is the front axle's lateral load transfer minus the rear's, in N per
    unit input, not the handling literature's front share in %: said by the transfer figure's
    panel title (hover) and its legend, the baseline summary and the road scorecard."""
    figure = go.Figure(full_car_figures(SEDAN, View())["transfer"])
    title = next(a for a in figure.layout.annotations if "LLTD" in a.text)
    hover = title.hovertext.replace("<br>", " ")
    assert all(word in hover for word in LLTD_WORDS), hover
    assert "thesis" in hover and "Malek" in hover
    assert "minus the rear" in figure.layout.legend.title.text
    lltd_traces = [t for t in figure.data if t.name.startswith("LLTD")]
    assert lltd_traces and all("minus the rear" in t.hovertemplate for t in lltd_traces)
    current, base = full_car_results(SKYHOOK, 0.1, 100.0), full_car_results(SEDAN, 0.1, 100.0)
    summary = " ".join(texts_of(baseline_summary(peak_changes(current, base, "heave"))))
    assert all(word in summary for word in LLTD_WORDS)
    card = road_layout.scorecard(vm.ride_metrics(SEDAN.vehicle, SEDAN.suspension, vm.Road.iso8608("C", 25.0)), None)
    lltd_row = next(t for t in card.children[-2].children[1].children if t.children[0].children.startswith("Lateral"))
    assert "minus the rear" in lltd_row.children[0].title
    assert "minus the rear" in texts_of(card.children[-1])[0]


def test_cross_and_exact_zero_are_explained_in_the_legend():
    """The sedan is laterally symmetric: on road heave its pitch is a cross term and its roll
    exactly zero; the legend says what "(cross)" and "≡ 0" mean."""
    figure = go.Figure(full_car_figures(SEDAN, View())["body"])
    names = [t.name for t in figure.data]
    assert "pitch (cross)" in names and "roll (cross) ≡ 0" in names
    notes = figure.layout.legend.title.text
    assert "(cross): response to road input in another mode" in notes
    assert "≡ 0: exactly zero for this design" in notes
    pitch = next(t for t in figure.data if t.name == "pitch (cross)")
    assert "another mode" in pitch.hovertemplate
    plain = go.Figure(full_car_figures(SEDAN, View())["driver"])  # no term to explain: no note
    assert plain.layout.legend.title.text is None


def test_the_modes_tables_explain_energy_share_and_the_wheel_coordinates():
    text = " ".join(texts_of(full_car_modes_table(full_car_results(SEDAN, 0.1, 100.0))))
    assert "Energy share: the share of the mode's kinetic energy" in text
    for word in ("HU", "PU", "RU", "WU", "unsprung", "warp"):
        assert word in text
    quarter = " ".join(texts_of(quarter_modes_table(QUARTER_CAR_PRESETS["quarter_car_25"].quarter_car)))
    assert "Energy share" in quarter


def test_the_page_cites_the_thesis_and_never_says_seed():
    road = vm.Road.iso8608("C", speed=90 / 3.6)
    shown = [serve_layout(), *road_layout.road_outputs(SEDAN, SKYHOOK, road, "heave_damping")]
    text = page_text(shown)
    assert "seed" not in text.lower()
    assert "thesis" in text
    for path in COMPONENTS.glob("*.py"):  # nor in a docstring or comment a reader of the code meets
        assert "seed" not in path.read_text().lower(), path.name


# --- where the linear road model stops being valid -----------------------------------------


def unloaded_share(metrics: vm.RideMetrics) -> list[float]:
    """The Gaussian share of time a tire's load exceeds its static load, Phi(-1/DLC), from
    the r.m.s. dynamic load and the static load (math.erfc, not the library's function)."""
    return [
        0.5 * math.erfc(static / (rms * math.sqrt(2)))
        for rms, static in zip(metrics.tire_load_rms, metrics.static_tire_load, strict=True)
    ]


def warning_of(card: html.Div) -> list[str]:
    return [child.children for child in card.children if "road-validity" in (child.className or "")]


@pytest.mark.parametrize(
    ("road_class", "speed_kmh", "unloaded"),
    [
        ("C", 90.0, ()),  # the page's first road: well inside
        ("C", 160.0, ("RR", "LR")),  # the stiffer-sprung rear axle first
        ("E", 90.0, ("LF", "RF", "RR", "LR")),
    ],
)
def test_the_road_view_warns_where_a_tire_would_leave_the_road(road_class, speed_kmh, unloaded):
    road = vm.Road.iso8608(road_class, speed=speed_kmh / 3.6)
    metrics = vm.ride_metrics(SEDAN.vehicle, SEDAN.suspension, road)
    shares = unloaded_share(metrics)
    np.testing.assert_allclose(metrics.contact_loss_share, shares, rtol=1e-9)
    expected = tuple(corner for corner, share in zip(vm.CORNER_NAMES, shares, strict=True) if share > 1e-3)
    assert expected == unloaded  # the cases are what they claim to be
    card, *_figures, _status = road_layout.road_outputs(SEDAN, None, road, "heave_damping")
    warnings = warning_of(card)
    if not unloaded:
        assert warnings == []
        return
    (warning,) = warnings
    assert "Not physical" in warning and "0.1 %" in warning and "stays on the road" in warning
    assert f"tires {', '.join(unloaded)} would be" in warning
    worst = format_number(100 * max(shares), 3, resolution=1e-3)
    assert f"up to {worst} % of the time" in warning
    table = card.children[len(warnings)]
    rows = table.children[1].children
    flagged = [row.children[0].children for row in rows if row.children[1].className == "not-physical"]
    assert flagged == [f"Time without load {corner}" for corner in unloaded]


def test_the_baseline_gets_its_own_warning():
    road = vm.Road.iso8608("C", speed=160 / 3.6)
    stiff = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_damping=1500.0, pitch_damping=2500.0))
    card = road_layout.road_outputs(SEDAN, stiff, road, "heave_damping")[0]
    texts = warning_of(card)
    assert [t.split(":")[0] for t in texts] == ["Not physical for the current design", "Not physical for the baseline"]


def test_the_sweep_marks_the_designs_that_leave_the_road():
    """At 130 km/h on class C, the sedan's rear tires leave the road for more than 0.1 % of the
    time at some of the swept heave damping rates (too little damping) and not at others."""
    road = vm.Road.iso8608("C", speed=130 / 3.6)
    tradeoff = road_layout.road_outputs(SEDAN, None, road, "heave_damping")[2]
    sweep = tradeoff.data[0]
    symbols = list(sweep.marker.symbol)
    worst = np.asarray(sweep.x, dtype=float)
    shares = [0.5 * math.erfc(1 / (dlc * math.sqrt(2))) for dlc in worst]
    assert symbols == ["circle-open" if share > 1e-3 else "circle" for share in shares]
    assert "circle-open" in symbols and "circle" in symbols  # the sweep crosses the limit
