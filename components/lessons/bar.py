"""The lessons bar: its layout and its callbacks (the steps themselves are data, lessons/steps.py).

Choosing a step (the menu, Previous and Next, or the keys of `KEYS` through
`assets/lessons.js`) loads its design A as the current design and pins its design B as the
baseline (the full car's through the pending-design store and `BASELINE`, the quarter car's
in its own controls and `QUARTER_BASELINE`) and opens the view it names. The verdict panel
reads what the page shows (the drawn design, the baseline, the quarter car, the road tab's
road) and asks the library for the step's verdict, so that any change while in a step
recomputes it. Flip swaps the current design and the baseline in place, to show the step's B
as the design; the verdict goes on judging the step's A against its B (`LESSON_FLIPPED`).
"""

from __future__ import annotations

import dataclasses
import functools
import math

from dash import ALL, Input, Output, State, callback, ctx, dcc, html, no_update
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.lessons.steps import STEP_NUMBERS, STEPS, LessonStep, step
from components.page import ids, payload
from components.page.design import Design, View
from components.page.formatting import format_number
from components.page.inputs import ANALYSIS_ERRORS, pending_design
from components.page.pass_on import pass_on_while_chosen
from components.page.tabs import BY_ID, QUARTER_CAR, TAB_IDS
from components.quarter_car.settings import QUARTER_FIELDS
from components.quarter_car.tab import quarter_car_of_controls, stored_quarter_baseline
from components.road.callbacks import road_of_controls

QUARTER_VALUES = {"type": ids.QUARTER, "name": ALL}
HIDDEN = {"display": "none"}
VEHICLE_SPECS = {spec.name: spec for spec in vm.parameter_specs(vm.Vehicle)}

KEYS = {ids.LESSON_PREV: ("p", "PageUp"), ids.LESSON_NEXT: ("n", "PageDown"), ids.LESSON_FLIP: ("f",)}
"""The keys that press each lessons button (a presenter's clicker sends PageUp and PageDown);
`assets/lessons.js` reads them from the buttons' `data-lesson-keys`."""


def _button(label: str, component_id: str, title: str) -> html.Button:
    keys = KEYS[component_id]
    return html.Button(
        f"{label} ({keys[0]})",
        id=component_id,
        className="button",
        title=f"{title} (keys: {', '.join(keys)})",
        **{"data-lesson-keys": " ".join(keys)},
    )


def lessons_bar() -> html.Div:
    """The bar above the tabs: the step menu, Previous, Next and Flip, then the open step's
    text and verdict."""
    return html.Div(
        className="lessons",
        children=[
            html.Div(
                className="lesson-bar",
                children=[
                    html.Span("Lessons", className="control-label"),
                    _button("Previous", ids.LESSON_PREV, "The previous step"),
                    dcc.Dropdown(
                        id=ids.LESSON_MENU,
                        options=[
                            {"label": f"{n}. {s.title}", "value": n} for n, s in zip(STEP_NUMBERS, STEPS, strict=True)
                        ],
                        value=None,
                        placeholder="Choose a step: the thesis's findings, live…",
                        className="lesson-menu",
                    ),
                    _button("Next", ids.LESSON_NEXT, "The next step"),
                    _button("Flip A and B", ids.LESSON_FLIP, "Swap the current design and the pinned baseline"),
                ],
            ),
            dcc.Store(id=ids.LESSON_DESIGN, data=None),
            dcc.Store(id=ids.LESSON_FLIPPED, data=False),
            html.Div(
                className="lesson-body",
                children=[
                    html.Div(id=ids.LESSON_TEXT, className="lesson-text"),
                    html.Div(
                        [
                            html.Span(id=ids.LESSON_VERDICT_STATUS, className="note"),
                            html.Div(id=ids.LESSON_VERDICT, className="lesson-verdict"),
                            html.Button(
                                "Find a car where it holds",
                                id=ids.LESSON_SEARCH,
                                className="button",
                                title="Change one vehicle parameter of A and B alike until the claim holds",
                                style=HIDDEN,
                            ),
                            html.Span(id=ids.LESSON_SEARCH_MESSAGE, className="note"),
                        ]
                    ),
                ],
            ),
        ],
    )


# --- what a step shows ------------------------------------------------------------------------


def verdict_arguments(lesson: LessonStep, a, b, road: vm.Road | None) -> tuple:
    """What the step's verdict function takes: A and B (quarter cars as they are, `Design`s as
    `vm.Car`s), then the road if the step takes one."""
    if not lesson.quarter:
        a, b = (vm.Car(d.vehicle, d.suspension) for d in (a, b))
    return (a, b, road) if lesson.uses_road else (a, b)


@functools.lru_cache(maxsize=64)
def lesson_verdict(number: int, a, b, road: vm.Road | None) -> vm.Verdict:
    """The verdict of step `number` for A and B (quarter cars, or `Design`s), on `road` if the
    step takes one; cached, since a page redraw asks again for the same designs."""
    lesson = step(number)
    return lesson.verdict(*verdict_arguments(lesson, a, b, road))


FLIPPED_NOTE = (
    "Flipped: the plots show the step's B as the current design and its A as the pinned baseline; "
    "the verdict still judges A against B."
)


def verdict_panel(verdict: vm.Verdict, flipped: bool = False) -> list:
    """The verdict's claim, its numbers as the library gives them, and the outcome; `flipped`:
    A is the pinned baseline and B the current design."""
    where = ("the pinned baseline", "the current design") if flipped else ("the current design", "the pinned baseline")
    rows = [
        html.Tr([html.Td(n.label), html.Td(_number(n.value), className="number"), html.Td(n.unit)])
        for n in verdict.numbers
    ]
    return [
        html.P(
            [
                html.Strong("A", className="lesson-a"),
                f" is {where[0]}, ",
                html.Strong("B"),
                f" {where[1]}" + (" (flipped)." if flipped else "."),
            ],
            className="note",
        ),
        html.P(verdict.claim, className="lesson-claim"),
        html.Table(
            [html.Thead(html.Tr([html.Th("Quantity"), html.Th("Value"), html.Th("Unit")])), html.Tbody(rows)],
            className="lesson-numbers",
        ),
        html.P(
            [
                html.Span(verdict.wording, className="lesson-holds" if verdict.holds else "lesson-fails"),
                f" (rule: {verdict.rule})",
            ],
            className="lesson-outcome",
        ),
    ]


def _number(value: float) -> str:
    return "undefined" if math.isnan(value) else format_number(value, 4)


# --- the bar's callbacks -------------------------------------------------------------------------


@callback(
    Output(ids.LESSON_MENU, "value"),
    Input(ids.LESSON_PREV, "n_clicks"),
    Input(ids.LESSON_NEXT, "n_clicks"),
    State(ids.LESSON_MENU, "value"),
    prevent_initial_call=True,
)
def step_by_button(_previous, _next, number):
    """Previous and Next move through the steps (Next from none opens the first)."""
    if number is not None and number not in STEP_NUMBERS:
        raise payload.BadRequestPayload("lesson-menu does not hold a step")
    if ctx.triggered_id == ids.LESSON_NEXT:
        target = STEP_NUMBERS[0] if number is None else min(number + 1, STEP_NUMBERS[-1])
    else:
        target = STEP_NUMBERS[0] if number is None else max(number - 1, STEP_NUMBERS[0])
    if target == number:
        raise PreventUpdate
    return target


def open_step(number, quarter_ids):
    """Load the step's A as the current design and B as the baseline (not flipped), and open
    its view (a full-car step leaves the quarter car alone, and the other way round)."""
    if number is None:
        raise PreventUpdate
    lesson = _chosen(number)
    names = payload.control_names(ids.QUARTER, quarter_ids, QUARTER_FIELDS)
    if lesson.quarter:
        a, b = lesson.a.quarter_car(), lesson.b.quarter_car()
        values = dataclasses.asdict(a)
        return (
            no_update,
            no_update,
            lesson.view.tab,
            no_update,
            [values[n] for n in names],
            dataclasses.asdict(b),
            "",
            False,
        )
    view = View(input_mode=lesson.view.input_mode, scale=lesson.view.scale)
    pending = pending_design(lesson.a.full_car(), "lesson", view)
    unchanged = [no_update] * len(names)
    b = lesson.b.full_car().to_dict()
    return pending, b, lesson.view.tab, lesson.view.plot_tab, unchanged, no_update, "", False


def flip_designs(
    _clicks, tab, design_data, baseline_data, quarter_values, quarter_ids, quarter_baseline_data, flipped, number
):
    """Swap the current design and the pinned baseline of the open tab (the quarter car's on
    its tab, the full car's on the others), and, if those are the open step's designs, the flag
    that says they are swapped; nothing to swap without a baseline."""
    on_quarter_car = BY_ID[payload.choice("view-tabs", tab, TAB_IDS)].car == QUARTER_CAR
    flips_step = number is not None and on_quarter_car == _chosen(number).quarter
    flipped = (not payload.flag(ids.LESSON_FLIPPED, flipped)) if flips_step else no_update
    names = payload.control_names(ids.QUARTER, quarter_ids, QUARTER_FIELDS)
    unchanged = [no_update] * len(names)
    if on_quarter_car:
        baseline = stored_quarter_baseline(quarter_baseline_data)
        try:
            current = quarter_car_of_controls(quarter_values, quarter_ids)
        except ValueError:  # a box out of range: nothing to swap
            raise PreventUpdate from None
        if baseline is None:
            raise PreventUpdate
        values = dataclasses.asdict(baseline)
        return no_update, no_update, [values[n] for n in names], dataclasses.asdict(current), flipped
    baseline = payload.stored_design(ids.BASELINE, baseline_data, required=False)
    if baseline is None:
        raise PreventUpdate
    current = payload.stored_design(ids.DESIGN, design_data)
    return pending_design(baseline, "lesson"), current.to_dict(), unchanged, no_update, flipped


# pass_on_lesson_design (docs/data-flow.md): the verdict reads the design store itself when a
# step opens.
pass_on_while_chosen(ids.LESSON_DESIGN, ids.LESSON_MENU, "value")


@callback(
    Output(ids.LESSON_TEXT, "children"),
    Input(ids.LESSON_MENU, "value"),
    Input(ids.LESSON_FLIPPED, "data"),
    prevent_initial_call=True,  # no step open: the layout's empty text
)
def show_step_text(number, flipped):
    """The open step's title and text, at once (its verdict may take seconds), and a note while
    Flip shows its B as the current design."""
    if number is None:
        return []
    lesson = _chosen(number)
    text = [html.H3(f"Step {number}: {lesson.title}"), html.P(lesson.text)]
    if payload.flag(ids.LESSON_FLIPPED, flipped):
        text.append(html.P(FLIPPED_NOTE, className="note lesson-flipped"))
    return text


@callback(
    Output(ids.LESSON_VERDICT, "children"),
    Output(ids.LESSON_SEARCH, "style"),
    Input(ids.LESSON_MENU, "value"),
    Input(ids.LESSON_DESIGN, "data"),
    Input(ids.BASELINE, "data"),
    Input(QUARTER_VALUES, "value"),
    Input(ids.QUARTER_BASELINE, "data"),
    Input(ids.LESSON_FLIPPED, "data"),
    Input(ids.ROAD_CLASS, "value"),
    Input(ids.ROAD_SPEED, "value"),
    Input(ids.ROAD_COHERENCE, "value"),
    State(QUARTER_VALUES, "id"),
    State(ids.DRAWN_DESIGN, "data"),
    running=[(Output(ids.LESSON_VERDICT_STATUS, "children"), "Working out the verdict…", "")],
    prevent_initial_call=True,  # no step open: the layout's empty verdict, its search hidden
)
def show_verdict(
    number, _passed_on, baseline_data, quarter_values, quarter_baseline_data, flipped, *road_ids_and_design
):
    """The open step's verdict for what the page shows (the drawn design, which `LESSON_DESIGN`
    only signals a change of, and the baseline): A against B, which is the baseline against
    the current design while flipped."""
    if number is None:
        return [], HIDDEN
    lesson = _chosen(number)
    flipped = payload.flag(ids.LESSON_FLIPPED, flipped)
    *road_controls, quarter_ids, design_data = road_ids_and_design
    try:
        if lesson.quarter:
            current = quarter_car_of_controls(quarter_values, quarter_ids)
            baseline = stored_quarter_baseline(quarter_baseline_data)
        else:
            current = payload.stored_design(ids.DRAWN_DESIGN, design_data)
            baseline = payload.stored_design(ids.BASELINE, baseline_data, required=False)
        road = road_of_controls(*road_controls)
    except (ValueError, TypeError):  # a control out of range: the verdict waits for a design
        return html.P("The verdict waits for values the model accepts.", className="note"), HIDDEN
    if baseline is None:
        return html.P("Pin a baseline (design B) to see the verdict.", className="note"), HIDDEN
    a, b = (baseline, current) if flipped else (current, baseline)
    road = road if lesson.uses_road else None
    try:
        verdict = lesson_verdict(number, a, b, road)
    except (vm.UnstableDesignError, *ANALYSIS_ERRORS) as error:
        return html.P(f"No verdict for these designs: {error}", className="note error"), HIDDEN
    return verdict_panel(verdict, flipped), HIDDEN if verdict.holds or not lesson.offers_search else {}


def find_car(_clicks, number, design_data, baseline_data, flipped, *road_controls):
    """Load A (as the current design, no longer flipped) and B on the first car, one vehicle
    parameter changed, where the step's claim holds (`vm.vehicle_where_it_holds`), and say
    which change that is."""
    lesson = _chosen(number)
    if lesson.quarter or not lesson.offers_search:
        raise PreventUpdate
    current = payload.stored_design(ids.DRAWN_DESIGN, design_data)
    baseline = payload.stored_design(ids.BASELINE, baseline_data, required=False)
    if baseline is None:
        raise PreventUpdate
    a, b = (baseline, current) if payload.flag(ids.LESSON_FLIPPED, flipped) else (current, baseline)
    try:
        road = road_of_controls(*road_controls)
    except (ValueError, TypeError):
        raise PreventUpdate from None
    found = _search(number, a, b, road)
    if found is None:
        factors = ", ".join(f"{f:g}" for f in vm.VEHICLE_SEARCH_FACTORS)
        return no_update, no_update, f"No change of one vehicle parameter (by {factors}) makes it hold.", no_update
    spec = VEHICLE_SPECS[found.field]
    value = getattr(found.vehicle_a, found.field)
    message = (
        f"It holds with {spec.label} × {found.factor:g} ({format_number(value, 4)} {spec.unit}), in A and B "
        "alike: loaded."
    )
    pending = pending_design(Design(found.vehicle_a, a.rates), "lesson")
    return pending, Design(found.vehicle_b, b.rates).to_dict(), message, False


LOAD_OUTPUTS = {
    "pending": Output(ids.PENDING_DESIGN, "data", allow_duplicate=True),
    "baseline": Output(ids.BASELINE, "data", allow_duplicate=True),
    "tab": Output(ids.TABS, "value", allow_duplicate=True),
    "plot_tab": Output(ids.PLOT_TABS, "value", allow_duplicate=True),
    "quarter": Output(QUARTER_VALUES, "value", allow_duplicate=True),
    "quarter_baseline": Output(ids.QUARTER_BASELINE, "data", allow_duplicate=True),
    "message": Output(ids.LESSON_SEARCH_MESSAGE, "children"),
    "flipped": Output(ids.LESSON_FLIPPED, "data"),
}
"""What a lesson loads, by `load_lesson_designs`' keys: designs A and B, the step's view, the
search's message and whether A and B are shown swapped."""
OPEN_KEYS = ("pending", "baseline", "tab", "plot_tab", "quarter", "quarter_baseline", "message", "flipped")
FLIP_KEYS = ("pending", "baseline", "quarter", "quarter_baseline", "flipped")
FIND_KEYS = ("pending", "baseline", "message", "flipped")
"""The outputs of `open_step`, `flip_designs` and `find_car`, in their order."""


@callback(
    output=LOAD_OUTPUTS,
    inputs={
        "number": Input(ids.LESSON_MENU, "value"),
        "_flips": Input(ids.LESSON_FLIP, "n_clicks"),
        "_searches": Input(ids.LESSON_SEARCH, "n_clicks"),
        "tab": State(ids.TABS, "value"),
        "design_data": State(ids.DESIGN, "data"),
        "drawn_data": State(ids.DRAWN_DESIGN, "data"),
        "baseline_data": State(ids.BASELINE, "data"),
        "quarter_values": State(QUARTER_VALUES, "value"),
        "quarter_ids": State(QUARTER_VALUES, "id"),
        "quarter_baseline_data": State(ids.QUARTER_BASELINE, "data"),
        "flipped": State(ids.LESSON_FLIPPED, "data"),
        "road_controls": [State(i, "value") for i in (ids.ROAD_CLASS, ids.ROAD_SPEED, ids.ROAD_COHERENCE)],
    },
    prevent_initial_call=True,
)
def load_lesson_designs(number, _flips, _searches, tab, design_data, drawn_data, baseline_data, **quarter_and_road):
    """The lesson bar's one writer of designs: a step opened (`open_step`), Flip (`flip_designs`)
    or Find a car where it holds (`find_car`), each a request of its own."""
    quarter_ids, flipped = quarter_and_road["quarter_ids"], quarter_and_road["flipped"]
    if ctx.triggered_id == ids.LESSON_FLIP:
        quarter = (quarter_and_road["quarter_values"], quarter_ids, quarter_and_road["quarter_baseline_data"])
        keys, out = FLIP_KEYS, flip_designs(1, tab, design_data, baseline_data, *quarter, flipped, number)
    elif ctx.triggered_id == ids.LESSON_SEARCH:
        road = quarter_and_road["road_controls"]
        keys, out = FIND_KEYS, find_car(1, number, drawn_data, baseline_data, flipped, *road)
    else:
        keys, out = OPEN_KEYS, open_step(number, quarter_ids)
    names = payload.control_names(ids.QUARTER, quarter_ids, QUARTER_FIELDS)
    written = dict(zip(keys, out, strict=True))
    return {key: written.get(key, [no_update] * len(names) if key == "quarter" else no_update) for key in LOAD_OUTPUTS}


@functools.lru_cache(maxsize=16)
def _search(number: int, a: Design, b: Design, road: vm.Road) -> vm.VehicleChange | None:
    lesson = step(number)
    return vm.vehicle_where_it_holds(lesson.verdict, *verdict_arguments(lesson, a, b, road))


def _chosen(number) -> LessonStep:
    if isinstance(number, bool) or not isinstance(number, int) or number not in STEP_NUMBERS:
        raise payload.BadRequestPayload("lesson-menu does not hold a step")
    return step(number)
