"""The road tab's Pareto panel: the trade-off front of two metrics (`vm.pareto_front`) over
the Optimise panel's free rates and limits, drawn with the current design, the baseline and,
where the axes are comfort against road holding or travel, the LQR reference frontier.

The front is computed in the background (`explore_callbacks.run_pareto`) and kept in a store
(`front_to_store`); the figure is drawn from it with the current design and baseline as they
are now (`pareto_figure`), and a click on a point of the front loads its design.
"""

from __future__ import annotations

import numpy as np
import plotly.graph_objects as go
from dash import dcc, html

import vehicle_model as vm
from components.page import ids, payload
from components.page.design import Design
from components.page.figures import bottom_legend
from components.page.graphs import graph_config
from components.page.theme import COLORS, TEMPLATE
from components.road.lqr_reference import LQR_NOTE, focus_ranges, lqr_traces
from components.road.optimise_panel import count_box, labelled, metric_menu, run_actions

HIDDEN = {"display": "none"}
"""An empty plot's style: it is shown with its first figure (`explore_callbacks`)."""
SHOWN: dict = {}
DEFAULT_AXES = ("worst_dynamic_load_coefficient", "weighted_accel_rms")
DEFAULT_POINTS = 5
PARETO_ITERATIONS = 30
"""SLSQP iterations of each optimisation of a front (the front runs up to `vm.MAX_PARETO_POINTS`)."""
LQR_FIELDS = {"worst_dynamic_load_coefficient": "dynamic_load_coefficient", "worst_suspension_travel_rms": "travel_rms"}
"""The x metrics against which the LQR frontier is drawn (its y is the W_k-weighted acceleration)."""


def pareto_panel() -> html.Details:
    return html.Details(
        className="optimise-panel pareto-panel",
        open=True,
        children=[
            html.Summary("Pareto front of two metrics"),
            labelled(
                ("x", metric_menu(ids.PARETO_X, DEFAULT_AXES[0])),
                ("y", metric_menu(ids.PARETO_Y, DEFAULT_AXES[1])),
                ("points", count_box(ids.PARETO_POINTS, DEFAULT_POINTS, 3, vm.MAX_PARETO_POINTS)),
            ),
            html.P(
                className="note",
                children=f"Over the free rates and within the limits of the Optimise panel (a limit on an axis is "
                f"left out); {PARETO_ITERATIONS} iterations per point. Click a point of the front to load its design.",
            ),
            run_actions(
                "Compute front",
                ids.PARETO_RUN,
                ids.PARETO_CANCEL,
                html.Span(id=ids.PARETO_PROGRESS, className="status"),
            ),
            html.Div(id=ids.PARETO_REPORT, className="optimise-report"),
            dcc.Store(id=ids.PARETO_STORE),
            dcc.Graph(id=ids.PARETO_FIGURE, style=HIDDEN, config=graph_config("pareto", size=None), figure=go.Figure()),
        ],
    )


def front_to_store(front: vm.ParetoFront, design: Design, road: vm.Road, free: tuple[str, ...]) -> dict:
    """What the page keeps of a front: its metrics, its designs' rates, the car and road."""
    return {
        "x_metric": front.x_metric,
        "y_metric": front.y_metric,
        "x": front.x.tolist(),
        "y": front.y.tolist(),
        "designs": [Design(design.vehicle, rates).to_dict() for rates in front.designs],
        "start": design.to_dict(),
        "road": road_to_store(road),
        "free_rates": list(free),
    }


def road_to_store(road: vm.Road) -> dict:
    return {"road_class": road.road_class, "speed": road.speed, "coherence": road.coherence}


def road_from_store(data: object) -> vm.Road:
    """The road a store holds; `BadRequestPayload` for anything else."""
    if not isinstance(data, dict) or data.keys() != {"road_class", "speed", "coherence"}:
        raise payload.BadRequestPayload("the store does not hold a road")
    road_class = payload.choice("road class", data["road_class"], vm.ROAD_CLASSES)
    coherence = payload.choice("road coherence", data["coherence"], vm.COHERENCE_MODELS)
    speed = payload.number_or_empty("road speed", data["speed"])
    try:
        return vm.Road.iso8608(road_class, speed=speed, coherence=coherence)
    except (TypeError, ValueError) as error:
        raise payload.BadRequestPayload(f"the store's road: {error}") from None


def metric_axis_title(name: str) -> str:
    """The metric's name and unit: short, so that the y title stays clear of the plot's title."""
    metric = vm.DESIGN_METRICS[name]
    return f"{metric.short_label} [{metric.unit}]"


def pareto_figure(
    stored: dict,
    points: list[tuple[str, dict[str, float], str, str]],
    frontiers: tuple[vm.LQRFrontier, ...],
) -> go.Figure:
    """The front of `stored` (`front_to_store`), the `points` (name, metrics, symbol, colour)
    of the current design and the baseline, and the LQR `frontiers` where the axes allow."""
    x_name, y_name = stored["x_metric"], stored["y_metric"]
    x, y = np.array(stored["x"], dtype=float), np.array(stored["y"], dtype=float)
    figure = go.Figure()
    lqr_field = LQR_FIELDS.get(x_name) if y_name == "weighted_accel_rms" else None
    shown = frontiers if lqr_field else ()
    for trace in lqr_traces(shown, lqr_field or ""):
        figure.add_trace(trace)
    figure.add_trace(
        go.Scatter(
            x=x,
            y=y,
            mode="lines+markers",
            name="Pareto front (click a point to load it)",
            marker={"size": 10, "color": COLORS[0]},
            line={"color": COLORS[0], "width": 1},
            customdata=np.arange(x.size),
            hovertemplate="design %{customdata}<br>%{x:.4g}, %{y:.4g}<extra>front</extra>",
        )
    )
    for name, values, symbol, color in points:
        figure.add_trace(
            go.Scatter(
                x=[values[x_name]],
                y=[values[y_name]],
                mode="markers",
                name=name,
                marker={"symbol": symbol, "size": 15, "color": color, "line": {"width": 1, "color": "#222"}},
                hovertemplate=f"{name}<br>%{{x:.4g}}, %{{y:.4g}}<extra></extra>",
            )
        )
    if shown:
        x_range, y_range = focus_ranges(
            np.append(x, [p[1][x_name] for p in points]), np.append(y, [p[1][y_name] for p in points]), shown, lqr_field
        )
        figure.update_xaxes(range=x_range)
        figure.update_yaxes(range=y_range)
    figure.update_layout(
        title={"text": f"Pareto front: {vm.DESIGN_METRICS[y_name].label} vs {vm.DESIGN_METRICS[x_name].label}",
               "x": 0.01},
        xaxis={"title": {"text": metric_axis_title(x_name)}, "automargin": True},
        yaxis={"title": {"text": metric_axis_title(y_name)}, "automargin": True},
        template=TEMPLATE,
        height=440,
        margin={"l": 64, "r": 16, "t": 64, "b": 8},
        legend=bottom_legend((LQR_NOTE,) if shown else ()),
        uirevision=f"pareto-{x_name}-{y_name}",
    )  # fmt: skip
    return figure
