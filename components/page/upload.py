"""The page's one reader of an uploaded design file (`design_file.read_upload`): the design goes
the design-loading chain's way (the pending-design store, source "upload"), the time tab's
settings into its controls; a file that holds no design is reported and changes nothing.

A file over the size limit is refused in the browser, with a message (`accept_upload`): it is
never sent. (dcc.Upload's own max_size would drop it without a word.)"""

from __future__ import annotations

from dash import ClientsideFunction, Input, Output, State, callback, clientside_callback, no_update
from dash.exceptions import PreventUpdate

from components.page import ids, payload
from components.page.design import MAX_FILE_BYTES, DesignFormatError
from components.page.design_file import read_upload
from components.page.inputs import pending_design
from components.time.tab import BOXES, CONTROLS, control_values


@callback(
    Output(ids.PENDING_DESIGN, "data", allow_duplicate=True),
    Output(CONTROLS, "value", allow_duplicate=True),
    Output(BOXES, "value", allow_duplicate=True),
    Output(ids.LOAD_MESSAGE, "children"),
    Output(ids.LOAD_MESSAGE, "className"),
    Input(ids.UPLOAD_ACCEPTED, "data"),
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


def upload_rules() -> dict:
    """What `accept_upload` follows, in the page rules: the size limit, and the message of a file
    over it (its placeholders {name} and {size_kB} filled in the browser)."""
    return {
        "max_bytes": MAX_FILE_BYTES,
        "too_large": (
            f"Could not load {{name}}: it is {{size_kB}} kB, too large for a design file"
            f" (at most {MAX_FILE_BYTES // 1000} kB). The design is unchanged."
        ),
    }


# accept_upload, in the browser (assets/page_callbacks.js): a file within the size limit goes
# on to `upload_design`; a larger one is refused with the rules' message, and never sent.
clientside_callback(
    ClientsideFunction(namespace="page", function_name="acceptUpload"),
    Output(ids.UPLOAD_ACCEPTED, "data"),
    Output(ids.LOAD_MESSAGE, "children", allow_duplicate=True),
    Output(ids.LOAD_MESSAGE, "className", allow_duplicate=True),
    Input(ids.UPLOAD, "contents"),
    State(ids.UPLOAD, "filename"),
    State(ids.PAGE_RULES, "data"),
    prevent_initial_call=True,
)
