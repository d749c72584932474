"""Road events: shapes from the conventions' formulas, the wheelbase delay, one-sided events,
the random road's spectrum and coherence (Welch), measured profiles and their validation."""

from __future__ import annotations

import io

import numpy as np
import pytest
import scipy.signal
from numpy.testing import assert_allclose

import vehicle_model as vm

SEDAN = vm.presets["sedan"].vehicle
SPEED = 10.0
TIME = np.arange(0, 1.5, 1e-3)


def test_cosine_bump_is_the_conventions_formula_and_the_rear_sees_it_a_wheelbase_later():
    bump = vm.CosineBump(height=0.05, length=0.5, start=2.0)
    zr = bump.corner_profiles(SEDAN, SPEED, TIME)

    def formula(x):  # docs/model-conventions.md: zr = -(h/2)(1 - cos(2 pi x / L)) on 0 <= x <= L
        s = x - 2.0
        return np.where((s >= 0) & (s <= 0.5), -0.025 * (1 - np.cos(2 * np.pi * s / 0.5)), 0.0)

    front, rear = formula(SPEED * TIME), formula(SPEED * TIME - SEDAN.wheelbase)
    assert_allclose(zr, np.column_stack([front, front, rear, rear]), atol=1e-15)
    assert zr.min() == pytest.approx(-0.05, abs=1e-4)  # a bump is negative (z down)
    delay = round(SEDAN.wheelbase / SPEED / 1e-3)
    assert_allclose(zr[delay:, 3], zr[:-delay, 0], atol=2e-3 * 0.05)  # the delay is w / V


def test_pothole_is_the_bump_with_the_other_sign_and_one_side_leaves_the_other_flat():
    bump = vm.CosineBump(height=0.04, length=1.0, side="left")
    hole = vm.CosinePothole(depth=0.04, length=1.0, side="left")
    zb, zh = bump.corner_profiles(SEDAN, SPEED, TIME), hole.corner_profiles(SEDAN, SPEED, TIME)
    assert_allclose(zh, -zb)
    assert np.all(zb[:, [1, 2]] == 0) and zb[:, 0].min() < 0 and zb[:, 3].min() < 0  # left path: 1 LF, 4 LR
    right = vm.CosineBump(height=0.04, length=1.0, side="right").corner_profiles(SEDAN, SPEED, TIME)
    assert_allclose(right[:, [1, 2]], zb[:, [0, 3]]) and np.all(right[:, [0, 3]] == 0)
    # one side excites road roll and warp, both sides none
    modal = zb @ vm.modal_transform(SEDAN).T
    both = vm.CosineBump(height=0.04, length=1.0).corner_profiles(SEDAN, SPEED, TIME) @ vm.modal_transform(SEDAN).T
    assert np.abs(modal[:, 2]).max() > 0.01 and np.abs(both[:, 2:]).max() < 1e-15


def test_step_and_ramp_levels():
    step = vm.Step(height=0.1, start=1.0).corner_profiles(SEDAN, SPEED, TIME)
    assert step[0, 0] == 0 and step[-1, 0] == -0.1 and np.all(np.isin(step, [0.0, -0.1]))
    down = vm.Step(height=-0.05).corner_profiles(SEDAN, SPEED, TIME)
    assert down[-1, 0] == 0.05
    ramp = vm.Ramp(height=0.1, length=2.0, start=1.0).corner_profiles(SEDAN, SPEED, TIME)
    x = SPEED * TIME
    assert_allclose(ramp[:, 0], -0.1 * np.clip((x - 1.0) / 2.0, 0, 1), atol=1e-15)


def test_speed_hump_is_a_circular_arc():
    hump = vm.SpeedHump(height=0.075, length=3.7, start=0.0)
    s = np.linspace(0, 3.7, 101)
    y = hump.elevation(s)
    # the circle through the ends and the top, by a linear solve: x^2 + y^2 + D x + E y + F = 0
    points = np.array([[0.0, 0.0], [1.85, 0.075], [3.7, 0.0]])
    d, e, f = np.linalg.solve(np.column_stack([points, np.ones(3)]), -(points**2).sum(axis=1))
    assert_allclose(s**2 + y**2 + d * s + e * y + f, 0.0, atol=1e-12)
    assert y.max() == pytest.approx(0.075) and hump.elevation(np.array([-0.1, 3.8])).tolist() == [0.0, 0.0]


def test_rig_sweep_moves_the_corners_in_one_mode_at_the_instantaneous_frequency():
    sweep = vm.RigSweep(mode="roll", amplitude=0.01, start_hz=1.0, end_hz=8.0, sweep_s=3.0)
    t = np.arange(0, 4.0, 1e-4)
    zr = sweep.corner_profiles(SEDAN, 5.0, t)
    modal = zr @ vm.modal_transform(SEDAN).T
    assert np.abs(modal[:, [0, 1, 3]]).max() < 1e-15 and np.abs(modal[:, 2]).max() == pytest.approx(0.01, rel=1e-3)
    # zero crossings: the instantaneous frequency f0 (f1/f0)^(t/T) rises from 1 to 8 Hz
    u = modal[:, 2]
    crossings = t[1:][(u[1:] > 0) & (u[:-1] <= 0) & (t[1:] < 3.0)]
    mid = 0.5 * (crossings[1:] + crossings[:-1])
    assert_allclose(1 / np.diff(crossings), 1.0 * 8.0 ** (mid / 3.0), rtol=0.02)
    # then the posts stop where they are: the phase 2 pi f0 T (f1/f0 - 1) / ln(f1/f0) is held
    held = 0.01 * np.sin(2 * np.pi * 1.0 * 3.0 * (8.0 - 1.0) / np.log(8.0))
    assert abs(held) > 1e-3  # the sweep does not happen to end at a zero
    assert_allclose(u[t >= 3.0], held, rtol=1e-9)


def test_rig_sweep_ends_without_a_step():
    """The default sweep's posts stop where they are: the tire loads just after the sweep's end
    change no more than between the samples before it (not a 7.6 mm step and an 827 N jolt)."""
    sweep = vm.RigSweep()
    car = vm.presets["sedan"]
    response = vm.simulate(car.vehicle, car.suspension, sweep, 10.0, duration_s=sweep.sweep_s + 1.0)
    end = np.searchsorted(response.time_s, sweep.sweep_s)
    road_steps = np.abs(np.diff(response["road_1"]))
    assert road_steps[end:].max() <= road_steps[end - 5 : end].max()
    load_steps = np.abs(np.diff(response["tire_load_1"]))
    assert load_steps[end:].max() <= load_steps[end - 5 : end].max()


def test_rig_at_one_frequency_gives_the_frequency_response_in_the_steady_state():
    """Equal start and end frequencies: a sine a sin(2 pi f t); after the transient dies out the
    body's heave is the frequency response's |H| a, with its phase."""
    frequency, amplitude = 1.7, 0.01
    rig = vm.RigSweep(mode="heave", amplitude=amplitude, start_hz=frequency, end_hz=frequency, sweep_s=12.0)
    t = np.arange(0, 12.0, 1e-3)
    assert_allclose(rig.modal_input(t), amplitude * np.sin(2 * np.pi * frequency * t), atol=1e-15)
    car = vm.presets["sedan"]
    response = vm.simulate(car.vehicle, car.suspension, rig, 5.0, duration_s=12.0, sample_rate_hz=1000.0)
    h = vm.frequency_response(car.vehicle, car.suspension, [frequency])["body_heave", "heave"][0]
    late = response.time_s >= 8.0
    steady = amplitude * np.abs(h) * np.sin(2 * np.pi * frequency * response.time_s + np.angle(h))
    assert_allclose(response["body_heave"][late], steady[late], atol=1e-4 * amplitude * np.abs(h))


def _tracks(road: vm.RandomRoad, spacing: float) -> np.ndarray:
    x = np.arange(0, road.length - SEDAN.wheelbase - 1, spacing)
    return -road.track_profiles(x, SEDAN, spacing)  # elevations


def test_random_road_spectrum_is_iso8608_and_its_coherence_the_road_model():
    road = vm.RandomRoad.iso8608("C", length=4000.0, seed=3)
    spacing = 0.05
    left, right = _tracks(road, spacing).T
    n, p_left = scipy.signal.welch(left, fs=1 / spacing, nperseg=8192)
    _, p_right = scipy.signal.welch(right, fs=1 / spacing, nperseg=8192)
    _, cross = scipy.signal.csd(left, right, fs=1 / spacing, nperseg=8192)
    band = (n > 0.05) & (n < 5.0)
    expected = vm.iso8608_psd(n[band], "C")
    for psd in (p_left, p_right):
        ratio = psd[band] / expected
        # per octave, averaged over the Welch bins in it
        octaves = np.floor(np.log2(n[band] / 0.05))
        for k in np.unique(octaves):
            assert np.mean(ratio[octaves == k]) == pytest.approx(1.0, rel=0.15), k
    rho = vm.isotropic_coherence(n[band], SEDAN.half_track_front + SEDAN.half_track_rear)
    estimate = cross[band].real / np.sqrt(p_left[band] * p_right[band])
    octaves = np.floor(np.log2(n[band] / 0.05))
    for k in np.unique(octaves):
        assert np.mean(estimate[octaves == k]) == pytest.approx(np.mean(rho[octaves == k]), abs=0.08), k
    assert rho[0] > 0.8 and rho[-1] < 0.1  # the band spans coherent and incoherent wavelengths


def test_random_road_is_reproducible_and_seeds_differ():
    a, b = vm.RandomRoad.iso8608("B", 300.0, seed=1), vm.RandomRoad.iso8608("B", 300.0, seed=1)
    assert_allclose(_tracks(a, 0.05), _tracks(b, 0.05))
    other = _tracks(vm.RandomRoad.iso8608("B", 300.0, seed=2), 0.05)
    assert np.corrcoef(_tracks(a, 0.05)[:, 0], other[:, 0])[0, 1] < 0.5
    full = vm.RandomRoad.iso8608("B", 300.0, seed=1, coherence="full")
    tracks = _tracks(full, 0.05)
    assert_allclose(tracks[:, 0], tracks[:, 1])


def test_random_road_of_no_given_length_follows_the_run():
    """30 s at 25 m/s drives 750 m, past the 500 m a road of its own length is at least: the
    default road is as long as the run needs; a run within 500 m drives the 500 m road."""
    car = vm.presets["sedan"]
    long = vm.simulate(car.vehicle, car.suspension, vm.RandomRoad.iso8608("C"), 25.0, duration_s=30.0,
                       sample_rate_hz=100.0)  # fmt: skip
    needed = np.ceil(25.0 * 30.0 + SEDAN.wheelbase)
    fixed = vm.RandomRoad.iso8608("C", length=needed)
    assert_allclose(long["road_1"], fixed.corner_profiles(car.vehicle, 25.0, long.time_s)[:, 0], rtol=1e-12)
    short = vm.RandomRoad.iso8608("C").corner_profiles(SEDAN, 25.0, TIME)
    assert_allclose(short, vm.RandomRoad.iso8608("C", length=500.0).corner_profiles(SEDAN, 25.0, TIME))


def test_random_road_must_be_long_enough():
    road = vm.RandomRoad.iso8608("C", 50.0)
    with pytest.raises(ValueError, match="length = 50 m is too short"):
        vm.simulate(SEDAN, vm.presets["sedan"].suspension, road, 25.0, duration_s=3.0)


def test_measured_profile_from_csv_one_and_two_tracks():
    x = np.linspace(0, 50, 501)
    text = "distance_m,elevation_m\n" + "\n".join(f"{a},{0.01 * np.sin(a)}" for a in x)
    profile = vm.MeasuredProfile.from_csv(io.StringIO(text))
    t = np.arange(0, 2.0, 0.01)
    zr = profile.corner_profiles(SEDAN, 10.0, t)
    # the first point is under the rear axle at t = 0: the front starts a wheelbase in
    assert_allclose(zr[:, 0], -np.interp(10.0 * t + SEDAN.wheelbase, x, 0.01 * np.sin(x)))
    assert_allclose(zr[:, 3], -np.interp(10.0 * t, x, 0.01 * np.sin(x)))
    assert repr(profile) == "<MeasuredProfile 501 points over 50 m, one track, elevation span 20.0 mm>"
    two = "distance_m,elevation_left_m,elevation_right_m\n0,0,0.01\n10,0.02,0.01\n20,0,0\n"
    zr = vm.MeasuredProfile.from_csv(io.StringIO(two)).corner_profiles(SEDAN, 5.0, np.array([0.0, 1.0]))
    assert zr[1, 0] == pytest.approx(-0.02 * (5.0 + SEDAN.wheelbase) / 10) and zr[1, 1] == pytest.approx(-0.01)


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("distance_m,elevation_m\n0,0\n1,0\n1,0\n", "increase strictly: row 2"),
        ("distance_m,elevation_m\n0,0\n1,nan\n2,0\n", r"elevation_left\[1\] = nan is not finite"),
        ("distance,elevation_m\n0,0\n1,0\n", "needs a distance_m column"),
        ("distance_m,height\n0,0\n1,0\n", "needs elevation_m"),
        ("distance_m,elevation_m\n0,0\n1,x\n", "holds a non-number"),
        ("distance_m,elevation_m\n0,0\n30000,0\n", r"length .* = 30000 is out of range"),
        ("", "empty"),
    ],
)
def test_measured_profile_validation(text, match):
    with pytest.raises(ValueError, match=match):
        vm.MeasuredProfile.from_csv(io.StringIO(text))


def test_measured_profile_too_short_for_the_drive():
    profile = vm.MeasuredProfile(np.array([0.0, 10.0]), np.zeros(2), np.zeros(2))
    with pytest.raises(ValueError, match="too short"):
        profile.corner_profiles(SEDAN, 10.0, np.arange(0, 2.0, 0.01))


def test_event_on_road_adds_the_elevations():
    road = vm.RandomRoad.iso8608("C", 200.0, seed=5)
    bump = vm.CosineBump(height=0.05, length=0.5, side="right", start=3.0)
    both = vm.EventOnRoad(road, bump).corner_profiles(SEDAN, 10.0, TIME)
    assert_allclose(both, road.corner_profiles(SEDAN, 10.0, TIME) + bump.corner_profiles(SEDAN, 10.0, TIME))
    with pytest.raises(ValueError, match=r"EventOnRoad\.event"):
        vm.EventOnRoad(road, road)


@pytest.mark.parametrize(
    ("build", "match"),
    [
        (lambda: vm.CosineBump(height=-0.01), r"CosineBump.height \(Bump height \[m\]\) = -0.01 is out of range"),
        (lambda: vm.CosineBump(length=1e9), r"CosineBump.length .* out of range: allowed"),
        # no event higher than half a metre or shorter than a contact patch (EVENT_*_RANGE_M)
        (
            lambda: vm.CosineBump(height=0.6),
            r"CosineBump.height \(Bump height \[m\]\) = 0.6 .* allowed \[0.0001, 0.5\]",
        ),
        (lambda: vm.CosinePothole(length=0.01), r"CosinePothole.length .* = 0.01 .* allowed \[0.05, 100\]"),
        (lambda: vm.Step(height=-0.6), r"Step.height .* = -0.6 .* allowed \[-0.5, 0.5\]"),
        (lambda: vm.SpeedHump(start=2000.0), r"SpeedHump.start .* = 2000 .* allowed \[0, 1000\]"),
        (lambda: vm.CosinePothole(side="middle"), "CosinePothole.side = 'middle' is not a side: allowed both, left"),
        (lambda: vm.Step(height=0.0), "no step"),
        (lambda: vm.SpeedHump(height=0.4, length=0.6), "too high for a circular arc"),
        (lambda: vm.RigSweep(mode="yaw"), "RigSweep.mode = 'yaw' is not a road mode"),
        (lambda: vm.RandomRoad(seed=-1), "seed = -1 must be an integer >= 0"),
        (lambda: vm.RandomRoad(length=1e6), r"RandomRoad.length \(Road length \[m\]\) = 1e\+06 is out of range"),
        (lambda: vm.RandomRoad(coherence="some"), "not a coherence model"),
        (lambda: vm.RandomRoad.iso8608("Z"), "not an ISO 8608 class"),
    ],
)
def test_event_validation_names_the_field_its_value_and_the_range(build, match):
    with pytest.raises(ValueError, match=match):
        build()
