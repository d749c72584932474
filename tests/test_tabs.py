"""The tab registry and what the page's callbacks do at load: the shell's tab strip is the
registry's, each tab's package builds its own content, and no server callback runs at page
load but the link's reader, nor waits on the tab strip (a closed tab's view sends no request)."""

from __future__ import annotations

import importlib

from dash import dcc

from app import app
from components.page import ids
from components.page.link import PageState, page_from_query, page_to_query
from components.page.shell import serve_layout
from components.page.tabs import TAB_IDS, TABS


def find(component, component_id):
    """The component of the layout with id `component_id`, or None."""
    if getattr(component, "id", None) == component_id:
        return component
    children = getattr(component, "children", None)
    for child in children if isinstance(children, (list, tuple)) else [children]:
        if child is not None and not isinstance(child, (str, int, float)):
            found = find(child, component_id)
            if found is not None:
                return found
    return None


def test_the_tab_strip_is_the_registry_and_each_package_builds_its_tab():
    strip = find(serve_layout(), ids.TABS)
    assert isinstance(strip, dcc.Tabs)
    assert [(tab.value, tab.label) for tab in strip.children] == [(tab.id, tab.label) for tab in TABS]
    for tab in TABS:
        assert tab.module() is importlib.import_module(f"components.{tab.package}.tab")


def test_the_link_opens_every_tab_of_the_registry():
    for tab in TAB_IDS:
        page, missing = page_from_query(page_to_query(PageState(tab=tab)), (), ())
        assert page.tab == tab and missing == []


def server_callbacks() -> list[dict]:
    """The page's server callbacks as the renderer reads them (`/_dash-dependencies`)."""
    dependencies = app.server.test_client().get("/_dash-dependencies").get_json()
    return [entry for entry in dependencies if not entry.get("clientside_function")]


def test_no_server_callback_but_the_links_reader_runs_at_page_load():
    """A callback without prevent_initial_call is requested as the page loads; a tab's view that
    answers 'not open' to it costs a request that answers nothing (HTTP 204)."""
    at_load = [entry["output"] for entry in server_callbacks() if not entry.get("prevent_initial_call")]
    assert len(at_load) == 1 and f"{ids.PENDING_DESIGN}.data" in at_load[0], at_load


def test_no_tabs_view_is_set_off_by_the_tab_strip():
    """Opening a tab sets its view off through its pass-on store (written in the browser only
    while the tab is open), never a request to every tab's view on every tab change; only the
    page link, which records the open tab, follows the tab strip."""
    for entry in server_callbacks():
        if f"{ids.ADDRESS_QUERY}.data" in entry["output"]:
            continue  # write_link
        triggers = [dependency["id"] for dependency in entry["inputs"]]
        assert ids.TABS not in triggers, entry["output"]
