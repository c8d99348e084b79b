"""Results → the result blocks of the workbook (values only).

Every function here builds plain rows (2-D lists of scalars) for one block of
:mod:`ttbi_excel.excel.schema`; :func:`write_blocks` then writes each block in one port call,
padding it to the block's capacity so that rows of an earlier run disappear. Python writes
every engineering number as a value; the template's formulas are previews and PASS/FAIL
flags only. The charts of the template point at these blocks, so no port ever touches a
chart.

Units (from :mod:`ttbi_excel.io.tables`): speeds km/h, displacements mm, accelerations
m/s², frequencies Hz, damping %; interaction indices: ΔQ/Q0 [-], contact loss ms.

The interaction study enters as an :class:`InteractionRun`: its passages (the Interaction
sheet, :func:`interaction_blocks`) and its checks with the Limits sheet's limits (the
Summary and the Report), as the design service made them.

Split by what it builds; every name is re-exported here (``from ttbi_excel.excel import
writer as wr; wr.result_blocks``):

- :mod:`~ttbi_excel.excel.writer.cells`: cell values, rows, the run facts and the writing of
  blocks through a port;
- :mod:`~ttbi_excel.excel.writer.interaction`: the interaction run, its warnings and the
  Interaction sheet;
- :mod:`~ttbi_excel.excel.writer.summary`: the Messages and the Summary (facts, checks, φ'dyn,
  frequencies);
- :mod:`~ttbi_excel.excel.writer.envelopes`: the Envelopes and Modes sheets;
- :mod:`~ttbi_excel.excel.writer.span_curves`: the Spans sheet (each span against speed
  with its limits) and the charts' marker lines;
- :mod:`~ttbi_excel.excel.writer.report_log`: the Report and the Log;
- :mod:`~ttbi_excel.excel.writer.blocks`: every block of a completed run.
"""

from __future__ import annotations

from ttbi_excel.excel.writer.blocks import result_blocks
from ttbi_excel.excel.writer.cells import (
    Rows,
    RunInfo,
    cell_anchor,
    cell_value,
    fit,
    header_text,
    write_blocks,
)
from ttbi_excel.excel.writer.envelopes import (
    deck_envelope_rows,
    envelope_rows,
    limit_lines,
    mode_rows,
)
from ttbi_excel.excel.writer.interaction import (
    COMPARISON_NOTE,
    INTERACTION_NOT_REQUESTED,
    INTERACTION_NOT_RUN,
    MAX_PASSAGE_WARNINGS,
    InteractionRun,
    interaction_blocks,
    interaction_envelope,
    interaction_warnings,
    is_comparison,
)
from ttbi_excel.excel.writer.report_log import case_text_rows, log_rows, report_blocks
from ttbi_excel.excel.writer.span_curves import span_curve_rows
from ttbi_excel.excel.writer.summary import (
    RUNNING_SAFETY,
    check_records,
    check_rows,
    check_status_rows,
    design_load_effect_rows,
    dynamic_factor_rows,
    frequency_rows,
    message_rows,
    span_peak_rows,
    summary_info_rows,
    variant_rows,
)

__all__ = [
    "COMPARISON_NOTE",
    "INTERACTION_NOT_REQUESTED",
    "INTERACTION_NOT_RUN",
    "MAX_PASSAGE_WARNINGS",
    "RUNNING_SAFETY",
    "InteractionRun",
    "Rows",
    "RunInfo",
    "case_text_rows",
    "cell_anchor",
    "cell_value",
    "check_records",
    "check_rows",
    "check_status_rows",
    "deck_envelope_rows",
    "design_load_effect_rows",
    "dynamic_factor_rows",
    "envelope_rows",
    "fit",
    "frequency_rows",
    "header_text",
    "interaction_blocks",
    "interaction_envelope",
    "interaction_warnings",
    "is_comparison",
    "limit_lines",
    "log_rows",
    "message_rows",
    "mode_rows",
    "report_blocks",
    "result_blocks",
    "span_curve_rows",
    "span_peak_rows",
    "summary_info_rows",
    "variant_rows",
    "write_blocks",
]
