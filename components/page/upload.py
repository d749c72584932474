"""The page's one reader of an uploaded design file (`design_file.read_upload`): the design goes
the design-loading chain's way (the pending-design store, source "upload"), the time tab's
settings into its controls; a file that holds no design is reported and changes nothing."""

from __future__ import annotations

from dash import Input, Output, State, callback, no_update
from dash.exceptions import PreventUpdate

from components.page import ids, payload
from components.page.design import DesignFormatError
from components.page.design_file import read_upload
from components.page.inputs import pending_design
from components.time.tab import BOXES, CONTROLS, control_values


@callback(
    Output(ids.PENDING_DESIGN, "data", allow_duplicate=True),
    Output(CONTROLS, "value", allow_duplicate=True),
    Output(BOXES, "value", allow_duplicate=True),
    Output(ids.LOAD_MESSAGE, "children"),
    Output(ids.LOAD_MESSAGE, "className"),
    Input(ids.UPLOAD, "contents"),
    State(ids.UPLOAD, "filename"),
    State(CONTROLS, "id"),
    State(BOXES, "id"),
    prevent_initial_call=True,
)
def upload_design(contents, filename, time_ids, box_ids=()):
    """Read an uploaded design file: its design, and the time tab's settings when it has them
    (in its menus and switches, and in its boxes)."""
    contents, filename = payload.text("design-upload", contents), payload.text("the file name", filename)
    if not contents:
        raise PreventUpdate
    unchanged = [no_update] * len(time_ids), [no_update] * len(box_ids)
    try:
        loaded = read_upload(contents)
    except DesignFormatError as error:
        return (
            no_update,
            *unchanged,
            f"Could not load {filename!s}: {error}. The design is unchanged.",
            "load-message error",
        )
    if loaded.time_problem:
        return (
            pending_design(loaded.design, "upload"),
            *unchanged,
            f"Loaded {filename}; {loaded.time_problem}.",
            "load-message warning",
        )
    shown = (control_values(loaded.time, time_ids), control_values(loaded.time, box_ids)) if loaded.time else unchanged
    return pending_design(loaded.design, "upload"), *shown, f"Loaded {filename}.", "load-message ok"
