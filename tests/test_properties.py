"""Property-based checks over random designs within the parameter slider ranges: valid,
stable designs never give non-finite numbers, and invalid ones always raise ValueError."""

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import vehicle_model as vm

FAST = settings(max_examples=50, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
FREQ = np.logspace(-1, 2, 25)
VEHICLE_SPECS = {spec.name: spec for spec in vm.parameter_specs(vm.Vehicle)}
RATE_SPECS = {spec.name: spec for spec in vm.parameter_specs(vm.ModalRates)}
COUPLINGS = {
    "heave_pitch_stiffness": ("heave_stiffness", "pitch_stiffness"),
    "roll_warp_stiffness": ("roll_stiffness", "warp_stiffness"),
    "heave_pitch_damping": ("heave_damping", "pitch_damping"),
    "roll_warp_damping": ("roll_damping", "warp_damping"),
}
ABSOLUTE = ("heave_absolute_damping", "pitch_absolute_damping", "roll_absolute_damping")


def in_slider(spec: vm.ParameterSpec) -> st.SearchStrategy[float]:
    """Values in the slider's range, off the gap above 0 no real damper has (`usual_least_nonzero`:
    the slider's steps skip it, `test_unit_slips`)."""
    least = spec.usual_least_nonzero
    if least > 0 and spec.slider_min <= 0:
        return st.just(0.0) | st.floats(least, spec.slider_max, allow_nan=False)
    return st.floats(spec.slider_min, spec.slider_max, allow_nan=False)


@st.composite
def vehicle_numbers(draw) -> dict:
    numbers = {name: draw(in_slider(spec)) for name, spec in VEHICLE_SPECS.items() if not name.startswith("driver")}
    # a seat within the wheelbase and the narrower track is on the car whatever the rules
    numbers["driver_x"] = draw(st.floats(-numbers["cg_to_rear"], numbers["cg_to_front"]))
    half = min(numbers["half_track_front"], numbers["half_track_rear"])
    numbers["driver_y"] = draw(st.floats(-half, half))
    return numbers


@st.composite
def modal_rate_numbers(draw, absolute: bool) -> dict:
    numbers = {}
    for name, spec in RATE_SPECS.items():
        if name in COUPLINGS or name in ABSOLUTE:
            continue
        # strictly positive damping: every mode is damped, so a passive design is stable
        low = max(spec.slider_min, 0.02 * spec.slider_max)
        numbers[name] = draw(st.floats(low, spec.slider_max))
    for name, (first, second) in COUPLINGS.items():
        numbers[name] = draw(st.floats(-0.95, 0.95)) * math.sqrt(numbers[first] * numbers[second])
    for name in ABSOLUTE:
        numbers[name] = draw(in_slider(RATE_SPECS[name])) if absolute else 0.0
    return numbers


def assert_finite_modes(frame) -> None:
    assert len(frame) == 7
    for column in ("natural_freq_hz", "damped_freq_hz", "damping_ratio"):
        assert np.all(np.isfinite(frame[column].to_numpy(dtype=float))), column
    shapes = frame[["body_heave", "body_pitch", "body_roll", "wheel_heave", "wheel_pitch", "wheel_roll", "wheel_warp"]]
    assert np.all(np.isfinite(shapes.to_numpy(dtype=complex)))


@FAST
@given(vehicle_numbers(), modal_rate_numbers(absolute=False))
def test_passive_designs_are_stable_and_finite(vehicle, rates):
    car = vm.Vehicle(**vehicle)
    susp = vm.ModalRates(**rates).to_suspension()
    assert vm.stability(car, susp).stable
    frame = vm.modes(car, susp)
    assert_finite_modes(frame)
    assert np.all(frame["damping_ratio"] > 0)
    fr = vm.frequency_response(car, susp, FREQ)
    assert np.all(np.isfinite(fr.values))
    # the body follows a slow road heave and pitch, whatever the design
    dc = vm.frequency_response(car, susp, [0.0])
    assert abs(dc["body_heave", "heave"][0] - 1) < 1e-8
    assert abs(dc["body_pitch", "pitch"][0] - 1) < 1e-8
    # a passive design takes power from the road, never gives it back
    w = 2 * np.pi * FREQ
    for road, zr in vm.unit_road_inputs(car).items():
        loads = np.column_stack([fr[f"tire_load_{i}", road] for i in range(1, 5)])
        power = -0.5 * w * np.imag(loads @ zr)
        assert np.all(power >= -1e-9 * np.max(np.abs(power)))


@FAST
@given(vehicle_numbers(), modal_rate_numbers(absolute=True))
def test_active_designs_are_finite_or_refused(vehicle, rates):
    car = vm.Vehicle(**vehicle)
    susp = vm.ModalRates(**rates).to_suspension()
    assert_finite_modes(vm.modes(car, susp))
    verdict = vm.stability(car, susp)
    if verdict.stable:
        assert np.all(np.isfinite(vm.frequency_response(car, susp, FREQ).values))
    else:
        try:
            vm.frequency_response(car, susp, FREQ)
        except vm.UnstableDesignError:
            pass
        else:
            raise AssertionError("an unstable design gave a frequency response")


@FAST
@given(
    vehicle_numbers(),
    st.sampled_from(list(VEHICLE_SPECS)),
    st.sampled_from([0.0, -1.0, -1e3, math.nan, math.inf, -math.inf, True, "1.0", None]),
)
def test_invalid_vehicles_always_raise(vehicle, name, bad):
    if name.startswith("driver") and isinstance(bad, float) and math.isfinite(bad):
        bad = 100.0 if bad >= 0 else -100.0  # any finite seat on the car is valid: put it far off
    try:
        vm.Vehicle(**{**vehicle, name: bad})
    except ValueError as error:
        assert name in str(error)
    else:
        raise AssertionError(f"Vehicle accepted {name} = {bad!r}")


@FAST
@given(
    modal_rate_numbers(absolute=False),
    st.sampled_from(list(COUPLINGS)),
    st.floats(1.001, 10.0),
    st.sampled_from([-1.0, 1.0]),
)
def test_couplings_beyond_the_geometric_mean_always_raise(rates, coupling, factor, sign):
    first, second = COUPLINGS[coupling]
    rates = {**rates, coupling: sign * factor * math.sqrt(rates[first] * rates[second])}
    try:
        vm.ModalRates(**rates)
    except ValueError:
        pass
    else:
        raise AssertionError(f"ModalRates accepted {coupling} = {rates[coupling]:g}")


@FAST
@given(
    modal_rate_numbers(absolute=False),
    st.sampled_from([n for n in RATE_SPECS if n not in COUPLINGS and n not in ABSOLUTE]),
    st.floats(-1e6, -1e-3),
)
def test_negative_rates_always_raise(rates, name, bad):
    try:
        vm.ModalRates(**{**rates, name: bad})
    except ValueError as error:
        assert name in str(error)
    else:
        raise AssertionError(f"ModalRates accepted {name} = {bad:g}")


QC_SPECS = {spec.name: spec for spec in vm.parameter_specs(vm.QuarterCar)}


@FAST
@given(st.fixed_dictionaries({name: in_slider(spec) for name, spec in QC_SPECS.items()}))
def test_quarter_cars_are_finite_or_refused(numbers):
    car = vm.QuarterCar(**numbers)
    frame = vm.quarter_car_modes(car)
    assert len(frame) == 2
    assert np.all(np.isfinite(frame["natural_freq_hz"].to_numpy(dtype=float)))
    assert np.all(np.isfinite(frame["damping_ratio"].to_numpy(dtype=float)))
    if frame.attrs["stability"].stable:
        fr = vm.quarter_car_response(car, FREQ)
        assert np.all(np.isfinite(fr.values))
        assert abs(vm.quarter_car_response(car, [0.0])["body_heave", "road"][0] - 1) < 1e-9
