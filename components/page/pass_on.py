"""The drawn design passed on to a view only while that view is open.

Pure plumbing, so it runs in the browser: a view that is not open is handed no design, so that
a slider move elsewhere costs no request for it; each view reads the design itself when it
opens. docs/data-flow.md names each use (`pass_on_road_design`, `pass_on_lesson_design`,
`pass_on_mode_design`; the time tab's `pass_on_time_design` is its own, since it passes on the
design store at once, throttled during a drag).
"""

from __future__ import annotations

import json

from dash import Input, Output, State, clientside_callback

from components.page import ids

_PASS_ON_WHILE = """
function(design, gate) {{
    return ({is_open}) ? design : window.dash_clientside.no_update;
}}
"""


def _pass_on(target: str, gate: State, is_open: str) -> None:
    """Copy `DRAWN_DESIGN` into `target`'s data while the JavaScript test `is_open` of `gate`
    (the gate's value, named `gate`) holds."""
    clientside_callback(
        _PASS_ON_WHILE.format(is_open=is_open),
        Output(target, "data"),
        Input(ids.DRAWN_DESIGN, "data"),
        gate,
        prevent_initial_call=True,
    )


def pass_on_while_tab_open(target: str, tab: str) -> None:
    """Pass the drawn design on to `target` while the page's tab `tab` is open."""
    _pass_on(target, State(ids.TABS, "value"), f"gate === {json.dumps(tab)}")


def pass_on_while_chosen(target: str, choice: str, prop: str) -> None:
    """Pass the drawn design on to `target` while `choice`'s `prop` holds something (a lesson
    step, a mode to animate)."""
    _pass_on(target, State(choice, prop), "gate !== null && gate !== undefined")
