"""A cold page in a real headless Chromium (GPU disabled): from the navigation to the page usable,
its plots and sliders drawn (issue 23's target: at most 1.5 s), with the requests and the bytes
it took, and, from a Chromium trace of one more load, where the time went.

    .venv/bin/python benchmarks/bench_cold_load.py [--loads 5] [--compare OTHER_CHECKOUT]

Starts `app.py` of each checkout on a free loopback port, as the README's app command does, and
warms its server with one load that is not counted. Each measured load is a new Chromium with a
new, empty profile (nothing cached, no compiled code kept), the checkouts taking turns. A script
run before the page's own (CDP Page.addScriptToEvaluateOnNewDocument) samples every 10 ms how
many visible plots show traces and how many visible sliders there are; once the page is quiet
(plots and sliders shown, no request in flight, nothing started, ended or changed for 1.5 s),
it was usable when those counts last changed. Requests and bytes
are the page's resource timing: bytes "sent" are the responses as transferred (compressed, if
the server compressed them), "decoded" the same bodies unpacked. The traced load records the
devtools.timeline trace from the start; its main thread's busy time up to usable is split by
task and its JS by file (the sampling profiler), the rest is waiting on the network and the
server. Not a pytest test.
"""

from __future__ import annotations

import argparse
import collections
import contextlib
import os
import statistics
import sys
import time
from pathlib import Path
from urllib.parse import urlparse

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_slider_latency import (  # noqa: E402
    _profile_by_script,
    _uptime,
    add_compare_argument,
    app_server,
    chromium,
    free_port,
    trace_events,
)

WINDOW = (1600, 1000)
QUIET_S = 1.5
"""The page has loaded once it shows plots and sliders and for this long no request has started
or ended and nothing drawn has changed."""
LOAD_TIMEOUT_S = 90.0

PROBE = """
(() => {
    const probe = window.__coldLoad = {samples: [], start: performance.now(), inflight: 0, lastFetch: 0};
    console.timeStamp('cold-load-probe');
    const fetch = window.fetch;
    const settled = () => { probe.inflight -= 1; probe.lastFetch = performance.now(); };
    window.fetch = function () {
        probe.inflight += 1;
        probe.lastFetch = performance.now();
        return fetch.apply(this, arguments).finally(settled);
    };
    const visible = (element) => element.getClientRects().length > 0 && element.offsetParent !== null;
    const sample = () => {
        const graphs = Array.from(document.querySelectorAll('.js-plotly-plot')).filter(visible);
        const plots = graphs.filter((gd) => gd.data && gd.data.length && gd.querySelector('.main-svg .trace')).length;
        const sliders = Array.from(document.querySelectorAll('[role=slider]')).filter(visible).length;
        const last = probe.samples[probe.samples.length - 1];
        if (!last || last.plots !== plots || last.sliders !== sliders) {
            probe.samples.push({ms: performance.now(), plots: plots, sliders: sliders});
        }
    };
    setInterval(sample, 10);
})();
"""

SETTLED = """
const probe = window.__coldLoad, quietMs = arguments[0];
if (!probe || document.readyState !== 'complete' || probe.inflight) { return false; }
const last = probe.samples[probe.samples.length - 1];
if (!last || !last.plots || !last.sliders) { return false; }
const ends = performance.getEntriesByType('resource').map((e) => e.responseEnd);
return performance.now() - Math.max(last.ms, probe.lastFetch, ...ends) >= quietMs;
"""
"""True once the page shows plots and sliders, has no request of its own in flight and nothing
has changed for `quietMs`."""

RESULTS = """
const entries = performance.getEntriesByType('resource').map((e) => e.toJSON());
const paint = Object.fromEntries(performance.getEntriesByType('paint').map((e) => [e.name, e.startTime]));
const nav = performance.getEntriesByType('navigation')[0].toJSON();
return {samples: window.__coldLoad.samples, probeStart: window.__coldLoad.start, resources: entries,
        paint: paint, navigation: nav};
"""


def load_once(url: str, trace: bool = False) -> dict:
    """One cold load of `url` in a new Chromium: the probe's samples, the resource timing, and
    (with `trace`) the trace's events and a sampled JS profile of the load."""
    with chromium(trace) as driver:
        driver.set_window_size(*WINDOW)
        driver.set_script_timeout(LOAD_TIMEOUT_S)
        if trace:  # the profiler must start in the page's renderer: one of the same site (a 404 of no asset)
            driver.get(url + "assets/no-such-file")
            driver.execute_cdp_cmd("Profiler.enable", {})
            driver.execute_cdp_cmd("Profiler.setSamplingInterval", {"interval": 500})
            driver.execute_cdp_cmd("Profiler.start", {})
        driver.execute_cdp_cmd("Page.addScriptToEvaluateOnNewDocument", {"source": PROBE})
        driver.get(url)
        deadline = time.monotonic() + LOAD_TIMEOUT_S
        while True:
            time.sleep(0.25)
            if driver.execute_script(SETTLED, QUIET_S * 1e3):
                break
            if time.monotonic() > deadline:
                raise RuntimeError("the page did not settle")
        result = driver.execute_script(RESULTS)
        if trace:
            result["profile"] = driver.execute_cdp_cmd("Profiler.stop", {})["profile"]
            result["events"], result["marks"] = trace_events(driver)
        return result


def figures_of(load: dict) -> dict:
    """Time to usable and what the load asked for, from one load's results."""
    final = load["samples"][-1]
    usable_ms = final["ms"]
    resources = load["resources"]
    nav = load["navigation"]
    callbacks = [e for e in resources if urlparse(e["name"]).path.endswith("/_dash-update-component")]
    return {
        "usable_ms": usable_ms,
        "plots": final["plots"],
        "sliders": final["sliders"],
        "fcp_ms": load["paint"].get("first-contentful-paint", float("nan")),
        "requests": 1 + len(resources),
        "requests_before_usable": 1 + sum(e["startTime"] < usable_ms for e in resources),
        "callbacks": len(callbacks),
        "callbacks_before_usable": sum(e["startTime"] < usable_ms for e in callbacks),
        "sent_kb": (nav["transferSize"] + sum(e["transferSize"] for e in resources)) / 1e3,
        "decoded_kb": (nav["decodedBodySize"] + sum(e["decodedBodySize"] for e in resources)) / 1e3,
        "milestones": milestones(load),
    }


def milestones(load: dict) -> dict[str, float]:
    """When the page's main steps ended (ms after the navigation): the HTML, its scripts, the
    layout, the first and the last callback answered, and Plotly (wherever the page got it)."""
    resources = load["resources"]
    out = {"HTML received": load["navigation"]["responseEnd"]}

    def ends(test) -> list[float]:
        return sorted(e["responseEnd"] for e in resources if test(urlparse(e["name"]).path))

    scripts = ends(lambda path: path.endswith(".js"))
    if scripts:
        out["last script received"] = scripts[-1]
    for label, test in (
        ("layout received", lambda path: path.endswith("/_dash-layout")),
        ("Plotly received", lambda path: "plotly" in path.rsplit("/", 1)[-1] and path.endswith(".js")),
    ):
        found = ends(test)
        if found:
            out[label] = found[0]
    answered = ends(lambda path: path.endswith("/_dash-update-component"))
    if answered:
        out["first callback answered"] = answered[0]
        out["last callback answered"] = answered[-1]
    return out


def largest_responses(load: dict, count: int = 8) -> list[str]:
    """The `count` largest responses of a load (decoded), as lines of a table."""
    rows = sorted(load["resources"], key=lambda e: -e["decodedBodySize"])[:count]
    lines = [f"    {'response':<58} {'sent kB':>8} {'decoded kB':>10} {'start ms':>9} {'end ms':>7}"]
    for e in rows:
        name = urlparse(e["name"]).path.rsplit("/", 2)
        label = "/".join(name[-2:])[-58:]
        lines.append(
            f"    {label:<58} {e['transferSize'] / 1e3:8.1f} {e['decodedBodySize'] / 1e3:10.1f}"
            f" {e['startTime']:9.0f} {e['responseEnd']:7.0f}"
        )
    return lines


TRACE_TASKS = (
    "EvaluateScript",
    "v8.compile",
    "FunctionCall",
    "TimerFire",
    "EventDispatch",
    "ParseHTML",
    "UpdateLayoutTree",
    "Layout",
    "PrePaint",
    "Paint",
    "Layerize",
    "MajorGC",
    "MinorGC",
)
"""Main-thread events the traced load is split by (inclusive times: some nest in others; a
timer's JS runs in its TimerFire)."""


def trace_summary(load: dict, usable_ms: float) -> list[str]:
    """Where the main thread's time went from the navigation to usable, from the traced load."""
    events, marks = load["events"], load["marks"]
    if "cold-load-probe" not in marks:
        return ["  (no trace: the probe's mark is missing)"]
    mark = marks["cold-load-probe"]
    main = (mark["pid"], mark["tid"])
    origin = mark["ts"] - load["probeStart"] * 1e3  # the trace's clock at the navigation (us)
    end = origin + usable_ms * 1e3
    totals: dict[str, float] = collections.defaultdict(float)
    scripts: dict[str, float] = collections.defaultdict(float)
    spans = []
    for e in events:
        if (e.get("pid"), e.get("tid")) != main or e.get("ph") != "X" or not origin <= e.get("ts", 0) <= end:
            continue
        ms = e.get("dur", 0) / 1e3
        name = e.get("name")
        spans.append((e["ts"], min(e["ts"] + e.get("dur", 0), end)))
        if name in TRACE_TASKS:
            totals[name] += ms
        if name == "EvaluateScript":
            url = e.get("args", {}).get("data", {}).get("url", "") or "(inline)"
            scripts[urlparse(url).path.rsplit("/", 1)[-1] or url] += ms
    busy = covered_ms(spans)
    lines = [
        f"  traced load: usable at {usable_ms:.0f} ms; its main thread busy {busy:.0f} ms"
        f" ({100 * busy / usable_ms:.0f} %), waiting {usable_ms - busy:.0f} ms (network, server, timers)",
        "  main thread until usable, by event (inclusive ms):",
    ]
    lines += [f"    {name:<20} {totals[name]:8.1f}" for name in TRACE_TASKS if totals[name] >= 0.5]
    lines.append("  script evaluation (first run of each file, ms):")
    lines += [f"    {name[-50:]:<50} {ms:8.1f}" for name, ms in sorted(scripts.items(), key=lambda kv: -kv[1])[:8]]
    lines.append("  JS self time by file, the whole load (sampled, ms):")
    lines += [f"    {name[-50:]:<50} {ms:8.1f}" for name, ms in _profile_by_script(load["profile"])[:10]]
    return lines


def covered_ms(spans: list[tuple[float, float]]) -> float:
    """The time (ms) covered by the union of the spans (us): the main thread's nested events
    counted once, and the gaps between them left out."""
    total, reach = 0.0, -float("inf")
    for start, stop in sorted(spans):
        if stop > reach:
            total += stop - max(start, reach)
            reach = stop
    return total / 1e3


def summary(values: list[float], unit: str = "ms", digits: int = 0) -> str:
    """Median [min to max]."""
    return f"{statistics.median(values):8.{digits}f} {unit}  [{min(values):.{digits}f} to {max(values):.{digits}f}]"


def report(name: str, figures: list[dict], traced: dict | None) -> None:
    print(f"=== the app of {name} ===")
    print(f"  {len(figures)} cold loads, median [range]:")
    rows = (
        ("usable: plots and sliders drawn", "usable_ms", "ms", 0),
        ("first contentful paint", "fcp_ms", "ms", 0),
        ("requests in all", "requests", "", 0),
        ("  started before usable", "requests_before_usable", "", 0),
        ("callback requests in all", "callbacks", "", 0),
        ("  started before usable", "callbacks_before_usable", "", 0),
        ("kB sent (as transferred)", "sent_kb", "kB", 0),
        ("kB decoded", "decoded_kb", "kB", 0),
    )
    for label, key, unit, digits in rows:
        print(f"    {label:<36} {summary([f[key] for f in figures], unit, digits)}")
    print(f"    (plots drawn: {figures[0]['plots']}, sliders: {figures[0]['sliders']})")
    print("  milestones, median ms after the navigation:")
    for label in figures[0]["milestones"]:
        values = [f["milestones"][label] for f in figures if label in f["milestones"]]
        print(f"    {label:<36} {statistics.median(values):8.0f}")
    if traced is not None:
        print("  largest responses of the traced load:")
        print("\n".join(largest_responses(traced)))
        print("\n".join(trace_summary(traced, figures_of(traced)["usable_ms"])))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--loads", type=int, default=5, help="cold loads measured per checkout (default 5)")
    add_compare_argument(parser)
    parser.add_argument("--no-trace", action="store_true", help="skip the traced load")
    args = parser.parse_args()
    checkouts = [ROOT, *args.compare]
    uptime_before = _uptime()
    loads: dict[Path, list[dict]] = {checkout: [] for checkout in checkouts}
    traced: dict[Path, dict | None] = dict.fromkeys(checkouts)
    with contextlib.ExitStack() as stack:
        urls = {checkout: stack.enter_context(app_server(free_port(), checkout)) for checkout in checkouts}
        for url in urls.values():
            load_once(url)  # warms the server: its first layout and callbacks are not counted
        for _ in range(args.loads):
            for checkout, url in urls.items():
                loads[checkout].append(figures_of(load_once(url)))
        if not args.no_trace:
            for checkout, url in urls.items():
                traced[checkout] = load_once(url, trace=True)
    print(f"uptime before: {uptime_before}")
    for checkout in checkouts:
        report(f"{checkout.name}{' (this checkout)' if checkout == ROOT else ''}", loads[checkout], traced[checkout])
    print(f"uptime after: {_uptime()} ({os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
