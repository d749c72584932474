"""A full-car design as the app keeps it, and its two outside forms: a JSON file and a URL query.

A design is a `Vehicle` and the `ModalRates` of its suspension. Anything read from outside
(an uploaded file, a hand-edited link) is checked whole before it is used: a bad one raises
`DesignFormatError` naming what is wrong and what is allowed, and nothing is changed.
"""

from __future__ import annotations

import dataclasses
import json
import math
import reprlib
import urllib.parse
from dataclasses import dataclass
from typing import Any

import vehicle_model as vm

FORMAT_NAME = "ride-lab-design"
FORMAT_VERSION = 1
MAX_FILE_BYTES = 100_000
TAB_SECTIONS = ("time_response",)
"""Top-level sections of a design file that a tab reads for itself (the time tab's event and
control, components/time/tab.py); the design ignores them."""
"""A design file is well under 2 kB; anything far larger is not one."""

VEHICLE_FIELDS = tuple(spec.name for spec in vm.parameter_specs(vm.Vehicle))
RATE_FIELDS = tuple(spec.name for spec in vm.parameter_specs(vm.ModalRates))


class DesignFormatError(ValueError):
    """A design file or link that cannot be read; the message says why."""


_SHORT = reprlib.Repr()
_SHORT.maxstring = _SHORT.maxother = _SHORT.maxlong = 40
_SHORT.maxlevel = 2


def brief(value: Any) -> str:
    """A repr short enough for a message in the page, however large the value read from outside."""
    try:
        return _SHORT.repr(value)
    except ValueError:  # an int too long for repr (sys.get_int_max_str_digits)
        return f"<{type(value).__name__}>"


def _names(names: list[str], limit: int = 6) -> str:
    """The first few names, each cut short, and how many more: a hostile file may hold thousands."""
    shown = [name if len(name) <= 40 else name[:37] + "..." for name in names[:limit]]
    more = f" and {len(names) - limit} more" if len(names) > limit else ""
    return ", ".join(shown) + more


@dataclass(frozen=True)
class Design:
    """A vehicle and the modal rates of its suspension; hashable, so results can be cached."""

    vehicle: vm.Vehicle
    rates: vm.ModalRates

    @property
    def suspension(self) -> vm.Suspension:
        return self.rates.to_suspension()

    @classmethod
    def from_preset(cls, preset: vm.FullCarPreset) -> Design:
        """The preset with its modal rates rounded to 7 significant digits: the conversion from
        corner rates leaves float noise (93999.99999999999) that would only clutter the controls."""
        rates = preset.suspension.to_modal_rates()
        rounded = {name: float(f"{value:.7g}") for name, value in dataclasses.asdict(rates).items()}
        return cls(preset.vehicle, vm.ModalRates(**rounded))

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": FORMAT_NAME,
            "version": FORMAT_VERSION,
            "vehicle": dataclasses.asdict(self.vehicle),
            "modal_rates": dataclasses.asdict(self.rates),
        }

    @classmethod
    def from_values(cls, vehicle: dict[str, Any], rates: dict[str, Any]) -> Design:
        """Build from field values; `ValueError` from the library names a bad one."""
        return cls(vm.Vehicle(**vehicle), vm.ModalRates(**rates))


DEFAULT_PRESET = "sedan"
DEFAULT_DESIGN = Design.from_preset(vm.presets[DEFAULT_PRESET])


def _check_fields(section: str, given: Any, allowed: tuple[str, ...], *, partial: bool = False) -> dict[str, float]:
    if not isinstance(given, dict):
        raise DesignFormatError(f"'{section}' must be an object of named numbers, got {type(given).__name__}")
    unknown = sorted(set(given) - set(allowed))
    if unknown:
        raise DesignFormatError(f"unknown field(s) in '{section}': {_names(unknown)}; allowed: {', '.join(allowed)}")
    missing = [name for name in allowed if name not in given]
    if missing and not partial:
        raise DesignFormatError(f"missing field(s) in '{section}': {', '.join(missing)}")
    values = {}
    for name, value in given.items():
        try:
            number = float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else math.nan
        except OverflowError:  # an integer literal beyond the float range
            number = math.inf
        if not math.isfinite(number):
            raise DesignFormatError(f"'{section}.{name}' must be a finite number, got {brief(value)}")
        values[name] = number
    return values


def design_from_dict(data: Any) -> Design:
    """Read a design from the dict form of a design file; `DesignFormatError` if it is not one."""
    if not isinstance(data, dict):
        raise DesignFormatError(f"a design file holds a JSON object, got {type(data).__name__}")
    if data.get("format") != FORMAT_NAME:
        raise DesignFormatError(f"not a design file: 'format' must be {FORMAT_NAME!r}, got {brief(data.get('format'))}")
    version = data.get("version")
    if isinstance(version, bool) or not isinstance(version, int):
        raise DesignFormatError(f"'version' must be a whole number, got {brief(version)}")
    if version > FORMAT_VERSION:
        raise DesignFormatError(
            f"this design file is format version {brief(version)}, made by a newer release; this app reads "
            f"versions up to {FORMAT_VERSION}"
        )
    if version < 1:
        raise DesignFormatError(f"'version' {brief(version)} does not exist: versions start at 1")
    unknown = sorted(set(data) - {"format", "version", "vehicle", "modal_rates", *TAB_SECTIONS})
    if unknown:
        raise DesignFormatError(f"unknown top-level field(s): {_names(unknown)}")
    for section in ("vehicle", "modal_rates"):
        if section not in data:
            raise DesignFormatError(f"missing '{section}'")
    vehicle = _check_fields("vehicle", data["vehicle"], VEHICLE_FIELDS)
    rates = _check_fields("modal_rates", data["modal_rates"], RATE_FIELDS)
    try:
        return Design.from_values(vehicle, rates)
    except ValueError as error:
        raise DesignFormatError(str(error)) from None


def design_to_json(design: Design) -> str:
    return json.dumps(design.to_dict(), indent=2)


def design_from_json(text: str | bytes) -> Design:
    """Parse a design file's text; `DesignFormatError` for anything but a valid design."""
    size = len(text.encode("utf-8", "surrogatepass")) if isinstance(text, str) else len(text)
    if size > MAX_FILE_BYTES:
        raise DesignFormatError(f"file too large ({size} bytes): a design file is at most {MAX_FILE_BYTES} bytes")
    try:
        data = json.loads(text)
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise DesignFormatError(f"not valid JSON: {error}") from None
    except RecursionError:
        raise DesignFormatError("not a design file: the JSON is nested far too deeply") from None
    except ValueError:  # an integer literal beyond sys.get_int_max_str_digits()
        raise DesignFormatError("not a design file: it holds a number with thousands of digits") from None
    return design_from_dict(data)


@dataclass(frozen=True)
class View:
    """What the plots show, which a shared link carries along with the design."""

    input_mode: str = "heave"
    scale: str = "log"  # "log" (|H| on a log axis) or "db"
    show_phase: bool = False
    f_min_hz: float = 0.1
    f_max_hz: float = 100.0
    tire_load_unit: str = "N"  # "N" or "fraction" of the static load

    def __post_init__(self) -> None:
        choices = {"input_mode": vm.MODAL_NAMES, "scale": ("log", "db"), "tire_load_unit": ("N", "fraction")}
        for name, allowed in choices.items():
            if getattr(self, name) not in allowed:
                raise DesignFormatError(f"{name} must be one of {', '.join(allowed)}, got {brief(getattr(self, name))}")
        if not (0.01 <= self.f_min_hz < self.f_max_hz <= 1000.0):
            raise DesignFormatError(
                f"the frequency range must satisfy 0.01 <= f_min < f_max <= 1000 Hz, "
                f"got {self.f_min_hz:g} to {self.f_max_hz:g}"
            )


VIEW_KEYS = {"input": "input_mode", "scale": "scale", "phase": "show_phase", "fmin": "f_min_hz", "fmax": "f_max_hz"}
VIEW_KEYS["tire"] = "tire_load_unit"


def design_to_query(design: Design, view: View) -> str:
    """A URL query string ('?...') that reproduces the design and the view exactly."""
    pairs: list[tuple[str, str]] = [("v", str(FORMAT_VERSION))]
    pairs += [(name, repr(value)) for name, value in dataclasses.asdict(design.vehicle).items()]
    pairs += [(name, repr(value)) for name, value in dataclasses.asdict(design.rates).items()]
    for key, name in VIEW_KEYS.items():
        value = getattr(view, name)
        pairs.append((key, ("1" if value else "0") if isinstance(value, bool) else str(value)))
    return "?" + urllib.parse.urlencode(pairs)


def design_from_query(search: str, base: Design = DEFAULT_DESIGN) -> tuple[Design, View]:
    """Read a design and view from a URL query; fields it leaves out keep `base`'s values,
    so a hand-made link may name only what it changes. `DesignFormatError` if any part is bad."""
    query = urllib.parse.parse_qs(search.lstrip("?"), keep_blank_values=True, strict_parsing=False)
    repeated = sorted(key for key, values in query.items() if len(values) > 1)
    if repeated:
        raise DesignFormatError(f"the link names {_names(repeated)} more than once")
    flat = {key: values[0] for key, values in query.items()}
    version = flat.pop("v", str(FORMAT_VERSION))
    if version != str(FORMAT_VERSION):
        raise DesignFormatError(f"the link is format version {brief(version)}; this app reads version {FORMAT_VERSION}")
    view_values: dict[str, Any] = {}
    for key in list(flat):
        if key in VIEW_KEYS:
            raw = flat.pop(key)
            name = VIEW_KEYS[key]
            if name == "show_phase":
                if raw not in ("0", "1"):
                    raise DesignFormatError(f"link parameter 'phase' must be 0 or 1, got {brief(raw)}")
                view_values[name] = raw == "1"
            elif name in ("f_min_hz", "f_max_hz"):
                view_values[name] = parse_link_number(key, raw)
            else:
                view_values[name] = raw
    unknown = sorted(set(flat) - set(VEHICLE_FIELDS) - set(RATE_FIELDS))
    if unknown:
        raise DesignFormatError(f"unknown link parameter(s): {_names(unknown)}")
    vehicle = dataclasses.asdict(base.vehicle)
    rates = dataclasses.asdict(base.rates)
    for key, raw in flat.items():
        (vehicle if key in VEHICLE_FIELDS else rates)[key] = parse_link_number(key, raw)
    try:
        design = Design.from_values(vehicle, rates)
    except ValueError as error:
        raise DesignFormatError(str(error)) from None
    return design, View(**view_values)


def parse_link_number(key: str, raw: str) -> float:
    try:
        value = float(raw)
    except ValueError:
        raise DesignFormatError(f"link parameter {key!r} must be a number, got {brief(raw)}") from None
    if not math.isfinite(value):
        raise DesignFormatError(f"link parameter {key!r} must be finite, got {brief(raw)}")
    return value
