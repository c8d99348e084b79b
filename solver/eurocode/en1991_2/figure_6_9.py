"""Whether a dynamic analysis is required: the flowchart of EN 1991-2 6.4.4, Figure 6.9.

SI units: lengths in m, speeds in m/s, frequencies in Hz, damping ratios as fractions
of critical. Sources and statuses: ``docs/eurocode-data.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

from solver._validate import positive
from solver.eurocode.en1991_2.frequency_limits import N0_L_MAX, N0_L_MIN, n0_lower, n0_upper
from solver.provenance import (
    UNVERIFIED_RECOLLECTION,
    Provenance,
)
from solver.units import kmh_to_ms


@dataclass(frozen=True)
class Figure69Criteria:
    """Thresholds of the flowchart EN 1991-2 Figure 6.9, as data.

    Parameters
    ----------
    v_limit : float
        Maximum line speed above which a dynamic analysis is always required [m/s]
        (200 km/h).
    L_long : float
        Span from which a simply supported simple structure with n0 within Figure 6.10 needs
        no dynamic analysis [m] (40 m).
    torsion_ratio : float
        nT must exceed ``torsion_ratio·n0`` for the Annex F route (1.2).
    provenance : Provenance
    """

    v_limit: float
    L_long: float
    torsion_ratio: float
    provenance: Provenance

    def __post_init__(self) -> None:
        positive("v_limit", self.v_limit, "m/s")
        positive("L_long", self.L_long, "m")
        positive("torsion_ratio", self.torsion_ratio, "-")


FIGURE_6_9_CRITERIA = Figure69Criteria(
    v_limit=kmh_to_ms(200.0),
    L_long=40.0,
    torsion_ratio=1.2,
    provenance=Provenance(
        status=UNVERIFIED_RECOLLECTION,
        source="eurocode-facts §3.5 (recollection)",
        clause="EN 1991-2 6.4.4, Figure 6.9",
    ),
)
"""Figure 6.9 thresholds: 200 km/h (in m/s), 40 m, nT > 1.2·n0 (UNVERIFIED – recollection)."""


@dataclass(frozen=True)
class DynamicAnalysisDecision:
    """Result of :func:`dynamic_analysis_required`.

    Parameters
    ----------
    required : bool
        True if a dynamic analysis is required (or cannot be ruled out by ttbi).
    reason : str
        Why, in words.
    clause : str
        The clause applied.
    path : tuple of str
        The flowchart decisions taken, in order.
    provenance : str
        Status of the flowchart.
    """

    required: bool
    reason: str
    clause: str
    path: tuple[str, ...]
    provenance: str = ""


def _figure_6_10_position(L: float, n0: float) -> tuple[bool, str]:
    """Whether n0 [Hz] lies within the Figure 6.10 limits of span L [m], and why in words."""
    if N0_L_MIN <= L <= N0_L_MAX:
        lo, hi = n0_lower(L), n0_upper(L)
        within = lo <= n0 <= hi
        return within, (
            f"n0 = {n0:.3g} Hz {'within' if within else 'outside'} [{lo:.3g}, {hi:.3g}] Hz"
        )
    return False, (
        f"L = {L:g} m outside the {N0_L_MIN:g}–{N0_L_MAX:g} m range of Figure 6.10: "
        "n0 limits not defined"
    )


def dynamic_analysis_required(
    V: float,
    L: float,
    n0: float,
    *,
    continuous: bool,
    simple_structure: bool,
    nT: float | None = None,
    criteria: Figure69Criteria = FIGURE_6_9_CRITERIA,
) -> DynamicAnalysisDecision:
    """Is a dynamic analysis required? (EN 1991-2 6.4.4, Figure 6.9; UNVERIFIED – recollection).

    The flowchart of eurocode-facts §3.5, in order: V > 200 km/h → required; continuous
    bridge → not required if n0 is within Figure 6.10, else required; not a simple
    structure → required; L ≥ 40 m and n0 within Figure 6.10 → not required; n0 within
    Figure 6.10 and nT > 1.2·n0 → Annex F Tables F.1/F.2, which ttbi does not have, so
    **required** (conservative); n0 within and nT ≤ 1.2·n0 → required (torsion); n0 outside
    Figure 6.10 → required.

    Parameters
    ----------
    V : float
        Maximum line speed at the site [m/s].
    L : float
        Span length [m] used with Figure 6.10 (for a continuous bridge the user's choice of
        length; the flowchart does not say which, UNVERIFIED).
    n0 : float
        First natural bending frequency of the bridge loaded by permanent actions [Hz].
    continuous : bool
        True for a continuous bridge.
    simple_structure : bool
        True for a simply supported beam or slab with negligible skew on rigid supports.
    nT : float, optional
        First natural torsional frequency [Hz]; needed only on the simple-structure branch
        with L < 40 m. If missing there, the result is "required" (torsion unchecked).
    criteria : Figure69Criteria, optional
        Default :data:`FIGURE_6_9_CRITERIA`.

    Returns
    -------
    DynamicAnalysisDecision

    Notes
    -----
    A span outside the 4–100 m range of Figure 6.10 is treated as "n0 not within the
    limits" (required). Independently of this flowchart, a dynamic analysis is also needed
    where the frequent operating speed of a real train equals a resonant speed (not
    checked here).
    """
    positive("V", V, "m/s")
    positive("L", L, "m")
    positive("n0", n0, "Hz")
    if nT is not None:
        positive("nT", nT, "Hz")
    clause = "EN 1991-2 6.4.4, Figure 6.9"
    prov = str(criteria.provenance)
    path: list[str] = []

    def decide(required: bool, reason: str) -> DynamicAnalysisDecision:
        return DynamicAnalysisDecision(required, reason, clause, tuple(path), prov)

    v_lim = criteria.v_limit
    if v_lim < V:
        path.append(f"V = {V:.2f} m/s > v_limit = {v_lim:.2f} m/s")
        return decide(True, f"maximum line speed V = {V:.2f} m/s above {v_lim:.2f} m/s")
    path.append(f"V = {V:.2f} m/s <= v_limit = {v_lim:.2f} m/s")

    within, limits = _figure_6_10_position(L, n0)
    if continuous:
        path.append("continuous bridge")
        path.append(limits)
        if within:
            return decide(
                False,
                "continuous bridge with n0 within the limits of Figure 6.10; the deformation "
                "limits of EN 1990 A2.4.4 and the 'very good' comfort limits must still be met",
            )
        return decide(True, f"continuous bridge with {limits}")
    path.append("simply supported bridge")

    if not simple_structure:
        path.append("not a simple structure")
        return decide(
            True,
            "not a simple structure (simply supported beam/slab, negligible skew, rigid supports)",
        )
    path.append("simple structure")
    path.append(limits)

    if not within:
        if N0_L_MIN <= L <= N0_L_MAX and n0 > n0_upper(L):
            return decide(True, f"{limits}: n0 above the upper limit always requires it")
        return decide(True, limits)

    if criteria.L_long <= L:
        path.append(f"L = {L:g} m >= {criteria.L_long:g} m")
        return decide(
            False,
            f"simple structure, L >= {criteria.L_long:g} m and n0 within Figure 6.10: use Φ; "
            "acceleration and fatigue-at-resonance checks not needed",
        )
    path.append(f"L = {L:g} m < {criteria.L_long:g} m")

    if nT is None:
        path.append("nT not given")
        return decide(
            True,
            "torsional frequency nT not given, so the torsion criterion of Figure 6.9 "
            "cannot be checked",
        )
    ratio = criteria.torsion_ratio
    if nT > ratio * n0:
        path.append(f"nT = {nT:.3g} Hz > {ratio:g}·n0 = {ratio * n0:.3g} Hz")
        path.append("Annex F Tables F.1/F.2")
        return decide(
            True,
            "the flowchart leads to Annex F Tables F.1/F.2 ((v/n0)_lim); these tables are "
            "not available in ttbi, so a dynamic analysis is required unless the user "
            "checks Annex F by hand",
        )
    path.append(f"nT = {nT:.3g} Hz <= {ratio:g}·n0 = {ratio * n0:.3g} Hz")
    return decide(True, "nT <= 1.2·n0: torsional modes must be included (torsion)")
