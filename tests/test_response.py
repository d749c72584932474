"""The FrequencyResponse result: indexing, units, magnitudes and phases derived in one place,
and the DataFrame export."""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference import quarter_car_by_hand

import vehicle_model as vm

FREQ = np.logspace(-1, 2, 200)


def test_shape_and_indexing(sedan, sedan_passive):
    fr = vm.frequency_response(sedan, sedan_passive, FREQ)
    assert fr.values.shape == (FREQ.size, 22, 4)  # 18 channels of the body, tires and transfer, 4 actuator forces
    assert fr["body_pitch", "heave"].shape == (FREQ.size,)
    assert_allclose(fr.freq_hz, FREQ)
    assert fr.inputs == ("heave", "pitch", "roll", "warp")


@pytest.mark.parametrize(
    ("out", "road", "unit"),
    [
        ("body_heave", "heave", "m/m"),
        ("body_pitch", "heave", "rad/m"),
        ("body_heave", "pitch", "m/rad"),
        ("tire_load_1", "pitch", "N/rad"),
        ("driver_accel", "heave", "(m/s^2)/m"),
        ("lltd", "warp", "N/rad"),
    ],
)
def test_channel_units(sedan, sedan_passive, out, road, unit):
    assert vm.frequency_response(sedan, sedan_passive, [1.0]).unit(out, road) == unit


def test_magnitude_and_phase_of_the_quarter_car():
    car = vm.presets["quarter_car_25"].quarter_car
    fr = vm.quarter_car_response(car, FREQ)
    ref = quarter_car_by_hand(1400.0, 140.0, 80e3, car.damping, 0.0, 3200e3, FREQ)["body"]
    assert_allclose(fr.magnitude("body_heave", "road"), np.abs(ref), rtol=1e-9)
    assert_allclose(fr.magnitude_db("body_heave", "road"), 20 * np.log10(np.abs(ref)), rtol=0, atol=1e-7)
    phase = fr.phase_deg("body_heave", "road")
    # continuous from 0 at DC, through -90 near the body resonance, to about -270 far above
    # wheel hop (numerator ~ c s, denominator ~ M m s^4): unwrapped, never jumping by 360
    assert abs(phase[0]) < 5
    assert np.all(np.abs(np.diff(phase)) < 90)
    assert -290 < phase[-1] < -250
    assert_allclose(np.cos(np.radians(phase)), np.cos(np.angle(ref)), atol=1e-9)


def test_to_frame(sedan, sedan_passive):
    freq = [0.5, 1.0, 5.0]
    fr = vm.frequency_response(sedan, sedan_passive, freq)
    frame = fr.to_frame()
    assert len(frame) == 3
    assert_allclose(frame["freq_hz"], freq)
    assert frame.shape[1] == 1 + 3 * 22 * 4  # magnitude, magnitude_db and phase_deg of each pair
    assert_allclose(frame["body_pitch/heave magnitude"], np.abs(fr["body_pitch", "heave"]))
    assert_allclose(frame["tire_load_3/roll phase_deg"], fr.phase_deg("tire_load_3", "roll"))
    assert frame.attrs["units"]["body_pitch/heave magnitude"] == "rad/m"
    assert frame.attrs["units"]["body_pitch/heave phase_deg"] == "deg"


def test_magnitude_db_and_phase_helpers():
    assert_allclose(vm.magnitude_db(np.array([10.0, 0.1, 1j])), [20.0, -20.0, 0.0])
    assert np.isfinite(vm.magnitude_db(np.array([0.0]))[0])
    assert_allclose(vm.phase_deg(np.exp(1j * np.radians([170.0, -170.0, -150.0]))), [170.0, 190.0, 210.0])


def test_suspensions_compare_and_hash_by_value(sedan):
    first = vm.Suspension.from_corners(
        sedan, wheel_rate_front=22e3, wheel_rate_rear=25e3, damping_front=1800.0, damping_rear=1700.0
    )
    second = vm.Suspension.from_corners(
        sedan, wheel_rate_front=22e3, wheel_rate_rear=25e3, damping_front=1800.0, damping_rear=1700.0
    )
    other = vm.Suspension.from_corners(
        sedan, wheel_rate_front=23e3, wheel_rate_rear=25e3, damping_front=1800.0, damping_rear=1700.0
    )
    assert first == second and hash(first) == hash(second)
    assert first != other
    with pytest.raises(ValueError):
        first.stiffness[0, 0] = 1.0  # read-only


def test_the_wide_and_the_long_frame_hold_the_same_quantities_and_numbers():
    car = vm.presets["sedan"]
    fr = vm.frequency_response(car.vehicle, car.suspension, [0.5, 2.0, 12.0])
    wide, long = fr.to_frame(), fr.to_frame("long")
    assert {column.split(" ")[-1] for column in wide.columns if column != "freq_hz"} == set(long["quantity"])
    for quantity in ("magnitude", "magnitude_db", "phase_deg"):
        rows = long[(long.output == "tire_load_2") & (long.input == "roll") & (long.quantity == quantity)]
        assert_allclose(wide[f"tire_load_2/roll {quantity}"], rows["value"])
        assert wide.attrs["units"][f"tire_load_2/roll {quantity}"] == rows["unit"].iloc[0]
    assert_allclose(wide["tire_load_2/roll magnitude_db"], 20 * np.log10(np.abs(fr["tire_load_2", "roll"])))
