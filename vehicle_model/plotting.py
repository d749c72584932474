"""Plotly figures of results for a notebook: a Bode plot of chosen channels, the modes table.

Optional: Plotly is imported inside each function, so `import vehicle_model` (and this
module) needs no plotting library; calling a function here needs `plotly`.

>>> from vehicle_model import plotting                      # doctest: +SKIP
>>> plotting.bode(fr, [("body_heave", "heave"), ("body_pitch", "heave")]).show()
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from .display import mode_cells
from .modes import MODE_SUMMARY_COLUMNS
from .response import FrequencyResponse, magnitude_db, phase_deg

COLORS = ("#1f5fa8", "#d1495b", "#2e933c", "#e09f3e", "#6f4e9c", "#3a8fb7", "#8c6d31", "#555555")
"""Trace colours, in order (the app's four first)."""


def _plotly() -> Any:
    try:
        import plotly.graph_objects as go
    except ImportError:
        raise ImportError("vehicle_model.plotting needs Plotly: pip install plotly") from None
    return go


def _channel_list(fr: FrequencyResponse, channels: tuple[str, str] | Sequence[tuple[str, str]]) -> list:
    pairs = [channels] if len(channels) == 2 and all(isinstance(c, str) for c in channels) else list(channels)
    if not pairs:
        raise ValueError("channels must name at least one (output, input) pair, e.g. [('body_heave', 'heave')]")
    for pair in pairs:
        if not (isinstance(pair, tuple) and len(pair) == 2):
            raise ValueError(f"each channel must be an (output, input) pair, got {pair!r}")
        fr.channel_index(*pair)  # a KeyError naming the allowed outputs or inputs
    return pairs


def bode(
    fr: FrequencyResponse,
    channels: tuple[str, str] | Sequence[tuple[str, str]],
    *,
    db: bool = False,
    phase: bool = True,
    title: str | None = None,
) -> Any:
    """A Bode plot of `channels` of `fr`, as the app draws it: magnitude over a log frequency
    axis (|H| on a log axis, or dB re 1 unit with `db`), and the unwrapped phase [deg] below.

    Parameters
    ----------
    channels : (output, input) or a list of them, e.g. [("body_heave", "heave"), ("body_pitch", "heave")]

    Returns a `plotly.graph_objects.Figure`.
    """
    go = _plotly()
    from plotly.subplots import make_subplots

    pairs = _channel_list(fr, channels)
    rows = 2 if phase else 1
    figure = make_subplots(rows=rows, cols=1, shared_xaxes=True, row_heights=[0.65, 0.35][:rows], vertical_spacing=0.06)
    units = sorted({fr.unit(*pair) for pair in pairs})
    for k, (output, input) in enumerate(pairs):
        name, color = f"{output}/{input} [{fr.unit(output, input)}]", COLORS[k % len(COLORS)]
        values = fr[output, input]
        magnitude = magnitude_db(values) if db else np.abs(values)
        line = {"color": color, "width": 2}
        figure.add_trace(go.Scatter(x=fr.freq_hz, y=magnitude, name=name, legendgroup=name, line=line), 1, 1)
        if phase:
            figure.add_trace(
                go.Scatter(x=fr.freq_hz, y=phase_deg(values), name=name, legendgroup=name, showlegend=False, line=line),
                2,
                1,
            )
    unit_text = units[0] if len(units) == 1 else "per unit input"
    figure.update_yaxes(title_text=f"dB re 1 {unit_text}" if db else f"|H| [{unit_text}]", row=1, col=1)
    figure.update_yaxes(type="linear" if db else "log", exponentformat="power", row=1, col=1)
    if phase:
        figure.update_yaxes(title_text="phase [deg]", row=2, col=1)
    figure.update_xaxes(type="log")
    figure.update_xaxes(title_text="frequency [Hz]", row=rows, col=1)
    figure.update_layout(
        title={"text": title or "Frequency response", "x": 0.01},
        template="simple_white",
        height=380 + (170 if phase else 0),
        legend={"orientation": "h", "yanchor": "top", "y": -0.12 if phase else -0.25, "x": 0},
        hovermode="closest",
    )
    return figure


def modes_table(modes: pd.DataFrame, title: str | None = None, shape_headings: dict[str, str] | None = None) -> Any:
    """The modes table as the app shows it (`display.mode_cells`): mode, damped and natural
    frequency [Hz], damping ratio, energy share and each mode-shape coordinate (a signed number
    when nearly real, else magnitude and phase), headed by its `shape_headings` entry or its
    name. `modes` is a `vm.modes` or `vm.quarter_car_modes` table.

    Returns a `plotly.graph_objects.Figure` holding one `Table`.
    """
    go = _plotly()
    shapes = list(modes.attrs.get("shape_columns", ()))
    missing = [c for c in MODE_SUMMARY_COLUMNS if c not in modes.columns]
    if missing:
        raise ValueError(f"modes must be a modes table (vm.modes), missing column(s) {', '.join(missing)}")
    headings, rows = mode_cells(modes, shapes, shape_headings)
    align = ["left"] + ["right"] * (len(headings) - 1)
    table = go.Table(
        header={"values": headings, "align": align, "fill_color": "#eef2f7"},
        cells={"values": [list(column) for column in zip(*rows, strict=True)], "align": align},
    )
    figure = go.Figure(table)
    stability = modes.attrs.get("stability")
    heading = title or ("Modes" + (f" ({stability.message})" if stability is not None else ""))
    figure.update_layout(title={"text": heading, "x": 0.01}, height=90 + 28 * len(modes), margin={"t": 50, "b": 10})
    return figure
