"""The 20 Hz low-pass filter of the wheel–rail forces and the deck response.

A zero-phase Butterworth low-pass (forward and backward), its amplitude response and the
time over which its result still depends on where a record ends (KTH report §2.6, §3.1.4,
"as suggested by EN 14363"; the filter type is ttbi's choice).

Time is the last axis of every signal.
"""

from __future__ import annotations

import logging
import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from solver._validate import positive

__all__ = [
    "FILTER_CUTOFF",
    "FILTER_END_TOLERANCE",
    "FILTER_ORDER",
    "filter_settling_time",
    "lowpass",
    "lowpass_gain",
]

log = logging.getLogger(__name__)

FloatArray = NDArray[np.float64]

FILTER_CUTOFF = 20.0
"""Low-pass cut-off for the filtered wheel–rail force and deck response [Hz] (KTH report
§2.6, §3.1.4, "as suggested by EN 14363")."""
FILTER_ORDER = 4
"""Order of the Butterworth filter, applied forward and backward (ttbi choice)."""
FILTER_END_TOLERANCE = 1e-4
"""Largest influence of a record's end on the filtered signal that :func:`filter_settling_time`
allows, as a fraction of the signal's magnitude [-]."""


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
    import scipy.signal as sig  # on use: importing scipy.signal takes about a second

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
    import scipy.signal as sig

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
    result not to depend on the record's length (tests/interaction/test_indices.py checks the
    bound on random records).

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
