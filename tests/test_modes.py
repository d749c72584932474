"""Natural modes: names, frequencies, damping ratios, shapes, overdamped modes, and Olley's
pitch and bounce centres, against closed forms."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference import (
    SYMMETRIC_B,
    SYMMETRIC_C,
    SYMMETRIC_K,
    SYMMETRIC_NUMBERS,
    assemble,
    natural_and_ratio,
    quarter_car_roots,
)

import vehicle_model as vm

MODE_NAMES = {
    "body heave",
    "body pitch",
    "body roll",
    "wheel hop heave",
    "wheel hop pitch",
    "wheel hop roll",
    "wheel hop warp",
}
SHAPE_COLUMNS = ("body_heave", "body_pitch", "body_roll", "wheel_heave", "wheel_pitch", "wheel_roll", "wheel_warp")


def test_seven_named_modes_sorted_by_frequency(sedan, sedan_passive):
    frame = vm.modes(sedan, sedan_passive)
    assert len(frame) == 7
    assert set(frame["name"]) == MODE_NAMES
    assert np.all(np.diff(frame["natural_freq_hz"]) >= 0)
    for column in ("natural_freq_hz", "damped_freq_hz", "damping_ratio", *SHAPE_COLUMNS):
        assert column in frame.columns
    assert frame.attrs["stability"].stable


def test_modes_are_the_eigenvalues_of_the_hand_assembly(sedan, coupled_suspension):
    """Every one of the 14 eigenvalues of the hand-assembled A appears once in the table."""
    susp = coupled_suspension
    mass, damping, stiffness, _ = assemble(sedan, susp.stiffness, susp.damping, susp.absolute_damping)
    inv_m = np.linalg.inv(mass)
    a = np.block([[np.zeros((7, 7)), np.eye(7)], [-inv_m @ stiffness, -inv_m @ damping]])
    eigenvalues = np.linalg.eigvals(a)
    upper = eigenvalues[eigenvalues.imag > 0]
    assert upper.size == 7  # the design is underdamped in every mode
    frame = vm.modes(sedan, susp)
    natural = np.sort(np.abs(upper)) / (2 * np.pi)
    assert_allclose(np.sort(frame["natural_freq_hz"]), natural, rtol=1e-8)
    ratio = -upper.real / np.abs(upper)
    order = np.argsort(np.abs(upper))
    assert_allclose(frame.sort_values("natural_freq_hz")["damping_ratio"], ratio[order], rtol=1e-7)
    assert_allclose(np.sort(frame["damped_freq_hz"]), np.sort(upper.imag) / (2 * np.pi), rtol=1e-8)


def reduced_quarter_cars(car: vm.Vehicle, b=SYMMETRIC_B, c=SYMMETRIC_C) -> dict[str, tuple[float, ...]]:
    """(M, m, k, c, b, kT) of the heave, pitch and roll quarter cars (see test_reduction.py)."""
    mu, kt, a, t = car.unsprung_mass_front, car.tire_rate_front, car.cg_to_front, car.half_track_front
    return {
        "heave": (car.sprung_mass, 4 * mu, SYMMETRIC_K[0], c[0], b[0], 4 * kt),
        "pitch": (car.pitch_inertia, 4 * mu * a**2, SYMMETRIC_K[1], c[1], b[1], 4 * kt * a**2),
        "roll": (car.roll_inertia, 4 * mu * t**2, SYMMETRIC_K[2], c[2], b[2], 4 * kt * t**2),
    }


def test_symmetric_car_modes_are_the_quarter_car_modes(symmetric_car):
    susp = vm.Suspension.from_modal(np.diag(SYMMETRIC_K), np.diag(SYMMETRIC_C), np.diag(SYMMETRIC_B))
    frame = vm.modes(symmetric_car, susp).set_index("name")
    for mode, qc in reduced_quarter_cars(symmetric_car).items():
        roots = quarter_car_roots(*qc)
        for name, pair in ((f"body {mode}", roots[:2]), (f"wheel hop {mode}", roots[2:])):
            hz, ratio = natural_and_ratio(*pair)
            assert_allclose(frame.at[name, "natural_freq_hz"], hz, rtol=1e-8, err_msg=name)
            assert_allclose(frame.at[name, "damping_ratio"], ratio, rtol=1e-7, err_msg=name)
    # warp: one wheel DOF, 4 mu t^2 WU'' + CW WU' + (KW + 4 kt t^2) WU = 0
    mu, kt, t = symmetric_car.unsprung_mass_front, symmetric_car.tire_rate_front, symmetric_car.half_track_front
    m, k = 4 * mu * t**2, SYMMETRIC_K[3] + 4 * kt * t**2
    assert_allclose(frame.at["wheel hop warp", "natural_freq_hz"], math.sqrt(k / m) / (2 * math.pi), rtol=1e-9)
    assert_allclose(frame.at["wheel hop warp", "damping_ratio"], SYMMETRIC_C[3] / (2 * math.sqrt(k * m)), rtol=1e-8)


def test_symmetric_car_mode_shapes(symmetric_car):
    susp = vm.Suspension.from_modal(np.diag(SYMMETRIC_K), np.diag(SYMMETRIC_C), np.diag(SYMMETRIC_B))
    frame = vm.modes(symmetric_car, susp).set_index("name")
    qcs = reduced_quarter_cars(symmetric_car)
    for mode in ("heave", "pitch", "roll"):
        M, _, k, c, b, _ = qcs[mode]
        s = quarter_car_roots(*qcs[mode])[:2]
        s = s[np.argmax(s.imag)]
        wheel_over_body = (M * s**2 + (c + b) * s + k) / (c * s + k)
        row = frame.loc[f"body {mode}"]
        ratio = row[f"wheel_{mode}"] / row[f"body_{mode}"]
        assert np.isclose(ratio, wheel_over_body, rtol=1e-6) or np.isclose(ratio, np.conj(wheel_over_body), rtol=1e-6)
        others = [col for col in SHAPE_COLUMNS if col not in (f"body_{mode}", f"wheel_{mode}")]
        assert_allclose([abs(row[col]) for col in others], 0.0, atol=1e-9, err_msg=mode)
    warp = frame.loc["wheel hop warp"]
    assert abs(warp["wheel_warp"]) == pytest.approx(1.0)
    assert_allclose([abs(warp[col]) for col in SHAPE_COLUMNS[:-1]], 0.0, atol=1e-9)


def test_heavy_absolute_heave_damping_gives_an_overdamped_body_heave(symmetric_car):
    b = (60e3, SYMMETRIC_B[1], SYMMETRIC_B[2], 0.0)  # 60 kN s/m in heave
    susp = vm.Suspension.from_modal(np.diag(SYMMETRIC_K), np.diag(SYMMETRIC_C), np.diag(b))
    frame = vm.modes(symmetric_car, susp).set_index("name")
    roots = quarter_car_roots(*reduced_quarter_cars(symmetric_car, b=b)["heave"])
    real = roots[np.abs(roots.imag) < 1e-9].real
    assert real.size == 2
    s1, s2 = real
    heave = frame.loc["body heave"]
    assert bool(heave["overdamped"])
    assert heave["damping_ratio"] > 1
    assert heave["damped_freq_hz"] == 0
    assert_allclose(heave["natural_freq_hz"], math.sqrt(s1 * s2) / (2 * math.pi), rtol=1e-8)
    assert_allclose(heave["damping_ratio"], -(s1 + s2) / (2 * math.sqrt(s1 * s2)), rtol=1e-8)
    assert_allclose(sorted(np.real(heave["eigenvalues"])), sorted(real), rtol=1e-8)
    assert frame["overdamped"].sum() == 1
    assert set(frame.index) == MODE_NAMES


def test_overdamped_warp_is_the_single_dof_closed_form(symmetric_car):
    """Warp is one DOF: m s^2 + c s + k with m = 4 mu t^2, k = KW + 4 kt t^2; with c far above
    2 sqrt(k m) its roots are real, wn = sqrt(k / m) and zeta = c / (2 sqrt(k m))."""
    cw = 40e3
    c = (*SYMMETRIC_C[:3], cw)
    susp = vm.Suspension.from_modal(np.diag(SYMMETRIC_K), np.diag(c), np.diag(SYMMETRIC_B))
    frame = vm.modes(symmetric_car, susp).set_index("name")
    mu, kt, t = symmetric_car.unsprung_mass_front, symmetric_car.tire_rate_front, symmetric_car.half_track_front
    m, k = 4 * mu * t**2, SYMMETRIC_K[3] + 4 * kt * t**2
    zeta = cw / (2 * math.sqrt(k * m))
    assert zeta > 1
    warp = frame.loc["wheel hop warp"]
    assert bool(warp["overdamped"])
    assert_allclose(warp["natural_freq_hz"], math.sqrt(k / m) / (2 * math.pi), rtol=1e-9)
    assert_allclose(warp["damping_ratio"], zeta, rtol=1e-9)
    roots = np.roots([m, cw, k])
    assert_allclose(sorted(np.real(warp["eigenvalues"])), sorted(roots.real), rtol=1e-9)


def test_overdamped_heave_on_the_coupled_sedan(sedan, sedan_passive):
    b = np.diag([60e3, 0.0, 0.0, 0.0])
    susp = vm.Suspension.from_modal(sedan_passive.stiffness, sedan_passive.damping, b)
    mass, damping, stiffness, _ = assemble(sedan, susp.stiffness, susp.damping, b)
    inv_m = np.linalg.inv(mass)
    eigenvalues = np.linalg.eigvals(np.block([[np.zeros((7, 7)), np.eye(7)], [-inv_m @ stiffness, -inv_m @ damping]]))
    real = eigenvalues[np.abs(eigenvalues.imag) < 1e-9].real
    assert real.size == 2
    frame = vm.modes(sedan, susp).set_index("name")
    heave = frame.loc["body heave"]
    assert bool(heave["overdamped"]) and heave["damping_ratio"] > 1
    assert_allclose(heave["natural_freq_hz"], math.sqrt(real[0] * real[1]) / (2 * math.pi), rtol=1e-8)
    assert not frame.drop("body heave")["overdamped"].any()


def stiff_tire_car(tire_rate: float) -> vm.Vehicle:
    return vm.Vehicle(
        **{
            **SYMMETRIC_NUMBERS,
            "cg_to_front": 1.1,
            "cg_to_rear": 1.5,
            "pitch_inertia": 2200.0,
            "tire_rate_front": tire_rate,
            "tire_rate_rear": tire_rate,
        }
    )


def olley_two_spring_beam(m, inertia, kf, kr, a, b):
    """Body on a front spring kf at a and a rear spring kr at b (axle rates), wheels held.

    m H'' + (kf + kr) H + (kr b - kf a) P = 0 and inertia P'' + (kr b - kf a) H + (kf a^2 + kr b^2) P = 0.
    With alpha = (kf + kr)/m, beta = (kr b - kf a)/m, gamma = (kf a^2 + kr b^2)/inertia:
    w^2 = (alpha + gamma)/2 -/+ sqrt(((alpha - gamma)/2)^2 + beta^2 m / inertia), and the first
    equation gives H/P = beta / (w^2 - alpha): the node (H - x P = 0) at x = beta / (w^2 - alpha)
    forward of the CG. Returns [(f_hz, node_x)] for the two modes.
    """
    alpha, beta, gamma = (kf + kr) / m, (kr * b - kf * a) / m, (kf * a**2 + kr * b**2) / inertia
    root = math.sqrt(((alpha - gamma) / 2) ** 2 + beta**2 * m / inertia)
    out = []
    for w2 in ((alpha + gamma) / 2 - root, (alpha + gamma) / 2 + root):
        out.append((math.sqrt(w2) / (2 * math.pi), beta / (w2 - alpha)))
    return out


def test_pitch_and_bounce_centres_are_olleys(sedan):
    with pytest.warns(vm.UnitSlipWarning, match="tire_rate"):  # no real tire is this stiff: the limit
        car = stiff_tire_car(1e10)  # the tires hardly move: the wheels stay on the road
    kf, kr = 2 * 26e3, 2 * 24e3  # axle rates; kr b - kf a = 14.8 kN: mildly coupled
    susp = vm.Suspension.from_corners(car, wheel_rate_front=26e3, wheel_rate_rear=24e3, damping_front=0, damping_rear=0)
    centres = vm.pitch_and_bounce_centres(car, susp)
    modes = olley_two_spring_beam(car.sprung_mass, car.pitch_inertia, kf, kr, 1.1, 1.5)
    nodes = sorted((node for _, node in modes), key=abs)
    pitch_node, bounce_node = nodes  # the pitch centre is the one near the CG
    assert abs(pitch_node) < 1.1 < abs(bounce_node)
    assert_allclose(centres.pitch_centre_x, pitch_node, rtol=1e-3)
    assert_allclose(centres.bounce_centre_x, bounce_node, rtol=1e-3)
    frame = vm.modes(car, susp).set_index("name")
    by_node = {node: hz for hz, node in modes}
    assert_allclose(frame.at["body pitch", "natural_freq_hz"], by_node[pitch_node], rtol=1e-4)
    assert_allclose(frame.at["body heave", "natural_freq_hz"], by_node[bounce_node], rtol=1e-4)


def test_decoupled_body_has_a_bounce_centre_at_infinity(symmetric_car):
    """Zero heave-pitch coupling: pure heave has no node, pure pitch has it at the CG."""
    susp = vm.Suspension.from_modal(np.diag(SYMMETRIC_K), np.diag(SYMMETRIC_C))
    centres = vm.pitch_and_bounce_centres(symmetric_car, susp)
    assert abs(centres.bounce_centre_x) > 1e6
    assert abs(centres.pitch_centre_x) < 1e-6


def test_passive_modes_are_all_damped(sedan, sedan_passive, coupled_suspension):
    passive_coupled = vm.Suspension.from_modal(coupled_suspension.stiffness, coupled_suspension.damping)
    for susp in (sedan_passive, passive_coupled):
        frame = vm.modes(sedan, susp)
        assert np.all(frame["damping_ratio"] > 0)
        assert vm.stability(sedan, susp).stable


def test_several_overdamped_body_modes_pair_their_own_roots(symmetric_car):
    """Heavy skyhook in heave, pitch and roll: three real pairs, each the quarter car's own."""
    b = (60e3, 120e3, 40e3, 0.0)
    susp = vm.Suspension.from_modal(np.diag(SYMMETRIC_K), np.diag(SYMMETRIC_C), np.diag(b))
    frame = vm.modes(symmetric_car, susp).set_index("name")
    for mode, qc in reduced_quarter_cars(symmetric_car, b=b).items():
        roots = quarter_car_roots(*qc)
        real = np.sort(roots[np.abs(roots.imag) < 1e-9].real)
        assert real.size == 2, mode
        row = frame.loc[f"body {mode}"]
        assert bool(row["overdamped"]), mode
        assert_allclose(sorted(np.real(row["eigenvalues"])), real, rtol=1e-8, err_msg=mode)
        assert_allclose(row["natural_freq_hz"], math.sqrt(real[0] * real[1]) / (2 * math.pi), rtol=1e-8)
        wheel = frame.loc[f"wheel hop {mode}"]
        hz, ratio = natural_and_ratio(*roots[np.abs(roots.imag) > 1e-9])
        assert_allclose(wheel["natural_freq_hz"], hz, rtol=1e-8, err_msg=mode)
        assert_allclose(wheel["damping_ratio"], ratio, rtol=1e-7, err_msg=mode)


def _quarter_car(damping_ratio: float) -> vm.QuarterCar:
    return vm.QuarterCar.with_damping_ratios(
        sprung_mass=1400.0, unsprung_mass=140.0, spring_rate=80e3, tire_rate=3200e3, damping_ratio=damping_ratio
    )


def test_an_undamped_mode_has_a_damping_ratio_of_exactly_zero_and_prints_so():
    table = vm.quarter_car_modes(_quarter_car(0.0))
    assert table["damping_ratio"].tolist() == [0.0, 0.0]
    assert "e-1" not in repr(table)  # not -9.1e-16
    sedan = vm.presets["sedan"]
    undamped = vm.Suspension.from_modal(sedan.suspension.stiffness, np.zeros((4, 4)))
    assert vm.modes(sedan.vehicle, undamped)["damping_ratio"].tolist() == [0.0] * 7


def test_the_undamped_frequencies_are_those_of_the_two_mass_closed_form():
    # w^4 - w^2 (k/M + (k + kt)/m) + k kt / (M m) = 0, for M = 1400, m = 140, k = 80e3, kt = 3200e3
    big_m, small_m, k, kt = 1400.0, 140.0, 80e3, 3200e3
    half_sum = (k / big_m + (k + kt) / small_m) / 2
    root = np.sqrt(half_sum**2 - k * kt / (big_m * small_m))
    expected = np.sqrt([half_sum - root, half_sum + root]) / (2 * np.pi)
    table = vm.quarter_car_modes(_quarter_car(0.4))
    assert_allclose(table["undamped_freq_hz"], expected, rtol=1e-12)
    # damped, |lambda| / 2 pi is not the undamped frequency: the modes table says which is which
    assert abs(table.at[0, "natural_freq_hz"] / expected[0] - 1) > 1e-3


def test_the_full_cars_undamped_frequencies_are_the_natural_frequencies_of_the_car_without_dampers():
    sedan = vm.presets["sedan_skyhook"]
    undamped = vm.Suspension.from_modal(sedan.suspension.stiffness, np.zeros((4, 4)))
    without = vm.modes(sedan.vehicle, undamped).set_index("name")["natural_freq_hz"]
    table = vm.modes(sedan.vehicle, sedan.suspension).set_index("name")["undamped_freq_hz"]
    assert_allclose(table.sort_values().to_numpy(), without.sort_values().to_numpy(), rtol=1e-9)
    assert "undamped_freq_hz" in repr(vm.modes(sedan.vehicle, sedan.suspension))
