"""The page link: read once when the page opens, written whenever what it restores changes.

What it carries is `page_link.PageState`: the design and view (loaded through the pending
design store, like any other design), and the baseline, overlays, open tabs, road settings
and quarter car, set directly in their controls and stores. The address bar shows the link's
query without adding a history entry (`show_address_query`). docs/data-flow.md shows the stores.
"""

from __future__ import annotations

import dataclasses

from dash import ALL, ClientsideFunction, Input, Output, State, callback, clientside_callback, ctx, no_update
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.full_car.settings import FULL_CAR_PRESETS
from components.page import ids, payload
from components.page.controls import slider_bounds
from components.page.design import DesignFormatError
from components.page.inputs import VIEW_STATES, pending_design, view_from_controls, view_to_controls
from components.page.link import TIME_PREFIX, PageState, RoadSettings, page_from_query, page_to_query
from components.page.presentation import presentation_value, presenting
from components.quarter_car.settings import QUARTER_CAR_PRESETS, QUARTER_FIELDS, QUARTER_SPECS
from components.quarter_car.tab import chosen_quarter_overlays, quarter_view, stored_quarter_baseline
from components.road.settings import ROAD_SPEED_SPEC
from components.time.settings import DEFAULT_SETTINGS, TimeSettings
from components.time.tab import BOXES, CONTROLS, control_values, settings_of_controls

KEPT = "kept"
"""The link-read store's value after a link that could not be read: the address bar keeps it,
so that the user can correct it, until something on the page changes."""

QUARTER_VALUES = {"type": ids.QUARTER, "name": ALL}
PAGE_CONTROLS = {
    "baseline": (ids.BASELINE, "data"),
    "overlays": (ids.OVERLAYS, "value"),
    "tab": (ids.TABS, "value"),
    "plot_tab": (ids.PLOT_TABS, "value"),
    "road_class": (ids.ROAD_CLASS, "value"),
    "speed_kmh": (ids.ROAD_SPEED, "value"),
    "coherence": (ids.ROAD_COHERENCE, "value"),
    "sweep": (ids.TRADEOFF_PARAMETER, "value"),
    "quarter_baseline": (ids.QUARTER_BASELINE, "data"),
    "quarter_overlays": (ids.QUARTER_OVERLAYS, "value"),
    "quarter_scale": (ids.QUARTER_SCALE, "value"),
    "quarter_phase": (ids.QUARTER_SHOW_PHASE, "value"),
    "quarter_freq_range": (ids.QUARTER_FREQ_RANGE, "value"),
    "lesson": (ids.LESSON_MENU, "value"),
    "presenting": (ids.PRESENTATION, "value"),
}
"""What the link restores beside the design and view, and where each lives on the page."""


def _listed(names: list[str], limit: int = 6) -> str:
    more = f" and {len(names) - limit} more" if len(names) > limit else ""
    return ", ".join(names[:limit]) + more


@callback(
    output={
        "pending": Output(ids.PENDING_DESIGN, "data", allow_duplicate=True),
        "applied": Output(ids.URL_APPLIED, "data"),
        "message": Output(ids.LOAD_MESSAGE, "children", allow_duplicate=True),
        "message_class": Output(ids.LOAD_MESSAGE, "className", allow_duplicate=True),
        **{key: Output(*where, allow_duplicate=True) for key, where in PAGE_CONTROLS.items()},
        "speed_min": Output(ids.ROAD_SPEED, "min", allow_duplicate=True),
        "speed_max": Output(ids.ROAD_SPEED, "max", allow_duplicate=True),
        "quarter": Output(QUARTER_VALUES, "value", allow_duplicate=True),
        "quarter_min": Output(QUARTER_VALUES, "min", allow_duplicate=True),
        "quarter_max": Output(QUARTER_VALUES, "max", allow_duplicate=True),
        "time": Output(CONTROLS, "value"),
        "time_boxes": Output(BOXES, "value"),
    },
    inputs={
        "search": Input(ids.URL, "search"),
        "already_applied": State(ids.URL_APPLIED, "data"),
        "quarter_ids": State(QUARTER_VALUES, "id"),
        "time_ids": State(CONTROLS, "id"),
        "time_box_ids": State(BOXES, "id"),
    },
    prevent_initial_call="initial_duplicate",
)
def apply_link(search, already_applied, quarter_ids, time_ids, time_box_ids):
    """Once per page load, restore what a shared link carries. A link that cannot be read
    changes nothing, says which parameter is wrong, and stays in the address bar."""
    search = payload.text("url.search", search)
    if already_applied not in (False, None) or search is None:  # None: the page has not read its address yet
        raise PreventUpdate
    names = payload.control_names(ids.QUARTER, quarter_ids, QUARTER_FIELDS)
    nothing = {key: no_update for key in (*PAGE_CONTROLS, "speed_min", "speed_max", "pending")}
    nothing |= {key: [no_update] * len(names) for key in ("quarter", "quarter_min", "quarter_max")}
    nothing["time"], nothing["time_boxes"] = [no_update] * len(time_ids), [no_update] * len(time_box_ids)
    if not search or search == "?":
        return {**nothing, "applied": True, "message": no_update, "message_class": no_update}
    try:
        page, missing = page_from_query(search, tuple(FULL_CAR_PRESETS), tuple(QUARTER_CAR_PRESETS))
    except DesignFormatError as error:
        return {
            **nothing,
            "applied": KEPT,
            "message": f"The link could not be read: {error}. Showing the default design; the address is kept.",
            "message_class": "load-message error",
        }
    message = "Design restored from the link."
    if missing:
        message += f" The link does not give {_listed(missing)}: they are the default design's."
    speed_min, speed_max = slider_bounds(ROAD_SPEED_SPEC, page.road.speed_kmh)
    quarter_view_controls = view_to_controls(page.quarter_view)[1:4]  # scale, phase, band: as the full car's
    quarter = dataclasses.asdict(page.quarter_car)
    specs = {spec.name: spec for spec in QUARTER_SPECS}
    quarter_bounds = {name: slider_bounds(specs[name], quarter[name]) for name in names}
    return {
        "pending": pending_design(page.design, "link", page.view),
        "applied": True,
        "message": message,
        "message_class": "load-message warning" if missing else "load-message ok",
        "baseline": page.baseline.to_dict() if page.baseline else None,
        "overlays": list(page.overlays),
        "tab": page.tab,
        "plot_tab": page.plot_tab,
        "road_class": page.road.road_class,
        "speed_kmh": page.road.speed_kmh,
        "coherence": page.road.coherence,
        "sweep": page.road.sweep,
        "quarter_baseline": dataclasses.asdict(page.quarter_baseline) if page.quarter_baseline else None,
        "quarter_overlays": list(page.quarter_overlays),
        "lesson": page.lesson,
        **dict(zip(("quarter_scale", "quarter_phase", "quarter_freq_range"), quarter_view_controls, strict=True)),
        "presenting": presentation_value(page.presenting),
        "speed_min": speed_min,
        "speed_max": speed_max,
        "quarter": [quarter[name] for name in names],
        "quarter_min": [quarter_bounds[name][0] for name in names],
        "quarter_max": [quarter_bounds[name][1] for name in names],
        **(
            {"time": control_values(page.time, time_ids), "time_boxes": control_values(page.time, time_box_ids)}
            if TIME_PREFIX in search
            else {"time": nothing["time"], "time_boxes": nothing["time_boxes"]}
        ),
    }


DRAWN_CONTROLS = ("baseline", "overlays")
"""The controls of `PAGE_CONTROLS` that the full car's plots draw (`update_plots`): like the
view, a change of them reaches the link with the design it draws, through the drawn-design
store (`readouts.follow_drawn_design`), so `write_link` holds them as State."""


def link_dependencies(triggers: type[Input] | type[State] = Input) -> dict:
    """What the link is written from, by `write_link`'s argument names. The drawn design, the
    view and the drawn controls are State: they reach the link with the design they draw. The
    other controls are `triggers`: Inputs of `write_link`, State of the read-outs' request."""
    return {
        "design_data": State(ids.DRAWN_DESIGN, "data"),
        "view_values": VIEW_STATES,
        "applied": triggers(ids.URL_APPLIED, "data"),
        "controls": {
            key: (State if key in DRAWN_CONTROLS else triggers)(*where) for key, where in PAGE_CONTROLS.items()
        },
        "quarter_values": triggers(QUARTER_VALUES, "value"),
        "quarter_ids": State(QUARTER_VALUES, "id"),
        "href": State(ids.URL, "href"),
        "time": {
            "values": triggers(CONTROLS, "value"),
            "control_ids": State(CONTROLS, "id"),
            "box_texts": State(BOXES, "value"),
            "box_ids": State(BOXES, "id"),
            "submits": triggers(BOXES, "n_submit"),  # a box is applied when confirmed
            "blurs": triggers(BOXES, "n_blur"),
        },
    }


def link_outputs(**kwargs) -> tuple[Output, Output]:
    """Where the link goes: the address bar's query (`show_address_query`) and the copyable link."""
    return Output(ids.ADDRESS_QUERY, "data", **kwargs), Output(ids.SHARE_LINK, "value", **kwargs)


@callback(*link_outputs(), inputs=link_dependencies(), prevent_initial_call=True)
def write_link(design_data, view_values, applied, controls, quarter_values, quarter_ids, href, time=None):
    """Keep the copyable link, and the query the address bar shows, in step with the page: for
    a control the plots do not draw (tabs, road, quarter car, time tab, lesson, presentation).
    A new design, view, baseline or overlays reach the link once drawn, in the read-outs'
    request (`readouts.follow_drawn_design`, which calls this)."""
    design = payload.stored_design(ids.DRAWN_DESIGN, design_data)
    href = payload.text("url.href", href)
    if applied not in (True, KEPT):
        raise PreventUpdate  # the link has not been read yet: do not overwrite it
    # A link that could not be read stays in the address bar until the page changes; the link
    # box shows the page's own link at once. (Dash lists the page's first values beside the
    # link-read store as triggers of this first call.)
    keep_address = applied == KEPT and f"{ids.URL_APPLIED}.data" in {t["prop_id"] for t in ctx.triggered}
    try:
        view = view_from_controls(*view_values)
        quarter = payload.named_values(ids.QUARTER, quarter_ids, quarter_values, QUARTER_FIELDS)
        page = PageState(
            design=design,
            view=view,
            baseline=payload.stored_design(ids.BASELINE, controls["baseline"], required=False),
            overlays=payload.choices(ids.OVERLAYS, controls["overlays"], FULL_CAR_PRESETS),
            tab=controls["tab"],
            plot_tab=controls["plot_tab"],
            road=RoadSettings(
                controls["road_class"],
                payload.number_or_empty("road speed", controls["speed_kmh"]),
                controls["coherence"],
                controls["sweep"],
            ),
            quarter_car=vm.QuarterCar(**quarter),
            quarter_view=quarter_view(
                controls["quarter_scale"], controls["quarter_phase"], controls["quarter_freq_range"]
            ),
            quarter_baseline=stored_quarter_baseline(controls["quarter_baseline"]),
            quarter_overlays=chosen_quarter_overlays(controls["quarter_overlays"]),
            lesson=controls.get("lesson"),  # absent from callers that predate the lessons
            presenting=presenting(controls["presenting"]),
            time=_time_settings(time),
        )
        # Only settings the time tab can run reach the link (the tab refuses the others under
        # their boxes and keeps its last run): a duration of 1000 s is a valid number, no run.
        page.time.run_spec(design.vehicle)
    # a view that shows nothing, a quarter car the model refuses, a time-tab setting refused (SettingError)
    except (ValueError, TypeError):
        raise PreventUpdate from None
    search = page_to_query(page)
    base = (href or "").split("?", 1)[0]
    return no_update if keep_address else search, base + search


def _time_settings(time: dict | None) -> TimeSettings:
    """The time tab's settings of `link_dependencies()["time"]` (the defaults from callers that
    predate the tab)."""
    if not time:
        return DEFAULT_SETTINGS
    if not isinstance(time, dict):
        raise payload.BadRequestPayload("the time tab's controls are missing")
    return settings_of_controls(time.get("values"), time.get("control_ids"), time.get("box_texts"), time.get("box_ids"))


# show_address_query (docs/data-flow.md):
# A pure view update, so it runs in the browser: the address bar shows the design's query.
# Replacing the history entry (not pushing one, as writing dcc.Location's search does) keeps
# Back from stepping through every slider position, and sets off no server callback.
clientside_callback(
    ClientsideFunction(namespace="page", function_name="showAddressQuery"),
    Input(ids.ADDRESS_QUERY, "data"),
    prevent_initial_call=True,
)
