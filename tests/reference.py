"""Reference results derived by hand for the tests, independent of the library's code.

Everything here is written from the conventions page (axes, corners, TF, the equations of
motion) and from first principles; nothing calls into `vehicle_model` except to read the
plain numbers a `Vehicle` holds.
"""

from __future__ import annotations

import numpy as np

# --- Designs, as plain numbers -----------------------------------------------------------------

SEDAN_NUMBERS = {
    "sprung_mass": 1400.0,
    "pitch_inertia": 2100.0,
    "roll_inertia": 460.0,
    "cg_to_front": 1.15,
    "cg_to_rear": 1.45,
    "half_track_front": 0.74,
    "half_track_rear": 0.72,
    "unsprung_mass_front": 40.0,
    "unsprung_mass_rear": 45.0,
    "tire_rate_front": 200e3,
    "tire_rate_rear": 200e3,
    "driver_x": 0.3,
    "driver_y": -0.37,
}
"""The sedan of issue 2."""

SEDAN_CORNERS = {
    "wheel_rate_front": 22e3,
    "wheel_rate_rear": 25e3,
    "anti_roll_front": 12e3,
    "anti_roll_rear": 4e3,
    "damping_front": 1800.0,
    "damping_rear": 1700.0,
}

SYMMETRIC_NUMBERS = {
    "sprung_mass": 1500.0,
    "pitch_inertia": 2400.0,
    "roll_inertia": 520.0,
    "cg_to_front": 1.3,
    "cg_to_rear": 1.3,
    "half_track_front": 0.76,
    "half_track_rear": 0.76,
    "unsprung_mass_front": 42.0,
    "unsprung_mass_rear": 42.0,
    "tire_rate_front": 210e3,
    "tire_rate_rear": 210e3,
    "driver_x": 0.4,
    "driver_y": -0.35,
}

# Diagonal modal rates (heave, pitch, roll, warp) for the symmetric car.
SYMMETRIC_K = (90e3, 150e3, 80e3, 60e3)
SYMMETRIC_C = (6500.0, 9000.0, 3500.0, 2500.0)
SYMMETRIC_B = (5000.0, 7000.0, 2500.0, 0.0)


def tf_by_hand(a: float, b: float, tf: float, tr: float) -> np.ndarray:
    """TF of seed eq. 13, typed in from the conventions page: modal = TF @ corner."""
    w, q = a + b, b * tf + a * tr
    return np.array(
        [
            [b / (2 * w), b / (2 * w), a / (2 * w), a / (2 * w)],
            [-1 / (2 * w), -1 / (2 * w), 1 / (2 * w), 1 / (2 * w)],
            [-b / (2 * q), b / (2 * q), a / (2 * q), -a / (2 * q)],
            [-b / (2 * q), b / (2 * q), -a / (2 * q), a / (2 * q)],
        ]
    )


def tf_inverse_by_hand(a: float, b: float, tf: float, tr: float) -> np.ndarray:
    """inv(TF), column k the corner displacement of a unit mode k, solved by hand.

    Heave (1, 1, 1, 1) and pitch (-a, -a, b, b) are rigid. Roll and warp are antisymmetric,
    (-al, al, be, -be) and (-al, al, -be, be): TF row 3 gives (b al + a be) / q and row 4
    (b al - a be) / q, so roll needs b al = a be = q / 2 and warp b al = -a be = q / 2.
    """
    q = b * tf + a * tr
    al, be = q / (2 * b), q / (2 * a)
    return np.column_stack([[1, 1, 1, 1], [-a, -a, b, b], [-al, al, be, -be], [-al, al, -be, be]])


def jacobian_by_hand(a: float, b: float, tf: float, tr: float) -> np.ndarray:
    """J: zb1 = H - a P - tf R, zb2 = H - a P + tf R, zb3 = H + b P + tr R, zb4 = H + b P - tr R."""
    return np.array([[1, -a, -tf], [1, -a, tf], [1, b, tr], [1, b, -tr]], dtype=float)


def geometry(vehicle) -> tuple[float, float, float, float]:
    return vehicle.cg_to_front, vehicle.cg_to_rear, vehicle.half_track_front, vehicle.half_track_rear


def corner_x(vehicle) -> np.ndarray:
    a, b, _, _ = geometry(vehicle)
    return np.array([a, a, -b, -b])


def corner_y(vehicle) -> np.ndarray:
    _, _, tf, tr = geometry(vehicle)
    return np.array([-tf, tf, tr, -tr])


def unsprung(vehicle) -> np.ndarray:
    return np.array([vehicle.unsprung_mass_front] * 2 + [vehicle.unsprung_mass_rear] * 2)


def tire_rates(vehicle) -> np.ndarray:
    return np.array([vehicle.tire_rate_front] * 2 + [vehicle.tire_rate_rear] * 2)


def assemble(vehicle, stiffness, damping, absolute_damping):
    """M, C, K, F of the 7-DOF car from the virtual work of the corner forces.

    The corner force f = Kc zs + Cc zs' + Bc zb' pushes the body up (-z) and the wheel down
    (+z): the body's generalised force is -J^T f, each wheel's +f_i, and the tire adds
    -KT (zu - zr) on the wheels. Xc = TF^T Xm TF.
    """
    tf = tf_by_hand(*geometry(vehicle))
    jac = jacobian_by_hand(*geometry(vehicle))
    kc, cc, bc = (tf.T @ np.asarray(x, dtype=float) @ tf for x in (stiffness, damping, absolute_damping))
    kt = np.diag(tire_rates(vehicle))
    mass = np.diag([vehicle.sprung_mass, vehicle.pitch_inertia, vehicle.roll_inertia, *unsprung(vehicle)])
    stiff = np.zeros((7, 7))
    stiff[:3, :3] = jac.T @ kc @ jac
    stiff[:3, 3:] = -jac.T @ kc
    stiff[3:, :3] = -kc @ jac
    stiff[3:, 3:] = kc + kt
    damp = np.zeros((7, 7))
    damp[:3, :3] = jac.T @ (cc + bc) @ jac  # relative plus absolute on the body
    damp[:3, 3:] = -jac.T @ cc  # only relative damping sees the wheel velocity
    damp[3:, :3] = -(cc + bc) @ jac  # the actuator reacts on the wheel
    damp[3:, 3:] = cc
    forcing = np.zeros((7, 4))
    forcing[3:, :] = kt @ tf_inverse_by_hand(*geometry(vehicle))
    return mass, damp, stiff, forcing


ODD_CAR = {
    "sprung_mass": 1650.0,
    "pitch_inertia": 2900.0,
    "roll_inertia": 610.0,
    "cg_to_front": 1.35,
    "cg_to_rear": 1.25,
    "half_track_front": 0.78,
    "half_track_rear": 0.69,
    "unsprung_mass_front": 52.0,
    "unsprung_mass_rear": 38.0,
    "tire_rate_front": 240e3,
    "tire_rate_rear": 180e3,
    "driver_x": -0.2,
    "driver_y": 0.38,
}
"""Nothing equal front to rear, the CG ahead of mid-wheelbase: catches swapped axles."""


# --- The 2-DOF quarter car -------------------------------------------------------------------
#
# Body M (zb), wheel m (zu), z down. f = k (zb - zu) + c (zb' - zu') + b zb' pushes the body
# up and the wheel down:
#     M zb'' = -f,     m zu'' = f - kT (zu - zr).
# In the Laplace domain the dynamic stiffness is
#     [[M s^2 + (c + b) s + k,   -(c s + k)             ]] [zb]   [   0   ]
#     [[-((c + b) s + k),          m s^2 + c s + k + kT ]] [zu] = [kT zr  ]
# with determinant D(s) = (M s^2 + (c+b) s + k)(m s^2 + c s + k + kT) - (c s + k)((c+b) s + k),
# so by Cramer's rule
#     zb / zr = kT (c s + k) / D,     zu / zr = kT (M s^2 + (c + b) s + k) / D.
# Expanded, D(s) = M m s^4 + (M c + m (c + b)) s^3 + (M (k + kT) + m k) s^2 + (c + b) kT s + k kT.


def quarter_car_by_hand(M, m, k, c, b, kT, freq_hz) -> dict[str, np.ndarray]:
    """zb/zr, zu/zr, tire load kT (zu - zr)/zr [N/m] and suspension travel (zb - zu)/zr."""
    s = 2j * np.pi * np.asarray(freq_hz, dtype=float)
    det = (M * s**2 + (c + b) * s + k) * (m * s**2 + c * s + k + kT) - (c * s + k) * ((c + b) * s + k)
    zb = kT * (c * s + k) / det
    zu = kT * (M * s**2 + (c + b) * s + k) / det
    return {"body": zb, "wheel": zu, "tire_load": kT * (zu - 1), "travel": zb - zu, "s": s}


def quarter_car_polynomial(M, m, k, c, b, kT) -> np.ndarray:
    """Coefficients of D(s), highest power first (the expansion above)."""
    return np.array([M * m, M * c + m * (c + b), M * (k + kT) + m * k, (c + b) * kT, k * kT])


def quarter_car_roots(M, m, k, c, b, kT) -> np.ndarray:
    """The four roots of D(s), sorted by magnitude (the body pair first)."""
    roots = np.roots(quarter_car_polynomial(M, m, k, c, b, kT))
    return roots[np.argsort(np.abs(roots))]


def undamped_quarter_car_hz(M, m, k, kT) -> tuple[float, float]:
    """Roots of M m w^4 - (M (k + kT) + m k) w^2 + k kT = 0, in Hz, low then high."""
    p = M * (k + kT) + m * k
    disc = np.sqrt(p**2 - 4 * M * m * k * kT)
    w2 = ((p - disc) / (2 * M * m), (p + disc) / (2 * M * m))
    return tuple(float(np.sqrt(x) / (2 * np.pi)) for x in w2)


def hurwitz_stable_quartic(coefficients: np.ndarray) -> bool:
    """Routh-Hurwitz for a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0."""
    a4, a3, a2, a1, a0 = coefficients
    return bool(min(a4, a3, a2, a1, a0) > 0 and a3 * a2 - a4 * a1 > 0 and a3 * a2 * a1 - a4 * a1**2 - a3**2 * a0 > 0)


def natural_and_ratio(s1: complex, s2: complex) -> tuple[float, float]:
    """Natural frequency [Hz] and damping ratio of s^2 + 2 zeta wn s + wn^2 = (s - s1)(s - s2)."""
    wn = np.sqrt((s1 * s2).real)
    return float(wn / (2 * np.pi)), float(-(s1 + s2).real / (2 * wn))
