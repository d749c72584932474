"""The time-response tab's runs: the current design, the pinned baseline and the semi-active
variant on the tab's event, each simulated once per (design, settings) and cached, and what the
tab shows of them (metrics table, CSV). The figures are in time/figures.py."""

from __future__ import annotations

import collections
import contextlib
import datetime
import threading

import pandas as pd
from dash import html

import vehicle_model as vm
from components.page.design import Design
from components.page.formatting import format_number
from components.time.figures import RUN_LABELS
from components.time.settings import RunSpec

CACHE_SIZE = 24
SEMI_ACTIVE_SECONDS_PER_SAMPLE = 1.6e-4
"""About what a semi-active run costs per sample here (benchmarks/bench_time_page.py measures
it): only to say beforehand how long the page will wait, never to compute a result."""
PROGRESS_AFTER_S = 0.5
"""A semi-active run expected to take longer than this shows a progress bar."""


class RunCache:
    """The last `size` simulations by their arguments, so that a tab redrawn for another
    reason (a baseline pinned, the exaggeration) does not simulate again; unlike
    `functools.lru_cache` it says whether a run is held (`holds`), so that the page knows
    whether it must wait for one."""

    def __init__(self, size: int = CACHE_SIZE) -> None:
        self.size = size
        self._runs: collections.OrderedDict = collections.OrderedDict()
        self._lock = threading.Lock()  # the server answers requests on several threads

    def holds(self, key: tuple) -> bool:
        with self._lock:
            return key in self._runs

    def get(self, key: tuple) -> vm.TimeResponse:
        with self._lock:
            if key in self._runs:
                self._runs.move_to_end(key)
                return self._runs[key]
        design, event, speed_mps, duration_s, rate_hz, control = key
        response = vm.simulate(
            design.vehicle,
            design.suspension,
            event,
            speed_mps,
            duration_s=duration_s,
            sample_rate_hz=rate_hz,
            control=control or None,
        )
        with self._lock:
            self._runs[key] = response
            while len(self._runs) > self.size:
                self._runs.popitem(last=False)
        return response


RUNS = RunCache()


def _key(design: Design, spec: RunSpec, control: tuple) -> tuple:
    return (design, spec.event, spec.speed_mps, spec.duration_s, spec.sample_rate_hz, control)


def linear_runs(design: Design, baseline: Design | None, spec: RunSpec) -> dict[str, vm.TimeResponse]:
    """The current design's run and the baseline's (if one is pinned and stable); the
    current design's `vm.UnstableDesignError` goes to the caller."""
    runs = {"current": RUNS.get(_key(design, spec, spec.control))}
    if baseline is not None:
        with contextlib.suppress(vm.UnstableDesignError):  # an unstable baseline is left out
            runs["baseline"] = RUNS.get(_key(baseline, spec, spec.control))
    return runs


def semi_active_run(design: Design, spec: RunSpec) -> vm.TimeResponse:
    return RUNS.get(_key(design, spec, spec.semi_active))


def semi_active_held(design: Design, spec: RunSpec) -> bool:
    """Whether the semi-active run of `design` is at hand (drawn at once, no wait)."""
    return RUNS.holds(_key(design, spec, spec.semi_active))


def expected_semi_active_s(spec: RunSpec) -> float:
    return SEMI_ACTIVE_SECONDS_PER_SAMPLE * (spec.duration_s * spec.sample_rate_hz + 1)


METRIC_ROWS = (
    ("weighted_accel_rms", "Driver accel., W_k r.m.s.", "m/s²", 1.0),
    ("peak_driver_accel", "Driver accel., peak", "m/s²", 1.0),
    ("vdv", "VDV (W_k)", "m/s^1.75", 1.0),
    ("mtvv", "MTVV (W_k, 1 s)", "m/s²", 1.0),
    ("crest_factor", "Crest factor (W_k)", "", 1.0),
    ("worst_tire_load_change", "Tire load change, worst tire, peak", "N", 1.0),
    ("worst_time_without_load", "Time without load, worst tire", "s", 1.0),
    ("worst_travel", "Suspension travel, worst corner, peak", "mm", 1e3),
    ("worst_actuator_force", "Actuator force, worst corner, peak", "N", 1.0),
    ("peak_actuator_power_total", "Actuator power, all four, largest |P| (supplied or absorbed)", "W", 1.0),
    ("mean_actuator_power_total", "Actuator power, all four, mean", "W", 1.0),
)
"""The metrics table's rows: (key, label, unit shown, factor to it)."""


def metric_values(metrics: vm.EventMetrics) -> dict[str, float]:
    """The numbers of `METRIC_ROWS` from one run's `EventMetrics`."""
    return {
        "weighted_accel_rms": metrics.weighted_accel_rms,
        "peak_driver_accel": metrics.driver_accel_peak,
        "vdv": metrics.vdv,
        "mtvv": metrics.mtvv,
        "crest_factor": metrics.crest_factor,
        "worst_tire_load_change": max(metrics.tire_load_peak),
        "worst_time_without_load": max(metrics.time_without_load_s),
        "worst_travel": max(metrics.suspension_travel_peak),
        "worst_actuator_force": max(metrics.actuator_force_peak),
        "peak_actuator_power_total": metrics.actuator_power_total_peak,
        "mean_actuator_power_total": metrics.actuator_power_total_mean,
    }


def metrics_table(runs: dict[str, vm.TimeResponse], semi_pending: bool = False) -> html.Table:
    """The event metrics of each run side by side (current / baseline / semi-active)."""
    roles = [role for role in RUN_LABELS if role in runs or (role == "semi" and semi_pending)]
    values = {role: metric_values(vm.event_metrics(runs[role])) for role in roles if role in runs}
    head = html.Tr(
        [html.Th("on this event"), *[html.Th(RUN_LABELS[r], className=f"run-{r}") for r in roles], html.Th("unit")]
    )
    rows = []
    for key, label, unit, factor in METRIC_ROWS:
        cells = [
            html.Td(format_number(values[r][key] * factor, 4) if r in values else "computing…", className=f"run-{r}")
            for r in roles
        ]
        rows.append(html.Tr([html.Td(label), *cells, html.Td(unit)]))
    physical = []
    for role in roles:
        until = runs[role].physical_until_s if role in runs else None
        physical.append(html.Td("—" if until is None else f"from {until:.3f} s", className=f"run-{role}"))
    rows.append(html.Tr([html.Td("Not physical (a tire lifts off)"), *physical, html.Td("")]))
    return html.Table(className="scorecard time-metrics", children=[html.Thead(head), html.Tbody(rows)])


def runs_csv(runs: dict[str, vm.TimeResponse], title: str) -> str:
    """The time histories of every run as one tidy table: a row per run and sample, `run`,
    `time_s`, then every channel (`vm.TIME_CHANNELS`); units in the header's comment lines."""
    frames = []
    for role, response in runs.items():
        frame = response.to_frame()
        frame.insert(0, "run", role)
        frames.append(frame)
    table = pd.concat(frames, ignore_index=True)
    units = {"time_s": "s", **vm.TIME_CHANNEL_UNITS}
    header = [
        f"# Ride & handling lab: time response, {title}",
        f"# Generated {datetime.datetime.now(datetime.UTC):%Y-%m-%d %H:%M} UTC. Runs: "
        + ", ".join(f"{role} ({RUN_LABELS[role]})" for role in runs),
        "# Units: " + ", ".join(f"{name} [{unit}]" for name, unit in units.items()),
        "# z is down +: heave, road and compression signs as in the model; tire_load_i is the dynamic load.",
    ]
    return "\n".join(header) + "\n" + table.to_csv(index=False, float_format="%.9g")
