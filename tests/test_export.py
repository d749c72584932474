"""What a user takes away (components.export): the tidy CSV of the curves shown, and the
self-contained HTML report."""

from __future__ import annotations

import dataclasses
import functools
import io
import re

import numpy as np
import pandas as pd
import pytest
from plotly.offline import get_plotlyjs

import vehicle_model as vm
from components.design import DEFAULT_DESIGN, Design, View
from components.export import CSV_COLUMNS, curves_frame, html_report
from components.figures import FIGURE_GROUPS, bode_figure, figure_spec
from components.layout import design_curves
from components.results import full_car_results

SEDAN = DEFAULT_DESIGN
SKYHOOK = Design.from_preset(vm.presets["sedan_skyhook"])
UNSTABLE = Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_absolute_damping=-20000.0))


def curves_of(design: Design, view: View):
    return design_curves(design, view)


def frame_of(view: View, designs: dict[str, Design]) -> pd.DataFrame:
    specs = [figure_spec(group, view) for group in FIGURE_GROUPS]
    return curves_frame(specs, view, [(name, curves_of(design, view)) for name, design in designs.items()])


def is_exact_zero(output: str, input: str) -> bool:
    """Heave/pitch and roll/warp do not excite each other in a laterally symmetric car."""
    if not output.startswith(("body_", "susp_")):
        return False
    return (output.split("_")[1] in ("heave", "pitch")) != (input in ("heave", "pitch"))


SHOWN = {  # (figure, output, input) of every curve, for the heave and the roll input
    "heave": {
        ("body", "body_heave", "heave"),
        ("body", "body_pitch", "heave"),
        ("body", "body_roll", "heave"),
        ("driver", "driver_accel", "heave"),
        *{("suspension", f"susp_{k}", "heave") for k in vm.MODAL_NAMES},
        ("transfer", "fore_aft_transfer", "heave"),
        ("transfer", "fore_aft_transfer", "pitch"),
        ("transfer", "lltd", "roll"),
        ("transfer", "lltd", "warp"),
        *{("tires", f"tire_load_{i}", "heave") for i in range(1, 5)},
    },
}
SHOWN["roll"] = {(f, o, "roll" if f != "transfer" else i) for f, o, i in SHOWN["heave"]}


@pytest.mark.parametrize("view", [View(), View(input_mode="roll", show_phase=True)], ids=["heave", "roll-phase"])
def test_csv_frame_holds_every_curve_shown_with_the_librarys_numbers(view):
    frame = frame_of(view, {"current": SKYHOOK})
    assert list(frame.columns) == CSV_COLUMNS
    channels = set(frame[["figure", "output", "input"]].itertuples(index=False, name=None))
    assert channels == SHOWN[view.input_mode]
    quantities = {"magnitude", "phase"} if view.show_phase else {"magnitude"}
    assert set(frame["quantity"]) == quantities
    for (figure, output, input, quantity), rows in frame.groupby(["figure", "output", "input", "quantity"]):
        freq = rows["freq_hz"].to_numpy()
        assert np.all(np.diff(freq) > 0) and freq[0] == pytest.approx(0.1) and freq[-1] == pytest.approx(100.0)
        h = vm.frequency_response(SKYHOOK.vehicle, SKYHOOK.suspension, freq)[output, input]
        expected_unit = (
            "deg" if quantity == "phase" else vm.channel_unit(vm.OUTPUT_UNITS[output], vm.MODAL_UNITS[input])
        )
        assert set(rows["unit"]) == {expected_unit}, (figure, output, input)
        values = rows["value"].to_numpy()
        if is_exact_zero(output, input):
            assert np.all(np.isnan(values)), (output, input)
            continue
        expected = vm.phase_deg(h) if quantity == "phase" else np.abs(h)
        np.testing.assert_allclose(values, expected, rtol=1e-10, err_msg=f"{figure} {output}/{input} {quantity}")


def test_csv_frame_in_db_and_per_static_load():
    view = View(input_mode="pitch", scale="db", tire_load_unit="fraction")
    frame = frame_of(view, {"current": SEDAN})
    static = vm.static_tire_loads(SEDAN.vehicle)
    for corner in range(1, 5):
        rows = frame[frame["output"] == f"tire_load_{corner}"]
        h = vm.frequency_response(SEDAN.vehicle, SEDAN.suspension, rows["freq_hz"].to_numpy())[
            f"tire_load_{corner}", "pitch"
        ]
        np.testing.assert_allclose(rows["value"], 20 * np.log10(np.abs(h) / static[corner - 1]), rtol=1e-10)
        assert set(rows["unit"]) == {"dB re 1 1/rad"}
    heave = frame[(frame["output"] == "body_heave")]
    assert set(heave["unit"]) == {"dB re 1 m/rad"}


def test_csv_frame_tells_the_designs_apart():
    view = View()
    frame = frame_of(view, {"current": SKYHOOK, "baseline": SEDAN, "sedan": SEDAN})
    assert list(dict.fromkeys(frame["design"])) == ["current", "baseline", "sedan"]
    for name, design in (("current", SKYHOOK), ("baseline", SEDAN)):
        rows = frame[(frame["design"] == name) & (frame["output"] == "driver_accel")]
        h = vm.frequency_response(design.vehicle, design.suspension, rows["freq_hz"].to_numpy())[
            "driver_accel", "heave"
        ]
        np.testing.assert_allclose(rows["value"], np.abs(h), rtol=1e-10)
    baseline = frame[frame["design"] == "baseline"].reset_index(drop=True)
    overlay = frame[frame["design"] == "sedan"].reset_index(drop=True)
    pd.testing.assert_frame_equal(baseline.drop(columns="design"), overlay.drop(columns="design"))


def test_csv_text_reads_back_to_the_same_numbers():
    frame = frame_of(View(show_phase=True), {"current": SEDAN})
    text = frame.to_csv(index=False)
    assert text.splitlines()[0] == ",".join(CSV_COLUMNS)
    back = pd.read_csv(io.StringIO(text))
    pd.testing.assert_frame_equal(back, frame, check_exact=True)


def test_an_unstable_design_contributes_no_rows():
    view = View()
    frame = frame_of(view, {"current": UNSTABLE, "baseline": SEDAN})
    assert list(frame.columns) == CSV_COLUMNS
    assert set(frame["design"]) == {"baseline"}
    only_unstable = frame_of(view, {"current": UNSTABLE})
    assert only_unstable.empty and list(only_unstable.columns) == CSV_COLUMNS
    assert curves_frame([], view, []).empty


# --- HTML report ---------------------------------------------------------------------------


@functools.cache
def report_and_figures(design: Design = SKYHOOK) -> tuple[str, tuple]:
    view = View(show_phase=True)
    figures = tuple(bode_figure(figure_spec(g, view), view, curves_of(design, view)) for g in FIGURE_GROUPS)
    results = full_car_results(design, view.f_min_hz, view.f_max_hz)
    return html_report(design, results, list(figures)), figures


def test_report_is_one_self_contained_html_file():
    report, _ = report_and_figures()
    assert report.lstrip().lower().startswith("<!doctype html>")
    assert report.rstrip().endswith("</html>")
    assert report.count(get_plotlyjs()) == 1, "plotly.js inline, once"
    tags = re.findall(r"<(?:script|link|img|iframe)\b[^>]*>", report, flags=re.IGNORECASE)
    assert not [tag for tag in tags if re.search(r"\b(?:src|href)\s*=", tag, flags=re.IGNORECASE)], tags


def test_report_holds_every_figure():
    report, figures = report_and_figures()
    assert report.count("Plotly.newPlot(") == len(figures) == len(FIGURE_GROUPS)
    for figure in figures:
        assert figure.layout.title.text in report


def test_report_holds_the_parameter_tables():
    report, _ = report_and_figures()
    for instance in (SKYHOOK.vehicle, SKYHOOK.rates):
        for spec in vm.parameter_specs(instance):
            value = getattr(instance, spec.name)
            row = f"<tr><td>{spec.label}</td><td>{value:.6g}</td><td>{spec.unit}</td></tr>"
            assert row in report, row
    assert "<h2>Vehicle</h2>" in report and "<h2>Modal suspension rates</h2>" in report


def test_report_holds_the_modes_and_ride_figures():
    report, _ = report_and_figures()
    results = full_car_results(SKYHOOK, 0.1, 100.0)
    for name in results.modes["name"]:
        assert f"<td>{name}</td>" in report
    ride = vm.ride_frequencies(SKYHOOK.vehicle, SKYHOOK.suspension)
    assert f"Front ride {ride['front_hz']:.2f} Hz" in report
    assert f"rear ride {ride['rear_hz']:.2f} Hz" in report


def test_report_of_an_unstable_design_says_so():
    view = View()
    results = full_car_results(UNSTABLE, view.f_min_hz, view.f_max_hz)
    figures = [bode_figure(figure_spec(g, view), view, curves_of(UNSTABLE, view)) for g in ("body", "driver")]
    report = html_report(UNSTABLE, results, figures)
    assert "unstable" in report
    assert report.count(get_plotlyjs()) == 1
