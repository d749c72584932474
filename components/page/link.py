"""The page link: everything on screen, as a URL query that restores it in a fresh page.

The design and the plots' view are read and written by `design.design_to_query` and
`design.design_from_query`. Beside them the link carries what else the page shows:

    tab, plots          the open tab and the open plot tab of the full car
    overlays            the preset overlays, comma separated
    baseline=1, b.NAME  a pinned baseline: its fields that differ from the design's
    road, speed, coherence, sweep
                        the road tab's class, speed [km/h], left/right coherence and swept rate
    t.NAME              the time tab's settings that differ from its defaults (TimeSettings)
    q.NAME              the quarter car's parameters
    qscale, qphase, qfmin, qfmax, qoverlays, qbaseline=1, qb.NAME
                        the quarter-car tab's own view, overlays and pinned baseline (its
                        parameters that differ from the quarter car's)
    lesson              the open lesson step, from one (lessons/steps.py): a link with it opens
                        that step, with the step's own designs A and B and its view
    present=1           presentation mode (components/page/presentation.py)

Each is optional when read, so that a link made before it existed still opens; a link that
leaves out a field of the design opens with that field at the default design's value and
says so. A bad value raises `DesignFormatError` naming the parameter and what is allowed.
"""

from __future__ import annotations

import dataclasses
import urllib.parse
from dataclasses import dataclass, field

import vehicle_model as vm
from components.full_car.settings import PLOT_TAB_NAMES
from components.lessons.steps import STEP_NUMBERS
from components.page.design import (
    DEFAULT_DESIGN,
    RATE_FIELDS,
    VEHICLE_FIELDS,
    VIEW_KEYS,
    Design,
    DesignFormatError,
    View,
    brief,
    design_from_query,
    design_to_query,
    parse_link_number,
)
from components.page.tabs import PAGE_LINK_KEYS, TAB_IDS, TABS
from components.quarter_car.settings import DEFAULT_QUARTER_CAR, QUARTER_FIELDS
from components.road.settings import DEFAULT_ROAD, make_road
from components.time.settings import DEFAULT_SETTINGS, NUMBER_CONTROLS, SettingError, TimeSettings

BASELINE_PREFIX, QUARTER_PREFIX, QUARTER_BASELINE_PREFIX = "b.", "q.", "qb."
TIME_PREFIX = "t."
QUARTER_VIEW_KEYS = {"qscale": "scale", "qphase": "phase", "qfmin": "fmin", "qfmax": "fmax"}
"""The quarter-car tab's view, by the full car's view keys (`design.VIEW_KEYS`) it reads as."""


@dataclass(frozen=True)
class RoadSettings:
    """The road tab's controls."""

    road_class: str = DEFAULT_ROAD["road_class"]
    speed_kmh: float = DEFAULT_ROAD["speed_kmh"]
    coherence: str = DEFAULT_ROAD["coherence"]
    sweep: str = DEFAULT_ROAD["sweep"]

    def __post_init__(self) -> None:
        object.__setattr__(self, "speed_kmh", float(self.speed_kmh))  # 72 from a slider, 72.0 from a link
        _choice("road", self.road_class, vm.ROAD_CLASSES)
        _choice("coherence", self.coherence, vm.COHERENCE_MODELS)
        _choice("sweep", self.sweep, RATE_FIELDS)
        try:
            make_road(self.road_class, self.speed_kmh, self.coherence)
        except ValueError as error:
            raise DesignFormatError(f"link parameter 'speed': {error}") from None


@dataclass(frozen=True)
class PageState:
    """What a page link restores."""

    design: Design = DEFAULT_DESIGN
    view: View = field(default_factory=View)
    baseline: Design | None = None
    overlays: tuple[str, ...] = ()
    tab: str = TAB_IDS[0]
    plot_tab: str = PLOT_TAB_NAMES[0]
    road: RoadSettings = field(default_factory=RoadSettings)
    quarter_car: vm.QuarterCar = DEFAULT_QUARTER_CAR
    quarter_view: View = field(default_factory=View)
    """The quarter-car tab's scale, phase and band (it has one input, and no tire-load unit)."""
    quarter_baseline: vm.QuarterCar | None = None
    quarter_overlays: tuple[str, ...] = ()
    lesson: int | None = None
    """The open lesson step's number, or None."""
    presenting: bool = False
    """Presentation mode: the page as legible from the back of a room (components/page/presentation.py)."""
    time: TimeSettings = DEFAULT_SETTINGS
    """The time tab's settings."""

    def __post_init__(self) -> None:
        _choice("tab", self.tab, TAB_IDS)
        _choice("plots", self.plot_tab, PLOT_TAB_NAMES)
        lesson = self.lesson
        if lesson is not None and (
            isinstance(lesson, bool) or not isinstance(lesson, int) or lesson not in STEP_NUMBERS
        ):
            allowed = f"{STEP_NUMBERS[0]} to {STEP_NUMBERS[-1]}"
            raise DesignFormatError(f"link parameter 'lesson' must be a step, {allowed}, got {brief(self.lesson)}")


def page_to_query(page: PageState) -> str:
    """The query ('?...') of the page link that restores `page`."""
    pairs = urllib.parse.parse_qsl(design_to_query(page.design, page.view).lstrip("?"))
    pairs += [("tab", page.tab), ("plots", page.plot_tab)]
    if page.overlays:
        pairs.append(("overlays", ",".join(page.overlays)))
    if page.baseline is not None:
        pairs.append(("baseline", "1"))
        pairs += [(BASELINE_PREFIX + name, repr(value)) for name, value in _differences(page.baseline, page.design)]
    road = page.road
    pairs += [("road", road.road_class), ("speed", repr(road.speed_kmh)), ("coherence", road.coherence)]
    pairs.append(("sweep", road.sweep))
    pairs += [(QUARTER_PREFIX + name, repr(value)) for name, value in dataclasses.asdict(page.quarter_car).items()]
    view = dict(urllib.parse.parse_qsl(design_to_query(page.design, page.quarter_view).lstrip("?")))
    pairs += [(key, view[name]) for key, name in QUARTER_VIEW_KEYS.items()]
    if page.quarter_overlays:
        pairs.append(("qoverlays", ",".join(page.quarter_overlays)))
    if page.quarter_baseline is not None:
        pairs.append(("qbaseline", "1"))
        baseline, car = dataclasses.asdict(page.quarter_baseline), dataclasses.asdict(page.quarter_car)
        pairs += [(QUARTER_BASELINE_PREFIX + k, repr(v)) for k, v in baseline.items() if v != car[k]]
    if page.lesson is not None:
        pairs.append(("lesson", str(page.lesson)))
    if page.presenting:
        pairs.append(("present", "1"))
    pairs += time_to_pairs(page.time)
    return "?" + urllib.parse.urlencode(pairs)


def time_to_pairs(settings: TimeSettings) -> list[tuple[str, str]]:
    """The link's t.NAME parameters: the time tab's settings that differ from its defaults."""
    default = DEFAULT_SETTINGS.to_dict()
    return [(TIME_PREFIX + name, _time_text(value)) for name, value in settings.to_dict().items()
            if value != default[name]]  # fmt: skip


def _time_text(value) -> str:
    if isinstance(value, bool):
        return "1" if value else "0"
    return repr(value) if isinstance(value, (int, float)) else str(value)


def time_from_query(search: str) -> TimeSettings:
    """The time tab's settings a link gives (its t.NAME parameters; the rest at their defaults);
    `DesignFormatError` names a bad one."""
    query = urllib.parse.parse_qs(search.lstrip("?"), keep_blank_values=True)
    raw = {key[len(TIME_PREFIX) :]: values[0] for key, values in query.items() if key.startswith(TIME_PREFIX)}
    default = DEFAULT_SETTINGS.to_dict()
    given = {}
    for name, text in raw.items():
        if name not in default:
            raise DesignFormatError(f"unknown time-response link parameter {TIME_PREFIX}{brief(name)}")
        if isinstance(default[name], bool):
            if text not in ("0", "1"):
                raise DesignFormatError(f"link parameter {TIME_PREFIX}{name} must be 0 or 1, got {brief(text)}")
            given[name] = text == "1"
        elif name in NUMBER_CONTROLS or name == "sample_rate_hz":
            number = parse_link_number(TIME_PREFIX + name, text)
            given[name] = int(number) if NUMBER_CONTROLS.get(name) and NUMBER_CONTROLS[name].integer else number
        else:
            given[name] = text
    try:
        return TimeSettings(**given)
    except SettingError as error:
        raise DesignFormatError(f"the link's time-response settings: {error}") from None


def _differences(design: Design, reference: Design) -> list[tuple[str, float]]:
    values = {**dataclasses.asdict(design.vehicle), **dataclasses.asdict(design.rates)}
    others = {**dataclasses.asdict(reference.vehicle), **dataclasses.asdict(reference.rates)}
    return [(name, value) for name, value in values.items() if value != others[name]]


def page_from_query(
    search: str, overlay_names: tuple[str, ...], quarter_overlay_names: tuple[str, ...]
) -> tuple[PageState, list[str]]:
    """The page a link restores, and the design fields the link leaves out (they keep the
    default design's values). `overlay_names` are the presets an overlay may name, and
    `quarter_overlay_names` those of the quarter-car tab."""
    query = urllib.parse.parse_qs(search.lstrip("?"), keep_blank_values=True)
    repeated = sorted(key for key, values in query.items() if len(values) > 1)
    if repeated:
        raise DesignFormatError(f"the link names {', '.join(repeated[:6])} more than once")
    flat = {key: values[0] for key, values in query.items()}
    baseline_values = _prefixed(flat, BASELINE_PREFIX)
    quarter_baseline_values = _prefixed(flat, QUARTER_BASELINE_PREFIX)
    quarter_values = _prefixed(flat, QUARTER_PREFIX)
    _prefixed(flat, TIME_PREFIX)  # read by time_from_query, for the time tab
    page_keys = PAGE_LINK_KEYS + tuple(key for tab in TABS for key in tab.link_keys if not key.endswith("."))
    page = {key: flat.pop(key) for key in page_keys if key in flat}
    design, view = design_from_query("?" + urllib.parse.urlencode(flat))
    given = set(flat) - set(VIEW_KEYS) - {"v"}
    missing = [name for name in (*VEHICLE_FIELDS, *RATE_FIELDS) if name not in given] if given else []

    tab, plot_tab = page.get("tab", TAB_IDS[0]), page.get("plots", PLOT_TAB_NAMES[0])
    overlays = _names(page, "overlays", overlay_names)
    baseline = None
    if _pinned(page, "baseline", BASELINE_PREFIX, baseline_values):
        baseline = _changed_design("baseline", design, baseline_values)
    road = RoadSettings(
        road_class=page.get("road", DEFAULT_ROAD["road_class"]),
        speed_kmh=parse_link_number("speed", page["speed"]) if "speed" in page else DEFAULT_ROAD["speed_kmh"],
        coherence=page.get("coherence", DEFAULT_ROAD["coherence"]),
        sweep=page.get("sweep", DEFAULT_ROAD["sweep"]),
    )
    quarter_car = _changed_quarter_car("quarter car", DEFAULT_QUARTER_CAR, QUARTER_PREFIX, quarter_values)
    _, quarter_view = design_from_query(
        "?" + urllib.parse.urlencode({name: page[key] for key, name in QUARTER_VIEW_KEYS.items() if key in page})
    )
    quarter_overlays = _names(page, "qoverlays", quarter_overlay_names)
    quarter_baseline = None
    if _pinned(page, "qbaseline", QUARTER_BASELINE_PREFIX, quarter_baseline_values):
        quarter_baseline = _changed_quarter_car(
            "quarter-car baseline", quarter_car, QUARTER_BASELINE_PREFIX, quarter_baseline_values
        )
    if page.get("present") not in (None, "1"):
        raise DesignFormatError(f"link parameter 'present' must be 1 (presentation mode), got {brief(page['present'])}")
    state = PageState(
        design,
        view,
        baseline,
        overlays,
        tab,
        plot_tab,
        road,
        quarter_car,
        quarter_view,
        quarter_baseline,
        quarter_overlays,
        _lesson(page),
        presenting=page.get("present") == "1",
        time=time_from_query(search),
    )
    try:  # a link gives only settings the time tab can run, as the page writes them (link_callbacks.write_link)
        state.time.run_spec(design.vehicle)
    except SettingError as error:
        raise DesignFormatError(f"the link's time-response settings: {error}") from None
    return state, missing


def _lesson(page: dict[str, str]) -> int | None:
    """The link's lesson step number, or None; `PageState` checks it is a step."""
    text = page.get("lesson")
    if text is None:
        return None
    if not text.isdigit():
        raise DesignFormatError(f"link parameter 'lesson' must be a step number, got {brief(text)}")
    return int(text)


def _names(page: dict[str, str], key: str, allowed: tuple[str, ...]) -> tuple[str, ...]:
    """The comma-separated names of link parameter `key`, each one of `allowed`."""
    names = tuple(name for name in page.get(key, "").split(",") if name)
    for name in names:
        _choice(key, name, allowed)
    return names


def _pinned(page: dict[str, str], key: str, prefix: str, values: dict[str, str]) -> bool:
    """Whether link parameter `key` says a baseline is pinned (`key=1`); the baseline's own
    values (`prefix`NAME) without it are an error."""
    if page.get(key) not in (None, "1"):
        raise DesignFormatError(f"link parameter {key!r} must be 1 (a baseline is pinned), got {brief(page[key])}")
    if page.get(key) is None and values:
        raise DesignFormatError(f"the link gives baseline values ({prefix}…) but no '{key}=1'")
    return page.get(key) == "1"


def _prefixed(flat: dict[str, str], prefix: str) -> dict[str, str]:
    """The link's parameters PREFIX.NAME, taken out of `flat`, by NAME."""
    return {key[len(prefix) :]: flat.pop(key) for key in list(flat) if key.startswith(prefix)}


def _changed_quarter_car(what: str, car: vm.QuarterCar, prefix: str, raw: dict[str, str]) -> vm.QuarterCar:
    unknown = sorted(set(raw) - set(QUARTER_FIELDS))
    if unknown:
        raise DesignFormatError(f"unknown {what} parameter(s) {prefix}{(', ' + prefix).join(unknown[:6])}")
    values = dataclasses.asdict(car)
    values.update({name: parse_link_number(prefix + name, text) for name, text in raw.items()})
    try:
        return vm.QuarterCar(**values)
    except ValueError as error:
        raise DesignFormatError(f"the link's {what}: {error}") from None


def _choice(key: str, value: str, allowed: tuple[str, ...]) -> str:
    if value not in allowed:
        raise DesignFormatError(f"link parameter {key!r} must be one of {', '.join(allowed)}, got {brief(value)}")
    return value


def _changed_design(section: str, design: Design, raw: dict[str, str]) -> Design:
    unknown = sorted(set(raw) - set(VEHICLE_FIELDS) - set(RATE_FIELDS))
    if unknown:
        raise DesignFormatError(f"unknown {section} parameter(s) b.{', b.'.join(unknown[:6])}")
    vehicle, rates = dataclasses.asdict(design.vehicle), dataclasses.asdict(design.rates)
    for name, text in raw.items():
        (vehicle if name in VEHICLE_FIELDS else rates)[name] = parse_link_number(BASELINE_PREFIX + name, text)
    try:
        return Design.from_values(vehicle, rates)
    except ValueError as error:
        raise DesignFormatError(f"the link's {section}: {error}") from None
