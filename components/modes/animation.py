"""A natural mode, animated: the body and the wheels moving as Re(shape · e^{iφ}).

The complex shape is the library's (`vm.modes(...).shapes`, `vm.quarter_car_modes`); the
full car's wheels at the corners are zu = inv(TF) @ (HU, PU, RU, WU). One cycle is drawn in
`FRAMES_PER_CYCLE` Plotly frames at phases φ_k = 2πk/n, so phase differences show (the body
of a wheel-hop mode lags its wheels). A shape has no size of its own: it is scaled so that
its largest vertical displacement is `LARGEST_M`, and drawn exaggerated by a round factor,
both stated. A cycle takes `SHOWN_CYCLE_S` on screen whatever the mode's frequency, which the
caption prints. The page plays the frames in a loop (assets/mode_animation.js).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
from dash import dcc, html

import vehicle_model as vm
from components.page import ids
from components.page.car_picture import (
    BODY_FLOOR_ABOVE_WHEEL_M,
    BODY_HEIGHT_M,
    NEAR_COLOR,
    ROAD_COLOR,
    SIDE_AXES,
    WHEEL_RADIUS_M,
    CarMotion,
    car_layout,
    car_traces,
    exaggeration_for,
    largest_displacement_m,
)
from components.page.formatting import format_number

FRAMES_PER_CYCLE = 36
SHOWN_CYCLE_S = 2.0
"""One cycle of any mode takes 2 s on screen: slow enough to follow a 11 Hz wheel hop."""
LARGEST_M = 0.01
"""A shape is scaled so that its largest vertical displacement (body corner or wheel) is 10 mm."""
FIGURE_HEIGHT_PX = 380
CENTRE_COLOR = "#d1495b"
CENTRES = {"body heave": ("bounce_centre_x", "bounce centre"), "body pitch": ("pitch_centre_x", "pitch centre")}
"""The node each body heave-pitch mode has (Olley), by mode name: key of `vm.body_mode_nodes`."""


def phases_rad(n_frames: int = FRAMES_PER_CYCLE) -> np.ndarray:
    """φ_k = 2πk/n, k = 0..n-1, shape (n,): one cycle, the last frame just short of the first."""
    if n_frames < 2:
        raise ValueError(f"n_frames must be at least 2, got {n_frames}")
    return 2 * np.pi * np.arange(n_frames) / n_frames


@dataclass(frozen=True)
class ModeAnimation:
    """What the animation of one mode shows, and the numbers its caption states.

    Attributes
    ----------
    name : str
        The mode's name in the modes table.
    damped_freq_hz, natural_freq_hz, damping_ratio : float
        The mode's, from the library; the motion repeats at the damped frequency.
    scale : float
        Factor applied to the library's shape so that its largest displacement is `LARGEST_M`.
    exaggeration : float
        Factor the displacements are drawn by (`car_picture.exaggeration_for`).
    frames : list of list of dict
        Plotly traces of each frame, shape (n_frames, n_traces).
    """

    name: str
    damped_freq_hz: float
    natural_freq_hz: float
    damping_ratio: float
    scale: float
    exaggeration: float
    frames: list

    @property
    def slowed_by(self) -> float:
        """How many times slower than the real motion the page plays it."""
        return self.damped_freq_hz * SHOWN_CYCLE_S


def _mode_row(modes: pd.DataFrame, name: str) -> pd.Series:
    names = list(modes["name"])
    if name not in names:
        raise ValueError(f"mode must be one of {', '.join(names)}, got {name!r}")
    row = modes.set_index("name").loc[name]
    if bool(row["overdamped"]):
        raise ValueError(f"mode {name!r} is overdamped: it decays without oscillating, so there is no cycle to draw")
    return row


def full_car_shape(vehicle: vm.Vehicle, modes: pd.DataFrame, name: str) -> tuple[np.ndarray, np.ndarray]:
    """The mode's complex body (H, P, R), shape (3,), and wheel displacements zu at the corners
    (LF, RF, RR, LR), shape (4,): zu = inv(TF) @ (HU, PU, RU, WU)."""
    row = _mode_row(modes, name)
    body = np.array([row["body_heave"], row["body_pitch"], row["body_roll"]], dtype=complex)
    wheel_modal = np.array([row[c] for c in ("wheel_heave", "wheel_pitch", "wheel_roll", "wheel_warp")], dtype=complex)
    return body, vm.inverse_modal_transform(vehicle) @ wheel_modal


def full_car_motion(vehicle: vm.Vehicle, body: np.ndarray, wheels: np.ndarray, phases: np.ndarray) -> CarMotion:
    """The car at each phase: Re(shape · e^{iφ})."""
    turn = np.exp(1j * phases)
    return CarMotion(
        body_heave_m=(body[0] * turn).real,
        body_pitch_rad=(body[1] * turn).real,
        body_roll_rad=(body[2] * turn).real,
        wheel_m=(np.outer(turn, wheels)).real,
    )


def _scale(largest: float) -> float:
    if not largest > 0:
        raise ValueError("the mode shape moves nothing: there is nothing to draw")
    return LARGEST_M / largest


def full_car_animation(vehicle: vm.Vehicle, modes: pd.DataFrame, name: str) -> ModeAnimation:
    """The full car's mode `name` of `modes` (`vm.modes`), one cycle of frames."""
    row = _mode_row(modes, name)
    body, wheels = full_car_shape(vehicle, modes, name)
    phases = phases_rad()
    # Scale by the largest displacement over the cycle (the frames sample it finely enough).
    scale = _scale(largest_displacement_m(vehicle, full_car_motion(vehicle, body, wheels, phases)))
    motion = full_car_motion(vehicle, scale * body, scale * wheels, phases)
    exaggeration = exaggeration_for(LARGEST_M)
    frames = [car_traces(vehicle, motion, k, exaggeration) for k in range(motion.n_frames)]
    return ModeAnimation(
        name, float(row["damped_freq_hz"]), float(row["natural_freq_hz"]), float(row["damping_ratio"]), scale,
        exaggeration, frames,
    )  # fmt: skip


def quarter_car_motion(modes: pd.DataFrame, name: str, phases: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Body and wheel displacements (positive down) at each phase, shape (n,) each: Re(shape · e^{iφ})."""
    row = _mode_row(modes, name)
    turn = np.exp(1j * phases)
    return (complex(row["body"]) * turn).real, (complex(row["wheel"]) * turn).real


QUARTER_BODY_HALF_WIDTH_M = 0.5
QUARTER_WHEEL_X_M = 0.0


def quarter_car_traces(body_m: float, wheel_m: float, exaggeration: float) -> list[dict]:
    """The quarter car of one frame: body, spring (a line from wheel to body) and wheel; up is up."""
    body_up, wheel_up = -exaggeration * body_m, -exaggeration * wheel_m
    floor = BODY_FLOOR_ABOVE_WHEEL_M + 2 * WHEEL_RADIUS_M + body_up
    half = QUARTER_BODY_HALF_WIDTH_M
    circle = np.linspace(0, 2 * np.pi, 25)

    def line(x, y, name, color=NEAR_COLOR, width=2.0):
        return {
            "type": "scatter", "mode": "lines", "x": [float(v) for v in x], "y": [float(v) for v in y],
            "line": {"color": color, "width": width}, "name": name, "hoverinfo": "skip", "showlegend": False,
        }  # fmt: skip

    wheel_top = WHEEL_RADIUS_M + wheel_up + WHEEL_RADIUS_M
    coils = np.linspace(wheel_top, floor, 9)
    zigzag_x = [QUARTER_WHEEL_X_M + (0.08 if k % 2 else -0.08) * (0 < k < 8) for k in range(9)]
    return [
        line([-half, half, half, -half, -half], [floor, floor, floor + BODY_HEIGHT_M, floor + BODY_HEIGHT_M, floor],
             "quarter body"),
        line(zigzag_x, coils, "quarter spring"),
        line(QUARTER_WHEEL_X_M + WHEEL_RADIUS_M * np.cos(circle),
             WHEEL_RADIUS_M + wheel_up + WHEEL_RADIUS_M * np.sin(circle), "quarter wheel"),
        line([-half - 0.2, half + 0.2], [0, 0], "quarter road", ROAD_COLOR, 3.0),
    ]  # fmt: skip


def quarter_car_animation(modes: pd.DataFrame, name: str) -> ModeAnimation:
    """The quarter car's mode `name` of `modes` (`vm.quarter_car_modes`), one cycle of frames."""
    row = _mode_row(modes, name)
    phases = phases_rad()
    body, wheel = quarter_car_motion(modes, name, phases)
    scale = _scale(float(max(np.abs(body).max(), np.abs(wheel).max())))
    exaggeration = exaggeration_for(LARGEST_M)
    frames = [quarter_car_traces(scale * b, scale * w, exaggeration) for b, w in zip(body, wheel, strict=True)]
    return ModeAnimation(
        name, float(row["damped_freq_hz"]), float(row["natural_freq_hz"]), float(row["damping_ratio"]), scale,
        exaggeration, frames,
    )  # fmt: skip


def _position(x_m: float) -> str:
    return f"{format_number(abs(x_m), 3)} m {'ahead of' if x_m >= 0 else 'behind'} the CG"


def centre_traces(vehicle: vm.Vehicle, modes: pd.DataFrame, name: str) -> tuple[list[dict], str]:
    """The body mode's node (pitch or bounce centre) as a marker on the side view, and a
    sentence on where it is; none for the other modes."""
    if name not in CENTRES:
        return [], ""
    key, label = CENTRES[name]
    x_m = getattr(vm.body_mode_nodes(modes), key)
    if not math.isfinite(x_m):
        return [], f"The {label} is at infinity (pure heave)."
    reach = vehicle.cg_to_front + 1.0, -(vehicle.cg_to_rear + 1.0)
    if not reach[1] <= x_m <= reach[0]:
        return [], f"The {label} is {_position(x_m)}, beyond the drawn car."
    top = BODY_FLOOR_ABOVE_WHEEL_M + 2 * WHEEL_RADIUS_M + BODY_HEIGHT_M + 0.15
    marker = {
        "type": "scatter", "mode": "lines+text", "x": [x_m, x_m], "y": [0.0, top], "text": ["", label],
        "textposition": "top center", "textfont": {"color": CENTRE_COLOR},
        "line": {"color": CENTRE_COLOR, "width": 2, "dash": "dash"}, "name": label, "hoverinfo": "skip",
        "showlegend": False, **SIDE_AXES,
    }  # fmt: skip
    return [marker], f"The {label} (dashed) is {_position(x_m)}: there the body does not move up or down."


def play_buttons(n_frames: int) -> list[dict]:
    """Play (one cycle; the page repeats it) and Stop, as Plotly animate buttons."""
    frame_ms = 1000 * SHOWN_CYCLE_S / n_frames
    names = [str(k) for k in range(n_frames)]
    play = {"frame": {"duration": frame_ms, "redraw": False}, "transition": {"duration": 0}, "mode": "immediate"}
    stop = {"frame": {"duration": 0, "redraw": False}, "transition": {"duration": 0}, "mode": "immediate"}
    return [
        {
            "type": "buttons",
            "direction": "left",
            "x": 0,
            "y": 1.02,
            "xanchor": "left",
            "yanchor": "bottom",
            "pad": {"t": 0, "r": 6},
            "showactive": False,
            "buttons": [
                {"label": "Play", "name": "play", "method": "animate", "args": [names, play]},
                {"label": "Stop", "name": "stop", "method": "animate", "args": [[None], stop]},
            ],
        }
    ]


SENT_DECIMALS = 6
"""Coordinates sent to the page, in metres drawn: to a micrometre, a third of the JSON."""


def _sent(trace: dict) -> dict:
    return {
        **trace,
        "x": [round(v, SENT_DECIMALS) for v in trace["x"]],
        "y": [round(v, SENT_DECIMALS) for v in trace["y"]],
    }


def animation_figure(animation: ModeAnimation, layout: dict, extra: list[dict] = ()) -> dict:
    """The figure: frame 0's traces, then `extra` (still, not in the frames), the frames and
    the Play/Stop buttons."""
    n = len(animation.frames)
    traces = list(range(len(animation.frames[0])))
    frames = [[_sent(trace) for trace in frame] for frame in animation.frames]
    # A frame's traces need only what moves (Plotly merges them into the traces drawn).
    moves = [[{key: trace[key] for key in ("name", "x", "y")} for trace in frame] for frame in frames]
    return {
        "data": [*frames[0], *extra],
        "layout": {**layout, "updatemenus": play_buttons(n)},
        "frames": [{"name": str(k), "data": frame, "traces": traces} for k, frame in enumerate(moves)],
    }


def full_car_mode_figure(vehicle: vm.Vehicle, modes: pd.DataFrame, name: str) -> tuple[dict, str]:
    """The full car's animated mode and its caption."""
    animation = full_car_animation(vehicle, modes, name)
    markers, where = centre_traces(vehicle, modes, name)
    layout = car_layout(vehicle, animation.exaggeration, f"{name} mode, {animation.damped_freq_hz:.3f} Hz")
    layout |= {"margin": {**layout["margin"], "t": 90}, "height": FIGURE_HEIGHT_PX}
    return animation_figure(animation, layout, markers), caption(animation, where)


def quarter_car_mode_figure(modes: pd.DataFrame, name: str) -> tuple[dict, str]:
    """The quarter car's animated mode and its caption."""
    animation = quarter_car_animation(modes, name)
    top = BODY_FLOOR_ABOVE_WHEEL_M + 2 * WHEEL_RADIUS_M + BODY_HEIGHT_M + 0.3
    hidden = {"showgrid": False, "zeroline": False, "showticklabels": False, "ticks": ""}
    layout = {
        "title": {
            "text": f"{name} mode, {animation.damped_freq_hz:.3f} Hz"
            f"<br><sub>displacements drawn {animation.exaggeration:g}× their size</sub>"
        },
        "xaxis": {"range": [-1.2, 1.2], **hidden},
        "yaxis": {"range": [-0.35, top], "scaleanchor": "x", "scaleratio": 1, **hidden},
        "showlegend": False,
        "margin": {"l": 10, "r": 10, "t": 90, "b": 10},
        "height": FIGURE_HEIGHT_PX,
    }
    return animation_figure(animation, layout), caption(animation, "")


def caption(animation: ModeAnimation, where: str) -> str:
    """What the animation shows, in words, with the numbers it was drawn with."""
    slowed = animation.slowed_by
    pace = f"slowed {format_number(slowed, 3)}×" if slowed >= 1 else f"sped up {format_number(1 / slowed, 3)}×"
    parts = [
        f"{animation.name}: {format_number(animation.damped_freq_hz, 4)} Hz damped "
        f"({format_number(animation.natural_freq_hz, 4)} Hz natural, damping ratio "
        f"{format_number(animation.damping_ratio, 3)}), shown at one cycle per {SHOWN_CYCLE_S:g} s ({pace}), "
        "without its decay.",
        f"The shape is scaled to {LARGEST_M * 1000:g} mm at its largest point and drawn "
        f"{animation.exaggeration:g}× its size.",
    ]
    if where:
        parts.append(where)
    return " ".join(parts)


def mode_panel(
    choice_id: str, figure_id: str, caption_id: str, player_id: str, class_name: str, *stores: dcc.Store
) -> html.Div:
    """Where a clicked mode is animated: hidden until a mode is chosen (the choice store, set
    by a click on the modes table, assets/mode_animation.js)."""
    return html.Div(
        className=f"mode-animation {class_name}",
        children=[
            dcc.Store(id=choice_id, data=None),
            dcc.Store(id=player_id, data=None),
            *stores,
            html.P("Click a mode in the table to animate it.", id=caption_id, className="note mode-caption"),
            dcc.Graph(
                id=figure_id,
                figure={"data": [], "layout": {}},
                config={"displaylogo": False, "showSendToCloud": False, "displayModeBar": False},
                style={"display": "none"},
                className="mode-figure",
            ),
        ],
    )


def full_car_mode_panel() -> html.Div:
    return mode_panel(
        ids.MODE_CHOICE,
        ids.MODE_FIGURE,
        ids.MODE_CAPTION,
        ids.MODE_PLAYER,
        "full-mode-animation",
        dcc.Store(id=ids.MODE_DESIGN, data=None),
    )


def quarter_car_mode_panel() -> html.Div:
    return mode_panel(
        ids.QUARTER_MODE_CHOICE,
        ids.QUARTER_MODE_FIGURE,
        ids.QUARTER_MODE_CAPTION,
        ids.QUARTER_MODE_PLAYER,
        "quarter-mode-animation",
    )
