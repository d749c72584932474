"""Many users at once: the app under gunicorn, driven over HTTP the way browsers drive it.

Shared by the load benchmark (`benchmarks/load_test.py`, the figures) and its short form in
the tests (`tests/test_load.py`). Loopback only: the server binds 127.0.0.1 and every request
goes there.

Each simulated client loads the page as the Dash renderer does (`/_dash-layout`,
`/_dash-dependencies`), finds the full-car update callback among the dependencies (the one
whose outputs include the design store), and then posts to `/_dash-update-component` the body
the renderer posts: `output`, `outputs`, `inputs`, `state`, `changedPropIds`, with every
pattern-matching ALL dependency expanded to the components of the served layout, in layout
order. Its ids and values come from that layout, so the payload follows the layout if it
changes. A client has a design of its own: it drags the heave stiffness slider through a band
of values no other client uses, and now and then switches the magnitude scale (which redraws
whole figures instead of patching them). After each update, like the page once its plots are
drawn, it posts the callbacks that follow the drawn-design store (the read-outs and the share
link) with the design the update stored.

Every response is checked against the design that request sent: the design store must hold
that design, the body heave trace of the body figure (a patch or a whole figure) must be
the library's |body_heave / road heave| of that design at the plotted frequencies, and the
modes table that follows must show that design's body heave frequency. A response computed
for another client's design, or served from a cache entry of another design, fails.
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
from components import ids
from components.callbacks import VIEW_INPUTS, view_from_controls
from components.figures import figure_spec, trace_specs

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

    def log_text(self) -> str:
        self.log.flush()
        self.log.seek(0)
        return self.log.read().decode("utf-8", "replace")

    def logged_errors(self) -> list[str]:
        """Lines of the server log that report a failed request or a dead worker."""
        markers = ("Traceback", "Exception on", "[ERROR]", "WORKER TIMEOUT", "[CRITICAL]")
        return [line for line in self.log_text().splitlines() if any(m in line for m in markers)]


def _get(port: int, path: str, timeout: float) -> tuple[int, bytes]:
    connection = http.client.HTTPConnection(HOST, port, timeout=timeout)
    try:
        connection.request("GET", path)
        response = connection.getresponse()
        return response.status, response.read()
    finally:
        connection.close()


@contextlib.contextmanager
def gunicorn_server(workers: int = 4, start_timeout: float = 60.0) -> Iterator[Server]:
    """`gunicorn --workers N --bind 127.0.0.1:PORT app:server` on a free port, as a department
    would host the app (with `--preload`: the app is imported once, then the workers fork, so all
    of them are ready together). Yields once the app answers; stops the server on exit."""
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
        str(ROOT),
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
            command, cwd=ROOT, stdin=subprocess.DEVNULL, stdout=log, stderr=log, start_new_session=True
        )
        server = Server(port, workers, log)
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


class Page:
    """The served layout and callbacks; builds update requests for the full-car callback."""

    def __init__(self, layout: Any, dependencies: list[dict]):
        self.components = layout_components(layout)
        callbacks = [
            cb
            for cb in dependencies
            if not cb.get("no_output") and {"id": ids.DESIGN, "property": "data"} in _parse_outputs(cb["output"])
        ]
        if len(callbacks) != 1:
            raise LookupError(f"expected one callback with output {ids.DESIGN}.data, found {len(callbacks)}")
        self.callback = callbacks[0]
        self.followers = [
            cb
            for cb in dependencies
            if not cb.get("clientside_function")
            and any(i["id"] == ids.DRAWN_DESIGN and i["property"] == "data" for i in cb["inputs"])
        ]
        """The server callbacks the page posts once an update's plots are drawn."""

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
        """The update request for the page as served, without `changedPropIds` (set per request)."""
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


def _entries(body: dict) -> Iterator[dict]:
    for group in (*body["inputs"], *body.get("state", [])):
        yield from group if isinstance(group, list) else [group]


def input_value(body: dict, component_id: str | dict, prop: str) -> Any:
    for entry in body["inputs"]:
        for item in entry if isinstance(entry, list) else [entry]:
            if item["id"] == component_id and item["property"] == prop:
                return item.get("value")
    raise KeyError(f"{stringify_id(component_id)}.{prop} is not an input of the callback")


def set_input(body: dict, component_id: str | dict, prop: str, value: Any) -> str:
    """Set an input's value (and any state of the same prop) as a user would; returns the prop
    id that the renderer lists in `changedPropIds`."""
    found = False
    for item in _entries(body):
        if item["id"] == component_id and item["property"] == prop:
            item["value"] = value
            found = True
    if not found:
        raise KeyError(f"{stringify_id(component_id)}.{prop} is not in the callback's request")
    return f"{stringify_id(component_id)}.{prop}"


def with_changed(body: dict, changed: list[str]) -> dict:
    """The body as posted: the renderer also sends the changed ids parsed."""
    parsed = [json.loads(p[: p.rindex("}") + 1]) if p.startswith("{") else p for p in changed]
    return {**body, "changedPropIds": changed, "parsedChangedPropsIds": parsed}


# --- what a request sent and what came back -------------------------------------------------


def sent_design(body: dict) -> tuple[dict, dict]:
    """(vehicle, modal rates) as named values, as the request carries them."""
    values: dict[str, dict] = {ids.VEHICLE: {}, ids.RATE: {}}
    for entry in body["inputs"]:
        for item in entry if isinstance(entry, list) else []:
            if item["property"] == "value" and isinstance(item["id"], dict) and item["id"].get("type") in values:
                values[item["id"]["type"]][item["id"]["name"]] = item["value"]
    return values[ids.VEHICLE], values[ids.RATE]


def sent_view(body: dict):
    return view_from_controls(*[input_value(body, i.component_id, i.component_property) for i in VIEW_INPUTS])


def decode_array(value: Any) -> np.ndarray:
    """A Plotly array from JSON: a base64 typed array ({dtype, bdata}) or a plain list."""
    if isinstance(value, dict) and "bdata" in value:
        array = np.frombuffer(base64.b64decode(value["bdata"]), dtype=np.dtype(value["dtype"]).newbyteorder("<"))
        return array.reshape(value["shape"]) if "shape" in value else array
    return np.array([np.nan if v is None else v for v in value], dtype=float)


def figure_trace(figure: dict, index: int) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) of trace `index` of a whole figure or of a `dash.Patch` of one."""
    if "operations" in figure:  # a patch: its assignments to data[index].x / .y
        arrays = {}
        for op in figure["operations"]:
            location = op["location"]
            if op["operation"] == "Assign" and location[:2] == ["data", index] and location[2:] in (["x"], ["y"]):
                arrays[location[2]] = decode_array(op["params"]["value"])
        return arrays["x"], arrays["y"]
    trace = figure["data"][index]
    return decode_array(trace["x"]), decode_array(trace["y"])


@dataclasses.dataclass
class Sample:
    """What one response showed, kept for checking after the run (so that the library's
    computation does not compete with the clients for time while they are measured)."""

    client: int
    request: int
    redraw: bool
    latency_s: float
    vehicle: dict
    rates: dict
    input_mode: str
    scale: str
    trace_index: int
    stored: dict | None
    freq_hz: np.ndarray
    plotted: np.ndarray
    follow_latency_s: float | None = None
    """From the update's response to the last response of the callbacks that follow it."""
    modes_text: str | None = None
    """The modes table the read-outs sent, as JSON."""


def sample_from(client: int, request: int, redraw: bool, latency_s: float, body: dict, response: dict) -> Sample:
    vehicle, rates = sent_design(body)
    view = sent_view(body)
    spec = figure_spec("body", view)
    index = next(
        k
        for k, trace in enumerate(trace_specs(spec, view))
        if trace.channel.output == "body_heave" and trace.channel.input == "heave" and trace.quantity == "magnitude"
    )
    updates = response["response"]
    figure = updates[stringify_id(ids.figure("body"))]["figure"]
    x, y = figure_trace(figure, index)
    stored = updates.get(ids.DESIGN, {}).get("data")
    return Sample(client, request, redraw, latency_s, vehicle, rates, view.input_mode, view.scale, index, stored, x, y)


def check_sample(sample: Sample, vehicle: dict | None = None, rates: dict | None = None) -> str | None:
    """None if the response is that of the design (by default, the one its request sent);
    otherwise what differs."""
    vehicle = sample.vehicle if vehicle is None else vehicle
    rates = sample.rates if rates is None else rates
    where = f"client {sample.client} request {sample.request}"
    if sample.stored is None:
        return f"{where}: no design in the response"
    if sample.stored.get("vehicle") != vehicle or sample.stored.get("modal_rates") != rates:
        got = sample.stored.get("modal_rates", {}).get(DRAGGED)
        return f"{where}: design store holds {DRAGGED}={got}, sent {rates.get(DRAGGED)}"
    if sample.input_mode != "heave" or sample.freq_hz.size == 0:
        return f"{where}: no body heave curve to check"
    response = vm.frequency_response(vm.Vehicle(**vehicle), vm.ModalRates(**rates).to_suspension(), sample.freq_hz)
    magnitude = np.abs(response["body_heave", "heave"])
    expected = vm.magnitude_db(magnitude) if sample.scale == "db" else magnitude
    if not np.allclose(sample.plotted, expected, rtol=CHECK_RTOL, atol=0.0):
        worst = float(np.nanmax(np.abs(sample.plotted / expected - 1.0)))
        return f"{where}: body heave differs from the library's for its design by up to {worst:.2e} (relative)"
    modes = vm.modes(vm.Vehicle(**vehicle), vm.ModalRates(**rates).to_suspension()).set_index("name")
    heave_hz = f"{modes.at['body heave', 'natural_freq_hz']:.3f}"  # as the modes table writes it
    if sample.modes_text is None or heave_hz not in sample.modes_text:
        return f"{where}: the modes table that followed does not show its design's body heave at {heave_hz} Hz"
    return None


# --- the clients ------------------------------------------------------------------------------


@dataclasses.dataclass
class Report:
    clients: int
    requests_per_client: int
    workers: int
    redraw_every: int
    followers: int = 0
    """Requests that follow each update (the read-outs and the share link)."""
    wall_s: float = 0.0
    latencies_s: list[float] = dataclasses.field(default_factory=list)
    page_load_s: list[float] = dataclasses.field(default_factory=list)
    errors: list[str] = dataclasses.field(default_factory=list)
    mismatches: list[str] = dataclasses.field(default_factory=list)
    server_errors: list[str] = dataclasses.field(default_factory=list)
    checked: int = 0
    clients_checked: int = 0
    samples: list[Sample] = dataclasses.field(default_factory=list, repr=False)

    @property
    def completed(self) -> int:
        return len(self.latencies_s)

    @property
    def requests_per_s(self) -> float:
        return self.completed / self.wall_s if self.wall_s > 0 else 0.0

    def follow_ms(self, percentile: float) -> float:
        """A percentile of the time the read-outs and link took after an update's response."""
        follows = [s.follow_latency_s for s in self.samples if s.follow_latency_s is not None]
        return float(np.percentile(follows, percentile) * 1e3) if follows else float("nan")

    def latency_ms(self, percentile: float, redraw: bool | None = None) -> float:
        """A percentile of the update latency: of all requests, or of slider patches (False) or
        whole-figure redraws (True) only."""
        latencies = self.latencies_s if redraw is None else [s.latency_s for s in self.samples if s.redraw == redraw]
        return float(np.percentile(latencies, percentile) * 1e3) if latencies else float("nan")

    @property
    def ok(self) -> bool:
        expected = self.clients * self.requests_per_client
        return (
            self.completed == expected
            and self.checked == expected
            and not (self.errors or self.mismatches or self.server_errors)
        )

    def summary(self) -> str:
        lines = [
            f"gunicorn, {self.workers} sync workers on {HOST}; {self.clients} concurrent clients x "
            f"{self.requests_per_client} update requests (every {self.redraw_every}th a whole-figure redraw)",
            f"  completed {self.completed} updates in {self.wall_s:.2f} s: {self.requests_per_s:.1f} updates/s, "
            f"{self.requests_per_s * (1 + self.followers):.1f} requests/s with those that follow them",
            f"  update latency: median {self.latency_ms(50):.0f} ms, 95th percentile {self.latency_ms(95):.0f} ms, "
            f"max {self.latency_ms(100):.0f} ms",
            f"    slider patches: median {self.latency_ms(50, False):.0f} ms, p95 {self.latency_ms(95, False):.0f} ms; "
            f"whole-figure redraws: median {self.latency_ms(50, True):.0f} ms, p95 {self.latency_ms(95, True):.0f} ms",
            f"  then the read-outs and link ({self.followers} requests): median {self.follow_ms(50):.0f} ms, "
            f"p95 {self.follow_ms(95):.0f} ms",
            f"  page loads (layout + dependencies): median {np.median(self.page_load_s) * 1e3:.0f} ms"
            if self.page_load_s
            else "  page loads: none completed",
            f"  errors: {len(self.errors)}; server log errors: {len(self.server_errors)}",
            f"  own design back: {self.checked - len(self.mismatches)} of {self.checked} responses checked, "
            f"{self.clients_checked} of {self.clients} clients; mismatches: {len(self.mismatches)}",
        ]
        lines += [f"  ! {message}" for message in (self.errors + self.mismatches + self.server_errors)[:10]]
        return "\n".join(lines)


def _client_values(base: float, client: int, clients: int, requests: int) -> list[float]:
    """The dragged rate's values for one client: a band of its own within BAND."""
    low, high = BAND
    width = (high - low) / clients
    return [float(f"{base * (low + width * (client + (j + 0.5) / requests)):.6g}") for j in range(requests)]


def _post(connection: http.client.HTTPConnection, body: dict) -> tuple[int, bytes]:
    data = json.dumps(body).encode()
    headers = {"Content-Type": "application/json", "Accept": "application/json"}
    connection.request("POST", UPDATE_PATH, body=data, headers=headers)
    response = connection.getresponse()
    return response.status, response.read()


def _follow(connection: http.client.HTTPConnection, followers: list[dict], update: dict, stored: dict) -> str:
    """Post the callbacks that follow the drawn design, as the page does once an update's plots
    are drawn: with the design the update stored, and the update's view. The modes table's JSON."""
    values = {(stringify_id(i["id"]), i["property"]): i.get("value") for i in _entries(update)}
    modes_text = None
    for follower in followers:
        body = copy.deepcopy(follower)
        for item in _entries(body):
            item["value"] = values.get((stringify_id(item["id"]), item["property"]), item.get("value"))
            if item["id"] == ids.URL_APPLIED:
                item["value"] = True  # the page has read its address
        changed = set_input(body, ids.DRAWN_DESIGN, "data", stored)
        status, payload = _post(connection, with_changed(body, [changed]))
        if status != 200:
            raise RuntimeError(f"HTTP {status}: {payload[:200]!r}")
        updates = json.loads(payload)["response"]
        if ids.MODES_TABLE in updates:
            modes_text = json.dumps(updates[ids.MODES_TABLE]["children"])
    if modes_text is None:
        raise RuntimeError("no callback that follows the drawn design sent the modes table")
    return modes_text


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
            t0 = time.perf_counter()
            pieces = []
            for path in ("/_dash-layout", "/_dash-dependencies"):
                connection.request("GET", path)
                response = connection.getresponse()
                payload = response.read()
                if response.status != 200:
                    raise RuntimeError(f"GET {path}: HTTP {response.status}")
                pieces.append(json.loads(payload))
            page_load = time.perf_counter() - t0
            page = Page(*pieces)
            body, followers = page.initial_body(), page.follower_bodies()
            dragged_id = ids.control(ids.RATE, DRAGGED)
            base = float(input_value(body, dragged_id, "value"))
            values = _client_values(base, client, report.clients, report.requests_per_client)
        except Exception as error:  # a page that cannot be loaded is a failed client, not a crash
            fail(f"page load: {error!r}")
            start.abort()
            return
        with lock:
            report.page_load_s.append(page_load)
            report.followers = len(followers)
        start.wait()
        for request, value in enumerate(values):
            if time.monotonic() > deadline:
                fail(f"stopped at the time limit after {request} requests")
                return
            redraw = request % report.redraw_every == report.redraw_every - 1
            if redraw:
                scale = input_value(body, ids.SCALE, "value")
                changed = set_input(body, ids.SCALE, "value", "db" if scale == "log" else "log")
            else:
                changed = set_input(body, dragged_id, "value", value)
            posted = with_changed(copy.deepcopy(body), [changed])
            connection.timeout = max(1.0, deadline - time.monotonic())  # for the next connect
            if connection.sock is not None:  # a connection kept alive
                connection.sock.settimeout(connection.timeout)
            t0 = time.perf_counter()
            try:
                status, payload = _post(connection, posted)
            except (OSError, http.client.HTTPException) as error:
                connection.close()
                fail(f"request {request}: {error!r}")
                continue
            latency = time.perf_counter() - t0
            if status != 200:
                fail(f"request {request}: HTTP {status}: {payload[:200]!r}")
                continue
            try:
                sample = sample_from(client, request, redraw, latency, posted, json.loads(payload))
            except Exception as error:  # any malformed response is an error of this request
                fail(f"request {request}: unreadable response ({error!r})")
                continue
            t0 = time.perf_counter()
            try:
                sample.modes_text = _follow(connection, followers, posted, sample.stored)
            except Exception as error:  # as above: an error of this request, not a crash
                connection.close()
                fail(f"request {request}: the callbacks that follow it: {error!r}")
                continue
            sample.follow_latency_s = time.perf_counter() - t0
            with lock:
                report.latencies_s.append(latency)
                report.samples.append(sample)
    except threading.BrokenBarrierError:
        fail("another client failed to load the page")
    finally:
        connection.close()


def run_load(
    server: Server, clients: int = 30, requests_per_client: int = 20, time_limit_s: float = 60.0, redraw_every: int = 10
) -> Report:
    """`clients` concurrent clients, each posting `requests_per_client` updates of its own design,
    all stopped by `time_limit_s`; then every response is checked against its design."""
    report = Report(clients, requests_per_client, server.workers, redraw_every)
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
    t0 = time.perf_counter()
    for thread in threads:
        thread.join(timeout=max(0.0, deadline - time.monotonic()) + 2.0)
    report.wall_s = time.perf_counter() - t0
    if any(thread.is_alive() for thread in threads):
        report.errors.append("clients still running at the time limit")
    with lock:
        samples = sorted(report.samples, key=lambda s: (s.client, s.request))
    report.samples = samples
    bad_clients = set()
    for sample in samples:
        problem = check_sample(sample)
        if problem:
            report.mismatches.append(problem)
            bad_clients.add(sample.client)
    report.checked = len(samples)
    complete = {k for k in range(clients) if sum(s.client == k for s in samples) == requests_per_client}
    report.clients_checked = len(complete - bad_clients)
    report.server_errors = server.logged_errors()
    return report
