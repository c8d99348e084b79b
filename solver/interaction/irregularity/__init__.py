"""Vertical track irregularities: the German PSD, random samples, EN 13848 bands, worst-of-N.

A leaf package (numpy only, plus the project's small validators and provenance records):

- :mod:`~solver.interaction.irregularity.psd` — the German PSD and the track qualities;
- :mod:`~solver.interaction.irregularity.profile` — :class:`Profile`, the smooth profile and
  the coverage check;
- :mod:`~solver.interaction.irregularity.bands` — the EN 13848 bands D1–D3, the band-pass
  filter and the statistics per band;
- :mod:`~solver.interaction.irregularity.synthesis` — random samples, their scaling to a
  track quality and the worst of N;
- :mod:`~solver.interaction.irregularity.placement` — the section placed on the bridge and
  the realisations of a case;
- :mod:`~solver.interaction.irregularity.profile_csv` — profiles in CSV files.

Every public name is re-exported here.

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

from solver.interaction.irregularity.bands import (
    D1,
    D2,
    D3,
    EN13848_BANDS,
    BandStatistics,
    band_filter,
    band_statistics,
)
from solver.interaction.irregularity.placement import place_on_bridge, realisation, realisations
from solver.interaction.irregularity.profile import Profile, require_coverage, smooth_profile
from solver.interaction.irregularity.profile_csv import read_profile_csv, write_profile_csv
from solver.interaction.irregularity.psd import (
    GERMAN_HIGH,
    GERMAN_HIGH_A,
    GERMAN_HIGH_A_PROVENANCE,
    GERMAN_LOW,
    GERMAN_LOW_A,
    GERMAN_LOW_A_PROVENANCE,
    GERMAN_OMEGA_PROVENANCE,
    HIGHER_QUALITY,
    LOWER_QUALITY,
    TRACK_QUALITIES,
    TRACK_QUALITIES_PROVENANCE,
    GermanPSD,
    TrackQuality,
)
from solver.interaction.irregularity.synthesis import (
    PROFILE_STEP,
    candidate,
    scale_to_quality,
    synthesise,
    worst_of,
)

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
