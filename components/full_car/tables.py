"""Read-outs as HTML: the modes table, the derived quantities and the baseline comparison."""

from __future__ import annotations

import math

import pandas as pd
from dash import dcc, html

import vehicle_model as vm
from components.full_car.peak_changes import PeakChange
from components.page import glossary, ids
from components.page.design_results import DesignResults
from components.page.formatting import format_number, with_unit
from vehicle_model import mode_cells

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


def modes_table(
    modes: pd.DataFrame,
    shape_columns: tuple[str, ...],
    headings: dict[str, str],
    *legend: str,
    choice_store: str | None = None,
) -> html.Div:
    """Damped and natural frequencies, damping ratios, energy share and mode shapes (the
    library's `mode_cells`, which notebooks see too); under them a line that says what the
    energy share is, and the `legend` lines (the shapes'). With a `choice_store`, a click on a
    row writes its mode's name there (assets/mode_animation.js), which animates the mode."""
    table = _table(*mode_cells(modes, shape_columns, headings), "modes-table")
    # The animation panel under the table says to click a mode (modes/animation.py), not this note.
    notes = html.P(className="note modes-legend", children=" ".join([glossary.ENERGY_SHARE, *legend]))
    if choice_store is None:
        return html.Div([table, notes])
    return html.Div([table, notes], className="modes-clickable", **{"data-mode-choice": choice_store})


def full_car_modes_table(results: DesignResults) -> html.Div:
    centres = results.centres
    return html.Div(
        [
            modes_table(
                results.modes,
                tuple(SHAPE_HEADINGS),
                SHAPE_HEADINGS,
                glossary.SHAPE_COORDINATES,
                choice_store=ids.MODE_CHOICE,
            ),
            html.P(
                className="note",
                children=(
                    f"Bounce centre {_position(centres.bounce_centre_x)}, pitch centre "
                    f"{_position(centres.pitch_centre_x)}: the nodes of the two body heave-pitch modes "
                    "(Olley)."
                ),
            ),
        ]
    )


def _position(x_m: float) -> str:
    if not math.isfinite(x_m):
        return "at infinity (pure heave)"
    return f"{format_number(abs(x_m), 3)} m {'ahead of' if x_m >= 0 else 'behind'} the CG"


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
    by_name = dict(zip(results.modes["name"], results.modes["damping_ratio"], strict=True))
    items = [
        ("front ride", with_unit(ride.front_hz, "Hz")),
        ("rear ride", with_unit(ride.rear_hz, "Hz")),
        ("front/rear", format_number(ride.front_to_rear_ratio)),
    ]
    for mode in ("body heave", "body pitch", "body roll"):
        items.append((f"ζ {mode.split()[1]}", format_number(by_name[mode], 2)))
    return html.Div(
        className="derived",
        # One component per chip (its key drawn from data-key by the style sheet).
        children=[html.Div(v, className="chip", **{"data-key": k}) for k, v in items],
    )


CHANGE_RESOLUTION_DB = 0.1
"""A change of a peak's height is shown to 0.1 dB (about 1 %): finer is round-off of two solves."""


def _peak_cell(peak: tuple[float, float], unit: str) -> str:
    freq_hz, height = peak
    return f"{with_unit(height, unit)} @ {with_unit(freq_hz, 'Hz')}"


def baseline_summary(rows: list[PeakChange]) -> html.Div:
    """Peak height (with its unit) and frequency of each channel: current vs baseline, change
    in dB; a line under the table says what LLTD means, if a row shows it."""
    cells = []
    for row in rows:
        (_f_now, h_now), (_f_base, h_base) = row.now, row.baseline
        change_db = 20 * math.log10(h_now / h_base) if h_now > 0 and h_base > 0 else float("nan")
        change = format_number(change_db, 3, resolution=CHANGE_RESOLUTION_DB, signed=True)
        cells.append([row.label, _peak_cell(row.baseline, row.unit), _peak_cell(row.now, row.unit), f"{change} dB"])
    children = [_table(["peak", "baseline", "current", "change"], cells, "summary-table")]
    if any(row.label.startswith("LLTD") for row in rows):
        children.append(html.P(className="note", children=glossary.lltd("N per unit road input") + "."))
    return html.Div(children)


def conventional_equivalent(values: dict[str, float] | None) -> str:
    """The conventional suspension equivalent to the design, in words: each parameter's label,
    value and unit (`values` by field of `vm.ConventionalSuspension`; None: there is none)."""
    if values is None:
        return "The current modal design has no conventional equivalent (interconnection or coupling beyond it)."
    specs = {spec.name: spec for spec in vm.parameter_specs(vm.ConventionalSuspension)}
    parts = [f"{specs[name].label.lower()} {with_unit(value, specs[name].unit, 4)}" for name, value in values.items()]
    return "Conventional equivalent: " + "; ".join(parts) + "."
