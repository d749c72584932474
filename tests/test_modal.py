"""The modal transformation TF, the body Jacobian J and the conventional <-> modal conversion,
against hand derivations from the conventions page."""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference import jacobian_by_hand, tf_by_hand, tf_inverse_by_hand

import vehicle_model as vm

GEOMETRIES = {
    "sedan": (1.15, 1.45, 0.74, 0.72),
    "symmetric": (1.3, 1.3, 0.76, 0.76),
    "wide rear": (1.6, 1.0, 0.70, 0.85),
}


def vehicle(a, b, tf, tr, **overrides):
    numbers = {
        "sprung_mass": 1400.0,
        "pitch_inertia": 2100.0,
        "roll_inertia": 460.0,
        "cg_to_front": a,
        "cg_to_rear": b,
        "half_track_front": tf,
        "half_track_rear": tr,
        "unsprung_mass_front": 40.0,
        "unsprung_mass_rear": 45.0,
        "tire_rate_front": 200e3,
        "tire_rate_rear": 200e3,
        "driver_x": 0.3,
        "driver_y": -0.3,
    }
    return vm.Vehicle(**{**numbers, **overrides})


@pytest.fixture(params=GEOMETRIES.values(), ids=GEOMETRIES.keys())
def geometry(request):
    return request.param


def test_tf_is_seed_eq_13(geometry):
    assert_allclose(vm.modal_transform(vehicle(*geometry)), tf_by_hand(*geometry), rtol=1e-14)


def test_tf_sedan_numbers():
    # typed out for the sedan: w = 2.6 m, q = 1.45 * 0.74 + 1.15 * 0.72 = 1.901 m^2
    tf = vm.modal_transform(vehicle(1.15, 1.45, 0.74, 0.72))
    assert_allclose(tf[0], [1.45 / 5.2, 1.45 / 5.2, 1.15 / 5.2, 1.15 / 5.2], rtol=1e-14)
    assert_allclose(tf[1], [-1 / 5.2, -1 / 5.2, 1 / 5.2, 1 / 5.2], rtol=1e-14)
    assert_allclose(tf[2], [-1.45 / 3.802, 1.45 / 3.802, 1.15 / 3.802, -1.15 / 3.802], rtol=1e-12)
    assert_allclose(tf[3], [-1.45 / 3.802, 1.45 / 3.802, -1.15 / 3.802, 1.15 / 3.802], rtol=1e-12)


def test_inverse_tf_columns_are_the_unit_modes(geometry):
    inverse = vm.inverse_modal_transform(vehicle(*geometry))
    assert_allclose(inverse, tf_inverse_by_hand(*geometry), rtol=1e-12, atol=1e-14)
    a, b, _, _ = geometry
    road = vm.unit_road_inputs(vehicle(*geometry))
    assert list(road) == ["heave", "pitch", "roll", "warp"]
    assert_allclose(road["heave"], [1, 1, 1, 1], rtol=1e-12)
    assert_allclose(road["pitch"], [-a, -a, b, b], rtol=1e-12)
    assert_allclose(road["roll"], tf_inverse_by_hand(*geometry)[:, 2], rtol=1e-12)
    assert_allclose(road["warp"], tf_inverse_by_hand(*geometry)[:, 3], rtol=1e-12)


def test_body_corner_jacobian(geometry):
    assert_allclose(vm.body_corner_jacobian(vehicle(*geometry)), jacobian_by_hand(*geometry), rtol=1e-14)


def test_body_corner_sign_conventions():
    """z down, pitch nose up, roll right side down: the front corners rise in pitch, the
    right corners fall in roll."""
    jac = vm.body_corner_jacobian(vehicle(1.15, 1.45, 0.74, 0.72))
    pitch, roll = jac @ [0, 1, 0], jac @ [0, 0, 1]
    assert pitch[0] < 0 and pitch[1] < 0 and pitch[2] > 0 and pitch[3] > 0
    assert roll[0] < 0 and roll[3] < 0 and roll[1] > 0 and roll[2] > 0


def test_rigid_body_roll_has_a_warp_component(geometry):
    """TF J: heave, pitch and roll map to themselves; a rigid roll carries warp
    (b tf - a tr) / q, zero only when b tf = a tr."""
    a, b, tf, tr = geometry
    car = vehicle(*geometry)
    tf_j = vm.modal_transform(car) @ vm.body_corner_jacobian(car)
    expected = np.zeros((4, 3))
    expected[:3, :3] = np.eye(3)
    expected[3, 2] = (b * tf - a * tr) / (b * tf + a * tr)
    assert_allclose(tf_j, expected, atol=1e-14)


def test_rigid_roll_warp_component_sedan():
    a, b, tf, tr = GEOMETRIES["sedan"]
    car = vehicle(a, b, tf, tr)
    warp = (vm.modal_transform(car) @ vm.body_corner_jacobian(car))[3, 2]
    assert warp == pytest.approx((1.073 - 0.828) / 1.901, rel=1e-12)
    assert warp != 0


def test_corner_modal_matrices_round_trip(geometry):
    car = vehicle(*geometry)
    rng = np.random.default_rng(1)
    x = rng.normal(size=(4, 4))
    x = x + x.T
    modal = vm.corner_to_modal_matrix(car, x)
    inverse = tf_inverse_by_hand(*geometry)
    assert_allclose(modal, inverse.T @ x @ inverse, rtol=1e-10, atol=1e-12)
    assert_allclose(vm.modal_to_corner_matrix(car, modal), x, rtol=1e-10, atol=1e-12)


def test_virtual_work_is_the_same_in_both_coordinates(geometry):
    """zs^T Kc zs = QS^T Km QS for QS = TF zs."""
    car = vehicle(*geometry)
    modal = np.array([[9e4, 2e4, 0, 0], [2e4, 1.6e5, 0, 0], [0, 0, 8e4, -5e3], [0, 0, -5e3, 7e4]])
    corner = vm.modal_to_corner_matrix(car, modal)
    zs = np.array([0.01, -0.02, 0.015, 0.005])
    qs = tf_by_hand(*geometry) @ zs
    assert zs @ corner @ zs == pytest.approx(qs @ modal @ qs, rel=1e-12)


CORNERS = {"kf": 22e3, "kr": 25e3, "af": 12e3, "ar": 4e3, "cf": 1800.0, "cr": 1700.0}


def conventional_modal_by_hand(a, b, tf, tr, kf, kr, af, ar):
    """Km = inv(TF)^T Kc inv(TF), worked by hand with the columns of inv(TF).

    Heave (1,1,1,1) and pitch (-a,-a,b,b) do not twist the bars. Roll is
    al (-1, 1) at the front and be (1, -1) at the rear, al = q / 2b, be = q / 2a; warp is
    al (-1, 1) and be (-1, 1). An axle with wheel rate k and bar k_arb moved (-x, x) stores
    2 x^2 (k + 2 k_arb).
    """
    q = b * tf + a * tr
    al, be = q / (2 * b), q / (2 * a)
    front, rear = 2 * al**2 * (kf + 2 * af), 2 * be**2 * (kr + 2 * ar)
    km = np.zeros((4, 4))
    km[0, 0] = 2 * kf + 2 * kr
    km[1, 1] = 2 * kf * a**2 + 2 * kr * b**2
    km[0, 1] = km[1, 0] = 2 * kr * b - 2 * kf * a
    km[2, 2] = km[3, 3] = front + rear
    km[2, 3] = km[3, 2] = front - rear
    return km


def test_conventional_suspension_modal_rates_by_hand(geometry):
    car = vehicle(*geometry)
    c = CORNERS
    susp = vm.Suspension.from_corners(
        car,
        wheel_rate_front=c["kf"],
        wheel_rate_rear=c["kr"],
        anti_roll_front=c["af"],
        anti_roll_rear=c["ar"],
        damping_front=c["cf"],
        damping_rear=c["cr"],
    )
    scale_k, scale_c = 2e5, 2e4
    assert_allclose(
        susp.stiffness, conventional_modal_by_hand(*geometry, c["kf"], c["kr"], c["af"], c["ar"]), atol=1e-9 * scale_k
    )
    assert_allclose(
        susp.damping, conventional_modal_by_hand(*geometry, c["cf"], c["cr"], 0.0, 0.0), atol=1e-9 * scale_c
    )
    assert_allclose(susp.absolute_damping, np.zeros((4, 4)), atol=0)


def test_sedan_modal_rates_in_numbers():
    car = vehicle(*GEOMETRIES["sedan"])
    susp = vm.Suspension.from_corners(
        car,
        wheel_rate_front=22e3,
        wheel_rate_rear=25e3,
        anti_roll_front=12e3,
        anti_roll_rear=4e3,
        damping_front=1800.0,
        damping_rear=1700.0,
    )
    assert susp.stiffness[0, 0] == pytest.approx(94e3)  # 2 * 22 + 2 * 25 kN/m
    assert susp.stiffness[1, 1] == pytest.approx(2 * 22e3 * 1.15**2 + 2 * 25e3 * 1.45**2)
    assert susp.stiffness[0, 1] == pytest.approx(2 * 25e3 * 1.45 - 2 * 22e3 * 1.15)  # 21.9 kN/rad
    assert susp.damping[0, 0] == pytest.approx(7000.0)
    assert susp.damping[0, 1] == pytest.approx(2 * 1700 * 1.45 - 2 * 1800 * 1.15)


def test_conventional_round_trip(geometry):
    car = vehicle(*geometry)
    corners = {
        "wheel_rate_front": 31e3,
        "wheel_rate_rear": 18e3,
        "anti_roll_front": 9e3,
        "anti_roll_rear": 2.5e3,
        "damping_front": 2100.0,
        "damping_rear": 1500.0,
    }
    back = vm.Suspension.from_corners(car, **corners).to_conventional(car)
    for name, value in corners.items():
        assert getattr(back, name) == pytest.approx(value, rel=1e-9), name


def test_to_conventional_refuses_what_a_conventional_suspension_cannot_make(geometry):
    car = vehicle(*geometry)
    susp = vm.Suspension.from_corners(
        car, wheel_rate_front=22e3, wheel_rate_rear=25e3, damping_front=1800.0, damping_rear=1700.0
    )
    # A conventional suspension always has KR = KW (see above); a warp rate of its own needs
    # a front-rear interconnection: TF row 4 puts b a / (4 q^2) on the LF-RR corner entry.
    stiffer_warp = np.array(susp.stiffness)
    stiffer_warp[3, 3] += 20e3
    with pytest.raises(ValueError, match="connects corners 1 and 3"):
        vm.Suspension.from_modal(stiffer_warp, susp.damping).to_conventional(car)
    with pytest.raises(ValueError, match="absolute"):
        vm.Suspension.from_modal(susp.stiffness, susp.damping, np.diag([1e3, 0, 0, 0])).to_conventional(car)


def test_from_corners_adds_the_modal_absolute_damping(geometry):
    car = vehicle(*geometry)
    b = np.diag([9e3, 16e3, 6e3, 0.0])
    susp = vm.Suspension.from_corners(
        car, wheel_rate_front=22e3, wheel_rate_rear=25e3, damping_front=1800.0, damping_rear=1700.0, absolute_damping=b
    )
    assert_allclose(susp.absolute_damping, b)


def test_modal_rates_round_trip():
    rates = {
        "heave_stiffness": 94e3,
        "pitch_stiffness": 163e3,
        "roll_stiffness": 84e3,
        "warp_stiffness": 70e3,
        "heave_pitch_stiffness": 21.9e3,
        "roll_warp_stiffness": -5.5e3,
        "heave_damping": 7e3,
        "pitch_damping": 11.9e3,
        "roll_damping": 3.9e3,
        "warp_damping": 3.1e3,
        "heave_pitch_damping": 790.0,
        "roll_warp_damping": -780.0,
        "heave_absolute_damping": 9e3,
        "pitch_absolute_damping": 16e3,
        "roll_absolute_damping": 6e3,
    }
    susp = vm.ModalRates(**rates).to_suspension()
    assert_allclose(
        susp.stiffness, [[94e3, 21.9e3, 0, 0], [21.9e3, 163e3, 0, 0], [0, 0, 84e3, -5.5e3], [0, 0, -5.5e3, 70e3]]
    )
    assert_allclose(susp.absolute_damping, np.diag([9e3, 16e3, 6e3, 0.0]))
    back = susp.to_modal_rates()
    for name, value in rates.items():
        assert getattr(back, name) == pytest.approx(value), name
