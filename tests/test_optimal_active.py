"""The H2-optimal active full car as a result: its closed loop taken by `ride_metrics`,
python-control and scipy, its metrics, and errors in the user's terms."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import vehicle_model as vm
from vehicle_model.optimal_active import metric_grid
from vehicle_model.road_shaping import path_velocity_csd

CAR = vm.presets["sedan"]
ROAD = vm.Road.iso8608("C", speed=25.0)


@pytest.fixture(scope="module")
def controller() -> vm.OptimalActive:
    return vm.optimal_active(CAR.vehicle, CAR.suspension, ROAD)


def test_ride_metrics_of_the_closed_loop_are_the_controllers_own_metrics(controller):
    """Two assemblies: the controller integrates its relative-coordinate plant against the two
    paths' cross-spectra; `road_response` the full car's own equations (q, q') with the forces
    fed back, against the modal road inputs' cross-spectra: on the same grid (the controller's,
    which also follows the flanks of lightly damped peaks) the same to 1e-9. `ride_metrics`
    integrates on its own grid (`design_grids`): within 0.5 % here."""
    freq = metric_grid(CAR.vehicle, ROAD, controller.design, controller.band_hz)
    response = vm.road_response(CAR.vehicle, controller, ROAD, freq_hz=freq)
    rms = response.rms_all()
    assert rms["driver_accel_weighted"] == pytest.approx(controller.weighted_accel_rms, rel=1e-9)
    assert rms["driver_accel"] == pytest.approx(controller.driver_accel_rms, rel=1e-9)
    for stem, name in (("tire_load", "tire_load_rms"), ("susp_compression", "suspension_travel_rms"),
                       ("actuator_force", "actuator_force_rms")):  # fmt: skip
        np.testing.assert_allclose([rms[f"{stem}_{i}"] for i in range(1, 5)], getattr(controller, name), rtol=1e-8)
    np.testing.assert_allclose(response.actuator_power_mean, controller.actuator_power_mean, rtol=1e-8)
    ride = vm.ride_metrics(CAR.vehicle, controller, ROAD)
    assert ride.weighted_accel_rms == pytest.approx(controller.weighted_accel_rms, rel=5e-3)
    np.testing.assert_allclose(ride.dynamic_load_coefficient, controller.dynamic_load_coefficient, rtol=5e-3)
    # The springs stay: the static numbers are those of the design's springs.
    np.testing.assert_allclose(ride.static_deflection, vm.static_deflection(CAR.vehicle, CAR.suspension), rtol=1e-12)


def test_the_closed_loop_is_stable_and_named_for_python_control(controller):
    space = controller.state_space()
    assert np.all(np.linalg.eigvals(space.A).real < 0)
    assert space.input_names == vm.INPUT_NAMES and space.output_names == vm.OUTPUT_NAMES
    system = space.to_control()
    freq = np.array([1.0, 8.0])
    response = system["driver_accel", "heave"].frequency_response(2 * np.pi * freq)
    direct = np.squeeze(response.frdata)
    h = controller.ride_system(CAR.vehicle).frequency_response(freq)
    np.testing.assert_allclose(direct, h[:, vm.OUTPUT_NAMES.index("driver_accel"), 0], rtol=1e-9)
    assert space.to_scipy().A.shape == (22, 22)


def test_the_mean_actuator_power_is_the_cross_spectrum_of_force_and_compression_rate(controller):
    """-E[u zs'] from the PSDs of u, zs' and u + zs' (the cross-spectrum's real part by polarisation),
    with the controller's own response: an independent route to the same number."""
    freq = metric_grid(CAR.vehicle, ROAD, controller.design, controller.band_hz)
    x, u = controller.design.path_response(freq)
    plant = controller.design.plant
    s = path_velocity_csd(ROAD, CAR.vehicle, freq)
    for i in range(1, 5):
        (cf, df), (cr, dr) = plant.rows[f"actuator_force_{i}"], plant.rows[f"susp_rate_{i}"]
        force, rate = cf @ x + df @ u, cr @ x + dr @ u
        total = force + rate

        def power(y: np.ndarray) -> float:
            return float(np.trapezoid(np.einsum("fk,fkl,fl->f", y, s, y.conj()).real, freq))

        expected = -(power(total) - power(force) - power(rate)) / 2
        assert controller.actuator_power_mean[i - 1] == pytest.approx(expected, rel=1e-9)


def test_a_preview_controllers_closed_loop_takes_the_feedforward_forces_as_inputs():
    preview = vm.optimal_active(CAR.vehicle, CAR.suspension, ROAD, preview_distance=0.0)
    space = preview.state_space()
    assert space.input_names == (*vm.INPUT_NAMES, *(f"preview_force_{i}" for i in range(1, 5)))
    # A feedforward force at corner 1 is that actuator's force at once (a direct input).
    assert space.D[vm.OUTPUT_NAMES.index("actuator_force_1"), 4] == 1.0
    with pytest.raises(ValueError, match="without preview"):
        vm.ride_metrics(CAR.vehicle, preview, ROAD)
    assert "wheelbase preview" in repr(preview)


def test_errors_name_what_is_wrong_and_what_is_allowed():
    with pytest.raises(ValueError, match=r"preview_distance \[m\]"):
        vm.optimal_active(CAR.vehicle, CAR.suspension, ROAD, preview_distance=-1.0)
    with pytest.raises(ValueError, match="waviness"):
        vm.optimal_active(CAR.vehicle, CAR.suspension, dataclasses.replace(ROAD, waviness=2.5))
    with pytest.raises(ValueError, match="comfort"):
        vm.ActiveWeights(comfort="vdv")
    with pytest.raises(ValueError, match="road_holding weight"):
        vm.ActiveWeights(road_holding=-1.0)
    with pytest.raises(ValueError, match="trade"):
        vm.active_frontier(CAR.vehicle, CAR.suspension, ROAD, trade="comfort")
    controller = vm.optimal_active(CAR.vehicle, CAR.suspension, ROAD)
    other = CAR.vehicle.replace(sprung_mass=CAR.vehicle.sprung_mass * 1.1)
    with pytest.raises(ValueError, match="another vehicle"):
        vm.ride_metrics(other, controller, ROAD)


def test_the_summary_and_the_table_show_the_numbers_the_model_used(controller):
    text = repr(controller)
    assert f"a_w = {controller.weighted_accel_rms:.4g} m/s^2" in text and "no preview" in text
    card = controller.scorecard().set_index("metric")["value"]
    assert card["weighted_accel_rms"] == controller.weighted_accel_rms
    assert card["actuator_power_mean"] == controller.actuator_power_total_mean
    assert "<table" in controller._repr_html_()


def test_the_frontier_is_cached_by_design_and_road_and_prints_its_span():
    first = vm.active_frontier(CAR.vehicle, CAR.suspension, ROAD, weights=[1.0, 10.0])
    assert vm.active_frontier(CAR.vehicle, CAR.suspension, ROAD, weights=[1.0, 10.0]) is first
    other_road = vm.active_frontier(CAR.vehicle, CAR.suspension, ROAD.with_speed(20.0), weights=[1.0, 10.0])
    assert other_road is not first
    frame = first.to_frame()
    assert list(frame["weighted_accel_rms"]) == list(first.weighted_accel_rms)
    assert frame.attrs["units"]["weighted_accel_rms"] == "m/s^2"
    assert "2 optimal active designs, comfort against road holding, no preview" in repr(first)


def test_a_controller_that_lets_a_tire_leave_the_road_says_so():
    """Comfort first (a tiny road-holding weight): the Gaussian share of time without load,
    Phi(-1 / DLC) written out here, beyond 0.1 % at some corners, flagged as not physical."""
    import scipy.stats

    loose = vm.optimal_active(CAR.vehicle, CAR.suspension, ROAD, vm.ActiveWeights(road_holding=0.03, travel=0.01))
    share = scipy.stats.norm.cdf(-1 / loose.dynamic_load_coefficient)
    np.testing.assert_allclose(loose.contact_loss_share, share, rtol=1e-12)
    assert loose.contact_loss_corners == tuple(int(i) + 1 for i in np.flatnonzero(share > 1e-3))
    assert loose.contact_loss_corners and "not physical" in repr(loose)
    frontier = vm.active_frontier(CAR.vehicle, CAR.suspension, ROAD, weights=[0.03, 30.0])
    np.testing.assert_allclose(frontier.to_frame()["worst_contact_loss_share"].iloc[0], share.max(), rtol=1e-9)
