"""Two shares of a gain kept, named by what they compare (issue 20, item 6): the semi-active
lesson's is of the active car's gain over another passive car (its B, the sedan); the road
tab's is of the active design's gain over its own passive part (its absolute damping removed).
Each is checked against a_w values driven here, car by car."""

from __future__ import annotations

import pytest

import vehicle_model as vm
from components.page.design import Design
from components.road import control_comparison as road
from components.road.control_comparison import comparison_table, control_comparison

ROAD = vm.Road.iso8608("C", speed_kmh=80.0)
SKYHOOK, SEDAN = vm.presets["sedan_skyhook"], vm.presets["sedan"]
RECORD_S = 5.0  # the lesson's drives, short: only the arithmetic on their a_w is checked


def lesson_aw(suspension: vm.Suspension, control=None) -> float:
    run = vm.simulated_ride_metrics(SEDAN.vehicle, suspension, ROAD, control=control, record_s=RECORD_S, seed=0)
    return run.weighted_accel_rms


def road_tab_aw(suspension: vm.Suspension, control=None) -> float:
    run = vm.simulated_ride_metrics(
        SEDAN.vehicle, suspension, ROAD, control=control, record_s=road.DRIVE_RECORD_S, settle_s=road.DRIVE_SETTLE_S,
        sample_rate_hz=road.DRIVE_SAMPLE_RATE_HZ,
    )  # fmt: skip
    return run.weighted_accel_rms


def without_actuator(suspension: vm.Suspension) -> vm.Suspension:
    """The springs and relative dampers alone (no absolute damping), assembled here."""
    return vm.Suspension(suspension.stiffness, suspension.damping)


def test_the_lessons_share_is_of_the_gain_over_the_passive_car_b():
    assert SKYHOOK.vehicle == SEDAN.vehicle
    verdict = vm.semi_active_verdict(SKYHOOK, SEDAN, ROAD, record_s=RECORD_S)
    active, semi = lesson_aw(SKYHOOK.suspension), lesson_aw(SKYHOOK.suspension, vm.SemiActive())
    passive_b = lesson_aw(SEDAN.suspension)
    assert verdict["share_kept"] == pytest.approx((passive_b - semi) / (passive_b - active), rel=1e-12)
    label = next(n.label for n in verdict.numbers if n.key == "share_kept")
    assert "over passive B" in label and "semi-active" in label


def test_the_road_tabs_share_is_of_the_gain_over_the_designs_own_passive_part():
    comparison = control_comparison(Design.from_preset(SKYHOOK), ROAD)
    suspension = Design.from_preset(SKYHOOK).suspension
    active, semi = road_tab_aw(suspension), road_tab_aw(suspension, road.SEMI_ACTIVE)
    passive_part = road_tab_aw(without_actuator(suspension))
    kept = comparison.gain_over_passive_part_kept
    assert kept == pytest.approx((passive_part - semi) / (passive_part - active), rel=1e-9)
    # The design's passive part is not the sedan (softer relative dampers): against the sedan
    # the share is another number, which is why the two carry different names.
    against_sedan = vm.share_of_gain_kept(road_tab_aw(SEDAN.suspension), active, semi)
    assert abs(against_sedan - kept) > 0.05
    summary = comparison_table(comparison).children[1].children
    assert f"{kept * 100:.3g} %" in summary
    assert "gains over its passive part (the same design with its absolute damping removed)" in summary


def test_no_gain_over_the_reference_is_no_share():
    assert vm.share_of_gain_kept(1.0, 1.0, 0.5) != vm.share_of_gain_kept(1.0, 1.0, 0.5)  # NaN
    assert vm.share_of_gain_kept(1.0, 0.5, 0.75) == pytest.approx(0.5)
