"""Checks that turn bad input into a `ValueError` naming what is wrong and what is allowed."""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def check_number(name: str, value: Any, low: float, high: float, *, low_inclusive: bool = False) -> float:
    """Return `value` as a float, or raise `ValueError` if it is not a finite number in the range.

    The range is `(low, high]`, or `[low, high]` with `low_inclusive`; either bound may be infinite.
    """
    allowed = f"{'[' if low_inclusive else '('}{low:g}, {high:g}{']' if high < math.inf else ')'}"
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ValueError(f"{name} must be a real number in {allowed}, got {value!r} ({type(value).__name__})")
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{name} must be a finite number in {allowed}, got {number!r}")
    below = number < low if low_inclusive else number <= low
    if below or number > high:
        raise ValueError(f"{name} = {number:g} is out of range: allowed {allowed}")
    return number


def check_matrix(name: str, value: Any, shape: tuple[int, int]) -> np.ndarray:
    """Return `value` as a read-only float array of `shape`, or raise `ValueError`."""
    try:
        matrix = np.array(value, dtype=float)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name} must be a {shape[0]}x{shape[1]} array of real numbers: {error}") from None
    if matrix.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {matrix.shape}")
    bad = np.argwhere(~np.isfinite(matrix))
    if bad.size:
        i, j = bad[0]
        raise ValueError(f"{name}[{i}, {j}] = {matrix[i, j]!r} is not finite: every entry must be a finite number")
    matrix.setflags(write=False)
    return matrix


def check_symmetric(name: str, matrix: np.ndarray, labels: tuple[str, ...]) -> None:
    """Raise `ValueError` naming the first pair of entries that breaks symmetry."""
    tolerance = 1e-9 * max(float(np.max(np.abs(matrix))), 1.0)
    for i in range(matrix.shape[0]):
        for j in range(i + 1, matrix.shape[1]):
            if abs(matrix[i, j] - matrix[j, i]) > tolerance:
                raise ValueError(
                    f"{name} must be symmetric: the {labels[i]}-{labels[j]} entries differ, "
                    f"[{i}, {j}] = {matrix[i, j]:g} but [{j}, {i}] = {matrix[j, i]:g}"
                )


DEFINITE_MARGIN = 1e-12
"""A symmetric matrix counts as positive definite if its smallest eigenvalue exceeds this
fraction of its largest diagonal entry (semi-definite: is above minus that): round-off of the
eigen-solve, no more."""


def check_definite(name: str, matrix: np.ndarray, labels: tuple[str, ...], *, semi: bool) -> None:
    """Raise `ValueError` if the symmetric `matrix` is not positive (semi-)definite.

    The message names the offending diagonal rate, or the coupling rate that exceeds the
    geometric mean of the two rates it couples, which is what a designer can act on.
    """
    kind = "positive semi-definite" if semi else "positive definite"
    n = matrix.shape[0]
    for i in range(n):
        if matrix[i, i] < 0 or (not semi and matrix[i, i] == 0):
            relation = ">= 0" if semi else "> 0"
            raise ValueError(f"{name}: the {labels[i]} rate [{i}, {i}] = {matrix[i, i]:g} must be {relation}")
    # Round-off of a corner-to-modal conversion can put a coupling a hair over its limit when
    # a damper is zero (the limit is then exact): allow that hair, not more.
    slack = 1e-9 * max(float(np.max(np.abs(np.diag(matrix)))), 1e-300)
    for i in range(n):
        for j in range(i + 1, n):
            limit = math.sqrt(matrix[i, i] * matrix[j, j])
            coupling = abs(matrix[i, j])
            if coupling > limit + (slack if semi else 0.0) or (not semi and coupling == limit and coupling > 0):
                raise ValueError(
                    f"{name} must be {kind}: the {labels[i]}-{labels[j]} coupling rate [{i}, {j}] = "
                    f"{matrix[i, j]:g} is outside the allowed range (-{limit:g}, {limit:g}), "
                    f"the geometric mean of the {labels[i]} and {labels[j]} rates"
                )
    smallest = float(np.linalg.eigvalsh(matrix)[0])
    scale = max(float(np.max(np.abs(np.diag(matrix)))), 1e-300)
    if smallest < -DEFINITE_MARGIN * scale or (not semi and smallest <= DEFINITE_MARGIN * scale):
        raise ValueError(
            f"{name} must be {kind}: its smallest eigenvalue is {smallest:g}; "
            "the coupling rates together are too large for the modal rates"
        )
