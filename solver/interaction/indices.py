"""Running-safety and comfort indices from interaction results.

Post-processing only: the 20 Hz low-pass filter, the wheel-unloading ratio ΔQ/Q0, the
intervals and durations of loss of wheel–rail contact, the report's extraction window of a
carriage, car-body accelerations at the centre and the ends, and the indices of a passage
with their limits (KTH report §2.6, §2.7, §3.1.4; see ``docs/interaction-data.md``).

Conventions
-----------
* Time is the last axis: wheel–rail forces ``Q`` shape (n_wheels, n_t) [N], car-body
  histories shape (n_bodies, n_t).
* ``Q`` is the vertical wheel–rail contact force, positive in compression; ``Q0`` the static
  wheel load [N]; ``Q ≤ 0`` means loss of contact.
* Car body: bounce ``z`` positive downward [m], pitch ``θ`` positive when the front end goes
  down [rad], so ``z_front = z + l_front θ`` and ``z_rear = z − l_rear θ``.
* The train runs towards +x at constant speed.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.signal as sig
from numpy.typing import ArrayLike, NDArray

from solver._validate import non_negative, positive
from solver.eurocode.checks import CheckKind, CheckResult
from solver.eurocode.en1990_a2 import COMFORT_LEVELS, COMFORT_LEVELS_PROVENANCE, b_v
from solver.provenance import UNVERIFIED_SINGLE, Provenance

__all__ = [
    "CAR_BODY_ACCELERATION",
    "CLAUSE_COMFORT_ACCELERATION",
    "CLAUSE_CONTACT_LOSS",
    "CLAUSE_DELTA_Q_FILTERED",
    "CLAUSE_DELTA_Q_UNFILTERED",
    "COMFORT_LEVELS",
    "COMFORT_LEVELS_PROVENANCE",
    "CONTACT_LOSS",
    "CONTACT_LOSS_LIMIT",
    "CONTACT_LOSS_LIMIT_PROVENANCE",
    "DELTA_Q_FILTERED",
    "DELTA_Q_LIMIT_FILTERED",
    "DELTA_Q_LIMIT_FILTERED_PROVENANCE",
    "DELTA_Q_LIMIT_UNFILTERED",
    "DELTA_Q_LIMIT_UNFILTERED_PROVENANCE",
    "DELTA_Q_UNFILTERED",
    "FILTER_CUTOFF",
    "FILTER_END_TOLERANCE",
    "FILTER_ORDER",
    "CarBodyAcceleration",
    "GoverningPoint",
    "RunningSafetyIndices",
    "TimeWindow",
    "car_body_acceleration",
    "contact_loss_intervals",
    "extraction_window",
    "filter_settling_time",
    "lowpass",
    "lowpass_gain",
    "max_contact_loss_duration",
    "running_safety_indices",
    "wheel_unloading",
    "window_masks",
]

log = logging.getLogger(__name__)

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

# ============================================================================ limits

FILTER_CUTOFF = 20.0
"""Low-pass cut-off for the filtered wheel–rail force and deck response [Hz] (KTH report
§2.6, §3.1.4, "as suggested by EN 14363")."""
FILTER_ORDER = 4
"""Order of the Butterworth filter, applied forward and backward (ttbi choice)."""
FILTER_END_TOLERANCE = 1e-4
"""Largest influence of a record's end on the filtered signal that :func:`filter_settling_time`
allows, as a fraction of the signal's magnitude [-]."""

DELTA_Q_LIMIT_FILTERED = 0.6
"""Limit of the wheel-unloading ratio ΔQ/Q0 from forces filtered at 20 Hz [-]."""
DELTA_Q_LIMIT_FILTERED_PROVENANCE = Provenance(
    status=UNVERIFIED_SINGLE,
    source="KTH report §2.6 (EN 14363 quasi-static limit ΔQ/Q0 < 0.6, applied by the report "
    "to forces low-pass filtered at 20 Hz; also the Chinese code)",
    clause="EN 14363",
)
DELTA_Q_LIMIT_UNFILTERED = 0.8
"""Japanese limit of the unfiltered wheel unloading ΔQ/Q0, normal track maintenance [-]."""
DELTA_Q_LIMIT_UNFILTERED_PROVENANCE = Provenance(
    status=UNVERIFIED_SINGLE,
    source="KTH report §2.6 (RTRI 2007; 0.37 for smooth profiles)",
    clause="RTRI (2007) design standard",
    note="not adopted by the report as a criterion; shown for comparison",
)
CONTACT_LOSS_LIMIT = 0.015
"""Limit of the duration of one loss of contact, unfiltered force [s]."""
CONTACT_LOSS_LIMIT_PROVENANCE = Provenance(
    status=UNVERIFIED_SINGLE,
    source="KTH report §2.6 (Ishida and Matsuo 1999, 15 ms for Y/Q; adopted by the report for "
    "the duration of contact loss)",
)

CLAUSE_DELTA_Q_FILTERED = "EN 14363 ΔQ/Q0 (KTH report §2.6)"
CLAUSE_DELTA_Q_UNFILTERED = "RTRI 2007 ΔQ/Q0 (KTH report §2.6)"
CLAUSE_CONTACT_LOSS = "Ishida and Matsuo 1999 (KTH report §2.6)"
CLAUSE_COMFORT_ACCELERATION = "EN 1990 A2.4.4.3.1, Table A2.9"

DELTA_Q_FILTERED = CheckKind(
    "delta_q_filtered", "filtered wheel unloading ΔQ/Q0", CLAUSE_DELTA_Q_FILTERED
)
CONTACT_LOSS = CheckKind("contact_loss_duration", "duration of contact loss", CLAUSE_CONTACT_LOSS)
CAR_BODY_ACCELERATION = CheckKind(
    "car_body_acceleration", "car-body acceleration", CLAUSE_COMFORT_ACCELERATION
)
DELTA_Q_UNFILTERED = CheckKind(
    "delta_q_unfiltered",
    "unfiltered wheel unloading ΔQ/Q0 (comparison)",
    CLAUSE_DELTA_Q_UNFILTERED,
    role="comparison",
)
"""The running-safety and comfort checks of a passage or a study (KTH report §2.6, §2.7); the
unfiltered wheel unloading is the report's comparison, never part of a verdict."""

# ============================================================================ filter


def _butter(dt: float, cutoff: float, order: int) -> FloatArray:
    positive("dt", dt, "s")
    positive("cutoff", cutoff, "Hz")
    if isinstance(order, bool) or not isinstance(order, int) or order < 1:
        raise ValueError(f"order = {order!r}: expected an integer ≥ 1")
    nyquist = 0.5 / dt
    if not cutoff < nyquist:
        raise ValueError(
            f"cutoff = {cutoff!r}: expected below the Nyquist frequency 1/(2 dt) = {nyquist:g} "
            "Hz (reduce dt) [Hz]"
        )
    return np.asarray(sig.butter(order, cutoff, btype="low", fs=1.0 / dt, output="sos"))


def lowpass(
    signal: ArrayLike, dt: float, cutoff: float = FILTER_CUTOFF, order: int = FILTER_ORDER
) -> FloatArray:
    """Zero-phase Butterworth low-pass along the last (time) axis.

    A digital Butterworth filter of ``order`` (bilinear transform, cut-off pre-warped) is
    applied forward and backward (``scipy.signal.sosfiltfilt``): no phase shift, amplitude
    response ``|H(f)|²`` (:func:`lowpass_gain`), i.e. an effective order ``2·order``
    roll-off and a gain of 0.5 (−6 dB) at ``cutoff``. Both ends are padded by odd reflection
    (point symmetry about the end sample, repeated for short records) over three periods of
    the cut-off (at least scipy's default pad), and the filter starts from its steady state
    for the first padded value (``sosfiltfilt`` initial conditions), so records of any length
    ≥ 2 are accepted; a record shorter than about 1/cutoff carries little information about
    the filtered signal.

    Parameters
    ----------
    signal : array_like, shape (..., n_t)
        Samples at the step ``dt``, time last (e.g. Q [N], deck acceleration [m/s²]).
    dt : float
        Time step [s].
    cutoff : float
        Cut-off frequency [Hz]; below 1/(2 dt).
    order : int
        Order of the single-pass filter.

    Returns
    -------
    ndarray, shape (..., n_t)
        Filtered signal, same unit.

    Notes
    -----
    The KTH report filters "at 20 Hz, as suggested by EN 14363" without giving the filter
    type; this filter is ttbi's documented choice, not a quotation of EN 14363.
    """
    x = np.asarray(signal, dtype=np.float64)
    if x.ndim < 1:
        raise ValueError(f"signal: expected an array with time last, got shape {x.shape}")
    sos = _butter(dt, cutoff, order)
    n_t = x.shape[-1]
    if n_t < 2:
        return x.copy()
    pad = _pad_length(sos, dt, cutoff)
    if n_t < pad:
        log.debug("lowpass: %d samples, shorter than the %d-sample end padding", n_t, pad)
    widths = [(0, 0)] * (x.ndim - 1) + [(pad, pad)]
    xp = np.pad(x, widths, mode="reflect", reflect_type="odd")
    y = sig.sosfiltfilt(sos, xp, axis=-1, padlen=0)
    return np.asarray(y[..., pad : pad + n_t])


def filter_settling_time(
    cutoff: float = FILTER_CUTOFF,
    order: int = FILTER_ORDER,
    tolerance: float = FILTER_END_TOLERANCE,
) -> float:
    """How far from a record's ends :func:`lowpass` still depends on where the record ends [s].

    :func:`lowpass` pads each end by odd reflection, which pins the filtered signal to the
    raw one at the end sample; the influence of that padding on the filtered value at a time
    ``τ`` from the end decays like the slowest pole of the Butterworth filter,
    ``exp(−σ τ)`` with ``σ = 2π f_c sin(π / (2·order))``. The time returned,
    ``ln(1/tolerance) / σ``, is where it has fallen to ``tolerance`` (0.19 s for the 20 Hz
    filter of order 4 at the default 1e-4). A window evaluated on a filtered record must end
    at least this long before the record ends (and start this long after it starts) for its
    result not to depend on the record's length (tests/test_indices.py checks the bound on
    random records).

    Parameters
    ----------
    cutoff : float
        Cut-off frequency [Hz].
    order : int
        Order of the single-pass filter.
    tolerance : float
        Allowed relative influence of the end, in (0, 1) [-].
    """
    positive("cutoff", cutoff, "Hz")
    if isinstance(order, bool) or not isinstance(order, int) or order < 1:
        raise ValueError(f"order = {order!r}: expected an integer ≥ 1")
    if not 0 < tolerance < 1:
        raise ValueError(f"tolerance = {tolerance!r}: expected in (0, 1) [-]")
    sigma = 2.0 * math.pi * cutoff * math.sin(math.pi / (2 * order))
    return math.log(1.0 / tolerance) / sigma


def _pad_length(sos: FloatArray, dt: float, cutoff: float) -> int:
    """max(scipy's default 3·(2·n_sections + 1), three periods of the cut-off) samples."""
    n_taps = 2 * sos.shape[0] + 1 - min(int((sos[:, 2] == 0).sum()), int((sos[:, 5] == 0).sum()))
    return max(3 * n_taps, math.ceil(3.0 / (cutoff * dt)))


def lowpass_gain(
    f: ArrayLike, dt: float, cutoff: float = FILTER_CUTOFF, order: int = FILTER_ORDER
) -> FloatArray:
    """Amplitude response of :func:`lowpass` at frequencies ``f`` [Hz]: ``|H(f)|²`` [-].

    Closed form of the forward–backward digital Butterworth filter:
    ``1 / (1 + (tan(π f dt) / tan(π f_c dt))^(2·order))``.
    """
    _butter(dt, cutoff, order)
    fa = np.asarray(f, dtype=np.float64)
    ratio = np.tan(np.pi * fa * dt) / math.tan(math.pi * cutoff * dt)
    return np.asarray(1.0 / (1.0 + ratio ** (2 * order)))


# ============================================================================ wheel forces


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


def _clip(intervals: FloatArray, window: TimeWindow | None) -> FloatArray:
    if window is None or intervals.shape[0] == 0:
        return intervals
    clipped = np.column_stack(
        (np.maximum(intervals[:, 0], window.t_start), np.minimum(intervals[:, 1], window.t_end))
    )
    return clipped[clipped[:, 1] >= clipped[:, 0]]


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


# ============================================================================ windows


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


# ============================================================================ car body


@dataclass(frozen=True)
class CarBodyAcceleration:
    """Vertical car-body accelerations at the centre and the ends, positive downward.

    Attributes
    ----------
    centre, front, rear : ndarray, shape (n_bodies, n_t)
        Acceleration [m/s²] at the centre of mass and at the front and rear points.
    """

    centre: FloatArray
    front: FloatArray
    rear: FloatArray

    def __post_init__(self) -> None:
        shapes = {np.shape(self.centre), np.shape(self.front), np.shape(self.rear)}
        if len(shapes) != 1 or np.ndim(self.centre) != 2:
            raise ValueError(
                f"centre, front, rear: expected equal shapes (n_bodies, n_t), got {shapes}"
            )

    def peak(self, mask: ArrayLike | None = None) -> FloatArray:
        """max |a| over the three points and the (masked) time [m/s²], shape (n_bodies,).

        ``mask`` shape (n_bodies, n_t) or (n_t,); a body with no sample selected gives NaN.
        """
        a = np.maximum(np.maximum(np.abs(self.centre), np.abs(self.front)), np.abs(self.rear))
        if mask is None:
            return np.asarray(a.max(axis=-1))
        m = np.broadcast_to(np.asarray(mask, dtype=bool), a.shape)
        out = np.where(m, a, -np.inf).max(axis=-1)
        return np.asarray(np.where(np.isfinite(out), out, np.nan))


def car_body_acceleration(
    acc_bounce: ArrayLike, acc_pitch: ArrayLike, lever_arms: ArrayLike
) -> CarBodyAcceleration:
    """Accelerations at the centre and the ends of rigid car bodies (KTH report §2.7, §3.1.4).

    ``a_front = a_z + l_front · a_θ``, ``a_rear = a_z − l_rear · a_θ`` (z positive downward,
    θ positive when the front end goes down). Unfiltered and unweighted, as in the report.

    Parameters
    ----------
    acc_bounce : array_like, shape (n_bodies, n_t)
        Bounce acceleration at the centre of mass [m/s²].
    acc_pitch : array_like, shape (n_bodies, n_t)
        Pitch acceleration [rad/s²].
    lever_arms : array_like, shape (2,) or (n_bodies, 2)
        ``(l_front, l_rear)``: distances from the centre of mass to the front and rear
        evaluation points [m], ≥ 0 (e.g. half the car-body length).

    Returns
    -------
    CarBodyAcceleration
    """
    az = np.asarray(acc_bounce, dtype=np.float64)
    ap = np.asarray(acc_pitch, dtype=np.float64)
    if az.ndim != 2 or ap.shape != az.shape:
        raise ValueError(
            f"acc_bounce, acc_pitch: expected equal shapes (n_bodies, n_t), got {az.shape} "
            f"and {ap.shape}"
        )
    arms = np.asarray(lever_arms, dtype=np.float64)
    if arms.shape == (2,):
        arms = np.broadcast_to(arms, (az.shape[0], 2))
    if arms.shape != (az.shape[0], 2):
        raise ValueError(
            f"lever_arms: expected shape (2,) or ({az.shape[0]}, 2), got {arms.shape} [m]"
        )
    if not np.all(np.isfinite(arms) & (arms >= 0)):
        raise ValueError(f"lever_arms = {arms!r}: expected distances ≥ 0 [m]")
    l_front, l_rear = arms[:, :1], arms[:, 1:]
    return CarBodyAcceleration(az.copy(), az + l_front * ap, az - l_rear * ap)


# ============================================================================ indices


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
    wins = _per_wheel(windows, n_w)
    if all(w is None for w in wins):
        raise ValueError("windows: expected at least one wheel with a window, all are None")
    if wheel_carriage is not None and len(wheel_carriage) != n_w:
        raise ValueError(
            f"wheel_carriage: expected {n_w} labels (one per wheel), got {len(wheel_carriage)}"
        )
    masks = window_masks(ta, wins)
    used = np.array([w is not None for w in wins])
    empty = np.flatnonzero(used & ~masks.any(axis=-1))
    if empty.size:
        i = int(empty[0])
        raise ValueError(
            f"windows[{i}] = {wins[i]!r}: contains no sample of t ({ta[0]:g}–{ta[-1]:g} s)"
        )
    qf = lowpass(q, dt, cutoff, order)
    warnings = _end_warnings(ta, wins, filter_settling_time(cutoff, order))

    def unloading(force: FloatArray) -> tuple[FloatArray, float, GoverningPoint]:
        masked = np.where(masks, force, np.inf)
        k = masked.argmin(axis=-1)
        per = np.where(used, (q0 - masked[np.arange(n_w), k]) / q0, np.nan)
        i = int(np.nanargmax(per))
        return per, float(per[i]), GoverningPoint(i, _label(wheel_carriage, i), float(ta[k[i]]))

    per_f, dq_f, at_f = unloading(qf)
    per_u, dq_u, at_u = unloading(q)

    per_loss = np.full(n_w, np.nan)
    loss_start = np.full(n_w, np.nan)
    for i, iv in enumerate(contact_loss_intervals(q, ta, threshold)):
        w = wins[i]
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

    acc, at_acc, per_body = None, None, None
    if car_body is not None:
        n_b = car_body.centre.shape[0]
        if car_body.centre.shape[1] != n_t:
            raise ValueError(
                f"car_body: expected {n_t} time samples, got {car_body.centre.shape[1]}"
            )
        if body_windows is None:
            bmask = np.ones((n_b, n_t), dtype=bool)
        else:
            bmask = window_masks(ta, _per_wheel(body_windows, n_b, "body_windows"))
        per_body = car_body.peak(bmask)
        if np.all(np.isnan(per_body)):
            raise ValueError("body_windows: no car body has a sample inside its window")
        b = int(np.nanargmax(per_body))
        a = np.maximum(
            np.maximum(np.abs(car_body.centre[b]), np.abs(car_body.front[b])),
            np.abs(car_body.rear[b]),
        )
        k = int(np.argmax(np.where(bmask[b], a, -np.inf)))
        acc, at_acc = float(per_body[b]), GoverningPoint(None, b, float(ta[k]))

    return RunningSafetyIndices(
        delta_q_filtered=dq_f,
        delta_q_unfiltered=dq_u,
        contact_loss_duration=float(per_loss[i_loss]),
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
