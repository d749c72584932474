"""The assembled 7-DOF equations of motion, their DC limits and the lateral-symmetry
decoupling, against the conventions page worked by hand (see `reference.assemble`)."""

import dataclasses

import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference import ODD_CAR, assemble, jacobian_by_hand, tf_by_hand

import vehicle_model as vm

HEAVE_PITCH = ("body_heave", "body_pitch", "susp_heave", "susp_pitch", "tire_heave", "tire_pitch", "fore_aft_transfer")
ROLL_WARP = ("body_roll", "susp_roll", "susp_warp", "tire_roll", "tire_warp", "lltd")
CHANNEL_SCALE = {"m": 1.0, "rad": 1.0, "m/s^2": 1e4, "N": 1e6}  # a unit per unit input, for zero checks


def all_designs(sedan, sedan_passive, coupled_suspension):
    skyhook = vm.Suspension.from_modal(sedan_passive.stiffness, sedan_passive.damping, np.diag([9e3, 16e3, 6e3, 0]))
    return {"passive": sedan_passive, "skyhook": skyhook, "coupled": coupled_suspension}


@pytest.mark.parametrize("car", ["sedan", "odd"])
def test_matrices_equal_the_hand_assembly(sedan, sedan_passive, coupled_suspension, car):
    vehicle = sedan if car == "sedan" else vm.Vehicle(**ODD_CAR)
    for name, susp in all_designs(sedan, sedan_passive, coupled_suspension).items():
        system = vm.full_car_system(vehicle, susp)
        mass, damping, stiffness, forcing = assemble(vehicle, susp.stiffness, susp.damping, susp.absolute_damping)
        assert_allclose(system.mass, mass, rtol=1e-12, err_msg=name)
        assert_allclose(system.stiffness, stiffness, rtol=1e-10, atol=1e-6, err_msg=name)
        assert_allclose(system.damping, damping, rtol=1e-10, atol=1e-8, err_msg=name)
        assert_allclose(system.input_matrix, forcing, rtol=1e-10, atol=1e-6, err_msg=name)


def test_mass_matrix_in_numbers(sedan):
    assert_allclose(vm.mass_matrix(sedan), np.diag([1400.0, 2100.0, 460.0, 40.0, 40.0, 45.0, 45.0]))


def test_passive_matrices_are_symmetric(sedan, sedan_passive):
    system = vm.full_car_system(sedan, sedan_passive)
    for name in ("mass", "damping", "stiffness"):
        matrix = getattr(system, name)
        assert_allclose(matrix, matrix.T, rtol=0, atol=1e-9 * np.max(np.abs(matrix)), err_msg=name)
    # positive definite stiffness and mass, positive semi-definite damping
    assert np.linalg.eigvalsh(system.stiffness).min() > 0
    assert np.linalg.eigvalsh(system.mass).min() > 0
    assert np.linalg.eigvalsh(system.damping).min() > -1e-9 * np.max(np.abs(system.damping))


def test_absolute_damping_is_not_symmetric_and_reacts_on_the_wheels(sedan, sedan_passive):
    b_modal = np.diag([9e3, 16e3, 6e3, 0.0])
    skyhook = vm.Suspension.from_modal(sedan_passive.stiffness, sedan_passive.damping, b_modal)
    damping = vm.full_car_system(sedan, skyhook).damping
    passive = vm.full_car_system(sedan, sedan_passive).damping
    assert np.max(np.abs(damping - damping.T)) > 1e3
    extra = damping - passive
    # it feeds back the body's velocity only: the wheel columns are untouched
    assert_allclose(extra[:, 3:], 0.0, atol=1e-9)
    # the body rows get J^T Bc J, the wheel rows -Bc J (equal and opposite at each corner)
    tf = tf_by_hand(1.15, 1.45, 0.74, 0.72)
    bc = tf.T @ b_modal @ tf
    jac = jacobian_by_hand(1.15, 1.45, 0.74, 0.72)
    assert_allclose(extra[:3, :3], jac.T @ bc @ jac, rtol=1e-10, atol=1e-6)
    assert_allclose(extra[3:, :3], -bc @ jac, rtol=1e-10, atol=1e-6)
    # no net vertical force: the actuator never pushes on the ground
    vertical = np.array([1.0, 0, 0, 1, 1, 1, 1])
    assert_allclose(vertical @ extra, 0.0, atol=1e-8)


def test_dc_the_body_follows_road_heave_and_pitch(sedan, sedan_passive, coupled_suspension):
    for name, susp in all_designs(sedan, sedan_passive, coupled_suspension).items():
        fr = vm.frequency_response(sedan, susp, [0.0])
        for road, body in (("heave", "body_heave"), ("pitch", "body_pitch")):
            assert_allclose(fr[body, road], 1.0, atol=1e-10, err_msg=f"{name}: {body}/{road}")
            others = {"body_heave", "body_pitch", "body_roll"} - {body}
            for other in others:
                assert_allclose(fr[other, road], 0.0, atol=1e-10, err_msg=f"{name}: {other}/{road}")
            for out in vm.OUTPUT_NAMES:
                if out.startswith(("tire_load", "susp_", "tire_", "fore_aft", "lltd", "driver")):
                    atol = 1e-10 * CHANNEL_SCALE[vm.OUTPUT_UNITS[out]]
                    assert_allclose(fr[out, road], 0.0, atol=atol, err_msg=f"{name}: {out}/{road}")


def test_very_low_frequency_approaches_the_dc_limit(sedan, sedan_passive, coupled_suspension):
    f = 1e-5
    w = 2 * np.pi * f
    for name, susp in all_designs(sedan, sedan_passive, coupled_suspension).items():
        fr = vm.frequency_response(sedan, susp, [f])
        assert_allclose(fr["body_heave", "heave"], 1.0, atol=1e-5, err_msg=name)
        assert_allclose(fr["body_pitch", "pitch"], 1.0, atol=1e-5, err_msg=name)
        # the driver's acceleration is w^2 times the displacement there
        assert abs(fr["driver_accel", "heave"][0]) < 2 * w**2
        assert abs(fr["driver_accel", "heave"][0]) > 0.5 * w**2
        for i in range(1, 5):
            assert abs(fr[f"tire_load_{i}", "heave"][0]) < 1.0  # N per m of road


def test_unit_road_pitch_is_nose_up(sedan, sedan_passive):
    """z down, pitch nose up: zr = (-a, -a, b, b) raises the front road and lowers the rear;
    the body follows with P = +1 and corner displacements J (0, 1, 0) = zr."""
    a, b = sedan.cg_to_front, sedan.cg_to_rear
    assert_allclose(vm.unit_road_inputs(sedan)["pitch"], [-a, -a, b, b], rtol=1e-12)
    fr = vm.frequency_response(sedan, sedan_passive, [0.0, 0.01])
    assert fr["body_pitch", "pitch"][0].real == pytest.approx(1.0, abs=1e-10)
    assert fr["body_pitch", "pitch"][1].real > 0.99
    zb = jacobian_by_hand(1.15, 1.45, 0.74, 0.72) @ [0, 1, 0]
    assert_allclose(zb, [-a, -a, b, b])


def test_dc_roll_for_a_car_whose_rigid_roll_has_no_warp(symmetric_car):
    """With b tf = a tr, a unit road roll is the rigid roll (-tf, tf, tr, -tr): the body follows."""
    stiffness = np.array([[9e4, 1e4, 0, 0], [1e4, 1.5e5, 0, 0], [0, 0, 8e4, 1e4], [0, 0, 1e4, 6e4]])
    susp = vm.Suspension.from_modal(stiffness, np.diag([6e3, 9e3, 3e3, 2e3]))
    fr = vm.frequency_response(symmetric_car, susp, [0.0])
    assert_allclose(fr["body_roll", "roll"], 1.0, atol=1e-10)
    for i in range(1, 5):
        assert_allclose(fr[f"tire_load_{i}", "roll"], 0.0, atol=1e-4)
    assert_allclose(fr["susp_roll", "roll"], 0.0, atol=1e-12)


@pytest.mark.parametrize("design", ["passive", "skyhook", "coupled"])
def test_no_cross_response_between_heave_pitch_and_roll_warp(sedan, sedan_passive, coupled_suspension, design):
    susp = all_designs(sedan, sedan_passive, coupled_suspension)[design]
    fr = vm.frequency_response(sedan, susp, np.logspace(-1, 2, 60))
    for group, road_inputs in ((ROLL_WARP, ("heave", "pitch")), (HEAVE_PITCH, ("roll", "warp"))):
        for road in road_inputs:
            for out in group:
                atol = 1e-10 * CHANNEL_SCALE[vm.OUTPUT_UNITS[out]]
                assert_allclose(fr[out, road], 0.0, atol=atol, err_msg=f"{design}: {out}/{road}")
    # left and right tires share a symmetric input equally, and opposite an antisymmetric one
    for road in ("heave", "pitch"):
        assert_allclose(fr["tire_load_1", road], fr["tire_load_2", road], rtol=1e-9, atol=1e-6)
        assert_allclose(fr["tire_load_3", road], fr["tire_load_4", road], rtol=1e-9, atol=1e-6)
    for road in ("roll", "warp"):
        assert_allclose(fr["tire_load_1", road], -fr["tire_load_2", road], rtol=1e-9, atol=1e-6)
        assert_allclose(fr["tire_load_3", road], -fr["tire_load_4", road], rtol=1e-9, atol=1e-6)


def test_heave_pitch_are_coupled_when_the_car_is(sedan, sedan_passive, coupled_suspension):
    for susp in (sedan_passive, coupled_suspension):
        fr = vm.frequency_response(sedan, susp, [1.2, 10.0])
        assert np.all(np.abs(fr["body_pitch", "heave"]) > 1e-3)
        assert np.all(np.abs(fr["body_heave", "pitch"]) > 1e-3)
        assert np.all(np.abs(fr["fore_aft_transfer", "heave"]) > 10.0)
    # and roll-warp too (the sedan's rigid roll has a warp component, b tf != a tr)
    fr = vm.frequency_response(sedan, sedan_passive, [2.0])
    assert abs(fr["body_roll", "warp"][0]) > 1e-3


def test_driver_sees_roll_when_seated_off_the_centre_line(sedan, sedan_passive):
    """driver_accel = H'' - xd P'' + yd R'': with yd != 0 a road roll reaches the driver."""
    f = np.array([0.8, 2.0, 6.0])
    fr = vm.frequency_response(sedan, sedan_passive, f)
    s2 = (2j * np.pi * f) ** 2
    for road in vm.INPUT_NAMES:
        expected = s2 * (fr["body_heave", road] - 0.3 * fr["body_pitch", road] - 0.37 * fr["body_roll", road])
        assert_allclose(fr["driver_accel", road], expected, rtol=1e-9, atol=1e-12)
    assert np.all(np.abs(fr["driver_accel", "roll"]) > 1e-2)


@pytest.mark.parametrize("car", ["sedan", "odd"])
def test_rate_terms_add_up_to_the_hand_assembly(sedan, coupled_suspension, car):
    """The system is affine in the modal rates: the tires alone plus each rate times its term
    is the hand-assembled system, for a coupled design with skyhook on either car."""
    vehicle = sedan if car == "sedan" else vm.Vehicle(**ODD_CAR)
    rates = coupled_suspension.to_modal_rates()
    terms = vm.rate_terms(vehicle)
    values = dataclasses.asdict(rates)
    assert set(terms.stiffness) == set(terms.damping) == set(values)
    stiffness = terms.base.stiffness + sum(values[name] * terms.stiffness[name] for name in values)
    damping = terms.base.damping + sum(values[name] * terms.damping[name] for name in values)
    mass, hand_damping, hand_stiffness, forcing = assemble(
        vehicle, coupled_suspension.stiffness, coupled_suspension.damping, coupled_suspension.absolute_damping
    )
    assert_allclose(stiffness, hand_stiffness, rtol=1e-10, atol=1e-6)
    assert_allclose(damping, hand_damping, rtol=1e-10, atol=1e-8)
    assert_allclose(terms.base.mass, mass, rtol=1e-12)
    assert_allclose(terms.base.input_matrix, forcing, rtol=1e-10, atol=1e-6)
    # The tires alone: no damping, stiffness only on the wheels' diagonal.
    assert np.all(terms.base.damping == 0)
    assert_allclose(terms.base.stiffness, np.diag([0, 0, 0, *vehicle.tire_rates]), atol=1e-6)


def test_each_rate_term_is_that_rate_alone(sedan):
    """A stiffness rate has no damping term and a damping rate no stiffness term; the absolute
    heave damping acts on the body only (its reaction on the wheels is a relative force)."""
    terms = vm.rate_terms(sedan)
    for name in terms.stiffness:
        if name.endswith("_stiffness"):
            assert np.all(terms.damping[name] == 0) and np.any(terms.stiffness[name] != 0), name
        else:
            assert np.all(terms.stiffness[name] == 0) and np.any(terms.damping[name] != 0), name
    # Skyhook heave: force -B H' on the body, reacted at the wheels: column H only.
    heave_sky = terms.damping["heave_absolute_damping"]
    assert_allclose(heave_sky[:, 1:], 0, atol=1e-9)
    assert heave_sky[0, 0] == pytest.approx(1.0)
    assert heave_sky[3:, 0].sum() == pytest.approx(-1.0)


def test_modal_rate_matrices_name_an_unknown_rate():
    with pytest.raises(ValueError, match=r"unknown modal rate\(s\) heave_stifness: allowed heave_stiffness"):
        vm.modal_rate_matrices({"heave_stifness": 1.0})
