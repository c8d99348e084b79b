"""EN 1991-2 (traffic loads on bridges), railway dynamics: one function per clause.

Everything is SI: lengths in m, speeds in m/s, frequencies in Hz, forces in N, damping
ratios as fractions of critical (0.01 = 1 %).

The values of the standard are module-level data objects with a
:class:`~solver.provenance.Provenance`; each function takes its table as an
argument so a user can replace values that are not VERIFIED (see ``docs/eurocode-data.md``).
Sources and statuses are those of ``eurocode-facts.md`` §2–§3.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np
import numpy.typing as npt

from solver._validate import all_positive, in_range, non_negative, positive
from solver.provenance import (
    UNVERIFIED_RECOLLECTION,
    UNVERIFIED_SINGLE,
    VERIFIED,
    Provenance,
)
from solver.units import kmh_to_ms

__all__ = [
    "ALPHA_VALUES",
    "ALPHA_VALUES_PROVENANCE",
    "ANNEX_C",
    "CLAUSE_FIGURE_6_10",
    "DELTA_ZETA_FIGURE_6_15",
    "FIGURE_6_9_CRITERIA",
    "K_TABLE_6_2",
    "LM71_PROVENANCE",
    "MAXIMUM_SPEED_FACTOR",
    "N0_DEFLECTION_COEFFICIENT",
    "N0_LIMITS_PROVENANCE",
    "N0_L_MAX",
    "N0_L_MIN",
    "PHI_PROVENANCE",
    "TABLE_6_6",
    "AnnexCCoefficients",
    "DampingTable66",
    "DeltaZetaCurve",
    "DeterminantLengthK",
    "DynamicAnalysisDecision",
    "Figure69Criteria",
    "LoadModel71",
    "Phi2",
    "Phi3",
    "delta_zeta",
    "determinant_length",
    "dynamic_analysis_required",
    "maximum_design_speed",
    "n0_lower",
    "n0_simply_supported_from_deflection",
    "n0_upper",
    "n0_within_limits",
    "phi_double_prime",
    "phi_dyn_prime",
    "phi_prime",
    "resonance_speeds",
    "zeta_design",
    "zeta_table_6_6",
]

FloatArray = npt.NDArray[np.float64]


def _norm(text: str) -> str:
    return " ".join(text.lower().replace("_", " ").replace("-", " ").split())


# =========================================================================== damping


@dataclass(frozen=True)
class DampingTable66:
    """EN 1991-2 Table 6.6: lower limits of the damping ratio ζ, as data.

    For span L < ``L_ref``: ζ = ``zeta_long + slope·(L_ref − L)``; for L ≥ ``L_ref``:
    ζ = ``zeta_long``.

    Parameters
    ----------
    zeta_long : Mapping[str, float]
        Bridge type → ζ for L ≥ ``L_ref`` [fraction].
    slope : Mapping[str, float]
        Bridge type → increase of ζ per metre below ``L_ref`` [fraction/m].
    aliases : Mapping[str, str]
        Accepted material names → bridge type key (lower case, single spaces).
    L_ref : float
        Span where the two branches meet [m].
    provenance : Provenance
    """

    zeta_long: Mapping[str, float]
    slope: Mapping[str, float]
    aliases: Mapping[str, str]
    L_ref: float
    provenance: Provenance

    def __post_init__(self) -> None:
        if set(self.zeta_long) != set(self.slope):
            raise ValueError(
                f"slope keys {sorted(self.slope)}: expected the same bridge types as "
                f"zeta_long {sorted(self.zeta_long)}"
            )
        for key, value in self.zeta_long.items():
            in_range(f"zeta_long[{key!r}]", value, 0.0, 1.0, "fraction of critical")
        for key, value in self.slope.items():
            non_negative(f"slope[{key!r}]", value, "fraction of critical per m")
        for alias, key in self.aliases.items():
            if key not in self.zeta_long:
                raise ValueError(
                    f"aliases[{alias!r}] = {key!r}: expected one of {sorted(self.zeta_long)}"
                )
        positive("L_ref", self.L_ref, "m")

    def material_key(self, material: str) -> str:
        """The bridge-type key for ``material`` (case, hyphens and underscores ignored)."""
        key = self.aliases.get(_norm(material)) if isinstance(material, str) else None
        if key is None:
            raise ValueError(f"material = {material!r}: expected one of {sorted(self.aliases)}")
        return key


TABLE_6_6 = DampingTable66(
    zeta_long=MappingProxyType({"steel": 0.005, "prestressed": 0.010, "reinforced": 0.015}),
    slope=MappingProxyType({"steel": 0.00125, "prestressed": 0.0007, "reinforced": 0.0007}),
    aliases=MappingProxyType(
        {
            "steel": "steel",
            "composite": "steel",
            "steel and composite": "steel",
            "prestressed": "prestressed",
            "prestressed concrete": "prestressed",
            "reinforced": "reinforced",
            "reinforced concrete": "reinforced",
            "filler beam": "reinforced",
            "filler beam and reinforced concrete": "reinforced",
        }
    ),
    L_ref=20.0,
    provenance=Provenance(
        status=VERIFIED,
        source=(
            "eurocode-facts §2.1: doshiipoojaa03/Dynamic-Assessment-of-Rail-Bridge "
            "public/pyscript_main.py damping(); antonioaro/SincBridgeDynamics.jl "
            "src/damping.jl ec1damping"
        ),
        clause="EN 1991-2 6.4.6.3.1, Table 6.6",
    ),
)
"""EN 1991-2 Table 6.6 (VERIFIED). Values as fractions: 0.5 % → 0.005."""


def zeta_table_6_6(material: str, L: float, table: DampingTable66 = TABLE_6_6) -> float:
    """Lower limit of the damping ratio ζ (EN 1991-2 6.4.6.3.1, Table 6.6).

    Parameters
    ----------
    material : str
        ``"steel"`` (also ``"composite"``), ``"prestressed"``, ``"reinforced"`` (also
        ``"filler beam"``); case-insensitive. See ``table.aliases``.
    L : float
        Span length [m].
    table : DampingTable66, optional
        Default :data:`TABLE_6_6`.

    Returns
    -------
    float
        ζ as a fraction of critical (0.01 = 1 %).
    """
    key = table.material_key(material)
    positive("L", L, "m")
    zeta = table.zeta_long[key]
    if table.L_ref > L:
        zeta += table.slope[key] * (table.L_ref - L)
    return float(zeta)


@dataclass(frozen=True)
class DeltaZetaCurve:
    """Additional damping Δζ(L) of EN 1991-2 Figure 6.15 as a rational function, as data.

    Δζ = num(L) / den(L) [%] for L < ``L_max``, 0 otherwise, where ``num`` and ``den`` are
    polynomials with coefficients in ascending powers of L [m].

    Parameters
    ----------
    num : tuple of float
        Numerator coefficients (L⁰, L¹, ...), giving percent.
    den : tuple of float
        Denominator coefficients (L⁰, L¹, ...).
    L_max : float
        Δζ is applied only for L < ``L_max`` [m].
    provenance : Provenance
    """

    num: tuple[float, ...]
    den: tuple[float, ...]
    L_max: float
    provenance: Provenance

    def __post_init__(self) -> None:
        if len(self.num) == 0 or len(self.den) == 0:
            raise ValueError("num, den: expected at least one coefficient each")
        positive("L_max", self.L_max, "m")


DELTA_ZETA_FIGURE_6_15 = DeltaZetaCurve(
    num=(0.0, 0.0187, -0.00064),
    den=(1.0, -0.0441, -0.0044, 0.000255),
    L_max=30.0,
    provenance=Provenance(
        status=UNVERIFIED_SINGLE,
        source=(
            "eurocode-facts §2.2: doshiipoojaa03/Dynamic-Assessment-of-Rail-Bridge "
            "public/pyscript_main.py"
        ),
        clause="EN 1991-2 6.4.6.3.1, Figure 6.15",
        note="applicability conditions (e.g. simply supported spans only) not found",
    ),
)
"""Δζ = (0.0187 L − 0.00064 L²)/(1 − 0.0441 L − 0.0044 L² + 0.000255 L³) [%], L < 30 m
(UNVERIFIED – single source)."""


def delta_zeta(L: float, curve: DeltaZetaCurve = DELTA_ZETA_FIGURE_6_15) -> float:
    """Additional damping Δζ for vehicle–bridge interaction (EN 1991-2 6.4.6.3.1, Fig. 6.15).

    Parameters
    ----------
    L : float
        Span length [m].
    curve : DeltaZetaCurve, optional
        Default :data:`DELTA_ZETA_FIGURE_6_15` (UNVERIFIED – single source).

    Returns
    -------
    float
        Δζ as a fraction of critical; 0 for L ≥ ``curve.L_max`` (30 m).

    Notes
    -----
    The default formula is slightly negative between its numerator root (29.2 m) and 30 m
    (at most −0.006 %); ttbi returns 0 there, since an additional damping cannot reduce the
    Table 6.6 value.
    """
    positive("L", L, "m")
    if curve.L_max <= L:
        return 0.0
    den = float(np.polynomial.polynomial.polyval(L, curve.den))
    if den <= 0.0:
        raise ValueError(
            f"L = {L!r}: the Δζ curve's denominator is {den:g} <= 0 here; check the curve [m]"
        )
    percent = float(np.polynomial.polynomial.polyval(L, curve.num)) / den
    return max(percent, 0.0) / 100.0


def zeta_design(
    material: str,
    L: float,
    additional: bool = False,
    table: DampingTable66 = TABLE_6_6,
    curve: DeltaZetaCurve = DELTA_ZETA_FIGURE_6_15,
) -> float:
    """Damping ratio for the dynamic analysis (EN 1991-2 6.4.6.3.1, Table 6.6 + Figure 6.15).

    Parameters
    ----------
    material : str
        See :func:`zeta_table_6_6`.
    L : float
        Span length [m].
    additional : bool, optional
        Add Δζ (:func:`delta_zeta`) for vehicle–bridge interaction. Default False.
    table : DampingTable66, optional
        Default :data:`TABLE_6_6`.
    curve : DeltaZetaCurve, optional
        Default :data:`DELTA_ZETA_FIGURE_6_15`.

    Returns
    -------
    float
        ζ_total = ζ(Table 6.6) [+ Δζ] as a fraction of critical.
    """
    zeta = zeta_table_6_6(material, L, table)
    if additional:
        zeta += delta_zeta(L, curve)
    return zeta


# =========================================================================== Φ, L_Φ

PHI_PROVENANCE = Provenance(
    status=VERIFIED,
    source=(
        "eurocode-facts §3.1: xcfem/xc SIA module dynamicFactor; Rust tests; French check "
        "table 'act-lm71'; Swedish Abaqus frame script (SS-EN 1991-2 6.4.5.2)"
    ),
    clause="EN 1991-2 6.4.5.2, eqs. (6.4), (6.5)",
)
"""Provenance of :func:`Phi2` and :func:`Phi3`."""


def _phi(L_phi: float, a: float, b: float, cap: float) -> float:
    positive("L_phi", L_phi, "m")
    denom = math.sqrt(L_phi) - 0.2
    if denom <= 0.0:  # only for L_phi <= 0.04 m, far inside the capped range
        return cap
    return float(min(max(a / denom + b, 1.0), cap))


def Phi2(L_phi: float) -> float:
    """Dynamic factor Φ2, carefully maintained track (EN 1991-2 6.4.5.2(2), eq. (6.4)).

    Φ2 = 1.44/(√L_Φ − 0.2) + 0.82 with 1.00 ≤ Φ2 ≤ 1.67 (VERIFIED).

    Parameters
    ----------
    L_phi : float
        Determinant length L_Φ [m] (:func:`determinant_length`).

    Returns
    -------
    float
        Φ2 [-].
    """
    return _phi(L_phi, 1.44, 0.82, 1.67)


def Phi3(L_phi: float) -> float:
    """Dynamic factor Φ3, standard maintenance (EN 1991-2 6.4.5.2(2), eq. (6.5)).

    Φ3 = 2.16/(√L_Φ − 0.2) + 0.73 with 1.00 ≤ Φ3 ≤ 2.00 (VERIFIED).

    Parameters
    ----------
    L_phi : float
        Determinant length L_Φ [m] (:func:`determinant_length`).

    Returns
    -------
    float
        Φ3 [-].
    """
    return _phi(L_phi, 2.16, 0.73, 2.00)


@dataclass(frozen=True)
class DeterminantLengthK:
    """Factor k of L_Φ = k·L_m for continuous main girders (EN 1991-2 Table 6.2), as data.

    Parameters
    ----------
    k : Mapping[int, float]
        Number of spans n → k. The largest key applies to every larger n.
    provenance : Mapping[int, Provenance]
        Number of spans n → provenance of that k (same keys as ``k``).
    """

    k: Mapping[int, float]
    provenance: Mapping[int, Provenance]

    def __post_init__(self) -> None:
        if not self.k or set(self.k) != set(self.provenance):
            raise ValueError(
                f"k keys {sorted(self.k)}: expected a non-empty table with the same keys "
                f"as provenance {sorted(self.provenance)}"
            )
        for n, value in self.k.items():
            if isinstance(n, bool) or not isinstance(n, int) or n < 2:
                raise ValueError(f"k key {n!r}: expected a number of spans >= 2 [-]")
            positive(f"k[{n}]", value, "-")

    def for_spans(self, n: int) -> float:
        """k for n ≥ 2 spans (the largest key applies to all larger n)."""
        keys = sorted(self.k)
        if n < keys[0]:
            raise ValueError(f"n_spans = {n!r}: expected >= {keys[0]} [-]")
        return float(self.k[min(n, keys[-1])])


_K_RECOLLECTION = Provenance(
    status=UNVERIFIED_RECOLLECTION,
    source="eurocode-facts §3.2 (recollection)",
    clause="EN 1991-2 Table 6.2",
)
K_TABLE_6_2 = DeterminantLengthK(
    k=MappingProxyType({2: 1.2, 3: 1.3, 4: 1.4, 5: 1.5}),
    provenance=MappingProxyType(
        {
            2: _K_RECOLLECTION,
            3: Provenance(
                status=VERIFIED,
                source="eurocode-facts §3.2: old xcfem/xc SIA module; Swedish Abaqus script",
                clause="EN 1991-2 Table 6.2",
            ),
            4: _K_RECOLLECTION,
            5: _K_RECOLLECTION,
        }
    ),
)
"""k of EN 1991-2 Table 6.2 for n = 2, 3, 4, ≥5 spans: 1.2, 1.3, 1.4, 1.5. Only k(3) is
VERIFIED."""


def determinant_length(
    spans: Sequence[float], continuous: bool = True, k_table: DeterminantLengthK = K_TABLE_6_2
) -> float:
    """Determinant length L_Φ of a main girder (EN 1991-2 6.4.5.3, Table 6.2).

    Simply supported (one span, or ``continuous=False``): L_Φ = span. Continuous over
    n ≥ 2 spans: L_Φ = k·L_m with L_m = (L1 + … + Ln)/n, and L_Φ ≥ max Li.

    Parameters
    ----------
    spans : sequence of float, length n_spans
        Span lengths [m].
    continuous : bool, optional
        True for a girder continuous over all ``spans``. With False, exactly one span must
        be given (each simply supported span has its own L_Φ).
    k_table : DeterminantLengthK, optional
        Default :data:`K_TABLE_6_2` (k(3) VERIFIED, other k UNVERIFIED – recollection).

    Returns
    -------
    float
        L_Φ [m].
    """
    values = [float(s) for s in spans]
    if not values:
        raise ValueError("spans = []: expected at least one span length [m]")
    all_positive("spans", values, "m")
    if len(values) == 1:
        return values[0]
    if not continuous:
        raise ValueError(
            f"spans = {values!r} with continuous=False: expected one span (each simply "
            "supported span has L_Φ equal to its own length) [m]"
        )
    n = len(values)
    L_m = sum(values) / n
    return max(k_table.for_spans(n) * L_m, max(values))


# =========================================================================== LM71

LM71_PROVENANCE = Provenance(
    status=UNVERIFIED_SINGLE,
    source=(
        "eurocode-facts §3.3: xcfem/xc python_modules/actions/railway_traffic/"
        "EC1_rail_load_models.py (4 × 250 kN at 1.6 m) and the old xc SIA 261 module "
        "(80 kN/m, 0.8 m gap); single project, consistent with universal practice"
    ),
    clause="EN 1991-2 6.3.2, Figure 6.1",
)
"""Provenance of the default values of :class:`LoadModel71`."""

ALPHA_VALUES: tuple[float, ...] = (0.75, 0.83, 0.91, 1.00, 1.10, 1.21, 1.33, 1.46)
"""Allowed classification factors α (EN 1991-2 6.3.2(3)); UNVERIFIED – recollection."""

ALPHA_VALUES_PROVENANCE = Provenance(
    status=UNVERIFIED_RECOLLECTION,
    source="eurocode-facts §3.3 (recollection)",
    clause="EN 1991-2 6.3.2(3)",
)


@dataclass(frozen=True, eq=False)
class LoadModel71:
    """Load Model 71 with classification factor α (EN 1991-2 6.3.2, Figure 6.1).

    ::

        q ─────────────┐  |   |   |   |  ┌─────────────── q
                       │  v   v   v   v  │
        ───────────────┴──┴───┴─┬─┴───┴──┴───────────────
                          -2.4 -0.8 0.8 2.4      x [m] from the group centre
                     ←0.8→              ←0.8→
                 udl_gap = 3.2 m from the centre on each side

    Parameters
    ----------
    alpha : float, optional
        Classification factor α [-], default 1.0. Not restricted to :data:`ALPHA_VALUES`
        (that list is UNVERIFIED – recollection).
    Qvk : float, optional
        Characteristic point load per axle before α [N]; default 250 kN.
    qvk : float, optional
        Characteristic distributed load before α [N/m]; default 80 kN/m.
    axle_spacing : float, optional
        Spacing of the four point loads [m]; default 1.6 m.
    udl_offset : float, optional
        Distance from the outer axles to the start of the distributed load [m];
        default 0.8 m.

    Attributes
    ----------
    point_loads : ndarray, shape (4,)
        α·Qvk for each axle [N].
    point_positions : ndarray, shape (4,)
        Axle positions relative to the centre of the group [m]: −2.4, −0.8, 0.8, 2.4.
    q : float
        α·qvk [N/m], on both sides, of unlimited length.
    udl_gap : float
        Distance from the group centre to the start of the distributed load on each side
        [m]: 1.5·axle_spacing + udl_offset = 3.2 m.

    Notes
    -----
    Default values: UNVERIFIED – single project (:data:`LM71_PROVENANCE`).
    """

    alpha: float = 1.0
    Qvk: float = 250e3
    qvk: float = 80e3
    axle_spacing: float = 1.6
    udl_offset: float = 0.8
    point_loads: FloatArray = field(init=False, repr=False)
    point_positions: FloatArray = field(init=False, repr=False)
    q: float = field(init=False)
    udl_gap: float = field(init=False)

    def __post_init__(self) -> None:
        positive("alpha", self.alpha, "-")
        positive("Qvk", self.Qvk, "N")
        positive("qvk", self.qvk, "N/m")
        positive("axle_spacing", self.axle_spacing, "m")
        non_negative("udl_offset", self.udl_offset, "m")
        loads = np.full(4, self.alpha * self.Qvk)
        positions = (np.arange(4, dtype=np.float64) - 1.5) * self.axle_spacing
        loads.setflags(write=False)
        positions.setflags(write=False)
        object.__setattr__(self, "point_loads", loads)
        object.__setattr__(self, "point_positions", positions)
        object.__setattr__(self, "q", self.alpha * self.qvk)
        object.__setattr__(self, "udl_gap", 1.5 * self.axle_spacing + self.udl_offset)


# =========================================================================== n0 limits

CLAUSE_FIGURE_6_10 = "EN 1991-2 6.4.4, Figure 6.10"

MAXIMUM_SPEED_FACTOR = 1.2
"""The speeds of a dynamic analysis reach this factor times the maximum line speed at the
site (EN 1991-2 6.4.6.2(1)) [-]."""


def maximum_design_speed(line_speed: float) -> float:
    """Largest speed of the dynamic analysis, ``1.2 × V`` (EN 1991-2 6.4.6.2(1)) [m/s].

    Parameters
    ----------
    line_speed : float
        Maximum line speed at the site V [m/s] (or km/h: the factor keeps the unit).
    """
    positive("line_speed", line_speed, "m/s")
    return MAXIMUM_SPEED_FACTOR * float(line_speed)


N0_L_MIN = 4.0
"""Lower end of the span range of EN 1991-2 Figure 6.10 [m] (believed range 4–100 m)."""

N0_L_MAX = 100.0
"""Upper end of the span range of EN 1991-2 Figure 6.10 [m]."""

N0_LIMITS_PROVENANCE = Provenance(
    status=VERIFIED,
    source=(
        "eurocode-facts §3.4: bacadra/bacadra bacadra/bicad/railb/ecode.py vibration_limit; "
        "French check table 'act-freq-ferro'; Rust test; NTC18 module (its −0.902 exponent is "
        "a bug)"
    ),
    clause=CLAUSE_FIGURE_6_10,
    note="range 4 m ≤ L ≤ 100 m is believed, not verified",
)


def _check_fig_6_10_range(L: float) -> None:
    if not (isinstance(L, int | float) and math.isfinite(L) and N0_L_MIN <= L <= N0_L_MAX):
        raise ValueError(
            f"L = {L!r}: expected {N0_L_MIN:g} <= L <= {N0_L_MAX:g} [m] "
            "(EN 1991-2 Figure 6.10 is not defined outside this range)"
        )


def n0_upper(L: float) -> float:
    """Upper limit of the first natural frequency n0 (EN 1991-2 6.4.4, Figure 6.10).

    n0 = 94.76·L^−0.748 (VERIFIED).

    Parameters
    ----------
    L : float
        Span length [m], 4 ≤ L ≤ 100; outside this range ``ValueError`` is raised.

    Returns
    -------
    float
        n0,upper [Hz].
    """
    _check_fig_6_10_range(L)
    return float(94.76 * L**-0.748)


def n0_lower(L: float) -> float:
    """Lower limit of the first natural frequency n0 (EN 1991-2 6.4.4, Figure 6.10).

    n0 = 80/L for 4 ≤ L ≤ 20 m; n0 = 23.58·L^−0.592 for 20 < L ≤ 100 m (VERIFIED).

    Parameters
    ----------
    L : float
        Span length [m], 4 ≤ L ≤ 100; outside this range ``ValueError`` is raised.

    Returns
    -------
    float
        n0,lower [Hz].
    """
    _check_fig_6_10_range(L)
    if L <= 20.0:
        return 80.0 / L
    return float(23.58 * L**-0.592)


def n0_within_limits(n0: float, L: float) -> bool:
    """Whether n0 lies within the limits of EN 1991-2 6.4.4, Figure 6.10 (bounds included).

    Parameters
    ----------
    n0 : float
        First natural bending frequency [Hz].
    L : float
        Span length [m], 4 ≤ L ≤ 100 (``ValueError`` outside).

    Returns
    -------
    bool
        ``n0_lower(L) <= n0 <= n0_upper(L)``.
    """
    positive("n0", n0, "Hz")
    return n0_lower(L) <= n0 <= n0_upper(L)


N0_DEFLECTION_COEFFICIENT = 17.75
"""Coefficient of n0 = 17.75/√δ0 with δ0 in mm [Hz·mm^½] (EN 1991-2 6.4.4, eq. (6.3)?);
UNVERIFIED – single source (Rust test comment, eurocode-facts §3.4)."""


def n0_simply_supported_from_deflection(
    delta0: float, coefficient: float = N0_DEFLECTION_COEFFICIENT
) -> float:
    """First bending frequency of a simply supported span from its deflection (EN 1991-2 6.4.4).

    n0 = 17.75/√δ0 with δ0 in mm (UNVERIFIED – single source).

    Parameters
    ----------
    delta0 : float
        Midspan deflection under permanent actions [m] (converted to mm internally).
    coefficient : float, optional
        Default :data:`N0_DEFLECTION_COEFFICIENT` = 17.75 [Hz·mm^½].

    Returns
    -------
    float
        n0 [Hz].
    """
    positive("delta0", delta0, "m")
    positive("coefficient", coefficient, "Hz·mm^0.5")
    return float(coefficient / math.sqrt(delta0 * 1000.0))


# =========================================================================== Figure 6.9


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


# =========================================================================== resonance


def resonance_speeds(f: float, D: float, i_max: int = 4) -> FloatArray:
    """Resonance speeds v_i = f·D/i (EN 1991-2 6.4.6.2, Annex E).

    Parameters
    ----------
    f : float
        Natural frequency [Hz].
    D : float
        Regular spacing of the axle groups (coach length) [m].
    i_max : int, optional
        Highest order i (default 4).

    Returns
    -------
    ndarray, shape (i_max,)
        v_i for i = 1 .. i_max [m/s], decreasing.
    """
    positive("f", f, "Hz")
    positive("D", D, "m")
    if isinstance(i_max, bool) or not isinstance(i_max, int) or i_max < 1:
        raise ValueError(f"i_max = {i_max!r}: expected an integer >= 1 [-]")
    return f * D / np.arange(1, i_max + 1, dtype=np.float64)


# =========================================================================== 6.4.6.5, Annex C


def phi_dyn_prime(y_dyn_max: float, y_stat_max: float) -> float:
    """Dynamic increment φ'_dyn = max|y_dyn/y_stat| − 1 (EN 1991-2 6.4.6.5(3), eq. (6.14)?).

    UNVERIFIED – recollection (eurocode-facts §3.7).

    Parameters
    ----------
    y_dyn_max : float
        Maximum dynamic response (any load effect, any unit) over the speed range.
    y_stat_max : float
        Corresponding maximum static response, same unit, non-zero.

    Returns
    -------
    float
        φ'_dyn [-]; it may be negative if the dynamic response is smaller than the static
        one (no clamping).
    """
    if not (isinstance(y_dyn_max, int | float) and math.isfinite(y_dyn_max)):
        raise ValueError(f"y_dyn_max = {y_dyn_max!r}: expected a finite number")
    if not (isinstance(y_stat_max, int | float) and math.isfinite(y_stat_max) and y_stat_max):
        raise ValueError(f"y_stat_max = {y_stat_max!r}: expected a finite non-zero number")
    return abs(y_dyn_max / y_stat_max) - 1.0


@dataclass(frozen=True)
class AnnexCCoefficients:
    """Constants of the real-train dynamic factor 1 + φ' + ½φ'' (EN 1991-2 Annex C), as data.

    φ' = K/(1 − K + K⁴) for K < ``K_limit``, ``phi_prime_cap`` otherwise, with
    K = v/(2·L_Φ·n0). φ'' = (α/100)·[a1·e^(−(L_Φ/L1)²) + a2·(L_Φ·n0/speed_ref − 1)·
    e^(−(L_Φ/L2)²)] ≥ 0, with α = v/``v_alpha`` for v ≤ ``v_alpha``, else 1.

    Parameters
    ----------
    K_limit : float
        [-] (0.76).
    phi_prime_cap : float
        [-] (1.325).
    v_alpha : float
        [m/s] (22).
    a1, a2 : float
        [-] (56, 50).
    L1, L2 : float
        [m] (10, 20).
    speed_ref : float
        Reference value of the product L_Φ·n0 [m/s] (80).
    provenance : Provenance
    """

    K_limit: float
    phi_prime_cap: float
    v_alpha: float
    a1: float
    a2: float
    L1: float
    L2: float
    speed_ref: float
    provenance: Provenance

    def __post_init__(self) -> None:
        for name in ("K_limit", "phi_prime_cap", "v_alpha", "L1", "L2", "speed_ref"):
            positive(name, getattr(self, name), "see AnnexCCoefficients")


ANNEX_C = AnnexCCoefficients(
    K_limit=0.76,
    phi_prime_cap=1.325,
    v_alpha=22.0,
    a1=56.0,
    a2=50.0,
    L1=10.0,
    L2=20.0,
    speed_ref=80.0,
    provenance=Provenance(
        status=UNVERIFIED_RECOLLECTION,
        source="eurocode-facts §3.6 (recollection)",
        clause="EN 1991-2 Annex C",
    ),
)
"""Annex C constants (UNVERIFIED – recollection)."""


def phi_prime(
    v: float, L_phi: float, n0: float, coefficients: AnnexCCoefficients = ANNEX_C
) -> float:
    """Dynamic increment φ' for real trains (EN 1991-2 Annex C (C.1)–(C.2)?).

    φ' = K/(1 − K + K⁴) for K < 0.76, φ' = 1.325 for K ≥ 0.76, K = v/(2·L_Φ·n0).
    UNVERIFIED – recollection.

    Parameters
    ----------
    v : float
        Speed [m/s].
    L_phi : float
        Determinant length [m].
    n0 : float
        First natural bending frequency of the loaded bridge [Hz].
    coefficients : AnnexCCoefficients, optional
        Default :data:`ANNEX_C`.

    Returns
    -------
    float
        φ' [-].
    """
    non_negative("v", v, "m/s")
    positive("L_phi", L_phi, "m")
    positive("n0", n0, "Hz")
    K = v / (2.0 * L_phi * n0)
    if coefficients.K_limit <= K:
        return coefficients.phi_prime_cap
    return float(K / (1.0 - K + K**4))


def phi_double_prime(
    v: float, L_phi: float, n0: float, coefficients: AnnexCCoefficients = ANNEX_C
) -> float:
    """Dynamic increment φ'' for track irregularities (EN 1991-2 Annex C (C.3)–(C.4)?).

    φ'' = (α/100)·[56·e^(−(L_Φ/10)²) + 50·(L_Φ·n0/80 − 1)·e^(−(L_Φ/20)²)] ≥ 0,
    α = v/22 for v ≤ 22 m/s, α = 1 otherwise. UNVERIFIED – recollection.

    Parameters
    ----------
    v : float
        Speed [m/s].
    L_phi : float
        Determinant length [m].
    n0 : float
        First natural bending frequency of the loaded bridge [Hz].
    coefficients : AnnexCCoefficients, optional
        Default :data:`ANNEX_C`.

    Returns
    -------
    float
        φ'' [-], never negative.
    """
    non_negative("v", v, "m/s")
    positive("L_phi", L_phi, "m")
    positive("n0", n0, "Hz")
    c = coefficients
    alpha = v / c.v_alpha if v <= c.v_alpha else 1.0
    value = (alpha / 100.0) * (
        c.a1 * math.exp(-((L_phi / c.L1) ** 2))
        + c.a2 * (L_phi * n0 / c.speed_ref - 1.0) * math.exp(-((L_phi / c.L2) ** 2))
    )
    return max(value, 0.0)
