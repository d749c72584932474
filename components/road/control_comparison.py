"""The road tab's active / semi-active / passive comparison of the current design.

All three columns come from one simulated drive each over the same realization of the road
(`vm.simulated_ride_metrics`, its default realization), so they differ only by the suspension:

- active: the current design as it is (its absolute, skyhook damping is an actuator force);
- semi-active: the same design with the actuator replaced by a continuously variable damper
  following the clipped skyhook law between the limits of `SEMI_ACTIVE` (`vm.SemiActive`);
- passive: the same design with its absolute damping removed (springs and relative dampers
  only).

The semi-active damper is nonlinear, so the frequency domain cannot give it; the three drives
take about a second and a half (`DRIVE_RECORD_S`), which is why the page runs the comparison as
a background callback whose results are kept on disk per design and road
(`road_callbacks.update_control_comparison`, `background.MEMO_MANAGER`).
"""

from __future__ import annotations

import dataclasses
import functools
import time

from dash import html

import vehicle_model as vm
from components.page.design import Design
from components.page.formatting import format_number

SEMI_ACTIVE = vm.SemiActive(law="clipped_skyhook")
"""The semi-active damper of the comparison: the library's default limits, stated on screen."""
DRIVE_RECORD_S = 20.0
DRIVE_SETTLE_S = 5.0
DRIVE_SAMPLE_RATE_HZ = 500.0
CACHE_SIZE = 16


def passive_part(rates: vm.ModalRates) -> vm.ModalRates:
    """`rates` with every absolute (skyhook) damping rate at zero: the design without actuator."""
    return dataclasses.replace(
        rates, **{f.name: 0.0 for f in dataclasses.fields(rates) if f.name.endswith("_absolute_damping")}
    )


@dataclasses.dataclass(frozen=True)
class ControlComparison:
    """The three drives of one design on one road, and the wall time they took [s]."""

    active: vm.SimulatedRideMetrics
    semi_active: vm.SimulatedRideMetrics
    passive: vm.SimulatedRideMetrics
    elapsed_s: float

    @property
    def comfort_gain_kept(self) -> float | None:
        """The share of the active design's comfort gain over passive that semi-active keeps
        (1: all of it, < 0: worse than passive); None if the active design gains nothing."""
        gain = self.passive.weighted_accel_rms - self.active.weighted_accel_rms
        if not gain > 1e-9 * self.passive.weighted_accel_rms:
            return None
        return (self.passive.weighted_accel_rms - self.semi_active.weighted_accel_rms) / gain


@functools.lru_cache(maxsize=CACHE_SIZE)
def control_comparison(design: Design, road: vm.Road) -> ControlComparison:
    """Drive the design over `road` as it is, semi-active and passive (raises
    `vm.UnstableDesignError` or `ValueError` as `simulate` does)."""
    started = time.perf_counter()

    def drive(suspension: vm.Suspension, control: object = None) -> vm.SimulatedRideMetrics:
        return vm.simulated_ride_metrics(
            design.vehicle, suspension, road, control=control, record_s=DRIVE_RECORD_S, settle_s=DRIVE_SETTLE_S,
            sample_rate_hz=DRIVE_SAMPLE_RATE_HZ,
        )  # fmt: skip

    active = drive(design.suspension)
    semi = drive(design.suspension, SEMI_ACTIVE)
    passive = drive(passive_part(design.rates).to_suspension())
    return ControlComparison(active, semi, passive, time.perf_counter() - started)


ROWS = (
    ("W_k weighted driver acceleration a_w", "m/s²", 1.0, lambda m: m.weighted_accel_rms),
    ("Worst dynamic load coefficient", "", 1.0, lambda m: max(m.dynamic_load_coefficient)),
    ("Worst suspension travel", "mm", 1e3, lambda m: max(m.suspension_travel_rms)),
    ("Worst actuator / damper force", "N", 1.0, lambda m: max(m.actuator_force_rms)),
    ("Mean actuator power, all four", "W", 1.0, lambda m: m.actuator_power_total_mean),
)
"""(label, unit shown, factor to it, reader of `SimulatedRideMetrics`): the comparison's rows."""


def semi_active_note() -> str:
    s = SEMI_ACTIVE
    return (
        f"Semi-active: the actuator replaced by a variable damper beside the passive one, clipped skyhook, "
        f"{format_number(s.min_damping_front)} to {format_number(s.max_damping_front)} N s/m front, "
        f"{format_number(s.min_damping_rear)} to {format_number(s.max_damping_rear)} N s/m rear. "
        "Passive: the same design with its absolute damping removed. "
    )


def comparison_table(comparison: ControlComparison) -> html.Div:
    """The comparison as a scorecard table, with what each column is and how it was computed."""
    columns = (comparison.active, comparison.semi_active, comparison.passive)
    body = [
        html.Tr(
            [html.Td("ISO 2631-1 comfort"), *[html.Td(m.comfort, className="comfort") for m in columns], html.Td("")]
        )
    ]
    for label, unit, factor, read in ROWS:
        body.append(
            html.Tr(
                [
                    html.Td(label),
                    *[html.Td(format_number(factor * read(m), 3, resolution=1e-4)) for m in columns],
                    html.Td(unit),
                ]
            )
        )
    heading = html.Tr([html.Th("r.m.s., simulated drive"), html.Th("active"), html.Th("semi-active"),
                       html.Th("passive"), html.Th("unit")])  # fmt: skip
    kept = comparison.comfort_gain_kept
    summary = (
        "The current design has no comfort gain over passive to keep."
        if kept is None
        else f"Semi-active keeps {format_number(100 * kept, 3)} % of the active design's comfort gain over passive."
    )
    drive = comparison.active
    return html.Div(
        className="control-comparison",
        children=[
            html.Table(className="scorecard", children=[html.Thead(heading), html.Tbody(body)]),
            html.P(className="note comparison-summary", children=summary),
            html.P(
                className="note",
                children=(
                    f"{semi_active_note()}All three driven over the same {format_number(drive.record_s)} s "
                    "realization of this road (the library's default one, "
                    f"{format_number(DRIVE_SAMPLE_RATE_HZ)} samples/s, "
                    f"after {format_number(drive.settle_s)} s settling; band {format_number(drive.band_hz[0], 2)}-"
                    f"{format_number(drive.band_hz[1], 3)} Hz), so the r.m.s. values differ a few per cent from "
                    f"the scorecard's exact spectra. Computed in {format_number(comparison.elapsed_s, 2)} s."
                ),
            ),
        ],
    )
