"""Indices of the wheel–rail forces: the wheel unloading ΔQ/Q0 and the loss of contact.

``Q`` shape (n_wheels, n_t) is the vertical wheel–rail contact force [N], positive in
compression, time last; ``Q0`` the static wheel load [N]; ``Q ≤ 0`` means loss of contact
(KTH report §2.6, eq. (2.8)).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from solver.interaction.indices.windows import TimeWindow, _clip, _per_wheel

__all__ = [
    "contact_loss_intervals",
    "max_contact_loss_duration",
    "wheel_unloading",
]

FloatArray = NDArray[np.float64]


def _forces(Q: ArrayLike, name: str = "Q") -> FloatArray:
    arr = np.asarray(Q, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] < 1:
        raise ValueError(f"{name}: expected shape (n_wheels, n_t), got {arr.shape} [N]")
    return arr


def _time(t: ArrayLike, n_t: int) -> FloatArray:
    ta = np.asarray(t, dtype=np.float64)
    if ta.shape != (n_t,):
        raise ValueError(f"t: expected shape ({n_t},) (one time per sample), got {ta.shape} [s]")
    if n_t > 1 and not np.all(np.diff(ta) > 0):
        raise ValueError("t: expected strictly increasing times [s]")
    return ta


def _static_loads(Q0: ArrayLike, n_wheels: int) -> FloatArray:
    q0 = np.asarray(Q0, dtype=np.float64)
    if q0.shape != (n_wheels,):
        raise ValueError(f"Q0: expected shape ({n_wheels},) (one per wheel), got {q0.shape} [N]")
    if not np.all(np.isfinite(q0) & (q0 > 0)):
        i = int(np.flatnonzero(~(np.isfinite(q0) & (q0 > 0)))[0])
        raise ValueError(f"Q0[{i}] = {float(q0[i])!r}: expected a positive static wheel load [N]")
    return q0


def wheel_unloading(Q: ArrayLike, Q0: ArrayLike, mask: ArrayLike | None = None) -> FloatArray:
    """Wheel-unloading ratio ``ΔQ/Q0 = (Q0 − Q_min)/Q0`` per wheel (KTH report eq. (2.8)).

    Parameters
    ----------
    Q : array_like, shape (n_wheels, n_t)
        Wheel–rail force [N] (filtered or not), positive in compression.
    Q0 : array_like, shape (n_wheels,)
        Static wheel load [N].
    mask : array_like of bool, shape (n_wheels, n_t) or (n_t,), optional
        Samples to consider (e.g. :func:`window_masks`); every wheel needs at least one.

    Returns
    -------
    ndarray, shape (n_wheels,)
        ΔQ/Q0 [-]; 1 at the onset of contact loss, > 1 if ``Q`` goes negative (a bilateral
        contact law).
    """
    q = _forces(Q)
    q0 = _static_loads(Q0, q.shape[0])
    if mask is None:
        q_min = q.min(axis=-1)
    else:
        m = np.broadcast_to(np.asarray(mask, dtype=bool), q.shape)
        empty = ~m.any(axis=-1)
        if np.any(empty):
            raise ValueError(f"mask: wheel {int(np.flatnonzero(empty)[0])} has no sample selected")
        q_min = np.where(m, q, np.inf).min(axis=-1)
    return np.asarray((q0 - q_min) / q0)


def contact_loss_intervals(
    Q: ArrayLike, t: ArrayLike, threshold: float = 0.0
) -> tuple[FloatArray, ...]:
    """Intervals of loss of contact ``Q ≤ threshold`` per wheel, from the unfiltered force.

    The start and end of each interval are where the straight line between two samples
    crosses ``threshold`` (sub-step linear interpolation); an interval open at the start or
    end of the record starts at ``t[0]`` or ends at ``t[-1]``.

    Parameters
    ----------
    Q : array_like, shape (n_wheels, n_t)
        Wheel–rail force [N].
    t : array_like, shape (n_t,)
        Times [s], increasing.
    threshold : float
        Force at and below which contact is lost [N].

    Returns
    -------
    tuple of ndarray, one per wheel, each shape (n_intervals, 2)
        ``(t_start, t_end)`` of every loss of contact [s] (zero rows when none).
    """
    q = _forces(Q)
    ta = _time(t, q.shape[1])
    if not math.isfinite(threshold):
        raise ValueError(f"threshold = {threshold!r}: expected a finite force [N]")
    return tuple(_intervals(row, ta, threshold) for row in q)


def _intervals(q: FloatArray, t: FloatArray, thr: float) -> FloatArray:
    below = q <= thr
    if not below.any():
        return np.zeros((0, 2))
    step = np.diff(below.astype(np.int8))
    first = np.flatnonzero(step == 1) + 1  # first sample of a loss
    last = np.flatnonzero(step == -1)  # last sample of a loss
    if below[0]:
        first = np.concatenate(([0], first))
    if below[-1]:
        last = np.concatenate((last, [q.size - 1]))
    t_start = t[first].copy()
    inner = first > 0
    a, b = first[inner] - 1, first[inner]  # a in contact, b not
    t_start[inner] = t[a] + (q[a] - thr) / (q[a] - q[b]) * (t[b] - t[a])
    t_end = t[last].copy()
    inner = last < q.size - 1
    a, b = last[inner], last[inner] + 1  # a not in contact, b in contact
    t_end[inner] = t[a] + (thr - q[a]) / (q[b] - q[a]) * (t[b] - t[a])
    return np.column_stack((t_start, t_end))


def max_contact_loss_duration(
    Q: ArrayLike,
    t: ArrayLike,
    threshold: float = 0.0,
    windows: TimeWindow | Sequence[TimeWindow | None] | None = None,
) -> FloatArray:
    """Longest single loss of contact per wheel [s], shape (n_wheels,); 0 where none.

    ``windows`` (one for all wheels or one per wheel) clips the intervals of
    :func:`contact_loss_intervals`; a wheel whose window is None gives NaN.
    """
    q = _forces(Q)
    wins = _per_wheel(windows, q.shape[0])
    out = np.zeros(q.shape[0])
    for i, iv in enumerate(contact_loss_intervals(q, t, threshold)):
        if windows is not None and wins[i] is None:
            out[i] = math.nan
            continue
        c = _clip(iv, wins[i])
        out[i] = float(np.max(c[:, 1] - c[:, 0])) if c.shape[0] else 0.0
    return out
