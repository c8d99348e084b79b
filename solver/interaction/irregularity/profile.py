"""The irregularity profile ``r(x)``: :class:`Profile`, the smooth profile and the check that
a profile covers the track.

``r`` [m] is positive downward (a dip in the rail); ``x`` [m] strictly increasing. A profile
may be periodic (synthesised samples), which lets :meth:`Profile.cut` wrap around.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from solver._validate import positive, readonly_vector
from solver.interaction.irregularity._common import _REL, FloatArray, _uniform_step
from solver.limits import MAX_PROFILE_POINTS, WorkLimitError

__all__ = [
    "Profile",
    "require_coverage",
    "smooth_profile",
]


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


def check_profile_points(n: float, what: str) -> None:
    """Refuse a profile of more than :data:`solver.limits.MAX_PROFILE_POINTS` points before it
    is allocated or read further (``what`` names the inputs that set ``n``)."""
    if not n <= MAX_PROFILE_POINTS:
        raise WorkLimitError(
            f"{what}: {n:.3g} profile points (limit {MAX_PROFILE_POINTS}): a shorter profile "
            "or a coarser step is needed; check that lengths are in m"
        )


def smooth_profile(length: float, dx: float) -> Profile:
    """A perfectly smooth profile (r = 0 m) on ``0 ≤ x ≤ length`` [m] with step ≤ ``dx`` [m]."""
    positive("length", length, "m")
    positive("dx", dx, "m")
    check_profile_points(length / dx + 1, f"length = {length:g} m, dx = {dx:g} m")
    n = max(1, math.ceil(length / dx - 1e-9))
    return Profile(np.linspace(0.0, length, n + 1), np.zeros(n + 1), None, "smooth (r = 0)")
