"""What the page's terms mean, written once: the figures, tables and road view quote these.

The thesis is K. M. Malek's M.S. thesis (MIT, 1985), whose 7-DOF model the library follows;
the page uses its names (LLTD, the modal coordinates H, P, R, HU, PU, RU, WU).
"""

from __future__ import annotations

THESIS = "the thesis (K. M. Malek, MIT 1985)"

LLTD_MEANING = "the front axle's lateral tire load transfer minus the rear's, (F2 − F1)/2 − (F3 − F4)/2"
LLTD_NOT = "not the front axle's share of the total transfer in % that the handling literature calls LLTD"


def lltd(unit: str) -> str:
    """What LLTD means, with the unit it is shown in ("N per unit road input", "N r.m.s.")."""
    return f"LLTD, the lateral load transfer difference of {THESIS}: {LLTD_MEANING}, in {unit}; {LLTD_NOT}"


LLTD_SHORT = "LLTD (the thesis's): front axle's lateral load transfer minus the rear's, N per unit input"
"""One line for a figure's legend; `lltd` in full where there is room (hover help, notes)."""

CROSS = "(cross): response to road input in another mode (pitch due to road heave, say), through asymmetry or coupling"
EXACT_ZERO = "≡ 0: exactly zero for this design (by symmetry: round-off at every frequency), so not drawn"

ENERGY_SHARE = (
    "Energy share: the share of the mode's kinetic energy in the coordinate it is named after "
    "(100 % means that coordinate moves alone)."
)
SHAPE_COORDINATES = (
    "Mode shapes in the thesis's modal coordinates: H, P, R the body's heave [m], pitch and roll [rad]; "
    "HU, PU, RU, WU the unsprung masses' (wheels') heave [m], pitch, roll and warp [rad]; "
    "scaled so the mode's own coordinate is 1, a complex entry written magnitude∠phase."
)

CONTACT_LOSS = (
    "Time without load: the Gaussian share of time a tire's dynamic load would exceed its static load, "
    "Φ(−1/DLC), with DLC the r.m.s. dynamic load / static load"
)
