"""The car drawn from the side and from behind, for the page's animations.

Pure geometry and Plotly trace dicts; the animations (a mode shape, a time response) make
one set of traces per frame from a `CarMotion`. On screen, up is up: the model's z is down
(conventions: heave, wheel and road displacements positive down, pitch nose up, roll right
side down), so every displacement is drawn negated.

    side view, seen from the right        rear view, seen from behind
         front to the right                    right side to the right

        ______________________                 ______________
       |        body          |               |     body     |
        --(3)------------(2)--                 -(4)--------(3)-
          RR             RF                     LR          RR
    ~~~~~~~~~~~~ road ~~~~~~~~~~~~~        ~~~~~~~~~ road ~~~~~~~~~

The near side (right wheels in the side view, the rear axle in the rear view) is drawn
solid, the far side faint, so that a one-sided bump or a warp shows in both pictures.
Displacements are drawn multiplied by an exaggeration factor, stated on the picture; the
car's own dimensions are not.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import vehicle_model as vm

WHEEL_RADIUS_M = 0.31
"""Of the drawn wheels (a sketch: the model has no wheel radius)."""
BODY_FLOOR_ABOVE_WHEEL_M = 0.15
"""Height of the body's underside above the wheel centres at rest, as drawn."""
BODY_HEIGHT_M = 0.55
"""Of the drawn body box, from its underside."""
BODY_OVERHANG_M = 0.75
"""Of the drawn body beyond each axle (side view) and each wheel (rear view: a quarter of it)."""
NEAR_COLOR = "#1d2330"
FAR_COLOR = "#b8bec8"
ROAD_COLOR = "#7a5c3a"
SIDE_AXES = {"xaxis": "x", "yaxis": "y"}
REAR_AXES = {"xaxis": "x2", "yaxis": "y2"}
NEAR_SIDE_CORNERS = (1, 2)
"""Indices (0-based) of the right front and right rear wheels: the side view's near wheels."""
NEAR_AXLE_CORNERS = (3, 2)
"""The rear axle's left and right wheels (0-based), left first: the rear view's near axle."""


@dataclass(frozen=True)
class CarMotion:
    """The body and wheel displacements of a motion, one row per frame, in the model's axes.

    Attributes
    ----------
    body_heave_m, body_pitch_rad, body_roll_rad : ndarray, shape (n,)
        H (positive down), P (nose up), R (right side down).
    wheel_m : ndarray, shape (n, 4)
        Wheel displacements zu, corners 1..4 (LF, RF, RR, LR), positive down.
    road_m : ndarray, shape (n, 4), or None
        The road under each wheel zr, positive down (a bump is negative); None draws no
        road (a mode shape has none).
    """

    body_heave_m: np.ndarray
    body_pitch_rad: np.ndarray
    body_roll_rad: np.ndarray
    wheel_m: np.ndarray
    road_m: np.ndarray | None = None

    def __post_init__(self) -> None:
        n = len(self.body_heave_m)
        shapes = {
            "body_pitch_rad": (np.shape(self.body_pitch_rad), (n,)),
            "body_roll_rad": (np.shape(self.body_roll_rad), (n,)),
            "wheel_m": (np.shape(self.wheel_m), (n, 4)),
        }
        if self.road_m is not None:
            shapes["road_m"] = (np.shape(self.road_m), (n, 4))
        for name, (shape, expected) in shapes.items():
            if shape != expected:
                raise ValueError(f"CarMotion.{name} has shape {shape}; expected {expected} (one row per frame)")

    @property
    def n_frames(self) -> int:
        return len(self.body_heave_m)

    def body_m(self, vehicle: vm.Vehicle, x_m: float, y_m: float) -> np.ndarray:
        """Vertical displacement (positive down) of the body at (x forward, y right) from its
        centre of gravity, shape (n,): z = H - x P + y R (the rigid body of the conventions)."""
        return self.body_heave_m - x_m * self.body_pitch_rad + y_m * self.body_roll_rad


def exaggeration_for(largest_displacement_m: float, drawn_m: float = 0.12) -> float:
    """The factor that draws a displacement of `largest_displacement_m` about `drawn_m` tall,
    rounded down to 1, 2 or 5 times a power of ten (so the picture states a round number);
    never below 1."""
    if not largest_displacement_m > 0 or not math.isfinite(largest_displacement_m):
        return 1.0
    wanted = drawn_m / largest_displacement_m
    if wanted <= 1:
        return 1.0
    decade = 10 ** math.floor(math.log10(wanted))
    return max(step * decade for step in (1, 2, 5) if step * decade <= wanted)


def largest_displacement_m(vehicle: vm.Vehicle, motion: CarMotion) -> float:
    """The largest vertical displacement the pictures draw: body corners, wheels, road."""
    corners = [motion.body_m(vehicle, x, y) for x, y in zip(vehicle.corner_x, vehicle.corner_y, strict=True)]
    parts = [np.abs(np.asarray(corners)).max(), np.abs(motion.wheel_m).max()]
    if motion.road_m is not None:
        parts.append(np.abs(motion.road_m).max())
    return float(max(parts))


def _line(x, y, color: str, axes: dict, name: str, width: float = 2.0, fill: str | None = None) -> dict:
    trace = {
        "type": "scatter",
        "mode": "lines",
        "x": [float(v) for v in x],
        "y": [float(v) for v in y],
        "line": {"color": color, "width": width},
        "name": name,
        "hoverinfo": "skip",
        "showlegend": False,
        **axes,
    }
    if fill:
        trace.update(fill="toself", fillcolor=fill)
    return trace


def _box(left_m: float, right_m: float, left_up_m: float, right_up_m: float) -> tuple[list, list]:
    """A body box whose underside runs from (left, left_up) to (right, right_up)."""
    floor = BODY_FLOOR_ABOVE_WHEEL_M + WHEEL_RADIUS_M
    bottom = (floor + left_up_m, floor + right_up_m)
    x = [left_m, right_m, right_m, left_m, left_m]
    y = [bottom[0], bottom[1], bottom[1] + BODY_HEIGHT_M, bottom[0] + BODY_HEIGHT_M, bottom[0]]
    return x, y


_CIRCLE = np.linspace(0, 2 * np.pi, 25)


def _wheel(centre_m: float, up_m: float, color: str, axes: dict, name: str) -> dict:
    return _line(
        centre_m + WHEEL_RADIUS_M * np.cos(_CIRCLE),
        WHEEL_RADIUS_M + up_m + WHEEL_RADIUS_M * np.sin(_CIRCLE),
        color,
        axes,
        name,
    )


def car_traces(vehicle: vm.Vehicle, motion: CarMotion, frame: int, exaggeration: float) -> list[dict]:
    """The side and rear pictures of one frame, as Plotly trace dicts: always the same traces
    in the same order, the far side's first (names say what each is), so frames of an
    animation replace them."""
    up = exaggeration
    x_front, x_rear = vehicle.cg_to_front, -vehicle.cg_to_rear
    wheels_up = -up * motion.wheel_m[frame]
    traces = []
    for side, color, y in (("far", FAR_COLOR, -1.0), ("near", NEAR_COLOR, 1.0)):
        y_side = y * 0.5 * (vehicle.half_track_front + vehicle.half_track_rear)
        rear_x, front_x = x_rear - BODY_OVERHANG_M, x_front + BODY_OVERHANG_M
        body = [-up * motion.body_m(vehicle, x, y_side)[frame] for x in (rear_x, front_x)]
        traces.append(_line(*_box(rear_x, front_x, *body), color, SIDE_AXES, f"side body, {side} side"))
    for corner, name in enumerate(vm.CORNER_NAMES):
        near = corner in NEAR_SIDE_CORNERS
        x = vehicle.corner_x[corner]
        color = NEAR_COLOR if near else FAR_COLOR
        traces.append(_wheel(x, wheels_up[corner], color, SIDE_AXES, f"side wheel {name}"))
    for axle, color, x, half_track in (
        ("front", FAR_COLOR, x_front, vehicle.half_track_front),
        ("rear", NEAR_COLOR, x_rear, vehicle.half_track_rear),
    ):
        reach = half_track + WHEEL_RADIUS_M
        body = [-up * motion.body_m(vehicle, x, y)[frame] for y in (-reach, reach)]
        traces.append(_line(*_box(-reach, reach, *body), color, REAR_AXES, f"rear body, {axle} axle"))
    for corner, name in enumerate(vm.CORNER_NAMES):
        near = corner in NEAR_AXLE_CORNERS
        color = NEAR_COLOR if near else FAR_COLOR
        y = vehicle.corner_y[corner]
        traces.append(_line(*_rear_wheel(y, wheels_up[corner]), color, REAR_AXES, f"rear wheel {name}"))
    if motion.road_m is not None:
        road_up = -up * motion.road_m[frame]
        traces.append(_road(vehicle.corner_x, road_up, NEAR_SIDE_CORNERS, SIDE_AXES, "side road"))
        traces.append(_road(vehicle.corner_y, road_up, NEAR_AXLE_CORNERS, REAR_AXES, "rear road"))
    # The far side first, so that a near wheel is drawn over the far wheel behind it.
    return sorted(traces, key=lambda trace: trace["line"]["color"] != FAR_COLOR)


def _rear_wheel(y_m: float, up_m: float) -> tuple[list, list]:
    """A wheel seen from behind: a tire's rectangle, its width a third of its diameter."""
    half_width = WHEEL_RADIUS_M / 3
    bottom, top = up_m, up_m + 2 * WHEEL_RADIUS_M
    x = [y_m - half_width, y_m + half_width, y_m + half_width, y_m - half_width, y_m - half_width]
    return x, [bottom, bottom, top, top, bottom]


def _road(positions_m, road_up_m, corners: tuple[int, int], axes: dict, name: str) -> dict:
    """The road under the near wheels: a flat stretch at each contact, joined between them."""
    (a, b) = sorted(corners, key=lambda c: positions_m[c])
    x = [positions_m[a] - 2 * WHEEL_RADIUS_M, positions_m[a], positions_m[b], positions_m[b] + 2 * WHEEL_RADIUS_M]
    y = [road_up_m[a], road_up_m[a], road_up_m[b], road_up_m[b]]
    return _line(x, y, ROAD_COLOR, axes, name, width=3.0)


def car_layout(vehicle: vm.Vehicle, exaggeration: float, title: str) -> dict:
    """Side view (left, wider) and rear view (right) on axes of equal scale, in metres; the
    y ranges leave room for the exaggerated motion."""
    reach_x = vehicle.cg_to_front + BODY_OVERHANG_M + 0.1, -(vehicle.cg_to_rear + BODY_OVERHANG_M + 0.1)
    reach_y = max(vehicle.half_track_front, vehicle.half_track_rear) + WHEEL_RADIUS_M + 0.2
    top = BODY_FLOOR_ABOVE_WHEEL_M + 2 * WHEEL_RADIUS_M + BODY_HEIGHT_M + 0.3
    y_range = [-0.35, top]
    hidden = {"showgrid": False, "zeroline": False, "showticklabels": False, "ticks": ""}
    return {
        "title": {"text": f"{title}<br><sub>displacements drawn {exaggeration:g}× their size</sub>"},
        "xaxis": {"domain": [0, 0.62], "range": [reach_x[1], reach_x[0]], **hidden},
        "yaxis": {"range": y_range, "scaleanchor": "x", "scaleratio": 1, **hidden},
        "xaxis2": {"domain": [0.7, 1], "range": [-reach_y, reach_y], **hidden},
        "yaxis2": {"range": y_range, "scaleanchor": "x2", "scaleratio": 1, **hidden},
        "showlegend": False,
        "margin": {"l": 10, "r": 10, "t": 60, "b": 10},
        "annotations": [
            {"text": "side, from the right", "x": 0.31, "y": 0, "xref": "paper", "yref": "paper", "showarrow": False},
            {"text": "rear, from behind", "x": 0.85, "y": 0, "xref": "paper", "yref": "paper", "showarrow": False},
        ],
    }
