"""Many users at once: the app under gunicorn, driven over HTTP the way browsers drive it.

Shared by the load benchmark (`benchmarks/load_test.py`, the figures) and its short form in
the tests (`tests/test_load.py`). Loopback only: the server binds 127.0.0.1 and every request
goes there.

Each simulated client loads the page as the Dash renderer does (`/_dash-layout`,
`/_dash-dependencies`) and builds, from that layout, the bodies the renderer posts to
`/_dash-update-component` (`output`, `outputs`, `inputs`, `state`, `changedPropIds`, with every
pattern-matching ALL dependency expanded to the components of the served layout, in layout
order), so the payloads follow the layout if it changes. The bodies are those of the server's
full-car callback (`update_plots`: the server callback whose outputs include the design store;
a clientside one writes it too) and of the callbacks that follow the drawn-design store (the
read-outs and the share link).

A client has a design of its own: it drags the heave stiffness slider through a band of values
no other client uses. The page draws a rate move itself (`assets/live_curves.js`), so a move
costs the server only what follows it: the client posts the followers with the drawn-design
store holding its new design (the layout's vehicle, its rates with the dragged value), as the
page does once it has drawn the move. Now and then it switches the magnitude scale instead,
which the server redraws: `update_plots` with the slider values as State, then its followers
with the design it stored.

Every step is checked against the design its requests sent: the modes table that follows must
show that design's body heave frequency, and a redraw's design store must hold that design and
its body heave trace be the library's |body_heave / road heave| of it at the plotted
frequencies. A response computed for another client's design, or served from a cache entry of
another design, fails.
"""

from __future__ import annotations

import base64
import contextlib
import copy
import dataclasses
import http.client
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import gunicorn
import numpy as np

import vehicle_model as vm
from components.page import ids
from components.page.design import Design
from components.page.figures import figure_spec, trace_specs
from components.page.inputs import VIEW_INPUTS, view_from_controls

ROOT = Path(__file__).resolve().parents[1]
"""The checkout: gunicorn runs `app:server` from here."""
HOST = "127.0.0.1"
UPDATE_PATH = "/_dash-update-component"

DRAGGED = "heave_stiffness"
"""The slider each client drags, through a band of its own."""
BAND = (0.7, 1.3)
"""The dragged rate's range over all clients, as multiples of the layout's default value."""
CHECK_RTOL = 1e-6
"""Relative tolerance between a plotted magnitude and the library's, at the same frequencies."""


# --- the server ---------------------------------------------------------------------------


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind((HOST, 0))
        return sock.getsockname()[1]


@dataclasses.dataclass
class Server:
    port: int
    workers: int
    log: Any  # the gunicorn log file, read by `log_text`
    master_pid: int = 0

    def worker_pids(self) -> set[int]:
        """The master's live child processes (its workers), from /proc."""
        pids = set()
        for entry in Path("/proc").iterdir():
            if not entry.name.isdigit():
                continue
            with contextlib.suppress(OSError):
                # /proc/PID/stat: "pid (comm) state ppid ...": comm may hold spaces, so split after ")"
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
                if int(fields[1]) == self.master_pid and fields[0] != "Z":
                    pids.add(int(entry.name))
        return pids

    def worker_cpu_s(self, pids: set[int] | frozenset[int]) -> dict[int, float]:
        """CPU time (user + system, s) each live process of `pids` has used, from /proc."""
        ticks = os.sysconf("SC_CLK_TCK")
        used = {}
        for pid in pids:
            with contextlib.suppress(OSError):
                fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
                used[pid] = (int(fields[11]) + int(fields[12])) / ticks  # utime, stime: fields 14 and 15
        return used

    def log_text(self) -> str:
        self.log.flush()
        self.log.seek(0)
        return self.log.read().decode("utf-8", "replace")

    def logged_errors(self, killed: tuple[int, ...] = ()) -> list[str]:
        """Lines of the server log that report a failed request or a dead worker, but for the
        master's report of the workers in `killed` (killed on purpose)."""
        markers = ("Traceback", "Exception on", "[ERROR]", "WORKER TIMEOUT", "[CRITICAL]")
        expected = tuple(f"(pid:{pid}) was sent SIGKILL" for pid in killed)
        return [
            line
            for line in self.log_text().splitlines()
            if any(m in line for m in markers) and not any(e in line for e in expected)
        ]


def _get(port: int, path: str, timeout: float) -> tuple[int, bytes]:
    connection = http.client.HTTPConnection(HOST, port, timeout=timeout)
    try:
        connection.request("GET", path)
        response = connection.getresponse()
        return response.status, response.read()
    finally:
        connection.close()


@contextlib.contextmanager
def gunicorn_server(workers: int = 4, start_timeout: float = 60.0, checkout: Path = ROOT) -> Iterator[Server]:
    """`gunicorn --workers N --bind 127.0.0.1:PORT app:server` on a free port, as a department
    would host the app (with `--preload`: the app is imported once, then the workers fork, so all
    of them are ready together), the app of `checkout` (by default this one). Yields once the
    app answers; stops the server on exit."""
    port = free_port()
    command = [
        sys.executable,
        "-m",
        "gunicorn",
        "--workers",
        str(workers),
        "--bind",
        f"{HOST}:{port}",
        "--chdir",
        str(checkout),
        "--preload",
        "--timeout",
        "60",
        "--graceful-timeout",
        "5",
        *(["--no-control-socket"] if gunicorn.version_info >= (25, 1) else []),  # else one in $HOME
        "app:server",
    ]
    with tempfile.TemporaryFile() as log:
        process = subprocess.Popen(
            command,
            cwd=checkout,
            env={**os.environ, "PYTHONPATH": str(checkout)},  # its library and page, installed or not
            stdin=subprocess.DEVNULL,
            stdout=log,
            stderr=log,
            start_new_session=True,
        )
        server = Server(port, workers, log, process.pid)
        try:
            deadline = time.monotonic() + start_timeout
            while True:
                if process.poll() is not None:
                    raise RuntimeError(f"gunicorn exited with {process.returncode}:\n{server.log_text()[-3000:]}")
                booted = server.log_text().count("Booting worker")
                if booted >= workers:
                    with contextlib.suppress(OSError):
                        status, _ = _get(port, "/", timeout=5)
                        if status == 200:
                            break
                if time.monotonic() > deadline:
                    raise RuntimeError(
                        f"gunicorn did not answer within {start_timeout:.0f} s:\n{server.log_text()[-3000:]}"
                    )
                time.sleep(0.1)
            yield server
        finally:
            _stop(process)


def _stop(process: subprocess.Popen) -> None:
    """SIGTERM to the gunicorn master (it stops its workers); if it lingers, kill its process
    group, which is this server's own (it was started in a new session)."""
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
            process.wait(timeout=10)


# --- the page, as the renderer sees it -----------------------------------------------------


def stringify_id(component_id: str | dict) -> str:
    """A component id as Dash writes it in prop ids: dict ids as JSON with sorted keys."""
    if isinstance(component_id, dict):
        return json.dumps(component_id, sort_keys=True, separators=(",", ":"))
    return component_id


def _parse_id(text: str) -> str | dict:
    return json.loads(text) if text.startswith("{") else text


def _is_wildcard(value: Any) -> bool:
    return isinstance(value, list) and len(value) == 1 and value[0] in ("ALL", "MATCH", "ALLSMALLER")


def _parse_outputs(output: str) -> list[dict]:
    """The output string of a callback ('..a.b...c.d..' for several) as [{id, property}]."""
    parts = output[2:-2].split("...") if output.startswith("..") and output.endswith("..") else [output]
    outputs = []
    for part in parts:
        component_id, prop = part.rsplit(".", 1)
        outputs.append({"id": _parse_id(component_id), "property": prop})
    return outputs


def layout_components(layout: Any) -> list[tuple[str | dict, dict]]:
    """(id, props) of every component with an id in a served layout, depth first, in page order."""
    found: list[tuple[str | dict, dict]] = []

    def visit(node: Any) -> None:
        if isinstance(node, list):
            for item in node:
                visit(item)
        elif isinstance(node, dict) and "props" in node and "type" in node and "namespace" in node:
            props = node["props"]
            if "id" in props:
                found.append((props["id"], props))
            visit(props.get("children"))
            for key, value in props.items():
                if key not in ("children", "id"):
                    visit(value)

    visit(layout)
    return found


def _writes(cb: dict, component_id: str, prop: str) -> bool:
    """Whether callback `cb` outputs `component_id.prop` (an output shared with allow_duplicate
    carries an '@hash' after the prop)."""
    return any(
        spec["id"] == component_id and spec["property"].split("@", 1)[0] == prop
        for spec in _parse_outputs(cb["output"])
    )


def _runs_on_server(cb: dict) -> bool:
    return not cb.get("clientside_function")


class Page:
    """The served layout and callbacks; builds the requests of the full-car update callback and
    of the callbacks that follow the drawn design."""

    def __init__(self, layout: Any, dependencies: list[dict]):
        self.components = layout_components(layout)
        # The page's own drawing of a rate move (assets/live_curves.js) writes the design store
        # too: the server's update is the one that runs on the server.
        callbacks = [
            cb
            for cb in dependencies
            if _runs_on_server(cb) and not cb.get("no_output") and _writes(cb, ids.DESIGN, "data")
        ]
        if len(callbacks) != 1:
            raise LookupError(f"expected one server callback with output {ids.DESIGN}.data, found {len(callbacks)}")
        self.callback = callbacks[0]
        self.followers = [
            cb
            for cb in dependencies
            if _runs_on_server(cb)
            and any(i["id"] == ids.DRAWN_DESIGN and i["property"] == "data" for i in cb["inputs"])
        ]
        """The server callbacks the page posts once it has drawn a design (itself or the server's)."""

    def _matches(self, pattern: str | dict) -> list[tuple[str | dict, dict]]:
        if not isinstance(pattern, dict):
            return [(cid, props) for cid, props in self.components if cid == pattern]
        if any(_is_wildcard(v) and v[0] != "ALL" for v in pattern.values()):
            raise NotImplementedError(f"only ALL wildcards are supported: {pattern}")
        return [
            (cid, props)
            for cid, props in self.components
            if isinstance(cid, dict)
            and cid.keys() == pattern.keys()
            and all(_is_wildcard(v) or cid[k] == v for k, v in pattern.items())
        ]

    def _resolve(self, spec: dict, *, with_value: bool) -> dict | list[dict]:
        pattern = _parse_id(spec["id"]) if isinstance(spec["id"], str) else spec["id"]
        entries = []
        for component_id, props in self._matches(pattern):
            entry = {"id": component_id, "property": spec["property"]}
            if with_value:
                if spec["property"] == "id":
                    entry["value"] = component_id
                elif spec["property"] in props:  # an unset prop is undefined in the browser: left out
                    entry["value"] = props[spec["property"]]
            entries.append(entry)
        if isinstance(pattern, dict) and any(_is_wildcard(v) for v in pattern.values()):
            return entries
        if len(entries) != 1:
            raise LookupError(f"{spec['id']}.{spec['property']}: {len(entries)} components in the layout")
        return entries[0]

    def initial_body(self) -> dict:
        """The update request for the page as served, without `changedPropIds` (set per request):
        the controls as they stand, the rates among its State."""
        return self.body_of(self.callback)

    def follower_bodies(self) -> list[dict]:
        return [self.body_of(cb) for cb in self.followers]

    def body_of(self, cb: dict) -> dict:
        """The request of callback `cb` for the page as served."""
        outputs = [self._resolve(spec, with_value=False) for spec in _parse_outputs(cb["output"])]
        return {
            "output": cb["output"],
            "outputs": outputs if cb["output"].startswith("..") else outputs[0],
            "inputs": [self._resolve(spec, with_value=True) for spec in cb["inputs"]],
            "state": [self._resolve(spec, with_value=True) for spec in cb["state"]],
        }


def _entries(body: dict, groups: tuple[str, ...] = ("inputs", "state")) -> Iterator[dict]:
    """The {id, property, value} items of a request, ALL groups flattened."""
    for key in groups:
        for group in body.get(key, []):
            yield from group if isinstance(group, list) else [group]


def _is(item: dict, component_id: str | dict, prop: str) -> bool:
    return item["id"] == component_id and item["property"] == prop


def request_value(body: dict, component_id: str | dict, prop: str) -> Any:
    """The value a request carries for `component_id.prop`, as an input or as State."""
    for item in _entries(body):
        if _is(item, component_id, prop):
            return item.get("value")
    raise KeyError(f"{stringify_id(component_id)}.{prop} is not in the callback's request")


def set_value(body: dict, component_id: str | dict, prop: str, value: Any) -> None:
    """Set `component_id.prop` wherever the request carries it (inputs and State), as the page
    now shows it: e.g. a rate the page drew itself, which the next update sends as State."""
    items = [item for item in _entries(body) if _is(item, component_id, prop)]
    if not items:
        raise KeyError(f"{stringify_id(component_id)}.{prop} is not in the callback's request")
    for item in items:
        item["value"] = value


def set_input(body: dict, component_id: str | dict, prop: str, value: Any) -> str:
    """Set an input's value (and any State of the same prop) as a user would; returns the prop
    id that the renderer lists in `changedPropIds`. A value the request carries only as State
    sets nothing off, so it is no input here: set it with `set_value`."""
    if not any(_is(item, component_id, prop) for item in _entries(body, ("inputs",))):
        raise KeyError(f"{stringify_id(component_id)}.{prop} is not an input of the callback")
    set_value(body, component_id, prop, value)
    return f"{stringify_id(component_id)}.{prop}"


def with_changed(body: dict, changed: list[str]) -> dict:
    """The body as posted: the renderer also sends the changed ids parsed."""
    parsed = [json.loads(p[: p.rindex("}") + 1]) if p.startswith("{") else p for p in changed]
    return {**body, "changedPropIds": changed, "parsedChangedPropsIds": parsed}


# --- what a request sent and what came back -------------------------------------------------


def sent_design(body: dict) -> tuple[dict, dict]:
    """(vehicle, modal rates) as named values, as the request carries them (the vehicle among
    the inputs of the update, the rates among its State)."""
    values: dict[str, dict] = {ids.VEHICLE: {}, ids.RATE: {}}
    for item in _entries(body):
        component_id = item["id"]
        if item["property"] == "value" and isinstance(component_id, dict) and component_id.get("type") in values:
            values[component_id["type"]][component_id["name"]] = item.get("value")
    return values[ids.VEHICLE], values[ids.RATE]


def sent_view(body: dict):
    return view_from_controls(*[request_value(body, i.component_id, i.component_property) for i in VIEW_INPUTS])


def decode_array(value: Any) -> np.ndarray:
    """A Plotly array from JSON: a base64 typed array ({dtype, bdata}) or a plain list."""
    if isinstance(value, dict) and "bdata" in value:
        array = np.frombuffer(base64.b64decode(value["bdata"]), dtype=np.dtype(value["dtype"]).newbyteorder("<"))
        return array.reshape(value["shape"]) if "shape" in value else array
    return np.array([np.nan if v is None else v for v in value], dtype=float)


def figure_trace(figure: dict, index: int) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) of trace `index` of a whole figure (the server sends no patches: the page patches
    the figures itself)."""
    if "data" not in figure:
        raise ValueError(f"not a whole figure (keys {sorted(figure)})")
    trace = figure["data"][index]
    return decode_array(trace["x"]), decode_array(trace["y"])


def body_heave_index(view) -> int:
    """The index of the body figure's |body_heave / road heave| trace in `view`."""
    spec = figure_spec("body", view)
    return next(
        k
        for k, trace in enumerate(trace_specs(spec, view))
        if trace.channel.output == "body_heave" and trace.channel.input == "heave" and trace.quantity == "magnitude"
    )


@dataclasses.dataclass
class Sample:
    """What one step of a client (a rate move or a redraw) showed, kept for checking after the
    run (so that the library's computation does not compete with the clients for time while
    they are measured)."""

    client: int
    request: int
    redraw: bool
    latency_s: float
    """The server's part of the step, as round trips of its requests: for a move, the followers'
    (the page drew the move itself); for a redraw, `update_plots` and then the followers'."""
    vehicle: dict
    rates: dict
    """The design the step's requests sent."""
    modes_text: str | None = None
    """The modes table the read-outs sent, as JSON."""
    update_s: float | None = None
    """A redraw's `update_plots` round trip alone; None for a move."""
    stored: dict | None = None
    """A redraw's design store."""
    input_mode: str | None = None
    scale: str | None = None
    freq_hz: np.ndarray | None = None
    plotted: np.ndarray | None = None
    """A redraw's body heave trace: its frequencies, Hz, and magnitudes as plotted (ratio or dB)."""


def redrawn(body: dict, response: dict) -> dict:
    """From an update's response, what `Sample` keeps of a redraw: its design store and the body
    heave trace, with the view the request sent."""
    view = sent_view(body)
    updates = response["response"]
    figure = updates[stringify_id(ids.figure("body"))]["figure"]
    freq_hz, plotted = figure_trace(figure, body_heave_index(view))
    stored = updates.get(ids.DESIGN, {}).get("data")
    return {
        "stored": stored,
        "input_mode": view.input_mode,
        "scale": view.scale,
        "freq_hz": freq_hz,
        "plotted": plotted,
    }


def check_sample(sample: Sample, vehicle: dict | None = None, rates: dict | None = None) -> str | None:
    """None if the step's responses are those of the design (by default, the one its requests
    sent); otherwise what differs."""
    vehicle = sample.vehicle if vehicle is None else vehicle
    rates = sample.rates if rates is None else rates
    problem = _check_redraw(sample, vehicle, rates) if sample.redraw else None
    problem = problem or _check_modes_table(sample, vehicle, rates)
    return f"client {sample.client} request {sample.request}: {problem}" if problem else None


def _check_redraw(sample: Sample, vehicle: dict, rates: dict) -> str | None:
    """The design store and the body heave curve of a whole-figure redraw."""
    if sample.stored is None:
        return "no design in the response"
    if sample.stored.get("vehicle") != vehicle or sample.stored.get("modal_rates") != rates:
        got = sample.stored.get("modal_rates", {}).get(DRAGGED)
        return f"design store holds {DRAGGED}={got}, sent {rates.get(DRAGGED)}"
    if sample.input_mode != "heave" or sample.freq_hz is None or sample.freq_hz.size == 0:
        return "no body heave curve to check"
    response = vm.frequency_response(vm.Vehicle(**vehicle), vm.ModalRates(**rates).to_suspension(), sample.freq_hz)
    magnitude = np.abs(response["body_heave", "heave"])
    expected = vm.magnitude_db(magnitude) if sample.scale == "db" else magnitude
    if not np.allclose(sample.plotted, expected, rtol=CHECK_RTOL, atol=0.0):
        worst = float(np.nanmax(np.abs(sample.plotted / expected - 1.0)))
        return f"body heave differs from the library's for its design by up to {worst:.2e} (relative)"
    return None


def _check_modes_table(sample: Sample, vehicle: dict, rates: dict) -> str | None:
    modes = vm.modes(vm.Vehicle(**vehicle), vm.ModalRates(**rates).to_suspension()).set_index("name")
    heave_hz = f"{modes.at['body heave', 'natural_freq_hz']:.3f}"  # as the modes table writes it
    if sample.modes_text is None or heave_hz not in sample.modes_text:
        return f"the modes table that followed does not show its design's body heave at {heave_hz} Hz"
    return None


# --- the clients ------------------------------------------------------------------------------


@dataclasses.dataclass
class Report:
    clients: int
    requests_per_client: int
    """Steps per client: rate moves, and every `redraw_every`th a whole-figure redraw."""
    workers: int
    redraw_every: int
    followers: int = 0
    """Requests that follow each drawn design (the read-outs and the share link)."""
    wall_s: float = 0.0
    page_load_s: list[float] = dataclasses.field(default_factory=list)
    errors: list[str] = dataclasses.field(default_factory=list)
    mismatches: list[str] = dataclasses.field(default_factory=list)
    server_errors: list[str] = dataclasses.field(default_factory=list)
    checked: int = 0
    clients_checked: int = 0
    samples: list[Sample] = dataclasses.field(default_factory=list, repr=False)
    killed: tuple[int, ...] = ()
    """Workers SIGKILLed during the run (`kill_after_s`): each may cost the one request it held."""
    server_cpu_s: float = 0.0
    client_cpu_s: float = 0.0
    """CPU time the run cost the workers (a killed worker's up to its last reading) and this
    process's clients (building, posting and reading requests), s: on a machine of few cores
    they share, the clients' part is time the server did not get."""
    workers_before: frozenset[int] = frozenset()
    workers_after: frozenset[int] = frozenset()
    """The master's worker pids at the start and once the run is over (a killed one replaced)."""

    @property
    def completed(self) -> int:
        """Steps completed (moves and redraws)."""
        return len(self.samples)

    @property
    def requests_posted(self) -> int:
        """Update requests of the completed steps: the followers of each, and a redraw's `update_plots`."""
        return sum(self.followers + (1 if s.redraw else 0) for s in self.samples)

    def per_step_ms(self, cpu_s: float) -> float:
        return 1e3 * cpu_s / self.completed if self.completed else float("nan")

    def per_s(self, count: int) -> float:
        return count / self.wall_s if self.wall_s > 0 else 0.0

    def latency_ms(self, percentile: float, redraw: bool) -> float:
        """A percentile of the steps' server time: of moves (False: the followers' round trips) or
        of redraws (True: `update_plots` and then the followers)."""
        return _percentile_ms([s.latency_s for s in self.samples if s.redraw == redraw], percentile)

    def update_ms(self, percentile: float) -> float:
        """A percentile of the redraws' `update_plots` round trip alone."""
        return _percentile_ms([s.update_s for s in self.samples if s.update_s is not None], percentile)

    @property
    def pool_restored(self) -> bool:
        """Whether the pool is at full strength after the run, without the killed workers."""
        return len(self.workers_after) == self.workers and not (set(self.killed) & self.workers_after)

    @property
    def ok(self) -> bool:
        """Every step completed and checked, no error; with a worker killed, at most the one
        request it held lost per kill (the error it gave its client), and the pool restored."""
        lost = self.clients * self.requests_per_client - self.completed
        return (
            lost <= len(self.killed)
            and len(self.errors) == lost
            and self.checked == self.completed
            and not (self.mismatches or self.server_errors)
            and self.pool_restored
        )

    def summary(self) -> str:
        moves = sum(not s.redraw for s in self.samples)
        lines = [
            f"gunicorn, {self.workers} sync workers on {HOST}; {self.clients} concurrent clients x "
            f"{self.requests_per_client} steps: rate-slider moves, drawn in the page, and every "
            f"{self.redraw_every}th a whole-figure redraw (a change of scale)",
            f"  completed {self.completed} steps ({moves} moves, {self.completed - moves} redraws) in "
            f"{self.wall_s:.2f} s: {self.per_s(self.completed):.1f} steps/s, "
            f"{self.per_s(self.requests_posted):.1f} requests/s",
            f"  moves, the server's part (the read-outs and link, {self.followers} requests): "
            f"median {self.latency_ms(50, False):.0f} ms, p95 {self.latency_ms(95, False):.0f} ms, "
            f"max {self.latency_ms(100, False):.0f} ms",
            f"  redraws (update_plots, then the read-outs and link): median {self.latency_ms(50, True):.0f} ms, "
            f"p95 {self.latency_ms(95, True):.0f} ms, max {self.latency_ms(100, True):.0f} ms; "
            f"update_plots alone: median {self.update_ms(50):.0f} ms, p95 {self.update_ms(95):.0f} ms",
            f"  CPU per step: server {self.per_step_ms(self.server_cpu_s):.1f} ms, "
            f"clients {self.per_step_ms(self.client_cpu_s):.1f} ms ({os.cpu_count()} cores)",
            f"  page loads (layout + dependencies): median {np.median(self.page_load_s) * 1e3:.0f} ms"
            if self.page_load_s
            else "  page loads: none completed",
            f"  errors: {len(self.errors)}; server log errors: {len(self.server_errors)}",
            f"  own design back: {self.checked - len(self.mismatches)} of {self.checked} steps checked, "
            f"{self.clients_checked} of {self.clients} clients; mismatches: {len(self.mismatches)}",
            f"  workers: {len(self.workers_before)} at the start, {len(self.workers_after)} after"
            + (
                f"; SIGKILLed mid-run: {', '.join(map(str, self.killed))}, steps lost: "
                f"{self.clients * self.requests_per_client - self.completed}, pool restored: {self.pool_restored}"
                if self.killed
                else ""
            ),
        ]
        lines += [f"  ! {message}" for message in (self.errors + self.mismatches + self.server_errors)[:10]]
        return "\n".join(lines)


def _percentile_ms(values_s: list[float], percentile: float) -> float:
    return float(np.percentile(values_s, percentile) * 1e3) if values_s else float("nan")


def _client_values(base: float, client: int, clients: int, requests: int) -> list[float]:
    """The dragged rate's values for one client: a band of its own within BAND."""
    low, high = BAND
    width = (high - low) / clients
    return [float(f"{base * (low + width * (client + (j + 0.5) / requests)):.6g}") for j in range(requests)]


@dataclasses.dataclass
class Tab:
    """One client's page: its connection, the controls as they stand (the body of the full-car
    update, the rates among its State) and the bodies of the callbacks that follow it."""

    connection: http.client.HTTPConnection
    controls: dict
    followers: list[dict]
    deadline: float
    _mirrored: list[list[tuple[dict, tuple[str, str]]]] | None = None

    def follower_items(self) -> list[tuple[dict, list[tuple[dict, tuple[str, str]]]]]:
        """Each follower's body with its items that mirror the controls (their (id, property)
        key), and the link-read store set: the page has read its address."""
        if self._mirrored is None:
            keys = {(stringify_id(i["id"]), i["property"]) for i in _entries(self.controls)}
            self._mirrored = []
            for body in self.followers:
                for item in _entries(body):
                    if item["id"] == ids.URL_APPLIED:
                        item["value"] = True
                pairs = [(item, (stringify_id(item["id"]), item["property"])) for item in _entries(body)]
                self._mirrored.append([(item, key) for item, key in pairs if key in keys])
        return list(zip(self.followers, self._mirrored, strict=True))

    def post(self, body: dict) -> tuple[float, dict]:
        """Post one callback's request: (its round trip, s, from sending it to reading the whole
        response, JSON response). Raises on anything but HTTP 200."""
        timeout = max(1.0, self.deadline - time.monotonic())
        self.connection.timeout = timeout  # for the next connect
        if self.connection.sock is not None:  # a connection kept alive
            self.connection.sock.settimeout(timeout)
        data = json.dumps(body).encode()
        headers = {"Content-Type": "application/json", "Accept": "application/json"}
        t0 = time.perf_counter()
        self.connection.request("POST", UPDATE_PATH, body=data, headers=headers)
        response = self.connection.getresponse()
        payload = response.read()
        round_trip_s = time.perf_counter() - t0
        if response.status != 200:
            raise RuntimeError(f"HTTP {response.status}: {payload[:200]!r}")
        return round_trip_s, json.loads(payload)


def open_page(connection: http.client.HTTPConnection, deadline: float) -> tuple[Tab, float]:
    """Load the page as the renderer does: the tab, and how long the layout and dependencies took (s)."""
    t0 = time.perf_counter()
    pieces = []
    for path in ("/_dash-layout", "/_dash-dependencies"):
        connection.request("GET", path)
        response = connection.getresponse()
        payload = response.read()
        if response.status != 200:
            raise RuntimeError(f"GET {path}: HTTP {response.status}")
        pieces.append(json.loads(payload))
    page_load_s = time.perf_counter() - t0
    page = Page(*pieces)
    return Tab(connection, page.initial_body(), page.follower_bodies(), deadline), page_load_s


def follow(tab: Tab, design: dict) -> tuple[float, str]:
    """Post the callbacks that follow the drawn design, as the page does once it has drawn
    `design`: with it in the drawn-design store and the view of the controls, one after the
    other. Their round trips, s, summed, and the modes table's JSON. Each follower's body is
    the tab's own and is updated in place (a browser sends what its page holds; copying the
    body per request would spend the machine's cores on the clients, not the server)."""
    values = {(stringify_id(i["id"]), i["property"]): i.get("value") for i in _entries(tab.controls)}
    round_trips_s, modes_text = 0.0, None
    for body, mirrored in tab.follower_items():
        for item, key in mirrored:
            item["value"] = values[key]
        changed = set_input(body, ids.DRAWN_DESIGN, "data", design)
        round_trip_s, response = tab.post(with_changed(body, [changed]))
        round_trips_s += round_trip_s
        updates = response["response"]
        if ids.MODES_TABLE in updates:
            modes_text = json.dumps(updates[ids.MODES_TABLE]["children"])
    if modes_text is None:
        raise RuntimeError("no callback that follows the drawn design sent the modes table")
    return round_trips_s, modes_text


DRAGGED_ID = ids.control(ids.RATE, DRAGGED)


def move(tab: Tab, client: int, request: int, value: float) -> Sample:
    """A move of the dragged slider to `value`. The page draws it itself and stores the design
    (the controls' vehicle, the rates with `value`), so the server sees only the followers."""
    set_value(tab.controls, DRAGGED_ID, "value", value)  # the slider's state: the next redraw sends it
    vehicle, rates = sent_design(tab.controls)
    latency_s, modes_text = follow(tab, Design.from_values(vehicle, rates).to_dict())
    return Sample(client, request, False, latency_s, vehicle, rates, modes_text)


def redraw(tab: Tab, client: int, request: int) -> Sample:
    """A change of the magnitude scale: `update_plots` redraws whole figures of the controls'
    design (the rates as State), then the followers follow with the design it stored."""
    scale = request_value(tab.controls, ids.SCALE, "value")
    changed = set_input(tab.controls, ids.SCALE, "value", "db" if scale == "log" else "log")
    posted = with_changed(copy.deepcopy(tab.controls), [changed])
    update_s, response = tab.post(posted)
    drawn = redrawn(posted, response)
    follow_s, modes_text = follow(tab, drawn["stored"])
    vehicle, rates = sent_design(posted)
    return Sample(client, request, True, update_s + follow_s, vehicle, rates, modes_text, update_s, **drawn)


def _client(
    server: Server,
    client: int,
    report: Report,
    lock: threading.Lock,
    start: threading.Barrier,
    deadline: float,
) -> None:
    def fail(message: str) -> None:
        with lock:
            report.errors.append(f"client {client}: {message}")

    connection = http.client.HTTPConnection(HOST, server.port, timeout=max(1.0, deadline - time.monotonic()))
    try:
        try:
            tab, page_load_s = open_page(connection, deadline)
            base = float(request_value(tab.controls, DRAGGED_ID, "value"))
            values = _client_values(base, client, report.clients, report.requests_per_client)
        except Exception as error:  # a page that cannot be loaded is a failed client, not a crash
            fail(f"page load: {error!r}")
            start.abort()
            return
        with lock:
            report.page_load_s.append(page_load_s)
            report.followers = len(tab.followers)
        start.wait()
        for request, value in enumerate(values):
            if time.monotonic() > deadline:
                fail(f"stopped at the time limit after {request} requests")
                return
            is_redraw = request % report.redraw_every == report.redraw_every - 1
            try:
                sample = redraw(tab, client, request) if is_redraw else move(tab, client, request, value)
            except Exception as error:  # a failed or malformed response is an error of this step, not a crash
                connection.close()  # the next request opens a fresh connection
                fail(f"request {request}: {error!r}")
                continue
            with lock:
                report.samples.append(sample)
    except threading.BrokenBarrierError:
        fail("another client failed to load the page")
    finally:
        connection.close()


def run_load(
    server: Server,
    clients: int = 30,
    requests_per_client: int = 20,
    time_limit_s: float = 60.0,
    redraw_every: int = 10,
    kill_after_s: float | None = None,
) -> Report:
    """`clients` concurrent clients, each taking `requests_per_client` steps through a design of
    its own (rate moves; every `redraw_every`th a whole-figure redraw), all stopped by
    `time_limit_s`; then every step is checked against its design. With `kill_after_s`, one
    worker is SIGKILLed that long into the run (the master forks a new one)."""
    report = Report(clients, requests_per_client, server.workers, redraw_every)
    report.workers_before = frozenset(server.worker_pids())
    lock = threading.Lock()
    start = threading.Barrier(clients + 1)
    deadline = time.monotonic() + time_limit_s
    threads = [
        threading.Thread(target=_client, args=(server, k, report, lock, start, deadline), daemon=True)
        for k in range(clients)
    ]
    for thread in threads:
        thread.start()
    try:
        start.wait(timeout=max(0.0, deadline - time.monotonic()))
    except threading.BrokenBarrierError:
        report.errors.append("not every client loaded the page in time")
    t0, cpu0 = time.perf_counter(), time.process_time()
    cpu_start = server.worker_cpu_s(report.workers_before)
    last_cpu = dict(cpu_start)
    if kill_after_s is not None:
        threads[0].join(timeout=kill_after_s)
        victim = min(report.workers_before)
        last_cpu |= server.worker_cpu_s({victim})
        os.kill(victim, signal.SIGKILL)
        report.killed = (victim,)
    for thread in threads:
        thread.join(timeout=max(0.0, deadline - time.monotonic()) + 2.0)
    report.wall_s = time.perf_counter() - t0
    report.client_cpu_s = time.process_time() - cpu0
    report.workers_after = frozenset(_settled_workers(server, report.workers, report.killed))
    last_cpu |= server.worker_cpu_s(report.workers_after)  # a replacement starts from nothing
    report.server_cpu_s = sum(last_cpu.values()) - sum(cpu_start.values())
    if any(thread.is_alive() for thread in threads):
        report.errors.append("clients still running at the time limit")
    with lock:
        samples = sorted(report.samples, key=lambda s: (s.client, s.request))
    report.samples = samples
    _check_all(report)
    report.server_errors = server.logged_errors(report.killed)
    return report


def _settled_workers(server: Server, workers: int, killed: tuple[int, ...] = (), wait_s: float = 15.0) -> set[int]:
    """The master's workers once it has as many as it should and none of the `killed` (it
    reaps a killed one and forks its replacement), or as they are after `wait_s`."""
    deadline = time.monotonic() + wait_s
    while time.monotonic() < deadline:
        pids = server.worker_pids()
        if len(pids) == workers and not pids & set(killed):
            break
        time.sleep(0.1)
    return pids


def _check_all(report: Report) -> None:
    """Check every sample against its design; count the clients whose every step came back right."""
    bad_clients = set()
    for sample in report.samples:
        problem = check_sample(sample)
        if problem:
            report.mismatches.append(problem)
            bad_clients.add(sample.client)
    report.checked = len(report.samples)
    steps = [sum(s.client == k for s in report.samples) for k in range(report.clients)]
    complete = {k for k, n in enumerate(steps) if n == report.requests_per_client}
    report.clients_checked = len(complete - bad_clients)
