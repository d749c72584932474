"""Independent physics: static equilibrium, Newton's law on the whole car, and the energy
balance of a passive design, all from the output channels alone.

Dynamic balance. The suspension forces f_i are internal: the body gets -f_i (up), wheel i
gets +f_i, and the tire pushes wheel i up with F_i. So ms H'' = -sum f_i and
mu_i zu_i'' = f_i - F_i; adding, and taking moments about the CG with corner positions x_i
forward and y_i right (pitch moment of a downward force at x_i is -x_i, roll moment +y_i):

    sum F_i     = -(ms H'' + sum mu_i zu_i'')
    sum x_i F_i = Iyy P'' - sum x_i mu_i zu_i''
    sum y_i F_i = -(Ixx R'' + sum y_i mu_i zu_i'')

With '' = -w^2 at frequency w, and zu = inv(TF) (QT + QR) from the tire channels.

Energy. The road moves the tire's foot at zr' against the tire load F (pushing down on the
road), so it puts in -F zr'; over a cycle, P_in = -(w/2) Im(sum F_i zr_i) for real zr. A passive
design dissipates it all in the dampers: (w^2/2) QS^H Cm QS, with QS the suspension channels.
"""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference import ODD_CAR, corner_x, corner_y, tf_inverse_by_hand, unsprung

import vehicle_model as vm

FREQ = np.logspace(-1, 2, 90)
G = 9.80665


def designs(sedan, sedan_passive, coupled_suspension):
    skyhook = vm.Suspension.from_modal(sedan_passive.stiffness, sedan_passive.damping, np.diag([9e3, 16e3, 6e3, 0]))
    return {"passive": sedan_passive, "skyhook": skyhook, "coupled": coupled_suspension}


def test_static_tire_loads_carry_the_weight(sedan):
    loads = np.array(vm.static_tire_loads(sedan))
    total = (1400.0 + 2 * 40.0 + 2 * 45.0) * G
    assert loads.sum() == pytest.approx(total, rel=1e-12)
    assert loads[0] == pytest.approx(loads[1]) and loads[2] == pytest.approx(loads[3])
    # moments about the CG: the sprung weight balances, the wheels sit on their axles
    a, b = 1.15, 1.45
    moment = a * (loads[0] + loads[1]) - b * (loads[2] + loads[3])
    assert moment == pytest.approx((2 * 40.0 * a - 2 * 45.0 * b) * G, rel=1e-10)
    # front per tire: ms g b / (2 w) + mu_f g
    assert loads[0] == pytest.approx(1400 * G * 1.45 / 5.2 + 40 * G, rel=1e-12)


def wheel_displacements(vehicle, fr, road):
    """zu, shape (n_freq, 4), for a unit road input in mode `road`."""
    inverse = tf_inverse_by_hand(
        vehicle.cg_to_front, vehicle.cg_to_rear, vehicle.half_track_front, vehicle.half_track_rear
    )
    qt = np.column_stack([fr[f"tire_{mode}", road] for mode in vm.MODAL_NAMES])
    qr = np.zeros(4)
    qr[vm.MODAL_NAMES.index(road)] = 1.0
    return (qt + qr) @ inverse.T


@pytest.mark.parametrize("design", ["passive", "skyhook", "coupled", "coupled on the odd car"])
@pytest.mark.parametrize("road", vm.INPUT_NAMES)
def test_newton_total_tire_force_is_the_inertia_force(sedan, sedan_passive, coupled_suspension, design, road):
    if design == "coupled on the odd car":
        sedan, design = vm.Vehicle(**ODD_CAR), "coupled"
    fr = vm.frequency_response(sedan, designs(sedan, sedan_passive, coupled_suspension)[design], FREQ)
    w2 = (2 * np.pi * FREQ) ** 2
    loads = np.column_stack([fr[f"tire_load_{i}", road] for i in range(1, 5)])
    zu = wheel_displacements(sedan, fr, road)
    mu, x, y = unsprung(sedan), corner_x(sedan), corner_y(sedan)
    scale = np.max(np.abs(loads)) + 1.0
    heave = w2 * (sedan.sprung_mass * fr["body_heave", road] + zu @ mu)
    assert_allclose(loads.sum(axis=1), heave, rtol=1e-7, atol=1e-8 * scale)
    pitch = -w2 * (sedan.pitch_inertia * fr["body_pitch", road] - zu @ (x * mu))
    assert_allclose(loads @ x, pitch, rtol=1e-7, atol=1e-8 * scale)
    roll = w2 * (sedan.roll_inertia * fr["body_roll", road] + zu @ (y * mu))
    assert_allclose(loads @ y, roll, rtol=1e-7, atol=1e-8 * scale)


@pytest.mark.parametrize("road", vm.INPUT_NAMES)
def test_tire_loads_are_kt_times_the_tire_compression(sedan, sedan_passive, road):
    fr = vm.frequency_response(sedan, sedan_passive, FREQ)
    inverse = tf_inverse_by_hand(1.15, 1.45, 0.74, 0.72)
    qt = np.column_stack([fr[f"tire_{mode}", road] for mode in vm.MODAL_NAMES])
    zt = qt @ inverse.T
    for i in range(4):
        assert_allclose(fr[f"tire_load_{i + 1}", road], 200e3 * zt[:, i], rtol=1e-9, atol=1e-6)


@pytest.mark.parametrize("road", vm.INPUT_NAMES)
def test_load_transfer_channels_follow_their_definitions(sedan, coupled_suspension, road):
    fr = vm.frequency_response(sedan, coupled_suspension, FREQ)
    f1, f2, f3, f4 = (fr[f"tire_load_{i}", road] for i in range(1, 5))
    assert_allclose(fr["fore_aft_transfer", road], ((f3 + f4) - (f1 + f2)) / 2, rtol=1e-10, atol=1e-6)
    assert_allclose(fr["lltd", road], (f2 - f1) / 2 - (f3 - f4) / 2, rtol=1e-10, atol=1e-6)


def test_a_raised_front_road_loads_the_front(sedan, sedan_passive):
    """Sign check: above the body resonance the body stays nearly still while the wheels
    follow the road, so a road pitch (front road up, zr front = -a < 0) compresses the front
    springs, which push the front tires down: the load transfer is to the front (negative)."""
    fr = vm.frequency_response(sedan, sedan_passive, [3.0])
    assert fr["fore_aft_transfer", "pitch"][0].real < 0


@pytest.mark.parametrize("design", ["sedan", "sedan_warp_damped", "coupled"])
@pytest.mark.parametrize("road", vm.INPUT_NAMES)
def test_passive_energy_balance(sedan, coupled_suspension, design, road):
    if design == "coupled":
        susp = vm.Suspension.from_modal(coupled_suspension.stiffness, coupled_suspension.damping)
        vehicle = sedan
    else:
        vehicle, susp = vm.presets[design].vehicle, vm.presets[design].suspension
    fr = vm.frequency_response(vehicle, susp, FREQ)
    w = 2 * np.pi * FREQ
    zr = vm.unit_road_inputs(vehicle)[road]
    loads = np.column_stack([fr[f"tire_load_{i}", road] for i in range(1, 5)])
    power_in = -0.5 * w * np.imag(loads @ zr)
    qs = np.column_stack([fr[f"susp_{mode}", road] for mode in vm.MODAL_NAMES])
    dissipated = 0.5 * w**2 * np.einsum("fi,ij,fj->f", qs.conj(), susp.damping, qs).real
    assert np.all(power_in >= -1e-9 * np.max(np.abs(power_in)))
    assert_allclose(power_in, dissipated, rtol=1e-6, atol=1e-9 * np.max(dissipated))
