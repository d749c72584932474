"""Presentation mode: the page legible from the back of a lecture room on a 1280x720
projector. A switch in the header, also a page-link parameter (`present=1`).

What changes: larger type and controls and thicker lines (assets/presentation.css), the
plots one per row, each nearly a screen tall, with their fonts scaled (assets/presentation.js
relayouts each graph drawn, and undoes it when the mode is left), and the editing chrome (the
action bar, the share link, the modebars) hidden. The figures' data are never touched.
"""

from __future__ import annotations

from dash import ClientsideFunction, Input, Output, State, clientside_callback, dcc

from components.page import ids, payload

ON = "on"
RULES = {"font_scale": 1.5, "height_fraction": 0.8, "margin_scale": 1.4}
"""Fonts of a presented figure relative to the page's, its height as a fraction of the
window's, and its margins (room for the larger tick labels and titles)."""


def presentation_switch() -> dcc.Checklist:
    return dcc.Checklist(
        id=ids.PRESENTATION,
        options=[{"label": " Presentation mode", "value": ON}],
        value=[],
        inline=True,
        className="presentation-switch",
    )


def presenting(value) -> bool:
    """Whether the switch's value says present; `BadRequestPayload` for anything but its values."""
    if value is None:
        return False
    if not isinstance(value, list) or any(item != ON for item in value):
        raise payload.BadRequestPayload(f"{ids.PRESENTATION} must be [] or [{ON!r}]")
    return ON in value


def presentation_value(flag: bool) -> list[str]:
    """The switch's value for presentation mode on or off."""
    return [ON] if flag else []


# present: a pure view toggle, so it runs in the browser (assets/presentation.js); the page's
# class says which mode it is in.
clientside_callback(
    ClientsideFunction(namespace="page", function_name="present"),
    Output(ids.PAGE, "className"),
    Input(ids.PRESENTATION, "value"),
    State(ids.PAGE_RULES, "data"),
)
