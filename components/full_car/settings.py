"""The full-car tab's settings as plain data: its presets and its plot tabs (read by the page
link's codec, which imports no layout)."""

from __future__ import annotations

import vehicle_model as vm

FULL_CAR_PRESETS = vm.full_car_presets

PLOT_TABS = (
    ("body", "Body & driver", ("body", "driver")),
    ("suspension", "Suspension", ("suspension",)),
    ("transfer", "Load transfer", ("transfer",)),
    ("tires", "Tire loads", ("tires",)),
)
"""The Bode figures in tabs, (value, label, figure groups): only the figures shown are redrawn
as a slider moves, which is most of the time from key press to last plot (Plotly redraws each
figure in full)."""

PLOT_TAB_NAMES = tuple(value for value, _label, _groups in PLOT_TABS)
