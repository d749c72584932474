"""The optimal active full car checked by routes its author did not take.

The plant here is built from the binding equations of the project's model conventions
(M q'' + (S^T Kc S + U^T KT U) q = U^T KT zr - S^T u, corners LF, RF, RR, LR), in the car's
absolute coordinates with the road displacements as states, not from `active_plant` (relative
coordinates): the Riccati equation is solved on it by scipy, the closed loop is evaluated in
the frequency domain with the ISO 8608 spectrum written out here, and the preview controller is
checked against a sampled-data LQR whose delay line holds the road between the axles.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import scipy.linalg
import scipy.special

import vehicle_model as vm
from vehicle_model.active_covariance import output_covariance
from vehicle_model.active_plant import STATE_NAMES, active_plant
from vehicle_model.h2_control import h2_design
from vehicle_model.optimal_active import METRIC_CHANNELS, channel_spectra
from vehicle_model.road_shaping import road_cutoff_per_s

GRAVITY = 9.80665
N0 = 0.1  # ISO 8608 reference spatial frequency [cycles/m]
ROAD_PLANE_CUTOFF = 1e-4
"""[1/s]: the road's heave, pitch and roll levels leak away this slowly here (the library keeps
them exact): the ARE needs every uncontrollable mode stable. The gains and the optimal cost
move in proportion to it, by 1e-7 to 2e-6 relative at 1e-4 (10 times that at 1e-3): inside the
tolerance 1e-5 below (smaller cut-offs make the ARE ill-conditioned: 2e-5 at 1e-5)."""

CAR = vm.presets["sedan_skyhook"]
WEIGHTS = vm.ActiveWeights(road_holding=10.0, travel=1.0)


def conventions_plant(vehicle: vm.Vehicle, modal_stiffness: np.ndarray, warp_cutoff: float) -> dict:
    """x = (q (7), q' (7), zr (4), W_k (8)) with q = (H, P, R, zu1..4); u the four corner
    forces (compression positive: body up, wheel down); d the four corner road velocities.
    The road's displacement zr' = -(alpha Pw + eps (1 - Pw)) zr + d, Pw the projector on the
    warp pattern the body cannot follow (null(J^T)), alpha the design road's cut-off."""
    a, b, tf, tr = vehicle.cg_to_front, vehicle.cg_to_rear, vehicle.half_track_front, vehicle.half_track_rear
    w, q = a + b, b * tf + a * tr
    jac = np.array([[1, -a, -tf], [1, -a, tf], [1, b, tr], [1, b, -tr]], dtype=float)
    tf_matrix = np.array(
        [
            [b / (2 * w), b / (2 * w), a / (2 * w), a / (2 * w)],
            [-1 / (2 * w), -1 / (2 * w), 1 / (2 * w), 1 / (2 * w)],
            [-b / (2 * q), b / (2 * q), a / (2 * q), -a / (2 * q)],
            [-b / (2 * q), b / (2 * q), -a / (2 * q), a / (2 * q)],
        ]
    )
    springs = tf_matrix.T @ modal_stiffness @ tf_matrix  # Kc = TF^T Km TF
    s, u = np.hstack([jac, -np.eye(4)]), np.hstack([np.zeros((4, 3)), np.eye(4)])
    mf, mr = vehicle.unsprung_mass_front, vehicle.unsprung_mass_rear
    mass_inv = np.linalg.inv(
        np.diag([vehicle.sprung_mass, vehicle.pitch_inertia, vehicle.roll_inertia, mf, mf, mr, mr])
    )
    tires = np.diag([vehicle.tire_rate_front] * 2 + [vehicle.tire_rate_rear] * 2)
    wk_a, wk_b, wk_c, _ = vm.wk_state_space()
    n = 26
    big_a, big_b, big_g = np.zeros((n, n)), np.zeros((n, 4)), np.zeros((n, 4))
    big_a[0:7, 7:14] = np.eye(7)
    big_a[7:14, 0:7] = -mass_inv @ (s.T @ springs @ s + u.T @ tires @ u)
    big_a[7:14, 14:18] = mass_inv @ u.T @ tires
    big_b[7:14] = -mass_inv @ s.T
    warp = scipy.linalg.null_space(jac.T)[:, 0]
    warp_projector = np.outer(warp, warp)
    big_a[14:18, 14:18] = -(warp_cutoff * warp_projector + ROAD_PLANE_CUTOFF * (np.eye(4) - warp_projector))
    big_g[14:18] = np.eye(4)
    driver = np.array([1.0, -vehicle.driver_x, vehicle.driver_y])
    accel_x, accel_u = driver @ big_a[7:10], driver @ big_b[7:10]
    big_a[18:26, 18:26] = wk_a
    big_a[18:26] += wk_b @ accel_x[None]
    big_b[18:26] = wk_b @ accel_u[None]
    static = np.array([vehicle.sprung_mass * GRAVITY * b / (2 * w) + mf * GRAVITY] * 2
                      + [vehicle.sprung_mass * GRAVITY * a / (2 * w) + mr * GRAVITY] * 2)  # fmt: skip
    zero = np.zeros(4)
    rows = {"aw": (np.r_[np.zeros(18), wk_c[0]], zero), "a": (accel_x, accel_u)}
    for i in range(4):
        travel, rate, tire = np.zeros(n), np.zeros(n), np.zeros(n)
        travel[:7], rate[7:14], tire[:7], tire[14 + i] = s[i], s[i], tires[i, i] * u[i], -tires[i, i]
        rows |= {f"zs{i}": (travel, zero), f"rate{i}": (rate, zero), f"load{i}": (tire, zero)}
        rows[f"u{i}"] = (np.zeros(n), np.eye(4)[i])
    return {"A": big_a, "B": big_b, "G": big_g, "S": s, "U": u, "rows": rows, "static": static}


def cost_matrices(plant: dict, weights: vm.ActiveWeights) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Q, N, R of E[a^2] + rho_load mean E[DLC^2] + rho_travel mean E[zs^2] + rho_force mean E[u^2]."""
    rows = plant["rows"]
    terms = [(1.0, rows["aw" if weights.comfort == "weighted" else "a"])]
    terms += [(np.sqrt(weights.road_holding / 4) / plant["static"][i], rows[f"load{i}"]) for i in range(4)]
    terms += [(np.sqrt(weights.travel / 4), rows[f"zs{i}"]) for i in range(4)]
    cz = np.array([scale * c for scale, (c, _) in terms])
    dz = np.array([scale * d for scale, (_, d) in terms])
    return cz.T @ cz, cz.T @ dz, dz.T @ dz + weights.force / 4 * np.eye(4)


def riccati(plant: dict, weights: vm.ActiveWeights) -> tuple[np.ndarray, np.ndarray]:
    q, cross, r = cost_matrices(plant, weights)
    p = scipy.linalg.solve_continuous_are(plant["A"], plant["B"], q, r, s=cross)
    return p, np.linalg.solve(r, plant["B"].T @ p + cross.T)


def library_state_of(plant: dict) -> np.ndarray:
    """T (23, 26): the library's relative state (zs, zt, body rates, wheel rates, W_k) of ours."""
    t = np.zeros((23, 26))
    t[0:4, 0:7], t[4:8, 0:7], t[4:8, 14:18] = plant["S"], plant["U"], -np.eye(4)
    t[8:15, 7:14], t[15:23, 18:26] = np.eye(7), np.eye(8)
    return t


def velocity_intensity(road: vm.Road) -> float:
    """Two-sided intensity q [m^2/s] of the road velocity: Gd0 (n/n0)^-2 at speed V has the
    one-sided velocity PSD 4 pi^2 Gd0 n0^2 V."""
    return 2 * np.pi**2 * road.roughness * N0**2 * road.speed


def isotropic_correlation(road: vm.Road, vehicle: vm.Vehicle, freq_hz: np.ndarray) -> np.ndarray:
    """The left/right correlation of an isotropic road of waviness 2 (Dodds and Robson): x K1(x),
    x = 2 pi n d, n = f / V the spatial frequency, d = tf + tr the mean track."""
    x = 2 * np.pi * freq_hz / road.speed * (vehicle.half_track_front + vehicle.half_track_rear)
    return x * scipy.special.k1(x)


def band_metrics(plant: dict, gain: np.ndarray, vehicle: vm.Vehicle, road: vm.Road, correlation: object,
                 freq_hz: np.ndarray) -> dict[str, np.ndarray]:  # fmt: skip
    """PSDs of the closed loop u = -K x on the ISO road itself (the road displacement an input,
    one-sided PSD Gd0 n0^2 V / f^2 per path, left/right correlation a number or "isotropic", the rear wheels
    the front's w / V later) at `freq_hz`; and their trapezoid integrals (`rms`, `power`)."""
    closed = plant["A"] - plant["B"] @ gain
    car, road_states = np.r_[0:14, 18:26], np.r_[14:18]
    names = ["aw", "a"] + [f"{stem}{i}" for stem in ("load", "zs", "rate", "u") for i in range(4)]
    c = np.array([plant["rows"][k][0] - plant["rows"][k][1] @ gain for k in names])
    s = 2j * np.pi * freq_hz
    x = np.linalg.solve(s[:, None, None] * np.eye(car.size) - closed[np.ix_(car, car)],
                        np.broadcast_to(closed[np.ix_(car, road_states)], (s.size, car.size, 4)))  # fmt: skip
    per_corner = c[:, car] @ x + c[:, road_states]
    delay = np.exp(-s * vehicle.wheelbase / road.speed)
    paths = np.zeros((s.size, 4, 2), complex)  # corners LF, RF, RR, LR from the left and right paths
    paths[:, 0, 0] = paths[:, 1, 1] = 1
    paths[:, 2, 1] = paths[:, 3, 0] = delay
    h = per_corner @ paths
    path_psd = road.roughness * N0**2 * road.speed / freq_hz**2
    rho = isotropic_correlation(road, vehicle, freq_hz) if correlation == "isotropic" else np.full(s.size, correlation)
    paths_csd = np.stack([np.stack([np.ones_like(rho), rho], -1), np.stack([rho, np.ones_like(rho)], -1)], -2)
    csd = np.einsum("fok,fkl,fpl->fop", h, paths_csd, h.conj())
    csd *= path_psd[:, None, None]
    psd = np.einsum("foo->fo", csd).real
    index = {k: i for i, k in enumerate(names)}
    power = np.array([-csd[:, index[f"u{i}"], index[f"rate{i}"]].real for i in range(4)]).T
    rms = dict(zip(names, np.sqrt(np.trapezoid(psd, freq_hz, axis=0)), strict=True))
    return {"psd": psd, "names": names, "rms": rms, "power": np.trapezoid(power, freq_hz, axis=0)}


def dense_band_grid(closed_loop: np.ndarray, band: tuple[float, float]) -> np.ndarray:
    """A grid on which the trapezoid is exact to 1e-5: 2e4 uniform points (2000 a period of the
    wheelbase ripple) and, around each oscillatory mode, 801 points f_peak + zeta f_n tan(theta),
    theta uniform (for a Lorentzian peak the trapezoid in theta is exact)."""
    points = [np.linspace(*band, 20_001)]
    for lam in np.linalg.eigvals(closed_loop):
        if lam.imag > 0:
            half_width = -lam.real / (2 * np.pi)
            points.append(lam.imag / (2 * np.pi) + half_width * np.tan(np.linspace(-1.5707, 1.5707, 801)))
    return np.unique(np.clip(np.concatenate(points), *band))


def test_riccati_cost_and_gains_equal_those_of_a_plant_built_from_the_conventions():
    """The LQ-optimal cost q tr(G^T P G) (white corner road velocities) is coordinate free, and
    the gains map by the state transformation: K_ours = K_library T."""
    road = vm.Road.iso8608("C", speed=25.0)
    for weights in (WEIGHTS, vm.ActiveWeights(road_holding=300.0, travel=1e4, comfort="unweighted")):
        library = vm.optimal_active(CAR.vehicle, CAR.suspension, road, weights).design
        plant = conventions_plant(CAR.vehicle, CAR.suspension.stiffness, road_cutoff_per_s(road))
        p, gain = riccati(plant, weights)
        ours = velocity_intensity(road) * np.trace(plant["G"].T @ p @ plant["G"])
        theirs = velocity_intensity(road) * np.trace(library.plant.E.T @ library.riccati @ library.plant.E)
        assert ours == pytest.approx(theirs, rel=1e-5)
        mapped = library.gain @ library_state_of(plant)
        assert np.abs(gain - mapped).max() < 1e-5 * np.abs(mapped).max()


def test_the_force_pushes_the_body_up_and_the_wheel_down_as_the_conventions_say():
    """A compression force at corner 1 (LF): the body's heave accelerates up (z down: < 0), its
    pitch nose up (> 0, the corner ahead of the CG) and its roll left side up (> 0: right side
    down), wheel 1
    down (> 0), the other wheels not at all; in the plant and in the preview closed loop
    (whose inputs carry the feedforward forces). And the Riccati comparison above sees the sign:
    with the wheels' reaction flipped in our plant, the gains differ by 9 %, 1e4 times its
    tolerance."""
    road = vm.Road.iso8608("C", speed=25.0)
    controller = vm.optimal_active(CAR.vehicle, CAR.suspension, road, WEIGHTS, preview_distance=0.0)
    per_force = controller.design.plant.B[:, 0]
    body, wheels = per_force[STATE_NAMES.index("d(H)/dt") :][:3], per_force[STATE_NAMES.index("d(zu1)/dt") :][:4]
    loop = controller.state_space()
    accel = loop.B[7:14, loop.input_names.index("preview_force_1")]
    for heave_pitch_roll, wheel in ((body, wheels), (accel[:3], accel[3:])):
        assert heave_pitch_roll[0] < 0 and heave_pitch_roll[1] > 0 and heave_pitch_roll[2] > 0
        assert wheel[0] > 0 and np.all(wheel[1:] == 0)
        assert wheel[0] == pytest.approx(1 / CAR.vehicle.unsprung_mass_front)
        assert heave_pitch_roll[0] == pytest.approx(-1 / CAR.vehicle.sprung_mass)

    plant = conventions_plant(CAR.vehicle, CAR.suspension.stiffness, road_cutoff_per_s(road))
    plant["B"][10:14] *= -1
    _, gain = riccati(plant, WEIGHTS)
    mapped = vm.optimal_active(CAR.vehicle, CAR.suspension, road, WEIGHTS).gain @ library_state_of(plant)
    assert np.abs(gain - mapped).max() > 1e-2 * np.abs(mapped).max()


@pytest.mark.parametrize("coherence, correlation", [("full", 1.0), ("independent", 0.0), ("isotropic", "isotropic")])
def test_spectra_and_metrics_equal_an_independent_evaluation_on_the_iso_road(coherence, correlation):
    """Our closed loop on our road spectrum (the isotropic coherence x K1(x) written out here):
    every PSD the library integrates within 2e-4 at
    each frequency (our road plane's cut-off eps acts as eps / (2 pi f): 1.6e-4 at 0.1 Hz, the
    worst measured 1.8e-4 there, 10 times that with eps 10 times larger); the r.m.s. values it
    reports within 2e-3 (its grid's trapezoid, 8 points a period of the wheelbase ripple: 9e-4
    measured; our grid is exact to 1e-5) and the mean powers within 5e-3 (2e-3 measured)."""
    road = vm.Road.iso8608("C", speed=25.0, coherence=coherence)
    library = vm.optimal_active(CAR.vehicle, CAR.suspension, road, WEIGHTS)
    plant = conventions_plant(CAR.vehicle, CAR.suspension.stiffness, road_cutoff_per_s(road))
    _, gain = riccati(plant, WEIGHTS)
    spot = np.geomspace(0.1, 100.0, 300)
    evaluated = band_metrics(plant, gain, CAR.vehicle, road, correlation, spot)
    theirs = channel_spectra(library.design, road, spot)[0]
    pairs = {"aw": "driver_accel_weighted", "a": "driver_accel"}
    pairs |= {f"{mine}{i}": f"{lib}_{i + 1}" for mine, lib in (("load", "tire_load"), ("zs", "susp_compression"),
                                                               ("rate", "susp_rate"), ("u", "actuator_force"))
              for i in range(4)}  # fmt: skip
    for k, mine in enumerate(evaluated["names"]):
        theirs_k = theirs[:, METRIC_CHANNELS.index(pairs[mine])]
        assert np.allclose(evaluated["psd"][:, k], theirs_k, rtol=2e-4), mine

    dense = band_metrics(plant, gain, CAR.vehicle, road, correlation, dense_band_grid(plant["A"] - plant["B"] @ gain,
                                                                                     library.band_hz))  # fmt: skip
    rms = dense["rms"]
    assert library.weighted_accel_rms == pytest.approx(rms["aw"], rel=2e-3)
    assert library.driver_accel_rms == pytest.approx(rms["a"], rel=2e-3)
    for i in range(4):
        assert library.tire_load_rms[i] == pytest.approx(rms[f"load{i}"], rel=2e-3)
        assert library.suspension_travel_rms[i] == pytest.approx(rms[f"zs{i}"], rel=2e-3)
        assert library.actuator_force_rms[i] == pytest.approx(rms[f"u{i}"], rel=2e-3)
    assert library.actuator_power_mean == pytest.approx(dense["power"], rel=5e-3)


def test_a_heavy_force_weight_tends_to_the_springs_only_car_and_its_metrics_stay_right():
    """With the heaviest force weight allowed (1 N r.m.s. costs as much as 1 m/s^2 of a_w) the
    closed loop tends to the car on its springs alone, undamped: its seven modes at the springs-
    only natural frequencies (solved here from M and K) within 0.1 %, damping ratios below 1e-3.
    The peaks are then 1e-4 f_n wide; the reported metrics must still be their integrals (our
    peak-resolved grid): within 0.5 %, the mean power (which no r.m.s. bounds less tightly than
    |E[u zs']| <= sigma_u sigma_zs') within 1 %. The summary says the result is not physical
    (the tires leave the road)."""
    road = vm.Road.iso8608("C", speed=25.0, coherence="full")
    weights = vm.ActiveWeights(force=1.0)
    controller = vm.optimal_active(CAR.vehicle, CAR.suspension, road, weights)
    plant = conventions_plant(CAR.vehicle, CAR.suspension.stiffness, road_cutoff_per_s(road))
    stiffness_per_mass = -plant["A"][7:14, 0:7]  # M^-1 (S^T Kc S + U^T KT U)
    natural_hz = np.sqrt(np.linalg.eigvals(stiffness_per_mass).real) / (2 * np.pi)
    closed = np.linalg.eigvals(controller.design.closed_loop_matrix)
    for f_n in natural_hz:
        nearest = closed[np.argmin(np.abs(np.abs(closed) / (2 * np.pi) - f_n))]
        assert abs(nearest) / (2 * np.pi) == pytest.approx(f_n, rel=1e-3)
        assert -nearest.real / abs(nearest) < 1e-3

    _, gain = riccati(plant, weights)
    dense = band_metrics(plant, gain, CAR.vehicle, road, 1.0, dense_band_grid(plant["A"] - plant["B"] @ gain,
                                                                              controller.band_hz))  # fmt: skip
    rms = dense["rms"]
    assert controller.weighted_accel_rms == pytest.approx(rms["aw"], rel=5e-3)
    for i in range(4):
        assert controller.tire_load_rms[i] == pytest.approx(rms[f"load{i}"], rel=5e-3)
        assert controller.suspension_travel_rms[i] == pytest.approx(rms[f"zs{i}"], rel=5e-3)
        assert abs(controller.actuator_power_mean[i]) <= rms[f"u{i}"] * rms[f"rate{i}"]
    assert controller.actuator_power_mean == pytest.approx(dense["power"], rel=1e-2)
    assert "not physical" in repr(controller)


def design_road_cost(design, road: vm.Road, weights: vm.ActiveWeights) -> float:
    """The cost E[a^2] + rho_load mean E[DLC^2] + rho_travel mean E[zs^2] + rho_force mean E[u^2]
    of a library design on the design road, every frequency (its Lyapunov variances)."""
    comfort = "driver_accel_weighted" if weights.comfort == "weighted" else "driver_accel"
    channels = (comfort, *(f"{stem}_{i}" for stem in ("tire_load", "susp_compression", "actuator_force")
                           for i in range(1, 5)))  # fmt: skip
    var = np.diag(output_covariance(design, road, design.plant.channel_matrices(channels)))
    static = np.asarray(vm.static_tire_loads(design.plant.vehicle).per_corner)
    return float(var[0] + weights.road_holding * np.mean(var[1:5] / static**2)
                 + weights.travel * np.mean(var[5:9]) + weights.force * np.mean(var[9:13]))  # fmt: skip


def sampled_preview_cost(plant: dict, weights: vm.ActiveWeights, road: vm.Road, correlation: float,
                         wheelbase_delay_s: float, n_between: int, n_ahead: int = 0) -> float:  # fmt: skip
    """The least cost per second of a sampled-data controller (force held over each sample,
    h = T / n_between) that knows the road from n_ahead samples before the front wheels: a
    discrete LQR with the road in a delay line of 2 (n_ahead + n_between) states. The road
    velocity is held over each sample (white in discrete time, variance q / h); the rear
    wheels get the front's n_between samples later. The cost over each sample is integrated
    exactly (Van Loan). The unknown part (the new road at the sensor) enters the expected cost
    through the Riccati matrix and its own term of the sample's cost."""
    h = wheelbase_delay_s / n_between
    q, cross, r = cost_matrices(plant, weights)
    a, n = plant["A"], plant["A"].shape[0]
    held = np.hstack([plant["B"], plant["G"][:, [0, 1]], plant["G"][:, [3, 2]]])  # u, front (L, R), rear (L, R)
    m = held.shape[1]
    flow = np.zeros((n + m, n + m))
    flow[:n, :n], flow[:n, n:] = a, held
    rate = np.zeros((n + m, n + m))
    rate[:n, :n], rate[:n, n : n + 4], rate[n : n + 4, :n], rate[n : n + 4, n : n + 4] = q, cross, cross.T, r
    van_loan = scipy.linalg.expm(np.block([[-flow.T, rate], [np.zeros_like(flow), flow]]) * h)
    step = van_loan[n + m :, n + m :]
    sample_cost = step.T @ van_loan[: n + m, n + m :]
    line = n_ahead + n_between
    ny = n + 2 * line

    def slot(j: int) -> slice:  # the road velocities (L, R) the sensor saw j samples ago
        return slice(n + 2 * (j - 1), n + 2 * j)

    # (x, u, front, rear) of the sample from (y, u, s): s the road the sensor sees now.
    pick = np.zeros((n + m, ny + 6))
    pick[:n, :n], pick[n : n + 4, ny : ny + 4] = np.eye(n), np.eye(4)
    pick[n + 4 : n + 6, slot(n_ahead) if n_ahead else slice(ny + 4, ny + 6)] = np.eye(2)
    pick[n + 6 :, slot(line)] = np.eye(2)
    moved = step[:n] @ pick
    a_y = np.zeros((ny, ny))
    a_y[:n] = moved[:, :ny]
    a_y[n + 2 :, n : ny - 2] = np.eye(2 * line - 2)  # the delay line shifts
    b_y, g_y = np.zeros((ny, 4)), np.zeros((ny, 2))
    b_y[:n], g_y[:n], g_y[slot(1)] = moved[:, ny : ny + 4], moved[:, ny + 4 :], np.eye(2)
    cost = pick.T @ (sample_cost + sample_cost.T) / 2 @ pick
    p = scipy.linalg.solve_discrete_are(a_y, b_y, cost[:ny, :ny], cost[ny : ny + 4, ny : ny + 4],
                                        s=cost[:ny, ny : ny + 4])  # fmt: skip
    noise = velocity_intensity(road) / h * np.array([[1, correlation], [correlation, 1]])
    return float(np.trace(g_y.T @ p @ g_y @ noise) + np.trace(cost[ny + 4 :, ny + 4 :] @ noise)) / h


PREVIEW_CAR = vm.presets["sedan"]
PREVIEW_WEIGHTS = vm.ActiveWeights(road_holding=30.0, travel=10.0)


def _preview_case(coherence: str, preview_distance: float | None):
    road = vm.Road.iso8608("C", speed=25.0, coherence=coherence)
    vehicle = PREVIEW_CAR.vehicle
    library = active_plant(vehicle, PREVIEW_CAR.suspension, road_cutoff_per_s(road))
    delay = road.wheelbase_delay(vehicle)
    lead = None if preview_distance is None else preview_distance / road.speed
    cost = design_road_cost(h2_design(library, PREVIEW_WEIGHTS, delay, lead), road, PREVIEW_WEIGHTS)
    plant = conventions_plant(vehicle, PREVIEW_CAR.suspension.stiffness, road_cutoff_per_s(road))
    return road, plant, delay, cost


def test_wheelbase_preview_cost_is_the_limit_of_sampled_preview_controllers_from_above():
    """Wheelbase preview (the rear wheels' road known from the front wheels'): the sampled-data
    optimum with 80 and 160 samples over the wheelbase (h = 1.3 and 0.65 ms) falls towards the
    library's exact feedforward cost and stays above it, within 1e-4 at 160 (measured 2.3e-5;
    8.9e-4 at 80, 4.6e-3 at 40: second order in h). No preview costs 29 % more."""
    road, plant, delay, exact = _preview_case("full", 0.0)
    coarse = sampled_preview_cost(plant, PREVIEW_WEIGHTS, road, 1.0, delay, 80)
    fine = sampled_preview_cost(plant, PREVIEW_WEIGHTS, road, 1.0, delay, 160)
    assert coarse > fine > exact
    assert fine == pytest.approx(exact, rel=1e-4)
    assert design_road_cost(h2_design(active_plant(PREVIEW_CAR.vehicle, PREVIEW_CAR.suspension,
                                                   road_cutoff_per_s(road)), PREVIEW_WEIGHTS, delay, None),
                            road, PREVIEW_WEIGHTS) > 1.2 * exact  # fmt: skip


def test_look_ahead_preview_cost_is_the_limit_of_sampled_preview_controllers():
    """The road known a quarter wheelbase (0.65 m) ahead of the front axle: the sampled optimum
    approaches the library's cost from below, by 4.8 % at 40 samples over the wheelbase, 2.5 %
    at 80, 1.3 % at 160 (first order: the held road velocity is smoother than white, which the
    controller now sees coming at the front wheels too); the extrapolation 2 J(80) - J(40)
    within 3e-3 (measured -2.4e-3; -5.8e-4 from 80 and 160). Without the look-ahead (wheelbase
    preview only) the cost is 40 % higher: far outside."""
    road, plant, delay, exact = _preview_case("full", 0.25 * PREVIEW_CAR.vehicle.wheelbase)
    coarse = sampled_preview_cost(plant, PREVIEW_WEIGHTS, road, 1.0, delay, 40, 10)
    fine = sampled_preview_cost(plant, PREVIEW_WEIGHTS, road, 1.0, delay, 80, 20)
    assert coarse < fine < exact
    assert 2 * fine - coarse == pytest.approx(exact, rel=3e-3)


def _mirror_of_states() -> np.ndarray:
    """The left-right mirror image on `STATE_NAMES`: corners 1 <-> 2 and 3 <-> 4, roll rate
    negated, the rest (heave, pitch, the driver's W_k states) unchanged."""
    corner = {1: 2, 2: 1, 3: 4, 4: 3}
    mirror = np.zeros((len(STATE_NAMES), len(STATE_NAMES)))
    for i, name in enumerate(STATE_NAMES):
        image = name
        for stem in ("zs", "zt", "d(zu"):
            if name.startswith(stem):
                number = int(name[len(stem)])
                image = f"{stem}{corner[number]}{name[len(stem) + 1 :]}"
        mirror[STATE_NAMES.index(image), i] = -1.0 if name == "d(R)/dt" else 1.0
    return mirror


def test_a_driver_on_the_centre_line_gets_left_right_mirrored_gains():
    """The car is laterally symmetric; with the driver on its centre line the optimal force at
    the right front is the left front's of the mirrored state (1e-8 of the largest gain); with
    the driver on the left (the preset) it is not (the left tires' loads may vary more)."""
    road = vm.Road.iso8608("C", speed=25.0)
    corner_swap = np.eye(4)[[1, 0, 3, 2]]
    for driver_y, symmetric in ((0.0, True), (CAR.vehicle.driver_y, False)):
        vehicle = CAR.vehicle.replace(driver_y=driver_y)
        gain = vm.optimal_active(vehicle, CAR.suspension, road, WEIGHTS).gain
        asymmetry = np.abs(corner_swap @ gain @ _mirror_of_states() - gain).max() / np.abs(gain).max()
        assert (asymmetry < 1e-8) == symmetric, asymmetry


def test_weighing_road_holding_less_buys_comfort_with_tire_load():
    """Along the road-holding sweep each optimum trades: as rho_load falls a_w falls and the
    overall DLC rises, point by point (on the design cost's own terms every frequency; here on
    the reported band metrics, the same to 0.2 %)."""
    road = vm.Road.iso8608("C", speed=25.0)
    frontier = vm.active_frontier(CAR.vehicle, CAR.suspension, road, weights=np.geomspace(1e-2, 1e3, 8))
    assert np.all(np.diff(frontier.weighted_accel_rms) > 0)
    assert np.all(np.diff(frontier.overall_dynamic_load_coefficient) < 0)


def test_weights_of_the_wrong_type_are_refused_in_the_users_terms():
    """A dict of weights (what a notebook user may try) is answered with the call that takes it,
    not an AttributeError from deep inside; likewise the frontier's base weights."""
    road = vm.Road.iso8608("C", speed=25.0)
    with pytest.raises(
        ValueError, match=r"^weights must be an ActiveWeights, such as vm\.ActiveWeights\(road_holding=3\)"
    ):
        vm.optimal_active(CAR.vehicle, CAR.suspension, road, {"road_holding": 3})
    with pytest.raises(ValueError, match=r"^base must be an ActiveWeights"):
        vm.active_frontier(CAR.vehicle, CAR.suspension, road, base=(10.0, 1.0))


def test_a_memoryless_gain_beats_the_no_preview_lqr_on_the_road_with_the_wheelbase_delay():
    """The no-preview gains are the LQ optimum for white road velocities at the four corners,
    independent of each other; on the road the rear wheels meet the front wheels' road w / V
    later, which the state carries, so another static gain u = -K x does better: one step down
    the gradient of the true cost (the library's Lyapunov variances, which hold the delay)
    lowers it by 2.6 % (12 steps: 4.4 %, a_w 2.7 % below the no-preview frontier at the same
    road holding with less travel). No static gain beats the wheelbase preview (it knows the
    state's history, hence the front wheels' road): that frontier is the bound for every design
    that does not look ahead."""
    road = vm.Road.iso8608("C", speed=25.0, coherence="full")
    plant = active_plant(PREVIEW_CAR.vehicle, PREVIEW_CAR.suspension, road_cutoff_per_s(road))
    delay = road.wheelbase_delay(PREVIEW_CAR.vehicle)
    lqr = h2_design(plant, PREVIEW_WEIGHTS, delay, None)

    def cost(gain: np.ndarray) -> float:
        return design_road_cost(dataclasses.replace(lqr, gain=gain), road, PREVIEW_WEIGHTS)

    k0 = lqr.gain
    scale = np.maximum(np.abs(k0), 1e-6 * np.abs(k0).max())
    gradient = np.zeros_like(k0)
    for index in np.ndindex(k0.shape):
        step = np.zeros_like(k0)
        step[index] = 1e-5 * max(abs(k0[index]), 1e-3 * np.abs(k0).max())
        gradient[index] = (cost(k0 + step) - cost(k0 - step)) / (2 * step[index])
    direction = -gradient * scale**2
    better = k0 + 0.3 * direction / np.abs(direction / scale).max()  # each gain changes by 30 % at most
    assert np.all(np.linalg.eigvals(plant.A + plant.road_leak - plant.B @ better).real < 0)
    assert cost(better) < 0.98 * cost(k0)
    assert design_road_cost(h2_design(plant, PREVIEW_WEIGHTS, delay, 0.0), road, PREVIEW_WEIGHTS) < cost(better)


def test_a_road_whose_velocity_is_not_white_is_refused_in_the_controllers_terms():
    """Not in the words of the quarter-car LQR frontier, which a user of `optimal_active` did not call."""
    road = vm.Road.iso8608("C", speed=25.0, waviness=2.5)
    for call in (
        lambda: vm.optimal_active(CAR.vehicle, CAR.suspension, road),
        lambda: vm.active_frontier(CAR.vehicle, CAR.suspension, road),
    ):
        with pytest.raises(
            ValueError, match=r"^Road.waviness = 2.5: the optimal active controller .* waviness 2"
        ) as error:
            call()
        assert "LQR frontier" not in str(error.value)


def test_the_wk_states_in_the_plant_are_iso_2631_1s_weighting():
    """The comfort term is only a_w's if the plant's W_k states are W_k: the state space's
    response equals ISO 2631-1 Annex A's product (band limits 0.4 and 100 Hz, the a-v
    transition 12.5 Hz, Q 0.63, the upward step 2.37 / 3.35 Hz, Q 0.91) written out here, to
    round-off; 0.482 at 1 Hz as the standard's table."""
    freq = np.geomspace(0.1, 400.0, 120)
    s = 2j * np.pi * freq
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * f for f in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35))
    high_pass = s**2 / (s**2 + w1 * s * np.sqrt(2) + w1**2)
    low_pass = w2**2 / (s**2 + w2 * s * np.sqrt(2) + w2**2)
    transition = (1 + s / w3) / (1 + s / (0.63 * w4) + (s / w4) ** 2)
    step = (s**2 + s * w5 / 0.91 + w5**2) / (s**2 + s * w6 / 0.91 + w6**2)
    iso = high_pass * low_pass * transition * step
    a, b, c, d = vm.wk_state_space()
    state_space = np.array([(c @ np.linalg.solve(x * np.eye(a.shape[0]) - a, b) + d)[0, 0] for x in s])
    np.testing.assert_allclose(state_space, iso, rtol=1e-10)
    at_1hz = (c @ np.linalg.solve(2j * np.pi * np.eye(a.shape[0]) - a, b) + d)[0, 0]
    assert abs(at_1hz) == pytest.approx(0.482, abs=1e-3)
