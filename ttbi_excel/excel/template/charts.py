"""The native charts of the template (:data:`ttbi_excel.excel.schema.CHARTS`): scatter charts
drawing from the result blocks."""

from __future__ import annotations

from typing import Any

from openpyxl import Workbook
from openpyxl.chart import Reference, ScatterChart, Series
from openpyxl.chart.data_source import StrRef
from openpyxl.chart.series import SeriesLabel

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref


def _series_ref(wb: Workbook, block: str, j: int) -> Reference:
    b = next(x for x in sc.RESULT_BLOCKS if x.name == block)
    ref = b.ref
    return Reference(wb[ref.sheet], min_col=ref.col + j, min_row=ref.row, max_row=ref.last_row)


def _charts(wb: Workbook) -> None:
    for spec in sc.CHARTS:
        ch = ScatterChart()
        ch.title = spec.title
        ch.style = 2
        ch.scatterStyle = "line"
        ch.x_axis.title = spec.x_title
        ch.y_axis.title = spec.y_title
        ch.x_axis.delete = False
        ch.y_axis.delete = False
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
            s.graphicalProperties.line.solidFill = colour
            s.graphicalProperties.line.width = 15875  # 1.25 pt [EMU]
            if (spec.dashed_last and k == n - 1) or k in spec.dashed:
                s.graphicalProperties.line.dashStyle = "dash"
                s.graphicalProperties.line.width = 22225
            ch.series.append(s)
        sheet: Any = wb[spec.sheet]
        sheet.add_chart(ch, spec.anchor)
