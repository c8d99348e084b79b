"""The running-safety and comfort indices of one passage and their checks.

:func:`running_safety_indices` filters the wheel–rail forces, evaluates each wheel inside its
window (ΔQ/Q0 filtered and unfiltered, the longest loss of contact) and the car bodies inside
theirs, and says where each index is reached; :class:`RunningSafetyIndices` holds them and
checks them against their limits (KTH report §2.6, §2.7, §3.1.4).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from solver._validate import positive
from solver.eurocode.checks import CheckResult
from solver.eurocode.en1990_a2 import b_v
from solver.interaction.indices.car_body import CarBodyAcceleration
from solver.interaction.indices.filters import (
    FILTER_CUTOFF,
    FILTER_ORDER,
    filter_settling_time,
    lowpass,
)
from solver.interaction.indices.limits import (
    CAR_BODY_ACCELERATION,
    CONTACT_LOSS,
    CONTACT_LOSS_LIMIT,
    DELTA_Q_FILTERED,
    DELTA_Q_LIMIT_FILTERED,
    DELTA_Q_LIMIT_UNFILTERED,
    DELTA_Q_UNFILTERED,
)
from solver.interaction.indices.wheel_forces import (
    _forces,
    _static_loads,
    _time,
    contact_loss_intervals,
)
from solver.interaction.indices.windows import TimeWindow, _clip, _per_wheel, window_masks

__all__ = [
    "GoverningPoint",
    "RunningSafetyIndices",
    "running_safety_indices",
]

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]


@dataclass(frozen=True)
class GoverningPoint:
    """Where an index is reached: wheel (row of Q) or car body, its carriage, and the time.

    Attributes
    ----------
    wheel : int or None
        Row of ``Q``; None for car-body indices.
    carriage : int or None
        Carriage (or car body) label given by the caller, None if unknown.
    t : float
        Time of the governing value [s] (the start of the longest contact loss).
    """

    wheel: int | None
    carriage: int | None
    t: float

    def describe(self) -> str:
        """Short text, e.g. ``"wheel 12, carriage 3, t = 1.234 s"``."""
        parts = []
        if self.wheel is not None:
            parts.append(f"wheel {self.wheel}")
        if self.carriage is not None:
            parts.append(f"carriage {self.carriage}")
        parts.append(f"t = {self.t:.4g} s")
        return ", ".join(parts)


@dataclass(frozen=True)
class RunningSafetyIndices:
    """Running-safety and comfort indices of one passage (KTH report §2.6, §2.7, §3.1.4).

    Attributes
    ----------
    delta_q_filtered : float
        Largest ΔQ/Q0 from forces low-pass filtered at ``filter_cutoff`` [-].
    delta_q_unfiltered : float
        Largest ΔQ/Q0 from the unfiltered forces [-].
    contact_loss_duration : float
        Longest single loss of contact, unfiltered force [s].
    car_body_acceleration : float or None
        Largest |a| at the centre and the ends of the car bodies [m/s²]; None if not given.
    at_delta_q_filtered, at_delta_q_unfiltered, at_contact_loss : GoverningPoint
        Where each wheel index is reached.
    at_car_body_acceleration : GoverningPoint or None
        Where the car-body index is reached (``carriage`` = car-body row).
    per_wheel_delta_q_filtered, per_wheel_delta_q_unfiltered : ndarray, shape (n_wheels,)
        ΔQ/Q0 of each wheel [-]; NaN for wheels without a window.
    per_wheel_contact_loss : ndarray, shape (n_wheels,)
        Longest contact loss of each wheel [s]; NaN for wheels without a window.
    per_body_car_body_acceleration : ndarray, shape (n_bodies,) or None
        Peak |a| of each car body [m/s²]; NaN for bodies without a window.
    filter_cutoff : float
        Cut-off of the filter [Hz].
    filter_order : int
        Order of the single-pass Butterworth filter.
    warnings : tuple of str
        E.g. a window closer to the record's ends than the filter's settling time.
    """

    delta_q_filtered: float
    delta_q_unfiltered: float
    contact_loss_duration: float
    car_body_acceleration: float | None
    at_delta_q_filtered: GoverningPoint
    at_delta_q_unfiltered: GoverningPoint
    at_contact_loss: GoverningPoint
    at_car_body_acceleration: GoverningPoint | None
    per_wheel_delta_q_filtered: FloatArray
    per_wheel_delta_q_unfiltered: FloatArray
    per_wheel_contact_loss: FloatArray
    per_body_car_body_acceleration: FloatArray | None
    filter_cutoff: float = FILTER_CUTOFF
    filter_order: int = FILTER_ORDER
    warnings: tuple[str, ...] = ()

    def checks(
        self, comfort_level: str = "very good", include_comparisons: bool = True
    ) -> list[CheckResult]:
        """The indices against their limits as :class:`~solver.eurocode.checks.CheckResult`.

        Filtered ΔQ/Q0 ≤ 0.6, contact-loss duration ≤ 0.015 s, car-body acceleration ≤ b_v of
        ``comfort_level`` (1.0 m/s² "very good"), and, if ``include_comparisons``, the
        unfiltered ΔQ/Q0 ≤ 0.8 (Japanese limit, a comparison only in the report).
        """
        filt = (
            f"Butterworth of order {self.filter_order} at {self.filter_cutoff:g} Hz, "
            "forward–backward"
        )
        out = [
            CheckResult.of(
                DELTA_Q_FILTERED,
                self.delta_q_filtered,
                DELTA_Q_LIMIT_FILTERED,
                "-",
                note=f"{self.at_delta_q_filtered.describe()}; wheel–rail force low-pass filtered "
                f"({filt})",
            ),
            CheckResult.of(
                CONTACT_LOSS,
                self.contact_loss_duration,
                CONTACT_LOSS_LIMIT,
                "s",
                note=f"{self.at_contact_loss.describe()}; unfiltered wheel–rail force ≤ 0",
            ),
        ]
        if include_comparisons:
            out.append(
                CheckResult.of(
                    DELTA_Q_UNFILTERED,
                    self.delta_q_unfiltered,
                    DELTA_Q_LIMIT_UNFILTERED,
                    "-",
                    note=f"{self.at_delta_q_unfiltered.describe()}; Japanese limit, not a "
                    "criterion of the KTH report",
                )
            )
        if self.car_body_acceleration is not None and self.at_car_body_acceleration is not None:
            out.append(
                CheckResult.of(
                    CAR_BODY_ACCELERATION,
                    self.car_body_acceleration,
                    b_v(comfort_level),
                    "m/s²",
                    note=f"car body {self.at_car_body_acceleration.describe()}; max |a| at "
                    f"centre and ends, unfiltered; comfort level {comfort_level!r}; the vehicle "
                    "damping's definition moves it by up to 19 % (docs/vehicles.md)",
                )
            )
        return out


def _check_step(t: FloatArray, dt: float) -> None:
    positive("dt", dt, "s")
    if t.size > 1 and np.max(np.abs(np.diff(t) - dt)) > 1e-6 * dt:
        raise ValueError(f"t: expected uniform samples at dt = {dt!r} s (the filter needs them)")


def _label(labels: Sequence[int] | None, i: int) -> int | None:
    return None if labels is None else int(labels[i])


def running_safety_indices(
    Q: ArrayLike,
    Q0: ArrayLike,
    t: ArrayLike,
    dt: float,
    windows: TimeWindow | Sequence[TimeWindow | None],
    *,
    wheel_carriage: Sequence[int] | None = None,
    car_body: CarBodyAcceleration | None = None,
    body_windows: TimeWindow | Sequence[TimeWindow | None] | None = None,
    cutoff: float = FILTER_CUTOFF,
    order: int = FILTER_ORDER,
    threshold: float = 0.0,
) -> RunningSafetyIndices:
    """Running-safety and comfort indices of a passage over given windows.

    The whole force history is filtered first (:func:`lowpass`), then each wheel is
    evaluated only inside its window; the maxima are taken over the wheels that have one.
    Which wheels count (the report: the central articulated carriages) is decided by the
    caller through ``windows`` (None = wheel not evaluated).

    Parameters
    ----------
    Q : array_like, shape (n_wheels, n_t)
        Unfiltered wheel–rail forces [N].
    Q0 : array_like, shape (n_wheels,)
        Static wheel loads [N].
    t : array_like, shape (n_t,)
        Times [s], uniform with step ``dt``.
    dt : float
        Time step [s].
    windows : TimeWindow or sequence of (TimeWindow or None), length n_wheels
        Evaluation window of each wheel (one window for all, or e.g.
        :func:`extraction_window` of its carriage).
    wheel_carriage : sequence of int, length n_wheels, optional
        Carriage label of each wheel, reported in the governing points.
    car_body : CarBodyAcceleration, optional
        Car-body accelerations (:func:`car_body_acceleration`), shape (n_bodies, n_t).
    body_windows : TimeWindow or sequence of (TimeWindow or None), length n_bodies, optional
        Windows of the car bodies; default: all samples.
    cutoff, order : float, int
        Filter of the filtered unloading [Hz], [-].
    threshold : float
        Contact-loss threshold [N].

    Returns
    -------
    RunningSafetyIndices
    """
    q = _forces(Q)
    n_w, n_t = q.shape
    q0 = _static_loads(Q0, n_w)
    ta = _time(t, n_t)
    _check_step(ta, dt)
    wins, masks, used = _wheel_windows(ta, windows, n_w, wheel_carriage)
    qf = lowpass(q, dt, cutoff, order)
    warnings = _end_warnings(ta, wins, filter_settling_time(cutoff, order))

    per_f, dq_f, at_f = _unloading(qf, q0, ta, masks, used, wheel_carriage)
    per_u, dq_u, at_u = _unloading(q, q0, ta, masks, used, wheel_carriage)
    per_loss, loss, at_loss = _longest_contact_loss(q, ta, threshold, wins, wheel_carriage)

    acc, at_acc, per_body = None, None, None
    if car_body is not None:
        per_body, acc, at_acc = _car_body_peak(car_body, ta, body_windows)

    return RunningSafetyIndices(
        delta_q_filtered=dq_f,
        delta_q_unfiltered=dq_u,
        contact_loss_duration=loss,
        car_body_acceleration=acc,
        at_delta_q_filtered=at_f,
        at_delta_q_unfiltered=at_u,
        at_contact_loss=at_loss,
        at_car_body_acceleration=at_acc,
        per_wheel_delta_q_filtered=np.asarray(per_f),
        per_wheel_delta_q_unfiltered=np.asarray(per_u),
        per_wheel_contact_loss=per_loss,
        per_body_car_body_acceleration=per_body,
        filter_cutoff=float(cutoff),
        filter_order=int(order),
        warnings=warnings,
    )


def _wheel_windows(
    t: FloatArray,
    windows: TimeWindow | Sequence[TimeWindow | None],
    n_wheels: int,
    wheel_carriage: Sequence[int] | None,
) -> tuple[list[TimeWindow | None], BoolArray, BoolArray]:
    """The window of each wheel, its mask on ``t`` and which wheels are evaluated.

    Returns ``(windows, masks, used)``: one window or None per wheel, masks shape
    (n_wheels, n_t), ``used`` shape (n_wheels,). ValueError when no wheel has a window, a
    window holds no sample of ``t`` or ``wheel_carriage`` has the wrong length.
    """
    wins = _per_wheel(windows, n_wheels)
    if all(w is None for w in wins):
        raise ValueError("windows: expected at least one wheel with a window, all are None")
    if wheel_carriage is not None and len(wheel_carriage) != n_wheels:
        raise ValueError(
            f"wheel_carriage: expected {n_wheels} labels (one per wheel), got {len(wheel_carriage)}"
        )
    masks = window_masks(t, wins)
    used = np.array([w is not None for w in wins])
    empty = np.flatnonzero(used & ~masks.any(axis=-1))
    if empty.size:
        i = int(empty[0])
        raise ValueError(
            f"windows[{i}] = {wins[i]!r}: contains no sample of t ({t[0]:g}–{t[-1]:g} s)"
        )
    return wins, masks, used


def _unloading(
    force: FloatArray,
    q0: FloatArray,
    t: FloatArray,
    masks: BoolArray,
    used: BoolArray,
    wheel_carriage: Sequence[int] | None,
) -> tuple[FloatArray, float, GoverningPoint]:
    """ΔQ/Q0 of each wheel inside its window (NaN where not used), the largest and where.

    ``force`` shape (n_wheels, n_t) [N] (filtered or not), ``q0`` shape (n_wheels,) [N],
    ``masks`` shape (n_wheels, n_t), ``used`` shape (n_wheels,).
    """
    n_w = force.shape[0]
    masked = np.where(masks, force, np.inf)
    k = masked.argmin(axis=-1)
    per = np.where(used, (q0 - masked[np.arange(n_w), k]) / q0, np.nan)
    i = int(np.nanargmax(per))
    return per, float(per[i]), GoverningPoint(i, _label(wheel_carriage, i), float(t[k[i]]))


def _longest_contact_loss(
    q: FloatArray,
    t: FloatArray,
    threshold: float,
    windows: Sequence[TimeWindow | None],
    wheel_carriage: Sequence[int] | None,
) -> tuple[FloatArray, float, GoverningPoint]:
    """Longest loss of contact of each wheel inside its window, the longest and where.

    ``q`` shape (n_wheels, n_t) [N], unfiltered. Returns the duration per wheel shape
    (n_wheels,) [s] (0 without a loss, NaN without a window), the longest [s] and its
    governing point (the start of that loss; the window's start when there is none).
    """
    n_w = q.shape[0]
    per_loss = np.full(n_w, np.nan)
    loss_start = np.full(n_w, np.nan)
    for i, iv in enumerate(contact_loss_intervals(q, t, threshold)):
        w = windows[i]
        if w is None:
            continue
        c = _clip(iv, w)
        if c.shape[0]:
            j = int(np.argmax(c[:, 1] - c[:, 0]))
            per_loss[i], loss_start[i] = float(c[j, 1] - c[j, 0]), float(c[j, 0])
        else:
            per_loss[i], loss_start[i] = 0.0, w.t_start
    i_loss = int(np.nanargmax(per_loss))
    at_loss = GoverningPoint(i_loss, _label(wheel_carriage, i_loss), float(loss_start[i_loss]))
    return per_loss, float(per_loss[i_loss]), at_loss


def _car_body_peak(
    car_body: CarBodyAcceleration,
    t: FloatArray,
    body_windows: TimeWindow | Sequence[TimeWindow | None] | None,
) -> tuple[FloatArray, float, GoverningPoint]:
    """Peak |a| of each car body inside its window, the largest and where.

    Returns the peak per body shape (n_bodies,) [m/s²] (NaN for a body without a sample in
    its window), the largest [m/s²] and its governing point (``carriage`` = car-body row).
    """
    n_t = t.size
    n_b = car_body.centre.shape[0]
    if car_body.centre.shape[1] != n_t:
        raise ValueError(f"car_body: expected {n_t} time samples, got {car_body.centre.shape[1]}")
    if body_windows is None:
        bmask = np.ones((n_b, n_t), dtype=bool)
    else:
        bmask = window_masks(t, _per_wheel(body_windows, n_b, "body_windows"))
    per_body = car_body.peak(bmask)
    if np.all(np.isnan(per_body)):
        raise ValueError("body_windows: no car body has a sample inside its window")
    b = int(np.nanargmax(per_body))
    a = np.maximum(
        np.maximum(np.abs(car_body.centre[b]), np.abs(car_body.front[b])),
        np.abs(car_body.rear[b]),
    )
    k = int(np.argmax(np.where(bmask[b], a, -np.inf)))
    return per_body, float(per_body[b]), GoverningPoint(None, b, float(t[k]))


def _end_warnings(
    t: FloatArray, windows: Sequence[TimeWindow | None], settle: float
) -> tuple[str, ...]:
    """A warning when a window lies within the filter's settling time of the record's ends."""
    close = [
        i
        for i, w in enumerate(windows)
        if w is not None and (w.t_end > t[-1] - settle or w.t_start < t[0] + settle)
    ]
    if not close:
        return ()
    i = close[0]
    w = windows[i]
    assert w is not None
    return (
        f"the window of wheel {i} ({w.t_start:.4g}–{w.t_end:.4g} s) lies within the filter's "
        f"settling time ({settle:.3g} s) of the record's ends ({t[0]:.4g}–{t[-1]:.4g} s), "
        f"as do {len(close) - 1} other windows: the filtered ΔQ/Q0 may depend on where the "
        "record ends; simulate further past the windows (solver.interaction.passage.passage_end)",
    )
