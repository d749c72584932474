"""Many users, in short: gunicorn with several workers, concurrent clients each dragging a slider
through a design of its own (each move drawn in the page, so the server gets only what follows
it: the read-outs and the link) and now and then redrawing whole figures (`update_plots`, then
the read-outs and the link); no errors, and every client gets its own design's numbers back.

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


def first(report: load_driver.Report, client: int, *, redraw: bool) -> load_driver.Sample:
    return next(s for s in report.samples if s.client == client and s.redraw == redraw)


def test_concurrent_clients_get_no_errors(report):
    print("\n" + report.summary())
    assert report.errors == []
    assert report.server_errors == []
    assert report.completed == CLIENTS * REQUESTS
    assert report.followers == 1, "the read-outs and the share link follow each drawn design in one request"
    # each client made rate moves and one whole-figure redraw (a change of view)
    assert {s.redraw for s in report.samples} == {False, True}
    redraws = [s for s in report.samples if s.redraw]
    assert len(redraws) == CLIENTS
    assert all(0 < s.update_s < s.latency_s for s in redraws), "a redraw's time holds update_plots and its followers"
    assert all(s.update_s is None and s.stored is None for s in report.samples if not s.redraw)
    # the CPU the workers and the clients spent, read from /proc and this process
    assert report.server_cpu_s > 0 and report.client_cpu_s > 0


def test_every_client_gets_its_own_design_back(report):
    assert report.mismatches == []
    assert report.checked == CLIENTS * REQUESTS
    assert report.clients_checked == CLIENTS
    owners: dict[float, set[int]] = {}
    for sample in report.samples:
        owners.setdefault(sample.rates[load_driver.DRAGGED], set()).add(sample.client)
    assert all(len(clients) == 1 for clients in owners.values())  # no two clients share a design
    assert len(owners) == CLIENTS * (REQUESTS - 1)  # a new design per move (the redraw keeps the last)


def test_a_redraw_sends_the_rates_the_page_drew(report):
    """The rates are State of `update_plots`: a redraw sends the last move's, not the layout's."""
    for client in range(CLIENTS):
        steps = [s for s in report.samples if s.client == client]
        assert steps[-1].redraw and steps[-1].rates == steps[-2].rates


def test_the_check_tells_another_clients_design(report):
    """Checked against a neighbour's design, a step fails: a move on its modes table; a redraw on
    the design store, on the plotted curve alone, and on its modes table."""
    mine, theirs = first(report, 0, redraw=False), first(report, 1, redraw=False)
    assert load_driver.check_sample(mine) is None
    assert "modes table" in load_driver.check_sample(mine, theirs.vehicle, theirs.rates)
    assert "modes table" in load_driver.check_sample(dataclasses.replace(mine, modes_text=theirs.modes_text))

    mine, theirs = first(report, 0, redraw=True), first(report, 1, redraw=True)
    assert load_driver.check_sample(mine) is None
    assert "design store" in load_driver.check_sample(mine, theirs.vehicle, theirs.rates)
    relabelled = dataclasses.replace(mine, rates=theirs.rates, stored={**mine.stored, "modal_rates": theirs.rates})
    assert "body heave differs" in load_driver.check_sample(relabelled)
    assert "modes table" in load_driver.check_sample(dataclasses.replace(mine, modes_text=theirs.modes_text))


def test_a_worker_killed_mid_run_costs_at_most_its_request():
    """SIGKILL one worker while the clients run: at most the one request it held fails (its
    client's error), every other step comes back with its own design, and the master has
    replaced the worker (as many workers as before, the killed pid not among them)."""
    with load_driver.gunicorn_server(workers=WORKERS, start_timeout=30.0) as server:
        report = load_driver.run_load(
            server,
            clients=CLIENTS,
            requests_per_client=4 * REQUESTS,  # a run of about a second here: the kill falls inside it
            time_limit_s=2 * TIME_LIMIT_S,
            redraw_every=REQUESTS,
            kill_after_s=0.2,
        )
    print("\n" + report.summary())
    assert len(report.killed) == 1 and report.killed[0] in report.workers_before
    assert len(report.workers_before) == WORKERS
    assert len(report.workers_after) == WORKERS and report.killed[0] not in report.workers_after
    lost = CLIENTS * 4 * REQUESTS - report.completed
    assert lost <= 1 and len(report.errors) == lost, report.errors
    assert report.mismatches == [] and report.server_errors == []
    assert report.ok
