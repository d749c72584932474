"""vehicle_model: the 7 degree-of-freedom full-vehicle ride model of Malek (MIT, 1985).

A car on a fully interconnected suspension, described in the modal coordinates heave,
pitch, roll and warp; its natural modes and its frequency responses from the four road
input modes to body motion, driver acceleration, suspension and tire compression and tire
loads. Conventions: SAE axes (z down), corners 1..4 = LF, RF, RR, LR; names follow one rule
(`docs/model-conventions.md`, "Names"). Every name below is public: `vm.<name>`.

>>> import vehicle_model as vm
>>> car = vm.presets["sedan"]
>>> fr = vm.frequency_response(car.vehicle, car.suspension, [1.0, 10.0])
>>> fr["body_pitch", "heave"].shape
(2,)

Designs
=======
   Vehicle                  -- the car: masses, inertias, geometry, tires, the driver's seat
   ConventionalSuspension   -- wheel rates, anti-roll bars and dampers per axle
   ModalRates               -- the 15 scalar modal rates of a fully interconnected suspension
   Suspension               -- modal stiffness, relative and absolute damping matrices (4 x 4)
   CornerMatrices           -- the same matrices acting at the four corners
   modal_rate_matrices      -- modal matrices from named rates
   COUPLED_RATES            -- the coupling rates and the pair of rates each couples
   QuarterCar               -- the thesis's Chapter 1 quarter car
   ParameterSet             -- what every parameter class can do (replace, unusual_values)
   ParameterSpec            -- label, unit, allowed, slider and usual range of one parameter
   parameter_specs          -- the ParameterSpec of every field of a parameter class
   check_number             -- a number within a range, or a ValueError naming it and the range
   STANDARD_GRAVITY         -- g [m/s^2]

Presets
=======
   presets                  -- every named design (PresetCatalogue), full car and quarter car
   full_car_presets         -- the full-car presets
   quarter_car_presets      -- the quarter-car presets
   PresetCatalogue          -- presets by name; prints names and descriptions
   FullCarPreset            -- a named vehicle and suspension, with what it teaches
   QuarterCarPreset         -- a named quarter car, with what it teaches

Geometry and channels
=====================
   CORNER_NAMES             -- LF, RF, RR, LR
   MODAL_NAMES              -- heave, pitch, roll, warp
   MODAL_UNITS              -- m, rad, rad, rad
   modal_transform          -- TF: modal = TF @ corner
   inverse_modal_transform  -- inv(TF)
   modal_to_corner_matrix   -- Xc = TF^T Xm TF
   corner_to_modal_matrix   -- Xm = inv(TF)^T Xc inv(TF)
   body_corner_jacobian     -- zb = J (H, P, R)
   unit_road_inputs         -- the corner road displacements of a unit road input per mode
   INPUT_NAMES              -- the four road input modes
   OUTPUT_NAMES             -- every output channel
   OUTPUT_UNITS             -- the unit of each output
   OUTPUT_LABELS            -- a label for each output
   RATE_DEPENDENT_OUTPUTS   -- the outputs a change of the rates can change
   channel_unit             -- the unit of a response, output per input

The model
=========
   full_car_system          -- the equations of motion with every output (SecondOrderSystem)
   SecondOrderSystem        -- M q'' + C q' + K q = F u with named outputs
   mass_matrix              -- M
   state_space              -- A, B, C, D with names, named after the design
   StateSpace               -- to_scipy(), to_control()
   rate_terms               -- the matrices as affine functions of the modal rates
   RateTerms                -- those terms
   quarter_car_system       -- the quarter car's equations of motion
   static_tire_loads        -- the static load of each tire
   StaticTireLoads          -- front, rear, per corner, total
   axle_wheel_rates         -- per-wheel rate of each axle moving alone
   ride_frequencies         -- the classic front and rear ride frequencies
   RideFrequencies          -- front_hz, rear_hz, their ratio
   static_deflection        -- each corner's compression under the car's own weight

Frequency response
==================
   frequency_response       -- H(j 2 pi f) of every output to every road input mode
   quarter_car_response     -- the quarter car's responses to road displacement
   FrequencyResponse        -- the responses by (output, input); wide and long frames
   magnitude_db             -- 20 log10 |H|, floored at MAGNITUDE_FLOOR
   phase_deg                -- continuous phase [deg]; initial_deg=-180 as python-control plots it
   MAGNITUDE_FLOOR          -- the smallest magnitude taken a logarithm of
   resonance_grid           -- a frequency grid dense at each mode's peak
   peak_points              -- frequencies around one resonance's peak
   peak_offsets             -- those frequencies as offsets in damping ratios
   PEAK_DAMPING_FLOOR       -- the smallest damping ratio a peak's spread is taken of

Modes and stability
===================
   modes                    -- the seven modes: frequencies (natural, damped, undamped), damping, shapes
   quarter_car_modes        -- the quarter car's two modes
   ModesTable               -- the modes table (prints its summary columns)
   mode_cells               -- the modes table as text cells, as the page shows it
   pitch_and_bounce_centres -- the nodes of the two body heave-pitch modes
   body_mode_nodes          -- the same from a modes table already computed
   PitchAndBounceCentres    -- bounce_centre_x, pitch_centre_x [m ahead of the CG]
   stability                -- stable, marginally stable or unstable
   stability_of             -- the same verdict from eigenvalues
   Stability                -- the verdict, with a unit-slip note
   UnstableDesignError      -- a design whose free response grows
   EIGENVALUE_SCALE_FLOOR_PER_S -- the smallest eigenvalue scale the zero tolerance is taken of

Random roads and comfort
========================
   Road                     -- ISO 8608 roughness, waviness, left/right coherence, speed
   ROAD_CLASSES             -- ISO 8608 classes A..H and their roughness
   ISO8608_WAVINESS         -- the standard waviness, 2
   REFERENCE_SPATIAL_FREQ   -- n0 = 0.1 cycles/m
   COHERENCE_MODELS         -- the left/right coherence models
   iso8608_psd              -- Gd(n)
   isotropic_coherence      -- rho(n) of two parallel paths
   road_response            -- the PSD of every channel on a road
   RoadResponse             -- those PSDs, with r.m.s. values
   ROAD_RESPONSE_CHANNELS   -- its channels
   ROAD_RESPONSE_UNITS      -- their units
   ROAD_RESPONSE_LABELS     -- their labels
   CORNER_COMPRESSION_NAMES -- the corner suspension compression channels
   ride_metrics             -- comfort, road holding, travel, actuator cost on a road
   RideMetrics              -- those numbers, a scorecard
   RIDE_BAND_HZ             -- the band every r.m.s. is taken over
   ride_frequency_grid      -- the frequencies it is integrated on
   contact_loss_share       -- the Gaussian share of time a tire is unloaded
   CONTACT_LOSS_LIMIT       -- the share beyond which the linear results are not physical
   wk_weighting             -- |W_k| of ISO 2631-1
   wk_response              -- complex W_k
   wk_transfer_function     -- W_k as a rational function
   wk_state_space           -- W_k as a state space, its filters in series
   WK_PARAMETERS            -- its constants
   comfort_reaction         -- ISO 2631-1 Annex C wording
   COMFORT_REACTIONS        -- its bands

Time domain
===========
   simulate                 -- the car driven over an event
   RoadInput                -- what simulate needs of an event (the protocol)
   EVENT_TYPES              -- the library's own events
   TimeResponse             -- every channel against time
   TIME_CHANNELS            -- its channels
   TIME_CHANNEL_UNITS       -- their units
   MAX_SAMPLES              -- the most samples of one simulation
   SIMULATION_SPEED_RANGE   -- the speeds [m/s] simulate takes
   sample_times             -- the sample instants of a simulation
   CosineBump, CosinePothole, Step, Ramp, SpeedHump -- single events
   RigSweep                 -- a four-post rig's swept sine
   RandomRoad               -- a reproducible ISO 8608 realization
   MeasuredProfile          -- a road of one's own, from a CSV
   EventOnRoad              -- an event on a random or measured road
   SIDES                    -- which wheel paths an event lies under
   SemiActive               -- a semi-active damper per corner
   SEMI_ACTIVE_LAWS         -- the laws it follows
   ActuatorLimit            -- the active force saturated
   BumpStop                 -- a stop past the rattle space
   event_metrics            -- comfort (a_w, MTVV, VDV), tire, travel and power of an event
   EventMetrics             -- those numbers
   simulated_ride_metrics   -- ride_metrics' numbers by simulation
   SimulatedRideMetrics     -- those numbers

Design exploration
==================
   DESIGN_METRICS           -- the metrics objectives and constraints name
   DesignMetric             -- one of them
   BUILDABLE_LIMITS         -- the limits optimize(buildable=True) keeps a design within
   design_numbers           -- the numbers of one design
   metric_values            -- the metrics of designs from their numbers
   optimize                 -- SLSQP over modal rates, with limits
   OptimizationResult       -- what it found
   OptimizationProgress     -- what it reports after each iteration
   InfeasibleRequestError   -- no design meets every limit
   MAX_ITERATIONS           -- its bound
   pareto_front             -- the trade-off between two metrics
   ParetoFront              -- its designs
   MAX_PARETO_POINTS        -- its bound
   design_sweep             -- every metric of many designs, batched (or on a Dask cluster)
   DesignSweep              -- its frame
   grid_designs             -- designs on a grid
   latin_hypercube_designs  -- designs spread by a Latin hypercube
   MAX_LOCAL_DESIGNS        -- the most designs of one local sweep
   MAX_CLUSTER_DESIGNS      -- the most designs of one cluster request
   tradeoff_sweep           -- comfort and road holding as one rate varies
   TradeoffSweep            -- its frame
   lqr_frontier             -- the best any linear active corner can do
   optimal_active           -- the H2-optimal active full car on a road, with or without preview
   OptimalActive            -- that controller: gains, closed loop, metrics, force and power
   ActiveWeights            -- the weights of comfort, road holding, travel and force in its cost
   COMFORT_MEASURES         -- the comfort measures the cost can weigh
   MAX_PREVIEW_DISTANCE     -- the longest look-ahead it takes
   PREVIEW_FORCE_NAMES      -- a preview controller's closed-loop inputs beside the road
   optimal_active_drive     -- that controller driven over a road event or realization in time
   active_frontier          -- the optimal active full car over a sweep of weights
   ActiveFrontier           -- its designs, comfort against road holding or travel
   TRADES                   -- what a frontier trades comfort against
   DEFAULT_FRONTIER_WEIGHTS -- the weights it sweeps by default
   MAX_FRONTIER_POINTS      -- its bound
   LQRFrontier              -- its designs
   lqr_gain                 -- one LQR gain
   corner_quarter_car       -- the quarter car of one corner
   CornerQuarterCar         -- that quarter car

The thesis's claims
===================
   Car                      -- a vehicle and its suspension
   Verdict                  -- a claim, its rule, its numbers, its outcome
   VerdictNumber            -- one number that decides a claim
   skyhook_verdict, coupling_verdict, decoupling_verdict, roll_damping_verdict, warp_verdict,
   semi_active_verdict      -- the claims, each for any car
   vehicle_where_it_holds   -- the nearest vehicle change under which a claim holds
   VehicleChange            -- that change
   VEHICLE_SEARCH_FACTORS   -- the factors it tries
   LESSONS                  -- the thesis's lessons by short key, each two designs and a verdict
   Lesson                   -- one lesson
   LessonDesign             -- a preset with some rates scaled

Unit slips
==========
   UnitSlipWarning          -- a value far outside the usual range of real cars
   unusual_value_message    -- the sentence that warning says, or None
   warn_of_unit_slips       -- turn the warnings on or off in a context
   restore_unit_slip_warnings -- undo that
"""

from .active_closed_loop import PREVIEW_FORCE_NAMES
from .active_drive import optimal_active_drive
from .active_frontier import DEFAULT_FRONTIER_WEIGHTS, MAX_FRONTIER_POINTS, TRADES, ActiveFrontier, active_frontier
from .comfort import (
    COMFORT_REACTIONS,
    WK_PARAMETERS,
    comfort_reaction,
    wk_response,
    wk_state_space,
    wk_transfer_function,
    wk_weighting,
)
from .control import SEMI_ACTIVE_LAWS, ActuatorLimit, BumpStop, SemiActive
from .design_metrics import BUILDABLE_LIMITS, DESIGN_METRICS, DesignMetric, design_numbers, metric_values
from .display import mode_cells
from .event_metrics import EventMetrics, event_metrics
from .frequency_grid import PEAK_DAMPING_FLOOR, peak_offsets, peak_points, resonance_grid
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
from .h2_control import COMFORT_MEASURES, ActiveWeights
from .lessons import LESSONS, Lesson, LessonDesign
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
from .modes import ModesTable, PitchAndBounceCentres, body_mode_nodes, modes, pitch_and_bounce_centres, stability
from .optimal_active import MAX_PREVIEW_DISTANCE, OptimalActive, optimal_active
from .optimize import MAX_ITERATIONS, InfeasibleRequestError, OptimizationProgress, OptimizationResult, optimize
from .parameters import (
    STANDARD_GRAVITY,
    ParameterSet,
    ParameterSpec,
    StaticTireLoads,
    Vehicle,
    parameter_specs,
    static_tire_loads,
)
from .pareto import MAX_PARETO_POINTS, ParetoFront, pareto_front
from .presets import FullCarPreset, PresetCatalogue, QuarterCarPreset, full_car_presets, presets, quarter_car_presets
from .quarter_car import QuarterCar, quarter_car_modes, quarter_car_response, quarter_car_system
from .response import MAGNITUDE_FLOOR, FrequencyResponse, channel_unit, magnitude_db, phase_deg
from .ride import (
    CONTACT_LOSS_LIMIT,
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
from .ride_summary import RideFrequencies, axle_wheel_rates, ride_frequencies, static_deflection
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
    EVENT_TYPES,
    SIDES,
    CosineBump,
    CosinePothole,
    EventOnRoad,
    MeasuredProfile,
    Ramp,
    RandomRoad,
    RigSweep,
    RoadInput,
    SpeedHump,
    Step,
)
from .simulated_ride import SimulatedRideMetrics, simulated_ride_metrics
from .stability import EIGENVALUE_SCALE_FLOOR_PER_S, Stability, UnstableDesignError, stability_of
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
from .time_response import (
    MAX_SAMPLES,
    SIMULATION_SPEED_RANGE,
    TIME_CHANNEL_UNITS,
    TIME_CHANNELS,
    TimeResponse,
    sample_times,
    simulate,
)
from .tradeoff import TradeoffSweep, tradeoff_sweep
from .unit_slips import UnitSlipWarning, restore_unit_slip_warnings, unusual_value_message, warn_of_unit_slips
from .validation import check_number
from .verdicts import (
    VEHICLE_SEARCH_FACTORS,
    Car,
    VehicleChange,
    Verdict,
    VerdictNumber,
    coupling_verdict,
    decoupling_verdict,
    roll_damping_verdict,
    semi_active_verdict,
    skyhook_verdict,
    vehicle_where_it_holds,
    warp_verdict,
)

__all__ = [
    "BUILDABLE_LIMITS",
    "COHERENCE_MODELS",
    "COMFORT_MEASURES",
    "COMFORT_REACTIONS",
    "CONTACT_LOSS_LIMIT",
    "CORNER_COMPRESSION_NAMES",
    "CORNER_NAMES",
    "COUPLED_RATES",
    "DEFAULT_FRONTIER_WEIGHTS",
    "DESIGN_METRICS",
    "EIGENVALUE_SCALE_FLOOR_PER_S",
    "EVENT_TYPES",
    "INPUT_NAMES",
    "ISO8608_WAVINESS",
    "LESSONS",
    "MAGNITUDE_FLOOR",
    "MAX_CLUSTER_DESIGNS",
    "MAX_FRONTIER_POINTS",
    "MAX_ITERATIONS",
    "MAX_LOCAL_DESIGNS",
    "MAX_PARETO_POINTS",
    "MAX_PREVIEW_DISTANCE",
    "MAX_SAMPLES",
    "MODAL_NAMES",
    "MODAL_UNITS",
    "OUTPUT_LABELS",
    "OUTPUT_NAMES",
    "OUTPUT_UNITS",
    "PEAK_DAMPING_FLOOR",
    "PREVIEW_FORCE_NAMES",
    "RATE_DEPENDENT_OUTPUTS",
    "REFERENCE_SPATIAL_FREQ",
    "RIDE_BAND_HZ",
    "ROAD_CLASSES",
    "ROAD_RESPONSE_CHANNELS",
    "ROAD_RESPONSE_LABELS",
    "ROAD_RESPONSE_UNITS",
    "SEMI_ACTIVE_LAWS",
    "SIDES",
    "SIMULATION_SPEED_RANGE",
    "STANDARD_GRAVITY",
    "TIME_CHANNELS",
    "TIME_CHANNEL_UNITS",
    "TRADES",
    "VEHICLE_SEARCH_FACTORS",
    "WK_PARAMETERS",
    "ActiveFrontier",
    "ActiveWeights",
    "ActuatorLimit",
    "BumpStop",
    "Car",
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
    "Lesson",
    "LessonDesign",
    "MeasuredProfile",
    "ModalRates",
    "ModesTable",
    "OptimalActive",
    "OptimizationProgress",
    "OptimizationResult",
    "ParameterSet",
    "ParameterSpec",
    "ParetoFront",
    "PitchAndBounceCentres",
    "PresetCatalogue",
    "QuarterCar",
    "QuarterCarPreset",
    "Ramp",
    "RandomRoad",
    "RateTerms",
    "RideFrequencies",
    "RideMetrics",
    "RigSweep",
    "Road",
    "RoadInput",
    "RoadResponse",
    "SecondOrderSystem",
    "SemiActive",
    "SimulatedRideMetrics",
    "SpeedHump",
    "Stability",
    "StateSpace",
    "StaticTireLoads",
    "Step",
    "Suspension",
    "TimeResponse",
    "TradeoffSweep",
    "UnitSlipWarning",
    "UnstableDesignError",
    "Vehicle",
    "VehicleChange",
    "Verdict",
    "VerdictNumber",
    "active_frontier",
    "axle_wheel_rates",
    "body_corner_jacobian",
    "body_mode_nodes",
    "channel_unit",
    "check_number",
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
    "mode_cells",
    "modes",
    "optimal_active",
    "optimal_active_drive",
    "optimize",
    "parameter_specs",
    "pareto_front",
    "peak_offsets",
    "peak_points",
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
    "sample_times",
    "semi_active_verdict",
    "simulate",
    "simulated_ride_metrics",
    "skyhook_verdict",
    "stability",
    "stability_of",
    "state_space",
    "static_deflection",
    "static_tire_loads",
    "tradeoff_sweep",
    "unit_road_inputs",
    "unusual_value_message",
    "vehicle_where_it_holds",
    "warn_of_unit_slips",
    "warp_verdict",
    "wk_response",
    "wk_state_space",
    "wk_transfer_function",
    "wk_weighting",
]
