"""Output PSDs and ride metrics on a random road, against an independent time-domain simulation."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal
import scipy.special

import vehicle_model as vm

SEDAN = vm.presets["sedan"]


def _synthesize_tracks(
    vehicle: vm.Vehicle,
    road_class: str,
    speed: float,
    band_hz: tuple[float, float],
    period_s: float,
    fs: float,
    seed: int,
) -> tuple[np.ndarray, np.ndarray]:
    """Left and right wheel paths as seen by the front wheels, one period of `period_s` at `fs`.

    Spectral synthesis on lines m / period_s: the left path and the coherent part of the right
    path are cosines of random phase at the midpoints of bins 2/period_s wide covering the band;
    the incoherent part of the right path has lines of its own (random phase) on the bin
    edges, so that over one period the left/right cross-spectrum is exactly rho G and the
    auto-spectra exactly G, whatever the phases. Amplitudes from the spatial PSD:
    a = sqrt(2 Gd(n) dn), n = f / V, dn = df / V.
    """
    rng = np.random.default_rng(seed)
    n_samples = round(period_s * fs)
    line = 1 / period_s
    m_lo, m_hi = round(band_hz[0] / line), round(band_hz[1] / line)
    mids = np.arange(m_lo + 1, m_hi, 2)
    edges = np.arange(m_lo, m_hi + 1, 2)
    edge_width = np.full(edges.size, 2 * line)
    edge_width[[0, -1]] = line
    spacing = vehicle.half_track_front + vehicle.half_track_rear

    def amplitude(m: np.ndarray, width: np.ndarray | float) -> np.ndarray:
        return np.sqrt(2 * vm.iso8608_psd(m * line / speed, road_class) * np.asarray(width) / speed)

    left, right = np.zeros(n_samples // 2 + 1, complex), np.zeros(n_samples // 2 + 1, complex)
    left[mids] = n_samples / 2 * amplitude(mids, 2 * line) * np.exp(2j * np.pi * rng.random(mids.size))
    right[mids] = vm.isotropic_coherence(mids * line / speed, spacing) * left[mids]
    incoherent = np.sqrt(1 - vm.isotropic_coherence(edges * line / speed, spacing) ** 2)
    right[edges] = (
        n_samples / 2 * amplitude(edges, edge_width) * incoherent * np.exp(2j * np.pi * rng.random(edges.size))
    )
    return np.fft.irfft(left, n_samples), np.fft.irfft(right, n_samples)


def _simulate(preset: str, speed: float, road_class: str, band_hz, *, seed: int = 8608):
    """Time-domain r.m.s. of every channel of the car on a synthesized road (periodic steady state)."""
    car = vm.presets[preset]
    vehicle = car.vehicle
    fs, period = 1000.0, 50.0
    delay = vehicle.wheelbase / speed * fs
    assert delay == pytest.approx(round(delay), abs=1e-9), "choose a speed that puts the delay on a sample"
    z_left, z_right = _synthesize_tracks(vehicle, road_class, speed, band_hz, period, fs, seed)
    delay = round(delay)
    # The rear wheels meet the front wheels' paths a wheelbase later: a pure shift of the periodic paths.
    corners = np.stack([z_left, z_right, np.roll(z_right, delay), np.roll(z_left, delay)])
    modal = vm.modal_transform(vehicle) @ corners
    warm_up = round(10 * fs)  # the last 10 s of the period first, so the record is the steady state
    u = np.concatenate([modal[:, -warm_up:], modal], axis=1).T
    t = np.arange(u.shape[0]) / fs
    _, y, _ = scipy.signal.lsim(vm.state_space(vehicle, car.suspension).to_scipy(), u, t)
    y = y[warm_up:]
    names = list(vm.OUTPUT_NAMES)
    series = {name: y[:, i] for i, name in enumerate(names)}
    susp = np.stack([series[f"susp_{mode}"] for mode in vm.MODAL_NAMES])
    for i, zs in enumerate(vm.inverse_modal_transform(vehicle) @ susp, start=1):
        series[f"susp_compression_{i}"] = zs
    rms = {name: float(np.sqrt(np.mean(x**2))) for name, x in series.items()}
    spectrum = np.fft.rfft(series["driver_accel"])
    weighted = np.abs(spectrum * vm.wk_weighting(np.fft.rfftfreq(y.shape[0], 1 / fs))) ** 2
    weighted[1:-1] *= 2
    rms["driver_accel_weighted"] = float(np.sqrt(np.sum(weighted)) / y.shape[0])
    return rms, series


@pytest.mark.parametrize(
    ("preset", "speed", "road_class"),
    [("sedan", 20.0, "C"), ("sedan_skyhook", 13.0, "E")],
)
def test_frequency_domain_rms_matches_time_domain_simulation(preset, speed, road_class):
    band = (0.2, 50.0)
    time_rms, _ = _simulate(preset, speed, road_class, band)
    car = vm.presets[preset]
    road = vm.Road.iso8608(road_class, speed)
    freq_rms = vm.road_response(car.vehicle, car.suspension, road, band_hz=band).rms_all()
    for channel in ("body_heave", "body_pitch", "body_roll", "driver_accel", "driver_accel_weighted",
                    "tire_load_1", "tire_load_3", "susp_compression_2", "susp_compression_4", "lltd"):  # fmt: skip
        assert time_rms[channel] == pytest.approx(freq_rms[channel], rel=0.01), channel


def test_gaussian_contact_loss_share_matches_time_domain():
    band = (0.2, 50.0)
    _, series = _simulate("sedan", 20.0, "E", band, seed=2631)
    metrics = vm.ride_metrics(SEDAN.vehicle, SEDAN.suspension, vm.Road.iso8608("E", 20.0), band_hz=band)
    static = vm.static_tire_loads(SEDAN.vehicle)
    for i in range(4):
        share = np.mean(series[f"tire_load_{i + 1}"] < -static[i])
        assert 0.03 < share < 0.3  # a rough road: the tires do lift off
        assert share == pytest.approx(metrics.contact_loss_share[i], rel=0.15)


def test_response_vanishes_as_speed_goes_to_zero():
    """At fixed temporal frequency G(f) = Gd(n0) n0^2 V / f^2: every PSD, so every mean square, ~ V."""
    car = SEDAN
    reference = vm.road_response(car.vehicle, car.suspension, vm.Road.iso8608("C", 20.0)).rms_all()
    with pytest.warns(vm.UnitSlipWarning, match="speed"):  # a crawl no car drives at: the limit
        slow_road, slower_road = vm.Road.iso8608("C", 2e-3), vm.Road.iso8608("C", 2e-4)
    slow = vm.road_response(car.vehicle, car.suspension, slow_road).rms_all()
    slower = vm.road_response(car.vehicle, car.suspension, slower_road).rms_all()
    for channel, value in reference.items():
        if channel.startswith("actuator_force"):  # the passive car has no actuator
            assert value == slow[channel] == 0.0
            continue
        assert value > 0
        assert slower[channel] < 0.02 * value, channel
        assert slower[channel] / slow[channel] == pytest.approx(np.sqrt(0.1), rel=0.1), channel


def test_full_coherence_leaves_no_roll_or_lateral_load_transfer():
    car = SEDAN
    full = vm.road_response(car.vehicle, car.suspension, vm.Road.iso8608("C", 20.0, coherence="full")).rms_all()
    partial = vm.road_response(car.vehicle, car.suspension, vm.Road.iso8608("C", 20.0)).rms_all()
    for channel in ("body_roll", "susp_roll", "susp_warp", "tire_roll", "tire_warp", "lltd"):
        assert partial[channel] > 0
        assert full[channel] < 1e-6 * partial[channel], channel
    assert full["body_heave"] > 0.5 * partial["body_heave"]


def test_doubling_roughness_scales_every_rms_by_root_two():
    car = vm.presets["sedan_decoupled_skyhook"]
    road = vm.Road.iso8608("D", 27.0)
    twice = vm.Road(roughness=2 * road.roughness, speed=27.0)
    base = vm.road_response(car.vehicle, car.suspension, road).rms_all()
    doubled = vm.road_response(car.vehicle, car.suspension, twice).rms_all()
    assert base.keys() == doubled.keys() == set(vm.ROAD_RESPONSE_CHANNELS)
    for channel in base:
        assert doubled[channel] == pytest.approx(np.sqrt(2) * base[channel], rel=1e-12), channel


def test_rms_integral_is_converged_on_the_default_grid():
    car = SEDAN
    road = vm.Road.iso8608("C", 25.0)
    default = vm.road_response(car.vehicle, car.suspension, road).rms_all()
    dense = vm.road_response(car.vehicle, car.suspension, road, np.linspace(0.1, 100.0, 50_001)).rms_all()
    for channel in default:
        assert default[channel] == pytest.approx(dense[channel], rel=2e-3), channel


def test_named_channels_units_and_frame():
    car = SEDAN
    road = vm.Road.iso8608("B", 30.0)
    resp = vm.road_response(car.vehicle, car.suspension, road)
    n = resp.freq_hz.size
    assert resp["driver_accel"].shape == (n,)
    assert resp.input_csd.shape == (n, 4, 4)
    assert resp.psd_unit("driver_accel") == "(m/s^2)^2/Hz"
    assert resp.psd_unit("tire_load_1") == "N^2/Hz"
    assert resp.rms("tire_load_2") == pytest.approx(np.sqrt(np.trapezoid(resp["tire_load_2"], resp.freq_hz)))
    # weighted acceleration is |W_k|^2 times the unweighted PSD; corner compression from the modal ones
    np.testing.assert_allclose(resp["driver_accel_weighted"], vm.wk_weighting(resp.freq_hz) ** 2 * resp["driver_accel"])
    frame = resp.to_frame()
    assert list(frame.columns) == ["freq_hz", *vm.ROAD_RESPONSE_CHANNELS]
    assert frame.attrs["units"]["body_pitch"] == "rad^2/Hz"
    with pytest.raises(KeyError, match="unknown channel"):
        resp["nope"]


def test_symmetric_car_has_equal_left_and_right_numbers():
    metrics = vm.ride_metrics(SEDAN.vehicle, SEDAN.suspension, vm.Road.iso8608("C", 25.0))
    assert metrics.tire_load_rms[0] == pytest.approx(metrics.tire_load_rms[1], rel=1e-9)
    assert metrics.suspension_travel_rms[2] == pytest.approx(metrics.suspension_travel_rms[3], rel=1e-9)


def test_ride_metrics_definitions():
    car = SEDAN
    road = vm.Road.iso8608("D", 25.0)
    m = vm.ride_metrics(car.vehicle, car.suspension, road)
    rms = m.response.rms_all()
    static = vm.static_tire_loads(car.vehicle)
    assert m.driver_accel_rms == pytest.approx(rms["driver_accel"])
    assert m.weighted_accel_rms == pytest.approx(rms["driver_accel_weighted"])
    assert m.weighted_accel_rms < 1.06 * m.driver_accel_rms  # |W_k| <= 1.054
    assert m.comfort == vm.comfort_reaction(m.weighted_accel_rms)
    for i in range(4):
        dlc = rms[f"tire_load_{i + 1}"] / static[i]
        assert m.dynamic_load_coefficient[i] == pytest.approx(dlc)
        assert m.contact_loss_share[i] == pytest.approx(scipy.special.ndtr(-1 / dlc))
        assert m.suspension_travel_rms[i] == pytest.approx(rms[f"susp_compression_{i + 1}"])
    assert m.fore_aft_transfer_rms == pytest.approx(rms["fore_aft_transfer"])
    assert m.lltd_rms == pytest.approx(rms["lltd"])
    card = m.scorecard()
    assert {"metric", "label", "value", "unit"} <= set(card.columns)
    assert card.set_index("metric").loc["weighted_accel_rms", "value"] == m.weighted_accel_rms
    assert card.attrs["comfort"] == m.comfort


def test_rougher_and_faster_is_less_comfortable():
    car = SEDAN
    values = [
        vm.ride_metrics(car.vehicle, car.suspension, vm.Road.iso8608(c, v)).weighted_accel_rms
        for c, v in (("A", 20.0), ("C", 20.0), ("C", 35.0))
    ]
    assert values[0] < values[1] < values[2]
    assert values[1] / values[0] == pytest.approx(4.0, rel=1e-9)  # two classes = 16 x the PSD


def test_ride_metrics_flag_contact_loss_beyond_a_tenth_of_a_percent():
    """Class D at 130 km/h: some tires are without load far more than 0.1 % of the time (the
    Gaussian share Phi(-1/DLC) of a load swing past the static load); the result says so."""
    rough = vm.ride_metrics(SEDAN.vehicle, SEDAN.suspension, vm.Road.iso8608("D", speed_kmh=130))
    share = scipy.special.ndtr(-1.0 / np.array(rough.dynamic_load_coefficient))
    expected = tuple(int(i) + 1 for i in np.flatnonzero(share > 1e-3))
    assert expected and rough.contact_loss_corners == expected
    assert "not physical" in repr(rough)
    smooth = vm.ride_metrics(SEDAN.vehicle, SEDAN.suspension, vm.Road.iso8608("A", speed_kmh=50))
    assert smooth.contact_loss_corners == () and "not physical" not in repr(smooth)


def test_contact_loss_share_edge_cases():
    np.testing.assert_array_equal(vm.contact_loss_share(np.array([0.0])), [0.0])
    assert float(vm.contact_loss_share(1.0)) == pytest.approx(0.158655, rel=1e-5)


def test_unstable_design_is_refused():
    car = SEDAN
    unstable = vm.Suspension.from_modal(car.suspension.stiffness, car.suspension.damping, np.diag([-6e4, 0, 0, 0]))
    with pytest.raises(vm.UnstableDesignError):
        vm.ride_metrics(car.vehicle, unstable, vm.Road.iso8608("C", 20.0))


@pytest.mark.parametrize("band", [(0.0, 100.0), (10.0, 5.0), (1.0, float("nan")), 3.0])
def test_bad_band_is_rejected(band):
    with pytest.raises(ValueError, match="band_hz"):
        vm.ride_metrics(SEDAN.vehicle, SEDAN.suspension, vm.Road.iso8608("C", 20.0), band_hz=band)


def test_bad_frequencies_are_rejected():
    with pytest.raises(ValueError, match="freq_hz"):
        vm.road_response(SEDAN.vehicle, SEDAN.suspension, vm.Road.iso8608("C", 20.0), [1.0, -2.0])
