"""Design checks: envelopes of responses turned into results with value, limit and verdict.

Each function takes responses the solver has computed (SI units) and the limit of the
clause it checks, and returns :class:`CheckResult` objects. The functions do no analysis;
:mod:`solver.moving_force.check` runs the analyses and calls them.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from solver.eurocode.en1990_a2 import (
    CLAUSE_COMFORT,
    GAMMA_DECK_PROVENANCE,
    L600_PROVENANCE,
    FigureA23Table,
    SpanFactors,
    delta_limit_comfort,
    delta_limit_l600,
)
from solver.eurocode.en1991_2.deck_end import (
    CLAUSE_DECK_END,
    DECK_END_LIMITS,
    DeckEndLimits,
    delta_h_limit,
    delta_v_limit,
)
from solver.provenance import statuses_in
from solver.units import ms_to_kmh

FloatArray = NDArray[np.float64]

CLAUSE_ACCELERATION = "EN 1990 A2.4.4.2.1(4)P"
CLAUSE_L600 = "EN 1990 A2.4.4.2.3(1)"


ROLES = ("limit", "comparison", "information")
"""What a check is for: ``"limit"`` decides the verdict; ``"comparison"`` is shown with its
PASS/FAIL but never enters a verdict (e.g. the Japanese unfiltered wheel unloading);
``"information"`` has no verdict of its own."""


@dataclass(frozen=True)
class CheckKind:
    """What is checked: a stable ``key`` (code finds a check by it), the ``name`` shown to
    people, the clause and the role (:data:`ROLES`)."""

    key: str
    name: str
    clause: str
    role: str = "limit"

    def __post_init__(self) -> None:
        if self.role not in ROLES:
            raise ValueError(f"role = {self.role!r}: expected one of {', '.join(ROLES)}")


@dataclass(frozen=True)
class CheckResult:
    """One design check.

    Attributes
    ----------
    key : str
        Stable identity of the check, e.g. ``"deck_acceleration"`` (:class:`CheckKind`); code
        finds a check by its key, never by its name.
    name : str
        What is checked, for people, e.g. ``"deck acceleration"``.
    clause : str
        The clause of the standard.
    value : float
        The governing response, in ``unit``.
    limit : float
        The permissible value, in ``unit``.
    unit : str
        SI unit of ``value`` and ``limit``.
    utilisation : float
        ``value / limit`` [-].
    passed : bool
        ``value <= limit``.
    role : str
        ``"limit"``, ``"comparison"`` or ``"information"`` (:data:`ROLES`): only limits decide
        a verdict.
    train : str or None
        Governing train (or load model).
    speed : float or None
        Governing speed [m/s]; None for static load models.
    position : float or None
        Governing deck position from the left end [m].
    span : int or None
        Governing span, counted from 1.
    provisional : bool
        True where the limit rests on provisional data (label the result so).
    note : str
        How the value and the limit were obtained.
    status : str
        Data status of the limit (:mod:`solver.provenance`; several joined by "; ").
    """

    key: str
    name: str
    clause: str
    value: float
    limit: float
    unit: str
    utilisation: float
    passed: bool
    role: str = "limit"
    train: str | None = None
    speed: float | None = None
    position: float | None = None
    span: int | None = None
    provisional: bool = False
    note: str = ""
    status: str = ""

    @classmethod
    def of(cls, kind: CheckKind, value: float, limit: float, unit: str, **kw: Any) -> CheckResult:
        """A result of ``kind``, deriving the utilisation and the verdict from value and limit."""
        util = value / limit if limit > 0 else math.inf
        return cls(
            kind.key,
            kind.name,
            kind.clause,
            float(value),
            float(limit),
            unit,
            float(util),
            bool(value <= limit),
            kind.role,
            **kw,
        )

    def with_value(self, value: float, **kw: Any) -> CheckResult:
        """The same check with another governing ``value`` (and e.g. ``position``)."""
        util = value / self.limit if self.limit > 0 else math.inf
        return replace(
            self,
            value=float(value),
            utilisation=float(util),
            passed=bool(value <= self.limit),
            **kw,
        )

    def with_limit(self, limit: float) -> CheckResult:
        """The same check against another ``limit`` (e.g. a user's)."""
        util = self.value / limit if limit > 0 else math.inf
        return replace(
            self, limit=float(limit), utilisation=float(util), passed=bool(self.value <= limit)
        )

    @property
    def decides(self) -> bool:
        """True for a limit, the only role that enters a verdict."""
        return self.role == "limit"

    def to_dict(self) -> dict[str, Any]:
        """Plain mapping of the fields (SI units)."""
        return asdict(self)


def verdict(checks: Iterable[CheckResult]) -> bool:
    """True when every check that decides (:attr:`CheckResult.decides`) passes."""
    return all(c.passed for c in checks if c.decides)


DECK_ACCELERATION = CheckKind("deck_acceleration", "deck acceleration", CLAUSE_ACCELERATION)
DEFLECTION_L600 = CheckKind("deflection_l600", "deflection L/600 (LM71)", CLAUSE_L600)
COMFORT_LM71 = CheckKind("comfort_deflection_lm71", "deflection for comfort (LM71)", CLAUSE_COMFORT)
COMFORT_HSLM = CheckKind(
    "comfort_deflection_hslm", "deflection for comfort (HSLM dynamic)", CLAUSE_COMFORT
)
MOVING_FORCE_CHECKS = (DECK_ACCELERATION, DEFLECTION_L600, COMFORT_LM71, COMFORT_HSLM)
"""The checks of :func:`solver.moving_force.check.run_eurocode_check` (the sizing criteria)."""
DECK_END_HORIZONTAL = CheckKind(
    "deck_end_horizontal", "deck-end displacement δH (LM71)", CLAUSE_DECK_END
)
DECK_END_VERTICAL = CheckKind(
    "deck_end_vertical", "deck-end displacement δV (LM71)", CLAUSE_DECK_END
)
DECK_END_CHECKS = (DECK_END_HORIZONTAL, DECK_END_VERTICAL)
"""The deck-end checks of :func:`check_deck_end_displacements`, made when the user gives the
lever arm ``e`` (δH) or the overhang (δV)."""


def nan_argmax(a: FloatArray) -> tuple[int, ...]:
    """Index tuple of the largest entry of ``a``, NaN entries (passages not run) ignored."""
    return tuple(
        int(i) for i in np.unravel_index(int(np.argmax(np.nan_to_num(a, nan=-np.inf))), a.shape)
    )


def span_of(x: float, supports: FloatArray) -> int:
    """Span number (from 1) containing deck position ``x`` [m]."""
    return int(np.clip(np.searchsorted(supports[1:-1], x, side="right"), 0, supports.size - 2)) + 1


def check_deck_acceleration(
    train_names: tuple[str, ...],
    speeds: FloatArray,
    x: FloatArray,
    max_acceleration: FloatArray,
    limit: float,
    supports: FloatArray,
    track: str,
) -> CheckResult:
    """Peak deck acceleration over all trains, speeds and deck points against γ_bt/γ_df.

    Parameters
    ----------
    max_acceleration : ndarray, shape (n_trains, n_speeds, n_points)
        Envelope of the deck acceleration [m/s²] with modes up to the cut-off frequency
        (NaN where a train was not run at a speed).
    limit : float
        3.5 m/s² ballasted, 5.0 m/s² direct-fastened (slab) track, or a user value.
    """
    i, k, p = nan_argmax(max_acceleration)
    return CheckResult.of(
        DECK_ACCELERATION,
        float(max_acceleration[i, k, p]),
        limit,
        "m/s²",
        train=train_names[i],
        speed=float(speeds[k]),
        position=float(x[p]),
        span=span_of(float(x[p]), supports),
        note=f"peak over all trains, speeds and deck points; {track} track",
        status=GAMMA_DECK_PROVENANCE.status,
    )


def check_deflection_l600(
    span_lengths: FloatArray,
    span_max: FloatArray,
    span_xmax: FloatArray,
    alpha: float,
    Phi: float,
    phi_name: str,
) -> list[CheckResult]:
    """Largest deflection under α·LM71·Φ in each span against L/600.

    Parameters
    ----------
    span_lengths : ndarray, shape (n_spans,)
        [m].
    span_max, span_xmax : ndarray, shape (n_spans,)
        Largest static deflection under α·LM71 (before Φ) in each span [m] and where [m].
    """
    out = []
    for s, (L, d, xm) in enumerate(zip(span_lengths, span_max, span_xmax, strict=True)):
        out.append(
            CheckResult.of(
                DEFLECTION_L600,
                float(d * Phi),
                delta_limit_l600(float(L)),
                "m",
                train=f"LM71 α={alpha:g}",
                position=float(xm),
                span=s + 1,
                status=L600_PROVENANCE.status,
                note=f"static α·LM71 × {phi_name} = {Phi:.3f}, unfavourable parts of the "
                "influence line loaded",
            )
        )
    return out


def check_comfort_lm71(
    span_lengths: FloatArray,
    span_max: FloatArray,
    span_xmax: FloatArray,
    Phi: float,
    phi_name: str,
    line_speed: float,
    continuous: bool,
    b_v: float,
    table: FigureA23Table,
    factors: SpanFactors,
) -> list[CheckResult]:
    """Deflection under LM71·Φ with α = 1 against the comfort limit of Figure A2.3.

    Parameters
    ----------
    span_max, span_xmax : ndarray, shape (n_spans,)
        Largest static deflection under LM71 with α = 1 (before Φ) per span [m] and where.
    line_speed : float
        Maximum line speed V [m/s] at which Figure A2.3 is read.
    """
    n = span_lengths.size
    out = []
    for s, (L, d, xm) in enumerate(zip(span_lengths, span_max, span_xmax, strict=True)):
        lim = delta_limit_comfort(float(L), line_speed, n, continuous, b_v, table, factors)
        out.append(
            CheckResult.of(
                COMFORT_LM71,
                float(d * Phi),
                lim.delta_max,
                "m",
                train="LM71 α=1",
                position=float(xm),
                span=s + 1,
                provisional=lim.provisional,
                status=statuses_in(lim.provenance),
                note=f"LM71 × {phi_name} = {Phi:.3f}; {lim.note}"
                + (" — PROVISIONAL Figure A2.3 curve" if lim.provisional else ""),
            )
        )
    return out


def check_comfort_dynamic(
    train_names: tuple[str, ...],
    speeds: FloatArray,
    span_max: FloatArray,
    span_xmax: FloatArray,
    span_lengths: FloatArray,
    line_speed: float,
    continuous: bool,
    b_v: float,
    table: FigureA23Table,
    factors: SpanFactors,
) -> list[CheckResult]:
    """Dynamic HSLM deflection against the Figure A2.3 limit read at the train speed.

    The approach of the KTH report (Svedholm and Andersson's design limits): at each speed
    ``v`` up to the line speed the largest dynamic deflection of each span is compared with
    the comfort limit for ``v``; the worst utilisation over trains and speeds governs.

    Parameters
    ----------
    span_max, span_xmax : ndarray, shape (n_trains, n_speeds, n_spans)
        Largest dynamic deflection in each span [m] and where [m].
    """
    n = span_lengths.size
    use = np.flatnonzero(speeds <= line_speed * (1 + 1e-9))
    if use.size == 0:
        return []
    top = float(table.speeds.max())
    out = []
    for s, L in enumerate(span_lengths):
        v_read = np.minimum(speeds[use], top)
        # the first speed's limit also validates the span and the table (same messages)
        first = delta_limit_comfort(float(L), float(v_read[0]), n, continuous, b_v, table, factors)
        scaled = table.l_over_delta_at(float(L), v_read) * first.k_span / b_v
        dmax = float(L) / np.maximum(table.floor, scaled)  # as delta_limit_comfort, per speed
        util = span_max[:, use, s] / dmax[None, :]
        i, k = nan_argmax(util)
        lim = delta_limit_comfort(float(L), float(v_read[k]), n, continuous, b_v, table, factors)
        value = float(span_max[i, use[k], s])
        out.append(
            CheckResult.of(
                COMFORT_HSLM,
                value,
                float(lim.delta_max),
                "m",
                train=train_names[int(i)],
                speed=float(speeds[use[k]]),
                position=float(span_xmax[i, use[k], s]),
                span=s + 1,
                provisional=bool(lim.provisional),
                status=statuses_in(lim.provenance),
                note="dynamic deflection at each speed up to the line speed against Figure A2.3 "
                f"read at that speed; L/δ = {lim.l_over_delta:.0f}"
                + (
                    f" (the floor {lim.floor:.0f} governs; k and b_v are not applied to it)"
                    if lim.floor_governs
                    else ""
                )
                + (" — PROVISIONAL Figure A2.3 curve" if lim.provisional else ""),
            )
        )
    return out


def check_deck_end_displacements(
    positions: Sequence[float],
    spans: Sequence[int],
    sides: Sequence[str],
    rotations: Sequence[float],
    e: float | None,
    overhang: float | None,
    line_speed: float,
    track_bridge_interaction: bool,
    alpha: float,
    Phi: float,
    phi_name: str,
    limits: DeckEndLimits = DECK_END_LIMITS,
) -> list[CheckResult]:
    """Deck-end displacements δH = θ·e and δV = θ·a under α·LM71·Φ (EN 1991-2 6.5.4.5.2).

    One δH check per deck end when ``e`` is given, then one δV check per deck end when
    ``overhang`` is given; the governing value is the absolute one.

    Parameters
    ----------
    positions : sequence of float, shape (n_ends,)
        Deck position of each end (its bearing) [m].
    spans : sequence of int, shape (n_ends,)
        Span of each end, counted from 1.
    sides : sequence of str, shape (n_ends,)
        ``"left"`` or ``"right"`` end of its span.
    rotations : sequence of float, shape (n_ends,)
        Largest absolute end rotation θ under α·LM71 (before Φ) at each end [rad].
    e : float or None
        Neutral axis to the top of the deck [m]; None: δH not checked.
    overhang : float or None
        Length a of the deck beyond the bearing [m]; None: δV not checked.
    line_speed : float
        Maximum line speed V [m/s] (the δV limit).
    track_bridge_interaction : bool
        The δH limit with (True) or without the combined response of track and bridge.
    alpha, Phi, phi_name
        The classification factor, the dynamic factor and its symbol (for the note).
    limits : DeckEndLimits
    """
    status = limits.provenance.status
    factor = f"α·LM71 × {phi_name} = {Phi:.3f}"
    v_kmh = f"{ms_to_kmh(limits.speed_threshold):g} km/h"
    high = delta_v_limit(line_speed, limits) == limits.delta_v_high_speed
    wanted = (
        (
            DECK_END_HORIZONTAL,
            e,
            "e",
            delta_h_limit(track_bridge_interaction, limits),
            ("with" if track_bridge_interaction else "without") + " track–bridge interaction",
        ),
        (
            DECK_END_VERTICAL,
            overhang,
            "overhang a",
            delta_v_limit(line_speed, limits),
            f"line speed {'above' if high else 'up to'} {v_kmh}",
        ),
    )
    out: list[CheckResult] = []
    for kind, lever, what, limit, variant in wanted:
        if lever is None:
            continue
        for x, span, side, theta in zip(positions, spans, sides, rotations, strict=True):
            rot = abs(float(theta)) * Phi
            out.append(
                CheckResult.of(
                    kind,
                    rot * float(lever),
                    limit,
                    "m",
                    train=f"LM71 α={alpha:g}",
                    position=float(x),
                    span=int(span),
                    note=f"{side} end of span {span}: |θ| = {rot * 1e3:.4g} mrad ({factor}) × "
                    f"{what} = {lever:g} m; limit {variant} ({status})",
                    status=limits.provenance.status,
                )
            )
    return out
