"""Files a user takes away: the designs compared as CSV, and a self-contained HTML report.

The CSV compares designs line by line. One row per frequency: the union of the designs' own
grids (each dense near its own peaks), every design evaluated by the library at every one of
them. For each design and each channel the figures show, two columns,
``<design>:<output>/<input>:magnitude [<unit>]`` (|H|, in the unit of the plot's magnitude
panel, whatever its log or dB scale: dB is 20 log10 of it) and ``...:phase [deg]`` (unwrapped
along frequency). A value the design leaves zero (round-off beside its output's largest
response at that frequency, `figures.ROUND_OFF`: the gaps of the plot) is written 0, magnitude
and phase alike (numpy's angle of 0), so that every cell is a number. An unstable design has
no frequency response and no columns; the header says so. Above the table, comment lines
(``# ``) say what it holds and give each design's parameters as a small CSV of their own
(design, group, parameter label, value, unit, field name); ``pandas.read_csv(path,
comment="#")`` reads the table alone.
"""

from __future__ import annotations

import csv
import dataclasses
import datetime
import functools
import html as html_text
import io
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd
import plotly.graph_objects as go
from dash import dcc

import vehicle_model as vm
from components.full_car.tables import full_car_modes_table
from components.page.baselines import baseline_sentence, parameter_value
from components.page.design import Design, View
from components.page.design_results import DesignResults, full_car_results, quarter_car_results
from components.page.figures import ROUND_OFF, Curves, FigureSpec, trace_divisor, trace_specs
from components.quarter_car.tab import quarter_car_figure, quarter_modes_table
from components.road.layout import road_metrics, scorecard

PARAMETER_COLUMNS = ("design", "group", "parameter", "value", "unit", "field")
"""The columns of the header's parameter block."""


@dataclass(frozen=True, eq=False)
class ComparedDesign:
    """One design's part in a comparison CSV.

    name : its name in the column headings ("current", "baseline" or a preset's name)
    role : what it is, for the header ("current design", "pinned baseline", "overlay")
    parameters : (group title, parameter dataclass instance) pairs, for the header
    grid_hz : its own frequency grid [Hz], shape (n_freq,); None if it has no response
    respond : its frequency response at any frequencies [Hz]
    static_loads_n : its static tire loads [N], shape (4,), for panels of load per static load
    status : its stability, in words
    """

    name: str
    role: str
    parameters: tuple[tuple[str, object], ...]
    grid_hz: np.ndarray | None
    respond: Callable[[np.ndarray], vm.FrequencyResponse]
    static_loads_n: np.ndarray | None = None
    status: str = "stable"


def full_car_compared(name: str, role: str, design: Design, view: View) -> ComparedDesign:
    results = full_car_results(design, view.f_min_hz, view.f_max_hz)
    return ComparedDesign(
        name,
        role,
        (("Vehicle", design.vehicle), ("Modal suspension rates", design.rates)),
        None if results.response is None else results.response.freq_hz,
        functools.partial(vm.frequency_response, design.vehicle, design.suspension),
        results.static_loads_n,
        results.stability.message,
    )


def quarter_car_compared(name: str, role: str, car: vm.QuarterCar, view: View) -> ComparedDesign:
    response, modes = quarter_car_results(car, view.f_min_hz, view.f_max_hz)
    return ComparedDesign(
        name,
        role,
        (("Quarter car", car),),
        None if response is None else response.freq_hz,
        functools.partial(vm.quarter_car_response, car),
        status=modes.attrs["stability"].message,
    )


def comparison_frame(specs: list[FigureSpec], designs: list[ComparedDesign]) -> pd.DataFrame:
    """The table of the CSV (see the module's docstring): `freq_hz`, then magnitude and phase
    of every channel of `specs`, design after design; no rows if no design has a response."""
    grids = [d.grid_hz for d in designs if d.grid_hz is not None]
    freq_hz = np.unique(np.concatenate(grids)) if grids else np.array([])
    traces = {}  # one column pair per channel, in the figures' order, whichever figure shows it
    for spec in specs:
        for trace in trace_specs(spec, View()):  # the default view shows magnitudes only
            traces.setdefault((trace.channel.output, trace.channel.input), trace)
    columns: dict[str, np.ndarray] = {"freq_hz": freq_hz}
    for design in designs:
        if design.grid_hz is None:
            continue
        curves = Curves(design.respond(freq_hz), design.static_loads_n)
        for (output, input), trace in traces.items():
            values = curves.response[output, input] / trace_divisor(trace, curves)
            zero = curves.channel_negligible(trace.channel)
            stem = f"{design.name}:{output}/{input}"
            columns[f"{stem}:magnitude [{trace.panel.unit}]"] = np.where(zero, 0.0, np.abs(values))
            columns[f"{stem}:phase [deg]"] = np.where(zero, 0.0, vm.phase_deg(values))
    return pd.DataFrame(columns)


def _comment_csv(rows: list[tuple]) -> list[str]:
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerows(rows)
    return ["# " + line for line in buffer.getvalue().splitlines()]


def comparison_csv(title: str, specs: list[FigureSpec], designs: list[ComparedDesign]) -> str:
    """The CSV text: the header block of comment lines, then the table of `comparison_frame`."""
    frame = comparison_frame(specs, designs)
    described = [
        f"{d.name} ({d.role}; {d.status}{'' if d.grid_hz is not None else ': no frequency response, no columns'})"
        for d in designs
    ]
    header = [
        f"# Ride & handling lab: {title}",
        f"# Generated {datetime.datetime.now(datetime.UTC):%Y-%m-%d %H:%M} UTC. Designs: {', '.join(described)}.",
        "# Rows: frequency freq_hz [Hz], the union of the designs' grids; every design is evaluated at every row.",
        "# Columns <design>:<output>/<input>:magnitude [unit] (|H|; dB = 20 log10 |H|) and ...:phase [deg]"
        " (unwrapped along frequency).",
        f"# A response the design leaves zero (below {ROUND_OFF:g} of its output's largest at that frequency)"
        " is written 0, magnitude and phase.",
        "# Parameters of each design:",
    ]
    parameters = [PARAMETER_COLUMNS]
    for design in designs:
        for group, instance in design.parameters:
            values = dataclasses.asdict(instance)
            parameters += [
                (design.name, group, spec.label, repr(float(values[spec.name])), spec.unit, spec.name)
                for spec in vm.parameter_specs(instance)
            ]
    return "\n".join([*header, *_comment_csv(parameters), frame.to_csv(index=False)])


def read_csv_parameters(text: str) -> pd.DataFrame:
    """The parameter block of a comparison CSV's header, one row per parameter of each design."""
    lines = [line[2:] for line in text.splitlines() if line.startswith("# ")]
    start = lines.index(",".join(PARAMETER_COLUMNS))
    return pd.read_csv(io.StringIO("\n".join(lines[start:])))


# --- the HTML report ------------------------------------------------------------------------


def static_html(component) -> str:
    """A read-out as the page shows it, as static HTML: Dash html components become their tags
    (with their classes), a `dcc.Markdown` pipe table (components/full_car/tables.py) an HTML table."""
    if component is None:
        return ""
    if isinstance(component, str | int | float):
        return html_text.escape(str(component))
    if isinstance(component, list | tuple):
        return "".join(static_html(child) for child in component)
    if isinstance(component, dcc.Markdown):
        return _markdown_table(component.children)
    if getattr(component, "_namespace", None) != "dash_html_components":
        raise ValueError(f"cannot write a {type(component).__name__} as static HTML")
    tag = component._type.lower()
    class_name = getattr(component, "className", None)
    attributes = f' class="{html_text.escape(class_name)}"' if class_name else ""
    return f"<{tag}{attributes}>{static_html(getattr(component, 'children', None))}</{tag}>"


def _markdown_table(text: str) -> str:
    lines = [line.strip() for line in text.strip().splitlines()]
    if len(lines) < 2 or not all(line.startswith("|") and line.endswith("|") for line in lines):
        raise ValueError("only a Markdown pipe table can be written as static HTML")

    def cells(line: str, tag: str) -> str:
        return "".join(f"<{tag}>{html_text.escape(c.strip())}</{tag}>" for c in line[1:-1].split("|"))

    rows = [f"<tr>{cells(lines[0], 'th')}</tr>", *(f"<tr>{cells(line, 'td')}</tr>" for line in lines[2:])]
    return f"<table>{''.join(rows)}</table>"


def _parameter_table(title: str, current, baseline=None) -> str:
    """The parameters by label and unit, the baseline's beside them when there is one."""
    now = dataclasses.asdict(current)
    base = dataclasses.asdict(baseline) if baseline is not None else None
    rows = "".join(
        f"<tr><td>{html_text.escape(spec.label)}</td><td>{parameter_value(now[spec.name])}</td>"
        + (f"<td>{parameter_value(base[spec.name])}</td>" if base is not None else "")
        + f"<td>{html_text.escape(spec.unit)}</td></tr>"
        for spec in vm.parameter_specs(current)
    )
    heading = "<th>parameter</th><th>current</th>" + ("<th>baseline</th>" if base is not None else "") + "<th>unit</th>"
    return f"<h3>{title}</h3><table><tr>{heading}</tr>{rows}</table>"


@dataclass(frozen=True)
class QuarterCarReport:
    """The quarter-car tab as the report shows it: its car, the pinned quarter car (or None),
    the presets overlaid and its own view."""

    car: vm.QuarterCar
    view: View
    baseline: vm.QuarterCar | None = None
    overlays: tuple[str, ...] = ()


REPORT_STYLE = """
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1100px; color: #1d2330; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.9em; }
td, th { border: 1px solid #d5d9e0; padding: 0.25em 0.6em; text-align: right; }
td:first-child, th:first-child { text-align: left; }
h1 { font-size: 1.5em; } h2 { font-size: 1.25em; margin-top: 2em; } h3 { font-size: 1.05em; }
"""


def _road_section(design: Design, baseline: Design | None, road: vm.Road | None, road_problem: str) -> list[str]:
    parts = ["<h2>Road and comfort</h2>"]
    if road is None:
        return [*parts, f"<p>No road results: {html_text.escape(road_problem)}</p>"]
    parts.append(
        f"<p>On an ISO 8608 class {road.road_class} road at {road.speed_kmh:.4g} km/h, left/right coherence "
        f"{road.coherence} (the road tab's settings).</p>"
    )
    try:
        current = road_metrics(design, road)
    except vm.UnstableDesignError as error:
        return [*parts, f"<p>No road response: {html_text.escape(str(error))}</p>"]
    base = None
    if baseline is not None:
        try:
            base = road_metrics(baseline, road)
        except vm.UnstableDesignError as error:
            parts.append(f"<p>The baseline has no road response: {html_text.escape(str(error))}</p>")
    return [*parts, static_html(scorecard(current, base))]


def _baseline_paragraph(current: list, baseline: list | None, presets: dict, overlays: tuple, where: str) -> str:
    sentence = baseline_sentence(current, baseline, presets, where)
    shown = f" Overlaid presets: {', '.join(overlays)}." if overlays else ""
    return f"<p>{html_text.escape(sentence + shown)}</p>"


def _quarter_section(
    quarter: QuarterCarReport | None, presets: dict[str, vm.QuarterCar], problem: str, include_plotlyjs: bool
) -> list[str]:
    parts = ["<h2>Quarter car</h2>"]
    if quarter is None:
        return [*parts, f"<p>No quarter-car results: {html_text.escape(problem)}</p>"]
    figure = quarter_car_figure(quarter.car, quarter.view, quarter.overlays, quarter.baseline)
    return [
        *parts,
        _baseline_paragraph(
            [quarter.car],
            None if quarter.baseline is None else [quarter.baseline],
            {name: [car] for name, car in presets.items()},
            quarter.overlays,
            "the quarter-car tab",
        ),
        _parameter_table("Quarter-car parameters", quarter.car, quarter.baseline),
        figure.to_html(full_html=False, include_plotlyjs=include_plotlyjs),
        "<h3>Natural modes</h3>",
        static_html(quarter_modes_table(quarter.car)),
    ]


def html_report(
    design: Design,
    results: DesignResults,
    figures: list[go.Figure],
    *,
    baseline: Design | None,
    overlays: tuple[str, ...],
    presets: dict[str, Design],
    road: vm.Road | None,
    quarter: QuarterCarReport | None,
    quarter_presets: dict[str, vm.QuarterCar],
    road_problem: str = "",
    quarter_problem: str = "",
) -> str:
    """One HTML file, with plotly.js inline so that it opens anywhere, offline: the full car
    (which baseline it shows, parameters, modes and `figures`), its scorecard on the road of
    the road tab (`road`, or None and why not in `road_problem`), and the quarter car (its
    parameters, figure and modes; or None and why not in `quarter_problem`). Tables are
    labelled as the page labels them; `presets` name a baseline that equals one."""
    ride = results.ride
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Ride lab report</title>",
        f"<style>{REPORT_STYLE}</style></head><body>",
        "<h1>Ride and handling lab: design report</h1>",
        f"<p>Generated {datetime.datetime.now(datetime.UTC):%Y-%m-%d %H:%M} UTC.</p>",
        "<h2>Full car</h2>",
        f"<p>Design: {html_text.escape(results.stability.message)}. Front ride {ride.front_hz:.2f} Hz, "
        f"rear ride {ride.rear_hz:.2f} Hz, ratio {ride.front_to_rear_ratio:.2f}.</p>",
        _baseline_paragraph(
            [design.vehicle, design.rates],
            None if baseline is None else [baseline.vehicle, baseline.rates],
            {name: [p.vehicle, p.rates] for name, p in presets.items()},
            overlays,
            "the page",
        ),
        _parameter_table("Vehicle", design.vehicle, baseline.vehicle if baseline else None),
        _parameter_table("Modal suspension rates", design.rates, baseline.rates if baseline else None),
        "<h3>Natural modes</h3>",
        static_html(full_car_modes_table(results)),
        "<h3>Frequency responses</h3>",
        *(figure.to_html(full_html=False, include_plotlyjs=k == 0) for k, figure in enumerate(figures)),
        *_road_section(design, baseline, road, road_problem),
        *_quarter_section(quarter, quarter_presets, quarter_problem, include_plotlyjs=not figures),
        "</body></html>",
    ]
    return "\n".join(parts)
