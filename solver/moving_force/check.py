"""The Eurocode dynamic design check of a bridge, end to end.

:func:`run_eurocode_check` computes the bridge modes once, runs the moving-force sweep of
every train over the speed range (refined around resonances), the static HSLM and LM71
responses, and turns them into the EN 1990 A2 / EN 1991-2 checks. Everything is SI.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from solver._threads import single_threaded_blas
from solver._validate import non_negative, positive
from solver.eurocode.checks import (
    COMFORT_HSLM,
    DECK_ACCELERATION,
    CheckResult,
    check_comfort_dynamic,
    check_comfort_lm71,
    check_deck_acceleration,
    check_deck_end_displacements,
    check_deflection_l600,
    nan_argmax,
    verdict,
)
from solver.eurocode.en1990_a2 import (
    FIGURE_A2_3_DEFAULT,
    SPAN_FACTORS,
    FigureA23Table,
    SpanFactors,
    b_v,
    gamma_deck,
)
from solver.eurocode.en1991_2 import (
    ANNEX_F_TABLES,
    DECK_END_LIMITS,
    N0_L_MAX,
    N0_L_MIN,
    READINGS,
    AnnexFTable,
    AnnexFVerdict,
    DeckEndLimits,
    DynamicAnalysisDecision,
    LoadModel71,
    Phi2,
    Phi3,
    annex_f_verdict,
    determinant_length,
    dynamic_analysis_required,
    maximum_design_speed,
    n0_lower,
    n0_upper,
)
from solver.model.bridge import Bridge, in_span
from solver.model.trains import Train
from solver.moving_force.deck_ends import lm71_end_rotations
from solver.moving_force.load_effects import DesignLoadEffect, design_load_effects
from solver.moving_force.modal import ModalBasis, compute_modes
from solver.moving_force.solver import (
    MovingForceSolver,
    ProgressCallback,
    SweepResult,
    SweepSettings,
    deck_points,
    sweep,
)
from solver.moving_force.span_peaks import SpanPeak, governing_pairs, span_peaks
from solver.moving_force.static import (
    influence_nodal,
    lm71_envelope,
    lm71_forces,
    static_train_envelope,
    static_train_forces,
)
from solver.moving_force.variants import (
    NOMINAL,
    BridgeVariant,
    VariantOutcome,
    envelope_checks,
    envelope_of,
)
from solver.provenance import USER_DATA
from solver.units import kmh_to_ms

__all__ = [
    "FINE_FACTOR",
    "DynamicFactor",
    "EurocodeCheckInput",
    "EurocodeCheckResult",
    "FrequencyLimitCheck",
    "run_eurocode_check",
]


FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

log = logging.getLogger(__name__)

TrackType = Literal["slab", "ballasted"]

FINE_FACTOR = 5
"""The fine deck grid for static responses and governing passages has this many times the
intervals of the sweep grid [-]."""


@dataclass(frozen=True)
class EurocodeCheckInput:
    """Everything the Eurocode check needs (SI units).

    Parameters
    ----------
    bridge : Bridge
        Spans, sections, supports and damping.
    trains : tuple of Train
        Trains of the dynamic analysis (usually HSLM-A1..A10).
    speeds : tuple of float
        Speed grid [m/s], e.g. 5 km/h steps up to 1.2 × line speed.
    line_speed : float
        Maximum line speed at the site V [m/s] (Figure A2.3, Figure 6.9).
    track : {"slab", "ballasted"}
        Track type: deck acceleration limit 5.0 or 3.5 m/s².
    comfort_level : str
        "very good", "good" or "acceptable" (EN 1990 Table A2.9).
    f_max : float, optional
        Mode cut-off frequency [Hz]; default max(30 Hz, 1.5 f1, f3).
    n_modes : int, optional
        Number of modes; overrides ``f_max``.
    alpha : float
        Classification factor of LM71 for the L/600 check [-].
    dynamic_factor : {"Phi2", "Phi3"}
        Φ2 (carefully maintained track) or Φ3 (standard maintenance) on LM71.
    points_per_span : int
        Deck output points per span (intervals).
    refine : bool
        Refine the speed grid around resonances.
    acceleration_limit : float, optional
        Overrides the deck acceleration limit [m/s²].
    figure_a23 : FigureA23Table
        Figure A2.3 curves (editable; default ``FIGURE_A2_3_DEFAULT`` of ``en1990_a2``).
    span_factors : SpanFactors
        Figure A2.3 span factors.
    settings : SweepSettings
        Numerics of the moving-force sweep.
    speeds_listed : bool
        True when the speeds are the user's own list, not a grid: no warning about the step
        between them (the resonance refinement runs all the same).
    variants : tuple of BridgeVariant
        Bounds of mass and stiffness (EN 1991-2 6.4.6.3.2–3): with any, the check is run for
        the nominal bridge and each variant, and every result is the envelope over them,
        naming the governing variant (:mod:`solver.moving_force.variants`).
    torsion_frequency : float, optional
        First torsional frequency nT [Hz] for EN 1991-2 Figure 6.9; unknown by default.
    carefully_maintained_track, axle_loads_distributed : bool, optional
        Annex F conditions (carefully maintained track; axle loads distributed over ≥ 2.5 m);
        unknown by default.
    figure_6_9_reading : {"detailed", "simplified"}
        Which reading of Figure 6.9 the decision uses (information only).
    annex_f_tables : tuple of AnnexFTable
        EN 1991-2 Tables F.1/F.2 (cells replaceable).
    deck_end_e : float, optional
        Neutral axis to the top of the deck e [m]: the deck-end checks of δH = θ·e
        (EN 1991-2 6.5.4.5.2) at every deck end; None (default): not checked.
    deck_end_overhang : float, optional
        Length a of the deck beyond its end bearings [m]: the checks of δV = θ·a; None
        (default): not checked.
    deck_end_track_bridge_interaction : bool
        The δH limit where the combined response of track and bridge is taken into account
        (True, default: 8 mm) or not (False: 10 mm).
    deck_end_limits : DeckEndLimits
        The δH and δV limits (replaceable; default ``DECK_END_LIMITS``).
    load_effects : bool
        Track the bending moments and shears in the sweep and give the design load effects
        (default). False skips both (the limit checks are the same, bit for bit): for the
        heights a sizing search tries on its way.
    """

    bridge: Bridge
    trains: tuple[Train, ...]
    speeds: tuple[float, ...]
    line_speed: float
    track: TrackType = "slab"
    comfort_level: str = "very good"
    f_max: float | None = None
    n_modes: int | None = None
    alpha: float = 1.0
    dynamic_factor: Literal["Phi2", "Phi3"] = "Phi3"
    points_per_span: int = 10
    refine: bool = True
    acceleration_limit: float | None = None
    figure_a23: FigureA23Table = FIGURE_A2_3_DEFAULT
    span_factors: SpanFactors = SPAN_FACTORS
    settings: SweepSettings = field(default_factory=SweepSettings)
    variants: tuple[BridgeVariant, ...] = ()
    speeds_listed: bool = False
    torsion_frequency: float | None = None
    carefully_maintained_track: bool | None = None
    axle_loads_distributed: bool | None = None
    figure_6_9_reading: Literal["detailed", "simplified"] = "detailed"
    annex_f_tables: tuple[AnnexFTable, ...] = ANNEX_F_TABLES
    deck_end_e: float | None = None
    deck_end_overhang: float | None = None
    deck_end_track_bridge_interaction: bool = True
    deck_end_limits: DeckEndLimits = DECK_END_LIMITS
    load_effects: bool = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "trains", tuple(self.trains))
        object.__setattr__(self, "speeds", tuple(float(v) for v in self.speeds))
        object.__setattr__(self, "variants", tuple(self.variants))
        names = [v.name for v in self.variants]
        if NOMINAL.name in names or len(set(names)) != len(names):
            raise ValueError(
                f"variants = {names!r}: expected distinct names other than {NOMINAL.name!r}"
            )
        if not self.trains:
            raise ValueError("trains = (): expected at least one train")
        if not self.speeds or any(not (v > 0 and math.isfinite(v)) for v in self.speeds):
            raise ValueError(
                f"speeds = {self.speeds!r}: expected one or more positive speeds [m/s]"
            )
        if not (self.line_speed > 0):
            raise ValueError(f"line_speed = {self.line_speed!r}: expected a positive speed [m/s]")
        if self.track not in ("slab", "ballasted"):
            raise ValueError(f"track = {self.track!r}: expected 'slab' or 'ballasted'")
        if self.dynamic_factor not in ("Phi2", "Phi3"):
            raise ValueError(f"dynamic_factor = {self.dynamic_factor!r}: expected 'Phi2' or 'Phi3'")
        b_v(self.comfort_level)  # raises for an unknown level
        if self.figure_6_9_reading not in READINGS:
            raise ValueError(
                f"figure_6_9_reading = {self.figure_6_9_reading!r}: expected one of {READINGS}"
            )
        nT = self.torsion_frequency
        if nT is not None and not (nT > 0 and math.isfinite(nT)):
            raise ValueError(f"torsion_frequency = {nT!r}: expected a positive frequency [Hz]")
        _validate_deck_end(self)


def _validate_deck_end(inp: EurocodeCheckInput) -> None:
    """The deck-end inputs: e > 0 and a >= 0 [m] where given."""
    if inp.deck_end_e is not None:
        positive("deck_end_e", inp.deck_end_e, "m")
    if inp.deck_end_overhang is not None:
        non_negative("deck_end_overhang", inp.deck_end_overhang, "m")


@dataclass(frozen=True)
class DynamicFactor:
    """Dynamic increment of one train: φ'_dyn = max y_dyn / y_stat − 1 (EN 1991-2 6.4.6.5).

    Attributes
    ----------
    train : str
    phi_dyn : float
        Largest ratio over speeds and spans of the span's largest dynamic deflection to its
        largest static deflection under the same train, minus one [-].
    speed : float
        Governing speed [m/s].
    span : int
        Governing span (from 1).
    static_deflection : float
        Largest static deflection of that span under the train [m].
    """

    train: str
    phi_dyn: float
    speed: float
    span: int
    static_deflection: float


@dataclass(frozen=True)
class FrequencyLimitCheck:
    """First frequency of the bridge against the Figure 6.10 band of one span (information).

    ``within`` is None where the span lies outside the figure's 4–100 m range.
    """

    span: int
    L: float
    n0: float
    n0_lower: float | None
    n0_upper: float | None
    within: bool | None


@dataclass(frozen=True, eq=False)
class EurocodeCheckResult:
    """Outcome of :func:`run_eurocode_check`.

    Attributes
    ----------
    input : EurocodeCheckInput
    basis : ModalBasis
        The modes used.
    sweep : SweepResult
        Moving-force envelopes.
    checks : tuple of CheckResult
        The design checks with their verdicts.
    dynamic_factors : tuple of DynamicFactor
        φ'_dyn of each train.
    lm71_deflection : ndarray, shape (n_points,)
        Largest static deflection under α·LM71 (no Φ) at the deck points [m].
    Phi : float
        The dynamic factor applied to LM71 [-].
    L_phi : float
        Determinant length [m].
    frequency_limits : tuple of FrequencyLimitCheck
    decision : DynamicAnalysisDecision
        Whether EN 1991-2 Figure 6.9 asks for a dynamic analysis (information: the analysis
        is run whatever it says), with the reading used and the path taken.
    warnings : tuple of str
    design_load_effects : tuple of DesignLoadEffect
        Design bending moments and shears of every span (EN 1991-2 6.4.6.5(3)).
    span_peaks : tuple of SpanPeak
        The largest deck acceleration and displacement of every span, with the governing
        train, speed and position (on the fine deck grid).
    variants : tuple of VariantOutcome
        With bridge variants: the nominal bridge and each variant with its first frequency
        and verdict; ``checks``, ``span_peaks`` and ``design_load_effects`` are then the
        envelope over them, the rest (modes, envelopes, φ'dyn) is the nominal bridge's.
    annex_f : AnnexFVerdict or None
        The EN 1991-2 Annex F simplified verdict (information), for a single simply
        supported span; None otherwise.
    """

    input: EurocodeCheckInput
    basis: ModalBasis
    sweep: SweepResult
    checks: tuple[CheckResult, ...]
    dynamic_factors: tuple[DynamicFactor, ...]
    lm71_deflection: FloatArray
    Phi: float
    L_phi: float
    frequency_limits: tuple[FrequencyLimitCheck, ...]
    decision: DynamicAnalysisDecision
    warnings: tuple[str, ...]
    design_load_effects: tuple[DesignLoadEffect, ...] = ()
    span_peaks: tuple[SpanPeak, ...] = ()
    variants: tuple[VariantOutcome, ...] = ()
    annex_f: AnnexFVerdict | None = None

    @property
    def passed(self) -> bool:
        """True when every check that decides passes (:func:`solver.eurocode.checks.verdict`)."""
        return verdict(self.checks)

    def train_utilisations(self) -> list[tuple[str, str, float]]:
        """``(train, check key, utilisation)`` of every train for the deck acceleration (its
        largest acceleration over speeds and points against the limit) and the HSLM comfort
        deflection (its largest dynamic deflection in each span against that span's limit),
        on the sweep's grid of deck points."""
        sw = self.sweep
        out: list[tuple[str, str, float]] = []
        acc = next((c for c in self.checks if c.key == DECK_ACCELERATION.key), None)
        comfort = {c.span: c.limit for c in self.checks if c.key == COMFORT_HSLM.key}
        supports = self.input.bridge.support_positions
        span_max, _ = _span_maxima(supports, sw.x, sw.max_displacement)
        for i, name in enumerate(sw.train_names):
            if acc is not None:
                a = float(np.nanmax(sw.max_acceleration[i]))
                out.append((str(name), DECK_ACCELERATION.key, a / acc.limit))
            if comfort:
                u = max(
                    float(np.nanmax(span_max[i, :, s - 1])) / lim
                    for s, lim in comfort.items()
                    if s is not None
                )
                out.append((str(name), COMFORT_HSLM.key, u))
        return out

    def checks_frame(self) -> pd.DataFrame:
        """One row per check (SI units)."""
        return pd.DataFrame([c.to_dict() for c in self.checks])


def _span_maxima(
    supports: FloatArray, x: FloatArray, values: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """Largest ``values`` (..., n_points) inside each span and where: shapes (..., n_spans)."""
    n_spans = supports.size - 1
    vmax = np.empty((*values.shape[:-1], n_spans))
    xmax = np.empty_like(vmax)
    for s in range(n_spans):
        inside = np.flatnonzero(in_span(x, supports, s))
        sub = values[..., inside]
        i = np.argmax(np.nan_to_num(sub, nan=-np.inf), axis=-1)
        vmax[..., s] = np.take_along_axis(sub, i[..., None], axis=-1)[..., 0]
        xmax[..., s] = x[inside][i]
    return vmax, xmax


def _warnings(inp: EurocodeCheckInput, basis: ModalBasis) -> list[str]:
    out: list[str] = []
    v = np.array(inp.speeds)
    if v.max() < maximum_design_speed(inp.line_speed) * (1 - 1e-6):
        out.append(
            f"the speed range ends at {v.max() * 3.6:.1f} km/h, below 1.2 × line speed = "
            f"{maximum_design_speed(inp.line_speed) * 3.6:.1f} km/h (EN 1991-2 6.4.6.2)"
        )
    if (
        not inp.speeds_listed
        and v.size >= 2
        and np.max(np.diff(np.sort(v))) > kmh_to_ms(5.0) * (1 + 1e-6)
    ):
        out.append("the speed step is larger than 5 km/h; resonance refinement is relied upon")
    if inp.n_modes is not None and basis.frequencies[-1] < 30.0:
        out.append(
            f"n_modes = {inp.n_modes} covers modes up to {basis.frequencies[-1]:.1f} Hz, below "
            "the 30 Hz asked by EN 1990 A2.4.4.2.1(4)"
        )
    return out


def _lm71_factor(bridge: Bridge, inp: EurocodeCheckInput) -> tuple[float, float, str]:
    """Determinant length L_Φ [m], the dynamic factor Φ2 or Φ3 and its symbol (6.4.5.2)."""
    spans = bridge.span_lengths
    L_phi = (
        determinant_length(spans.tolist(), continuous=True)
        if bridge.continuous and bridge.n_spans > 1
        else float(spans.max())
    )
    if inp.dynamic_factor == "Phi2":
        return float(L_phi), float(Phi2(L_phi)), "Φ2"
    return float(L_phi), float(Phi3(L_phi)), "Φ3"


def _dynamic_factors(
    inp: EurocodeCheckInput,
    result: SweepResult,
    dyn_span: FloatArray,
    stat_span: FloatArray,
) -> list[DynamicFactor]:
    """φ'_dyn of every train: its largest ratio of dynamic to static span deflection, − 1."""
    factors = []
    for i, t in enumerate(inp.trains):
        ratio = dyn_span[i] / stat_span[i][None, :]
        k, s = nan_argmax(ratio)
        factors.append(
            DynamicFactor(
                t.name,
                float(ratio[k, s] - 1.0),
                float(result.speeds[k]),
                int(s) + 1,
                float(stat_span[i, s]),
            )
        )
    return factors


def _governing_fine(
    inp: EurocodeCheckInput, result: SweepResult, fine: MovingForceSolver, n_fine: int
) -> tuple[IntArray, FloatArray, FloatArray]:
    """Deck accelerations and displacements on the fine grid at the speeds where each train
    gives some span its largest acceleration or displacement: the indices of those speeds in
    ``result.speeds`` (ascending) and the envelopes at them, shape (n_trains, n_those,
    n_fine), NaN where a train was not run again. Only those speeds: the other columns would
    be NaN alone (a few MB for a refined sweep, each written and scanned)."""
    supports = inp.bridge.support_positions
    pairs = governing_pairs(result.x, supports, (result.max_acceleration, result.max_displacement))
    cols = np.unique(np.array([k for _, k in pairs], dtype=np.int64))
    shape = (result.max_acceleration.shape[0], cols.size, n_fine)
    acc_fine = np.full(shape, np.nan)
    dis_fine = np.full(shape, np.nan)
    for i, k in pairs:
        # one passage per call: a speed band's load step depends on the speeds run together
        U, A = fine.envelopes([inp.trains[i]], [result.speeds[k]])
        c = int(np.searchsorted(cols, k))
        acc_fine[i, c] = A[0, 0]
        dis_fine[i, c] = U[0, 0]
    return cols, acc_fine, dis_fine


def _comfort_checks(
    inp: EurocodeCheckInput,
    result: SweepResult,
    fine: MovingForceSolver,
    fine_x: FloatArray,
    lm71_1: FloatArray,
    dyn_span: FloatArray,
    dyn_xspan: FloatArray,
    Phi: float,
    phi_name: str,
) -> list[CheckResult]:
    """The comfort-deflection checks (EN 1990 A2.4.4.3): Φ·LM71 and the dynamic HSLM ones.

    Each dynamic check is evaluated again on the fine grid for its governing passage.
    Raises ValueError where Figure A2.3 does not cover the bridge.
    """
    bridge = inp.bridge
    supports = bridge.support_positions
    spans = bridge.span_lengths
    bv = b_v(inp.comfort_level)
    c_max, c_x = _span_maxima(supports, fine_x, lm71_1)
    checks = check_comfort_lm71(
        spans,
        c_max,
        c_x,
        Phi,
        phi_name,
        inp.line_speed,
        bridge.continuous,
        bv,
        inp.figure_a23,
        inp.span_factors,
    )
    coarse = check_comfort_dynamic(
        result.train_names,
        result.speeds,
        dyn_span,
        dyn_xspan,
        spans,
        inp.line_speed,
        bridge.continuous,
        bv,
        inp.figure_a23,
        inp.span_factors,
    )
    for c in coarse:
        if c.train is None or c.speed is None or c.span is None:
            continue
        t = inp.trains[result.train_names.index(c.train)]
        U, _ = fine.envelopes([t], [c.speed])
        inside = in_span(fine_x, supports, c.span - 1)
        j = int(np.argmax(np.where(inside, U[0, 0], -np.inf)))
        checks.append(c.with_value(float(U[0, 0, j]), position=float(fine_x[j])))
    return checks


def _frequency_limits(bridge: Bridge, n0: float) -> tuple[FrequencyLimitCheck, ...]:
    """n0 of the bridge against the Figure 6.10 limits of every span (none outside their range)."""
    flims = []
    for s, L in enumerate(bridge.span_lengths):
        if N0_L_MIN <= L <= N0_L_MAX:
            lo, hi = n0_lower(float(L)), n0_upper(float(L))
            flims.append(FrequencyLimitCheck(s + 1, float(L), n0, lo, hi, lo <= n0 <= hi))
        else:
            flims.append(FrequencyLimitCheck(s + 1, float(L), n0, None, None, None))
    return tuple(flims)


def _simply_supported(bridge: Bridge) -> bool:
    """One span on rigid, rotation-free supports (the simple structure of Figure 6.9)."""
    return bridge.n_spans == 1 and all(
        math.isinf(sp.k_vertical) and sp.k_rotation == 0.0 for sp in bridge.supports
    )


def _annex_f_verdict(inp: EurocodeCheckInput, n0: float) -> AnnexFVerdict | None:
    """EN 1991-2 Annex F for a single simply supported span (None for any other bridge)."""
    bridge = inp.bridge
    if not _simply_supported(bridge) or bridge.damping <= 0:
        return None
    L = float(bridge.span_lengths[0])
    a_max = inp.acceleration_limit if inp.acceleration_limit is not None else gamma_deck(inp.track)
    return annex_f_verdict(
        inp.line_speed,
        L,
        n0,
        bridge.damping,
        min(seg.mass for seg in bridge.spans[0].segments),
        a_max,
        simply_supported=True,
        n0_upper=n0_upper(L) if N0_L_MIN <= L <= N0_L_MAX else None,
        carefully_maintained_track=inp.carefully_maintained_track,
        alpha=inp.alpha,
        axle_loads_distributed=inp.axle_loads_distributed,
        tables=inp.annex_f_tables,
    )


def _analysis_decision(
    inp: EurocodeCheckInput, n0: float, annex_f: AnnexFVerdict | None = None
) -> DynamicAnalysisDecision:
    """Figure 6.9: whether a dynamic analysis is required for this bridge and line speed."""
    bridge = inp.bridge
    return dynamic_analysis_required(
        inp.line_speed,
        float(bridge.span_lengths.max()),
        n0,
        continuous=bridge.continuous and bridge.n_spans > 1,
        simple_structure=_simply_supported(bridge),
        nT=inp.torsion_frequency,
        annex_f=annex_f,
        reading=inp.figure_6_9_reading,
    )


def _design_load_effects(
    inp: EurocodeCheckInput,
    basis: ModalBasis,
    result: SweepResult,
    L_phi: float,
    Phi: float,
) -> list[DesignLoadEffect]:
    """Design moments and shears of every span from the sweep's force envelopes (6.4.6.5)."""
    fo = result.forces
    if fo is None or result.max_moment is None or result.max_shear is None:
        return []
    mesh = basis.mesh
    return design_load_effects(
        fo,
        inp.bridge.support_positions,
        result.train_names,
        result.speeds,
        result.max_moment,
        result.min_moment,
        result.max_shear,
        [static_train_forces(mesh, fo, t) for t in inp.trains],
        lm71_forces(mesh, fo, LoadModel71(alpha=inp.alpha)),
        Phi,
        L_phi,
        float(basis.frequencies[0]),
        float(max(inp.speeds)),
    )


def _deck_end_checks(
    inp: EurocodeCheckInput, basis: ModalBasis, Phi: float, phi_name: str
) -> list[CheckResult]:
    """δH and δV at every deck end under α·LM71·Φ (EN 1991-2 6.5.4.5.2), where asked."""
    if inp.deck_end_e is None and inp.deck_end_overhang is None:
        return []
    rot = lm71_end_rotations(basis.mesh, LoadModel71(alpha=inp.alpha))
    return check_deck_end_displacements(
        [end.x for end in rot.ends],
        [end.span for end in rot.ends],
        [end.side for end in rot.ends],
        rot.max_abs.tolist(),
        inp.deck_end_e,
        inp.deck_end_overhang,
        inp.line_speed,
        inp.deck_end_track_bridge_interaction,
        inp.alpha,
        Phi,
        phi_name,
        inp.deck_end_limits,
    )


@single_threaded_blas
def run_eurocode_check(
    inp: EurocodeCheckInput,
    basis: ModalBasis | None = None,
    progress: ProgressCallback | None = None,
) -> EurocodeCheckResult:
    """Run the moving-force design check of one bridge.

    Parameters
    ----------
    inp : EurocodeCheckInput
    basis : ModalBasis, optional
        Modes already computed for ``inp.bridge`` (computed here otherwise).
    progress : callable, optional
        ``progress(done, total)`` in train passages.

    Returns
    -------
    EurocodeCheckResult
    """
    if inp.variants:
        return _run_variants(inp, progress)
    bridge = inp.bridge
    if basis is None:
        basis = compute_modes(bridge, f_max=inp.f_max, n_modes=inp.n_modes)
    x = deck_points(bridge, inp.points_per_span)
    result = sweep(
        basis,
        inp.trains,
        inp.speeds,
        x=x,
        settings=dataclasses.replace(inp.settings, internal_forces=inp.load_effects),
        refine=inp.refine,
        progress=progress,
    )
    mesh = basis.mesh
    supports = bridge.support_positions
    # a fine deck grid (the sweep grid is a subset) for static responses and for the
    # governing passages, so that check values do not depend on the coarse point spacing
    fine_x = deck_points(bridge, FINE_FACTOR * inp.points_per_span)
    coarse_in_fine = np.searchsorted(fine_x, x)
    G = influence_nodal(mesh, fine_x)

    L_phi, Phi, phi_name = _lm71_factor(bridge, inp)
    lm71_a = lm71_envelope(mesh, fine_x, LoadModel71(alpha=inp.alpha), G=G).max_abs
    lm71_1 = (
        lm71_a if inp.alpha == 1.0 else lm71_envelope(mesh, fine_x, LoadModel71(1.0), G=G).max_abs
    )
    stat = np.stack(
        [static_train_envelope(mesh, fine_x, t, G=G).max_abs[coarse_in_fine] for t in inp.trains]
    )
    dyn_span, dyn_xspan = _span_maxima(supports, x, result.max_displacement)
    stat_span, _ = _span_maxima(supports, x, stat)
    factors = _dynamic_factors(inp, result, dyn_span, stat_span)

    fine = MovingForceSolver(
        basis, fine_x, dataclasses.replace(inp.settings, internal_forces=False)
    )
    fine_cols, acc_fine, dis_fine = _governing_fine(inp, result, fine, fine_x.size)
    fine_speeds = result.speeds[fine_cols]
    limit = inp.acceleration_limit if inp.acceleration_limit is not None else gamma_deck(inp.track)
    l600_max, l600_x = _span_maxima(supports, fine_x, lm71_a)
    acc_check = check_deck_acceleration(
        result.train_names, fine_speeds, fine_x, acc_fine, limit, supports, inp.track
    )
    if inp.acceleration_limit is not None:
        acc_check = dataclasses.replace(acc_check, status=USER_DATA)
    checks: list[CheckResult] = [acc_check]
    checks += check_deflection_l600(bridge.span_lengths, l600_max, l600_x, inp.alpha, Phi, phi_name)
    warnings = _warnings(inp, basis)
    try:
        checks += _comfort_checks(
            inp, result, fine, fine_x, lm71_1, dyn_span, dyn_xspan, Phi, phi_name
        )
    except ValueError as exc:
        warnings.append(f"comfort deflection not checked: {exc}")
    checks += _deck_end_checks(inp, basis, Phi, phi_name)

    n0 = float(basis.frequencies[0])
    effects = _design_load_effects(inp, basis, result, L_phi, Phi)
    if any(c.provisional for c in checks):
        warnings.append(
            "a comfort-deflection limit uses a Figure A2.3 curve marked PROVISIONAL; "
            "replace it with values from EN 1990 Figure A2.3 before relying on it"
        )
    for w in warnings:
        log.info(w)
    annex_f = _annex_f_verdict(inp, n0)
    return EurocodeCheckResult(
        input=inp,
        basis=basis,
        sweep=result,
        checks=tuple(checks),
        dynamic_factors=tuple(factors),
        lm71_deflection=lm71_a,
        Phi=Phi,
        L_phi=L_phi,
        frequency_limits=_frequency_limits(bridge, n0),
        decision=_analysis_decision(inp, n0, annex_f),
        warnings=tuple(warnings),
        design_load_effects=tuple(effects),
        span_peaks=tuple(
            span_peaks(
                result.train_names,
                fine_speeds,
                fine_x,
                supports,
                acc_fine,
                dis_fine,
                limit,
                acc_check.status,
            )
        ),
        annex_f=annex_f,
    )


def _run_variants(
    inp: EurocodeCheckInput, progress: ProgressCallback | None
) -> EurocodeCheckResult:
    """The check of the nominal bridge and of every variant, and their envelope."""
    runs = (NOMINAL, *inp.variants)
    names = [v.name for v in runs]
    results: list[EurocodeCheckResult] = []
    # the passages of the runs before this one (``offset``) count on: a run's total grows
    # with its refinement, so the runs left are counted at this run's total, and the count
    # of passages done never goes back when the next run starts
    offset = 0
    for k, v in enumerate(runs):

        def part(done: int, total: int, k: int = k, offset: int = offset) -> None:
            if progress is not None:
                progress(offset + done, offset + (len(runs) - k) * total)

        sub = dataclasses.replace(inp, bridge=v.apply(inp.bridge), variants=())
        results.append(run_eurocode_check(sub, progress=part))
        offset += int(results[-1].sweep.computed.sum())  # the passages it ran
    base = results[0]
    outcomes = []
    for v, r in zip(runs, results, strict=True):
        deciding = [c for c in r.checks if c.decides] or list(r.checks)
        top = max(deciding, key=lambda c: c.utilisation)
        outcomes.append(
            VariantOutcome(v, float(r.basis.frequencies[0]), r.passed, top.utilisation, top.name)
        )
    warnings = list(base.warnings)
    for v, r in zip(runs[1:], results[1:], strict=True):
        warnings += [f"variant {v.name!r}: {w}" for w in r.warnings if w not in base.warnings]
    return dataclasses.replace(
        base,
        input=inp,
        checks=tuple(envelope_checks([r.checks for r in results], names)),
        span_peaks=tuple(
            envelope_of(
                [r.span_peaks for r in results],
                names,
                lambda p: (p.span, p.quantity),
                lambda p: p.value,
                lambda p, n: dataclasses.replace(p, variant=n),
            )
        ),
        design_load_effects=tuple(
            envelope_of(
                [r.design_load_effects for r in results],
                names,
                lambda e: (e.span, e.effect),
                lambda e: e.design_value,
                lambda e, n: dataclasses.replace(e, variant=n),
            )
        ),
        variants=tuple(outcomes),
        warnings=tuple(warnings),
    )
