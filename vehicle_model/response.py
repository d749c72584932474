"""Frequency responses indexed by (output, input) channel name."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .display import freq_range, html_summary, name_list, summary
from .linear_system import SecondOrderSystem
from .stability import UnstableDesignError, stability_of


@dataclass(frozen=True, eq=False)
class FrequencyResponse:
    """Complex frequency responses H(j 2 pi f) per unit amplitude of each named input.

    freq_hz : ndarray, shape (n_freq,)
    values : complex ndarray, shape (n_freq, n_out, n_in)
    `fr["body_pitch", "heave"]` is one channel, shape (n_freq,). Units of a channel are
    `output_units[out]` per `input_units[inp]`; see `unit(out, inp)`.
    """

    freq_hz: np.ndarray
    values: np.ndarray
    outputs: tuple[str, ...]
    inputs: tuple[str, ...]
    output_units: dict[str, str]
    input_units: dict[str, str]

    def channel_index(self, output: str, input: str) -> tuple[int, int]:
        """Where a channel sits in `values`: (output index, input index)."""
        if output not in self.outputs:
            raise KeyError(f"unknown output {output!r}: allowed {', '.join(self.outputs)}")
        if input not in self.inputs:
            raise KeyError(f"unknown input {input!r}: allowed {', '.join(self.inputs)}")
        return self.outputs.index(output), self.inputs.index(input)

    def __getitem__(self, key: tuple[str, str]) -> np.ndarray:
        if not (isinstance(key, tuple) and len(key) == 2):
            raise KeyError(f"index a response by (output, input), e.g. fr['body_pitch', 'heave']; got {key!r}")
        i, j = self.channel_index(*key)
        return self.values[:, i, j]

    def unit(self, output: str, input: str) -> str:
        """The unit of one channel, e.g. 'rad/m' for body pitch per metre of road heave."""
        self.channel_index(output, input)
        return channel_unit(self.output_units[output], self.input_units[input])

    def magnitude(self, output: str, input: str) -> np.ndarray:
        return np.abs(self[output, input])

    def magnitude_db(self, output: str, input: str) -> np.ndarray:
        """20 log10 |H|, with |H| = 0 clipped to the smallest positive float."""
        return magnitude_db(self[output, input])

    def phase_deg(self, output: str, input: str, initial_deg: float | None = None) -> np.ndarray:
        """Phase [deg], continuous along frequency (see `phase_deg`); `initial_deg=-180` gives
        python-control's `bode_plot` curve."""
        return phase_deg(self[output, input], initial_deg)

    def _summary(self) -> tuple[str, str, list[tuple[str, str]]]:
        return (
            "FrequencyResponse",
            f"{freq_range(self.freq_hz)}, {len(self.outputs)} outputs x {len(self.inputs)} inputs",
            [
                ("outputs", name_list(self.outputs)),
                ("inputs", name_list(self.inputs)),
                ("values", f"complex, shape {self.values.shape}; fr[output, input] is one channel"),
            ],
        )

    def __repr__(self) -> str:
        return summary(*self._summary())

    def _repr_html_(self) -> str:
        """The summary and the largest |H| of each channel over the frequencies, with its unit."""
        title, headline, lines = self._summary()
        peaks = np.max(np.abs(self.values), axis=0)  # (n_out, n_in)
        table = pd.DataFrame({"output": self.outputs, "unit": [self.output_units[o] for o in self.outputs]})
        for j, input in enumerate(self.inputs):
            table[f"peak |H| per {input} [{self.input_units[input]}]"] = peaks[:, j]
        return html_summary(title, headline, lines[2:], table)

    def _quantities(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """What both frames hold, by quantity name: values (n_out, n_in, n_freq) and units
        (n_out, n_in). One list, so that the wide and the long frame cannot differ."""
        along_freq = np.moveaxis(self.values, 0, -1)  # (n_out, n_in, n_freq): a channel's curve is contiguous
        shape = along_freq.shape[:2]
        channel_units = np.array([[self.unit(output, input) for input in self.inputs] for output in self.outputs])
        return {
            "magnitude": (np.abs(along_freq), channel_units),
            "magnitude_db": (magnitude_db(along_freq), np.full(shape, "dB")),
            "phase_deg": (phase_deg(along_freq), np.full(shape, "deg")),
        }

    def to_frame(self, form: str = "wide") -> pd.DataFrame:
        """The responses as a table; both forms hold the same quantities, `magnitude` (|H|),
        `magnitude_db` and `phase_deg` of every (output, input) pair.

        `form="wide"`: one row per frequency: `freq_hz`, then `"<output>/<input> <quantity>"`
        for every pair and quantity; units in `frame.attrs["units"]`.
        `form="long"` (tidy): one row per frequency, output, input and quantity, columns
        `freq_hz`, `output`, `input`, `quantity`, `value`, `unit`: what plotly express and
        seaborn take directly.
        """
        if form == "long":
            return self._long_frame()
        if form != "wide":
            raise ValueError(f"form = {form!r} is not a frame form: allowed 'wide', 'long'")
        columns: dict[str, np.ndarray] = {"freq_hz": self.freq_hz}
        units = {"freq_hz": "Hz"}
        quantities = self._quantities()
        for i, output in enumerate(self.outputs):
            for j, input in enumerate(self.inputs):
                for quantity, (values, unit) in quantities.items():
                    column = f"{output}/{input} {quantity}"
                    columns[column], units[column] = values[i, j], str(unit[i, j])
        frame = pd.DataFrame(columns)
        frame.attrs["units"] = units
        return frame

    def _long_frame(self) -> pd.DataFrame:
        n_freq, n_out, n_in = self.values.shape
        quantities = self._quantities()
        shape = (len(quantities), n_out, n_in, n_freq)
        which, output, input, freq = np.indices(shape).reshape(4, -1)
        units = np.stack([unit for _, unit in quantities.values()])
        return pd.DataFrame(
            {
                "freq_hz": self.freq_hz[freq],
                "output": np.array(self.outputs)[output],
                "input": np.array(self.inputs)[input],
                "quantity": np.array(list(quantities))[which],
                "value": np.stack([value for value, _ in quantities.values()]).reshape(-1),
                "unit": units[which, output, input],
            }
        )


def channel_unit(output_unit: str, input_unit: str) -> str:
    """The unit of a response per unit input, e.g. 'rad/m' or '(m/s^2)/rad'."""
    return f"({output_unit})/{input_unit}" if "/" in output_unit else f"{output_unit}/{input_unit}"


MAGNITUDE_FLOOR = float(np.finfo(float).tiny)
"""The smallest magnitude `magnitude_db` takes the logarithm of: an exact zero is drawn at
about -6153 dB rather than as -inf."""


def magnitude_db(values: np.ndarray) -> np.ndarray:
    """20 log10 |values| [dB], |values| floored at `MAGNITUDE_FLOOR`."""
    return 20 * np.log10(np.maximum(np.abs(values), MAGNITUDE_FLOOR))


def phase_deg(values: np.ndarray, initial_deg: float | None = None) -> np.ndarray:
    """Phase of complex values [deg], continuous along the last axis (frequency).

    By default the first point is the principal value, in (-180, 180], and the rest follow
    without jumps: a static gain of +1 reads 0 deg, of -1 180 deg, a lead is positive. The
    page draws this. With `initial_deg`, the curve is shifted by whole turns so that its first
    point lies within 180 deg of `initial_deg`, as python-control's `bode_plot` does with its
    `initial_phase` (-180 deg there by default, which draws a gain of +1 as -360 deg once
    round-off makes its first phase a hair above 0, and a 2 deg lead as -358 deg: why the
    library does not take it as its default).
    """
    phase = np.degrees(np.unwrap(np.angle(values), axis=-1))
    if initial_deg is None:
        return phase
    offset = phase[..., :1] - initial_deg
    turns = np.where(np.abs(offset) > 180.0, np.round(offset / 360.0), 0.0)
    return phase - 360.0 * turns


def check_frequencies(freq_hz: object) -> np.ndarray:
    """`freq_hz` as a 1-D float array of finite, non-negative frequencies, or `ValueError`."""
    try:
        freq = np.atleast_1d(np.asarray(freq_hz, dtype=float))
    except (TypeError, ValueError):
        raise ValueError(f"freq_hz must be an array of frequencies in Hz, got {freq_hz!r}") from None
    if freq.ndim != 1 or freq.size == 0:
        raise ValueError(f"freq_hz must be a non-empty 1-D array of frequencies in Hz, got shape {freq.shape}")
    if not np.all(np.isfinite(freq)) or np.any(freq < 0):
        bad = float(freq[~(np.isfinite(freq) & (freq >= 0))][0])
        raise ValueError(f"freq_hz must hold finite frequencies >= 0 Hz, got {bad!r}")
    return freq


def system_response(
    system: SecondOrderSystem,
    freq_hz: object,
    output_units: dict[str, str],
    input_units: dict[str, str],
    *,
    allow_unstable: bool = False,
    design: tuple = (),
) -> FrequencyResponse:
    """The `FrequencyResponse` of `system`, refusing an unstable one unless asked; `design`
    is the parameter objects it was built from (their unusual values go into the error)."""
    freq = check_frequencies(freq_hz)
    if not allow_unstable:
        verdict = stability_of(system.eigen()[0], design)
        if not (verdict.stable or verdict.marginal):
            raise UnstableDesignError(
                f"the design is {verdict.message}; its frequency response has no physical meaning "
                "(pass allow_unstable=True to compute it anyway)"
            )
    return FrequencyResponse(
        freq_hz=freq,
        values=system.frequency_response(freq),
        outputs=system.output_names,
        inputs=system.input_names,
        output_units=output_units,
        input_units=input_units,
    )
