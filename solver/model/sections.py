"""Bridge cross-sections: geometry → bending stiffness ``EI`` and mass per length ``m``.

The sections of the report's parametric study (Arvidsson & Andersson 2017, section 3.1.1,
Figure 3.1 and Table 3.1) are built from their dimensions; any other section can be given
directly with :class:`DirectSection`. Every section adds the mass of the track on the bridge
(the report's masses include the track) through a :class:`TrackMass`.

All quantities are SI: m, m², m⁴, kg/m, kg/m³, Pa, N m². The vertical coordinate ``z`` is
measured upwards from the soffit (the lowest fibre) of the section.

Notes
-----
The report's Figure 3.1 is missing from the text; the geometry below is the reading
documented in ``docs/sections.md``:

* the edge-beam thickness ``t_kb = 0.3 m`` of Table 3.1 is the thickness of the concrete
  deck plate outside the main load-carrying part: the cantilevers of the slab bridge, the
  deck plate of the beam bridge and the concrete deck of the composite bridge, all flush
  with the top of the section and spanning the full deck width ``B``;
* the beam height ``h_beam`` is the total depth (top of deck to soffit of the beams);
* the composite box height ``h_box`` is the steel box depth (underside of the bottom flange
  to top of the top flanges); the concrete deck sits on top of it;
* the full deck width is effective in bending (no shear-lag reduction), the concrete is
  uncracked, and haunches, parapets, drainage and other non-structural mass are ignored.

Bending stiffness is about the horizontal axis through the (transformed) centroid: every part
is a horizontal band of constant width, its own second moment plus its area times the square
of its centroid's distance from the neutral axis (parallel-axis theorem). Composite sections
are transformed to steel with the modular ratio ``n = E_steel / E_concrete``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TypeAlias

from solver._validate import non_negative, positive

__all__ = [
    "BALLASTED_TRACK_MASS_PER_TRACK",
    "CONCRETE_DENSITY",
    "CONCRETE_E",
    "EDGE_BEAM_THICKNESS",
    "SLAB_TRACK_MASS_PER_TRACK",
    "STEEL_DENSITY",
    "STEEL_E",
    "BeamSection",
    "CompositeBoxSection",
    "DirectSection",
    "ReportSection",
    "Section",
    "SectionProperties",
    "SlabSection",
    "TrackMass",
    "report_section",
]

# --- materials ---------------------------------------------------------------------------

CONCRETE_E = 34.0e9
"""Young's modulus of the bridge concrete, report Table 3.1 [Pa]."""

CONCRETE_DENSITY = 2500.0
"""Density of reinforced concrete [kg/m³].

A common design value: EN 1991-1-1 Table A.1 lists a unit weight of 25 kN/m³ for reinforced
normal-weight concrete. The report does not state the density it used.
"""

STEEL_E = 210.0e9
"""Young's modulus of structural steel [Pa]."""

STEEL_DENSITY = 7850.0
"""Density of structural steel [kg/m³]."""

EDGE_BEAM_THICKNESS = 0.3
"""Edge-beam thickness ``t_kb`` of report Table 3.1, read as the deck-plate thickness [m]."""

# --- track masses --------------------------------------------------------------------------

# Report Table 2.2 (slab track, values for the full track, i.e. both rails):
_SLAB_TRACK_RAIL_AREA = 15.38e-3  # A_r, two UIC60 rails [m²]
_SLAB_TRACK_RAIL_DENSITY = 7850.0  # ρ_r [kg/m³]
_SLAB_TRACK_SLAB_AREA = 0.96  # A_s = 3.2 m × 0.3 m track slab [m²]
_SLAB_TRACK_SLAB_DENSITY = 2400.0  # ρ_s [kg/m³]

SLAB_TRACK_MASS_PER_TRACK = (
    _SLAB_TRACK_RAIL_AREA * _SLAB_TRACK_RAIL_DENSITY
    + _SLAB_TRACK_SLAB_AREA * _SLAB_TRACK_SLAB_DENSITY
)
"""Mass of one slab track per length, from report Table 2.2 [kg/m].

Two rails ``A_r ρ_r = 15.38e-3 m² × 7850 kg/m³ = 120.73 kg/m`` plus the track slab
``A_s ρ_s = 0.96 m² × 2400 kg/m³ = 2304 kg/m``: 2424.73 kg/m. Fastenings, pads and the
mortar layer are not included. Table 2.2's slab area corresponds to the 3.2 m slab width; the
report quotes a 2.4 m width on the bridge for the bed stiffness, which would give
``0.72 m² × 2400 + 120.73 = 1848.73 kg/m``. The Table 2.2 value is kept as the default
because the report's track model uses the Table 2.2 slab on the bridge too.
"""

# ASSUMED ballasted track (not in the report): one track on a bridge deck.
_BALLAST_WIDTH = 4.5  # ballast bed width per track, the double-track track distance [m]
_BALLAST_DEPTH = 0.6  # gross depth, deck to top of sleeper, sleeper volume not deducted [m]
_BALLAST_DENSITY = 1800.0  # between the usual lower bound and saturated ballast [kg/m³]
_SLEEPER_MASS = 300.0  # one prestressed concrete mono-block sleeper [kg]
_SLEEPER_SPACING = 0.6  # [m]

BALLASTED_TRACK_MASS_PER_TRACK = (
    _BALLAST_WIDTH * _BALLAST_DEPTH * _BALLAST_DENSITY
    + _SLEEPER_MASS / _SLEEPER_SPACING
    + _SLAB_TRACK_RAIL_AREA * _SLAB_TRACK_RAIL_DENSITY
)
"""ASSUMED mass of one ballasted track per length, not from the report [kg/m].

Ballast ``4.5 m × 0.6 m × 1800 kg/m³ = 4860 kg/m`` (bed width per track × gross depth from
deck to top of sleeper × density), concrete sleepers ``300 kg / 0.6 m = 500 kg/m`` and two
UIC60 rails ``120.73 kg/m`` (report Table 2.2): 5480.73 kg/m. Ballast mass governs and
varies widely with depth, width and moisture; EN 1991-2 asks for both a lower- and an
upper-bound mass in dynamic analyses, so override it with ``TrackMass(mass_per_track=...)``.
"""


def _positive_int(name: str, value: int) -> None:
    """Require an integer >= 1 (bool rejected)."""
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise ValueError(f"{name} = {value!r}: expected an integer >= 1 [-]")


@dataclass(frozen=True)
class TrackMass:
    """Mass of the track(s) carried by a bridge section.

    Parameters
    ----------
    mass_per_track : float
        Mass of one track per length [kg/m]; default :data:`SLAB_TRACK_MASS_PER_TRACK`
        (report Table 2.2). Use :data:`BALLASTED_TRACK_MASS_PER_TRACK` or any value of your
        own for other tracks.
    n_tracks : int
        Number of tracks on the section [-], >= 1. A section without track takes
        ``track=None`` instead.
    """

    mass_per_track: float = SLAB_TRACK_MASS_PER_TRACK
    n_tracks: int = 1

    def __post_init__(self) -> None:
        non_negative("mass_per_track", self.mass_per_track, "kg/m")
        _positive_int("n_tracks", self.n_tracks)

    @property
    def mass(self) -> float:
        """Total track mass per length, ``n_tracks × mass_per_track`` [kg/m]."""
        return self.n_tracks * self.mass_per_track


_DOUBLE_SLAB_TRACK = TrackMass(n_tracks=2)


# --- result --------------------------------------------------------------------------------


@dataclass(frozen=True)
class SectionProperties:
    """Bending stiffness and mass per length of a bridge section.

    Attributes
    ----------
    EI : float
        Bending stiffness about the horizontal neutral axis [N m²].
    mass : float
        Total mass per length, structure plus track [kg/m].
    mass_structure : float
        Mass per length of the structure alone, ``Σ ρ_i A_i`` [kg/m].
    mass_track : float
        Mass per length of the track(s) [kg/m]; 0 without track.
    E : float or None
        Reference Young's modulus, ``EI = E I`` [Pa]: the concrete modulus for concrete
        sections, the steel modulus for composite sections. None for a
        :class:`DirectSection`.
    I : float or None
        Second moment of area about the neutral axis [m⁴]; for composite sections the
        transformed (ideal) value in steel units. None for a :class:`DirectSection`.
    A : float or None
        Cross-sectional area [m²]; for composite sections the transformed (ideal) area in
        steel units, ``A_steel + A_concrete / n``. None for a :class:`DirectSection`.
    height : float or None
        Total structural depth, soffit to top of deck [m]. None if not given to a
        :class:`DirectSection`.
    neutral_axis : float or None
        Height of the (transformed) centroid above the soffit [m]. None for a
        :class:`DirectSection`.
    description : str
        One-line human-readable summary of the section.
    """

    EI: float
    mass: float
    mass_structure: float
    mass_track: float
    E: float | None
    I: float | None  # noqa: E741 - the textbook symbol for the second moment of area
    A: float | None
    height: float | None
    neutral_axis: float | None
    description: str


# --- sections ------------------------------------------------------------------------------


@dataclass(frozen=True)
class DirectSection:
    """A section given by its bending stiffness and mass per length.

    Parameters
    ----------
    EI : float
        Bending stiffness [N m²], > 0.
    mass : float
        Mass per length of the structure [kg/m], > 0. It includes the track only if
        ``track`` is None and the user has put it in; ``track`` is added on top.
    track : TrackMass or None
        Track mass added on top of ``mass``; None (default) adds nothing.
    height : float or None
        Total structural depth [m], informative only; None if unknown.
    description : str
        Label copied into the properties.
    """

    EI: float
    mass: float
    track: TrackMass | None = None
    height: float | None = None
    description: str = "direct input"

    def __post_init__(self) -> None:
        positive("EI", self.EI, "N m²")
        positive("mass", self.mass, "kg/m")
        if self.height is not None:
            positive("height", self.height, "m")

    def properties(self) -> SectionProperties:
        """Return the section properties; ``mass = mass + track.mass``."""
        mass_track = _track_mass(self.track)
        return SectionProperties(
            EI=self.EI,
            mass=self.mass + mass_track,
            mass_structure=self.mass,
            mass_track=mass_track,
            E=None,
            I=None,
            A=None,
            height=self.height,
            neutral_axis=None,
            description=f"{self.description}; {_track_text(self.track)}",
        )


@dataclass(frozen=True)
class SlabSection:
    """Solid concrete slab with cantilevers, report Figure 3.1 "slab bridges".

    ::

        |<------------------- deck_width B ------------------->|
        +------------+--------------------------+--------------+  ---
        | cantilever |                          |  cantilever  |   | edge_thickness
        +------------+                          +--------------+  ---
                     |          slab            |                  | height
                     |                          |                  |
                     +--------------------------+                 ---
                     |<---- slab_width b ------>|

    Parameters
    ----------
    height : float
        Slab thickness ``t_slab`` = total depth [m], > 0 and >= ``edge_thickness`` when
        there are cantilevers.
    slab_width : float
        Width of the full-depth slab ``b_slab`` [m]; report: 7.0 (double), 6.0 (single
        track).
    deck_width : float
        Total deck width ``B`` [m], >= ``slab_width``; report: 12 (double), 7 (single
        track). ``deck_width == slab_width`` gives a plain rectangle.
    edge_thickness : float
        Thickness of the two cantilevers, flush with the top of the slab [m]; report
        ``t_kb = 0.3``.
    E : float
        Young's modulus of the concrete [Pa].
    density : float
        Density of the concrete [kg/m³].
    track : TrackMass or None
        Track carried; default two slab tracks (report Table 2.2).
    """

    height: float
    slab_width: float = 7.0
    deck_width: float = 12.0
    edge_thickness: float = EDGE_BEAM_THICKNESS
    E: float = CONCRETE_E
    density: float = CONCRETE_DENSITY
    track: TrackMass | None = _DOUBLE_SLAB_TRACK

    def __post_init__(self) -> None:
        positive("height", self.height, "m")
        positive("slab_width", self.slab_width, "m")
        positive("deck_width", self.deck_width, "m")
        non_negative("edge_thickness", self.edge_thickness, "m")
        positive("E", self.E, "Pa")
        positive("density", self.density, "kg/m³")
        if self.deck_width < self.slab_width:
            raise ValueError(
                f"deck_width = {self.deck_width!r}: expected >= slab_width = "
                f"{self.slab_width!r} [m]"
            )
        if self.deck_width > self.slab_width:
            positive("edge_thickness", self.edge_thickness, "m")
            if self.height < self.edge_thickness:
                raise ValueError(
                    f"height = {self.height!r}: expected >= edge_thickness = "
                    f"{self.edge_thickness!r} [m]"
                )

    def properties(self) -> SectionProperties:
        """Return EI about the centroid and the mass including the track."""
        h = self.height
        bands = [_Band(self.slab_width, 0.0, h, self.E, self.density)]
        overhang = self.deck_width - self.slab_width
        if overhang > 0.0:
            bands.append(_Band(overhang, h - self.edge_thickness, h, self.E, self.density))
        text = f"concrete slab {self.slab_width:g} m × {h:.3f} m"
        if overhang > 0.0:
            text += f", cantilevers 2 × {overhang / 2:g} m × {self.edge_thickness:g} m"
        return _properties(bands, self.E, h, self.track, text)


@dataclass(frozen=True)
class BeamSection:
    """Concrete deck plate on rectangular beams (T or Π section), report "beam bridges".

    ::

        |<------------------- deck_width B ------------------->|
        +------------------------------------------------------+  ---  ---
        |                     deck plate                       |   | deck_thickness
        +-------+----------+----------------+----------+-------+  ---   |
                |          |                |          |                | height
                |   beam   |                |   beam   |                |
                +----------+                +----------+               ---
                |<-- bw -->|                |<-- bw -->|

    Parameters
    ----------
    height : float
        Total depth ``h_beam``, top of deck to soffit of the beams [m], > deck_thickness.
    n_beams : int
        Number of beams [-]; report: 2 (double), 1 centred beam (single track).
    beam_width : float or None
        Width of each beam ``b_beam`` [m]; None (default) means the report's double-track
        rule ``b_beam = height / 2``, which follows ``height`` under
        ``dataclasses.replace``. Report single track: 3.0.
    deck_width : float
        Deck width ``B`` [m]; report: 12 (double), 7 (single track).
    deck_thickness : float
        Thickness of the deck plate over the full width [m]; report ``t_kb = 0.3``.
    E : float
        Young's modulus of the concrete [Pa].
    density : float
        Density of the concrete [kg/m³].
    track : TrackMass or None
        Track carried; default two slab tracks (report Table 2.2).
    """

    height: float
    n_beams: int = 2
    beam_width: float | None = None
    deck_width: float = 12.0
    deck_thickness: float = EDGE_BEAM_THICKNESS
    E: float = CONCRETE_E
    density: float = CONCRETE_DENSITY
    track: TrackMass | None = _DOUBLE_SLAB_TRACK

    def __post_init__(self) -> None:
        positive("height", self.height, "m")
        _positive_int("n_beams", self.n_beams)
        if self.beam_width is not None:
            positive("beam_width", self.beam_width, "m")
        positive("deck_width", self.deck_width, "m")
        positive("deck_thickness", self.deck_thickness, "m")
        positive("E", self.E, "Pa")
        positive("density", self.density, "kg/m³")
        if self.height <= self.deck_thickness:
            raise ValueError(
                f"height = {self.height!r}: expected > deck_thickness = {self.deck_thickness!r} [m]"
            )
        if self.n_beams * self.web_width > self.deck_width:
            raise ValueError(
                f"beam_width = {self.web_width!r}: expected n_beams × beam_width <= "
                f"deck_width = {self.deck_width!r} [m]"
            )

    @property
    def web_width(self) -> float:
        """Width of each beam actually used, ``beam_width`` or ``height / 2`` [m]."""
        return self.height / 2.0 if self.beam_width is None else self.beam_width

    def properties(self) -> SectionProperties:
        """Return EI about the centroid and the mass including the track."""
        h, t = self.height, self.deck_thickness
        bands = [
            _Band(self.n_beams * self.web_width, 0.0, h - t, self.E, self.density),
            _Band(self.deck_width, h - t, h, self.E, self.density),
        ]
        text = (
            f"concrete deck {self.deck_width:g} m × {t:g} m on {self.n_beams} beam(s) "
            f"{self.web_width:.3f} m wide, total depth {h:.3f} m"
        )
        return _properties(bands, self.E, h, self.track, text)


@dataclass(frozen=True)
class CompositeBoxSection:
    r"""Steel trapezoidal box with a concrete deck, report "composite bridges".

    ::

        |<--------------------- deck_width B --------------------->|
        +----------------------------------------------------------+  ---  ---
        |            concrete deck, full width effective           |   |    | deck_thickness
        +--------=====#=====----------------=====#=====------------+  ---  ---
                 |<- btop ->|               |<- btop ->|                |   top flanges
                      \                          /                      |
                       \  webs, t_w             /                       |  height = h_box
                        \                      /                        |  (steel box)
                         #====================#  bottom flange           |
                         |<------ b_bot ----->|                         ---
                      |<------- top_width ------>|  web centrelines at the top (#)

    Parameters
    ----------
    height : float
        Steel box depth ``h_box``, underside of the bottom flange to top of the top
        flanges [m], > top + bottom flange thicknesses. The total depth is
        ``height + deck_thickness``.
    top_flange_thickness, bottom_flange_thickness, web_thickness : float
        Plate thicknesses ``t_top``, ``t_bot``, ``t_w`` [m]; report 0.050, 0.050, 0.030.
        ``t_w`` is measured normal to the (inclined) web.
    top_flange_width : float
        Width of each of the two top flanges ``b_top`` [m]; report 1.2.
    bottom_flange_width : float
        Width of the bottom flange ``b_bot`` [m]; report 2.5.
    top_width : float
        Centre-to-centre distance of the top flanges = web centrelines at the top
        ``w_top`` [m]; report 4.5 (double), 3.0 (single track). The web centrelines meet
        the bottom flange at its edges, ``b_bot`` apart.
    deck_width, deck_thickness : float
        Concrete deck ``B`` × ``t_kb`` [m]; report 12 (double), 7 (single track) × 0.3.
    E_steel, density_steel, E_concrete, density_concrete : float
        Materials [Pa], [kg/m³].
    track : TrackMass or None
        Track carried; default two slab tracks (report Table 2.2).

    Notes
    -----
    Each inclined web, cut horizontally by the flanges, is a parallelogram of vertical depth
    ``d = height - t_top - t_bot`` and horizontal width ``t_w / sin θ`` with
    ``tan θ = d / ((w_top - b_bot) / 2)``; its second moment about its own centroid is
    exactly ``(t_w / sin θ) d³ / 12``. The section is transformed to steel: the deck
    counts with width ``B / n``, ``n = E_steel / E_concrete``, full interaction.
    """

    height: float
    top_flange_thickness: float = 0.050
    bottom_flange_thickness: float = 0.050
    web_thickness: float = 0.030
    top_flange_width: float = 1.2
    bottom_flange_width: float = 2.5
    top_width: float = 4.5
    deck_width: float = 12.0
    deck_thickness: float = EDGE_BEAM_THICKNESS
    E_steel: float = STEEL_E
    density_steel: float = STEEL_DENSITY
    E_concrete: float = CONCRETE_E
    density_concrete: float = CONCRETE_DENSITY
    track: TrackMass | None = _DOUBLE_SLAB_TRACK

    def __post_init__(self) -> None:
        positive("height", self.height, "m")
        positive("top_flange_thickness", self.top_flange_thickness, "m")
        positive("bottom_flange_thickness", self.bottom_flange_thickness, "m")
        positive("web_thickness", self.web_thickness, "m")
        positive("top_flange_width", self.top_flange_width, "m")
        positive("bottom_flange_width", self.bottom_flange_width, "m")
        positive("top_width", self.top_width, "m")
        positive("deck_width", self.deck_width, "m")
        positive("deck_thickness", self.deck_thickness, "m")
        positive("E_steel", self.E_steel, "Pa")
        positive("density_steel", self.density_steel, "kg/m³")
        positive("E_concrete", self.E_concrete, "Pa")
        positive("density_concrete", self.density_concrete, "kg/m³")
        flanges = self.top_flange_thickness + self.bottom_flange_thickness
        if self.height <= flanges:
            raise ValueError(
                f"height = {self.height!r}: expected > top_flange_thickness + "
                f"bottom_flange_thickness = {flanges!r} [m]"
            )
        if self.top_width < self.top_flange_width:
            raise ValueError(
                f"top_width = {self.top_width!r}: expected >= top_flange_width = "
                f"{self.top_flange_width!r} [m] (the two top flanges would overlap)"
            )
        outer = self.top_width + self.top_flange_width
        if self.deck_width < outer:
            raise ValueError(
                f"deck_width = {self.deck_width!r}: expected >= top_width + "
                f"top_flange_width = {outer!r} [m] (the deck must cover the flanges)"
            )

    @property
    def web_depth(self) -> float:
        """Vertical depth of the webs between the flanges [m]."""
        return self.height - self.top_flange_thickness - self.bottom_flange_thickness

    @property
    def web_length(self) -> float:
        """Length of each web along its inclined centreline [m]."""
        run = (self.top_width - self.bottom_flange_width) / 2.0
        return math.hypot(self.web_depth, run)

    def properties(self) -> SectionProperties:
        """Return the transformed EI (steel units) and the mass including the track."""
        h, d = self.height, self.web_depth
        t_top, t_bot = self.top_flange_thickness, self.bottom_flange_thickness
        web_band_width = 2.0 * self.web_thickness * self.web_length / d  # t_w / sin θ each
        bands = [
            _Band(self.bottom_flange_width, 0.0, t_bot, self.E_steel, self.density_steel),
            _Band(web_band_width, t_bot, h - t_top, self.E_steel, self.density_steel),
            _Band(2.0 * self.top_flange_width, h - t_top, h, self.E_steel, self.density_steel),
            _Band(
                self.deck_width,
                h,
                h + self.deck_thickness,
                self.E_concrete,
                self.density_concrete,
            ),
        ]
        text = (
            f"steel box {h:.3f} m deep (flanges 2 × {self.top_flange_width:g} m top, "
            f"{self.bottom_flange_width:g} m bottom, {self.top_width:g} m apart at top) "
            f"with concrete deck {self.deck_width:g} m × {self.deck_thickness:g} m, "
            f"n = {self.E_steel / self.E_concrete:.3f}"
        )
        return _properties(bands, self.E_steel, h + self.deck_thickness, self.track, text)


ReportSection: TypeAlias = SlabSection | BeamSection | CompositeBoxSection
"""A section built from the report's dimensions."""

Section: TypeAlias = DirectSection | SlabSection | BeamSection | CompositeBoxSection
"""Any section with a ``properties()`` method."""


def report_section(kind: str, height: float, tracks: int) -> ReportSection:
    """Return the report's section (Figure 3.1, Table 3.1) of the given height.

    Parameters
    ----------
    kind : str
        ``"slab"``, ``"beam"`` or ``"composite"``.
    height : float
        The varied dimension [m]: slab thickness ``t_slab``, total beam depth ``h_beam``,
        or steel box depth ``h_box``.
    tracks : int
        1 (single track) or 2 (double track); the section carries that many slab tracks
        (report Table 2.2).

    Returns
    -------
    SlabSection or BeamSection or CompositeBoxSection
        The section with the report's defaults; change one with ``dataclasses.replace``.

    Notes
    -----
    ======================  ===========================  ===========================
    kind                    double track                 single track
    ======================  ===========================  ===========================
    slab                    b_slab 7.0 m, B 12 m         b_slab 6.0 m, B 7 m
    beam                    2 beams h/2 wide, B 12 m     1 beam 3.0 m wide, B 7 m
    composite               w_top 4.5 m, B 12 m          w_top 3.0 m, B 7 m
    ======================  ===========================  ===========================

    All: E_c 34 GPa, deck/cantilever plate t_kb 0.3 m; composite plates 50/50/30 mm,
    top flanges 1.2 m, bottom flange 2.5 m.
    """
    if kind not in ("slab", "beam", "composite"):
        raise ValueError(f"kind = {kind!r}: expected one of 'slab', 'beam', 'composite'")
    if isinstance(tracks, bool) or tracks not in (1, 2):
        raise ValueError(f"tracks = {tracks!r}: expected 1 or 2 [-]")
    positive("height", height, "m")
    track = TrackMass(n_tracks=tracks)
    double = tracks == 2
    deck_width = 12.0 if double else 7.0
    if kind == "slab":
        return SlabSection(
            height=height,
            slab_width=7.0 if double else 6.0,
            deck_width=deck_width,
            track=track,
        )
    if kind == "beam":
        return BeamSection(
            height=height,
            n_beams=2 if double else 1,
            beam_width=None if double else 3.0,
            deck_width=deck_width,
            track=track,
        )
    return CompositeBoxSection(
        height=height,
        top_width=4.5 if double else 3.0,
        deck_width=deck_width,
        track=track,
    )


# --- private helpers -----------------------------------------------------------------------


@dataclass(frozen=True)
class _Band:
    """Horizontal band of constant width ``width`` [m] from ``z0`` to ``z1`` [m]."""

    width: float
    z0: float
    z1: float
    E: float
    density: float


def _properties(
    bands: Sequence[_Band],
    E_ref: float,
    height: float,
    track: TrackMass | None,
    text: str,
) -> SectionProperties:
    """Transformed-section properties of horizontal bands about their common centroid."""
    area = 0.0
    first_moment = 0.0
    mass_structure = 0.0
    for band in bands:
        a = (band.E / E_ref) * band.width * (band.z1 - band.z0)
        area += a
        first_moment += a * 0.5 * (band.z0 + band.z1)
        mass_structure += band.density * band.width * (band.z1 - band.z0)
    z_na = first_moment / area
    inertia = 0.0
    for band in bands:
        depth = band.z1 - band.z0
        weighted_width = (band.E / E_ref) * band.width
        offset = 0.5 * (band.z0 + band.z1) - z_na
        inertia += weighted_width * depth**3 / 12.0 + weighted_width * depth * offset**2
    mass_track = _track_mass(track)
    return SectionProperties(
        EI=E_ref * inertia,
        mass=mass_structure + mass_track,
        mass_structure=mass_structure,
        mass_track=mass_track,
        E=E_ref,
        I=inertia,
        A=area,
        height=height,
        neutral_axis=z_na,
        description=f"{text}; {_track_text(track)}",
    )


def _track_mass(track: TrackMass | None) -> float:
    """Track mass per length, 0 without track [kg/m]."""
    return 0.0 if track is None else track.mass


def _track_text(track: TrackMass | None) -> str:
    """Describe the track for the one-line description."""
    if track is None:
        return "no track"
    return f"track {track.n_tracks} × {track.mass_per_track:.1f} kg/m"
