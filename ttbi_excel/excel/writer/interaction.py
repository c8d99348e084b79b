"""The interaction study in the workbook: its checks, its warnings and the Interaction
sheet's rows — **the seam of the interaction solver**.

:class:`InteractionRun` (a study with its checks, as the design service made them with the
Limits sheet's limits: :attr:`solver.design.service.DesignResult.interaction_checks`),
:func:`interaction_warnings` (for the Messages) and :func:`interaction_blocks` (the status
and the rows of the Interaction block, one per speed: the bridge, plain track, smooth rail).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import pandas as pd

from solver.design.rules import MAXIMUM_SPEED_FACTOR, maximum_design_speed
from solver.eurocode.checks import CheckResult, verdict
from solver.interaction.study import InteractionStudyResult
from solver.units import ms_to_kmh
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.convert import LIMIT_CHECK_KEYS, Conversion
from ttbi_excel.excel.writer.cells import Rows, _rows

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


def _requested(conv: Conversion) -> bool:
    return conv.interaction is not None and conv.interaction.requested


def _study_text(res: InteractionStudyResult | None, conv: Conversion) -> str:
    if res is None:
        return "—" if not _requested(conv) else INTERACTION_NOT_RUN
    st = res.study
    v = [ms_to_kmh(x) for x in st.speeds]
    qual = ", ".join(q.name for q in st.qualities)
    return (
        f"{st.vehicle().name} (critical train), {st.n_realisations} realisation"
        f"{'s' if st.n_realisations != 1 else ''} of the {qual} track quality (seed "
        f"{st.seed}), {len(v)} speed{'s' if len(v) != 1 else ''} {min(v):.1f}–{max(v):.1f} "
        f"km/h, {len(res.passages)} passages in {res.elapsed:.1f} s"
    )


# ----------------------------------------------------------------------------- interaction
_INDEX_SCALE = {"contact_loss_duration": 1e3, "deck_displacement": 1e3}
"""Interaction index → factor from SI to the workbook unit (s → ms, m → mm)."""

_BRIDGE_COLUMNS = (
    "delta_q_filtered",
    "delta_q_unfiltered",
    "contact_loss_duration",
    "car_body_acceleration",
    "deck_acceleration",
)
_PLAIN_COLUMNS = (
    "delta_q_filtered",
    "delta_q_unfiltered",
    "contact_loss_duration",
    "car_body_acceleration",
)
_SMOOTH_COLUMNS = (*_BRIDGE_COLUMNS, "deck_displacement")


def interaction_envelope(study: InteractionStudyResult, case: str) -> pd.DataFrame:
    """Worst over the realisations (and the qualities) per speed of one case, indexed by
    the speed [km/h]; SI units
    (:meth:`~solver.interaction.study.InteractionStudyResult.envelope`)."""
    if case not in set(study.passages["case"]):
        return pd.DataFrame(columns=list(study.INDICES))
    env = study.envelope(case).drop(columns=["quality"])
    return env.groupby("speed_kmh").max()


def interaction_blocks(
    conv: Conversion, result: InteractionStudyResult | None = None, deck_limit: float | None = None
) -> tuple[str, Rows]:
    """Status text and rows of the Interaction sheet — **the seam of the interaction solver**.

    One row per speed of the study, the columns of :data:`ttbi_excel.excel.schema.INTERACTION`:
    speed [km/h]; for the bridge (the case, worst of the realisations): ΔQ/Q0 20 Hz and its
    limit [-], ΔQ/Q0 unfiltered and its limit [-], contact loss and its limit [ms],
    car-body acceleration and its limit [m/s²], deck acceleration 20 Hz and its limit
    [m/s²], deck displacement 20 Hz [mm]; for plain track (the same profiles without the
    bridge): ΔQ/Q0 20 Hz and unfiltered [-], contact loss [ms], car-body acceleration
    [m/s²]; for the smooth rail: the bridge's six indices. The limits (Limits sheet; the
    deck's from the moving-force check) repeat on every row: they draw the charts' limit
    lines. No index is ever made up: without a result the block stays empty and the status
    says why.

    Parameters
    ----------
    conv : Conversion
        The converted inputs (method, limits).
    result : InteractionStudyResult, optional
        The study; None when the method does not ask for it.
    deck_limit : float, optional
        Deck acceleration limit of the moving-force check [m/s²].

    Returns
    -------
    status : str
        Text of the Interaction sheet's status cell.
    rows : list of list
        Rows of the Interaction block (empty without a result).
    """
    it = conv.interaction
    if it is None or not it.requested:
        return INTERACTION_NOT_REQUESTED, []
    if result is None:
        return (
            f"NOT RUN — {INTERACTION_NOT_RUN} (requested: {it.realisations} "
            f"realisations, {it.track_quality} track quality, seed {it.seed})"
        ), []
    lim = it.limits
    env = {case: interaction_envelope(result, case) for case in ("bridge", "plain track", "smooth")}

    def value(case: str, speed: float, col: str) -> Any:
        e = env[case]
        if speed not in e.index:
            return None
        return float(e[col].loc[speed]) * _INDEX_SCALE.get(col, 1.0)

    rows: list[list[Any]] = []
    for v in sorted(float(x) for x in env["bridge"].index):
        b = [value("bridge", v, col) for col in (*_BRIDGE_COLUMNS, "deck_displacement")]
        rows.append(
            [
                v,
                b[0],
                lim.get("unloading"),
                b[1],
                lim.get("unloading_unfiltered"),
                b[2],
                None if "contact_loss_s" not in lim else lim["contact_loss_s"] * 1e3,
                b[3],
                lim.get("carbody_acceleration"),
                b[4],
                deck_limit,
                b[5],
                *(value("plain track", v, col) for col in _PLAIN_COLUMNS),
                *(value("smooth", v, col) for col in _SMOOTH_COLUMNS),
            ]
        )
    inp = conv.case.check if conv.case is not None else None
    top = (
        ""
        if inp is None
        else (
            f"; checks up to {maximum_design_speed(ms_to_kmh(inp.line_speed)):.1f} km/h "
            f"({MAXIMUM_SPEED_FACTOR:g} × line speed) on the "
            "Summary"
        )
    )
    return f"{_study_text(result, conv)} — worst of the realisations per speed{top}", _rows(rows)
