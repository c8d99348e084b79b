"""The design service: one design case through the moving-force check, the critical train,
the interaction study and the verdict.

A :class:`DesignCase` is what an engineer asks of one bridge, whatever the front end (a case
file, a workbook, a study's case): the Eurocode check input and, optionally, an
:class:`InteractionRequest`. :func:`run_design` runs

1. the moving-force design check (:func:`solver.moving_force.check.run_eurocode_check`);
2. the interaction train: the one requested, or the critical HSLM-A train of the check
   (:func:`solver.design.rules.critical_hslm_train`);
3. the interaction study of that train (:func:`solver.interaction.study.run_interaction_study`);
4. its running-safety and comfort checks up to 1.2 × the line speed, with the user's limits
   where given, and the verdict over every check whose role decides it.

The CLI, the workbook and the studies call this one function, so they cannot drift apart.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from solver.design.rules import critical_hslm_train, maximum_design_speed
from solver.eurocode.checks import CheckResult, verdict
from solver.interaction.irregularity import GERMAN_LOW, LOWER_QUALITY, GermanPSD, TrackQuality
from solver.interaction.settings import InteractionSettings, default_study_speeds
from solver.interaction.track import BallastedTrack, SlabTrack
from solver.model.bridge import Bridge
from solver.moving_force.check import EurocodeCheckInput, EurocodeCheckResult, run_eurocode_check

if TYPE_CHECKING:  # the study loads the passage's kernel: imported where a study runs
    from solver.interaction.study import InteractionStudy, InteractionStudyResult


def run_interaction_study(
    study: InteractionStudy, progress: Callable[[int, int], None] | None = None
) -> InteractionStudyResult:
    """:func:`solver.interaction.study.run_interaction_study`, its module imported on use (a
    check without interaction does not load the passage's kernel and the vehicles)."""
    from solver.interaction import study as _study

    return _study.run_interaction_study(study, progress=progress)


__all__ = [
    "DesignCase",
    "DesignResult",
    "InteractionInputError",
    "InteractionRequest",
    "interaction_checks",
    "run_design",
]

ProgressCallback = Callable[[int, int], None]


class InteractionInputError(ValueError):
    """The interaction study of a case cannot be built from its inputs (no HSLM-A train for
    the critical one, a track too short for the bridge, …); the message names the input."""


@dataclass(frozen=True)
class InteractionRequest:
    """The train–track–bridge interaction analysis a design asks for (KTH report 3.1).

    Parameters
    ----------
    train : int or None
        HSLM-A number (1..10); None = the critical train of the moving-force check
        (:func:`solver.design.rules.critical_train`).
    speeds : tuple of float
        [m/s]; default 148–400 km/h in 51 steps.
    qualities : tuple of TrackQuality
        Track qualities, each with ``n_realisations`` profiles.
    n_realisations : int
        Profiles per quality (the report: 24).
    seed : int
        Master seed of the profiles.
    psd : GermanPSD
        Irregularity spectrum.
    track : SlabTrack or BallastedTrack
        The track model.
    track_length : float or None
        Modelled track [m]; None = :func:`solver.design.rules.default_track_length`.
    settings : InteractionSettings
        Time step, modes, contact.
    references : bool
        Also run the plain-track and smooth-rail references.
    workers : int
        Local processes (0 = all cores).
    limits : tuple of (str, float)
        Limits that replace the defaults of the interaction checks, ``(check key, limit)``
        (e.g. ``(("car_body_acceleration", 1.3),)``) [SI units of the check].
    """

    train: int | None = None
    speeds: tuple[float, ...] = field(default_factory=default_study_speeds)
    qualities: tuple[TrackQuality, ...] = (LOWER_QUALITY,)
    n_realisations: int = 24
    seed: int = 2017
    psd: GermanPSD = GERMAN_LOW
    track: SlabTrack | BallastedTrack = field(default_factory=SlabTrack)
    track_length: float | None = None
    settings: InteractionSettings = field(default_factory=InteractionSettings)
    references: bool = True
    workers: int = 0
    limits: tuple[tuple[str, float], ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "speeds", tuple(float(v) for v in self.speeds))
        object.__setattr__(self, "qualities", tuple(self.qualities))
        object.__setattr__(self, "limits", tuple((str(k), float(v)) for k, v in self.limits))
        number = isinstance(self.train, int) and not isinstance(self.train, bool)
        if self.train is not None and not (number and 1 <= self.train <= 10):
            raise ValueError(f"interaction.train = {self.train!r}: expected 1..10 or None")
        if not self.speeds or any(not (v > 0 and math.isfinite(v)) for v in self.speeds):
            raise ValueError("interaction.speeds: expected one or more positive speeds [m/s]")
        if not self.qualities:
            raise ValueError("interaction.qualities = (): expected at least one track quality")
        for key, value in self.limits:
            if not (value > 0 and math.isfinite(value)):
                raise ValueError(f"interaction.limits[{key!r}] = {value!r}: expected a limit > 0")

    def study(self, bridge: Bridge, train: int) -> InteractionStudy:
        """The solver's study of ``bridge`` with the HSLM-A number ``train``."""
        from solver.interaction.study import InteractionStudy

        return InteractionStudy(
            bridge=bridge,
            train=train,
            speeds=self.speeds,
            qualities=self.qualities,
            n_realisations=self.n_realisations,
            seed=self.seed,
            psd=self.psd,
            track=self.track,
            track_length=self.track_length,
            settings=self.settings,
            references=self.references,
            workers=self.workers,
        )


@dataclass(frozen=True)
class DesignCase:
    """One bridge to design: the moving-force check and, optionally, the interaction study.

    Attributes
    ----------
    name : str
        Project name, for the results.
    check : EurocodeCheckInput
        The moving-force design check (SI units).
    interaction : InteractionRequest or None
        The interaction analysis, when asked for.
    """

    name: str
    check: EurocodeCheckInput
    interaction: InteractionRequest | None = None


@dataclass(frozen=True, eq=False)
class DesignResult:
    """Everything :func:`run_design` found.

    Attributes
    ----------
    case : DesignCase
    check : EurocodeCheckResult
        The moving-force design check.
    train : int or None
        HSLM-A number of the interaction study (requested or critical); None without one.
    train_is_critical : bool
        The train is the critical one of the check (not named in the request).
    study : InteractionStudy or None
        The study that ran.
    interaction : InteractionStudyResult or None
        Its passages.
    interaction_checks : tuple of CheckResult
        Running safety and comfort up to 1.2 × the line speed, against the request's limits.
    elapsed : float
        Wall-clock time [s].
    """

    case: DesignCase
    check: EurocodeCheckResult
    train: int | None
    train_is_critical: bool
    study: InteractionStudy | None
    interaction: InteractionStudyResult | None
    interaction_checks: tuple[CheckResult, ...]
    elapsed: float

    @property
    def checks(self) -> tuple[CheckResult, ...]:
        """Every check of the design: the moving-force ones, then the interaction ones."""
        return (*self.check.checks, *self.interaction_checks)

    @property
    def passed(self) -> bool:
        """The verdict: every check whose role decides passes (comparisons aside)."""
        return verdict(self.checks)


def interaction_checks(
    study: InteractionStudyResult, check: EurocodeCheckInput, limits: Mapping[str, float]
) -> tuple[CheckResult, ...]:
    """The study's running-safety and comfort checks up to 1.2 × the line speed, at the
    check's comfort level, with ``limits`` (check key → limit) replacing the defaults."""
    out = study.checks(check.comfort_level, max_speed=maximum_design_speed(check.line_speed))
    return tuple(c.with_limit(limits[c.key]) if c.key in limits else c for c in out)


def run_design(
    case: DesignCase,
    progress: ProgressCallback | None = None,
    interaction_progress: Callable[[int], ProgressCallback | None] | None = None,
    prepare: Callable[[InteractionStudy], InteractionStudy] | None = None,
) -> DesignResult:
    """Run a design case: check, critical train, interaction study, verdict.

    Parameters
    ----------
    case : DesignCase
    progress : callable, optional
        ``progress(done, total)`` of the moving-force passages.
    interaction_progress : callable, optional
        ``interaction_progress(train)`` → the progress callback of the interaction passages
        (the front end labels its bar with the train).
    prepare : callable, optional
        ``prepare(study)`` → the study to run (a front end's last word on it, e.g. a log).

    Raises
    ------
    InteractionInputError
        When the interaction study cannot be built (the message names the input).
    """
    t0 = time.perf_counter()
    result = run_eurocode_check(case.check, progress=progress)
    req = case.interaction
    if req is None:
        return DesignResult(case, result, None, False, None, None, (), time.perf_counter() - t0)
    try:
        train = req.train if req.train is not None else critical_hslm_train(result)
        study = req.study(case.check.bridge, train)
    except ValueError as exc:
        raise InteractionInputError(str(exc)) from exc
    if prepare is not None:
        study = prepare(study)
    bar = interaction_progress(train) if interaction_progress is not None else None
    done = run_interaction_study(study, progress=bar)
    checks = interaction_checks(done, case.check, dict(req.limits))
    return DesignResult(
        case,
        result,
        train,
        req.train is None,
        study,
        done,
        checks,
        time.perf_counter() - t0,
    )


def with_interaction(case: DesignCase, **changes: object) -> DesignCase:
    """The case with its interaction request changed (``dataclasses.replace`` of it)."""
    if case.interaction is None:
        raise ValueError("the case asks for no interaction analysis")
    return dataclasses.replace(case, interaction=dataclasses.replace(case.interaction, **changes))  # type: ignore[arg-type]
