r"""Human response to whole-body vibration: the ISO 2631-1 W_k weighting and comfort wording.

W_k (vertical acceleration, seated, at the seat surface) is the product of the standard's
band-limiting, acceleration-velocity transition and upward-step filters (ISO 2631-1:1997
Annex A; the same parameters in ISO 8041-1:2017 Table 3), with p = j 2 pi f, w_i = 2 pi f_i::

    high-pass   H_h = 1 / (1 + sqrt2 w1/p + (w1/p)^2)                 f1 = 0.4 Hz,  Q1 = 1/sqrt2
    low-pass    H_l = 1 / (1 + sqrt2 p/w2 + (p/w2)^2)                 f2 = 100 Hz,  Q2 = 1/sqrt2
    a-v trans.  H_t = (1 + p/w3) / (1 + p/(Q4 w4) + (p/w4)^2)         f3 = f4 = 12.5 Hz, Q4 = 0.63
    upward step H_s = (1 + p/(Q5 w5) + (p/w5)^2) / (1 + p/(Q6 w6) + (p/w6)^2) (w5/w6)^2
                                                                      f5 = 2.37 Hz, Q5 = 0.91,
                                                                      f6 = 3.35 Hz, Q6 = 0.91
    W_k = K H_h H_l H_t H_s,  K = 1

This exact form reproduces the design-goal factors of ISO 8041-1:2017 Annex B (Table B.8) to
their four printed figures, and the values of ISO 2631-1:1997 Table 3 within 1.5 % (the
largest difference, at 80 Hz), far inside the +12 %/-11 % tolerance of ISO 8041-1 Table 5.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.signal

from .validation import check_number

WK_PARAMETERS: dict[str, float] = {
    "f1": 0.4,
    "Q1": 1 / math.sqrt(2),
    "f2": 100.0,
    "Q2": 1 / math.sqrt(2),
    "f3": 12.5,
    "f4": 12.5,
    "Q4": 0.63,
    "f5": 2.37,
    "Q5": 0.91,
    "f6": 3.35,
    "Q6": 0.91,
    "K": 1.0,
}
"""ISO 2631-1 Annex A / ISO 8041-1 Table 3 parameters of W_k: corner frequencies [Hz], Q factors, gain."""

COMFORT_REACTIONS: tuple[tuple[float, float, str], ...] = (
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, math.inf, "extremely uncomfortable"),
)
"""ISO 2631-1:1997 Annex C (C.2.3): likely reactions to the frequency-weighted r.m.s.
acceleration a_w [m/s^2] in public transport, as (from, to, reaction). The ranges overlap
on purpose: reactions depend on the person and the circumstances."""


def _wk_factors() -> list[tuple[np.ndarray, np.ndarray]]:
    """The four filters of W_k as (numerator, denominator) polynomials in p = j 2 pi f,
    highest power first (the polynomial forms, so that f = 0 needs no division by p)."""
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * WK_PARAMETERS[key] for key in ("f1", "f2", "f3", "f4", "f5", "f6"))
    q1, q2, q4, q5, q6 = (WK_PARAMETERS[key] for key in ("Q1", "Q2", "Q4", "Q5", "Q6"))
    return [
        (np.array([1.0, 0.0, 0.0]), np.array([1.0, w1 / q1, w1**2])),  # high-pass
        (np.array([w2**2]), np.array([1.0, w2 / q2, w2**2])),  # low-pass
        (np.array([1 / w3, 1.0]), np.array([1 / w4**2, 1 / (q4 * w4), 1.0])),  # a-v transition
        (np.array([1 / w5**2, 1 / (q5 * w5), 1.0]) * (w5 / w6) ** 2, np.array([1 / w6**2, 1 / (q6 * w6), 1.0])),
    ]


def _wk_complex(freq_hz: np.ndarray) -> np.ndarray:
    p = 2j * np.pi * freq_hz
    response = np.full(np.shape(p), WK_PARAMETERS["K"], dtype=complex)
    for numerator, denominator in _wk_factors():
        response = response * np.polyval(numerator, p) / np.polyval(denominator, p)
    return response


def wk_transfer_function() -> tuple[np.ndarray, np.ndarray]:
    """W_k(p) as one rational function: (numerator, denominator) coefficients in p [rad/s],
    highest power first, of degrees 5 and 8; for filtering a signal in time (its state space
    discretised, as `simulate` does)."""
    numerator, denominator = np.array([WK_PARAMETERS["K"]]), np.array([1.0])
    for num, den in _wk_factors():
        numerator, denominator = np.polymul(numerator, num), np.polymul(denominator, den)
    return numerator, denominator


def wk_state_space() -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """W_k as a state space (A (8, 8), B (8, 1), C (1, 8), D (1, 1)) in [rad/s]: its four filters
    in series, each in controllable form, so that no state is scaled by the product of all the
    corner frequencies (as one degree-8 realization would be). The same rational function as
    `wk_transfer_function`, hence `wk_response` exactly (to round-off); for optimal control
    with comfort weighted by W_k (`vm.optimal_active`)."""
    a, b, c, d = np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.array([[WK_PARAMETERS["K"]]])
    for numerator, denominator in _wk_factors():
        a2, b2, c2, d2 = scipy.signal.tf2ss(numerator, denominator)
        # Section 2 takes the output y = c x + d u of the chain so far as its input.
        a = np.block([[a, np.zeros((a.shape[0], 2))], [b2 @ c, a2]])
        b = np.vstack([b, b2 @ d])
        c = np.hstack([d2 @ c, c2])
        d = d2 @ d
    return a, b, c, d


def _check_freq(freq_hz: object) -> np.ndarray:
    try:
        freq = np.asarray(freq_hz, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"freq_hz must be an array of frequencies in Hz, got {freq_hz!r}") from None
    bad = ~(np.isfinite(freq) & (freq >= 0))
    if np.any(bad):
        raise ValueError(
            f"freq_hz must hold finite frequencies >= 0 Hz: got {freq[bad].flat[0]!r} (allowed [0, inf) Hz)"
        )
    return freq


def wk_weighting(freq_hz: object) -> np.ndarray:
    """|W_k(j 2 pi f)|: the ISO 2631-1 frequency weighting for vertical acceleration, seated.

    Parameters
    ----------
    freq_hz : array_like
        Frequencies [Hz], finite and >= 0.

    Returns
    -------
    ndarray, same shape as `freq_hz`
        The weighting factor (dimensionless): 0.48 at 1 Hz, 1.05 at 6.3 Hz, 0 at 0 Hz.
    """
    return np.abs(_wk_complex(_check_freq(freq_hz)))


def wk_response(freq_hz: object) -> np.ndarray:
    """The complex W_k(j 2 pi f), same shape as `freq_hz` (for filtering a signal in time or frequency)."""
    return _wk_complex(_check_freq(freq_hz))


def comfort_reaction(weighted_rms: float) -> str:
    """ISO 2631-1 Annex C wording for a frequency-weighted r.m.s. acceleration [m/s^2].

    Where the standard's ranges overlap both reactions are named, e.g. 0.55 m/s^2 gives
    'a little uncomfortable to fairly uncomfortable'.
    """
    value = check_number("weighted r.m.s. acceleration a_w [m/s^2]", weighted_rms, 0.0, math.inf, low_inclusive=True)
    matches = [reaction for low, high, reaction in COMFORT_REACTIONS if low <= value < high]
    return " to ".join(matches)
