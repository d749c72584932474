"""Changing one rate with `replace`, the speed in km/h, and round inputs read back round."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import vehicle_model as vm

SEDAN = vm.presets["sedan"]


@pytest.mark.parametrize(
    "obj",
    [
        SEDAN.vehicle,
        SEDAN.suspension.to_conventional(SEDAN.vehicle),
        SEDAN.suspension.to_modal_rates(),
        vm.presets["quarter_car_25"].quarter_car,
        vm.Road.iso8608("C", speed=25.0),
    ],
    ids=lambda obj: type(obj).__name__,
)
def test_replace_changes_one_field_and_revalidates(obj):
    spec = vm.parameter_specs(obj)[0]
    changed = obj.replace(**{spec.name: spec.slider_max})
    assert getattr(changed, spec.name) == spec.slider_max
    others = [f.name for f in dataclasses.fields(obj) if f.name != spec.name]
    assert all(getattr(changed, name) == getattr(obj, name) for name in others)
    with pytest.raises(ValueError, match=rf"{type(obj).__name__}\.{spec.name} .* out of range"):
        obj.replace(**{spec.name: -1e300})
    with pytest.raises(ValueError, match=rf"{type(obj).__name__} has no field 'colour': allowed {spec.name}, "):
        obj.replace(colour="red")


def test_a_replaced_rate_changes_the_design_by_that_rate_only():
    rates = SEDAN.suspension.to_modal_rates()
    skyhook = rates.replace(heave_absolute_damping=9000.0).to_suspension()
    expected = np.zeros((4, 4))
    expected[0, 0] = 9000.0
    np.testing.assert_array_equal(skyhook.absolute_damping, expected)
    np.testing.assert_array_equal(skyhook.stiffness, rates.to_suspension().stiffness)


def test_iso8608_takes_the_speed_in_kmh_by_name():
    assert vm.Road.iso8608("B", speed_kmh=72.0) == vm.Road.iso8608("B", speed=20.0)
    assert vm.Road.iso8608("B", speed_kmh=90.0).speed_kmh == pytest.approx(90.0, rel=1e-15)
    with pytest.raises(ValueError, match="exactly one of speed"):
        vm.Road.iso8608("B", speed=20.0, speed_kmh=72.0)
    with pytest.raises(ValueError, match="exactly one of speed"):
        vm.Road.iso8608("B")
    with pytest.raises(ValueError, match=r"speed_kmh \[km/h\] = -5 is out of range"):
        vm.Road.iso8608("B", speed_kmh=-5.0)


def test_conventional_rates_read_back_as_they_were_given():
    """Round inputs come back round: the corner/modal conversion's round-off does not show."""
    rng = np.random.default_rng(15)
    for preset in vm.full_car_presets.values():
        for _ in range(50):
            values = np.round(rng.uniform([5e3, 5e3, 0, 0, 0, 0], [80e3, 80e3, 50e3, 50e3, 8e3, 8e3]), -2)
            values[rng.integers(2, 6)] = 0.0  # a missing bar or damper reads back as +0.0
            conventional = vm.ConventionalSuspension(*values)
            back = conventional.to_suspension(preset.vehicle).to_conventional(preset.vehicle)
            assert back == conventional, (back, conventional)
            assert all(math.copysign(1.0, value) == 1.0 for value in dataclasses.astuple(back))


def test_modal_rates_of_a_round_conventional_design_are_round():
    """The sedan's heave, pitch and coupling rates in closed form (per wheel rates k, lengths a,
    b): 2 (kf + kr) = 94000 N/m, 2 (kf a^2 + kr b^2) = 163315 N m/rad, 2 (kr b - kf a) = 21900 N/rad;
    the dampers the same way: 2 (cf + cr) = 7000, 2 (cr b - cf a) = 790."""
    rates = SEDAN.suspension.to_modal_rates()
    assert repr(rates.heave_stiffness) == "94000.0"
    assert repr(rates.pitch_stiffness) == "163315.0"
    assert repr(rates.heave_pitch_stiffness) == "21900.0"
    assert repr(rates.heave_damping) == "7000.0"
    assert repr(rates.heave_pitch_damping) == "790.0"
    # What the rounding removed is round-off, not information: the design is the same to 1e-12.
    np.testing.assert_allclose(rates.to_suspension().stiffness, SEDAN.suspension.stiffness, rtol=1e-12, atol=1e-7)


def test_a_suspension_prints_without_round_off():
    text = repr(SEDAN.suspension)
    assert text.startswith("Suspension(stiffness=[[94000.0, 21900.0, 0.0, 0.0], [21900.0, 163315.0, 0.0, 0.0]")
    assert "damping=[[7000.0, 790.0, 0.0, 0.0]" in text
