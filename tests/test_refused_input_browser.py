"""What the page does with what it refuses, in a real Chromium: a link it cannot read, and a
file too large to be a design file. It says so in words, the server answers every request, and
the link box shows the link of what the page does show."""

from __future__ import annotations

import pytest
from test_app_browser import by_id, plot, share_link, wait_until

from components.page import ids
from components.page.link import PageState, page_to_query

pytestmark = pytest.mark.browser

REFUSED_LINKS = {
    "?tab=time&t.event=volcano&t.speed_kmh=-5": "volcano",
    "?tab=time&t.speed_kmh=-5": "speed",
    "?tab=garage": "garage",
    "?heave_stiffness=lots": "heave_stiffness",
}
"""A refused link -> a word its message must name."""

FAILED_REQUESTS = """
return performance.getEntriesByType('resource')
    .filter(e => e.name.includes('_dash-') && e.responseStatus >= 400)
    .map(e => e.name + ' ' + e.responseStatus);
"""


def severe_console_entries(duo) -> list[dict]:
    return [entry for entry in duo.driver.get_log("browser") if entry["level"] == "SEVERE"]


def message(duo) -> str:
    return duo.driver.execute_script(
        "const el = document.getElementById(arguments[0]); return el ? el.innerText : '';", ids.LOAD_MESSAGE
    )


@pytest.mark.parametrize("query", REFUSED_LINKS)
def test_a_refused_link_is_told_in_words_and_the_link_box_shows_the_page(dash_duo, query):
    dash_duo.driver.get("about:blank")  # a fresh page: its requests and console are the link's alone
    severe_console_entries(dash_duo)  # empties the log
    url = dash_duo.server_url.rstrip("/") + "/" + query
    dash_duo.driver.get(url)
    wait_until(lambda: "could not be read" in message(dash_duo), f"{query} was not reported")
    assert REFUSED_LINKS[query] in message(dash_duo).lower()
    wait_until(lambda: plot(dash_duo, "body"), "the page did not draw the default design")
    assert dash_duo.driver.current_url == url, "the address the user opened was replaced"
    shown = dash_duo.server_url.rstrip("/") + "/" + page_to_query(PageState())  # the default page
    wait_until(lambda: share_link(dash_duo) == shown, f"the link box is not the default page's: {share_link(dash_duo)}")
    assert dash_duo.driver.execute_script(FAILED_REQUESTS) == []
    assert severe_console_entries(dash_duo) == []


def test_a_file_over_the_limit_is_refused_in_words(dash_duo, tmp_path):
    dash_duo.driver.get(dash_duo.server_url)
    wait_until(lambda: plot(dash_duo, "body"), "the page did not draw")
    wait_until(lambda: dash_duo.driver.find_elements("css selector", "#design-upload input[type=file]"), "no upload")
    severe_console_entries(dash_duo)
    path = tmp_path / "design.json"
    path.write_text('{"format": "ride-lab-design", "padding": "' + "x" * 150_000 + '"}')
    by_id(dash_duo, ids.UPLOAD, "input[type=file]").send_keys(str(path))
    wait_until(
        lambda: "kB" in message(dash_duo),
        f"the large file was not refused in words: {message(dash_duo)!r}, {severe_console_entries(dash_duo)}",
    )
    assert message(dash_duo) == (
        "Could not load design.json: it is 150 kB, too large for a design file (at most 100 kB)."
        " The design is unchanged."
    )
    assert "error" in by_id(dash_duo, ids.LOAD_MESSAGE).get_attribute("class")
    assert severe_console_entries(dash_duo) == []
