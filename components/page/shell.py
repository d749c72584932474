"""The page's shell: the header, the action bar, the share link, the lessons bar and the tab
strip, built from the tab registry (`tabs.TABS`); the page-wide stores (docs/data-flow.md).

Importing it registers every callback of the page: each tab's (through its `tab` module) and
the page's own (the link, the downloads, the slides, the number boxes, presentation mode).
"""

from __future__ import annotations

from dash import dcc, html

from components.full_car.live import figures_key, live_model
from components.full_car.settings import FULL_CAR_PRESETS
from components.lessons.bar import lessons_bar
from components.modes import callbacks as _modes  # noqa: F401  (registers the modes' callbacks)
from components.page import downloads, ids, link_callbacks, number_boxes, slides, upload  # noqa: F401  (register callbacks)
from components.page.controls import radio
from components.page.design import DEFAULT_DESIGN, DEFAULT_PRESET, View
from components.page.presentation import presentation_switch
from components.page.rules import page_rules
from components.page.tabs import TABS


def tab_strip() -> dcc.Tabs:
    """The page's tabs, one per entry of the registry, each built by its package's `tab.layout()`."""
    return dcc.Tabs(
        id=ids.TABS,
        value=TABS[0].id,
        children=[dcc.Tab(label=tab.label, value=tab.id, children=tab.module().layout()) for tab in TABS],
    )


def action_bar() -> html.Div:
    return html.Div(
        className="action-bar",
        children=[
            dcc.Dropdown(
                id=ids.PRESET,
                options=[
                    {"label": name, "value": name, "title": p.description} for name, p in FULL_CAR_PRESETS.items()
                ],
                value=DEFAULT_PRESET,
                clearable=False,
                className="preset-menu",
            ),
            html.Button("Reset", id=ids.RESET, className="button"),
            html.Button("Pin as baseline", id=ids.PIN_BASELINE, className="button primary"),
            html.Button("Clear baseline", id=ids.CLEAR_BASELINE, className="button"),
            dcc.Dropdown(
                id=ids.OVERLAYS,
                options=[{"label": name, "value": name} for name in FULL_CAR_PRESETS],
                value=[],
                multi=True,
                placeholder="Overlay presets…",
                className="overlay-menu",
            ),
            html.Button("CSV", id=ids.DOWNLOAD_CSV_BUTTON, className="button", title="Download the curves shown"),
            html.Button("Design JSON", id=ids.DOWNLOAD_JSON_BUTTON, className="button"),
            html.Button("HTML report", id=ids.DOWNLOAD_REPORT_BUTTON, className="button"),
            dcc.Upload(
                id=ids.UPLOAD,
                children=html.Button("Load design…", className="button"),
                accept=".json,application/json",  # no max_size: the browser would drop a larger file unsaid
            ),
            dcc.Store(id=ids.UPLOAD_ACCEPTED, data=None),
            html.Span("Image export", className="control-label"),
            radio(ids.EXPORT_FORMAT, [("png", "PNG"), ("svg", "SVG")], "png"),
            html.Button(
                "Slides (zip)",
                id=ids.SLIDES_BUTTON,
                className="button",
                title="Every plot of the open tab as a 16:9 picture, with the design's file, in one zip",
            ),
            dcc.Store(id=ids.EXPORT_REQUEST, data=None),
            dcc.Store(id=ids.EXPORT_READY, data=None),
            dcc.Store(id=ids.EXPORT_DONE, data=None),
            dcc.Download(id=ids.DOWNLOAD_CSV),
            dcc.Download(id=ids.DOWNLOAD_JSON),
            dcc.Download(id=ids.DOWNLOAD_REPORT),
        ],
    )


def serve_layout() -> html.Div:
    """The page for a new visitor: the default design; a shared link's design is applied by
    a callback once the page has read its URL."""
    design, view = DEFAULT_DESIGN, View()
    return html.Div(
        id=ids.PAGE,
        className="page",
        children=[
            dcc.Location(id=ids.URL, refresh=False),
            dcc.Store(id=ids.DESIGN, data=design.to_dict()),
            dcc.Store(id=ids.DRAWN_DESIGN, data=design.to_dict()),
            dcc.Store(id=ids.LIVE_MODEL, data=live_model(design, view, [], figures_key(view))),
            dcc.Store(id=ids.SERVER_DRAW, data=None),
            dcc.Store(id=ids.PAGE_DRAWN, data=None),
            dcc.Store(id=ids.DRAWN_FIGURES, data=figures_key(view)),
            dcc.Store(id=ids.BASELINE, data=None),
            dcc.Store(id=ids.PENDING_DESIGN, data=None),
            dcc.Store(id=ids.URL_APPLIED, data=False),
            dcc.Store(id=ids.ADDRESS_QUERY, data=None),
            dcc.Store(id=ids.PAGE_RULES, data=page_rules()),
            html.Header(
                className="header",
                children=[
                    html.H1("Ride & handling lab"),
                    html.Span(
                        "7-DOF full car on a fully interconnected suspension (Malek, MIT 1985)", className="subtitle"
                    ),
                    presentation_switch(),
                ],
            ),
            action_bar(),
            html.Div(id=ids.LOAD_MESSAGE, className="load-message"),
            html.Div(
                className="share",
                children=[
                    html.Span("Link to this design", className="control-label"),
                    dcc.Input(id=ids.SHARE_LINK, readOnly=True, value="", className="share-link"),
                    dcc.Clipboard(target_id=ids.SHARE_LINK, title="copy"),
                ],
            ),
            lessons_bar(),
            tab_strip(),
        ],
    )
