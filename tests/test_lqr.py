"""The LQR frontier: Lyapunov r.m.s. against frequency-domain integrals, the quarter-car model
against the hand-derived one, and optimality against every passive and skyhook design of a grid."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from reference import quarter_car_by_hand

import vehicle_model as vm
from vehicle_model.lqr import closed_loop_response, closed_loop_rms, road_velocity_intensity

SEDAN = vm.presets["sedan"].vehicle
ROAD = vm.Road.iso8608("C", 22.0)
FREQ = np.geomspace(1e-5, 1e5, 400_001)  # wide and dense: the integrals below are over all frequencies


def _spectral_rms(car, gain, road) -> np.ndarray:
    """R.m.s. of body acceleration, tire load and travel by integrating |H|^2 times the road
    velocity PSD, (2 pi f)^2 times the road's own displacement PSD, over frequency. Beyond the
    grid the integrands fall as 1/f^2 (above) and tend to a constant (below): those tails,
    psd(f_max) f_max and psd(f_min) f_min, are added."""
    velocity_psd = (2 * np.pi * FREQ) ** 2 * road.temporal_psd(FREQ)
    psd = np.abs(closed_loop_response(car, gain, FREQ)) ** 2 * velocity_psd[:, None]
    return np.sqrt(np.trapezoid(psd, FREQ, axis=0) + psd[-1] * FREQ[-1] + psd[0] * FREQ[0])


def test_corner_quarter_cars_carry_the_static_loads_of_their_corners():
    loads = vm.static_tire_loads(SEDAN)
    front, rear = (vm.corner_quarter_car(SEDAN, axle) for axle in ("front", "rear"))
    assert front.static_load == pytest.approx(loads[0], rel=1e-12)
    assert rear.static_load == pytest.approx(loads[2], rel=1e-12)
    assert front.sprung_mass + rear.sprung_mass == pytest.approx(SEDAN.sprung_mass / 2, rel=1e-12)
    assert (front.unsprung_mass, front.tire_rate) == (SEDAN.unsprung_mass_front, SEDAN.tire_rate_front)
    assert (rear.unsprung_mass, rear.tire_rate) == (SEDAN.unsprung_mass_rear, SEDAN.tire_rate_rear)


def test_road_velocity_is_white_with_the_roads_own_spectrum():
    freq = np.array([0.2, 3.0, 40.0])
    one_sided = (2 * np.pi * freq) ** 2 * ROAD.temporal_psd(freq)
    np.testing.assert_allclose(one_sided, 2 * road_velocity_intensity(ROAD), rtol=1e-12)
    with pytest.raises(ValueError, match=r"waviness = 2.5: the LQR frontier needs a white road velocity"):
        road_velocity_intensity(vm.Road(roughness=64e-6, speed=20.0, waviness=2.5))


def test_passive_closed_loop_is_the_hand_derived_quarter_car():
    """u = k zs + c zs' + b zb' as a state feedback gives the responses of the quarter car
    solved by Cramer's rule (per unit road displacement: divide by j w)."""
    car = vm.corner_quarter_car(SEDAN, "rear")
    k, c, b = 25e3, 1700.0, 3000.0
    freq = np.geomspace(0.1, 50.0, 60)
    by_hand = quarter_car_by_hand(car.sprung_mass, car.unsprung_mass, k, c, b, car.tire_rate, freq)
    per_displacement = closed_loop_response(car, car.passive_gain(k, c, b), freq) * by_hand["s"][:, None]
    np.testing.assert_allclose(per_displacement[:, 0], by_hand["s"] ** 2 * by_hand["body"], rtol=1e-9)
    np.testing.assert_allclose(per_displacement[:, 1], by_hand["tire_load"], rtol=1e-9)
    np.testing.assert_allclose(per_displacement[:, 2], by_hand["travel"], rtol=1e-9)


@pytest.mark.parametrize("axle", ["front", "rear"])
@pytest.mark.parametrize("weight", [0.3, 30.0, 3000.0])
def test_lyapunov_rms_equals_the_frequency_domain_integral(axle, weight):
    car = vm.corner_quarter_car(SEDAN, axle)
    gain = vm.lqr_gain(car, weight, 100.0)
    lyapunov = closed_loop_rms(car, gain, ROAD)
    spectral = _spectral_rms(car, gain, ROAD)
    np.testing.assert_allclose(
        [lyapunov["accel_rms"], lyapunov["tire_load_rms"], lyapunov["travel_rms"]], spectral, rtol=1e-7
    )


def test_no_passive_or_skyhook_design_beats_the_lqr_design_for_its_weights():
    """LQR minimises J = E[a^2] + rho_load E[DLC^2] + rho_travel E[zs^2] over every stabilising
    state feedback; springs, dampers and skyhook dampers are such feedbacks."""
    car = vm.corner_quarter_car(SEDAN, "front")
    travel_weight = 100.0
    frontier = vm.lqr_frontier(SEDAN, ROAD, "front", np.geomspace(0.1, 1e4, 9), travel_weight)
    lqr_cost = frontier.accel_rms**2 + frontier.road_holding_weights * frontier.dynamic_load_coefficient**2
    lqr_cost = lqr_cost + travel_weight * frontier.travel_rms**2
    checked = 0
    for k, c, b in itertools.product(np.geomspace(5e3, 150e3, 7), np.geomspace(100.0, 2e4, 7), [0.0, 2e3, 8e3, 2e4]):
        r = closed_loop_rms(car, car.passive_gain(k, c, b), ROAD)
        cost = r["accel_rms"] ** 2 + frontier.road_holding_weights * r["dynamic_load_coefficient"] ** 2
        cost = cost + travel_weight * r["travel_rms"] ** 2
        assert np.all(cost >= lqr_cost * (1 - 1e-9)), (k, c, b)
        checked += 1
    assert checked == 7 * 7 * 4


def test_no_passive_or_skyhook_design_has_less_acceleration_at_the_same_road_holding():
    """With travel all but free (the default weight), the frontier bounds the acceleration of
    every design of the grid at that design's own DLC (the frontier interpolated between weights)."""
    frontier = vm.lqr_frontier(SEDAN, ROAD, "front", np.geomspace(1e-3, 1e5, 200))
    car = frontier.car
    compared = 0
    for k, c, b in itertools.product(np.geomspace(5e3, 150e3, 9), np.geomspace(100.0, 2e4, 9), [0.0, 2e3, 8e3, 2e4]):
        r = closed_loop_rms(car, car.passive_gain(k, c, b), ROAD)
        dlc = r["dynamic_load_coefficient"]
        if not frontier.dynamic_load_coefficient.min() <= dlc <= frontier.dynamic_load_coefficient.max():
            continue
        best = np.interp(dlc, frontier.dynamic_load_coefficient[::-1], frontier.accel_rms[::-1])
        assert r["accel_rms"] >= best, (k, c, b)
        compared += 1
    assert compared > 300


def test_frontier_trades_comfort_for_road_holding():
    frontier = vm.lqr_frontier(SEDAN, ROAD, "rear")
    assert np.all(np.diff(frontier.accel_rms) > 0)
    assert np.all(np.diff(frontier.dynamic_load_coefficient) < 0)
    # The passive rear corner of the sedan sits above the frontier at its own road holding.
    car = frontier.car
    passive = closed_loop_rms(car, car.passive_gain(25e3, 1700.0), ROAD)
    at_same_grip = np.interp(passive["dynamic_load_coefficient"], frontier.dynamic_load_coefficient[::-1],
                             frontier.accel_rms[::-1])  # fmt: skip
    assert passive["accel_rms"] > at_same_grip
    text = repr(frontier)
    assert text.startswith("LQRFrontier(rear corner: M 310 kg") and "[" not in text and len(text) < 300
    assert list(frontier.to_frame().columns)[:2] == ["road_holding_weight", "accel_rms"]


def test_bad_frontier_requests():
    with pytest.raises(ValueError, match=r"axle = 'middle': allowed front, rear"):
        vm.lqr_frontier(SEDAN, ROAD, "middle")
    car = vm.corner_quarter_car(SEDAN, "front")
    with pytest.raises(ValueError, match=r"road_holding_weight rho_load .* = 0 is out of range"):
        vm.lqr_gain(car, 0.0, 100.0)
    with pytest.raises(ValueError, match=r"travel_weight rho_travel .* = -1 is out of range"):
        vm.lqr_gain(car, 1.0, -1.0)
    with pytest.raises(ValueError, match=r"1 to 200 weights"):
        vm.lqr_frontier(SEDAN, ROAD, "front", np.ones(201))
    with pytest.raises(ValueError, match="not stable"):
        closed_loop_rms(car, car.passive_gain(20e3, 1000.0, -5e3), ROAD)
