"""Read-outs as HTML: the modes table, the derived quantities and the baseline comparison."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from dash import dcc, html

import vehicle_model as vm
from vehicle_model.display import mode_cells

from .results import DesignResults

SHAPE_HEADINGS = {
    "body_heave": "H [m]",
    "body_pitch": "P [rad]",
    "body_roll": "R [rad]",
    "wheel_heave": "HU [m]",
    "wheel_pitch": "PU [rad]",
    "wheel_roll": "RU [rad]",
    "wheel_warp": "WU [rad]",
}


def _table(headings: list[str], rows: list[list[str]], class_name: str) -> dcc.Markdown:
    """A table as one component (a Markdown pipe table: first column left, the rest right).
    A table of Dash html components is one component per cell, and the page's renderer
    checks every component on the page at each step of a slider move's update."""
    for cell in (*headings, *(cell for row in rows for cell in row)):
        if "|" in cell or "\n" in cell:
            raise ValueError(f"a table cell cannot hold {cell!r}")
    lines = [
        "| " + " | ".join(headings) + " |",
        "|" + "|".join([":---"] + ["---:"] * (len(headings) - 1)) + "|",
        *("| " + " | ".join(row) + " |" for row in rows),
    ]
    return dcc.Markdown("\n".join(lines), className=f"table {class_name}")


def modes_table(modes: pd.DataFrame, shape_columns: tuple[str, ...], headings: dict[str, str]) -> dcc.Markdown:
    """Damped and natural frequencies, damping ratios, energy share and mode shapes."""
    return _table(*mode_cells(modes, shape_columns, headings), "modes-table")


def full_car_modes_table(results: DesignResults) -> html.Div:
    centres = results.centres
    return html.Div(
        [
            modes_table(results.modes, tuple(SHAPE_HEADINGS), SHAPE_HEADINGS),
            html.P(
                className="note",
                children=(
                    f"Bounce centre {_position(centres['bounce_centre_x_m'])}, pitch centre "
                    f"{_position(centres['pitch_centre_x_m'])}: the nodes of the two body heave-pitch modes "
                    "(Olley). Shapes are scaled so the mode's own coordinate is 1."
                ),
            ),
        ]
    )


def _position(x_m: float) -> str:
    if not math.isfinite(x_m):
        return "at infinity (pure heave)"
    return f"{abs(x_m):.2f} m {'ahead of' if x_m >= 0 else 'behind'} the CG"


def design_status(stability: vm.Stability) -> tuple[str, str]:
    """The status line of a design and its class (ok, warn, error), as the page shows it."""
    if stability.stable:
        return "Design is stable.", "status ok"
    if stability.marginal:
        return f"Design is {stability.message}.", "status warn"
    return f"Design is {stability.message}: the plots are empty until it is made stable.", "status error"


def derived_quantities(results: DesignResults) -> html.Div:
    """Ride frequencies, their ratio and the body-mode damping ratios."""
    ride = results.ride
    by_name = results.modes.set_index("name")
    items = [
        ("front ride", f"{ride['front_hz']:.2f} Hz"),
        ("rear ride", f"{ride['rear_hz']:.2f} Hz"),
        ("front/rear", f"{ride['front_to_rear_ratio']:.2f}"),
    ]
    for mode in ("body heave", "body pitch", "body roll"):
        items.append((f"ζ {mode.split()[1]}", f"{by_name.at[mode, 'damping_ratio']:.2f}"))
    return html.Div(
        className="derived",
        # One component per chip (its key drawn from data-key by the style sheet).
        children=[html.Div(v, className="chip", **{"data-key": k}) for k, v in items],
    )


def peak(freq_hz: np.ndarray, magnitude: np.ndarray) -> tuple[float, float]:
    """(frequency, height) of the largest value of a magnitude curve."""
    index = int(np.argmax(magnitude))
    return float(freq_hz[index]), float(magnitude[index])


def baseline_summary(rows: list[tuple[str, tuple[float, float], tuple[float, float]]]) -> dcc.Markdown:
    """Peak height and frequency of each channel: current vs baseline, change in dB."""
    cells = []
    for label, (f_now, h_now), (f_base, h_base) in rows:
        change_db = 20 * math.log10(h_now / h_base) if h_now > 0 and h_base > 0 else float("nan")
        cells.append(
            [label, f"{h_base:.3g} @ {f_base:.2f} Hz", f"{h_now:.3g} @ {f_now:.2f} Hz", f"{change_db:+.1f} dB"]
        )
    return _table(["peak", "baseline", "current", "change"], cells, "summary-table")
