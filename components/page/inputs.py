"""What every callback module reads from the page: the view controls, the full-car design in
a store, and a pending design to load (docs/data-flow.md names each store and who writes it).

One module, so that each tab's callbacks read the page by the same rules.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from dash import ALL, Input, State

import vehicle_model as vm
from components.page import ids, payload
from components.page.design import Design, View


def control(kind: str, prop: str, dependency=Input, **kwargs):
    """A dependency on property `prop` of every control of kind `kind` (a pattern-matching ALL)."""
    return dependency({"type": kind, "name": ALL}, prop, **kwargs)


ANALYSIS_ERRORS = (np.linalg.LinAlgError, RuntimeError, FloatingPointError, ZeroDivisionError)
"""What the library may raise for a legal design it cannot analyse (a singular or defective
system); reported in the page rather than failing the request."""


VIEW_INPUTS = [
    Input(ids.INPUT_MODE, "value"),
    Input(ids.SCALE, "value"),
    Input(ids.SHOW_PHASE, "value"),
    Input(ids.FREQ_RANGE, "value"),
    Input(ids.TIRE_LOAD_UNIT, "value"),
]
VIEW_STATES = [State(i.component_id, i.component_property) for i in VIEW_INPUTS]


def view_from_controls(input_mode: str, scale: str, phase: list | None, freq_range: list, tire_unit: str) -> View:
    """The view of the view controls: `BadRequestPayload` for a value no control sends,
    `ValueError` (`DesignFormatError`) for a range a person can set but that shows nothing."""
    low, high = payload.frequency_range(freq_range)
    return View(
        payload.choice("input-mode", input_mode, vm.MODAL_NAMES),
        payload.choice("magnitude-scale", scale, ("log", "db")),
        payload.phase_checked(phase),
        10.0**low,
        10.0**high,
        payload.choice("tire-load-unit", tire_unit, ("N", "fraction")),
    )


def _slider_position(log10_hz: float) -> float:
    """Snap to the frequency slider's 0.1 step where round-off alone is off it (log10 of
    10**0.3 is not exactly 0.3), so that a slider position survives the trip through a link."""
    step = round(log10_hz, 1)
    return step if abs(log10_hz - step) < 1e-9 else log10_hz


def view_to_controls(view: View) -> list:
    freq = [_slider_position(math.log10(view.f_min_hz)), _slider_position(math.log10(view.f_max_hz))]
    return [view.input_mode, view.scale, ["phase"] if view.show_phase else [], freq, view.tire_load_unit]


def same_rates(a: vm.ModalRates, b: vm.ModalRates, rtol: float = 1e-5) -> bool:
    """Whether two sets of modal rates agree to `rtol` (a slider's round-off)."""
    values_a, values_b = dataclasses.asdict(a), dataclasses.asdict(b)
    return all(math.isclose(values_a[k], values_b[k], rel_tol=rtol, abs_tol=1e-6) for k in values_a)


def design_in_store(data, name: str = "design-store") -> Design:
    """The design a design store holds; `BadRequestPayload` for anything else."""
    return payload.stored_design(name, data)


PENDING_SOURCES = ("preset", "reset", "upload", "link", "conventional", "lesson", "optimum", "explore")
"""Who may write the pending-design store (`ids.PENDING_DESIGN`)."""


def pending_design(design: Design, source: str, view: View | None = None) -> dict:
    """The pending-design store's value: a design (and a view, or None to keep the view's
    controls as they are) for `design_loading.load_design` to move into the controls."""
    return {"design": design.to_dict(), "source": source, "view": dataclasses.asdict(view) if view else None}
