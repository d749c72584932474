"""A tab's first opening and a link that opens the Time response tab, in a real headless Chromium
(GPU disabled; issue 23's targets: a tab's first opening at most 300 ms to its last plot, the link
at most 2 s).

    .venv/bin/python benchmarks/bench_tab_open.py [--rounds 3] [--compare OTHER_CHECKOUT]

Starts `app.py` of each checkout on a free loopback port and warms it with one load that is not
counted; the checkouts take turns. Each round is a new Chromium with a new, empty profile. A
script run before the page's own (CDP Page.addScriptToEvaluateOnNewDocument) records, for every
Plotly graph as it appears, each 'plotly_afterplot' and 'plotly_animated', and each request to the
server. A tab's opening: the page loaded and quiet, a click on the tab's label starts the clock,
and it stops at the last plot drawn once the page is quiet again (no request in flight, no plot
drawn for 1.5 s). The link: from the navigation to `/?tab=time` to the last of the time tab's plots
drawn, the page quiet. Not a pytest test.
"""

from __future__ import annotations

import argparse
import contextlib
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_slider_latency import _uptime, add_compare_argument, app_server, chromium, free_port  # noqa: E402

TAB_LABELS = ("Quarter car", "Road & comfort", "Time response")
"""The tabs opened, by the label a person clicks (the same in the checkouts compared)."""
QUIET_S = 1.5
TIMEOUT_S = 60.0

RECORDER = """
window.__tabs = {click: null, draws: [], requests: 0};
const record = window.__tabs;
document.addEventListener('click', () => { record.click = performance.now(); record.draws = []; }, true);
setInterval(() => {
    document.querySelectorAll('.js-plotly-plot').forEach(gd => {
        if (gd.__tabsWatched || !gd.on) { return; }
        gd.__tabsWatched = true;
        const root = gd.closest('.dash-graph');
        const name = root ? root.id : '';
        for (const event of ['plotly_afterplot', 'plotly_animated']) {
            gd.on(event, () => record.draws.push({t: performance.now(), name: name}));
        }
    });
}, 5);
const fetched = window.fetch;
window.fetch = function () {
    record.requests += 1;
    return fetched.apply(this, arguments).finally(() => { record.requests -= 1; });
};
"""

QUIET = """
const [quietMs, timeoutMs, only, done] = arguments;
const t0 = performance.now();
(function check() {
    const record = window.__tabs, now = performance.now();
    const draws = record.draws.filter(d => !only || d.name.includes(only));
    const last = draws.length ? draws[draws.length - 1].t : null;
    if (now - t0 > timeoutMs) { done(null); return; }
    if (last !== null && record.requests === 0 && now - last > quietMs) {
        done(last - (record.click === null ? 0 : record.click));
    } else { setTimeout(check, 20); }
})();
"""


def _open(driver, url: str) -> None:
    driver.execute_cdp_cmd("Page.addScriptToEvaluateOnNewDocument", {"source": RECORDER})
    driver.get(url)


def _quiet_ms(driver, only: str = "") -> float | None:
    driver.set_script_timeout(TIMEOUT_S + 5)
    return driver.execute_async_script(QUIET, QUIET_S * 1e3, TIMEOUT_S * 1e3, only)


def tab_openings(url: str) -> dict[str, float | None]:
    """{tab label: ms from the click to its last plot} in one fresh browser."""
    from selenium.webdriver.common.by import By

    found = {}
    with chromium() as driver:
        driver.set_window_size(1600, 1000)
        _open(driver, url)
        _quiet_ms(driver)
        for label in TAB_LABELS:
            tab = driver.find_element(By.XPATH, f"//*[contains(@class, 'tab') and normalize-space()='{label}']")
            tab.click()
            found[label] = _quiet_ms(driver)
    return found


def time_link(url: str) -> float | None:
    """ms from the navigation to `?tab=time` to the time tab's last plot."""
    with chromium() as driver:
        driver.set_window_size(1600, 1000)
        _open(driver, url + "?tab=time")
        return _quiet_ms(driver, only="time")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=3, help="fresh browsers per checkout (default 3)")
    add_compare_argument(parser)
    args = parser.parse_args()
    checkouts = [ROOT, *[c.resolve() for c in args.compare]]
    results = {c: {"link": [], **{label: [] for label in TAB_LABELS}} for c in checkouts}
    print(_uptime())
    servers = {}
    try:
        with contextlib.ExitStack() as stack:
            for checkout in checkouts:
                servers[checkout] = stack.enter_context(app_server(free_port(), checkout))
                time_link(servers[checkout])  # warm the server: not counted
            for _round in range(args.rounds):
                for checkout in checkouts:
                    for label, ms in tab_openings(servers[checkout]).items():
                        results[checkout][label].append(ms)
                    results[checkout]["link"].append(time_link(servers[checkout]))
                    time.sleep(1.0)
    finally:
        print(_uptime())
    for checkout in checkouts:
        print(f"checkout: {checkout.name}")
        for key, values in results[checkout].items():
            measured = [v for v in values if v is not None]
            median = f"{statistics.median(measured):7.0f} ms" if measured else "   none"
            what = "link ?tab=time, to its last plot" if key == "link" else f"first opening of {key}"
            print(f"  {what:<40} median {median}  ({', '.join(f'{v:.0f}' for v in measured)}; timed out "
                  f"{len(values) - len(measured)})")  # fmt: skip


if __name__ == "__main__":
    main()
