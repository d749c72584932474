r"""Numbers of one simulated event: comfort (ISO 2631-1), road holding, travel, actuator cost.

For the W_k weighted driver acceleration aw(t) over the record of duration T (ISO 2631-1:1997,
6.3; `docs/model-conventions.md`):

    r.m.s.  aw = sqrt(1/T int aw^2 dt)
    MTVV    max over t0 of sqrt(1/tau int_{t0-tau}^{t0} aw^2 dt),  tau = 1 s
    VDV     (int_0^T aw^4 dt)^(1/4)   [m/s^1.75]
    crest factor  max |aw| / aw

The car stands still before t = 0, so aw = 0 there and the running r.m.s. of the first second
counts it. The standard asks for VDV and MTVV beside the r.m.s. when the crest factor exceeds 9,
MTVV / aw > 1.5 or VDV / (a_w T^(1/4)) > 1.75 (`extra_measures_reasons` says which).
Integrals are trapezoidal over the samples.

Actuator power P_i = -fa_i zs_i' [W] is what corner i's actuator delivers to the car:
supplied where P > 0, absorbed where P < 0; means are over the record.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .corners import CORNER_NAMES, corner_array
from .display import html_summary, quantities, quantity, summary
from .renames import renamed
from .time_response import TimeResponse

RUNNING_RMS_S = 1.0
"""ISO 2631-1's integration time tau of the running r.m.s. [s]."""

CREST_FACTOR_LIMIT = 9.0
MTVV_RATIO_LIMIT = 1.5
VDV_RATIO_LIMIT = 1.75


@renamed(
    peak_driver_accel="driver_accel_peak",
    peak_tire_load_change="tire_load_peak",
    peak_travel="suspension_travel_peak",
    peak_actuator_force="actuator_force_peak",
    peak_actuator_power="actuator_power_peak",
    peak_actuator_power_total="actuator_power_total_peak",
    mean_actuator_power="actuator_power_mean",
    mean_power_supplied="actuator_power_supplied_mean",
    mean_power_absorbed="actuator_power_absorbed_mean",
    mean_actuator_power_total="actuator_power_total_mean",
)
@dataclass(frozen=True, eq=False)
class EventMetrics:
    """The numbers of one `TimeResponse`. A per-corner quantity is an array, shape (4,), in
    corner order 1..4 (LF, RF, RR, LR); `to_frame()` names the corners."""

    duration_s: float
    driver_accel_peak: float
    """max |driver_accel| [m/s^2], unweighted."""
    driver_accel_rms: float
    weighted_accel_rms: float
    """ISO 2631-1 W_k weighted r.m.s. a_w [m/s^2]."""
    mtvv: float
    """Maximum transient vibration value, W_k weighted, tau = 1 s [m/s^2]."""
    vdv: float
    """Vibration dose value, W_k weighted [m/s^1.75]."""
    crest_factor: float
    extra_measures_reasons: tuple[str, ...]
    """Why ISO 2631-1 asks for VDV and MTVV beside the r.m.s. (empty: the r.m.s. suffices)."""
    tire_load_peak: np.ndarray
    """max |dynamic tire load| [N] per tire."""
    time_without_load_s: np.ndarray
    """Time each tire's total load is below zero [s] (the linear model's result there is not physical)."""
    physical_until_s: float | None
    """First instant a tire loses contact, past which the results are not physical; None if never."""
    suspension_travel_peak: np.ndarray
    """max |suspension compression| [m] per corner."""
    rattle_space: np.ndarray | None
    """Rattle space of the bump stop [m] per corner, if the simulation had one."""
    bump_stop_engagements: tuple[int, ...]
    actuator_force_peak: np.ndarray
    """max |actuator force| [N] per corner."""
    actuator_force_rms: np.ndarray
    actuator_power_peak: np.ndarray
    """max |P| [W] per corner."""
    actuator_power_total_peak: float
    """max |P1 + P2 + P3 + P4| [W]: the peak of the sum, not the sum of the peaks."""
    actuator_power_mean: np.ndarray
    """Mean of P = -fa zs' [W] per corner: > 0 the actuator supplies energy on balance, < 0 absorbs it."""
    actuator_power_supplied_mean: np.ndarray
    """Mean of max(P, 0) [W] per corner."""
    actuator_power_absorbed_mean: np.ndarray
    """Mean of max(-P, 0) [W] per corner (>= 0)."""

    @property
    def extra_measures_needed(self) -> bool:
        return bool(self.extra_measures_reasons)

    @property
    def standard_measures(self) -> str:
        """Which comfort measure ISO 2631-1 asks for on this record: on a shock (any of
        `extra_measures_reasons`) VDV and MTVV, since a_w averages the shock over the record and
        falls as the record grows (as 1/sqrt(T) once the car is still)."""
        if not self.extra_measures_reasons:
            return "ISO 2631-1: the r.m.s. a_w suffices"
        return f"a shock: ISO 2631-1 asks for VDV and MTVV (a_w depends on the {self.duration_s:g} s record)"

    @property
    def rattle_space_used(self) -> np.ndarray | None:
        """Peak travel over rattle space at each corner (above 1: the bump stop was reached), or None."""
        if self.rattle_space is None:
            return None
        return corner_array(self.suspension_travel_peak / self.rattle_space)

    @property
    def actuator_power_total_mean(self) -> float:
        """Mean power of the four actuators together [W]."""
        return float(self.actuator_power_mean.sum())

    def to_frame(self) -> pd.DataFrame:
        """One row per number: `metric` (the attribute's name, with `_1`..`_4` for a corner),
        `label`, `value`, `unit` (for a table)."""
        rows: list[tuple[str, str, float, str]] = [
            ("driver_accel_peak", "Driver acceleration, peak", self.driver_accel_peak, "m/s^2"),
            ("driver_accel_rms", "Driver acceleration, r.m.s.", self.driver_accel_rms, "m/s^2"),
            ("weighted_accel_rms", "Driver acceleration, W_k weighted r.m.s. (a_w)", self.weighted_accel_rms, "m/s^2"),
            ("mtvv", "MTVV (W_k, 1 s)", self.mtvv, "m/s^2"),
            ("vdv", "VDV (W_k)", self.vdv, "m/s^1.75"),
            ("crest_factor", "Crest factor (W_k)", self.crest_factor, "-"),
        ]
        for i, corner in enumerate(CORNER_NAMES):
            n = i + 1
            rows += [
                (f"tire_load_peak_{n}", f"Tire load change {corner}, peak", self.tire_load_peak[i], "N"),
                (f"time_without_load_s_{n}", f"Time without load {corner}", self.time_without_load_s[i], "s"),
                (
                    f"suspension_travel_peak_{n}",
                    f"Suspension travel {corner}, peak",
                    self.suspension_travel_peak[i],
                    "m",
                ),
                (f"actuator_force_peak_{n}", f"Actuator force {corner}, peak", self.actuator_force_peak[i], "N"),
                (f"actuator_power_mean_{n}", f"Actuator power {corner}, mean", self.actuator_power_mean[i], "W"),
            ]
        rows.append(
            ("actuator_power_total_mean", "Actuator power, all four, mean", self.actuator_power_total_mean, "W")
        )
        frame = pd.DataFrame(rows, columns=["metric", "label", "value", "unit"])
        frame.attrs["physical_until_s"] = self.physical_until_s
        return frame

    def _summary(self) -> tuple[str, str, list[tuple[str, str]]]:
        contact = (
            "kept" if self.physical_until_s is None else f"lost at {self.physical_until_s:.3f} s (not physical after)"
        )
        return (
            "EventMetrics",
            f"a_w = {quantity(self.weighted_accel_rms, 'm/s^2')} over {self.duration_s:g} s",
            [
                ("shock", f"MTVV {quantity(self.mtvv, 'm/s^2')}, VDV {quantity(self.vdv, 'm/s^1.75')}, "
                          f"crest factor {quantity(self.crest_factor, digits=3)}"),
                ("measures", self.standard_measures),
                ("travel peak", quantities(1e3 * self.suspension_travel_peak, "mm")),
                ("tire load peak", f"{self.tire_load_peak.max():.0f} N at worst"),
                ("actuators", f"mean power {quantity(self.actuator_power_total_mean, 'W')} in all"),
                ("contact", contact),
            ],
        )  # fmt: skip

    def __repr__(self) -> str:
        return summary(*self._summary())

    def _repr_html_(self) -> str:
        title, headline, lines = self._summary()
        return html_summary(title, headline, lines[:2], self.to_frame())


def _mean(values: np.ndarray, time_s: np.ndarray) -> np.ndarray:
    """Time mean (trapezoidal) of each column of `values` (n_time, n)."""
    return np.trapezoid(values, time_s, axis=0) / (time_s[-1] - time_s[0])


def running_rms(aw: np.ndarray, time_s: np.ndarray, tau_s: float = RUNNING_RMS_S) -> np.ndarray:
    """sqrt(1/tau int_{t-tau}^{t} aw^2 dt) at every sample, with aw = 0 before the record."""
    step = time_s[1] - time_s[0]
    energy = np.concatenate([[0.0], np.cumsum(0.5 * (aw[1:] ** 2 + aw[:-1] ** 2) * step)])  # int_0^t aw^2
    lag = round(tau_s / step)
    before = np.concatenate([np.zeros(min(lag, aw.size)), energy[: max(aw.size - lag, 0)]])
    return np.sqrt(np.maximum(energy - before, 0.0) / tau_s)


def event_metrics(response: TimeResponse) -> EventMetrics:
    """The `EventMetrics` of a simulated event."""
    t = response.time_s
    duration = float(t[-1] - t[0])

    def columns(stem: str) -> np.ndarray:
        return np.column_stack([response[f"{stem}_{i}"] for i in range(1, 5)])

    accel, aw = response["driver_accel"], response["driver_accel_weighted"]
    aw_rms = float(np.sqrt(_mean(aw[:, None] ** 2, t)[0]))
    mtvv = float(np.max(running_rms(aw, t)))
    vdv = float(np.trapezoid(aw**4, t) ** 0.25)
    crest = float(np.max(np.abs(aw)) / aw_rms) if aw_rms > 0 else 0.0
    reasons = []
    if crest > CREST_FACTOR_LIMIT:
        reasons.append(f"crest factor {crest:.3g} > {CREST_FACTOR_LIMIT:g}")
    if aw_rms > 0 and mtvv / aw_rms > MTVV_RATIO_LIMIT:
        reasons.append(f"MTVV / a_w = {mtvv / aw_rms:.3g} > {MTVV_RATIO_LIMIT:g}")
    if aw_rms > 0 and vdv / (aw_rms * duration**0.25) > VDV_RATIO_LIMIT:
        reasons.append(f"VDV / (a_w T^1/4) = {vdv / (aw_rms * duration**0.25):.3g} > {VDV_RATIO_LIMIT:g}")

    loads = columns("tire_load")
    unloaded = (loads + np.array(response.static_tire_load)) < 0
    force, power = columns("actuator_force"), columns("actuator_power")
    return EventMetrics(
        duration_s=duration,
        driver_accel_peak=float(np.max(np.abs(accel))),
        driver_accel_rms=float(np.sqrt(_mean(accel[:, None] ** 2, t)[0])),
        weighted_accel_rms=aw_rms,
        mtvv=mtvv,
        vdv=vdv,
        crest_factor=crest,
        extra_measures_reasons=tuple(reasons),
        tire_load_peak=corner_array(np.max(np.abs(loads), axis=0)),
        time_without_load_s=corner_array(np.count_nonzero(unloaded, axis=0) * (t[1] - t[0])),  # samples x spacing
        physical_until_s=response.physical_until_s,
        suspension_travel_peak=corner_array(np.max(np.abs(columns("susp_compression")), axis=0)),
        rattle_space=response.rattle_space,
        bump_stop_engagements=response.bump_stop_engagements,
        actuator_force_peak=corner_array(np.max(np.abs(force), axis=0)),
        actuator_force_rms=corner_array(np.sqrt(_mean(force**2, t))),
        actuator_power_peak=corner_array(np.max(np.abs(power), axis=0)),
        actuator_power_total_peak=float(np.max(np.abs(power.sum(axis=1)))),
        actuator_power_mean=corner_array(_mean(power, t)),
        actuator_power_supplied_mean=corner_array(_mean(np.maximum(power, 0.0), t)),
        actuator_power_absorbed_mean=corner_array(_mean(np.maximum(-power, 0.0), t)),
    )
