"""The road tab's settings as plain data: its default road and the speed control, and the road
they stand for (read by the page link's codec, which imports no layout)."""

from __future__ import annotations

import vehicle_model as vm

DEFAULT_ROAD = {"road_class": "C", "speed_kmh": 90.0, "coherence": "isotropic", "sweep": "heave_absolute_damping"}
"""The road tab's controls as a new page has them."""

_SPEED_MS = {spec.name: spec for spec in vm.parameter_specs(vm.Road)}["speed"]
ROAD_SPEED_SPEC = vm.ParameterSpec(
    name="speed_kmh",
    label="Speed",
    unit="km/h",
    low=_SPEED_MS.low * 3.6,
    high=_SPEED_MS.high * 3.6,
    low_inclusive=_SPEED_MS.low_inclusive,
    slider_min=10.0,
    slider_max=160.0,
    description="the speed the car drives over the road at",
    usual_min=_SPEED_MS.usual_min * 3.6,
    usual_max=_SPEED_MS.usual_max * 3.6,
)
"""The road speed's control, in km/h, within the library's bounds of `vm.Road.speed` [m/s]."""


def make_road(road_class: str, speed_kmh: float, coherence: str) -> vm.Road:
    """The road of the view's controls; `ValueError` names a bad value."""
    if road_class not in vm.ROAD_CLASSES:
        raise ValueError(f"road class must be one of {', '.join(vm.ROAD_CLASSES)}, got {road_class!r}")
    return vm.Road.iso8608(road_class, speed=float(speed_kmh) / 3.6, coherence=coherence)
