"""Bode figures of the full car and the quarter car: pure functions of results and a view.

A figure is a row of panels (one y unit each), magnitude on top and phase below on demand.
Its traces come in a fixed order, the current design's first, so that a rate move replaces
only their arrays (the page does it itself, `components/full_car/live.py`) while baselines and
overlays stay as drawn.
"""

from __future__ import annotations

import base64
import dataclasses
import functools
import math
import textwrap
from dataclasses import dataclass

import numpy as np

import vehicle_model as vm
from components.page import glossary
from components.page.design import View
from components.page.design_results import CACHE_SIZE, DesignResults
from components.page.theme import COLORS, LEGEND_KEY_COLOR, with_theme

BASELINE_DASH = "dash"
OVERLAY_DASHES = ("dot", "dashdot", "longdashdot", "6px,3px,2px,3px,2px,3px")
"""Line styles of the designs drawn beside the current one (solid), each in the channel's colour;
none a long dash alone, which a legend's short sample of the line shows as solid."""
MODE_LABELS = {"heave": "heave", "pitch": "pitch", "roll": "roll", "warp": "warp"}


@dataclass(frozen=True)
class Channel:
    output: str
    input: str
    label: str


@dataclass(frozen=True)
class Panel:
    """Channels that share one y axis, and its unit (per unit road input)."""

    title: str
    channels: tuple[Channel, ...]
    unit: str
    per_static_load: bool = False  # tire loads as a fraction of each tire's static load


def full_car_panel(title: str, channels: tuple[Channel, ...], *, per_static_load: bool = False) -> Panel:
    input_unit = vm.MODAL_UNITS[channels[0].input]
    unit = f"1/{input_unit}" if per_static_load else vm.channel_unit(vm.OUTPUT_UNITS[channels[0].output], input_unit)
    return Panel(title, channels, unit, per_static_load)


@dataclass(frozen=True)
class FigureSpec:
    group: str
    title: str
    panels: tuple[Panel, ...]


FIGURE_GROUPS = ("body", "driver", "suspension", "transfer", "tires")


def _cross(mode: str, input_mode: str) -> str:
    return "" if mode == input_mode else " (cross)"


def figure_spec(group: str, view: View) -> FigureSpec:
    """Which channels figure `group` shows for the view's road input mode."""
    m = view.input_mode
    if group == "body":
        return FigureSpec(
            group,
            f"Body motion due to road {m}",
            (
                full_car_panel("Body heave", (Channel("body_heave", m, f"heave{_cross('heave', m)}"),)),
                full_car_panel(
                    "Body pitch and roll",
                    (
                        Channel("body_pitch", m, f"pitch{_cross('pitch', m)}"),
                        Channel("body_roll", m, f"roll{_cross('roll', m)}"),
                    ),
                ),
            ),
        )
    if group == "driver":
        return FigureSpec(
            group,
            f"Driver vertical acceleration due to road {m}",
            (full_car_panel("Driver acceleration", (Channel("driver_accel", m, "driver seat"),)),),
        )
    if group == "suspension":
        return FigureSpec(
            group,
            f"Suspension compression due to road {m}",
            (
                full_car_panel("Heave compression", (Channel("susp_heave", m, f"heave{_cross('heave', m)}"),)),
                full_car_panel(
                    "Pitch, roll and warp compression",
                    tuple(Channel(f"susp_{k}", m, f"{k}{_cross(k, m)}") for k in ("pitch", "roll", "warp")),
                ),
            ),
        )
    if group == "transfer":
        # The thesis's roadholding figures: fixed inputs, whatever the selected mode.
        return FigureSpec(
            group,
            "Tire load transfer",
            (
                full_car_panel(
                    "Fore/aft, road heave", (Channel("fore_aft_transfer", "heave", "fore/aft due to heave"),)
                ),
                full_car_panel(
                    "Fore/aft, road pitch", (Channel("fore_aft_transfer", "pitch", "fore/aft due to pitch"),)
                ),
                full_car_panel(
                    "LLTD, road roll and warp",
                    (Channel("lltd", "roll", "LLTD due to roll"), Channel("lltd", "warp", "LLTD due to warp")),
                ),
            ),
        )
    if group == "tires":
        fraction = view.tire_load_unit == "fraction"
        title = "Dynamic tire load" + (" / static load" if fraction else "")
        return FigureSpec(
            group,
            f"{title} due to road {m}",
            (
                full_car_panel(
                    title,
                    tuple(Channel(f"tire_load_{i}", m, f"tire {i} {vm.CORNER_NAMES[i - 1]}") for i in range(1, 5)),
                    per_static_load=fraction,
                ),
            ),
        )
    raise ValueError(f"unknown figure group {group!r}: allowed {', '.join(FIGURE_GROUPS)}")


@dataclass(frozen=True)
class TraceSpec:
    """One trace of the current design: which channel, magnitude or phase, and where."""

    channel: Channel
    panel: Panel
    quantity: str  # "magnitude" or "phase"
    row: int
    col: int
    color: str


def trace_specs(spec: FigureSpec, view: View) -> list[TraceSpec]:
    traces = []
    channels = [(col, panel, channel) for col, panel in enumerate(spec.panels, start=1) for channel in panel.channels]
    if len(channels) > len(COLORS):
        raise ValueError(f"figure {spec.group!r} has {len(channels)} channels, more than the {len(COLORS)} colours")
    for k, (col, panel, channel) in enumerate(channels):
        color = COLORS[k]  # one colour per channel across the figure: the legend is shared
        traces.append(TraceSpec(channel, panel, "magnitude", 1, col, color))
        if view.show_phase:
            traces.append(TraceSpec(channel, panel, "phase", 2, col, color))
    return traces


def trace_meta(group: str, trace: TraceSpec, design: str = "") -> str:
    """The stable id of `trace` of `design` ("": the current one) in the figure of `group`, put
    on the trace as its Plotly `meta` (plotly.py strips a `uid`): the page finds the traces it
    patches by it, not by their position."""
    return f"{group}/{design or 'current'}/{trace.col}/{trace.channel.output}/{trace.channel.input}/{trace.quantity}"


@dataclass(frozen=True, eq=False)
class Curves:
    """What one design contributes to a figure: its response (None if unstable), the static
    tire loads for per-static-load panels, and a word on its stability for the title."""

    response: vm.FrequencyResponse | None
    static_loads_n: np.ndarray | None = None
    status: str = "stable"

    @functools.cached_property
    def negligible(self) -> np.ndarray:
        """Where each channel is round-off beside its output's largest response at the same
        frequency, shape (n_freq, n_outputs, n_inputs); per frequency, so that an undamped
        resonance's peak does not blank the rest of the band. Empty for an unstable design."""
        if self.response is None:
            return np.zeros((0, 0, 0), dtype=bool)
        magnitude = np.abs(self.response.values)
        return magnitude <= ROUND_OFF * magnitude.max(axis=2, keepdims=True)

    @functools.cached_property
    def exact_zeros(self) -> np.ndarray:
        """Which channels the design leaves exactly zero (round-off at every frequency), shape
        (n_outputs, n_inputs)."""
        return self.negligible.all(axis=0)

    def channel_negligible(self, channel: Channel) -> np.ndarray:
        return self.negligible[(slice(None), *self.response.channel_index(channel.output, channel.input))]


@functools.lru_cache(maxsize=CACHE_SIZE)
def full_car_curves(results: DesignResults) -> Curves:
    """The design's curves; cached with its results, so that the masks above are computed once."""
    return Curves(results.response, results.static_loads_n, results.stability.message)


def trace_divisor(trace: TraceSpec, curves: Curves) -> float:
    """What a trace's response is divided by: its tire's static load [N] on a panel of loads per
    static load, otherwise 1."""
    if not trace.panel.per_static_load:
        return 1.0
    corner = int(trace.channel.output.rsplit("_", 1)[1]) - 1
    return float(curves.static_loads_n[corner])


def _channel_values(trace: TraceSpec, curves: Curves, view: View) -> tuple[np.ndarray, np.ndarray]:
    """(freq_hz, y) of one trace, in the view's scale; empty for an unstable design."""
    response = curves.response
    if response is None:
        return np.array([]), np.array([])
    values = response[trace.channel.output, trace.channel.input]
    negligible = curves.channel_negligible(trace.channel)
    if trace.quantity == "phase":
        return response.freq_hz, np.where(negligible, np.nan, vm.phase_deg(values))
    if trace.panel.per_static_load:
        values = values / trace_divisor(trace, curves)
    magnitude = np.abs(values)
    shown = vm.magnitude_db(magnitude) if view.scale == "db" else magnitude
    return response.freq_hz, np.where(negligible, np.nan, shown)


ROUND_OFF = 1e-9
"""Relative size below which a response is round-off of an exact zero (the roll of a
laterally symmetric car due to road heave, say); it is left out of the plot, not drawn as noise."""


def is_exact_zero(curves: Curves, channel: Channel) -> bool:
    """Whether the design leaves the channel exactly zero (round-off at every frequency)."""
    if curves.response is None:
        return False
    return bool(curves.exact_zeros[curves.response.channel_index(channel.output, channel.input)])


def _trace_unit(trace: TraceSpec, view: View) -> str:
    if trace.quantity == "phase":
        return "deg"
    return f"dB re 1 {trace.panel.unit}" if view.scale == "db" else trace.panel.unit


def _trace_name(trace: TraceSpec, curves: Curves, suffix: str = "") -> str:
    """The legend name: the channel's label, marked "≡ 0" when the design leaves it exactly zero."""
    return trace.channel.label + (" ≡ 0" if is_exact_zero(curves, trace.channel) else "") + suffix


def _hovertemplate(name: str, trace: TraceSpec, view: View) -> str:
    notes = "".join(f"<br><i>{note}</i>" for note in _channel_notes(trace.channel))
    return f"{name}<br>%{{x:.4g}} Hz<br>%{{y:.4g}} {_trace_unit(trace, view)}{notes}<extra></extra>"


def _channel_notes(channel: Channel) -> tuple[str, ...]:
    """What the hover over a channel's curve explains: a cross term, the thesis's LLTD."""
    notes = []
    if "(cross)" in channel.label:
        notes.append(glossary.CROSS)
    if channel.output == "lltd":
        notes.append(glossary.LLTD_SHORT)
    return tuple(notes)


def legend_notes(spec: FigureSpec, names: list[str]) -> tuple[str, ...]:
    """The terms a figure's legend entries use, explained in a line each under the legend's
    title: "(cross)", "≡ 0" and the thesis's LLTD, where they appear."""
    notes = []
    if any("(cross)" in name for name in names):
        notes.append(glossary.CROSS)
    if any("≡ 0" in name for name in names):
        notes.append(glossary.EXACT_ZERO)
    if any(channel.output == "lltd" for panel in spec.panels for channel in panel.channels):
        notes.append(glossary.LLTD_SHORT)
    return tuple(notes)


def without_empty_panels(spec: FigureSpec, curves: list[Curves]) -> FigureSpec | None:
    """`spec` without the panels every design of `curves` leaves exactly zero (the heave of a
    laterally symmetric car due to road roll), which would be drawn empty; None if no panel is
    left. For a slide, which has no room for an empty panel and no hover to explain it."""
    panels = tuple(
        panel
        for panel in spec.panels
        if any(not is_exact_zero(c, channel) for c in curves for channel in panel.channels)
    )
    return dataclasses.replace(spec, panels=panels) if panels else None


def _title(spec: FigureSpec, curves: Curves) -> str:
    if curves.response is None:
        return f"{spec.title}: design {curves.status.split(':')[0]}, no frequency response"
    return spec.title


VERTICAL_SPACING = 0.08
HORIZONTAL_SPACING = 0.09
ROW_HEIGHTS = (0.62, 0.38)
"""Of magnitude and phase rows, when the phase is shown."""
PANEL_TITLE_FONT = {"size": 16}
NOTE_FONT = {"size": 11, "color": "#5d6675"}
LEGEND_NOTE_HEIGHT_PX = 15
"""Of one line of `legend_notes`, added to a figure's height so that the plot keeps its size."""


CHEAP_AXIS = {"ticklabeloverflow": "allow"}
"""On every axis: tick labels are drawn where they fall. Plotly's default ("hide past div")
measures every tick label of every axis at each whole redraw to hide those past the figure's
edge; the margins and the bottom axes' automargin leave none there."""


def _axis_suffix(row: int, col: int, n_cols: int) -> str:
    """Subplot axes numbered row-major, as `plotly.subplots.make_subplots` numbers them."""
    index = (row - 1) * n_cols + col
    return "" if index == 1 else str(index)


def trace_axis(trace: TraceSpec, spec: FigureSpec) -> str:
    """The layout key of a trace's y axis."""
    return "yaxis" + _axis_suffix(trace.row, trace.col, len(spec.panels))


def subplot_grid(rows: int, cols: int, titles: list[str]) -> dict:
    """The layout of a grid of subplots with shared x axes per column and a title over each
    column, as `make_subplots(rows, cols, shared_xaxes=True, subplot_titles=titles, ...)` with
    this module's spacings lays it out; built as a dict, which costs a fraction of the time.
    Rows run top to bottom, the top row of magnitudes taller than the row of phases."""
    width = (1.0 - HORIZONTAL_SPACING * (cols - 1)) / cols
    starts = [c * (width + HORIZONTAL_SPACING) for c in range(cols)]
    x_domains = [[start, min(1.0, start + width)] for start in starts]  # round-off past 1 is invalid
    heights = [h * (1.0 - VERTICAL_SPACING * (rows - 1)) for h in (ROW_HEIGHTS if rows == 2 else (1.0,))]
    y_domains, top = [], 1.0
    for height in heights:
        y_domains.append([max(0.0, top - height), top])
        top -= height + VERTICAL_SPACING
    layout: dict = {}
    for row in range(1, rows + 1):
        for col in range(1, cols + 1):
            suffix = _axis_suffix(row, col, cols)
            xaxis = {"anchor": f"y{suffix}", "domain": x_domains[col - 1]}
            if row < rows:  # shared with the bottom row's axis, which carries the tick labels
                xaxis |= {"matches": f"x{_axis_suffix(rows, col, cols)}", "showticklabels": False}
            layout[f"xaxis{suffix}"] = xaxis
            layout[f"yaxis{suffix}"] = {"anchor": f"x{suffix}", "domain": y_domains[row - 1]}
    layout["annotations"] = [
        {
            "text": title,
            "font": PANEL_TITLE_FONT,
            "showarrow": False,
            "x": sum(x_domains[col]) / 2,
            "xanchor": "center",
            "xref": "paper",
            "y": y_domains[0][1],
            "yanchor": "bottom",
            "yref": "paper",
        }
        for col, title in enumerate(titles)
    ]
    return layout


def bode_figure(
    spec: FigureSpec,
    view: View,
    current: Curves,
    baseline: Curves | None = None,
    overlays: tuple[tuple[str, Curves], ...] = (),
) -> dict:
    """The figure of `spec`: the current design (solid), then the baseline (dashed), then the
    overlays (dotted and so on), every channel in its own colour whichever design draws it; and
    last one legend entry per design beside the current one, for its line style.

    A plain figure dict (``{"data": [...], "layout": {...}}``, the traces' x and y numpy
    arrays), not a `go.Figure`: validating one costs most of a whole redraw's server time, and
    dcc.Graph takes the dict as it is. `go.Figure(figure)` reads it as a figure object."""
    traces = trace_specs(spec, view)
    rows, cols = (2 if view.show_phase else 1), len(spec.panels)
    sets = [("", "", current, {}, True)]
    if baseline is not None:
        sets.append(("baseline", " (baseline)", baseline, {"dash": BASELINE_DASH}, False))
    for k, (name, curves) in enumerate(overlays):
        sets.append((name, f" ({name})", curves, {"dash": OVERLAY_DASHES[k % len(OVERLAY_DASHES)]}, False))
    data = []
    for design, suffix, curves, line_style, is_current in sets:
        for trace in traces:
            x, y = _channel_values(trace, curves, view)
            name = _trace_name(trace, curves, suffix)
            axes = _axis_suffix(trace.row, trace.col, cols)
            data.append(
                {
                    "type": "scatter",
                    "meta": trace_meta(spec.group, trace, design),
                    "x": x,
                    "y": y,
                    "mode": "lines",
                    "name": name,
                    # A design beside the current one is one legend entry (below) for all its curves.
                    "legendgroup": name if is_current else design,
                    "showlegend": is_current and trace.quantity == "magnitude",
                    "line": {"color": trace.color, "width": 2 if is_current else 1.5, **line_style},
                    "opacity": 1.0 if is_current else 0.75,
                    "hovertemplate": _hovertemplate(name, trace, view),
                    "xaxis": f"x{axes}",
                    "yaxis": f"y{axes}",
                }
            )
    data += [legend_key(design, style) for design, _suffix, _curves, style, is_current in sets if not is_current]
    layout = subplot_grid(rows, cols, [panel.title for panel in spec.panels])
    _explain_panel_titles(layout, spec)
    _style_axes(layout, spec, view, rows)
    others = [curves for *_rest, curves, _style, is_current in sets if not is_current]
    for axis, axis_range in y_ranges(spec, view, current, others).items():
        layout[axis]["range"] = axis_range
    notes = legend_notes(spec, [trace["name"] for trace in data if trace["showlegend"]])  # the names it shows
    layout |= {
        "title": {"text": _title(spec, current), "x": 0.01, "font": {"size": 15}},
        # The bottom x axes make room for their tick labels and title (automargin), and the
        # legend, at the foot of the figure, for itself below them: they never overlap.
        "margin": {"l": 64, "r": 16, "t": 64, "b": 8},
        "height": 330 + (170 if view.show_phase else 0) + LEGEND_NOTE_HEIGHT_PX * len(note_lines(notes)),
        "legend": bottom_legend(notes),
        "hovermode": "closest",
        "uirevision": f"{spec.group}-{view.input_mode}-{view.scale}-{view.show_phase}-{view.tire_load_unit}",
    }
    return {"data": data, "layout": with_theme(layout)}  # no template: see with_theme


def wire_figure(figure: dict) -> dict:
    """`figure` as a callback sends it: every trace's x and y numpy arrays as base64 float64
    typed arrays (``{"dtype": "f8", "bdata": ...}``, what go.Figure sends), exactly the model's
    numbers in a third of the JSON of decimal lists. Float32 would halve that again, but the
    page's patches and the load test's checks read the numbers back to 1e-6 and beyond."""
    data = []
    for trace in figure["data"]:
        arrays = {key: _typed_array(trace[key]) for key in ("x", "y") if isinstance(trace.get(key), np.ndarray)}
        data.append(trace | arrays)
    return {"data": data, "layout": figure["layout"]}


def _typed_array(values: np.ndarray) -> dict:
    little_endian = np.ascontiguousarray(values, dtype="<f8")
    return {"dtype": "f8", "bdata": base64.b64encode(little_endian.tobytes()).decode("ascii")}


NOTE_LINE_CHARS = 80
"""Characters per line of a legend's notes: about 450 px at their font, as narrow as a figure
gets beside the controls (a legend's title does not wrap by itself)."""


def note_lines(notes: tuple[str, ...]) -> list[str]:
    """The notes of a legend, wrapped into lines that fit the narrowest figure."""
    return [line for note in notes for line in textwrap.wrap(note, NOTE_LINE_CHARS, subsequent_indent="   ")]


def bottom_legend(notes: tuple[str, ...] = (), x: float = 0.0, orientation: str = "h") -> dict:
    """A legend at the foot of the figure (below the x axis titles, which the figure's bottom
    x axes must reserve with `automargin`), its notes as its title."""
    legend = {"orientation": orientation, "xref": "paper", "x": x, "yref": "container", "y": 0, "yanchor": "bottom"}
    if notes:
        legend["title"] = {"text": "<br>".join(note_lines(notes)), "font": NOTE_FONT, "side": "top"}
    return legend


def legend_key(design: str, line_style: dict, legend: str = "legend", axes: str = "", group: str | None = None) -> dict:
    """A legend entry alone (no curve) on the subplot of `axes` ("", "2", ...): a design beside
    the current one, in its line style; clicking it shows or hides all its curves (legend
    group `group`, by default the design's name)."""
    return {
        "type": "scatter",
        "x": [None],  # one missing point: Plotly leaves a trace of no points out of the legend
        "y": [None],
        "mode": "lines",
        "name": design,
        "legendgroup": group or design,
        "legend": legend,
        "showlegend": True,
        "hoverinfo": "skip",
        "line": {"color": LEGEND_KEY_COLOR, "width": 1.5, **line_style},
        "xaxis": f"x{axes}",
        "yaxis": f"y{axes}",
    }


def _explain_panel_titles(layout: dict, spec: FigureSpec) -> None:
    """Hover help on a panel title that names a term (the thesis's LLTD)."""
    for annotation, panel in zip(layout["annotations"], spec.panels, strict=True):
        if any(channel.output == "lltd" for channel in panel.channels):
            annotation["hovertext"] = hover_lines(glossary.lltd("N per unit road input"))


def hover_lines(text: str, width: int = 72) -> str:
    """A long explanation as hover text, in lines of about `width` characters (a hover box
    does not wrap)."""
    return "<br>".join(textwrap.wrap(text, width))


def _style_axes(layout: dict, spec: FigureSpec, view: View, rows: int) -> None:
    cols = len(spec.panels)
    for col, panel in enumerate(spec.panels, start=1):
        layout["yaxis" + _axis_suffix(1, col, cols)] |= {
            "title": {"text": f"dB re 1 {panel.unit}" if view.scale == "db" else f"|H| [{panel.unit}]"},
            "type": "linear" if view.scale == "db" else "log",
            "exponentformat": "power",
        }
        if rows == 2:
            layout["yaxis" + _axis_suffix(2, col, cols)]["title"] = {"text": "phase [deg]"}
        for row in range(1, rows + 1):
            layout["yaxis" + _axis_suffix(row, col, cols)] |= CHEAP_AXIS
            xaxis = layout["xaxis" + _axis_suffix(row, col, cols)]
            xaxis |= {"type": "log", "range": [np.log10(view.f_min_hz), np.log10(view.f_max_hz)], **CHEAP_AXIS}
            if row == rows:
                xaxis |= {"title": {"text": "frequency [Hz]"}, "automargin": True}


RANGE_STEPS = {"log": 0.25, "db": 5.0, "phase": 30.0}
"""Grid a y range snaps outward to (decades, dB, degrees): a slider step seldom moves a snapped
range, so most moves leave the axes alone (and a user's zoom, which a changed range replaces)."""


RANGE_MARGIN = 0.04
"""Room left above and below a y range's values before it snaps, as a fraction of the range
(or of one step, for a flat curve): a curve never runs along an axis's edge."""


def _snapped_range(low: float, high: float, step: float) -> list[float]:
    margin = RANGE_MARGIN * max(high - low, step)
    return [step * math.floor((low - margin) / step), step * math.ceil((high + margin) / step)]


def axis_kinds(spec: FigureSpec, view: View) -> dict[str, str]:
    """Each y axis of the figure and how its range is found: "log" (in decades), "db" or "phase"."""
    return {
        trace_axis(trace, spec): "phase" if trace.quantity == "phase" else view.scale
        for trace in trace_specs(spec, view)
    }


def axis_extremes(spec: FigureSpec, view: View, designs: list[Curves] | tuple[Curves, ...]) -> dict[str, list[float]]:
    """Each y axis's [lowest, highest] finite value in axis units (log10 for a log axis) over
    every design's curves on it; an axis with nothing finite to show is left out."""
    kinds = axis_kinds(spec, view)
    extremes: dict[str, list[float]] = {}
    for trace in trace_specs(spec, view):
        axis = trace_axis(trace, spec)
        for curves in designs:
            _x, y = _channel_values(trace, curves, view)
            if kinds[axis] == "log":
                y = y[y > 0]
                y = np.log10(y) if y.size else y
            y = y[np.isfinite(y)]
            if y.size:
                low, high = extremes.get(axis, [math.inf, -math.inf])
                extremes[axis] = [min(low, float(y.min())), max(high, float(y.max()))]
    return extremes


def y_ranges(
    spec: FigureSpec, view: View, current: Curves, others: list[Curves] | tuple[Curves, ...] = ()
) -> dict[str, list[float]]:
    """Each y axis's range in axis units (log10 for a log axis), from the finite values of every
    design drawn on it, snapped to `RANGE_STEPS`. Explicit rather than autoranged, since a slider
    move redraws the traces only (dcc.Graph's animate, in the browser: assets/live_curves.js
    snaps the same way) and that does not autorange. An axis with nothing finite to show is
    left out (autoranged)."""
    kinds = axis_kinds(spec, view)
    return {
        axis: _snapped_range(low, high, RANGE_STEPS[kinds[axis]])
        for axis, (low, high) in axis_extremes(spec, view, [current, *others]).items()
    }


def figure_labels(spec: FigureSpec, view: View, current: Curves) -> tuple[str, ...]:
    """The title and the current design's legend names: what a redraw of the traces only
    (dcc.Graph's animate) leaves as drawn."""
    return (_title(spec, current), *(_trace_name(trace, current) for trace in trace_specs(spec, view)))


def shown_curves(
    spec: FigureSpec, view: View, curves: Curves
) -> list[tuple[Channel, str, str, np.ndarray, np.ndarray]]:
    """The curves of one design in a figure: (channel, quantity, unit, freq_hz, y) each."""
    return [
        (trace.channel, trace.quantity, _trace_unit(trace, view), *_channel_values(trace, curves, view))
        for trace in trace_specs(spec, view)
    ]


QUARTER_CAR_SPEC = FigureSpec(
    "quarter",
    "Quarter car: response to road displacement",
    (
        Panel("Body transmissibility", (Channel("body_heave", "road", "body / road"),), "m/m"),
        Panel("Tire load variation", (Channel("tire_load", "road", "tire load / road"),), "N/m"),
        Panel("Suspension travel", (Channel("susp_travel", "road", "travel / road"),), "m/m"),
    ),
)
"""The thesis's Figs. 1.7 (body transmissibility) and 1.8 (tire load variation), and travel."""
