"""Natural modes: eigenvalues paired into modes, each named by where its kinetic energy is.

An underdamped mode is a complex-conjugate pair of eigenvalues; an overdamped one (heavy
absolute damping does this) is a pair of real eigenvalues, reported with damping ratio > 1
and no damped frequency rather than as two spurious modes.
"""

from __future__ import annotations

import html
import itertools
import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pandas as pd
import scipy.linalg
import scipy.optimize

from .display import html_summary, name_list, quantity, summary
from .full_car import full_car_system
from .linear_system import SecondOrderSystem
from .modal import modal_transform
from .parameters import Vehicle
from .renames import RenamedKeys
from .stability import Stability, stability_of, zero_tolerance
from .suspension import Suspension

FULL_CAR_MODE_NAMES: tuple[str, ...] = (
    "body heave",
    "body pitch",
    "body roll",
    "wheel hop heave",
    "wheel hop pitch",
    "wheel hop roll",
    "wheel hop warp",
)
FULL_CAR_SHAPE_COORDINATES: tuple[str, ...] = (
    "body_heave",
    "body_pitch",
    "body_roll",
    "wheel_heave",
    "wheel_pitch",
    "wheel_roll",
    "wheel_warp",
)


@dataclass(frozen=True)
class _Candidate:
    """One complex pair (represented by its upper eigenvalue) or one real eigenvalue."""

    eigenvalues: tuple[complex, ...]
    shape: np.ndarray  # in the named coordinates
    energy: np.ndarray  # kinetic-energy share per named coordinate, sums to 1


def _candidates(values: np.ndarray, shapes: np.ndarray, modal_mass: np.ndarray) -> list[_Candidate]:
    tolerance = 1e-9 * max(float(np.max(np.abs(values))), 1.0)
    weights = np.diag(modal_mass) / np.max(np.diag(modal_mass))  # relative, so tiny masses do not underflow
    candidates = []
    for k, value in enumerate(values):
        if value.imag < -tolerance:
            continue  # the conjugate of a pair already taken
        shape = shapes[:, k]
        energy = np.abs(shape) ** 2 * weights
        energy = energy / energy.sum()
        dominant = int(np.argmax(energy))
        shape = shape / shape[dominant]
        real_value = abs(value.imag) <= tolerance
        candidates.append(_Candidate((complex(value.real, 0.0) if real_value else complex(value),), shape, energy))
    return candidates


def _assign(candidates: list[_Candidate], n_names: int) -> list[list[_Candidate]]:
    """Give each name either one complex pair or two real eigenvalues, maximising the total
    energy share of each mode in its name's coordinate (exact: tries every split of names)."""
    pairs = [c for c in candidates if c.eigenvalues[0].imag != 0]
    reals = [c for c in candidates if c.eigenvalues[0].imag == 0]
    if len(pairs) + len(reals) // 2 != n_names or len(reals) % 2:
        raise RuntimeError(f"cannot pair {len(candidates)} eigenvalue groups into {n_names} modes")
    best, best_score = None, -np.inf
    for pair_names in itertools.combinations(range(n_names), len(pairs)):
        real_names = [n for n in range(n_names) if n not in pair_names]
        score, groups = 0.0, {}
        if pairs:
            cost = -np.array([[c.energy[n] for n in pair_names] for c in pairs])
            rows, cols = scipy.optimize.linear_sum_assignment(cost)
            score -= cost[rows, cols].sum() * 2
            for r, col in zip(rows, cols, strict=True):
                groups[pair_names[col]] = [pairs[r]]
        if reals:
            slots = [n for n in real_names for _ in range(2)]
            cost = -np.array([[c.energy[n] for n in slots] for c in reals])
            rows, cols = scipy.optimize.linear_sum_assignment(cost)
            score -= cost[rows, cols].sum()
            for r, col in zip(rows, cols, strict=True):
                groups.setdefault(slots[col], []).append(reals[r])
        if score > best_score:
            best, best_score = groups, score
    return [best[n] for n in range(n_names)]


def _mode_row(name: str, group: list[_Candidate], coordinates: tuple[str, ...], index: int, zero_real: float) -> dict:
    """The row of one mode; a real part within `zero_real` [1/s] of zero is round-off, so
    that mode's damping ratio is 0 (not -5e-17)."""
    if len(group) == 1:  # complex pair: s = -zeta wn +/- j wd
        value = group[0].eigenvalues[0]
        natural = abs(value)
        damped = abs(value.imag)
        ratio = 0.0 if abs(value.real) <= zero_real else -value.real / natural
        shape, energy, eigenvalues = group[0].shape, group[0].energy, (value, value.conjugate())
    else:  # two real roots s1, s2 of s^2 + 2 zeta wn s + wn^2
        s1, s2 = sorted((c.eigenvalues[0].real for c in group), key=abs)
        natural = float(np.sqrt(abs(s1 * s2)))
        damped = 0.0
        ratio = -(s1 + s2) / (2 * natural)
        # Of the two real roots' shapes, the one that is most this mode's own says most about it
        # (with heavy relative damping one root of "wheel hop" moves the body almost alone).
        own = max(group, key=lambda c: c.energy[index])
        shape, energy, eigenvalues = own.shape, own.energy, (complex(s1), complex(s2))
    row = {
        "name": name,
        "natural_freq_hz": natural / (2 * np.pi),
        "damped_freq_hz": damped / (2 * np.pi),
        "damping_ratio": ratio,
        "energy_share": float(energy[index]),
        "overdamped": len(group) == 2,
        "eigenvalues": eigenvalues,
    }
    row.update({coordinate: complex(shape[k]) for k, coordinate in enumerate(coordinates)})
    return row


MODE_SUMMARY_COLUMNS: tuple[str, ...] = (
    "name",
    "natural_freq_hz",
    "damped_freq_hz",
    "undamped_freq_hz",
    "damping_ratio",
    "energy_share",
)
"""The columns of a modes table a person reads first, in the order it prints them."""


class ModesTable(pd.DataFrame):
    """The modes as a DataFrame (one row per mode) that prints only `MODE_SUMMARY_COLUMNS`.

    Every column is still there: `table["body_pitch"]`, `table.eigenvalues`; `table.shapes` is
    the complex mode shapes alone, indexed by mode name, and `table.summary()` the printed
    columns as a plain DataFrame. A frame derived from it (a selection, a sort) is a plain
    DataFrame and prints in full.
    """

    @property
    def _constructor(self) -> type[pd.DataFrame]:
        return pd.DataFrame

    def summary(self) -> pd.DataFrame:
        """Name, natural and damped frequency [Hz], damping ratio and energy share of each mode."""
        return pd.DataFrame(self[list(MODE_SUMMARY_COLUMNS)])

    @property
    def shapes(self) -> pd.DataFrame:
        """The complex mode shapes, one row per mode (by name), one column per coordinate."""
        return pd.DataFrame(self.set_index("name")[list(self.attrs["shape_columns"])])

    def _footer(self) -> str:
        shapes = self.attrs["shape_columns"]
        hidden = [c for c in self.columns if c not in MODE_SUMMARY_COLUMNS and c not in shapes]
        return (
            f"{self.attrs['stability'].message}; not shown: {', '.join(hidden)} and the complex mode shapes "
            f"({name_list(shapes, 4)}) in .shapes"
        )

    def __repr__(self) -> str:
        table = self.summary().to_string(index=False, float_format=lambda x: f"{x:.4g}")
        return f"{table}\n{self._footer()}"

    def _repr_html_(self) -> str:
        table = self.summary().to_html(index=False, float_format=lambda x: f"{x:.4g}")
        return f"<div>{table}<p>{html.escape(self._footer())}</p></div>"


def _undamped_freq_hz(
    system: SecondOrderSystem, coordinate_transform: np.ndarray, modal_mass: np.ndarray, n_names: int
) -> list[float]:
    """The natural frequency [Hz] of each named mode of the system without its damping,
    K v = w^2 M v, in the order of the names (each undamped mode named as the damped ones
    are, by where its kinetic energy is); NaN for all if the stiffness is not positive definite."""
    try:
        omega_squared, vectors = scipy.linalg.eigh(system.stiffness, system.mass)
    except (np.linalg.LinAlgError, ValueError):
        return [math.nan] * n_names
    if np.any(omega_squared <= 0):
        return [math.nan] * n_names
    values = 1j * np.sqrt(omega_squared)
    groups = _assign(_candidates(values, coordinate_transform @ vectors, modal_mass), n_names)
    return [abs(group[0].eigenvalues[0]) / (2 * np.pi) for group in groups]


def system_modes(
    system: SecondOrderSystem,
    coordinate_transform: np.ndarray,
    mode_names: tuple[str, ...],
    coordinates: tuple[str, ...],
    design: tuple = (),
) -> ModesTable:
    """The modes of `system`, shapes expressed in y = coordinate_transform @ q, mode k named
    `mode_names[k]` after coordinate k. Sorted by natural frequency."""
    values, vectors = system.eigen()
    shapes = coordinate_transform @ vectors
    inverse = np.linalg.inv(coordinate_transform)
    modal_mass = inverse.T @ system.mass @ inverse
    groups = _assign(_candidates(values, shapes, modal_mass), len(mode_names))
    zero_real = float(zero_tolerance(values))
    rows = [_mode_row(mode_names[k], group, coordinates, k, zero_real) for k, group in enumerate(groups)]
    undamped = _undamped_freq_hz(system, coordinate_transform, modal_mass, len(mode_names))
    for k, row in enumerate(rows):
        row["undamped_freq_hz"] = undamped[k]
    frame = ModesTable(pd.DataFrame(rows).sort_values("natural_freq_hz", ignore_index=True))
    frame.attrs["stability"] = stability_of(values, design)
    frame.attrs["shape_columns"] = coordinates
    return frame


def _full_car_coordinates(vehicle: Vehicle) -> np.ndarray:
    """y = (H, P, R, HU, PU, RU, WU) = T q: the body as it is, the wheels through TF."""
    transform = np.zeros((7, 7))
    transform[:3, :3] = np.eye(3)
    transform[3:, 3:] = modal_transform(vehicle)
    return transform


def modes(vehicle: Vehicle, suspension: Suspension) -> ModesTable:
    """The seven natural modes of the full car, sorted by natural frequency.

    Columns: `name` (where the mode's kinetic energy is: body heave, pitch, roll; wheel hop
    heave, pitch, roll, warp), `natural_freq_hz` (|lambda| / 2 pi of the damped system: with
    heavy damping a few per cent above the undamped frequency), `damped_freq_hz`
    (Im lambda / 2 pi, 0 if overdamped), `undamped_freq_hz` (sqrt of K v = w^2 M v, the same
    car without its dampers, over 2 pi), `damping_ratio` (-Re lambda / |lambda|; exactly 0 for
    an undamped mode), `energy_share` (of the named coordinate: 1 means uncoupled),
    `overdamped`, `eigenvalues` [1/s], and the complex mode shape in modal coordinates
    `body_heave` [m], `body_pitch`, `body_roll` [rad], `wheel_heave` [m], `wheel_pitch`,
    `wheel_roll`, `wheel_warp` [rad], scaled so the dominant coordinate is 1.
    `frame.attrs["stability"]` is the design's `Stability`.
    """
    return system_modes(
        full_car_system(vehicle, suspension),
        _full_car_coordinates(vehicle),
        FULL_CAR_MODE_NAMES,
        FULL_CAR_SHAPE_COORDINATES,
        (vehicle, suspension),
    )


def stability(vehicle: Vehicle, suspension: Suspension) -> Stability:
    """Whether the design is stable, marginally stable (undamped) or unstable."""
    return stability_of(full_car_system(vehicle, suspension).eigen()[0], (vehicle, suspension))


@dataclass(frozen=True)
class PitchAndBounceCentres(RenamedKeys):
    """The nodes of the two body heave-pitch modes (Olley), forward of the CG [m].

    The node is where the body does not move vertically in that mode, H - x P = 0, so
    x = H / P (real part: lightly damped shapes are nearly real). The bounce centre is the
    node of the heave mode (far from the CG, +/-inf for a pure heave), the pitch centre that
    of the pitch mode (near the CG).
    """

    bounce_centre_x: float
    pitch_centre_x: float
    _renamed_keys: ClassVar[dict[str, str]] = {
        "bounce_centre_x_m": "bounce_centre_x",
        "pitch_centre_x_m": "pitch_centre_x",
    }

    def _lines(self) -> list[tuple[str, str]]:
        return [
            (
                "bounce centre",
                f"{quantity(self.bounce_centre_x, 'm', 3)} ahead of the CG (node of the body heave mode)",
            ),
            ("pitch centre", f"{quantity(self.pitch_centre_x, 'm', 3)} ahead of the CG (node of the body pitch mode)"),
        ]

    def __repr__(self) -> str:
        return summary("PitchAndBounceCentres", "nodes of the body heave and pitch modes", self._lines())

    def _repr_html_(self) -> str:
        table = pd.DataFrame(
            {"centre": ["bounce", "pitch"], "x ahead of the CG [m]": [self.bounce_centre_x, self.pitch_centre_x]}
        )
        return html_summary("PitchAndBounceCentres", "nodes of the body heave and pitch modes", [], table)


def pitch_and_bounce_centres(vehicle: Vehicle, suspension: Suspension) -> PitchAndBounceCentres:
    """The `PitchAndBounceCentres` of the design: where the body does not move vertically in
    each of its two heave-pitch modes, forward of the CG [m]."""
    return body_mode_nodes(modes(vehicle, suspension))


def body_mode_nodes(modes_frame: pd.DataFrame) -> PitchAndBounceCentres:
    """`pitch_and_bounce_centres` from a `modes` frame already computed."""
    frame = modes_frame.set_index("name")
    centres = []
    for name in ("body heave", "body pitch"):
        heave, pitch = frame.at[name, "body_heave"], frame.at[name, "body_pitch"]
        centres.append(float((heave / pitch).real) if pitch != 0 else float(np.copysign(np.inf, heave.real)))
    return PitchAndBounceCentres(*centres)
