"""Unit slips: a value far outside real cars warns with the likely slip; no preset and no slider
position of the app does."""

from __future__ import annotations

import dataclasses
import itertools
import warnings

import pytest

import vehicle_model as vm
from components.full_car import layout
from components.page import ids
from components.page.controls import slider_step
from components.page.design import Design
from components.quarter_car import tab as quarter_car_tab
from components.road import layout as road_layout
from components.road.settings import make_road

SEDAN = vm.presets["sedan"]
PARAMETER_CLASSES = (vm.Vehicle, vm.ConventionalSuspension, vm.ModalRates, vm.QuarterCar, vm.Road)


def sedan_on_corners(vehicle: vm.Vehicle) -> vm.Suspension:
    conventional = SEDAN.suspension.to_conventional(SEDAN.vehicle)
    return conventional.to_suspension(vehicle)


@pytest.mark.parametrize(
    ("build", "named"),
    [
        (lambda: SEDAN.vehicle.replace(half_track_front=720.0), ["half_track_front = 720 m", "[0.25, 2] m", "mm"]),
        (lambda: vm.Road.iso8608("C", speed=90.0), ["Road.speed = 90 m/s", "km/h", "90 km/h = 25 m/s"]),
        (lambda: vm.Road(roughness=256.0, speed=25.0), ["Road.roughness = 256 m^3", "10^-6 m^3"]),
        (
            lambda: vm.ConventionalSuspension(22.0, 25e3, 12e3, 4e3, 1800.0, 1700.0),
            ["wheel_rate_front = 22 N/m", "kN/m", "22 kN/m = 22000 N/m"],
        ),
        (lambda: SEDAN.vehicle.replace(sprung_mass=1.4), ["sprung_mass = 1.4 kg", "in t?", "1.4 t = 1400 kg"]),
        (lambda: vm.QuarterCar(1400.0, 140.0, 80e3, 3200.0, 5000.0), ["tire_rate = 3200 N/m", "kN/m"]),
        (
            lambda: vm.ConventionalSuspension(22e3, 25e3, 12e3, 4e3, 2.2, 1700.0),
            ["damping_front = 2.2 N s/m", "0 (none) or at least 50 N s/m", "2.2 kN s/m = 2200 N s/m"],
        ),
        (
            lambda: SEDAN.suspension.to_modal_rates().replace(heave_damping=3.0, heave_pitch_damping=0.0),
            ["heave_damping = 3 N s/m", "3 kN s/m = 3000 N s/m"],
        ),
        (lambda: vm.QuarterCar(350.0, 40.0, 20e3, 200e3, 1.5), ["damping = 1.5 N s/m", "1.5 kN s/m = 1500 N s/m"]),
    ],
)
def test_a_unit_slip_warns_naming_parameter_value_usual_range_and_slip(build, named):
    with pytest.warns(vm.UnitSlipWarning) as record:
        build()
    message = str(record[0].message)
    for text in named:
        assert text in message, (text, message)
    assert record[0].filename == __file__, "the warning points at the line that made the slip"


def test_a_value_that_no_slip_explains_still_warns_and_asks_for_the_unit():
    with pytest.warns(vm.UnitSlipWarning, match=r"heave_damping = 3e\+07 N s/m .*check its unit"):
        SEDAN.suspension.to_modal_rates().replace(heave_damping=3e7)


def test_a_stability_verdict_that_follows_from_a_slip_says_so():
    with pytest.warns(vm.UnitSlipWarning):
        vehicle = SEDAN.vehicle.replace(half_track_front=720.0)  # mm typed as m
    suspension = sedan_on_corners(vehicle)
    verdict = vm.stability(vehicle, suspension)
    assert not verdict.stable
    assert "half_track_front = 720 m" in verdict.message and "mm" in verdict.message
    with pytest.raises(vm.UnstableDesignError, match=r"half_track_front = 720 m.*given in mm"):
        vm.ride_metrics(vehicle, suspension, vm.Road.iso8608("C", speed=25.0))
    assert "half_track_front" in vm.modes(vehicle, suspension).attrs["stability"].message


def test_a_stable_design_from_a_slip_says_so_too():
    """A body in tonnes is a stable car of 46 Hz body modes: its verdict still names the value."""
    with pytest.warns(vm.UnitSlipWarning):
        vehicle = SEDAN.vehicle.replace(sprung_mass=1.4)
    verdict = vm.modes(vehicle, SEDAN.suspension).attrs["stability"]
    assert verdict.stable
    assert "sprung_mass = 1.4 kg" in verdict.note and "1.4 t = 1400 kg" in verdict.message
    assert vm.stability(SEDAN.vehicle, SEDAN.suspension).message == "stable"


def test_an_unstable_quarter_car_from_a_slip_says_so():
    with pytest.warns(vm.UnitSlipWarning):
        car = vm.QuarterCar(1400.0, 140.0, 80e3, 3200e3, 1000.0, absolute_damping=-5e6)
    with pytest.raises(vm.UnstableDesignError, match=r"absolute_damping = -5e\+06 N s/m"):
        vm.quarter_car_response(car, [1.0])


def test_an_unstable_design_of_usual_values_has_no_note():
    rates = SEDAN.suspension.to_modal_rates().replace(heave_absolute_damping=-25e3)  # negative skyhook
    verdict = vm.stability(SEDAN.vehicle, rates.to_suspension())
    assert not verdict.stable and verdict.note == ""


def test_only_a_design_that_exists_warns():
    """A design refused for another reason does not also warn of its values."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", vm.UnitSlipWarning)
        with pytest.raises(ValueError, match="positive definite"):
            SEDAN.suspension.to_modal_rates().replace(heave_stiffness=1000.0)


@pytest.mark.parametrize("cls", PARAMETER_CLASSES, ids=lambda cls: cls.__name__)
def test_every_usual_range_holds_its_slider_range(cls):
    for spec in vm.parameter_specs(cls):
        assert spec.usual_min <= spec.slider_min <= spec.slider_max <= spec.usual_max, spec.name
        assert spec.low <= spec.usual_min or spec.usual_min == -float("inf"), spec.name
        # no slider position lies between 0 and the least a real damper gives
        assert spec.usual_least_nonzero <= max(slider_step(spec), spec.slider_min), spec.name


def test_no_preset_warns():
    with warnings.catch_warnings():
        warnings.simplefilter("error", vm.UnitSlipWarning)
        for preset in vm.full_car_presets.values():
            vm.Vehicle(**dataclasses.asdict(preset.vehicle))
            preset.suspension.to_modal_rates()
            assert preset.suspension.unusual_values() == []
        for preset in vm.quarter_car_presets.values():
            vm.QuarterCar(**dataclasses.asdict(preset.quarter_car))
        SEDAN.suspension.to_conventional(SEDAN.vehicle)


def _ends(bounds: dict[str, tuple[float, float]]):
    return [(name, value) for name, (low, high) in bounds.items() for value in (low, high)]


def test_no_slider_end_of_the_app_warns():
    """Each slider of the app at each end of its range, the others at the default design."""
    design = Design.from_preset(SEDAN)
    conventional = layout.conventional_values(design)
    quarter = quarter_car_tab.DEFAULT_QUARTER_CAR
    with warnings.catch_warnings():
        warnings.simplefilter("error", vm.UnitSlipWarning)
        refused = []
        for name, value in _ends(layout.rate_bounds(design.rates)):
            try:
                design.rates.replace(**{name: value})
            except ValueError as error:  # a rate at 0 under its coupling: refused, never warned of
                assert "coupling" in str(error), error
                refused.append(name)
        assert len(refused) <= 4, refused
        for name, value in _ends(layout.vehicle_bounds(design.vehicle)):
            design.vehicle.replace(**{name: value})
        for spec in vm.parameter_specs(vm.ConventionalSuspension):
            for value in (spec.slider_min, spec.slider_max):
                moved = vm.ConventionalSuspension(**{**conventional, spec.name: value})
                moved.to_suspension(design.vehicle).to_modal_rates()  # what the conventional panel sets
        for spec in vm.parameter_specs(vm.QuarterCar):
            for value in (spec.slider_min, spec.slider_max):
                quarter.replace(**{spec.name: value})
        speed = find_component(road_layout.road_tab(), ids.control(ids.ROAD, "speed_kmh"))
        assert speed is not None, "the road tab has a speed slider"
        for road_class, speed_kmh in itertools.product(vm.ROAD_CLASSES, (speed.min, speed.max)):
            make_road(road_class, speed_kmh, "isotropic")


def test_no_conventional_design_on_any_slider_car_warns():
    """Every corner of the conventional sliders' box on every corner of the geometry sliders'
    box: the modal rates they make stay in their usual ranges (the rates are linear in the
    conventional ones and monotonic in the geometry, so the corners bound them)."""
    vehicle_specs = {spec.name: spec for spec in vm.parameter_specs(vm.Vehicle)}
    geometry = ("cg_to_front", "cg_to_rear", "half_track_front", "half_track_rear")
    conventional = vm.parameter_specs(vm.ConventionalSuspension)
    with warnings.catch_warnings():
        warnings.simplefilter("error", vm.UnitSlipWarning)
        for lengths in itertools.product(
            *((vehicle_specs[n].slider_min, vehicle_specs[n].slider_max) for n in geometry)
        ):
            vehicle = SEDAN.vehicle.replace(**dict(zip(geometry, lengths, strict=True)), driver_x=0.0, driver_y=0.0)
            for values in itertools.product(*((spec.slider_min, spec.slider_max) for spec in conventional)):
                vm.ConventionalSuspension(*values).to_suspension(vehicle).to_modal_rates()


def find_component(component, component_id):
    """The component with `component_id` in a Dash layout tree."""
    if getattr(component, "id", None) == component_id:
        return component
    children = getattr(component, "children", None)
    for child in children if isinstance(children, list | tuple) else [children]:
        if child is not None and not isinstance(child, str | int | float):
            found = find_component(child, component_id)
            if found is not None:
                return found
    return None
