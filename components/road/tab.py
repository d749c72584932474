"""The road & comfort tab: its layout, and the registration of its callbacks and its
exploration panels' (tabs.TABS names it)."""

from __future__ import annotations

from dash import html

from components.road import callbacks, explore_callbacks, optimise_callbacks  # noqa: F401  (register the callbacks)
from components.road.layout import road_tab


def layout() -> html.Div:
    return road_tab()
