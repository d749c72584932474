"""The animated modes (components/modes/animation.py), checked against the library's complex
shapes by routes of their own: the corners solved from TF (not through its inverse), a DFT of
the drawn frames for amplitude and phase, and the node of a body mode found where the drawn
body stands still."""

from __future__ import annotations

import cmath
import math

import numpy as np
import pytest

import vehicle_model as vm
from components.modes import animation as mode_animation
from components.page.car_picture import BODY_FLOOR_ABOVE_WHEEL_M, WHEEL_RADIUS_M
from components.page.design import DEFAULT_DESIGN

SEDAN = vm.presets["sedan"]
QUARTER = vm.presets["quarter_car_25"].quarter_car


def _modes(preset=SEDAN):
    return vm.modes(preset.vehicle, preset.suspension)


def _trace(frame: list[dict], name: str) -> dict:
    (trace,) = [t for t in frame if t["name"] == name]
    return trace


def wheel_up_m(frame: list[dict], name: str) -> float:
    """Drawn height of a wheel's centre above rest: the mean of its circle's points less the radius."""
    y = np.array(_trace(frame, name)["y"][:-1])  # the circle's last point repeats its first
    return float(y.mean() - WHEEL_RADIUS_M)


def first_harmonic(samples: np.ndarray) -> complex:
    """c with samples_k = Re(c e^{i 2πk/n}): the DFT's first bin, an independent method."""
    n = len(samples)
    return complex(2 / n * np.sum(samples * np.exp(-2j * np.pi * np.arange(n) / n)))


@pytest.mark.parametrize("name", ["wheel hop heave", "body pitch", "wheel hop warp", "body roll"])
def test_drawn_wheels_follow_the_library_shape_at_every_phase(name):
    modes = _modes()
    animation = mode_animation.full_car_animation(SEDAN.vehicle, modes, name)
    row = modes.set_index("name").loc[name]
    wheel_modal = np.array([row[c] for c in ("wheel_heave", "wheel_pitch", "wheel_roll", "wheel_warp")])
    corners = np.linalg.solve(vm.modal_transform(SEDAN.vehicle), wheel_modal)  # TF zu = QU
    for k, frame in enumerate(animation.frames):
        phase = 2 * np.pi * k / mode_animation.FRAMES_PER_CYCLE
        for corner, corner_name in enumerate(vm.CORNER_NAMES):
            expected_up = -animation.exaggeration * animation.scale * (corners[corner] * cmath.exp(1j * phase)).real
            assert wheel_up_m(frame, f"side wheel {corner_name}") == pytest.approx(expected_up, abs=1e-9)


def test_a_wheel_hop_modes_body_lags_its_wheels_by_the_shapes_phase():
    """The DFT of the drawn frames gives back the complex ratio of body to wheel heave."""
    modes = _modes()
    name = "wheel hop heave"
    animation = mode_animation.full_car_animation(SEDAN.vehicle, modes, name)
    row = modes.set_index("name").loc[name]
    front_x = SEDAN.vehicle.cg_to_front + 0.75  # the drawn body's front end (car_picture.BODY_OVERHANG_M)
    y_side = 0.5 * (SEDAN.vehicle.half_track_front + SEDAN.vehicle.half_track_rear)
    floor = BODY_FLOOR_ABOVE_WHEEL_M + WHEEL_RADIUS_M
    body_front = np.array([_trace(f, "side body, near side")["y"][1] - floor for f in animation.frames])
    wheel_rf = np.array([wheel_up_m(f, "side wheel RF") for f in animation.frames])
    expected_body = row["body_heave"] - front_x * row["body_pitch"] + y_side * row["body_roll"]
    corners = np.linalg.solve(
        vm.modal_transform(SEDAN.vehicle),
        [row["wheel_heave"], row["wheel_pitch"], row["wheel_roll"], row["wheel_warp"]],
    )
    ratio = first_harmonic(body_front) / first_harmonic(wheel_rf)
    assert ratio == pytest.approx(expected_body / corners[1], rel=1e-6)
    lag_deg = math.degrees(cmath.phase(expected_body / corners[1]))
    assert abs(lag_deg) > 30, f"the body of a wheel hop mode should be out of phase with its wheel, {lag_deg:.0f}°"


def test_the_pitch_centre_marked_is_where_the_drawn_body_stands_still():
    modes = _modes()
    animation = mode_animation.full_car_animation(SEDAN.vehicle, modes, "body pitch")
    markers, sentence = mode_animation.centre_traces(SEDAN.vehicle, modes, "body pitch")
    (marker,) = markers
    x_node = marker["x"][0]
    assert "pitch centre" in sentence
    # The drawn underside is a straight line between the body's ends: find where it is still.
    side = [_trace(f, "side body, near side") for f in animation.frames]
    x_ends = np.array(side[0]["x"][:2])
    heights = np.array([s["y"][:2] for s in side])  # (n_frames, 2)
    xs = np.linspace(x_ends[0], x_ends[1], 2001)
    swing = [np.ptp(heights[:, 0] + (heights[:, 1] - heights[:, 0]) * (x - x_ends[0]) / np.ptp(x_ends)) for x in xs]
    # On the side's centre line (y of the near side), roll is zero in this mode: H - x P alone.
    assert xs[int(np.argmin(swing))] == pytest.approx(x_node, abs=0.01)
    assert min(swing) < 0.05 * max(swing)


def test_the_shape_is_scaled_to_its_stated_size_and_drawn_at_the_stated_exaggeration():
    modes = _modes()
    for name in modes["name"]:
        animation = mode_animation.full_car_animation(SEDAN.vehicle, modes, name)
        wheels = [abs(wheel_up_m(f, f"side wheel {c}")) for f in animation.frames for c in vm.CORNER_NAMES]
        assert max(wheels) <= animation.exaggeration * mode_animation.LARGEST_M * (1 + 1e-9)
        assert (
            f"drawn {animation.exaggeration:g}× their size"
            in mode_animation.full_car_mode_figure(SEDAN.vehicle, modes, name)[0]["layout"]["title"]["text"]
        )
    assert mode_animation.full_car_animation(SEDAN.vehicle, modes, "body heave").exaggeration == 10


def test_half_a_cycle_later_every_displacement_is_reversed():
    animation = mode_animation.quarter_car_animation(vm.quarter_car_modes(QUARTER), "wheel hop")
    half = mode_animation.FRAMES_PER_CYCLE // 2
    for k in range(half):
        a, b = animation.frames[k], animation.frames[k + half]
        assert wheel_up_m(a, "quarter wheel") == pytest.approx(-wheel_up_m(b, "quarter wheel"), abs=1e-12)


def test_quarter_car_frames_follow_its_two_coordinates():
    modes = vm.quarter_car_modes(QUARTER)
    for name in ("body", "wheel hop"):
        animation = mode_animation.quarter_car_animation(modes, name)
        row = modes.set_index("name").loc[name]
        wheel = np.array([wheel_up_m(f, "quarter wheel") for f in animation.frames])
        floor = BODY_FLOOR_ABOVE_WHEEL_M + 2 * WHEEL_RADIUS_M
        body = np.array([_trace(f, "quarter body")["y"][0] - floor for f in animation.frames])
        assert first_harmonic(body) / first_harmonic(wheel) == pytest.approx(row["body"] / row["wheel"], rel=1e-9)
        drawn = animation.exaggeration * animation.scale
        assert abs(first_harmonic(wheel)) == pytest.approx(drawn * abs(row["wheel"]), rel=1e-9)


def test_caption_states_the_real_frequency_and_how_much_slower_it_is_shown():
    modes = _modes()
    figure, text = mode_animation.full_car_mode_figure(SEDAN.vehicle, modes, "wheel hop heave")
    f_hz = modes.set_index("name").at["wheel hop heave", "damped_freq_hz"]
    assert f"{f_hz:.4g} Hz damped" in text
    assert f"slowed {f_hz * mode_animation.SHOWN_CYCLE_S:.3g}×" in text
    (menu,) = figure["layout"]["updatemenus"]
    play = {b["name"]: b for b in menu["buttons"]}["play"]
    frame_ms = play["args"][1]["frame"]["duration"]
    assert frame_ms * len(figure["frames"]) == pytest.approx(1000 * mode_animation.SHOWN_CYCLE_S)


def test_a_symmetric_cars_bounce_centre_is_out_of_reach_and_said_so():
    vehicle = DEFAULT_DESIGN.vehicle
    symmetric = vm.Vehicle(**{**vehicle.__dict__, "cg_to_front": 1.3, "cg_to_rear": 1.3})
    rates = vm.ModalRates(**{**DEFAULT_DESIGN.rates.__dict__, "heave_pitch_stiffness": 0.0, "heave_pitch_damping": 0.0})
    modes = vm.modes(symmetric, rates.to_suspension())
    markers, sentence = mode_animation.centre_traces(symmetric, modes, "body heave")
    assert markers == [] and ("infinity" in sentence or "beyond the drawn car" in sentence)


def test_bad_modes_are_refused_by_name():
    with pytest.raises(ValueError, match=r"mode must be one of .*got 'wobble'"):
        mode_animation.full_car_animation(SEDAN.vehicle, _modes(), "wobble")
    overdamped = vm.QuarterCar(**{**QUARTER.__dict__, "damping": 40 * QUARTER.damping})
    modes = vm.quarter_car_modes(overdamped)
    name = modes.loc[modes["overdamped"], "name"]
    assert len(name), "a damper 40 times the default should overdamp a mode"
    with pytest.raises(ValueError, match="overdamped"):
        mode_animation.quarter_car_animation(modes, name.iloc[0])
    with pytest.raises(ValueError, match="n_frames"):
        mode_animation.phases_rad(1)
