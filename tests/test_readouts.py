"""What follows a drawn design, in one request (components/full_car/readouts.py): the read-outs of that
design and the page link that restores it, each checked against the library and the link's
parser, not against the callbacks it calls."""

from __future__ import annotations

import dataclasses
import json

import pytest
from dash import no_update
from dash.exceptions import PreventUpdate
from test_callbacks import SEDAN, SKYHOOK, view_controls
from test_page_link import EVERYTHING, OVERLAY_NAMES, QUARTER_IDS, QUARTER_OVERLAY_NAMES, controls_of, quarter_values

import vehicle_model as vm
from components.full_car import readouts
from components.page import ids
from components.page.design import Design
from components.page.link import PageState, page_from_query


def link_states(page: PageState, applied=True, href="http://lab.example/?old=1") -> dict:
    """The link's State values of a page showing `page` (the argument `link`)."""
    return {
        "view_values": view_controls(page.view),
        "applied": applied,
        "controls": controls_of(page),
        "quarter_values": quarter_values(page.quarter_car),
        "quarter_ids": QUARTER_IDS,
        "href": href,
        "time": None,
    }


def follow(page: PageState, design: Design | None = None, preset="sedan", **link) -> dict:
    drawn = (design or page.design).to_dict()
    return readouts.follow_drawn_design(drawn, preset, link_states(page, **link))


def body_heave_hz(design: Design) -> str:
    modes = vm.modes(design.vehicle, design.suspension)
    return f"{modes.set_index('name').at['body heave', 'natural_freq_hz']:.3f}"


def modes_text(answer: dict) -> str:
    return json.dumps(answer["modes"].to_plotly_json(), default=lambda c: c.to_plotly_json())


def test_one_answer_holds_the_readouts_and_a_link_that_restores_the_page():
    answer = follow(EVERYTHING)
    assert body_heave_hz(SKYHOOK) in modes_text(answer)
    assert answer["share_link"] == "http://lab.example/" + answer["address_query"]
    restored, missing = page_from_query(answer["address_query"], OVERLAY_NAMES, QUARTER_OVERLAY_NAMES)
    assert dataclasses.replace(restored, view=EVERYTHING.view) == EVERYTHING and missing == []
    # the band went through the slider's log10 values
    band = (restored.view.f_min_hz, restored.view.f_max_hz)
    assert band == pytest.approx((EVERYTHING.view.f_min_hz, EVERYTHING.view.f_max_hz), rel=1e-12)
    assert dataclasses.replace(restored.view, f_min_hz=EVERYTHING.view.f_min_hz, f_max_hz=EVERYTHING.view.f_max_hz) == (
        EVERYTHING.view
    )


def test_the_link_carries_the_drawn_design_not_another():
    moved = Design(
        SKYHOOK.vehicle, dataclasses.replace(SKYHOOK.rates, heave_stiffness=SKYHOOK.rates.heave_stiffness * 1.1)
    )
    answer = follow(EVERYTHING, design=moved)
    restored, _ = page_from_query(answer["address_query"], OVERLAY_NAMES, QUARTER_OVERLAY_NAMES)
    assert restored.design == moved
    assert body_heave_hz(moved) in modes_text(answer) and body_heave_hz(moved) != body_heave_hz(SKYHOOK)


def test_before_the_link_is_read_the_readouts_go_alone():
    answer = follow(PageState(design=SEDAN), applied=False)
    assert answer["address_query"] is no_update and answer["share_link"] is no_update
    assert body_heave_hz(SEDAN) in modes_text(answer)


def test_a_view_that_shows_nothing_sends_nothing():
    page = PageState(design=SEDAN)
    link = link_states(page)
    link["view_values"] = ["heave", "log", [], [1.0, 1.0], "N"]  # an empty band
    with pytest.raises(PreventUpdate):
        readouts.follow_drawn_design(SEDAN.to_dict(), "sedan", link)


def test_cached_readouts_are_those_of_each_design():
    """Designs in turn, then again: each answer (from the cache the second time) shows its own
    design's modes and its own baseline summary."""
    designs = [SEDAN, SKYHOOK, Design(SEDAN.vehicle, dataclasses.replace(SEDAN.rates, heave_stiffness=40e3))]
    first = [modes_text(follow(PageState(design=d))) for d in designs]
    again = [modes_text(follow(PageState(design=d))) for d in reversed(designs)][::-1]
    assert first == again
    assert [body_heave_hz(d) in text for d, text in zip(designs, again, strict=True)] == [True] * 3
    pinned = follow(PageState(design=SEDAN, baseline=SKYHOOK))["baseline"]
    assert follow(PageState(design=SEDAN))["baseline"] is None and pinned is not None


def test_a_move_costs_one_request_and_the_link_follows_only_what_the_plots_do_not_draw():
    """As the page's renderer reads the callbacks (/_dash-dependencies): the drawn-design store
    sets off one server callback, which writes the read-outs and the link; `write_link` has the
    view, baseline and overlays as State (they reach the link through the drawn design) and
    still follows the tabs, the road and the rest."""
    import app

    dependencies = app.server.test_client().get("/_dash-dependencies").get_json()
    server = [cb for cb in dependencies if not cb.get("clientside_function")]
    followers = [cb for cb in server if {"id": ids.DRAWN_DESIGN, "property": "data"} in cb["inputs"]]
    assert len(followers) == 1
    assert ids.MODES_TABLE in followers[0]["output"] and f"{ids.SHARE_LINK}.value@" in followers[0]["output"]
    (link,) = [cb for cb in server if cb["output"] == f"..{ids.ADDRESS_QUERY}.data...{ids.SHARE_LINK}.value.."]
    inputs = {str(i["id"]) for i in link["inputs"]}
    assert not inputs & {ids.DRAWN_DESIGN, ids.SCALE, ids.INPUT_MODE, ids.FREQ_RANGE, ids.BASELINE, ids.OVERLAYS}
    assert {ids.TABS, ids.PLOT_TABS, ids.ROAD_CLASS, ids.URL_APPLIED, ids.LESSON_MENU} <= inputs
