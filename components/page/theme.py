"""The look of every figure: colours and a lean Plotly template.

A named template such as "plotly_white" costs ~20 ms to apply per figure and ~6 kB of JSON
per figure sent; this one says only what differs from Plotly's defaults.
"""

from __future__ import annotations

import plotly.graph_objects as go

COLORS = ("#1f5fa8", "#d1495b", "#2e933c", "#e09f3e")
"""One per channel of a figure (or of a panel with a legend of its own); a design beside the
current one draws each channel in the same colour, in its own line style."""
LEGEND_KEY_COLOR = "#5d6675"
"""Of a legend entry that stands for a line style (the baseline's dashes), not for a channel."""
BASELINE_COLOR = "#3d4452"
"""The baseline's marker where a design is one point (the trade-off plot)."""
GRID_COLOR = "#e8ebef"
AXIS_COLOR = "#b8bec8"

AXIS_STYLE = {"gridcolor": GRID_COLOR, "linecolor": AXIS_COLOR, "zerolinecolor": GRID_COLOR, "ticks": "outside"}
"""Every axis's look."""

THEME_LAYOUT = {
    "paper_bgcolor": "white",
    "plot_bgcolor": "white",
    "font": {"family": "system-ui, -apple-system, 'Segoe UI', Roboto, sans-serif", "size": 12, "color": "#1d2330"},
    "colorway": list(COLORS),
}
"""The figures' look besides their axes."""

TEMPLATE = go.layout.Template(layout={**THEME_LAYOUT, "xaxis": AXIS_STYLE, "yaxis": AXIS_STYLE})


def with_theme(layout: dict) -> dict:
    """`layout` with the theme written into it where it sets nothing of its own, as `TEMPLATE`
    applies it (its axis style to every axis), for a figure with no template. Plotly.react
    compares a layout's template by identity, and dcc.Graph hands it a fresh copy of the layout
    at each call: a figure with a template is redrawn whole even when nothing in it changed
    (the full car's figures, which the page hands back to Dash as drawn, assets/live_drawing.js)."""
    themed = {**THEME_LAYOUT, **layout, "font": {**THEME_LAYOUT["font"], **layout.get("font", {})}}
    for name, axis in layout.items():
        if name.startswith(("xaxis", "yaxis")):
            # Plotly draws an axis's line if the axis itself names its colour (a template's does not)
            style = AXIS_STYLE if axis.get("showline") else {k: v for k, v in AXIS_STYLE.items() if k != "linecolor"}
            themed[name] = {**style, **axis}
    return themed
