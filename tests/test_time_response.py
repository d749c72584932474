"""`simulate` for linear designs against scipy.signal.lsim, the sinusoidal steady state of
`frequency_response`, the static solution, and the frequency-domain r.m.s. of `ride_metrics`;
the time-domain W_k filter against |W_k(f)|; bad input."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal
from numpy.testing import assert_allclose

import vehicle_model as vm
from vehicle_model.time_response import wk_filter

SKYHOOK = vm.presets["sedan_skyhook"]
VEHICLE = SKYHOOK.vehicle


def test_linear_simulation_agrees_with_lsim():
    event = vm.CosineBump(height=0.05, length=0.5, side="left")
    resp = vm.simulate(VEHICLE, SKYHOOK.suspension, event, 8.0, duration_s=2.0, sample_rate_hz=500.0)
    modal = resp.values[:, [resp.channels.index(f"road_{i}") for i in range(1, 5)]] @ vm.modal_transform(VEHICLE).T
    _, y, _ = scipy.signal.lsim(vm.state_space(VEHICLE, SKYHOOK.suspension).to_scipy(), modal, resp.time_s)
    for i, name in enumerate(vm.OUTPUT_NAMES):
        scale = np.abs(y[:, i]).max()
        assert_allclose(resp[name], y[:, i], atol=1e-7 * scale + 1e-300, err_msg=name)
    assert np.abs(resp["body_roll"]).max() > 1e-3  # a one-sided bump rolls the body


def _sine_road(wavelength_m: float, amplitude_m: float) -> vm.MeasuredProfile:
    x = np.arange(0.0, 400.0, wavelength_m / 200)
    elevation = amplitude_m * np.sin(2 * np.pi * x / wavelength_m)
    return vm.MeasuredProfile(x, elevation, elevation)


@pytest.mark.parametrize("freq_hz", [1.3, 11.0])
def test_sinusoidal_steady_state_is_the_frequency_response(freq_hz):
    """Both paths the same sine: front corners -A sin(w t + phi0), the rear w/V later. The steady
    state of every channel is Re(H(w) TF zr_hat e^{jwt}) with the complex corner amplitudes."""
    speed, amplitude = 20.0, 0.01
    wavelength = speed / freq_hz
    resp = vm.simulate(VEHICLE, SKYHOOK.suspension, _sine_road(wavelength, amplitude), speed,
                       duration_s=12.0, sample_rate_hz=1000.0)  # fmt: skip
    omega = 2 * np.pi * freq_hz
    # elevation A sin(2 pi s / lambda) with s = V t + w at the front, V t at the rear
    front = -amplitude * np.exp(1j * (omega * VEHICLE.wheelbase / speed - np.pi / 2))
    rear = -amplitude * np.exp(-1j * np.pi / 2)
    modal = vm.modal_transform(VEHICLE) @ np.array([front, front, rear, rear])
    fr = vm.frequency_response(VEHICLE, SKYHOOK.suspension, [freq_hz])
    late = resp.time_s > 8.0
    t = resp.time_s[late]
    for name in ("body_heave", "body_pitch", "driver_accel", "susp_heave", "tire_load_1", "tire_load_3",
                 "actuator_force_1", "actuator_force_4"):  # fmt: skip
        phasor = sum(fr[name, mode][0] * modal[j] for j, mode in enumerate(vm.INPUT_NAMES))
        # least-squares fit of the simulated record to a cos + b sin at the frequency
        basis = np.column_stack([np.cos(omega * t), np.sin(omega * t)])
        (a, b), *_ = np.linalg.lstsq(basis, resp[name][late], rcond=None)
        simulated = a - 1j * b
        assert abs(simulated) == pytest.approx(abs(phasor), rel=3e-3), name
        assert np.degrees(np.angle(simulated / phasor)) == pytest.approx(0.0, abs=0.3), name
    assert np.abs(resp["lltd"]).max() < 1e-9 * np.abs(resp["tire_load_1"]).max()  # the same sine left and right


def test_start_at_rest_in_static_equilibrium_and_settle_on_the_static_solution():
    step = vm.Step(height=0.05, start=0.0)  # the front wheels are on the step at t = 0
    resp = vm.simulate(VEHICLE, SKYHOOK.suspension, step, 10.0, duration_s=8.0)
    # the static solution for a road raised by 5 cm under every wheel: the car rises 5 cm, nothing compresses
    assert resp["body_heave"][-1] == pytest.approx(-0.05, rel=1e-3)
    assert abs(resp["susp_compression_1"][-1]) < 1e-4 and abs(resp["tire_load_3"][-1]) < 1.0
    # at t = 0 the front is raised and the rear is not: at rest, static, with no velocity
    assert resp["road_1"][0] == -0.05 and resp["road_4"][0] == 0.0
    assert abs(resp["driver_accel"][0]) < 1e-9 and resp["actuator_force_1"][0] == 0.0


def test_channel_identities():
    resp = vm.simulate(VEHICLE, SKYHOOK.suspension, vm.CosineBump(), 8.0, duration_s=2.0)
    for i in range(1, 5):
        assert_allclose(resp[f"actuator_power_{i}"], -resp[f"actuator_force_{i}"] * resp[f"susp_rate_{i}"])
        assert_allclose(resp[f"actuator_demand_{i}"], resp[f"actuator_force_{i}"])
        assert np.all(resp[f"bump_stop_force_{i}"] == 0)
        rate = np.gradient(resp[f"susp_compression_{i}"], resp.time_s)
        assert_allclose(resp[f"susp_rate_{i}"][5:-5], rate[5:-5], atol=0.02 * np.abs(rate).max())
    zs = vm.inverse_modal_transform(VEHICLE) @ np.stack([resp[f"susp_{m}"] for m in vm.MODAL_NAMES])
    assert_allclose(zs.T, resp.values[:, [resp.channels.index(f"susp_compression_{i}") for i in range(1, 5)]],
                    atol=1e-12)  # fmt: skip
    # the skyhook actuator both supplies and absorbs energy over a bump
    power = resp["actuator_power_1"]
    assert power.max() > 1.0 and power.min() < -1.0


@pytest.mark.parametrize("freq_hz", [1.0, 5.0, 12.0])
def test_time_domain_wk_weighting_of_a_sine_is_wk_times_the_rms(freq_hz):
    fs = 500.0
    t = np.arange(0, 20.0, 1 / fs)
    accel = np.sin(2 * np.pi * freq_hz * t)
    weighted = wk_filter(accel, fs)
    late = t > 10.0
    ratio = np.sqrt(np.mean(weighted[late] ** 2)) / np.sqrt(np.mean(accel[late] ** 2))
    assert ratio == pytest.approx(float(vm.wk_weighting(freq_hz)), rel=5e-3)


def test_wk_transfer_function_is_the_frequency_weighting():
    numerator, denominator = vm.wk_transfer_function()
    f = np.geomspace(0.05, 400, 60)
    p = 2j * np.pi * f
    assert_allclose(np.polyval(numerator, p) / np.polyval(denominator, p), vm.wk_response(f), rtol=1e-10)


def test_random_road_rms_and_actuator_cost_agree_with_ride_metrics():
    speed = 25.0
    road = vm.Road.iso8608("C", speed)
    sim = vm.simulated_ride_metrics(VEHICLE, SKYHOOK.suspension, road, record_s=60.0, seed=4)
    freq = vm.ride_metrics(VEHICLE, SKYHOOK.suspension, road, band_hz=sim.band_hz)
    assert sim.weighted_accel_rms == pytest.approx(freq.weighted_accel_rms, rel=0.03)
    assert sim.driver_accel_rms == pytest.approx(freq.driver_accel_rms, rel=0.03)
    assert_allclose(sim.tire_load_rms, freq.tire_load_rms, rtol=0.03)
    assert_allclose(sim.suspension_travel_rms, freq.suspension_travel_rms, rtol=0.04)
    assert_allclose(sim.actuator_force_rms, freq.actuator_force_rms, rtol=0.04)
    # the skyhook actuator absorbs energy on balance (physics notes), in both domains
    assert freq.actuator_power_total_mean < 0
    assert sim.actuator_power_total_mean == pytest.approx(freq.actuator_power_total_mean, rel=0.08)


def test_passive_design_has_no_actuator_force_or_power():
    sedan = vm.presets["sedan"]
    metrics = vm.ride_metrics(sedan.vehicle, sedan.suspension, vm.Road.iso8608("C", 25.0))
    assert metrics.actuator_force_rms.tolist() == [0.0] * 4 and metrics.actuator_power_total_mean == 0.0
    assert all(str(p) == "0.0" for p in metrics.actuator_power_mean)  # not -0.0
    assert "actuator_power_mean" in set(metrics.scorecard()["metric"])


def test_contact_loss_is_marked():
    """A sharp 8 cm pothole at 60 km/h: the wheels leave the road; the result says when."""
    resp = vm.simulate(VEHICLE, SKYHOOK.suspension, vm.CosinePothole(depth=0.08, length=0.3), 16.7,
                       duration_s=1.0)  # fmt: skip
    assert resp.physical_until_s is not None
    first = resp.contact_loss_s[0]
    total = resp.total_tire_load(1)
    assert total[resp.time_s < first].min() >= 0 and total[resp.time_s == first][0] < 0
    assert "lifts off" in repr(resp)
    smooth = vm.simulate(VEHICLE, SKYHOOK.suspension, vm.CosineBump(height=0.01, length=3.0), 10.0)
    assert smooth.physical_until_s is None and smooth.contact_loss_s == (None,) * 4


def test_to_frame_and_repr():
    resp = vm.simulate(VEHICLE, SKYHOOK.suspension, vm.SpeedHump(), 5.0, duration_s=2.0, sample_rate_hz=200.0)
    frame = resp.to_frame()
    assert list(frame.columns) == ["time_s", *vm.TIME_CHANNELS] and len(frame) == 401
    assert frame.attrs["units"]["actuator_power_1"] == "W" and frame.attrs["units"]["time_s"] == "s"
    text = repr(resp)
    assert text.startswith("TimeResponse: SpeedHump at 5 m/s") and "401 over 2 s" in text and len(text) < 400
    with pytest.raises(KeyError, match="unknown channel 'nope'"):
        resp["nope"]


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"speed": 0.0}, r"speed \[m/s\] = 0 is out of range: allowed \[0.5, 70\]"),
        ({"speed": "fast"}, "speed .* must be a real number"),
        (
            {"speed": 100.0},
            r"speed \[m/s\] = 100 is out of range.*given in km/h\? \(100 km/h = 27.8 m/s; give speed_kmh",
        ),
        ({"speed": None, "speed_kmh": 300.0}, r"speed_kmh \[km/h\] = 300 is out of range: allowed \[1.8, 252\]"),
        ({"speed_kmh": 36.0}, "give exactly one of speed"),
        ({"duration_s": -1.0}, r"duration_s \[s\] = -1 is out of range"),
        ({"sample_rate_hz": 1e5}, r"sample_rate_hz \[Hz\] = 100000 is out of range: allowed \[50, 5000\]"),
        ({"duration_s": 100.0, "sample_rate_hz": 5000.0}, "asks for 500001 samples: allowed at most 200000"),
        ({"event": "bump"}, "event must be one of CosineBump"),
        ({"control": "skyhook"}, "control must be SemiActive, ActuatorLimit, BumpStop"),
        ({"control": (vm.SemiActive(), vm.ActuatorLimit())}, "at most one damper law"),
    ],
)
def test_bad_input(kwargs, match):
    args = {"event": vm.CosineBump(), "speed": 10.0, **kwargs}
    with pytest.raises(ValueError, match=match):
        vm.simulate(VEHICLE, SKYHOOK.suspension, args.pop("event"), args.pop("speed"), **args)


def test_speed_in_km_h_is_the_same_drive():
    event = vm.CosineBump()
    by_kmh = vm.simulate(VEHICLE, SKYHOOK.suspension, event, speed_kmh=36.0)
    by_mps = vm.simulate(VEHICLE, SKYHOOK.suspension, event, 10.0)
    assert by_kmh.speed == 10.0
    assert_allclose(by_kmh.values, by_mps.values, rtol=0, atol=0)


class BumpOfMyOwn:
    """A road of the user's: not one of the library's events, only the RoadInput protocol."""

    def __init__(self, shape=(4,)):
        self.shape = shape

    def corner_profiles(self, vehicle, speed, time_s):
        zr = vm.CosineBump(side="left").corner_profiles(vehicle, speed, time_s)
        return zr if self.shape == (4,) else zr[:, :2]


def test_any_road_input_is_driven_and_a_wrong_one_is_named():
    own = vm.simulate(VEHICLE, SKYHOOK.suspension, BumpOfMyOwn(), 8.0, control=vm.SemiActive())
    library = vm.simulate(VEHICLE, SKYHOOK.suspension, vm.CosineBump(side="left"), 8.0, control=vm.SemiActive())
    assert_allclose(own.values, library.values, rtol=0, atol=0)
    with pytest.raises(
        ValueError, match=r"BumpOfMyOwn.corner_profiles returned shape \(1501, 2\): allowed \(1501, 4\)"
    ):
        vm.simulate(VEHICLE, SKYHOOK.suspension, BumpOfMyOwn(shape=(2,)), 8.0)


def test_semi_active_damper_held_at_zero_on_a_random_road_is_the_passive_part():
    """The nonlinear path (RK4) on a random road against the frequency domain: a variable damper
    held at 0 leaves the design's passive part, whose ride_metrics are linear."""
    road = vm.Road.iso8608("D", 20.0)
    zero = vm.SemiActive(min_damping_front=0.0, max_damping_front=0.0,
                         min_damping_rear=0.0, max_damping_rear=0.0)  # fmt: skip
    sim = vm.simulated_ride_metrics(VEHICLE, SKYHOOK.suspension, road, control=zero, record_s=30.0, seed=2)
    passive_part = vm.Suspension(SKYHOOK.suspension.stiffness, SKYHOOK.suspension.damping)
    freq = vm.ride_metrics(VEHICLE, passive_part, road, band_hz=sim.band_hz)
    # A 30 s record's r.m.s. scatters about the spectrum's by some 2 % (seeds 1 to 3: -2, -4, 0 %)
    # with the lightly damped body modes of the passive part: 6 % is about three of that.
    assert sim.weighted_accel_rms == pytest.approx(freq.weighted_accel_rms, rel=0.06)
    assert_allclose(sim.tire_load_rms, freq.tire_load_rms, rtol=0.04)
    assert sim.actuator_force_rms.tolist() == [0.0] * 4
    assert "SemiActive" in repr(sim) and len(repr(sim)) < 400
