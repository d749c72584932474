"""The lesson verdicts against results derived independently: the quarter car's closed forms,
the rigid-tire limit of the heave-pitch modes, a hand-assembled car's frequency response, and
the time domain as a second route to the random-road r.m.s. values."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import reference
import scipy.integrate
import scipy.optimize

import vehicle_model as vm
from vehicle_model import verdicts
from vehicle_model.verdicts import Car

P = vm.presets
SEDAN = P["sedan"].vehicle
QC_SKYHOOK, QC_25, QC_50 = (P[n].quarter_car for n in ("quarter_car_skyhook", "quarter_car_25", "quarter_car_50"))


def _by_hand_magnitude(car: vm.QuarterCar, freq_hz) -> np.ndarray:
    fields = (car.sprung_mass, car.unsprung_mass, car.spring_rate, car.damping, car.absolute_damping, car.tire_rate)
    return np.abs(reference.quarter_car_by_hand(*fields, freq_hz)["body"])


# --- step 1: the quarter car ---------------------------------------------------------------------


@pytest.mark.parametrize("damping", [0.0, 800.0, 5000.0, 20000.0])
@pytest.mark.parametrize("absolute", [0.0, 4000.0, 15000.0])
def test_the_body_response_at_sqrt_kt_over_m_is_m_over_big_m_whatever_the_damping(damping, absolute):
    car = dataclasses.replace(QC_25, damping=damping, absolute_damping=absolute, spring_rate=60e3)
    hop_hz = math.sqrt(car.tire_rate / car.unsprung_mass) / (2 * math.pi)
    assert verdicts.wheel_hop_invariant_hz(car) == pytest.approx(hop_hz, rel=1e-12)
    verdict = verdicts.skyhook_verdict(car, QC_50)
    expected = car.unsprung_mass / car.sprung_mass  # kT / (M w^2) at w^2 = kT / m
    assert verdict["|zb/zr| at f_h, A"] == pytest.approx(expected, rel=1e-9)
    assert verdict["|zb/zr| at f_h, B"] == pytest.approx(expected, rel=1e-9)
    assert _by_hand_magnitude(car, [hop_hz])[0] == pytest.approx(expected, rel=1e-9)


def test_skyhook_verdict_numbers_match_the_closed_form_transmissibility():
    verdict = verdicts.skyhook_verdict(QC_SKYHOOK, QC_50)
    body_hz = reference.undamped_quarter_car_hz(
        QC_50.sprung_mass, QC_50.unsprung_mass, QC_50.spring_rate, QC_50.tire_rate
    )[0]
    hop_hz = math.sqrt(QC_SKYHOOK.tire_rate / QC_SKYHOOK.unsprung_mass) / (2 * math.pi)
    assert verdict["body frequency f_b, B"] == pytest.approx(body_hz, rel=1e-9)
    for name, car in (("A", QC_SKYHOOK), ("B", QC_50)):
        best = scipy.optimize.minimize_scalar(
            lambda f, car=car: -_by_hand_magnitude(car, [f])[0], bounds=(body_hz / 2, 2 * body_hz), method="bounded",
            options={"xatol": 1e-9},
        )  # fmt: skip
        assert verdict[f"body peak |zb/zr| near f_b, {name}"] == pytest.approx(-best.fun, rel=1e-4)
        low, high = 2 * body_hz, hop_hz / 2
        integral, _ = scipy.integrate.quad(
            lambda f, car=car: _by_hand_magnitude(car, [f])[0] ** 2, low, high, limit=200
        )
        expected = math.sqrt(integral / (high - low))
        assert verdict[f"r.m.s. |zb/zr| from 2 f_b to f_h/2, {name}"] == pytest.approx(expected, rel=1e-3)
    assert verdict.holds and verdict.wording == "holds for this car"


def test_skyhook_verdict_fails_for_two_equal_cars_and_for_a_car_with_another_tire():
    assert not verdicts.skyhook_verdict(QC_25, QC_25).holds  # no isolation gain: the rule is strict
    other_tire = dataclasses.replace(QC_50, tire_rate=2000e3)
    verdict = verdicts.skyhook_verdict(QC_SKYHOOK, other_tire)
    assert verdict["|zb/zr| at f_h, A"] != pytest.approx(verdict["|zb/zr| at f_h, B"], rel=1e-3)
    assert not verdict.holds


def test_relative_damping_alone_pays_above_the_resonance():
    # 50 % relative damping lowers the peak of 25 % but isolates worse above it: not "no penalty".
    verdict = verdicts.skyhook_verdict(QC_50, QC_25)
    assert verdict["body peak |zb/zr| near f_b, A"] < verdict["body peak |zb/zr| near f_b, B"]
    assert verdict["r.m.s. |zb/zr| from 2 f_b to f_h/2, A"] > verdict["r.m.s. |zb/zr| from 2 f_b to f_h/2, B"]
    assert not verdict.holds


# --- step 2: pitch and bounce centres -----------------------------------------------------------

STIFF_TIRES = dataclasses.replace(
    SEDAN, tire_rate_front=5e6, tire_rate_rear=5e6, unsprung_mass_front=3.0, unsprung_mass_rear=3.0
)


def _undamped(rates: vm.ModalRates) -> vm.Suspension:
    zero = {f.name: 0.0 for f in dataclasses.fields(rates) if "damping" in f.name}
    return dataclasses.replace(rates, **zero).to_suspension()


def _two_dof_nodes(vehicle: vm.Vehicle, kh: float, kp: float, khp: float) -> tuple[float, float]:
    """Nodes x = H / P of the body on its modal springs with the wheels held: from
    (kh - w^2 m) H + khp P = 0 with w^2 the roots of det(K - w^2 M) = 0."""
    m, i = vehicle.sprung_mass, vehicle.pitch_inertia
    # m i w^4 - (kh i + kp m) w^2 + kh kp - khp^2 = 0
    p, q = kh * i + kp * m, kh * kp - khp**2
    roots = sorted(
        ((p - math.sqrt(p * p - 4 * m * i * q)) / (2 * m * i), (p + math.sqrt(p * p - 4 * m * i * q)) / (2 * m * i))
    )
    nodes = [-khp / (kh - w2 * m) for w2 in roots]
    # The heave mode is the one whose node lies far from the CG.
    nodes.sort(key=abs)
    return nodes[1], nodes[0]


@pytest.mark.parametrize("coupling", [-30e3, 15e3, 40e3])
def test_pitch_and_bounce_centres_approach_the_rigid_tire_closed_form(coupling):
    rates = dataclasses.replace(P["sedan"].suspension.to_modal_rates(), heave_pitch_stiffness=coupling)
    decoupled = dataclasses.replace(rates, heave_pitch_stiffness=0.0)
    verdict = verdicts.coupling_verdict(Car(STIFF_TIRES, _undamped(rates)), Car(STIFF_TIRES, _undamped(decoupled)))
    bounce, pitch = _two_dof_nodes(STIFF_TIRES, rates.heave_stiffness, rates.pitch_stiffness, coupling)
    assert verdict["bounce centre, ahead of the CG, A"] == pytest.approx(bounce, rel=0.02)
    assert verdict["pitch centre, ahead of the CG, A"] == pytest.approx(pitch, rel=0.02)
    assert verdict.holds


def test_a_symmetric_decoupled_car_has_its_nodes_at_infinity_and_at_the_cg():
    car = vm.Vehicle(**reference.SYMMETRIC_NUMBERS)
    k, c = reference.SYMMETRIC_K, reference.SYMMETRIC_C
    decoupled = vm.Suspension.from_modal(np.diag(k), np.diag(c))
    coupled_k = np.diag(k)
    coupled_k[0, 1] = coupled_k[1, 0] = 20e3
    coupled = vm.Suspension.from_modal(coupled_k, np.diag(c))
    verdict = verdicts.coupling_verdict(Car(car, coupled), Car(car, decoupled))
    assert abs(verdict["bounce centre, ahead of the CG, B"]) > 1e9 * car.wheelbase  # infinite but for round-off
    assert verdict["pitch centre, ahead of the CG, B"] == pytest.approx(0.0, abs=1e-9)
    assert verdict.holds
    assert not verdicts.coupling_verdict(Car(car, decoupled), Car(car, coupled)).holds  # swapped, the claim is false


# --- steps 3, 4 and 6: random roads, second route in the time domain ------------------------------

ROAD = verdicts.VERDICT_ROAD


def _simulated_rms(suspension: vm.Suspension, channels: tuple[str, ...], *, record_s: float = 60.0) -> dict:
    length = math.ceil(ROAD.speed * (record_s + 5) + SEDAN.wheelbase + 1)
    realization = vm.RandomRoad(roughness=ROAD.roughness, length=length, seed=3, coherence=ROAD.coherence)
    run = vm.simulate(SEDAN, suspension, realization, ROAD.speed, duration_s=record_s + 5, sample_rate_hz=500.0)
    keep = run.time_s >= 5
    return {name: float(np.sqrt(np.mean(run[name][keep] ** 2))) for name in channels}


def test_decoupling_verdict_numbers_agree_with_a_simulated_drive():
    a, b = P["sedan_decoupled_skyhook"].suspension, P["sedan_skyhook"].suspension
    verdict = verdicts.decoupling_verdict(Car(SEDAN, a), Car(SEDAN, b))
    for name, suspension in (("A", a), ("B", b)):
        simulated = _simulated_rms(suspension, ("fore_aft_transfer", "driver_accel_weighted", "body_pitch"))
        assert verdict[f"fore/aft load transfer r.m.s., {name}"] == pytest.approx(
            simulated["fore_aft_transfer"], rel=0.08
        )
        assert verdict[f"driver a_w (W_k), {name}"] == pytest.approx(simulated["driver_accel_weighted"], rel=0.08)
    numbers = (verdict["driver a_w (W_k), A"], verdict["driver a_w (W_k), B"])
    assert verdict.holds == (numbers[0] < numbers[1] and verdict["fore/aft load transfer r.m.s., A"]
                             < verdict["fore/aft load transfer r.m.s., B"])  # fmt: skip


def test_roll_damping_verdict_numbers_agree_with_a_simulated_drive():
    a, b = P["sedan_skyhook"].suspension, P["sedan"].suspension
    verdict = verdicts.roll_damping_verdict(Car(SEDAN, a), Car(SEDAN, b))
    for name, suspension in (("A", a), ("B", b)):
        simulated = _simulated_rms(suspension, ("lltd", "body_roll"))
        assert verdict[f"LLTD r.m.s., {name}"] == pytest.approx(simulated["lltd"], rel=0.08)
        assert verdict[f"body roll r.m.s., {name}"] == pytest.approx(math.degrees(simulated["body_roll"]), rel=0.1)
    assert verdict["body roll r.m.s., A"] < verdict["body roll r.m.s., B"]  # the damping's gain is real


def test_random_road_verdicts_do_not_hold_between_a_design_and_itself():
    same = P["sedan_skyhook"]
    assert not verdicts.decoupling_verdict(same, same).holds
    assert not verdicts.roll_damping_verdict(same, same).holds


def test_a_semi_active_damper_that_can_give_no_force_keeps_none_of_the_gain():
    # With c_min = c_max = 0 the variable damper gives nothing: the semi-active car is the skyhook
    # design's passive part (its springs and relative dampers), and against that the share is 0.
    off = vm.SemiActive(min_damping_front=0.0, max_damping_front=0.0, min_damping_rear=0.0, max_damping_rear=0.0)
    skyhook = P["sedan_skyhook"].suspension
    passive_part = Car(SEDAN, vm.Suspension(skyhook.stiffness, skyhook.damping))
    verdict = verdicts.semi_active_verdict(P["sedan_skyhook"], passive_part, semi_active=off)
    assert verdict["driver a_w (W_k), A semi-active"] == pytest.approx(verdict["driver a_w (W_k), B passive"], rel=1e-3)
    assert verdict["share of the active gain kept"] == pytest.approx(0.0, abs=5e-3)
    assert not verdict.holds


def test_semi_active_verdict_linear_numbers_agree_with_the_spectral_route():
    active, passive = P["sedan_skyhook"].suspension, P["sedan"].suspension
    verdict = verdicts.semi_active_verdict(Car(SEDAN, active), Car(SEDAN, passive), record_s=60.0)
    run = vm.simulated_ride_metrics(SEDAN, active, ROAD, record_s=60.0)
    for label, suspension in (("A active", active), ("B passive", passive)):
        spectral = vm.ride_metrics(SEDAN, suspension, ROAD, band_hz=run.band_hz).weighted_accel_rms
        assert verdict[f"driver a_w (W_k), {label}"] == pytest.approx(spectral, rel=0.08)
    gain = verdict["driver a_w (W_k), B passive"] - verdict["driver a_w (W_k), A active"]
    kept = verdict["driver a_w (W_k), B passive"] - verdict["driver a_w (W_k), A semi-active"]
    assert verdict["share of the active gain kept"] == pytest.approx(kept / gain, rel=1e-12)


def test_no_active_gain_means_no_share():
    same = P["sedan"]
    verdict = verdicts.semi_active_verdict(same, same, record_s=5.0)
    assert math.isnan(verdict["share of the active gain kept"]) and not verdict.holds


# --- step 5: road warp, against a hand-assembled car ----------------------------------------------


def _by_hand_warp_peaks(suspension: vm.Suspension) -> dict[str, float]:
    mass, damp, stiff, forcing = reference.assemble(
        SEDAN, suspension.stiffness, suspension.damping, suspension.absolute_damping
    )
    freq = np.linspace(*verdicts.WARP_BAND_HZ, 30001)
    s = 2j * np.pi * freq
    q = np.linalg.solve(
        mass[None] * s[:, None, None] ** 2 + damp[None] * s[:, None, None] + stiff[None], forcing[None, :, 3:4]
    )[..., 0]  # unit road warp
    zr = reference.tf_inverse_by_hand(*reference.geometry(SEDAN))[:, 3]
    loads = reference.tire_rates(SEDAN) * (q[:, 3:] - zr)
    lltd = (loads[:, 1] - loads[:, 0]) / 2 - (loads[:, 2] - loads[:, 3]) / 2
    accel = s**2 * (q[:, 0] - SEDAN.driver_x * q[:, 1] + SEDAN.driver_y * q[:, 2])
    return {"LLTD": float(np.max(np.abs(lltd))), "driver acceleration": float(np.max(np.abs(accel)))}


def test_warp_verdict_peaks_match_a_hand_assembled_car():
    a, b = P["sedan_warp_damped"].suspension, P["sedan_skyhook"].suspension
    verdict = verdicts.warp_verdict(Car(SEDAN, a), Car(SEDAN, b))
    for name, suspension in (("A", a), ("B", b)):
        by_hand = _by_hand_warp_peaks(suspension)
        for label, value in by_hand.items():
            assert verdict[f"peak |{label} / road warp|, {name}"] == pytest.approx(value, rel=1e-3)
    assert verdict.holds


def test_absolute_body_damping_leaves_the_warp_response_of_a_symmetric_car_alone():
    # With a = b and tf = tr, warp is uncoupled from the body: absolute damping cannot reach it,
    # so the two designs' LLTD peaks agree and the claim (strictly better) does not hold.
    car = vm.Vehicle(**reference.SYMMETRIC_NUMBERS)
    k, c, b = (np.diag(x) for x in (reference.SYMMETRIC_K, reference.SYMMETRIC_C, reference.SYMMETRIC_B))
    verdict = verdicts.warp_verdict(
        Car(car, vm.Suspension.from_modal(k, c)), Car(car, vm.Suspension.from_modal(k, c, b))
    )
    assert verdict["peak |LLTD / road warp|, A"] == pytest.approx(verdict["peak |LLTD / road warp|, B"], rel=1e-9)
    assert not verdict.holds


def test_a_verdict_names_its_numbers():
    verdict = verdicts.warp_verdict(P["sedan"], P["sedan"])
    with pytest.raises(KeyError, match="allowed"):
        verdict["no such number"]


# --- the search for a car where a claim holds -------------------------------------------------


def test_the_search_returns_the_first_change_in_its_order_where_the_claim_holds():
    a = Car(SEDAN, P["sedan_skyhook"].suspension)
    b = Car(SEDAN, P["sedan"].suspension)
    found = verdicts.vehicle_where_it_holds(verdicts.roll_damping_verdict, a, b)
    # Every earlier candidate, walked here in the stated order, does not hold.
    for factor in vm.VEHICLE_SEARCH_FACTORS:
        for spec in vm.parameter_specs(vm.Vehicle):
            if (spec.name, factor) == (getattr(found, "field", None), getattr(found, "factor", None)):
                changed = dataclasses.replace(SEDAN, **{spec.name: getattr(SEDAN, spec.name) * factor})
                assert found.vehicle_a == changed == found.vehicle_b
                again = verdicts.roll_damping_verdict(Car(changed, a.suspension), Car(changed, b.suspension))
                assert again.holds and again.numbers == found.verdict.numbers
                return
            value = getattr(SEDAN, spec.name) * factor
            if not spec.slider_min <= value <= spec.slider_max:
                continue
            try:
                changed = dataclasses.replace(SEDAN, **{spec.name: value})
            except ValueError:
                continue
            assert not verdicts.roll_damping_verdict(Car(changed, a.suspension), Car(changed, b.suspension)).holds
    assert found is None


def test_the_search_finds_nothing_for_a_claim_no_car_bears_out():
    same = Car(SEDAN, P["sedan"].suspension)
    assert verdicts.vehicle_where_it_holds(verdicts.warp_verdict, same, same, factors=(0.75, 1.25)) is None
