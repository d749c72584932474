"""What a pinned baseline is, in words: which design it is and what sets the current one apart."""

from __future__ import annotations

import dataclasses

import vehicle_model as vm


def parameter_value(value: float) -> str:
    """A parameter's value as the report and the baseline notes write it."""
    return f"{value:.6g}"


def _changes(current, baseline) -> list[str]:
    now, base = dataclasses.asdict(current), dataclasses.asdict(baseline)
    return [
        f"{spec.label} {parameter_value(base[spec.name])} → {parameter_value(now[spec.name])} {spec.unit}"
        for spec in vm.parameter_specs(current)
        if now[spec.name] != base[spec.name]
    ]


def baseline_sentence(current: list, baseline: list | None, presets: dict[str, list], where: str = "the page") -> str:
    """Which baseline is shown: none, or the pinned design, named after the preset it
    equals if it equals one, with what sets the current design apart from it. `current`,
    `baseline` and each preset are lists of parameter dataclass instances."""
    if baseline is None:
        return "No baseline is pinned: the current design is shown alone."
    same = [name for name, parameters in presets.items() if parameters == baseline]
    named = f" (preset {same[0]} as loaded)" if same else ""
    changes = [change for now, base in zip(current, baseline, strict=True) for change in _changes(now, base)]
    differs = (
        f"the current design differs from it in: {'; '.join(changes)}" if changes else "it equals the current design"
    )
    return f"Baseline: the design pinned on {where}{named}; {differs}."
