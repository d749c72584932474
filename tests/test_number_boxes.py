"""What a typed value becomes (components/page/number_boxes.py) and where sliders stop (page/controls.py)."""

from __future__ import annotations

import dataclasses
import math

import pytest

import vehicle_model as vm
from components.page import ids
from components.page.controls import coupling_bounds, slider_bounds, slider_step
from components.page.design import DEFAULT_DESIGN
from components.page.number_boxes import RefusedValue, apply_typed, number_text, unusual_note

RATES = dataclasses.asdict(DEFAULT_DESIGN.rates)
VEHICLE = dataclasses.asdict(DEFAULT_DESIGN.vehicle)
SPECS = {spec.name: spec for spec in vm.parameter_specs(vm.ModalRates)}


@pytest.mark.parametrize(("text", "value"), [("95123", 95123.0), (" 4321 ", 4321.0), ("1e5", 1e5)])
def test_a_number_is_applied_exactly_as_typed(text, value):
    assert apply_typed(ids.RATE, "heave_damping", text, RATES) == value


def test_zero_damping_is_applied_where_no_coupling_needs_it():
    decoupled = {**RATES, "heave_pitch_damping": 0.0}
    assert apply_typed(ids.RATE, "heave_damping", "0", decoupled) == 0.0
    with pytest.raises(RefusedValue) as refused:
        apply_typed(ids.RATE, "heave_damping", "0", RATES)  # the sedan couples heave and pitch damping
    assert str(refused.value) == (
        "Heave damping = 0 cannot be applied: Heave-pitch coupling damping must lie strictly between -0 and 0 "
        f"N s/rad, the geometric mean of Heave damping and Pitch damping, and it is "
        f"{number_text(RATES['heave_pitch_damping'])}; lower the coupling first"
    )


@pytest.mark.parametrize(
    ("text", "says"),
    [
        ("abc", "Heave damping must be between 0 and 3e10 N s/m; 'abc' is not a number"),
        ("", "Heave damping must be between 0 and 3e10 N s/m; the box is empty"),
        (None, "Heave damping must be between 0 and 3e10 N s/m; the box is empty"),
        ("-1", "Heave damping must be between 0 and 3e10 N s/m; -1 is outside"),
        ("inf", "Heave damping must be between 0 and 3e10 N s/m; 'inf' is not a finite number"),
        ("3.1e10", "Heave damping must be between 0 and 3e10 N s/m; 3.1e10 is outside"),
    ],
)
def test_what_cannot_be_applied_is_refused_in_the_users_terms(text, says):
    with pytest.raises(RefusedValue) as refused:
        apply_typed(ids.RATE, "heave_damping", text, RATES)
    assert str(refused.value) == says


def test_a_stiffness_must_be_above_its_exclusive_bound():
    with pytest.raises(RefusedValue, match=r"^Heave stiffness must be between 0\.02 and 3e11 N/m; 0 is outside$"):
        apply_typed(ids.RATE, "heave_stiffness", "0", RATES)


def test_a_coupling_beyond_the_geometric_mean_of_its_rates_is_refused_with_the_limit():
    limit = math.sqrt(RATES["heave_stiffness"] * RATES["pitch_stiffness"])
    assert apply_typed(ids.RATE, "heave_pitch_stiffness", f"{0.999 * limit}", RATES) == pytest.approx(0.999 * limit)
    with pytest.raises(RefusedValue) as refused:
        apply_typed(ids.RATE, "heave_pitch_stiffness", f"{-limit}", RATES)
    message = str(refused.value)
    assert message.startswith(
        f"Heave-pitch coupling stiffness must lie strictly between -{limit:.6g} and {limit:.6g} N/rad"
    )
    assert "the geometric mean of Heave stiffness and Pitch stiffness" in message


def test_a_rate_that_leaves_a_coupling_too_large_is_refused_naming_the_coupling():
    rates = {**RATES, "heave_pitch_stiffness": 100e3}
    # 100e3^2 / pitch stiffness: below it the heave-pitch block is not positive definite.
    floor = 100e3**2 / rates["pitch_stiffness"]
    with pytest.raises(RefusedValue) as refused:
        apply_typed(ids.RATE, "heave_stiffness", f"{0.9 * floor}", rates)
    assert str(refused.value).startswith(f"Heave stiffness = {number_text(0.9 * floor)} cannot be applied: ")
    assert "Heave-pitch coupling stiffness must lie strictly between" in str(refused.value)
    assert str(refused.value).endswith("and it is 100000; lower the coupling first")


def test_a_seat_off_the_car_is_refused_with_the_label_not_the_field_name():
    with pytest.raises(RefusedValue) as refused:
        apply_typed(ids.VEHICLE, "driver_x", "9", VEHICLE)
    assert "Vehicle.driver_x" not in str(refused.value)
    assert "puts the driver off the car" in str(refused.value)


def test_the_road_speed_is_bounded_by_the_librarys_road():
    assert apply_typed(ids.ROAD, "speed_kmh", "187.5", {"speed_kmh": 90.0}) == 187.5
    high = {spec.name: spec for spec in vm.parameter_specs(vm.Road)}["speed"].high * 3.6
    with pytest.raises(RefusedValue, match=rf"and {high:g} km/h; 700 is outside$"):
        apply_typed(ids.ROAD, "speed_kmh", "700", {"speed_kmh": 90.0})


@pytest.mark.parametrize(("value", "text"), [(3e10, "3e10"), (0.5, "0.5"), (2.5e-5, "2.5e-5"), (95123.0, "95123")])
def test_numbers_in_messages_read_as_typed(value, text):
    assert number_text(value) == text


def test_a_widened_slider_ends_on_its_grid_and_inside_the_physical_range():
    spec = SPECS["heave_stiffness"]
    step = slider_step(spec)
    low, high = slider_bounds(spec, 5_000_123.0)
    assert low == spec.slider_min and high >= 5_000_123.0 and high % step == 0 and high - step < 5_000_123.0
    low, high = slider_bounds(spec, 1234.0)  # below the range: the grid's 0 is not allowed, the value is
    assert (low, high) == (1234.0, spec.slider_max)
    damping = SPECS["heave_damping"]
    assert slider_bounds(damping, 45_678.0) == (0.0, 45_800.0)  # steps of 200


def test_coupling_sliders_stop_at_zero():
    limit = math.sqrt(RATES["heave_stiffness"] * RATES["pitch_stiffness"])
    step = slider_step(SPECS["heave_pitch_stiffness"])
    low, high = coupling_bounds(limit, step)
    assert low == -high and high <= 0.995 * limit < high + step
    assert (0 - low) / step == pytest.approx(round((0 - low) / step), abs=1e-9), "zero is not a step"
    assert coupling_bounds(0.5 * step, step) == pytest.approx((-0.995 * 0.5 * step, 0.995 * 0.5 * step))


def test_a_value_far_outside_real_cars_is_applied_with_a_note_naming_the_likely_slip():
    assert unusual_note(ids.VEHICLE, "half_track_front", 0.72) == ""
    note = unusual_note(ids.VEHICLE, "half_track_front", 720.0)
    assert note.startswith("Applied, but Front half track = 720 m is far outside the usual range of real cars")
    assert "mm" in note
