"""Files a user takes away: the curves shown as CSV, and a self-contained HTML report."""

from __future__ import annotations

import dataclasses
import datetime
import html as html_text

import pandas as pd
import plotly.graph_objects as go

import vehicle_model as vm

from .design import Design
from .figures import Curves, FigureSpec, shown_curves
from .results import DesignResults

CSV_COLUMNS = ["design", "figure", "output", "input", "quantity", "unit", "freq_hz", "value"]


def curves_frame(specs: list[FigureSpec], view, designs: list[tuple[str, Curves]]) -> pd.DataFrame:
    """Every curve shown, one row per point (tidy): which design, figure and channel, the
    quantity (magnitude or phase) in the unit on the plot, at each frequency."""
    parts = []
    for design_name, curves in designs:
        for spec in specs:
            for channel, quantity, unit, freq_hz, values in shown_curves(spec, view, curves):
                parts.append(
                    pd.DataFrame(
                        {
                            "design": design_name,
                            "figure": spec.group,
                            "output": channel.output,
                            "input": channel.input,
                            "quantity": quantity,
                            "unit": unit,
                            "freq_hz": freq_hz,
                            "value": values,
                        }
                    )
                )
    if not parts:
        return pd.DataFrame(columns=CSV_COLUMNS)
    return pd.concat(parts, ignore_index=True)


def _parameter_table(title: str, instance) -> str:
    specs = {spec.name: spec for spec in vm.parameter_specs(instance)}
    rows = "".join(
        f"<tr><td>{html_text.escape(specs[name].label)}</td><td>{value:.6g}</td>"
        f"<td>{html_text.escape(specs[name].unit)}</td></tr>"
        for name, value in dataclasses.asdict(instance).items()
    )
    return f"<h2>{title}</h2><table><tr><th>parameter</th><th>value</th><th>unit</th></tr>{rows}</table>"


REPORT_STYLE = """
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1100px; color: #1d2330; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.9em; }
td, th { border: 1px solid #d5d9e0; padding: 0.25em 0.6em; text-align: right; }
td:first-child, th:first-child { text-align: left; }
h1 { font-size: 1.5em; } h2 { font-size: 1.15em; margin-top: 1.5em; }
"""


def html_report(design: Design, results: DesignResults, figures: list[go.Figure]) -> str:
    """One HTML file holding the parameter tables, the modes and the figures, with plotly.js
    inline so that it opens anywhere, offline."""
    modes = results.modes[["name", "damped_freq_hz", "natural_freq_hz", "damping_ratio", "energy_share"]]
    ride = results.ride
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Ride lab report</title>",
        f"<style>{REPORT_STYLE}</style></head><body>",
        "<h1>Ride and handling lab: design report</h1>",
        f"<p>Generated {datetime.datetime.now(datetime.UTC):%Y-%m-%d %H:%M} UTC. "
        f"Design: {html_text.escape(results.stability.message)}. Front ride {ride['front_hz']:.2f} Hz, "
        f"rear ride {ride['rear_hz']:.2f} Hz, ratio {ride['front_to_rear_ratio']:.2f}.</p>",
        _parameter_table("Vehicle", design.vehicle),
        _parameter_table("Modal suspension rates", design.rates),
        "<h2>Natural modes</h2>",
        modes.to_html(index=False, float_format=lambda v: f"{v:.4g}", border=0),
        "<h2>Frequency responses</h2>",
    ]
    for k, figure in enumerate(figures):
        parts.append(figure.to_html(full_html=False, include_plotlyjs=k == 0))
    parts.append("</body></html>")
    return "\n".join(parts)
