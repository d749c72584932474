"""Callbacks of the road tab's Pareto panel and sweep view (layouts and figures in
road/pareto_panel.py, road/sweep_panel.py): each computed in the background, drawn with the current design
and the baseline, and a click on a design loading it (pending-design source "explore")."""

from __future__ import annotations

from dash import ALL, Input, Output, State, callback, no_update
from dash.exceptions import PreventUpdate

import vehicle_model as vm
from components.page import ids, payload
from components.page.background import cancellable_run
from components.page.design import RATE_FIELDS, Design
from components.page.inputs import pending_design
from components.page.tabs import ROAD
from components.page.theme import BASELINE_COLOR, COLORS
from components.road.callbacks import road_of_controls
from components.road.layout import road_metrics
from components.road.lqr_reference import lqr_frontiers
from components.road.optimise_panel import check_iterations, parse_limits
from components.road.pareto_panel import (
    PARETO_ITERATIONS,
    SHOWN,
    front_to_store,
    pareto_figure,
    road_from_store,
    road_to_store,
)
from components.road.sweep_panel import (
    check_designs,
    selection_summary,
    stored_design,
    sweep_box,
    sweep_figure,
    sweep_to_store,
    valid_designs,
)


def check_points(value: object) -> int:
    """The points box: a whole number in [3, `vm.MAX_PARETO_POINTS`], else `ValueError`."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value != int(value):
        raise ValueError(f"points must be a whole number in [3, {vm.MAX_PARETO_POINTS}], got {value!r}")
    if not 3 <= int(value) <= vm.MAX_PARETO_POINTS:
        raise ValueError(f"points = {int(value)}: allowed 3 to {vm.MAX_PARETO_POINTS} per front")
    return int(value)


def design_metrics(design: Design, road: vm.Road) -> dict[str, float]:
    """Every metric of `vm.DESIGN_METRICS` for one design, from `ride_metrics` and its eigenvalues."""
    eigenvalues = vm.full_car_system(design.vehicle, design.suspension).eigen()[0]
    values = vm.metric_values(vm.design_numbers(road_metrics(design, road), eigenvalues))
    return {name: float(value) for name, value in values.items()}


def current_points(design: Design, baseline: Design | None, road: vm.Road):
    """The markers of the current design and the baseline (a design that is not stable is left out)."""
    points = []
    for which, symbol, color in ((design, "star", COLORS[1]), (baseline, "diamond", BASELINE_COLOR)):
        if which is None:
            continue
        try:
            points.append(
                ("current design" if which is design else "baseline", design_metrics(which, road), symbol, color)
            )
        except vm.UnstableDesignError:
            continue
    return points


# run_pareto (docs/data-flow.md): a background callback, in a process of its own.
@callback(
    Output(ids.PARETO_STORE, "data"),
    Output(ids.PARETO_REPORT, "children"),
    Input(ids.PARETO_RUN, "n_clicks"),
    State(ids.PARETO_X, "value"),
    State(ids.PARETO_Y, "value"),
    State(ids.PARETO_POINTS, "value"),
    State(ids.control(ids.OPTIMISE_LIMIT, ALL), "id"),
    State(ids.control(ids.OPTIMISE_LIMIT, ALL), "value"),
    State(ids.OPTIMISE_FREE_RATES, "value"),
    State(ids.DESIGN, "data"),
    State(ids.ROAD_CLASS, "value"),
    State(ids.ROAD_SPEED, "value"),
    State(ids.ROAD_COHERENCE, "value"),
    **cancellable_run(
        ids.PARETO_RUN,
        ids.PARETO_CANCEL,
        progress=[Output(ids.PARETO_PROGRESS, "children")],
        progress_default=[""],
    ),
)
def run_pareto(
    set_progress, _clicks, x_metric, y_metric, points, limit_ids, limit_values, free, design_data, road_class, speed,
    coherence,
):  # fmt: skip
    design = payload.stored_design("design-store", design_data)
    free = payload.choices("optimise-free-rates", free, RATE_FIELDS)
    x_metric, y_metric = payload.text("pareto-x", x_metric), payload.text("pareto-y", y_metric)
    try:
        limits = parse_limits(limit_ids, limit_values)
        n_points = check_points(points)
        check_iterations(PARETO_ITERATIONS)
        road = road_of_controls(road_class, speed, coherence)
        left_out = [name for name in (x_metric, y_metric) if name in limits]
        limits = {name: value for name, value in limits.items() if name not in left_out}
        set_progress((f"optimisation 0 of about {n_points}",))

        def progress(done: int, total: int) -> None:
            set_progress((f"optimisation {done} of about {total}",))

        front = vm.pareto_front(
            design.vehicle, design.rates, free, road, (x_metric, y_metric), limits, n_points=n_points,
            max_iterations=PARETO_ITERATIONS, progress=progress,
        )  # fmt: skip
    except vm.InfeasibleRequestError as error:
        return no_update, f"Infeasible: {error}"
    except (TypeError, ValueError) as error:
        return no_update, f"Not run: {error}"
    set_progress(("",))
    labels = ", ".join(vm.DESIGN_METRICS[name].short_label for name in left_out)
    note = f" The limit on {labels} is left out: it is an axis." if left_out else ""
    return front_to_store(front, design, road, free), f"{len(front.x)} non-dominated designs found.{note}"


@callback(
    Output(ids.PARETO_FIGURE, "figure"),
    Output(ids.PARETO_FIGURE, "style"),
    Input(ids.PARETO_STORE, "data"),
    Input(ids.ROAD_DESIGN, "data"),  # the drawn design or the baseline changed, or the tab opened
    State(ids.BASELINE, "data"),
    State(ids.TABS, "value"),
    State(ids.DESIGN, "data"),
    prevent_initial_call=True,
)
def draw_pareto(stored, _road_design, baseline_data, tab, design_data):
    """The front with the current design and the baseline as they are now, on the front's road."""
    if not stored or payload.text("view-tabs", tab) != ROAD:
        raise PreventUpdate
    if not isinstance(stored, dict) or not {"x_metric", "y_metric", "x", "y", "road"} <= stored.keys():
        raise payload.BadRequestPayload("pareto-store does not hold a front")
    road = road_from_store(stored["road"])
    design = payload.stored_design("design-store", design_data)
    baseline = payload.stored_design("baseline-store", baseline_data, required=False)
    for name in (stored["x_metric"], stored["y_metric"]):
        payload.choice("pareto metric", name, vm.DESIGN_METRICS)
    return pareto_figure(stored, current_points(design, baseline, road), lqr_frontiers(design.vehicle, road)), SHOWN


@callback(
    Output(ids.PENDING_DESIGN, "data", allow_duplicate=True),
    Input(ids.PARETO_FIGURE, "clickData"),
    State(ids.PARETO_STORE, "data"),
    prevent_initial_call=True,
)
def load_pareto_point(click, stored):
    """A click on a point of the front loads its design (a click elsewhere does nothing)."""
    index = _clicked_index(click)
    designs = stored.get("designs") if isinstance(stored, dict) else None
    if index is None or not isinstance(designs, list):
        raise PreventUpdate  # a marker of the current design or the baseline, or a frontier
    if not 0 <= index < len(designs):
        raise payload.BadRequestPayload(f"no design {index} on the front")
    return pending_design(payload.stored_design("pareto-store", designs[index]), "explore")


def _clicked_index(click: object) -> int | None:
    """The customdata (a design's index) of a clicked point, or None for a point without one."""
    if not isinstance(click, dict) or not isinstance(click.get("points"), list) or not click["points"]:
        return None
    point = click["points"][0]
    index = point.get("customdata") if isinstance(point, dict) else None
    return None if isinstance(index, bool) or not isinstance(index, int) else index


# run_sweep (docs/data-flow.md): a background callback, in a process of its own.
@callback(
    Output(ids.SWEEP_STORE, "data"),
    Output(ids.SWEEP_REPORT, "children"),
    Input(ids.SWEEP_RUN, "n_clicks"),
    State(ids.SWEEP_DESIGNS, "value"),
    State(ids.OPTIMISE_FREE_RATES, "value"),
    State(ids.DESIGN, "data"),
    State(ids.ROAD_CLASS, "value"),
    State(ids.ROAD_SPEED, "value"),
    State(ids.ROAD_COHERENCE, "value"),
    **cancellable_run(
        ids.SWEEP_RUN,
        ids.SWEEP_CANCEL,
        progress=[Output(ids.SWEEP_PROGRESS, "children")],
        progress_default=[""],
    ),
)
def run_sweep(set_progress, _clicks, count, free, design_data, road_class, speed, coherence):
    design = payload.stored_design("design-store", design_data)
    free = payload.choices("optimise-free-rates", free, RATE_FIELDS)
    try:
        asked = check_designs(count)
        if not free:
            raise ValueError("no free rates: tick at least one in the Optimise panel to sweep it")
        road = road_of_controls(road_class, speed, coherence)
        set_progress((f"computing {asked} designs",))
        designs = valid_designs(vm.latin_hypercube_designs(sweep_box(design.rates, free), asked), design.rates)
        if designs.empty:
            raise ValueError("no design of the hypercube is valid (every one breaks a coupling limit)")
        sweep = vm.design_sweep(design.vehicle, designs, road, base=design.rates, max_designs=asked)
    except (TypeError, ValueError) as error:
        return no_update, f"Not run: {error}"
    set_progress(("",))
    left_out = asked - len(designs)
    note = f", {left_out} left out (not valid designs)" if left_out else ""
    stable = int(sweep.frame["stable"].sum())
    return sweep_to_store(
        sweep, design, road_to_store(road), asked
    ), f"{len(designs)} designs swept{note}, {stable} stable."


@callback(
    Output(ids.SWEEP_FIGURE, "figure"),
    Output(ids.SWEEP_FIGURE, "style"),
    Input(ids.SWEEP_STORE, "data"),
    Input(ids.SWEEP_X, "value"),
    Input(ids.SWEEP_Y, "value"),
    Input(ids.SWEEP_COLOR, "value"),
    Input(ids.ROAD_DESIGN, "data"),  # the drawn design or the baseline changed, or the tab opened
    State(ids.BASELINE, "data"),
    State(ids.TABS, "value"),
    State(ids.DESIGN, "data"),
    prevent_initial_call=True,
)
def draw_sweep(stored, x_name, y_name, color_name, _road_design, baseline_data, tab, design_data):
    if not stored or payload.text("view-tabs", tab) != ROAD:
        raise PreventUpdate
    names = [payload.choice("sweep metric", n, vm.DESIGN_METRICS) for n in (x_name, y_name, color_name)]
    if not isinstance(stored, dict) or not {"road", "stable", "metrics"} <= stored.keys():
        raise payload.BadRequestPayload("sweep-store does not hold a sweep")
    road = road_from_store(stored["road"])
    design = payload.stored_design("design-store", design_data)
    baseline = payload.stored_design("baseline-store", baseline_data, required=False)
    return sweep_figure(stored, *names, current_points(design, baseline, road)), SHOWN


@callback(
    Output(ids.SWEEP_SELECTION, "children"),
    Input(ids.SWEEP_FIGURE, "selectedData"),
    State(ids.SWEEP_STORE, "data"),
    prevent_initial_call=True,
)
def summarise_selection(selected, stored):
    """The brushed designs: how many, and the range of each swept rate over them."""
    if not isinstance(stored, dict) or not isinstance(stored.get("values"), list):
        raise PreventUpdate
    points = selected.get("points") if isinstance(selected, dict) else None
    picked = {p.get("customdata") for p in points or [] if isinstance(p, dict)}
    count = len(stored["values"])
    return selection_summary(stored, sorted(i for i in picked if isinstance(i, int) and 0 <= i < count))


@callback(
    Output(ids.PENDING_DESIGN, "data", allow_duplicate=True),
    Input(ids.SWEEP_FIGURE, "clickData"),
    State(ids.SWEEP_STORE, "data"),
    prevent_initial_call=True,
)
def load_sweep_point(click, stored):
    """A click on a swept design loads it (a click on the current design or baseline does nothing)."""
    index = _clicked_index(click)
    if index is None or not isinstance(stored, dict):
        raise PreventUpdate
    try:
        design = stored_design(stored, index)
    except (KeyError, IndexError, TypeError, ValueError) as error:
        raise payload.BadRequestPayload(f"sweep-store holds no design {index}: {error}") from None
    return pending_design(design, "explore")
