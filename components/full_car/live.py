"""What the browser needs to redraw the current design's curves itself as a rate slider moves.

A slider move is drawn in the page, with no request: `assets/live_curves.js` rebuilds the
full car's matrices from the rates (the system is affine in them, `vm.rate_terms`), finds
the eigenvalues, the frequency grid and every channel's response as the library does, and
patches the figures the server drew last. This module writes down, for those figures, all
the page needs for that: the system's terms, the checks a design must pass, every numeric
rule the drawing follows (`RULES`: the script keeps none of its own), the ids of the outputs
it answers, and a recipe per figure (which channel each current-design trace shows, found by
the trace's `meta` id, and how: magnitude or phase, per static load, on which axis).
Whatever the page cannot decide as the server would (a design that fails a check, is not
clearly stable, or changes a legend or title) it sends to the server instead, which redraws
whole figures (`update_plots`).
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import math

import numpy as np

import vehicle_model as vm
from components.full_car.tables import design_status
from components.page import ids
from components.page.design import Design, View
from components.page.design_results import BASE_POINTS, POINTS_PER_PEAK, full_car_results
from components.page.figures import (
    FIGURE_GROUPS,
    RANGE_MARGIN,
    RANGE_STEPS,
    ROUND_OFF,
    Curves,
    axis_extremes,
    axis_kinds,
    figure_spec,
    full_car_curves,
    is_exact_zero,
    trace_axis,
    trace_divisor,
    trace_meta,
    trace_specs,
)
from vehicle_model import EIGENVALUE_SCALE_FLOOR_PER_S, MAGNITUDE_FLOOR, PEAK_DAMPING_FLOOR, peak_offsets

STABLE_STATUS = design_status(
    vm.Stability(stable=True, marginal=False, max_real_part_per_s=-1.0, growing_eigenvalues=())
)
"""The status line of a stable design: the only kind the page draws by itself."""


LIVE_OUTPUTS: tuple[str, ...] = tuple(name for name in vm.OUTPUT_NAMES if name not in vm.RATE_DEPENDENT_OUTPUTS)
"""The outputs the page redraws itself, by name: all but the actuator forces, whose output map
depends on the absolute damping rates (`vm.RateTerms`), which the page's model does not carry."""

_LIVE_ROWS = [vm.OUTPUT_NAMES.index(name) for name in LIVE_OUTPUTS]


@functools.lru_cache(maxsize=16)
def system_terms(vehicle: vm.Vehicle) -> dict:
    """The full car of `vehicle` as the page rebuilds it: M, the tires' stiffness, each rate's
    stiffness and damping terms (only those that are not zero), the road input and the output
    maps, as nested lists; outputs in the order of `LIVE_OUTPUTS`, inputs of `vm.INPUT_NAMES`."""
    terms = vm.rate_terms(vehicle)
    base = terms.base
    nonzero = {
        name: {
            kind: matrix.tolist()
            for kind, matrix in (("stiffness", terms.stiffness[name]), ("damping", terms.damping[name]))
            if np.any(matrix)
        }
        for name in terms.stiffness
    }
    return {
        "mass": base.mass.tolist(),
        "stiffness": base.stiffness.tolist(),
        "damping": base.damping.tolist(),
        "terms": nonzero,
        "input": base.input_matrix.tolist(),
        "output_displacement": base.output_displacement[_LIVE_ROWS].tolist(),
        "output_velocity": base.output_velocity[_LIVE_ROWS].tolist(),
        "output_acceleration": base.output_acceleration[_LIVE_ROWS].tolist(),
        "output_feedthrough": base.output_feedthrough[_LIVE_ROWS].tolist(),
        "outputs": list(LIVE_OUTPUTS),
        "inputs": list(base.input_names),
    }


def _bound(value: float) -> float | None:
    return value if math.isfinite(value) else None  # JSON has no infinity


RATE_CHECKS = {
    spec.name: {"low": _bound(spec.low), "high": _bound(spec.high), "low_inclusive": spec.low_inclusive}
    for spec in vm.parameter_specs(vm.ModalRates)
}
"""Each rate's allowed range as `vm.ModalRates` checks it (None: unbounded). The page also
checks that the stiffness is positive definite and the relative damping positive
semi-definite, a little more strictly than the library does, so that whatever it draws the
server accepts."""

COUPLED_BLOCKS = {
    kind: [[a, b, coupling] for coupling, (a, b) in vm.COUPLED_RATES.items() if coupling.endswith(f"_{kind}")]
    for kind in ("stiffness", "damping")
}
"""The 2x2 blocks of the modal matrices: (rate, rate, the coupling rate between them)."""

PAGE_STABILITY_MARGIN = 1e-6
"""The page draws a design itself only if every eigenvalue's real part is below this fraction
of the largest |eigenvalue| (`vm.stability_of`'s scale). The library calls a design stable at
`vehicle_model.stability.ZERO_TOLERANCE` (1e-9): the page's margin is far from that marginal band, so that the page's
eigenvalues and LAPACK's, which differ by round-off, agree on every design the page draws."""

# The page draws rates itself only if each 2x2 block's smallest eigenvalue exceeds these
# fractions of the block's larger diagonal rate and of the largest diagonal rate of all blocks.
# `vm.ModalRates` (validation.check_definite) accepts down to `DEFINITE_MARGIN` (1e-12) of the
# largest diagonal rate: the page's margins are stricter, so whatever it draws the server accepts.
PAGE_DEFINITE_MARGIN_OF_BLOCK = 1e-9
PAGE_DEFINITE_MARGIN_OF_MATRIX = 1e-10

DRAWN_DESIGN_QUIET_MS = 100
"""How long the rate sliders must rest before the page hands what it drew to Dash (the figures,
the design store), and how long the design store must then stay unchanged before it is passed on
(`full_car_view.pass_on_drawn_design`): a drag draws many designs a second, and Dash's updates
(its store, React, the read-outs' request, the modes table's render) would take the page's main
thread from the next redraws; they follow once the drag pauses."""

HIDDEN_PAGE_MS = 200
"""How long a design waits to be passed on when the page runs no animation frames (a hidden
browser tab), in place of the redraw's two frames."""

PAGE_ANIMATION = {"frame": {"redraw": False, "duration": 0}, "transition": {"duration": 0}}
"""How the page draws a slider's move (Plotly.animate, assets/live_drawing.js): the traces, at
once, with no full redraw (axes, ticks and legend stay as drawn until the hand-over)."""

RULES = {
    "peak_damping_floor": PEAK_DAMPING_FLOOR,
    "round_off": ROUND_OFF,
    "magnitude_floor": MAGNITUDE_FLOOR,
    "range_margin": RANGE_MARGIN,
    "stability_margin": PAGE_STABILITY_MARGIN,
    "eigenvalue_scale_floor_per_s": EIGENVALUE_SCALE_FLOOR_PER_S,
    "definite_margin_of_block": PAGE_DEFINITE_MARGIN_OF_BLOCK,
    "definite_margin_of_matrix": PAGE_DEFINITE_MARGIN_OF_MATRIX,
}
"""Every numeric rule the page's drawing follows, by name, defined once on this side: the
script holds none of its own."""

PAGE_DRAWING = {"hand_over_quiet_ms": DRAWN_DESIGN_QUIET_MS, "animation": PAGE_ANIMATION}
"""When and how the page draws a rate slider's moves (assets/live_drawing.js), given to its
callback as data (the page-rules store, page/rules.py): it needs them before any live model."""


def _figure_recipe(group: str, view: View, current: Curves, others: list[Curves]) -> dict:
    spec = figure_spec(group, view)
    response = current.response
    traces = []
    for trace in trace_specs(spec, view):
        _, input_ = response.channel_index(trace.channel.output, trace.channel.input)
        traces.append(
            {
                "meta": trace_meta(group, trace),
                "output": LIVE_OUTPUTS.index(trace.channel.output),
                "input": input_,
                "quantity": trace.quantity,
                "divisor": trace_divisor(trace, current),
                "axis": trace_axis(trace, spec),
                "exact_zero": is_exact_zero(current, trace.channel),
            }
        )
    kinds = axis_kinds(spec, view)
    others_extremes = axis_extremes(spec, view, others)
    axes = {
        axis: {"step": RANGE_STEPS[kind], "log": kind == "log", "others": others_extremes.get(axis)}
        for axis, kind in kinds.items()
    }
    return {"graph_id": ids.figure(group), "traces": traces, "axes": axes}


_PEAK_OFFSETS = peak_offsets(POINTS_PER_PEAK).tolist()


def figures_key(view: View, baseline: Design | None = None, overlays: tuple[str, ...] = ()) -> str:
    """What whole figures were drawn for besides the current design (the view, the baseline and
    the overlays), as a short key: the page draws a vehicle move from a model whose figures
    the server did not draw only onto figures of the same key."""
    drawn_for = [dataclasses.asdict(view), baseline.to_dict() if baseline else None, list(overlays)]
    return hashlib.sha256(json.dumps(drawn_for, sort_keys=True).encode()).hexdigest()[:16]


def live_model(design: Design, view: View, others: list[Curves], key: str) -> dict | None:
    """The page's recipe for redrawing the figures `full_car_figures(design, view, ...)` drew,
    whose baseline and overlays have the curves `others`, and whose `figures_key` is `key`;
    None when the page cannot redraw them (the design drawn has no response, being unstable),
    so every move goes to the server."""
    results = full_car_results(design, view.f_min_hz, view.f_max_hz)
    current = full_car_curves(results)
    if current.response is None:
        return None
    text, class_name = STABLE_STATUS
    return {
        "design": design.to_dict(),
        "system": system_terms(design.vehicle),
        "rate_checks": RATE_CHECKS,
        "coupled_blocks": COUPLED_BLOCKS,
        "grid": {
            "f_min_hz": view.f_min_hz,
            "f_max_hz": view.f_max_hz,
            "n_base": BASE_POINTS,
            "peak_offsets": _PEAK_OFFSETS,  # f = f_peak (1 + offset zeta), vm.peak_points
        },
        "rules": RULES,
        "scale": view.scale,
        "figures": {group: _figure_recipe(group, view, current, others) for group in FIGURE_GROUPS},
        "stable_status": {"text": text, "class_name": class_name},
        "outputs": {"design": ids.DESIGN, "status": ids.DESIGN_STATUS},  # the other outputs' ids
        "figures_key": key,
        "figures_drawn": True,
        # False: the server did not draw these figures for this design (a vehicle move that
        # keeps every label); the page draws them from this model onto figures of the same key.
    }
