"""What follows a drawn design, in one request: the full car's read-outs (`full_car_view.
update_readouts`: modes table, derived quantities, baseline summary, slider ranges, preset menu)
and the page link (`link_callbacks.write_link`).

Every design the page draws, itself or from the server, is passed on to the drawn-design store
(docs/data-flow.md); the read-outs and the link both follow it. One callback for both halves the
requests a slider move costs the server (and the renderer's work per answer): the load test's
moves are one request each (benchmarks/load_test.py).
"""

from __future__ import annotations

import functools
import json

from dash import Input, State, callback, no_update
from dash.exceptions import PreventUpdate

from components.full_car.callbacks import READOUT_OUTPUTS, update_readouts
from components.page import ids
from components.page.design_results import CACHE_SIZE
from components.page.link_callbacks import link_dependencies, link_outputs, write_link

LINK_STATES = {key: value for key, value in link_dependencies(State).items() if key != "design_data"} | {
    "applied": Input(ids.URL_APPLIED, "data")
}
"""The link's dependencies but the drawn design (this callback's Input), as State but the
link-read store: as in `write_link`, a link that could not be read stays until the page changes,
and the page's own first draw, which the renderer sends with the link-read store among its
triggers, is no change."""


@callback(
    output={
        **READOUT_OUTPUTS,
        **dict(zip(("address_query", "share_link"), link_outputs(allow_duplicate=True), strict=True)),
    },
    inputs={
        "design_data": Input(ids.DRAWN_DESIGN, "data"),
        "preset": State(ids.PRESET, "value"),
        "link": LINK_STATES,
    },
    prevent_initial_call=True,
)
def follow_drawn_design(design_data, preset, link):
    """The read-outs and the page link of the design drawn (`design_data`), with the baseline
    and view the link reads too. Either half may have nothing to write (a stored design the
    read-outs cannot analyse; a link not read yet): it is left as it is, and the other still
    goes; with neither, nothing is sent."""
    readouts = _readouts(
        json.dumps([design_data, link["controls"]["baseline"], preset, link["view_values"]], sort_keys=True)
    )
    try:
        address_query, share_link = write_link(design_data, **link)
    except PreventUpdate:
        if readouts is None:
            raise
        address_query = share_link = no_update
    if readouts is None:
        readouts = {
            name: [no_update] * len(out) if isinstance(out, list) else no_update
            for name, out in READOUT_OUTPUTS.items()
        }
    return {**readouts, "address_query": address_query, "share_link": share_link}


@functools.lru_cache(maxsize=CACHE_SIZE)
def _readouts(key: str) -> dict | None:
    """`update_readouts` of the JSON list `key` (design, baseline, preset menu, view values), or
    None where it has nothing to write. Cached by its exact inputs, of which it is a pure
    function: overlays drawn or cleared, a view or a preset chosen again, a slider dragged back
    redraw a design whose read-outs were sent before. The answer is shared between calls and
    never changed."""
    design_data, baseline_data, preset, view_values = json.loads(key)
    try:
        return update_readouts(design_data, baseline_data, preset, *view_values)
    except PreventUpdate:
        return None
