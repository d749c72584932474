"""The road as the input of the optimal-control problem: its spectrum against ISO 8608 (`Road`),
its left/right cross-spectrum against `Road.corner_csd`, and W_k as a state space against the
ISO 2631-1 weighting."""

from __future__ import annotations

import numpy as np
import pytest

import vehicle_model as vm
from vehicle_model.comfort import wk_state_space
from vehicle_model.road_shaping import (
    ROAD_CUTOFF_SPATIAL_FREQ,
    constant_path_correlation,
    path_velocity_csd,
    shaping_filter_psd,
)

CAR = vm.presets["sedan"]


@pytest.mark.parametrize("speed", [5.0, 25.0, 40.0])
def test_the_shaping_filter_spectrum_is_the_iso_spectrum_within_the_stated_error(speed):
    road = vm.Road.iso8608("D", speed=speed)
    spatial = np.geomspace(0.011, 10.0, 200)  # ISO 8608's range of spatial frequencies and beyond
    freq = spatial * speed
    iso = road.roughness * (spatial / 0.1) ** -2 / speed  # ISO 8608 in time, written out here
    error = 1 - shaping_filter_psd(road, freq) / iso
    assert np.all(error >= 0)
    assert np.all(error <= (ROAD_CUTOFF_SPATIAL_FREQ / spatial) ** 2 + 1e-14)  # 1 - 1 / (1 + (n_c / n)^2)
    assert error.max() < 0.009  # below 0.9 % over ISO 8608's range
    assert error[spatial >= 0.4 / 25].max() < 0.004  # 0.4 % from 0.016 cycles/m (W_k's 0.4 Hz at 25 m/s)


@pytest.mark.parametrize("coherence", ["isotropic", "full", "independent"])
def test_the_path_velocities_have_the_cross_spectrum_of_the_corner_road_inputs(coherence):
    road = vm.Road.iso8608("C", speed=20.0, coherence=coherence)
    freq = np.geomspace(0.1, 100, 60)
    corner = road.corner_csd(CAR.vehicle, freq)  # corners LF, RF are the left and right paths
    expected = (2 * np.pi * freq)[:, None, None] ** 2 * corner[:, :2, :2]
    np.testing.assert_allclose(path_velocity_csd(road, CAR.vehicle, freq), expected.real, rtol=1e-12, atol=0)
    assert np.allclose(expected.imag, 0)


def test_a_constant_correlation_is_given_only_where_the_coherence_is_constant():
    assert constant_path_correlation(vm.Road.iso8608("C", speed=20.0, coherence="full")) == 1.0
    assert constant_path_correlation(vm.Road.iso8608("C", speed=20.0, coherence="independent")) == 0.0
    with pytest.raises(ValueError, match="varies with frequency"):
        constant_path_correlation(vm.Road.iso8608("C", speed=20.0))


def test_wk_as_a_state_space_is_the_iso_2631_weighting():
    a, b, c, d = wk_state_space()
    freq = np.geomspace(0.01, 1000, 300)
    s = 2j * np.pi * freq[:, None, None]
    response = (c @ np.linalg.solve(s * np.eye(8) - a, np.broadcast_to(b, (freq.size, 8, 1))))[:, 0, 0] + d[0, 0]
    np.testing.assert_allclose(response, vm.wk_response(freq), rtol=1e-10)
    # ISO 8041-1 Table B.8 design goals, independent of the code: 0.4819 at 1 Hz, 1.054 at 6.3 Hz
    assert abs(np.interp(1.0, freq, np.abs(response)) - 0.4819) < 2e-3
    assert np.all(np.linalg.eigvals(a).real < 0)


@pytest.mark.parametrize("speed", [5.0, 25.0])
def test_the_plant_carries_the_shaping_filter_for_the_road_warp_and_no_other_part(speed):
    """In the design plant (A + road_leak, no force), the warp of zs + zt is minus the road's warp
    level; its response to the corners' road velocity must be the shaping filter -1 / (s + alpha),
    whatever the car, so that its spectrum is the ISO one within the stated error; a road that
    rises as a plane (heave) leaves zs and zt unchanged at low frequency (no cut-off acts on it)."""
    from vehicle_model.active_plant import COMPRESSION, TIRE, active_plant
    from vehicle_model.road_shaping import road_cutoff_per_s

    road = vm.Road.iso8608("C", speed=speed)
    plant = active_plant(CAR.vehicle, CAR.suspension, road_cutoff_per_s(road))
    jacobian = vm.body_corner_jacobian(CAR.vehicle)
    warp = np.linalg.svd(jacobian.T)[2][-1]  # the corner pattern no body motion makes
    rows = np.zeros((1, plant.A.shape[0]))
    rows[0, COMPRESSION], rows[0, TIRE] = warp, warp
    freq = np.geomspace(1e-3, 50, 200)
    s = 2j * np.pi * freq[:, None, None]
    response = rows @ np.linalg.solve(s * np.eye(plant.A.shape[0]) - plant.A - plant.road_leak, plant.E)
    expected = -warp[None, :] / (s[:, :, 0] + 2 * np.pi * ROAD_CUTOFF_SPATIAL_FREQ * speed)
    np.testing.assert_allclose(response[:, 0, :], expected, rtol=1e-6, atol=1e-9)
    # Its displacement spectrum per unit warp velocity against ISO 8608 in time (road.py):
    psd = np.abs(expected[:, 0] / warp[0]) ** 2 * (2 * np.pi * freq) ** 2 * road.temporal_psd(freq)
    error = 1 - psd / road.temporal_psd(freq)
    assert np.all(error[freq / speed >= 0.011] < 0.009)
    omega = 2 * np.pi * 1e-3
    heave = plant.E @ np.ones(4)  # every corner's road rising together, unit velocity
    low = np.linalg.solve(1j * omega * np.eye(plant.A.shape[0]) - plant.A - plant.road_leak, heave)
    road_displacement = 1 / omega
    assert np.max(np.abs(low[COMPRESSION])) < 1e-6 * road_displacement
    assert np.max(np.abs(low[TIRE])) < 1e-6 * road_displacement
