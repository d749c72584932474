"""Many users, in short: gunicorn with several workers, concurrent clients each dragging a slider
through a design of its own (each update followed by the read-outs and the link, as in the page);
no errors, and every client gets its own design's numbers back.

The driver is shared with the load benchmark (`benchmarks/load_test.py`, the full figures).
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import load_driver

WORKERS, CLIENTS, REQUESTS = 3, 8, 5
TIME_LIMIT_S = 20.0


@pytest.fixture(scope="module")
def report() -> load_driver.Report:
    with load_driver.gunicorn_server(workers=WORKERS, start_timeout=30.0) as server:
        return load_driver.run_load(
            server, clients=CLIENTS, requests_per_client=REQUESTS, time_limit_s=TIME_LIMIT_S, redraw_every=REQUESTS
        )


def test_concurrent_clients_get_no_errors(report):
    print("\n" + report.summary())
    assert report.errors == []
    assert report.server_errors == []
    assert report.completed == CLIENTS * REQUESTS
    assert report.followers == 2, "the read-outs and the share link follow each update"
    assert all(s.follow_latency_s is not None for s in report.samples)
    # each client posted slider patches and one whole-figure redraw (a change of view)
    assert {s.redraw for s in report.samples} == {False, True}


def test_every_client_gets_its_own_design_back(report):
    assert report.mismatches == []
    assert report.checked == CLIENTS * REQUESTS
    assert report.clients_checked == CLIENTS
    owners: dict[float, set[int]] = {}
    for sample in report.samples:
        owners.setdefault(sample.rates[load_driver.DRAGGED], set()).add(sample.client)
    assert all(len(clients) == 1 for clients in owners.values())  # no two clients share a design
    assert len(owners) == CLIENTS * (REQUESTS - 1)  # a new design per slider move (the redraw keeps it)


def test_the_check_tells_another_clients_design(report):
    """Checked against a neighbour's design, a response fails: on the design store, and on the
    plotted curve alone."""
    mine = next(s for s in report.samples if s.client == 0 and not s.redraw)
    theirs = next(s for s in report.samples if s.client == 1 and not s.redraw)
    assert load_driver.check_sample(mine) is None
    assert "design store" in load_driver.check_sample(mine, theirs.vehicle, theirs.rates)
    relabelled = dataclasses.replace(mine, rates=theirs.rates, stored={**mine.stored, "modal_rates": theirs.rates})
    assert "body heave differs" in load_driver.check_sample(relabelled)
    other_table = dataclasses.replace(mine, modes_text=theirs.modes_text)
    assert "modes table" in load_driver.check_sample(other_table)
