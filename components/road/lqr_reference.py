"""The LQR reference frontier on the road tab's plots: the best any linear active suspension
can do on the road (`vm.lqr_frontier`, full-state feedback of one corner's quarter car), for the
front and rear corners of the current car, drawn on the trade-off plot and the Pareto plot."""

from __future__ import annotations

import functools

import numpy as np
import plotly.graph_objects as go

import vehicle_model as vm

CACHE_SIZE = 32

LQR_WEIGHTS = np.geomspace(0.1, 1e4, 11)
"""Road-holding weights of the LQR reference frontier drawn on the plots (half the library's
default points: the curve is smooth, and it is computed again for every road and car)."""
LQR_STYLE = {"front": {"dash": "dash", "color": "#555b66"}, "rear": {"dash": "dash", "color": "#a0703a"}}
"""A colour per corner (one colour per channel, as on every plot), dashed: a reference, not a design."""


@functools.lru_cache(maxsize=CACHE_SIZE)
def lqr_frontiers(vehicle: vm.Vehicle, road: vm.Road) -> tuple[vm.LQRFrontier, ...]:
    """The LQR frontier of the front and the rear quarter car of `vehicle` on `road`."""
    return tuple(vm.lqr_frontier(vehicle, road, axle, road_holding_weights=LQR_WEIGHTS) for axle in ("front", "rear"))


def lqr_traces(frontiers: tuple[vm.LQRFrontier, ...], x_field: str) -> list[go.Scatter]:
    """One line per frontier: its W_k-weighted body acceleration against `x_field` of
    `vm.LQRFrontier` ('dynamic_load_coefficient' or 'travel_rms')."""
    return [
        go.Scatter(
            x=getattr(frontier, x_field),
            y=frontier.weighted_accel_rms,
            mode="lines",
            name=f"LQR optimum, {frontier.car.axle} quarter car (best linear active)",
            line={"width": 1.5, **LQR_STYLE[frontier.car.axle]},
            hovertemplate=f"LQR, {frontier.car.axle} quarter car<br>%{{x:.3g}}<br>body a_w %{{y:.3f}} m/s²"
            "<extra></extra>",
        )
        for frontier in frontiers
    ]


def focus_ranges(
    x: np.ndarray, y: np.ndarray, frontiers: tuple[vm.LQRFrontier, ...], x_field: str, pad: float = 0.08
) -> tuple[list[float], list[float]]:
    """Axis ranges that frame the designs (`x`, `y`) and the part of each frontier over their
    x span: the frontiers reach far beyond the designs, and would squeeze them to a dot."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    keep = np.isfinite(x) & np.isfinite(y)
    x_low, x_high = float(x[keep].min()), float(x[keep].max())
    span = max(x_high - x_low, 0.05 * abs(x_high), 1e-9)
    x_range = [x_low - pad * span, x_high + pad * span]
    ys = list(y[keep])
    for frontier in frontiers:
        fx, fy = np.asarray(getattr(frontier, x_field)), frontier.weighted_accel_rms
        order = np.argsort(fx)
        inside = (fx >= x_range[0]) & (fx <= x_range[1])
        ys += list(fy[inside]) + list(np.interp(x_range, fx[order], fy[order]))
    y_low, y_high = min(ys), max(ys)
    y_span = max(y_high - y_low, 0.05 * abs(y_high), 1e-9)
    return x_range, [y_low - pad * y_span, y_high + pad * y_span]


LQR_NOTE = (
    "LQR optimum: full-state feedback of one corner's quarter car on this road, swept over its road-holding "
    "weight; its a_w is the W_k-weighted body acceleration over that corner, its DLC that corner's."
)
