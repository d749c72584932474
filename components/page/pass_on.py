"""The drawn design passed on to a view only while that view is open.

Pure plumbing, so it runs in the browser: a view that is not open is handed no design, so that
a slider move elsewhere costs no request for it; each view reads the design itself when it
opens. docs/data-flow.md names each use (`pass_on_road_design`, `pass_on_lesson_design`,
`pass_on_mode_design`; the time tab's `pass_on_time_design` is its own, since it passes on the
design store at once, throttled during a drag).
"""

from __future__ import annotations

from dash import ClientsideFunction, Input, Output, State, clientside_callback

from components.page import ids
from components.page.tabs import ROAD

PASS_ON_TABS = {ids.ROAD_DESIGN: ROAD}
"""Each store passed the drawn design only while a tab is open, and that tab (the page-rules
store carries it to assets/page_callbacks.js)."""


def pass_on_while_tab_open(target: str) -> None:
    """Pass the drawn design on to `target` while its tab (`PASS_ON_TABS`) is open: when the
    drawn design or the baseline changes, and when the tab opens. The tab's view has `target`
    as the input that sets it off, so that none of its requests is made while it is closed."""
    clientside_callback(
        ClientsideFunction(namespace="page", function_name="passOnWhileTabOpen"),
        Output(target, "data"),
        Input(ids.DRAWN_DESIGN, "data"),
        Input(ids.TABS, "value"),
        Input(ids.BASELINE, "data"),
        State(ids.PAGE_RULES, "data"),
        prevent_initial_call=True,
    )


def pass_on_while_chosen(target: str, choice: str, prop: str) -> None:
    """Pass the drawn design on to `target` while `choice`'s `prop` holds something (a lesson
    step, a mode to animate)."""
    clientside_callback(
        ClientsideFunction(namespace="page", function_name="passOnWhileChosen"),
        Output(target, "data"),
        Input(ids.DRAWN_DESIGN, "data"),
        State(choice, prop),
        prevent_initial_call=True,
    )
