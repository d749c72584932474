"""Semi-active dampers, actuator limits and bump stops: the limits where they are linear designs
(computed exactly by the first-order hold), energy, saturation, and the integrator's accuracy."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.integrate
from numpy.testing import assert_allclose
from reference import assemble, geometry, jacobian_by_hand, tf_by_hand

import vehicle_model as vm

SKYHOOK = vm.presets["sedan_skyhook"]
VEHICLE = SKYHOOK.vehicle
BUMP = vm.CosineBump(height=0.05, length=0.5, side="left")
HUMP = vm.SpeedHump()
CHANNELS = ("body_heave", "body_pitch", "body_roll", "driver_accel", "driver_accel_weighted", "tire_load_1",
            "tire_load_3", "susp_compression_2", "susp_compression_4")  # fmt: skip


def assert_same(response, reference, rtol, channels=CHANNELS):
    for name in channels:
        scale = np.abs(reference[name]).max()
        assert_allclose(response[name], reference[name], atol=rtol * scale + 1e-12, err_msg=name)  # + round-off


def passive_with_extra_damping(suspension, front, rear):
    extra = vm.corner_to_modal_matrix(VEHICLE, np.diag([front, front, rear, rear]))
    return vm.Suspension(suspension.stiffness, suspension.damping + extra)


@pytest.mark.parametrize("law", vm.SEMI_ACTIVE_LAWS)
@pytest.mark.parametrize("damping", [0.0, 1500.0])
def test_semi_active_with_minimum_equal_to_maximum_is_the_passive_design(law, damping):
    """c_min = c_max = c: the variable damper is a passive damper c beside the design's own."""
    control = vm.SemiActive(law=law, min_damping_front=damping, max_damping_front=damping,
                            min_damping_rear=damping, max_damping_rear=damping,
                            groundhook_front=3000.0, groundhook_rear=3000.0)  # fmt: skip
    semi = vm.simulate(VEHICLE, SKYHOOK.suspension, BUMP, 8.0, control=control)
    passive = vm.simulate(VEHICLE, passive_with_extra_damping(SKYHOOK.suspension, damping, damping), BUMP, 8.0)
    assert_same(semi, passive, rtol=3e-5)
    for i in range(1, 5):
        assert_allclose(semi[f"actuator_force_{i}"], damping * semi[f"susp_rate_{i}"], atol=1e-9)


@pytest.mark.parametrize("law", vm.SEMI_ACTIVE_LAWS)
@pytest.mark.parametrize("event", [BUMP, vm.EventOnRoad(vm.RandomRoad.iso8608("D", 200.0, seed=1), HUMP)])
def test_semi_active_damper_never_puts_energy_in(law, event):
    control = vm.SemiActive(law=law, groundhook_front=3000.0, groundhook_rear=3000.0)
    semi = vm.simulate(VEHICLE, SKYHOOK.suspension, event, 10.0, control=control)
    for i in range(1, 5):
        dissipated = semi[f"actuator_force_{i}"] * semi[f"susp_rate_{i}"]
        assert np.all(dissipated >= 0), i
        assert np.all(semi[f"actuator_power_{i}"] <= 0)
        # and it does follow the demand where it can: not just the minimum damper
        assert np.abs(semi[f"actuator_force_{i}"]).max() > 2 * 200.0 * np.abs(semi[f"susp_rate_{i}"]).max() * 0.1
    # while the active design it imitates does supply energy at times
    active = vm.simulate(VEHICLE, SKYHOOK.suspension, event, 10.0)
    assert np.any(active["actuator_power_1"] > 0)


def test_clipped_skyhook_follows_the_demand_where_it_dissipates_and_gives_the_minimum_elsewhere():
    control = vm.SemiActive(min_damping_front=100.0, max_damping_front=1e4,
                            min_damping_rear=100.0, max_damping_rear=1e4)  # fmt: skip
    semi = vm.simulate(VEHICLE, SKYHOOK.suspension, HUMP, 8.0, control=control)
    demand, force, rate = semi["actuator_demand_1"], semi["actuator_force_1"], semi["susp_rate_1"]
    follows = (
        (demand * rate > 0)
        & (np.abs(demand / np.where(rate == 0, 1, rate)) <= 1e4)
        & (np.abs(demand / np.where(rate == 0, 1, rate)) >= 100.0)
    )
    assert follows.sum() > 100 and (~follows).sum() > 100
    assert_allclose(force[follows], demand[follows], rtol=1e-12)
    opposite = demand * rate < 0
    assert_allclose(force[opposite], 100.0 * rate[opposite], rtol=1e-12)


def test_saturated_actuator_never_exceeds_its_limit():
    peak = np.abs(vm.simulate(VEHICLE, SKYHOOK.suspension, HUMP, 8.0)["actuator_force_1"]).max()
    limit = vm.ActuatorLimit(max_force_front=0.4 * peak, max_force_rear=0.3 * peak)
    resp = vm.simulate(VEHICLE, SKYHOOK.suspension, HUMP, 8.0, control=limit)
    for i, share in zip(range(1, 5), (0.4, 0.4, 0.3, 0.3), strict=True):
        force = np.abs(resp[f"actuator_force_{i}"])
        assert force.max() <= share * peak * (1 + 1e-12)
        assert force.max() == pytest.approx(share * peak)  # and it does saturate
        assert np.abs(resp[f"actuator_demand_{i}"]).max() > share * peak


def test_limit_far_above_the_peak_force_is_the_linear_design():
    linear = vm.simulate(VEHICLE, SKYHOOK.suspension, BUMP, 8.0)
    limited = vm.simulate(VEHICLE, SKYHOOK.suspension, BUMP, 8.0,
                          control=vm.ActuatorLimit(max_force_front=5000.0, max_force_rear=5000.0))  # fmt: skip
    assert np.abs(linear["actuator_force_1"]).max() < 0.5 * 5000.0
    assert_same(limited, linear, rtol=3e-5)


def test_bump_stop_never_engaged_changes_nothing():
    linear = vm.simulate(VEHICLE, SKYHOOK.suspension, BUMP, 8.0)
    peak = max(np.abs(linear[f"susp_compression_{i}"]).max() for i in range(1, 5))
    stop = vm.BumpStop(rattle_space_front=1.5 * peak, rattle_space_rear=1.5 * peak, stiffness=5e5)
    stopped = vm.simulate(VEHICLE, SKYHOOK.suspension, BUMP, 8.0, control=stop)
    assert stopped.bump_stop_engagements == (0, 0, 0, 0)
    assert_same(stopped, linear, rtol=3e-5)


def test_bump_stop_engagements_are_counted_and_limit_the_travel():
    linear = vm.simulate(VEHICLE, SKYHOOK.suspension, HUMP, 8.0)
    peak = np.abs(linear["susp_compression_1"]).max()
    stop = vm.BumpStop(rattle_space_front=0.5 * peak, rattle_space_rear=0.5 * peak, stiffness=5e5)
    stopped = vm.simulate(VEHICLE, SKYHOOK.suspension, HUMP, 8.0, control=stop)
    travel = np.abs(stopped["susp_compression_1"])
    assert travel.max() < peak
    # count the excursions past the rattle space independently: each run of samples beyond it
    beyond = travel > 0.5 * peak
    runs = np.count_nonzero(beyond[1:] & ~beyond[:-1]) + int(beyond[0])
    assert stopped.bump_stop_engagements[0] == runs >= 1
    force = stopped["bump_stop_force_1"]
    assert_allclose(force[beyond], 5e5 * (travel[beyond] - 0.5 * peak) * np.sign(stopped["susp_compression_1"][beyond]))
    assert np.all(force[~beyond] == 0)


STOPPED = (vm.SemiActive(), vm.BumpStop(rattle_space_front=0.02, stiffness=1e6))


@pytest.mark.parametrize(
    ("control", "rtol"),
    [
        (vm.SemiActive(), 1e-4),
        (STOPPED, 1e-4),
        (vm.ActuatorLimit(), 1e-4),
        (vm.SemiActive(law="on_off_skyhook"), 1e-2),
    ],
)
def test_integration_at_the_page_sample_rate_converges(control, rtol):
    """The default substeps against twice as many (half the step): the same to a small fraction of the
    peak, so the result at 500 Hz is accurate. Under the on/off law the force, and with it the
    acceleration, jumps at each switch, and a switch a substep later changes the samples at it by
    the jump: there the accelerations agree to three times the tolerance, the raw one in r.m.s."""
    default = vm.simulate(VEHICLE, SKYHOOK.suspension, HUMP, 8.0, control=control)
    n = default.substeps
    assert n >= 1
    finer = vm.simulate(VEHICLE, SKYHOOK.suspension, HUMP, 8.0, control=control, substeps=2 * n)
    switching = isinstance(control, vm.SemiActive) and control.law == "on_off_skyhook"
    accelerations = ("driver_accel", "driver_accel_weighted") if switching else ()
    assert_same(default, finer, rtol=rtol, channels=[name for name in CHANNELS if name not in accelerations])
    if switching:
        assert_same(default, finer, rtol=3 * rtol, channels=["driver_accel_weighted"])
        difference = default["driver_accel"] - finer["driver_accel"]
        assert np.sqrt(np.mean(difference**2)) <= 3 * rtol * np.sqrt(np.mean(finer["driver_accel"] ** 2))


def clipped_skyhook_by_hand(vehicle, suspension, event, speed_mps, low, high, duration_s, rate_hz):
    """The semi-active car integrated independently of the library's integrator: the 7-DOF
    equations assembled by hand (`reference.assemble`, passive part only), the clipped skyhook
    damper force written from the control's definition, by scipy's DOP853 at a tolerance far
    below the one tested. Returns the samples' body heave, compression 1 and damper force 1."""
    mass, damping, stiffness, _ = assemble(vehicle, suspension.stiffness, suspension.damping, np.zeros((4, 4)))
    tf, jac = tf_by_hand(*geometry(vehicle)), jacobian_by_hand(*geometry(vehicle))
    mass_inverse = np.linalg.inv(mass)
    skyhook = tf.T @ suspension.absolute_damping @ tf  # corner absolute damping Bc
    tires = np.diag([vehicle.tire_rate_front] * 2 + [vehicle.tire_rate_rear] * 2)
    time_s = np.arange(round(duration_s * rate_hz) + 1) / rate_hz
    road = event.corner_profiles(vehicle, speed_mps, time_s)  # zr at the samples, linear between

    def damper(q, v):
        rate = jac @ v[:3] - v[3:]  # zs'
        demand = skyhook @ (jac @ v[:3])  # Bc zb'
        asked = np.divide(demand, rate, out=np.full(4, np.inf), where=rate != 0)
        c = np.where(demand * rate > 0, np.clip(asked, low, high), low)
        return c * rate

    def slope(t, x):
        q, v = x[:7], x[7:]
        k = min(int(t * rate_hz), time_s.size - 2)
        zr = road[k] + (t * rate_hz - k) * (road[k + 1] - road[k])
        f = damper(q, v)
        generalized = np.concatenate([-jac.T @ f, f + tires @ zr])
        return np.concatenate([v, mass_inverse @ (generalized - damping @ v - stiffness @ q)])

    solution = scipy.integrate.solve_ivp(slope, (0.0, time_s[-1]), np.zeros(14), method="DOP853", t_eval=time_s,
                                         rtol=1e-11, atol=1e-13, max_step=0.5 / rate_hz)  # fmt: skip
    states = solution.y.T
    forces = np.array([damper(x[:7], x[7:]) for x in states])
    return states[:, 0], states[:, :3] @ jac[0] - states[:, 3], forces[:, 0]


@pytest.mark.parametrize(("low", "high"), [(0.0, 4000.0), (200.0, 8000.0)])
def test_clipped_skyhook_at_the_page_sample_rate_matches_an_independent_fine_integration(low, high):
    """The accuracy the time module states: the clipped law at 500 Hz with its default substeps
    within 1e-4 of the peak of an independent, much finer integration (the switches of the clip,
    where a fixed step loses the method's order, are located)."""
    control = vm.SemiActive(min_damping_front=low, max_damping_front=high,
                            min_damping_rear=low, max_damping_rear=high)  # fmt: skip
    response = vm.simulate(VEHICLE, SKYHOOK.suspension, BUMP, 8.0, duration_s=1.0, control=control)
    heave, compression, force = clipped_skyhook_by_hand(VEHICLE, SKYHOOK.suspension, BUMP, 8.0, low, high, 1.0, 500)
    for name, reference in (("body_heave", heave), ("susp_compression_1", compression), ("actuator_force_1", force)):
        assert_allclose(response[name], reference, atol=1e-4 * np.abs(reference).max(), err_msg=name)


def test_control_validation():
    with pytest.raises(ValueError, match="min_damping_front = 900 N s/m exceeds max_damping_front"):
        vm.SemiActive(min_damping_front=900.0, max_damping_front=800.0)
    with pytest.raises(ValueError, match=r"SemiActive.law = .sky. is not a law"):
        vm.SemiActive(law="sky")
    with pytest.raises(ValueError, match=r"ActuatorLimit.max_force_front .* = -1 is out of range"):
        vm.ActuatorLimit(max_force_front=-1.0)
    with pytest.raises(ValueError, match=r"BumpStop.stiffness .* = 0 is out of range"):
        vm.BumpStop(stiffness=0.0)
    with pytest.raises(ValueError, match=r"substeps = 0 must be an integer in \[1, 1000\]"):
        vm.simulate(VEHICLE, SKYHOOK.suspension, BUMP, 8.0, control=vm.SemiActive(), substeps=0)
