"""What the page holds of the time tab's figures, and the smallest update from it to new ones.

A design change mostly moves the curves: the event, the runs drawn, the marks and the titles
stay. Such a redraw goes as a `dash.Patch` of the traces whose numbers changed and of the
axis ranges that moved, which dcc.Graph draws with its `animate` (Plotly.animate: the traces
and the moved axes only, not the whole figure from its layout up). Anything else goes as the
whole figure. The record of each figure as last sent is the page's `TIME_DRAWN` store, so the
figure Dash holds after a patch is exactly the whole figure the server built.
"""

from __future__ import annotations

import hashlib
import json
from typing import Any

from dash import Patch, no_update

from components.page import payload

ARRAYS = ("x", "y")
"""A trace's numbers: patched on their own, the rest of the trace is the figure's skeleton."""


def _digest(value: Any) -> str:
    text = json.dumps(value, sort_keys=True, separators=(",", ":"))
    return hashlib.blake2b(text.encode(), digest_size=10).hexdigest()


def _is_axis(key: str) -> bool:
    return key.startswith(("xaxis", "yaxis"))


def record(figure: dict) -> dict:
    """What identifies `figure` as drawn: a digest of everything but its traces' numbers and its
    axes' ranges (`skeleton`), a digest of each trace's x and y (`arrays`), and the ranges."""
    layout = figure["layout"]
    ranges = {key: axis["range"] for key, axis in layout.items() if _is_axis(key) and "range" in axis}
    skeleton = {
        "data": [
            {
                **{key: value for key, value in trace.items() if key not in ARRAYS},
                "arrays": [a in trace for a in ARRAYS],
            }
            for trace in figure["data"]
        ],
        # Whether an axis has a range is the skeleton's (an autoranged axis cannot be patched).
        "layout": {key: {**value, "range": True} if key in ranges else value for key, value in layout.items()},
    }
    return {
        "skeleton": _digest(skeleton),
        "arrays": [[_digest(trace.get(name)) for name in ARRAYS] for trace in figure["data"]],
        "ranges": ranges,
    }


def _checked(drawn: Any, name: str) -> dict:
    """A record from the page (None: nothing drawn); `BadRequestPayload` for one this page never sends."""
    if (
        not isinstance(drawn, dict)
        or set(drawn) != {"skeleton", "arrays", "ranges"}
        or not isinstance(drawn["skeleton"], str)
        or not isinstance(drawn["arrays"], list)
        or not all(isinstance(a, list) and all(isinstance(d, str) for d in a) for a in drawn["arrays"])
        or not isinstance(drawn["ranges"], dict)
    ):
        raise payload.BadRequestPayload(f"time-drawn-store {name} is not a record of this page")
    return drawn


def held_ranges(drawn: Any) -> dict[str, dict[str, list[float]]]:
    """The axis ranges drawn, by figure, from the page's `TIME_DRAWN` store (None: none drawn);
    `BadRequestPayload` for a store this page never writes."""
    if drawn is None:
        return {}
    if not isinstance(drawn, dict):
        raise payload.BadRequestPayload("time-drawn-store is not a record of this page")
    held = {}
    for name, record_ in drawn.items():
        ranges = _checked(record_, str(name))["ranges"]
        for axis, axis_range in ranges.items():
            if not (
                isinstance(axis_range, list)
                and len(axis_range) == 2
                and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in axis_range)
                and axis_range[0] < axis_range[1]
            ):
                raise payload.BadRequestPayload(f"time-drawn-store {name} {axis} is not a range")
        held[str(name)] = ranges
    return held


def update(figure: dict, drawn: Any, name: str = "figure") -> tuple[Any, Any, dict]:
    """(what to send, dcc.Graph's `animate`, the new record) to show `figure` where the page
    holds the figure of record `drawn`: a patch drawn by animate if only numbers and ranges
    changed (`no_update` for both if none did), else the whole figure, drawn anew."""
    new = record(figure)
    drawn = None if drawn is None else _checked(drawn, name)
    if drawn is None or drawn["skeleton"] != new["skeleton"] or len(drawn["arrays"]) != len(new["arrays"]):
        return figure, False, new
    patch, changes = Patch(), 0
    for k, (now, before) in enumerate(zip(new["arrays"], drawn["arrays"], strict=True)):
        for array, digest, drawn_digest in zip(ARRAYS, now, before, strict=False):
            if digest != drawn_digest:
                patch["data"][k][array] = figure["data"][k][array]
                changes += 1
    for axis, axis_range in new["ranges"].items():
        if drawn["ranges"].get(axis) != axis_range:
            patch["layout"][axis]["range"] = axis_range
            changes += 1
    return (patch, True, new) if changes else (no_update, no_update, new)


def update_all(figures: dict[str, dict], drawn: Any) -> tuple[list, list, dict]:
    """`update` of each figure of `figures` (by name) against the page's `TIME_DRAWN` store."""
    if drawn is not None and not isinstance(drawn, dict):
        raise payload.BadRequestPayload("time-drawn-store is not a record of this page")
    sent, animate, records = [], [], {}
    for name, figure in figures.items():
        update_, animated, records[name] = update(figure, (drawn or {}).get(name), name)
        sent.append(update_)
        animate.append(animated)
    return sent, animate, records
