"""The seed's 2-DOF quarter car (Chapter 1, Figs. 1.6-1.8 and 1.11) against its closed form.

The closed form is in `reference.py`: the determinant of the 2x2 dynamic stiffness and
Cramer's rule, D(s) = (M s^2 + (c+b) s + k)(m s^2 + c s + k + kT) - (c s + k)((c+b) s + k).
"""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference import (
    hurwitz_stable_quartic,
    natural_and_ratio,
    quarter_car_by_hand,
    quarter_car_polynomial,
    quarter_car_roots,
    undamped_quarter_car_hz,
)

import vehicle_model as vm

M, m, k, kT = 1400.0, 140.0, 80e3, 3200e3  # seed Fig. 1.6
CRITICAL = 2 * math.sqrt(k * M)
FREQ = np.logspace(-1, 2, 301)  # 0.1 to 100 Hz, as Figs. 1.7 and 1.8

DESIGNS = {
    "25 % relative": (0.25 * CRITICAL, 0.0),
    "50 % relative": (0.50 * CRITICAL, 0.0),
    "25 % relative + 50 % skyhook": (0.25 * CRITICAL, 0.50 * CRITICAL),
    "pure skyhook": (0.0, 0.7 * CRITICAL),
}


def seed_car(c: float, b: float) -> vm.QuarterCar:
    return vm.QuarterCar(sprung_mass=M, unsprung_mass=m, spring_rate=k, tire_rate=kT, damping=c, absolute_damping=b)


@pytest.mark.parametrize(("c", "b"), DESIGNS.values(), ids=DESIGNS.keys())
def test_responses_equal_the_closed_form(c, b):
    fr = vm.quarter_car_response(seed_car(c, b), FREQ)
    ref = quarter_car_by_hand(M, m, k, c, b, kT, FREQ)
    assert_allclose(fr["body_heave", "road"], ref["body"], rtol=1e-9)
    assert_allclose(fr["wheel_heave", "road"], ref["wheel"], rtol=1e-9)
    assert_allclose(fr["tire_load", "road"], ref["tire_load"], rtol=1e-8, atol=1e-6)
    assert_allclose(fr["susp_travel", "road"], ref["travel"], rtol=1e-8, atol=1e-12)
    assert_allclose(fr["body_accel", "road"], ref["s"] ** 2 * ref["body"], rtol=1e-9)


def test_with_damping_ratios_uses_the_bodys_critical_damping():
    car = vm.QuarterCar.with_damping_ratios(
        sprung_mass=M, unsprung_mass=m, spring_rate=k, tire_rate=kT, damping_ratio=0.25, absolute_damping_ratio=0.5
    )
    assert_allclose(car.damping, 0.25 * 2 * math.sqrt(80e3 * 1400), rtol=1e-12)
    assert_allclose(car.absolute_damping, 0.5 * 2 * math.sqrt(80e3 * 1400), rtol=1e-12)


def test_low_frequency_the_body_follows_the_road_and_tire_load_vanishes():
    b = 0.3 * CRITICAL
    fr = vm.quarter_car_response(seed_car(0.25 * CRITICAL, b), [0.0, 1e-5])
    # to first order in w the skyhook lags the body by w b / k (the spring must push it along)
    lag = 2 * math.pi * 1e-5 * b / k
    assert_allclose(fr["body_heave", "road"], [1.0, 1.0], atol=2 * lag)
    assert_allclose(fr["wheel_heave", "road"], [1.0, 1.0], atol=2 * lag)
    assert_allclose(fr["body_heave", "road"][0], 1.0, atol=1e-12)
    assert_allclose(fr["tire_load", "road"][0], 0.0, atol=1e-6)
    # the skyhook force on the body, b w, reacts through the tire
    assert abs(fr["tire_load", "road"][1]) < 2 * b * 2 * math.pi * 1e-5
    assert_allclose(fr["susp_travel", "road"][0], 0.0, atol=1e-12)


def test_high_frequency_the_body_is_isolated():
    fr = vm.quarter_car_response(seed_car(0.25 * CRITICAL, 0.0), [100.0])
    # Above wheel hop |zb/zr| falls like (c w)(kT)/(M m w^4): far below 1 %.
    assert abs(fr["body_heave", "road"][0]) < 1e-2
    # With the body still, zu/zr ~ kT / (k + kT - m w^2), and the tire load is kT (zu/zr - 1).
    w = 2 * math.pi * 100.0
    assert_allclose(fr["tire_load", "road"][0], kT * (kT / (k + kT - m * w**2) - 1), rtol=0.01)


@pytest.mark.parametrize("ratio", [0.25, 0.5])
def test_seed_fig_1_6_modes(ratio):
    """Seed: the body mode 'is about 1 Hz whereas the second is above 20 Hz'."""
    c = ratio * CRITICAL
    frame = vm.quarter_car_modes(seed_car(c, 0.0)).set_index("name")
    assert list(frame.index) == ["body", "wheel hop"]
    assert 1.0 < frame.at["body", "natural_freq_hz"] < 1.3
    assert frame.at["wheel hop", "natural_freq_hz"] > 20.0
    roots = quarter_car_roots(M, m, k, c, 0.0, kT)
    body_hz, body_ratio = natural_and_ratio(roots[0], roots[1])
    wheel_hz, wheel_ratio = natural_and_ratio(roots[2], roots[3])
    assert_allclose(frame.at["body", "natural_freq_hz"], body_hz, rtol=1e-8)
    assert_allclose(frame.at["body", "damping_ratio"], body_ratio, rtol=1e-8)
    assert_allclose(frame.at["wheel hop", "natural_freq_hz"], wheel_hz, rtol=1e-8)
    assert_allclose(frame.at["wheel hop", "damping_ratio"], wheel_ratio, rtol=1e-8)
    wd = abs(roots[0].imag) / (2 * np.pi)
    assert_allclose(frame.at["body", "damped_freq_hz"], wd, rtol=1e-8)
    assert not frame["overdamped"].any()


def test_undamped_natural_frequencies_are_the_roots_of_the_characteristic_equation():
    frame = vm.quarter_car_modes(seed_car(0.0, 0.0)).set_index("name")
    body_hz, wheel_hz = undamped_quarter_car_hz(M, m, k, kT)
    assert_allclose(frame.at["body", "natural_freq_hz"], body_hz, rtol=1e-9)
    assert_allclose(frame.at["wheel hop", "natural_freq_hz"], wheel_hz, rtol=1e-9)
    assert_allclose(frame["damping_ratio"], 0.0, atol=1e-9)
    # The textbook estimates: sqrt(k kT / (k + kT) / M) and sqrt((k + kT) / m).
    assert_allclose(body_hz, math.sqrt(k * kT / (k + kT) / M) / (2 * math.pi), rtol=2e-3)
    assert_allclose(wheel_hz, math.sqrt((k + kT) / m) / (2 * math.pi), rtol=2e-3)


def test_body_mode_shape():
    c, b = 0.25 * CRITICAL, 0.5 * CRITICAL
    frame = vm.quarter_car_modes(seed_car(c, b)).set_index("name")
    s = quarter_car_roots(M, m, k, c, b, kT)[:2]
    s = s[np.argmax(s.imag)]
    # first row of the dynamic stiffness: (M s^2 + (c+b) s + k) zb = (c s + k) zu
    wheel_over_body = (M * s**2 + (c + b) * s + k) / (c * s + k)
    shape = frame.loc["body"]
    ratio = shape["wheel"] / shape["body"]
    # the eigenvector may be that of s or of its conjugate
    assert np.isclose(ratio, wheel_over_body, rtol=1e-6) or np.isclose(ratio, np.conj(wheel_over_body), rtol=1e-6)
    assert abs(shape["body"]) == pytest.approx(1.0)


def test_heavy_skyhook_gives_an_overdamped_body_mode():
    b = 4.0 * CRITICAL  # far above critical: two real body roots
    frame = vm.quarter_car_modes(seed_car(0.1 * CRITICAL, b)).set_index("name")
    roots = quarter_car_roots(M, m, k, 0.1 * CRITICAL, b, kT)
    real = np.sort(roots[np.abs(roots.imag) < 1e-9].real)
    assert real.size == 2
    s1, s2 = real
    body = frame.loc["body"]
    assert bool(body["overdamped"])
    assert body["damping_ratio"] > 1
    assert body["damped_freq_hz"] == 0
    assert_allclose(body["natural_freq_hz"], math.sqrt(s1 * s2) / (2 * math.pi), rtol=1e-8)
    assert_allclose(body["damping_ratio"], -(s1 + s2) / (2 * math.sqrt(s1 * s2)), rtol=1e-8)
    assert not bool(frame.at["wheel hop", "overdamped"])


def test_seed_damping_trade_off():
    """Seed Fig. 1.7: more relative damping lowers the body peak but worsens isolation
    between the resonances; the skyhook lowers the peak without that penalty."""
    freq = np.linspace(0.5, 20.0, 400)
    mag = {
        name: np.abs(vm.quarter_car_response(seed_car(c, b), freq)["body_heave", "road"])
        for name, (c, b) in DESIGNS.items()
    }
    band = (freq > 3) & (freq < 8)
    assert mag["50 % relative"].max() < mag["25 % relative"].max()
    assert np.all(mag["50 % relative"][band] > mag["25 % relative"][band])
    assert mag["25 % relative + 50 % skyhook"].max() < mag["25 % relative"].max()
    assert np.all(mag["25 % relative + 50 % skyhook"][band] < mag["25 % relative"][band])


@pytest.mark.parametrize("margin", [0.98, 1.02])
def test_negative_skyhook_stability_agrees_with_routh_hurwitz(margin):
    c = 0.25 * CRITICAL
    # find the critical (negative) absolute damping by bisection on the Hurwitz test
    low, high = -20 * CRITICAL, 0.0
    for _ in range(200):
        mid = 0.5 * (low + high)
        if hurwitz_stable_quartic(quarter_car_polynomial(M, m, k, c, mid, kT)):
            high = mid
        else:
            low = mid
    b = margin * high
    car = seed_car(c, b)
    frame = vm.quarter_car_modes(car)
    verdict = frame.attrs["stability"]
    expected = hurwitz_stable_quartic(quarter_car_polynomial(M, m, k, c, b, kT))
    assert verdict.stable == expected
    if expected:
        vm.quarter_car_response(car, [1.0])
    else:
        with pytest.raises(vm.UnstableDesignError):
            vm.quarter_car_response(car, [1.0])
