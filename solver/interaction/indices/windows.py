"""Evaluation windows in time: :class:`TimeWindow`, the report's extraction window of a
carriage (KTH report §3.1.4), one window per row and their masks on a time grid.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from solver._validate import non_negative, positive

__all__ = [
    "TimeWindow",
    "extraction_window",
    "window_masks",
]

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]


@dataclass(frozen=True)
class TimeWindow:
    """A closed time interval ``t_start ≤ t ≤ t_end`` [s]; unpacks as ``t0, t1 = window``."""

    t_start: float
    t_end: float

    def __post_init__(self) -> None:
        for name in ("t_start", "t_end"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value)):
                raise ValueError(f"{name} = {value!r}: expected a finite time [s]")
        if self.t_end < self.t_start:
            raise ValueError(f"t_end = {self.t_end!r}: expected ≥ t_start = {self.t_start!r} [s]")

    @property
    def duration(self) -> float:
        """``t_end − t_start`` [s]."""
        return self.t_end - self.t_start

    def mask(self, t: ArrayLike) -> BoolArray:
        """True for the times ``t`` [s] inside the window (any shape)."""
        ta = np.asarray(t, dtype=np.float64)
        return np.asarray((ta >= self.t_start) & (ta <= self.t_end))

    def __iter__(self) -> Iterator[float]:
        return iter((self.t_start, self.t_end))


def extraction_window(
    speed: float,
    x0_first_wheel: float,
    first_offset: float,
    last_offset: float,
    carriage_length: float,
    bridge_start: float,
    bridge_end: float,
) -> TimeWindow:
    """The report's time window of one carriage (KTH report §3.1.4).

    From when the carriage's first wheel reaches the bridge start until its last wheel is one
    carriage length past the bridge end. Wheel ``w`` is at ``x_w(t) = x0_first_wheel −
    offset_w + speed·t``.

    Parameters
    ----------
    speed : float
        Train speed [m/s], towards +x.
    x0_first_wheel : float
        Position of the train's first wheel at t = 0 [m].
    first_offset, last_offset : float
        Distances of the carriage's first and last wheel behind the train's first wheel [m]
        (``0 ≤ first_offset ≤ last_offset``).
    carriage_length : float
        Length of the carriage [m].
    bridge_start, bridge_end : float
        Track positions of the bridge ends [m] (the same positions on plain track for the
        reference run).

    Returns
    -------
    TimeWindow
        ``t_start = (bridge_start − x0_first_wheel + first_offset)/speed``,
        ``t_end = (bridge_end + carriage_length − x0_first_wheel + last_offset)/speed`` [s].
    """
    positive("speed", speed, "m/s")
    non_negative("first_offset", first_offset, "m")
    non_negative("last_offset", last_offset, "m")
    positive("carriage_length", carriage_length, "m")
    for name, value in (
        ("x0_first_wheel", x0_first_wheel),
        ("bridge_start", bridge_start),
        ("bridge_end", bridge_end),
    ):
        if not (isinstance(value, int | float) and math.isfinite(value)):
            raise ValueError(f"{name} = {value!r}: expected a finite position [m]")
    if last_offset < first_offset:
        raise ValueError(
            f"last_offset = {last_offset!r}: expected ≥ first_offset = {first_offset!r} [m]"
        )
    if bridge_end < bridge_start:
        raise ValueError(
            f"bridge_end = {bridge_end!r}: expected ≥ bridge_start = {bridge_start!r} [m]"
        )
    t_start = (bridge_start - x0_first_wheel + first_offset) / speed
    t_end = (bridge_end + carriage_length - x0_first_wheel + last_offset) / speed
    return TimeWindow(float(t_start), float(t_end))


def _per_wheel(
    windows: TimeWindow | Sequence[TimeWindow | None] | None, n: int, name: str = "windows"
) -> list[TimeWindow | None]:
    if windows is None or isinstance(windows, TimeWindow):
        return [windows] * n
    wins = list(windows)
    if len(wins) != n:
        raise ValueError(f"{name}: expected {n} windows (one per row), got {len(wins)}")
    for i, w in enumerate(wins):
        if w is not None and not isinstance(w, TimeWindow):
            raise ValueError(f"{name}[{i}] = {w!r}: expected a TimeWindow or None")
    return wins


def window_masks(t: ArrayLike, windows: Sequence[TimeWindow | None]) -> BoolArray:
    """Masks of ``windows`` on the times ``t``: shape (len(windows), n_t); None → all False."""
    ta = np.asarray(t, dtype=np.float64)
    if ta.ndim != 1:
        raise ValueError(f"t: expected shape (n_t,), got {ta.shape} [s]")
    out = np.zeros((len(windows), ta.size), dtype=bool)
    for i, w in enumerate(windows):
        if w is not None:
            out[i] = w.mask(ta)
    return out


def _clip(intervals: FloatArray, window: TimeWindow | None) -> FloatArray:
    if window is None or intervals.shape[0] == 0:
        return intervals
    clipped = np.column_stack(
        (np.maximum(intervals[:, 0], window.t_start), np.minimum(intervals[:, 1], window.t_end))
    )
    return clipped[clipped[:, 1] >= clipped[:, 0]]
