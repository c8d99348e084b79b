"""Random samples of the German PSD, their scaling to a track quality and the worst of N.

:func:`synthesise` sums harmonics with random phases (inverse FFT); :func:`scale_to_quality`
scales a profile to the σ of its D1 band; :func:`worst_of` keeps the sample with the largest
absolute deviation out of N, each regenerable alone (:func:`candidate`) (KTH report §2.3,
§3.1.3).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from solver._validate import positive
from solver.interaction.irregularity._common import (
    _REL,
    TWO_PI,
    FloatArray,
    _check_band,
    _check_count,
    _check_seed,
    _in_band,
)
from solver.interaction.irregularity.bands import D1, band_statistics
from solver.interaction.irregularity.profile import Profile, check_profile_points
from solver.interaction.irregularity.psd import GermanPSD, TrackQuality

__all__ = [
    "PROFILE_STEP",
    "candidate",
    "scale_to_quality",
    "synthesise",
    "worst_of",
]

log = logging.getLogger(__name__)

PROFILE_STEP = 0.05
"""Sampling step of synthesised profiles [m]. The wheels read the profile by linear
interpolation between samples; at 0.05 m that misses at most 1.2 % of a 1 m wave's
amplitude (h² k² / 8), while 0.25 m missed 31 % and raised the unfiltered ΔQ/Q0 by about
3 % (docs/interaction-data.md). The spectral lines and phases do not depend on the step
(every line lies below both Nyquist limits), so a finer step samples the same profile."""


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
    check_profile_points(ratio + 1, f"length = {length:g} m, dx = {dx:g} m")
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
