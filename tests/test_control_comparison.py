"""The road tab's active / semi-active / passive comparison: what each column is, checked by
physics that holds whatever the code does (a damper only dissipates; a design without
actuator is its own passive part; the same road realization for every column)."""

from __future__ import annotations

import dataclasses

import pytest

import vehicle_model as vm
from components.page.design import Design
from components.road.control_comparison import SEMI_ACTIVE, comparison_table, control_comparison, passive_part

ROAD = vm.Road.iso8608("C", 25.0)
SKYHOOK = Design.from_preset(vm.presets["sedan_skyhook"])
PASSIVE = Design.from_preset(vm.presets["sedan"])


def test_the_passive_part_removes_the_absolute_damping_and_nothing_else():
    passive = dataclasses.asdict(passive_part(SKYHOOK.rates))
    for name, value in dataclasses.asdict(SKYHOOK.rates).items():
        assert passive[name] == (0.0 if name.endswith("_absolute_damping") else value)
    assert any(value > 0 for name, value in dataclasses.asdict(SKYHOOK.rates).items() if "absolute" in name)


def test_a_design_without_actuator_drives_alike_active_and_passive():
    comparison = control_comparison(PASSIVE, ROAD)
    assert comparison.active.weighted_accel_rms == comparison.passive.weighted_accel_rms
    assert comparison.active.suspension_travel_rms.tolist() == comparison.passive.suspension_travel_rms.tolist()
    assert comparison.comfort_gain_kept is None
    assert max(comparison.active.actuator_force_rms) == 0.0


def test_the_semi_active_damper_never_supplies_power_and_the_active_design_gains_comfort():
    comparison = control_comparison(SKYHOOK, ROAD)
    assert comparison.semi_active.control == SEMI_ACTIVE
    assert all(p <= 0.0 for p in comparison.semi_active.actuator_power_mean)  # E[-f zs'] <= 0: it dissipates
    assert comparison.active.weighted_accel_rms < comparison.passive.weighted_accel_rms
    drives = (comparison.passive, comparison.active, comparison.semi_active)
    passive, active, semi = (m.weighted_accel_rms for m in drives)
    assert comparison.comfort_gain_kept == pytest.approx((passive - semi) / (passive - active))


def test_the_table_shows_the_three_columns_and_says_what_they_are():
    text = str(comparison_table(control_comparison(SKYHOOK, ROAD)).to_plotly_json())
    for word in ("active", "semi-active", "passive", "clipped skyhook", "absolute damping removed", "Computed in"):
        assert word in text
