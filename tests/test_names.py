"""One naming rule (docs/model-conventions.md, "Names"), per-corner results as arrays, and the
old names still working for a release, each with a DeprecationWarning."""

from __future__ import annotations

import dataclasses
import io
import re

import numpy as np
import pytest

import vehicle_model as vm

CAR = vm.presets["sedan_skyhook"]
ROAD = vm.Road.iso8608("C", speed=25.0)

SUFFIX_OUTSIDE_THE_RULE = re.compile(r"_(m|mm|m2|m3|N|Nm|Nspm|Npm|kg|W|mps|rad)$")
"""A unit suffix the rule does not allow: only times (_s), frequencies (_hz), rates (_per_s)
and units other than SI (_kmh, _deg, _db, _mm ...) are named; `_mm` would be one of those, but
no field is in mm."""


@pytest.fixture(scope="module")
def event() -> vm.EventMetrics:
    bump = vm.CosineBump(height=0.05, length=0.5, side="left")
    return vm.event_metrics(vm.simulate(CAR.vehicle, CAR.suspension, bump, 30 / 3.6, duration_s=3.0))


@pytest.fixture(scope="module")
def ride() -> vm.RideMetrics:
    return vm.ride_metrics(CAR.vehicle, CAR.suspension, ROAD)


def _public_dataclasses() -> list[type]:
    return [obj for name in vm.__all__ if dataclasses.is_dataclass(obj := getattr(vm, name)) and isinstance(obj, type)]


def test_no_field_of_the_library_carries_a_unit_suffix_the_rule_does_not_allow():
    offenders = [
        f"{cls.__name__}.{field.name}"
        for cls in _public_dataclasses()
        for field in dataclasses.fields(cls)
        if SUFFIX_OUTSIDE_THE_RULE.search(field.name)
    ]
    assert offenders == []


def test_a_statistic_comes_last_in_every_field_name():
    offenders = [
        f"{cls.__name__}.{field.name}"
        for cls in _public_dataclasses()
        for field in dataclasses.fields(cls)
        if re.match(r"(peak|mean|rms)_", field.name)
    ]
    assert offenders == []


def test_the_same_quantity_has_the_same_name_on_a_road_and_on_an_event(event, ride):
    for name in ("driver_accel_rms", "weighted_accel_rms", "actuator_force_rms", "actuator_power_mean"):
        assert hasattr(event, name) and hasattr(ride, name), name
    assert event.actuator_power_total_mean == pytest.approx(float(np.sum(event.actuator_power_mean)))
    assert ride.actuator_power_total_mean == pytest.approx(float(np.sum(ride.actuator_power_mean)))


def test_both_summaries_call_the_weighted_acceleration_a_w(event, ride):
    for text in (repr(event), repr(ride), repr(ride.response), "".join(event.extra_measures_reasons)):
        assert not re.search(r"\baw\b", text), text
    assert "a_w" in repr(event) and "a_w" in repr(ride)


def test_per_corner_results_are_arrays_that_take_arithmetic(event, ride):
    travel_mm = 1e3 * event.suspension_travel_peak
    assert travel_mm.shape == (4,) and travel_mm[0] == pytest.approx(1e3 * event.suspension_travel_peak[0])
    for values in (
        ride.dynamic_load_coefficient,
        ride.static_tire_load,
        event.tire_load_peak,
        event.actuator_power_mean,
    ):
        assert isinstance(values, np.ndarray) and values.shape == (4,)
    with pytest.raises(ValueError, match="read-only"):
        ride.dynamic_load_coefficient[0] = 0.0  # a result does not change under its summary


OLD_EVENT_METRIC_NAMES = {
    "peak_driver_accel": "driver_accel_peak",
    "peak_tire_load_change": "tire_load_peak",
    "peak_travel": "suspension_travel_peak",
    "peak_actuator_force": "actuator_force_peak",
    "peak_actuator_power": "actuator_power_peak",
    "peak_actuator_power_total": "actuator_power_total_peak",
    "mean_actuator_power": "actuator_power_mean",
    "mean_power_supplied": "actuator_power_supplied_mean",
    "mean_power_absorbed": "actuator_power_absorbed_mean",
    "mean_actuator_power_total": "actuator_power_total_mean",
}


@pytest.mark.parametrize(("old", "new"), OLD_EVENT_METRIC_NAMES.items())
def test_an_old_event_metric_name_still_reads_with_a_deprecation_warning(event, old, new):
    with pytest.warns(DeprecationWarning, match=f"EventMetrics.{old} is renamed {new}"):
        value = getattr(event, old)
    assert np.array_equal(value, getattr(event, new))


def test_the_old_total_power_name_of_the_ride_metrics_still_reads(ride):
    with pytest.warns(DeprecationWarning, match="actuator_power_total_mean"):
        assert ride.actuator_power_mean_total == ride.actuator_power_total_mean


@pytest.mark.parametrize(
    ("cls", "old", "new", "value"),
    [
        (vm.CosineBump, "height_m", "height", 0.04),
        (vm.CosineBump, "length_m", "length", 2.0),
        (vm.CosinePothole, "depth_m", "depth", 0.03),
        (vm.Step, "start_m", "start", 3.0),
        (vm.RandomRoad, "roughness_m3", "roughness", 64e-6),
        (vm.SemiActive, "max_damping_front_Nspm", "max_damping_front", 4000.0),
        (vm.SemiActive, "groundhook_rear_Nspm", "groundhook_rear", 500.0),
        (vm.ActuatorLimit, "max_force_rear_N", "max_force_rear", 700.0),
        (vm.BumpStop, "rattle_space_front_m", "rattle_space_front", 0.05),
        (vm.BumpStop, "stiffness_Npm", "stiffness", 3e5),
    ],
)
def test_an_old_parameter_keyword_builds_the_same_object_with_a_deprecation_warning(cls, old, new, value):
    with pytest.warns(DeprecationWarning, match=f"{cls.__name__}.{old} is renamed {new}"):
        built = cls(**{old: value})
    assert built == cls(**{new: value})
    with pytest.warns(DeprecationWarning):
        assert getattr(built, old) == value


def test_old_and_new_keyword_together_are_refused():
    with pytest.raises(TypeError, match="give height or its old name height_m, not both"):
        vm.CosineBump(height=0.04, height_m=0.05)


def test_a_measured_profile_keeps_its_file_columns_in_metres_and_names_its_fields_by_the_rule():
    profile = vm.MeasuredProfile.from_csv(io.StringIO("distance_m,elevation_m\n0,0\n10,0.01\n"))
    assert profile.distance.tolist() == [0.0, 10.0] and profile.length == 10.0
    with pytest.warns(DeprecationWarning, match="MeasuredProfile.elevation_left_m is renamed elevation_left"):
        assert profile.elevation_left_m.tolist() == [0.0, 0.01]


def test_a_time_response_names_its_speed_and_rattle_space_by_the_rule():
    stop = vm.BumpStop(rattle_space_front=0.05)
    resp = vm.simulate(CAR.vehicle, CAR.suspension, vm.Step(), 10.0, duration_s=1.0, control=stop)
    assert resp.speed == 10.0 and resp.rattle_space.tolist() == [0.05, 0.05, 0.08, 0.08]
    with pytest.warns(DeprecationWarning, match="TimeResponse.speed_mps is renamed speed"):
        assert resp.speed_mps == 10.0


def test_results_once_dicts_still_read_by_their_old_keys_with_a_deprecation_warning():
    centres = vm.pitch_and_bounce_centres(CAR.vehicle, CAR.suspension)
    with pytest.warns(DeprecationWarning, match=r"\['pitch_centre_x_m'\] is now the attribute .pitch_centre_x"):
        assert centres["pitch_centre_x_m"] == centres.pitch_centre_x
    ride = vm.ride_frequencies(CAR.vehicle, CAR.suspension)
    with pytest.warns(DeprecationWarning):
        assert ride["front_hz"] == ride.front_hz
