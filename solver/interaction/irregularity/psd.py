"""The German PSD of vertical track level and the track-quality levels, with their sources.

:class:`GermanPSD` (Claus and Schiehlen 1998; KTH report eq. (2.2), §2.3) with the low and
high disturbance levels, and :class:`TrackQuality`, the target standard deviation of the D1
band (3–25 m) that samples are scaled to (KTH report §3.1.3).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
from numpy.typing import ArrayLike

from solver._validate import positive
from solver.interaction.irregularity._common import TWO_PI, FloatArray, _check_band
from solver.provenance import UNVERIFIED_RECOLLECTION, UNVERIFIED_SINGLE, Provenance

__all__ = [
    "GERMAN_HIGH",
    "GERMAN_HIGH_A",
    "GERMAN_HIGH_A_PROVENANCE",
    "GERMAN_LOW",
    "GERMAN_LOW_A",
    "GERMAN_LOW_A_PROVENANCE",
    "GERMAN_OMEGA_PROVENANCE",
    "HIGHER_QUALITY",
    "LOWER_QUALITY",
    "TRACK_QUALITIES",
    "TRACK_QUALITIES_PROVENANCE",
    "GermanPSD",
    "TrackQuality",
]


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
