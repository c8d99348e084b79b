"""Design sizing: the shallowest section of a type that meets the EN 1990 A2 dynamic limits.

The KTH report's procedure (Arvidsson & Andersson, section 3.1.1): for a section type, span
layout and track, the height of the cross-section is chosen as the minimum height that
fulfils the EN 1990 A2 limits for the deck acceleration and the deck deflection (passenger
comfort) under HSLM A1–A10, computed with the moving-force model. Shorter spans come out
governed by the acceleration, longer ones by the deflection.

The search (:func:`size_section`):

1. scan upwards from ``height_min`` in steps of ``scan_ratio`` (``scan_ratio²`` while the
   utilisation is above 2) until a height passes every criterion (every lower scanned
   height fails);
2. bisect between the last failing and the first passing height to a relative
   ``tolerance``;
3. check the section 5 % shallower than the result; if it passes too (the response is not
   monotonic in the height, since a deeper section moves the resonance speeds; or the lowest
   height of the range already passes), continue the search below it. The result therefore
   always passes while the 5 % shallower section fails.

Each evaluation is a full :func:`solver.analysis.run_eurocode_check` with the study's trains,
speeds and settings, so the sized section is checked exactly as a single bridge would be.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

from solver.analysis import EurocodeCheckInput, EurocodeCheckResult, run_eurocode_check
from solver.bridge import Bridge
from solver.eurocode.checks import CheckResult

__all__ = [
    "CRITERIA",
    "DEFAULT_CRITERIA",
    "SizingError",
    "SizingOptions",
    "SizingResult",
    "SizingStep",
    "size_section",
]

CRITERIA = (
    "deck acceleration",
    "deflection for comfort (HSLM dynamic)",
    "deflection for comfort (LM71)",
    "deflection L/600 (LM71)",
)
"""Check names a sizing can be asked to meet (those of :func:`run_eurocode_check`)."""

DEFAULT_CRITERIA = ("deck acceleration", "deflection for comfort (HSLM dynamic)")
"""The report's criteria: deck acceleration and the HSLM deck deflection for comfort."""

SHALLOWER = 0.95
"""The verification section is this fraction of the sized height [-]."""


class SizingError(ValueError):
    """No height in the search range meets the criteria."""


@dataclass(frozen=True)
class SizingOptions:
    """How a section is sized.

    Parameters
    ----------
    criteria : tuple of str
        Checks to meet (see :data:`CRITERIA`); default the report's two.
    height_min, height_max : float
        Search range [m].
    scan_ratio : float
        Ratio between scanned heights (> 1) [-].
    tolerance : float
        Relative width of the final bracket [-]; below 5 %.
    """

    criteria: tuple[str, ...] = DEFAULT_CRITERIA
    height_min: float = 0.3
    height_max: float = 6.0
    scan_ratio: float = 1.1
    tolerance: float = 0.005

    def __post_init__(self) -> None:
        object.__setattr__(self, "criteria", tuple(self.criteria))
        if not self.criteria:
            raise ValueError("sizing.criteria = (): expected at least one check name")
        for c in self.criteria:
            if c not in CRITERIA:
                raise ValueError(
                    f"sizing.criteria: {c!r} is not a check; expected some of {', '.join(CRITERIA)}"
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


@dataclass(frozen=True)
class SizingStep:
    """One evaluated height: ``height`` [m], largest utilisation of the criteria [-], verdict."""

    height: float
    utilisation: float
    passed: bool
    governing: str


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
    warnings : tuple of str
    """

    height: float
    governing: CheckResult
    checks: tuple[CheckResult, ...]
    check: EurocodeCheckResult
    shallower: SizingStep
    history: tuple[SizingStep, ...]
    warnings: tuple[str, ...] = ()


def _criteria_checks(result: EurocodeCheckResult, criteria: tuple[str, ...]) -> list[CheckResult]:
    out = [c for c in result.checks if c.name in criteria]
    missing = set(criteria) - {c.name for c in out}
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

    def evaluate(h: float) -> bool:
        res = run_eurocode_check(dataclasses.replace(check, bridge=bridge_at(h)))
        crit = _criteria_checks(res, opt.criteria)
        passed = all(c.passed for c in crit)
        gov = max(crit, key=lambda c: c.utilisation)
        evaluated[h] = (res, crit, passed)
        history.append(SizingStep(h, gov.utilisation, passed, gov.name))
        return passed

    def failing_below(h: float) -> float | None:
        lows = [x for x, (_, _, p) in evaluated.items() if x < h and not p]
        return max(lows) if lows else None

    warnings: list[str] = []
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
                f"{' and '.join(opt.criteria)}: the best, {best.height:.3f} m, has "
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
            while (hi - lo) / hi > opt.tolerance:
                mid = 0.5 * (lo + hi)
                if evaluate(mid):
                    hi = mid
                else:
                    lo = mid
        s = SHALLOWER * hi
        if not (evaluated[s][2] if s in evaluated else evaluate(s)):
            break
        if lo is not None:
            warnings.append(
                f"{s:.3f} m passes below a failing {lo:.3f} m: the response is not monotonic "
                "in the height; the search continued below it"
            )
        if s < 1e-3:
            raise SizingError("sizing: every height down to 1 mm passes; check the input")
        hi, lo = s, failing_below(s)
    res, crit, _ = evaluated[hi]
    gov = max(crit, key=lambda c: c.utilisation)
    s = SHALLOWER * hi
    shallower = next(st for st in history if st.height == s)
    return SizingResult(
        height=hi,
        governing=gov,
        checks=tuple(crit),
        check=res,
        shallower=shallower,
        history=tuple(history),
        warnings=tuple(warnings),
    )
