"""What a user takes away (components.page.files, through the download callbacks): the CSV that
compares designs line by line, and the self-contained HTML report. Every number is checked
against the library, computed here."""

from __future__ import annotations

import csv
import dataclasses
import functools
import html
import io
import math
import re
from html.parser import HTMLParser

import numpy as np
import pandas as pd
import pytest
from plotly.offline import get_plotlyjs

import vehicle_model as vm
from components.page import downloads, ids
from components.page.design import DEFAULT_DESIGN, Design, View
from components.page.files import read_csv_parameters

SEDAN = DEFAULT_DESIGN
SKYHOOK = Design.from_preset(vm.presets["sedan_skyhook"])
WARP_DAMPED = Design.from_preset(vm.presets["sedan_warp_damped"])
UNSTABLE = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_absolute_damping=-20000.0))
QUARTER_25 = vm.presets["quarter_car_25"].quarter_car
QUARTER_50 = vm.presets["quarter_car_50"].quarter_car
QUARTER_SKYHOOK = vm.presets["quarter_car_skyhook"].quarter_car
DEFAULT_VIEW = View()
QUARTER_IDS = [ids.control(ids.QUARTER, spec.name) for spec in vm.parameter_specs(vm.QuarterCar)]


def view_controls(view: View) -> list:
    """The five view control values of `view` (input, scale, phase, log10 range, tire unit)."""
    phase = ["phase"] if view.show_phase else []
    band = [math.log10(view.f_min_hz), math.log10(view.f_max_hz)]
    return [view.input_mode, view.scale, phase, band, view.tire_load_unit]


def quarter_controls(car=QUARTER_25, baseline=None, overlays=(), scale="log", phase=(), band=(-1.0, 2.0)) -> list:
    """The quarter tab's state as the download callbacks read it (`downloads.QUARTER_STATES`)."""
    values = [getattr(car, i["name"]) for i in QUARTER_IDS]
    stored = dataclasses.asdict(baseline) if baseline else None
    return [values, QUARTER_IDS, stored, list(overlays), scale, list(phase), list(band)]


def full_car_csv(design, baseline=None, overlays=(), view=DEFAULT_VIEW) -> str:
    stored = baseline.to_dict() if baseline else None
    return downloads.download_csv(1, design.to_dict(), stored, list(overlays), *view_controls(view))["content"]


def table(text: str) -> pd.DataFrame:
    return pd.read_csv(io.StringIO(text), comment="#")


SHOWN = {  # (output, input) of every curve the figures show for road heave and road roll
    "heave": {
        ("body_heave", "heave"),
        ("body_pitch", "heave"),
        ("body_roll", "heave"),
        ("driver_accel", "heave"),
        *{(f"susp_{k}", "heave") for k in vm.MODAL_NAMES},
        ("fore_aft_transfer", "heave"),
        ("fore_aft_transfer", "pitch"),
        ("lltd", "roll"),
        ("lltd", "warp"),
        *{(f"tire_load_{i}", "heave") for i in range(1, 5)},
    },
}
SHOWN["roll"] = {(o, "roll" if not o.startswith(("fore_aft", "lltd")) else i) for o, i in SHOWN["heave"]}
COLUMN = re.compile(
    r"^(?P<design>[^:]+):(?P<output>\w+)/(?P<input>\w+):(?P<quantity>magnitude|phase) \[(?P<unit>.*)\]$"
)


def columns_of(frame: pd.DataFrame) -> dict[tuple[str, str, str, str], tuple[str, str]]:
    """(design, output, input, quantity) -> (column name, unit) of every column but freq_hz."""
    assert frame.columns[0] == "freq_hz"
    parsed = {}
    for name in frame.columns[1:]:
        match = COLUMN.match(name)
        assert match, f"column {name!r} is not <design>:<output>/<input>:<quantity> [unit]"
        key = (match["design"], match["output"], match["input"], match["quantity"])
        parsed[key] = (name, match["unit"])
    return parsed


def round_off_zero(response: vm.FrequencyResponse, output: str, input: str) -> np.ndarray:
    """Where a channel is round-off beside its output's largest response (to any input) at the
    same frequency: the figures leave it out, the CSV writes 0."""
    i, j = response.channel_index(output, input)
    magnitude = np.abs(response.values[:, i, :])
    return magnitude[:, j] <= 1e-9 * magnitude.max(axis=-1)


# --- CSV ------------------------------------------------------------------------------------


@pytest.mark.parametrize("input_mode", ["heave", "roll"])
def test_csv_compares_every_design_with_the_librarys_numbers_on_one_grid(input_mode):
    view = View(input_mode=input_mode)
    designs = {"current": SKYHOOK, "baseline": SEDAN, "sedan_warp_damped": WARP_DAMPED}
    frame = table(full_car_csv(SKYHOOK, SEDAN, ["sedan_warp_damped"], view))
    columns = columns_of(frame)
    assert list(dict.fromkeys(key[0] for key in columns)) == list(designs)
    freq = frame["freq_hz"].to_numpy()
    assert np.all(np.diff(freq) > 0) and freq[0] == pytest.approx(0.1) and freq[-1] == pytest.approx(100.0)
    assert not frame.isna().any().any(), "every cell is a number"
    for name, design in designs.items():
        shown = {(o, i) for d, o, i, _q in columns if d == name}
        assert shown == SHOWN[input_mode], name
        response = vm.frequency_response(design.vehicle, design.suspension, freq)
        # Each design's own grid, dense near its own peaks, is part of the rows: none of its points is lost.
        # (A mode damped past about 0.5 has its peak well below f_n, or none: there is no f_n to resolve.)
        modes = vm.modes(design.vehicle, design.suspension)
        for f_n in modes.natural_freq_hz[modes.damping_ratio < 0.5]:
            assert np.min(np.abs(np.log(freq / f_n))) < 0.01, f"no row near {name}'s {f_n:.3f} Hz mode"
        for output, input in shown:
            h = response[output, input]
            zero = round_off_zero(response, output, input)
            magnitude = frame[columns[(name, output, input, "magnitude")][0]].to_numpy()
            phase = frame[columns[(name, output, input, "phase")][0]].to_numpy()
            assert np.all(magnitude[zero] == 0.0) and np.all(phase[zero] == 0.0), (name, output, input)
            np.testing.assert_allclose(magnitude[~zero], np.abs(h)[~zero], rtol=1e-10, err_msg=f"{name} {output}")
            np.testing.assert_allclose(phase[~zero], vm.phase_deg(h)[~zero], rtol=1e-10, atol=1e-9)
            unit = vm.channel_unit(vm.OUTPUT_UNITS[output], vm.MODAL_UNITS[input])
            assert columns[(name, output, input, "magnitude")][1] == unit
            assert columns[(name, output, input, "phase")][1] == "deg"


def test_csv_writes_exact_zeros_as_0():
    # The sedan is laterally symmetric: road heave moves no roll and no warp, to round-off.
    text = full_car_csv(SEDAN)
    frame = table(text)
    for column in ("current:body_roll/heave:magnitude [rad/m]", "current:susp_warp/heave:magnitude [rad/m]"):
        assert (frame[column] == 0.0).all(), column
    data_lines = [line for line in text.splitlines() if not line.startswith("#")][1:]
    assert data_lines and all(",," not in line and not line.endswith(",") for line in data_lines), "a blank cell"
    response = vm.frequency_response(SEDAN.vehicle, SEDAN.suspension, frame["freq_hz"].to_numpy())
    assert np.all(round_off_zero(response, "body_roll", "heave"))


def test_csv_magnitudes_are_linear_and_per_static_load_as_the_view_asks():
    view = View(input_mode="pitch", scale="db", show_phase=True, tire_load_unit="fraction")
    frame = table(full_car_csv(SEDAN, view=view))
    columns = columns_of(frame)
    response = vm.frequency_response(SEDAN.vehicle, SEDAN.suspension, frame["freq_hz"].to_numpy())
    static = vm.static_tire_loads(SEDAN.vehicle)
    for corner in range(1, 5):
        name, unit = columns[("current", f"tire_load_{corner}", "pitch", "magnitude")]
        assert unit == "1/rad"
        expected = np.abs(response[f"tire_load_{corner}", "pitch"]) / static[corner - 1]
        np.testing.assert_allclose(frame[name], expected, rtol=1e-10)
    name, unit = columns[("current", "body_heave", "pitch", "magnitude")]
    assert unit == "m/rad"
    np.testing.assert_allclose(frame[name], np.abs(response["body_heave", "pitch"]), rtol=1e-10)


def header_parameters(text: str) -> list[dict[str, str]]:
    """The header's parameter block, read with the standard library's csv module."""
    lines = [line[2:] for line in text.splitlines() if line.startswith("# ")]
    start = lines.index("design,group,parameter,value,unit,field")
    return list(csv.DictReader(lines[start:]))


def test_csv_header_gives_each_designs_parameters_with_labels_and_units():
    text = full_car_csv(SKYHOOK, SEDAN, ["sedan_warp_damped"])
    rows = header_parameters(text)
    expected = []
    for name, design in (("current", SKYHOOK), ("baseline", SEDAN), ("sedan_warp_damped", WARP_DAMPED)):
        for instance in (design.vehicle, design.rates):
            for spec in vm.parameter_specs(instance):
                expected.append((name, spec.label, getattr(instance, spec.name), spec.unit, spec.name))
    found = [(r["design"], r["parameter"], float(r["value"]), r["unit"], r["field"]) for r in rows]
    assert found == expected, "every parameter of every design, exactly, with its label and unit"
    parsed = read_csv_parameters(text)
    assert list(parsed["value"]) == [value for _d, _l, value, _u, _f in expected]
    assert "stable" in text.splitlines()[1] and "pinned baseline" in text.splitlines()[1]


def test_an_unstable_design_has_no_columns_and_the_header_says_so():
    text = full_car_csv(UNSTABLE, SEDAN)
    frame = table(text)
    assert {key[0] for key in columns_of(frame)} == {"baseline"}
    assert "current (current design; unstable" in text and "no frequency response" in text
    alone = table(full_car_csv(UNSTABLE))
    assert list(alone.columns) == ["freq_hz"] and alone.empty


def test_quarter_car_csv_compares_its_own_designs():
    state = quarter_controls(QUARTER_SKYHOOK, baseline=QUARTER_50, overlays=["quarter_car_25"], band=(-0.5, 1.5))
    download = downloads.download_quarter_csv(1, *state)
    assert download["filename"].endswith(".csv") and download["type"] == "text/csv"
    text = download["content"]
    frame = table(text)
    columns = columns_of(frame)
    freq = frame["freq_hz"].to_numpy()
    assert freq[0] == pytest.approx(10**-0.5) and freq[-1] == pytest.approx(10**1.5)
    units = {"body_heave": "m/m", "tire_load": "N/m", "susp_travel": "m/m"}
    for name, car in (("current", QUARTER_SKYHOOK), ("baseline", QUARTER_50), ("quarter_car_25", QUARTER_25)):
        response = vm.quarter_car_response(car, freq)
        for output, unit in units.items():
            column, found_unit = columns[(name, output, "road", "magnitude")]
            assert found_unit == unit
            np.testing.assert_allclose(frame[column], np.abs(response[output, "road"]), rtol=1e-10)
            phase = frame[columns[(name, output, "road", "phase")][0]]
            np.testing.assert_allclose(phase, vm.phase_deg(response[output, "road"]), rtol=1e-10, atol=1e-9)
    rows = header_parameters(text)
    assert [(r["design"], r["parameter"], float(r["value"]), r["unit"]) for r in rows[:6]] == [
        ("current", spec.label, getattr(QUARTER_SKYHOOK, spec.name), spec.unit)
        for spec in vm.parameter_specs(vm.QuarterCar)
    ]


# --- HTML report ----------------------------------------------------------------------------


class Tables(HTMLParser):
    """The tables of an HTML text, each a list of rows of cell texts, with the heading before it."""

    def __init__(self, text: str):
        super().__init__()
        self.tables: list[tuple[str, list[list[str]]]] = []
        self._heading, self._text, self._cell = "", "", None
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        if tag in ("h2", "h3"):
            self._text = ""
        elif tag == "table":
            self.tables.append((self._heading, []))
        elif tag == "tr":
            self.tables[-1][1].append([])
        elif tag in ("td", "th"):
            self._cell = ""

    def handle_endtag(self, tag):
        if tag in ("h2", "h3"):
            self._heading = self._text
        elif tag in ("td", "th"):
            self.tables[-1][1][-1].append(self._cell)
            self._cell = None

    def handle_data(self, data):
        self._text += data
        if self._cell is not None:
            self._cell += data


def tables_under(report: str, heading: str) -> list[list[list[str]]]:
    return [rows for title, rows in Tables(report).tables if title == heading]


def text_of(report: str) -> str:
    """The report without its scripts and tags: what a reader sees as text."""
    return html.unescape(re.sub(r"<script\b.*?</script>|<[^>]+>", " ", report, flags=re.DOTALL))


ROAD = ("B", 60.0, "full")


@functools.cache
def report_of(design=SKYHOOK, baseline=SEDAN, quarter=(QUARTER_25, QUARTER_50), road=ROAD, overlays=()) -> str:
    car, quarter_baseline = quarter
    download = downloads.download_report(
        1,
        design.to_dict(),
        baseline.to_dict() if baseline else None,
        list(overlays),
        *view_controls(View(show_phase=True)),
        *road,
        *quarter_controls(car, quarter_baseline, overlays=["quarter_car_skyhook"], scale="db"),
    )
    assert download["filename"].endswith(".html") and download["type"] == "text/html"
    return download["content"]


def test_report_is_one_self_contained_html_file_with_every_figure():
    report = report_of()
    assert report.lstrip().lower().startswith("<!doctype html>")
    assert report.rstrip().endswith("</html>")
    assert report.count(get_plotlyjs()) == 1, "plotly.js inline, once"
    tags = re.findall(r"<(?:script|link|img|iframe)\b[^>]*>", report, flags=re.IGNORECASE)
    assert not [tag for tag in tags if re.search(r"\b(?:src|href)\s*=", tag, flags=re.IGNORECASE)], tags
    assert report.count("Plotly.newPlot(") == 5 + 1, "the five full-car figures and the quarter car's"
    for title in ("Body motion due to road heave", "Tire load transfer", "Quarter car: response to road displacement"):
        assert title in report


def scorecard_cells(report: str) -> dict[str, list[str]]:
    (rows,) = tables_under(report, "Road and comfort")
    assert rows[0] == ["r.m.s. on this road", "current", "baseline", "unit"]
    return {row[0]: row[1:] for row in rows[1:]}


def test_report_holds_the_road_scorecard_of_the_design_and_the_baseline():
    road = vm.Road.iso8608(ROAD[0], speed=ROAD[1] / 3.6, coherence=ROAD[2])
    now = vm.ride_metrics(SKYHOOK.vehicle, SKYHOOK.suspension, road)
    base = vm.ride_metrics(SEDAN.vehicle, SEDAN.suspension, road)
    report = report_of()
    assert "class B road at 60 km/h" in report and "full" in report
    cells = scorecard_cells(report)
    assert cells["ISO 2631-1 comfort"][:2] == [now.comfort, base.comfort]
    shown = {"Driver acceleration, W_k weighted (a_w)": (now.weighted_accel_rms, base.weighted_accel_rms)}
    for k, corner in enumerate(vm.CORNER_NAMES):
        shown[f"Dynamic load coefficient {corner}"] = (
            now.dynamic_load_coefficient[k],
            base.dynamic_load_coefficient[k],
        )
    for label, (value_now, value_base) in shown.items():
        assert float(cells[label][0]) == pytest.approx(value_now, rel=5e-3), label  # shown to 3 digits
        assert float(cells[label][1]) == pytest.approx(value_base, rel=5e-3), label
    assert now.weighted_accel_rms < base.weighted_accel_rms  # skyhook: what sets the two apart


def test_report_says_why_it_has_no_road_results():
    report = report_of(road=("C", None, "isotropic"))
    assert "No road results: the road tab's speed box is empty." in text_of(report)
    assert not tables_under(report, "Road and comfort")


def test_report_says_why_it_has_no_quarter_car():
    state = quarter_controls()
    state[0] = [None if i["name"] == "damping" else value for i, value in zip(QUARTER_IDS, state[0], strict=True)]
    download = downloads.download_report(1, SEDAN.to_dict(), None, [], *view_controls(View()), *ROAD, *state)
    text = text_of(download["content"])
    assert "No quarter-car results: the quarter-car tab's settings are not applied" in text
    assert "Relative damper c" in text, "the message names the box in the user's terms"
    assert "Road and comfort" in text and "Frequency responses" in text, "the rest of the report is there"


def test_report_holds_the_quarter_car_its_modes_and_its_baseline():
    report = report_of()
    (parameters,) = tables_under(report, "Quarter-car parameters")
    assert parameters[0] == ["parameter", "current", "baseline", "unit"]
    for row, spec in zip(parameters[1:], vm.parameter_specs(vm.QuarterCar), strict=True):
        assert row[0] == spec.label and row[3] == spec.unit
        assert float(row[1]) == pytest.approx(getattr(QUARTER_25, spec.name), rel=1e-5)
        assert float(row[2]) == pytest.approx(getattr(QUARTER_50, spec.name), rel=1e-5)
    _full_car_modes, quarter_modes = tables_under(report, "Natural modes")
    modes = vm.quarter_car_modes(QUARTER_25)
    assert [row[0] for row in quarter_modes[1:]] == list(modes["name"])
    natural = quarter_modes[0].index("natural [Hz]")
    for row, f_n in zip(quarter_modes[1:], modes["natural_freq_hz"], strict=True):
        assert float(row[natural]) == pytest.approx(f_n, abs=5e-4)
    text = text_of(report)
    assert "preset quarter_car_50 as loaded" in text and "Relative damper c" in text
    assert "Overlaid presets: quarter_car_skyhook" in text
    names = report.replace("\\u002f", "/")  # as plotly's JSON writes a slash
    assert '"body / road (baseline)"' in names and '"body / road (quarter_car_skyhook)"' in names


def test_report_labels_its_tables_as_the_page_does():
    report = report_of()
    text = text_of(report)
    field_names = {"damped_freq_hz", "natural_freq_hz", "damping_ratio", "energy_share", "overdamped"}
    for instance in (SEDAN.vehicle, SEDAN.rates, QUARTER_25):
        field_names |= {f.name for f in dataclasses.fields(instance) if "_" in f.name}  # not "damping"
    leaked = sorted(name for name in field_names if re.search(rf"\b{name}\b", text))
    assert not leaked, f"raw field names in the report: {leaked}"
    full_car_modes, _quarter = tables_under(report, "Natural modes")
    assert full_car_modes[0][:5] == ["mode", "damped [Hz]", "natural [Hz]", "ζ [-]", "energy share"]
    modes = vm.modes(SKYHOOK.vehicle, SKYHOOK.suspension)
    assert [row[0] for row in full_car_modes[1:]] == list(modes["name"])
    for title, instance in (("Vehicle", SKYHOOK.vehicle), ("Modal suspension rates", SKYHOOK.rates)):
        (rows,) = tables_under(report, title)
        assert [(row[0], row[-1]) for row in rows[1:]] == [(s.label, s.unit) for s in vm.parameter_specs(instance)]
        assert [float(row[1]) for row in rows[1:]] == pytest.approx(list(dataclasses.asdict(instance).values()))


def test_report_names_the_baseline_or_says_there_is_none():
    text = text_of(report_of())
    assert "Baseline: the design pinned on the page (preset sedan as loaded)" in text
    heave_absolute = SKYHOOK.rates.heave_absolute_damping
    assert f"Absolute heave damping 0 → {heave_absolute:g} N s/m" in text
    report = report_of(baseline=None, quarter=(QUARTER_25, None), overlays=("sedan_warp_damped",))
    alone = text_of(report)
    assert alone.count("No baseline is pinned") == 2, "neither the full car nor the quarter car has one"
    assert "Overlaid presets: sedan_warp_damped" in alone
    (vehicle,) = tables_under(report, "Vehicle")
    assert vehicle[0] == ["parameter", "current", "unit"]
    ride = vm.ride_frequencies(SKYHOOK.vehicle, SKYHOOK.suspension)
    assert f"Front ride {ride.front_hz:.2f} Hz" in alone and f"rear ride {ride.rear_hz:.2f} Hz" in alone


def test_report_of_an_unstable_design_says_so():
    report = report_of(design=UNSTABLE)
    assert "Design: unstable" in report
    assert "No road response" in report
    assert report.count(get_plotlyjs()) == 1
