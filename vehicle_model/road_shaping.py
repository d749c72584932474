r"""The random road as the input of an optimal-control problem: white road velocity per wheel path.

An ISO 8608 road of waviness 2 has the displacement PSD Gd(n) = Gd0 (n / n0)^-2; driven at speed
V its displacement in time has the one-sided PSD G(f) = Gd0 n0^2 V / f^2 [m^2/Hz], so its
vertical velocity zr' has the flat one-sided PSD (2 pi f)^2 G(f) = 4 pi^2 Gd0 n0^2 V: white
noise of two-sided intensity q = 2 pi^2 Gd0 n0^2 V [m^2/s] (`road_velocity_intensity`).

The shaping filter is the integrator of that white noise, for the road's warp (the one part of
the road the car cannot follow as a rigid body, `active_plant`) with a low cut-off, zr' = -alpha
zr + w, alpha = 2 pi n_c V, n_c = `ROAD_CUTOFF_SPATIAL_FREQ` (a wavelength of 1 km): its
spectrum is the ISO one times f^2 / (f^2 + (n_c V)^2), low by less than (n_c V / f)^2: 0.4 % at
n = 0.016 cycles/m (0.4 Hz, the lower edge of W_k, at 25 m/s), 0.04 % at 0.05 cycles/m, 1e-4 %
above 1 cycle/m, at every speed (`shaping_filter_psd`, tested against `Road.temporal_psd`). The
band that matters is spatial frequencies from 0.011 cycles/m (the lower end of ISO 8608's range)
up: there the error is below 0.9 %. The cut-off is needed (and applied to the warp alone: heave,
pitch and roll of the road plane stay exact, no force acts on them) because the body cannot
warp: the road's warp displacement goes into the suspensions and tires, and with white velocity
it is a random walk whose variance has no stationary value, nor the optimal-control problem a
solution. The gains are computed on the filter (the design road); every metric is evaluated on
the ISO road itself (the pure integrator, in the frequency domain), as `ride_metrics` evaluates
a passive design.

Left and right paths: their velocities have the same PSD and, at each frequency, the real
correlation rho(f) of `Road.track_coherence` (isotropic Dodds-Robson, full or independent). In
the frequency domain (`path_velocity_csd`) rho is taken exactly at every frequency. In the
Lyapunov (time-domain) check of the metrics (`active_covariance`, on the design road) the two
velocities are one white noise vector of covariance q [[1, c], [c, 1]], exact for a constant
correlation c: 'full' (c = 1) and 'independent' (c = 0) (`constant_path_correlation`); the
isotropic coherence varies with frequency and is evaluated in the frequency domain only. The
controller's gains do not depend on q nor on a constant correlation (the LQ-optimal gain for
white noise is the same for every noise covariance), so they are the optimum on 'full' and
'independent' roads. On the isotropic road the common and antisymmetric parts of the two paths
are coloured (their PSDs q (1 +/- rho(f)) vary with f): the same controller is evaluated exactly
there, but one that also carried a model of that colouring and fed its states forward would do
better: with a first-order fit of rho (within 0.034 of x K1(x)), its H2 cost is lower by 0.5 to
1.3 % on a class C road at 25 m/s for road-holding weights 1 to 1000
(`tests/test_active_checks.py` holds it below 2 %). That is the error of leaving the colouring
out: on that road the frontier is the optimum for white path velocities, about 1 % of cost
above a controller that models the coherence to that fit.

Wheelbase delay: the rear wheels meet the front wheels' road T = w / V later. It is never
approximated: in the frequency domain it is the factor exp(-j 2 pi f T); in the Lyapunov
evaluation the response to a road impulse is followed exactly through the instant T at which the
rear wheels meet it (matrix exponentials, `active_covariance`)."""

from __future__ import annotations

import numpy as np

from .lqr import road_velocity_intensity
from .parameters import Vehicle
from .road import Road

PATHS: tuple[str, ...] = ("left", "right")

ROAD_CUTOFF_SPATIAL_FREQ = 1e-3
"""n_c [cycles/m]: the shaping filter's low cut-off, a wavelength of 1 km."""


def check_white_velocity(road: Road) -> Road:
    """`road` if its velocity is white (ISO 8608 waviness 2), else `ValueError` in the terms of
    the optimal active controller (`road_velocity_intensity`'s own words are the quarter-car
    LQR frontier's)."""
    try:
        road_velocity_intensity(road)
    except ValueError:
        raise ValueError(
            f"Road.waviness = {road.waviness:g}: the optimal active controller takes the road's velocity "
            "as white noise, which an ISO 8608 road has only with waviness 2 (allowed only 2)"
        ) from None
    return road


def road_cutoff_per_s(road: Road) -> float:
    """alpha = 2 pi n_c V [1/s], the shaping filter's cut-off at the road's speed."""
    return 2 * np.pi * ROAD_CUTOFF_SPATIAL_FREQ * road.speed


def path_velocity_csd(road: Road, vehicle: Vehicle, freq_hz: np.ndarray) -> np.ndarray:
    """One-sided cross-spectral density [m^2/s^2/Hz] of the road velocities of the left and right
    wheel paths at `freq_hz` (n_freq,): shape (n_freq, 2, 2), (2 pi f)^2 G(f) [[1, rho], [rho, 1]],
    the paths the mean track tf + tr apart (as `Road.corner_csd`)."""
    freq = np.asarray(freq_hz, dtype=float)
    velocity_psd = (2 * np.pi * freq) ** 2 * road.temporal_psd(freq)
    rho = road.track_coherence(freq, vehicle.half_track_front + vehicle.half_track_rear)
    return velocity_psd[:, None, None] * np.stack([np.stack([np.ones_like(rho), rho], -1),
                                                   np.stack([rho, np.ones_like(rho)], -1)], -2)  # fmt: skip


def shaping_filter_psd(road: Road, freq_hz: np.ndarray) -> np.ndarray:
    """One-sided PSD [m^2/Hz] of the displacement the shaping filter makes, 2 q / (omega^2 + alpha^2):
    white velocity of two-sided intensity q through 1 / (s + alpha)."""
    omega = 2 * np.pi * np.asarray(freq_hz, dtype=float)
    return 2 * road_velocity_intensity(road) / (omega**2 + road_cutoff_per_s(road) ** 2)


def constant_path_correlation(road: Road) -> float:
    """The correlation c of the two paths' velocities when it is the same at every frequency:
    1 for 'full', 0 for 'independent'; `ValueError` for 'isotropic' (it varies with frequency)."""
    if road.coherence == "full":
        return 1.0
    if road.coherence == "independent":
        return 0.0
    raise ValueError(
        f"Road.coherence = {road.coherence!r}: its left/right correlation varies with frequency, so the "
        "Lyapunov evaluation does not take it (allowed 'full' or 'independent'); the frequency-domain "
        "metrics of `optimal_active` take every coherence model exactly"
    )
