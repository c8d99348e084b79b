"""EN 13848 wavelength bands: D1, D2, D3, the band-pass filter and the statistics per band.

:func:`band_filter` is a zero-phase FFT brick wall in wavelength; :func:`band_statistics`
gives σ and max |r| of a profile per band (KTH report §2.3).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
from numpy.typing import ArrayLike

from solver._validate import positive
from solver.interaction.irregularity._common import (
    FloatArray,
    _check_band,
    _in_band,
    _uniform_step,
)
from solver.interaction.irregularity.profile import Profile

__all__ = [
    "D1",
    "D2",
    "D3",
    "EN13848_BANDS",
    "BandStatistics",
    "band_filter",
    "band_statistics",
]

D1: tuple[float, float] = (3.0, 25.0)
"""EN 13848 wavelength range D1 (min, max) [m] (KTH report §2.3)."""
D2: tuple[float, float] = (25.0, 70.0)
"""EN 13848 wavelength range D2 (min, max) [m] (KTH report §2.3)."""
D3: tuple[float, float] = (70.0, 150.0)
"""EN 13848 wavelength range D3 (min, max) [m] (KTH report §2.3)."""

EN13848_BANDS: Mapping[str, tuple[float, float]] = MappingProxyType({"D1": D1, "D2": D2, "D3": D3})
"""Band name → (wavelength_min, wavelength_max) [m]."""


def band_filter(
    x: ArrayLike,
    r: ArrayLike,
    wavelength_min: float,
    wavelength_max: float,
    period: float | None = None,
) -> FloatArray:
    """Zero-phase band-pass in wavelength by an FFT brick wall.

    Keeps the Fourier lines with ``wavelength_min ≤ λ ≤ wavelength_max`` (edges included)
    and removes all others (the mean too).

    Parameters
    ----------
    x : array_like, shape (n,)
        Uniform positions [m] (resample non-uniform data with :meth:`Profile.at` first).
    r : array_like, shape (..., n)
        Irregularities [m], position last (a batch of profiles is filtered at once).
    wavelength_min, wavelength_max : float
        Band [m], e.g. :data:`D1` = (3, 25) m.
    period : float, optional
        For periodic samples [m] (:attr:`Profile.period`): the grid holds one period
        (optionally with the closing point) and is filtered exactly, without extension.
        Otherwise the data are mirrored (even extension to ``2(n − 1)`` points) before the
        FFT, which avoids the jump of a plain periodic extension; wavelengths comparable
        with the record length are then resolved only coarsely near its ends.

    Returns
    -------
    ndarray, shape (..., n)
        Band-passed irregularity [m].
    """
    xa = np.asarray(x, dtype=np.float64)
    ra = np.asarray(r, dtype=np.float64)
    _check_band("wavelength_min", "wavelength_max", wavelength_min, wavelength_max)
    if xa.ndim != 1 or xa.size < 2 or ra.shape[-1:] != xa.shape:
        raise ValueError(
            f"x, r: expected x of shape (n,), n ≥ 2, and r of shape (..., n), got {xa.shape} "
            f"and {ra.shape}"
        )
    dx = _uniform_step(xa)
    if dx is None or dx <= 0:
        raise ValueError("x: expected uniformly spaced, increasing positions (resample first) [m]")
    n = xa.size
    if period is None:
        ext = np.concatenate((ra, ra[..., -2:0:-1]), axis=-1) if n > 2 else ra
        out = _brick_wall(ext, dx, wavelength_min, wavelength_max)[..., :n]
        return np.asarray(out)
    positive("period", period, "m")
    m = round(period / dx)
    if abs(period / dx - m) > 1e-6 * m or n not in (m, m + 1):
        raise ValueError(
            f"period = {period!r}: expected the {n} samples at dx = {dx:g} m to hold one period "
            "(optionally with the closing point) [m]"
        )
    out = _brick_wall(ra[..., :m], dx, wavelength_min, wavelength_max)
    return np.asarray(np.concatenate((out, out[..., :1]), axis=-1) if n == m + 1 else out)


def _brick_wall(r: FloatArray, dx: float, lam_min: float, lam_max: float) -> FloatArray:
    N = r.shape[-1]
    R = np.fft.rfft(r, axis=-1)
    k = np.arange(R.shape[-1])
    with np.errstate(divide="ignore"):
        lam = np.where(k > 0, N * dx / np.maximum(k, 1), np.inf)
    R[..., ~_in_band(lam, lam_min, lam_max)] = 0.0
    return np.fft.irfft(R, N, axis=-1)


@dataclass(frozen=True)
class BandStatistics:
    """Standard deviation and largest absolute value of a profile per wavelength band.

    Attributes
    ----------
    names : tuple of str
        Band names, e.g. ``("D1", "D2", "D3")``.
    bands : tuple of (float, float)
        (wavelength_min, wavelength_max) of each band [m].
    sigma : ndarray, shape (n_bands,)
        σ of the band-passed profile [m].
    max_abs : ndarray, shape (n_bands,)
        max |r| of the band-passed profile [m] (zero to peak).
    sigma_total, max_abs_total : float
        σ and max |r| of the profile itself [m].
    """

    names: tuple[str, ...]
    bands: tuple[tuple[float, float], ...]
    sigma: FloatArray
    max_abs: FloatArray
    sigma_total: float
    max_abs_total: float

    def sigma_of(self, name: str) -> float:
        """σ [m] of the band called ``name``."""
        return float(self.sigma[self._index(name)])

    def max_abs_of(self, name: str) -> float:
        """max |r| [m] of the band called ``name``."""
        return float(self.max_abs[self._index(name)])

    def _index(self, name: str) -> int:
        if name not in self.names:
            raise ValueError(f"name = {name!r}: expected one of {self.names}")
        return self.names.index(name)


def _one_period(profile: Profile, values: FloatArray) -> FloatArray:
    """Values over one period (without the closing point) for periodic profiles."""
    if profile.period is not None and profile.dx is not None:
        m = round(profile.period / profile.dx)
        return values[..., :m]
    return values


def band_statistics(
    profile: Profile, bands: Mapping[str, tuple[float, float]] = EN13848_BANDS
) -> BandStatistics:
    """σ and max |r| per band (default EN 13848 D1, D2, D3) of a uniformly sampled profile.

    Periodic profiles are evaluated over exactly one period (:func:`band_filter` with
    ``period``).
    """
    names = tuple(bands)
    sig, peak = [], []
    for name in names:
        lo, hi = bands[name]
        f = _one_period(profile, band_filter(profile.x, profile.r, lo, hi, profile.period))
        sig.append(float(np.std(f)))
        peak.append(float(np.max(np.abs(f))))
    whole = _one_period(profile, profile.r)
    return BandStatistics(
        names,
        tuple((float(bands[k][0]), float(bands[k][1])) for k in names),
        np.array(sig),
        np.array(peak),
        float(np.std(whole)),
        float(np.max(np.abs(whole))),
    )
