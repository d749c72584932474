"""The full-car tab's layout: controls on the left, read-outs and plots on the right, and the
figures a design and view draw (its callbacks are in callbacks.py and full_car/design_loading.py).
"""

from __future__ import annotations

import dataclasses

from dash import dcc, html

import vehicle_model as vm
from components.full_car.settings import FULL_CAR_PRESETS, PLOT_TABS
from components.full_car.tables import derived_quantities, design_status, full_car_modes_table
from components.modes.animation import full_car_mode_panel
from components.page import ids
from components.page.controls import (
    coupling_bounds,
    frequency_range,
    magnitude_scale,
    parameter_row,
    parameter_rows,
    phase_switch,
    radio,
    slider_bounds,
    slider_step,
)
from components.page.design import Design, View
from components.page.design_results import full_car_results
from components.page.figures import (
    FIGURE_GROUPS,
    Curves,
    bode_figure,
    figure_spec,
    full_car_curves,
    wire_figure,
    without_empty_panels,
)
from components.page.graphs import graph_config

RATE_SPECS = vm.parameter_specs(vm.ModalRates)
VEHICLE_SPECS = vm.parameter_specs(vm.Vehicle)
CONVENTIONAL_SPECS = vm.parameter_specs(vm.ConventionalSuspension)

RATE_SECTIONS = (
    ("Modal stiffness", ("heave_stiffness", "pitch_stiffness", "roll_stiffness", "warp_stiffness")),
    ("Relative damping", ("heave_damping", "pitch_damping", "roll_damping", "warp_damping")),
    ("Absolute (skyhook) damping", ("heave_absolute_damping", "pitch_absolute_damping", "roll_absolute_damping")),
    (
        "Coupling rates",
        ("heave_pitch_stiffness", "roll_warp_stiffness", "heave_pitch_damping", "roll_warp_damping"),
    ),
)


def rate_bounds(rates: vm.ModalRates) -> dict[str, tuple[float, float]]:
    """Slider ranges of the modal rates; coupling ranges follow the rates they couple."""
    values = dataclasses.asdict(rates)
    limits = rates.coupling_limits()
    return {
        spec.name: slider_bounds(
            spec,
            values[spec.name],
            coupling_bounds(limits[spec.name], slider_step(spec)) if spec.name in limits else None,
        )
        for spec in RATE_SPECS
    }


def vehicle_bounds(vehicle: vm.Vehicle) -> dict[str, tuple[float, float]]:
    """Slider ranges of the vehicle parameters; the seat's narrowed to where this car can
    carry it (`Vehicle.seat_limits`), so that no position of its sliders puts the driver
    off the car. Each range holds the current value (a loaded design may lie outside)."""
    values = dataclasses.asdict(vehicle)
    seat = vehicle.seat_limits()

    def reach(spec: vm.ParameterSpec) -> tuple[float, float] | None:
        if spec.name not in seat:
            return None
        low, high = seat[spec.name]
        return max(spec.slider_min, low), min(spec.slider_max, high)

    return {spec.name: slider_bounds(spec, values[spec.name], reach(spec)) for spec in VEHICLE_SPECS}


def _section(title: str, children: list, *, open_: bool = True) -> html.Details:
    return html.Details(className="section", open=open_, children=[html.Summary(title), *children])


def rate_controls(rates: vm.ModalRates) -> list:
    values = dataclasses.asdict(rates)
    bounds = rate_bounds(rates)
    by_name = {spec.name: spec for spec in RATE_SPECS}
    return [
        _section(title, [parameter_row(ids.RATE, by_name[n], values[n], bounds[n]) for n in names])
        for title, names in RATE_SECTIONS
    ]


def conventional_values(design: Design) -> dict[str, float] | None:
    """The conventional suspension equivalent to the design, or None if there is none."""
    passive = dataclasses.replace(
        design.rates, heave_absolute_damping=0.0, pitch_absolute_damping=0.0, roll_absolute_damping=0.0
    ).to_suspension()
    try:
        conventional = passive.to_conventional(design.vehicle)
    except ValueError:
        return None
    return {name: float(f"{value:.6g}") for name, value in dataclasses.asdict(conventional).items()}


def conventional_controls(design: Design) -> html.Details:
    values = conventional_values(design) or dataclasses.asdict(
        vm.presets["sedan"].suspension.to_conventional(vm.presets["sedan"].vehicle)
    )
    return _section(
        "Conventional suspension (sets the modal rates)",
        [
            html.P(
                "Wheel rates, anti-roll bars and dampers per wheel: moving one sets the modal stiffness, "
                "damping and coupling rates above (absolute damping is kept).",
                className="note",
            ),
            *parameter_rows(ids.CONVENTIONAL, CONVENTIONAL_SPECS, values, tuple(values)),
            html.Div(id=ids.CONVENTIONAL_EQUIVALENT, className="note"),
        ],
        open_=False,
    )


def vehicle_controls(vehicle: vm.Vehicle) -> html.Details:
    values, bounds = dataclasses.asdict(vehicle), vehicle_bounds(vehicle)
    rows = [parameter_row(ids.VEHICLE, spec, values[spec.name], bounds[spec.name]) for spec in VEHICLE_SPECS]
    return _section("Vehicle", rows, open_=False)


def view_controls(view: View) -> html.Div:
    return html.Div(
        className="view-controls",
        children=[
            html.Div(
                [
                    html.Span("Road input", className="control-label"),
                    radio(ids.INPUT_MODE, [(m, m) for m in vm.MODAL_NAMES], view.input_mode),
                ]
            ),
            magnitude_scale(ids.SCALE, view),
            phase_switch(ids.SHOW_PHASE, view),
            html.Div(
                [
                    html.Span("Tire load", className="control-label"),
                    radio(ids.TIRE_LOAD_UNIT, [("N", "N"), ("fraction", "/ static")], view.tire_load_unit),
                ]
            ),
            frequency_range(ids.FREQ_RANGE, view),
        ],
    )


def design_curves(design: Design, view: View) -> Curves:
    """A design's curves over the view's band (cached with its results)."""
    return full_car_curves(full_car_results(design, view.f_min_hz, view.f_max_hz))


def comparison_curves(view: View, baseline: Design | None = None, overlays: tuple[str, ...] = ()) -> list[Curves]:
    """The curves drawn beside the current design's: the baseline's, then each overlay's."""
    designs = ([baseline] if baseline else []) + [Design.from_preset(FULL_CAR_PRESETS[name]) for name in overlays]
    return [design_curves(design, view) for design in designs]


def full_car_figures(
    design: Design,
    view: View,
    baseline: Design | None = None,
    overlays: tuple[str, ...] = (),
    *,
    leave_out_empty: bool = False,
) -> dict:
    """The Bode figures by group; with `leave_out_empty` (slides) without the panels every
    design drawn leaves exactly zero, and without a figure that has none left."""
    current = design_curves(design, view)
    others = comparison_curves(view, baseline, overlays)
    base = others[0] if baseline else None
    extra = tuple(zip(overlays, others[1:] if baseline else others, strict=True))
    specs = {group: figure_spec(group, view) for group in FIGURE_GROUPS}
    if leave_out_empty:
        specs = {group: without_empty_panels(spec, [current, *others]) for group, spec in specs.items()}
    return {group: bode_figure(spec, view, current, base, extra) for group, spec in specs.items() if spec is not None}


def plot_tabs(figures: dict) -> dcc.Tabs:
    return dcc.Tabs(
        id=ids.PLOT_TABS,
        value=PLOT_TABS[0][0],
        className="plot-tabs",
        children=[
            dcc.Tab(
                id=ids.plot_tab(value),
                label=label,
                value=value,
                className="plot-tab",
                selected_className="plot-tab--selected",
                children=html.Div(
                    className="figure-grid",
                    children=[
                        dcc.Graph(
                            id=ids.figure(group),
                            figure=wire_figure(figures[group]),
                            config=graph_config(group),
                            animate=False,  # the page draws a slider's move itself (live.PAGE_ANIMATION)
                            className=f"figure figure-{group}",
                        )
                        for group in groups
                    ],
                ),
            )
            for value, label, groups in PLOT_TABS
        ],
    )


def full_car_tab(design: Design, view: View) -> html.Div:
    results = full_car_results(design, view.f_min_hz, view.f_max_hz)
    figures = full_car_figures(design, view)
    status, status_class = design_status(results.stability)
    return html.Div(
        className="workspace",
        children=[
            html.Aside(
                className="controls",
                children=[
                    *rate_controls(design.rates),
                    conventional_controls(design),
                    vehicle_controls(design.vehicle),
                ],
            ),
            html.Main(
                className="plots",
                children=[
                    view_controls(view),
                    html.Div(status, id=ids.DESIGN_STATUS, className=status_class),
                    html.Div(id=ids.DERIVED, children=derived_quantities(results)),
                    html.Div(id=ids.BASELINE_SUMMARY, className="baseline-summary"),
                    plot_tabs(figures),
                    html.H3("Natural modes"),
                    html.Div(id=ids.MODES_TABLE, children=full_car_modes_table(results)),
                    full_car_mode_panel(),
                ],
            ),
        ],
    )
