"""Every component id of the app, in one place.

Controls built from parameter metadata use pattern-matching ids {"type": TYPE, "name": FIELD},
so that one callback serves every slider of a kind.
"""

from __future__ import annotations

# Pattern-matching control types, one per parameter dataclass.
RATE = "rate"  # vehicle_model.ModalRates fields
VEHICLE = "vehicle"  # vehicle_model.Vehicle fields
CONVENTIONAL = "conventional"  # vehicle_model.ConventionalSuspension fields
QUARTER = "quarter"  # vehicle_model.QuarterCar fields
ROAD = "road"  # the road view's number controls (components/road/settings.py ROAD_SPEED_SPEC)
FIGURE = "figure"  # full-car Bode figures, by group name


def control(kind: str, name) -> dict:
    """The id of the control for field `name` of parameter kind `kind` (or a wildcard, ALL or
    MATCH, for a pattern over every field)."""
    return {"type": kind, "name": name}


def box(kind: str, name) -> dict:
    """The number box beside the slider of field `name` of kind `kind`: what a person types."""
    return {"type": box_type(kind), "name": name}


def box_type(kind: str) -> str:
    return f"{kind}-box"


def box_message(kind: str, name) -> dict:
    """Where a typed value that cannot be applied is explained, under its box."""
    return {"type": f"{kind}-box-message", "name": name}


def figure(group: str) -> dict[str, str]:
    return {"type": FIGURE, "name": group}


def plot_tab(name: str) -> str:
    return f"plot-tab-{name}"


PLOT_TABS = "plot-tabs"


# Stores: what each holds, who writes and who reads it is in docs/data-flow.md.
DESIGN = "design-store"  # the current full-car design, as design_to_dict gives it
DRAWN_DESIGN = "drawn-design-store"  # the design store, passed on once its plots are drawn
LIVE_MODEL = "live-model-store"  # what the page needs to draw a rate move itself (components/full_car/live.py)
SERVER_DRAW = "server-draw-store"  # written by the page to hand a rate move it cannot draw to the server
PAGE_DRAWN = "page-drawn-store"  # written by the page once the rate sliders rest, to hand what it drew to Dash
DRAWN_FIGURES = "drawn-figures-store"  # the figures_key of the whole figures shown (components/full_car/live.py)
BASELINE = "baseline-store"  # the pinned baseline design, or None
PENDING_DESIGN = "pending-design-store"  # a design to load into the controls, with its source
URL_APPLIED = "url-applied-store"  # True once the page URL has been read
ADDRESS_QUERY = "address-query-store"  # the query the address bar should show
PAGE_RULES = "page-rules-store"  # the rules the page's scripts follow, as data (components/page/rules.py)

# View controls
INPUT_MODE = "input-mode"
SCALE = "magnitude-scale"
SHOW_PHASE = "show-phase"
FREQ_RANGE = "freq-range"
TIRE_LOAD_UNIT = "tire-load-unit"
OVERLAYS = "preset-overlays"
EXPORT_FORMAT = "export-format"

# Actions
PRESET = "preset-menu"
RESET = "reset-button"
PIN_BASELINE = "pin-baseline-button"
CLEAR_BASELINE = "clear-baseline-button"
UPLOAD = "design-upload"
UPLOAD_ACCEPTED = "design-upload-accepted"  # an upload within the size limit (components/page/upload.py)
DOWNLOAD_CSV_BUTTON = "download-csv-button"
DOWNLOAD_JSON_BUTTON = "download-json-button"
DOWNLOAD_REPORT_BUTTON = "download-report-button"
DOWNLOAD_CSV = "download-csv"
DOWNLOAD_JSON = "download-json"
DOWNLOAD_REPORT = "download-report"
URL = "url"
SHARE_LINK = "share-link"

# Read-outs
LOAD_MESSAGE = "load-message"
DESIGN_STATUS = "design-status"
DERIVED = "derived-quantities"
CONVENTIONAL_EQUIVALENT = "conventional-equivalent"
MODES_TABLE = "modes-table"
BASELINE_SUMMARY = "baseline-summary"

# Quarter car view
TABS = "view-tabs"
QUARTER_PRESET = "quarter-preset-menu"
QUARTER_PRESET_NOTE = "quarter-preset-note"  # says when the car drawn is none of the presets
QUARTER_FIGURE = "quarter-figure"
QUARTER_MODES = "quarter-modes-table"
QUARTER_OVERLAYS = "quarter-overlays"
QUARTER_BASELINE = "quarter-baseline-store"  # the pinned quarter car (QuarterCar fields), or None
QUARTER_SCALE = "quarter-magnitude-scale"
QUARTER_SHOW_PHASE = "quarter-show-phase"
QUARTER_FREQ_RANGE = "quarter-freq-range"
QUARTER_PIN_BASELINE = "quarter-pin-baseline-button"
QUARTER_CLEAR_BASELINE = "quarter-clear-baseline-button"
QUARTER_BASELINE_NOTE = "quarter-baseline-note"
QUARTER_DOWNLOAD_CSV_BUTTON = "quarter-download-csv-button"
QUARTER_DOWNLOAD_CSV = "quarter-download-csv"

FULL_CAR_ACTIONS = (
    PRESET,
    RESET,
    PIN_BASELINE,
    CLEAR_BASELINE,
    OVERLAYS,
    DOWNLOAD_CSV_BUTTON,
    DOWNLOAD_JSON_BUTTON,
    UPLOAD,
)
"""The action bar's controls that act on the full car: hidden while the quarter-car tab is open."""

# Road and comfort view
ROAD_CLASS = "road-class"
ROAD_SPEED = control(ROAD, "speed_kmh")  # a slider row (components/road/layout.py ROAD_SPEED_SPEC)
ROAD_COHERENCE = "road-coherence"
ROAD_SCORECARD = "road-scorecard"
ROAD_SPECTRA = "road-spectra-figure"
ROAD_STATUS = "road-status"
ROAD_DESIGN = "road-design-store"  # the design, passed on only while the road tab is open
TRADEOFF_PARAMETER = "tradeoff-parameter"
TRADEOFF_FIGURE = "tradeoff-figure"

# Lessons (components/lessons/bar.py, the steps in components/lessons/steps.py)
LESSON_MENU = "lesson-menu"  # the open step's number (from one), or None
LESSON_PREV = "lesson-previous-button"
LESSON_NEXT = "lesson-next-button"
LESSON_FLIP = "lesson-flip-button"
LESSON_TEXT = "lesson-text"
LESSON_VERDICT = "lesson-verdict"
LESSON_SEARCH = "lesson-search-button"  # look for a change of the car under which the claim holds
LESSON_SEARCH_MESSAGE = "lesson-search-message"
LESSON_DESIGN = "lesson-design-store"  # the drawn design, passed on only while a step is open
LESSON_FLIPPED = "lesson-flipped-store"  # True while Flip shows the step's B as the current design
LESSON_VERDICT_STATUS = "lesson-verdict-status"  # "computing" while a verdict is worked out
# Animated mode shapes (components/modes/animation.py, modes/callbacks.py)
MODE_CHOICE = "mode-choice-store"  # the full-car mode clicked in the modes table: {mode, at}, or None
MODE_DESIGN = "mode-design-store"  # the drawn design, passed on only while a mode is animated
MODE_FIGURE = "mode-figure"
MODE_CAPTION = "mode-caption"
MODE_PLAYER = "mode-player-store"  # the title of the animation the page last started playing
QUARTER_MODE_CHOICE = "quarter-mode-choice-store"  # the quarter-car mode clicked: {mode, at}, or None
QUARTER_MODE_FIGURE = "quarter-mode-figure"
QUARTER_MODE_CAPTION = "quarter-mode-caption"
QUARTER_MODE_PLAYER = "quarter-mode-player-store"

# Slides (components/page/slides.py, assets/slides.js)
SLIDES_BUTTON = "slides-button"  # every plot of the open tab, as slides, in one zip
EXPORT_REQUEST = "export-request-store"  # a camera click's request for the design's name: {graph, at}
EXPORT_READY = "export-ready-store"  # what the page makes slides of (slides.prepare_slide_deck, name_slide)
EXPORT_DONE = "export-done-store"  # the files the page last downloaded, or an error

# Presentation mode (components/page/presentation.py)
PAGE = "page"  # the page's outer element: its class says whether the page presents
PRESENTATION = "presentation-switch"
ROAD_CONTROL_COMPARISON = (
    "road-control-comparison"  # active / semi-active / passive drives (road/control_comparison.py)
)
ROAD_CONTROL_COMPARISON_STATUS = "road-control-comparison-status"

# Optimise panel of the road tab (components/road/optimise_panel.py, road/optimise_callbacks.py)
OPTIMISE_OBJECTIVE = "optimise-objective"
OPTIMISE_LIMIT = "optimise-limit"  # pattern type: one limit box per metric of vm.DESIGN_METRICS
OPTIMISE_FREE_RATES = "optimise-free-rates"
OPTIMISE_ITERATIONS = "optimise-iterations"
OPTIMISE_RUN = "optimise-run-button"
OPTIMISE_CANCEL = "optimise-cancel-button"
OPTIMISE_PROGRESS = "optimise-progress"
OPTIMISE_PROGRESS_TEXT = "optimise-progress-text"
OPTIMISE_REPORT = "optimise-report"

# Pareto panel of the road tab (components/road/pareto_panel.py, road/explore_callbacks.py)
PARETO_X = "pareto-x-metric"
PARETO_Y = "pareto-y-metric"
PARETO_POINTS = "pareto-points"
PARETO_RUN = "pareto-run-button"
PARETO_CANCEL = "pareto-cancel-button"
PARETO_PROGRESS = "pareto-progress-text"
PARETO_REPORT = "pareto-report"
PARETO_STORE = "pareto-store"  # the last front computed (pareto_view.front_to_store)
PARETO_FIGURE = "pareto-figure"

# Sweep view of the road tab (components/road/sweep_panel.py, road/explore_callbacks.py)
SWEEP_X = "sweep-x-metric"
SWEEP_Y = "sweep-y-metric"
SWEEP_COLOR = "sweep-color-metric"
SWEEP_DESIGNS = "sweep-designs"
SWEEP_RUN = "sweep-run-button"
SWEEP_CANCEL = "sweep-cancel-button"
SWEEP_PROGRESS = "sweep-progress-text"
SWEEP_REPORT = "sweep-report"
SWEEP_STORE = "sweep-store"  # the last sweep computed (sweep_view.sweep_to_store)
SWEEP_FIGURE = "sweep-figure"
SWEEP_SELECTION = "sweep-selection"
# Time response view (components/time/tab.py)
TIME = "time"  # the tab's settings, by TimeSettings field (components/time/settings.py)
TIME_DESIGN = "time-design-store"  # the drawn design, passed on only while the time tab is open
TIME_FRAMES = "time-frames-store"  # the car picture's frames for the player (assets/time_player.js)
TIME_SEMI_REQUEST = "time-semi-request-store"  # a semi-active run to compute and draw, or None
TIME_PLAYER = "time-player-store"  # the player's state as last commanded: {playing, speed}
TIME_DRAWN = "time-drawn-store"  # a record of each time figure as last sent (components/time/figure_patches.py)
TIME_STATUS = "time-status"
TIME_PROGRESS = "time-progress"
TIME_METRICS = "time-metrics"
TIME_CAR = "time-car-figure"
TIME_PLAY = "time-play-button"
TIME_PAUSE = "time-pause-button"
TIME_SCRUB = "time-scrub"
TIME_CLOCK = "time-clock"
TIME_PLAYBACK = "time-playback-speed"
TIME_ANIMATED = "time-animated-run"
TIME_EXAGGERATION = "time-exaggeration"
TIME_DOWNLOAD_CSV_BUTTON = "time-download-csv-button"
TIME_DOWNLOAD_CSV = "time-download-csv"
TIME_FIGURE = "time-figure"  # the tab's plots, by name (components/time/figures.py)


def time_figure(name: str) -> dict[str, str]:
    return {"type": TIME_FIGURE, "name": name}


def time_group(title: str) -> str:
    """A box of the time tab's settings, by its title."""
    return "time-group-" + "".join(c if c.isalnum() else "-" for c in title.lower())
