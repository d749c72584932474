"""The page's light first load: Plotly's partial bundle vendored in assets/vendor/ (the version
the installed plotly writes figures for, and the only Plotly the page fetches, holding every
trace type the page draws), and responses compressed for a browser that accepts it."""

from __future__ import annotations

import gzip
import re
from pathlib import Path

import plotly.offline
import pytest
from dash.testing.wait import until

ROOT = Path(__file__).resolve().parents[1]
VENDOR = ROOT / "assets" / "vendor"
TIMEOUT = 30.0


def vendored_bundles() -> list[Path]:
    return sorted(VENDOR.glob("plotly*.js"))


def test_the_vendored_plotly_is_the_one_the_installed_plotly_writes_figures_for():
    (bundle,) = vendored_bundles()
    header = bundle.read_text(encoding="utf-8")[:300]
    version = re.search(r"plotly\.js \(basic - minified\) v(\S+)", header)
    assert version, header
    assert version.group(1) == plotly.offline.get_plotlyjs_version()
    assert version.group(1) in bundle.name
    assert bundle.with_suffix("").with_suffix(".LICENSE").exists(), "the bundle's licence is not beside it"


@pytest.fixture(scope="module")
def client():
    from app import app

    return app.server.test_client()


def test_the_page_and_its_scripts_are_sent_compressed_to_a_browser_that_takes_it(client):
    page = client.get("/", headers={"Accept-Encoding": "gzip"})
    assert page.headers.get("Content-Encoding") == "gzip"
    html = gzip.decompress(page.get_data()).decode()
    assert html.startswith("<!DOCTYPE html>")
    script = re.search(r'src="(/assets/vendor/plotly[^"]+)"', html)
    assert script, "the page does not load the vendored Plotly"
    sent = client.get(script.group(1), headers={"Accept-Encoding": "gzip, deflate, br, zstd"})
    assert sent.headers.get("Content-Encoding") in {"br", "zstd"}
    assert len(sent.get_data()) < 0.5 * vendored_bundles()[0].stat().st_size


VISIT_TABS = """
const done = arguments[0];
const shown = (el) => el.offsetParent !== null;
// The last one in the page first: a tab's own tabs before the next tab of its strip.
const next = [...document.querySelectorAll('.tab')].reverse()
    .find((tab) => shown(tab) && !done.includes(tab.textContent.trim()));
if (next) { next.click(); return next.textContent.trim(); }
return null;
"""

DRAWN = """
return [...document.querySelectorAll('.js-plotly-plot')]
    .filter((gd) => gd.offsetParent && gd._fullLayout && gd.data && gd.data.length)
    .map((gd) => ({types: gd.data.map((trace) => trace.type || 'scatter'),
                   title: gd._fullLayout.title && gd._fullLayout.title.text}));
"""


@pytest.mark.browser
def test_every_tab_draws_with_the_vendored_plotly_alone(dash_duo):
    """The page fetches no Plotly but the vendored one, and every figure on every tab (each
    tab opened in turn, nested ones too) is made of trace types that bundle has: Plotly would
    draw nothing for another."""
    driver = dash_duo.driver
    driver.get(dash_duo.server_url)
    until(lambda: driver.execute_script(DRAWN), TIMEOUT, msg="no figure drawn")
    assert driver.execute_script("return window.Plotly.version;") == plotly.offline.get_plotlyjs_version()
    registered = set(driver.execute_script("return Object.keys(window.Plotly.PlotSchema.get().traces);"))
    visited, figures = [], 0
    while (tab := driver.execute_script(VISIT_TABS, visited)) is not None:
        visited.append(tab)
        until(lambda: driver.execute_script(DRAWN), TIMEOUT, msg=f"no figure drawn on the {tab} tab")
        for figure in driver.execute_script(DRAWN):
            assert set(figure["types"]) <= registered, f"{tab}: {figure['title']}: {figure['types']}"
            figures += 1
    assert len(visited) >= 8 and figures >= len(visited), (visited, figures)
    plotly_scripts = driver.execute_script(
        "return performance.getEntriesByType('resource').map((e) => e.name).filter((name) => /plotly/i.test(name));"
    )
    assert plotly_scripts and all("/assets/vendor/" in name for name in plotly_scripts), plotly_scripts
