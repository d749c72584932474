"""Bad input (issue 2): every case is a ValueError naming the parameter, its value and the
allowed range; unknown channels are a KeyError listing the names; an unstable design is
refused explicitly."""

import math
import re

import numpy as np
import pytest
from reference import SEDAN_CORNERS, SEDAN_NUMBERS

import vehicle_model as vm

POSITIVE_VEHICLE_FIELDS = [name for name in SEDAN_NUMBERS if not name.startswith("driver")]
OUTPUTS = [
    "body_heave",
    "body_pitch",
    "body_roll",
    "driver_accel",
    "susp_heave",
    "susp_pitch",
    "susp_roll",
    "susp_warp",
    "tire_heave",
    "tire_pitch",
    "tire_roll",
    "tire_warp",
    "tire_load_1",
    "tire_load_2",
    "tire_load_3",
    "tire_load_4",
    "fore_aft_transfer",
    "lltd",
    "actuator_force_1",
    "actuator_force_2",
    "actuator_force_3",
    "actuator_force_4",
]


def raises_naming(*fragments: str):
    """pytest.raises(ValueError) whose message contains every fragment, in any order."""
    pattern = "".join(f"(?=[\\s\\S]*{re.escape(fragment)})" for fragment in fragments)
    return pytest.raises(ValueError, match=pattern)


@pytest.mark.parametrize("name", POSITIVE_VEHICLE_FIELDS)
@pytest.mark.parametrize("value", [0.0, -1.0, -250])
def test_non_positive_masses_inertias_rates_and_lengths(name, value):
    with raises_naming(name, f"{value:g}", "allowed ["):
        vm.Vehicle(**{**SEDAN_NUMBERS, name: value})


@pytest.mark.parametrize("name", list(SEDAN_NUMBERS))
@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_numbers(name, value):
    with raises_naming(name, "finite", repr(value)):
        vm.Vehicle(**{**SEDAN_NUMBERS, name: value})


@pytest.mark.parametrize("name", ["sprung_mass", "roll_inertia", "cg_to_rear", "driver_y"])
@pytest.mark.parametrize("value", [True, False, "1400", None, [1.0], 1 + 2j])
def test_values_that_are_not_real_numbers(name, value):
    with raises_naming(name, repr(value)):
        vm.Vehicle(**{**SEDAN_NUMBERS, name: value})


@pytest.mark.parametrize(
    ("name", "value"), [("driver_x", 5.0), ("driver_x", -4.0), ("driver_y", 0.9), ("driver_y", -1.5)]
)
def test_a_driver_off_the_car(name, value):
    with raises_naming(name, f"{value:g}", "allowed"):
        vm.Vehicle(**{**SEDAN_NUMBERS, name: value})


def test_a_driver_inside_the_wheelbase_and_track_is_fine():
    vm.Vehicle(**{**SEDAN_NUMBERS, "driver_x": 1.15, "driver_y": 0.74})
    vm.Vehicle(**{**SEDAN_NUMBERS, "driver_x": -1.45, "driver_y": -0.7})


def test_seat_limits_are_the_wheelbase_plus_half_of_it_and_the_wider_track():
    car = vm.Vehicle(**SEDAN_NUMBERS)
    a, b = SEDAN_NUMBERS["cg_to_front"], SEDAN_NUMBERS["cg_to_rear"]
    half_w = 0.5 * (a + b)  # half the wheelbase: the longest overhang that carries a seat
    track = max(SEDAN_NUMBERS["half_track_front"], SEDAN_NUMBERS["half_track_rear"])
    limits = car.seat_limits()
    assert limits["driver_x"] == pytest.approx((-(b + half_w), a + half_w))
    assert limits["driver_y"] == pytest.approx((-track, track))
    for name, (low, high) in limits.items():  # the limits themselves are on the car, a hair beyond is not
        vm.Vehicle(**{**SEDAN_NUMBERS, name: low})
        vm.Vehicle(**{**SEDAN_NUMBERS, name: high})
        with raises_naming(name, "allowed"):
            vm.Vehicle(**{**SEDAN_NUMBERS, name: high + 1e-6})


def test_numpy_numbers_are_accepted_and_stored_as_floats():
    car = vm.Vehicle(**{**SEDAN_NUMBERS, "sprung_mass": np.float32(1400.0), "pitch_inertia": np.int64(2100)})
    assert type(car.sprung_mass) is float and car.pitch_inertia == 2100.0


K = np.array([[94e3, 21.9e3, 0, 0], [21.9e3, 163e3, 0, 0], [0, 0, 84.6e3, -5.5e3], [0, 0, -5.5e3, 84.6e3]])
C = np.array([[7e3, 790, 0, 0], [790, 11.9e3, 0, 0], [0, 0, 3.9e3, -780], [0, 0, -780, 3.9e3]])


def test_a_stiffness_that_is_not_symmetric():
    bad = K.copy()
    bad[0, 1] += 1e3
    with raises_naming("stiffness", "symmetric", "heave-pitch", "22900", "21900"):
        vm.Suspension.from_modal(bad, C)


def test_a_damping_that_is_not_symmetric():
    bad = C.copy()
    bad[3, 2] = 0.0
    with raises_naming("damping", "symmetric", "roll-warp"):
        vm.Suspension.from_modal(K, bad)


@pytest.mark.parametrize(("i", "j", "pair"), [(0, 1, "heave-pitch"), (2, 3, "roll-warp")])
@pytest.mark.parametrize("factor", [1.01, -1.5, 3.0])
def test_a_coupling_rate_beyond_the_geometric_mean(i, j, pair, factor):
    limit = math.sqrt(K[i, i] * K[j, j])
    bad = K.copy()
    bad[i, j] = bad[j, i] = factor * limit
    with raises_naming("stiffness", pair, f"{factor * limit:g}", f"{limit:g}"):
        vm.Suspension.from_modal(bad, C)


def test_a_coupling_rate_just_inside_the_limit_is_fine():
    good = K.copy()
    good[0, 1] = good[1, 0] = 0.999 * math.sqrt(K[0, 0] * K[1, 1])
    vm.Suspension.from_modal(good, C)


def test_a_damping_coupling_beyond_the_geometric_mean():
    bad = C.copy()
    bad[0, 1] = bad[1, 0] = 1.2 * math.sqrt(C[0, 0] * C[1, 1])
    with raises_naming("damping", "heave-pitch"):
        vm.Suspension.from_modal(K, bad)


def test_several_couplings_together_that_are_not_definite():
    """Each coupling within its own limit, but together not positive definite (eigenvalues
    1 +/- 1.8, 1, 1)."""
    matrix = np.array([[1.0, 0.9, 0.9, 0.0], [0.9, 1.0, 0.0, 0.9], [0.9, 0.0, 1.0, 0.9], [0.0, 0.9, 0.9, 1.0]])
    assert np.linalg.eigvalsh(matrix)[0] < 0
    with raises_naming("stiffness", "positive definite"):
        vm.Suspension.from_modal(1e5 * matrix, C)


@pytest.mark.parametrize("shape", [(3, 3), (4, 3), (16,), (2, 4, 4)])
def test_a_matrix_of_the_wrong_shape(shape):
    with raises_naming("stiffness", "(4, 4)", str(shape)):
        vm.Suspension.from_modal(np.ones(shape), C)
    with raises_naming("absolute_damping", "(4, 4)", str(shape)):
        vm.Suspension.from_modal(K, C, np.ones(shape))


@pytest.mark.parametrize("value", [math.nan, math.inf])
def test_a_matrix_with_a_non_finite_entry(value):
    bad = C.copy()
    bad[1, 1] = value
    with raises_naming("damping", "[1, 1]", "finite"):
        vm.Suspension.from_modal(K, bad)
    with raises_naming("absolute_damping", "finite"):
        vm.Suspension.from_modal(K, C, np.diag([0, 0, value, 0]))


def test_a_matrix_of_strings():
    with raises_naming("stiffness"):
        vm.Suspension.from_modal([["a"] * 4] * 4, C)


@pytest.mark.parametrize("index", range(4))
def test_negative_relative_damping(index):
    bad = C.copy()
    bad[index, index] = -10.0
    with raises_naming("damping", vm.MODAL_NAMES[index], "-10", ">= 0"):
        vm.Suspension.from_modal(K, bad)


@pytest.mark.parametrize("index", range(4))
def test_a_zero_modal_rate(index):
    bad = K.copy()
    bad[index, index] = 0.0
    with raises_naming("stiffness", vm.MODAL_NAMES[index], "> 0"):
        vm.Suspension.from_modal(bad, C)


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("wheel_rate_front", 0.0),
        ("wheel_rate_rear", -5e3),
        ("anti_roll_front", -1.0),
        ("damping_front", -5.0),
        ("damping_rear", math.nan),
        ("anti_roll_rear", True),
    ],
)
def test_bad_conventional_suspension(sedan, name, value):
    with raises_naming(name):
        vm.Suspension.from_corners(sedan, **{**SEDAN_CORNERS, name: value})


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("sprung_mass", 0.0),
        ("unsprung_mass", -1.0),
        ("spring_rate", math.inf),
        ("tire_rate", "3200e3"),
        ("damping", -1.0),
    ],
)
def test_bad_quarter_car(name, value):
    numbers = {"sprung_mass": 1400.0, "unsprung_mass": 140.0, "spring_rate": 80e3, "tire_rate": 3200e3, "damping": 5e3}
    with raises_naming(name):
        vm.QuarterCar(**{**numbers, name: value})


MODAL_RATES = {
    "heave_stiffness": 94e3,
    "pitch_stiffness": 163e3,
    "roll_stiffness": 84e3,
    "warp_stiffness": 84e3,
    "heave_pitch_stiffness": 21.9e3,
    "roll_warp_stiffness": -5.5e3,
    "heave_damping": 7e3,
    "pitch_damping": 11.9e3,
    "roll_damping": 3.9e3,
    "warp_damping": 3.9e3,
    "heave_pitch_damping": 790.0,
    "roll_warp_damping": -780.0,
    "heave_absolute_damping": 0.0,
    "pitch_absolute_damping": 0.0,
    "roll_absolute_damping": 0.0,
}


@pytest.mark.parametrize(
    ("name", "value", "fragment"),
    [
        ("heave_stiffness", 0.0, "heave_stiffness"),
        ("warp_damping", -1.0, "warp_damping"),
        ("heave_pitch_stiffness", 2e5, "heave-pitch"),
        ("roll_warp_stiffness", -9e4, "roll-warp"),
        ("pitch_absolute_damping", math.nan, "pitch_absolute_damping"),
    ],
)
def test_bad_modal_rates(name, value, fragment):
    with raises_naming(fragment):
        vm.ModalRates(**{**MODAL_RATES, name: value})


def test_modal_rates_build_the_matrices():
    susp = vm.ModalRates(**MODAL_RATES).to_suspension()
    assert susp.stiffness[0, 1] == 21.9e3 and susp.stiffness[1, 0] == 21.9e3
    assert susp.stiffness[2, 3] == -5.5e3 and susp.damping[3, 3] == 3.9e3
    assert susp.stiffness[0, 2] == 0 and susp.stiffness[1, 3] == 0


def test_unknown_channel_names_list_the_allowed_ones(sedan, sedan_passive):
    fr = vm.frequency_response(sedan, sedan_passive, [1.0])
    with pytest.raises(KeyError) as info:
        fr["body_yaw", "heave"]
    for name in OUTPUTS:
        assert name in str(info.value)
    with pytest.raises(KeyError) as info:
        fr["body_heave", "bump"]
    for name in ("heave", "pitch", "roll", "warp"):
        assert name in str(info.value)
    with pytest.raises(KeyError):
        fr["body_heave"]
    assert list(fr.outputs) == OUTPUTS


@pytest.mark.parametrize("freq", [-1.0, [1.0, -0.5], math.nan, [1.0, math.inf], [[1.0, 2.0], [3.0, 4.0]], [], "abc"])
def test_bad_frequencies(sedan, sedan_passive, freq):
    with raises_naming("freq_hz"):
        vm.frequency_response(sedan, sedan_passive, freq)
    with raises_naming("freq_hz"):
        vm.quarter_car_response(vm.presets["quarter_car_25"].quarter_car, freq)


def test_a_scalar_frequency_and_zero_are_fine(sedan, sedan_passive):
    assert vm.frequency_response(sedan, sedan_passive, 2.0)["body_heave", "heave"].shape == (1,)
    assert vm.frequency_response(sedan, sedan_passive, [0.0])["body_heave", "heave"].shape == (1,)


def test_negative_absolute_damping_is_reported_unstable(sedan, sedan_passive):
    """The sedan's relative heave damping is 7 kN s/m: an absolute -20 kN s/m feeds energy in."""
    unstable = vm.Suspension.from_modal(sedan_passive.stiffness, sedan_passive.damping, np.diag([-20e3, 0, 0, 0]))
    verdict = vm.stability(sedan, unstable)
    assert not verdict.stable and not verdict.marginal
    assert verdict.max_real_part_per_s > 0
    assert len(verdict.growing_eigenvalues) >= 1
    assert all(value.real > 0 for value in verdict.growing_eigenvalues)
    assert "unstable" in verdict.message
    with pytest.raises(vm.UnstableDesignError, match="unstable"):
        vm.frequency_response(sedan, unstable, [1.0])
    assert issubclass(vm.UnstableDesignError, ValueError)
    assert not vm.modes(sedan, unstable).attrs["stability"].stable
    # asked for explicitly, the numbers are still finite
    fr = vm.frequency_response(sedan, unstable, [1.0], allow_unstable=True)
    assert np.all(np.isfinite(fr.values))


def test_an_undamped_design_is_marginal_not_unstable(sedan):
    undamped = vm.Suspension.from_corners(sedan, **{**SEDAN_CORNERS, "damping_front": 0.0, "damping_rear": 0.0})
    verdict = vm.stability(sedan, undamped)
    assert verdict.marginal and not verdict.stable
    assert verdict.growing_eigenvalues == ()


def test_unstable_quarter_car_is_refused():
    car = vm.QuarterCar(
        sprung_mass=1400.0, unsprung_mass=140.0, spring_rate=80e3, tire_rate=3200e3, damping=5e3, absolute_damping=-3e4
    )
    with pytest.raises(vm.UnstableDesignError):
        vm.quarter_car_response(car, [1.0])
