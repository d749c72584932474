"""A linear second-order system with named inputs and outputs, the core both models share.

    M q'' + C q' + K q = F u
    y = Cq q + Cv q' + Ca q'' + Du u

Its frequency response is one batched solve over all frequencies, its state space is
x = (q, q'), and its eigenvalues are those of the state matrix A.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import scipy.linalg
import scipy.signal

from .display import html_summary, name_list, summary
from .stability import stability_of


@dataclass(frozen=True, eq=False)
class StateSpace:
    """x' = A x + B u, y = C x + D u, with the names of states, inputs and outputs, and of
    the system itself (`name`: the design's, which `to_control` gives python-control).

    A : ndarray, shape (n_state, n_state); B : (n_state, n_in); C : (n_out, n_state); D : (n_out, n_in).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    output_names: tuple[str, ...]
    name: str = "system"

    def _summary(self) -> tuple[str, str, list[tuple[str, str]]]:
        n_out, n_in = self.D.shape
        return (
            f"StateSpace {self.name!r}",
            f"{len(self.state_names)} states, {n_in} inputs, {n_out} outputs, continuous time",
            [
                ("states", name_list(self.state_names)),
                ("inputs", name_list(self.input_names)),
                ("outputs", name_list(self.output_names)),
                ("eigenvalues", stability_of(np.linalg.eigvals(self.A)).message),
                ("hand-off", ".to_scipy(), .to_control()"),
            ],
        )

    def __repr__(self) -> str:
        return summary(*self._summary())

    def _repr_html_(self) -> str:
        """The summary and the eigenvalues of A [1/s], one row each."""
        title, headline, lines = self._summary()
        values = np.linalg.eigvals(self.A)
        table = pd.DataFrame(
            {"Re [1/s]": values.real, "Im [1/s]": values.imag, "|λ|/2π [Hz]": np.abs(values) / (2 * np.pi)}
        )
        return html_summary(title, headline, lines, table)

    def to_scipy(self) -> scipy.signal.StateSpace:
        """The same system as a `scipy.signal.StateSpace` (continuous time)."""
        return scipy.signal.StateSpace(self.A, self.B, self.C, self.D)

    def to_control(self, name: str | None = None) -> Any:
        """The same system as a python-control `StateSpace` (continuous time), its states,
        inputs and outputs named as here, so that `sys["body_pitch", "heave"]` works, and the
        system named `name` (by default this one's `name`, the design's), so that its plots are
        titled after the design (python-control adds "$indexed" to a channel taken out of it).

        Phase: python-control's `frequency_response(...).phase` is the angle in (-pi, pi] and
        its `bode_plot` starts the drawn phase within 180 deg of -180 deg; the library's
        `phase_deg` is continuous from the principal value at the first frequency, and
        `phase_deg(..., initial_deg=-180)` draws exactly the curve of `bode_plot`.

        The signs are the model's (SAE, z down): a positive road heave input moves the road
        down, away from the car, so the step response of a tire load to road heave starts
        negative (the tire unloads at once, by the tire rate times the step) and that of body
        heave settles at +1 (the body follows the road down).

        Needs the optional dependency python-control (`pip install control`, or the
        `control` extra); raises `ImportError` saying so when it is missing.
        """
        try:
            import control  # optional: the core of the library does not need it
        except ImportError:
            raise ImportError(
                "StateSpace.to_control() needs python-control: pip install control "
                "(or install this package with its 'control' extra)"
            ) from None
        return control.ss(
            self.A,
            self.B,
            self.C,
            self.D,
            states=list(self.state_names),
            inputs=list(self.input_names),
            outputs=list(self.output_names),
            name=self.name if name is None else name,
        )


@dataclass(frozen=True, eq=False)
class SecondOrderSystem:
    """Matrices of the second-order form above and the names that go with them.

    mass, damping, stiffness : ndarray, shape (n_dof, n_dof)
    input_matrix F : ndarray, shape (n_dof, n_in)
    output_displacement Cq, output_velocity Cv, output_acceleration Ca : ndarray, shape (n_out, n_dof)
    output_feedthrough Du : ndarray, shape (n_out, n_in)
    """

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    input_matrix: np.ndarray
    output_displacement: np.ndarray
    output_velocity: np.ndarray
    output_acceleration: np.ndarray
    output_feedthrough: np.ndarray
    coordinate_names: tuple[str, ...]
    input_names: tuple[str, ...]
    output_names: tuple[str, ...]

    def frequency_response(self, freq_hz: np.ndarray) -> np.ndarray:
        """Complex H(j 2 pi f), shape (n_freq, n_out, n_in), from one batched linear solve."""
        omega = 2 * np.pi * np.asarray(freq_hz, dtype=float)
        s = 1j * omega[:, None, None]
        dynamic_stiffness = s**2 * self.mass + s * self.damping + self.stiffness  # (n_freq, n_dof, n_dof)
        displacement = np.linalg.solve(
            dynamic_stiffness, np.broadcast_to(self.input_matrix, (omega.size, *self.input_matrix.shape))
        )
        output_map = self.output_displacement + s * self.output_velocity + s**2 * self.output_acceleration
        return output_map @ displacement + self.output_feedthrough

    def state_space(self) -> StateSpace:
        """A, B, C, D for the state x = (q, q')."""
        n = self.mass.shape[0]
        mass_inv_k = np.linalg.solve(self.mass, self.stiffness)
        mass_inv_c = np.linalg.solve(self.mass, self.damping)
        mass_inv_f = np.linalg.solve(self.mass, self.input_matrix)
        a = np.block([[np.zeros((n, n)), np.eye(n)], [-mass_inv_k, -mass_inv_c]])
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(mass_inv_f))):
            raise ValueError(
                "the model overflows floating point: a mass or inertia is far too small for the rates "
                f"(masses {np.diag(self.mass).tolist()}); check the parameters"
            )
        b = np.vstack([np.zeros_like(mass_inv_f), mass_inv_f])
        # q'' = -M^-1 K q - M^-1 C q' + M^-1 F u, so acceleration outputs feed through.
        c = np.hstack(
            [
                self.output_displacement - self.output_acceleration @ mass_inv_k,
                self.output_velocity - self.output_acceleration @ mass_inv_c,
            ]
        )
        d = self.output_feedthrough + self.output_acceleration @ mass_inv_f
        states = self.coordinate_names + tuple(f"d({name})/dt" for name in self.coordinate_names)
        return StateSpace(a, b, c, d, states, self.input_names, self.output_names)

    def eigen(self) -> tuple[np.ndarray, np.ndarray]:
        """Eigenvalues [1/s], shape (2 n_dof,), and the displacement part of the eigenvectors,
        shape (n_dof, 2 n_dof), of the state matrix A."""
        values, vectors = scipy.linalg.eig(self.state_space().A)
        return values, vectors[: self.mass.shape[0], :]
