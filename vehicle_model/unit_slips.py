"""Values far outside what real cars have, and the unit slip that would explain them.

A parameter's allowed range (`ParameterSpec.low`, `high`) only keeps the model from
overflowing, so a half track of 720 (mm typed as m) passes it. Its usual range
(`usual_min`, `usual_max`) is what real passenger cars and light trucks span, with room to
spare: every slider range lies inside it, and so does every design the app's sliders can
make. A value outside it is still accepted, with a `UnitSlipWarning` (a `UserWarning`) that names the parameter,
the value, the usual range and the slip that would put it back in range (mm for m, km/h for
m/s); a stability verdict on such a design says the same (`unit_slip_note`), stable or not:
a body in tonnes is a stable car of 46 Hz body modes, whose numbers describe no real car.
"""

from __future__ import annotations

import contextlib
import contextvars
import dataclasses
import math
import os
import sys
import warnings
from collections.abc import Iterable, Iterator
from typing import Any, Protocol

UNIT_SLIPS: dict[str, tuple[tuple[str, float], ...]] = {
    "m": (("mm", 1e-3), ("cm", 1e-2)),
    "kg": (("t", 1e3), ("g", 1e-3)),
    "kg m^2": (("kg cm^2", 1e-4), ("t m^2", 1e3)),
    "N/m": (("kN/m", 1e3), ("N/mm", 1e3), ("MN/m", 1e6)),
    "N s/m": (("kN s/m", 1e3),),
    "N m/rad": (("kN m/rad", 1e3), ("N m/deg", 180 / math.pi)),
    "N m s/rad": (("kN m s/rad", 1e3), ("N m s/deg", 180 / math.pi)),
    "m/s": (("km/h", 1 / 3.6), ("mph", 0.44704)),
    "m^3": (("10^-6 m^3", 1e-6),),  # the unit of ISO 8608's tables
}
"""For each SI unit, units a value is often typed in by mistake, with their size in the SI unit."""

DAMPER_LEAST_NONZERO = 50.0
"""The least a real damper gives [N s/m; N m s/rad for a modal damping rate] unless it is off:
a car's dampers give 1-5 kN s/m, a semi-active one at its softest about 0.2 kN s/m. A damper of
a few N s/m is a value in kN s/m typed as N s/m (2.2 for 2200), though its range starts at 0."""

MAX_NOTED = 3
"""How many unusual values an error's note names."""


class UnitSlipWarning(UserWarning):
    """A parameter far outside the usual range of real cars: most often a value in the wrong unit."""


class HasUsualRange(Protocol):
    name: str
    unit: str
    usual_min: float
    usual_max: float
    usual_least_nonzero: float


def _usual(spec: HasUsualRange, value: float) -> bool:
    return spec.usual_min <= value <= spec.usual_max and not 0 < abs(value) < spec.usual_least_nonzero


def unusual_value_message(owner: str, spec: HasUsualRange, value: float) -> str | None:
    """What is unusual about `value` of `owner.<spec.name>`, or None if it is in the usual range
    (and, if nonzero, at least the spec's `usual_least_nonzero`, where it has one)."""
    if _usual(spec, value):
        return None
    unit = spec.unit
    if spec.usual_min <= value <= spec.usual_max:
        message = (
            f"{owner}.{spec.name} = {value:g} {unit} is far below what real cars have: "
            f"0 (none) or at least {spec.usual_least_nonzero:g} {unit}"
        )
    else:
        message = (
            f"{owner}.{spec.name} = {value:g} {unit} is far outside the usual range of real cars "
            f"[{spec.usual_min:g}, {spec.usual_max:g}] {unit}"
        )
    for slip, size in UNIT_SLIPS.get(unit, ()):
        if _usual(spec, value * size):
            times = " x " if slip[0].isdigit() else " "
            return f"{message}: was it given in {slip}? ({value:g}{times}{slip} = {value * size:g} {unit})"
    return f"{message}: check its unit"


_WARNING = contextvars.ContextVar("unit_slip_warnings", default=True)


def warn_of_unit_slips(enabled: bool) -> contextvars.Token:
    """Whether parameter objects built from here on in this context (a thread, a task) warn of
    unusual values. An app that tells its users in its own words (the lab's number boxes do)
    turns the warnings off while it serves a request, and back with `restore_unit_slip_warnings`
    and the token this returns; `unusual_values()` still reports them."""
    return _WARNING.set(bool(enabled))


def restore_unit_slip_warnings(token: contextvars.Token) -> None:
    """Undo the `warn_of_unit_slips` call that returned `token`."""
    _WARNING.reset(token)


@contextlib.contextmanager
def unit_slip_warnings(enabled: bool) -> Iterator[None]:
    """Within the block (or the function it decorates), warn of unusual values or not: a search
    that tries designs of its own (`optimize`, `design_sweep`) is not the user's input."""
    token = warn_of_unit_slips(enabled)
    try:
        yield
    finally:
        restore_unit_slip_warnings(token)


def warn_if_unusual(owner: str, spec: HasUsualRange, value: float) -> None:
    """Warn (`UnitSlipWarning`, pointing at the caller's line) when `value` is unusual."""
    message = unusual_value_message(owner, spec, value) if _WARNING.get() else None
    if message is not None:
        warnings.warn(message, UnitSlipWarning, stacklevel=_stacklevel_outside_package())


def unit_slip_note(objects: Iterable[Any], lead: str = "this may follow from") -> str:
    """'' or, if any of `objects` (each with an `unusual_values()` method, as every parameter
    object has) holds an unusual value, a sentence naming them, to append to an error whose
    cause may be that value (or, with another `lead`, to a verdict whose numbers it makes
    meaningless)."""
    messages = [m for obj in objects for m in obj.unusual_values()]
    if not messages:
        return ""
    more = f"; and {len(messages) - MAX_NOTED} more" if len(messages) > MAX_NOTED else ""
    return f"; {lead} a value far outside the usual range: " + "; ".join(messages[:MAX_NOTED]) + more


_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


def _stacklevel_outside_package() -> int:
    """The `stacklevel` of the first frame outside this package (the user's line)."""
    frame, level = sys._getframe(1), 1
    while frame is not None and _in_package(frame.f_code):
        frame, level = frame.f_back, level + 1
    return level


def _in_package(code: Any) -> bool:
    # A dataclass's generated __init__ has no file of its own ("<string>"); dataclasses.replace
    # is how `replace` builds the copy.
    generated = code.co_filename == "<string>" and code.co_name == "__init__"
    return (
        generated
        or code.co_filename == dataclasses.__file__
        or os.path.dirname(os.path.abspath(code.co_filename)) == _PACKAGE_DIR
    )
