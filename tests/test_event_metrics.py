"""Event metrics against closed forms: ISO 2631-1 measures of a sine and of a half-sine shock,
time without load, actuator power supplied and absorbed."""

from __future__ import annotations

import numpy as np
import pytest

import vehicle_model as vm

FS = 1000.0
STATIC = (3000.0, 3000.0, 2500.0, 2500.0)


def record(duration_s: float, **channels: np.ndarray) -> vm.TimeResponse:
    t = np.arange(round(duration_s * FS) + 1) / FS
    values = np.zeros((t.size, len(vm.TIME_CHANNELS)))
    for name, series in channels.items():
        values[:, vm.TIME_CHANNELS.index(name)] = series(t) if callable(series) else series
    loads = values[:, [vm.TIME_CHANNELS.index(f"tire_load_{i}") for i in range(1, 5)]] + np.array(STATIC)
    contact = tuple(float(t[np.argmax(c < 0)]) if np.any(c < 0) else None for c in loads.T)
    return vm.TimeResponse(t, values, vm.TIME_CHANNELS, vm.TIME_CHANNEL_UNITS, 10.0, None, None, STATIC,
                           contact, (0, 0, 0, 0), None, None)  # fmt: skip


def test_sine_measures():
    """aw = A sin(2 pi f t) over whole periods: r.m.s. A/sqrt2, VDV = A (3T/8)^(1/4), crest sqrt2,
    MTVV = A/sqrt2 (every 1 s window past the first holds whole periods)."""
    amplitude, freq, duration = 0.8, 4.0, 10.0
    m = vm.event_metrics(record(duration, driver_accel_weighted=lambda t: amplitude * np.sin(2 * np.pi * freq * t)))
    assert m.weighted_accel_rms == pytest.approx(amplitude / np.sqrt(2), rel=1e-6)
    assert m.vdv == pytest.approx(amplitude * (3 * duration / 8) ** 0.25, rel=1e-6)
    assert m.crest_factor == pytest.approx(np.sqrt(2), rel=1e-4)  # the sampled peak
    assert m.mtvv == pytest.approx(amplitude / np.sqrt(2), rel=1e-4)
    assert not m.extra_measures_needed  # steady vibration: the r.m.s. suffices


def test_half_sine_shock_asks_for_vdv_and_mtvv():
    """One half-sine pulse of 0.1 s and 5 m/s^2 in 20 s of quiet: VDV = A (3 tp / 8)^(1/4), the
    1 s running r.m.s. at most A sqrt(tp / 2), and the crest factor far above 9."""
    amplitude, pulse, start, duration = 5.0, 0.1, 2.0, 20.0

    def shock(t):
        inside = (t >= start) & (t <= start + pulse)
        return np.where(inside, amplitude * np.sin(np.pi * (t - start) / pulse), 0.0)

    m = vm.event_metrics(record(duration, driver_accel_weighted=shock))
    rms = amplitude * np.sqrt(pulse / 2 / duration)
    assert m.weighted_accel_rms == pytest.approx(rms, rel=1e-4)
    assert m.vdv == pytest.approx(amplitude * (3 * pulse / 8) ** 0.25, rel=1e-4)
    assert m.mtvv == pytest.approx(amplitude * np.sqrt(pulse / 2), rel=1e-4)
    assert m.crest_factor == pytest.approx(amplitude / rms, rel=1e-4) and m.crest_factor > 9
    assert m.extra_measures_needed and any("crest factor" in r for r in m.extra_measures_reasons)
    assert any("MTVV" in r for r in m.extra_measures_reasons) and any("VDV" in r for r in m.extra_measures_reasons)


def test_a_shock_says_the_standard_asks_for_vdv_and_mtvv_whose_values_do_not_depend_on_the_record():
    """The same bump over 3 s and 12 s: the car is still by 3 s, so VDV and MTVV are the same,
    while aw, an average over the record, falls as 1/sqrt(T); the summary says which to use."""
    car = vm.presets["sedan"]
    short, long = (vm.event_metrics(vm.simulate(car.vehicle, car.suspension, vm.CosineBump(), 10.0, duration_s=d))
                   for d in (3.0, 12.0))  # fmt: skip
    assert long.vdv == pytest.approx(short.vdv, rel=1e-4) and long.mtvv == pytest.approx(short.mtvv, rel=1e-4)
    assert long.weighted_accel_rms == pytest.approx(short.weighted_accel_rms * np.sqrt(3.0 / 12.0), rel=1e-3)
    for metrics in (short, long):
        assert "ISO 2631-1 asks for VDV and MTVV" in repr(metrics), repr(metrics)
    assert f"a_w depends on the {long.duration_s:g} s record" in long.standard_measures
    road = vm.simulate(car.vehicle, car.suspension, vm.RandomRoad.iso8608("C"), 20.0, duration_s=10.0)
    assert "the r.m.s. a_w suffices" in repr(vm.event_metrics(road))


def test_tire_unloaded_time_and_peak_load_change():
    """Tire 3 carries -1.5 times its static load from 1.0 s to 1.25 s: 0.25 s without load."""
    load = lambda t: np.where((t >= 1.0) & (t < 1.25), -1.5 * STATIC[2], 0.1 * STATIC[2])  # noqa: E731
    m = vm.event_metrics(record(3.0, tire_load_3=load))
    assert m.time_without_load_s == pytest.approx((0.0, 0.0, 0.25, 0.0), abs=1.5 / FS)
    assert m.physical_until_s == pytest.approx(1.0)
    assert m.tire_load_peak[2] == pytest.approx(1.5 * STATIC[2])


def test_actuator_power_supplied_and_absorbed():
    """P = P0 sin(w t) + P1 over whole periods: mean P1; supplied mean of max(P, 0), absorbed of max(-P, 0)."""
    p0, p1 = 200.0, 0.0
    m = vm.event_metrics(record(4.0, actuator_power_2=lambda t: p0 * np.sin(2 * np.pi * 2.0 * t) + p1,
                                actuator_force_2=lambda t: 300.0 * np.cos(2 * np.pi * 2.0 * t)))  # fmt: skip
    assert m.actuator_power_mean[1] == pytest.approx(0.0, abs=1e-9)
    assert m.actuator_power_supplied_mean[1] == pytest.approx(p0 / np.pi, rel=1e-4)  # trapezoids across the kinks
    assert m.actuator_power_absorbed_mean[1] == pytest.approx(p0 / np.pi, rel=1e-4)
    assert m.actuator_power_peak[1] == pytest.approx(p0, rel=1e-6)
    assert m.actuator_force_rms[1] == pytest.approx(300.0 / np.sqrt(2), rel=1e-5)
    assert m.actuator_force_peak[1] == pytest.approx(300.0)


def test_a_simulated_hump_and_the_table():
    car = vm.presets["sedan_skyhook"]
    resp = vm.simulate(car.vehicle, car.suspension, vm.SpeedHump(), 6.0, control=vm.BumpStop(rattle_space_front=0.03))
    m = vm.event_metrics(resp)
    assert m.suspension_travel_peak[0] == pytest.approx(np.abs(resp["susp_compression_1"]).max())
    assert m.rattle_space.tolist() == [0.03, 0.03, 0.08, 0.08] and m.bump_stop_engagements == resp.bump_stop_engagements
    assert m.rattle_space_used[0] == pytest.approx(m.suspension_travel_peak[0] / 0.03)
    assert (m.rattle_space_used[0] > 1) == (resp.bump_stop_engagements[0] > 0)
    # the skyhook actuator both supplies and absorbs energy over the hump
    assert m.actuator_power_supplied_mean[0] > 0 and m.actuator_power_absorbed_mean[0] > 0
    frame = m.to_frame()
    assert {"weighted_accel_rms", "vdv", "mtvv", "actuator_power_total_mean"} <= set(frame["metric"])
    assert len(repr(m)) < 400 and "VDV" in repr(m)
