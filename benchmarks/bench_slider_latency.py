"""Slider latency in a real headless Chromium: from a key press on a rate slider to the last plot
redrawn, with the default view (issue 3's target: median < 60 ms, 95th percentile < 120 ms);
from a click on the input mode to its whole figures redrawn; and from a key press on a vehicle
slider (whose new live model the server sends) to the last plot.

    .venv/bin/python benchmarks/bench_slider_latency.py [--presses 60] [--sliders heave_stiffness,...]

Starts `app.py` on a free loopback port, drives Debian's Chromium headless through chromedriver,
and for each press records in the page (performance.now()) the keydown, the page's own draw
of the move (assets/live_curves.js, its 'live-curves draw' measure), every request and every
figure's 'plotly_afterplot' (a full redraw) or 'plotly_animated' (a patch drawn by
Plotly.animate, traces only). A press is done when every full-car figure has redrawn, no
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

from components.layout import PLOT_TABS  # noqa: E402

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
for (const group of groups) {
    const id = JSON.stringify({name: group, type: 'figure'});
    const gd = document.getElementById(id).querySelector('.js-plotly-plot');
    // A full redraw (Plotly.react) ends in 'plotly_afterplot'; a patch drawn by dcc.Graph's
    // animate (Plotly.animate, traces only) in 'plotly_animated'.
    for (const event of ['plotly_afterplot', 'plotly_animated']) {
        gd.on(event, () => {
            const t = performance.now();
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

RESET = "window.__bench.keydown = null; window.__bench.afterplots = []; window.__bench.requests = [];"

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
def app_server(port: int):
    """`python app.py` on a loopback port, as a person starts it; stopped on exit."""
    process = subprocess.Popen(
        [sys.executable, str(ROOT / "app.py"), "--host", "127.0.0.1", "--port", str(port)],
        cwd=ROOT,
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
def chromium():
    """Debian's headless Chromium with no background network and a throwaway profile."""
    from selenium import webdriver

    os.environ.setdefault("SE_CHROMEDRIVER", shutil.which("chromedriver") or "/usr/bin/chromedriver")
    os.environ.setdefault("SE_AVOID_STATS", "true")
    home = tempfile.mkdtemp(prefix="ride-lab-bench-")
    os.environ["XDG_CACHE_HOME"] = os.path.join(home, "cache")
    os.environ["XDG_CONFIG_HOME"] = os.path.join(home, "config")
    options = webdriver.ChromeOptions()
    for flag in HEADLESS_FLAGS + CHROMIUM_FLAGS:
        options.add_argument(flag)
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


def open_app(driver, url: str) -> None:
    driver.get(url)
    deadline = time.monotonic() + 30
    while not driver.execute_script(
        "const el = document.getElementById('share-link'); return !!(el && el.value.includes('?v='))"
        " && document.querySelectorAll('.js-plotly-plot').length >= arguments[0];",
        len(FIGURE_GROUPS),
    ):
        if time.monotonic() > deadline:
            raise RuntimeError("the page did not load")
        time.sleep(0.1)
    time.sleep(0.5)


def measure_browser(
    url: str, sliders: tuple[str, ...], presses: int, warmup: int, view_switches: int, vehicle: tuple[str, ...] = ()
) -> tuple[list[dict], list[float], list[dict]]:
    """Records of rate-slider presses (latency and its parts, in ms), the view switches'
    latencies, and records of vehicle-slider presses (whose live model the server sends)."""
    with chromium() as driver:
        driver.set_script_timeout(30)
        open_app(driver, url)
        driver.execute_script("document.querySelectorAll('details').forEach(d => d.open = true);")  # the vehicle's
        driver.execute_script(INSTRUMENT, list(FIGURE_GROUPS))
        records = measure_presses(driver, "rate", sliders, presses, warmup)
        switches = measure_view_switches(driver, view_switches, warmup)
        vehicle_records = measure_presses(driver, "vehicle", vehicle, presses // 3, warmup) if vehicle else []
    return records, switches, vehicle_records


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
                }
            )
    return records[: max(presses, 1)]


def measure_view_switches(driver, switches: int, warmup: int) -> list[float]:
    """Click the road input mode back and forth (heave, pitch): whole figures redrawn by
    Plotly.react, since titles and units change. Latency from the click to the last afterplot."""
    latencies = []
    for k in range(switches + warmup):
        mode = "pitch" if k % 2 == 0 else "heave"
        label = driver.find_element("xpath", f"//*[@id='input-mode']//label[.//input[@value='{mode}']]")
        driver.execute_script(RESET)
        label.click()
        result = driver.execute_async_script(WAIT_FOR_PRESS, list(FIGURE_GROUPS), SETTLE_MS, 10_000)
        if not result["complete"] or result["keydown"] is None:
            raise RuntimeError(f"view switch {k}: not every figure redrew: {result}")
        full = [a for a in result["afterplots"] if a["event"] == "plotly_afterplot"]
        if k >= warmup:
            latencies.append(max(a["t"] for a in full) - result["keydown"])
    return latencies


def measure_server(sliders: tuple[str, ...], presses: int) -> dict[str, list[float]]:
    """The server's callbacks called directly for new designs (ms): `update_readouts`, which
    follows each press once its plots are drawn, and `update_plots` with the JSON encoding of
    its whole figures, which a view switch (or a move the page hands over) waits for."""
    import plotly
    from dash._callback_context import context_value
    from dash._utils import AttributeDict

    import vehicle_model as vm
    from components import full_car_view, ids, layout
    from components.controls import nice_step
    from components.design import DEFAULT_DESIGN, Design

    rate_names = [name for _title, names in layout.RATE_SECTIONS for name in names]
    rate_ids = [{"type": ids.RATE, "name": name} for name in rate_names]
    vehicle_values = dataclasses.asdict(DEFAULT_DESIGN.vehicle)
    vehicle_ids = [{"type": ids.VEHICLE, "name": name} for name in vehicle_values]
    view = ["heave", "log", [], [-1.0, 2.0], "N"]
    specs = {spec.name: spec for spec in vm.parameter_specs(vm.ModalRates)}
    timings: dict[str, list[float]] = {"readouts": [], "update_plots": [], "json": []}
    per_slider = -(-presses // len(sliders))
    for name in sliders:
        rates = dataclasses.asdict(DEFAULT_DESIGN.rates)
        step = nice_step(specs[name].slider_max - specs[name].slider_min)
        for _ in range(per_slider):
            rates[name] += step
            design = Design.from_values(vehicle_values, rates).to_dict()
            start = time.perf_counter()
            full_car_view.update_readouts(design, None, "sedan", *view)
            readouts = time.perf_counter()

            def call(rates=rates):
                context_value.set(AttributeDict(triggered_inputs=[{"prop_id": f"{ids.SCALE}.value", "value": "log"}]))
                return full_car_view.update_plots(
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
            json.dumps([outputs["figures"], outputs["live"]], cls=plotly.utils.PlotlyJSONEncoder)
            end = time.perf_counter()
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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--presses", type=int, default=60, help="key presses measured in all (default 60)")
    parser.add_argument("--sliders", default=",".join(DEFAULT_SLIDERS), help="comma-separated modal rate names")
    parser.add_argument("--warmup", type=int, default=2, help="presses per slider not counted (default 2)")
    parser.add_argument("--view-switches", type=int, default=20, help="input-mode switches timed (default 20)")
    parser.add_argument(
        "--vehicle-sliders",
        default="sprung_mass,tire_rate_front",
        help="comma-separated vehicle parameter names, pressed a third as often (default sprung_mass,tire_rate_front)",
    )
    args = parser.parse_args()
    sliders = tuple(s.strip() for s in args.sliders.split(",") if s.strip())
    vehicle_sliders = tuple(s.strip() for s in args.vehicle_sliders.split(",") if s.strip())

    load_before = os.getloadavg()[0]
    with app_server(free_port()) as url:
        records, switches, vehicle_records = measure_browser(
            url, sliders, args.presses, args.warmup, args.view_switches, vehicle_sliders
        )
    server = measure_server(sliders, args.presses)
    load_after = os.getloadavg()[0]

    print(f"Slider key press -> last plot redrawn, headless Chromium, default view; {len(records)} presses on")
    print(f"{', '.join(sliders)} (ms):")
    print(f"  latency                    {summary([r['latency'] for r in records])}")
    print(f"    key -> page's draw       {summary([r['to_draw'] for r in records])}")
    print(f"    the draw (live_curves)   {summary([r['draw'] for r in records])}")
    print(f"    draw -> last redraw      {summary([r['after_draw'] for r in records])}")
    print(
        f"  requests per press (after the redraw): {statistics.mean(r['requests'] for r in records):.1f}, "
        f"handed to the server: {sum(r['handed_over'] for r in records)} of {len(records)} presses; "
        f"redraw events per press: {statistics.mean(r['afterplots'] for r in records):.1f} "
        f"(of them plotly_animated: {statistics.mean(r['animated'] for r in records):.1f})"
    )
    if switches:
        print(f"Input-mode switch (whole figures redrawn) click -> last plot, {len(switches)} switches (ms):")
        print(f"  latency                    {summary(switches)}")
    if vehicle_records:
        print(
            f"Vehicle slider key press -> last plot ({', '.join(vehicle_sliders)}, {len(vehicle_records)} presses; "
            "the server sends the new car's live model, the page draws it), ms:"
        )
        print(f"  latency                    {summary([r['latency'] for r in vehicle_records])}")
        print(f"    key -> page's draw       {summary([r['to_draw'] for r in vehicle_records])}")
        drawn_whole = sum(r["animated"] < len(FIGURE_GROUPS) for r in vehicle_records)
        print(f"  presses redrawn as whole figures (a label changed): {drawn_whole} of {len(vehicle_records)}")
    print("Server side, the callbacks called directly (new design each call), ms:")
    print(f"  update_readouts (after a press) {summary(server['readouts'])}")
    print(f"  update_plots (whole figures)    {summary(server['update_plots'])}")
    print(f"  JSON of its figures and model   {summary(server['json'])}")
    print(f"Load average (1 min) {load_before:.1f} before, {load_after:.1f} after, on {os.cpu_count()} cores", end="")
    print(": other work on the machine inflated these figures." if max(load_before, load_after) > 1.5 else ".")
    latencies = np.array([r["latency"] for r in records])
    verdict = np.median(latencies) < 60 and np.percentile(latencies, 95) < 120
    print(f"Target median < 60 ms and p95 < 120 ms: {'met' if verdict else 'NOT met'}")


if __name__ == "__main__":
    main()
