"""Euler–Bernoulli beam element kernels (two-node cubic Hermite element).

Pure functions of the element properties; no state. Sign convention used throughout
ttbi: the vertical displacement ``w`` is positive **downward** (in the direction of
gravity and of the axle loads) and the rotation is ``theta = dw/dx``.

Notes
-----
Element DOF order: ``[w1, theta1, w2, theta2]`` with node 1 at the left end (local
coordinate ``x = 0``) and node 2 at the right end (``x = length``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "beam_consistent_mass",
    "beam_stiffness",
    "hermite_shape",
]


FloatArray = NDArray[np.float64]


def beam_stiffness(EI: float, length: float) -> FloatArray:
    """Bending stiffness matrix of a Hermite beam element.

    Parameters
    ----------
    EI : float
        Bending stiffness [N m²].
    length : float
        Element length [m].

    Returns
    -------
    K : ndarray, shape (4, 4)
        Element stiffness in the DOF order ``[w1, theta1, w2, theta2]`` [N/m, N, N m/rad].
    """
    L = length
    k = EI / L**3
    return k * np.array(
        [
            [12.0, 6.0 * L, -12.0, 6.0 * L],
            [6.0 * L, 4.0 * L * L, -6.0 * L, 2.0 * L * L],
            [-12.0, -6.0 * L, 12.0, -6.0 * L],
            [6.0 * L, 2.0 * L * L, -6.0 * L, 4.0 * L * L],
        ]
    )


def beam_consistent_mass(mass: float, length: float) -> FloatArray:
    """Consistent mass matrix of a Hermite beam element.

    Parameters
    ----------
    mass : float
        Mass per unit length [kg/m].
    length : float
        Element length [m].

    Returns
    -------
    M : ndarray, shape (4, 4)
        Element mass in the DOF order ``[w1, theta1, w2, theta2]`` [kg, kg m, kg m²].
    """
    L = length
    c = mass * L / 420.0
    return c * np.array(
        [
            [156.0, 22.0 * L, 54.0, -13.0 * L],
            [22.0 * L, 4.0 * L * L, 13.0 * L, -3.0 * L * L],
            [54.0, 13.0 * L, 156.0, -22.0 * L],
            [-13.0 * L, -3.0 * L * L, -22.0 * L, 4.0 * L * L],
        ]
    )


def hermite_shape(xi: ArrayLike, length: ArrayLike, derivative: int = 0) -> FloatArray:
    """Hermite shape functions (or their x-derivatives) at local coordinates.

    Parameters
    ----------
    xi : array_like, shape (n,)
        Local coordinate ``x / length`` in [0, 1] [-].
    length : float or array_like, shape (n,)
        Element length [m] (one per point allowed).
    derivative : {0, 1, 2}
        0 for displacement, 1 for slope ``d/dx`` [1/m], 2 for curvature ``d²/dx²`` [1/m²].

    Returns
    -------
    N : ndarray, shape (n, 4)
        Row ``i`` maps the element DOFs ``[w1, theta1, w2, theta2]`` to the field (or its
        derivative) at ``xi[i]``.
    """
    s = np.asarray(xi, dtype=float)
    L = np.broadcast_to(np.asarray(length, dtype=float), s.shape)
    if derivative == 0:
        cols = (
            1.0 - 3.0 * s**2 + 2.0 * s**3,
            L * (s - 2.0 * s**2 + s**3),
            3.0 * s**2 - 2.0 * s**3,
            L * (-(s**2) + s**3),
        )
    elif derivative == 1:
        cols = (
            (-6.0 * s + 6.0 * s**2) / L,
            1.0 - 4.0 * s + 3.0 * s**2,
            (6.0 * s - 6.0 * s**2) / L,
            -2.0 * s + 3.0 * s**2,
        )
    elif derivative == 2:
        cols = (
            (-6.0 + 12.0 * s) / L**2,
            (-4.0 + 6.0 * s) / L,
            (6.0 - 12.0 * s) / L**2,
            (-2.0 + 6.0 * s) / L,
        )
    else:
        raise ValueError(f"derivative = {derivative!r}: expected 0, 1 or 2")
    return np.stack(cols, axis=-1)
