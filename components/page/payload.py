"""Checks of what reaches the server from the browser.

A value a person can produce (a number typed out of range, an empty number box, an equal
frequency range) is the callbacks' business: they report it in the page and change nothing.
Anything no page of this app sends (a wrong type, a list of the wrong length or ids, an unknown
choice, a store that holds no design, a request body not shaped like the renderer's) is a
hand-made request: `BadRequestPayload`, which `protect` answers with HTTP 400.

The check of an update request's shape rests on this Dash behaviour (run against Dash 4.5.2,
read in the source of 4.0.0; pyproject.toml pins the range, and `tests/test_request_format.py`
fails, naming this module, if an upgrade changes any of it):

- the renderer posts to `_dash-update-component` a JSON object (or, for a callback declared
  with `compress_payload`, its gzip) with the keys `UPDATE_REQUEST_KEYS`: `output` (the key of
  the callback in `app.callback_map`), `outputs` (one `{"id", "property"}`, or a list of them
  for a multi-output callback), `inputs` and `state` (one entry per dependency, a list of
  entries for an ALL or ALLSMALLER pattern) and `changedPropIds`, and `UNREAD_REQUEST_KEYS`,
  which nothing on the server reads; it leaves out `state` for a callback without state;
- `app.callback_map[output]` holds `output` (the callback's `dash.Output`, or a list of them),
  `inputs` and `state` (each dependency's `DashDependency.to_dict()`, whose id is the JSON text
  of a pattern-matching id, with each wildcard written as `Wildcard.to_json()`) and `no_output`;
- an output declared with `allow_duplicate=True` is posted with its property followed by "@"
  and a tag, the same for every such output of one callback and written the same way into the
  callback's key (`output`).
"""

from __future__ import annotations

import json
import math
import re
import zlib
from collections.abc import Iterable
from typing import Any

import dash
import flask
from dash.dependencies import ALL, MATCH, DashDependency, Output, Wildcard

from components.page.design import Design, DesignFormatError, View, design_from_dict

MAX_REQUEST_BYTES = 1_000_000
"""Largest request body: an upload is at most 100 kB, a third more as base64, and an update
request of the full-car callback is a few kB."""


def gunzip_json(data: bytes, max_bytes: int = MAX_REQUEST_BYTES) -> Any:
    """A gzip-compressed JSON request body (the renderer may compress what it posts), inflated
    to at most `max_bytes`, so that a small body cannot unpack into a huge one. ValueError for
    anything else: not gzip, cut short, bytes after the stream, too large, not JSON."""
    decompressor = zlib.decompressobj(zlib.MAX_WBITS | 16)  # gzip header and trailer
    try:
        text = decompressor.decompress(data, max_bytes + 1)
    except zlib.error as error:
        raise ValueError(f"not gzip data ({error})") from None
    if len(text) > max_bytes:
        raise ValueError(f"it inflates to more than {max_bytes} bytes")
    if not decompressor.eof or decompressor.unused_data:
        raise ValueError("the gzip stream is cut short or followed by other bytes")
    return json.loads(text)  # a JSONDecodeError or UnicodeDecodeError is a ValueError


class BadRequestPayload(Exception):
    """A request that no page of this app sends; the message says what is wrong."""


def _type(value: Any) -> str:
    return type(value).__name__


def number_or_empty(name: str, value: Any) -> float | None:
    """A number box's value: a finite number, or None for an empty box. JSON from a browser
    holds no NaN or infinity, and a slider sends no text."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise BadRequestPayload(f"{name} must be a number, got {_type(value)}")
    try:
        finite = math.isfinite(value)
    except OverflowError:  # an integer beyond the float range
        finite = False
    if not finite:
        raise BadRequestPayload(f"{name} must be a finite number")
    return value


def choice(name: str, value: Any, allowed: Iterable[str]) -> str:
    """One of a menu's or radio group's values."""
    allowed = tuple(allowed)
    if not isinstance(value, str) or value not in allowed:
        raise BadRequestPayload(f"{name} must be one of {', '.join(allowed)}")
    return value


def choices(name: str, values: Any, allowed: Iterable[str]) -> tuple[str, ...]:
    """The values of a multi-select (None or a list without repeats) as a tuple."""
    if values is None:
        return ()
    if not isinstance(values, list):
        raise BadRequestPayload(f"{name} must be a list, got {_type(values)}")
    picked = tuple(choice(name, value, allowed) for value in values)
    if len(set(picked)) != len(picked):
        raise BadRequestPayload(f"{name} names a value more than once")
    return picked


def flag(name: str, value: Any) -> bool:
    if value is not None and not isinstance(value, bool):
        raise BadRequestPayload(f"{name} must be true or false, got {_type(value)}")
    return bool(value)


def text(name: str, value: Any) -> str | None:
    if value is not None and not isinstance(value, str):
        raise BadRequestPayload(f"{name} must be text, got {_type(value)}")
    return value


def control_names(kind: str, control_ids: Any, fields: Iterable[str]) -> list[str]:
    """The field names of a pattern-matching group's ids: one id {"type": kind, "name": field}
    for each field, in any order."""
    fields = tuple(fields)
    if not isinstance(control_ids, list):
        raise BadRequestPayload(f"the {kind} controls' ids must be a list, got {_type(control_ids)}")
    names = []
    for control_id in control_ids:
        if not isinstance(control_id, dict) or control_id.keys() != {"type", "name"} or control_id["type"] != kind:
            raise BadRequestPayload(f"not the id of a {kind} control: {control_id!r:.80}")
        names.append(control_id["name"])
    if len(names) != len(fields) or set(names) != set(fields):
        raise BadRequestPayload(f"the {kind} controls must be {', '.join(fields)}, each once")
    return names


def named_values(kind: str, control_ids: Any, values: Any, fields: Iterable[str]) -> dict[str, float | None]:
    """{field: value} of a pattern-matching group of number controls."""
    names = control_names(kind, control_ids, fields)
    if not isinstance(values, list) or len(values) != len(names):
        raise BadRequestPayload(f"the {kind} controls must send {len(names)} values")
    return {name: number_or_empty(f"{kind} {name}", value) for name, value in zip(names, values, strict=True)}


def frequency_range(value: Any, low: float = -2.0, high: float = 3.0) -> tuple[float, float]:
    """The frequency slider's [log10 f_min, log10 f_max], inside the slider's range."""
    if not isinstance(value, list) or len(value) != 2:
        raise BadRequestPayload("the frequency range must be a list of two numbers")
    ends = [number_or_empty("the frequency range", end) for end in value]
    if any(end is None or not low <= end <= high for end in ends):
        raise BadRequestPayload(f"the frequency range must lie in [{low:g}, {high:g}] (log10 Hz)")
    return ends[0], ends[1]


def phase_checked(value: Any) -> bool:
    """The phase checklist: [] or ["phase"] (None before it is first set)."""
    if value is None or value == []:
        return False
    if value == ["phase"]:
        return True
    raise BadRequestPayload('show-phase must be [] or ["phase"]')


def stored_design(name: str, data: Any, *, required: bool = True) -> Design | None:
    """The design a store holds, checked as a design file is (the store is written by the
    server, but a hand-made request may send anything in its place)."""
    if data is None and not required:
        return None
    try:
        return design_from_dict(data)
    except DesignFormatError as error:
        raise BadRequestPayload(f"{name} does not hold a design: {error}") from None


def stored_view(data: Any) -> View | None:
    """A view as `dataclasses.asdict(View)` stores it, or None."""
    if data is None:
        return None
    fields = {"input_mode", "scale", "show_phase", "f_min_hz", "f_max_hz", "tire_load_unit"}
    if not isinstance(data, dict) or data.keys() != fields or not isinstance(data["show_phase"], bool):
        raise BadRequestPayload("the pending view is not a view")
    for key in ("f_min_hz", "f_max_hz"):
        if number_or_empty(key, data[key]) is None:
            raise BadRequestPayload(f"the pending view's {key} must be a number")
    try:
        return View(**data)
    except DesignFormatError as error:
        raise BadRequestPayload(f"the pending view is not a view: {error}") from None


# --- the shape of an update request ---------------------------------------------------------

UPDATE_REQUEST_KEYS = frozenset({"output", "outputs", "inputs", "state", "changedPropIds"})
"""The keys of the body the renderer posts to `_dash-update-component` that this module reads."""

UNREAD_REQUEST_KEYS = frozenset({"parsedChangedPropsIds"})
"""Keys the renderer also posts, which neither Dash's server nor this module reads."""

STREAM_REQUEST_KEYS = frozenset({"streamDownlink", "streamCancel"})
"""Keys of Dash's own stream requests, which it answers itself."""

_WILDCARDS = {wildcard.to_json(): wildcard for wildcard in Wildcard}


def dependency_id(spec_id: str) -> str | dict:
    """The component id of a callback map's dependency (`DashDependency.to_dict()["id"]`): a
    plain id as it is, a pattern-matching id (JSON text) as a dict whose wildcards are Dash's
    `ALL`, `MATCH` and `ALLSMALLER`, as the callback was declared with."""
    if not spec_id.startswith("{"):
        return spec_id
    pattern = json.loads(spec_id)
    return {key: _WILDCARDS.get(json.dumps(value), value) for key, value in pattern.items()}


def _kind(component_id: str | dict) -> str | None:
    """ "list" for an ALL / ALLSMALLER pattern (the renderer sends a list), "one" for MATCH,
    None for a plain id."""
    wild = {v for v in component_id.values() if isinstance(v, Wildcard)} if isinstance(component_id, dict) else set()
    if not wild:
        return None
    return "one" if wild == {MATCH} else "list"


def _matches(pattern: str | dict, component_id: Any) -> bool:
    if not isinstance(pattern, dict):
        return component_id == pattern
    return (
        isinstance(component_id, dict)
        and component_id.keys() == pattern.keys()
        and all(isinstance(v, Wildcard) or component_id[k] == v for k, v in pattern.items())
    )


_DUPLICATE_TAG = re.compile(r"@[^.]+")
"""The tag Dash appends to the property of an `allow_duplicate` output, in a callback's key."""


def _duplicate_tag(callback_key: str) -> str:
    """The "@" tag of the callback's duplicate outputs, read from its key ("" if it has none)."""
    found = _DUPLICATE_TAG.search(callback_key)
    return found.group() if found else ""


def _same_property(dependency: DashDependency, item: dict, tag: str) -> bool:
    """The renderer names an output declared with `allow_duplicate=True` by its property followed
    by the callback's tag, which tells the callbacks writing it apart."""
    expected = dependency.component_property + (tag if dependency.allow_duplicate else "")
    return item.get("property") == expected


def _check_entry(dependency: DashDependency, entry: Any, where: str, expanded: dict, tag: str = "") -> None:
    pattern = dependency.component_id
    kind = _kind(pattern)
    if kind == "list" and not isinstance(entry, list):
        raise BadRequestPayload(f"{where} {dependency} must be a list")
    items = entry if kind == "list" else [entry]
    for item in items:
        if (
            not isinstance(item, dict)
            or not _matches(pattern, item.get("id"))
            or not _same_property(dependency, item, tag)
        ):
            raise BadRequestPayload(f"{where} do not match the callback at {dependency}")
    if kind == "list" and ALL in pattern.values():
        found = [item["id"] for item in items]
        if expanded.setdefault(dependency.component_id_str(), found) != found:
            raise BadRequestPayload(f"{dependency} is expanded to different components in one request")


def check_update_request(body: Any, callback_map: dict) -> None:
    """A body posted to `_dash-update-component` has the shape the renderer gives it: a known
    callback, and its outputs, inputs and state, each matching the callback's dependency (a list
    for an ALL pattern, every ALL pattern expanded to the same components throughout)."""
    if not isinstance(body, dict):
        raise BadRequestPayload("the request body must be a JSON object")
    if STREAM_REQUEST_KEYS & body.keys():
        return  # Dash's own stream requests: it answers them itself
    output = body.get("output")
    if not isinstance(output, str) or output not in callback_map:
        raise BadRequestPayload("no such callback output")
    callback = callback_map[output]
    changed = body.get("changedPropIds", [])
    if not isinstance(changed, list) or not all(isinstance(p, str) for p in changed):
        raise BadRequestPayload("changedPropIds must be a list of strings")
    expanded: dict[str, list] = {}
    for key, make in (("inputs", dash.Input), ("state", dash.State)):
        specs = callback[key]
        entries = body.get(key, [])
        if not isinstance(entries, list) or len(entries) != len(specs):
            raise BadRequestPayload(f"'{key}' must list the callback's {len(specs)} {key}")
        for spec, entry in zip(specs, entries, strict=True):
            _check_entry(make(dependency_id(spec["id"]), spec["property"]), entry, key, expanded)
    if callback["no_output"]:
        return
    declared = callback["output"]  # an Output, or a list of them for a multi-output callback
    outputs = body.get("outputs")
    if isinstance(declared, Output):
        declared, outputs = [declared], [outputs]
    elif not isinstance(outputs, list) or len(outputs) != len(declared):
        raise BadRequestPayload(f"'outputs' must list the callback's {len(declared)} outputs")
    tag = _duplicate_tag(output)
    for dependency, entry in zip(declared, outputs, strict=True):
        _check_entry(dependency, entry, "outputs", expanded, tag)


def protect(app: dash.Dash) -> None:
    """Limit request bodies, check update requests before Dash reads them, and answer
    `BadRequestPayload` (from that check or from a callback) with HTTP 400."""
    server = app.server
    server.config["MAX_CONTENT_LENGTH"] = MAX_REQUEST_BYTES
    update_path = app.config.routes_pathname_prefix + "_dash-update-component"

    @server.before_request
    def _check_update_request():
        request = flask.request
        if request.method != "POST" or request.path != update_path:
            return
        if "gzip" in request.headers.get("Content-Encoding", ""):
            try:
                body = gunzip_json(request.get_data())
            except ValueError as error:
                raise BadRequestPayload(f"the compressed request body cannot be read: {error}") from None
            except RecursionError:
                raise BadRequestPayload("the request body is nested far too deeply") from None
        else:
            try:
                body = request.get_json(silent=True)
            except RecursionError:
                raise BadRequestPayload("the request body is nested far too deeply") from None
        check_update_request(body, app.callback_map)

    @server.errorhandler(BadRequestPayload)
    def _bad_request(error: BadRequestPayload):
        return flask.Response(f"Bad request: {error}", status=400, mimetype="text/plain")
