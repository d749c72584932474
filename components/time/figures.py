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
from components.page.car_picture import CarMotion, car_layout, car_traces, exaggeration_for, largest_displacement_m
from components.page.figures import BASELINE_DASH, bottom_legend, legend_key
from components.page.theme import COLORS, TEMPLATE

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
RANGE_MARGIN = 0.04
"""Room beyond the curves' largest excursion in an axis range, as a share of it."""
HOLD_SHARE = 0.35
"""A range drawn is kept for new curves that reach at least this share of it (steady_range)."""
NOT_PHYSICAL_FILL = "rgba(209, 73, 91, 0.07)"
"""Of each run that lifts off, over the grid: two such runs shade twice."""
NOT_PHYSICAL_NAME = "not physical past here"
CHEAP_AXIS = {"automargin": True, "ticklabeloverflow": "allow", "type": "linear"}
"""Every axis: room for its labels, and no hiding of labels past the figure's edge (none
are, with automargin), which measures every label of every axis at each redraw."""


def _finished(axis: dict) -> dict:
    """An axis as sent: `CHEAP_AXIS`, and with a range, autorange off as Plotly writes it when it
    sets that range itself (a patched range is set by Plotly.relayout, and dcc.Graph copies an
    axis Plotly changed back into the figure, redrawing it once more)."""
    return {**axis, **CHEAP_AXIS, **({"autorange": False} if "range" in axis else {})}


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


def drawn_roles(runs: Runs, pending: tuple[str, ...] = ()) -> list[str]:
    """The runs a figure draws, in `RUN_LABELS` order: those of `runs` and those on their way."""
    return [role for role in RUN_LABELS if role in runs or role in pending]


def steady_range(arrays, centre: float = 0.0, least: float = 0.0, held: list | None = None) -> list[float]:
    """[centre - R, centre + R], R the first of 1, 2, 3 or 5 times a power of ten that holds the
    largest |value - centre| of `arrays` (and `least`) with a little room; or the range `held`
    (the one drawn) while it is about the same centre, still holds them and they reach at least
    `HOLD_SHARE` of it. So a design change mostly leaves the axes as drawn: a person sees the
    curves move, and only the traces are redrawn (time/figure_patches.py)."""
    reach = max([float(np.max(np.abs(np.asarray(a) - centre))) for a in arrays if np.size(a)] + [least])
    reach *= 1 + RANGE_MARGIN
    if not reach > 0 or not math.isfinite(reach):
        reach = 1.0  # nothing moves: a unit range around the line
    if held is not None:
        half = (held[1] - held[0]) / 2
        if math.isclose((held[0] + held[1]) / 2, centre, abs_tol=1e-9 * half) and HOLD_SHARE * half <= reach <= half:
            return [float(held[0]), float(held[1])]
    decade = 10 ** math.floor(math.log10(reach))
    step = min(s * decade for s in (1, 2, 3, 5, 10) if s * decade >= reach * (1 - 1e-12))
    return [centre - step, centre + step]


def time_figure(
    name: str,
    runs: Runs,
    rattle_space_m: tuple[float, ...] | None = None,
    pending: tuple[str, ...] = (),
    held: dict[str, list[float]] | None = None,
) -> dict:
    """Figure `name` of `TIME_FIGURES` with every run of `runs` (current solid, baseline
    dashed, semi-active dotted, each channel in its colour), a time cursor per x axis, and for
    the tire loads the static load and zero marked and, shaded, where each run stops being
    physical (a tire would need a negative load). A run of `pending` (on its way) has its
    traces in place with no numbers yet, so that its arrival patches them in. `held`: the axis
    ranges drawn, kept where they still suit (`steady_range`)."""
    held = held or {}
    title, columns, panels = TIME_FIGURES[name]
    cells = _grid(len(panels), columns)
    data, shapes, annotations, layout = [], [], [], {}
    first = runs["current"]
    stride = plot_stride(first.time_s.size)
    rows = math.ceil(len(panels) / columns)
    peaks = [
        max(float(np.max(np.abs(channel(r, c)))) * f for r in runs.values() for c, _l, f in p.lines) for p in panels
    ]
    roles = drawn_roles(runs, pending)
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
        drawn = [channel(r, c) * f for r in runs.values() for c, _l, f in panel.lines]
        kept = held.get(f"yaxis{axis}")
        if name == "tires":  # about the static load, zero (lift-off) always in view
            static = first.static_tire_load[k]
            layout[f"yaxis{axis}"]["range"] = steady_range(drawn, static, least=static, held=kept)
        elif peaks[k] < ROUND_OFF * max(peaks):
            # Round-off of a motion the event does not excite (roll on a bump under both sides):
            # drawn on the scale of the figure's largest, where it is the flat line it is.
            layout[f"yaxis{axis}"]["range"] = steady_range([], least=ROUND_OFF_RANGE * max(peaks), held=kept)
        else:
            layout[f"yaxis{axis}"]["range"] = steady_range(drawn, held=kept)
        annotations.append(_panel_title(panel.title, x_domain, y_domain))
        # Uniform samples: x0 and dx say the times (half the JSON of an x array per trace).
        time = {"x0": float(first.time_s[0]), "dx": float(first.time_s[stride] - first.time_s[0])}
        if name == "tires":  # under the curves
            low, high = layout[f"yaxis{axis}"]["range"]
            data += [_not_physical(lifted.get(role), float(first.time_s[-1]), low, high, axis) for role in roles]
        for role in roles:
            response = runs.get(role)
            for j, (name_, label, factor) in enumerate(panel.lines):
                several = len(panel.lines) > 1
                data.append(
                    {
                        "type": "scatter",
                        "mode": "lines",
                        **time,
                        "y": _values(channel(response, name_) if response is not None else (), factor, stride),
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
        if name == "travel" and rattle_space_m is not None:
            shapes += [_hline(sign * rattle_space_m[k] * 1e3, axis) for sign in (1, -1)]
            annotations.append(_line_note("rattle space", rattle_space_m[k] * 1e3, axis))
    data += [legend_key(RUN_LABELS[role], RUN_STYLES[role], group=role) for role in roles]
    if name == "tires" and lifted:
        title += "<br><sub>Shaded: not physical past here (a tire would need a negative load; see the table)</sub>"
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
            **{key: _finished(axis_layout) for key, axis_layout in layout.items()},
            "xaxis": _finished({**layout["xaxis"], "range": [float(first.time_s[0]), float(first.time_s[-1])]}),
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


def _not_physical(start_s: float | None, end_s: float, low: float, high: float, axis: str) -> dict:
    """The shade past `start_s` (None: a run that stays physical, no shade) over the axis's y
    range: a trace, not a shape, so that a new design's lift-off moves it in a patch."""
    x = [] if start_s is None else [start_s, end_s, end_s, start_s, start_s]
    y = [] if start_s is None else [low, low, high, high, low]
    return {
        "type": "scatter",
        "mode": "lines",
        "x": x,
        "y": y,
        "fill": "toself",
        "fillcolor": NOT_PHYSICAL_FILL,
        "line": {"width": 0},
        "name": NOT_PHYSICAL_NAME,
        "showlegend": False,
        "hoverinfo": "skip",
        "xaxis": f"x{axis}",
        "yaxis": f"y{axis}",
    }


AXLES = (("Front axle", (1, 2)), ("Rear axle", (3, 4)))


def force_velocity_figure(
    semi: vm.TimeResponse | None, pending: bool = False, held: dict[str, list[float]] | None = None
) -> dict:
    """Per axle, the semi-active damper's force against its compression rate, beside the
    skyhook force asked for (`actuator_demand_i`): where the two part, a damper that can only
    dissipate cannot follow the law. An empty figure that says why without a semi-active run;
    with one `pending` (on its way), its traces in place with no numbers yet. `held` as for
    `time_figure`."""
    held = held or {}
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
        }
        layout[f"yaxis{axis}"] = {
            "domain": list(y_domain),
            "anchor": f"x{axis}",
            "title": {"text": "force [N]"},
        }
        layout.setdefault("annotations", []).append(_panel_title(title, x_domain, y_domain))
        if semi is None and not pending:
            continue
        stride = 1 if semi is None else plot_stride(semi.time_s.size)
        if semi is not None:
            rates = [semi[f"susp_rate_{c}"] for c in corners]
            forces = [semi[f"{stem}_{c}"] for stem in ("actuator_demand", "actuator_force") for c in corners]
            layout[f"xaxis{axis}"]["range"] = steady_range(rates, held=held.get(f"xaxis{axis}"))
            layout[f"yaxis{axis}"]["range"] = steady_range(forces, held=held.get(f"yaxis{axis}"))
        else:  # ranges to come with the numbers: a patch sets them (time/figure_patches.py)
            layout[f"xaxis{axis}"]["range"] = layout[f"yaxis{axis}"]["range"] = [-1.0, 1.0]
        for j, corner in enumerate(corners):
            rate = _values(semi[f"susp_rate_{corner}"] if semi is not None else (), 1.0, stride)
            for stem, what, style in (
                ("actuator_demand", "asked for (skyhook law)", {"dash": "dot"}),
                ("actuator_force", "given by the damper", {}),
            ):
                data.append(
                    {
                        "type": "scatter",
                        "mode": "lines",
                        "x": rate,
                        "y": _values(semi[f"{stem}_{corner}"] if semi is not None else (), 1.0, stride),
                        "name": f"{_corner(corner)}: {what}",
                        "line": {"color": COLORS[2 * (stem == "actuator_force") + j], "width": 1.3, **style},
                        "xaxis": f"x{axis}",
                        "yaxis": f"y{axis}",
                        "hovertemplate": f"{_corner(corner)} {what}<br>%{{x:.3f}} m/s<br>%{{y:.4g}} N<extra></extra>",
                    }
                )
    if semi is None and not pending:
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
    axes = {key: _finished(value) for key, value in layout.items() if key.startswith(("xaxis", "yaxis"))}
    return {"data": data, "layout": {**layout, **axes}}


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
    ys = _frame_ys(vehicle, motion, factor)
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


def _frame_ys(vehicle: vm.Vehicle, motion: CarMotion, factor: float) -> np.ndarray:
    """Every trace's y at every frame of `motion`, one row per frame. car_picture draws each
    point at its height at rest plus an exaggerated displacement, so a frame is the picture at
    rest plus its 11 displacements (body heave, pitch, roll, four wheels, four road heights) times
    the picture of each alone: 12 pictures drawn in Python, not one per frame."""
    moves = np.column_stack(
        [motion.body_heave_m, motion.body_pitch_rad, motion.body_roll_rad, motion.wheel_m, motion.road_m]
    )
    units = np.vstack([np.zeros(moves.shape[1]), np.eye(moves.shape[1])])
    alone = CarMotion(units[:, 0], units[:, 1], units[:, 2], units[:, 3:7], units[:, 7:11])
    pictures = np.array(
        [np.concatenate([t["y"] for t in car_traces(vehicle, alone, k, factor)]) for k in range(alone.n_frames)]
    )
    return pictures[0] + moves @ (pictures[1:] - pictures[0])


def frame_ys(frames: dict, frame: int) -> list[np.ndarray]:
    """The y of each trace of the picture at `frame`, as `car_frames` packs them."""
    flat = typed_values(frames["y"]).reshape(len(frames["time_s"]), -1)[frame]
    return np.split(flat, np.cumsum(frames["points"])[:-1])
