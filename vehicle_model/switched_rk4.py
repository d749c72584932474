r"""Runge-Kutta integration of a linear system driven by a piecewise force, switching instants located.

The system is x' = A x + b(t) + B_f f(R x): `reads` R gives what the force reads of the state,
`force` f is smooth between the sign changes of the `switching` values G x + g0, affine in the
state (the damper laws' clips, a bump stop's contact), and has a kink or a jump across them. The input b(t) is linear
between samples. The classical fourth-order method loses its order on a step that straddles a
switch (the error of that step is then set by the kink, not by h^4), so every step is checked:
where a switching value changes sign over the step, the step is redone up to the first switch,
located by linear interpolation of the values over the step, refined once on a trial step to
that estimate (three-point interpolation), and the step goes on from there. The switch just
reached is not looked for again on the next step (its value is about zero there). At most
`MAX_SWITCHES_PER_SAMPLE` switches are located per sample interval, so a law that chatters
(a sliding mode, where each step crosses) costs at most that many extra steps per sample.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

MAX_SWITCHES_PER_SAMPLE = 8
"""The most switching instants located in one sample interval (each costs three RK4 steps)."""

_SIMULTANEOUS = 1e-9
"""Switches this close (a fraction of the step) count as one: the left and right corners of a
symmetric car on a symmetric road switch together, and must stay alike to round-off."""

Function = Callable[[np.ndarray], np.ndarray]


def integrate_switched(
    a: np.ndarray,
    drive: np.ndarray,
    force_input: np.ndarray,
    reads: np.ndarray,
    force: Function,
    switching: tuple[np.ndarray, np.ndarray],
    step_s: float,
    x0: np.ndarray,
    substeps: int,
) -> np.ndarray:
    """States at every sample, shape (n_time, n_state).

    a : (n, n) the linear part A; drive : (n_time, n) b at the samples, linear between them;
    force_input : (n, k) B_f; reads : (r, n) R; force(read (r,)) -> (k,); switching : (G, g0),
    the values G x + g0 (m,) whose signs select the smooth piece of `force`; `substeps` RK4
    steps per sample spacing `step_s` [s], besides the steps to the switches located."""
    n, n_read = a.shape[0], reads.shape[0]
    matrix, offset = switching
    stage_map = np.vstack([a, reads])  # one product gives A x and what the force reads
    full_map = np.vstack([stage_map, matrix])  # and at a step's end the switching values too
    states = np.empty((drive.shape[0], n))
    states[0] = x = x0
    mapped = full_map @ x

    def slope(state: np.ndarray, bu: np.ndarray) -> np.ndarray:
        product = stage_map @ state
        return product[:n] + bu + force_input @ force(product[n:])

    def advance(state: np.ndarray, k1: np.ndarray, h: float, middle: np.ndarray, end: np.ndarray) -> np.ndarray:
        """One RK4 step of length `h` [s] from `state` (derivative `k1`), inputs `middle`, `end`."""
        k2 = slope(state + (0.5 * h) * k1, middle)
        k3 = slope(state + (0.5 * h) * k2, middle)
        k4 = slope(state + h * k3, end)
        return state + (h / 6) * (k1 + k4 + 2 * (k2 + k3))

    h_sub = step_s / substeps
    fractions = np.arange(2 * substeps + 1) / (2 * substeps)  # substep ends and middles
    for k in range(drive.shape[0] - 1):
        start, change = drive[k], drive[k + 1] - drive[k]
        inputs = start + fractions[:, None] * change

        def input_at(tau: float, start: np.ndarray = start, change: np.ndarray = change) -> np.ndarray:
            return start + tau * change

        located = 0
        for j in range(substeps):
            tau, end = j / substeps, (j + 1) / substeps
            bu, whole = inputs[2 * j], True  # whole: the substep is not cut at a switch
            while True:
                k1 = mapped[:n] + bu + force_input @ force(mapped[n : n + n_read])
                values = mapped[n + n_read :] + offset
                if whole:
                    x_end = advance(x, k1, h_sub, inputs[2 * j + 1], inputs[2 * j + 2])
                else:
                    x_end = advance(x, k1, (end - tau) * step_s, input_at(0.5 * (tau + end)), inputs[2 * j + 2])
                mapped_end = full_map @ x_end
                values_end = mapped_end[n + n_read :] + offset
                crossed = values * values_end < 0
                if located >= MAX_SWITCHES_PER_SAMPLE or not crossed.any():
                    x, mapped = x_end, mapped_end
                    break
                located += 1

                def step_to(t: float, x: np.ndarray = x, k1: np.ndarray = k1, tau: float = tau) -> np.ndarray:
                    return advance(x, k1, (t - tau) * step_s, input_at(0.5 * (tau + t)), input_at(t))

                def values_at(t: float) -> np.ndarray:
                    return (matrix @ step_to(t)) + offset

                tau_switch, reached = _first_switch(values, values_end, crossed, tau, end, values_at)
                x = step_to(tau_switch)
                mapped = full_map @ x
                mapped[n + n_read :][reached] = -offset[reached]  # reached: its value counts as 0
                tau, bu, whole = tau_switch, input_at(tau_switch), False
        states[k + 1] = x
    return states


def _first_switch(
    values: np.ndarray,
    values_end: np.ndarray,
    crossed: np.ndarray,
    tau: float,
    end: float,
    values_at: Callable[[float], np.ndarray],
) -> tuple[float, np.ndarray]:
    """The instant (a fraction of the sample) of the first sign change over [tau, end], and
    which values change sign there (those of symmetric corners at once): linear interpolation
    over the step gives a trial instant, and the values on a trial step to it (`values_at`)
    give the three-point estimate."""
    fraction = np.where(crossed, values / np.where(crossed, values - values_end, 1.0), np.inf)
    trial = tau + (end - tau) * float(np.min(fraction))
    values_trial = values_at(trial)
    before = values * values_trial < 0
    after = ~before & (values_trial * values_end < 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        instants = np.where(
            before,
            tau + (trial - tau) * values / (values - values_trial),
            np.where(after, trial + (end - trial) * values_trial / (values_trial - values_end), np.inf),
        )
    if not np.isfinite(instants).any():  # the trial landed on the switch
        instants = np.where(crossed, trial + (end - tau) * (fraction - np.min(fraction)), np.inf)
    first = float(np.min(instants))
    return first, instants <= first + _SIMULTANEOUS * (end - tau)
