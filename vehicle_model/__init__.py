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

from .comfort import (
    COMFORT_REACTIONS,
    WK_PARAMETERS,
    comfort_reaction,
    wk_response,
    wk_transfer_function,
    wk_weighting,
)
from .control import SEMI_ACTIVE_LAWS, ActuatorLimit, BumpStop, SemiActive
from .design_metrics import DESIGN_METRICS, DesignMetric, design_numbers, metric_values
from .event_metrics import EventMetrics, event_metrics
from .frequency_grid import resonance_grid
from .full_car import (
    INPUT_NAMES,
    OUTPUT_LABELS,
    OUTPUT_NAMES,
    OUTPUT_UNITS,
    RATE_DEPENDENT_OUTPUTS,
    RateTerms,
    frequency_response,
    full_car_system,
    mass_matrix,
    rate_terms,
    state_space,
)
from .linear_system import SecondOrderSystem, StateSpace
from .lqr import CornerQuarterCar, LQRFrontier, corner_quarter_car, lqr_frontier, lqr_gain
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
from .modes import ModesTable, body_mode_nodes, modes, pitch_and_bounce_centres, stability
from .optimize import MAX_ITERATIONS, InfeasibleRequestError, OptimizationProgress, OptimizationResult, optimize
from .parameters import STANDARD_GRAVITY, ParameterSet, ParameterSpec, Vehicle, parameter_specs, static_tire_loads
from .pareto import MAX_PARETO_POINTS, ParetoFront, pareto_front
from .presets import FullCarPreset, PresetCatalogue, QuarterCarPreset, full_car_presets, presets, quarter_car_presets
from .quarter_car import QuarterCar, quarter_car_modes, quarter_car_response, quarter_car_system
from .response import FrequencyResponse, channel_unit, magnitude_db, phase_deg
from .ride import (
    CORNER_COMPRESSION_NAMES,
    RIDE_BAND_HZ,
    ROAD_RESPONSE_CHANNELS,
    ROAD_RESPONSE_LABELS,
    ROAD_RESPONSE_UNITS,
    RideMetrics,
    RoadResponse,
    contact_loss_share,
    ride_frequency_grid,
    ride_metrics,
    road_response,
)
from .ride_summary import axle_wheel_rates, ride_frequencies
from .road import (
    COHERENCE_MODELS,
    ISO8608_WAVINESS,
    REFERENCE_SPATIAL_FREQ,
    ROAD_CLASSES,
    Road,
    iso8608_psd,
    isotropic_coherence,
)
from .road_events import (
    SIDES,
    CosineBump,
    CosinePothole,
    EventOnRoad,
    MeasuredProfile,
    Ramp,
    RandomRoad,
    RigSweep,
    SpeedHump,
    Step,
)
from .simulated_ride import SimulatedRideMetrics, simulated_ride_metrics
from .stability import Stability, UnstableDesignError
from .suspension import (
    COUPLED_RATES,
    ConventionalSuspension,
    CornerMatrices,
    ModalRates,
    Suspension,
    modal_rate_matrices,
)
from .sweep import (
    MAX_CLUSTER_DESIGNS,
    MAX_LOCAL_DESIGNS,
    DesignSweep,
    design_sweep,
    grid_designs,
    latin_hypercube_designs,
)
from .time_response import MAX_SAMPLES, TIME_CHANNEL_UNITS, TIME_CHANNELS, TimeResponse, simulate
from .tradeoff import TradeoffSweep, tradeoff_sweep
from .unit_slips import UnitSlipWarning, restore_unit_slip_warnings, warn_of_unit_slips
from .verdicts import (
    Verdict,
    VerdictNumber,
    coupling_verdict,
    decoupling_verdict,
    roll_damping_verdict,
    semi_active_verdict,
    skyhook_verdict,
    warp_verdict,
)

__all__ = [
    "COHERENCE_MODELS",
    "COMFORT_REACTIONS",
    "CORNER_COMPRESSION_NAMES",
    "CORNER_NAMES",
    "COUPLED_RATES",
    "DESIGN_METRICS",
    "INPUT_NAMES",
    "ISO8608_WAVINESS",
    "MAX_CLUSTER_DESIGNS",
    "MAX_ITERATIONS",
    "MAX_LOCAL_DESIGNS",
    "MAX_PARETO_POINTS",
    "MAX_SAMPLES",
    "MODAL_NAMES",
    "MODAL_UNITS",
    "OUTPUT_LABELS",
    "OUTPUT_NAMES",
    "OUTPUT_UNITS",
    "RATE_DEPENDENT_OUTPUTS",
    "REFERENCE_SPATIAL_FREQ",
    "RIDE_BAND_HZ",
    "ROAD_CLASSES",
    "ROAD_RESPONSE_CHANNELS",
    "ROAD_RESPONSE_LABELS",
    "ROAD_RESPONSE_UNITS",
    "SEMI_ACTIVE_LAWS",
    "SIDES",
    "STANDARD_GRAVITY",
    "TIME_CHANNELS",
    "TIME_CHANNEL_UNITS",
    "WK_PARAMETERS",
    "ActuatorLimit",
    "BumpStop",
    "ConventionalSuspension",
    "CornerMatrices",
    "CornerQuarterCar",
    "CosineBump",
    "CosinePothole",
    "DesignMetric",
    "DesignSweep",
    "EventMetrics",
    "EventOnRoad",
    "FrequencyResponse",
    "FullCarPreset",
    "InfeasibleRequestError",
    "LQRFrontier",
    "MeasuredProfile",
    "ModalRates",
    "ModesTable",
    "OptimizationProgress",
    "OptimizationResult",
    "ParameterSet",
    "ParameterSpec",
    "ParetoFront",
    "PresetCatalogue",
    "QuarterCar",
    "QuarterCarPreset",
    "Ramp",
    "RandomRoad",
    "RateTerms",
    "RideMetrics",
    "RigSweep",
    "Road",
    "RoadResponse",
    "SecondOrderSystem",
    "SemiActive",
    "SimulatedRideMetrics",
    "SpeedHump",
    "Stability",
    "StateSpace",
    "Step",
    "Suspension",
    "TimeResponse",
    "TradeoffSweep",
    "UnitSlipWarning",
    "UnstableDesignError",
    "Vehicle",
    "Verdict",
    "VerdictNumber",
    "axle_wheel_rates",
    "body_corner_jacobian",
    "body_mode_nodes",
    "channel_unit",
    "comfort_reaction",
    "contact_loss_share",
    "corner_quarter_car",
    "corner_to_modal_matrix",
    "coupling_verdict",
    "decoupling_verdict",
    "design_numbers",
    "design_sweep",
    "event_metrics",
    "frequency_response",
    "full_car_presets",
    "full_car_system",
    "grid_designs",
    "inverse_modal_transform",
    "iso8608_psd",
    "isotropic_coherence",
    "latin_hypercube_designs",
    "lqr_frontier",
    "lqr_gain",
    "magnitude_db",
    "mass_matrix",
    "metric_values",
    "modal_rate_matrices",
    "modal_to_corner_matrix",
    "modal_transform",
    "modes",
    "optimize",
    "parameter_specs",
    "pareto_front",
    "phase_deg",
    "pitch_and_bounce_centres",
    "presets",
    "quarter_car_modes",
    "quarter_car_presets",
    "quarter_car_response",
    "quarter_car_system",
    "rate_terms",
    "resonance_grid",
    "restore_unit_slip_warnings",
    "ride_frequencies",
    "ride_frequency_grid",
    "ride_metrics",
    "road_response",
    "roll_damping_verdict",
    "semi_active_verdict",
    "simulate",
    "simulated_ride_metrics",
    "skyhook_verdict",
    "stability",
    "state_space",
    "static_tire_loads",
    "tradeoff_sweep",
    "unit_road_inputs",
    "warn_of_unit_slips",
    "warp_verdict",
    "wk_response",
    "wk_transfer_function",
    "wk_weighting",
]
