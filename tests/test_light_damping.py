"""Lightly damped designs: the r.m.s. values integrate each resonance peak's flanks, not only its
top, whoever integrates them (`ride_metrics`, the batched sweep, the optimal active controller)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import vehicle_model as vm
import vehicle_model.ride_batch as ride_batch
from vehicle_model.optimal_active import METRIC_CHANNELS, channel_spectra

CAR = vm.presets["sedan"]
ROAD = vm.Road.iso8608("C", 25.0)
CHANNELS = ("driver_accel_weighted", "driver_accel", "body_heave", "tire_load_1", "tire_load_3", "susp_compression_1")


def damped(scale: float) -> vm.Suspension:
    """The sedan with its dampers times `scale`."""
    return dataclasses.replace(CAR.suspension, damping=np.asarray(CAR.suspension.damping) * scale)


def dense_integrals(psd_at, n: int = 400_001, chunk: int = 20_000) -> np.ndarray:
    """Trapezoidal integrals over 0.1-100 Hz of the PSDs `psd_at(freq)` (n_freq, n_channel) on
    `n` log-spaced points (steps of 1.7e-5 f, a hundredth of the narrowest half-width here: the
    trapezoid's error, about (step / half-width)^2 / 2, is below 1e-5), a chunk at a time."""
    freq = np.geomspace(0.1, 100.0, n)
    return sum(
        np.trapezoid(psd_at(freq[i : i + chunk + 1]), freq[i : i + chunk + 1], axis=0) for i in range(0, n - 1, chunk)
    )


@pytest.mark.parametrize(("scale", "zeta"), [(0.1, 0.023), (0.02, 0.0045)])
def test_ride_metrics_of_a_lightly_damped_car_are_the_dense_integrals(scale, zeta):
    """With its dampers x0.1 (least damping ratio 0.023) and x0.02 (0.0045) the sedan's r.m.s.
    values equal the same PSDs integrated on 400 000 points within 0.1 % (the grid's flank points
    hold a Lorentzian's integral within 0.05 %); the peaks' points alone overstated a_w by 0.47 %
    and 2.4 %."""
    suspension = damped(scale)
    eigenvalues = vm.full_car_system(CAR.vehicle, suspension).eigen()[0]
    assert np.min(-eigenvalues.real / np.abs(eigenvalues)) == pytest.approx(zeta, rel=0.05)
    channels = vm.road_response(CAR.vehicle, suspension, ROAD, freq_hz=[1.0]).channels
    reference = np.sqrt(dense_integrals(lambda f: vm.road_response(CAR.vehicle, suspension, ROAD, freq_hz=f).psd))
    rms = vm.ride_metrics(CAR.vehicle, suspension, ROAD).response.rms_all()
    for name in CHANNELS:
        assert rms[name] == pytest.approx(reference[channels.index(name)], rel=1e-3), name


def test_the_batch_integrates_lightly_damped_designs_as_ride_metrics_does():
    """Designs with lightly damped modes (their grids are longer than the batch's common one),
    in one batch with a well-damped design, each get the numbers of `ride_metrics`, to round-off."""
    suspensions = [damped(0.02), damped(1.0), damped(0.1)]
    rows = np.stack([ride_batch.rate_row(suspension.to_modal_rates()) for suspension in suspensions])
    batch = ride_batch.rates_ride(CAR.vehicle, rows, ROAD)
    for k, suspension in enumerate(suspensions):
        metrics = vm.ride_metrics(CAR.vehicle, suspension, ROAD)
        for key in ("weighted_accel_rms", "driver_accel_rms", "tire_load_rms", "suspension_travel_rms"):
            np.testing.assert_allclose(batch.numbers[key][k], getattr(metrics, key), rtol=1e-9, err_msg=key)


def test_ride_metrics_of_a_heavy_force_weight_controller_are_its_own_and_the_dense_integrals():
    """At the heaviest force weight the closed loop is nearly undamped (damping ratios under
    1e-3): `ride_metrics` of the controller equals the controller's own numbers (both grids hold
    the same peak and flank points) within 1e-4, and both the 400 000-point integrals within
    0.1 %; `ride_metrics` overstated a_w by 51 % when only the controller's grid had the flanks."""
    controller = vm.optimal_active(CAR.vehicle, CAR.suspension, ROAD, vm.ActiveWeights(force=1.0))
    ride = vm.ride_metrics(CAR.vehicle, controller, ROAD)
    dense = np.sqrt(dense_integrals(lambda f: channel_spectra(controller.design, ROAD, f)[0]))
    reference = dict(zip(METRIC_CHANNELS, dense, strict=True))
    assert ride.weighted_accel_rms == pytest.approx(controller.weighted_accel_rms, rel=1e-4)
    assert controller.weighted_accel_rms == pytest.approx(reference["driver_accel_weighted"], rel=1e-3)
    for i in range(4):
        assert ride.tire_load_rms[i] == pytest.approx(controller.tire_load_rms[i], rel=1e-4)
        assert ride.suspension_travel_rms[i] == pytest.approx(controller.suspension_travel_rms[i], rel=1e-4)
        assert controller.tire_load_rms[i] == pytest.approx(reference[f"tire_load_{i + 1}"], rel=1e-3)
