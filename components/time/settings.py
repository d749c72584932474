"""The time-response tab's settings: the event, the speed and the control, as the page's
controls hold them (in the page's units), and the library objects they stand for.

`TimeSettings` is what the controls hold; `TimeSettings.run_spec()` turns it into the
library's event, speed, duration, sample rate and controls, and a refused value raises
`SettingError` naming the control under which its message belongs, in the page's units.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import vehicle_model as vm
from vehicle_model import SIMULATION_SPEED_RANGE, sample_times

EVENT_KINDS: dict[str, tuple[str, type]] = {
    "bump": ("cosine bump", vm.CosineBump),
    "pothole": ("cosine pothole", vm.CosinePothole),
    "step": ("kerb step", vm.Step),
    "ramp": ("ramp", vm.Ramp),
    "hump": ("round-top speed hump", vm.SpeedHump),
    "sweep": ("four-post rig sweep", vm.RigSweep),
    "random": ("ISO 8608 random road", vm.RandomRoad),
}
"""The events the tab offers: value -> (label, library class)."""

SINGLE_EVENTS = ("bump", "pothole", "step", "ramp", "hump")
"""The events that lie under one wheel path or both (`side`)."""
LENGTH_EVENTS = ("bump", "pothole", "ramp", "hump")
SAMPLE_RATES_HZ = (250.0, 500.0, 1000.0, 2000.0)
ACTUATOR_MODES = ("design", "limited")
"""The current design's (and the baseline's) actuator: as designed, or force-limited."""


@dataclass(frozen=True)
class NumberControl:
    """A number box of the tab: its label and unit on the page, and the library fields it sets.

    `targets` maps a library class to (field, factor): the field's value is the box's times
    `factor` (mm -> m: 1e-3). The box's allowed range is the field's, in the page's unit."""

    name: str
    label: str
    unit: str
    targets: dict[type, tuple[str, float]]
    integer: bool = False

    def spec(self, cls: type) -> vm.ParameterSpec | None:
        field, _factor = self.targets[cls]
        return {s.name: s for s in vm.parameter_specs(cls)}.get(field)


def _event_fields(field: str, factor: float, kinds: tuple[str, ...]) -> dict[type, tuple[str, float]]:
    return {EVENT_KINDS[k][1]: (field, factor) for k in kinds}


_REALIZATION = dataclasses.fields(vm.RandomRoad)[2].name
"""The random road's field that picks one realization of its random phases (the library's
third field; the page calls it the realization number)."""
_HEIGHT = {
    **_event_fields("height", 1e-3, ("bump", "step", "ramp", "hump")),
    vm.CosinePothole: ("depth", 1e-3),
}
NUMBER_CONTROLS: dict[str, NumberControl] = {
    c.name: c
    for c in (
        NumberControl("height_mm", "Height (pothole: depth)", "mm", _HEIGHT),
        NumberControl("length_m", "Length", "m", _event_fields("length", 1.0, LENGTH_EVENTS)),
        NumberControl("sweep_amplitude_mm", "Rig amplitude", "mm or mrad", {vm.RigSweep: ("amplitude", 1e-3)}),
        NumberControl("sweep_start_hz", "Sweep from", "Hz", {vm.RigSweep: ("start_hz", 1.0)}),
        NumberControl("sweep_end_hz", "Sweep to", "Hz", {vm.RigSweep: ("end_hz", 1.0)}),
        NumberControl("road_length_m", "Road length", "m", {vm.RandomRoad: ("length", 1.0)}),
        NumberControl("road_number", "Realization no.", "", {vm.RandomRoad: (_REALIZATION, 1.0)}, integer=True),
        NumberControl("speed_kmh", "Speed", "km/h", {}),
        NumberControl("duration_s", "Duration", "s", {}),
        NumberControl("limit_front_N", "Force limit, front", "N", {vm.ActuatorLimit: ("max_force_front", 1.0)}),
        NumberControl("limit_rear_N", "Force limit, rear", "N", {vm.ActuatorLimit: ("max_force_rear", 1.0)}),
        NumberControl("semi_min_front", "Damping min, front", "N s/m", {vm.SemiActive: ("min_damping_front", 1)}),
        NumberControl("semi_max_front", "Damping max, front", "N s/m", {vm.SemiActive: ("max_damping_front", 1)}),
        NumberControl("semi_min_rear", "Damping min, rear", "N s/m", {vm.SemiActive: ("min_damping_rear", 1)}),
        NumberControl("semi_max_rear", "Damping max, rear", "N s/m", {vm.SemiActive: ("max_damping_rear", 1)}),
        NumberControl("rattle_front_mm", "Rattle space, front", "mm", {vm.BumpStop: ("rattle_space_front", 1e-3)}),
        NumberControl("rattle_rear_mm", "Rattle space, rear", "mm", {vm.BumpStop: ("rattle_space_rear", 1e-3)}),
        NumberControl("stop_stiffness_kNpm", "Bump stop stiffness", "kN/m", {vm.BumpStop: ("stiffness", 1e3)}),
    )
}
"""Every number box of the tab, by its name in `TimeSettings`."""

CHOICES: dict[str, tuple] = {
    "event": tuple(EVENT_KINDS),
    "side": vm.SIDES,
    "sweep_mode": vm.MODAL_NAMES,
    "road_class": tuple(vm.ROAD_CLASSES),
    "sample_rate_hz": SAMPLE_RATES_HZ,
    "actuator": ACTUATOR_MODES,
    "semi_law": vm.SEMI_ACTIVE_LAWS,
}
SWITCHES = ("semi", "bump_stop")


class SettingError(ValueError):
    """A value the tab cannot apply; `control` names the box or menu it belongs under."""

    def __init__(self, control: str, message: str) -> None:
        super().__init__(message)
        self.control = control


@dataclass(frozen=True)
class RunSpec:
    """What `vm.simulate` is given for the tab's three runs (current, baseline, semi-active)."""

    event: object
    speed_mps: float
    duration_s: float
    sample_rate_hz: float
    control: tuple
    """Of the current design and the baseline: an ActuatorLimit and a BumpStop, or neither."""
    semi_active: tuple | None
    """Of the semi-active variant (its SemiActive and the BumpStop), or None: not drawn."""


@dataclass(frozen=True)
class TimeSettings:
    """The tab's controls, in the page's units (mm, km/h, kN/m as the boxes show them)."""

    event: str = "bump"
    side: str = "both"
    height_mm: float = 50.0
    length_m: float = 0.5
    sweep_mode: str = "heave"
    sweep_amplitude_mm: float = 10.0
    sweep_start_hz: float = 0.5
    sweep_end_hz: float = 20.0
    road_class: str = "C"
    road_length_m: float = 200.0
    road_number: int = 0
    speed_kmh: float = 30.0
    duration_s: float = 3.0
    sample_rate_hz: float = 500.0
    actuator: str = "design"
    limit_front_N: float = 1000.0
    limit_rear_N: float = 1000.0
    semi: bool = True
    semi_law: str = "clipped_skyhook"
    semi_min_front: float = 200.0
    semi_max_front: float = 8000.0
    semi_min_rear: float = 200.0
    semi_max_rear: float = 8000.0
    bump_stop: bool = False
    rattle_front_mm: float = 80.0
    rattle_rear_mm: float = 80.0
    stop_stiffness_kNpm: float = 200.0

    def __post_init__(self) -> None:
        for name, allowed in CHOICES.items():
            value = getattr(self, name)
            if value not in allowed:
                shown = ", ".join(f"{a:g}" if isinstance(a, float) else str(a) for a in allowed)
                raise SettingError(name, f"{name} must be one of {shown}, got {value!r}")
        for name in SWITCHES:
            if not isinstance(getattr(self, name), bool):
                raise SettingError(name, f"{name} must be true or false, got {getattr(self, name)!r}")
        for name, box in NUMBER_CONTROLS.items():
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise SettingError(name, f"{box.label} must be a number, got {value!r}")
            if box.integer and value != int(value):
                raise SettingError(name, f"{box.label} must be a whole number, got {value:g}")
            object.__setattr__(self, name, int(value) if box.integer else float(value))
        object.__setattr__(self, "sample_rate_hz", float(self.sample_rate_hz))

    @property
    def event_class(self) -> type:
        return EVENT_KINDS[self.event][1]

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, data: Any) -> TimeSettings:
        """Settings from `to_dict`'s form (a design file's or a link's); fields left out keep
        their defaults. `SettingError` names an unknown field or a bad value."""
        if not isinstance(data, dict):
            raise SettingError("event", f"the time-response settings must be an object, got {type(data).__name__}")
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(str(k) for k in set(data) - known)
        if unknown:
            raise SettingError("event", f"unknown time-response setting(s): {', '.join(unknown[:6])}")
        return cls(**data)

    def _library(self, cls: type, names: tuple[str, ...], **fixed: Any) -> Any:
        """`cls` built from the boxes `names` (their targets in `cls`), errors under the box."""
        values = {
            NUMBER_CONTROLS[n].targets[cls][0]: getattr(self, n) * NUMBER_CONTROLS[n].targets[cls][1] for n in names
        }
        for n in names:
            if NUMBER_CONTROLS[n].integer:
                values[NUMBER_CONTROLS[n].targets[cls][0]] = getattr(self, n)
        try:
            return cls(**values, **fixed)
        except ValueError as error:
            raise _in_page_terms(cls, names, self, error) from None

    def make_event(self) -> object:
        if self.event in SINGLE_EVENTS:
            names = ("height_mm", "length_m") if self.event in LENGTH_EVENTS else ("height_mm",)
            return self._library(self.event_class, names, side=self.side)
        if self.event == "sweep":
            names = ("sweep_amplitude_mm", "sweep_start_hz", "sweep_end_hz")
            return self._library(vm.RigSweep, names, mode=self.sweep_mode, sweep_s=max(self.duration_s, 1.0))
        roughness = vm.Road.iso8608(self.road_class, speed=10.0).roughness
        return self._library(vm.RandomRoad, ("road_length_m", "road_number"), roughness=roughness)

    def semi_active(self) -> vm.SemiActive:
        return self._library(
            vm.SemiActive, ("semi_min_front", "semi_max_front", "semi_min_rear", "semi_max_rear"), law=self.semi_law
        )

    def run_spec(self, vehicle: vm.Vehicle) -> RunSpec:
        """The library's inputs for `vehicle`; `SettingError` under the control at fault."""
        speed = _check_box(
            "speed_kmh", self.speed_kmh, SIMULATION_SPEED_RANGE[0] * 3.6, SIMULATION_SPEED_RANGE[1] * 3.6
        )
        try:
            sample_times(self.duration_s, self.sample_rate_hz)
        except ValueError as error:
            raise SettingError("duration_s", _readable(str(error))) from None
        event = self.make_event()
        if isinstance(event, vm.RandomRoad):
            try:
                event.check_reach(vehicle, speed / 3.6 * self.duration_s)
            except ValueError as error:
                raise SettingError("road_length_m", _readable(str(error))) from None
        stop = ()
        if self.bump_stop:
            stop = (self._library(vm.BumpStop, ("rattle_front_mm", "rattle_rear_mm", "stop_stiffness_kNpm")),)
        limit = ()
        if self.actuator == "limited":
            limit = (self._library(vm.ActuatorLimit, ("limit_front_N", "limit_rear_N")),)
        return RunSpec(
            event=event,
            speed_mps=speed / 3.6,
            duration_s=self.duration_s,
            sample_rate_hz=self.sample_rate_hz,
            control=limit + stop,
            semi_active=(self.semi_active(), *stop) if self.semi else None,
        )


def _readable(message: str) -> str:
    """A library message with its Python spelling of names taken out."""
    return message.replace("duration_s x sample_rate_hz", "duration x sample rate").replace("duration_s", "duration")


def _check_box(name: str, value: float, low: float, high: float) -> float:
    if not low <= value <= high:
        box = NUMBER_CONTROLS[name]
        allowed = f"allowed {low:g} to {high:g} {box.unit}"
        raise SettingError(name, f"{box.label} {value:g} {box.unit} is out of range: {allowed}")
    return value


def _in_page_terms(cls: type, names: tuple[str, ...], settings: TimeSettings, error: ValueError) -> SettingError:
    """The library's refusal of `cls` as the page says it: under the box of the field it
    names, a range in the box's unit, or the library's words with the field's label."""
    message = str(error)
    for name in names:
        box = NUMBER_CONTROLS[name]
        field, factor = box.targets[cls]
        if f"{cls.__name__}.{field}" not in message:
            continue
        spec = box.spec(cls)
        value = getattr(settings, name)
        if spec is not None and "out of range" in message:
            low, high = spec.low / factor, spec.high / factor
            unit = f" {box.unit}" if box.unit else ""
            return SettingError(name, f"{box.label} {value:g}{unit} is out of range: allowed {low:g} to {high:g}{unit}")
        label = spec.label if spec is not None else box.label
        return SettingError(name, message.replace(f"{cls.__name__}.{field}", label))
    return SettingError(names[0], message)


DEFAULT_SETTINGS = TimeSettings()
