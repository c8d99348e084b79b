"""Parametric studies: many bridges × trains × speeds × track qualities × realisations.

A :class:`ParametricStudy` spans bridge variants (section type × span × number of spans ×
section height, or "sized") and the analyses to run on each; :func:`run_study` expands it
into independent cases with stable ids, runs them on an executor
(:mod:`solver.executors`: serial, local processes, Dask) and stores every finished case at
once in the study's results table (:class:`solver.studies.store.ResultsStore`). Running the same
study again runs only what is missing.

A study has up to three stages, each a set of independent cases:

``sizing``
    One case per bridge variant without a height: the shallowest section that meets the
    EN 1990 A2 limits for HSLM A1–A10 (:func:`solver.studies.sizing.size_section`, report 3.1.1).
``eurocode``
    One case per bridge and train: the moving-force design check over the speed range
    (:func:`solver.moving_force.check.run_eurocode_check`).
``interaction``
    One case per bridge, speed, track quality, realisation and reference (the bridge itself,
    the same profile on plain track, the bridge with a smooth rail): one passage of the
    critical HSLM train (:func:`solver.interaction.passage.simulate`, report 3.1).

Later stages use earlier results (the sized height, the critical train), read back from the
results table, so a resumed study continues exactly where it stopped. Every case carries
everything it needs (the profile of realisation ``j`` is regenerated from the study seed), so
every executor gives the same numbers.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import math
import os
import socket
import time
import traceback
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from functools import lru_cache
from pathlib import Path
from typing import Any, Literal

import numpy as np
import pandas as pd

from solver._threads import one_thread
from solver.design import rules
from solver.design.rules import DECIDING_CHECKS
from solver.eurocode.checks import (
    COMFORT_HSLM,
    COMFORT_LM71,
    DECK_ACCELERATION,
    DEFLECTION_L600,
    CheckResult,
)
from solver.eurocode.en1990_a2 import b_v
from solver.eurocode.en1991_2 import zeta_table_6_6
from solver.executors import LocalExecutor
from solver.interaction.indices import (
    CONTACT_LOSS_LIMIT,
    DELTA_Q_LIMIT_FILTERED,
    DELTA_Q_LIMIT_UNFILTERED,
)
from solver.interaction.irregularity import (
    GERMAN_LOW,
    LOWER_QUALITY,
    GermanPSD,
    Profile,
    TrackQuality,
    realisation,
)
from solver.interaction.passage import InteractionSettings
from solver.interaction.study import (
    InteractionStudyResult,
    bridge_model,
    check_track_length,
    default_study_speeds,
    default_track_length,
    plain_track_model,
    profile_target,
    run_passage,
)
from solver.interaction.track import BallastedTrack, SlabTrack
from solver.interaction.vehicle import VehicleModel, hslm_a_vehicle
from solver.model.bridge import Bridge
from solver.model.sections import (
    BALLASTED_TRACK_MASS_PER_TRACK,
    DirectSection,
    Section,
    TrackMass,
    report_section,
)
from solver.model.trains import trains_by_name
from solver.moving_force.check import EurocodeCheckInput, run_eurocode_check
from solver.studies.sizing import SizingOptions, size_section
from solver.studies.store import STATUS_DONE, STATUS_FAILED, ResultsStore
from solver.units import kmh_to_ms, ms_to_kmh

__all__ = [
    "REFERENCES",
    "STAGES",
    "BridgeVariant",
    "EurocodeOptions",
    "InteractionOptions",
    "ParametricStudy",
    "StudyCase",
    "StudyProgress",
    "StudyResult",
    "bridge_grid",
    "critical_train",
    "default_results_path",
    "execute_case",
    "format_duration",
    "load_results",
    "run_study",
    "summarise",
]

log = logging.getLogger(__name__)

STAGES = ("sizing", "eurocode", "interaction")
REFERENCES = ("bridge", "plain track", "smooth")
SECTION_KINDS = ("slab", "beam", "composite", "direct")
HSLM_A = tuple(f"HSLM-A{i}" for i in range(1, 11))


RESULTS_VERSION = 2
"""What a study case computes, beyond its own inputs: part of every case id, so that a
results table written by an earlier solver is not resumed with rows the current one would
compute differently. 2: interaction passages run on for the filter's settling time past the
last window and read profiles sampled at 0.05 m; sizing searches from the stiff side with
the Figure 6.10 floor."""


def _default_speeds() -> tuple[float, ...]:
    """144 km/h to 1.2 × 320 km/h = 384 km/h in 5 km/h steps [m/s]."""
    return tuple(kmh_to_ms(float(v)) for v in np.arange(144.0, 384.0 + 1e-9, 5.0))


# ============================================================================ definition


@dataclass(frozen=True)
class BridgeVariant:
    """One bridge of a study, from a few parameters.

    Parameters
    ----------
    kind : str
        ``"slab"``, ``"beam"``, ``"composite"`` (the report's sections, Figure 3.1) or
        ``"direct"`` (``EI`` and ``mass`` given).
    span : float
        Length of every span [m].
    n_spans : int
        Number of equal spans.
    height : float or None
        Section height [m] (slab thickness, beam depth, steel box depth); None = sized.
    tracks : int
        Tracks on the deck (1 or 2); each adds its track mass.
    track : {"slab", "ballasted"}
        Track type: the track mass on the deck, the deck-acceleration limit and the track of
        the interaction model.
    material : str, optional
        EN 1991-2 Table 6.6 material of the damping ratio; default as in the report:
        ``"steel"`` for composite, ``"prestressed"`` for concrete spans longer than 30 m,
        ``"reinforced"`` otherwise.
    continuous : bool
        Continuous deck over inner supports (else simply supported spans in series).
    EI, mass : float, optional
        Bending stiffness [N m²] and mass per length including the track [kg/m] of a
        ``"direct"`` variant.
    label : str
        Name of a direct section, used in tables.
    non_structural_mass : float
        Mass per length added to the section's structure and track [kg/m]: edge beams,
        parapets, cable troughs, noise barriers, waterproofing. The report's sections carry
        none (docs/sections.md); default 0.
    """

    kind: str
    span: float
    n_spans: int = 1
    height: float | None = None
    tracks: int = 2
    track: Literal["slab", "ballasted"] = "slab"
    material: str | None = None
    continuous: bool = True
    EI: float | None = None
    mass: float | None = None
    label: str = ""
    non_structural_mass: float = 0.0

    def __post_init__(self) -> None:
        if not (self.non_structural_mass >= 0 and math.isfinite(self.non_structural_mass)):
            raise ValueError(
                f"non_structural_mass = {self.non_structural_mass!r}: expected a mass per "
                "length ≥ 0 [kg/m]"
            )
        if self.kind not in SECTION_KINDS:
            raise ValueError(f"bridge kind = {self.kind!r}: expected one of {SECTION_KINDS}")
        if not (self.span > 0 and math.isfinite(self.span)):
            raise ValueError(f"span = {self.span!r} m: expected a positive length [m]")
        if isinstance(self.n_spans, bool) or not isinstance(self.n_spans, int):
            raise ValueError(f"n_spans = {self.n_spans!r}: expected 1, 2, 3, …")
        if self.n_spans < 1:
            raise ValueError(f"n_spans = {self.n_spans!r}: expected 1, 2, 3, …")
        if self.track not in ("slab", "ballasted"):
            raise ValueError(f"track = {self.track!r}: expected 'slab' or 'ballasted'")
        if self.tracks not in (1, 2):
            raise ValueError(f"tracks = {self.tracks!r}: expected 1 or 2")
        if self.kind == "direct":
            if self.EI is None or self.mass is None or not (self.EI > 0 and self.mass > 0):
                raise ValueError(
                    f"direct section {self.label!r}: expected EI > 0 [N m²] and mass > 0 [kg/m]"
                )
        elif self.height is not None and not (self.height > 0 and math.isfinite(self.height)):
            raise ValueError(f"height = {self.height!r} m: expected a positive height [m] or None")
        if self.material is not None:
            zeta_table_6_6(self.material, self.span)  # raises for an unknown material

    @property
    def sized(self) -> bool:
        """True when the height is to be found by sizing."""
        return self.kind != "direct" and self.height is None

    @property
    def damping_material(self) -> str:
        """The Table 6.6 material (the report's rule unless given)."""
        if self.material is not None:
            return self.material
        return rules.damping_material(self.kind == "composite", self.span)

    def section(self, height: float | None = None) -> Section:
        """The cross-section (of ``height`` [m] when given, else of the variant's)."""
        if self.kind == "direct":
            assert self.EI is not None and self.mass is not None
            return DirectSection(self.EI, self.mass, description=self.label or "direct input")
        h = self.height if height is None else height
        if h is None:
            raise ValueError(f"{self.describe()}: the height is not known yet (sizing)")
        sec = report_section(self.kind, h, self.tracks)
        if self.track == "ballasted":
            sec = dataclasses.replace(
                sec, track=TrackMass(BALLASTED_TRACK_MASS_PER_TRACK, self.tracks)
            )
        return sec

    def bridge(self, height: float | None = None) -> Bridge:
        """The bridge (spans, section, Table 6.6 damping)."""
        p = self.section(height).properties()
        L = self.span
        return Bridge.uniform(
            [L] * self.n_spans,
            p.EI,
            p.mass + self.non_structural_mass,
            zeta_table_6_6(self.damping_material, L),
            continuous=self.continuous,
            name=self.describe(height),
        )

    def with_height(self, height: float) -> BridgeVariant:
        """The same variant with a known height [m]."""
        return dataclasses.replace(self, height=float(height))

    def describe(self, height: float | None = None) -> str:
        """One line, e.g. ``"slab, 2 × 20 m continuous, h = 1.200 m, 2 slab tracks"``."""
        h = self.height if height is None else height
        spans = f"{self.n_spans} × {self.span:g} m" + (
            " continuous" if self.continuous and self.n_spans > 1 else ""
        )
        if self.kind == "direct":
            sec = f"{self.label or 'direct'} (EI {self.EI:.4g} N m², m {self.mass:.4g} kg/m)"
        else:
            sec = f"h = {h:.3f} m" if h is not None else "h sized"
        extra = (
            f", + {self.non_structural_mass:g} kg/m non-structural"
            if self.non_structural_mass
            else ""
        )
        return f"{self.kind}, {spans}, {sec}, {self.tracks} {self.track} track(s){extra}"

    def key(self) -> dict[str, object]:
        """The parameters that identify the variant (for ids)."""
        return _canonical(self)  # type: ignore[return-value]

    @property
    def id(self) -> str:
        """Stable id of the variant as defined (before sizing)."""
        return "b-" + _digest(self.key())


def bridge_grid(
    kinds: Sequence[str],
    spans: Sequence[float],
    n_spans: Sequence[int] = (1,),
    heights: Sequence[float] | None = None,
    **common: Any,
) -> tuple[BridgeVariant, ...]:
    """Every combination of section kind × span × number of spans × height.

    ``heights=None`` leaves the height to sizing; ``common`` goes to every
    :class:`BridgeVariant` (``tracks``, ``track``, ``material``, ``continuous``).
    """
    hs: Sequence[float | None] = [None] if heights is None else list(heights)
    return tuple(
        BridgeVariant(kind=k, span=float(L), n_spans=int(n), height=h, **common)
        for k in kinds
        for L in spans
        for n in n_spans
        for h in hs
    )


@dataclass(frozen=True)
class EurocodeOptions:
    """The moving-force design check of every bridge (SI units).

    Parameters
    ----------
    trains : tuple of str
        Train names (``trains_by_name``); one case per train. Default HSLM-A1..A10.
    speeds : tuple of float
        Speeds [m/s]; default 144–384 km/h in 5 km/h steps.
    line_speed : float
        Maximum line speed [m/s] (Figure A2.3, 1.2 × V).
    comfort_level : str
        EN 1990 Table A2.9 level.
    points_per_span : int
        Deck output points per span.
    """

    trains: tuple[str, ...] = HSLM_A
    speeds: tuple[float, ...] = field(default_factory=_default_speeds)
    line_speed: float = kmh_to_ms(320.0)
    comfort_level: str = "very good"
    points_per_span: int = 10

    def __post_init__(self) -> None:
        object.__setattr__(self, "trains", tuple(self.trains))
        object.__setattr__(self, "speeds", tuple(float(v) for v in self.speeds))
        if not self.trains:
            raise ValueError("eurocode.trains = (): expected at least one train")
        for t in self.trains:
            if len(trains_by_name(t)) != 1:
                raise ValueError(
                    f"eurocode.trains: {t!r} names several trains; list them one by one"
                )
        if not self.speeds or any(not (v > 0 and math.isfinite(v)) for v in self.speeds):
            raise ValueError("eurocode.speeds: expected one or more positive speeds [m/s]")
        if not (self.line_speed > 0):
            raise ValueError(f"eurocode.line_speed = {self.line_speed!r}: expected > 0 [m/s]")
        b_v(self.comfort_level)

    def check_input(self, bridge: Bridge, trains: Sequence[str], track: str) -> EurocodeCheckInput:
        """The solver input for ``bridge`` and ``trains``."""
        tr = tuple(t for name in trains for t in trains_by_name(name))
        return EurocodeCheckInput(
            bridge=bridge,
            trains=tr,
            speeds=self.speeds,
            line_speed=self.line_speed,
            track=track,  # type: ignore[arg-type]
            comfort_level=self.comfort_level,
            points_per_span=self.points_per_span,
        )


@dataclass(frozen=True)
class InteractionOptions:
    """The train–track–bridge interaction study of every bridge (report 3.1).

    Parameters
    ----------
    train : int or None
        HSLM-A number; None = the critical train of the bridge's moving-force check (the
        train governing the check with the largest utilisation among deck acceleration and
        comfort deflection).
    speeds : tuple of float
        [m/s]; default 148–400 km/h in 51 steps.
    qualities : tuple of TrackQuality
    n_realisations : int
        Profiles per quality (report: 24).
    seed : int
        Master seed; realisation ``j`` is the same profile as in
        :func:`solver.interaction.study.run_interaction_study` with this seed.
    psd : GermanPSD
    slab_track, ballasted_track : SlabTrack, BallastedTrack
        The track model by the variant's track type.
    track_length : float or None
        Modelled track [m]; default max(400 m, bridge + 2 × 150 m).
    settings : InteractionSettings
    references : bool
        Also run the plain-track and smooth-rail references.
    """

    train: int | None = None
    speeds: tuple[float, ...] = field(default_factory=default_study_speeds)
    qualities: tuple[TrackQuality, ...] = (LOWER_QUALITY,)
    n_realisations: int = 24
    seed: int = 2017
    psd: GermanPSD = GERMAN_LOW
    slab_track: SlabTrack = field(default_factory=SlabTrack)
    ballasted_track: BallastedTrack = field(default_factory=BallastedTrack)
    track_length: float | None = None
    settings: InteractionSettings = field(default_factory=InteractionSettings)
    references: bool = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "speeds", tuple(float(v) for v in self.speeds))
        object.__setattr__(self, "qualities", tuple(self.qualities))
        if self.train is not None and not (isinstance(self.train, int) and 1 <= self.train <= 10):
            raise ValueError(f"interaction.train = {self.train!r}: expected 1..10 or None")
        if not self.speeds or any(not (v > 0 and math.isfinite(v)) for v in self.speeds):
            raise ValueError("interaction.speeds: expected one or more positive speeds [m/s]")
        if not self.qualities:
            raise ValueError("interaction.qualities = (): expected at least one track quality")
        if isinstance(self.n_realisations, bool) or self.n_realisations < 1:
            raise ValueError(
                f"interaction.n_realisations = {self.n_realisations!r}: expected an integer >= 1"
            )

    def length_for(self, bridge: Bridge) -> float:
        """Track length for ``bridge`` [m]
        (:func:`solver.interaction.study.default_track_length` unless given)."""
        if self.track_length is None:
            return default_track_length(bridge)
        check_track_length(bridge, self.track_length, "interaction.track_length")
        return float(self.track_length)


@dataclass(frozen=True)
class ParametricStudy:
    """A study over many bridges.

    Parameters
    ----------
    name : str
    bridges : tuple of BridgeVariant
        E.g. from :func:`bridge_grid`. Variants without a height need ``sizing``.
    eurocode : EurocodeOptions or None
        The moving-force check of every bridge (also the trains and speeds of the sizing).
    sizing : SizingOptions or None
        How variants without a height are sized.
    interaction : InteractionOptions or None
        The interaction study of every bridge.
    """

    name: str
    bridges: tuple[BridgeVariant, ...]
    eurocode: EurocodeOptions | None = field(default_factory=EurocodeOptions)
    sizing: SizingOptions | None = None
    interaction: InteractionOptions | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "bridges", tuple(self.bridges))
        if not self.bridges:
            raise ValueError("study.bridges = (): expected at least one bridge")
        ids = [b.id for b in self.bridges]
        if len(set(ids)) != len(ids):
            raise ValueError("study.bridges: the same bridge is listed twice")
        if any(b.sized for b in self.bridges):
            if self.sizing is None:
                raise ValueError("a bridge without a height needs [sizing] (or give heights)")
            if self.eurocode is None:
                raise ValueError("sizing needs the Eurocode options (trains, speeds)")
        if (
            self.interaction is not None
            and self.interaction.train is None
            and self.eurocode is None
        ):
            raise ValueError(
                "interaction.train = 'critical' needs the Eurocode check; name the train instead"
            )
        if self.eurocode is None and self.interaction is None and self.sizing is None:
            raise ValueError("the study runs nothing: enable eurocode, sizing or interaction")


# ============================================================================ cases


def _canonical(obj: object) -> object:
    """A JSON-ready, order-independent form of ``obj`` (dataclasses, tuples, floats)."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        out: dict[str, object] = {"__type__": type(obj).__name__}
        for f in dataclasses.fields(obj):
            out[f.name] = _canonical(getattr(obj, f.name))
        return out
    if isinstance(obj, bool) or obj is None or isinstance(obj, str):
        return obj
    if isinstance(obj, int | np.integer):
        return int(obj)
    if isinstance(obj, float | np.floating):
        return repr(float(obj))
    if isinstance(obj, Mapping):
        return {str(k): _canonical(v) for k, v in sorted(obj.items(), key=lambda kv: str(kv[0]))}
    if isinstance(obj, list | tuple | np.ndarray):
        return [_canonical(v) for v in obj]
    return repr(obj)


def _digest(obj: object) -> str:
    text = json.dumps(_canonical(obj), sort_keys=True, separators=(",", ":"))
    return hashlib.sha1(text.encode()).hexdigest()[:12]


@dataclass(frozen=True)
class StudyCase:
    """One independent case of a study.

    Attributes
    ----------
    stage : str
        ``"sizing"``, ``"eurocode"`` or ``"interaction"``.
    variant : BridgeVariant
        The bridge as defined in the study (its id groups the rows of one bridge).
    height : float or None
        The section height of this case [m] (the sized one for later stages).
    params : tuple of (str, object)
        Stage parameters: ``train``, ``speed``, ``quality``, ``realisation``, ``reference``.
    options : object
        The stage's options (EurocodeOptions, SizingOptions + EurocodeOptions, or
        InteractionOptions).
    """

    stage: str
    variant: BridgeVariant
    height: float | None
    params: tuple[tuple[str, object], ...]
    options: Any

    @property
    def id(self) -> str:
        """Stable id from everything that determines the result, and the
        :data:`RESULTS_VERSION` of the solver."""
        opts = self.options
        extra: object = None
        if self.stage == "interaction":
            # the grid (speeds, qualities, realisations) selects cases, it is not part of
            # one; the case's own quality (σ) is
            extra = next((q for q in opts.qualities if q.name == self.param["quality"]), None)
            opts = dataclasses.replace(
                opts, speeds=(1.0,), qualities=(LOWER_QUALITY,), n_realisations=1
            )
        elif self.stage == "eurocode":
            opts = dataclasses.replace(opts, trains=("HSLM-A1",))
        digest = _digest(
            [RESULTS_VERSION, self.stage, self.variant, self.height, self.params, opts, extra]
        )
        return f"{self.stage[:2]}-{digest}"

    @property
    def param(self) -> dict[str, object]:
        """``params`` as a dict."""
        return dict(self.params)

    def bridge(self) -> Bridge:
        """The bridge of the case."""
        return self.variant.bridge(self.height)

    def describe(self) -> str:
        """One line for messages and logs."""
        extra = ", ".join(
            f"{k} {ms_to_kmh(v):.1f} km/h" if k == "speed" else f"{k} {v}"  # type: ignore[arg-type]
            for k, v in self.params
        )
        bridge = self.variant.describe(self.height)
        return f"{self.stage}: {bridge}" + (f"; {extra}" if extra else "")


def sizing_cases(study: ParametricStudy) -> list[StudyCase]:
    """One case per variant to be sized."""
    if study.sizing is None:
        return []
    return [
        StudyCase("sizing", b, None, (), (study.sizing, study.eurocode))
        for b in study.bridges
        if b.sized
    ]


def eurocode_cases(study: ParametricStudy, heights: Mapping[str, float | None]) -> list[StudyCase]:
    """One case per bridge (with a known height) and train."""
    opt = study.eurocode
    if opt is None:
        return []
    return [
        StudyCase("eurocode", b, heights[b.id], (("train", t),), opt)
        for b in study.bridges
        if b.id in heights
        for t in opt.trains
    ]


def interaction_cases(
    study: ParametricStudy, heights: Mapping[str, float | None], trains: Mapping[str, int]
) -> list[StudyCase]:
    """One case per bridge, speed, quality, realisation and reference, sorted by bridge and
    speed (neighbouring cases share the bridge model and the time-step operator)."""
    opt = study.interaction
    if opt is None:
        return []
    out: list[StudyCase] = []
    for b in study.bridges:
        if b.id not in heights or b.id not in trains:
            continue
        h, t = heights[b.id], int(trains[b.id])
        for v in opt.speeds:
            jobs: list[tuple[str, str, int | None]] = []
            for q in opt.qualities:
                for j in range(opt.n_realisations):
                    jobs.append(("bridge", q.name, j))
                    if opt.references:
                        jobs.append(("plain track", q.name, j))
            if opt.references:
                jobs.append(("smooth", "smooth", None))
            for ref, qname, real in jobs:
                params: tuple[tuple[str, object], ...] = (
                    ("train", f"HSLM-A{t}"),
                    ("speed", v),
                    ("reference", ref),
                    ("quality", qname),
                    ("realisation", real),
                )
                out.append(StudyCase("interaction", b, h, params, opt))
    return out


def n_interaction_cases(opt: InteractionOptions | None) -> int:
    """Interaction cases of one bridge."""
    if opt is None:
        return 0
    per_speed = len(opt.qualities) * opt.n_realisations * (2 if opt.references else 1)
    return len(opt.speeds) * (per_speed + (1 if opt.references else 0))


# ============================================================================ worker side


def _check_columns(prefix: str, checks: Iterable[CheckResult]) -> dict[str, object]:
    """The governing check of a name as value / limit / utilisation / speed columns."""
    checks = list(checks)
    if not checks:
        return {}
    c = max(checks, key=lambda r: r.utilisation)
    return {
        prefix: c.value,
        f"{prefix}_limit": c.limit,
        f"{prefix}_utilisation": c.utilisation,
        f"{prefix}_speed_kmh": math.nan if c.speed is None else ms_to_kmh(c.speed),
        f"{prefix}_span": c.span if c.span is not None else -1,
    }


_CHECK_PREFIX = {
    DECK_ACCELERATION.key: "deck_acceleration",
    COMFORT_HSLM.key: "comfort_deflection",
    COMFORT_LM71.key: "lm71_comfort_deflection",
    DEFLECTION_L600.key: "l600_deflection",
}
"""Column prefix of each moving-force check in the results table (check key → prefix)."""


def _run_eurocode(case: StudyCase) -> dict[str, object]:
    opt: EurocodeOptions = case.options
    bridge = case.bridge()
    train = str(case.param["train"])
    res = run_eurocode_check(opt.check_input(bridge, [train], case.variant.track))
    out: dict[str, object] = {"n0_hz": float(res.basis.frequencies[0])}
    for key, prefix in _CHECK_PREFIX.items():
        out.update(_check_columns(prefix, [c for c in res.checks if c.key == key]))
    gov = max(res.checks, key=lambda c: c.utilisation)
    out.update(
        governing_check=gov.name,
        governing_key=gov.key,
        governing_utilisation=gov.utilisation,
        passed=res.passed,
        provisional=any(c.provisional for c in res.checks),
        phi_dyn=res.dynamic_factors[0].phi_dyn,
        warnings="; ".join(res.warnings),
    )
    return out


def _run_sizing(case: StudyCase) -> dict[str, object]:
    sizing, eurocode = case.options
    v = case.variant
    inp = eurocode.check_input(v.bridge(1.0), eurocode.trains, v.track)
    res = size_section(v.bridge, inp, sizing)
    band = res.frequency_band
    out: dict[str, object] = {
        "sized_height_m": res.height,
        "n0_hz": res.n0,
        "n0_lower_hz": math.nan if band.n0_lower is None else band.n0_lower,
        "n0_upper_hz": math.nan if band.n0_upper is None else band.n0_upper,
        "n0_in_band": "" if band.within is None else ("yes" if band.within else "no"),
        "search": res.search,
        "governing_check": res.governing.name,
        "governing_key": res.governing.key,
        "governing_utilisation": res.governing.utilisation,
        "governing_train": res.governing.train or "",
        "governing_speed_kmh": math.nan
        if res.governing.speed is None
        else ms_to_kmh(res.governing.speed),
    }
    for key, prefix in _CHECK_PREFIX.items():
        out.update(_check_columns(prefix, [c for c in res.checks if c.key == key]))
    out.update(
        shallower_height_m=res.shallower.height,
        shallower_utilisation=res.shallower.utilisation,
        shallower_passed=res.shallower.passed,
        shallower_governing=res.shallower.governing,
        evaluations=len(res.history),
        warnings="; ".join(res.warnings),
    )
    return out


@lru_cache(maxsize=16)
def _vehicle(number: int) -> VehicleModel:
    return hslm_a_vehicle(number)


@lru_cache(maxsize=512)
def _profile(
    psd: GermanPSD, quality: TrackQuality, seed: int, j: int, x_target: float, length: float
) -> Profile:
    """Realisation ``j`` of the study seed (cached: a worker reuses it at every speed)."""
    return realisation(psd, quality, seed, j, x_target=x_target, cut_length=length)


def _run_interaction(case: StudyCase) -> dict[str, object]:
    opt: InteractionOptions = case.options
    p = case.param
    bridge = case.bridge()
    track = opt.slab_track if case.variant.track == "slab" else opt.ballasted_track
    length = opt.length_for(bridge)
    st = opt.settings
    red = bridge_model(bridge, track, length, st.f_cut, st.residual_flexibility)
    veh = _vehicle(int(str(p["train"]).removeprefix("HSLM-A")))
    xb0 = red.structure.x_bridge
    xb1 = xb0 + bridge.length
    prof: Profile | None = None
    if p["reference"] != "smooth":
        quality = next(q for q in opt.qualities if q.name == p["quality"])
        target = profile_target(bridge, xb0)
        prof = _profile(opt.psd, quality, opt.seed, int(p["realisation"]), target, length)  # type: ignore[call-overload]
    model = plain_track_model(track, length) if p["reference"] == "plain track" else red
    speed = float(p["speed"])  # type: ignore[arg-type]
    ind, step = run_passage(model, veh, speed, prof, st, (xb0, xb1))
    return {
        "step_length_m": step,
        "profile_seed": "" if prof is None or prof.seed is None else str(prof.seed),
        "delta_q_filtered": ind.delta_q_filtered,
        "delta_q_unfiltered": ind.delta_q_unfiltered,
        "contact_loss_duration": ind.contact_loss_duration,
        "car_body_acceleration": ind.car_body_acceleration,
        "deck_acceleration": ind.deck_acceleration,
        "deck_displacement": ind.deck_displacement,
        "governing_carriage": ind.governing_carriage,
        "warnings": "; ".join(ind.warnings),
    }


_RUNNERS: dict[str, Callable[[StudyCase], dict[str, object]]] = {
    "sizing": _run_sizing,
    "eurocode": _run_eurocode,
    "interaction": _run_interaction,
}


def case_columns(case: StudyCase) -> dict[str, object]:
    """The parameter columns of a case's row."""
    v = case.variant
    p = case.param
    speed = p.get("speed")
    real = p.get("realisation")
    return {
        "case_id": case.id,
        "stage": case.stage,
        "bridge_id": v.id,
        "bridge": v.describe(case.height),
        "kind": v.kind,
        "span_m": v.span,
        "n_spans": v.n_spans,
        "height_m": math.nan if case.height is None else case.height,
        "tracks": v.tracks,
        "track": v.track,
        "train": str(p.get("train", "")),
        "speed_kmh": math.nan if speed is None else round(ms_to_kmh(float(speed)), 6),  # type: ignore[arg-type]
        "reference": str(p.get("reference", "")),
        "quality": str(p.get("quality", "")),
        "realisation": -1 if real is None else int(real),  # type: ignore[call-overload]
    }


def execute_case(case: StudyCase) -> dict[str, object]:
    """Run one case and return its row; an error becomes the row's ``error`` (never raises).

    Every case runs on one thread (the executor runs cases side by side)."""
    t0 = time.perf_counter()
    row = case_columns(case)
    try:
        with one_thread():
            row.update(_RUNNERS[case.stage](case))
        row["status"], row["error"] = STATUS_DONE, ""
    except Exception as exc:  # a failing case is recorded and does not stop the others
        row["status"] = STATUS_FAILED
        row["error"] = f"{type(exc).__name__}: {exc}"
        log.debug("case %s failed:\n%s", case.id, traceback.format_exc())
    row["elapsed_s"] = time.perf_counter() - t0
    row["finished_utc"] = datetime.now(UTC).isoformat(timespec="seconds")
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return row


# ============================================================================ running


@dataclass(frozen=True)
class StudyProgress:
    """Where a study run stands.

    Attributes
    ----------
    done, total : int
        Cases finished (including those found in the results table) and cases known so far.
    ran, failed : int
        Cases run in this session, and how many of all finished cases failed.
    stage : str
    elapsed : float
        Seconds since the run started.
    remaining : float
        Estimated seconds left (NaN until a case has run).
    """

    done: int
    total: int
    ran: int
    failed: int
    stage: str
    elapsed: float
    remaining: float

    def text(self) -> str:
        """``"eurocode: 35 / 120 cases, 1 failed, elapsed 0:01:23, about 0:03:40 left"``."""
        left = (
            "estimating"
            if math.isnan(self.remaining)
            else f"about {format_duration(self.remaining)} left"
        )
        failed = f", {self.failed} failed" if self.failed else ""
        return (
            f"{self.stage}: {self.done} / {self.total} cases{failed}, "
            f"elapsed {format_duration(self.elapsed)}, {left}"
        )


def format_duration(seconds: float) -> str:
    """``"1:02:03"`` (hours:minutes:seconds)."""
    s = round(seconds)
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"


@dataclass(frozen=True, eq=False)
class StudyResult:
    """The rows of a study's current cases.

    Attributes
    ----------
    study : ParametricStudy
    cases : pandas.DataFrame
        One row per case (see :mod:`solver.studies.store`); speeds in km/h, else SI.
    path : Path
        The results table.
    ran : int
        Cases run by this call (the others were already stored).
    elapsed : float
        Wall-clock time of this call [s].
    executor : str
    skipped : tuple of str
        Bridges left out of later stages, with the reason.
    """

    study: ParametricStudy
    cases: pd.DataFrame
    path: Path
    ran: int
    elapsed: float
    executor: str
    skipped: tuple[str, ...] = ()

    def stage(self, name: str) -> pd.DataFrame:
        """The rows of one stage."""
        return self.cases[self.cases["stage"] == name].reset_index(drop=True)

    def failures(self) -> pd.DataFrame:
        """Failed cases with their errors."""
        df = self.cases[self.cases["status"] == STATUS_FAILED]
        return df[["case_id", "stage", "bridge", "train", "speed_kmh", "error"]].reset_index(
            drop=True
        )

    def summary(self) -> pd.DataFrame:
        """One row per bridge and track quality; see :func:`summarise`."""
        return summarise(self.cases, self.study)


def _resolve_heights(
    study: ParametricStudy, rows: pd.DataFrame, skipped: list[str]
) -> dict[str, float | None]:
    out: dict[str, float | None] = {}
    for b in study.bridges:
        if not b.sized:
            out[b.id] = b.height
            continue
        r = rows[(rows["stage"] == "sizing") & (rows["bridge_id"] == b.id)]
        if r.empty or r.iloc[0]["status"] != STATUS_DONE:
            why = "not sized" if r.empty else f"sizing failed: {r.iloc[0]['error']}"
            skipped.append(f"{b.describe()}: {why}")
            continue
        out[b.id] = float(r.iloc[0]["sized_height_m"])
    return out


def critical_train(rows: pd.DataFrame) -> int | None:
    """The critical HSLM-A train (:func:`solver.design.rules.critical_train`) of one
    bridge's Eurocode rows, one row per train; None if none is an HSLM-A train."""
    ok = rows[rows["status"] == STATUS_DONE]
    utilisations = [
        (str(r["train"]), key, float(r.get(f"{_CHECK_PREFIX[key]}_utilisation", math.nan)))
        for _, r in ok.iterrows()
        for key in DECIDING_CHECKS
    ]
    return rules.critical_train(utilisations)


def _resolve_trains(
    study: ParametricStudy,
    heights: Mapping[str, float | None],
    rows: pd.DataFrame,
    skipped: list[str],
) -> dict[str, int]:
    opt = study.interaction
    assert opt is not None
    out: dict[str, int] = {}
    for b in study.bridges:
        if b.id not in heights:
            continue
        if opt.train is not None:
            out[b.id] = opt.train
            continue
        mine = rows[(rows["stage"] == "eurocode") & (rows["bridge_id"] == b.id)]
        t = critical_train(mine) if not mine.empty else None
        if t is None:
            skipped.append(
                f"{b.describe(heights[b.id])}: no critical HSLM-A train (no Eurocode result)"
            )
            continue
        out[b.id] = t
    return out


def default_results_path(study_file: str | os.PathLike[str]) -> Path:
    """``<study file without suffix>.results.sqlite`` next to the study file."""
    p = Path(study_file)
    return p.with_name(p.stem + ".results.sqlite")


def run_study(
    study: ParametricStudy,
    results: str | os.PathLike[str],
    executor: Any = None,
    progress: Callable[[StudyProgress], None] | None = None,
    retry_failed: bool = False,
) -> StudyResult:
    """Run every case of ``study`` that is not yet in the results table.

    Parameters
    ----------
    study : ParametricStudy
    results : path
        The study's results table (created if missing; see :mod:`solver.studies.store`).
    executor : Executor, optional
        Default: local processes on all cores (:class:`solver.executors.LocalExecutor`).
        The caller keeps ownership of an executor it passes in.
    progress : callable, optional
        Called with a :class:`StudyProgress` after every case.
    retry_failed : bool
        Run failed cases again (by default a failed case counts as finished).

    Returns
    -------
    StudyResult
    """
    t0 = time.perf_counter()
    own = executor is None
    ex = executor if executor is not None else LocalExecutor()
    store = ResultsStore(results)
    skipped: list[str] = []
    ran = 0
    done_ids: list[str] = []
    try:
        store.set_meta(
            {
                "study": study.name,
                "definition": json.dumps(_canonical(study), sort_keys=True),
                "format": "ttbi study results 1",
            }
        )
        statuses = store.statuses()
        n_bridges = len(study.bridges)
        n_trains = len(study.eurocode.trains) if study.eurocode else 0
        total = (
            len(sizing_cases(study))
            + n_bridges * n_trains
            + n_bridges * n_interaction_cases(study.interaction)
        )
        failed = sum(1 for s in statuses.values() if s == STATUS_FAILED)

        def report(stage: str, rate: float) -> None:
            if progress:
                elapsed = time.perf_counter() - t0
                left = max(0, total - len(done_ids)) * rate
                progress(StudyProgress(len(done_ids), total, ran, failed, stage, elapsed, left))

        def run_stage(cases: list[StudyCase]) -> None:
            nonlocal ran, failed
            todo = []
            for c in cases:
                s = statuses.get(c.id)
                if s == STATUS_DONE or (s == STATUS_FAILED and not retry_failed):
                    done_ids.append(c.id)
                else:
                    todo.append(c)
            if not cases:
                return
            stage = cases[0].stage
            report(stage, math.nan)
            wall0 = time.perf_counter()
            for n, (case, row) in enumerate(ex.map_unordered(execute_case, todo), start=1):
                store.write(row)
                statuses[case.id] = str(row["status"])
                done_ids.append(case.id)
                ran += 1
                if row["status"] == STATUS_FAILED:
                    failed += 1
                    log.warning("case %s failed: %s", case.describe(), row["error"])
                # this stage's wall-clock rate, applied to every case still to come
                report(stage, (time.perf_counter() - wall0) / n)

        # later stages read back only this definition's rows: the table may also hold
        # rows of an earlier definition for the same bridges (another sized height)
        sized = sizing_cases(study)
        run_stage(sized)
        rows = store.frame([c.id for c in sized], stage="sizing")
        heights = _resolve_heights(study, rows, skipped)
        total -= (n_bridges - len(heights)) * (n_trains + n_interaction_cases(study.interaction))
        checked = eurocode_cases(study, heights)
        run_stage(checked)
        if study.interaction is not None:
            rows = store.frame([c.id for c in checked], stage="eurocode")
            trains = _resolve_trains(study, heights, rows, skipped)
            total -= (len(heights) - len(trains)) * n_interaction_cases(study.interaction)
            run_stage(interaction_cases(study, heights, trains))
        frame = store.frame(done_ids)
    finally:
        store.close()
        if own:
            ex.close()
    return StudyResult(
        study=study,
        cases=frame,
        path=Path(results),
        ran=ran,
        elapsed=time.perf_counter() - t0,
        executor=getattr(ex, "name", type(ex).__name__),
        skipped=tuple(skipped),
    )


# ============================================================================ summary

_INDICES = InteractionStudyResult.INDICES
_SUFFIX = {"bridge": "", "plain track": "_plain", "smooth": "_smooth"}


def summarise(cases: pd.DataFrame, study: ParametricStudy) -> pd.DataFrame:
    """One row per bridge and track quality.

    Columns: the bridge (``bridge_id``, ``bridge``, ``kind``, ``span_m``, ``n_spans``,
    ``height_m``, ``sized``), the moving-force check over all trains (``n0_hz``,
    ``governing_check``, ``utilisation``, ``critical_train``, ``critical_speed_kmh``,
    ``mf_deck_acceleration`` [m/s²] and its ``mf_deck_acceleration_limit``,
    ``mf_comfort_deflection`` [m] and ``mf_comfort_deflection_utilisation``,
    ``eurocode_passed``), and for the interaction study the maximum over speeds up to
    1.2 × line speed and realisations of every index for the bridge, the plain track
    (``_plain``) and the smooth rail (``_smooth``), with ``running_safety_passed`` (filtered
    ΔQ/Q0 ≤ 0.6 and contact loss ≤ 15 ms) and ``comfort_passed`` (car body ≤ b_v).
    """
    done = cases[cases["status"] == STATUS_DONE] if "status" in cases else cases
    out: list[dict[str, object]] = []
    eu = done[done["stage"] == "eurocode"]
    si = done[done["stage"] == "sizing"]
    it = done[done["stage"] == "interaction"]
    max_speed = (
        ms_to_kmh(rules.maximum_design_speed(study.eurocode.line_speed))
        if study.eurocode
        else math.inf
    )
    comfort = b_v(study.eurocode.comfort_level) if study.eurocode else b_v("very good")
    for b in study.bridges:
        base: dict[str, object] = {
            "bridge_id": b.id,
            "kind": b.kind,
            "span_m": b.span,
            "n_spans": b.n_spans,
            "sized": b.sized,
        }
        s = si[si["bridge_id"] == b.id]
        height = b.height
        if not s.empty:
            height = float(s.iloc[0]["sized_height_m"])
            base["sizing_governing"] = s.iloc[0]["governing_check"]
            base["n0_in_band"] = s.iloc[0].get("n0_in_band", "")
        base["height_m"] = math.nan if height is None else height
        base["bridge"] = b.describe(height)
        e = eu[eu["bridge_id"] == b.id]
        if not e.empty:
            base["n0_hz"] = float(e.iloc[0]["n0_hz"])
            gi = int(np.nanargmax(e["governing_utilisation"].to_numpy(dtype=float)))
            base["governing_check"] = e.iloc[gi]["governing_check"]
            governing_key = e.iloc[gi]["governing_key"]
            base["utilisation"] = float(e.iloc[gi]["governing_utilisation"])
            crit = critical_train(e)
            base["critical_train"] = "" if crit is None else f"HSLM-A{crit}"
            for prefix in ("deck_acceleration", "comfort_deflection"):
                col = f"{prefix}_utilisation"
                if col in e and not e[col].isna().all():
                    k = int(np.nanargmax(e[col].to_numpy(dtype=float)))
                    base[f"mf_{prefix}"] = float(e.iloc[k][prefix])
                    base[f"mf_{prefix}_limit"] = float(e.iloc[k][f"{prefix}_limit"])
                    base[f"mf_{prefix}_utilisation"] = float(e.iloc[k][col])
                    base[f"mf_{prefix}_train"] = e.iloc[k]["train"]
                    base[f"mf_{prefix}_speed_kmh"] = float(e.iloc[k][f"{prefix}_speed_kmh"])
            if crit is not None:
                crow = e[e["train"] == f"HSLM-A{crit}"].iloc[0]
                prefix = _CHECK_PREFIX.get(governing_key, "comfort_deflection")
                base["critical_speed_kmh"] = float(crow.get(f"{prefix}_speed_kmh", math.nan))
            base["eurocode_passed"] = bool(e["passed"].astype(bool).all())
        mine = it[(it["bridge_id"] == b.id) & (it["speed_kmh"] <= max_speed + 1e-6)]
        qualities = [q for q in dict.fromkeys(mine["quality"]) if q != "smooth"] or [""]
        for q in qualities:
            row = dict(base)
            if q:
                row["quality"] = q
                row["interaction_train"] = str(mine["train"].iloc[0])
                for ref, suffix in _SUFFIX.items():
                    sel = mine[mine["reference"] == ref]
                    if ref != "smooth":
                        sel = sel[sel["quality"] == q]
                    for ind in _INDICES:
                        vals = sel[ind].to_numpy(dtype=float) if ind in sel else np.empty(0)
                        if vals.size and not np.isnan(vals).all():
                            row[f"{ind}{suffix}"] = float(np.nanmax(vals))
                dq = float(row.get("delta_q_filtered", math.nan))  # type: ignore[arg-type]
                cl = float(row.get("contact_loss_duration", math.nan))  # type: ignore[arg-type]
                cb = float(row.get("car_body_acceleration", math.nan))  # type: ignore[arg-type]
                du = float(row.get("delta_q_unfiltered", math.nan))  # type: ignore[arg-type]
                row["running_safety_passed"] = (
                    dq <= DELTA_Q_LIMIT_FILTERED and cl <= CONTACT_LOSS_LIMIT
                )
                row["delta_q_unfiltered_passed"] = du <= DELTA_Q_LIMIT_UNFILTERED
                row["comfort_passed"] = cb <= comfort
                row["comfort_limit"] = comfort
            out.append(row)
    return pd.DataFrame(out)


def load_results(path: str | os.PathLike[str]) -> pd.DataFrame:
    """Every row of a results table (see :mod:`solver.studies.store`)."""
    with ResultsStore(path) as store:
        return store.frame()
