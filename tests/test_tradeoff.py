"""The batched trade-off sweep against one full `ride_metrics` computation per value."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import vehicle_model as vm

SKYHOOK = vm.presets["sedan_skyhook"]
ROAD = vm.Road.iso8608("C", 22.0)


@pytest.mark.parametrize(
    ("preset", "parameter", "values"),
    [
        ("sedan_skyhook", "heave_absolute_damping", [0.0, 4500.0, 9000.0, 30e3]),
        ("sedan", "heave_pitch_stiffness", [-20e3, 0.0, 15e3]),
        ("sedan", "warp_damping", [500.0, 1000.0, 8000.0]),
        ("sedan_decoupled_skyhook", "roll_stiffness", [20e3, 60e3, 200e3]),
    ],
)
def test_sweep_equals_one_full_computation_per_value(preset, parameter, values):
    car = vm.presets[preset]
    rates = car.suspension.to_modal_rates()
    sweep = vm.tradeoff_sweep(car.vehicle, car.suspension, parameter, values, ROAD)
    assert sweep.values.shape == (len(values),)
    assert sweep.current_value == getattr(rates, parameter)
    assert np.all(sweep.stable)
    for i, value in enumerate(values):
        design = dataclasses.replace(rates, **{parameter: value}).to_suspension()
        m = vm.ride_metrics(car.vehicle, design, ROAD)
        assert sweep.weighted_accel_rms[i] == pytest.approx(m.weighted_accel_rms, rel=1e-9)
        assert sweep.driver_accel_rms[i] == pytest.approx(m.driver_accel_rms, rel=1e-9)
        np.testing.assert_allclose(sweep.tire_load_rms[i], m.tire_load_rms, rtol=1e-9)
        np.testing.assert_allclose(sweep.dynamic_load_coefficient[i], m.dynamic_load_coefficient, rtol=1e-9)
        np.testing.assert_allclose(sweep.suspension_travel_rms[i], m.suspension_travel_rms, rtol=1e-9)


def test_sweep_marks_unstable_values_and_gives_them_no_numbers():
    values = np.array([-60e3, -30e3, 0.0, 9000.0])
    sweep = vm.tradeoff_sweep(SKYHOOK.vehicle, SKYHOOK.suspension, "heave_absolute_damping", values, ROAD)
    stable = [vm.stability(SKYHOOK.vehicle, _with(SKYHOOK, "heave_absolute_damping", v)).stable for v in values]
    np.testing.assert_array_equal(sweep.stable, stable)
    assert not all(stable) and any(stable)
    assert np.all(np.isnan(sweep.weighted_accel_rms[~sweep.stable]))
    assert np.all(np.isnan(sweep.tire_load_rms[~sweep.stable]))
    assert np.all(np.isfinite(sweep.weighted_accel_rms[sweep.stable]))


def _with(car, parameter, value):
    return dataclasses.replace(car.suspension.to_modal_rates(), **{parameter: value}).to_suspension()


def test_sweep_frame_and_worst_tire():
    values = np.linspace(0.0, 30e3, 7)
    sweep = vm.tradeoff_sweep(
        SKYHOOK.vehicle, SKYHOOK.suspension.to_modal_rates(), "heave_absolute_damping", values, ROAD
    )
    frame = sweep.to_frame()
    assert len(frame) == 7
    assert {"heave_absolute_damping", "weighted_accel_rms", "worst_dlc", "dlc_1", "tire_load_rms_4"} <= set(frame)
    np.testing.assert_array_equal(sweep.worst_dynamic_load_coefficient, sweep.dynamic_load_coefficient.max(axis=1))
    assert sweep.unit == "N s/m" and sweep.label == "Absolute heave damping"


def test_sweep_rejects_unknown_parameter_and_bad_values():
    with pytest.raises(ValueError, match=r"parameter = 'heave_rate' is not a ModalRates field.*heave_stiffness"):
        vm.tradeoff_sweep(SKYHOOK.vehicle, SKYHOOK.suspension, "heave_rate", [1.0], ROAD)
    with pytest.raises(ValueError, match=r"heave_stiffness.*-5.*allowed \["):
        vm.tradeoff_sweep(SKYHOOK.vehicle, SKYHOOK.suspension, "heave_stiffness", [50e3, -5.0], ROAD)
    with pytest.raises(ValueError, match="heave_damping"):
        vm.tradeoff_sweep(SKYHOOK.vehicle, SKYHOOK.suspension, "heave_damping", [np.nan], ROAD)
    with pytest.raises(ValueError, match="non-empty"):
        vm.tradeoff_sweep(SKYHOOK.vehicle, SKYHOOK.suspension, "heave_damping", [], ROAD)
    limit = SKYHOOK.suspension.to_modal_rates().coupling_limits()["heave_pitch_stiffness"]
    with pytest.raises(ValueError, match=r"heave_pitch_stiffness = 125141 .*allowed range"):
        vm.tradeoff_sweep(SKYHOOK.vehicle, SKYHOOK.suspension, "heave_pitch_stiffness", [0.0, 1.01 * limit], ROAD)
