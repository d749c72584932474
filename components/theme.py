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

_AXIS = {"gridcolor": GRID_COLOR, "linecolor": AXIS_COLOR, "zerolinecolor": GRID_COLOR, "ticks": "outside"}

TEMPLATE = go.layout.Template(
    layout={
        "paper_bgcolor": "white",
        "plot_bgcolor": "white",
        "font": {"family": "system-ui, -apple-system, 'Segoe UI', Roboto, sans-serif", "size": 12, "color": "#1d2330"},
        "xaxis": _AXIS,
        "yaxis": _AXIS,
        "colorway": list(COLORS),
    }
)
