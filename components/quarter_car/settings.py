"""The quarter-car tab's settings as plain data: its parameters, presets and default car."""

from __future__ import annotations

import vehicle_model as vm

QUARTER_SPECS = vm.parameter_specs(vm.QuarterCar)
QUARTER_FIELDS = tuple(spec.name for spec in QUARTER_SPECS)
QUARTER_CAR_PRESETS = vm.quarter_car_presets
DEFAULT_QUARTER_CAR = QUARTER_CAR_PRESETS["quarter_car_25"].quarter_car
