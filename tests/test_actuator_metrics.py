"""The actuator metrics of `DESIGN_METRICS` (r.m.s. force, mean power) in the batch path that
sweeps and the optimiser use: against `ride_metrics`, against a time-domain drive over a
realization of the same road (an independent method: `simulate` integrates the equations of
motion, no spectra), and the passive limit where the actuator does nothing."""

from __future__ import annotations

import numpy as np
import pytest

import vehicle_model as vm
from vehicle_model.ride_batch import batch_ride, rate_row, rate_stacks, rates_ride

SKYHOOK = vm.presets["sedan_skyhook"]
PASSIVE = vm.presets["sedan"]
ROAD = vm.Road.iso8608("C", 25.0)


def _metrics(vehicle, designs, road, band_hz=vm.RIDE_BAND_HZ):
    batch = rates_ride(vehicle, np.stack([rate_row(d.to_modal_rates()) for d in designs]), road, band_hz=band_hz)
    return vm.metric_values({**batch.numbers, "eigenvalues": batch.eigenvalues})


def test_the_batch_gives_ride_metrics_actuator_numbers_for_every_design():
    rates = SKYHOOK.suspension.to_modal_rates()
    designs = [
        SKYHOOK.suspension,
        vm.ModalRates(**{**vars(rates), "heave_absolute_damping": 3000.0, "roll_absolute_damping": 9000.0}),
        PASSIVE.suspension,
    ]
    designs = [d if isinstance(d, vm.Suspension) else d.to_suspension() for d in designs]
    batch = _metrics(SKYHOOK.vehicle, designs, ROAD)
    for k, design in enumerate(designs):
        one = vm.ride_metrics(SKYHOOK.vehicle, design, ROAD)
        assert batch["worst_actuator_force_rms"][k] == pytest.approx(max(one.actuator_force_rms), rel=1e-9, abs=1e-9)
        assert batch["actuator_power_mean"][k] == pytest.approx(one.actuator_power_total_mean, rel=1e-9, abs=1e-9)


def test_a_design_without_absolute_damping_has_no_actuator_force_or_power():
    values = _metrics(PASSIVE.vehicle, [PASSIVE.suspension], ROAD)
    assert values["worst_actuator_force_rms"][0] == 0.0
    assert values["actuator_power_mean"][0] == 0.0


def test_force_and_power_follow_a_simulated_drive_of_the_same_design():
    """Against the time domain: the same linear design driven over 60 s of a realization of the
    road, its statistics over the band the realization holds (sampling scatter of a 60 s record
    is a few per cent)."""
    drive = vm.simulated_ride_metrics(SKYHOOK.vehicle, SKYHOOK.suspension, ROAD, record_s=60.0, seed=3)
    values = _metrics(SKYHOOK.vehicle, [SKYHOOK.suspension], ROAD, band_hz=drive.band_hz)
    assert values["worst_actuator_force_rms"][0] == pytest.approx(max(drive.actuator_force_rms), rel=0.08)
    assert values["actuator_power_mean"][0] == pytest.approx(drive.actuator_power_total_mean, rel=0.12)


def test_without_actuator_maps_the_batch_reports_no_actuator_numbers_rather_than_zero():
    rows = rate_row(SKYHOOK.suspension.to_modal_rates())[None]
    system, damping, stiffness = rate_stacks(SKYHOOK.vehicle, rows)
    batch = batch_ride(SKYHOOK.vehicle, system, damping, stiffness, ROAD)
    assert np.isnan(batch.numbers["actuator_force_rms"]).all()
    assert np.isnan(batch.numbers["actuator_power_mean"]).all()
    assert np.isfinite(batch.numbers["weighted_accel_rms"]).all()


def test_an_optimum_under_a_force_limit_meets_it_in_ride_metrics():
    limit = 150.0
    result = vm.optimize(
        SKYHOOK.vehicle, SKYHOOK.suspension, ["heave_absolute_damping", "pitch_absolute_damping"], ROAD,
        "weighted_accel_rms", {"worst_actuator_force_rms": limit}, max_iterations=30,
    )  # fmt: skip
    one = vm.ride_metrics(SKYHOOK.vehicle, result.optimum.to_suspension(), ROAD)
    assert max(one.actuator_force_rms) <= limit * (1 + 1e-9)
    assert "worst_actuator_force_rms" in result.active_constraints  # the start's 181 N breaks it


def test_limits_on_the_actuator_metrics_are_checked():
    with pytest.raises(ValueError, match=r"worst_actuator_force_rms.*N"):
        vm.DESIGN_METRICS["worst_actuator_force_rms"].check_limit(-1.0)
    with pytest.raises(ValueError, match=r"actuator_power_mean.*W"):
        vm.DESIGN_METRICS["actuator_power_mean"].check_limit(1e9)
