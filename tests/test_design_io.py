"""The two outside forms of a design: the JSON file and the URL query (components.page.design).

Both must give back exactly the design (and view) they were made from, bit for bit, and
turn anything else into a `DesignFormatError` with a short, specific message: never another
exception, never a half-read design.
"""

from __future__ import annotations

import dataclasses
import json
import math
import urllib.parse

import pytest

import vehicle_model as vm
from components.page.design import (
    DEFAULT_DESIGN,
    FORMAT_NAME,
    FORMAT_VERSION,
    MAX_FILE_BYTES,
    RATE_FIELDS,
    VEHICLE_FIELDS,
    Design,
    DesignFormatError,
    View,
    design_from_dict,
    design_from_json,
    design_from_query,
    design_to_json,
    design_to_query,
)
from components.page.design_results import full_car_results

MAX_MESSAGE = 400
"""A message shown in the page: it names the problem, it does not echo a hostile file."""

FULL_CAR_PRESETS = [name for name, p in vm.presets.items() if isinstance(p, vm.FullCarPreset)]


def bits(design: Design) -> tuple[str, ...]:
    """Every field as float.hex: equal only if equal bit for bit (-0.0 differs from 0.0)."""
    values = {**dataclasses.asdict(design.vehicle), **dataclasses.asdict(design.rates)}
    return tuple(f"{name}={float(value).hex()}" for name, value in values.items())


def awkward_design() -> Design:
    """Valid values whose decimal forms are long or odd: 1/3, one ulp off, -0.0, subnormal."""
    vehicle = dataclasses.asdict(DEFAULT_DESIGN.vehicle)
    rates = dataclasses.asdict(DEFAULT_DESIGN.rates)
    vehicle.update(
        sprung_mass=math.nextafter(1400.0, math.inf),
        pitch_inertia=2100.0 / 3.0,
        cg_to_front=0.1 + 0.2 + 1.0,
        tire_rate_front=1e5 / 7.0 * 13.0,
        driver_x=5e-324,
        driver_y=-0.0,
    )
    rates.update(
        heave_stiffness=math.pi * 3e4,
        pitch_stiffness=math.nextafter(1.3e5, 0.0),
        heave_pitch_stiffness=-math.e * 1e3,
        roll_warp_damping=1.0 / 3.0,
        heave_absolute_damping=-0.0,
        roll_absolute_damping=123456.78901234567,
    )
    return Design.from_values(vehicle, rates)


DESIGNS = {name: Design.from_preset(vm.presets[name]) for name in FULL_CAR_PRESETS} | {"awkward": awkward_design()}


def design_dict() -> dict:
    """A fresh, valid design file as a dict, to break in one place."""
    return json.loads(design_to_json(DEFAULT_DESIGN))


def expect_format_error(read, *fragments: str) -> str:
    """`read()` raises DesignFormatError (and nothing else) whose message holds every fragment."""
    with pytest.raises(DesignFormatError) as caught:
        read()
    message = str(caught.value)
    for fragment in fragments:
        assert fragment in message, f"{fragment!r} not in {message!r}"
    assert 0 < len(message) <= MAX_MESSAGE, f"message of {len(message)} characters"
    return message


# --- JSON file ---------------------------------------------------------------------------


@pytest.mark.parametrize("name", list(DESIGNS))
def test_json_round_trip_is_exact(name):
    design = DESIGNS[name]
    text = design_to_json(design)
    for form in (text, text.encode("utf-8")):  # an upload arrives as bytes
        loaded = design_from_json(form)
        assert loaded == design
        assert bits(loaded) == bits(design)


def test_json_file_names_its_format_and_every_field():
    data = json.loads(design_to_json(DEFAULT_DESIGN))
    assert data["format"] == FORMAT_NAME
    assert data["version"] == FORMAT_VERSION
    assert tuple(data["vehicle"]) == VEHICLE_FIELDS
    assert tuple(data["modal_rates"]) == RATE_FIELDS
    assert set(data) == {"format", "version", "vehicle", "modal_rates"}


def test_json_accepts_integers_for_numbers():
    data = design_dict()
    data["vehicle"]["sprung_mass"] = 1400
    data["modal_rates"]["heave_stiffness"] = round(DEFAULT_DESIGN.rates.heave_stiffness)
    design = design_from_dict(data)
    assert isinstance(design.vehicle.sprung_mass, float) and isinstance(design.rates.heave_stiffness, float)
    assert design == DEFAULT_DESIGN


def test_json_file_of_exactly_the_size_limit_loads():
    text = design_to_json(DEFAULT_DESIGN)
    padded = text + " " * (MAX_FILE_BYTES - len(text.encode()))
    assert len(padded.encode()) == MAX_FILE_BYTES
    assert design_from_json(padded) == DEFAULT_DESIGN


def _with(path: tuple[str, ...], value):
    def mutate(data):
        target = data
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value
        return data

    return mutate


def _without(path: tuple[str, ...]):
    def mutate(data):
        target = data
        for key in path[:-1]:
            target = target[key]
        del target[path[-1]]
        return data

    return mutate


def _dumped(mutate) -> str:
    return json.dumps(mutate(design_dict()))


def _replaced(old: str, new: str) -> str:
    text = design_to_json(DEFAULT_DESIGN)
    assert old in text
    return text.replace(old, new, 1)


MASS = '"sprung_mass": 1400.0'

BAD_FILES = {
    # not JSON at all
    "empty": ("", ["not valid JSON"]),
    "truncated": (design_to_json(DEFAULT_DESIGN)[:-20], ["not valid JSON"]),
    "python dict": (repr(design_dict()), ["not valid JSON"]),
    "binary": (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", ["not valid JSON"]),
    "bad utf-8": (b'{"format": "\xff\xfe"}', ["not valid JSON"]),
    # JSON, but not a design file
    "array": ("[1, 2, 3]", ["JSON object", "list"]),
    "string": ('"ride-lab-design"', ["JSON object", "str"]),
    "null": ("null", ["JSON object"]),
    "no format": (_dumped(_without(("format",))), ["not a design file", FORMAT_NAME]),
    "wrong format": (_dumped(_with(("format",), "plotly-figure")), ["not a design file", "'plotly-figure'"]),
    # versions
    "newer version": (_dumped(_with(("version",), FORMAT_VERSION + 1)), ["newer release", str(FORMAT_VERSION + 1)]),
    "version 0": (_dumped(_with(("version",), 0)), ["versions start at 1"]),
    "negative version": (_dumped(_with(("version",), -3)), ["-3", "versions start at 1"]),
    "version 1.0": (_dumped(_with(("version",), 1.0)), ["'version'", "whole number"]),
    "version 1.5": (_dumped(_with(("version",), 1.5)), ["'version'", "whole number"]),
    "version string": (_dumped(_with(("version",), "1")), ["'version'", "whole number"]),
    "version true": (_dumped(_with(("version",), True)), ["'version'", "whole number"]),
    "version null": (_dumped(_with(("version",), None)), ["'version'", "whole number"]),
    "no version": (_dumped(_without(("version",))), ["'version'", "whole number"]),
    "huge version": (_replaced('"version": 1', '"version": 1' + "0" * 4000), ["newer release"]),
    "huge negative version": (_replaced('"version": 1', '"version": -1' + "0" * 4000), ["versions start at 1"]),
    # sections and fields
    "extra top-level field": (_dumped(_with(("comment",), "mine")), ["unknown top-level field", "comment"]),
    "no vehicle": (_dumped(_without(("vehicle",))), ["missing 'vehicle'"]),
    "no modal_rates": (_dumped(_without(("modal_rates",))), ["missing 'modal_rates'"]),
    "vehicle is a list": (_dumped(_with(("vehicle",), [1400.0])), ["'vehicle'", "object", "list"]),
    "rates are a number": (_dumped(_with(("modal_rates",), 5)), ["'modal_rates'", "object", "int"]),
    "missing field": (_dumped(_without(("vehicle", "sprung_mass"))), ["missing field", "'vehicle'", "sprung_mass"]),
    "missing rate": (_dumped(_without(("modal_rates", "warp_damping"))), ["missing field", "warp_damping"]),
    "extra field": (_dumped(_with(("vehicle", "colour"), 1.0)), ["unknown field", "'vehicle'", "colour", "allowed"]),
    "misspelt rate": (
        _dumped(_with(("modal_rates", "heave_stifness"), 1.0)),
        ["unknown field", "'modal_rates'", "heave_stifness"],
    ),
    # wrong types
    "bool": (_dumped(_with(("vehicle", "sprung_mass"), True)), ["'vehicle.sprung_mass'", "finite number", "True"]),
    "false rate": (_dumped(_with(("modal_rates", "heave_damping"), False)), ["'modal_rates.heave_damping'", "False"]),
    "string number": (_dumped(_with(("vehicle", "sprung_mass"), "1400")), ["'vehicle.sprung_mass'", "'1400'"]),
    "null number": (_dumped(_with(("modal_rates", "roll_stiffness"), None)), ["'modal_rates.roll_stiffness'", "None"]),
    "list number": (_dumped(_with(("vehicle", "roll_inertia"), [460.0])), ["'vehicle.roll_inertia'"]),
    "object number": (_dumped(_with(("vehicle", "roll_inertia"), {"value": 460.0})), ["'vehicle.roll_inertia'"]),
    # not finite: Python's json reads NaN and Infinity literals, and 1e400 as inf
    "NaN": (_replaced(MASS, '"sprung_mass": NaN'), ["'vehicle.sprung_mass'", "finite", "nan"]),
    "Infinity": (_replaced(MASS, '"sprung_mass": Infinity'), ["'vehicle.sprung_mass'", "finite", "inf"]),
    "-Infinity": (
        _replaced('"heave_absolute_damping": 0.0', '"heave_absolute_damping": -Infinity'),
        ["'modal_rates.heave_absolute_damping'", "finite"],
    ),
    "1e400": (_replaced(MASS, '"sprung_mass": 1e400'), ["'vehicle.sprung_mass'", "finite"]),
    "400-digit integer": (_replaced(MASS, '"sprung_mass": 1' + "0" * 400), ["'vehicle.sprung_mass'", "finite"]),
    "5000-digit integer": (_replaced(MASS, '"sprung_mass": 1' + "0" * 5000), ["not a design file", "digits"]),
    # out of the library's range
    "negative mass": (
        _dumped(_with(("vehicle", "sprung_mass"), -1400.0)),
        ["sprung_mass", "Sprung mass", "out of range"],
    ),
    "zero mass": (_dumped(_with(("vehicle", "unsprung_mass_rear"), 0.0)), ["unsprung_mass_rear", "out of range"]),
    "negative damping": (_dumped(_with(("modal_rates", "roll_damping"), -1.0)), ["roll_damping", "out of range"]),
    "zero stiffness": (_dumped(_with(("modal_rates", "warp_stiffness"), 0.0)), ["warp_stiffness", "out of range"]),
    "driver off the car": (_dumped(_with(("vehicle", "driver_y"), 3.0)), ["driver_y", "outside the track"]),
    "coupling beyond the limit": (
        _dumped(
            _with(
                ("modal_rates", "heave_pitch_stiffness"),
                1.01 * DEFAULT_DESIGN.rates.coupling_limits()["heave_pitch_stiffness"],
            )
        ),
        ["positive definite", "heave-pitch coupling"],
    ),
    "damping coupling beyond the limit": (
        _dumped(
            _with(
                ("modal_rates", "roll_warp_damping"), -2 * DEFAULT_DESIGN.rates.coupling_limits()["roll_warp_damping"]
            )
        ),
        ["positive semi-definite", "roll-warp coupling"],
    ),
    # hostile sizes and shapes
    "too large": (design_to_json(DEFAULT_DESIGN) + " " * MAX_FILE_BYTES, ["too large", str(MAX_FILE_BYTES)]),
    "too large in UTF-8": ('{"format": "' + "é" * (MAX_FILE_BYTES // 2 + 10) + '"}', ["too large"]),
    "deeply nested arrays": ("[" * 40_000 + "]" * 40_000, ["nested far too deeply"]),
    "deeply nested objects": ('{"a":' * 15_000 + "1" + "}" * 15_000, ["nested far too deeply"]),
    "deeply nested field": (
        _replaced(MASS, '"sprung_mass": ' + "[" * 30_000 + "]" * 30_000),
        ["nested far too deeply"],
    ),
    "nested, within the parser's reach": (
        _replaced(MASS, '"sprung_mass": ' + "[" * 300 + "]" * 300),
        ["'vehicle.sprung_mass'"],
    ),
    "huge string": (_dumped(_with(("format",), "x" * 90_000)), ["not a design file"]),
    "thousands of fields": (
        _dumped(lambda data: data | {f"field_{i}": i for i in range(5000)}),
        ["unknown top-level field", "more"],
    ),
}


@pytest.mark.parametrize("case", list(BAD_FILES))
def test_bad_file_gives_a_clear_design_format_error(case):
    text, fragments = BAD_FILES[case]
    expect_format_error(lambda: design_from_json(text), *fragments)


def test_design_format_error_is_a_value_error():
    """Callers that catch ValueError (the upload callback) catch it too."""
    assert issubclass(DesignFormatError, ValueError)


@pytest.mark.parametrize("data", [None, [], "design", 1.5, True])
def test_design_from_dict_refuses_non_objects(data):
    expect_format_error(lambda: design_from_dict(data), "JSON object")


# --- URL query ---------------------------------------------------------------------------

VIEWS = [
    View(),
    View("pitch", "db", True, 0.5, 20.0, "fraction"),
    View("roll", "log", True, 0.01, 1000.0, "N"),
    View("warp", "db", False, 0.123456789012345, 987.6543210987654, "fraction"),
    View("heave", "log", False, 10.0**-0.3, 10.0**1.7, "N"),
]


@pytest.mark.parametrize("name", list(DESIGNS))
@pytest.mark.parametrize("view", VIEWS, ids=lambda v: f"{v.input_mode}-{v.scale}")
def test_query_round_trip_is_exact(name, view):
    design = DESIGNS[name]
    search = design_to_query(design, view)
    assert search.startswith("?")
    loaded, loaded_view = design_from_query(search)
    assert loaded == design and bits(loaded) == bits(design)
    assert loaded_view == view
    assert loaded_view.f_min_hz.hex() == float(view.f_min_hz).hex()
    assert loaded_view.f_max_hz.hex() == float(view.f_max_hz).hex()


def test_a_full_link_does_not_depend_on_the_base_design():
    design, view = DESIGNS["awkward"], VIEWS[1]
    other = Design.from_preset(vm.presets["sedan_decoupled_skyhook"])
    loaded, loaded_view = design_from_query(design_to_query(design, view), base=other)
    assert bits(loaded) == bits(design) and loaded_view == view


def test_query_names_every_field_once():
    query = urllib.parse.parse_qs(design_to_query(DEFAULT_DESIGN, View()).lstrip("?"))
    assert all(len(values) == 1 for values in query.values())
    assert set(VEHICLE_FIELDS) | set(RATE_FIELDS) | {"v"} <= set(query)
    assert query["v"] == [str(FORMAT_VERSION)]


@pytest.mark.parametrize("search", ["", "?", "?v=1"])
def test_an_empty_link_gives_the_base_design_and_default_view(search):
    assert design_from_query(search) == (DEFAULT_DESIGN, View())
    base = DESIGNS["sedan_skyhook"]
    assert design_from_query(search, base=base) == (base, View())


def test_a_partial_link_keeps_the_base_values():
    base = DESIGNS["sedan_skyhook"]
    design, view = design_from_query("?heave_stiffness=50000&driver_y=0.25&input=roll&phase=1", base=base)
    assert design.rates == dataclasses.replace(base.rates, heave_stiffness=50000.0)
    assert design.vehicle == dataclasses.replace(base.vehicle, driver_y=0.25)
    assert view == View(input_mode="roll", show_phase=True)


def test_a_view_only_link_keeps_the_base_design():
    design, view = design_from_query("?scale=db&fmin=0.5&fmax=50&tire=fraction")
    assert design == DEFAULT_DESIGN
    assert view == View(scale="db", f_min_hz=0.5, f_max_hz=50.0, tire_load_unit="fraction")


def test_a_link_reads_percent_encoded_numbers():
    design, _ = design_from_query("?heave_stiffness=1.2e%2B5&driver_x=%2D0.5")
    assert design.rates.heave_stiffness == 1.2e5
    assert design.vehicle.driver_x == -0.5


BAD_LINKS = {
    "unknown key": ("?colour=red", ["unknown link parameter", "colour"]),
    "misspelt field": ("?heave_stifness=5e4", ["unknown link parameter", "heave_stifness"]),
    "repeated field": ("?sprung_mass=1400&sprung_mass=1500", ["sprung_mass", "more than once"]),
    "repeated view key": ("?input=heave&input=roll", ["input", "more than once"]),
    "repeated version": ("?v=1&v=1", ["more than once"]),
    "not a number": ("?sprung_mass=heavy", ["'sprung_mass'", "must be a number", "'heavy'"]),
    "blank number": ("?sprung_mass=", ["'sprung_mass'", "must be a number"]),
    "bare key": ("?sprung_mass", ["'sprung_mass'", "must be a number"]),
    "comma decimal": ("?cg_to_front=1,15", ["'cg_to_front'", "must be a number"]),
    "inf": ("?sprung_mass=inf", ["'sprung_mass'", "finite"]),
    "-Infinity": ("?heave_absolute_damping=-Infinity", ["'heave_absolute_damping'", "finite"]),
    "nan": ("?tire_rate_rear=nan", ["'tire_rate_rear'", "finite"]),
    "overflowing number": ("?sprung_mass=1e999", ["'sprung_mass'", "finite"]),
    "5000 digits": ("?sprung_mass=" + "9" * 5000, ["'sprung_mass'", "finite"]),
    "long garbage": ("?sprung_mass=" + "x" * 5000, ["'sprung_mass'", "must be a number"]),
    "negative mass": ("?sprung_mass=-1400", ["sprung_mass", "out of range"]),
    "zero stiffness": ("?roll_stiffness=0", ["roll_stiffness", "out of range"]),
    "coupling beyond the limit": ("?heave_pitch_stiffness=1e9", ["positive definite", "heave-pitch coupling"]),
    "coupling limit lowered": ("?heave_stiffness=1000", ["positive definite"]),
    "unknown input mode": ("?input=yaw", ["input_mode", "heave, pitch, roll, warp", "'yaw'"]),
    "unknown scale": ("?scale=linear", ["scale", "log, db", "'linear'"]),
    "unknown tire unit": ("?tire=kg", ["tire_load_unit", "'kg'"]),
    "phase yes": ("?phase=yes", ["'phase'", "0 or 1", "'yes'"]),
    "phase true": ("?phase=true", ["'phase'", "0 or 1"]),
    "phase 2": ("?phase=2", ["'phase'", "0 or 1"]),
    "fmin not a number": ("?fmin=low", ["'fmin'", "must be a number"]),
    "fmin zero": ("?fmin=0", ["frequency range"]),
    "fmin negative": ("?fmin=-1", ["frequency range"]),
    "fmin above fmax": ("?fmin=200", ["frequency range", "200"]),
    "fmin equals fmax": ("?fmin=10&fmax=10", ["frequency range"]),
    "fmax too high": ("?fmax=1e4", ["frequency range"]),
    "fmax inf": ("?fmax=inf", ["'fmax'", "finite"]),
    "newer version": ("?v=2", ["version '2'", f"version {FORMAT_VERSION}"]),
    "older version": ("?v=0", ["version '0'"]),
    "version not a whole number": ("?v=1.0", ["version '1.0'"]),
    "version blank": ("?v=", ["version ''"]),
    "hundreds of unknown keys": ("?" + "&".join(f"k{i}=1" for i in range(500)), ["unknown link parameter", "more"]),
}


@pytest.mark.parametrize("case", list(BAD_LINKS))
def test_bad_link_gives_a_clear_design_format_error(case):
    search, fragments = BAD_LINKS[case]
    expect_format_error(lambda: design_from_query(search), *fragments)


@pytest.mark.parametrize("key", ["input", "scale", "tire", "phase", "fmin", "fmax"])
def test_bad_view_value_spoils_an_otherwise_full_link(key):
    query = urllib.parse.parse_qs(design_to_query(DESIGNS["awkward"], View()).lstrip("?"))
    query[key] = ["nonsense"]
    expect_format_error(lambda: design_from_query("?" + urllib.parse.urlencode(query, doseq=True)), "'nonsense'")


def test_view_refuses_bad_values_directly():
    with pytest.raises(DesignFormatError, match="input_mode"):
        View(input_mode="yaw")
    with pytest.raises(DesignFormatError, match="frequency range"):
        View(f_min_hz=100.0, f_max_hz=0.1)


@pytest.mark.parametrize("name, value", [("sprung_mass", 1e308), ("sprung_mass", 1e-300)])
def test_a_design_that_loads_can_be_analysed(name, value):
    data = design_dict()
    data["vehicle"][name] = value
    try:
        design = design_from_dict(data)
    except DesignFormatError:
        return  # refused with a message: fine
    try:
        full_car_results(design, 0.1, 100.0)
    except ValueError as error:  # refused by the model with a message: fine too
        assert "mass" in str(error)
