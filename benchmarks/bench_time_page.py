"""The time-response tab's speed in a real headless Chromium: from a design change (a preset
clicked in the action bar's menu while the time tab is open, the click starting the clock) and
from a key press (a speed typed into the tab and confirmed with Enter) to the last of the tab's
plots redrawn ('plotly_afterplot', or 'plotly_animated' for a patch drawn by animate), for the
3 s bump (a linear event) with the semi-active variant off (and to the car picture drawn after
them: the tab's last plot); then with it on, to the linear plots and to the semi-active run's;
and the server's `update_time_view` alone, called in-process with a design it has not seen.
`--before CHECKOUT` measures the page of another checkout first (the same script, so a change
is measured before and after in one run); `--trace ACTION` traces one action instead (requests,
draws, where the main thread's time went).

    python3 benchmarks/bench_time_page.py [--presses 12] [--before ../main] [--trace typed]

Prints the figures with the machine's load (`uptime`). Not a pytest test.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_slider_latency import (  # noqa: E402
    TIMELINE_EVENTS,
    _profile_by_script,
    _profile_self_times,
    app_server,
    chromium,
    free_port,
    trace_events,
)
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402

import vehicle_model as vm  # noqa: E402
from components.page import ids  # noqa: E402
from components.page.design import Design  # noqa: E402
from components.time.settings import NUMBER_CONTROLS, TimeSettings  # noqa: E402
from components.time.tab import FIGURE_NAMES, control_values, update_time_view  # noqa: E402

PRESETS = ("sedan_skyhook", "sedan")
LINEAR_FIGURES = tuple(name for name in FIGURE_NAMES if name != "force_velocity")

INSTRUMENT = """
window.__bench = {keydown: null, draws: []};
const bench = window.__bench;
for (const event of ['keydown', 'click']) {
    document.addEventListener(event, () => { bench.keydown = performance.now(); bench.draws = []; }, true);
}
document.querySelectorAll('.time-figure, #time-car-figure').forEach(root => {
    const gd = root.querySelector('.js-plotly-plot');
    const name = root.classList.contains('time-figure') ? JSON.parse(root.id).name : 'car';
    // A whole figure drawn (Plotly.react) ends in 'plotly_afterplot'; a patch drawn by dcc.Graph's
    // animate (Plotly.animate, traces only) in 'plotly_animated'.
    const drawn = (t) => t.y && (t.y.bdata !== undefined ? t.y.bdata.length > 0 : t.y.length > 0 && t.y[0] !== null);
    for (const event of ['plotly_afterplot', 'plotly_animated']) {
        gd.on(event, () => bench.draws.push({name: name, t: performance.now(), event: event,
            semi: gd.data.some(t => t.legendgroup === 'semi' && drawn(t))}));
    }
});
// The player's picture showing a new load's frame (assets/time_player.js sets data-time-shown
// once drawn, or at once when the frame is the one shown); absent from an older page.
new MutationObserver(() => bench.draws.push({name: 'car', t: performance.now(), event: 'frame shown', semi: false}))
    .observe(document.body, {attributes: true, attributeFilter: ['data-time-shown']});
// Each request to the server: when it left and when its answer was in, and its size.
bench.requests = [];
if (!window.__benchFetch) {
    window.__benchFetch = window.fetch;
    window.fetch = function(resource, init) {
        const entry = {start: performance.now(), end: null, bytes: null,
                       outputs: init && typeof init.body === 'string' ? JSON.parse(init.body).output : ''};
        window.__bench.requests.push(entry);
        return window.__benchFetch.apply(this, arguments).then(r => {
            r.clone().text().then(t => { entry.bytes = t.length; });
            entry.end = performance.now();
            return r;
        });
    };
}
"""

WAIT = """
const [names, semi, done] = [arguments[0], arguments[1], arguments[2]];
const t0 = performance.now();
(function check() {
    const bench = window.__bench;
    const drawn = new Set(bench.draws.filter(d => !semi || d.semi).map(d => d.name));
    if (names.every(n => drawn.has(n)) || performance.now() - t0 > 20000) {
        const ts = bench.draws.filter(d => names.includes(d.name) && (!semi || d.semi)).map(d => d.t);
        done(ts.length && bench.keydown !== null ? Math.max.apply(null, ts) - bench.keydown : null);
    } else { setTimeout(check, 10); }
})();
"""


def choose_preset(driver, name: str) -> None:
    """Open the action bar's preset menu and click the preset (the click starts the clock)."""
    for _attempt in range(4):  # a click on a menu left open closes it
        driver.find_element(By.ID, ids.PRESET).click()
        time.sleep(0.3)
        options = driver.find_elements(By.CSS_SELECTOR, ".dash-dropdown-options .dash-dropdown-option")
        if options:
            break
    driver.execute_script("window.__bench.keydown = null; window.__bench.draws = [];")
    next(option for option in options if option.text == name).click()


OLD_BOX_ID = ids.control(ids.TIME, "speed_kmh")
"""The speed box's id in checkouts before the tab's boxes had ids of their own (`--before`)."""


def type_speed(driver, speed_kmh: float) -> None:
    """Type a speed into the tab's box and confirm with Enter (the key press starts the clock)."""
    box = driver.execute_script(
        "return document.getElementById(arguments[0]) || document.getElementById(arguments[1]);",
        *(json.dumps(i, sort_keys=True, separators=(",", ":")) for i in (ids.box(ids.TIME, "speed_kmh"), OLD_BOX_ID)),
    )
    box.send_keys(Keys.CONTROL, "a")  # Selenium's clear() leaves React's value in the box
    box.send_keys(f"{speed_kmh:g}")
    driver.execute_script("window.__bench.keydown = null; window.__bench.draws = [];")
    box.send_keys(Keys.ENTER)


def measure(driver, presses: int, semi: bool, act=None) -> dict[str, list[float]]:
    """Latencies [ms] of `presses` actions (a preset chosen, by default), after one warm-up:
    to the last linear plot, to the car picture too, and to the semi-active run's plots."""
    found = {"linear": [], "car": [], "semi": []}
    for k in range(presses + 1):
        (act or (lambda j: choose_preset(driver, PRESETS[j % 2])))(k)
        times = {"linear": driver.execute_async_script(WAIT, list(LINEAR_FIGURES), False)}
        times["car"] = driver.execute_async_script(WAIT, [*LINEAR_FIGURES, "car"], False)
        times["semi"] = driver.execute_async_script(WAIT, list(FIGURE_NAMES), True) if semi else None
        if k:  # the first is a warm-up
            for key, value in times.items():
                found[key].append(value)
        time.sleep(0.4)
    return found


def set_semi(driver, on: bool) -> None:
    box = driver.execute_script(
        "return document.getElementById(arguments[0]).querySelector('input');",
        json.dumps(ids.control(ids.TIME, "semi"), sort_keys=True, separators=(",", ":")),
    )
    if box.is_selected() != on:
        box.click()
        time.sleep(2.0)


def measure_server(calls: int) -> list[float]:
    """`update_time_view` alone for designs it has not seen (a new pitch stiffness each time)."""
    settings = dataclasses.replace(TimeSettings(), semi=False)
    every = [ids.control(ids.TIME, name) for name in settings.to_dict()]
    shown = dict(zip(settings.to_dict(), control_values(settings, every), strict=True))
    names = [ids.control(ids.TIME, name) for name in shown if name not in NUMBER_CONTROLS]
    boxes = [ids.box(ids.TIME, name) for name in NUMBER_CONTROLS]
    values, texts = [shown[i["name"]] for i in names], [shown[i["name"]] for i in boxes]
    messages = [ids.box_message(ids.TIME, name) for name in shown]
    base = Design.from_preset(vm.presets["sedan_skyhook"])
    times = []
    for k in range(calls + 1):
        rates = dataclasses.replace(base.rates, pitch_stiffness=base.rates.pitch_stiffness * (1 + 0.001 * (k + 1)))
        design = Design(base.vehicle, rates).to_dict()
        start = time.perf_counter()
        update_time_view(
            "time", None, None, values, None, None, "auto", "current", names, texts, boxes, messages, design, None
        )
        if k:
            times.append(1e3 * (time.perf_counter() - start))
    return times


def summary(values: list[float]) -> str:
    values = sorted(v for v in values if v is not None)
    if not values:
        return "no measurement"
    p95 = values[min(len(values) - 1, round(0.95 * (len(values) - 1)))]
    median = statistics.median(values)
    return f"median {median:.0f} ms, 95th percentile {p95:.0f} ms, max {values[-1]:.0f} ms (n={len(values)})"


@contextlib.contextmanager
def time_page(checkout: Path, trace: bool = False):
    """A Chromium on the time tab of the app of `checkout`, semi-active off, instrumented."""
    with app_server(free_port(), checkout) as url, chromium(trace) as driver:
        driver.set_window_size(1600, 1000)
        driver.set_script_timeout(30)
        driver.get(url + "?tab=time")
        time.sleep(8)
        set_semi(driver, False)
        driver.execute_script(INSTRUMENT)
        yield driver


def measure_page(checkout: Path, presses: int) -> dict[str, dict[str, list[float]]]:
    """The page's latencies of the app of `checkout` (`measure`, by action)."""
    with time_page(checkout) as driver:
        found = {"preset": measure(driver, presses, semi=False)}
        found["typed"] = measure(driver, presses, semi=False, act=lambda k: type_speed(driver, 30 + k % 2))
        set_semi(driver, True)
        driver.execute_script(INSTRUMENT)
        found["semi"] = measure(driver, max(4, presses // 2), semi=True)
    return found


def report(found: dict[str, dict[str, list[float]]]) -> None:
    print(f"  preset chosen (click) -> last linear plot, semi-active off: {summary(found['preset']['linear'])}")
    print(f"  preset chosen (click) -> car picture too, semi-active off:  {summary(found['preset']['car'])}")
    print(f"  speed typed, Enter -> last linear plot, semi-active off:    {summary(found['typed']['linear'])}")
    print(f"  speed typed, Enter -> car picture too, semi-active off:     {summary(found['typed']['car'])}")
    print(f"  preset chosen (click) -> last linear plot, semi-active on:  {summary(found['semi']['linear'])}")
    print(f"  preset chosen (click) -> semi-active variant drawn:         {summary(found['semi']['semi'])}")


CALLS = """
// Each Plotly call the page makes (dcc.Graph's react and animate, the player's restyle): when it
// began and when it returned (its drawing may go on in later frames).
window.__bench.calls = [];
for (const call of ['react', 'animate', 'restyle']) {
    const original = window.Plotly['__bench_' + call] = window.Plotly['__bench_' + call] || window.Plotly[call];
    window.Plotly[call] = function (gd) {
        const root = gd.closest && gd.closest('.time-figure, #time-car-figure');
        const entry = {call: call, start: performance.now(), name: root ? root.id : '?'};
        const out = original.apply(this, arguments);
        entry.end = performance.now();
        window.__bench.calls.push(entry);
        return out;
    };
}
"""


def trace_press(driver, act, names: list[str]) -> list[str]:
    """One action under the JS sampling profiler (CDP Profiler) and Chromium's performance trace
    (devtools.timeline, handed over once by chromedriver's log): when each request left and
    came back, when each figure was drawn (and how: 'plotly_animated' is a patch drawn by
    animate), and where the main thread spent the time, as lines of a table."""
    driver.execute_cdp_cmd("Profiler.enable", {})
    driver.execute_cdp_cmd("Profiler.setSamplingInterval", {"interval": 200})
    driver.execute_cdp_cmd("Profiler.start", {})
    driver.execute_script(CALLS)
    driver.execute_script("console.timeStamp('bench-press-start');")
    act()
    total = driver.execute_async_script(WAIT, names, False)
    time.sleep(0.5)
    driver.execute_script("console.timeStamp('bench-press-end');")
    profile = driver.execute_cdp_cmd("Profiler.stop", {})["profile"]
    bench = driver.execute_script("return window.__bench;")
    t0 = bench["keydown"]
    lines = [f"  to the last plot: {total:.0f} ms; from the key press or click (ms):"]
    for r in bench["requests"]:
        outputs = r["outputs"] if len(r["outputs"]) < 70 else r["outputs"][:67] + "..."
        end = (r["end"] or t0) - t0
        lines.append(f"    request {r['start'] - t0:6.0f} -> {end:6.0f}  {r['bytes'] or 0:8d} B  {outputs}")
    for d in sorted(bench["draws"], key=lambda d: d["t"]):
        lines.append(f"    drawn   {d['t'] - t0:6.0f}  {d['name']} ({d['event']})")
    for c in bench["calls"]:
        lines.append(f"    Plotly.{c['call']:<8} {c['start'] - t0:6.0f} -> {c['end'] - t0:6.0f} (returned) {c['name']}")
    events, marks = trace_events(driver)
    if {"bench-press-start", "bench-press-end"} <= marks.keys():
        start, end = marks["bench-press-start"], marks["bench-press-end"]
        main = (start["pid"], start["tid"])
        totals = dict.fromkeys(TIMELINE_EVENTS, 0.0)
        for e in events:
            inside = (e.get("pid"), e.get("tid")) == main and start["ts"] <= e.get("ts", 0) <= end["ts"]
            if inside and e.get("ph") == "X" and e.get("name") in totals:
                totals[e["name"]] += e.get("dur", 0) / 1e3
        lines.append("  main thread (inclusive ms; events nest):")
        lines += [f"    {name:<32} {ms:8.1f}" for name, ms in totals.items() if ms]
    lines.append("  JS self time by script (sampled, ms):")
    lines += [f"    {script:<60} {ms:8.1f}" for script, ms in _profile_by_script(profile)[:6]]
    lines.append("  JS self time by script and function (sampled, ms):")
    lines += [f"    {label:<60} {ms:8.1f}" for label, ms in _profile_self_times(profile)[:22]]
    return lines


def trace_page(checkout: Path, what: str) -> list[str]:
    """`trace_press` of one typed speed (`what` "typed") or one preset ("preset"), semi-active off."""
    with time_page(checkout, trace=True) as driver:
        for k in range(3):  # warm-up
            if what == "typed":
                type_speed(driver, 30 + k % 2)
            else:
                choose_preset(driver, PRESETS[k % 2])
            driver.execute_async_script(WAIT, [*LINEAR_FIGURES, "car"], False)
            time.sleep(0.5)
        if what == "typed":
            return trace_press(driver, lambda: type_speed(driver, 45), [*LINEAR_FIGURES, "car"])
        return trace_press(driver, lambda: choose_preset(driver, PRESETS[1]), [*LINEAR_FIGURES, "car"])


def uptime() -> str:
    return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--presses", type=int, default=12)
    parser.add_argument("--before", type=Path, help="another checkout whose page to measure first")
    parser.add_argument("--trace", choices=("typed", "preset"), help="trace one action instead")
    args = parser.parse_args()
    print(f"load before: {uptime()}")
    if args.trace:
        print(f"trace of one action ({args.trace}), semi-active off:")
        print("\n".join(trace_page(ROOT, args.trace)))
        print(f"load after: {uptime()}")
        return
    before = measure_page(args.before.resolve(), args.presses) if args.before else None
    server = measure_server(args.presses)
    after = measure_page(ROOT, args.presses)
    print("time tab, 3 s cosine bump at 30 km/h, 500 Hz (1501 samples):")
    print(f"  update_time_view in-process, a new design, semi-active off: {summary(server)}")
    if before is not None:
        print(f"the page of {args.before.resolve().name}:")
        report(before)
        print(f"the page of {ROOT.name}:")
    report(after)
    print(f"load after: {uptime()}")


if __name__ == "__main__":
    main()
