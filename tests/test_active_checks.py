"""The optimal active full car checked against results derived independently: the Lyapunov
equation (time domain) against the frequency-domain integrals, the quarter-car LQR frontier in
its limit, the optimality of preview, every sampled design behind the frontier, and a drive
over a road realization in the time domain."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

import vehicle_model as vm
from vehicle_model.active_covariance import output_covariance
from vehicle_model.active_plant import active_plant
from vehicle_model.h2_control import cost_rows, h2_design
from vehicle_model.lqr import road_velocity_intensity
from vehicle_model.optimal_active import METRIC_CHANNELS, preview_time_s
from vehicle_model.road_shaping import path_velocity_csd, road_cutoff_per_s

CAR = vm.presets["sedan"]
WEIGHTS = vm.ActiveWeights(road_holding=30.0, travel=10.0)
WIDE = np.unique(np.concatenate([np.geomspace(1e-6, 1e6, 36000), np.linspace(1e-3, 3000, 60000)]))
"""A grid far wider and finer than any default: the Lyapunov values hold every frequency."""


def _design(road: vm.Road, preview_distance: float | None, weights: vm.ActiveWeights = WEIGHTS, vehicle=None):
    vehicle = CAR.vehicle if vehicle is None else vehicle
    plant = active_plant(vehicle, CAR.suspension, road_cutoff_per_s(road))
    return h2_design(plant, weights, road.wheelbase_delay(vehicle), preview_time_s(road, preview_distance))


def _lyapunov_rms(design, road, channels=METRIC_CHANNELS) -> dict[str, float]:
    covariance = output_covariance(design, road, design.plant.channel_matrices(channels))
    return dict(zip(channels, np.sqrt(np.diag(covariance)), strict=True))


def test_lyapunov_rms_equals_the_frequency_integral_of_ride_metrics_on_the_closed_loop():
    """No preview, both paths alike (no road warp, so the ISO road and the design road are the
    same car input): the closed loop's `road_response` (the full car's own equations, the modal
    road cross-spectra, the wheelbase delay as exp(-j 2 pi f T)) integrated over 1e-3..1e6 Hz
    against the Lyapunov variances (the delay as exp(Acl T))."""
    road = vm.Road.iso8608("C", speed=25.0, coherence="full")
    controller = vm.optimal_active(CAR.vehicle, CAR.suspension, road, WEIGHTS)
    lyapunov = _lyapunov_rms(controller.design, road)
    response = vm.road_response(CAR.vehicle, controller, road, freq_hz=WIDE)
    rms = response.rms_all()
    for channel in ("driver_accel_weighted", "driver_accel", *(f"tire_load_{i}" for i in range(1, 5)),
                    *(f"actuator_force_{i}" for i in range(1, 5))):  # fmt: skip
        assert rms[channel] == pytest.approx(lyapunov[channel], rel=1e-3), channel
    for i in range(1, 5):
        assert rms[f"susp_compression_{i}"] == pytest.approx(lyapunov[f"susp_compression_{i}"], rel=1e-3)
    covariance = output_covariance(controller.design, road, controller.design.plant.channel_matrices(METRIC_CHANNELS))
    for i in range(1, 5):
        power = -covariance[METRIC_CHANNELS.index(f"actuator_force_{i}"), METRIC_CHANNELS.index(f"susp_rate_{i}")]
        assert response.actuator_power_mean[i - 1] == pytest.approx(power, rel=1e-3)


@pytest.mark.parametrize("preview_distance", [None, 0.0, 2.0])
def test_the_delays_and_the_preview_feedforward_agree_in_time_and_in_frequency(preview_distance):
    """Independent paths (the road warps): on the design road, the frequency-domain response
    (delays as exp(-s D), the feedforward F(s)) integrated on a wide grid against the impulse
    response followed exactly in time (matrix exponentials, Gauss quadrature, Lyapunov tail)."""
    road = vm.Road.iso8608("C", speed=20.0, coherence="independent")
    design = _design(road, preview_distance)
    lyapunov = _lyapunov_rms(design, road)
    x, u = design.path_response(WIDE, exact_road=False)
    c, d = design.plant.channel_matrices(METRIC_CHANNELS)
    y = c @ x + d @ u
    psd = np.einsum("fik,fkl,fil->fi", y, path_velocity_csd(road, CAR.vehicle, WIDE), y.conj()).real
    rms = np.sqrt(np.trapezoid(psd, WIDE, axis=0))
    for k, channel in enumerate(METRIC_CHANNELS):
        assert rms[k] == pytest.approx(lyapunov[channel], rel=5e-4), channel


def test_the_quarter_car_limit_reproduces_the_lqr_frontier():
    """A car whose front and rear axles do not interact (pitch inertia ms a b), the driver over
    the front axle, both paths alike, unweighted comfort and a vanishing force weight: each
    front corner is the quarter car of `lqr_frontier` with half the weights (the cost's means over
    four corners weigh the front pair as half)."""
    v = CAR.vehicle
    pitch_inertia = v.sprung_mass * v.cg_to_front * v.cg_to_rear
    vehicle = v.replace(pitch_inertia=pitch_inertia, driver_x=v.cg_to_front, driver_y=0.0)
    road = vm.Road.iso8608("C", speed=25.0, coherence="full")
    rho_load, rho_travel = np.array([1.0, 30.0, 1000.0]), 100.0
    lqr = vm.lqr_frontier(vehicle, road, "front", road_holding_weights=rho_load / 2, travel_weight=rho_travel / 2)
    for k, rho in enumerate(rho_load):
        weights = vm.ActiveWeights(road_holding=rho, travel=rho_travel, force=1e-11, comfort="unweighted")
        channels = ("driver_accel", "tire_load_1", "susp_compression_1")
        rms = _lyapunov_rms(_design(road, None, weights, vehicle), road, channels)
        assert rms["driver_accel"] == pytest.approx(lqr.accel_rms[k], rel=1e-4)
        assert rms["tire_load_1"] == pytest.approx(lqr.tire_load_rms[k], rel=1e-4)
        assert rms["susp_compression_1"] == pytest.approx(lqr.travel_rms[k], rel=1e-4)


def _cost(design, road) -> float:
    """The H2 cost E[z^T z + u^T Rf u] of the closed loop, from the Lyapunov covariance."""
    cz, dz, force = cost_rows(design.plant, design.weights)
    forces = design.plant.channel_matrices(tuple(f"actuator_force_{i}" for i in range(1, 5)))
    covariance = output_covariance(design, road, (np.vstack([cz, forces[0]]), np.vstack([dz, forces[1]])))
    n = cz.shape[0]
    return float(np.trace(covariance[:n, :n]) + np.trace(force @ covariance[n:, n:]))


@pytest.mark.parametrize("road_holding", [0.3, 30.0, 3000.0])
def test_preview_is_never_worse_than_no_preview(road_holding):
    """The optimal cost falls as the controller knows more of the road: none, the rear wheels'
    (the wheelbase), and 1 m and 3 m ahead of the front axle."""
    road = vm.Road.iso8608("C", speed=20.0, coherence="independent")
    weights = vm.ActiveWeights(road_holding=road_holding, travel=10.0)
    costs = [_cost(_design(road, preview, weights), road) for preview in (None, 0.0, 1.0, 3.0)]
    assert all(later < earlier for earlier, later in itertools.pairwise(costs)), costs


def test_the_preview_frontier_lies_below_the_frontier_without_preview():
    road = vm.Road.iso8608("C", speed=25.0)
    none = vm.active_frontier(CAR.vehicle, CAR.suspension, road)
    for preview in (0.0, 2.0):
        better = vm.active_frontier(CAR.vehicle, CAR.suspension, road, preview_distance=preview)
        at = better.weighted_accel_rms_at(none.overall_dynamic_load_coefficient)
        inside = np.isfinite(at)
        assert inside.sum() >= 15
        assert np.all(at[inside] < none.weighted_accel_rms[inside])


@pytest.fixture(scope="module")
def frontier_road() -> vm.Road:
    return vm.Road.iso8608("C", speed=25.0)


def _sampled_designs():
    """120 designs by a Latin hypercube over springs, relative and absolute (skyhook) damping."""
    ranges = {
        "heave_stiffness": (3e4, 2e5),
        "heave_damping": (500.0, 1.2e4),
        "pitch_damping": (500.0, 2e4),
        "roll_damping": (200.0, 8e3),
        "heave_absolute_damping": (0.0, 3e4),
        "pitch_absolute_damping": (0.0, 4e4),
    }
    return vm.latin_hypercube_designs(ranges, 120, seed=3)


def test_no_sampled_passive_or_skyhook_design_lies_beyond_the_frontier(frontier_road):
    """`design_sweep`'s designs around the sedan (springs, relative and absolute damping) and every
    full-car preset: none has less a_w than the frontier at its road holding. The sweep gives the
    worst corner's DLC, which is at least the overall one, and the frontier falls with DLC: at
    the worst DLC the frontier's a_w is a bound the design must meet all the more."""
    frontier = vm.active_frontier(CAR.vehicle, CAR.suspension, frontier_road)
    sweep = vm.design_sweep(CAR.vehicle, _sampled_designs(), frontier_road, base=CAR.suspension)
    frame = sweep.frame[sweep.frame["stable"]]
    assert len(frame) > 100
    bound = frontier.weighted_accel_rms_at(frame["worst_dynamic_load_coefficient"].to_numpy())
    inside = np.isfinite(bound)
    assert inside.sum() > 100
    assert np.all(frame["weighted_accel_rms"].to_numpy()[inside] > bound[inside])
    for preset in vm.full_car_presets.values():
        ride = vm.ride_metrics(preset.vehicle, preset.suspension, frontier_road)
        own = vm.active_frontier(preset.vehicle, preset.suspension, frontier_road)
        overall = math.sqrt(np.mean(ride.dynamic_load_coefficient**2))
        assert own.traded_of(ride) == pytest.approx(overall, rel=1e-12)
        assert ride.weighted_accel_rms > own.weighted_accel_rms_at(overall), preset.name


def test_no_semi_active_design_lies_beyond_the_frontier(frontier_road):
    """The sedan's skyhook preset with its skyhook force made by a clipped semi-active damper,
    driven over a realization of the road (`simulated_ride_metrics`)."""
    preset = vm.presets["sedan_skyhook"]
    frontier = vm.active_frontier(preset.vehicle, preset.suspension, frontier_road)
    ride = vm.simulated_ride_metrics(
        preset.vehicle, preset.suspension, frontier_road, control=vm.SemiActive(), record_s=20.0, settle_s=3.0
    )
    overall = math.sqrt(np.mean(ride.dynamic_load_coefficient**2))
    assert ride.weighted_accel_rms > frontier.weighted_accel_rms_at(overall)


def _realization_band(realization: vm.RandomRoad, speed: float, rate_hz: float) -> tuple[float, float]:
    """The temporal band [Hz] a realization's lines cover at `speed` up to half `rate_hz`."""
    lines = realization.lines(rate_hz / (2 * speed))
    return float(lines[0] / realization.length * speed), float(lines[-1] / realization.length * speed)


def _assert_within_spread(records: dict[str, list[float]], predicted, channels: tuple[str, ...]) -> None:
    """Each record's r.m.s. against the prediction (a `RideMetrics` or `OptimalActive`), within
    three standard deviations of the records' mean (at least 1 % of it)."""
    expected = {
        "driver_accel_weighted": predicted.weighted_accel_rms,
        **{f"tire_load_{i + 1}": predicted.tire_load_rms[i] for i in range(4)},
        **{f"actuator_force_{i + 1}": predicted.actuator_force_rms[i] for i in range(4)},
        **{f"susp_compression_{i + 1}": predicted.suspension_travel_rms[i] for i in range(4)},
    }
    for name in channels:
        values = np.array(records[name])
        spread = max(values.std(ddof=1), 0.01 * values.mean())
        assert abs(values.mean() - expected[name]) < 3 * spread, (name, values, expected[name])


def test_a_drive_over_a_road_realization_is_within_the_spread_of_the_predicted_rms():
    """The closed loop's state space, discretised (first-order hold, exact for a road linear
    between samples) and driven over four realizations of the road (`RandomRoad`, random phases);
    a_w by the W_k filter discretised the same way. Each record's r.m.s. against `ride_metrics`
    over the band the realization holds, within the spread of the records."""
    road = vm.Road.iso8608("C", speed=20.0)
    controller = vm.optimal_active(CAR.vehicle, CAR.suspension, road)
    space = controller.state_space()
    rate_hz, settle_s, record_s = 500.0, 3.0, 40.0
    dt = 1 / rate_hz
    time_s = np.arange(0.0, settle_s + record_s, dt)
    closed = scipy.signal.cont2discrete((space.A, space.B, space.C, space.D), dt, method="foh")
    wk = scipy.signal.cont2discrete(vm.wk_state_space(), dt, method="foh")
    tf = vm.modal_transform(CAR.vehicle)
    keep = time_s >= settle_s
    channels = {"driver_accel_weighted": None, "tire_load_1": vm.OUTPUT_NAMES.index("tire_load_1"),
                "tire_load_3": vm.OUTPUT_NAMES.index("tire_load_3"),
                "actuator_force_2": vm.OUTPUT_NAMES.index("actuator_force_2")}  # fmt: skip
    records = {name: [] for name in channels}
    bands = []
    for seed in range(4):
        length = math.ceil(road.speed * time_s[-1] + CAR.vehicle.wheelbase + 1.0)
        realization = vm.RandomRoad(roughness=road.roughness, length=length, seed=seed)
        corners = realization.corner_profiles(CAR.vehicle, road.speed, time_s)
        _, y, _ = scipy.signal.dlsim((*closed[:4], dt), corners @ tf.T, t=time_s)
        _, weighted, _ = scipy.signal.dlsim((*wk[:4], dt), y[:, vm.OUTPUT_NAMES.index("driver_accel")], t=time_s)
        for name, index in channels.items():
            signal = weighted[:, 0] if index is None else y[:, index]
            records[name].append(float(np.sqrt(np.mean(signal[keep] ** 2))))
        bands.append(_realization_band(realization, road.speed, rate_hz))
    band = (max(b[0] for b in bands), min(b[1] for b in bands))
    _assert_within_spread(records, vm.ride_metrics(CAR.vehicle, controller, road, band_hz=band), tuple(channels))


def test_no_design_dominates_a_point_of_the_travel_frontier(frontier_road):
    """The travel frontier weighs a_w, travel and road holding (`DEFAULT_FRONTIER_BASE`): no swept design nor
    preset has less of all three than any of its points (overall values from `ride_metrics`)."""
    frontier = vm.active_frontier(CAR.vehicle, CAR.suspension, frontier_road, trade="travel")
    points = np.column_stack([frontier.weighted_accel_rms, frontier.overall_dynamic_load_coefficient,
                              frontier.overall_suspension_travel_rms])  # fmt: skip
    sweep = vm.design_sweep(CAR.vehicle, _sampled_designs(), frontier_road, base=CAR.suspension)
    suspensions = [sweep.design(label).to_suspension() for label in sweep.frame.index[sweep.frame["stable"]]]
    suspensions += [p.suspension for p in vm.full_car_presets.values()]
    designs = []
    for suspension in suspensions:
        ride = vm.ride_metrics(CAR.vehicle, suspension, frontier_road)
        designs.append([ride.weighted_accel_rms, math.sqrt(np.mean(ride.dynamic_load_coefficient**2)),
                        math.sqrt(np.mean(ride.suspension_travel_rms**2))])  # fmt: skip
    designs = np.array(designs)
    assert len(designs) > 100
    dominated = np.all(designs[:, None, :] < points[None, :, :], axis=2)
    assert not dominated.any()


@pytest.mark.parametrize("preview_distance", [0.0, 2.0])
def test_a_preview_drive_over_road_realizations_is_within_the_spread_of_the_predicted_rms(preview_distance):
    """The preview controller driven in time (`optimal_active_drive`: the feedforward from the road
    ahead by exact exponential sums over the samples, the closed loop by a first-order hold) over
    three realizations, against its frequency-domain metrics (F(s)) over the band they hold."""
    road = vm.Road.iso8608("C", speed=20.0)
    rate_hz, settle_s, record_s = 500.0, 3.0, 30.0
    records: dict[str, list[float]] = {}
    bands = []
    for seed in range(3):
        length = math.ceil(road.speed * (settle_s + record_s + 1.0) + CAR.vehicle.wheelbase + 5.0)
        realization = vm.RandomRoad(roughness=road.roughness, length=length, seed=seed)
        controller = vm.optimal_active(CAR.vehicle, CAR.suspension, road, preview_distance=preview_distance)
        drive = vm.optimal_active_drive(controller, realization, duration_s=settle_s + record_s, sample_rate_hz=rate_hz)
        kept = drive.time_s >= settle_s
        for name in ("driver_accel_weighted", "tire_load_1", "tire_load_3", "actuator_force_2", "susp_compression_1"):
            records.setdefault(name, []).append(float(np.sqrt(np.mean(drive[name][kept] ** 2))))
        bands.append(_realization_band(realization, road.speed, rate_hz))
    band = (max(b[0] for b in bands), min(b[1] for b in bands))
    predicted = vm.optimal_active(CAR.vehicle, CAR.suspension, road, preview_distance=preview_distance, band_hz=band)
    _assert_within_spread(records, predicted, tuple(records))
    # The rear tires' loads fall with the rear wheels' road known: against the controller without preview.
    none = vm.optimal_active(CAR.vehicle, CAR.suspension, road, band_hz=band)
    assert predicted.tire_load_rms[2] < 0.7 * none.tire_load_rms[2]


def test_the_optimum_does_not_depend_on_the_springs_the_actuators_work_beside():
    """Springs are one more state feedback of the compressions, so with a vanishing force weight
    (only the actuators' share of the force is charged) every spring set gives the same optimum."""
    road = vm.Road.iso8608("C", speed=25.0)
    weights = vm.ActiveWeights(road_holding=30.0, travel=10.0, force=1e-11)
    stiffness = CAR.suspension.stiffness.copy()
    stiffness[0, 0] *= 1.6  # heave
    stiffness[2, 2] *= 0.7  # roll
    other = vm.Suspension(stiffness=stiffness, damping=CAR.suspension.damping)
    first = vm.optimal_active(CAR.vehicle, CAR.suspension, road, weights)
    second = vm.optimal_active(CAR.vehicle, other, road, weights)
    assert first.weighted_accel_rms == pytest.approx(second.weighted_accel_rms, rel=1e-3)
    np.testing.assert_allclose(first.dynamic_load_coefficient, second.dynamic_load_coefficient, rtol=1e-3)
    np.testing.assert_allclose(first.suspension_travel_rms, second.suspension_travel_rms, rtol=1e-3)


def _cost_on_the_iso_road(plant, weights, road, gain, coherence_gain, corner_frequency, freq):
    """E[z^T z + u^T Rf u] on the ISO road (exact cross-spectra, delay), of u = -K x - Kc xc, xc
    the states of a first-order coherence model (`_coherence_aware_gain`) driven by the road the
    front and rear wheels meet: a common and an antisymmetric part per axle."""
    s = 2j * np.pi * freq[:, None, None]
    scale = np.sqrt(2 / (2 * road_velocity_intensity(road)))
    delay = road.wheelbase_delay(CAR.vehicle)
    split = np.array([[0.5, 0.5], [0.5, -0.5]])  # (common, antisymmetric) of (left, right)
    axle_states = []
    for lag in (0.0, delay):
        parts = split[None] * np.exp(-s * lag)
        axle_states += [scale * parts[:, :1] / (s + np.sqrt(2) * corner_frequency), scale * parts[:, 1:] / s]
    states = np.concatenate(axle_states, axis=1)  # (n_freq, 4, 2) per unit front road velocity
    closed = plant.A - plant.B @ gain
    rhs = (
        plant.path_input("front") + plant.path_input("rear") * np.exp(-s * delay) - plant.B @ (coherence_gain @ states)
    )
    x = np.linalg.solve(s * np.eye(closed.shape[0]) - closed, rhs)
    u = -gain @ x - coherence_gain @ states
    cz, dz, force = cost_rows(plant, weights)
    z = np.concatenate([cz @ x + dz @ u, np.sqrt(np.diag(force))[:, None] * u], axis=1)
    return float(
        np.trapezoid(np.einsum("fik,fkl,fil->f", z, path_velocity_csd(road, CAR.vehicle, freq), z.conj()).real, freq)
    )


def _coherence_aware_gain(plant, weights, road, corner_frequency):
    """The optimal gain when the road model also holds the isotropic coherence, fitted as
    rho = wc^2 / (w^2 + wc^2): per axle the common part of the paths' velocity is white noise
    through (s / sqrt2 + wc) / (s + wc) and the antisymmetric part through (s / sqrt2) / (s + wc)."""
    n, wc = plant.A.shape[0], corner_frequency
    root = np.sqrt(road_velocity_intensity(road))  # per unit two-sided white noise
    velocity = root * np.array([[wc * (1 - 1 / np.sqrt(2)), -wc], [wc * (1 - 1 / np.sqrt(2)), wc]])  # (L, R) rows
    a = np.zeros((n + 4, n + 4))
    a[:n, :n] = plant.A + plant.road_leak
    a[:n, n : n + 2], a[:n, n + 2 :] = plant.path_input("front") @ velocity, plant.path_input("rear") @ velocity
    a[n:, n:] = -wc * np.eye(4)
    b = np.vstack([plant.B, np.zeros((4, 4))])
    cz, dz, force = cost_rows(plant, weights)
    cz = np.hstack([cz, np.zeros((cz.shape[0], 4))])
    r = dz.T @ dz + force
    p = scipy.linalg.solve_continuous_are(a, b, cz.T @ cz, r, s=cz.T @ dz)
    gain = np.linalg.solve(r, b.T @ p + (cz.T @ dz).T)
    return gain[:, :n], gain[:, n:]


@pytest.mark.parametrize("road_holding", [1.0, 30.0, 1000.0])
def test_modelling_the_isotropic_coherence_would_lower_the_cost_by_less_than_2_percent(road_holding):
    """On the isotropic road the path velocities' common and antisymmetric parts are coloured; a
    controller that models that (a first-order fit of rho(x) = x K1(x), x = 2 pi n B, within 0.034)
    and feeds its states forward does better than the library's, designed for white path
    velocities, but by little: the error of leaving the colouring out, stated in `road_shaping`."""
    road = vm.Road.iso8608("C", speed=25.0)
    track = CAR.vehicle.half_track_front + CAR.vehicle.half_track_rear
    x = np.geomspace(0.05, 10, 400)
    rho = vm.isotropic_coherence(x / (2 * np.pi * track), track)
    fit = 1.1825  # x_c, the corner in x that minimises the largest error
    assert np.max(np.abs(fit**2 / (x**2 + fit**2) - rho)) < 0.034
    corner_frequency = fit * road.speed / track
    weights = vm.ActiveWeights(road_holding=road_holding, travel=10.0)
    plant = active_plant(CAR.vehicle, CAR.suspension, road_cutoff_per_s(road))
    freq = np.unique(np.concatenate([np.geomspace(1e-3, 1e5, 4000), np.linspace(1e-3, 300, 4000)]))
    library = h2_design(plant, weights, road.wheelbase_delay(CAR.vehicle), None).gain
    ours = _cost_on_the_iso_road(plant, weights, road, library, np.zeros((4, 4)), corner_frequency, freq)
    aware = _cost_on_the_iso_road(plant, weights, road, *_coherence_aware_gain(plant, weights, road, corner_frequency),
                                  corner_frequency, freq)  # fmt: skip
    assert -0.02 < aware / ours - 1 < 0.0


def test_a_drive_over_a_bump_is_the_closed_loop_integrated_by_scipy_and_event_metrics_take_it():
    """`optimal_active_drive` (the exact first-order hold of `simulate`) against scipy's own
    first-order-hold discretisation of the same closed loop, on a bump from rest; and the drive is
    a `TimeResponse` that `event_metrics` reads like a design's."""
    road = vm.Road.iso8608("C", speed=15.0)
    bump = vm.CosineBump(height=0.05, length=2.0)
    controller = vm.optimal_active(CAR.vehicle, CAR.suspension, road)
    drive = vm.optimal_active_drive(controller, bump, duration_s=3.0, sample_rate_hz=500.0)
    space = controller.state_space()
    closed = scipy.signal.cont2discrete((space.A, space.B, space.C, space.D), 1 / 500.0, method="foh")
    inputs = bump.corner_profiles(CAR.vehicle, road.speed, drive.time_s) @ vm.modal_transform(CAR.vehicle).T
    _, y, _ = scipy.signal.dlsim((*closed[:4], 1 / 500.0), inputs, t=drive.time_s)
    for name in ("driver_accel", "tire_load_3", "actuator_force_1", "body_pitch"):
        column = y[:, vm.OUTPUT_NAMES.index(name)]
        assert np.max(np.abs(drive[name] - column)) < 1e-6 * np.max(np.abs(column)), name
    assert np.all(drive["preview_force_1"] == 0)
    metrics = vm.event_metrics(drive)
    assert metrics.actuator_force_peak[0] == pytest.approx(np.max(np.abs(drive["actuator_force_1"])))
    passive = vm.event_metrics(vm.simulate(CAR.vehicle, CAR.suspension, bump, road.speed, duration_s=3.0))
    assert metrics.vdv < passive.vdv  # comfort first by default: the body barely moves
