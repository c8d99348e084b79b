"""Vertical track irregularities: the German PSD, random samples, EN 13848 bands, worst-of-N.

A leaf module (numpy only, plus the project's small validators and provenance records).

Conventions
-----------
* ``x`` [m] is the position along the track, ``r`` [m] the vertical irregularity,
  **positive downward** (a dip in the rail), the same sign as the project's vertical
  displacements ``w``. A wheel on a dip of depth ``r > 0`` sits ``r`` lower.
* Wavelength ``λ`` [m] and angular wavenumber ``Ω = 2π/λ`` [rad/m].
* Arrays along the track have ``x`` as their last axis; batches are ``(n_profiles, n_x)``.
* Randomness is explicit: a :class:`numpy.random.Generator` or an integer seed, and the seed
  is written into every :class:`Profile` it produced.

Procedure of the KTH report (§2.3, §3.1.3): samples of the German PSD by the inverse Fourier
transform with random phases, wavelengths 1–150 m; each sample scaled to the target standard
deviation of the D1 band (3–25 m); the profile of a case is the sample with the largest
absolute deviation out of 1000 samples of 800 m, and a 400 m section of it is placed so that
this deviation lies at mid-span. See ``docs/interaction-data.md``.
"""

from __future__ import annotations

import csv
import logging
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

import numpy as np
from numpy.typing import ArrayLike, NDArray

from solver._validate import positive, readonly_vector
from solver.provenance import UNVERIFIED_RECOLLECTION, UNVERIFIED_SINGLE, Provenance

__all__ = [
    "D1",
    "D2",
    "D3",
    "EN13848_BANDS",
    "GERMAN_HIGH",
    "GERMAN_HIGH_A",
    "GERMAN_HIGH_A_PROVENANCE",
    "GERMAN_LOW",
    "GERMAN_LOW_A",
    "GERMAN_LOW_A_PROVENANCE",
    "GERMAN_OMEGA_PROVENANCE",
    "HIGHER_QUALITY",
    "LOWER_QUALITY",
    "PROFILE_STEP",
    "TRACK_QUALITIES",
    "TRACK_QUALITIES_PROVENANCE",
    "BandStatistics",
    "GermanPSD",
    "Profile",
    "TrackQuality",
    "band_filter",
    "band_statistics",
    "candidate",
    "place_on_bridge",
    "read_profile_csv",
    "realisation",
    "realisations",
    "require_coverage",
    "scale_to_quality",
    "smooth_profile",
    "synthesise",
    "worst_of",
    "write_profile_csv",
]

log = logging.getLogger(__name__)

FloatArray = NDArray[np.float64]
TWO_PI = 2.0 * math.pi
_REL = 1e-9
"""Relative tolerance for band edges, grid checks and range checks."""
_MM = 1.0e-3

PROFILE_STEP = 0.05
"""Sampling step of synthesised profiles [m]. The wheels read the profile by linear
interpolation between samples; at 0.05 m that misses at most 1.2 % of a 1 m wave's
amplitude (h² k² / 8), while 0.25 m missed 31 % and raised the unfiltered ΔQ/Q0 by about
3 % (docs/interaction-data.md). The spectral lines and phases do not depend on the step
(every line lies below both Nyquist limits), so a finer step samples the same profile."""
"""Metres in one millimetre (CSV files with an ``r_mm`` column only)."""

# ============================================================================ bands

D1: tuple[float, float] = (3.0, 25.0)
"""EN 13848 wavelength range D1 (min, max) [m] (KTH report §2.3)."""
D2: tuple[float, float] = (25.0, 70.0)
"""EN 13848 wavelength range D2 (min, max) [m] (KTH report §2.3)."""
D3: tuple[float, float] = (70.0, 150.0)
"""EN 13848 wavelength range D3 (min, max) [m] (KTH report §2.3)."""

EN13848_BANDS: Mapping[str, tuple[float, float]] = MappingProxyType({"D1": D1, "D2": D2, "D3": D3})
"""Band name → (wavelength_min, wavelength_max) [m]."""

# ============================================================================ PSD


@dataclass(frozen=True)
class GermanPSD:
    """German track-irregularity PSD of vertical level (Claus and Schiehlen 1998).

    ``S(Ω) = A Ωc² / ((Ω² + Ωr²)(Ω² + Ωc²))`` [m²/(rad/m)], one-sided: the variance of the
    profile is ``∫ S(Ω) dΩ`` over ``Ω > 0`` (KTH report eq. (2.2), §2.3).

    Parameters
    ----------
    A : float
        Amplitude (track-quality) factor [m rad]; :data:`GERMAN_LOW_A`, :data:`GERMAN_HIGH_A`.
    Omega_r, Omega_c : float
        Corner wavenumbers [rad/m]; defaults 0.0206 and 0.8246 rad/m (KTH report §2.3).
    name : str, optional
        Short label used in :attr:`Profile.source`, e.g. ``"low"``.
    """

    A: float
    Omega_r: float = 0.0206
    Omega_c: float = 0.8246
    name: str = ""

    def __post_init__(self) -> None:
        positive("A", self.A, "m rad")
        positive("Omega_r", self.Omega_r, "rad/m")
        positive("Omega_c", self.Omega_c, "rad/m")
        if self.Omega_r == self.Omega_c:
            raise ValueError(
                f"Omega_r = Omega_c = {self.Omega_r!r}: expected two different corner "
                "wavenumbers [rad/m]"
            )

    def S(self, Omega: ArrayLike) -> FloatArray:
        """One-sided PSD [m²/(rad/m)] at the angular wavenumbers ``Omega`` [rad/m] (any shape)."""
        O2 = np.asarray(Omega, dtype=np.float64) ** 2
        return np.asarray(
            self.A * self.Omega_c**2 / ((O2 + self.Omega_r**2) * (O2 + self.Omega_c**2))
        )

    def variance(self, wavelength_min: float, wavelength_max: float) -> float:
        """Variance [m²] of the wavelengths ``wavelength_min ≤ λ ≤ wavelength_max`` [m].

        Closed form by partial fractions:
        ``∫ S dΩ = A Ωc²/(Ωc² − Ωr²) [atan(Ω/Ωr)/Ωr − atan(Ω/Ωc)/Ωc]``.
        """
        _check_band("wavelength_min", "wavelength_max", wavelength_min, wavelength_max)
        r, c = self.Omega_r, self.Omega_c

        def F(w: float) -> float:
            return self.A * c**2 / (c**2 - r**2) * (math.atan(w / r) / r - math.atan(w / c) / c)

        return F(TWO_PI / wavelength_min) - F(TWO_PI / wavelength_max)

    def describe(self) -> str:
        """``"German PSD low"``, or ``"German PSD A = 4.032e-07 m rad"`` without a name."""
        return f"German PSD {self.name}" if self.name else f"German PSD A = {self.A:g} m rad"


GERMAN_LOW_A = 4.032e-7
"""Amplitude factor A of the German PSD, "low disturbance" [m rad]."""
GERMAN_HIGH_A = 1.080e-6
"""Amplitude factor A of the German PSD, "high disturbance" [m rad]."""

GERMAN_LOW_A_PROVENANCE = Provenance(
    status=UNVERIFIED_SINGLE,
    source="KTH report §2.3 (Fig. 2.8 text: 'Ap = 4.032 rad·m', German low disturbance, "
    "after Berawi 2013); ERRI/ORE B176",
    note="the power of ten is lost in the report text; 1e-7 is fixed by the report's statement "
    "that this level gives σ3–25 ≈ 1.0 mm (the closed-form band variance gives 0.98 mm)",
)
GERMAN_HIGH_A_PROVENANCE = Provenance(
    status=UNVERIFIED_RECOLLECTION,
    source="recollection of ERRI/ORE B176 via Claus and Schiehlen (1998); not in the KTH report",
    note="the report mentions 'high disturbance' profiles (§2.4) but prints no value",
)
GERMAN_OMEGA_PROVENANCE = Provenance(
    status=UNVERIFIED_SINGLE,
    source="KTH report §2.3: Ωr = 0.0206 rad/m, Ωc = 0.8246 rad/m (Claus and Schiehlen 1998)",
)

GERMAN_LOW = GermanPSD(GERMAN_LOW_A, name="low")
"""German PSD, low disturbance."""
GERMAN_HIGH = GermanPSD(GERMAN_HIGH_A, name="high")
"""German PSD, high disturbance."""


@dataclass(frozen=True)
class TrackQuality:
    """A track-quality level: the target standard deviation of the D1 band (3–25 m).

    Parameters
    ----------
    name : str
        ``"lower"``, ``"higher"`` or a user label.
    sigma_3_25 : float
        Target σ of the irregularity band-passed to 3–25 m [m].
    """

    name: str
    sigma_3_25: float

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name.strip():
            raise ValueError(f"name = {self.name!r}: expected a non-empty string")
        positive("sigma_3_25", self.sigma_3_25, "m")


LOWER_QUALITY = TrackQuality("lower", 1.0e-3)
"""σ3–25 = 1.0e-3 m: upper limit of EN 13848-6 class D above 300 km/h (KTH report §3.1.3)."""
HIGHER_QUALITY = TrackQuality("higher", 0.4e-3)
"""σ3–25 = 0.4e-3 m: EN 13848-6 class B above 300 km/h (KTH report §3.1.3)."""
TRACK_QUALITIES: Mapping[str, TrackQuality] = MappingProxyType(
    {"lower": LOWER_QUALITY, "higher": HIGHER_QUALITY}
)
"""Quality name → :class:`TrackQuality`."""
TRACK_QUALITIES_PROVENANCE = Provenance(
    status=UNVERIFIED_SINGLE,
    source="KTH report §3.1.3 (from EN 13848-6 classes extrapolated above 300 km/h, Fig. 2.5)",
)

# ============================================================================ Profile


@dataclass(frozen=True)
class Profile:
    """A vertical irregularity profile ``r(x)``.

    Parameters
    ----------
    x : ndarray, shape (n,)
        Positions, strictly increasing [m]; n ≥ 2.
    r : ndarray, shape (n,)
        Vertical irregularity at ``x`` [m], positive downward (a dip in the rail).
    seed : int or None
        The integer seed that regenerates the profile (see :func:`worst_of`,
        :func:`realisations`), or None (file, smooth, generator passed in).
    source : str
        How the profile was made, e.g. ``"German PSD low, lower quality, seed 7, sample 412
        of 1000"`` or the CSV file name.
    period : float or None
        Set for synthesised samples, which are exactly periodic with this period [m]
        (uniform grid covering one period, optionally with the closing point
        ``r[-1] == r[0]``); :meth:`cut` and :func:`place_on_bridge` may then wrap around.
    """

    x: FloatArray
    r: FloatArray
    seed: int | None = None
    source: str = ""
    period: float | None = None
    _dx: float | None = field(init=False, repr=False, compare=False, default=None)

    def __post_init__(self) -> None:
        x = readonly_vector(self.x, "x")
        r = readonly_vector(self.r, "r")
        if x.size < 2:
            raise ValueError(f"x: expected at least 2 points, got {x.size} [m]")
        if r.shape != x.shape:
            raise ValueError(f"r: expected shape {x.shape} (one value per x), got {r.shape} [m]")
        if not np.all(np.isfinite(x)):
            i = int(np.flatnonzero(~np.isfinite(x))[0])
            raise ValueError(f"x[{i}] = {float(x[i])!r}: expected finite numbers [m]")
        if not np.all(np.isfinite(r)):
            i = int(np.flatnonzero(~np.isfinite(r))[0])
            raise ValueError(f"r[{i}] = {float(r[i])!r}: expected finite numbers [m]")
        steps = np.diff(x)
        if np.any(steps <= 0):
            i = int(np.flatnonzero(steps <= 0)[0]) + 1
            raise ValueError(
                f"x[{i}] = {float(x[i])!r}: expected strictly increasing positions (x[{i - 1}] = "
                f"{float(x[i - 1])!r}) [m]"
            )
        if self.seed is not None and not (isinstance(self.seed, int) and self.seed >= 0):
            raise ValueError(f"seed = {self.seed!r}: expected a non-negative integer or None")
        if not isinstance(self.source, str):
            raise ValueError(f"source = {self.source!r}: expected a string")
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "r", r)
        object.__setattr__(self, "_dx", _uniform_step(x))
        if self.period is not None:
            positive("period", self.period, "m")
            self._check_period(float(self.period))

    def _check_period(self, P: float) -> None:
        dx = self._dx
        span = float(self.x[-1] - self.x[0])
        m = P / dx if dx is not None else math.nan
        ok = dx is not None and abs(m - round(m)) <= 1e-6 * m and span <= P * (1 + _REL)
        ok = ok and self.x.size in (round(m), round(m) + 1)
        if not ok:
            raise ValueError(
                f"period = {P!r}: expected a uniform grid holding one period (n·dx = period, "
                f"optionally with the closing point); x spans {span:g} m with {self.x.size} points"
            )
        if self.x.size == round(m) + 1 and not np.isclose(
            self.r[-1], self.r[0], rtol=1e-9, atol=1e-15
        ):
            raise ValueError(
                f"r[-1] = {float(self.r[-1])!r}: expected the closing point of a periodic "
                f"profile to equal r[0] = {float(self.r[0])!r} [m]"
            )

    @property
    def length(self) -> float:
        """Covered length ``x[-1] − x[0]`` [m]."""
        return float(self.x[-1] - self.x[0])

    @property
    def dx(self) -> float | None:
        """Uniform sampling step [m], or None if the grid is not uniform."""
        return self._dx

    def at(self, x: ArrayLike) -> FloatArray:
        """Irregularity [m] at positions ``x`` [m] (any shape) by linear interpolation.

        Raises ValueError for a position outside ``[x[0], x[-1]]`` (also for periodic
        profiles: use :meth:`cut` to wrap).
        """
        xq = np.asarray(x, dtype=np.float64)
        tol = _REL * max(1.0, abs(float(self.x[0])), abs(float(self.x[-1])))
        bad = ~np.isfinite(xq) | (xq < self.x[0] - tol) | (xq > self.x[-1] + tol)
        if np.any(bad):
            value = float(xq[bad].flat[0])
            raise ValueError(
                f"x = {value!r}: outside the profile's range {self.x[0]:g}–{self.x[-1]:g} m "
                f"({self.source or 'profile'})"
            )
        return np.asarray(np.interp(xq, self.x, self.r))

    def shifted(self, x0: float) -> Profile:
        """The same profile with its coordinates moved by ``x0`` [m] (``x → x + x0``)."""
        if not math.isfinite(x0):
            raise ValueError(f"x0 = {x0!r}: expected a finite shift [m]")
        return Profile(self.x + x0, self.r, self.seed, self.source, self.period)

    def cut(self, x_start: float, length: float) -> Profile:
        """The section ``x_start ≤ x ≤ x_start + length``, re-based so that it starts at x = 0.

        Samples inside the section are kept as they are; an end that falls between samples
        is interpolated linearly. A periodic profile (:attr:`period` set) is extended
        periodically, so the section may lie partly or wholly outside ``[x[0], x[-1]]``;
        otherwise such a section raises ValueError. The result is not periodic.

        Parameters
        ----------
        x_start : float
            Start of the section in this profile's coordinates [m].
        length : float
            Length of the section [m].
        """
        positive("length", length, "m")
        if not math.isfinite(x_start):
            raise ValueError(f"x_start = {x_start!r}: expected a finite position [m]")
        x_end = x_start + length
        x, r = self._samples_covering(x_start, x_end)
        spacing = float(np.min(np.diff(x)))
        tol = 1e-6 * spacing
        if x_start < x[0] - tol or x_end > x[-1] + tol:
            raise ValueError(
                f"cut {x_start:g}–{x_end:g} m: outside the profile's range "
                f"{self.x[0]:g}–{self.x[-1]:g} m ({self.source or 'profile'})"
            )
        inside = (x > x_start + tol) & (x < x_end - tol)
        xs = np.concatenate(([x_start], x[inside], [x_end])) - x_start
        rs = np.concatenate(
            ([_value_at(x, r, x_start, tol)], r[inside], [_value_at(x, r, x_end, tol)])
        )
        dx = self._dx
        if dx is not None and np.all(np.abs(np.diff(xs) - dx) <= 1e-6 * dx):
            xs = dx * np.arange(xs.size, dtype=np.float64)
        return Profile(xs, rs, self.seed, self.source)

    def _samples_covering(self, x_lo: float, x_hi: float) -> tuple[FloatArray, FloatArray]:
        """Samples of the profile, tiled periodically if needed to cover ``[x_lo, x_hi]``."""
        if self.period is None or (x_lo >= self.x[0] and x_hi <= self.x[-1]):
            return self.x, self.r
        P, x0 = float(self.period), float(self.x[0])
        base = self.x < x0 + P - 0.5 * float(self._dx or 0.0)
        bx, br = self.x[base], self.r[base]
        m0 = math.floor((x_lo - x0) / P)
        m1 = math.floor((x_hi - x0) / P) + 1
        xs = np.concatenate([bx + m * P for m in range(m0, m1 + 1)])
        rs = np.tile(br, m1 - m0 + 1)
        return xs, rs


def _uniform_step(x: FloatArray) -> float | None:
    dx = float(x[-1] - x[0]) / (x.size - 1)
    return dx if np.all(np.abs(np.diff(x) - dx) <= 1e-6 * dx) else None


def _value_at(x: FloatArray, r: FloatArray, xq: float, tol: float) -> float:
    """r at xq: the sample itself when xq is within tol of one, else linear interpolation."""
    i = int(np.clip(np.searchsorted(x, xq), 0, x.size - 1))
    for j in (i - 1, i):
        if 0 <= j < x.size and abs(x[j] - xq) <= tol:
            return float(r[j])
    return float(np.interp(xq, x, r))


def require_coverage(profile: Profile, x_min: float, x_max: float, field: str = "profile") -> None:
    """Require the profile to cover ``[x_min, x_max]`` [m]; ValueError otherwise.

    The message reads e.g. ``"profile covers 0–300 m but the track needs 0–400 m"``.
    """
    tol = _REL * max(1.0, abs(x_min), abs(x_max))
    if profile.x[0] > x_min + tol or profile.x[-1] < x_max - tol:
        raise ValueError(
            f"{field} covers {profile.x[0]:g}–{profile.x[-1]:g} m but the track needs "
            f"{x_min:g}–{x_max:g} m"
        )


def smooth_profile(length: float, dx: float) -> Profile:
    """A perfectly smooth profile (r = 0 m) on ``0 ≤ x ≤ length`` [m] with step ≤ ``dx`` [m]."""
    positive("length", length, "m")
    positive("dx", dx, "m")
    n = max(1, math.ceil(length / dx - 1e-9))
    return Profile(np.linspace(0.0, length, n + 1), np.zeros(n + 1), None, "smooth (r = 0)")


# ============================================================================ synthesis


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


@dataclass(frozen=True)
class _Lines:
    """Spectral lines of a periodic sample: n intervals of dx per period, wavenumbers k."""

    n: int
    dx: float
    k: NDArray[np.int64]
    amplitude: FloatArray

    @property
    def length(self) -> float:
        return self.n * self.dx

    def x(self) -> FloatArray:
        return self.dx * np.arange(self.n + 1, dtype=np.float64)

    def band_sigma(self, band: tuple[float, float]) -> float:
        """σ [m] of the lines inside ``band`` over one period (Parseval: Σ a²/2)."""
        sel = _in_band(self.length / self.k, *band)
        return float(np.sqrt(0.5 * np.sum(self.amplitude[sel] ** 2)))


def _lines(
    psd: GermanPSD, length: float, dx: float, wavelength_min: float, wavelength_max: float
) -> _Lines:
    positive("length", length, "m")
    positive("dx", dx, "m")
    _check_band("wavelength_min", "wavelength_max", wavelength_min, wavelength_max)
    ratio = length / dx
    n = round(ratio)
    if abs(ratio - n) > 1e-6 * ratio or n < 2:
        raise ValueError(
            f"length = {length!r}, dx = {dx!r}: expected length to be a whole number (≥ 2) of "
            "steps dx [m]"
        )
    if wavelength_min < 2 * dx * (1 - _REL):
        raise ValueError(
            f"wavelength_min = {wavelength_min!r}: expected ≥ 2 dx = {2 * dx:g} (the shortest "
            "wavelength a step dx can carry) [m]"
        )
    k = np.arange(1, (n - 1) // 2 + 1, dtype=np.int64)  # no DC, no Nyquist line
    k = k[_in_band(length / k, wavelength_min, wavelength_max)]
    if k.size == 0:
        raise ValueError(
            f"wavelength_min = {wavelength_min!r}, wavelength_max = {wavelength_max!r}: no "
            f"spectral line of a {length:g} m sample (wavelengths {length:g}/k m) lies in the "
            "band [m]"
        )
    dOmega = TWO_PI / length
    amplitude = np.sqrt(2.0 * psd.S(k * dOmega) * dOmega)
    return _Lines(n, float(length) / n, k, amplitude)


def _phases(rng: np.random.Generator, n_lines: int) -> FloatArray:
    """Random phases of one sample, uniform on [0, 2π) (the one place a sample draws)."""
    return rng.uniform(0.0, TWO_PI, size=n_lines)


def _harmonics(lines: _Lines, amplitude: FloatArray, phases: FloatArray) -> FloatArray:
    """Σ a_k cos(Ω_k x_j + φ_k) at x_j = j dx, j = 0..n (closing point included).

    ``phases`` shape (n_samples, n_lines) → result shape (n_samples, n + 1) [m].
    """
    X = np.zeros((phases.shape[0], lines.n // 2 + 1), dtype=np.complex128)
    X[:, lines.k] = (0.5 * lines.n * amplitude) * np.exp(1j * phases)
    r = np.fft.irfft(X, lines.n, axis=-1)
    return np.concatenate((r, r[:, :1]), axis=-1)


def _generator(rng: np.random.Generator | int) -> tuple[np.random.Generator, int | None]:
    if isinstance(rng, np.random.Generator):
        return rng, None
    _check_seed("rng", rng)
    return np.random.default_rng(rng), int(rng)


def _check_count(name: str, value: object, minimum: int = 1) -> None:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < minimum:
        raise ValueError(f"{name} = {value!r}: expected an integer ≥ {minimum}")


def _check_seed(name: str, seed: object) -> None:
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ValueError(f"{name} = {seed!r}: expected a non-negative integer seed")


def synthesise(
    psd: GermanPSD,
    length: float,
    dx: float,
    rng: np.random.Generator | int,
    wavelength_min: float = 1.0,
    wavelength_max: float = 150.0,
) -> Profile:
    """One random sample of the PSD by a sum of harmonics with random phases (inverse FFT).

    ``r(x) = Σ_k a_k cos(Ω_k x + φ_k)``, ``Ω_k = k ΔΩ``, ``ΔΩ = 2π/length``,
    ``a_k = sqrt(2 S(Ω_k) ΔΩ)``, ``φ_k`` uniform on [0, 2π), for the lines with
    ``wavelength_min ≤ 2π/Ω_k ≤ wavelength_max`` (below the Nyquist line). Its variance over
    the sample is ``Σ S(Ω_k) ΔΩ`` exactly, which tends to ``∫ S dΩ`` over the band as
    ``length`` grows. The sample is not scaled (see :func:`scale_to_quality`).

    Parameters
    ----------
    psd : GermanPSD
        Spectrum [m²/(rad/m)].
    length : float
        Sample length = period [m]; a whole number of ``dx``.
    dx : float
        Step [m]; ``wavelength_min ≥ 2 dx``.
    rng : numpy.random.Generator or int
        Source of the phases; an integer is used as the seed of ``default_rng`` and recorded
        in :attr:`Profile.seed`.
    wavelength_min, wavelength_max : float
        Wavelength band [m] (KTH report §3.1.3: 1–150 m).

    Returns
    -------
    Profile
        ``x = 0, dx, …, length`` (n + 1 points, ``r[-1] == r[0]``), ``period = length``.
    """
    lines = _lines(psd, length, dx, wavelength_min, wavelength_max)
    gen, seed = _generator(rng)
    r = _harmonics(lines, lines.amplitude, _phases(gen, lines.k.size)[None, :])[0]
    source = f"{psd.describe()}, unscaled" + (f", seed {seed}" if seed is not None else "")
    return Profile(lines.x(), r, seed, source, period=lines.length)


# ============================================================================ bands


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


def scale_to_quality(profile: Profile, quality: TrackQuality) -> Profile:
    """The profile multiplied by the factor that makes σ of its D1 band (3–25 m) equal
    ``quality.sigma_3_25`` [m] (σ from :func:`band_statistics`)."""
    sigma = band_statistics(profile, {"D1": D1}).sigma[0]
    if not sigma > 0:
        raise ValueError(
            f"profile ({profile.source or 'unnamed'}): σ of the D1 band is {float(sigma)!r} m, "
            "cannot be scaled to a track quality"
        )
    factor = quality.sigma_3_25 / sigma
    return Profile(
        profile.x,
        profile.r * factor,
        profile.seed,
        f"{profile.source}, scaled to {quality.name} quality (σ3–25 = {quality.sigma_3_25:g} m)",
        profile.period,
    )


# ============================================================================ worst of N


def _candidate_rng(seed: int, index: int) -> np.random.Generator:
    """Generator of sample ``index`` of :func:`worst_of`: ``SeedSequence(seed).spawn(N)[index]``."""
    return np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(int(index),)))


def _candidates(lines: _Lines, amplitude: FloatArray, seed: int, indices: range) -> FloatArray:
    """Candidates ``indices`` of ``seed``, shape (len(indices), n + 1) [m]."""
    phases = np.stack([_phases(_candidate_rng(seed, i), lines.k.size) for i in indices])
    return _harmonics(lines, amplitude, phases)


def candidate(
    psd: GermanPSD,
    quality: TrackQuality,
    seed: int,
    index: int,
    sample_length: float = 800.0,
    dx: float = PROFILE_STEP,
    wavelength_min: float = 1.0,
    wavelength_max: float = 150.0,
) -> Profile:
    """Sample ``index`` (from 0) of the candidates that :func:`worst_of` draws with ``seed``.

    Identical to ``scale_to_quality(synthesise(psd, sample_length, dx, rng), quality)`` with
    ``rng = default_rng(SeedSequence(seed).spawn(n_samples)[index])`` (to round-off).
    """
    _check_seed("seed", seed)
    _check_count("index", index, minimum=0)
    lines = _lines(psd, sample_length, dx, wavelength_min, wavelength_max)
    amplitude = lines.amplitude * (quality.sigma_3_25 / _d1_sigma(lines))
    r = _candidates(lines, amplitude, seed, range(int(index), int(index) + 1))[0]
    return Profile(
        lines.x(),
        r,
        int(seed),
        f"{psd.describe()}, {quality.name} quality, seed {seed}, sample {index}",
        period=lines.length,
    )


def _d1_sigma(lines: _Lines) -> float:
    sigma = lines.band_sigma(D1)
    if not sigma > 0:
        raise ValueError(
            f"no spectral line of the {lines.length:g} m sample lies in the D1 band 3–25 m: "
            "cannot scale to a track quality (widen the wavelength band) [m]"
        )
    return sigma


def worst_of(
    psd: GermanPSD,
    quality: TrackQuality,
    seed: int,
    n_samples: int = 1000,
    sample_length: float = 800.0,
    dx: float = PROFILE_STEP,
    wavelength_min: float = 1.0,
    wavelength_max: float = 150.0,
    batch_size: int = 200,
) -> Profile:
    """The sample with the largest absolute deviation among ``n_samples`` random samples.

    Each candidate is a :func:`synthesise` sample scaled to ``quality`` (σ of D1 =
    ``sigma_3_25``), drawn with its own generator
    ``default_rng(SeedSequence(seed).spawn(n_samples)[i])`` so that any candidate can be
    regenerated alone (:func:`candidate`). The amplitudes are deterministic and only the
    phases are random, so every candidate has the same σ of D1 over its period and one scale
    factor (from Parseval on the spectral lines) serves them all. KTH report §3.1.3: 1000
    samples of 800 m.

    Parameters
    ----------
    psd : GermanPSD
        Spectrum.
    quality : TrackQuality
        Target σ3–25 [m].
    seed : int
        Non-negative seed; written into the result.
    n_samples : int
        Number of candidates.
    sample_length, dx : float
        Candidate length = period [m] and step [m].
    wavelength_min, wavelength_max : float
        Wavelength band of the synthesis [m].
    batch_size : int
        Candidates synthesised per inverse FFT call (memory ≈ 8·batch_size·n bytes).

    Returns
    -------
    Profile
        ``source`` names the PSD, quality, seed and the index of the chosen sample, e.g.
        ``"German PSD low, lower quality, seed 7, sample 412 of 1000"``; ``period`` is set.
    """
    _check_seed("seed", seed)
    _check_count("n_samples", n_samples)
    _check_count("batch_size", batch_size)
    lines = _lines(psd, sample_length, dx, wavelength_min, wavelength_max)
    amplitude = lines.amplitude * (quality.sigma_3_25 / _d1_sigma(lines))
    best_i, best_peak, best_r = -1, -math.inf, np.zeros(0)
    for start in range(0, int(n_samples), int(batch_size)):
        indices = range(start, min(start + int(batch_size), int(n_samples)))
        batch = _candidates(lines, amplitude, seed, indices)
        peak = np.max(np.abs(batch), axis=-1)
        j = int(np.argmax(peak))
        if peak[j] > best_peak:
            best_i, best_peak, best_r = indices[j], float(peak[j]), batch[j].copy()
    log.debug(
        "worst_of seed %d: sample %d of %d, max |r| = %.4g m", seed, best_i, n_samples, best_peak
    )
    return Profile(
        lines.x(),
        best_r,
        int(seed),
        f"{psd.describe()}, {quality.name} quality, seed {seed}, sample {best_i} of {n_samples}",
        period=lines.length,
    )


def place_on_bridge(profile: Profile, *, x_target: float, cut_length: float = 400.0) -> Profile:
    """Cut a section whose largest absolute deviation lies at ``x_target`` from its start.

    The section starts at ``x* − x_target``, where ``x*`` is the (first) position of the
    largest |r|; on a uniform grid the start is moved to the nearest sample so that the grid
    stays uniform and the deviation lands within dx/2 of ``x_target``. The result spans
    ``0 ≤ x ≤ cut_length`` [m]. KTH report §3.1.3: 400 m sections (500 m for 3 spans) with
    the largest deviation at mid-span of the (first of 2, middle of 3) span.

    A periodic profile (:attr:`Profile.period`, e.g. from :func:`worst_of`) is extended
    periodically when the section reaches past its ends — a shift of a periodic
    random-phase sample is a sample of the same process. A non-periodic profile must hold
    ``x_target`` of track before ``x*`` and ``cut_length − x_target`` after it, otherwise
    ValueError.

    Parameters
    ----------
    profile : Profile
        Source profile.
    x_target : float
        Position of the largest deviation from the start of the section [m], e.g. the
        mid-span of the bridge; ``0 ≤ x_target ≤ cut_length``.
    cut_length : float
        Section length [m].
    """
    positive("cut_length", cut_length, "m")
    if not (math.isfinite(x_target) and 0.0 <= x_target <= cut_length):
        raise ValueError(
            f"x_target = {x_target!r}: expected a position within the cut, 0–{cut_length:g} m"
        )
    i = int(np.argmax(np.abs(profile.r)))
    x_star = float(profile.x[i])
    offset = x_target
    if profile.dx is not None:
        offset = profile.dx * round(x_target / profile.dx)
    x_start = x_star - offset
    if profile.period is None:
        before, after = x_star - float(profile.x[0]), float(profile.x[-1]) - x_star
        tol = _REL * max(1.0, cut_length)
        if before < offset - tol or after < cut_length - offset - tol:
            raise ValueError(
                f"cannot place the largest deviation of the profile ({profile.source or 'unnamed'}"
                f"; |r| = {abs(profile.r[i]):.3g} m at x = {x_star:g} m, profile "
                f"{profile.x[0]:g}–{profile.x[-1]:g} m) at {x_target:g} m into a {cut_length:g} m "
                f"cut: it has {before:g} m of track before it ({offset:g} m needed) and "
                f"{after:g} m after it ({cut_length - offset:g} m needed)"
            )
    cut = profile.cut(x_start, cut_length)
    source = (
        f"{profile.source}; {cut_length:g} m cut from x = {x_start:g} m with the largest "
        f"deviation ({profile.r[i]:.4g} m) at x = {offset:g} m"
    )
    return Profile(cut.x, cut.r, profile.seed, source)


def realisations(
    psd: GermanPSD,
    quality: TrackQuality,
    n: int,
    seed: int,
    *,
    x_target: float,
    cut_length: float = 400.0,
    n_samples: int = 1000,
    sample_length: float = 800.0,
    dx: float = PROFILE_STEP,
    wavelength_min: float = 1.0,
    wavelength_max: float = 150.0,
) -> tuple[Profile, ...]:
    """``n`` independent profiles of a case, each a :func:`worst_of` sample placed on the bridge.

    Realisation ``j`` uses the integer seed ``s_j`` derived from
    ``SeedSequence(seed).spawn(n)[j]`` (``generate_state(1, uint64)``); it is stored in
    :attr:`Profile.seed`, so ``place_on_bridge(worst_of(psd, quality, s_j, ...), ...)``
    regenerates it, and the same ``seed`` always gives the same profiles. KTH report
    §3.1.4: 24 realisations per case.

    Parameters
    ----------
    n : int
        Number of realisations.
    seed : int
        Non-negative master seed.
    x_target, cut_length : float
        See :func:`place_on_bridge` [m].
    n_samples, sample_length, dx, wavelength_min, wavelength_max
        See :func:`worst_of`.

    Returns
    -------
    tuple of Profile, length n
        Sections on ``0 ≤ x ≤ cut_length``.
    """
    _check_count("n", n)
    return tuple(
        realisation(
            psd,
            quality,
            seed,
            j,
            x_target=x_target,
            cut_length=cut_length,
            n_samples=n_samples,
            sample_length=sample_length,
            dx=dx,
            wavelength_min=wavelength_min,
            wavelength_max=wavelength_max,
            of=int(n),
        )
        for j in range(int(n))
    )


def realisation(
    psd: GermanPSD,
    quality: TrackQuality,
    seed: int,
    j: int,
    *,
    x_target: float,
    cut_length: float = 400.0,
    n_samples: int = 1000,
    sample_length: float = 800.0,
    dx: float = PROFILE_STEP,
    wavelength_min: float = 1.0,
    wavelength_max: float = 150.0,
    of: int | None = None,
) -> Profile:
    """Realisation ``j`` of :func:`realisations` alone, without the ones before it.

    ``SeedSequence(seed).spawn(n)[j]`` is ``SeedSequence(seed, spawn_key=(j,))`` whatever
    ``n``, so a study case can regenerate its own profile from the study seed. ``of`` (the
    number of realisations) only goes into the profile's description.
    """
    _check_seed("seed", seed)
    if isinstance(j, bool) or not isinstance(j, int | np.integer) or j < 0:
        raise ValueError(f"j = {j!r}: expected a realisation index >= 0")
    child = np.random.SeedSequence(int(seed), spawn_key=(int(j),))
    s_j = int(child.generate_state(1, np.uint64)[0])
    worst = worst_of(
        psd, quality, s_j, n_samples, sample_length, dx, wavelength_min, wavelength_max
    )
    placed = place_on_bridge(worst, x_target=x_target, cut_length=cut_length)
    which = f"realisation {j}" + ("" if of is None else f" of {of}")
    return Profile(
        placed.x, placed.r, s_j, f"{which} from seed {seed} (seed {s_j}): {placed.source}"
    )


# ============================================================================ CSV

_X_NAMES = frozenset({"x", "x_m", "x [m]", "x (m)"})
_R_UNITS: Mapping[str, float] = MappingProxyType(
    {"r": 1.0, "r_m": 1.0, "r [m]": 1.0, "r (m)": 1.0, "r_mm": _MM, "r [mm]": _MM, "r (mm)": _MM}
)


def read_profile_csv(path: str | os.PathLike[str]) -> Profile:
    """Read a profile from a CSV file of two columns, x [m] and r.

    Format: comma-separated; blank lines and lines starting with ``#`` are ignored; an
    optional header row names the columns, ``x`` or ``x_m`` (metres) and ``r`` / ``r_m``
    (metres) or ``r_mm`` (millimetres, converted to metres); without a header both columns
    are in metres. x must increase strictly; at least two rows. ``r`` is positive downward.
    Errors name the file, the line and the value.
    """
    name = os.fspath(path)
    factor = 1.0
    header_seen = False
    xs: list[float] = []
    rs: list[float] = []
    with Path(path).open(newline="", encoding="utf-8-sig") as fh:
        for lineno, row in enumerate(csv.reader(fh), start=1):
            cells = [c.strip() for c in row]
            if not cells or all(not c for c in cells) or cells[0].startswith("#"):
                continue
            if len(cells) != 2:
                raise ValueError(
                    f"{name}, line {lineno}: expected 2 columns (x, r), got {len(cells)}: "
                    f"{','.join(cells)!r}"
                )
            if not xs and not header_seen and not _is_number(cells[0]):
                factor = _header_factor(cells, name, lineno)
                header_seen = True
                continue
            x = _number(cells[0], "x", name, lineno)
            r = _number(cells[1], "r", name, lineno)
            if xs and x <= xs[-1]:
                raise ValueError(
                    f"{name}, line {lineno}: x = {x!r} m is not greater than the previous "
                    f"x = {xs[-1]!r} m (x must increase strictly)"
                )
            xs.append(x)
            rs.append(r * factor)
    if len(xs) < 2:
        raise ValueError(f"{name}: expected at least 2 data rows (x, r), found {len(xs)}")
    return Profile(np.array(xs), np.array(rs), None, name)


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _number(text: str, column: str, name: str, lineno: int) -> float:
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{name}, line {lineno}: {column} = {text!r} is not a number") from None
    if not math.isfinite(value):
        raise ValueError(f"{name}, line {lineno}: {column} = {text!r} is not a finite number")
    return value


def _header_factor(cells: list[str], name: str, lineno: int) -> float:
    x_name, r_name = (" ".join(c.lower().split()) for c in cells)
    if x_name not in _X_NAMES or r_name not in _R_UNITS:
        raise ValueError(
            f"{name}, line {lineno}: header {','.join(cells)!r} not understood: expected the "
            f"columns {sorted(_X_NAMES)} and {sorted(_R_UNITS)}"
        )
    return _R_UNITS[r_name]


def write_profile_csv(profile: Profile, path: str | os.PathLike[str]) -> None:
    """Write ``profile`` as CSV: ``#`` comment lines (source, seed), header ``x_m,r_m``, then
    one row per point in metres with round-trip precision (:func:`read_profile_csv` reads
    it back exactly)."""
    source = " ".join(profile.source.split())
    with Path(path).open("w", newline="", encoding="utf-8") as fh:
        fh.write("# ttbi track irregularity profile; r positive downward\n")
        fh.write(f"# source: {source}\n")
        fh.write(f"# seed: {profile.seed}\n")
        fh.write("x_m,r_m\n")
        for x, r in zip(profile.x.tolist(), profile.r.tolist(), strict=True):
            fh.write(f"{x!r},{r!r}\n")
