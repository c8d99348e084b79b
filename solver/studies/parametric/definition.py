"""The definition of a parametric study: its bridge variants (:class:`BridgeVariant`,
:func:`bridge_grid`), the options of its stages (:class:`EurocodeOptions`,
:class:`InteractionOptions`) and the study (:class:`ParametricStudy`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from solver.design import rules
from solver.design.service import InteractionRequest
from solver.eurocode.en1990_a2 import b_v
from solver.eurocode.en1991_2 import zeta_table_6_6
from solver.interaction.settings import (
    check_track_length,
    default_track_length,
)
from solver.interaction.track import BallastedTrack, SlabTrack
from solver.model.bridge import Bridge
from solver.model.sections import (
    BALLASTED_TRACK_MASS_PER_TRACK,
    DirectSection,
    Section,
    TrackMass,
    report_section,
)
from solver.model.trains import trains_by_name
from solver.moving_force.check import EurocodeCheckInput
from solver.studies.sizing import SizingOptions
from solver.units import kmh_to_ms

__all__ = [
    "REFERENCES",
    "STAGES",
    "BridgeVariant",
    "EurocodeOptions",
    "InteractionOptions",
    "ParametricStudy",
    "bridge_grid",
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
class InteractionOptions(InteractionRequest):
    """The train–track–bridge interaction study of every bridge (report 3.1): the design
    service's request (:class:`solver.design.service.InteractionRequest`: train — None for
    the critical one —, speeds, qualities, realisations, seed, PSD, the slab track ``track``,
    track length, settings, references) and the ballasted track for the bridges with one.

    Parameters
    ----------
    ballasted_track : BallastedTrack
        The track model of the variants with ``track = "ballasted"``.
    """

    ballasted_track: BallastedTrack = field(default_factory=BallastedTrack)

    def __post_init__(self) -> None:
        super().__post_init__()
        if isinstance(self.n_realisations, bool) or self.n_realisations < 1:
            raise ValueError(
                f"interaction.n_realisations = {self.n_realisations!r}: expected an integer >= 1"
            )

    def track_for(self, variant: BridgeVariant) -> SlabTrack | BallastedTrack:
        """The track model of ``variant`` (by its track type)."""
        return self.track if variant.track == "slab" else self.ballasted_track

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
