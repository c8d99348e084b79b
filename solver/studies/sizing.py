"""Design sizing: the shallowest section of a type that meets the EN 1990 A2 dynamic limits.

The KTH report's procedure (Arvidsson & Andersson, section 3.1.1): for a section type, span
layout and track, the height of the cross-section is chosen as the minimum height that
fulfils the EN 1990 A2 limits for the deck acceleration and the deck deflection (passenger
comfort) under HSLM A1–A10, computed with the moving-force model. Shorter spans come out
governed by the acceleration, longer ones by the deflection.

The search (:func:`size_section`), by default from the stiff side (``search =
"stiff-side"``):

1. check that ``height_max`` passes every criterion, then scan downwards in steps of
   ``scan_ratio`` (``scan_ratio²`` while the utilisation is below 0.5) until a height fails;
2. bisect between that failing height and the last passing one to a relative
   ``tolerance``;
3. check the section 5 % shallower than the result: it fails, or the result carries a
   warning that a passing section lies just below a narrow failing band.

Every scanned height between the result and ``height_max`` passes, so the search cannot
jump over a failing band of heights (resonances that sweep through the speed range as the
section gets shallower) to a low-frequency section whose resonances all lie below the
speeds. ``search = "lowest"`` scans upwards from ``height_min`` instead and returns the
shallowest passing height anywhere (continuing below a result whose 5 % shallower section
passes); that may be such a section, and it is offered only when asked for. Either way
the result reports whether its first frequency lies inside the EN 1991-2 Figure 6.10 band
(:attr:`SizingResult.frequency_band`), with a warning when it does not.

Each evaluation is :func:`solver.moving_force.check.run_eurocode_check` with the study's
trains, speeds and settings, without the internal forces (``load_effects=False``: the limit
checks are the same, bit for bit); the sized section's check is then run whole, design load
effects included, so it is checked exactly as a single bridge would be.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

from solver.eurocode.checks import (
    COMFORT_HSLM,
    DECK_ACCELERATION,
    MOVING_FORCE_CHECKS,
    CheckKind,
    CheckResult,
)
from solver.eurocode.en1991_2 import CLAUSE_FIGURE_6_10
from solver.model.bridge import Bridge
from solver.moving_force.check import (
    EurocodeCheckInput,
    EurocodeCheckResult,
    FrequencyLimitCheck,
    run_eurocode_check,
)

__all__ = [
    "BAND_FLOOR",
    "CRITERIA",
    "DEFAULT_CRITERIA",
    "SEARCHES",
    "SizingError",
    "SizingOptions",
    "SizingResult",
    "SizingStep",
    "size_section",
]

CRITERIA = tuple(k.key for k in MOVING_FORCE_CHECKS)
"""Keys of the checks a sizing can be asked to meet (those of :func:`run_eurocode_check`):
``deck_acceleration``, ``deflection_l600``, ``comfort_deflection_lm71``,
``comfort_deflection_hslm``."""

DEFAULT_CRITERIA = (DECK_ACCELERATION.key, COMFORT_HSLM.key)
"""The report's criteria: deck acceleration and the HSLM deck deflection for comfort."""

SHALLOWER = 0.95
"""The verification section is this fraction of the sized height [-]."""

SEARCHES = ("stiff-side", "lowest")
"""How :func:`size_section` searches: down from ``height_max`` (default) or up from
``height_min``."""


class SizingError(ValueError):
    """No height in the search range meets the criteria."""


@dataclass(frozen=True)
class SizingOptions:
    """How a section is sized.

    Parameters
    ----------
    criteria : tuple of str
        Keys of the checks to meet (see :data:`CRITERIA`); default the report's two.
    height_min, height_max : float
        Search range [m].
    scan_ratio : float
        Ratio between scanned heights (> 1) [-].
    tolerance : float
        Relative width of the final bracket [-]; below 5 %.
    below_band : bool
        Allow a section whose first frequency lies below the EN 1991-2 Figure 6.10 band of
        its longest span (resonances under the speed range). By default ``n0 ≥ n0,lower``
        is a sizing criterion (:data:`BAND_FLOOR`), so such a low-frequency section is
        returned only when asked for.
    search : {"stiff-side", "lowest"}
        ``"stiff-side"`` (default): down from ``height_max``, the lower end of the passing
        range that contains it; ``"lowest"``: up from ``height_min``, the shallowest
        passing height anywhere, which may lie below a failing band with every resonance
        under the speed range (see the module notes).
    """

    criteria: tuple[str, ...] = DEFAULT_CRITERIA
    height_min: float = 0.3
    height_max: float = 6.0
    scan_ratio: float = 1.1
    tolerance: float = 0.005
    below_band: bool = False
    search: str = "stiff-side"

    def __post_init__(self) -> None:
        object.__setattr__(self, "criteria", tuple(self.criteria))
        if not self.criteria:
            raise ValueError("sizing.criteria = (): expected at least one check name")
        for c in self.criteria:
            if c not in CRITERIA:
                raise ValueError(
                    f"sizing.criteria: {c!r} is not a check key; expected some of "
                    f"{', '.join(CRITERIA)}"
                )
        if not (0 < self.height_min < self.height_max and math.isfinite(self.height_max)):
            raise ValueError(
                f"sizing.height_min = {self.height_min!r} m, height_max = {self.height_max!r} m: "
                "expected 0 < height_min < height_max"
            )
        if not (1.0 < self.scan_ratio <= 2.0):
            raise ValueError(f"sizing.scan_ratio = {self.scan_ratio!r}: expected in (1, 2] [-]")
        if not (0 < self.tolerance < 1 - SHALLOWER):
            raise ValueError(
                f"sizing.tolerance = {self.tolerance!r}: expected in (0, {1 - SHALLOWER:g}) [-]"
            )
        if self.search not in SEARCHES:
            raise ValueError(
                f"sizing.search = {self.search!r}: expected one of {', '.join(SEARCHES)}"
            )


@dataclass(frozen=True)
class SizingStep:
    """One evaluated height: ``height`` [m], largest utilisation of the criteria [-], the
    verdict, and the governing criterion (``governing`` its name, ``governing_key`` its key)."""

    height: float
    utilisation: float
    passed: bool
    governing: str
    governing_key: str = ""


@dataclass(frozen=True, eq=False)
class SizingResult:
    """The sized section.

    Attributes
    ----------
    height : float
        Minimum passing height found [m].
    governing : CheckResult
        The criterion with the largest utilisation at ``height`` (its train and speed).
    checks : tuple of CheckResult
        Every criterion check at ``height`` (one per span for the deflection).
    check : EurocodeCheckResult
        The full Eurocode check of the sized bridge.
    shallower : SizingStep
        The section 5 % shallower (it fails).
    history : tuple of SizingStep
        Every evaluated height, in order.
    search : str
        How the height was searched (:data:`SEARCHES`).
    warnings : tuple of str
    """

    height: float
    governing: CheckResult
    checks: tuple[CheckResult, ...]
    check: EurocodeCheckResult
    shallower: SizingStep
    history: tuple[SizingStep, ...]
    search: str = "stiff-side"
    warnings: tuple[str, ...] = ()

    @property
    def n0(self) -> float:
        """First natural frequency of the sized bridge [Hz]."""
        return float(self.check.basis.frequencies[0])

    @property
    def frequency_band(self) -> FrequencyLimitCheck:
        """The EN 1991-2 Figure 6.10 band of the longest span and whether ``n0`` lies in it
        (``within`` None where the span lies outside the figure's 4–100 m)."""
        return max(self.check.frequency_limits, key=lambda f: f.L)


BAND_FLOOR = CheckKind(
    "n0_band_floor", "first natural frequency (Figure 6.10 lower limit)", CLAUSE_FIGURE_6_10
)
"""The sizing criterion ``n0 ≥ n0,lower`` of the longest span (unless ``below_band``)."""


def _band_floor(result: EurocodeCheckResult) -> list[CheckResult]:
    """``n0 ≥ n0,lower(L)`` of the longest span as a check on the period: ``1/n0 ≤
    1/n0,lower`` (utilisation ``n0,lower / n0``); none outside Figure 6.10's 4–100 m."""
    band = max(result.frequency_limits, key=lambda f: f.L)
    if band.n0_lower is None:
        return []
    return [
        CheckResult.of(
            BAND_FLOOR,
            1.0 / band.n0,
            1.0 / band.n0_lower,
            "s",
            span=band.span,
            note=f"n0 = {band.n0:.3f} Hz against n0,lower = {band.n0_lower:.3f} Hz for "
            f"L = {band.L:g} m (longest span); a section below it has its resonances under "
            "the speed range (sizing.below_band = true allows it)",
        )
    ]


def _names(keys: tuple[str, ...]) -> str:
    """The criteria's names for people, e.g. ``"deck acceleration and …"``."""
    names = {k.key: k.name for k in MOVING_FORCE_CHECKS}
    return " and ".join(names.get(k, k) for k in keys)


def _criteria_checks(result: EurocodeCheckResult, criteria: tuple[str, ...]) -> list[CheckResult]:
    out = [c for c in result.checks if c.key in criteria]
    missing = set(criteria) - {c.key for c in out}
    if missing:
        why = "; ".join(result.warnings) or "not computed"
        raise SizingError(f"sizing criterion {sorted(missing)[0]!r} could not be evaluated ({why})")
    return out


def size_section(
    bridge_at: Callable[[float], Bridge],
    check: EurocodeCheckInput,
    options: SizingOptions | None = None,
) -> SizingResult:
    """Find the minimum section height that meets ``options.criteria``.

    Parameters
    ----------
    bridge_at : callable
        ``bridge_at(height)`` → the bridge with a section of that height [m].
    check : EurocodeCheckInput
        Trains, speeds and settings of the check (its ``bridge`` is replaced).
    options : SizingOptions, optional

    Raises
    ------
    SizingError
        If no height up to ``height_max`` passes.
    """
    opt = options or SizingOptions()
    history: list[SizingStep] = []
    evaluated: dict[float, tuple[EurocodeCheckResult, list[CheckResult], bool]] = {}

    def criteria(res: EurocodeCheckResult) -> list[CheckResult]:
        crit = _criteria_checks(res, opt.criteria)
        return crit if opt.below_band else crit + _band_floor(res)

    def evaluate(h: float) -> bool:
        # the heights on the way need only the limit checks: no internal forces
        res = run_eurocode_check(
            dataclasses.replace(check, bridge=bridge_at(h), load_effects=False)
        )
        crit = criteria(res)
        passed = all(c.passed for c in crit)
        gov = max(crit, key=lambda c: c.utilisation)
        evaluated[h] = (res, crit, passed)
        history.append(SizingStep(h, gov.utilisation, passed, gov.name, gov.key))
        return passed

    warnings: list[str] = []
    if opt.search == "lowest":
        hi = _search_up(opt, evaluate, evaluated, history, warnings)
    else:
        hi = _search_down(opt, evaluate, evaluated, history, warnings)
    # the sized section's whole check, design load effects included (its limit checks are
    # those of the search's evaluation, bit for bit)
    res = run_eurocode_check(dataclasses.replace(check, bridge=bridge_at(hi)))
    crit = criteria(res)
    gov = max(crit, key=lambda c: c.utilisation)
    s = SHALLOWER * hi
    shallower = next(st for st in history if st.height == s)
    out = SizingResult(
        height=hi,
        governing=gov,
        checks=tuple(crit),
        check=res,
        shallower=shallower,
        history=tuple(history),
        search=opt.search,
    )
    band = out.frequency_band
    if band.within is False:
        assert band.n0_lower is not None and band.n0_upper is not None
        side = "below" if out.n0 < band.n0_lower else "above"
        warnings.append(
            f"n0 = {out.n0:.2f} Hz of the sized section lies {side} the EN 1991-2 Figure 6.10 "
            f"band for L = {band.L:g} m ({band.n0_lower:.2f}–{band.n0_upper:.2f} Hz)"
            + (
                ": its resonances lie below the speed range"
                if side == "below" and opt.search == "lowest"
                else ""
            )
        )
    return dataclasses.replace(out, warnings=tuple(warnings))


Evaluate = Callable[[float], bool]
Evaluated = dict[float, tuple[EurocodeCheckResult, list[CheckResult], bool]]


def _bisect(opt: SizingOptions, evaluate: Evaluate, lo: float, hi: float) -> float:
    """Narrow a failing ``lo`` and a passing ``hi`` to the relative tolerance; returns hi."""
    while (hi - lo) / hi > opt.tolerance:
        mid = 0.5 * (lo + hi)
        if evaluate(mid):
            hi = mid
        else:
            lo = mid
    return hi


def _search_down(
    opt: SizingOptions,
    evaluate: Evaluate,
    evaluated: Evaluated,
    history: list[SizingStep],
    warnings: list[str],
) -> float:
    """The lower end of the passing range that contains ``height_max``."""
    h = opt.height_max
    if not evaluate(h):
        raise SizingError(
            f"no section height between {opt.height_min:g} m and {opt.height_max:g} m meets "
            f"{_names(opt.criteria)}: the deepest, {opt.height_max:g} m, has "
            f"{history[-1].governing} at {history[-1].utilisation:.2f} × its limit; raise "
            "height_max"
        )
    below_min = False
    while True:
        # far from the limit (utilisation below 0.5) the scan takes double steps
        step = opt.scan_ratio**2 if history[-1].utilisation < 0.5 else opt.scan_ratio
        lower = h / step
        if h > opt.height_min:
            lower = max(lower, opt.height_min)
        elif not below_min:
            below_min = True
            warnings.append(
                f"the lowest height of the search ({opt.height_min:g} m) already passes; the "
                "search continued below it"
            )
        if lower < 1e-3:
            raise SizingError("sizing: every height down to 1 mm passes; check the input")
        if not evaluate(lower):
            break
        h = lower
    hi = _bisect(opt, evaluate, lower, h)
    s = SHALLOWER * hi
    if evaluated[s][2] if s in evaluated else evaluate(s):
        warnings.append(
            f"{s:.3f} m (5 % shallower) passes again below a failing "
            f"{max(x for x, (_, _, p) in evaluated.items() if x < hi and not p):.3f} m: the "
            "response is not monotonic in the height; the result is the lower end of the "
            "passing range from the deepest section (search = 'lowest' looks below)"
        )
    return hi


def _search_up(
    opt: SizingOptions,
    evaluate: Evaluate,
    evaluated: Evaluated,
    history: list[SizingStep],
    warnings: list[str],
) -> float:
    """The shallowest passing height: up from ``height_min``, continued below a result
    whose 5 % shallower section passes."""

    def failing_below(h: float) -> float | None:
        lows = [x for x, (_, _, p) in evaluated.items() if x < h and not p]
        return max(lows) if lows else None

    h = opt.height_min
    lo: float | None = None
    while True:
        if evaluate(h):
            break
        lo = h
        if h >= opt.height_max:
            best = min(history, key=lambda s: s.utilisation)
            raise SizingError(
                f"no section height between {opt.height_min:g} m and {opt.height_max:g} m meets "
                f"{_names(opt.criteria)}: the best, {best.height:.3f} m, has "
                f"{best.governing} at {best.utilisation:.2f} × its limit"
            )
        # far from the limit (utilisation above 2) the scan takes double steps
        step = opt.scan_ratio**2 if history[-1].utilisation > 2.0 else opt.scan_ratio
        h = min(h * step, opt.height_max)
    hi = h
    if lo is None:
        warnings.append(
            f"the lowest height of the search ({opt.height_min:g} m) already passes; the "
            "search continued below it"
        )
    while True:
        if lo is not None:
            hi = _bisect(opt, evaluate, lo, hi)
        s = SHALLOWER * hi
        if not (evaluated[s][2] if s in evaluated else evaluate(s)):
            return hi
        if lo is not None:
            warnings.append(
                f"{s:.3f} m passes below a failing {lo:.3f} m: the response is not monotonic "
                "in the height; the search continued below it"
            )
        if s < 1e-3:
            raise SizingError("sizing: every height down to 1 mm passes; check the input")
        hi, lo = s, failing_below(s)
