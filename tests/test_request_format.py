"""The Dash behaviour `components/page/payload.py` rests on, checked against the installed Dash: the
callback map it reads, and the bodies the real renderer posts from a real page. A Dash upgrade
that changes either fails here, with a message that points at page/payload.py, rather than in
production as every request answered 400.
"""

from __future__ import annotations

import dash
import pytest
from test_app_browser import click_radio, open_page, press_right, wait_until

from app import app
from components.page import ids, payload

CHANGED = "Dash changed the request format that components/page/payload.py checks"


@pytest.fixture(scope="module")
def callback_map() -> dict:
    """The app's callback map, as Dash fills it before the first request."""
    app.server.test_client().get("/_dash-dependencies")
    assert app.callback_map, f"{CHANGED}: app.callback_map is empty after a request"
    return app.callback_map


def test_callback_map_holds_what_payload_reads(callback_map):
    for key, callback in callback_map.items():
        missing = {"output", "inputs", "state", "no_output"} - callback.keys()
        assert not missing, f"{CHANGED}: app.callback_map[{key!r}] has no {sorted(missing)}"
        declared = callback["output"]
        outputs = [declared] if isinstance(declared, dash.Output) else declared
        assert isinstance(outputs, list) and all(isinstance(o, dash.Output) for o in outputs), (
            f"{CHANGED}: app.callback_map[{key!r}]['output'] is not an Output or a list of them: {declared!r:.200}"
        )
        assert callback["no_output"] == (not outputs), f"{CHANGED}: 'no_output' of {key!r} disagrees with its outputs"


def test_dependency_ids_read_back_to_the_dependencies_dash_wrote(callback_map):
    """`payload.dependency_id` inverts Dash's own encoding: the dependency it rebuilds writes
    itself (public `DashDependency.to_dict`) as the spec it was read from."""
    patterns = 0
    for key, callback in callback_map.items():
        for kind, make in (("inputs", dash.Input), ("state", dash.State)):
            for spec in callback[kind]:
                component_id = payload.dependency_id(spec["id"])
                patterns += isinstance(component_id, dict)
                rebuilt = make(component_id, spec["property"], allow_optional=spec.get("allow_optional", False))
                assert rebuilt.to_dict() == spec, f"{CHANGED}: {kind} spec {spec} of {key!r} reads back as {rebuilt}"
    assert patterns, "the app has pattern-matching dependencies, so this test must have read some"


def test_wildcards_are_read_as_dashs_own():
    rate_group = dash.State({"type": ids.RATE, "name": dash.ALL}, "value").to_dict()
    assert payload.dependency_id(rate_group["id"]) == {"type": ids.RATE, "name": dash.ALL}


@pytest.mark.browser
def test_the_renderer_posts_exactly_the_keys_payload_reads(dash_duo, monkeypatch):
    """Every body the page posts while it loads, draws a rate move itself (its followers post)
    and has the server redraw a scale change: the keys page/payload.py reads (`state` only for a
    callback with state), the ones nothing reads, and nothing else; each passes the check."""
    posted = []
    check = payload.check_update_request

    def recording(body, callback_map):
        posted.append(body)
        return check(body, callback_map)

    monkeypatch.setattr(payload, "check_update_request", recording)
    open_page(dash_duo)
    press_right(dash_duo, "heave_damping")
    click_radio(dash_duo, ids.SCALE, "db")
    # Wait for the scale change itself: the rate move's followers may still be posting.
    wait_until(
        lambda: any(f"{ids.SCALE}.value" in body["changedPropIds"] for body in list(posted)),
        "the scale change posted nothing",
    )

    assert posted, "the page posted no update requests"
    for body in posted:
        callback = app.callback_map[body["output"]]
        expected = payload.UPDATE_REQUEST_KEYS | payload.UNREAD_REQUEST_KEYS
        if not callback["state"]:
            expected -= {"state"}
        assert body.keys() == expected, (
            f"{CHANGED}: the renderer posted the keys {sorted(body.keys())} for {body['output'][:80]!r}, "
            f"page/payload.py expects {sorted(expected)}"
        )
        try:
            check(body, app.callback_map)
        except payload.BadRequestPayload as error:
            pytest.fail(f"{CHANGED}: page/payload.py rejects a body the renderer posted ({error})")
    triggers = {prop for body in posted for prop in body["changedPropIds"]}
    assert f"{ids.SCALE}.value" in triggers
