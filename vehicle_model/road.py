r"""A random road at a speed, as four correlated wheel inputs (ISO 8608 roughness).

One wheel path of an ISO 8608 road has the displacement power spectral density (one-sided,
over spatial frequency n [cycles/m])::

    Gd(n) = Gd(n0) (n / n0)^-w        n0 = 0.1 cycles/m, w = 2 (the waviness)

with Gd(n0) [m^3] the roughness: classes A (very good) to H (very poor), each four times
rougher than the one before. Driven at speed V [m/s], the path is a signal in time whose
one-sided PSD over temporal frequency f = V n [Hz] is G(f) = Gd(f / V) / V [m^2/Hz].

The four wheels run in two wheel paths, left (corners 1 LF and 4 LR) and right (2 RF and
3 RR), a track apart; the rear wheels meet the same path a wheelbase later::

    zr1(t) = zL(V t)      zr2(t) = zR(V t)      zr3(t) = zR(V t - w)      zr4(t) = zL(V t - w)

so with the delay T = w / V and the left/right coherence rho(n) of the two paths, the 4x4
cross-spectral density of the corner inputs (S_ij = E[Z_i conj(Z_j)], Hermitian) is::

    S_zr(f) = G(f) D(f) C(n) D(f)^H,   D = diag(1, 1, e^{-j 2 pi f T}, e^{-j 2 pi f T}),
    C = [[1, rho, rho, 1], [rho, 1, 1, rho], [rho, 1, 1, rho], [1, rho, rho, 1]]

and that of the modal road inputs (heave, pitch, roll, warp) is S_QR = TF S_zr TF^T.
Road displacement is positive downward (SAE z down), as everywhere in the model; the
spectra do not depend on that sign.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
import scipy.special

from .modal import modal_transform
from .parameters import ParameterSet, Vehicle, parameter, parameter_specs, validate_fields, warn_of_unusual_values
from .validation import check_number

REFERENCE_SPATIAL_FREQ = 0.1
"""ISO 8608 reference spatial frequency n0 [cycles/m]."""

ISO8608_WAVINESS = 2.0
"""ISO 8608 waviness w: the exponent of the displacement PSD's fall with spatial frequency."""

ROAD_CLASSES: dict[str, float] = {letter: 16e-6 * 4.0**k for k, letter in enumerate("ABCDEFGH")}
"""The geometric-mean roughness Gd(n0) [m^3] of each ISO 8608 class: A 16e-6, B 64e-6, C 256e-6,
D 1024e-6, E 4096e-6, F 16384e-6, G 65536e-6, H 262144e-6. A class spans a factor of two either
side of its mean (B: 32e-6 to 128e-6)."""

KMH_PER_MS = 3.6
"""km/h in one m/s."""


def speed_in_mps(
    speed: object, speed_kmh: object, allowed_mps: tuple[float, float], *, low_inclusive: bool = False
) -> float:
    """The speed [m/s] of exactly one of `speed` [m/s] and `speed_kmh` [km/h], within
    `allowed_mps`: every function that takes a speed takes it this way. `ValueError` names the
    value and the range in the unit it was given in; a speed in m/s out of range that would be
    in range as km/h asks whether it was meant as km/h."""
    if (speed is None) == (speed_kmh is None):
        raise ValueError(
            f"give exactly one of speed [m/s] or speed_kmh [km/h], got speed={speed!r}, speed_kmh={speed_kmh!r}"
        )
    low, high = allowed_mps
    if speed is None:
        kmh = check_number("speed_kmh [km/h]", speed_kmh, low * KMH_PER_MS, high * KMH_PER_MS,
                           low_inclusive=low_inclusive)  # fmt: skip
        return kmh / KMH_PER_MS
    try:
        return check_number("speed [m/s]", speed, low, high, low_inclusive=low_inclusive)
    except ValueError as error:
        number = isinstance(speed, int | float) and not isinstance(speed, bool) and math.isfinite(speed)
        as_kmh = float(speed) / KMH_PER_MS if number else None
        if as_kmh is not None and (low <= as_kmh if low_inclusive else low < as_kmh) and as_kmh <= high:
            raise ValueError(
                f"{error}: was it given in km/h? ({float(speed):g} km/h = {as_kmh:.3g} m/s; "
                f"give speed_kmh={float(speed):g} for that)"
            ) from None
        raise


COHERENCE_MODELS: tuple[str, ...] = ("isotropic", "full", "independent")
"""How the left and right wheel paths are related; see `track_coherence`."""


def _check_positive_array(name: str, value: object, unit: str) -> np.ndarray:
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an array of numbers in {unit}, got {value!r}") from None
    if array.size == 0:
        raise ValueError(f"{name} must not be empty")
    bad = ~(np.isfinite(array) & (array > 0))
    if np.any(bad):
        raise ValueError(
            f"{name} must hold finite values > 0 {unit}: got {array[bad].flat[0]!r} (allowed (0, inf) {unit})"
        )
    return array


def _roughness_of(road_class: str | None, roughness: float | None) -> float:
    if (road_class is None) == (roughness is None):
        raise ValueError("give exactly one of road_class (an ISO 8608 letter A-H) or roughness (Gd(n0) in m^3)")
    if road_class is not None:
        key = road_class.strip().upper() if isinstance(road_class, str) else road_class
        if key not in ROAD_CLASSES:
            raise ValueError(f"road_class = {road_class!r} is not an ISO 8608 class: allowed {', '.join(ROAD_CLASSES)}")
        return ROAD_CLASSES[key]
    value = float(_check_positive_array("roughness Gd(n0)", roughness, "m^3"))
    return value


def iso8608_psd(
    spatial_freq: object,
    road_class: str | None = None,
    *,
    roughness: float | None = None,
    waviness: float = ISO8608_WAVINESS,
) -> np.ndarray:
    """ISO 8608 displacement PSD Gd(n) = Gd(n0) (n / n0)^-w of one wheel path.

    Parameters
    ----------
    spatial_freq : array_like
        Spatial frequencies n [cycles/m], each finite and > 0.
    road_class : str, optional
        ISO 8608 class 'A' (very good) to 'H' (very poor); its geometric-mean roughness is used.
    roughness : float, optional
        A custom Gd(n0) [m^3] instead of a class (give one of the two).
    waviness : float
        Exponent w; ISO 8608 uses 2.

    Returns
    -------
    ndarray, same shape as `spatial_freq`
        One-sided displacement PSD [m^3] (m^2 per cycle/m).
    """
    n = _check_positive_array("spatial_freq", spatial_freq, "cycles/m")
    gd0 = _roughness_of(road_class, roughness)
    w = _check_waviness(waviness)
    return gd0 * (n / REFERENCE_SPATIAL_FREQ) ** (-w)


def _check_waviness(waviness: float) -> float:
    return check_number("waviness w", waviness, 1.0, 4.0)


def isotropic_coherence(spatial_freq: object, separation: float, waviness: float = ISO8608_WAVINESS) -> np.ndarray:
    r"""Coherence rho(n) of two parallel paths `separation` [m] apart on an isotropic road.

    An isotropic, homogeneous random surface whose profile along any line has the PSD
    Gd(n) ~ n^-w has a cross-spectral density between two parallel lines a distance B apart
    equal to rho(n) Gd(n), real, with (Dodds & Robson 1973; Kamash & Robson 1978; the closed form
    follows from integrating the surface's 2-D spectrum ~ |k|^-(w+1) across the lines)::

        rho(n) = 2 / Gamma(w/2) * (x/2)^(w/2) * K_{w/2}(x),    x = 2 pi n B

    K the modified Bessel function of the second kind; for w = 2, rho = x K_1(x). rho -> 1 for
    long wavelengths and falls to 0 for wavelengths short against B.

    References
    ----------
    C. J. Dodds, J. D. Robson, "The description of road surface roughness", J. Sound Vib.
    31(2), 175-183, 1973. K. M. A. Kamash, J. D. Robson, "The application of isotropy in road
    surface modelling", J. Sound Vib. 57(1), 89-100, 1978.

    Returns
    -------
    ndarray, same shape as `spatial_freq`
        rho in [0, 1] (the normalised cross-spectrum; its square is the squared coherence).
    """
    n = _check_positive_array("spatial_freq", spatial_freq, "cycles/m")
    (b,) = _check_positive_array("separation", [separation], "m")
    w = _check_waviness(waviness)
    x = 2 * math.pi * n * b
    order = w / 2
    # For large x, K_nu underflows; rho is then 0 to double precision. K_1 (ISO 8608's w = 2) has
    # its own routine, six times faster than the general order's (a sweep evaluates it per design).
    with np.errstate(under="ignore"):
        bessel = scipy.special.k1(x) if order == 1.0 else scipy.special.kv(order, x)
        rho = 2.0 / math.gamma(order) * (x / 2) ** order * bessel
    return np.where(np.isfinite(rho), np.clip(rho, 0.0, 1.0), 0.0)


@dataclass(frozen=True)
class Road(ParameterSet):
    """A random road driven at a constant speed: roughness, waviness, left/right coherence.

    `Road.iso8608("C", speed=25.0)` is a class C road at 25 m/s, `Road.iso8608("C",
    speed_kmh=90)` the same road given in km/h. Frozen and
    hashable, so a result can be cached by road. `coherence` is one of `COHERENCE_MODELS`:
    'isotropic' (the Dodds-Robson isotropic surface, `isotropic_coherence`, at the mean track
    tf + tr), 'full' (both paths the same: no road roll or warp) or 'independent'.
    """

    roughness: float = parameter(
        "Road roughness Gd(n0)",
        "m^3",
        (16e-6, 16384e-6),
        description="ISO 8608 displacement PSD at 0.1 cycles/m",
        usual=(1e-7, 1.0),  # class H reaches 0.52 m^3
    )
    speed: float = parameter("Vehicle speed", "m/s", (2.0, 45.0), high=150.0, usual=(0.3, 70.0))
    waviness: float = parameter(
        "Road waviness w", "-", (1.5, 3.0), low=1.0, high=4.0, default=ISO8608_WAVINESS, description="ISO 8608: 2"
    )
    coherence: str = "isotropic"

    def __post_init__(self) -> None:
        validate_fields(self)
        if self.coherence not in COHERENCE_MODELS:
            raise ValueError(
                f"Road.coherence = {self.coherence!r} is not a coherence model: allowed {', '.join(COHERENCE_MODELS)}"
            )
        warn_of_unusual_values(self)

    @classmethod
    def iso8608(
        cls,
        road_class: str,
        speed: float | None = None,
        *,
        speed_kmh: float | None = None,
        waviness: float = ISO8608_WAVINESS,
        coherence: str = "isotropic",
    ) -> Road:
        """The road of ISO 8608 class `road_class` ('A'..'H', its geometric mean) at `speed`
        [m/s] or `speed_kmh` [km/h] (give one of the two)."""
        spec = next(spec for spec in parameter_specs(cls) if spec.name == "speed")
        speed = speed_in_mps(speed, speed_kmh, (spec.low, spec.high), low_inclusive=spec.low_inclusive)
        return cls(_roughness_of(road_class, None), speed, waviness, coherence)

    def __str__(self) -> str:
        return (
            f"ISO 8608 class {self.road_class} road (Gd(n0) = {self.roughness:.4g} m^3) at {self.speed_kmh:.4g} km/h "
            f"({self.speed:.4g} m/s), {self.coherence} left/right"
        )

    def with_speed(self, speed: float) -> Road:
        return dataclasses.replace(self, speed=speed)

    @property
    def speed_kmh(self) -> float:
        """Speed [km/h]."""
        return self.speed * KMH_PER_MS

    @property
    def road_class(self) -> str:
        """The ISO 8608 class whose range holds this roughness (a class spans a factor of 2 either
        side of its geometric mean; A is open below, H above)."""
        for letter, mean in ROAD_CLASSES.items():
            if self.roughness < 2 * mean:
                return letter
        return "H"

    def spatial_psd(self, spatial_freq: object) -> np.ndarray:
        """Gd(n) [m^3] of one wheel path at spatial frequencies [cycles/m]."""
        return iso8608_psd(spatial_freq, roughness=self.roughness, waviness=self.waviness)

    def temporal_psd(self, freq_hz: object) -> np.ndarray:
        """G(f) = Gd(f / V) / V [m^2/Hz], one-sided, of one wheel path at `freq_hz` [Hz] (each > 0)."""
        f = _check_positive_array("freq_hz", freq_hz, "Hz")
        return self.spatial_psd(f / self.speed) / self.speed

    def track_coherence(self, freq_hz: object, track_spacing: float) -> np.ndarray:
        """rho between the left and right wheel paths, `track_spacing` [m] apart, at `freq_hz` [Hz]."""
        f = _check_positive_array("freq_hz", freq_hz, "Hz")
        if self.coherence == "full":
            return np.ones_like(f)
        if self.coherence == "independent":
            return np.zeros_like(f)
        return isotropic_coherence(f / self.speed, track_spacing, self.waviness)

    def wheelbase_delay(self, vehicle: Vehicle) -> float:
        """T = w / V [s]: how much later the rear wheels meet what the front wheels met."""
        return vehicle.wheelbase / self.speed

    def corner_csd(self, vehicle: Vehicle, freq_hz: object) -> np.ndarray:
        """Cross-spectral density of the corner road inputs zr1..zr4 (LF, RF, RR, LR).

        Returns
        -------
        complex ndarray, shape (n_freq, 4, 4)
            S_ij = E[Z_i conj(Z_j)] [m^2/Hz], one-sided, Hermitian positive semi-definite.
            The wheel paths are the mean track tf + tr apart.
        """
        f = _check_positive_array("freq_hz", freq_hz, "Hz").ravel()
        psd = self.temporal_psd(f)
        rho = self.track_coherence(f, vehicle.half_track_front + vehicle.half_track_rear)
        same_path = np.array([[1, 0, 0, 1], [0, 1, 1, 0], [0, 1, 1, 0], [1, 0, 0, 1]], dtype=float)
        coherence = same_path + rho[:, None, None] * (1 - same_path)  # (n_freq, 4, 4)
        delays = np.array([0.0, 0.0, 1.0, 1.0]) * self.wheelbase_delay(vehicle)
        phase = np.exp(-2j * np.pi * f[:, None] * delays)  # D, (n_freq, 4)
        return psd[:, None, None] * coherence * phase[:, :, None] * phase.conj()[:, None, :]

    def modal_csd(self, vehicle: Vehicle, freq_hz: object) -> np.ndarray:
        """S_QR = TF S_zr TF^T, shape (n_freq, 4, 4): cross-spectra of the road heave [m],
        pitch, roll and warp [rad] inputs, in m^2/Hz, m rad/Hz and rad^2/Hz.

        Computed from the two paths: QR = bL ZL + bR ZR with bL = TF[:, 0] + TF[:, 3] e,
        bR = TF[:, 1] + TF[:, 2] e, e = exp(-j 2 pi f T), so that
        S_QR = G (bL bL^H + bR bR^H + rho (bL bR^H + bR bL^H)), equal to TF `corner_csd` TF^T.
        """
        f = _check_positive_array("freq_hz", freq_hz, "Hz").ravel()
        psd = self.temporal_psd(f)
        rho = self.track_coherence(f, vehicle.half_track_front + vehicle.half_track_rear)
        tf = modal_transform(vehicle)
        delay = np.exp(-2j * np.pi * f * self.wheelbase_delay(vehicle))[:, None]
        left = tf[:, 0] + tf[:, 3] * delay  # (n_freq, 4)
        right = tf[:, 1] + tf[:, 2] * delay
        cross = left[:, :, None] * right.conj()[:, None, :]
        auto = left[:, :, None] * left.conj()[:, None, :] + right[:, :, None] * right.conj()[:, None, :]
        return psd[:, None, None] * (auto + rho[:, None, None] * (cross + cross.conj().transpose(0, 2, 1)))

    def modal_input_factor(self, vehicle: Vehicle, freq_hz: object) -> np.ndarray:
        """U, shape (n_freq, 4, 2), with U U^H = `modal_csd` (the modal inputs are driven by the
        two wheel paths, so S_QR has rank 2): U = sqrt(G) [bL + rho bR, sqrt(1 - rho^2) bR], from
        the Cholesky factor of the paths' correlation [[1, rho], [rho, 1]]. A response H to the
        modal inputs then has output PSDs sum_j |(H U)_ij|^2, with half the work of H S H^H."""
        f = _check_positive_array("freq_hz", freq_hz, "Hz").ravel()
        root = np.sqrt(self.temporal_psd(f))[:, None]
        rho = self.track_coherence(f, vehicle.half_track_front + vehicle.half_track_rear)[:, None]
        tf = modal_transform(vehicle)
        delay = np.exp(-2j * np.pi * f * self.wheelbase_delay(vehicle))[:, None]
        left = tf[:, 0] + tf[:, 3] * delay
        right = tf[:, 1] + tf[:, 2] * delay
        return np.stack([root * (left + rho * right), root * np.sqrt(1 - rho**2) * right], axis=-1)
