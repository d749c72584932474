"""The animations' car picture: each displacement of the model drawn where the conventions
put it (z down in the model, up on screen), checked on single-coordinate motions."""

import numpy as np
import pytest

import vehicle_model as vm
from components.page.car_picture import FAR_COLOR, CarMotion, car_traces, exaggeration_for, largest_displacement_m

VEHICLE = vm.full_car_presets["sedan"].vehicle


def motion(heave=0.0, pitch=0.0, roll=0.0, wheels=(0.0, 0.0, 0.0, 0.0), road=None) -> CarMotion:
    """Two frames: at rest, then the displacement given."""
    return CarMotion(
        body_heave_m=np.array([0.0, heave]),
        body_pitch_rad=np.array([0.0, pitch]),
        body_roll_rad=np.array([0.0, roll]),
        wheel_m=np.array([[0.0] * 4, wheels]),
        road_m=None if road is None else np.array([[0.0] * 4, road]),
    )


def moved(m: CarMotion, name: str) -> tuple[np.ndarray, np.ndarray]:
    """The x and the upward shift of each point of the trace `name`, from rest to frame 1."""
    rest, frame = ({t["name"]: t for t in car_traces(VEHICLE, m, i, 1.0)} for i in (0, 1))
    return np.array(frame[name]["x"]), np.array(frame[name]["y"]) - np.array(rest[name]["y"])


def test_heave_down_lowers_every_body_outline_by_the_heave():
    m = motion(heave=0.02)
    for name in ("side body, near side", "side body, far side", "rear body, rear axle", "rear body, front axle"):
        np.testing.assert_allclose(moved(m, name)[1], -0.02, atol=1e-15)


def test_pitch_nose_up_raises_the_front_by_x_times_pitch():
    x, shift = moved(motion(pitch=0.01), "side body, near side")
    np.testing.assert_allclose(shift, 0.01 * x, atol=1e-15)
    assert shift[x.argmax()] > 0 > shift[x.argmin()]


def test_roll_right_side_down_lowers_the_right_of_the_rear_view():
    y, shift = moved(motion(roll=0.01), "rear body, rear axle")
    np.testing.assert_allclose(shift, -0.01 * y, atol=1e-15)
    assert shift[y.argmax()] < 0 < shift[y.argmin()]


@pytest.mark.parametrize("corner", range(4))
def test_a_wheel_moving_down_is_drawn_lower_in_both_views_and_no_other_wheel_moves(corner):
    wheels = [0.0] * 4
    wheels[corner] = 0.03
    m = motion(wheels=wheels)
    for view in ("side", "rear"):
        for other, name in enumerate(vm.CORNER_NAMES):
            expected = -0.03 if other == corner else 0.0
            np.testing.assert_allclose(moved(m, f"{view} wheel {name}")[1], expected, atol=1e-15)


def test_side_wheels_sit_at_their_axles_and_rear_wheels_at_their_tracks():
    traces = {t["name"]: t for t in car_traces(VEHICLE, motion(), 0, 1.0)}
    for corner, name in enumerate(vm.CORNER_NAMES):
        assert np.mean(traces[f"side wheel {name}"]["x"][:-1]) == pytest.approx(VEHICLE.corner_x[corner])
        assert np.mean(traces[f"rear wheel {name}"]["x"][:-1]) == pytest.approx(VEHICLE.corner_y[corner])


def test_a_bump_under_the_right_front_wheel_raises_the_side_views_road_there():
    traces = {t["name"]: t for t in car_traces(VEHICLE, motion(road=(0, -0.05, 0, 0)), 1, 1.0)}
    road = traces["side road"]
    front = [y for x, y in zip(road["x"], road["y"], strict=True) if x >= VEHICLE.cg_to_front]
    assert front == pytest.approx([0.05, 0.05])


def test_the_exaggeration_multiplies_every_displacement():
    m = motion(heave=0.01, wheels=(0.002, 0, 0, 0))
    plain, big = (car_traces(VEHICLE, m, 1, factor) for factor in (1.0, 20.0))
    rest = car_traces(VEHICLE, m, 0, 1.0)
    for a, b, r in zip(plain, big, rest, strict=True):
        np.testing.assert_allclose(np.subtract(b["y"], r["y"]), 20 * np.subtract(a["y"], r["y"]), atol=1e-12)


@pytest.mark.parametrize(
    ("largest_m", "factor"), [(0.01, 10.0), (0.0004, 200.0), (0.00002, 5000.0), (0.5, 1.0), (0.0, 1.0)]
)
def test_exaggeration_is_a_round_factor_that_draws_the_largest_displacement_at_most_the_drawn_size(largest_m, factor):
    assert exaggeration_for(largest_m, drawn_m=0.12) == factor


def test_largest_displacement_includes_the_body_corners_the_wheels_and_the_road():
    assert largest_displacement_m(VEHICLE, motion(pitch=0.01)) == pytest.approx(0.01 * VEHICLE.cg_to_rear)
    assert largest_displacement_m(VEHICLE, motion(road=(0, 0, 0.07, 0))) == pytest.approx(0.07)


def test_a_motion_of_mismatched_shapes_is_refused_by_name():
    with pytest.raises(ValueError, match=r"wheel_m has shape \(2, 3\); expected \(2, 4\)"):
        CarMotion(np.zeros(2), np.zeros(2), np.zeros(2), np.zeros((2, 3)))


def test_the_far_side_is_drawn_first_so_the_near_wheels_cover_it():
    traces = car_traces(VEHICLE, motion(road=(0, 0, 0, 0)), 0, 1.0)
    far = [i for i, t in enumerate(traces) if t["line"]["color"] == FAR_COLOR]
    near = [i for i, t in enumerate(traces) if t["line"]["color"] != FAR_COLOR]
    assert far and near and max(far) < min(near)
