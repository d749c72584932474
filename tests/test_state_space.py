"""The exported state space: the API's response equals C (sI - A)^-1 B + D solved here, and
scipy.signal on a single channel; the state space itself is x = (q, q') of the hand assembly."""

import numpy as np
import pytest
import scipy.signal
from numpy.testing import assert_allclose
from reference import assemble

import vehicle_model as vm

FREQ = np.logspace(-1, 2, 80)


@pytest.fixture(params=["sedan", "sedan_skyhook", "coupled"])
def design(request, sedan, sedan_passive, coupled_suspension):
    if request.param == "coupled":
        return sedan, coupled_suspension
    if request.param == "sedan_skyhook":
        b = np.diag([9e3, 16e3, 6e3, 0.0])
        return sedan, vm.Suspension.from_modal(sedan_passive.stiffness, sedan_passive.damping, b)
    return sedan, sedan_passive


def test_names_and_shapes(design):
    ss = vm.state_space(*design)
    assert ss.A.shape == (14, 14) and ss.B.shape == (14, 4)
    assert ss.C.shape == (len(vm.OUTPUT_NAMES), 14) and ss.D.shape == (len(vm.OUTPUT_NAMES), 4)
    assert ss.input_names == ("heave", "pitch", "roll", "warp")
    assert ss.output_names == vm.OUTPUT_NAMES
    assert len(ss.state_names) == 14


def test_response_equals_the_transfer_matrix_of_the_state_space(design):
    ss = vm.state_space(*design)
    s = 2j * np.pi * FREQ
    resolvent_b = np.linalg.solve(s[:, None, None] * np.eye(14) - ss.A, np.broadcast_to(ss.B, (s.size, 14, 4)))
    expected = ss.C @ resolvent_b + ss.D
    fr = vm.frequency_response(*design, FREQ)
    assert fr.values.shape == (FREQ.size, len(vm.OUTPUT_NAMES), 4)
    for i, out in enumerate(vm.OUTPUT_NAMES):
        for j, road in enumerate(vm.INPUT_NAMES):
            scale = np.max(np.abs(expected[:, i, :]))
            assert_allclose(fr[out, road], expected[:, i, j], rtol=1e-8, atol=1e-10 * scale, err_msg=f"{out}/{road}")


# scipy goes through zeros, poles and gain; it warns when it trims numerator coefficients
# that are zero to rounding (body_pitch/heave has fewer zeros than the state count allows).
@pytest.mark.filterwarnings("ignore::scipy.signal.BadCoefficients")
@pytest.mark.parametrize(("out", "road"), [("body_pitch", "heave"), ("tire_load_3", "pitch"), ("lltd", "warp")])
def test_single_channel_equals_scipy_signal(design, out, road):
    ss = vm.state_space(*design)
    i, j = ss.output_names.index(out), ss.input_names.index(road)
    channel = scipy.signal.StateSpace(ss.A, ss.B[:, [j]], ss.C[[i]], ss.D[[i]][:, [j]])
    _, h = scipy.signal.freqresp(channel, w=2 * np.pi * FREQ)
    assert_allclose(vm.frequency_response(*design, FREQ)[out, road], h, rtol=1e-6)


def test_to_scipy_is_the_same_system(design):
    ss = vm.state_space(*design)
    sys = ss.to_scipy()
    for name in ("A", "B", "C", "D"):
        assert_allclose(getattr(sys, name), getattr(ss, name))


def test_state_matrix_is_the_first_order_form_of_the_hand_assembly(design):
    vehicle, susp = design
    mass, damping, stiffness, forcing = assemble(vehicle, susp.stiffness, susp.damping, susp.absolute_damping)
    ss = vm.state_space(vehicle, susp)
    inv_m = np.linalg.inv(mass)
    a = np.block([[np.zeros((7, 7)), np.eye(7)], [-inv_m @ stiffness, -inv_m @ damping]])
    assert_allclose(ss.A, a, rtol=1e-9, atol=1e-6)
    assert_allclose(ss.B, np.vstack([np.zeros((7, 4)), inv_m @ forcing]), rtol=1e-9, atol=1e-6)
    # the body heave output reads the first state, and the driver acceleration reads q''
    row = ss.output_names.index("body_heave")
    assert_allclose(ss.C[row], np.eye(14)[0], atol=1e-12)
    driver = ss.output_names.index("driver_accel")
    lever = np.array([1.0, -vehicle.driver_x, vehicle.driver_y, 0, 0, 0, 0])
    assert_allclose(ss.C[driver], lever @ a[7:], rtol=1e-9, atol=1e-6)
    assert_allclose(ss.D[driver], lever @ (inv_m @ forcing), rtol=1e-9, atol=1e-6)
