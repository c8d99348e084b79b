"""The native charts of the template (:data:`ttbi_excel.excel.schema.CHARTS`): scatter charts
drawing from the result blocks; and :func:`hide_empty_series`, which keeps a run's legends
to the series that hold data."""

from __future__ import annotations

import math
from typing import Any

from openpyxl import Workbook
from openpyxl.chart import Reference, ScatterChart, Series
from openpyxl.chart.data_source import NumFmt, StrRef
from openpyxl.chart.legend import LegendEntry
from openpyxl.chart.series import SeriesLabel
from openpyxl.utils.cell import range_boundaries

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref

LINE_WIDTH = 15875
"""Width of a curve: 1.25 pt [EMU]."""
LIMIT_WIDTH = 22225
"""Width of a limit line (dashed) or a marker (dotted): 1.75 pt [EMU]."""


def _series_ref(wb: Workbook, block: str, j: int) -> Reference:
    b = next(x for x in sc.RESULT_BLOCKS if x.name == block)
    ref = b.ref
    return Reference(wb[ref.sheet], min_col=ref.col + j, min_row=ref.row, max_row=ref.last_row)


def _chart(wb: Workbook, spec: sc.ChartSpec) -> ScatterChart:
    ch = ScatterChart()
    ch.title = spec.title
    ch.style = 2
    ch.scatterStyle = "line"
    ch.x_axis.title = spec.x_title
    ch.y_axis.title = spec.y_title
    ch.x_axis.delete = False
    ch.y_axis.delete = False
    # tick labels in their own format, not the cells' ("100.00" km/h, "4.000" mm)
    ch.x_axis.numFmt = NumFmt(formatCode=spec.x_format, sourceLinked=False)
    ch.y_axis.numFmt = NumFmt(formatCode=spec.y_format, sourceLinked=False)
    # x tick labels below the plot, also where y is negative (mode shapes)
    ch.x_axis.tickLblPos = "low"
    ch.x_axis.majorGridlines = None
    if ch.legend is not None:
        ch.legend.position = "r"
    ch.width = spec.width  # type: ignore[assignment]
    ch.height = spec.height
    n = len(spec.series)
    for k, (title, xb, xj, yb, yj, colour) in enumerate(spec.series):
        s = Series(_series_ref(wb, yb, yj), _series_ref(wb, xb, xj))
        if title:
            s.tx = SeriesLabel(v=title)
        else:
            name_cell = Ref(
                sc.SHEET_ENVELOPES,
                sc.ENV_TRAINS.row,
                sc.ENV_TRAINS.col + xj,
                sc.ENV_TRAINS.row,
                sc.ENV_TRAINS.col + xj,
            )
            s.tx = SeriesLabel(strRef=StrRef(name_cell.absolute))
        s.marker.symbol = "none"
        s.smooth = False
        line = s.graphicalProperties.line
        line.solidFill = colour
        line.width = LINE_WIDTH
        if (spec.dashed_last and k == n - 1) or k in spec.dashed:
            line.dashStyle = "dash"
            line.width = LIMIT_WIDTH
        elif k in spec.dotted:
            line.dashStyle = "sysDot"
            line.width = LIMIT_WIDTH
        ch.series.append(s)
    return ch


def _charts(wb: Workbook) -> None:
    for spec in sc.CHARTS:
        sheet: Any = wb[spec.sheet]
        sheet.add_chart(_chart(wb, spec), spec.anchor)


def _has_numbers(wb: Workbook, formula: str) -> bool:
    """Whether the range ``'Sheet'!$A$1:$A$9`` holds a finite number."""
    sheet, rng = formula.rsplit("!", 1)
    sheet = sheet.strip("'").replace("''", "'")
    if sheet not in wb.sheetnames:
        return False
    c0, r0, c1, r1 = range_boundaries(rng.replace("$", ""))
    ws = wb[sheet]
    for row in ws.iter_rows(min_row=r0, max_row=r1, min_col=c0, max_col=c1, values_only=True):
        for v in row:
            if isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v):
                return True
    return False


def hide_empty_series(wb: Workbook) -> int:
    """Hide the legend entry of every series of the run's charts (:data:`sc.CHARTS`) whose
    values hold no number (a train, span or mode the run does not have), and show every
    other one again; return how many are hidden.

    The headless run calls it before saving (in live Excel the template's charts keep
    every entry: no port touches a chart).
    """
    hidden = 0
    sheets = {c.sheet for c in sc.CHARTS}  # not the study sheets: a study run fills those
    for ws in wb.worksheets:
        if ws.title not in sheets:
            continue
        for ch in getattr(ws, "_charts", []):
            if ch.legend is None:
                continue
            entries = []
            for k, s in enumerate(ch.series):
                f = s.yVal.numRef.f if s.yVal is not None and s.yVal.numRef is not None else ""
                if not f or not _has_numbers(wb, f):
                    entries.append(LegendEntry(idx=k, delete=True))
            ch.legend.legendEntry = entries
            hidden += len(entries)
    return hidden
