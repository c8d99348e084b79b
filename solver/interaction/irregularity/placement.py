"""Profiles placed on the bridge: the section of a sample with its largest deviation at a
given position, and the independent realisations of a case (KTH report §3.1.3, §3.1.4).
"""

from __future__ import annotations

import math

import numpy as np

from solver._validate import positive
from solver.interaction.irregularity._common import _REL, _check_count, _check_seed
from solver.interaction.irregularity.profile import Profile
from solver.interaction.irregularity.psd import GermanPSD, TrackQuality
from solver.interaction.irregularity.synthesis import PROFILE_STEP, worst_of

__all__ = [
    "place_on_bridge",
    "realisation",
    "realisations",
]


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
