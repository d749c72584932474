"""The road tab's Optimise panel: minimise one metric of `vm.DESIGN_METRICS` over chosen
modal rates, with limits on others, on the road of the tab's controls (`vm.optimize`).

The run is a background callback (`optimise_callbacks.run_optimisation`): it goes to a
process of its own, reports each iteration in the page and can be cancelled. Its optimum is
loaded as any design is, through the pending-design store (source "optimum"), with the start
pinned as the baseline; a short report (`optimisation_report`) says what changed and which
limits bind.
"""

from __future__ import annotations

import math

from dash import dcc, html

import vehicle_model as vm
from components.page import ids, payload
from components.page.design import RATE_FIELDS
from components.page.formatting import format_number
from vehicle_model.optimize import DEFAULT_ITERATIONS, limit_in_words

RATE_SPECS = {spec.name: spec for spec in vm.parameter_specs(vm.ModalRates)}
DEFAULT_OBJECTIVE = "weighted_accel_rms"
DEFAULT_FREE_RATES = (
    "heave_damping",
    "pitch_damping",
    "roll_damping",
    "heave_absolute_damping",
    "pitch_absolute_damping",
    "roll_absolute_damping",
)
"""The dampers and the skyhook gains: what a comfort optimisation of a given car moves first."""
DEFAULT_LIMITS = {"worst_dynamic_load_coefficient": 0.3, "worst_suspension_travel_rms": 0.015, **vm.BUILDABLE_LIMITS}
"""Road holding and rattle space kept: limits a comfort optimum would otherwise trade away; and
the library's buildable limits (static sag, body frequencies), shown in their boxes so that the
run keeps exactly the limits the panel shows (the callback passes `buildable=False`)."""


def _comparator(name: str) -> str:
    return "≤" if vm.DESIGN_METRICS[name].better == "lower" else "≥"


def metric_menu(component_id: str, value: str) -> dcc.Dropdown:
    """A choice of one of the library's design metrics (`vm.DESIGN_METRICS`), by its label."""
    options = [{"label": m.label, "value": name} for name, m in vm.DESIGN_METRICS.items()]
    return dcc.Dropdown(id=component_id, options=options, value=value, clearable=False, className="optimise-objective")


def count_box(component_id: str, value: int, low: int, high: int) -> dcc.Input:
    """A whole-number box (iterations, points, designs) from `low` to `high`."""
    return dcc.Input(
        id=component_id, type="number", value=value, min=low, max=high, step=1, className="optimise-iterations"
    )


def labelled(*pairs: tuple[str, object]) -> html.Div:
    """A row of controls, each after its label."""
    children = []
    for label, control in pairs:
        children += [html.Span(label, className="control-label"), control]
    return html.Div(className="view-controls", children=children)


def run_actions(label: str, run_id: str, cancel_id: str, *progress: object) -> html.Div:
    """A run's button, its cancel button (enabled while it runs) and its progress."""
    return html.Div(
        className="optimise-actions",
        children=[
            html.Button(label, id=run_id, n_clicks=0, className="button"),
            html.Button("Cancel", id=cancel_id, n_clicks=0, className="button", disabled=True),
            *progress,
        ],
    )


def optimise_panel() -> html.Details:
    """The panel's controls, progress and report (road_view.road_tab includes it)."""
    limit_rows = [
        html.Tr(
            [
                html.Td(metric.label),
                html.Td(_comparator(name)),
                html.Td(
                    dcc.Input(
                        id=ids.control(ids.OPTIMISE_LIMIT, name),
                        type="text",
                        value=format_number(DEFAULT_LIMITS[name], 6) if name in DEFAULT_LIMITS else "",
                        placeholder="no limit",
                        # Read when Run is pressed. Not debounced: dcc.Input's debounce puts the
                        # caret back after each key, late, which swaps keys typed fast.
                        debounce=False,
                        className="optimise-limit",
                    )
                ),
                html.Td(metric.unit),
            ]
        )
        for name, metric in vm.DESIGN_METRICS.items()
    ]
    return html.Details(
        className="optimise-panel",
        open=True,
        children=[
            html.Summary("Optimise the design on this road"),
            labelled(
                ("objective (best value)", metric_menu(ids.OPTIMISE_OBJECTIVE, DEFAULT_OBJECTIVE)),
                ("iterations", count_box(ids.OPTIMISE_ITERATIONS, DEFAULT_ITERATIONS, 1, vm.MAX_ITERATIONS)),
            ),
            html.Table(
                className="scorecard optimise-limits",
                children=[
                    html.Thead(
                        html.Tr([html.Th("limit on"), html.Th(""), html.Th("value (empty: none)"), html.Th("unit")])
                    ),
                    html.Tbody(limit_rows),
                ],
            ),
            html.Span("free rates (the others keep the current design's values)", className="control-label"),
            dcc.Checklist(
                id=ids.OPTIMISE_FREE_RATES,
                options=[{"label": RATE_SPECS[name].label, "value": name} for name in RATE_FIELDS],
                value=list(DEFAULT_FREE_RATES),
                inline=True,
                className="optimise-free-rates",
            ),
            run_actions(
                "Run",
                ids.OPTIMISE_RUN,
                ids.OPTIMISE_CANCEL,
                html.Progress(id=ids.OPTIMISE_PROGRESS, value="0", max=str(DEFAULT_ITERATIONS)),
                html.Span(id=ids.OPTIMISE_PROGRESS_TEXT, className="status"),
            ),
            html.Div(id=ids.OPTIMISE_REPORT, className="optimise-report"),
        ],
    )


def parse_limits(limit_ids: object, values: object) -> dict[str, float]:
    """The typed limits by metric name (empty boxes left out); `ValueError` names a box whose
    text is not a number. The limit's range is the library's to check."""
    names = payload.control_names(ids.OPTIMISE_LIMIT, limit_ids, vm.DESIGN_METRICS)
    if not isinstance(values, list) or len(values) != len(names):
        raise payload.BadRequestPayload(f"the limit boxes must send {len(names)} values")
    limits = {}
    for name, text in zip(names, values, strict=True):
        text = payload.text(f"limit on {name}", text)
        if text is None or not text.strip():
            continue
        try:
            limits[name] = float(text)
        except ValueError:
            metric = vm.DESIGN_METRICS[name]
            raise ValueError(
                f"limit on {name} ({metric.label} [{metric.unit}]) must be a number, got {text!r}"
            ) from None
        if not math.isfinite(limits[name]):
            raise ValueError(f"limit on {name} must be finite, got {text!r}")
    return limits


def check_iterations(value: object) -> int:
    """The iterations box: an integer in [1, `vm.MAX_ITERATIONS`], else `ValueError` saying so."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value != int(value):
        raise ValueError(f"iterations must be a whole number in [1, {vm.MAX_ITERATIONS}], got {value!r}")
    count = int(value)
    if not 1 <= count <= vm.MAX_ITERATIONS:
        raise ValueError(f"iterations = {count}: allowed 1 to {vm.MAX_ITERATIONS} per run")
    return count


def _rate_change(name: str, before: float, after: float) -> str:
    spec = RATE_SPECS[name]
    change = f" ({format_number(100 * (after - before) / abs(before), 3, signed=True)} %)" if before else ""
    return f"{spec.label} {format_number(before, 4)} → {format_number(after, 4)} {spec.unit}{change}"


def optimisation_report(result: vm.OptimizationResult) -> html.Div:
    """What changed, by how much, and which limits bind: the numbers of `result` itself."""
    objective = vm.DESIGN_METRICS[result.objective]
    before, after = result.start_metrics[result.objective], result.optimum_metrics[result.objective]
    changed = [
        _rate_change(name, getattr(result.start, name), getattr(result.optimum, name))
        for name in result.free_rates
        if not math.isclose(getattr(result.start, name), getattr(result.optimum, name), rel_tol=1e-6, abs_tol=1e-9)
    ]
    binding = [limit_in_words(n, result.constraints[n]) for n in result.active_constraints]
    state = "converged" if result.converged else f"stopped before converging ({result.message})"
    return html.Div(
        [
            _start_broke(result),
            html.P(
                f"{objective.label}: {format_number(before, 4)} → {format_number(after, 4)} {objective.unit} "
                f"({format_number(100 * result.objective_change, 3, signed=True)} %), {result.iterations} iterations, "
                f"{result.evaluations} designs computed, {state}. Loaded as the current design; the start is "
                "pinned as the baseline.",
                className="optimise-summary",
            ),
            html.P("Changed: " + ("; ".join(changed) if changed else "nothing (the start is the best found).")),
            html.P("Binding limits: " + (", ".join(binding) if binding else "none.")),
            html.P("At an edge of their range: " + (", ".join(RATE_SPECS[n].label for n in result.rates_at_bounds)))
            if result.rates_at_bounds
            else None,
        ]
    )


def _start_broke(result: vm.OptimizationResult) -> html.P | None:
    """Which limits the start broke, and that meeting them is why the optimum may be worse."""
    broken = result.limits_broken_at_start
    if not broken:
        return None
    values = [
        f"{limit_in_words(n, result.constraints[n])} ({_apart(result.start_metrics[n], result.constraints[n])})"
        for n in broken
    ]
    objective = vm.DESIGN_METRICS[result.objective]
    worse = result.objective_change * (1 if objective.better == "lower" else -1) > 0
    cost = (
        f"; meeting {'it' if len(broken) == 1 else 'them'} is why {objective.short_label} is worse than the start's"
        if worse
        else ""
    )
    return html.P(
        f"The start broke {'; '.join(values)}. The optimum meets every limit{cost}.", className="optimise-start-broke"
    )


def _apart(value: float, limit: float) -> str:
    """`value` to 4 significant figures, or as many more (up to 9) as tell it from `limit`
    (a start at 0.300001 past a limit of 0.3 is not shown as 0.3)."""
    for digits in range(4, 10):
        if format_number(value, digits) != format_number(limit, digits):
            break
    return format_number(value, digits)


def progress_text(report: vm.OptimizationProgress) -> str:
    what = "finding a design that meets the limits" if report.phase == "feasible" else "optimising"
    if report.iteration == 0:
        return f"{what}: {report.evaluations} designs spread over the bounds tried"
    best = "" if report.best_objective is None else f", best so far {format_number(report.best_objective, 4)}"
    return f"{what}: iteration {report.iteration} of at most {report.max_iterations}{best}"
