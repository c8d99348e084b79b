"""Every result block of a completed run, built in memory before anything is written."""

from __future__ import annotations

from collections.abc import Sequence

from solver.eurocode.checks import DECK_ACCELERATION
from solver.moving_force.check import EurocodeCheckResult
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.convert import Conversion, Message
from ttbi_excel.excel.writer.cells import Rows, RunInfo
from ttbi_excel.excel.writer.envelopes import (
    deck_envelope_rows,
    envelope_rows,
    limit_lines,
    mode_rows,
)
from ttbi_excel.excel.writer.interaction import InteractionRun, interaction_blocks
from ttbi_excel.excel.writer.report_log import case_text_rows, log_rows, report_blocks
from ttbi_excel.excel.writer.span_curves import interaction_marker_tops, span_curve_rows
from ttbi_excel.excel.writer.summary import (
    check_rows,
    check_status_rows,
    design_load_effect_rows,
    dynamic_factor_rows,
    frequency_rows,
    span_peak_rows,
    summary_info_rows,
    variant_rows,
)


def result_blocks(
    conv: Conversion,
    result: EurocodeCheckResult,
    info: RunInfo,
    messages: Sequence[Message],
    notes: Sequence[str],
    interaction: InteractionRun | None = None,
) -> tuple[dict[str, Rows], dict[str, sc.CellValue], list[str]]:
    """Every result block of a completed run, built in memory before anything is written.

    ``interaction`` is the run's interaction study with its checks (None when the method
    does not ask for it): the Interaction sheet (:func:`interaction_blocks`), its checks on
    the Summary and the Report, its seeds and run time in the Log.

    Returns
    -------
    blocks : dict
        Block name → rows.
    cells : dict
        Single result cells (interaction status).
    warnings : list of str
        Truncations.
    """
    env, env_names, warnings = envelope_rows(result)
    span_curves, chart_lines, span_warnings = span_curve_rows(result)
    warnings += span_warnings
    acc_line, disp_line = limit_lines(result)
    modes, shapes = mode_rows(result)
    deck = next((c.limit for c in result.checks if c.key == DECK_ACCELERATION.key), None)
    int_status, int_rows = interaction_blocks(
        conv, None if interaction is None else interaction.study, deck
    )
    blocks: dict[str, Rows] = {
        sc.SUMMARY_INFO.name: summary_info_rows(conv, result, info, interaction),
        sc.CHECKS.name: check_rows(conv, result, interaction),
        sc.CHECK_STATUS.name: check_status_rows(conv, result, interaction),
        sc.DYNAMIC_FACTORS.name: dynamic_factor_rows(result),
        sc.FREQUENCY_LIMITS.name: frequency_rows(result),
        sc.DESIGN_LOAD_EFFECTS.name: design_load_effect_rows(result),
        sc.SPAN_PEAKS.name: span_peak_rows(result),
        sc.VARIANTS_OUT.name: variant_rows(result),
        sc.ENV_TRAINS.name: env_names,
        sc.ENVELOPE.name: env,
        sc.ACC_LIMIT_LINE.name: acc_line,
        sc.DISP_LIMIT_LINE.name: disp_line,
        sc.DECK_ENVELOPE.name: deck_envelope_rows(result),
        sc.SPAN_CURVES.name: span_curves,
        sc.CHART_LINES.name: interaction_marker_tops(chart_lines, int_rows),
        sc.MODES.name: modes,
        sc.MODE_SHAPES.name: shapes,
        sc.INTERACTION.name: int_rows,
        sc.LOG.name: log_rows(conv, result, info, messages, interaction),
        sc.CASE_TEXT.name: case_text_rows(conv),
    }
    blocks.update(report_blocks(conv, result, info, notes, interaction))
    return blocks, {sc.INTERACTION_STATUS_NAME: int_status}, warnings
