"""The interaction study in the workbook: its checks, its warnings and the Interaction
sheet's rows — **the seam of the interaction solver**.

:class:`InteractionRun` (a study with its checks, as the design service made them with the
Limits sheet's limits: :attr:`solver.design.service.DesignResult.interaction_checks`),
:func:`interaction_warnings` (for the Messages) and :func:`interaction_blocks` (the status
and the rows of the Interaction block, one per speed: the bridge, plain track, smooth rail).
"""

from __future__ import annotations

from dataclasses import dataclass

from solver.eurocode.checks import CheckResult, verdict
from solver.interaction.study import InteractionStudyResult
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.convert import LIMIT_CHECK_KEYS

INTERACTION_NOT_REQUESTED = "not requested (Analysis ▸ Method = Eurocode moving force)"
"""Interaction status of a moving-force run."""

INTERACTION_NOT_RUN = "the interaction analysis did not run"
"""Note of the running-safety rows when a requested study has no result."""


# ----------------------------------------------------------------------------- interaction checks
COMPARISON_NOTE = "comparison only: not part of the verdict"
"""Added to the note of a comparison check (the unfiltered wheel unloading)."""

_LIMIT_KEYS = {check: limit for limit, check in LIMIT_CHECK_KEYS.items()}
"""Key of an interaction check → its limit in ``convert.WorkbookInteraction.limits``."""


def is_comparison(check: CheckResult) -> bool:
    """True for a check shown for comparison only (never part of a verdict)."""
    return check.role == "comparison"


@dataclass(frozen=True)
class InteractionRun:
    """The interaction study of a run, with its checks, as the writer needs it.

    Attributes
    ----------
    study : InteractionStudyResult
        Every passage (:func:`solver.interaction.study.run_interaction_study`).
    checks : tuple of CheckResult
        Its running-safety and comfort checks with the Limits sheet's limits
        (:attr:`solver.design.service.DesignResult.interaction_checks`, SI units).
    """

    study: InteractionStudyResult
    checks: tuple[CheckResult, ...]

    @property
    def passed(self) -> bool:
        """Every check that decides passes (comparisons aside)."""
        return verdict(self.checks)


MAX_PASSAGE_WARNINGS = 5
"""Distinct passage warnings of a study listed as messages (the rest counted)."""


def interaction_warnings(run: InteractionRun) -> list[str]:
    """Warnings of a study for the Messages: the passages' own (distinct texts, counted),
    and an Interaction block too small for its speeds."""
    out: list[str] = []
    n = len(run.study.study.speeds)
    if n > sc.INTERACTION.n_rows:
        out.append(
            f"{n} interaction speeds: the Interaction sheet holds the first "
            f"{sc.INTERACTION.n_rows} (the Summary checks cover all)"
        )
    found: dict[str, int] = {}
    for text in run.study.passages["warnings"]:
        for w in str(text).split("; "):
            if w.strip():
                found[w] = found.get(w, 0) + 1
    for w, k in list(found.items())[:MAX_PASSAGE_WARNINGS]:
        out.append(f"interaction passage: {w}" + (f" ({k} passages)" if k > 1 else ""))
    if len(found) > MAX_PASSAGE_WARNINGS:
        out.append(
            f"interaction: {len(found) - MAX_PASSAGE_WARNINGS} more distinct passage "
            "warnings (the interaction_passages table of `ttbi check` on the Log's "
            "case file has them all)"
        )
    return out
