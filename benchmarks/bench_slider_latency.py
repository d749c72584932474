"""Slider latency in a real headless Chromium: from a key press on a rate slider to the last plot
redrawn, with the default view (issue 3's target: median < 60 ms, 95th percentile < 120 ms);
from a click on the input mode to its whole figures redrawn; and from a key press on a vehicle
slider (whose new live model the server sends) to the last plot.

    .venv/bin/python benchmarks/bench_slider_latency.py [--presses 60] [--sliders heave_stiffness,...]

Starts `app.py` on a free loopback port, drives Debian's Chromium headless through chromedriver,
and for each press records in the page (performance.now()) the keydown, the page's own draw
of the move (assets/live_drawing.js, its 'live-curves draw' measure), every request and every
figure's 'plotly_afterplot' (a full redraw) or 'plotly_animated' (traces drawn by
Plotly.animate), counted as a redraw only if something in the figure changed since its last
redraw (a MutationObserver on it: Plotly.react of the figure it already shows ends in
'plotly_afterplot' too, having drawn nothing). A press is done when every full-car figure has redrawn, no
request is in flight and nothing has happened for a while; its latency is keydown to the last
redraw. A move the page handed to the server (an `update_plots` request) is counted. Then it
times the server's callbacks directly (without HTTP): `update_readouts`, which follows every
press once the plots are drawn, and `update_plots`, which draws whole figures (a view switch).
On this shared machine the server figures also tell how fast the machine was during the run.
Not a pytest test.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import os
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from contextvars import copy_context
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))  # the browser flags the tests use

from chromium import CHROMIUM_FLAGS, HEADLESS_FLAGS  # noqa: E402

from components.full_car.settings import PLOT_TABS  # noqa: E402

DEFAULT_SLIDERS = ("heave_stiffness", "pitch_damping", "roll_warp_stiffness")
FIGURE_GROUPS = PLOT_TABS[0][2]
"""The figures of the default view (the first plot tab): the only ones drawn, so the only ones redrawn."""
SETTLE_MS = 250
"""A press is over once nothing has happened for this long after the last redraw."""

INSTRUMENT = """
const groups = arguments[0];
window.__bench = {keydown: null, afterplots: [], requests: [], inflight: 0, last: performance.now()};
const bench = window.__bench;
// A key press or a click starts a measured action (its time is kept as `keydown`).
for (const event of ['keydown', 'click']) {
    document.addEventListener(event, () => { bench.keydown = performance.now(); bench.last = bench.keydown; }, true);
}
// A drag's moves: when each reached the page, and the slider value after it.
bench.moves = [];
document.addEventListener('pointermove', (event) => {
    if (event.buttons) { bench.moves.push(performance.now()); }
}, true);
bench.ignored = 0;
for (const group of groups) {
    const id = JSON.stringify({name: group, type: 'figure'});
    const gd = document.getElementById(id).querySelector('.js-plotly-plot');
    // What the figure shows changed: any mutation inside it (not of its own element, whose
    // class dcc.Graph toggles around every Plotly call).
    let changed = false;
    const inside = (records) => records.some((record) => record.target !== gd);
    const observer = new MutationObserver((records) => { changed = changed || inside(records); });
    observer.observe(gd, {subtree: true, childList: true, attributes: true, characterData: true});
    // A full redraw (Plotly.react) ends in 'plotly_afterplot'; a traces-only one (Plotly.animate)
    // in 'plotly_animated'. Either counts as a redraw only if the figure changed since its last
    // one: Plotly.react of a figure identical to what it shows redraws nothing, and still ends
    // in 'plotly_afterplot'.
    for (const event of ['plotly_afterplot', 'plotly_animated']) {
        gd.on(event, () => {
            const t = performance.now();
            changed = changed || inside(observer.takeRecords());
            if (!changed) { bench.ignored += 1; return; }
            changed = false;
            bench.afterplots.push({group: group, t: t, event: event});
            bench.last = t;
        });
    }
}
const fetch0 = window.fetch;
window.fetch = function(resource, init) {
    const url = String(resource && resource.url || resource);
    const body = init && typeof init.body === 'string' ? init.body : '';
    // update_plots is the callback whose outputs include the live model.
    const entry = {url: url, start: performance.now(), end: null, whole: body.includes('live-model-store.data')};
    bench.requests.push(entry);
    bench.inflight += 1;
    const done = () => { entry.end = performance.now(); bench.inflight -= 1; bench.last = entry.end; };
    return fetch0.apply(this, arguments).then(r => { done(); return r; }, e => { done(); throw e; });
};
"""

RESET = (
    "window.__bench.keydown = null; window.__bench.afterplots = []; window.__bench.requests = [];"
    " window.__bench.moves = []; window.__bench.ignored = 0;"
)

WAIT_FOR_PRESS = """
const [groups, settleMs, timeoutMs, done] = [arguments[0], arguments[1], arguments[2], arguments[3]];
const bench = window.__bench;
const t0 = performance.now();
(function check() {
    const now = performance.now();
    const drawn = new Set(bench.afterplots.map(a => a.group));
    const all = groups.every(g => drawn.has(g));
    if ((bench.keydown !== null && all && bench.inflight === 0 && now - bench.last >= settleMs)
        || now - t0 > timeoutMs) {
        const draws = performance.getEntriesByName('live-curves draw');
        const draw = draws.length ? draws[draws.length - 1].toJSON() : null;
        done({keydown: bench.keydown, afterplots: bench.afterplots, requests: bench.requests, complete: all,
              moves: bench.moves, ignored: bench.ignored,
              draw: draw && draw.startTime >= bench.keydown ? draw : null});
    } else {
        setTimeout(check, 20);
    }
})();
"""


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@contextlib.contextmanager
def app_server(port: int, checkout: Path = ROOT):
    """`python app.py` of `checkout` on a loopback port, as a person starts it; stopped on exit."""
    process = subprocess.Popen(
        [sys.executable, str(checkout / "app.py"), "--host", "127.0.0.1", "--port", str(port)],
        cwd=checkout,
        env={**os.environ, "PYTHONPATH": str(checkout)},
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + 30
        while True:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=2):
                    break
            except OSError:
                if process.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError("the app did not start") from None
                time.sleep(0.2)
        yield f"http://127.0.0.1:{port}/"
    finally:
        process.terminate()
        try:
            process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            process.kill()


@contextlib.contextmanager
def chromium(trace: bool = False):
    """Debian's headless Chromium with no background network and a throwaway profile; with
    `trace`, chromedriver records a performance trace (devtools.timeline) into its log."""
    from selenium import webdriver

    os.environ.setdefault("SE_CHROMEDRIVER", shutil.which("chromedriver") or "/usr/bin/chromedriver")
    os.environ.setdefault("SE_AVOID_STATS", "true")
    home = tempfile.mkdtemp(prefix="ride-lab-bench-")
    os.environ["XDG_CACHE_HOME"] = os.path.join(home, "cache")
    os.environ["XDG_CONFIG_HOME"] = os.path.join(home, "config")
    options = webdriver.ChromeOptions()
    for flag in HEADLESS_FLAGS + CHROMIUM_FLAGS:
        options.add_argument(flag)
    if trace:
        options.set_capability("goog:loggingPrefs", {"performance": "ALL"})
        options.add_experimental_option("perfLoggingPrefs", {"traceCategories": "devtools.timeline"})
    driver = webdriver.Chrome(options=options)
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(home, ignore_errors=True)


def slider_handle(driver, kind: str, name: str):
    """The handle of the slider of `name`, a control of type `kind` (ids.RATE or ids.VEHICLE)."""
    element_id = json.dumps({"name": name, "type": kind}, separators=(",", ":"))
    return driver.execute_script(
        "return document.getElementById(arguments[0]).querySelector('[role=slider]');", element_id
    )


PAGE_LOAD_TIMEOUT_S = 120
"""How long a page may take to load before the run gives up: a cold page takes 15-25 s on this
shared machine under load, against 30 s waited before."""


def open_app(driver, url: str) -> None:
    driver.get(url)
    deadline = time.monotonic() + PAGE_LOAD_TIMEOUT_S
    while not driver.execute_script(
        "const el = document.getElementById('share-link'); return !!(el && el.value.includes('?v='))"
        " && document.querySelectorAll('.js-plotly-plot').length >= arguments[0];",
        len(FIGURE_GROUPS),
    ):
        if time.monotonic() > deadline:
            raise RuntimeError("the page did not load")
        time.sleep(0.1)
    time.sleep(0.5)


@dataclasses.dataclass
class BrowserFigures:
    """What one browser run measured: records of rate-slider presses and drags, each whole
    redraw's latencies by what set it off, and records of vehicle-slider presses."""

    presses: list[dict]
    drags: list[dict]
    whole: dict[str, list[float]]
    vehicle: list[dict]
    trace: list[str]


ROUNDS = 3
"""Each checkout's measurements are taken in this many rounds, the checkouts in turn within each
round, so that a change in the machine's load falls on all of them alike."""


@contextlib.contextmanager
def open_page(url: str, trace: bool = False):
    """A Chromium on the app at `url`, instrumented, its collapsed sections open."""
    with chromium(trace) as driver:
        driver.set_script_timeout(30)
        driver.set_window_size(1600, 1000)
        open_app(driver, url)
        driver.execute_script("document.querySelectorAll('details').forEach(d => d.open = true);")  # the vehicle's
        driver.execute_script(INSTRUMENT, list(FIGURE_GROUPS))
        yield driver


def measure_round(driver, args, sliders, vehicle, rounds: int) -> BrowserFigures:
    """One round's share (1 / `rounds`) of every measurement, on the page of `driver`."""

    def share(count: int) -> int:
        return max(1, -(-count // rounds)) if count else 0

    presses = share(args.presses)
    records = measure_presses(driver, "rate", sliders, presses, args.warmup)
    drag_records = measure_drags(driver, sliders, share(args.drags), args.moves) if args.drags else []
    whole = measure_whole_redraws(driver, share(args.whole_redraws), args.warmup)
    vehicle_records = measure_presses(driver, "vehicle", vehicle, max(1, presses // 3), args.warmup) if vehicle else []
    return BrowserFigures(records, drag_records, whole, vehicle_records, [])


def merged(parts: list[BrowserFigures]) -> BrowserFigures:
    whole: dict[str, list[float]] = {}
    for part in parts:
        for name, values in part.whole.items():
            whole.setdefault(name, []).extend(values)
    return BrowserFigures(
        [r for p in parts for r in p.presses],
        [r for p in parts for r in p.drags],
        whole,
        [r for p in parts for r in p.vehicle],
        [line for p in parts for line in p.trace],
    )


def measure_presses(driver, kind: str, sliders: tuple[str, ...], presses: int, warmup: int) -> list[dict]:
    """`presses` right-arrow presses shared over `sliders` of control type `kind`, each a new
    design; one record per press, in ms."""
    from selenium.webdriver.common.keys import Keys

    records = []
    per_slider = -(-presses // len(sliders))
    for name in sliders:
        handle = slider_handle(driver, kind, name)
        for k in range(per_slider + warmup):
            driver.execute_script(RESET)
            handle.send_keys(Keys.ARROW_RIGHT)  # every press a new design: no cache hits
            result = driver.execute_async_script(WAIT_FOR_PRESS, list(FIGURE_GROUPS), SETTLE_MS, 10_000)
            if k < warmup:
                continue
            if not result["complete"] or result["keydown"] is None:
                raise RuntimeError(f"press {k} on {name}: not every figure redrew: {result}")
            key, draw = result["keydown"], result["draw"]
            last_plot = max(a["t"] for a in result["afterplots"])
            updates = [r for r in result["requests"] if "_dash-update-component" in r["url"]]
            if draw is None:
                raise RuntimeError(f"press {k} on {name}: the page did not draw it: {result}")
            records.append(
                {
                    "slider": name,
                    "latency": last_plot - key,
                    "to_draw": draw["startTime"] - key,
                    "draw": draw["duration"],
                    "after_draw": last_plot - (draw["startTime"] + draw["duration"]),
                    "requests": len(updates),
                    "handed_over": sum(r["whole"] for r in updates),
                    "afterplots": len(result["afterplots"]),
                    "animated": sum(a["event"] == "plotly_animated" for a in result["afterplots"]),
                    "unchanged": result["ignored"],
                }
            )
    return records[: max(presses, 1)]


DISPLAY_HZ = 60
"""The rate of a drag's pointer moves: one per display frame, as a mouse on a 60 Hz screen."""


WATCH_VALUE = """
// When the dragged slider's value changed (its handle's aria-valuenow, as the slider commits it).
const bench = window.__bench;
bench.valueChanges = [];
if (bench.valueObserver) { bench.valueObserver.disconnect(); }
bench.valueObserver = new MutationObserver(() => { bench.valueChanges.push(performance.now()); });
bench.valueObserver.observe(arguments[0], {attributes: true, attributeFilter: ['aria-valuenow']});
"""


def _mouse(driver, kind: str, x: float, y: float) -> None:
    """A real mouse event in the page (CDP Input.dispatchMouseEvent), left button."""
    event = {"type": kind, "x": x, "y": y, "button": "left", "clickCount": 1}
    event["buttons"] = 0 if kind == "mouseReleased" else 1
    driver.execute_cdp_cmd("Input.dispatchMouseEvent", event)


def measure_drags(driver, sliders: tuple[str, ...], drags: int, moves: int) -> list[dict]:
    """Drag each slider's handle (pointer down, `moves` moves at `DISPLAY_HZ` over a third of
    the track, towards its farther end, pointer up), `drags` times in all. Per drag:
    redraws per second of the figure redrawn least often while the slider's value changed, the
    delay from the last change of value to the last redraw (ms), and how many values it took."""
    records = []
    per_slider = -(-drags // len(sliders))
    for name in sliders:
        for k in range(per_slider):
            handle = slider_handle(driver, "rate", name)
            box = driver.execute_script(
                "arguments[0].scrollIntoView({block: 'center'});"  # mouse events hit what is in view
                " const h = arguments[0].getBoundingClientRect();"
                " const t = arguments[0].closest('.param-slider').getBoundingClientRect();"
                " return [h.x + h.width / 2, h.y + h.height / 2, t.width, t.x + t.width / 2];",
                handle,
            )
            x0, y, width, middle = box
            direction = -1 if x0 > middle else 1  # towards the end with room for the drag
            driver.execute_script(RESET)
            driver.execute_script(WATCH_VALUE, handle)
            _mouse(driver, "mousePressed", x0, y)
            start = time.perf_counter()
            for step in range(1, moves + 1):
                _mouse(driver, "mouseMoved", x0 + direction * width / 3 * step / moves, y)
                pause = start + step / DISPLAY_HZ - time.perf_counter()
                if pause > 0:
                    time.sleep(pause)
            _mouse(driver, "mouseReleased", x0 + direction * width / 3, y)
            result = driver.execute_async_script(WAIT_FOR_PRESS, list(FIGURE_GROUPS), SETTLE_MS, 20_000)
            if not result["complete"] or not result["moves"]:
                raise RuntimeError(f"drag {k} on {name}: not every figure redrew: {result}")
            changes = driver.execute_script("return window.__bench.valueChanges;")
            if not changes:
                raise RuntimeError(f"drag {k} on {name}: the slider did not move")
            # while the value changed: redraws per second of that span
            first, last = changes[0], changes[-1]
            per_group = [
                sum(first <= a["t"] <= last for a in result["afterplots"] if a["group"] == group)
                for group in FIGURE_GROUPS
            ]
            updates = [r for r in result["requests"] if "_dash-update-component" in r["url"]]
            records.append(
                {
                    "slider": name,
                    "redraws_per_s": min(per_group) / ((last - first) / 1e3),
                    # from the last move that changed the value (the slider's commit of it): a
                    # move past the slider's end changes nothing and is redrawn by nothing
                    "last_delay": max(a["t"] for a in result["afterplots"]) - changes[-1],
                    "values": len(changes),
                    "moves": len(result["moves"]),
                    "handed_over": sum(r["whole"] for r in updates),
                }
            )
    return records[: max(drags, 1)]


TIMELINE_EVENTS = (
    "RunTask",
    "EventDispatch",
    "FunctionCall",
    "TimerFire",
    "FireAnimationFrame",
    "UpdateLayoutTree",
    "Layout",
    "PrePaint",
    "Paint",
    "Layerize",
    "Commit",
    "MinorGC",
    "MajorGC",
    "V8.GC_SCAVENGER",
    "ParseHTML",
)
"""The main-thread events a drag's trace is summarised by (inclusive times: they nest)."""


def trace_events(driver) -> tuple[list[dict], dict[str, dict]]:
    """The Chromium trace events collected so far, and its console.timeStamp marks by message."""
    events = [
        message["params"]
        for message in (json.loads(entry["message"])["message"] for entry in driver.get_log("performance"))
        if message.get("method") == "Tracing.dataCollected"
    ]
    marks = {
        e["args"]["data"]["message"]: e for e in events if e.get("name") == "TimeStamp" and "data" in e.get("args", {})
    }
    return events, marks


def trace_drag(driver, slider: str, moves: int) -> list[str]:
    """One drag of `slider` under a Chromium performance trace (Tracing, devtools.timeline,
    which chromedriver records from the start and hands over, once, in its performance log)
    and the JS sampling profiler (CDP Profiler): where the page's main thread spent the drag,
    as lines of a table. Marks in the trace (console.timeStamp) bound the drag."""
    driver.execute_cdp_cmd("Profiler.enable", {})
    driver.execute_cdp_cmd("Profiler.setSamplingInterval", {"interval": 200})
    driver.execute_cdp_cmd("Profiler.start", {})
    driver.execute_script("console.timeStamp('bench-drag-start');")
    record = measure_drags(driver, (slider,), 1, moves)[0]
    driver.execute_script("console.timeStamp('bench-drag-end');")
    profile = driver.execute_cdp_cmd("Profiler.stop", {})["profile"]
    events, marks = trace_events(driver)
    lines = [f"Trace of one drag of {slider} ({record['moves']} moves, {record['redraws_per_s']:.1f} redraws/s):"]
    if {"bench-drag-start", "bench-drag-end"} <= marks.keys():
        start, end = marks["bench-drag-start"], marks["bench-drag-end"]
        main = (start["pid"], start["tid"])
        span_ms = (end["ts"] - start["ts"]) / 1e3
        totals = dict.fromkeys(TIMELINE_EVENTS, 0.0)
        for e in events:
            inside = (e.get("pid"), e.get("tid")) == main and start["ts"] <= e.get("ts", 0) <= end["ts"]
            if inside and e.get("ph") == "X" and e.get("name") in totals:
                totals[e["name"]] += e.get("dur", 0) / 1e3
        lines.append(f"  main thread, {span_ms:.0f} ms traced (inclusive ms; events nest, RunTask holds the rest):")
        lines += [f"    {name:<32} {ms:8.1f}  ({100 * ms / span_ms:4.1f} %)" for name, ms in totals.items() if ms]
    else:
        lines.append("  (no trace: chromedriver's performance log had been read before)")
    lines.append("  JS self time by script (sampled, ms):")
    for script, ms in _profile_by_script(profile)[:8]:
        lines.append(f"    {script:<60} {ms:8.1f}")
    lines.append("  JS self time by script and function (sampled, ms):")
    for label, ms in _profile_self_times(profile)[:14]:
        lines.append(f"    {label:<60} {ms:8.1f}")
    return lines


def _profile_self_times(profile: dict) -> list[tuple[str, float]]:
    """Self time per (script file, function) of a CDP Profiler profile, largest first."""
    nodes = {node["id"]: node for node in profile["nodes"]}
    deltas = profile.get("timeDeltas", [])
    totals: dict[str, float] = {}
    for sample, delta in zip(profile.get("samples", [])[1:], deltas[1:], strict=False):
        frame = nodes[sample]["callFrame"]
        script = frame["url"].rsplit("/", 1)[-1].split("?")[0] or "(native)"
        label = f"{script}: {frame['functionName'] or '(anonymous)'}"
        totals[label] = totals.get(label, 0.0) + delta / 1e3
    for idle in ("(native): (idle)", "(native): (program)"):
        totals.pop(idle, None)
    return sorted(totals.items(), key=lambda item: -item[1])


def _profile_by_script(profile: dict) -> list[tuple[str, float]]:
    totals: dict[str, float] = {}
    for label, ms in _profile_self_times(profile):
        script = label.split(": ", 1)[0]
        totals[script] = totals.get(script, 0.0) + ms
    return sorted(totals.items(), key=lambda item: -item[1])


WHOLE_REDRAWS = {
    "input mode": "//*[@id='input-mode']//label[.//input[@value='{value}']]",
    "scale": "//*[@id='magnitude-scale']//label[.//input[@value='{value}']]",
}
"""Whole-figure redraws set off by a click on a radio button: (xpath with the value)."""
WHOLE_VALUES = {"input mode": ("pitch", "heave"), "scale": ("db", "log")}

SET_VALUE = """
// A dropdown's choice, as the menu makes it (its value set), timed from here.
window.__bench.keydown = performance.now();
window.dash_clientside.set_props(arguments[0], {value: arguments[1]});
"""


def measure_whole_redraws(driver, count: int, warmup: int) -> dict[str, list[float]]:
    """Click (or choose) -> last full redraw (ms) for each whole-figure redraw: the input mode,
    the scale, a preset, pinning and clearing the baseline, and overlays."""
    from components.page import ids

    def click(xpath: str):
        return lambda: driver.find_element("xpath", xpath).click()

    def button(element_id: str):
        return lambda: driver.find_element("id", element_id).click()

    def choose(element_id: str, value):
        return lambda: driver.execute_script(SET_VALUE, element_id, value)

    actions: dict[str, list] = {
        name: [click(WHOLE_REDRAWS[name].format(value=v)) for v in WHOLE_VALUES[name]] for name in WHOLE_REDRAWS
    }
    actions["preset"] = [choose(ids.PRESET, "sedan_skyhook"), choose(ids.PRESET, "sedan")]
    actions["pin/clear baseline"] = [button(ids.PIN_BASELINE), button(ids.CLEAR_BASELINE)]
    actions["overlays"] = [choose(ids.OVERLAYS, ["sedan_skyhook", "sedan_warp_damped"]), choose(ids.OVERLAYS, [])]
    latencies: dict[str, list[float]] = {}
    for name, pair in actions.items():
        latencies[name] = []
        actions_taken = count + warmup + (count + warmup) % 2  # even: the page ends as it began
        for k in range(actions_taken):
            driver.execute_script(RESET)
            pair[k % 2]()
            result = driver.execute_async_script(WAIT_FOR_PRESS, list(FIGURE_GROUPS), SETTLE_MS, 10_000)
            if not result["complete"] or result["keydown"] is None:
                raise RuntimeError(f"{name} {k}: not every figure redrew: {result}")
            if k >= warmup:
                latencies[name].append(max(a["t"] for a in result["afterplots"]) - result["keydown"])
    return latencies


def measure_server(sliders: tuple[str, ...], presses: int) -> dict[str, list[float]]:
    """The server's callbacks called directly for new designs (ms): `update_readouts`, which
    follows each press once its plots are drawn, and `update_plots` with the JSON encoding of
    its whole figures, which a view switch (or a move the page hands over) waits for."""
    import plotly
    from dash._callback_context import context_value
    from dash._utils import AttributeDict

    import vehicle_model as vm
    from components.full_car import callbacks as full_car_callbacks
    from components.full_car import layout
    from components.page import ids
    from components.page.controls import nice_step
    from components.page.design import DEFAULT_DESIGN, Design

    rate_names = [name for _title, names in layout.RATE_SECTIONS for name in names]
    rate_ids = [{"type": ids.RATE, "name": name} for name in rate_names]
    vehicle_values = dataclasses.asdict(DEFAULT_DESIGN.vehicle)
    vehicle_ids = [{"type": ids.VEHICLE, "name": name} for name in vehicle_values]
    view = ["heave", "log", [], [-1.0, 2.0], "N"]
    specs = {spec.name: spec for spec in vm.parameter_specs(vm.ModalRates)}
    timings: dict[str, list[float]] = {"readouts": [], "update_plots": [], "json": [], "bytes": []}
    per_slider = -(-presses // len(sliders))
    for name in sliders:
        rates = dataclasses.asdict(DEFAULT_DESIGN.rates)
        step = nice_step(specs[name].slider_max - specs[name].slider_min)
        for _ in range(per_slider):
            rates[name] += step
            design = Design.from_values(vehicle_values, rates).to_dict()
            start = time.perf_counter()
            full_car_callbacks.update_readouts(design, None, "sedan", *view)
            readouts = time.perf_counter()

            def call(rates=rates):
                context_value.set(AttributeDict(triggered_inputs=[{"prop_id": f"{ids.SCALE}.value", "value": "log"}]))
                return full_car_callbacks.update_plots(
                    list(vehicle_values.values()),
                    *view,
                    None,
                    [],
                    None,
                    [rates[n] for n in rate_names],
                    rate_ids,
                    vehicle_ids,
                )

            outputs = copy_context().run(call)
            whole = time.perf_counter()
            text = json.dumps([outputs["figures"], outputs["live"]], cls=plotly.utils.PlotlyJSONEncoder)
            end = time.perf_counter()
            timings["bytes"].append(len(text))
            timings["readouts"].append(1e3 * (readouts - start))
            timings["update_plots"].append(1e3 * (whole - readouts))
            timings["json"].append(1e3 * (end - whole))
    return timings


def summary(values: list[float]) -> str:
    array = np.asarray(values)
    return (
        f"median {np.median(array):6.1f}   p95 {np.percentile(array, 95):6.1f}   "
        f"min {array.min():6.1f}   max {array.max():6.1f}"
    )


TARGETS_MS = {"press": 33.0, "whole": 60.0, "vehicle": 40.0, "last_delay": 50.0}
"""Issue 11's targets: medians of key press, whole redraw and vehicle move to the last plot,
and of a drag's last move to its last redraw (ms)."""
TARGET_REDRAWS_PER_S = 30.0


def _row(label: str, values: list[float], target: float | None = None, above: bool = False) -> str:
    if not values:
        return f"  {label:<34} (none)"
    line = f"  {label:<34} {summary(values)}"
    if target is not None:
        met = np.median(values) >= target if above else np.median(values) <= target
        line += f"   target {'>=' if above else '<='} {target:g}: {'met' if met else 'NOT met'}"
    return line


def report(figures: BrowserFigures, server: dict[str, list[float]] | None, sliders, vehicle_sliders) -> None:
    presses, drags = figures.presses, figures.drags
    print(f"Rate slider key press -> last plot, headless Chromium, default view; {len(presses)} presses on")
    print(f"{', '.join(sliders)} (ms):")
    print(_row("latency", [r["latency"] for r in presses], TARGETS_MS["press"]))
    print(_row("  key -> page's draw", [r["to_draw"] for r in presses]))
    print(_row("  the draw (live_curves)", [r["draw"] for r in presses]))
    print(_row("  draw -> last redraw", [r["after_draw"] for r in presses]))
    if presses:
        print(
            f"  requests per press (after the redraw): {statistics.mean(r['requests'] for r in presses):.1f}, "
            f"handed to the server: {sum(r['handed_over'] for r in presses)} of {len(presses)}; redraw events per "
            f"press: {statistics.mean(r['afterplots'] for r in presses):.1f} "
            f"(plotly_animated: {statistics.mean(r['animated'] for r in presses):.1f}); redraw events that changed "
            f"nothing, not counted: {statistics.mean(r['unchanged'] for r in presses):.1f}"
        )
    if drags:
        print(f"Rate slider drag, {len(drags)} drags of {drags[0]['moves']} pointer moves at {DISPLAY_HZ} Hz:")
        print(
            _row("redraws per second (slowest figure)", [r["redraws_per_s"] for r in drags], TARGET_REDRAWS_PER_S, True)
        )
        print(_row("last value change -> last redraw, ms", [r["last_delay"] for r in drags], TARGETS_MS["last_delay"]))
        print(f"  values the slider took per drag: {statistics.mean(r['values'] for r in drags):.0f}")
        print(f"  handed to the server: {sum(r['handed_over'] for r in drags)} requests in all")
    print("Whole-figure redraws, click (or choice) -> last plot (ms):")
    for name, values in figures.whole.items():
        print(_row(name, values, TARGETS_MS["whole"]))
    print(_row("all of them", [v for values in figures.whole.values() for v in values], TARGETS_MS["whole"]))
    if figures.vehicle:
        print(f"Vehicle slider key press -> last plot ({', '.join(vehicle_sliders)}), ms:")
        print(_row("latency", [r["latency"] for r in figures.vehicle], TARGETS_MS["vehicle"]))
        print(_row("  key -> page's draw", [r["to_draw"] for r in figures.vehicle]))
        drawn_whole = sum(r["animated"] < len(FIGURE_GROUPS) for r in figures.vehicle)
        print(f"  presses redrawn as whole figures (a label changed): {drawn_whole} of {len(figures.vehicle)}")
    if server is None:
        return
    print("Server side, this checkout's callbacks called directly (new design each call), ms:")
    print(_row("update_readouts (after a press)", server["readouts"]))
    print(_row("update_plots (whole figures)", server["update_plots"]))
    print(_row("JSON of its figures and model", server["json"]))
    print(f"  bytes of that JSON: {server['bytes'][0]:.0f}")


def add_compare_argument(parser: argparse.ArgumentParser) -> None:
    """--compare CHECKOUT (repeatable): another checkout's app measured in the same run."""
    parser.add_argument(
        "--compare",
        type=Path,
        action="append",
        default=[],
        help="another checkout (e.g. the main branch's) whose app is measured in the same run, in turn with this one",
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--presses", type=int, default=60, help="key presses measured in all (default 60)")
    parser.add_argument("--drags", type=int, default=12, help="drags measured in all (default 12)")
    parser.add_argument("--moves", type=int, default=60, help="pointer moves per drag (default 60: 1 s)")
    parser.add_argument("--sliders", default=",".join(DEFAULT_SLIDERS), help="comma-separated modal rate names")
    parser.add_argument("--warmup", type=int, default=2, help="presses per slider not counted (default 2)")
    parser.add_argument("--whole-redraws", type=int, default=10, help="whole redraws timed per kind (default 10)")
    parser.add_argument(
        "--vehicle-sliders",
        default="sprung_mass,tire_rate_front",
        help="comma-separated vehicle parameter names, pressed a third as often (default sprung_mass,tire_rate_front)",
    )
    parser.add_argument("--trace", action="store_true", help="trace one more drag and print where the time went")
    add_compare_argument(parser)
    parser.add_argument("--quick", action="store_true", help="a short run: 15 presses, 3 drags, 4 of each redraw")
    args = parser.parse_args()
    if args.quick:
        args.presses, args.drags, args.whole_redraws, args.warmup = 15, 3, 4, 1
    sliders = tuple(s.strip() for s in args.sliders.split(",") if s.strip())
    vehicle_sliders = tuple(s.strip() for s in args.vehicle_sliders.split(",") if s.strip())

    uptime_before = _uptime()
    checkouts = [ROOT, *args.compare]
    parts: dict[Path, list[BrowserFigures]] = {checkout: [] for checkout in checkouts}
    with contextlib.ExitStack() as stack:
        drivers = {}
        for checkout in checkouts:
            url = stack.enter_context(app_server(free_port(), checkout))
            drivers[checkout] = stack.enter_context(open_page(url, args.trace and checkout == ROOT))
        for _ in range(ROUNDS):
            for checkout, driver in drivers.items():
                parts[checkout].append(measure_round(driver, args, sliders, vehicle_sliders, ROUNDS))
        if args.trace:
            try:
                parts[ROOT][0].trace.extend(trace_drag(drivers[ROOT], sliders[0], args.moves))
            except RuntimeError as error:  # the figures above stand without it
                parts[ROOT][0].trace.append(f"No trace: {error}"[:300])
    server = measure_server(sliders, args.presses)
    print(f"uptime before: {uptime_before}")
    for checkout in checkouts:
        print(f"=== the app of {checkout.name}{' (this checkout)' if checkout == ROOT else ''} ===")
        figures = merged(parts[checkout])
        report(figures, server if checkout == ROOT else None, sliders, vehicle_sliders)
        print("\n".join(figures.trace))
    print(f"uptime after: {_uptime()} ({os.cpu_count()} cores)")


def _uptime() -> str:
    load = os.getloadavg()
    return f"load average {load[0]:.2f}, {load[1]:.2f}, {load[2]:.2f}"


if __name__ == "__main__":
    main()
