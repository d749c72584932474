r"""Numbers of one simulated event: comfort (ISO 2631-1), road holding, travel, actuator cost.

For the W_k weighted driver acceleration aw(t) over the record of duration T (ISO 2631-1:1997,
6.3; `docs/model-conventions.md`):

    r.m.s.  aw = sqrt(1/T int aw^2 dt)
    MTVV    max over t0 of sqrt(1/tau int_{t0-tau}^{t0} aw^2 dt),  tau = 1 s
    VDV     (int_0^T aw^4 dt)^(1/4)   [m/s^1.75]
    crest factor  max |aw| / aw

The car stands still before t = 0, so aw = 0 there and the running r.m.s. of the first second
counts it. The standard asks for VDV and MTVV beside the r.m.s. when the crest factor exceeds 9,
MTVV / aw > 1.5 or VDV / (aw T^(1/4)) > 1.75 (`extra_measures_reasons` says which).
Integrals are trapezoidal over the samples.

Actuator power P_i = -fa_i zs_i' [W] is what corner i's actuator delivers to the car:
supplied where P > 0, absorbed where P < 0; means are over the record.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .modal import CORNER_NAMES
from .time_response import TimeResponse

RUNNING_RMS_S = 1.0
"""ISO 2631-1's integration time tau of the running r.m.s. [s]."""

CREST_FACTOR_LIMIT = 9.0
MTVV_RATIO_LIMIT = 1.5
VDV_RATIO_LIMIT = 1.75

Four = tuple[float, float, float, float]


@dataclass(frozen=True)
class EventMetrics:
    """The numbers of one `TimeResponse`; per-corner tuples in corner order 1..4 (LF, RF, RR, LR)."""

    duration_s: float
    peak_driver_accel: float
    """max |driver_accel| [m/s^2], unweighted."""
    driver_accel_rms: float
    weighted_accel_rms: float
    """ISO 2631-1 W_k weighted r.m.s. aw [m/s^2]."""
    mtvv: float
    """Maximum transient vibration value, W_k weighted, tau = 1 s [m/s^2]."""
    vdv: float
    """Vibration dose value, W_k weighted [m/s^1.75]."""
    crest_factor: float
    extra_measures_reasons: tuple[str, ...]
    """Why ISO 2631-1 asks for VDV and MTVV beside the r.m.s. (empty: the r.m.s. suffices)."""
    peak_tire_load_change: Four
    """max |dynamic tire load| [N]."""
    time_without_load_s: Four
    """Time each tire's total load is below zero [s] (the linear model's result there is not physical)."""
    physical_until_s: float | None
    """First instant a tire loses contact, past which the results are not physical; None if never."""
    peak_travel: Four
    """max |suspension compression| [m]."""
    rattle_space: Four | None
    """Rattle space of the bump stop [m], if the simulation had one."""
    bump_stop_engagements: tuple[int, ...]
    peak_actuator_force: Four
    actuator_force_rms: Four
    peak_actuator_power: Four
    """max |P| [W]."""
    peak_actuator_power_total: float
    """max |P1 + P2 + P3 + P4| [W]: the peak of the sum, not the sum of the peaks."""
    mean_actuator_power: Four
    """Mean of P = -fa zs' [W]: > 0 the actuator supplies energy on balance, < 0 absorbs it."""
    mean_power_supplied: Four
    """Mean of max(P, 0) [W]."""
    mean_power_absorbed: Four
    """Mean of max(-P, 0) [W] (>= 0)."""

    @property
    def extra_measures_needed(self) -> bool:
        return bool(self.extra_measures_reasons)

    @property
    def standard_measures(self) -> str:
        """Which comfort measure ISO 2631-1 asks for on this record: on a shock (any of
        `extra_measures_reasons`) VDV and MTVV, since aw averages the shock over the record and
        falls as the record grows (as 1/sqrt(T) once the car is still)."""
        if not self.extra_measures_reasons:
            return "ISO 2631-1: the r.m.s. aw suffices"
        return f"a shock: ISO 2631-1 asks for VDV and MTVV (aw depends on the {self.duration_s:g} s record)"

    @property
    def rattle_space_used(self) -> Four | None:
        """Peak travel over rattle space at each corner (above 1: the bump stop was reached), or None."""
        if self.rattle_space is None:
            return None
        return tuple(p / r for p, r in zip(self.peak_travel, self.rattle_space, strict=True))  # type: ignore[return-value]

    @property
    def mean_actuator_power_total(self) -> float:
        return float(sum(self.mean_actuator_power))

    def to_frame(self) -> pd.DataFrame:
        """One row per number: `metric`, `label`, `value`, `unit` (for a table)."""
        rows: list[tuple[str, str, float, str]] = [
            ("peak_driver_accel", "Driver acceleration, peak", self.peak_driver_accel, "m/s^2"),
            ("driver_accel_rms", "Driver acceleration, r.m.s.", self.driver_accel_rms, "m/s^2"),
            ("weighted_accel_rms", "Driver acceleration, W_k weighted r.m.s.", self.weighted_accel_rms, "m/s^2"),
            ("mtvv", "MTVV (W_k, 1 s)", self.mtvv, "m/s^2"),
            ("vdv", "VDV (W_k)", self.vdv, "m/s^1.75"),
            ("crest_factor", "Crest factor (W_k)", self.crest_factor, "-"),
        ]
        for i, corner in enumerate(CORNER_NAMES):
            rows += [
                (f"peak_tire_load_change_{i + 1}", f"Tire load change {corner}", self.peak_tire_load_change[i], "N"),
                (f"time_without_load_{i + 1}", f"Time without load {corner}", self.time_without_load_s[i], "s"),
                (f"peak_travel_{i + 1}", f"Suspension travel {corner}, peak", self.peak_travel[i], "m"),
                (f"peak_actuator_force_{i + 1}", f"Actuator force {corner}, peak", self.peak_actuator_force[i], "N"),
                (f"mean_actuator_power_{i + 1}", f"Actuator power {corner}, mean", self.mean_actuator_power[i], "W"),
            ]
        rows.append(("mean_actuator_power", "Actuator power, all four, mean", self.mean_actuator_power_total, "W"))
        frame = pd.DataFrame(rows, columns=["metric", "label", "value", "unit"])
        frame.attrs["physical_until_s"] = self.physical_until_s
        return frame

    def __repr__(self) -> str:
        contact = "contact kept" if self.physical_until_s is None else f"contact lost at {self.physical_until_s:.3f} s"
        return (
            f"<EventMetrics over {self.duration_s:g} s: aw {self.weighted_accel_rms:.3g} m/s^2, "
            f"MTVV {self.mtvv:.3g} m/s^2, VDV {self.vdv:.3g} m/s^1.75, crest {self.crest_factor:.3g}; "
            f"peak travel {max(self.peak_travel) * 1e3:.1f} mm; peak tire load change "
            f"{max(self.peak_tire_load_change):.0f} N; actuator mean power {self.mean_actuator_power_total:.3g} W; "
            f"{contact}; {self.standard_measures}>"
        )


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

    def four(values: np.ndarray) -> Four:
        return tuple(float(v) for v in values)  # type: ignore[return-value]

    accel, aw = response["driver_accel"], response["driver_accel_weighted"]
    aw_rms = float(np.sqrt(_mean(aw[:, None] ** 2, t)[0]))
    mtvv = float(np.max(running_rms(aw, t)))
    vdv = float(np.trapezoid(aw**4, t) ** 0.25)
    crest = float(np.max(np.abs(aw)) / aw_rms) if aw_rms > 0 else 0.0
    reasons = []
    if crest > CREST_FACTOR_LIMIT:
        reasons.append(f"crest factor {crest:.3g} > {CREST_FACTOR_LIMIT:g}")
    if aw_rms > 0 and mtvv / aw_rms > MTVV_RATIO_LIMIT:
        reasons.append(f"MTVV / aw = {mtvv / aw_rms:.3g} > {MTVV_RATIO_LIMIT:g}")
    if aw_rms > 0 and vdv / (aw_rms * duration**0.25) > VDV_RATIO_LIMIT:
        reasons.append(f"VDV / (aw T^1/4) = {vdv / (aw_rms * duration**0.25):.3g} > {VDV_RATIO_LIMIT:g}")

    loads = columns("tire_load")
    unloaded = (loads + np.array(response.static_tire_load)) < 0
    force, power = columns("actuator_force"), columns("actuator_power")
    return EventMetrics(
        duration_s=duration,
        peak_driver_accel=float(np.max(np.abs(accel))),
        driver_accel_rms=float(np.sqrt(_mean(accel[:, None] ** 2, t)[0])),
        weighted_accel_rms=aw_rms,
        mtvv=mtvv,
        vdv=vdv,
        crest_factor=crest,
        extra_measures_reasons=tuple(reasons),
        peak_tire_load_change=four(np.max(np.abs(loads), axis=0)),
        time_without_load_s=four(np.count_nonzero(unloaded, axis=0) * (t[1] - t[0])),  # samples x spacing
        physical_until_s=response.physical_until_s,
        peak_travel=four(np.max(np.abs(columns("susp_compression")), axis=0)),
        rattle_space=response.rattle_space_m,  # type: ignore[arg-type]
        bump_stop_engagements=response.bump_stop_engagements,
        peak_actuator_force=four(np.max(np.abs(force), axis=0)),
        actuator_force_rms=four(np.sqrt(_mean(force**2, t))),
        peak_actuator_power=four(np.max(np.abs(power), axis=0)),
        mean_actuator_power=four(_mean(power, t)),
        mean_power_supplied=four(_mean(np.maximum(power, 0.0), t)),
        peak_actuator_power_total=float(np.max(np.abs(power.sum(axis=1)))),
        mean_power_absorbed=four(_mean(np.maximum(-power, 0.0), t)),
    )
