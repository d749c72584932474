r"""Ride on a random road: the PSD and r.m.s. of every output, comfort and road-holding numbers.

With H(f) the complex response of the outputs to the modal road inputs (`frequency_response`)
and S_QR(f) the cross-spectra of those inputs (`Road.modal_csd`), the one-sided PSD of the
outputs is the diagonal of S_y = H S_QR H^*, computed for all channels and frequencies in one
einsum. Besides the channels of `OUTPUT_NAMES` the result has

- `driver_accel_weighted`: the driver's vertical acceleration weighted by ISO 2631-1 W_k;
- `susp_compression_1` .. `susp_compression_4`: suspension compression at each corner
  (LF, RF, RR, LR), zs = inv(TF) QS from the modal `susp_*` channels (the rattle space used).

R.m.s. values integrate the one-sided PSD over the band `RIDE_BAND_HZ` = 0.1-100 Hz by the
trapezoidal rule on `ride_frequency_grid`: 50 log-spaced points per decade, merged with a
uniform grid fine enough (8 points per period V/w) to follow the ripple that the wheelbase
delay puts on the spectra (capped at 4000 points, so the ripple goes unresolved only below
about 2 km/h, where every response is negligible), plus 16 points around the peak of each
of the design's modes, and for a lightly damped mode (damping ratio under 0.075) points over
its peak and flanks out to 0.3 f_n (`flank_points`): about 350 points at highway speed (800 to
1100 for a car whose least damping ratio is 0.023 to 0.0045), within 0.1 % of a 400 000-point
integral at any damping (without the flank points 0.47 % too high at 0.023, 2.4 % at 0.0045).
The band holds the W_k band limits (0.4 and 100 Hz), the body modes and wheel hop. Below the
body modes the body follows the road: the displacement r.m.s. (body heave, pitch, roll)
include the road's own long wavelengths down to the band's lower edge, so they depend on that
edge; accelerations, tire loads and suspension travel hardly do.

Cost of an active design: `actuator_force_1..4` is the absolute-damping force fa = Bc zb' at
each corner (a channel of `OUTPUT_NAMES`), and the mean power the actuator delivers to the car,
E[-fa zs'], comes from the cross-spectrum of the force and the compression rate zs',
-int Re(H_fa S_QR H_zs'^*) df with H_zs' = j 2 pi f H_zs. It can be negative: the body's
absolute velocity and the compression rate are correlated, so on average the actuator may
absorb more than it supplies.

Road holding: the dynamic load coefficient of tire i is DLC_i = rms(F_i) / F_static,i; a
Gaussian dynamic load leaves the tire unloaded (F_i < -F_static,i) for the share of time
Phi(-1 / DLC_i).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import scipy.special

from .comfort import comfort_reaction, wk_weighting
from .corners import corner_array
from .display import freq_range, html_summary, name_list, quantities, quantity, summary
from .frequency_grid import PEAK_DAMPING_FLOOR, PEAK_REACH_HALF_WIDTHS, peak_points
from .full_car import OUTPUT_LABELS, OUTPUT_NAMES, OUTPUT_UNITS, full_car_system
from .modal import CORNER_NAMES, inverse_modal_transform
from .parameters import Vehicle, static_tire_loads
from .renames import renamed
from .ride_summary import body_ride_frequencies, static_compression
from .road import Road
from .stability import UnstableDesignError, stability_of
from .suspension import Suspension
from .validation import check_number

RIDE_BAND_HZ: tuple[float, float] = (0.1, 100.0)
"""Default frequency band [Hz] of every r.m.s. value."""

CORNER_COMPRESSION_NAMES: tuple[str, ...] = tuple(f"susp_compression_{i}" for i in range(1, 5))

ROAD_RESPONSE_UNITS: dict[str, str] = {
    **OUTPUT_UNITS,
    "driver_accel_weighted": "m/s^2",
    **dict.fromkeys(CORNER_COMPRESSION_NAMES, "m"),
}
"""Every channel of a `RoadResponse` with the unit of its r.m.s. value."""

ROAD_RESPONSE_CHANNELS: tuple[str, ...] = tuple(ROAD_RESPONSE_UNITS)

ROAD_RESPONSE_LABELS: dict[str, str] = {
    **OUTPUT_LABELS,
    "driver_accel_weighted": "Driver vertical acceleration, ISO 2631-1 W_k weighted",
    **{
        name: f"Suspension compression {name[-1]} ({corner})"
        for name, corner in zip(CORNER_COMPRESSION_NAMES, CORNER_NAMES, strict=True)
    },
}

_DRIVER = OUTPUT_NAMES.index("driver_accel")
_SUSP = [OUTPUT_NAMES.index(f"susp_{mode}") for mode in ("heave", "pitch", "roll", "warp")]
_TIRE_LOADS = [OUTPUT_NAMES.index(f"tire_load_{i}") for i in range(1, 5)]
_ACTUATORS = [OUTPUT_NAMES.index(f"actuator_force_{i}") for i in range(1, 5)]
_CORNERS = [ROAD_RESPONSE_CHANNELS.index(name) for name in CORNER_COMPRESSION_NAMES]

_POINTS_PER_DECADE = 50
_POINTS_PER_RIPPLE = 8
_MAX_UNIFORM_POINTS = 4000
_POINTS_PER_PEAK = 16
_FLANK_REACH = 0.3
"""How far from a peak [share of f_n] its flank points reach: beyond, the log grid (5 % steps)
follows the 1 / offset^2 fall of the PSD within 0.1 %."""
_FLANK_SCALE = 2.0
_FLANK_STEP = 0.08


def _check_band(band_hz: object) -> tuple[float, float]:
    """`band_hz` as (low, high) [Hz] with 0 < low < high, or `ValueError`."""
    try:
        low, high = band_hz  # type: ignore[misc]
    except (TypeError, ValueError):
        raise ValueError(f"band_hz must be a pair (low, high) in Hz, got {band_hz!r}") from None
    low = check_number("band_hz low edge [Hz]", low, 0.0, math.inf)
    high = check_number("band_hz high edge [Hz]", high, low, math.inf)
    return low, high


def _base_grid(vehicle: Vehicle, road: Road, band: tuple[float, float]) -> np.ndarray:
    low, high = band
    n_log = math.ceil(_POINTS_PER_DECADE * math.log10(high / low)) + 1
    ripple_hz = road.speed / vehicle.wheelbase
    n_uniform = min(math.ceil((high - low) / (ripple_hz / _POINTS_PER_RIPPLE)) + 1, _MAX_UNIFORM_POINTS)
    return np.unique(np.concatenate([np.geomspace(low, high, n_log), np.linspace(low, high, max(n_uniform, 2))]))


def ride_system(vehicle: Vehicle, suspension: Suspension) -> Any:
    """The system whose ride the road response integrates: the full car on `suspension`, or the
    closed loop a controller carries (`vm.optimal_active`'s result, through its `ride_system`),
    with the same responses, eigenvalues, mass and stiffness."""
    closed_loop = getattr(suspension, "ride_system", None)
    return full_car_system(vehicle, suspension) if closed_loop is None else closed_loop(vehicle)


def design_grids(vehicle: Vehicle, road: Road, eigenvalues: np.ndarray, band_hz: object = RIDE_BAND_HZ) -> np.ndarray:
    """Integration grids [Hz] for designs with `eigenvalues` (n_design, 2 n_dof) [1/s].

    Returns shape (n_design, n_freq), each row sorted: the common grid plus, for each
    oscillatory mode (at most n_dof), `_POINTS_PER_PEAK` points spread over four half-power
    widths either side of its peak, densest at the peak (`peak_points`, as `resonance_grid`),
    and for each lightly damped mode its flank points (`flank_points`). Every row has the same
    length: points of missing modes sit on the band's lower edge (a zero-width interval adds
    nothing to an integral), and designs without a lightly damped mode have the common length
    (that of `np.zeros` eigenvalues).
    """
    low, high = _check_band(band_hz)
    base = _base_grid(vehicle, road, (low, high))
    lam = np.atleast_2d(eigenvalues)
    n_modes = lam.shape[1] // 2
    magnitude = np.abs(lam)
    oscillatory = lam.imag > 1e-9 * np.maximum(magnitude, 1.0)
    order = np.argsort(~oscillatory, axis=1, kind="stable")[:, :n_modes]  # oscillatory ones first
    lam = np.take_along_axis(lam, order, axis=1)
    valid = np.take_along_axis(oscillatory, order, axis=1)
    natural_hz = np.abs(lam) / (2 * np.pi)
    zeta = np.minimum(-lam.real / np.maximum(np.abs(lam), 1e-300), 1.0)
    points = peak_points(natural_hz, zeta, _POINTS_PER_PEAK)  # (n_design, n_modes, n_per_peak)
    points = np.where(valid[..., None], np.clip(points, low, high), low).reshape(lam.shape[0], -1)
    flanks, n_padding = flank_points(lam, valid)
    flanks = np.clip(flanks.reshape(lam.shape[0], -1), low, high)
    rows = np.concatenate([np.broadcast_to(base, (lam.shape[0], base.size)), points, flanks], axis=1)
    # Every row's flank padding sits on the lower edge, so it leads the sorted row: drop the
    # padding all rows share (each keeps the base grid's own lower edge).
    return np.sort(rows, axis=1)[:, n_padding:]


def lightly_damped(eigenvalues: np.ndarray) -> np.ndarray:
    """Which oscillatory eigenvalues (...) [1/s] have a peak whose flanks the log grid does not
    follow: those whose half-width zeta f_n is under `_FLANK_REACH` f_n / `PEAK_REACH_HALF_WIDTHS`
    (zeta < 0.075), where the peak points end before the log grid takes over."""
    lam = np.asarray(eigenvalues)
    oscillatory = lam.imag > 1e-9 * np.maximum(np.abs(lam), 1.0)
    return oscillatory & (-lam.real < _FLANK_REACH * np.abs(lam) / PEAK_REACH_HALF_WIDTHS)


def flank_points(eigenvalues: np.ndarray, valid: np.ndarray) -> tuple[np.ndarray, int]:
    """Points [Hz] over each lightly damped peak and its flanks, shape (n_design, n_modes, n), for
    the `valid` (oscillatory) `eigenvalues` (n_design, n_modes) [1/s]; padding points are 0.
    Also the number of padding points every design has.

    A mode lambda = -sigma + j omega_d contributes to a PSD the Lorentzian 1 / ((omega -
    omega_d)^2 + sigma^2), half-width sigma = zeta omega_n: its trapezoidal integral needs
    points a small share of the offset apart out to where the log grid takes over (`_FLANK_REACH`
    f_n). The offsets, in half-widths, are 2 sinh(u), u uniform in steps of `_FLANK_STEP`
    (0.16 half-widths apart at the peak, 8 % apart far out): on these points alone the
    trapezoid holds a Lorentzian's integral within 0.1 % at any damping (the design's own
    points and the log grid come on top). Each design's modes get the count its most lightly
    damped mode needs (zeta floored at `PEAK_DAMPING_FLOOR`), whichever designs share the
    batch: a design's grid is the same alone or in a batch."""
    light = valid & lightly_damped(eigenvalues)
    natural_hz = np.abs(eigenvalues) / (2 * np.pi)
    half_hz = np.maximum(-eigenvalues.real / (2 * np.pi), PEAK_DAMPING_FLOOR * natural_hz)
    edge = np.arcsinh(_FLANK_REACH * natural_hz / np.maximum(half_hz, 1e-300) / _FLANK_SCALE)
    edge = np.where(light, edge, 0.0)
    counts = np.where(light.any(axis=-1), np.ceil(2 * edge.max(axis=-1, initial=0.0) / _FLANK_STEP) + 1, 0)
    counts = counts.astype(int)  # (n_design,)
    n = int(counts.max(initial=0))
    index = np.arange(n)
    u = edge[..., None] * (2 * index / np.maximum(counts - 1, 1)[:, None, None] - 1)
    points = eigenvalues.imag[..., None] / (2 * np.pi) + half_hz[..., None] * _FLANK_SCALE * np.sinh(u)
    used = light[..., None] & (index < counts[:, None, None])
    n_padding = int((~used).sum(axis=(-2, -1)).min()) if used.shape[0] else 0
    return np.where(used, points, 0.0), n_padding


def ride_frequency_grid(
    vehicle: Vehicle, suspension: Suspension, road: Road, band_hz: object = RIDE_BAND_HZ
) -> np.ndarray:
    """The frequencies [Hz], shape (n_freq,), on which the r.m.s. values of a design are integrated."""
    return design_grids(vehicle, road, full_car_system(vehicle, suspension).eigen()[0], band_hz)[0]


def _channel_transfer(h: np.ndarray, vehicle: Vehicle, freq_hz: np.ndarray) -> np.ndarray:
    """Append the derived channels to responses `h` of shape (..., n_freq, n_out, 4) in the
    order of `OUTPUT_NAMES`, at `freq_hz` (n_freq,) or one grid per design (..., n_freq);
    returns shape (..., n_freq, len(ROAD_RESPONSE_CHANNELS), 4)."""
    weighted = wk_weighting(freq_hz)[..., None] * h[..., _DRIVER, :]  # |W_k| suffices for a PSD
    corners = np.einsum("ck,...kj->...cj", inverse_modal_transform(vehicle), h[..., _SUSP, :])
    return np.concatenate([h, weighted[..., None, :], corners], axis=-2)


def output_psd(h: np.ndarray, input_csd: np.ndarray) -> np.ndarray:
    """One-sided PSD of each output, diag(H S H^*), for responses `h` (..., n_freq, n_out, n_in)
    and input cross-spectra `input_csd` (..., n_freq, n_in, n_in); returns (..., n_freq, n_out).

    S_y,ii = sum_kl H_ik S_kl conj(H_il), for every channel and frequency at once (H S first,
    then the row-wise product with conj(H): the same sum as a three-operand einsum, faster)."""
    return np.einsum("...fik,...fik->...fi", h @ input_csd, h.conj()).real


def actuator_power_mean(h: np.ndarray, input_csd: np.ndarray, freq_hz: np.ndarray) -> np.ndarray:
    """Mean power E[-fa_i zs_i'] [W] each corner's actuator delivers, shape (..., 4), for channel
    responses `h` (..., n_freq, len(ROAD_RESPONSE_CHANNELS), 4) and input cross-spectra
    `input_csd` (..., n_freq, n_in, n_in), at `freq_hz` (n_freq,) or one grid per design
    (..., n_freq): minus the integral of Re S_{fa, zs'} over frequency."""
    freq = np.asarray(freq_hz)[..., None]  # (..., n_freq, 1)
    force = h[..., _ACTUATORS, :]
    rate = 2j * np.pi * freq[..., None] * h[..., _CORNERS, :]
    cross = np.einsum("...fik,...fik->...fi", force @ input_csd, rate.conj()).real
    return 0.0 - np.trapezoid(cross, freq, axis=-2)  # 0.0 - x: no -0.0 for a passive car


def integrate_rms(psd: np.ndarray, freq_hz: np.ndarray) -> np.ndarray:
    """sqrt of the trapezoidal integral over frequency of one-sided PSDs (..., n_freq, n_ch)."""
    return np.sqrt(np.maximum(np.trapezoid(psd, freq_hz, axis=-2), 0.0))


@dataclass(frozen=True, eq=False)
class RoadResponse:
    """PSDs of every channel of the car on a random road, indexed by channel name.

    freq_hz : ndarray, shape (n_freq,)
    psd : ndarray, shape (n_freq, n_channel): one-sided PSD of each channel of `channels`,
        in unit^2/Hz with unit = `units[channel]` (e.g. (m/s^2)^2/Hz).
    input_csd : complex ndarray, shape (n_freq, 4, 4): S_QR of the modal road inputs.
    actuator_power_mean : ndarray, shape (4,): E[-fa zs'] [W] at each corner (LF, RF, RR, LR).
    `resp["driver_accel"]` is one PSD, shape (n_freq,); `resp.rms("driver_accel")` its r.m.s.
    over `freq_hz`.
    """

    freq_hz: np.ndarray
    psd: np.ndarray
    channels: tuple[str, ...]
    units: dict[str, str]
    input_csd: np.ndarray
    road: Road
    actuator_power_mean: np.ndarray

    def _index(self, channel: str) -> int:
        if channel not in self.channels:
            raise KeyError(f"unknown channel {channel!r}: allowed {', '.join(self.channels)}")
        return self.channels.index(channel)

    def __getitem__(self, channel: str) -> np.ndarray:
        return self.psd[:, self._index(channel)]

    def psd_unit(self, channel: str) -> str:
        """Unit of the PSD of `channel`, e.g. '(m/s^2)^2/Hz'."""
        unit = self.units[self.channels[self._index(channel)]]
        return f"({unit})^2/Hz" if "/" in unit or " " in unit else f"{unit}^2/Hz"

    def rms(self, channel: str) -> float:
        """R.m.s. of `channel` over `freq_hz` (trapezoidal rule), in `units[channel]`."""
        return float(integrate_rms(self[channel][:, None], self.freq_hz)[0])

    def rms_all(self) -> dict[str, float]:
        """R.m.s. of every channel, by name."""
        return dict(zip(self.channels, integrate_rms(self.psd, self.freq_hz).tolist(), strict=True))

    def _summary(self) -> tuple[str, str, list[tuple[str, str]]]:
        return (
            "RoadResponse",
            f"PSDs of {len(self.channels)} channels at {freq_range(self.freq_hz)}",
            [
                ("road", str(self.road)),
                ("channels", name_list(self.channels)),
                ("driver a_w", f"{quantity(self.rms('driver_accel_weighted'), 'm/s^2')} r.m.s. (W_k weighted)"),
                ("psd", f"shape {self.psd.shape}; resp[channel] is one PSD, resp.rms(channel) its r.m.s."),
            ],
        )

    def __repr__(self) -> str:
        return summary(*self._summary())

    def _repr_html_(self) -> str:
        """The summary and every channel's r.m.s. with its unit."""
        title, headline, lines = self._summary()
        rms = self.rms_all()
        table = pd.DataFrame(
            {
                "channel": self.channels,
                "r.m.s.": [rms[c] for c in self.channels],
                "unit": [self.units[c] for c in self.channels],
            }
        )
        return html_summary(title, headline, lines[:1], table)

    def to_frame(self) -> pd.DataFrame:
        """One row per frequency: `freq_hz`, then each channel's PSD; units in `frame.attrs["units"]`."""
        frame = pd.DataFrame({"freq_hz": self.freq_hz, **{c: self.psd[:, i] for i, c in enumerate(self.channels)}})
        frame.attrs["units"] = {"freq_hz": "Hz", **{c: self.psd_unit(c) for c in self.channels}}
        return frame


def road_response(
    vehicle: Vehicle,
    suspension: Suspension,
    road: Road,
    freq_hz: object = None,
    *,
    band_hz: object = RIDE_BAND_HZ,
) -> RoadResponse:
    """PSD of every channel of `ROAD_RESPONSE_CHANNELS` on `road`.

    Parameters
    ----------
    freq_hz : array_like, optional
        Frequencies [Hz], each > 0; by default `ride_frequency_grid(vehicle, suspension, road, band_hz)`.

    Raises `UnstableDesignError` unless every mode of the design decays.
    """
    system = ride_system(vehicle, suspension)
    eigenvalues = system.eigen()[0]
    verdict = stability_of(eigenvalues, (vehicle, suspension))
    if not verdict.stable:
        raise UnstableDesignError(
            f"the design is {verdict.message}; on a random road its response variance is unbounded "
            "(a mode that does not decay)"
        )
    freq = design_grids(vehicle, road, eigenvalues, band_hz)[0] if freq_hz is None else np.atleast_1d(freq_hz)
    input_csd = road.modal_csd(vehicle, freq)  # validates freq: finite, > 0
    freq = np.asarray(freq, dtype=float).ravel()
    h = _channel_transfer(system.frequency_response(freq), vehicle, freq)
    power = actuator_power_mean(h, input_csd, freq)
    psd = output_psd(h, input_csd)
    return RoadResponse(freq, psd, ROAD_RESPONSE_CHANNELS, ROAD_RESPONSE_UNITS, input_csd, road, power)


@renamed(actuator_power_mean_total="actuator_power_total_mean")
@dataclass(frozen=True, eq=False)
class RideMetrics:
    """Comfort and road holding of one design on one road, from `ride_metrics`.

    A per-corner quantity is an array, shape (4,), in corner order 1..4 (LF, RF, RR, LR);
    `scorecard()` names the corners.
    """

    road: Road
    band_hz: tuple[float, float]
    driver_accel_rms: float
    """Unweighted r.m.s. vertical acceleration at the driver's seat [m/s^2]."""
    weighted_accel_rms: float
    """ISO 2631-1 W_k-weighted r.m.s. a_w [m/s^2]."""
    comfort: str
    """ISO 2631-1 Annex C reaction to `weighted_accel_rms`."""
    body_heave_rms: float
    body_pitch_rms: float
    body_roll_rms: float
    tire_load_rms: np.ndarray
    static_tire_load: np.ndarray
    dynamic_load_coefficient: np.ndarray
    contact_loss_share: np.ndarray
    """Gaussian share of time with no load on the tire, Phi(-1/DLC) (0..1)."""
    contact_loss_corners: tuple[int, ...]
    """The corners (1..4) whose tire is without load more than `CONTACT_LOSS_LIMIT` of the
    time: there the results are not physical (the linear model keeps the tire on the road).
    Empty when every tire keeps contact."""
    suspension_travel_rms: np.ndarray
    """R.m.s. suspension compression at each corner [m]."""
    static_deflection: np.ndarray
    """Suspension compression at each corner under the car's own weight [m] (`static_deflection`):
    the sag the springs are built with, beside the travel the road asks of them."""
    body_ride_frequencies_hz: tuple[float, float, float]
    """The undamped natural frequencies of the three body modes [Hz], lowest first
    (`ride_summary.body_ride_frequencies`)."""
    fore_aft_transfer_rms: float
    lltd_rms: float
    actuator_force_rms: np.ndarray
    """R.m.s. actuator (absolute damping) force fa = Bc zb' at each corner [N]."""
    actuator_power_mean: np.ndarray
    """Mean power E[-fa zs'] each corner's actuator delivers [W]: > 0 supplied, < 0 absorbed."""
    response: RoadResponse

    @property
    def actuator_power_total_mean(self) -> float:
        """Mean power of the four actuators together [W]."""
        return float(self.actuator_power_mean.sum())

    def _summary(self) -> tuple[str, str, list[tuple[str, str]]]:
        pitch, roll = (quantity(np.degrees(angle), "deg", 3) for angle in (self.body_pitch_rms, self.body_roll_rms))
        return (
            "RideMetrics",
            f"a_w = {quantity(self.weighted_accel_rms, 'm/s^2')} ({self.comfort})",
            [
                ("road", str(self.road)),
                ("band", f"{self.band_hz[0]:g}-{self.band_hz[1]:g} Hz"),
                ("DLC", f"{quantities(self.dynamic_load_coefficient)} (LF, RF, RR, LR)"),
                ("contact loss", self._contact_summary()),
                ("travel r.m.s.", quantities(1e3 * self.suspension_travel_rms, "mm")),
                ("body r.m.s.", f"heave {quantity(self.body_heave_rms * 1e3, 'mm', 3)}, pitch {pitch}, roll {roll}"),
                ("actuators", f"force r.m.s. {quantities(self.actuator_force_rms, 'N')}, "
                              f"mean power {quantity(self.actuator_power_total_mean, 'W')} in all"),
                ("more", ".scorecard() is every number as a table; .response the PSDs"),
            ],
        )  # fmt: skip

    def _contact_summary(self) -> str:
        return contact_loss_words(self.contact_loss_share, self.contact_loss_corners)

    def __repr__(self) -> str:
        return summary(*self._summary())

    def _repr_html_(self) -> str:
        title, headline, _ = self._summary()
        return html_summary(title, headline, [("road", str(self.road))], self.scorecard())

    def scorecard(self) -> pd.DataFrame:
        """One row per number: `metric`, `label`, `value`, `unit` (for a table)."""
        rows: list[tuple[str, str, float, str]] = [
            ("weighted_accel_rms", "Driver acceleration, W_k weighted (a_w)", self.weighted_accel_rms, "m/s^2"),
            ("driver_accel_rms", "Driver acceleration, unweighted", self.driver_accel_rms, "m/s^2"),
            ("body_heave_rms", "Body heave", self.body_heave_rms, "m"),
            ("body_pitch_rms", "Body pitch", self.body_pitch_rms, "rad"),
            ("body_roll_rms", "Body roll", self.body_roll_rms, "rad"),
        ]
        for i, corner in enumerate(CORNER_NAMES):
            rows.append((f"tire_load_rms_{i + 1}", f"Dynamic tire load {corner}", self.tire_load_rms[i], "N"))
            rows.append((f"dlc_{i + 1}", f"Dynamic load coefficient {corner}", self.dynamic_load_coefficient[i], "-"))
            rows.append((f"contact_loss_{i + 1}", f"Time without load {corner}", self.contact_loss_share[i], "-"))
            rows.append(
                (f"suspension_travel_rms_{i + 1}", f"Suspension travel {corner}", self.suspension_travel_rms[i], "m")
            )
        rows.append(("fore_aft_transfer_rms", "Fore/aft load transfer", self.fore_aft_transfer_rms, "N"))
        rows.append(("lltd_rms", "Lateral load transfer difference", self.lltd_rms, "N"))
        for i, corner in enumerate(CORNER_NAMES):
            rows.append((f"actuator_force_rms_{i + 1}", f"Actuator force {corner}", self.actuator_force_rms[i], "N"))
        rows.append(("actuator_power_mean", "Actuator mean power, all four", self.actuator_power_total_mean, "W"))
        frame = pd.DataFrame(rows, columns=["metric", "label", "value", "unit"])
        frame.attrs["comfort"] = self.comfort
        return frame


CONTACT_LOSS_LIMIT = 1e-3
"""The share of time a tire may be without load (0.1 %) before the results are not physical.
The linear model keeps every tire on the road, pulling it down when it would lift; at 0.1 % the
dynamic load's r.m.s. is a third of the static load (a lift-off is 3.1 standard deviations
away) and, at the few hertz a tire load swings at, a wheel would leave the road a few times a
minute: beyond that the tire loads, travel and comfort computed are not what the car would do."""


def contact_loss_words(share: np.ndarray, corners_lost: tuple[int, ...]) -> str:
    """The summary line of the tires' share of time without load (shape (4,)) and the corners
    beyond `CONTACT_LOSS_LIMIT` (1..4), for every result that has them."""
    worst = int(np.argmax(share))
    text = f"{max(share):.3g} of the time at worst ({CORNER_NAMES[worst]})"
    if not corners_lost:
        return text
    corners = ", ".join(CORNER_NAMES[i - 1] for i in corners_lost)
    return (
        f"{text}: not physical, beyond {100 * CONTACT_LOSS_LIMIT:g} % at {corners} (the linear model "
        "keeps every tire on the road; a real one would leave it)"
    )


def contact_loss_share(dynamic_load_coefficient: np.ndarray) -> np.ndarray:
    """Phi(-1 / DLC): the share of time a Gaussian dynamic load exceeds the static load (0 for DLC = 0)."""
    dlc = np.asarray(dynamic_load_coefficient, dtype=float)
    with np.errstate(divide="ignore"):
        return scipy.special.ndtr(-1.0 / dlc)


def _metrics_from_rms(rms: np.ndarray, vehicle: Vehicle) -> dict[str, np.ndarray]:
    """The numbers of `RideMetrics` from r.m.s. values (..., len(ROAD_RESPONSE_CHANNELS))."""
    column = {name: rms[..., i] for i, name in enumerate(ROAD_RESPONSE_CHANNELS)}
    tire_rms = rms[..., _TIRE_LOADS]
    dlc = tire_rms / static_tire_loads(vehicle).per_corner
    return {
        "driver_accel_rms": column["driver_accel"],
        "weighted_accel_rms": column["driver_accel_weighted"],
        "body_heave_rms": column["body_heave"],
        "body_pitch_rms": column["body_pitch"],
        "body_roll_rms": column["body_roll"],
        "tire_load_rms": tire_rms,
        "dynamic_load_coefficient": dlc,
        "contact_loss_share": contact_loss_share(dlc),
        "suspension_travel_rms": np.stack([column[name] for name in CORNER_COMPRESSION_NAMES], axis=-1),
        "fore_aft_transfer_rms": column["fore_aft_transfer"],
        "lltd_rms": column["lltd"],
        "actuator_force_rms": rms[..., _ACTUATORS],
    }


def ride_metrics(
    vehicle: Vehicle, suspension: Suspension, road: Road, *, band_hz: object = RIDE_BAND_HZ
) -> RideMetrics:
    """Comfort (unweighted and W_k-weighted driver acceleration, ISO 2631-1 wording) and road
    holding (dynamic load coefficients, contact-loss share, suspension travel, load transfer)
    of a design on `road`, r.m.s. over `band_hz` [Hz]. Raises `UnstableDesignError` unless
    every mode of the design decays."""
    band = _check_band(band_hz)
    response = road_response(vehicle, suspension, road, band_hz=band)
    system = ride_system(vehicle, suspension)
    numbers = _metrics_from_rms(integrate_rms(response.psd, response.freq_hz), vehicle)

    def four(key: str) -> np.ndarray:
        return corner_array(numbers[key])

    return RideMetrics(
        road=road,
        band_hz=band,
        driver_accel_rms=float(numbers["driver_accel_rms"]),
        weighted_accel_rms=float(numbers["weighted_accel_rms"]),
        comfort=comfort_reaction(float(numbers["weighted_accel_rms"])),
        body_heave_rms=float(numbers["body_heave_rms"]),
        body_pitch_rms=float(numbers["body_pitch_rms"]),
        body_roll_rms=float(numbers["body_roll_rms"]),
        tire_load_rms=four("tire_load_rms"),
        static_tire_load=static_tire_loads(vehicle).per_corner,
        dynamic_load_coefficient=four("dynamic_load_coefficient"),
        contact_loss_share=four("contact_loss_share"),
        contact_loss_corners=tuple(
            int(i) + 1 for i in np.flatnonzero(numbers["contact_loss_share"] > CONTACT_LOSS_LIMIT)
        ),
        suspension_travel_rms=four("suspension_travel_rms"),
        static_deflection=corner_array(static_compression(vehicle, system.mass, system.stiffness)),
        body_ride_frequencies_hz=tuple(float(x) for x in body_ride_frequencies(system.mass, system.stiffness)),  # type: ignore[arg-type]
        fore_aft_transfer_rms=float(numbers["fore_aft_transfer_rms"]),
        lltd_rms=float(numbers["lltd_rms"]),
        actuator_force_rms=four("actuator_force_rms"),
        actuator_power_mean=corner_array(response.actuator_power_mean),
        response=response,
    )
