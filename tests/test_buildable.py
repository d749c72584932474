"""Designs a car could carry: static deflection and the body's frequencies as design metrics,
against closed forms (a statically determinate car, a quarter car), and the limits that keep an
optimum buildable."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
from reference import ODD_CAR, SYMMETRIC_K, SYMMETRIC_NUMBERS, assemble, undamped_quarter_car_hz

import vehicle_model as vm

G = vm.STANDARD_GRAVITY


def test_static_deflection_of_a_conventional_car_is_its_axle_load_on_its_wheel_rate():
    """Each axle carries the sprung weight in the proportion b : a, the tires the wheels' weight;
    anti-roll bars take no part under a load equal left and right."""
    car = vm.Vehicle(**ODD_CAR)
    kf, kr = 24e3, 31e3
    suspension = vm.ConventionalSuspension(kf, kr, 15e3, 6e3, 1800.0, 1600.0).to_suspension(car)
    w = car.cg_to_front + car.cg_to_rear
    front = car.sprung_mass * G * car.cg_to_rear / (2 * w) / kf
    rear = car.sprung_mass * G * car.cg_to_front / (2 * w) / kr
    np.testing.assert_allclose(vm.static_deflection(car, suspension), [front, front, rear, rear], rtol=1e-12)
    metrics = vm.ride_metrics(car, suspension, vm.Road.iso8608("C", 20.0))
    np.testing.assert_allclose(metrics.static_deflection, [front, front, rear, rear], rtol=1e-12)


def test_the_body_frequencies_are_the_undamped_body_modes_whatever_the_damping():
    """The symmetric car's heave is a quarter car (ms, 4 mu, KH, 4 kt): its undamped body root is
    one of the three body frequencies; the three are the lowest roots of K q = w^2 M q of the
    equations assembled by hand, and damping, however heavy, leaves them be."""
    car = vm.Vehicle(**SYMMETRIC_NUMBERS)
    heave = SYMMETRIC_K[0]
    body_hz, _ = undamped_quarter_car_hz(car.sprung_mass, 4 * car.unsprung_mass_front, heave, 4 * car.tire_rate_front)
    mass, _, stiffness, _ = assemble(car, np.diag(SYMMETRIC_K), np.zeros((4, 4)), np.zeros((4, 4)))
    by_hand = np.sqrt(scipy.linalg.eigh(stiffness, mass, eigvals_only=True)[:3]) / (2 * np.pi)
    for damping in ([6500.0, 9000.0, 3500.0, 2500.0], [60e3, 90e3, 35e3, 25e3]):  # the second overdamps
        suspension = vm.Suspension(np.diag(SYMMETRIC_K), np.diag(damping))
        eigenvalues = vm.full_car_system(car, suspension).eigen()[0]
        metrics = vm.ride_metrics(car, suspension, vm.Road.iso8608("C", 20.0))
        np.testing.assert_allclose(metrics.body_ride_frequencies_hz, by_hand, rtol=1e-10)
        assert np.min(np.abs(by_hand - body_hz)) < 1e-9 * body_hz
        names = ["min_body_frequency_hz", "max_body_frequency_hz", "worst_static_deflection"]
        values = vm.metric_values(vm.design_numbers(metrics, eigenvalues), names)
        assert values["min_body_frequency_hz"] == pytest.approx(by_hand.min(), rel=1e-10)
        assert values["max_body_frequency_hz"] == pytest.approx(by_hand.max(), rel=1e-10)
        # pure heave under the weight: the body sinks ms g / KH on the suspension, whatever the tires
        assert values["worst_static_deflection"] == pytest.approx(car.sprung_mass * G / heave, rel=1e-12)


def test_a_sweep_reads_the_same_buildability_as_one_design_and_the_soft_spring_breaks_the_limit():
    """The issue's optimum: 40 kN/m of heave stiffness sags the body ms g / KH = 0.34 m at its CG
    (a front corner more), past the 0.25 m limit; the design's own 112 kN/m does not."""
    car = vm.presets["sedan_skyhook"]
    rates = car.suspension.to_modal_rates()
    road = vm.Road.iso8608("C", 22.0)
    sweep = vm.design_sweep(car.vehicle, vm.grid_designs({"heave_stiffness": [40e3, 112e3]}), road, base=rates)
    for label in sweep.frame.index:
        design = sweep.design(label).to_suspension()
        sag = vm.static_deflection(car.vehicle, design).max()
        assert sweep.frame.at[label, "worst_static_deflection"] == pytest.approx(sag, rel=1e-12)
    soft, stiff = sweep.frame["worst_static_deflection"]
    limit = vm.DESIGN_METRICS["worst_static_deflection"]
    assert soft > car.vehicle.sprung_mass * G / 40e3 > 0.3 and stiff < 0.2
    assert not limit.satisfied(soft, vm.BUILDABLE_LIMITS["worst_static_deflection"])
    assert limit.satisfied(stiff, vm.BUILDABLE_LIMITS["worst_static_deflection"])


@pytest.mark.parametrize("name", list(vm.full_car_presets))
def test_every_preset_meets_the_buildable_limits(name):
    preset = vm.full_car_presets[name]
    eigenvalues = vm.full_car_system(preset.vehicle, preset.suspension).eigen()[0]
    metrics = vm.ride_metrics(preset.vehicle, preset.suspension, vm.Road.iso8608("C", 20.0))
    values = vm.metric_values(vm.design_numbers(metrics, eigenvalues), vm.BUILDABLE_LIMITS)
    for metric, limit in vm.BUILDABLE_LIMITS.items():
        assert vm.DESIGN_METRICS[metric].satisfied(values[metric], limit), (metric, values[metric])
