"""The Optimise panel's run (layout and report in road/optimise_panel.py): a background callback,
so that an optimisation runs in a process of its own (`components/page/background.py`), shows each
iteration in the page, can be cancelled, and never holds up another user's requests."""

from __future__ import annotations

from dash import ALL, Input, Output, State, callback, html, no_update

import vehicle_model as vm
from components.page import ids, payload
from components.page.background import cancellable_run
from components.page.design import RATE_FIELDS, Design
from components.page.inputs import pending_design
from components.road.callbacks import road_of_controls
from components.road.optimise_panel import (
    DEFAULT_ITERATIONS,
    check_iterations,
    optimisation_report,
    parse_limits,
    progress_text,
)


# run_optimisation (docs/data-flow.md): a background callback, in a process of its own.
@callback(
    Output(ids.PENDING_DESIGN, "data", allow_duplicate=True),
    Output(ids.BASELINE, "data", allow_duplicate=True),
    Output(ids.OPTIMISE_REPORT, "children"),
    Input(ids.OPTIMISE_RUN, "n_clicks"),
    State(ids.OPTIMISE_OBJECTIVE, "value"),
    State(ids.control(ids.OPTIMISE_LIMIT, ALL), "id"),
    State(ids.control(ids.OPTIMISE_LIMIT, ALL), "value"),
    State(ids.OPTIMISE_FREE_RATES, "value"),
    State(ids.OPTIMISE_ITERATIONS, "value"),
    State(ids.DESIGN, "data"),
    State(ids.ROAD_CLASS, "value"),
    State(ids.ROAD_SPEED, "value"),
    State(ids.ROAD_COHERENCE, "value"),
    **cancellable_run(
        ids.OPTIMISE_RUN,
        ids.OPTIMISE_CANCEL,
        progress=[
            Output(ids.OPTIMISE_PROGRESS, "value"),
            Output(ids.OPTIMISE_PROGRESS, "max"),
            Output(ids.OPTIMISE_PROGRESS_TEXT, "children"),
        ],
        progress_default=["0", str(DEFAULT_ITERATIONS), ""],
    ),
)
def run_optimisation(
    set_progress,
    _clicks,
    objective,
    limit_ids,
    limit_values,
    free,
    iterations,
    design_data,
    road_class,
    speed,
    coherence,
):
    design = payload.stored_design("design-store", design_data)
    free = payload.choices("optimise-free-rates", free, RATE_FIELDS)
    objective = payload.text("optimise-objective", objective)
    try:
        limits = parse_limits(limit_ids, limit_values)
        count = check_iterations(iterations)
        road = road_of_controls(road_class, speed, coherence)

        def progress(report: vm.OptimizationProgress) -> None:
            set_progress((str(report.iteration), str(report.max_iterations), progress_text(report)))

        # buildable=False: the buildable limits are boxes of the panel (DEFAULT_LIMITS), which a user
        # may clear; the run keeps exactly the limits the boxes show.
        result = vm.optimize(
            design.vehicle,
            design.rates,
            free,
            road,
            objective,
            limits,
            max_iterations=count,
            progress=progress,
            buildable=False,
        )
    except vm.InfeasibleRequestError as error:
        set_progress(("0", str(DEFAULT_ITERATIONS), "no design found"))
        return no_update, no_update, html.P(f"Infeasible: {error}", className="status warn optimise-error")
    except (TypeError, ValueError) as error:
        set_progress(("0", str(DEFAULT_ITERATIONS), "not run"))
        return no_update, no_update, html.P(f"Not run: {error}", className="status warn optimise-error")
    set_progress((str(result.iterations), str(result.iterations), f"done: {result.iterations} iterations"))
    optimum = Design(design.vehicle, result.optimum)
    return pending_design(optimum, "optimum"), design.to_dict(), optimisation_report(result)
