"""Compact views of results for a console or a notebook: what a result is, its shape, its
channels and its headline numbers, never its raw arrays.

A result class writes its `__repr__` as one call: a title, a headline (its shape), then
labelled lines (its channels and headline numbers, each formatted here)::

    def __repr__(self) -> str:
        return summary(
            "Simulation",
            f"{sample_range(self.time_s, 's')}, {len(self.channels)} channels",
            [("channels", name_list(self.channels)), ("peak travel", quantity(peak, "m"))],
        )

and, where a table is the natural view, its `_repr_html_` as `html_summary(...)` with the
same lines and that table.
"""

from __future__ import annotations

import cmath
import html
import math
from collections.abc import Iterable, Mapping, Sequence

import numpy as np
import pandas as pd

MAX_LISTED = 6
"""How many names a list shows before it is cut short."""


def name_list(names: Sequence[str], limit: int = MAX_LISTED) -> str:
    """'a, b, c' or, past `limit` names, 'a, b, ..., z (17)'."""
    names = list(names)
    if len(names) <= limit:
        return ", ".join(names)
    head = ", ".join(names[: limit - 1])
    return f"{head}, ..., {names[-1]} ({len(names)})"


def quantity(value: float, unit: str = "", digits: int = 4) -> str:
    """A number to `digits` significant digits with its unit: '0.8123 m/s^2'."""
    text = f"{value:.{digits}g}"
    return f"{text} {unit}" if unit and unit != "-" else text


def quantities(values: Iterable[float], unit: str = "", digits: int = 3) -> str:
    """Several numbers sharing a unit: '0.12, 0.13, 0.11, 0.12 -'."""
    text = ", ".join(f"{value:.{digits}g}" for value in values)
    return f"{text} {unit}" if unit else text


def sample_range(values: np.ndarray, unit: str, noun: str = "sample", plural: str | None = None) -> str:
    """How many values and their span: '2001 samples, 0-10 s'."""
    array = np.asarray(values)
    nouns = plural or f"{noun}s"
    if array.size == 0:
        return f"no {nouns}"
    return f"{array.size} {noun if array.size == 1 else nouns}, {array.min():.4g}-{array.max():.4g} {unit}"


def freq_range(freq_hz: np.ndarray) -> str:
    """'400 frequencies, 0.1-100 Hz'."""
    return sample_range(freq_hz, "Hz", "frequency", "frequencies")


def summary(title: str, headline: str, lines: Iterable[tuple[str, str]] = ()) -> str:
    """The compact repr: 'Title: headline', then one indented, aligned 'label: text' line each."""
    lines = list(lines)
    width = max((len(label) for label, _ in lines), default=0)
    body = [f"  {label + ':':<{width + 1}} {text}" for label, text in lines]
    return "\n".join([f"{title}: {headline}", *body])


def html_summary(
    title: str, headline: str, lines: Iterable[tuple[str, str]] = (), table: pd.DataFrame | None = None
) -> str:
    """The same summary as HTML for a notebook, followed by `table` if given."""
    cell = "style='text-align:left'"
    items = "".join(
        f"<tr><th {cell}>{html.escape(label)}</th><td {cell}>{html.escape(text)}</td></tr>" for label, text in lines
    )
    parts = [f"<div><strong>{html.escape(title)}</strong>: {html.escape(headline)}"]
    if items:
        parts.append(f"<table>{items}</table>")
    if table is not None:
        parts.append(table.to_html(index=False, float_format=lambda x: f"{x:.4g}"))
    parts.append("</div>")
    return "".join(parts)


MODE_HEADINGS: dict[str, str] = {
    "name": "mode",
    "damped_freq_hz": "damped [Hz]",
    "natural_freq_hz": "natural [Hz]",
    "damping_ratio": "ζ [-]",
    "energy_share": "energy share",
}
"""The headings of the modes table's first columns, as the app and `plotting.modes_table` show them."""


def mode_cells(
    modes: pd.DataFrame, shape_columns: Sequence[str], shape_headings: Mapping[str, str] | None = None
) -> tuple[list[str], list[list[str]]]:
    """The modes table as text: its headings (`MODE_HEADINGS`, then each of `shape_columns`
    by its `shape_headings` entry or its name) and one row of cells per mode."""
    rows = []
    # Column by column, not itertuples (which builds a namedtuple class at each call: most of
    # the modes table's time after every slider move).
    columns = ["name", "overdamped", "damped_freq_hz", "natural_freq_hz", "damping_ratio", "energy_share"]
    for name, overdamped, damped_hz, natural_hz, zeta, share, *shape in zip(
        *(modes[column].tolist() for column in [*columns, *shape_columns]), strict=True
    ):
        damped = "overdamped" if overdamped else f"{damped_hz:.3f}"
        rows.append(
            [name, damped, f"{natural_hz:.3f}", _unsigned_zero(f"{zeta:.3f}"), f"{share:.0%}"]
            + [format_shape(v) for v in shape]
        )
    names = shape_headings or {}
    return [*MODE_HEADINGS.values(), *(names.get(c, c) for c in shape_columns)], rows


def _unsigned_zero(text: str) -> str:
    """A number's text without the sign of a zero it rounded to (an undamped mode's ζ of
    -1e-17 reads 0.000, not -0.000)."""
    return text[1:] if text.startswith("-") and not text.strip("-0.") else text


def format_shape(value: complex) -> str:
    """A mode-shape entry: a signed number when nearly real, else magnitude and phase."""
    magnitude = abs(value)
    if magnitude < 5e-4:
        return "0"
    if abs(value.imag) <= 0.05 * magnitude:
        return f"{value.real:+.3f}"
    return f"{magnitude:.3f}∠{math.degrees(cmath.phase(value)):+.0f}°"
