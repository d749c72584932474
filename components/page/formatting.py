"""How the page writes a number for a person to read: one rule for every table and read-out.

A number is rounded to a few significant figures, and to a resolution where the quantity has
one (a share of time, a change in dB), so that round-off never shows: 213909.99999999997 is
"214000", -0.0 is "0", and a share of time of 3.71e-59 % is "0" (at a resolution of 0.001 %).
Fixed notation from 1e-4 up to a million, where a person reads digits at a glance; beyond,
"2.14e9" (which Python and JavaScript both read back). A column read down (the modes table)
keeps a fixed number of decimals instead (`format_fixed`), so that its digits line up.
"""

from __future__ import annotations

import math

FIXED_RANGE = (1e-4, 1e6)
"""Magnitudes written in fixed notation; smaller or larger ones as mantissa and exponent."""


def format_number(value: float, digits: int = 3, *, resolution: float = 0.0, signed: bool = False) -> str:
    """`value` to `digits` significant figures, no finer than `resolution` (0: no limit).

    Trailing zeros go ("1.5", not "1.50"); a value that rounds to zero is "0", never "-0";
    `signed` writes "+" before a positive value (a change). NaN is "–" and infinities "∞".
    """
    if digits < 1:
        raise ValueError(f"digits must be at least 1, got {digits}")
    if not resolution >= 0 or math.isinf(resolution):
        raise ValueError(f"resolution must be finite and at least 0, got {resolution!r}")
    if math.isnan(value):
        return "–"
    if math.isinf(value):
        return ("-" if value < 0 else "+" if signed else "") + "∞"
    # Round once, to whichever is coarser: the last significant digit or the resolution.
    if value == 0:
        return "0"
    last_digit = 10.0 ** (math.floor(math.log10(abs(value))) - digits + 1)
    coarse = resolution > last_digit
    rounded = round(value / resolution) * resolution if coarse else float(f"{value:.{digits - 1}e}")
    if rounded == 0:
        return "0"
    sign = "-" if rounded < 0 else "+" if signed else ""
    magnitude = abs(rounded)
    exponent = math.floor(math.log10(magnitude))
    if FIXED_RANGE[0] <= magnitude < FIXED_RANGE[1]:
        decimals = max(0, digits - 1 - exponent)
        if resolution:
            decimals = min(decimals, _decimals(resolution))
        return sign + _strip(f"{magnitude:.{decimals}f}")
    mantissa = _strip(f"{magnitude / 10.0**exponent:.{digits - 1}f}")
    return f"{sign}{mantissa}e{exponent}"


def format_fixed(value: float, decimals: int) -> str:
    """`value` to `decimals` places, zeros kept, for a column read down (a table of
    frequencies); a value that rounds to zero is "0.000", never "-0.000"."""
    if decimals < 0:
        raise ValueError(f"decimals must be at least 0, got {decimals}")
    if not math.isfinite(value):
        return format_number(value)
    text = f"{value:.{decimals}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


def _decimals(resolution: float) -> int:
    """Decimal places that write multiples of `resolution` (0.1 -> 1, 5 -> 0, 0.25 -> 2)."""
    for places in range(16):
        if abs(round(resolution, places) - resolution) <= 1e-12 * resolution:
            return places
    return 16


def _strip(text: str) -> str:
    return text.rstrip("0").rstrip(".") if "." in text else text


def with_unit(value: float, unit: str, digits: int = 3, **options) -> str:
    """The number and its unit, as a read-out writes them ("1.13 Hz"; no unit: the number alone)."""
    number = format_number(value, digits, **options)
    return f"{number} {unit}" if unit and unit != "-" else number
