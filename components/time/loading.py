"""The time tab's settings from a page link (its t.NAME parameters) or a design file (its
`time_response` section): each sets the tab's controls, which then redraw the tab. Apart from
time/tab.py, which the page's layout imports, because the link's module imports the
layout."""

from __future__ import annotations

import base64
import binascii
import json

from dash import ALL, Input, Output, State, callback, no_update
from dash.exceptions import PreventUpdate

from components.page import ids, payload
from components.page.design import DesignFormatError
from components.page.link import TIME_PREFIX, time_from_query
from components.time.settings import SettingError, TimeSettings
from components.time.tab import control_values


@callback(
    Output(ids.control(ids.TIME, ALL), "value", allow_duplicate=True),
    Output(ids.TIME_STATUS, "children", allow_duplicate=True),
    Input(ids.URL, "search"),
    State(ids.control(ids.TIME, ALL), "id"),
    prevent_initial_call="initial_duplicate",
)
def apply_time_link(search, control_ids):
    """A page link's time-tab settings (its t.NAME parameters) set the tab's controls; a link
    without them leaves the controls alone, a bad one says why and changes nothing."""
    search = payload.text("url.search", search) or ""
    if TIME_PREFIX not in search:
        raise PreventUpdate
    try:
        settings = time_from_query(search)
    except DesignFormatError as error:
        return no_update, f"The link's time-response settings were not applied: {error}"
    return control_values(settings, control_ids), no_update


@callback(
    Output(ids.control(ids.TIME, ALL), "value", allow_duplicate=True),
    Output(ids.TIME_STATUS, "children", allow_duplicate=True),
    Input(ids.UPLOAD, "contents"),
    State(ids.control(ids.TIME, ALL), "id"),
    prevent_initial_call=True,
)
def load_time_settings(contents, control_ids):
    """A design file's `time_response` section (exports.download_json writes it) sets the tab's
    controls; a file without one leaves them alone (full_car/design_loading.py loads the design)."""
    contents = payload.text("design-upload", contents)
    if not contents:
        raise PreventUpdate
    try:
        data = json.loads(base64.b64decode(contents.partition(",")[2], validate=True))
    except (ValueError, binascii.Error, RecursionError):
        raise PreventUpdate from None  # not a design file: full_car/design_loading.py says so
    if not isinstance(data, dict) or "time_response" not in data:
        raise PreventUpdate
    try:
        settings = TimeSettings.from_dict(data["time_response"])
    except (SettingError, TypeError) as error:
        return no_update, f"The file's time-response settings were not applied: {error}"
    return control_values(settings, control_ids), no_update
