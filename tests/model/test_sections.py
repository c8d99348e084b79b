"""Tests of :mod:`solver.model.sections`: geometry → EI and mass per length (incl. track)."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence

import numpy as np
import pytest

from solver.model.sections import (
    BALLASTED_TRACK_MASS_PER_TRACK,
    CONCRETE_DENSITY,
    CONCRETE_E,
    SLAB_TRACK_MASS_PER_TRACK,
    STEEL_DENSITY,
    STEEL_E,
    BeamSection,
    CompositeBoxSection,
    DirectSection,
    SlabSection,
    TrackMass,
    report_section,
)

# Same formula evaluated in a different order: only floating-point rounding differs.
ROUNDING = 1e-12
# Gross-minus-voids and moments about a far axis subtract large numbers (I_base − A z̄²):
# a few digits of cancellation on top of rounding.
CANCELLATION = 1e-10

Point = tuple[float, float]


def polygon_moments(vertices: Sequence[Point]) -> tuple[float, float, float]:
    """Area, first and second moment about z = 0 of a simple polygon (Green's theorem).

    Counter-clockwise vertices (x, z): A = ½ Σ c_i, S = ⅙ Σ c_i (z_i + z_j),
    I = 1/12 Σ c_i (z_i² + z_i z_j + z_j²) with c_i = x_i z_j − x_j z_i.
    """
    area = first = second = 0.0
    for (x_i, z_i), (x_j, z_j) in zip(vertices, [*vertices[1:], vertices[0]], strict=True):
        c = x_i * z_j - x_j * z_i
        area += c / 2.0
        first += c * (z_i + z_j) / 6.0
        second += c * (z_i * z_i + z_i * z_j + z_j * z_j) / 12.0
    return area, first, second


def rectangle(x0: float, x1: float, z0: float, z1: float) -> list[Point]:
    """Counter-clockwise corners of an axis-parallel rectangle [m]."""
    return [(x0, z0), (x1, z0), (x1, z1), (x0, z1)]


# --- track masses ------------------------------------------------------------------------


def test_slab_track_mass_from_table_2_2() -> None:
    """Report Table 2.2: A_r ρ_r + A_s ρ_s = 15.38e-3·7850 + 0.96·2400 (hand calculation)."""
    assert pytest.approx(120.733 + 2304.0, rel=ROUNDING) == SLAB_TRACK_MASS_PER_TRACK


def test_ballasted_track_mass_is_the_documented_assumption() -> None:
    """Assumed: 4.5 m × 0.6 m × 1800 kg/m³ + 300 kg / 0.6 m + 120.733 kg/m (hand)."""
    assert pytest.approx(4860.0 + 500.0 + 120.733, rel=ROUNDING) == BALLASTED_TRACK_MASS_PER_TRACK


def test_track_mass_total() -> None:
    """TrackMass.mass = n_tracks × mass_per_track (definition)."""
    assert TrackMass(mass_per_track=3000.0, n_tracks=2).mass == 6000.0
    assert TrackMass().mass == SLAB_TRACK_MASS_PER_TRACK


def test_direct_section_adds_track_on_top() -> None:
    """DirectSection: mass = given mass + track mass; EI passes through (definition)."""
    bare = DirectSection(EI=5.0e10, mass=15000.0).properties()
    assert bare.EI == 5.0e10
    assert bare.mass == 15000.0
    assert bare.mass_track == 0.0
    with_track = DirectSection(EI=5.0e10, mass=15000.0, track=TrackMass(n_tracks=2)).properties()
    assert with_track.mass_structure == 15000.0
    assert with_track.mass == pytest.approx(15000.0 + 2 * SLAB_TRACK_MASS_PER_TRACK, rel=ROUNDING)
    assert with_track.I is None


# --- slab --------------------------------------------------------------------------------


@pytest.mark.parametrize("height", [0.4, 0.8, 1.0, 1.7])
def test_plain_slab_is_a_rectangle(height: float) -> None:
    """No cantilevers: I = b h³/12, A = b h, centroid h/2, m = ρ b h (closed form)."""
    b = 7.0
    props = SlabSection(height=height, slab_width=b, deck_width=b, track=None).properties()
    assert pytest.approx(b * height**3 / 12.0, rel=ROUNDING) == props.I
    assert pytest.approx(b * height, rel=ROUNDING) == props.A
    assert props.neutral_axis == pytest.approx(height / 2.0, rel=ROUNDING)
    assert pytest.approx(CONCRETE_E * b * height**3 / 12.0, rel=ROUNDING) == props.EI
    assert props.mass == pytest.approx(CONCRETE_DENSITY * b * height, rel=ROUNDING)
    assert props.mass_track == 0.0


@pytest.mark.parametrize(("tracks", "b", "B"), [(2, 7.0, 12.0), (1, 6.0, 7.0)])
def test_slab_with_cantilevers_gross_minus_voids(tracks: int, b: float, B: float) -> None:
    """Full-width B × h rectangle minus the two voids under the cantilevers, moments about
    the soffit then shifted to the centroid (a different decomposition, hand calculation)."""
    h, t = 1.0, 0.3
    void_w, void_d = B - b, h - t  # both voids together
    area = B * h - void_w * void_d
    first = B * h**2 / 2.0 - void_w * void_d**2 / 2.0
    second_base = B * h**3 / 3.0 - void_w * void_d**3 / 3.0
    z_bar = first / area
    inertia = second_base - area * z_bar**2
    props = report_section("slab", h, tracks).properties()
    assert props.neutral_axis == pytest.approx(z_bar, rel=ROUNDING)
    assert pytest.approx(inertia, rel=CANCELLATION) == props.I
    assert props.mass_structure == pytest.approx(CONCRETE_DENSITY * area, rel=ROUNDING)
    assert props.mass == pytest.approx(
        CONCRETE_DENSITY * area + tracks * SLAB_TRACK_MASS_PER_TRACK, rel=ROUNDING
    )


def test_report_slab_double_track_1m_hand_numbers() -> None:
    """Slab 7 m × 1.0 m + cantilevers 5 m × 0.3 m, hand calculation:
    A = 8.5 m², z̄ = (7·0.5 + 1.5·0.85)/8.5 = 0.561765 m,
    I = 7/12 + 7·0.061765² + 5·0.3³/12 + 1.5·0.288235² = 0.745907 m⁴,
    m = 8.5·2500 + 2·2424.733 = 26099.466 kg/m."""
    props = report_section("slab", 1.0, 2).properties()
    assert pytest.approx(8.5, rel=ROUNDING) == props.A
    assert props.neutral_axis == pytest.approx(0.561765, rel=1e-6)  # hand value, 6 digits
    assert pytest.approx(0.745907, rel=1e-6) == props.I  # hand value, 6 digits
    assert props.mass == pytest.approx(26099.466, rel=ROUNDING)


# --- beam --------------------------------------------------------------------------------


def test_report_beam_double_track_hand_numbers() -> None:
    """Π section h = 1.5 m: deck 12 × 0.3 m, two webs 0.75 × 1.2 m (hand calculation):
    A = 3.6 + 1.8 = 5.4 m², z̄ = (3.6·1.35 + 1.8·0.6)/5.4 = 1.1 m,
    I = 12·0.3³/12 + 3.6·0.25² + 1.5·1.2³/12 + 1.8·0.5² = 0.918 m⁴,
    EI = 34e9·0.918 = 31.212e9 N m², m = 5.4·2500 + 2·2424.733 = 18349.466 kg/m."""
    props = report_section("beam", 1.5, 2).properties()
    assert pytest.approx(5.4, rel=ROUNDING) == props.A
    assert props.neutral_axis == pytest.approx(1.1, rel=ROUNDING)
    assert pytest.approx(0.918, rel=ROUNDING) == props.I
    assert pytest.approx(31.212e9, rel=ROUNDING) == props.EI
    assert props.mass == pytest.approx(18349.466, rel=ROUNDING)
    assert props.height == 1.5


@pytest.mark.parametrize(("tracks", "h"), [(1, 1.5), (1, 2.4), (2, 0.9), (2, 3.0)])
def test_beam_t_section_gross_minus_voids(tracks: int, h: float) -> None:
    """T/Π section as the B × h rectangle minus the void beside the beams, moments about
    the soffit (parallel-axis hand calculation with a different decomposition)."""
    section = report_section("beam", h, tracks)
    assert isinstance(section, BeamSection)
    B, t = section.deck_width, section.deck_thickness
    webs = section.n_beams * (h / 2.0 if tracks == 2 else 3.0)
    void_w, void_d = B - webs, h - t
    area = B * h - void_w * void_d
    z_bar = (B * h**2 / 2.0 - void_w * void_d**2 / 2.0) / area
    inertia = B * h**3 / 3.0 - void_w * void_d**3 / 3.0 - area * z_bar**2
    props = section.properties()
    assert props.neutral_axis == pytest.approx(z_bar, rel=ROUNDING)
    assert pytest.approx(inertia, rel=CANCELLATION) == props.I
    assert props.mass == pytest.approx(
        CONCRETE_DENSITY * area + tracks * SLAB_TRACK_MASS_PER_TRACK, rel=ROUNDING
    )


def test_beam_width_follows_height_under_replace() -> None:
    """Report double-track rule b_beam = h/2 is kept when the height is replaced."""
    section = report_section("beam", 1.0, 2)
    assert isinstance(section, BeamSection)
    taller = dataclasses.replace(section, height=2.0)
    assert taller.web_width == 1.0


# --- composite ---------------------------------------------------------------------------


def composite_by_polygons(section: CompositeBoxSection) -> tuple[float, float, float, float]:
    """Second method: draw every plate as a polygon in (x, z), web corners from the
    inclined centrelines, and integrate with Green's theorem; the deck is transformed to
    steel by 1/n. Returns ideal area [m²], centroid [m], ideal I [m⁴], steel area [m²]."""
    h = section.height
    t_top, t_bot = section.top_flange_thickness, section.bottom_flange_thickness
    xb, xt = section.bottom_flange_width / 2.0, section.top_width / 2.0
    z0, z1 = t_bot, h - t_top
    # horizontal half-width of an inclined web, cut by the flanges: (t_w / 2) / sin θ
    half = section.web_thickness / 2.0 * math.hypot(z1 - z0, xt - xb) / (z1 - z0)
    right_web = [(xb - half, z0), (xb + half, z0), (xt + half, z1), (xt - half, z1)]
    left_web = [(-x, z) for x, z in reversed(right_web)]
    steel = [
        rectangle(-xb, xb, 0.0, t_bot),
        right_web,
        left_web,
        rectangle(xt - section.top_flange_width / 2, xt + section.top_flange_width / 2, z1, h),
        rectangle(-xt - section.top_flange_width / 2, -xt + section.top_flange_width / 2, z1, h),
    ]
    deck = rectangle(-section.deck_width / 2, section.deck_width / 2, h, h + section.deck_thickness)
    ratio = section.E_concrete / section.E_steel  # 1/n
    area = first = second = 0.0
    for polygon, weight in [(p, 1.0) for p in steel] + [(deck, ratio)]:
        a, s, i = polygon_moments(polygon)
        area, first, second = area + weight * a, first + weight * s, second + weight * i
    z_bar = first / area
    inertia = second - area * z_bar**2
    steel_area = sum(polygon_moments(p)[0] for p in steel)
    return area, z_bar, inertia, steel_area


@pytest.mark.parametrize(("tracks", "h"), [(2, 2.0), (2, 3.5), (1, 1.2), (1, 2.0)])
def test_composite_box_against_polygons(tracks: int, h: float) -> None:
    """Transformed section (n = Es/Ec) vs. an independent polygon integration (second
    method), and mass = ρs A_steel + ρc A_deck + track (hand)."""
    section = report_section("composite", h, tracks)
    assert isinstance(section, CompositeBoxSection)
    area, z_bar, inertia, steel_area = composite_by_polygons(section)
    props = section.properties()
    assert pytest.approx(area, rel=ROUNDING) == props.A
    assert props.neutral_axis == pytest.approx(z_bar, rel=ROUNDING)
    assert pytest.approx(inertia, rel=CANCELLATION) == props.I
    assert props.E == STEEL_E
    assert pytest.approx(STEEL_E * inertia, rel=CANCELLATION) == props.EI
    deck_area = section.deck_width * section.deck_thickness
    expected_mass = STEEL_DENSITY * steel_area + CONCRETE_DENSITY * deck_area
    assert props.mass_structure == pytest.approx(expected_mass, rel=ROUNDING)
    assert props.mass == pytest.approx(
        expected_mass + tracks * SLAB_TRACK_MASS_PER_TRACK, rel=ROUNDING
    )
    assert props.height == pytest.approx(h + 0.3, rel=ROUNDING)


def test_composite_rectangular_box_hand_numbers() -> None:
    """Vertical webs (w_top = b_bot = 2.5 m), h_box = 1.0 m, deck 4 m × 0.2 m, n = 10;
    hand calculation, z from the soffit:
    bottom 2.5·0.05 = 0.125 m² at 0.025; webs 2·0.03·0.9 = 0.054 m² at 0.5;
    top flanges 2·0.5·0.05 = 0.05 m² at 0.975; deck 0.8/10 = 0.08 m² at 1.1.
    A = 0.309 m², S = 0.003125 + 0.027 + 0.04875 + 0.088 = 0.166875 m³, z̄ = 0.540049 m,
    I_own = 2.5·0.05³/12 + 0.06·0.9³/12 + 1.0·0.05³/12 + 0.4·0.2³/12 = 0.00394813 m⁴,
    Σ A z² = 0.000078125 + 0.0135 + 0.04753125 + 0.0968 = 0.157909375 m⁴,
    A z̄² = S²/A = 0.0901206 m⁴, I = 0.00394813 + 0.157909375 − 0.0901206 = 0.0717369 m⁴."""
    section = CompositeBoxSection(
        height=1.0,
        top_flange_width=0.5,
        bottom_flange_width=2.5,
        top_width=2.5,
        deck_width=4.0,
        deck_thickness=0.2,
        E_concrete=21.0e9,
        track=None,
    )
    props = section.properties()
    assert pytest.approx(0.309, rel=ROUNDING) == props.A
    assert props.neutral_axis == pytest.approx(0.166875 / 0.309, rel=ROUNDING)
    assert pytest.approx(0.0717369, rel=1e-6) == props.I  # hand value, 6 digits
    steel_mass = STEEL_DENSITY * (0.125 + 0.054 + 0.05)
    assert props.mass == pytest.approx(steel_mass + CONCRETE_DENSITY * 0.8, rel=ROUNDING)


def test_composite_homogeneous_when_moduli_equal() -> None:
    """With E_concrete = E_steel the transformed area equals the gross area (definition)."""
    section = CompositeBoxSection(height=2.0, E_concrete=STEEL_E, track=None)
    _, _, _, steel_area = composite_by_polygons(section)
    gross = steel_area + section.deck_width * section.deck_thickness
    assert pytest.approx(gross, rel=ROUNDING) == section.properties().A


# --- invariants and factory --------------------------------------------------------------


@pytest.mark.parametrize("kind", ["slab", "beam", "composite"])
@pytest.mark.parametrize("tracks", [1, 2])
def test_stiffness_and_mass_increase_with_height(kind: str, tracks: int) -> None:
    """EI strictly and mass non-strictly increase with the section height (invariant)."""
    heights = np.linspace(0.5, 4.0, 36)
    props = [report_section(kind, float(h), tracks).properties() for h in heights]
    assert np.all(np.diff([p.EI for p in props]) > 0.0)
    assert np.all(np.diff([p.mass for p in props]) >= 0.0)


def test_report_section_defaults() -> None:
    """report_section reproduces report Figure 3.1 / Table 3.1 dimensions."""
    slab2, slab1 = report_section("slab", 1.0, 2), report_section("slab", 1.0, 1)
    assert isinstance(slab2, SlabSection)
    assert isinstance(slab1, SlabSection)
    assert (slab2.slab_width, slab2.deck_width, slab2.edge_thickness) == (7.0, 12.0, 0.3)
    assert (slab1.slab_width, slab1.deck_width) == (6.0, 7.0)
    beam2, beam1 = report_section("beam", 2.0, 2), report_section("beam", 2.0, 1)
    assert isinstance(beam2, BeamSection)
    assert isinstance(beam1, BeamSection)
    assert (beam2.n_beams, beam2.web_width, beam2.deck_width) == (2, 1.0, 12.0)
    assert (beam1.n_beams, beam1.web_width, beam1.deck_width) == (1, 3.0, 7.0)
    box2, box1 = report_section("composite", 2.0, 2), report_section("composite", 2.0, 1)
    assert isinstance(box2, CompositeBoxSection)
    assert isinstance(box1, CompositeBoxSection)
    plates = (box2.top_flange_thickness, box2.bottom_flange_thickness, box2.web_thickness)
    assert plates == (0.05, 0.05, 0.03)
    assert (box2.top_flange_width, box2.bottom_flange_width) == (1.2, 2.5)
    assert (box2.top_width, box2.deck_width) == (4.5, 12.0)
    assert (box1.top_width, box1.deck_width) == (3.0, 7.0)
    for section in (slab2, slab1, beam2, beam1, box2, box1):
        assert section.track is not None
    assert slab2.E == CONCRETE_E == 34.0e9
    assert box2.E_concrete == CONCRETE_E
    assert slab2.track == TrackMass(n_tracks=2)
    assert slab1.track == TrackMass(n_tracks=1)


def test_properties_is_pure_and_inputs_frozen() -> None:
    """properties() returns equal results on repeated calls; inputs are immutable."""
    section = report_section("composite", 2.0, 2)
    assert section.properties() == section.properties()
    with pytest.raises(dataclasses.FrozenInstanceError):
        section.height = 3.0  # type: ignore[misc]


# --- validation --------------------------------------------------------------------------

INVALID: list[tuple[str, Callable[[], object]]] = [
    ("height", lambda: SlabSection(height=-1.0)),
    ("height", lambda: SlabSection(height=0.2)),  # thinner than the 0.3 m cantilevers
    ("deck_width", lambda: SlabSection(height=1.0, deck_width=5.0)),
    ("density", lambda: SlabSection(height=1.0, density=-2500.0)),
    ("E", lambda: SlabSection(height=1.0, E=0.0)),
    ("height", lambda: BeamSection(height=0.3)),  # not deeper than the deck plate
    ("n_beams", lambda: BeamSection(height=1.0, n_beams=0)),
    ("beam_width", lambda: BeamSection(height=1.0, n_beams=5, beam_width=3.0)),
    ("height", lambda: CompositeBoxSection(height=0.08)),
    ("web_thickness", lambda: CompositeBoxSection(height=2.0, web_thickness=-0.03)),
    ("top_width", lambda: CompositeBoxSection(height=2.0, top_width=1.0)),
    ("deck_width", lambda: CompositeBoxSection(height=2.0, deck_width=4.0)),
    ("EI", lambda: DirectSection(EI=-1.0, mass=1000.0)),
    ("mass", lambda: DirectSection(EI=1.0e9, mass=math.nan)),
    ("n_tracks", lambda: TrackMass(n_tracks=0)),
    ("n_tracks", lambda: TrackMass(n_tracks=1.5)),  # type: ignore[arg-type]
    ("mass_per_track", lambda: TrackMass(mass_per_track=-10.0)),
    ("kind", lambda: report_section("box", 1.0, 2)),
    ("tracks", lambda: report_section("slab", 1.0, 3)),
    ("height", lambda: report_section("beam", -1.5, 2)),
]


@pytest.mark.parametrize(("field", "build"), INVALID)
def test_invalid_input_names_the_field(field: str, build: Callable[[], object]) -> None:
    """Every invalid input raises ValueError whose message starts with the field name."""
    with pytest.raises(ValueError, match=rf"^{field} = ") as info:
        build()
    assert "expected" in str(info.value)
