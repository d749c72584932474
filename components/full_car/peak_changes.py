"""How the current design differs from the pinned baseline: peak heights and frequencies."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

import vehicle_model as vm
from components.page.design_results import DesignResults

NEGLIGIBLE = 1e-12
"""Peaks below this (cross terms of a symmetric car) are not worth a row."""


def summary_channels(input_mode: str) -> list[tuple[str, str, str]]:
    """(output, input, label) of the channels the baseline summary reports."""
    return [
        ("body_heave", input_mode, f"body heave / road {input_mode}"),
        ("body_pitch", input_mode, f"body pitch / road {input_mode}"),
        ("body_roll", input_mode, f"body roll / road {input_mode}"),
        ("driver_accel", input_mode, f"driver accel / road {input_mode}"),
        ("fore_aft_transfer", "heave", "fore/aft transfer / road heave"),
        ("fore_aft_transfer", "pitch", "fore/aft transfer / road pitch"),
        ("lltd", "roll", "LLTD / road roll"),
        ("lltd", "warp", "LLTD / road warp"),
    ]


@dataclass(frozen=True)
class PeakChange:
    """The largest |H| of one channel, now and in the baseline: (frequency [Hz], height [`unit`])."""

    label: str
    unit: str
    now: tuple[float, float]
    baseline: tuple[float, float]


def _peak(results: DesignResults, output: str, input: str) -> tuple[float, float]:
    magnitude = np.abs(results.response[output, input])
    index = int(np.argmax(magnitude))
    return float(results.response.freq_hz[index]), float(magnitude[index])


def peak_changes(current: DesignResults, baseline: DesignResults, input_mode: str) -> list[PeakChange]:
    """The peaks of each summary channel whose peak is not negligible in either design;
    empty if either design has no response."""
    if current.response is None or baseline.response is None:
        return []
    rows = []
    for output, input, label in summary_channels(input_mode):
        now, base = _peak(current, output, input), _peak(baseline, output, input)
        if max(now[1], base[1]) > NEGLIGIBLE:
            unit = vm.channel_unit(vm.OUTPUT_UNITS[output], vm.MODAL_UNITS[input])
            rows.append(PeakChange(label, unit, now, base))
    return rows
