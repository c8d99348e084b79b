"""Helpers shared by the irregularity modules: 2π, the relative tolerance, wavelength bands,
uniform grids and the checks of counts and seeds.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from solver._validate import positive

FloatArray = NDArray[np.float64]
TWO_PI = 2.0 * math.pi
_REL = 1e-9
"""Relative tolerance for band edges, grid checks and range checks."""


def _check_band(name_min: str, name_max: str, lam_min: float, lam_max: float) -> None:
    positive(name_min, lam_min, "m")
    positive(name_max, lam_max, "m")
    if not lam_min < lam_max:
        raise ValueError(
            f"{name_min} = {lam_min!r}, {name_max} = {lam_max!r}: expected {name_min} < "
            f"{name_max} [m]"
        )


def _in_band(wavelength: FloatArray, lam_min: float, lam_max: float) -> NDArray[np.bool_]:
    """Lines with ``lam_min ≤ λ ≤ lam_max`` (edges included to a relative 1e-9)."""
    return np.asarray((wavelength >= lam_min * (1 - _REL)) & (wavelength <= lam_max * (1 + _REL)))


def _uniform_step(x: FloatArray) -> float | None:
    dx = float(x[-1] - x[0]) / (x.size - 1)
    return dx if np.all(np.abs(np.diff(x) - dx) <= 1e-6 * dx) else None


def _check_count(name: str, value: object, minimum: int = 1) -> None:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < minimum:
        raise ValueError(f"{name} = {value!r}: expected an integer ≥ {minimum}")


def _check_seed(name: str, seed: object) -> None:
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ValueError(f"{name} = {seed!r}: expected a non-negative integer seed")
