"""Small validators used by the frozen input dataclasses.

Each raises :class:`ValueError` with a message that names the field, the value and what was
expected, so that the message can be shown to an engineer as it is.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
import numpy.typing as npt


def positive(name: str, value: float, unit: str) -> None:
    """Require a finite value > 0."""
    if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
        raise ValueError(f"{name} = {value!r}: expected a positive number [{unit}]")


def non_negative(name: str, value: float, unit: str) -> None:
    """Require a finite value >= 0."""
    if not (isinstance(value, int | float) and math.isfinite(value) and value >= 0):
        raise ValueError(f"{name} = {value!r}: expected a number >= 0 [{unit}]")


def in_range(name: str, value: float, lo: float, hi: float, unit: str) -> None:
    """Require lo <= value <= hi."""
    if not (isinstance(value, int | float) and math.isfinite(value) and lo <= value <= hi):
        raise ValueError(f"{name} = {value!r}: expected a number in [{lo}, {hi}] [{unit}]")


def all_positive(name: str, values: Iterable[float], unit: str) -> None:
    """Require every item to be a finite value > 0 (the message names the index)."""
    for i, value in enumerate(values):
        positive(f"{name}[{i}]", value, unit)


def readonly_vector(values: npt.ArrayLike, name: str) -> npt.NDArray[np.float64]:
    """A read-only float copy of a 1-D array (for frozen dataclasses); ValueError otherwise."""
    arr = np.array(values, dtype=np.float64, copy=True)
    if arr.ndim != 1:
        raise ValueError(f"{name}: expected a 1-D array, got shape {arr.shape}")
    arr.setflags(write=False)
    return arr
