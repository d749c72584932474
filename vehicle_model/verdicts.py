r"""Verdicts: the thesis's findings as claims checked on two designs, A and B.

Each function takes design A (the one the claim says is better, or the one that has the
feature) and design B (the reference), quarter cars or full cars (`Car`: a vehicle and its
suspension, each design on its own vehicle), computes the quantities that decide the claim and
returns a `Verdict`: those numbers with their units, and whether the claim **holds for this
car** by the rule its docstring states. The rules are fixed comparisons (A below B, nodes
moving, a share of at least one half; "below" means by more than `COMPARISON_RTOL`, so that
round-off decides nothing); they are never tuned to make a claim hold, so a claim
the model does not bear out for a car is reported as not holding, with its numbers.

- `skyhook_verdict`: the quarter car, relative against absolute (skyhook) damping (seed
  Figs. 1.7 to 1.11), with its invariant point at the wheel-hop frequency sqrt(kT / m).
- `coupling_verdict`: the body modes' pitch and bounce centres and what a heave-pitch
  coupling rate does to them (Olley).
- `decoupling_verdict`: finding 1, heave-pitch decoupling with absolute damping on a random road.
- `roll_damping_verdict`: finding 2, absolute roll damping, roll isolation and the LLTD.
- `warp_verdict`: finding 3, relative warp damping against absolute body damping under road warp.
- `semi_active_verdict`: the share of the skyhook comfort gain a damper that can only
  dissipate keeps (time domain, `simulated_ride_metrics`).

`vehicle_where_it_holds` looks for a one-parameter change of the car under which a claim
that does not hold for it does.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import scipy.optimize

from .control import SemiActive
from .frequency_grid import resonance_grid
from .full_car import frequency_response
from .modes import modes, pitch_and_bounce_centres
from .parameters import Vehicle, parameter_specs
from .quarter_car import QuarterCar, quarter_car_modes, quarter_car_response
from .renames import renamed_module_attributes
from .ride import ride_metrics
from .road import Road
from .simulated_ride import simulated_ride_metrics
from .suspension import Suspension

VERDICT_ROAD = Road.iso8608("C", speed_kmh=90.0)
"""The uneven road of the random-road verdicts: ISO 8608 class C at 90 km/h, isotropic."""

WARP_BAND_HZ: tuple[float, float] = (0.5, 30.0)
"""Band [Hz] over which `warp_verdict` takes its peaks: the body modes and wheel hop."""

INVARIANT_RTOL = 1e-6
"""Relative agreement of the two bodies' responses at the wheel-hop frequency that counts as
the same: the two are equal in exact arithmetic, so this only absorbs round-off."""

COMPARISON_RTOL = 1e-6
"""Two numbers within this relative distance count as equal, not one below the other: the
peaks and integrals are resolved to about 1e-9, so this only keeps round-off from deciding."""

SEMI_ACTIVE_SHARE = 0.5
"""The share of the active gain a semi-active damper must keep for "keeps most of it"."""


class Car(NamedTuple):
    """A full-car design: a vehicle and its suspension (a `FullCarPreset` serves as well)."""

    vehicle: Vehicle
    suspension: Suspension


@dataclass(frozen=True)
class VerdictNumber:
    """One quantity that decides a claim.

    `label` names the quantity and the design it is of ("A", "B"); `value` is in `unit`; `key`
    is a short name for code, `verdict["aw_A"]` (letters, digits and underscores).
    """

    label: str
    value: float
    unit: str
    key: str = ""


@dataclass(frozen=True)
class Verdict:
    """A claim, the rule that decides it, the numbers the rule reads and the outcome.

    numbers : tuple of VerdictNumber, in the order a table shows them.
    holds : whether the rule is met by the numbers (for this car, as given).
    """

    claim: str
    rule: str
    numbers: tuple[VerdictNumber, ...]
    holds: bool

    def __getitem__(self, key: str) -> float:
        """The value of the number whose `key` (or `label`) is `key`."""
        for number in self.numbers:
            if key in (number.key, number.label):
                return number.value
        raise KeyError(f"no number {key!r}: allowed {', '.join(self.keys())}")

    def keys(self) -> tuple[str, ...]:
        """The numbers' short keys, in table order."""
        return tuple(number.key for number in self.numbers)

    @property
    def wording(self) -> str:
        """What the page says: 'holds for this car' or 'does not hold for this car'."""
        return "holds for this car" if self.holds else "does not hold for this car"

    def __repr__(self) -> str:
        rows = "; ".join(f"{n.label} = {n.value:.4g} {n.unit}" for n in self.numbers)
        return f"<Verdict {self.wording}: {self.claim} ({rows})>"


def below(x: float, y: float) -> bool:
    """Whether `x` is below `y` by more than `COMPARISON_RTOL` of the larger magnitude."""
    return x < y - COMPARISON_RTOL * max(abs(x), abs(y))


def refined_peak(freq_hz: np.ndarray, magnitude: np.ndarray, response) -> float:
    """The largest of `response(f)` (a scalar magnitude), searched near the largest sample of
    `magnitude` on `freq_hz` between its neighbours (bounded Brent search, to about 1e-10 Hz)."""
    i = int(np.argmax(magnitude))
    low, high = freq_hz[max(i - 1, 0)], freq_hz[min(i + 1, len(freq_hz) - 1)]
    if high <= low:
        return float(magnitude[i])
    best = scipy.optimize.minimize_scalar(
        lambda f: -response(f), bounds=(low, high), method="bounded", options={"xatol": 1e-10}
    )
    return float(max(-best.fun, magnitude[i]))


# --- the quarter car ---------------------------------------------------------------------------


def wheel_hop_invariant_hz(car: QuarterCar) -> float:
    """sqrt(kT / m) / (2 pi) [Hz]: where the wheel on its tire alone is resonant, so the tire
    force balances the wheel's inertia and the body moves as -kT zr / (M w^2) = -(m / M) zr,
    whatever acts between body and wheel."""
    return math.sqrt(car.tire_rate / car.unsprung_mass) / (2 * math.pi)


def _undamped_body_hz(car: QuarterCar) -> float:
    """The lower undamped natural frequency [Hz] of the quarter car (its body mode)."""
    mass = np.diag([car.sprung_mass, car.unsprung_mass])
    k, kt = car.spring_rate, car.tire_rate
    stiffness = np.array([[k, -k], [-k, k + kt]])
    return float(np.sqrt(np.min(np.linalg.eigvals(np.linalg.solve(mass, stiffness)).real)) / (2 * np.pi))


def _quarter_body_magnitude(car: QuarterCar, low_hz: float, high_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """|zb / zr| on a grid over [low_hz, high_hz] that resolves the car's resonances."""
    table = quarter_car_modes(car)
    grid = resonance_grid(
        low_hz, high_hz, n_base=800, resonances=zip(table["natural_freq_hz"], table["damping_ratio"], strict=True)
    )
    return grid, np.abs(quarter_car_response(car, grid)["body_heave", "road"])


def band_rms(freq_hz: np.ndarray, magnitude: np.ndarray) -> float:
    """sqrt(int |H|^2 df / (f1 - f0)) over the grid (trapezoidal): the r.m.s. response in the
    band to a road input of flat unit spectrum over it."""
    return float(np.sqrt(np.trapezoid(magnitude**2, freq_hz) / (freq_hz[-1] - freq_hz[0])))


def skyhook_verdict(a: QuarterCar, b: QuarterCar) -> Verdict:
    """Absolute (skyhook) damping A against relative damping B on the quarter car.

    With f_b the undamped body frequency of B and f_h = sqrt(kT / m) / (2 pi) of A:
    the body peak is the largest |zb / zr| in [f_b / 2, 2 f_b]; the isolation above the body
    resonance is the r.m.s. of |zb / zr| over [2 f_b, f_h / 2] (`band_rms`); the invariant
    point is |zb / zr| at f_h, where both cars give m / M if their masses and tire agree.

    Holds when A's isolation r.m.s. is below B's, A's body peak is not above B's, and the
    two responses at f_h agree to `INVARIANT_RTOL`.
    """
    body_hz, hop_hz = _undamped_body_hz(b), wheel_hop_invariant_hz(a)
    numbers, peaks, isolation = [], {}, {}
    for name, car in (("A", a), ("B", b)):
        freq, magnitude = _quarter_body_magnitude(car, body_hz / 2, 2 * body_hz)
        peaks[name] = refined_peak(
            freq, magnitude, lambda f, car=car: abs(quarter_car_response(car, [f])["body_heave", "road"][0])
        )
        freq, magnitude = _quarter_body_magnitude(car, 2 * body_hz, hop_hz / 2)
        isolation[name] = band_rms(freq, magnitude)
    at_hop = {
        name: float(np.abs(quarter_car_response(car, [hop_hz])["body_heave", "road"][0]))
        for name, car in (("A", a), ("B", b))
    }
    numbers = [
        VerdictNumber("body frequency f_b, B", body_hz, "Hz", "body_hz_B"),
        VerdictNumber("body peak |zb/zr| near f_b, A", peaks["A"], "-", "body_peak_A"),
        VerdictNumber("body peak |zb/zr| near f_b, B", peaks["B"], "-", "body_peak_B"),
        VerdictNumber("r.m.s. |zb/zr| from 2 f_b to f_h/2, A", isolation["A"], "-", "isolation_A"),
        VerdictNumber("r.m.s. |zb/zr| from 2 f_b to f_h/2, B", isolation["B"], "-", "isolation_B"),
        VerdictNumber("wheel-hop frequency f_h = sqrt(kT/m), A", hop_hz, "Hz", "hop_hz_A"),
        VerdictNumber("|zb/zr| at f_h, A", at_hop["A"], "-", "at_hop_A"),
        VerdictNumber("|zb/zr| at f_h, B", at_hop["B"], "-", "at_hop_B"),
        VerdictNumber("m/M, A", a.unsprung_mass / a.sprung_mass, "-", "mass_ratio_A"),
    ]
    invariant = math.isclose(at_hop["A"], at_hop["B"], rel_tol=INVARIANT_RTOL)
    return Verdict(
        claim="Absolute damping isolates the body better above its resonance with no penalty at it; "
        "at the wheel-hop frequency no damping between body and wheel changes the body's response.",
        rule="A's r.m.s. above the resonance < B's, A's body peak <= B's, and |zb/zr| at f_h equal",
        numbers=tuple(numbers),
        holds=below(isolation["A"], isolation["B"]) and not below(peaks["B"], peaks["A"]) and invariant,
    )


# --- the full car --------------------------------------------------------------------------------


def coupling_verdict(a: Car, b: Car) -> Verdict:
    """What heave-pitch coupling does to the body modes: A coupled, B less coupled (or not).

    The bounce and pitch centres are the nodes of the body heave and pitch modes
    (`pitch_and_bounce_centres`, forward of the CG). A heave-pitch coupling rate mixes the two
    modes: it brings the bounce centre in from far away and moves the pitch centre off the CG.

    Holds when A's bounce centre is nearer the CG than B's and A's pitch centre farther from it.
    """
    centres = {name: pitch_and_bounce_centres(car.vehicle, car.suspension) for name, car in (("A", a), ("B", b))}
    tables = {name: modes(car.vehicle, car.suspension).set_index("name") for name, car in (("A", a), ("B", b))}
    numbers = []
    for name in ("A", "B"):
        numbers.append(
            VerdictNumber(
                f"bounce centre, ahead of the CG, {name}",
                centres[name].bounce_centre_x,
                "m",
                f"bounce_centre_{name}",
            )
        )
    for name in ("A", "B"):
        numbers.append(
            VerdictNumber(
                f"pitch centre, ahead of the CG, {name}", centres[name].pitch_centre_x, "m", f"pitch_centre_{name}"
            )
        )
    for mode in ("body heave", "body pitch"):
        for name in ("A", "B"):
            key = f"{mode.removeprefix('body ')}_hz_{name}"
            numbers.append(
                VerdictNumber(f"{mode} frequency, {name}", tables[name].at[mode, "natural_freq_hz"], "Hz", key)
            )
    bounce = {name: abs(centres[name].bounce_centre_x) for name in "AB"}
    pitch = {name: abs(centres[name].pitch_centre_x) for name in "AB"}
    holds = below(bounce["A"], bounce["B"]) and below(pitch["B"], pitch["A"])
    return Verdict(
        claim="A heave-pitch coupling rate mixes the body's heave and pitch modes: the bounce centre "
        "comes in from far away and the pitch centre moves off the CG.",
        rule="|bounce centre| of A < that of B, and |pitch centre| of A > that of B",
        numbers=tuple(numbers),
        holds=holds,
    )


def decoupling_verdict(a: Car, b: Car, road: Road = VERDICT_ROAD) -> Verdict:
    """Finding 1: with absolute damping, decoupled heave and pitch (A) against coupled (B).

    On `road` (r.m.s. over `RIDE_BAND_HZ`, `ride_metrics`): the W_k-weighted driver
    acceleration a_w and the fore/aft tire load transfer.

    Holds when A's a_w is below B's and A's fore/aft transfer r.m.s. is below B's.
    """
    metrics = {name: ride_metrics(car.vehicle, car.suspension, road) for name, car in (("A", a), ("B", b))}
    numbers = (
        *(VerdictNumber(f"driver a_w (W_k), {n}", metrics[n].weighted_accel_rms, "m/s^2", f"aw_{n}") for n in "AB"),
        *(
            VerdictNumber(f"fore/aft load transfer r.m.s., {n}", metrics[n].fore_aft_transfer_rms, "N", f"fore_aft_{n}")
            for n in "AB"
        ),
        *(
            VerdictNumber(f"body pitch r.m.s., {n}", math.degrees(metrics[n].body_pitch_rms), "deg", f"pitch_{n}")
            for n in "AB"
        ),
    )
    m_a, m_b = metrics["A"], metrics["B"]
    return Verdict(
        claim="With absolute damping, decoupling heave and pitch improves body isolation and reduces "
        f"fore/aft tire load transfer on an uneven road ({road}).",
        rule="a_w of A < a_w of B, and fore/aft transfer r.m.s. of A < that of B",
        numbers=numbers,
        holds=below(m_a.weighted_accel_rms, m_b.weighted_accel_rms)
        and below(m_a.fore_aft_transfer_rms, m_b.fore_aft_transfer_rms),
    )


def roll_damping_verdict(a: Car, b: Car, road: Road = VERDICT_ROAD) -> Verdict:
    """Finding 2: absolute roll damping (A) against none (B), on `road`.

    R.m.s. over `RIDE_BAND_HZ` (`ride_metrics`) of the body roll and of the lateral load
    transfer difference between the axles (LLTD).

    Holds when A's roll r.m.s. is below B's and A's LLTD r.m.s. is above B's (the claim
    has two halves: the gain and its price).
    """
    metrics = {name: ride_metrics(car.vehicle, car.suspension, road) for name, car in (("A", a), ("B", b))}
    numbers = (
        *(
            VerdictNumber(f"body roll r.m.s., {n}", math.degrees(metrics[n].body_roll_rms), "deg", f"roll_{n}")
            for n in "AB"
        ),
        *(VerdictNumber(f"LLTD r.m.s., {n}", metrics[n].lltd_rms, "N", f"lltd_{n}") for n in "AB"),
    )
    m_a, m_b = metrics["A"], metrics["B"]
    return Verdict(
        claim="Absolute roll damping improves body roll isolation but increases the effect of road "
        f"disturbances on the lateral load transfer difference between the axles ({road}).",
        rule="roll r.m.s. of A < that of B, and LLTD r.m.s. of A > that of B",
        numbers=numbers,
        holds=below(m_a.body_roll_rms, m_b.body_roll_rms) and below(m_b.lltd_rms, m_a.lltd_rms),
    )


def _peak(vehicle: Vehicle, suspension: Suspension, output: str, road_input: str) -> float:
    table = modes(vehicle, suspension)
    grid = resonance_grid(
        *WARP_BAND_HZ, n_base=800, resonances=zip(table["natural_freq_hz"], table["damping_ratio"], strict=True)
    )
    magnitude = np.abs(frequency_response(vehicle, suspension, grid)[output, road_input])
    return refined_peak(
        grid, magnitude, lambda f: abs(frequency_response(vehicle, suspension, [f])[output, road_input][0])
    )


def warp_verdict(a: Car, b: Car) -> Verdict:
    """Finding 3: under road warp, more relative damping (A) against absolute body damping (B).

    Peaks over `WARP_BAND_HZ` of the responses to a unit road warp of the LLTD and of the
    driver's vertical acceleration.

    Holds when both of A's peaks are below B's.
    """
    numbers, peaks = [], {}
    for output, label, unit, key in (
        ("lltd", "LLTD", "N/rad", "lltd_peak"),
        ("driver_accel", "driver acceleration", "m/s^2/rad", "accel_peak"),
    ):
        for name, car in (("A", a), ("B", b)):
            peaks[output, name] = _peak(car.vehicle, car.suspension, output, "warp")
            numbers.append(
                VerdictNumber(f"peak |{label} / road warp|, {name}", peaks[output, name], unit, f"{key}_{name}")
            )
    return Verdict(
        claim="For a road warp input, more relative damping beats absolute body damping.",
        rule="peak |LLTD / warp| and peak |driver acceleration / warp| of A both < those of B",
        numbers=tuple(numbers),
        holds=all(below(peaks[o, "A"], peaks[o, "B"]) for o in ("lltd", "driver_accel")),
    )


def semi_active_verdict(
    active: Car,
    passive: Car,
    road: Road = VERDICT_ROAD,
    semi_active: SemiActive | None = None,
    *,
    record_s: float = 20.0,
    seed: int = 0,
) -> Verdict:
    """Active skyhook (A) against a passive car (B), and a semi-active damper that follows A's
    skyhook law but can only dissipate (`SemiActive`, clipped skyhook; default limits).

    All three drive the same realization of `road` (`simulated_ride_metrics`, `record_s` [s],
    `seed`); share = (a_w passive - a_w semi-active) / (a_w passive - a_w active).

    Holds when the active car's a_w is below the passive car's and the share is at least
    `SEMI_ACTIVE_SHARE`.
    """
    law = SemiActive() if semi_active is None else semi_active
    runs = {
        "A": simulated_ride_metrics(active.vehicle, active.suspension, road, record_s=record_s, seed=seed),
        "B": simulated_ride_metrics(passive.vehicle, passive.suspension, road, record_s=record_s, seed=seed),
        "semi": simulated_ride_metrics(
            active.vehicle, active.suspension, road, control=law, record_s=record_s, seed=seed
        ),
    }
    aw = {name: run.weighted_accel_rms for name, run in runs.items()}
    gain = aw["B"] - aw["A"]
    share = (aw["B"] - aw["semi"]) / gain if gain > 0 else math.nan
    numbers = (
        VerdictNumber("driver a_w (W_k), A active", aw["A"], "m/s^2", "aw_active"),
        VerdictNumber("driver a_w (W_k), A semi-active", aw["semi"], "m/s^2", "aw_semi_active"),
        VerdictNumber("driver a_w (W_k), B passive", aw["B"], "m/s^2", "aw_passive"),
        VerdictNumber("share of the active gain kept", share, "-", "share_kept"),
        VerdictNumber("actuator mean power, A active", runs["A"].actuator_power_total_mean, "W", "power_active"),
        VerdictNumber("semi-active damping, least, front", law.min_damping_front, "N s/m", "min_damping_front"),
        VerdictNumber("semi-active damping, least, rear", law.min_damping_rear, "N s/m", "min_damping_rear"),
        VerdictNumber("semi-active damping, most, front", law.max_damping_front, "N s/m", "max_damping_front"),
        VerdictNumber("semi-active damping, most, rear", law.max_damping_rear, "N s/m", "max_damping_rear"),
    )
    return Verdict(
        claim="A damper that can only dissipate keeps most of the comfort an active skyhook gains "
        f"over the passive car ({road}).",
        rule=f"a_w of A active < a_w of B, and the share kept >= {SEMI_ACTIVE_SHARE:g}",
        numbers=numbers,
        holds=below(aw["A"], aw["B"]) and share >= SEMI_ACTIVE_SHARE,
    )


# --- where a claim holds ---------------------------------------------------------------------

VEHICLE_SEARCH_FACTORS: tuple[float, ...] = (0.75, 1.25, 0.5, 1.5, 2.0)
"""The factors `vehicle_where_it_holds` scales a vehicle parameter by, smallest change first."""


@dataclass(frozen=True)
class VehicleChange:
    """A change of one vehicle parameter, made to A and B alike, under which a claim holds."""

    field: str
    factor: float
    vehicle_a: Vehicle
    vehicle_b: Vehicle
    verdict: Verdict


def vehicle_where_it_holds(
    verdict_function: Callable[..., Verdict],
    a: Car,
    b: Car,
    *args: Any,
    factors: tuple[float, ...] = VEHICLE_SEARCH_FACTORS,
) -> VehicleChange | None:
    """The first one-parameter change of the vehicle under which `verdict_function(A, B, *args)`
    holds, or None.

    Each `Vehicle` field in turn (in its declared order) is multiplied by each of `factors`
    (the outer loop, so the smallest change comes first), on A's and B's vehicles alike, keeping
    the value within the field's slider range (real cars) and skipping cars the model refuses
    (a seat off the car). The verdict's rule is the function's own: the search changes the car,
    never the rule.
    """
    for factor in factors:
        for spec in parameter_specs(Vehicle):
            vehicles = []
            for car in (a, b):
                value = getattr(car.vehicle, spec.name) * factor
                if not spec.slider_min <= value <= spec.slider_max:
                    break
                try:
                    vehicles.append(dataclasses.replace(car.vehicle, **{spec.name: value}))
                except ValueError:
                    break
            if len(vehicles) < 2:
                continue
            changed = (Car(vehicles[0], a.suspension), Car(vehicles[1], b.suspension))
            verdict = verdict_function(*changed, *args)
            if verdict.holds:
                return VehicleChange(spec.name, factor, vehicles[0], vehicles[1], verdict)
    return None


__getattr__ = renamed_module_attributes(__name__, {"SEARCH_FACTORS": "VEHICLE_SEARCH_FACTORS"}, globals())
