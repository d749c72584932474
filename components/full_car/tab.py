"""The full-car tab: its layout, and the registration of its callbacks (tabs.TABS names it)."""

from __future__ import annotations

from dash import html

from components.full_car import callbacks, design_loading, readouts  # noqa: F401  (register the callbacks)
from components.full_car.layout import full_car_tab
from components.page.design import DEFAULT_DESIGN, View


def layout() -> html.Div:
    """The tab as a new page shows it: the default design in the default view."""
    return full_car_tab(DEFAULT_DESIGN, View())
