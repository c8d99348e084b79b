"""Tests of solver.eurocode.en1990_a2 against eurocode-facts §5 and its Addendum 2."""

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
    UNVERIFIED_SINGLE,
    UNVERIFIED_SINGLE_DIGITISATION,
    UNVERIFIED_TWO_DIGITISATIONS,
    VERIFIED,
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

# eurocode-facts Addendum 2, A2-1: V [km/h], plateau, Lp [m], Ls [m], peak, L_end [m], end
A2_1 = [
    (120.0, 800, 10.2, 22.2, 889, 36.8, 600),
    (160.0, 900, 12.4, 29.5, 1196, 63.6, 600),
    (200.0, 1000, 14.7, 37.5, 1518, 90.0, 600),
    (220.0, 1100, 17.1, 41.1, 1662, 101.8, 600),
    (250.0, 1200, 19.6, 47.1, 1910, 120.0, 644),
    (280.0, 1300, 22.2, 52.4, 2119, 120.0, 954),
    (300.0, 1400, 24.6, 56.2, 2276, 120.0, 1173),
    (350.0, 1500, 27.2, 65.1, 2648, 120.0, 1695),
]
A2_1_CASES = [
    case
    for v, plateau, Lp, Ls, peak, L_end, end in A2_1
    for case in (
        (v, 1.0, plateau),
        (v, Lp, plateau),
        (v, 0.5 * (Lp + Ls), 0.5 * (plateau + peak)),
        (v, Ls, peak),
        (v, 0.5 * (Ls + L_end), 0.5 * (peak + end)),
        (v, L_end, end),
        (v, 120.0, end),
    )
]


@pytest.mark.parametrize(("v_kmh", "L", "l_over_delta"), A2_1_CASES)
def test_figure_a2_3_addendum_2_curves(v_kmh: float, L: float, l_over_delta: float) -> None:
    """EN 1990 Figure A2.3 as eurocode-facts Addendum 2, A2-1 tabulates it: plateau up to Lp,
    straight rise to the peak at Ls, straight fall to the end value (600 from L600 on for
    120–220 km/h; the value at 120 m for 250–350 km/h), read at the curve speed."""
    reading = FIGURE_A2_3_DEFAULT.lookup(L, kmh_to_ms(v_kmh))
    assert reading.l_over_delta == pytest.approx(l_over_delta, rel=1e-12)  # float round-off
    assert not reading.provisional


# eurocode-facts §5.6: the bacadra digitisation, independent of A2-1
BACADRA_BREAKPOINTS = {
    120.0: ([0, 10, 22, 35, 120], [800, 800, 900, 600, 600]),
    160.0: ([0, 12, 29, 63, 120], [900, 900, 1200, 600, 600]),
    200.0: ([0, 14, 37, 90, 120], [1000, 1000, 1550, 600, 600]),
}


@pytest.mark.parametrize("v_kmh", sorted(BACADRA_BREAKPOINTS))
def test_figure_a2_3_agrees_with_the_second_digitisation(v_kmh: float) -> None:
    """The 120–200 km/h curves against the independent bacadra digitisation (eurocode-facts
    §5.6, both read linearly): within 3 % at every span from 5 to 120 m, as Addendum 2 says,
    except where the 120 km/h curve reaches 600 (bacadra at 35 m, A2-1 at 36.8 m): up to
    6 % between 30.6 and 35.8 m, the exception the curve's provenance states."""
    L = np.arange(5.0, 120.0 + 1e-9, 0.1)
    ours = np.array([FIGURE_A2_3_DEFAULT.lookup(x, kmh_to_ms(v_kmh)).l_over_delta for x in L])
    other = np.interp(L, *BACADRA_BREAKPOINTS[v_kmh])
    diff = np.abs(ours / other - 1.0)
    if v_kmh == 120.0:
        window = (L > 30.5) & (L < 35.9)
        assert diff[window].max() < 0.06
        diff = diff[~window]
        assert "30.6–35.8 m" in FIGURE_A2_3_DEFAULT.curves[0].provenance.note
    assert diff.max() <= 0.03


def test_figure_a2_3_curve_metadata() -> None:
    """Curve statuses of eurocode-facts Addendum 2: 120–200 km/h two independent
    digitisations agree within 3 %; 220–350 km/h single digitisation ±2 %; none provisional;
    the 220 km/h plateau (1100, bacadra 1200) is documented."""
    curves = FIGURE_A2_3_DEFAULT.curves
    np.testing.assert_allclose(
        FIGURE_A2_3_DEFAULT.speeds * 3.6, [120, 160, 200, 220, 250, 280, 300, 350], rtol=1e-14
    )
    for c in curves[:3]:
        assert c.provenance.status == UNVERIFIED_TWO_DIGITISATIONS
        assert "bacadra" in c.provenance.note
    for c in curves[3:]:
        assert c.provenance.status == UNVERIFIED_SINGLE_DIGITISATION
    assert not any(c.provisional for c in curves)
    assert "1200" in curves[3].provenance.note
    assert "Addendum 2" in curves[0].provenance.source


def test_figure_a2_3_interpolation() -> None:
    """eurocode-facts A2-1: linear in L on each curve, then linear in V between the curves."""
    t = FIGURE_A2_3_DEFAULT
    rise_120 = 800.0 + (16.0 - 10.2) / (22.2 - 10.2) * 89.0
    assert t.lookup(16.0, kmh_to_ms(120.0)).l_over_delta == pytest.approx(rise_120, rel=1e-12)
    assert t.lookup(10.0, kmh_to_ms(140.0)).l_over_delta == pytest.approx(850.0)  # 800 | 900
    y120_22 = 800.0 + (22.0 - 10.2) / (22.2 - 10.2) * 89.0
    y160_22 = 900.0 + (22.0 - 12.4) / (29.5 - 12.4) * 296.0
    expected = 0.5 * (y120_22 + y160_22)
    assert t.lookup(22.0, kmh_to_ms(140.0)).l_over_delta == pytest.approx(expected, rel=1e-12)
    # 235 km/h is halfway between the 220 km/h curve (1100 at 10 m) and 250 km/h (1200).
    r = t.lookup(10.0, kmh_to_ms(235.0))
    assert r.l_over_delta == pytest.approx(1150.0, rel=1e-12)
    assert not r.provisional


def test_figure_a2_3_speed_and_span_range() -> None:
    """eurocode-facts A2-1: below 120 km/h the 120 km/h curve is used; above 350 km/h and for
    L > 120 m the figure does not apply, a special study is required (A2.4.4.3.2(6))."""
    t = FIGURE_A2_3_DEFAULT
    for L in (5.0, 22.0, 60.0):
        assert (
            t.lookup(L, kmh_to_ms(80.0)).l_over_delta == t.lookup(L, kmh_to_ms(120.0)).l_over_delta
        )
    with pytest.raises(ValueError, match=r"V = .*special study.*A2\.4\.4\.3\.2\(6\)"):
        t.lookup(20.0, kmh_to_ms(360.0))
    with pytest.raises(ValueError, match=r"L = .*special study.*A2\.4\.4\.3\.2\(6\)"):
        t.lookup(120.5, kmh_to_ms(200.0))
    assert t.lookup(120.0, kmh_to_ms(200.0)).l_over_delta == 600.0
    assert t.lookup(120.0, kmh_to_ms(350.0)).l_over_delta == 1695.0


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
    """EN 1990 A2.4.4.3.2(5) via eurocode-facts §5.6 and Addendum 2, A2-2: 0.7 one span / two
    SS / two continuous; 0.9 continuous ≥ 3; 1.0 for ≥ 3 SS spans."""
    assert span_factor(n_spans, continuous) == k


def test_span_factor_provenance_and_errors() -> None:
    """eurocode-facts A2-2: the rule is A2.4.4.3.2(5); 0.7 and 1.0 have two sources (bacadra
    and the French module), 0.9 one (bacadra uses 0.7); n_spans must be a positive integer."""
    prov = SPAN_FACTORS.provenance
    assert prov["continuous_three_plus"].status == UNVERIFIED_SINGLE
    assert prov["one_or_two"].status == VERIFIED
    assert prov["simply_supported_three_plus"].status == VERIFIED
    assert {p.clause for p in prov.values()} == {"EN 1990 A2.4.4.3.2(5)"}
    with pytest.raises(ValueError, match="n_spans"):
        span_factor(0, False)


# =========================================================================== A2.4.4.3.2


def test_delta_limit_comfort_formula() -> None:
    """eurocode-facts A2-2: L/δ = max(k · (L/δ)_fig / b_v, 600), δ = L/(L/δ); 220 km/h peak
    1662 at 41.1 m (A2-1)."""
    d = delta_limit_comfort(41.1, kmh_to_ms(220.0), 3, False)  # 1662 · 1.0 / 1.0
    assert d.l_over_delta == pytest.approx(1662.0)
    assert d.delta_max == pytest.approx(41.1 / 1662.0)
    assert not d.provisional
    assert not d.floor_governs
    assert "floor" not in d.note
    assert d.clause == "EN 1990 A2.4.4.3.2, Figure A2.3"
    d1 = delta_limit_comfort(41.1, kmh_to_ms(220.0), 1, False)  # single span: × 0.7
    assert d1.l_over_delta == pytest.approx(1662.0 * 0.7)
    assert d1.k_span == 0.7
    dc = delta_limit_comfort(41.1, kmh_to_ms(220.0), 4, True)  # continuous ≥ 3: × 0.9
    assert dc.l_over_delta == pytest.approx(1662.0 * 0.9)


@pytest.mark.parametrize(("level", "bv"), [("very good", 1.0), ("good", 1.3), ("acceptable", 2.0)])
def test_delta_limit_comfort_divides_by_b_v(level: str, bv: float) -> None:
    """eurocode-facts §5.6 and A2-2: for another comfort level divide the Figure A2.3 L/δ by
    b_v'; a lower comfort level allows a larger deflection."""
    d = delta_limit_comfort(41.1, kmh_to_ms(220.0), 3, False, b_v=b_v(level))
    assert d.l_over_delta == pytest.approx(1662.0 / bv)
    assert d.delta_max == pytest.approx(41.1 * bv / 1662.0)
    assert d.b_v == bv


def test_delta_limit_comfort_floor_600() -> None:
    """eurocode-facts A2-2: L/δ is never below 600, and k and b_v are not applied to the 600:
    when they bring the value below it, 600 is kept and the result says so."""
    d = delta_limit_comfort(50.0, kmh_to_ms(120.0), 1, False)  # 600 · 0.7 = 420 → 600
    assert d.l_over_delta == 600.0
    assert d.floor_governs
    assert d.scaled == pytest.approx(420.0)
    assert d.delta_max == pytest.approx(50.0 / 600.0)
    assert "floor L/δ = 600 governs" in d.note
    d2 = delta_limit_comfort(10.0, kmh_to_ms(120.0), 3, False, b_v=2.0)  # 800/2 = 400 → 600
    assert d2.l_over_delta == 600.0
    assert d2.floor_governs
    # 250 km/h at 120 m: 644 × 0.9 = 579.6 → 600, while 644 alone stays above the floor
    d3 = delta_limit_comfort(120.0, kmh_to_ms(250.0), 3, True)
    assert d3.l_over_delta == 600.0 and d3.floor_governs
    d4 = delta_limit_comfort(120.0, kmh_to_ms(250.0), 3, False)
    assert d4.l_over_delta == pytest.approx(644.0) and not d4.floor_governs


def test_delta_limit_comfort_provisional_and_errors() -> None:
    """The default curves are not provisional (eurocode-facts Addendum 2 replaced the
    placeholder); a user curve marked provisional labels the result; outside the figure
    (L > 120 m) a special study is required (A2.4.4.3.2(6))."""
    d = delta_limit_comfort(24.6, kmh_to_ms(300.0), 3, False)
    assert not d.provisional
    assert not d.provenance.startswith("PROVISIONAL")
    assert d.l_over_delta == pytest.approx(1400.0)
    prov = Provenance(UNVERIFIED_SINGLE, "user sketch")
    sketch = FigureA23Curve(
        kmh_to_ms(300.0), np.array([0.0, 120.0]), np.array([1500.0, 1500.0]), prov, True
    )
    dp = delta_limit_comfort(20.0, kmh_to_ms(300.0), 3, False, table=FigureA23Table((sketch,)))
    assert dp.provisional
    assert dp.provenance.startswith("PROVISIONAL")
    with pytest.raises(ValueError, match="special study"):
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


@pytest.mark.parametrize("L", [4.0, 12.5, 20.0, 33.3, 80.0, 120.0])
def test_figure_values_for_many_speeds_equal_one_lookup_each(L: float) -> None:
    """The array reading of Figure A2.3 that the dynamic comfort check uses gives, at every
    speed, what :meth:`FigureA23Table.lookup` gives for that speed alone, to the last bit:
    below the lowest curve, on a curve's speed, between curves and on the highest one."""
    table = FIGURE_A2_3_DEFAULT
    curves = table.speeds
    speeds = np.concatenate(
        (np.linspace(10.0, float(curves.max()), 157), curves, [curves[0] * 0.5])
    )
    got = table.l_over_delta_at(L, speeds)
    want = np.array([table.lookup(L, float(v)).l_over_delta for v in speeds])
    assert np.array_equal(got, want)
