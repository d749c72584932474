"""The road view: a design on an ISO 8608 road at speed, its comfort and road-holding
scorecard, output spectra, and the comfort / road-holding trade-off of one swept rate."""

from __future__ import annotations

import dataclasses
import functools

import numpy as np
import plotly.graph_objects as go
from dash import dcc, html
from plotly.subplots import make_subplots

import vehicle_model as vm
from components.page import glossary, ids
from components.page.controls import coupling_bounds, parameter_row
from components.page.design import Design
from components.page.figures import BASELINE_DASH, bottom_legend, legend_key
from components.page.formatting import format_number
from components.page.graphs import graph_config
from components.page.theme import BASELINE_COLOR, COLORS, TEMPLATE
from components.road.lqr_reference import LQR_NOTE, focus_ranges, lqr_frontiers, lqr_traces
from components.road.optimise_panel import optimise_panel
from components.road.pareto_panel import pareto_panel
from components.road.settings import DEFAULT_ROAD, ROAD_SPEED_SPEC
from components.road.sweep_panel import sweep_panel

CACHE_SIZE = 32
SWEEP_POINTS = 21
COMFORT_LINES = ((0.315, "not uncomfortable"), (0.63, "a little"), (1.0, "fairly"), (1.6, "uncomfortable"))
"""ISO 2631-1 Annex C boundaries [m/s^2] drawn on the trade-off plot, with the reaction below each."""


@functools.lru_cache(maxsize=CACHE_SIZE)
def road_metrics(design: Design, road: vm.Road) -> vm.RideMetrics:
    return vm.ride_metrics(design.vehicle, design.suspension, road)


def sweep_values(rates: vm.ModalRates, parameter: str) -> np.ndarray:
    """The values a trade-off sweep visits: the slider range of `parameter`, and for a
    coupling rate the range its two rates allow."""
    spec = {s.name: s for s in vm.parameter_specs(vm.ModalRates)}[parameter]
    limits = rates.coupling_limits()
    if parameter in limits:
        low, high = coupling_bounds(limits[parameter])
    else:
        low, high = spec.slider_min, spec.slider_max
        if parameter in COUPLED_PARTNERS:
            # A diagonal rate must stay above coupling^2 / partner, or the matrix is not definite.
            coupling, partner = COUPLED_PARTNERS[parameter]
            values = dataclasses.asdict(rates)
            if values[partner] > 0:
                low = max(low, 1.01 * values[coupling] ** 2 / values[partner])
            high = max(high, low)
    return np.linspace(low, high, SWEEP_POINTS)


COUPLED_PARTNERS = {
    f"{mode}_{kind}": (f"{pair}_{kind}", f"{partner}_{kind}")
    for kind in ("stiffness", "damping")
    for pair, modes in (("heave_pitch", ("heave", "pitch")), ("roll_warp", ("roll", "warp")))
    for mode, partner in (modes, modes[::-1])
}
"""For each diagonal rate of a coupled pair: (its coupling rate, the other diagonal rate)."""


@functools.lru_cache(maxsize=CACHE_SIZE)
def road_sweep(design: Design, road: vm.Road, parameter: str) -> vm.TradeoffSweep:
    """One batched sweep of `parameter` across its range, the rest of the design fixed."""
    return vm.tradeoff_sweep(design.vehicle, design.rates, parameter, sweep_values(design.rates, parameter), road)


CONTACT_LOSS_LIMIT = vm.CONTACT_LOSS_LIMIT
"""The share of time a tire may be without load before the road view calls its results not
physical: the library's rule (`vm.CONTACT_LOSS_LIMIT`, where its reason is written)."""

SCORECARD_DISPLAY = {
    "m": ("mm", 1e3, 1e-3),
    "rad": ("mrad", 1e3, 1e-3),
    "N": ("N", 1.0, 1e-2),
    "m/s^2": ("m/s²", 1.0, 1e-4),
    "-": ("", 1.0, 1e-4),
}
"""How a scorecard unit is shown: (unit shown, factor to it, resolution in it). The resolutions
(1 µm, 1 µrad, 0.01 N, ...) are far below anything a road changes, and keep round-off out."""
CONTACT_LOSS_DISPLAY = ("% of time", 100.0, 1e-3)
"""Shares of time in %, to 0.001 % (what a Gaussian tail says below that is noise)."""

LLTD_HELP = glossary.lltd("N r.m.s.")
ROW_HELP = {
    "lltd_rms": LLTD_HELP,
    **{f"contact_loss_{i}": glossary.CONTACT_LOSS for i in range(1, 5)},
    **{f"dlc_{i}": "Dynamic load coefficient (DLC): r.m.s. dynamic tire load / static tire load" for i in range(1, 5)},
}
"""Hover help on a scorecard row's label: what the thesis's or the standard's term means."""


def _display(metric: str, value: float, unit: str) -> tuple[str, str]:
    shown_unit, factor, resolution = (
        CONTACT_LOSS_DISPLAY if metric.startswith("contact_loss") else SCORECARD_DISPLAY.get(unit, (unit, 1.0, 0.0))
    )
    return format_number(value * factor, 3, resolution=resolution), shown_unit


def unloaded_tires(metrics: vm.RideMetrics) -> tuple[int, ...]:
    """The corners (1..4) whose tire would be without load for more than `CONTACT_LOSS_LIMIT` of the time."""
    return tuple(i + 1 for i, share in enumerate(metrics.contact_loss_share) if share > CONTACT_LOSS_LIMIT)


def validity_warning(metrics: vm.RideMetrics, whose: str = "the current design") -> html.P | None:
    """Where the linear model stops describing `metrics`' design on its road, in words; None
    while every tire stays loaded for all but `CONTACT_LOSS_LIMIT` of the time."""
    corners = unloaded_tires(metrics)
    if not corners:
        return None
    worst = max(metrics.contact_loss_share[i - 1] for i in corners)
    names = ", ".join(vm.CORNER_NAMES[i - 1] for i in corners)
    limit = format_number(100 * CONTACT_LOSS_LIMIT)
    return html.P(
        className="status warn road-validity",
        children=(
            f"Not physical for {whose}: {'tire' if len(corners) == 1 else 'tires'} {names} would be without load up to "
            f"{format_number(100 * worst, 3, resolution=CONTACT_LOSS_DISPLAY[2])} % of the time (more than {limit} %). "
            "The linear model assumes every tire stays on the road, so on this road its tire loads, "
            "suspension travel and comfort are not what the car would do."
        ),
    )


def scorecard(current: vm.RideMetrics, baseline: vm.RideMetrics | None) -> html.Div:
    """The numbers of `RideMetrics.scorecard`, current beside baseline, in readable units;
    above them, a warning for each design a tire of which would leave the road."""
    now = current.scorecard()
    base = baseline.scorecard() if baseline is not None else None
    unloaded = {"current": unloaded_tires(current), "baseline": unloaded_tires(baseline) if baseline else ()}
    rows = [
        html.Tr(
            [
                html.Td("ISO 2631-1 comfort"),
                html.Td(current.comfort, className="comfort"),
                html.Td(baseline.comfort if baseline else "", className="comfort"),
                html.Td(""),
            ]
        )
    ]
    for k, row in enumerate(now.itertuples(index=False)):
        value, unit = _display(row.metric, row.value, row.unit)
        base_value = _display(row.metric, base.value.iloc[k], row.unit)[0] if base is not None else ""
        corner = int(row.metric[-1]) if row.metric.startswith("contact_loss") else None
        rows.append(
            html.Tr(
                [
                    html.Td(row.label, title=ROW_HELP.get(row.metric)),
                    html.Td(value, className="not-physical" if corner in unloaded["current"] else None),
                    html.Td(base_value, className="not-physical" if corner in unloaded["baseline"] else None),
                    html.Td(unit),
                ]
            )
        )
    none_pinned = html.Span("no baseline", className="note", title="Pin a baseline on the full-car tab to compare")
    baseline_heading = "baseline" if baseline is not None else none_pinned
    heading = html.Tr([html.Th("r.m.s. on this road"), html.Th("current"), html.Th(baseline_heading), html.Th("unit")])
    warnings = [validity_warning(current)]
    if baseline is not None:
        warnings.append(validity_warning(baseline, "the baseline"))
    return html.Div(
        [
            *[w for w in warnings if w is not None],
            html.Table(className="scorecard", children=[html.Thead(heading), html.Tbody(rows)]),
            html.P(className="note", children=f"{LLTD_HELP}."),
        ]
    )


SPECTRA_PANELS = (
    ("Driver acceleration", (("driver_accel_weighted", "W_k weighted"), ("driver_accel", "unweighted"))),
    ("Dynamic tire loads", tuple((f"tire_load_{i}", f"tire {i} {vm.CORNER_NAMES[i - 1]}") for i in range(1, 5))),
    (
        "Suspension travel",
        tuple((f"susp_compression_{i}", f"corner {i} {vm.CORNER_NAMES[i - 1]}") for i in range(1, 5)),
    ),
)


def spectra_figure(current: vm.RideMetrics, baseline: vm.RideMetrics | None) -> go.Figure:
    """One-sided PSDs of comfort and road-holding outputs on the road, log-log. Each panel has
    a legend of its own under it (a colour per channel of the panel); the baseline is dashed,
    in the colour of its channel."""
    figure = make_subplots(rows=1, cols=len(SPECTRA_PANELS), subplot_titles=[p[0] for p in SPECTRA_PANELS])
    designs = [(current, "", {})] + ([(baseline, " (baseline)", {"dash": BASELINE_DASH})] if baseline else [])
    legends = {}
    for col, (_title, channels) in enumerate(SPECTRA_PANELS, start=1):
        legend = "legend" if col == 1 else f"legend{col}"
        for metrics, suffix, style in designs:
            response = metrics.response
            for k, (channel, label) in enumerate(channels):
                figure.add_trace(
                    go.Scatter(
                        x=response.freq_hz,
                        y=np.maximum(response[channel], 1e-30),
                        mode="lines",
                        name=label + suffix,
                        legend=legend,
                        legendgroup=f"{legend}-baseline" if suffix else None,
                        showlegend=not suffix,
                        line={"color": COLORS[k], "width": 1.3 if suffix else 1.8, **style},
                        opacity=0.75 if suffix else 1.0,
                        hovertemplate=f"{label}{suffix}<br>%{{x:.3g}} Hz<br>%{{y:.3g}} "
                        f"{response.psd_unit(channel)}<extra></extra>",
                    ),
                    row=1,
                    col=col,
                )
        if baseline is not None:
            axes = "" if col == 1 else str(col)
            figure.add_trace(
                go.Scatter(legend_key("baseline", {"dash": BASELINE_DASH}, legend, axes, group=f"{legend}-baseline"))
            )
        unit = current.response.psd_unit(channels[0][0])
        figure.update_yaxes(type="log", title_text=f"PSD [{unit}]", exponentformat="power", row=1, col=col)
        figure.update_xaxes(type="log", title_text="frequency [Hz]", automargin=True, row=1, col=col)
        domain = figure.layout[f"xaxis{'' if col == 1 else col}"].domain
        # Under its own panel, one entry a line: a row of entries would run into the next panel's.
        legends[legend] = bottom_legend(x=domain[0], orientation="v")
    road = current.road
    figure.update_layout(
        title={"text": f"Spectra on an ISO 8608 class {road.road_class} road at {road.speed_kmh:.0f} km/h", "x": 0.01},
        template=TEMPLATE,
        height=460,
        margin={"l": 64, "r": 16, "t": 64, "b": 8},
        uirevision="road-spectra",
        **legends,
    )
    return figure


SWEEP_LINE_COLOR = "#9aa3b2"
TRADEOFF_NOTES = (
    "a_w: ISO 2631-1 W_k-weighted r.m.s. driver acceleration. DLC: r.m.s. dynamic tire load / static load.",
    f"Open circles: a tire without load more than {format_number(100 * CONTACT_LOSS_LIMIT)} % of the time "
    "(not physical: the linear model assumes contact).",
)


def tradeoff_figure(
    sweep: vm.TradeoffSweep,
    current: vm.RideMetrics,
    baseline: vm.RideMetrics | None,
    frontiers: tuple[vm.LQRFrontier, ...] = (),
) -> go.Figure:
    """Weighted comfort r.m.s. against the worst tire's dynamic load coefficient, as the
    swept rate runs across its range; the current design and the baseline marked, the
    swept designs a tire of which would leave the road (`CONTACT_LOSS_LIMIT`) drawn open, and
    the LQR reference frontier of each axle's quarter car (`frontiers`) for scale."""
    stable = sweep.stable
    worst = sweep.worst_dynamic_load_coefficient[stable]
    unloaded = vm.contact_loss_share(worst) > CONTACT_LOSS_LIMIT
    figure = go.Figure()
    figure.add_trace(
        go.Scatter(
            x=worst,
            y=sweep.weighted_accel_rms[stable],
            mode="lines+markers",
            name=f"{sweep.label} swept",
            marker={
                "color": sweep.values[stable],
                "colorscale": "Viridis",
                "size": 7,
                "symbol": np.where(unloaded, "circle-open", "circle"),
                "showscale": True,
                "colorbar": {"title": {"text": sweep.unit}},
            },
            line={"color": SWEEP_LINE_COLOR},
            customdata=[
                [value, "<br>not physical: a tire leaves the road" if off else ""]
                for value, off in zip(sweep.values[stable].tolist(), unloaded.tolist(), strict=True)
            ],
            hovertemplate=f"{sweep.label} %{{customdata[0]:.4g}} {sweep.unit}<br>worst DLC %{{x:.3f}}<br>"
            "a_w %{y:.3f} m/s²%{customdata[1]}<extra></extra>",
        )
    )
    for trace in lqr_traces(frontiers, "dynamic_load_coefficient"):  # after the sweep, which stays trace 0
        figure.add_trace(trace)
    points = [(current, "current design", "star", COLORS[1])]
    if baseline is not None:
        points.append((baseline, "baseline", "diamond", BASELINE_COLOR))
    for metrics, name, symbol, color in points:
        figure.add_trace(
            go.Scatter(
                x=[max(metrics.dynamic_load_coefficient)],
                y=[metrics.weighted_accel_rms],
                mode="markers",
                name=name,
                marker={"symbol": symbol, "size": 15, "color": color, "line": {"width": 1, "color": "#222"}},
                hovertemplate=f"{name}<br>worst DLC %{{x:.3f}}<br>a_w %{{y:.3f}} m/s²<extra></extra>",
            )
        )
    for level, reaction in COMFORT_LINES:
        figure.add_hline(
            y=level,
            line={"dash": "dot", "color": "#c3c8d0", "width": 1},
            annotation_text=f"{level} m/s² ({reaction} below)",
            annotation_position="top left",
            annotation_font={"size": 10, "color": "#7a8190"},
        )
    designs = [(max(m.dynamic_load_coefficient), m.weighted_accel_rms) for m, *_ in points]
    x_range, y_range = focus_ranges(
        np.append(worst, [d[0] for d in designs]),
        np.append(sweep.weighted_accel_rms[stable], [d[1] for d in designs]),
        frontiers,
        "dynamic_load_coefficient",
    )
    figure.update_xaxes(range=x_range)
    figure.update_yaxes(range=y_range)
    figure.update_layout(
        title={"text": f"Comfort vs road holding as {sweep.label.lower()} varies", "x": 0.01},
        # Short axis titles: the y title runs along the plot's height and must not reach the title.
        xaxis={"title": {"text": "worst tire's dynamic load coefficient DLC [-]"}, "automargin": True},
        yaxis={"title": {"text": "a_w [m/s²]"}, "automargin": True},
        template=TEMPLATE,
        height=440,
        margin={"l": 64, "r": 16, "t": 64, "b": 8},
        legend=bottom_legend(TRADEOFF_NOTES + ((LQR_NOTE,) if frontiers else ())),
        uirevision=f"tradeoff-{sweep.parameter}",
    )
    return figure


def road_tab() -> html.Div:
    """Controls for the road and the swept rate, then the scorecard and the two figures.
    Filled in by a callback when the tab is opened (and kept live while it is open)."""
    rate_options = [{"label": spec.label, "value": spec.name} for spec in vm.parameter_specs(vm.ModalRates)]
    return html.Div(
        className="road-view",
        children=[
            html.Div(
                className="view-controls",
                children=[
                    html.Span("ISO 8608 road class", className="control-label"),
                    dcc.Dropdown(
                        id=ids.ROAD_CLASS,
                        options=[{"label": f"class {c}", "value": c} for c in vm.ROAD_CLASSES],
                        value=DEFAULT_ROAD["road_class"],
                        clearable=False,
                        className="road-class-menu",
                    ),
                    html.Div(
                        parameter_row(ids.ROAD, ROAD_SPEED_SPEC, DEFAULT_ROAD["speed_kmh"]), className="road-speed"
                    ),
                    html.Span("left/right coherence", className="control-label"),
                    dcc.RadioItems(
                        id=ids.ROAD_COHERENCE,
                        options=[
                            {"label": "isotropic road", "value": "isotropic"},
                            {"label": "identical tracks", "value": "full"},
                            {"label": "independent", "value": "independent"},
                        ],
                        value=DEFAULT_ROAD["coherence"],
                        inline=True,
                        className="radio",
                    ),
                ],
            ),
            dcc.Store(id=ids.ROAD_DESIGN),
            html.Div(id=ids.ROAD_STATUS, className="status"),
            html.Div(
                className="road-grid",
                children=[
                    html.Div(
                        [
                            html.Div(id=ids.ROAD_SCORECARD),
                            html.H4("Active, semi-active, passive", className="road-subheading"),
                            html.Span(id=ids.ROAD_CONTROL_COMPARISON_STATUS, className="status"),
                            html.Div(id=ids.ROAD_CONTROL_COMPARISON),
                        ]
                    ),
                    html.Div(
                        [
                            html.Div(
                                className="view-controls",
                                children=[
                                    html.Span("sweep", className="control-label"),
                                    dcc.Dropdown(
                                        id=ids.TRADEOFF_PARAMETER,
                                        options=rate_options,
                                        value=DEFAULT_ROAD["sweep"],
                                        clearable=False,
                                        className="tradeoff-menu",
                                    ),
                                ],
                            ),
                            dcc.Graph(
                                id=ids.TRADEOFF_FIGURE,
                                config=graph_config("tradeoff", size=None),
                            ),
                        ]
                    ),
                ],
            ),
            optimise_panel(),
            pareto_panel(),
            sweep_panel(),
            dcc.Graph(
                id=ids.ROAD_SPECTRA,
                config=graph_config("road-spectra", size=None),
            ),
            html.P(
                className="note",
                children=(
                    "Random road input: ISO 8608 displacement PSD (waviness 2) at the chosen speed, rear wheels "
                    "delayed by wheelbase / speed, left and right tracks coherent as on an isotropic surface "
                    "(Dodds & Robson). R.m.s. values integrate 0.1-100 Hz. Comfort: ISO 2631-1 W_k weighting and "
                    "its Annex C wording. Road holding: dynamic load coefficient and the Gaussian share of time "
                    "a tire would be unloaded."
                ),
            ),
        ],
    )


def road_outputs(design: Design, baseline: Design | None, road: vm.Road, parameter: str):
    """(scorecard, spectra figure, trade-off figure, status) for the road view."""
    try:
        current = road_metrics(design, road)
    except vm.UnstableDesignError as error:
        return None, go.Figure(), go.Figure(), f"No road response: {error}"
    base = None
    if baseline is not None:
        try:
            base = road_metrics(baseline, road)
        except vm.UnstableDesignError:
            base = None
    sweep = road_sweep(design, road, parameter)
    current_value = dataclasses.asdict(design.rates)[parameter]
    status = (
        f"Swept {sweep.label.lower()} over {format_number(sweep.values[0], 4)} to "
        f"{format_number(sweep.values[-1], 4)} {sweep.unit} (current {format_number(current_value, 4)})."
    )
    tradeoff = tradeoff_figure(sweep, current, base, lqr_frontiers(design.vehicle, road))
    return scorecard(current, base), spectra_figure(current, base), tradeoff, status
