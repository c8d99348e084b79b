"""Tests of solver.eurocode.en1990_a2 against eurocode-facts §5 and its Addendum."""

from __future__ import annotations

import numpy as np
import pytest

from solver.eurocode.en1990_a2 import (
    COMFORT_LEVELS,
    FIGURE_A2_3_DEFAULT,
    SPAN_FACTORS,
    FigureA23Curve,
    FigureA23Table,
    b_v,
    delta_limit_comfort,
    delta_limit_l600,
    gamma_deck,
    span_factor,
)
from solver.provenance import (
    DERIVED,
    UNVERIFIED_CRUDE,
    UNVERIFIED_RECOLLECTION,
    UNVERIFIED_SINGLE,
    Provenance,
)
from solver.units import kmh_to_ms

# =========================================================================== A2.4.4.2.1


@pytest.mark.parametrize(
    ("track", "gamma"),
    [
        ("ballasted", 3.5),
        ("Ballasted", 3.5),
        ("slab", 5.0),
        ("direct-fastened", 5.0),
        ("direct fastened", 5.0),
        ("DIRECT_FASTENED", 5.0),
    ],
)
def test_gamma_deck(track: str, gamma: float) -> None:
    """EN 1990 A2.4.4.2.1(4) via eurocode-facts §5.1: γ_bt = 3.5, γ_df = 5.0 m/s²."""
    assert gamma_deck(track) == gamma


def test_gamma_deck_unknown_and_override() -> None:
    """Unknown track types raise; the table can be overridden."""
    with pytest.raises(ValueError, match="track"):
        gamma_deck("embedded")
    assert gamma_deck("ballasted", {"ballasted": 3.0}) == 3.0


# =========================================================================== Table A2.9


@pytest.mark.parametrize(
    ("level", "value"),
    [
        ("very good", 1.0),
        ("Very_Good", 1.0),
        ("very-good", 1.0),
        ("good", 1.3),
        ("acceptable", 2.0),
    ],
)
def test_b_v_table_a2_9(level: str, value: float) -> None:
    """EN 1990 Table A2.9 via eurocode-facts §5.5 (VERIFIED)."""
    assert b_v(level) == value


def test_comfort_levels_data() -> None:
    """The comfort levels are visible data; unknown levels raise listing them."""
    assert dict(COMFORT_LEVELS) == {"very good": 1.0, "good": 1.3, "acceptable": 2.0}
    with pytest.raises(ValueError, match="acceptable"):
        b_v("excellent")


# =========================================================================== A2.4.4.2.3


def test_delta_limit_l600() -> None:
    """EN 1990 A2.4.4.2.3(1) via eurocode-facts §5.3: δ ≤ L/600."""
    assert delta_limit_l600(30.0) == pytest.approx(0.05, rel=1e-15)
    with pytest.raises(ValueError, match="L"):
        delta_limit_l600(0.0)


# =========================================================================== Figure A2.3

BACADRA_BREAKPOINTS = [
    (120.0, [(0, 800), (10, 800), (22, 900), (35, 600), (120, 600)]),
    (160.0, [(0, 900), (12, 900), (29, 1200), (63, 600), (120, 600)]),
    (200.0, [(0, 1000), (14, 1000), (37, 1550), (90, 600), (120, 600)]),
    (220.0, [(0, 1200), (17, 1200), (40, 1700), (102, 600), (120, 600)]),
]
BACADRA_CASES = [(v, L, y) for v, pts in BACADRA_BREAKPOINTS for L, y in pts]


@pytest.mark.parametrize(("v_kmh", "L", "l_over_delta"), BACADRA_CASES)
def test_figure_a2_3_bacadra_breakpoints(v_kmh: float, L: float, l_over_delta: float) -> None:
    """EN 1990 Figure A2.3 via eurocode-facts §5.6 (bacadra dz_comfort, 220 km/h 40 m typo 170
    fixed to 1700): every breakpoint reproduced exactly at the curve speed."""
    if L == 0:
        L = 1e-6  # lookups need L > 0; the first segment is flat
    reading = FIGURE_A2_3_DEFAULT.lookup(L, kmh_to_ms(v_kmh))
    assert reading.l_over_delta == pytest.approx(l_over_delta, rel=1e-12)  # float round-off
    assert not reading.provisional
    assert UNVERIFIED_CRUDE in reading.provenance


ADDENDUM_L = [5, 15, 20, 25, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120]
ADDENDUM = {
    250.0: [1422, 1422, 1446, 1534, 1623, 1802, 1823, 1632, 1441, 1305, 1127, 969, 791, 793],
    280.0: [1592, 1592, 1595, 1664, 1753, 1933, 2112, 1966, 1775, 1584, 1454, 1277, 1099, 943],
    300.0: [1706, 1706, 1706, 1751, 1840, 2019, 2198, 2188, 1997, 1806, 1672, 1495, 1317, 1163],
    350.0: [1990, 1990, 1990, 1993, 2058, 2237, 2416, 2595, 2552, 2361, 2170, 1979, 1862, 1685],
}
ADDENDUM_CASES = [
    (v, L, y) for v, ys in ADDENDUM.items() for L, y in zip(ADDENDUM_L, ys, strict=True)
]


@pytest.mark.parametrize(("v_kmh", "L", "l_over_delta"), ADDENDUM_CASES)
def test_figure_a2_3_placeholder_table(v_kmh: float, L: float, l_over_delta: float) -> None:
    """eurocode-facts Addendum DERIVED placeholder table for 250–350 km/h, reproduced exactly
    and flagged provisional."""
    reading = FIGURE_A2_3_DEFAULT.lookup(float(L), kmh_to_ms(v_kmh))
    assert reading.l_over_delta == l_over_delta
    assert reading.provisional
    assert DERIVED in reading.provenance


def test_figure_a2_3_curve_metadata() -> None:
    """Curve statuses: 120–220 km/h UNVERIFIED crude and not provisional; 250–350 km/h DERIVED
    and provisional; the 1700 typo fix is documented."""
    curves = FIGURE_A2_3_DEFAULT.curves
    np.testing.assert_allclose(
        FIGURE_A2_3_DEFAULT.speeds * 3.6, [120, 160, 200, 220, 250, 280, 300, 350], rtol=1e-14
    )
    for c in curves[:4]:
        assert c.provenance.status == UNVERIFIED_CRUDE
        assert not c.provisional
    for c in curves[4:]:
        assert c.provenance.status == DERIVED
        assert c.provisional
    assert "1700" in curves[3].provenance.note


def test_figure_a2_3_interpolation() -> None:
    """bacadra's scheme (eurocode-facts §5.6): linear in L on each curve, then linear in V."""
    t = FIGURE_A2_3_DEFAULT
    assert t.lookup(16.0, kmh_to_ms(120.0)).l_over_delta == pytest.approx(850.0)  # 10→22 m
    assert t.lookup(10.0, kmh_to_ms(140.0)).l_over_delta == pytest.approx(850.0)  # 800 | 900
    y160_22 = 900.0 + (22.0 - 12.0) / (29.0 - 12.0) * 300.0
    expected = 0.5 * (900.0 + y160_22)
    assert t.lookup(22.0, kmh_to_ms(140.0)).l_over_delta == pytest.approx(expected, rel=1e-12)
    # 235 km/h is halfway between the 220 km/h curve (1200 at 10 m) and 250 km/h (1422).
    r = t.lookup(10.0, kmh_to_ms(235.0))
    assert r.l_over_delta == pytest.approx(1311.0, rel=1e-12)
    assert r.provisional  # one of the two curves is provisional


def test_figure_a2_3_speed_and_span_range() -> None:
    """Below 120 km/h the lowest curve is used (documented ttbi choice); above 350 km/h and
    for L > 120 m (special analysis, eurocode-facts §5.6) ValueError."""
    t = FIGURE_A2_3_DEFAULT
    for L in (5.0, 22.0, 60.0):
        assert (
            t.lookup(L, kmh_to_ms(80.0)).l_over_delta == t.lookup(L, kmh_to_ms(120.0)).l_over_delta
        )
    with pytest.raises(ValueError, match="V"):
        t.lookup(20.0, kmh_to_ms(360.0))
    with pytest.raises(ValueError, match="special analysis"):
        t.lookup(120.5, kmh_to_ms(200.0))
    assert t.lookup(120.0, kmh_to_ms(200.0)).l_over_delta == 600.0
    assert t.lookup(2.0, kmh_to_ms(300.0)).l_over_delta == 1706.0  # first value held below 5 m


def test_figure_a2_3_table_validation() -> None:
    """Curves must be in increasing speed and reach L_max."""
    prov = Provenance(UNVERIFIED_SINGLE, "user")
    short = FigureA23Curve(
        kmh_to_ms(100.0), np.array([0.0, 50.0]), np.array([700.0, 600.0]), prov, False
    )
    with pytest.raises(ValueError, match="L_max"):
        FigureA23Table(curves=(short,))
    a = FigureA23Curve(
        kmh_to_ms(100.0), np.array([0.0, 120.0]), np.array([700.0, 600.0]), prov, False
    )
    with pytest.raises(ValueError, match="increasing"):
        FigureA23Table(curves=(a, a))
    with pytest.raises(ValueError, match="l_over_delta"):
        FigureA23Curve(1.0, np.array([0.0, 120.0]), np.array([0.0, 600.0]), prov, False)


# =========================================================================== span factor


@pytest.mark.parametrize(
    ("n_spans", "continuous", "k"),
    [(1, False, 0.7), (1, True, 0.7), (2, False, 0.7), (2, True, 0.7), (3, True, 0.9),
     (5, True, 0.9), (3, False, 1.0), (8, False, 1.0)],
)  # fmt: skip
def test_span_factor(n_spans: int, continuous: bool, k: float) -> None:
    """EN 1990 A2.4.4.3.2 via eurocode-facts §5.6: 0.7 one span / two SS / two continuous;
    0.9 continuous ≥ 3 (UNVERIFIED recollection); 1.0 for ≥ 3 SS spans."""
    assert span_factor(n_spans, continuous) == k


def test_span_factor_provenance_and_errors() -> None:
    """0.9 is marked recollection; n_spans must be a positive integer."""
    assert SPAN_FACTORS.provenance["continuous_three_plus"].status == UNVERIFIED_RECOLLECTION
    with pytest.raises(ValueError, match="n_spans"):
        span_factor(0, False)


# =========================================================================== A2.4.4.3.2


def test_delta_limit_comfort_formula() -> None:
    """eurocode-facts §5.6: L/δ = max(600, (L/δ)_fig · k_span / b_v), δ = L/(L/δ)."""
    d = delta_limit_comfort(40.0, kmh_to_ms(220.0), 3, False)  # 1700 · 1.0 / 1.0
    assert d.l_over_delta == pytest.approx(1700.0)
    assert d.delta_max == pytest.approx(40.0 / 1700.0)
    assert not d.provisional
    assert not d.floor_governs
    assert d.clause == "EN 1990 A2.4.4.3.2, Figure A2.3"
    d1 = delta_limit_comfort(40.0, kmh_to_ms(220.0), 1, False)  # single span: × 0.7
    assert d1.l_over_delta == pytest.approx(1700.0 * 0.7)
    assert d1.k_span == 0.7
    dc = delta_limit_comfort(40.0, kmh_to_ms(220.0), 4, True)  # continuous ≥ 3: × 0.9
    assert dc.l_over_delta == pytest.approx(1700.0 * 0.9)


@pytest.mark.parametrize(("level", "bv"), [("very good", 1.0), ("good", 1.3), ("acceptable", 2.0)])
def test_delta_limit_comfort_divides_by_b_v(level: str, bv: float) -> None:
    """eurocode-facts §5.6: for another comfort level divide the Figure A2.3 L/δ by b_v'; a
    lower comfort level allows a larger deflection."""
    d = delta_limit_comfort(40.0, kmh_to_ms(220.0), 3, False, b_v=b_v(level))
    assert d.l_over_delta == pytest.approx(1700.0 / bv)
    assert d.delta_max == pytest.approx(40.0 * bv / 1700.0)
    assert d.b_v == bv


def test_delta_limit_comfort_floor_600() -> None:
    """eurocode-facts §5.6: L/δ is never below 600."""
    d = delta_limit_comfort(50.0, kmh_to_ms(120.0), 1, False)  # 600 · 0.7 = 420 → 600
    assert d.l_over_delta == 600.0
    assert d.floor_governs
    assert d.delta_max == pytest.approx(50.0 / 600.0)
    d2 = delta_limit_comfort(10.0, kmh_to_ms(120.0), 3, False, b_v=2.0)  # 800/2 = 400 → 600
    assert d2.l_over_delta == 600.0


def test_delta_limit_comfort_provisional_and_errors() -> None:
    """Results from the placeholder curves are flagged provisional in the output."""
    d = delta_limit_comfort(20.0, kmh_to_ms(300.0), 3, False)
    assert d.provisional
    assert d.provenance.startswith("PROVISIONAL")
    assert d.l_over_delta == pytest.approx(1706.0)
    with pytest.raises(ValueError, match="special analysis"):
        delta_limit_comfort(130.0, kmh_to_ms(200.0), 1, False)
    with pytest.raises(ValueError, match="b_v"):
        delta_limit_comfort(20.0, kmh_to_ms(200.0), 1, False, b_v=0.0)


def test_delta_limit_comfort_user_table() -> None:
    """A user table (e.g. digitised from the standard) replaces the default."""
    prov = Provenance(UNVERIFIED_SINGLE, "user digitisation")
    curve = FigureA23Curve(
        kmh_to_ms(300.0), np.array([0.0, 150.0]), np.array([2000.0, 2000.0]), prov, False
    )
    table = FigureA23Table(curves=(curve,), L_max=150.0)
    d = delta_limit_comfort(130.0, kmh_to_ms(300.0), 3, False, table=table)
    assert d.l_over_delta == pytest.approx(2000.0)
    assert not d.provisional
    assert "user digitisation" in d.provenance
