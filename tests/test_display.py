"""Results present themselves compactly: bounded reprs with the headline numbers, a modes table
that prints what a person reads first, the tidy frame, the optional plotting module."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import vehicle_model as vm
from vehicle_model import plotting
from vehicle_model.display import mode_cells
from vehicle_model.modes import MODE_SUMMARY_COLUMNS

SEDAN = vm.presets["sedan"]
ROAD = vm.Road.iso8608("C", speed_kmh=90.0)
FREQ = np.geomspace(0.1, 100, 400)
MAX_LINES, MAX_CHARS = 12, 1200
ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def results():
    veh, susp = SEDAN.vehicle, SEDAN.suspension
    metrics = vm.ride_metrics(veh, susp, ROAD)
    return {
        "frequency response": vm.frequency_response(veh, susp, FREQ),
        "ride metrics": metrics,
        "road response": metrics.response,
        "state space": vm.state_space(veh, susp),
        "tradeoff sweep": vm.tradeoff_sweep(
            veh, susp.to_modal_rates(), "heave_absolute_damping", np.linspace(0, 30e3, 21), ROAD
        ),
        "modes": vm.modes(veh, susp),
        "quarter-car modes": vm.quarter_car_modes(vm.presets["quarter_car_25"].quarter_car),
    }


@pytest.mark.parametrize(
    "name",
    [
        "frequency response",
        "ride metrics",
        "road response",
        "state space",
        "tradeoff sweep",
        "modes",
        "quarter-car modes",
    ],
)
def test_a_repr_is_bounded_and_shows_no_raw_array(results, name):
    text = repr(results[name])
    assert len(text.splitlines()) <= MAX_LINES, text
    assert len(text) <= MAX_CHARS, text
    assert "array(" not in text and "[[" not in text and "e-0" not in text.split("\n")[0], text


def test_frequency_response_repr_says_shape_and_channels(results):
    text = repr(results["frequency response"])
    n_out = len(vm.OUTPUT_NAMES)
    assert text.startswith(f"FrequencyResponse: 400 frequencies, 0.1-100 Hz, {n_out} outputs x 4 inputs")
    assert f"(400, {n_out}, 4)" in text and "heave, pitch, roll, warp" in text and "body_heave" in text


def test_ride_metrics_repr_has_the_headline_numbers(results):
    metrics = results["ride metrics"]
    text = repr(metrics)
    assert f"a_w = {metrics.weighted_accel_rms:.4g} m/s^2 ({metrics.comfort})" in text
    assert ", ".join(f"{dlc:.3g}" for dlc in metrics.dynamic_load_coefficient) in text
    assert "class C" in text and "90 km/h" in text
    assert f"{metrics.body_heave_rms * 1e3:.3g} mm" in text


def test_ride_metrics_shows_its_scorecard_in_a_notebook(results):
    metrics = results["ride metrics"]
    page = metrics._repr_html_()
    for label in metrics.scorecard().label:
        assert label in page
    assert page.count("<tr") >= len(metrics.scorecard())


def test_road_response_and_state_space_reprs(results):
    response = results["road response"]
    assert f"{response.rms('driver_accel_weighted'):.4g} m/s^2" in repr(response)
    assert f"PSDs of {len(vm.ROAD_RESPONSE_CHANNELS)} channels" in repr(response)
    text = repr(results["state space"])
    assert text.startswith(f"StateSpace 'sedan': 14 states, 4 inputs, {len(vm.OUTPUT_NAMES)} outputs")
    assert "stable" in text


def test_tradeoff_repr_names_the_best_values(results):
    sweep = results["tradeoff sweep"]
    text = repr(sweep)
    best = int(np.argmin(sweep.weighted_accel_rms))
    assert f"{sweep.weighted_accel_rms[best]:.4g} m/s^2 at {sweep.values[best]:.4g} N s/m" in text
    assert f"{sweep.values.size} of {sweep.values.size} values" in text
    page = sweep._repr_html_()
    assert page.count("<tr") >= sweep.values.size and "weighted_accel_rms" in page


def test_modes_table_prints_the_headline_columns_and_keeps_the_shapes(results):
    table = results["modes"]
    printed = repr(table).splitlines()
    assert printed[0].split() == list(MODE_SUMMARY_COLUMNS)
    assert [line.split()[0] for line in printed[1:8]] == [name.split()[0] for name in table.name]
    assert "body_heave" not in printed[0] and ".shapes" in printed[-1]
    # Every column is still there; the shapes are the same numbers by mode name.
    for column in ("overdamped", "eigenvalues", "body_heave", "wheel_warp"):
        assert column in table.columns
    shapes = table.shapes
    assert shapes.shape == (7, 7) and shapes.index.tolist() == table.name.tolist()
    np.testing.assert_array_equal(shapes["body_pitch"].to_numpy(), table["body_pitch"].to_numpy())
    assert type(table.sort_values("damping_ratio")) is pd.DataFrame, "a derived frame prints in full"
    page = table._repr_html_()
    assert "body pitch" in page and "wheel_warp" in page.split("</table>")[-1]


def test_tidy_frame_holds_every_channel_once_with_its_unit(results):
    fr = results["frequency response"]
    tidy = fr.to_frame("long")
    n_freq, n_out, n_in = fr.values.shape
    assert list(tidy.columns) == ["freq_hz", "output", "input", "quantity", "value", "unit"]
    assert len(tidy) == 3 * n_freq * n_out * n_in
    for output, input in (("body_pitch", "heave"), ("tire_load_3", "warp"), ("driver_accel", "roll")):
        rows = tidy[(tidy.output == output) & (tidy.input == input)]
        h = fr[output, input]
        magnitude = rows[rows.quantity == "magnitude"]
        np.testing.assert_array_equal(magnitude.freq_hz.to_numpy(), fr.freq_hz)
        np.testing.assert_allclose(magnitude.value.to_numpy(), np.hypot(h.real, h.imag), rtol=1e-15)
        np.testing.assert_allclose(rows[rows.quantity == "magnitude_db"].value, 20 * np.log10(np.abs(h)), rtol=1e-12)
        np.testing.assert_allclose(rows[rows.quantity == "phase_deg"].value, np.degrees(np.unwrap(np.angle(h))))
        assert set(magnitude.unit) == {fr.unit(output, input)}
        assert set(rows[rows.quantity == "phase_deg"].unit) == {"deg"}


def test_tidy_and_wide_frames_agree(results):
    fr = results["frequency response"]
    wide, tidy = fr.to_frame(), fr.to_frame("long")
    assert wide.shape == (400, 1 + 3 * len(vm.OUTPUT_NAMES) * 4)
    magnitude = tidy[tidy.quantity == "magnitude"].pivot_table(
        index="freq_hz", columns=["output", "input"], values="value"
    )
    for output, input in (("body_heave", "heave"), ("lltd", "roll")):
        np.testing.assert_array_equal(magnitude[output, input].to_numpy(), wide[f"{output}/{input} magnitude"])


def test_an_unknown_frame_form_is_refused(results):
    with pytest.raises(ValueError, match=r"'tall'.*'wide', 'long'"):
        results["frequency response"].to_frame("tall")


def test_tidy_frame_goes_into_plotly_express(results):
    import plotly.express as px

    tidy = results["frequency response"].to_frame("long")
    body = tidy[(tidy.input == "heave") & (tidy.quantity == "magnitude") & tidy.output.str.startswith("body_")]
    figure = px.line(body, x="freq_hz", y="value", color="output", log_x=True, log_y=True)
    assert sorted(trace.name for trace in figure.data) == ["body_heave", "body_pitch", "body_roll"]


def test_bode_plot_draws_the_chosen_channels(results):
    fr = results["frequency response"]
    figure = plotting.bode(fr, [("body_heave", "heave"), ("body_pitch", "heave")])
    magnitudes = [trace for trace in figure.data if trace.showlegend is not False]
    assert [trace.name for trace in magnitudes] == ["body_heave/heave [m/m]", "body_pitch/heave [rad/m]"]
    np.testing.assert_allclose(magnitudes[1].y, np.abs(fr["body_pitch", "heave"]))
    assert len(figure.data) == 4 and figure.layout.xaxis.type == "log" and figure.layout.yaxis.type == "log"
    single = plotting.bode(fr, ("driver_accel", "heave"), db=True, phase=False)
    assert len(single.data) == 1 and single.layout.yaxis.title.text == "dB re 1 (m/s^2)/m"
    np.testing.assert_allclose(single.data[0].y, 20 * np.log10(np.abs(fr["driver_accel", "heave"])))
    with pytest.raises(KeyError, match="unknown output 'body_yaw'"):
        plotting.bode(fr, ("body_yaw", "heave"))


def test_modes_table_figure_is_the_apps_table(results):
    table = results["modes"]
    figure = plotting.modes_table(table)
    header, cells = figure.data[0].header.values, figure.data[0].cells.values
    assert header[:5] == ("mode", "damped [Hz]", "natural [Hz]", "ζ [-]", "energy share")
    assert list(cells[0]) == table.name.tolist()
    assert list(cells[2]) == [f"{hz:.3f}" for hz in table.natural_freq_hz]
    assert cells[header.index("body_heave")][0] == "+1.000"  # body heave's own coordinate, scaled to 1


def test_the_core_imports_no_plotting_app_or_control_library():
    code = (
        "import sys, vehicle_model, vehicle_model.plotting; "
        "print(sorted(m for m in ('plotly', 'dash', 'control') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "[]"


def test_summary_helpers_format_what_a_result_reports():
    from vehicle_model.display import name_list, quantity, sample_range, summary

    assert sample_range(np.linspace(0, 10, 2001), "s") == "2001 samples, 0-10 s"
    assert name_list([f"c{i}" for i in range(17)]) == "c0, c1, c2, c3, c4, ..., c16 (17)"
    assert quantity(0.812345, "m/s^2") == "0.8123 m/s^2" and quantity(0.25, "-") == "0.25"
    text = summary("Thing", "3 values", [("a", "1"), ("longer", "2")])
    assert text == "Thing: 3 values\n  a:      1\n  longer: 2"


def test_an_undamped_mode_reads_zeta_zero_without_a_sign():
    """Without dampers the quarter car's modes are undamped: ζ = 0 exactly, which the eigen
    solver gives as about ±1e-16; the table shows 0.000 for both."""
    car = dataclasses.replace(vm.presets["quarter_car_25"].quarter_car, damping=0.0, absolute_damping=0.0)
    _, rows = mode_cells(vm.quarter_car_modes(car), ())
    assert [row[3] for row in rows] == ["0.000", "0.000"]


def test_every_small_result_is_a_named_object_with_a_summary_and_a_notebook_table():
    car = vm.presets["sedan"]
    loads = vm.static_tire_loads(car.vehicle)
    results = [loads, vm.pitch_and_bounce_centres(car.vehicle, car.suspension)]
    results.append(vm.ride_frequencies(car.vehicle, car.suspension))
    bump = vm.simulate(car.vehicle, car.suspension, vm.CosineBump(), 8.0, duration_s=2.0)
    results.append(vm.event_metrics(bump))
    for result in results:
        name = type(result).__name__
        assert repr(result).startswith(f"{name}: ") and len(repr(result).splitlines()) <= 8, name
        assert "<table" in result._repr_html_(), name
    # the static loads, independently: the weight shared by the axles as the CG divides the wheelbase
    v, g = car.vehicle, vm.STANDARD_GRAVITY
    front_share = v.cg_to_rear / v.wheelbase
    assert loads.front == pytest.approx(v.sprung_mass * g * front_share / 2 + v.unsprung_mass_front * g)
    assert loads.total == pytest.approx((v.sprung_mass + 2 * v.unsprung_mass_front + 2 * v.unsprung_mass_rear) * g)
    assert np.array(loads).tolist() == [loads.front, loads.front, loads.rear, loads.rear] == list(loads)


def test_every_result_has_a_notebook_table():
    car = vm.presets["sedan_skyhook"]
    road = vm.Road.iso8608("C", speed=20.0)
    bump = vm.simulate(car.vehicle, car.suspension, vm.CosineBump(), 8.0, duration_s=1.0, sample_rate_hz=200.0)
    results = [
        vm.frequency_response(car.vehicle, car.suspension, [1.0, 10.0]),
        vm.road_response(car.vehicle, car.suspension, road),
        vm.state_space(car.vehicle, car.suspension),
        bump,
        vm.simulated_ride_metrics(car.vehicle, car.suspension, road, record_s=1.0, settle_s=0.5, sample_rate_hz=200.0),
        vm.modes(car.vehicle, car.suspension),
        vm.ride_metrics(car.vehicle, car.suspension, road),
        vm.full_car_presets,
        car,
    ]
    for result in results:
        assert "<table" in result._repr_html_(), type(result).__name__
