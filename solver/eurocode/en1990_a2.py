"""EN 1990 Annex A2 (A2.4.4), serviceability limits of railway bridges: one function per clause.

Everything is SI: lengths and deflections in m, speeds in m/s, accelerations in m/s².

The values of the standard are module-level data objects with a
:class:`~solver.provenance.Provenance`; each function takes its table as an
argument so a user can replace values that are not VERIFIED (see ``docs/eurocode-data.md``).
Sources and statuses are those of ``eurocode-facts.md`` §5 and its Addendum 2.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
import numpy.typing as npt

from solver._validate import positive, readonly_vector
from solver.provenance import (
    UNVERIFIED_SINGLE,
    UNVERIFIED_SINGLE_DIGITISATION,
    UNVERIFIED_TWO_DIGITISATIONS,
    VERIFIED,
    Provenance,
)
from solver.units import kmh_to_ms

__all__ = [
    "CLAUSE_COMFORT",
    "CLAUSE_FIGURE_A2_3_RANGE",
    "CLAUSE_SPAN_FACTOR",
    "COMFORT_LEVELS",
    "COMFORT_LEVELS_PROVENANCE",
    "FIGURE_A2_3_DEFAULT",
    "FIGURE_A2_3_RULES",
    "FIGURE_A2_3_SHAPES",
    "FIGURE_A2_3_SOURCE",
    "GAMMA_DECK",
    "GAMMA_DECK_PROVENANCE",
    "L600_PROVENANCE",
    "SPAN_FACTORS",
    "DeflectionLimit",
    "FigureA23Curve",
    "FigureA23Reading",
    "FigureA23Shape",
    "FigureA23Table",
    "SpanFactors",
    "b_v",
    "delta_limit_comfort",
    "delta_limit_l600",
    "gamma_deck",
    "span_factor",
]

FloatArray = npt.NDArray[np.float64]

CLAUSE_COMFORT = "EN 1990 A2.4.4.3.2, Figure A2.3"
CLAUSE_SPAN_FACTOR = "EN 1990 A2.4.4.3.2(5)"
"""The span factors 0.7 / 0.9 / 1.0 on the Figure A2.3 values (eurocode-facts A2-2)."""
CLAUSE_FIGURE_A2_3_RANGE = "EN 1990 A2.4.4.3.2(6)"
"""Figure A2.3 covers spans up to 120 m; beyond, a special study (eurocode-facts A2-1, A2-2)."""


def _normalise(name: object, sep: str) -> str | None:
    """Lower case, with runs of spaces, hyphens and underscores replaced by ``sep``."""
    if not isinstance(name, str):
        return None
    return sep.join(name.lower().replace("_", " ").replace("-", " ").split())


# =========================================================================== A2.4.4.2.1

GAMMA_DECK: Mapping[str, float] = MappingProxyType(
    {"ballasted": 3.5, "slab": 5.0, "direct-fastened": 5.0}
)
"""Peak deck acceleration limits [m/s²] by track type (EN 1990 A2.4.4.2.1(4)); VERIFIED (the
Belgian notes and the French module of eurocode-facts A2-6)."""

GAMMA_DECK_PROVENANCE = Provenance(
    status=VERIFIED,
    source=(
        "eurocode-facts §5.1: Belgian NBN EN 1990 ANB:2021 knowledge-base notes "
        "('valeurs recommandées de l'EN … normatives'), two notes of one knowledge base; "
        "Addendum 2, A2-6: French railway-bridge checking module"
    ),
    clause="EN 1990 A2.4.4.2.1(4)",
)


def gamma_deck(track: str, table: Mapping[str, float] = GAMMA_DECK) -> float:
    """Maximum peak deck acceleration γ (EN 1990 A2.4.4.2.1(4)).

    γ_bt = 3.5 m/s² for ballasted track, γ_df = 5.0 m/s² for direct-fastened (slab) track
    (VERIFIED: two source families).

    Parameters
    ----------
    track : str
        ``"ballasted"``, ``"slab"`` or ``"direct-fastened"`` (case-insensitive; spaces or
        underscores may replace the hyphen).
    table : Mapping[str, float], optional
        Track type → limit [m/s²]; default :data:`GAMMA_DECK`.

    Returns
    -------
    float
        γ [m/s²].
    """
    key = _normalise(track, "-")
    if key is None or key not in table:
        raise ValueError(f"track = {track!r}: expected one of {sorted(table)}")
    return float(table[key])


# =========================================================================== A2.4.4.3.1

COMFORT_LEVELS: Mapping[str, float] = MappingProxyType(
    {"very good": 1.0, "good": 1.3, "acceptable": 2.0}
)
"""Level of comfort → maximum vertical coach-body acceleration b_v [m/s²]
(EN 1990 Table A2.9, VERIFIED)."""

COMFORT_LEVELS_PROVENANCE = Provenance(
    status=VERIFIED,
    source=(
        "eurocode-facts §5.5: bacadra/bacadra bacadra/bicad/railb/ecode.py; Belgian KB note "
        "'Tableau A2.9'"
    ),
    clause="EN 1990 A2.4.4.3.1, Table A2.9",
)


def b_v(level: str, levels: Mapping[str, float] = COMFORT_LEVELS) -> float:
    """Maximum vertical coach-body acceleration b_v (EN 1990 A2.4.4.3.1, Table A2.9).

    Parameters
    ----------
    level : str
        ``"very good"``, ``"good"`` or ``"acceptable"`` (case-insensitive; ``"very_good"``
        and ``"very-good"`` accepted).
    levels : Mapping[str, float], optional
        Level → b_v [m/s²]; default :data:`COMFORT_LEVELS`.

    Returns
    -------
    float
        b_v [m/s²].
    """
    key = _normalise(level, " ")
    if key is None or key not in levels:
        raise ValueError(f"level = {level!r}: expected one of {sorted(levels)}")
    return float(levels[key])


# =========================================================================== A2.4.4.2.3

L600_PROVENANCE = Provenance(
    status=VERIFIED,
    source=(
        "eurocode-facts §5.3: bacadra/bacadra .../ecode.py dz_limit(L) = L/600; Belgian KB "
        "note 'Flèche verticale max. sous trafic L/600'"
    ),
    clause="EN 1990 A2.4.4.2.3(1)",
)


def delta_limit_l600(L: float) -> float:
    """Maximum total vertical deflection under rail traffic, L/600 (EN 1990 A2.4.4.2.3(1)).

    Parameters
    ----------
    L : float
        Span length [m].

    Returns
    -------
    float
        δ_max = L/600 [m].
    """
    positive("L", L, "m")
    return L / 600.0


# =========================================================================== Figure A2.3


@dataclass(frozen=True, eq=False)
class FigureA23Curve:
    """One curve of EN 1990 Figure A2.3: the minimum L/δ against span for one speed.

    Parameters
    ----------
    V : float
        Speed of the curve [m/s].
    L : ndarray, shape (n_points,)
        Breakpoint spans [m], strictly increasing. Below ``L[0]`` the first value holds.
    l_over_delta : ndarray, shape (n_points,)
        L/δ at each breakpoint [-], for "very good" comfort (b_v = 1.0 m/s²), a series of
        three or more simply supported spans, before the floor of 600.
    provenance : Provenance
    provisional : bool
        True if the curve is a stand-in that must be labelled provisional in every output.
    """

    V: float
    L: FloatArray
    l_over_delta: FloatArray
    provenance: Provenance
    provisional: bool

    def __post_init__(self) -> None:
        positive("V", self.V, "m/s")
        L = readonly_vector(self.L, "L")
        y = readonly_vector(self.l_over_delta, "l_over_delta")
        if L.size < 1 or y.shape != L.shape:
            raise ValueError(
                f"L, l_over_delta: expected equal non-empty shapes, got {L.shape}, {y.shape}"
            )
        if not np.all(np.isfinite(L)) or np.any(L < 0) or np.any(np.diff(L) <= 0):
            raise ValueError(f"L = {L!r}: expected spans >= 0, strictly increasing [m]")
        if not np.all(np.isfinite(y)) or np.any(y <= 0):
            raise ValueError(f"l_over_delta = {y!r}: expected positive numbers [-]")
        object.__setattr__(self, "L", L)
        object.__setattr__(self, "l_over_delta", y)

    def at(self, L: float) -> float:
        """L/δ of this curve at span L [m], linear between breakpoints."""
        return float(np.interp(L, self.L, self.l_over_delta))


@dataclass(frozen=True)
class FigureA23Reading:
    """L/δ read from Figure A2.3 at one (L, V) (result of :meth:`FigureA23Table.lookup`).

    Parameters
    ----------
    l_over_delta : float
        Figure value of L/δ [-] (very good comfort, ≥ 3 simply supported spans, no floor).
    provisional : bool
        True if any curve used is provisional.
    provenance : str
        Provenance of the curve(s) used.
    """

    l_over_delta: float
    provisional: bool
    provenance: str


FIGURE_A2_3_RULES = Provenance(
    status=VERIFIED,
    source=(
        "eurocode-facts §5.6: bacadra/bacadra bacadra/bicad/railb/ecode.py dz_comfort "
        "(max(600, …)); Addendum 2, A2-1 and A2-2: French railway-bridge checking module"
    ),
    clause=f"{CLAUSE_COMFORT}; {CLAUSE_FIGURE_A2_3_RANGE}",
    note=(
        "valid for L ≤ 120 m and V ≤ 350 km/h (outside: special study); L/δ never below 600, "
        "the span factor and b_v are not applied to the 600"
    ),
)
"""Provenance of the Figure A2.3 range (L ≤ 120 m) and floor (L/δ ≥ 600)."""


@dataclass(frozen=True, eq=False)
class FigureA23Table:
    """EN 1990 Figure A2.3 as data: L/δ curves by speed, plus the rules around them.

    Lookup: linear in L on each curve; linear in V between the two neighbouring curves.
    Below the lowest curve speed, the lowest curve is used (the figure has no lower curve;
    the reading of eurocode-facts A2-1). Above the highest curve speed, and for L >
    ``L_max``, the figure does not apply: lookups raise ``ValueError`` (special study,
    EN 1990 A2.4.4.3.2(6)).

    Parameters
    ----------
    curves : tuple of FigureA23Curve
        Strictly increasing speeds; every curve must reach ``L_max``.
    L_max : float, optional
        Longest span the figure covers [m]; beyond it a special study is required
        (A2.4.4.3.2(6)). Default 120 m (two sources, :data:`FIGURE_A2_3_RULES`).
    floor : float, optional
        L/δ is never taken below this value [-]; the span factor and b_v are not applied to
        it. Default 600 (two sources).
    rules : Provenance, optional
        Provenance of ``L_max`` and ``floor``.
    """

    curves: tuple[FigureA23Curve, ...]
    L_max: float = 120.0
    floor: float = 600.0
    rules: Provenance = FIGURE_A2_3_RULES

    def __post_init__(self) -> None:
        curves = tuple(self.curves)
        if not curves:
            raise ValueError("curves = (): expected at least one Figure A2.3 curve")
        positive("L_max", self.L_max, "m")
        positive("floor", self.floor, "-")
        speeds = [c.V for c in curves]
        if any(b <= a for a, b in itertools.pairwise(speeds)):
            raise ValueError(f"curves: speeds {speeds!r} expected strictly increasing [m/s]")
        for i, c in enumerate(curves):
            if c.L[-1] < self.L_max:
                raise ValueError(
                    f"curves[{i}].L[-1] = {c.L[-1]!r}: expected the curve to reach "
                    f"L_max = {self.L_max!r} [m]"
                )
        object.__setattr__(self, "curves", curves)

    @property
    def speeds(self) -> FloatArray:
        """Curve speeds, shape (n_curves,) [m/s]."""
        return np.array([c.V for c in self.curves], dtype=np.float64)

    def lookup(self, L: float, V: float) -> FigureA23Reading:
        """Figure value of L/δ at span L [m] and speed V [m/s] (no span factor, no floor).

        Parameters
        ----------
        L : float
            Span [m], 0 < L ≤ ``L_max``.
        V : float
            Speed [m/s], 0 < V ≤ the highest curve speed.

        Returns
        -------
        FigureA23Reading
        """
        positive("L", L, "m")
        positive("V", V, "m/s")
        if self.L_max < L:
            raise ValueError(
                f"L = {L!r}: expected L <= {self.L_max:g} m; Figure A2.3 does not cover longer "
                f"spans: special study required ({CLAUSE_FIGURE_A2_3_RANGE}) [m]"
            )
        top = self.curves[-1].V
        if top < V:
            raise ValueError(
                f"V = {V!r}: expected V <= {top:.4g} m/s ({top * 3.6:.4g} km/h), the highest "
                "Figure A2.3 curve in the table; Figure A2.3 does not cover higher speeds: "
                f"special study required ({CLAUSE_FIGURE_A2_3_RANGE}) [m/s]"
            )
        if self.curves[0].V >= V:
            used: tuple[tuple[FigureA23Curve, float], ...] = ((self.curves[0], 1.0),)
        else:
            j = next(i for i, c in enumerate(self.curves) if c.V >= V)
            hi, lo = self.curves[j], self.curves[j - 1]
            if hi.V == V:
                used = ((hi, 1.0),)
            else:
                w = (V - lo.V) / (hi.V - lo.V)
                used = ((lo, 1.0 - w), (hi, w))
        value = sum(w * c.at(L) for c, w in used)
        return FigureA23Reading(
            l_over_delta=float(value),
            provisional=any(c.provisional for c, _ in used),
            provenance=" | ".join(str(c.provenance) for c, _ in used),
        )

    def l_over_delta_at(self, L: float, V: FloatArray) -> FloatArray:
        """``lookup(L, v).l_over_delta`` for every speed of ``V`` [m/s], the same arithmetic
        (so the same values to the last bit) without a reading object per speed; the speeds
        must lie in (0, highest curve speed] and ``L`` in (0, L_max] (:meth:`lookup` says
        so when they do not).

        Returns
        -------
        ndarray, shape of ``V``
            Figure values of L/δ [-].
        """
        v = np.asarray(V, dtype=np.float64)
        cs = self.speeds
        at = np.array([c.at(L) for c in self.curves])
        if cs.size == 1:
            return np.full(v.shape, at[0])
        j = np.clip(np.searchsorted(cs, v, side="left"), 1, cs.size - 1)
        lo, hi, a_lo, a_hi = cs[j - 1], cs[j], at[j - 1], at[j]
        w = (v - lo) / (hi - lo)
        mixed = np.where(v == hi, a_hi, (1.0 - w) * a_lo + w * a_hi)
        return np.asarray(np.where(v <= cs[0], at[0], mixed), dtype=np.float64)


FIGURE_A2_3_SOURCE = (
    "eurocode-facts Addendum 2, A2-1: French railway-bridge checking module (JavaScript), "
    "Figure A2.3 digitised from a scan of NF EN 1990/A1 (stated accuracy about ±2 %)"
)
"""The digitisation behind :data:`FIGURE_A2_3_DEFAULT`."""


@dataclass(frozen=True)
class FigureA23Shape:
    """One curve of Figure A2.3 as digitised in eurocode-facts Addendum 2 (A2-1).

    Constant ``plateau`` up to span ``Lp``; a straight line up to ``peak`` at ``Ls``; a
    straight line down to ``end`` at ``L_end``, and from there ``end`` (600) to 120 m when
    ``L_end`` < 120 m.

    Parameters
    ----------
    v_kmh : float
        Curve speed [km/h] (a name of the curve; converted to m/s by :meth:`curve`).
    plateau, peak, end : float
        L/δ of the plateau, at the peak and at ``L_end`` [-].
    Lp, Ls, L_end : float
        End of the plateau, span of the peak, span of ``end`` [m].
    """

    v_kmh: float
    plateau: float
    Lp: float
    Ls: float
    peak: float
    L_end: float
    end: float

    def curve(self, status: str, note: str = "", L_max: float = 120.0) -> FigureA23Curve:
        """The curve as breakpoints (L from 0 to ``L_max``) with its provenance."""
        L = [0.0, self.Lp, self.Ls, self.L_end]
        y = [self.plateau, self.plateau, self.peak, self.end]
        if self.L_end < L_max:
            L.append(L_max)
            y.append(self.end)
        return FigureA23Curve(
            V=kmh_to_ms(self.v_kmh),
            L=np.array(L),
            l_over_delta=np.array(y),
            provenance=Provenance(
                status=status,
                source=FIGURE_A2_3_SOURCE,
                clause=f"{CLAUSE_COMFORT}, curve {self.v_kmh:g} km/h",
                note=note,
            ),
            provisional=False,
        )


FIGURE_A2_3_SHAPES: tuple[FigureA23Shape, ...] = (
    FigureA23Shape(120.0, 800.0, 10.2, 22.2, 889.0, 36.8, 600.0),
    FigureA23Shape(160.0, 900.0, 12.4, 29.5, 1196.0, 63.6, 600.0),
    FigureA23Shape(200.0, 1000.0, 14.7, 37.5, 1518.0, 90.0, 600.0),
    FigureA23Shape(220.0, 1100.0, 17.1, 41.1, 1662.0, 101.8, 600.0),
    FigureA23Shape(250.0, 1200.0, 19.6, 47.1, 1910.0, 120.0, 644.0),
    FigureA23Shape(280.0, 1300.0, 22.2, 52.4, 2119.0, 120.0, 954.0),
    FigureA23Shape(300.0, 1400.0, 24.6, 56.2, 2276.0, 120.0, 1173.0),
    FigureA23Shape(350.0, 1500.0, 27.2, 65.1, 2648.0, 120.0, 1695.0),
)
"""The eight curves of eurocode-facts Addendum 2, A2-1 (plateau, rise, fall; b_v = 1 m/s²,
three or more simply supported spans)."""

_AGREES_WITH_BACADRA = (
    "agrees within 3 % with the independent bacadra/bacadra digitisation (ecode.py dz_comfort, "
    "eurocode-facts §5.6) at every span from 5 to 120 m"
)


def _default_curve(shape: FigureA23Shape) -> FigureA23Curve:
    if shape.v_kmh == 120.0:
        return shape.curve(
            UNVERIFIED_TWO_DIGITISATIONS,
            f"{_AGREES_WITH_BACADRA}, except 30.6–35.8 m, up to 6 % at 35 m, where bacadra "
            "reaches 600 at 35 m and this curve at 36.8 m (both read linearly)",
        )
    if shape.v_kmh <= 200.0:
        return shape.curve(UNVERIFIED_TWO_DIGITISATIONS, _AGREES_WITH_BACADRA)
    note = ""
    if shape.v_kmh == 220.0:
        note = (
            "plateau 1100 (bacadra has 1200, probably a slip: the plateaus of this "
            "digitisation rise in steps of 100)"
        )
    return shape.curve(UNVERIFIED_SINGLE_DIGITISATION, note)


FIGURE_A2_3_DEFAULT = FigureA23Table(curves=tuple(_default_curve(s) for s in FIGURE_A2_3_SHAPES))
"""Default Figure A2.3: the digitisation of eurocode-facts Addendum 2, A2-1. The 120, 160 and
200 km/h curves are UNVERIFIED – two independent digitisations agree within 3 %; the 220,
250, 280, 300 and 350 km/h curves UNVERIFIED – single digitisation, ±2 %. None is
provisional. A user may replace the table (:class:`FigureA23Table`)."""


# =========================================================================== span factor


@dataclass(frozen=True)
class SpanFactors:
    """Multiplication factors of the Figure A2.3 values by span arrangement, as data.

    Parameters
    ----------
    one_or_two : float
        One span, two successive simply supported spans, or two continuous spans (0.7).
    continuous_three_plus : float
        Continuous beam with three or more spans (0.9).
    simply_supported_three_plus : float
        Series of three or more simply supported spans (1.0, the figure's own case).
    provenance : Mapping[str, Provenance]
        Field name → provenance of that factor.
    """

    one_or_two: float
    continuous_three_plus: float
    simply_supported_three_plus: float
    provenance: Mapping[str, Provenance]

    def __post_init__(self) -> None:
        for name in ("one_or_two", "continuous_three_plus", "simply_supported_three_plus"):
            positive(name, getattr(self, name), "-")
            if name not in self.provenance:
                raise ValueError(f"provenance: expected an entry for {name!r}")


_SPAN_FACTOR_SOURCES = (
    "eurocode-facts §5.6: bacadra/bacadra .../ecode.py; Addendum 2, A2-2: French railway-bridge "
    "checking module"
)

SPAN_FACTORS = SpanFactors(
    one_or_two=0.7,
    continuous_three_plus=0.9,
    simply_supported_three_plus=1.0,
    provenance=MappingProxyType(
        {
            "one_or_two": Provenance(
                status=VERIFIED,
                source=_SPAN_FACTOR_SOURCES,
                clause=CLAUSE_SPAN_FACTOR,
            ),
            "continuous_three_plus": Provenance(
                status=UNVERIFIED_SINGLE,
                source=(
                    "eurocode-facts Addendum 2, A2-2: French railway-bridge checking module "
                    "(§5.6 had it from recollection; bacadra wrongly uses 0.7)"
                ),
                clause=CLAUSE_SPAN_FACTOR,
            ),
            "simply_supported_three_plus": Provenance(
                status=VERIFIED,
                source=_SPAN_FACTOR_SOURCES,
                clause=CLAUSE_SPAN_FACTOR,
                note="Figure A2.3 is drawn for this case",
            ),
        }
    ),
)
"""Span factors 0.7 / 0.9 / 1.0 (0.7 and 1.0 VERIFIED, two sources; 0.9 UNVERIFIED – single
source)."""


def _span_factor_key(n_spans: int, continuous: bool) -> str:
    if isinstance(n_spans, bool) or not isinstance(n_spans, int) or n_spans < 1:
        raise ValueError(f"n_spans = {n_spans!r}: expected an integer >= 1 [-]")
    if n_spans <= 2:
        return "one_or_two"
    return "continuous_three_plus" if continuous else "simply_supported_three_plus"


def span_factor(n_spans: int, continuous: bool, factors: SpanFactors = SPAN_FACTORS) -> float:
    """Factor on the Figure A2.3 values for the span arrangement (EN 1990 A2.4.4.3.2(5)).

    0.7 for one span, two successive simply supported spans or two continuous spans;
    0.9 for continuous beams of three or more spans (UNVERIFIED – single source);
    1.0 for a series of three or more simply supported spans.

    Parameters
    ----------
    n_spans : int
        Number of spans, >= 1.
    continuous : bool
        True if the deck is continuous over the spans (ignored for one span).
    factors : SpanFactors, optional
        Default :data:`SPAN_FACTORS`.

    Returns
    -------
    float
        k_span [-].
    """
    return float(getattr(factors, _span_factor_key(n_spans, continuous)))


# =========================================================================== A2.4.4.3.2


@dataclass(frozen=True)
class DeflectionLimit:
    """Maximum permissible deflection for passenger comfort (result of
    :func:`delta_limit_comfort`).

    Parameters
    ----------
    delta_max : float
        Maximum vertical deflection δ [m] (LM71 × Φ, α = 1, one track loaded).
    l_over_delta : float
        Governing L/δ [-] = max(floor, (L/δ)_fig · k_span / b_v).
    provisional : bool
        True if a provisional (placeholder) curve was used: label the result provisional.
    provenance : str
        Provenance of every value used.
    clause : str
    l_over_delta_figure : float
        (L/δ)_fig read from Figure A2.3 [-].
    k_span : float
        Span factor [-].
    b_v : float
        Coach-body acceleration limit used [m/s²].
    floor_governs : bool
        True if the floor (600) governs: k_span and b_v are not applied to it, so the limit
        is the floor itself (:attr:`note` says so).
    floor : float
        The floor of L/δ [-] (600).
    """

    delta_max: float
    l_over_delta: float
    provisional: bool
    provenance: str
    clause: str
    l_over_delta_figure: float
    k_span: float
    b_v: float
    floor_governs: bool
    floor: float = 600.0

    @property
    def scaled(self) -> float:
        """k_span · (L/δ)_fig / b_v [-], the value compared with the floor."""
        return self.l_over_delta_figure * self.k_span / self.b_v

    @property
    def note(self) -> str:
        """How L/δ was obtained, in words (with the floor when it governs)."""
        text = (
            f"L/δ = {self.l_over_delta:.0f} (figure {self.l_over_delta_figure:.0f} × k "
            f"{self.k_span:g} / b_v {self.b_v:g}"
        )
        if self.floor_governs:
            return (
                f"{text} = {self.scaled:.0f} < {self.floor:.0f}: the floor L/δ = "
                f"{self.floor:.0f} governs; k and b_v are not applied to it)"
            )
        return text + ")"


def delta_limit_comfort(
    L: float,
    V: float,
    n_spans: int,
    continuous: bool,
    b_v: float = 1.0,
    table: FigureA23Table = FIGURE_A2_3_DEFAULT,
    factors: SpanFactors = SPAN_FACTORS,
) -> DeflectionLimit:
    """Deflection limit for passenger comfort (EN 1990 A2.4.4.3.2, Figure A2.3).

    L/δ = max(600, k_span · (L/δ)_fig(V, L) / b_v) and δ_max = L / (L/δ): Figure A2.3 is
    for b_v = 1.0 m/s² ("very good"); for another level its L/δ values are divided by b_v
    [m/s²], and multiplied by the span factor (:func:`span_factor`, A2.4.4.3.2(5)). The
    span factor and b_v are **not** applied to the floor of 600: when they bring the value
    below it, 600 is kept and the result says so (``floor_governs``, ``note``).

    Parameters
    ----------
    L : float
        Span [m], ≤ ``table.L_max`` (120 m; longer spans need a special study,
        A2.4.4.3.2(6) → ``ValueError``).
    V : float
        Speed [m/s]; below the lowest curve (120 km/h) the lowest curve is used, above the
        highest curve (350 km/h) → ``ValueError`` (special study).
    n_spans : int
        Number of spans.
    continuous : bool
        True for a continuous deck.
    b_v : float, optional
        Coach-body acceleration limit [m/s²] (:func:`b_v`); default 1.0 ("very good").
    table : FigureA23Table, optional
        Default :data:`FIGURE_A2_3_DEFAULT` (Addendum 2 digitisation: 120–200 km/h two
        digitisations agree within 3 %, 220–350 km/h single digitisation ±2 %).
    factors : SpanFactors, optional
        Default :data:`SPAN_FACTORS`.

    Returns
    -------
    DeflectionLimit
    """
    positive("b_v", b_v, "m/s²")
    key = _span_factor_key(n_spans, continuous)
    k = float(getattr(factors, key))
    reading = table.lookup(L, V)
    scaled = reading.l_over_delta * k / b_v
    floor_governs = table.floor > scaled
    l_over_delta = max(table.floor, scaled)
    provenance = (
        f"Figure A2.3: {reading.provenance} || span factor {k:g}: {factors.provenance[key]}"
        f" || L_max {table.L_max:g} m and floor {table.floor:g}: {table.rules}"
    )
    if reading.provisional:
        provenance = "PROVISIONAL || " + provenance
    return DeflectionLimit(
        delta_max=L / l_over_delta,
        l_over_delta=float(l_over_delta),
        provisional=reading.provisional,
        provenance=provenance,
        clause=CLAUSE_COMFORT,
        l_over_delta_figure=reading.l_over_delta,
        k_span=k,
        b_v=float(b_v),
        floor_governs=bool(floor_governs),
        floor=float(table.floor),
    )
