"""vehicle_model: the 7 degree-of-freedom full-vehicle ride model of Malek (MIT, 1985).

A car on a fully interconnected suspension, described in the modal coordinates heave,
pitch, roll and warp; its natural modes and its frequency responses from the four road
input modes to body motion, driver acceleration, suspension and tire compression and tire
loads. Conventions: SAE axes (z down), corners 1..4 = LF, RF, RR, LR.

>>> import vehicle_model as vm
>>> car = vm.presets["sedan"]
>>> fr = vm.frequency_response(car.vehicle, car.suspension, [1.0, 10.0])
>>> fr["body_pitch", "heave"].shape
(2,)
"""

from .frequency_grid import resonance_grid
from .full_car import (
    INPUT_NAMES,
    OUTPUT_LABELS,
    OUTPUT_NAMES,
    OUTPUT_UNITS,
    frequency_response,
    full_car_system,
    mass_matrix,
    state_space,
)
from .linear_system import SecondOrderSystem, StateSpace
from .modal import (
    CORNER_NAMES,
    MODAL_NAMES,
    MODAL_UNITS,
    body_corner_jacobian,
    corner_to_modal_matrix,
    inverse_modal_transform,
    modal_to_corner_matrix,
    modal_transform,
    unit_road_inputs,
)
from .modes import modes, pitch_and_bounce_centres, stability
from .parameters import STANDARD_GRAVITY, ParameterSpec, Vehicle, parameter_specs, static_tire_loads
from .presets import FullCarPreset, QuarterCarPreset, presets
from .quarter_car import QuarterCar, quarter_car_modes, quarter_car_response, quarter_car_system
from .response import FrequencyResponse, channel_unit, magnitude_db, phase_deg
from .ride_summary import axle_wheel_rates, ride_frequencies
from .stability import Stability, UnstableDesignError
from .suspension import ConventionalSuspension, CornerMatrices, ModalRates, Suspension

__all__ = [
    "CORNER_NAMES",
    "INPUT_NAMES",
    "MODAL_NAMES",
    "MODAL_UNITS",
    "OUTPUT_LABELS",
    "OUTPUT_NAMES",
    "OUTPUT_UNITS",
    "STANDARD_GRAVITY",
    "ConventionalSuspension",
    "CornerMatrices",
    "FrequencyResponse",
    "FullCarPreset",
    "ModalRates",
    "ParameterSpec",
    "QuarterCar",
    "QuarterCarPreset",
    "SecondOrderSystem",
    "Stability",
    "StateSpace",
    "Suspension",
    "UnstableDesignError",
    "Vehicle",
    "axle_wheel_rates",
    "body_corner_jacobian",
    "channel_unit",
    "corner_to_modal_matrix",
    "frequency_response",
    "full_car_system",
    "inverse_modal_transform",
    "magnitude_db",
    "mass_matrix",
    "modal_to_corner_matrix",
    "modal_transform",
    "modes",
    "parameter_specs",
    "phase_deg",
    "pitch_and_bounce_centres",
    "presets",
    "quarter_car_modes",
    "quarter_car_response",
    "quarter_car_system",
    "resonance_grid",
    "ride_frequencies",
    "stability",
    "state_space",
    "static_tire_loads",
    "unit_road_inputs",
]
