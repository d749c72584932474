"""The named designs: the sedan's numbers are the issue's, the skyhook designs damp the body
at about 0.7, the decoupled design has no heave-pitch coupling, the quarter cars are the seed's."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference import SEDAN_CORNERS, SEDAN_NUMBERS, assemble

import vehicle_model as vm

FULL_CAR = ("sedan", "sedan_skyhook", "sedan_decoupled_skyhook", "sedan_warp_damped")
QUARTER_CAR = ("quarter_car_25", "quarter_car_50", "quarter_car_skyhook")


def test_every_preset_is_named_and_described():
    assert set(FULL_CAR + QUARTER_CAR) <= set(vm.presets)
    for name, preset in vm.presets.items():
        assert preset.name == name
        assert isinstance(preset.description, str) and len(preset.description) > 20
    for name in FULL_CAR:
        assert isinstance(vm.presets[name], vm.FullCarPreset)
    for name in QUARTER_CAR:
        assert isinstance(vm.presets[name], vm.QuarterCarPreset)


def test_sedan_vehicle_is_the_issues():
    car = vm.presets["sedan"].vehicle
    for name, value in SEDAN_NUMBERS.items():
        assert getattr(car, name) == pytest.approx(value, rel=1e-12), name


def test_sedan_suspension_is_the_issues_conventional_one():
    preset = vm.presets["sedan"]
    conventional = preset.suspension.to_conventional(preset.vehicle)
    for name, value in SEDAN_CORNERS.items():
        assert getattr(conventional, name) == pytest.approx(value, rel=1e-6), name
    assert np.all(preset.suspension.absolute_damping == 0)  # passive
    # and by hand: KH = 2 kf + 2 kr, KP = 2 kf a^2 + 2 kr b^2, KHP = 2 kr b - 2 kf a
    k = preset.suspension.stiffness
    assert k[0, 0] == pytest.approx(2 * 22e3 + 2 * 25e3)
    assert k[1, 1] == pytest.approx(2 * 22e3 * 1.15**2 + 2 * 25e3 * 1.45**2)
    assert k[0, 1] == pytest.approx(2 * 25e3 * 1.45 - 2 * 22e3 * 1.15)
    assert preset.suspension.damping[0, 0] == pytest.approx(2 * 1800 + 2 * 1700)


def body_damping_ratios(vehicle, susp):
    """Body heave, pitch and roll damping ratios from the eigenvalues of the hand assembly,
    each body mode picked as the pair whose eigenvector moves the body most in that DOF."""
    mass, damping, stiffness, _ = assemble(vehicle, susp.stiffness, susp.damping, susp.absolute_damping)
    inv_m = np.linalg.inv(mass)
    a = np.block([[np.zeros((7, 7)), np.eye(7)], [-inv_m @ stiffness, -inv_m @ damping]])
    values, vectors = np.linalg.eig(a)
    upper = values.imag > 0
    values, vectors = values[upper], vectors[:7, upper]
    energy = np.abs(vectors) ** 2 * np.diag(mass)[:, None]
    energy /= energy.sum(axis=0)
    ratios = {}
    body = np.argsort(np.abs(values))[:3]  # the three body modes are the slowest
    for dof, name in enumerate(("heave", "pitch", "roll")):
        pick = body[np.argmax(energy[dof, body])]
        ratios[name] = float(-values[pick].real / abs(values[pick]))
    return ratios


@pytest.mark.parametrize("name", ["sedan_skyhook", "sedan_decoupled_skyhook"])
def test_skyhook_presets_damp_the_body_at_about_0_7(name):
    preset = vm.presets[name]
    independent = body_damping_ratios(preset.vehicle, preset.suspension)
    frame = vm.modes(preset.vehicle, preset.suspension).set_index("name")
    for mode in ("heave", "pitch", "roll"):
        assert 0.6 <= independent[mode] <= 0.8, (mode, independent[mode])
        assert 0.6 <= frame.at[f"body {mode}", "damping_ratio"] <= 0.8
    assert np.any(preset.suspension.absolute_damping != 0)
    # the passive sedan is nowhere near: the skyhook is doing the work
    passive = body_damping_ratios(vm.presets["sedan"].vehicle, vm.presets["sedan"].suspension)
    assert max(passive.values()) < 0.4


def test_decoupled_preset_zeroes_the_heave_pitch_coupling_only():
    skyhook = vm.presets["sedan_skyhook"].suspension
    decoupled = vm.presets["sedan_decoupled_skyhook"].suspension
    for matrix, reference in ((decoupled.stiffness, skyhook.stiffness), (decoupled.damping, skyhook.damping)):
        assert matrix[0, 1] == 0 and matrix[1, 0] == 0
        assert_allclose(np.diag(matrix), np.diag(reference), rtol=1e-12)
        assert_allclose(matrix[2:, 2:], reference[2:, 2:], rtol=1e-12)
    assert_allclose(decoupled.absolute_damping, vm.presets["sedan_skyhook"].suspension.absolute_damping)
    # and the physics follows: no body pitch from road heave
    car = vm.presets["sedan_decoupled_skyhook"].vehicle
    fr = vm.frequency_response(car, decoupled, np.logspace(-1, 1.5, 40))
    coupled = vm.frequency_response(car, vm.presets["sedan_skyhook"].suspension, np.logspace(-1, 1.5, 40))
    body_band = slice(0, 25)  # up to ~4 Hz, the body modes
    assert np.max(np.abs(fr["body_pitch", "heave"][body_band])) < 0.1 * np.max(
        np.abs(coupled["body_pitch", "heave"][body_band])
    )


@pytest.mark.parametrize("name", ["sedan_skyhook", "sedan_decoupled_skyhook"])
def test_skyhook_presets_lower_the_relative_damping_and_trade_grip_for_comfort(name):
    """Skyhook pays off only with the relative damping lowered (physics notes): then the
    weighted comfort gains a large share on a random road and the tire loads vary more."""
    sedan, skyhook = vm.presets["sedan"], vm.presets[name]
    assert_allclose(np.diag(skyhook.suspension.damping), 0.5 * np.diag(sedan.suspension.damping), rtol=1e-12)
    road = vm.Road.iso8608("C", speed=25.0)
    passive, active = (vm.ride_metrics(p.vehicle, p.suspension, road) for p in (sedan, skyhook))
    assert active.weighted_accel_rms < 0.8 * passive.weighted_accel_rms
    assert max(active.dynamic_load_coefficient) > max(passive.dynamic_load_coefficient)


def test_warp_damped_preset_adds_relative_warp_damping_only():
    sedan = vm.presets["sedan"].suspension
    warp = vm.presets["sedan_warp_damped"].suspension
    assert warp.damping[3, 3] > 1.5 * sedan.damping[3, 3]
    changed = np.zeros((4, 4), dtype=bool)
    changed[3, 3] = True
    assert_allclose(warp.damping[~changed], sedan.damping[~changed], rtol=1e-12, atol=1e-9)
    assert_allclose(warp.stiffness, sedan.stiffness, rtol=1e-12, atol=1e-9)
    assert np.all(warp.absolute_damping == 0)
    # the warp wheel hop is damped more
    car = vm.presets["sedan"].vehicle
    before = vm.modes(car, sedan).set_index("name").at["wheel hop warp", "damping_ratio"]
    after = vm.modes(car, warp).set_index("name").at["wheel hop warp", "damping_ratio"]
    assert after > before


@pytest.mark.parametrize(("name", "ratio"), [("quarter_car_25", 0.25), ("quarter_car_50", 0.5)])
def test_quarter_car_presets_are_the_seeds(name, ratio):
    car = vm.presets[name].quarter_car
    assert (car.sprung_mass, car.unsprung_mass, car.spring_rate, car.tire_rate) == (1400.0, 140.0, 80e3, 3200e3)
    assert car.damping == pytest.approx(ratio * 2 * math.sqrt(80e3 * 1400.0), rel=1e-12)
    assert car.absolute_damping == 0


def test_quarter_car_skyhook_preset():
    car = vm.presets["quarter_car_skyhook"].quarter_car
    assert (car.sprung_mass, car.unsprung_mass, car.spring_rate, car.tire_rate) == (1400.0, 140.0, 80e3, 3200e3)
    critical = 2 * math.sqrt(80e3 * 1400.0)
    assert car.absolute_damping > 0
    assert car.damping == pytest.approx(0.25 * critical, rel=1e-12)
    assert car.absolute_damping == pytest.approx(0.5 * critical, rel=1e-12)


def test_full_car_and_quarter_car_presets_are_kept_apart():
    assert tuple(vm.full_car_presets) == FULL_CAR and tuple(vm.quarter_car_presets) == QUARTER_CAR
    for preset in vm.full_car_presets.values():
        assert preset.kind == "full_car"
        vm.modes(preset.vehicle, preset.suspension)  # a loop over full cars needs no filter
    for preset in vm.quarter_car_presets.values():
        assert preset.kind == "quarter_car"
    assert {name for name, p in vm.presets.items() if p.kind == "full_car"} == set(FULL_CAR)
    assert dict(vm.presets) == {**vm.full_car_presets, **vm.quarter_car_presets}


def test_an_unknown_preset_lists_the_valid_names():
    with pytest.raises(KeyError, match=r"unknown preset 'Sedan' \(did you mean 'sedan'\?\): allowed sedan, ") as caught:
        vm.presets["Sedan"]
    for name in FULL_CAR + QUARTER_CAR:
        assert name in str(caught.value)
    with pytest.raises(KeyError, match=r"unknown preset 'quarter_car_25': allowed sedan, sedan_skyhook"):
        vm.full_car_presets["quarter_car_25"]
    assert vm.presets.get("Sedan") is None and "Sedan" not in vm.presets


def test_a_catalogue_and_a_preset_print_as_names_and_descriptions_not_numbers():
    text = repr(vm.full_car_presets)
    for name, preset in vm.full_car_presets.items():
        assert f"{name}:" in text and preset.description in text
    assert "stiffness" not in text and "Vehicle(" not in text
    assert len(text.splitlines()) == 1 + len(vm.full_car_presets)
    one = repr(vm.presets["quarter_car_25"])
    assert one.startswith("QuarterCarPreset 'quarter_car_25': ") and "QuarterCar(" not in one
    assert "<table" in vm.presets._repr_html_() and "quarter_car_skyhook" in vm.presets._repr_html_()
