"""Exact reduction of a symmetric car with diagonal modal matrices into independent quarter cars.

With a = b, tf = tr = t and four equal corners, TF J = [I3; 0] (the body cannot warp) and the
columns of inv(TF) are orthogonal, (1,1,1,1), (-a,-a,a,a), (-t,t,t,-t), (-t,t,-t,t), with
squared lengths 4, 4 a^2, 4 t^2, 4 t^2. In the wheel modes QU = TF zu the energies are

    kinetic    ms H'^2 + Iyy P'^2 + Ixx R'^2 + mu (4 HU'^2 + 4 a^2 PU'^2 + 4 t^2 (RU'^2 + WU'^2))
    suspension KH (H - HU)^2 + KP (P - PU)^2 + KR (R - RU)^2 + KW WU^2     (QS = (H,P,R,0) - QU)
    tire       kt (4 (HU - HR)^2 + 4 a^2 (PU - PR)^2 + 4 t^2 ((RU - RR)^2 + (WU - WR)^2))

(halves omitted), and the absolute damper does work B (H', P', R', 0) . d(QS). So heave is
the quarter car (ms, 4 mu; KH, CH, BH; 4 kt), pitch (Iyy, 4 mu a^2; KP, CP, BP; 4 kt a^2),
roll (Ixx, 4 mu t^2; KR, CR, BR; 4 kt t^2), and warp one wheel DOF 4 mu t^2 on KW and CW
(the warp absolute damping has nothing to act on) and a tire 4 kt t^2.
"""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference import SYMMETRIC_B, SYMMETRIC_C, SYMMETRIC_K, quarter_car_by_hand

import vehicle_model as vm

FREQ = np.logspace(-1, 2, 121)
BODY = {"heave": "body_heave", "pitch": "body_pitch", "roll": "body_roll"}
MODES = ("heave", "pitch", "roll", "warp")


def suspension(b_warp: float = 0.0) -> vm.Suspension:
    return vm.Suspension.from_modal(np.diag(SYMMETRIC_K), np.diag(SYMMETRIC_C), np.diag([*SYMMETRIC_B[:3], b_warp]))


def quarter_car_of(car: vm.Vehicle, mode: str) -> tuple[float, ...]:
    """(M, m, k, c, b, kT) of the quarter car that mode reduces to."""
    mu, kt, a, t = car.unsprung_mass_front, car.tire_rate_front, car.cg_to_front, car.half_track_front
    index = MODES.index(mode)
    arm2 = {"heave": 1.0, "pitch": a**2, "roll": t**2}[mode]
    body = {"heave": car.sprung_mass, "pitch": car.pitch_inertia, "roll": car.roll_inertia}[mode]
    return body, 4 * mu * arm2, SYMMETRIC_K[index], SYMMETRIC_C[index], SYMMETRIC_B[index], 4 * kt * arm2


def corner_pattern(car: vm.Vehicle, mode: str) -> np.ndarray:
    a, t = car.cg_to_front, car.half_track_front
    return {
        "heave": np.array([1.0, 1, 1, 1]),
        "pitch": np.array([-a, -a, a, a]),
        "roll": np.array([-t, t, t, -t]),
        "warp": np.array([-t, t, -t, t]),
    }[mode]


def expected_channels(car: vm.Vehicle, mode: str) -> dict[str, np.ndarray]:
    """Every output channel for a unit road input in `mode`, from the reduced system."""
    kt = car.tire_rate_front
    zero = np.zeros(FREQ.size, dtype=complex)
    out = {name: zero for name in vm.OUTPUT_NAMES}
    s = 2j * np.pi * FREQ
    if mode == "warp":
        mu, t = car.unsprung_mass_front, car.half_track_front
        m, tire = 4 * mu * t**2, 4 * kt * t**2
        wheel = tire / (m * s**2 + SYMMETRIC_C[3] * s + SYMMETRIC_K[3] + tire)
        body = zero
        travel = -wheel  # QS = (H, P, R, 0) - QU
    else:
        qc = quarter_car_by_hand(*quarter_car_of(car, mode), FREQ)
        wheel, body, travel = qc["wheel"], qc["body"], qc["travel"]
        out = {**out, BODY[mode]: body}
    out = {**out, f"susp_{mode}": travel, f"tire_{mode}": wheel - 1}
    loads = kt * np.outer(wheel - 1, corner_pattern(car, mode))  # F = kt inv(TF) (QU - QR)
    for i in range(4):
        out[f"tire_load_{i + 1}"] = loads[:, i]
    out["fore_aft_transfer"] = ((loads[:, 2] + loads[:, 3]) - (loads[:, 0] + loads[:, 1])) / 2
    out["lltd"] = (loads[:, 1] - loads[:, 0]) / 2 - (loads[:, 2] - loads[:, 3]) / 2
    driver_lever = {"heave": 1.0, "pitch": -car.driver_x, "roll": car.driver_y, "warp": 0.0}[mode]
    out["driver_accel"] = s**2 * driver_lever * body
    if mode != "warp":  # fa = TF^T B (H', P', R', 0); row `mode` of TF is its pattern over its squared length
        pattern = corner_pattern(car, mode)
        absolute = quarter_car_of(car, mode)[4]
        forces = np.outer(absolute * s * body, pattern / (pattern @ pattern))
        for i in range(4):
            out[f"actuator_force_{i + 1}"] = forces[:, i]
    return out


@pytest.mark.parametrize("mode", MODES)
def test_every_channel_equals_the_reduced_quarter_car(symmetric_car, mode):
    fr = vm.frequency_response(symmetric_car, suspension(), FREQ)
    expected = expected_channels(symmetric_car, mode)
    # zero channels are compared against a scale of their unit per unit input
    scale = {"m": 1.0, "rad": 1.0, "m/s^2": (2 * np.pi * FREQ[-1]) ** 2, "N": symmetric_car.tire_rate_front}
    for name in vm.OUTPUT_NAMES:
        atol = 1e-10 * scale[vm.OUTPUT_UNITS[name]]
        assert_allclose(fr[name, mode], expected[name], rtol=1e-8, atol=atol, err_msg=f"{name}/{mode}")


def test_reduced_channels_in_numbers(symmetric_car):
    """Spot values: the heave and roll/warp identities of the reduction, not just the shape."""
    fr = vm.frequency_response(symmetric_car, suspension(), [0.5])
    M, m, _, _, _, kT = quarter_car_of(symmetric_car, "heave")
    assert (M, m, kT) == (1500.0, 168.0, 840e3)
    # the LLTD under a road roll vanishes for this car: the front and rear loads transfer alike
    assert abs(fr["lltd", "roll"][0]) < 1e-9 * abs(fr["tire_load_1", "roll"][0])
    # and under warp it is twice t kt times the tire warp compression
    t, kt = symmetric_car.half_track_front, symmetric_car.tire_rate_front
    assert_allclose(fr["lltd", "warp"], 2 * t * kt * fr["tire_warp", "warp"], rtol=1e-10)


def test_absolute_warp_damping_has_nothing_to_act_on(symmetric_car):
    plain = vm.frequency_response(symmetric_car, suspension(0.0), FREQ)
    with_warp = vm.frequency_response(symmetric_car, suspension(8000.0), FREQ)
    assert_allclose(with_warp.values, plain.values, rtol=1e-9, atol=1e-9)


def test_reduction_needs_the_symmetry(symmetric_car):
    """Break a = b and the heave input excites pitch: the reduction is not a tautology."""
    numbers = {f.name: getattr(symmetric_car, f.name) for f in vm.parameter_specs(vm.Vehicle)}
    lopsided = vm.Vehicle(**{**numbers, "cg_to_front": 1.1, "cg_to_rear": 1.5})
    fr = vm.frequency_response(lopsided, suspension(), [1.0])
    assert abs(fr["body_pitch", "heave"][0]) > 1e-3
