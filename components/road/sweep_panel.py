"""The road tab's sweep view: a Latin hypercube of designs over the Optimise panel's free rates
(`vm.latin_hypercube_designs`, `vm.design_sweep`), drawn as a scatter of two metrics coloured
by a third. A box or lasso selection narrows the designs and says the ranges of the rates
they span; a click on a design loads it.

The swept box of each free rate is `sweep_box`: half to twice the current value (a rate at
zero, such as an absolute damping left off, from zero to its slider's top; a coupling rate
within half its coupling limit either side). Designs of the hypercube that are not valid (a
coupled block not definite) are left out and counted. The sweep is computed in the background
(`explore_callbacks.run_sweep`) and kept in a store (`sweep_to_store`).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pandas as pd
import plotly.graph_objects as go
from dash import dcc, html

import vehicle_model as vm
from components.page import ids
from components.page.design import Design
from components.page.figures import bottom_legend
from components.page.formatting import format_number
from components.page.graphs import graph_config
from components.page.theme import TEMPLATE
from components.road.optimise_panel import count_box, labelled, metric_menu, run_actions
from components.road.pareto_panel import HIDDEN, metric_axis_title

DEFAULT_DESIGNS = 2000
MAX_DESIGNS = 5000
"""Most designs one sweep of the page may ask for (the library allows far more: `vm.design_sweep`
on a Dask cluster, README)."""
DEFAULT_AXES = ("worst_dynamic_load_coefficient", "weighted_accel_rms", "worst_suspension_travel_rms")
RATE_SPECS = {spec.name: spec for spec in vm.parameter_specs(vm.ModalRates)}
COUPLINGS = {"heave_pitch": ("heave", "pitch"), "roll_warp": ("roll", "warp")}


def sweep_panel() -> html.Details:
    return html.Details(
        className="optimise-panel sweep-panel",
        open=True,
        children=[
            html.Summary("Design sweep"),
            labelled(
                ("x", metric_menu(ids.SWEEP_X, DEFAULT_AXES[0])),
                ("y", metric_menu(ids.SWEEP_Y, DEFAULT_AXES[1])),
                ("colour", metric_menu(ids.SWEEP_COLOR, DEFAULT_AXES[2])),
                ("designs", count_box(ids.SWEEP_DESIGNS, DEFAULT_DESIGNS, 1, MAX_DESIGNS)),
            ),
            html.P(
                className="note",
                children="Latin hypercube over the Optimise panel's free rates, each from half to twice its current "
                "value (a rate at zero from zero to its slider's top). Box or lasso select to narrow the designs; "
                "click a design to load it.",
            ),
            run_actions("Sweep", ids.SWEEP_RUN, ids.SWEEP_CANCEL, html.Span(id=ids.SWEEP_PROGRESS, className="status")),
            html.Div(id=ids.SWEEP_REPORT, className="optimise-report"),
            dcc.Store(id=ids.SWEEP_STORE),
            dcc.Graph(id=ids.SWEEP_FIGURE, style=HIDDEN, config=graph_config("sweep", size=None), figure=go.Figure()),
            html.Div(id=ids.SWEEP_SELECTION, className="optimise-report"),
        ],
    )


def check_designs(value: object) -> int:
    """The designs box: a whole number in [1, `MAX_DESIGNS`], else `ValueError` saying so."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value != int(value):
        raise ValueError(f"designs must be a whole number in [1, {MAX_DESIGNS}], got {value!r}")
    if not 1 <= int(value) <= MAX_DESIGNS:
        raise ValueError(f"designs = {int(value)}: allowed 1 to {MAX_DESIGNS} per sweep in the page")
    return int(value)


def sweep_box(rates: vm.ModalRates, free: tuple[str, ...]) -> dict[str, tuple[float, float]]:
    """The swept range of each free rate around the design `rates` (module docstring)."""
    values = dataclasses.asdict(rates)
    box = {}
    for name in free:
        spec, value = RATE_SPECS[name], values[name]
        pair = next((p for p in COUPLINGS if name.startswith(p + "_")), None)
        if pair is not None:
            kind = name.removeprefix(pair + "_")
            a, b = (values[f"{mode}_{kind}"] for mode in COUPLINGS[pair])
            half = 0.5 * math.sqrt(max(a * b, 0.0))
            low, high = value - half, value + half
        elif value > 0:
            low, high = 0.5 * value, 2.0 * value
        else:
            low, high = 0.0, spec.slider_max
        low, high = max(low, spec.low), min(high, spec.high)
        box[name] = (low, high) if high > low else (low, low + max(abs(low), 1.0) * 1e-3)
    return box


def valid_designs(designs: pd.DataFrame, base: vm.ModalRates) -> pd.DataFrame:
    """The rows of `designs` that, with the other rates of `base`, are valid `ModalRates`."""
    base_values = dataclasses.asdict(base)
    keep = []
    for row in designs.itertuples(index=False):
        try:
            vm.ModalRates(**{**base_values, **row._asdict()})
        except ValueError:
            keep.append(False)
        else:
            keep.append(True)
    return designs[np.array(keep, dtype=bool)].reset_index(drop=True)


def sweep_to_store(sweep: vm.DesignSweep, design: Design, road_data: dict, asked: int) -> dict:
    frame = sweep.frame
    return {
        "base": design.to_dict(),
        "road": road_data,
        "asked": asked,
        "rates": list(sweep.rates),
        "values": frame[list(sweep.rates)].to_numpy().tolist(),
        "stable": frame["stable"].astype(bool).tolist(),
        "metrics": {name: frame[name].tolist() for name in vm.DESIGN_METRICS},
    }


def stored_design(stored: dict, index: int) -> Design:
    """Design `index` of a stored sweep: the base design with that row's rates
    (`ValueError` or `DesignFormatError` if the store does not hold one)."""
    base = Design.from_values(stored["base"]["vehicle"], stored["base"]["modal_rates"])
    row = dict(zip(stored["rates"], stored["values"][index], strict=True))
    return Design(base.vehicle, vm.ModalRates(**{**dataclasses.asdict(base.rates), **row}))


def sweep_figure(stored: dict, x_name: str, y_name: str, color_name: str, points: list) -> go.Figure:
    """The stable designs of a stored sweep, `y_name` against `x_name` coloured by
    `color_name`, with the `points` (name, metrics, symbol, colour) of the current design and
    the baseline."""
    stable = np.array(stored["stable"], dtype=bool)
    index = np.flatnonzero(stable)
    metrics = {name: np.array(stored["metrics"][name], dtype=float)[index] for name in (x_name, y_name, color_name)}
    color = vm.DESIGN_METRICS[color_name]
    figure = go.Figure(
        go.Scatter(  # SVG, not WebGL: a few thousand points draw fast, and headless browsers have no GPU
            x=metrics[x_name],
            y=metrics[y_name],
            mode="markers",
            name=f"{index.size} designs swept",
            customdata=index,
            marker={
                "size": 5,
                "color": metrics[color_name],
                "colorscale": "Viridis",
                "showscale": True,
                "colorbar": {"title": {"text": f"{color.short_label} [{color.unit}]", "side": "right"}},
            },
            hovertemplate="design %{customdata}<br>%{x:.4g}, %{y:.4g}<br>"
            f"{color_name} %{{marker.color:.4g}}<extra></extra>",
        )
    )
    for name, values, symbol, marker_color in points:
        figure.add_trace(
            go.Scatter(
                x=[values[x_name]],
                y=[values[y_name]],
                mode="markers",
                name=name,
                marker={"symbol": symbol, "size": 15, "color": marker_color, "line": {"width": 1, "color": "#222"}},
                hovertemplate=f"{name}<br>%{{x:.4g}}, %{{y:.4g}}<extra></extra>",
            )
        )
    x_label, y_label = (vm.DESIGN_METRICS[name].short_label for name in (x_name, y_name))
    figure.update_layout(
        title={"text": f"{index.size} designs: {y_label} vs {x_label}", "x": 0.01},
        xaxis={"title": {"text": metric_axis_title(x_name)}, "automargin": True},
        yaxis={"title": {"text": metric_axis_title(y_name)}, "automargin": True},
        template=TEMPLATE,
        height=480,
        margin={"l": 64, "r": 16, "t": 64, "b": 8},
        dragmode="select",
        legend=bottom_legend(),
        uirevision=f"sweep-{x_name}-{y_name}",
    )
    return figure


def selection_summary(stored: dict, selected: list[int]) -> str:
    """How many designs a selection holds and the range of each swept rate over them."""
    if not selected:
        return "Select designs (box or lasso) to see the ranges of their rates."
    values = np.array(stored["values"], dtype=float)[selected]
    ranges = [
        f"{RATE_SPECS[name].label} {format_number(values[:, k].min(), 4)} to {format_number(values[:, k].max(), 4)} "
        f"{RATE_SPECS[name].unit}"
        for k, name in enumerate(stored["rates"])
    ]
    return f"{len(selected)} designs selected: " + "; ".join(ranges) + "."
