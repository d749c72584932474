"""The time-response tab's figures, as plain dicts (fast to build and to send): the body,
the driver, the tire loads, the suspension travel, the actuator, the semi-active dampers'
force against velocity, and the car picture's frames. No physics here: each number drawn is
a sample of a `vm.TimeResponse`.

Every time plot carries a vertical "time cursor" shape per x axis, which the page's player
(assets/time_player.js) moves in step with the car picture.
"""

from __future__ import annotations

import base64
import math
from dataclasses import dataclass

import numpy as np

import vehicle_model as vm

from .car_picture import CarMotion, car_layout, car_traces, exaggeration_for, largest_displacement_m
from .figures import BASELINE_DASH, bottom_legend, legend_key
from .theme import COLORS, TEMPLATE

RUN_LABELS = {"current": "current design", "baseline": "baseline", "semi": "semi-active variant"}
"""The tab's runs, in the order they are drawn and tabled."""
RUN_STYLES = {"current": {}, "baseline": {"dash": BASELINE_DASH}, "semi": {"dash": "dot"}}
RUN_SUFFIX = {"current": "", "baseline": " (baseline)", "semi": " (semi-active)"}
CURSOR_NAME = "time cursor"
MAX_PLOT_POINTS = 3000
"""Most samples drawn per trace; a longer record is drawn at every k-th sample (said on the page)."""
FRAME_RATE_HZ = 25.0
MAX_FRAMES = 750
"""The car picture's frames: 25 per simulated second, at most 750 (a long record gets fewer)."""
ROUND_OFF = 1e-9
"""A panel whose largest value is below this share of its figure's largest is round-off."""
ROUND_OFF_RANGE = 1e-3
NOT_PHYSICAL_FILL = "rgba(209, 73, 91, 0.10)"
CHEAP_AXIS = {"automargin": True, "ticklabeloverflow": "allow"}
"""Every axis: room for its labels, and no hiding of labels past the figure's edge (none
are, with automargin), which measures every label of every axis at each redraw."""

Runs = dict[str, vm.TimeResponse]
TEMPLATE_JSON = TEMPLATE.to_plotly_json()


def plot_stride(n_samples: int) -> int:
    """Every how many samples a trace is drawn, so that at most `MAX_PLOT_POINTS` are."""
    return max(1, math.ceil(n_samples / MAX_PLOT_POINTS))


def _values(values: np.ndarray, factor: float, stride: int) -> dict:
    """Every `stride`-th sample times `factor`, as a Plotly typed array (float32, base64):
    a fifth of the JSON of a list of numbers, and parsed by the browser in one go."""
    samples = (np.asarray(values, dtype=float)[::stride] * factor).astype("<f4")
    return {"dtype": "f4", "bdata": base64.b64encode(samples.tobytes()).decode("ascii")}


def typed_values(array: dict | list) -> np.ndarray:
    """The numbers of a trace's x or y as `_values` writes them (or a plain list)."""
    if isinstance(array, dict):
        return np.frombuffer(base64.b64decode(array["bdata"]), dtype=np.dtype(array["dtype"]).newbyteorder("<"))
    return np.asarray(array, dtype=float)


@dataclass(frozen=True)
class Panel:
    """One subplot: its title, y-axis title, and (channel, label, factor to the unit shown) lines."""

    title: str
    y_title: str
    lines: tuple[tuple[str, str, float], ...]


CORNERS = tuple(range(1, 5))


def _corner(i: int) -> str:
    return f"{i} {vm.CORNER_NAMES[i - 1]}"


TIME_FIGURES: dict[str, tuple[str, int, tuple[Panel, ...]]] = {
    "motion": (
        "Body motion",
        1,
        (
            Panel("Heave", "heave [mm, down +]", (("body_heave", "heave", 1e3),)),
            Panel("Pitch", "pitch [mrad, nose up +]", (("body_pitch", "pitch", 1e3),)),
            Panel("Roll", "roll [mrad, right down +]", (("body_roll", "roll", 1e3),)),
        ),
    ),
    "driver": (
        "Driver vertical acceleration",
        1,
        (
            Panel("Unweighted", "a [m/s²]", (("driver_accel", "unweighted", 1.0),)),
            Panel("ISO 2631-1 W_k weighted", "a_w [m/s²]", (("driver_accel_weighted", "W_k weighted", 1.0),)),
        ),
    ),
    "tires": (
        "Tire loads (static + dynamic)",
        2,
        tuple(
            Panel(f"Tire {_corner(i)}", "load [N]", ((f"total_tire_load_{i}", f"tire {_corner(i)}", 1.0),))
            for i in CORNERS
        ),
    ),
    "travel": (
        "Suspension travel (compression +)",
        2,
        tuple(
            Panel(f"Corner {_corner(i)}", "travel [mm]", ((f"susp_compression_{i}", f"corner {_corner(i)}", 1e3),))
            for i in CORNERS
        ),
    ),
    "actuator": (
        "Actuator force and power",
        1,
        (
            Panel(
                "Force (compression +)", "force [N]", tuple((f"actuator_force_{i}", _corner(i), 1.0) for i in CORNERS)
            ),
            Panel("Power (supplied +)", "power [W]", tuple((f"actuator_power_{i}", _corner(i), 1.0) for i in CORNERS)),
        ),
    ),
}
"""Each time figure: (title, columns of its grid, panels)."""


def channel(response: vm.TimeResponse, name: str) -> np.ndarray:
    """A channel of the response, or the total tire load `total_tire_load_i` the tire plots show."""
    if name.startswith("total_tire_load_"):
        return response.total_tire_load(int(name[-1]))
    return response[name]


def _axis(k: int) -> str:
    return "" if k == 0 else str(k + 1)


def _grid(n_panels: int, columns: int, gap: float = 0.09) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    """(x domain, y domain) of each panel of a grid filled row by row, top first."""
    rows = math.ceil(n_panels / columns)
    height = (1 - gap * (rows - 1)) / rows
    width = (1 - 0.08 * (columns - 1)) / columns
    cells = []
    for k in range(n_panels):
        row, col = divmod(k, columns)
        top = 1 - row * (height + gap)
        cells.append(((col * (width + 0.08), col * (width + 0.08) + width), (top - height, top)))
    return cells


def time_figure(name: str, runs: Runs, rattle_space_m: tuple[float, ...] | None = None) -> dict:
    """Figure `name` of `TIME_FIGURES` with every run of `runs` (current solid, baseline
    dashed, semi-active dotted, each channel in its colour), a time cursor per x axis, and for
    the tire loads the static load and zero marked and, shaded, where each run stops being
    physical (a tire would need a negative load)."""
    title, columns, panels = TIME_FIGURES[name]
    cells = _grid(len(panels), columns)
    data, shapes, annotations, layout = [], [], [], {}
    first = runs["current"]
    stride = plot_stride(first.time_s.size)
    rows = math.ceil(len(panels) / columns)
    peaks = [
        max(float(np.max(np.abs(channel(r, c)))) * f for r in runs.values() for c, _l, f in p.lines) for p in panels
    ]
    lifted = {role: r.physical_until_s for role, r in runs.items() if r.physical_until_s is not None}
    for k, (panel, (x_domain, y_domain)) in enumerate(zip(panels, cells, strict=True)):
        axis = _axis(k)
        bottom = k // columns == rows - 1
        layout[f"xaxis{axis}"] = {
            "domain": list(x_domain),
            "anchor": f"y{axis}",
            "title": {"text": "time [s]" if bottom else ""},
            "matches": "x" if k else None,
            "showticklabels": bottom,
        }
        layout[f"yaxis{axis}"] = {"domain": list(y_domain), "anchor": f"x{axis}", "title": {"text": panel.y_title}}
        if name != "tires" and peaks[k] < ROUND_OFF * max(peaks):
            # Round-off of a motion the event does not excite (roll on a bump under both sides):
            # drawn on the scale of the figure's largest, where it is the flat line it is.
            reach = ROUND_OFF_RANGE * max(peaks)
            layout[f"yaxis{axis}"]["range"] = [-reach, reach]
        annotations.append(_panel_title(panel.title, x_domain, y_domain))
        for role, response in runs.items():
            # Uniform samples: x0 and dx say the times (half the JSON of an x array per trace).
            time = {"x0": float(response.time_s[0]), "dx": float(response.time_s[stride] - response.time_s[0])}
            for j, (name_, label, factor) in enumerate(panel.lines):
                several = len(panel.lines) > 1
                data.append(
                    {
                        "type": "scatter",
                        "mode": "lines",
                        **time,
                        "y": _values(channel(response, name_), factor, stride),
                        "name": label,
                        "legendgroup": role,
                        # The legend says the runs' line styles, and the corners' colours where
                        # one panel has several.
                        "showlegend": several and k == 0 and role == "current",
                        "line": {
                            "color": COLORS[(j if several else k) % len(COLORS)],
                            "width": 1.6,
                            **RUN_STYLES[role],
                        },
                        "xaxis": f"x{axis}",
                        "yaxis": f"y{axis}",
                        "hovertemplate": f"{label}{RUN_SUFFIX[role]}<br>%{{x:.3f}} s<br>%{{y:.4g}}<extra></extra>",
                    }
                )
        shapes.append(_cursor(axis))
        if name == "tires":
            static = first.static_tire_load[k]
            for level, text in ((static, "static load"), (0.0, "zero: the tire would lift off below")):
                shapes.append(_hline(level, axis))
                annotations.append(_line_note(text, level, axis))
            shapes += [_not_physical(until, float(first.time_s[-1]), axis) for until in lifted.values()]
        if name == "travel" and rattle_space_m is not None:
            shapes += [_hline(sign * rattle_space_m[k] * 1e3, axis) for sign in (1, -1)]
            annotations.append(_line_note("rattle space", rattle_space_m[k] * 1e3, axis))
    data += [legend_key(RUN_LABELS[role], RUN_STYLES[role], group=role) for role in runs]
    if name == "tires" and lifted:
        where = ", ".join(f"{RUN_LABELS[role]} from {until:.3f} s" for role, until in lifted.items())
        title += f"<br><sub>Shaded: not physical past here (a tire would need a negative load): {where}</sub>"
    return {
        "data": data,
        "layout": {
            "template": TEMPLATE_JSON,
            "title": {"text": title, "x": 0.01},
            "height": 190 * rows + 150 if rows > 1 else 150 * len(panels) + 140,
            "margin": {"l": 64, "r": 16, "t": 84 if "<sub>" in title else 64, "b": 8},
            "legend": bottom_legend(),
            "shapes": shapes,
            "annotations": annotations,
            "hovermode": "x",
            "uirevision": f"time-{name}",
            **{key: {**axis_layout, **CHEAP_AXIS} for key, axis_layout in layout.items()},
        },
    }


def _panel_title(text: str, x_domain, y_domain) -> dict:
    return {
        "text": f"<b>{text}</b>",
        "x": x_domain[0],
        "y": y_domain[1],
        "xref": "paper",
        "yref": "paper",
        "xanchor": "left",
        "yanchor": "bottom",
        "showarrow": False,
        "font": {"size": 11},
    }


def _cursor(axis: str) -> dict:
    return {
        "type": "line",
        "name": CURSOR_NAME,
        "xref": f"x{axis}",
        "yref": f"y{axis} domain",
        "x0": 0,
        "x1": 0,
        "y0": 0,
        "y1": 1,
        "line": {"color": "#5d6675", "width": 1.5},
    }


def _hline(level: float, axis: str) -> dict:
    return {
        "type": "line",
        "xref": f"x{axis} domain",
        "yref": f"y{axis}",
        "x0": 0,
        "x1": 1,
        "y0": level,
        "y1": level,
        "line": {"color": "#9aa3b2", "width": 1, "dash": "dot"},
    }


def _line_note(text: str, level: float, axis: str) -> dict:
    return {
        "text": text,
        "x": 1,
        "xref": f"x{axis} domain",
        "y": level,
        "yref": f"y{axis}",
        "xanchor": "right",
        "yanchor": "bottom",
        "showarrow": False,
        "font": {"size": 9, "color": "#7a8190"},
    }


def _not_physical(start_s: float, end_s: float, axis: str) -> dict:
    return {
        "type": "rect",
        "xref": f"x{axis}",
        "yref": f"y{axis} domain",
        "x0": start_s,
        "x1": end_s,
        "y0": 0,
        "y1": 1,
        "fillcolor": NOT_PHYSICAL_FILL,
        "line": {"width": 0},
        "layer": "below",
    }


AXLES = (("Front axle", (1, 2)), ("Rear axle", (3, 4)))


def force_velocity_figure(semi: vm.TimeResponse | None) -> dict:
    """Per axle, the semi-active damper's force against its compression rate, beside the
    skyhook force asked for (`actuator_demand_i`): where the two part, a damper that can only
    dissipate cannot follow the law. An empty figure that says why without a semi-active run."""
    layout: dict = {
        "template": TEMPLATE_JSON,
        "title": {"text": "Semi-active dampers: force against compression rate", "x": 0.01},
        "height": 460,
        "margin": {"l": 64, "r": 16, "t": 56, "b": 8},
        "legend": bottom_legend(),
        "uirevision": "time-force-velocity",
    }
    data = []
    cells = _grid(2, 2)
    for k, ((title, corners), (x_domain, y_domain)) in enumerate(zip(AXLES, cells, strict=True)):
        axis = _axis(k)
        layout[f"xaxis{axis}"] = {
            "domain": list(x_domain),
            "anchor": f"y{axis}",
            "title": {"text": "compression rate [m/s]"},
            **CHEAP_AXIS,
        }
        layout[f"yaxis{axis}"] = {
            "domain": list(y_domain),
            "anchor": f"x{axis}",
            "title": {"text": "force [N]"},
            **CHEAP_AXIS,
        }
        layout.setdefault("annotations", []).append(_panel_title(title, x_domain, y_domain))
        if semi is None:
            continue
        stride = plot_stride(semi.time_s.size)
        for j, corner in enumerate(corners):
            rate = _values(semi[f"susp_rate_{corner}"], 1.0, stride)
            for stem, what, style in (
                ("actuator_demand", "asked for (skyhook law)", {"dash": "dot"}),
                ("actuator_force", "given by the damper", {}),
            ):
                data.append(
                    {
                        "type": "scatter",
                        "mode": "lines",
                        "x": rate,
                        "y": _values(semi[f"{stem}_{corner}"], 1.0, stride),
                        "name": f"{_corner(corner)}: {what}",
                        "line": {"color": COLORS[2 * (stem == "actuator_force") + j], "width": 1.3, **style},
                        "xaxis": f"x{axis}",
                        "yaxis": f"y{axis}",
                        "hovertemplate": f"{_corner(corner)} {what}<br>%{{x:.3f}} m/s<br>%{{y:.4g}} N<extra></extra>",
                    }
                )
    if semi is None:
        layout["annotations"].append(
            {
                "text": "No semi-active variant: switch it on to see its dampers.",
                "x": 0.5,
                "y": 0.5,
                "xref": "paper",
                "yref": "paper",
                "showarrow": False,
            }
        )
    return {"data": data, "layout": layout}


def car_motion(vehicle: vm.Vehicle, response: vm.TimeResponse, frames: np.ndarray | None = None) -> CarMotion:
    """The body, wheels and road of `response` at the samples `frames` (all by default): the
    wheel displacement is zu = zb - zs, zb = J (H, P, R) (conventions: zs = zb - zu)."""
    index = np.arange(response.time_s.size) if frames is None else frames
    body = np.column_stack([response["body_heave"], response["body_pitch"], response["body_roll"]])[index]
    zb = body @ vm.body_corner_jacobian(vehicle).T
    zs = np.column_stack([response[f"susp_compression_{i}"] for i in CORNERS])[index]
    road = np.column_stack([response[f"road_{i}"] for i in CORNERS])[index]
    return CarMotion(body[:, 0], body[:, 1], body[:, 2], zb - zs, road)


def frame_samples(response: vm.TimeResponse) -> np.ndarray:
    """The samples the car picture shows: `FRAME_RATE_HZ` of them per second (fewer for a
    long record, at most `MAX_FRAMES`), the last sample last."""
    duration = float(response.time_s[-1])
    count = min(MAX_FRAMES, math.floor(duration * FRAME_RATE_HZ) + 1)
    return np.unique(np.round(np.linspace(0, response.time_s.size - 1, count)).astype(int))


def car_frames(vehicle: vm.Vehicle, response: vm.TimeResponse, role: str, exaggeration: float | None = None) -> dict:
    """What the player needs for the picture: its figure at t = 0, the frames' times, and every
    trace's y at every frame as one typed array (`y`: frame after frame, trace after trace,
    `points` numbers per trace; the traces' x never change: car_picture draws the same shapes at
    the same places, moved up and down). `exaggeration` None: `exaggeration_for` the motion."""
    samples = frame_samples(response)
    motion = car_motion(vehicle, response, samples)
    factor = exaggeration if exaggeration is not None else exaggeration_for(largest_displacement_m(vehicle, motion))
    first = car_traces(vehicle, motion, 0, factor)
    ys = np.array(
        [np.concatenate([t["y"] for t in car_traces(vehicle, motion, k, factor)]) for k in range(motion.n_frames)]
    )
    layout = car_layout(vehicle, factor, f"The {RUN_LABELS[role]} on the road")
    layout.update(template=TEMPLATE_JSON, height=330, uirevision="time-car")
    return {
        "figure": {"data": first, "layout": layout},
        "time_s": [float(t) for t in response.time_s[samples]],
        "y": _values(ys.ravel(), 1.0, 1),
        "points": [len(trace["y"]) for trace in first],
        "exaggeration": factor,
        "role": role,
    }


def frame_ys(frames: dict, frame: int) -> list[np.ndarray]:
    """The y of each trace of the picture at `frame`, as `car_frames` packs them."""
    flat = typed_values(frames["y"]).reshape(len(frames["time_s"]), -1)[frame]
    return np.split(flat, np.cumsum(frames["points"])[:-1])
