"""The four corners, 1..4 clockwise from above starting at the left front, and how a result
holds one number per corner."""

from __future__ import annotations

import numpy as np

CORNER_NAMES: tuple[str, str, str, str] = ("LF", "RF", "RR", "LR")


def corner_array(values: object) -> np.ndarray:
    """Four values of corners 1..4 (LF, RF, RR, LR) as a read-only float array, shape (4,):
    how every result gives a per-corner quantity, so that `1e3 * travel` and `travel.max()` work."""
    array = np.array(values, dtype=float).reshape(4)
    array.setflags(write=False)
    return array
