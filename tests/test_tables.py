"""Read-outs (components.full_car.tables): one Markdown component per table, rows as the modes are; the status line."""

from __future__ import annotations

import json

import pytest
from plotly.utils import PlotlyJSONEncoder

from components.full_car import tables
from components.full_car.peak_changes import PeakChange
from components.page.design import DEFAULT_DESIGN
from components.page.design_results import full_car_results
from components.page.shell import serve_layout


def rows_of(markdown_text: str) -> list[list[str]]:
    """The cells of a Markdown pipe table, header first, without the alignment row."""
    lines = markdown_text.strip().splitlines()
    assert set(lines[1]) <= set("|:-"), "the second line aligns the columns"
    return [[cell.strip() for cell in line.strip().strip("|").split("|")] for line in [lines[0], *lines[2:]]]


def test_modes_table_has_a_row_per_mode_with_its_frequencies():
    results = full_car_results(DEFAULT_DESIGN, 0.1, 100.0)
    table = tables.full_car_modes_table(results).children[0].children[0]
    header, *rows = rows_of(table.children)
    assert header[:4] == ["mode", "damped [Hz]", "natural [Hz]", "ζ [-]"]
    assert len(rows) == len(results.modes) == 7
    for row, mode in zip(rows, results.modes.itertuples(), strict=True):
        assert row[0] == mode.name
        assert float(row[2]) == pytest.approx(mode.natural_freq_hz, abs=5e-4)
        assert float(row[3]) == pytest.approx(mode.damping_ratio, abs=5e-4)
        assert len(row) == len(header)


def test_first_column_left_the_rest_right():
    table = tables.baseline_summary([PeakChange("heave", "m/m", (1.2, 2.0), (1.1, 1.0))]).children[0]
    alignment = table.children.splitlines()[1].strip("|").split("|")
    assert alignment == [":---", "---:", "---:", "---:"]
    assert rows_of(table.children)[1] == ["heave", "1 m/m @ 1.1 Hz", "2 m/m @ 1.2 Hz", "+6 dB"]


def test_a_cell_that_would_break_the_table_is_refused():
    with pytest.raises(ValueError, match="cannot hold"):
        tables.baseline_summary([PeakChange("a | b", "m/m", (1.0, 1.0), (1.0, 1.0))])


def test_the_first_page_shows_the_status_line_the_update_writes():
    """The served page and `update_plots` word a design's status the same way (text and class)."""
    page = json.dumps(serve_layout(), cls=PlotlyJSONEncoder)
    stability = full_car_results(DEFAULT_DESIGN, 0.1, 100.0).stability
    text, class_name = tables.design_status(stability)
    assert (text, class_name) == ("Design is stable.", "status ok")
    assert json.dumps({"children": text, "id": "design-status", "className": class_name})[1:-1] in page
