"""Study results in a workbook: the summary per bridge, every case, the failures, two charts.

One layout (:class:`ttbi_excel.excel.schema.StudyLayout`) serves two places:

- the **export workbook** (:func:`export_study`, ``ttbi study … --xlsx OUT.xlsx`` and
  ``ttbi study WORKBOOK.xlsx``): sheets *Summary*, *Cases* and *Failures* sized to the
  study;
- the template's result sheets *Study summary*, *Study cases* and *Study failures*
  (:func:`build_study_sheets` is called by :mod:`ttbi_excel.excel.template`), which the Run-study
  button fills through a port — the live Excel path only writes cells.

:func:`study_blocks` turns a :class:`~solver.studies.parametric.StudyResult` into rows of values
(units as in the headers) for both. The two native scatter charts draw from the summary
block and from a small block of limit lines:

(a) the moving-force deck acceleration of every bridge [m/s²] against the filtered wheel
    unloading ΔQ/Q0 of the interaction stage, on the bridge and on plain track, with the
    deck-acceleration limit (per track type) and ΔQ/Q0 = 0.6;
(b) the comfort-deflection **utilisation** δ/δ_lim of the moving-force check against the
    car-body acceleration [m/s²], bridge and plain track, with utilisation 1.0 and the
    comfort limit b_v. The utilisation is plotted rather than the deflection itself because
    the EN 1990 Figure A2.3 limit depends on the span and the speed: in utilisation every
    bridge shares one limit line.

Both need the moving-force check and the interaction stage; without them the export
leaves the charts out and says so in the Summary's notes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd
from openpyxl import Workbook
from openpyxl.chart import Reference, ScatterChart, Series
from openpyxl.chart.series import SeriesLabel
from openpyxl.styles import Alignment, Font, PatternFill
from openpyxl.workbook.defined_name import DefinedName
from openpyxl.worksheet.worksheet import Worksheet

from solver.interaction.indices import DELTA_Q_LIMIT_FILTERED
from solver.studies.parametric import StudyResult
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import cell
from ttbi_excel.excel.ports import OpenpyxlPort, Rows, WorkbookPort, save_atomic
from ttbi_excel.excel.writer import cell_value, write_blocks

__all__ = [
    "EXPORT_SHEETS",
    "build_study_sheets",
    "case_header",
    "charts_available",
    "export_layout",
    "export_study",
    "study_blocks",
    "write_study_results",
]

EXPORT_SHEETS = ("Summary", "Cases", "Failures")
"""Sheets of the export workbook."""

FONT = "Calibri"
_F_TITLE = Font(name=FONT, size=16, bold=True, color="1F3864")
_F_SUB = Font(name=FONT, size=10, italic=True, color="595959")
_F_HEAD = Font(name=FONT, size=11, bold=True, color="1F3864")
_F_BOLD = Font(name=FONT, size=10, bold=True)
_FILL_HEAD = PatternFill("solid", fgColor="D9E1F2")

CASE_UNITS = {
    "span_m": "m",
    "height_m": "m",
    "speed_kmh": "km/h",
    "elapsed_s": "s",
    "n0_hz": "Hz",
    "sized_height_m": "m",
    "shallower_height_m": "m",
    "delta_q_filtered": "-",
    "delta_q_unfiltered": "-",
    "contact_loss_duration": "s",
    "car_body_acceleration": "m/s²",
    "deck_acceleration": "m/s²",
    "deck_acceleration_limit": "m/s²",
    "deck_displacement": "m",
    "comfort_deflection": "m",
    "comfort_deflection_limit": "m",
    "lm71_comfort_deflection": "m",
    "lm71_comfort_deflection_limit": "m",
    "l600_deflection": "m",
    "l600_deflection_limit": "m",
}
"""Units of the results-table columns (SI unless the name gives the unit)."""

_FIRST_CASE_COLUMNS = (
    "case_id",
    "stage",
    "status",
    "bridge",
    "train",
    "speed_kmh",
    "reference",
    "quality",
    "realisation",
)


def case_header(column: str) -> str:
    """A results-table column name with its unit, e.g. ``"speed_kmh [km/h]"``."""
    unit = CASE_UNITS.get(column)
    if unit is None and column.endswith(("_speed_kmh",)):
        unit = "km/h"
    if unit is None and column.endswith("_utilisation"):
        unit = "-"
    return f"{column} [{unit}]" if unit else column


def export_layout(result: StudyResult) -> sc.StudyLayout:
    """The layout of the export workbook, sized to ``result``."""
    summary = result.summary()
    return sc.study_layout(
        *EXPORT_SHEETS,
        n_summary=len(summary),
        n_cases=len(result.cases),
        n_case_columns=max(1, len(result.cases.columns)),
        n_failures=len(result.failures()),
    )


# ============================================================================ sheets
def _head_row(ws: Worksheet, row: int, col: int, headers: Sequence[str]) -> None:
    for j, h in enumerate(headers):
        c = ws.cell(row, col + j, h)
        c.font = _F_BOLD
        c.fill = _FILL_HEAD
        c.alignment = Alignment(wrap_text=True, vertical="top")


def _ref(ws: Worksheet, block: sc.ResultBlock, j: int) -> Reference:
    r = block.ref
    return Reference(ws, min_col=r.col + j, min_row=r.row, max_row=r.last_row)


def _chart(
    ws: Worksheet,
    title: str,
    x_title: str,
    y_title: str,
    points: Sequence[tuple[str, int, int, str]],
    lines: Sequence[tuple[str, int, int]],
    layout: sc.StudyLayout,
) -> ScatterChart:
    """A scatter chart: ``points`` (title, x column, y column of the summary, colour) as
    markers, ``lines`` (title, x column, y column of the lines block) as dashed red lines."""
    ch = ScatterChart()
    ch.title = title
    ch.style = 2
    ch.scatterStyle = "lineMarker"
    ch.x_axis.title = x_title
    ch.y_axis.title = y_title
    ch.x_axis.delete = False
    ch.y_axis.delete = False
    ch.x_axis.majorGridlines = None
    if ch.legend is not None:
        ch.legend.position = "b"
    ch.width = 15.5  # type: ignore[assignment]
    ch.height = 9.0
    symbols = ("circle", "triangle")
    for k, (name, xj, yj, colour) in enumerate(points):
        s = Series(_ref(ws, layout.summary, yj), _ref(ws, layout.summary, xj))
        s.tx = SeriesLabel(v=name)
        s.marker.symbol = symbols[k % len(symbols)]
        s.marker.size = 7
        s.marker.graphicalProperties.solidFill = colour
        s.marker.graphicalProperties.line.solidFill = colour
        s.graphicalProperties.line.noFill = True
        s.smooth = False
        ch.series.append(s)
    for name, xj, yj in lines:
        s = Series(_ref(ws, layout.lines, yj), _ref(ws, layout.lines, xj))
        s.tx = SeriesLabel(v=name)
        s.marker.symbol = "none"
        s.smooth = False
        s.graphicalProperties.line.solidFill = sc.LIMIT_COLOUR
        s.graphicalProperties.line.dashStyle = "dash"
        s.graphicalProperties.line.width = 22225
        ch.series.append(s)
    return ch


def _col(key: str) -> int:
    return next(j for j, c in enumerate(sc.STUDY_SUMMARY_COLUMNS) if c.key == key)


def study_charts(ws: Worksheet, layout: sc.StudyLayout) -> list[ScatterChart]:
    """The two charts of the summary sheet (not yet placed)."""
    bridge, plain = sc.TRAIN_COLOURS[0], sc.REFERENCE_COLOUR
    a = _chart(
        ws,
        "Deck acceleration against wheel unloading",
        "ΔQ/Q0 20 Hz, interaction [-]",
        "Deck acceleration, moving force [m/s²]",
        (
            ("bridge", _col("delta_q_filtered"), _col("mf_deck_acceleration"), bridge),
            ("plain track", _col("delta_q_filtered_plain"), _col("mf_deck_acceleration"), plain),
        ),
        (("deck acceleration limit", 0, 1), (f"ΔQ/Q0 limit {DELTA_Q_LIMIT_FILTERED:g}", 2, 3)),
        layout,
    )
    b = _chart(
        ws,
        "Deck deflection against car-body acceleration",
        "Car-body acceleration, interaction [m/s²]",
        "Comfort deflection utilisation δ/δlim, moving force [-]",
        (
            (
                "bridge",
                _col("car_body_acceleration"),
                _col("mf_comfort_deflection_utilisation"),
                bridge,
            ),
            (
                "plain track",
                _col("car_body_acceleration_plain"),
                _col("mf_comfort_deflection_utilisation"),
                plain,
            ),
        ),
        (("deflection utilisation 1.0", 4, 5), ("comfort limit b_v", 6, 7)),
        layout,
    )
    return [a, b]


def build_study_sheets(
    wb: Workbook, layout: sc.StudyLayout, names: dict[str, str], charts: bool = True
) -> None:
    """Lay out the study result sheets of ``layout`` in ``wb`` (created when missing):
    titles, headers, column widths and the charts (the number formats come with the values,
    :func:`write_study_results`); ``names`` receives the defined names (name → absolute
    reference)."""
    summary_sheet = layout.summary.sheet
    sheets = (
        (summary_sheet, "Parametric study: summary per bridge and track quality"),
        (layout.cases.sheet, "Parametric study: every case (one row per case)"),
        (layout.failures.sheet, "Parametric study: failed cases and their errors"),
    )
    for name, title in sheets:
        if name not in wb.sheetnames:
            wb.create_sheet(name)
        ws: Any = wb[name]
        ws.cell(1, 2, title).font = _F_TITLE
        ws.cell(2, 2, "Written by ttbi (docs/excel.md, docs/studies.md).").font = _F_SUB
        ws.column_dimensions["A"].width = 2
    ws = wb[summary_sheet]
    ws.cell(layout.status.row, 2, "Status").font = _F_BOLD
    ws.cell(layout.status.row, layout.status.col, "not run").font = _F_BOLD
    ws.cell(layout.info.row - 2, layout.info.col, "Study").font = _F_HEAD
    ws.cell(layout.lines.row - 2, layout.lines.col, "Limit lines of the charts").font = _F_HEAD
    ws.cell(sc.STUDY_CHART_ROW - 1, 2, "Charts (moving force against interaction)").font = _F_HEAD
    ws.cell(layout.summary.row - 2, 2, "Summary per bridge and track quality").font = _F_HEAD
    for b in (layout.info, layout.lines, layout.summary):
        _head_row(ws, b.row - 1, b.col, b.headers)
    for j, c in enumerate(sc.STUDY_SUMMARY_COLUMNS):
        letter = cell(1, layout.summary.col + j)[:-1]
        ws.column_dimensions[letter].width = c.width  # number formats: with the values
    ws.row_dimensions[layout.summary.row - 1].height = 45
    ws.freeze_panes = ws.cell(layout.summary.row, layout.summary.col + 1)
    if charts:
        for ch, anchor in zip(study_charts(ws, layout), layout.chart_anchors, strict=True):
            ws.add_chart(ch, anchor)
    ws = wb[layout.failures.sheet]
    _head_row(ws, layout.failures.row - 1, layout.failures.col, layout.failures.headers)
    for j, w in enumerate(layout.failures.widths):
        ws.column_dimensions[cell(1, layout.failures.col + j)[:-1]].width = w
    ws = wb[layout.cases.sheet]
    ws.freeze_panes = ws.cell(layout.cases.row + 1, layout.cases.col + 1)
    for b in layout.blocks:
        names[b.name] = b.ref.absolute
    names[sc.STUDY_STATUS_NAME] = layout.status.absolute


# ============================================================================ values
def _value(v: Any, scale: float = 1.0) -> sc.CellValue:
    if isinstance(v, float) and not math.isnan(v) and scale != 1.0:
        return float(v) * scale
    return cell_value(v)


def _verdict(v: Any) -> sc.CellValue:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return None
    return "PASS" if bool(v) else "FAIL"


def charts_available(summary: pd.DataFrame) -> tuple[bool, str]:
    """Whether the charts have data, and a note saying why not."""
    need = ("mf_deck_acceleration", "delta_q_filtered", "car_body_acceleration")
    missing = [k for k in need if k not in summary or summary[k].isna().all()]
    if not missing:
        return True, ""
    stages = []
    if "mf_deck_acceleration" in missing:
        stages.append("the moving-force check")
    if "delta_q_filtered" in missing or "car_body_acceleration" in missing:
        stages.append("the interaction stage")
    return False, (
        "no charts: they plot the moving-force results against the interaction indices, and "
        f"this study has no results of {' and '.join(stages)}"
    )


def _max(values: Sequence[float], floor: float) -> float:
    finite = [v for v in values if isinstance(v, float | int) and math.isfinite(v)]
    return 1.1 * max([floor, *finite])


def _lines(summary: pd.DataFrame) -> Rows:
    """Two points per limit line (x, y columns), sized to the data."""

    def col(key: str) -> list[float]:
        return [float(v) for v in summary[key]] if key in summary else []

    dq = col("delta_q_filtered") + col("delta_q_filtered_plain")
    acc = col("mf_deck_acceleration")
    limits = sorted({v for v in col("mf_deck_acceleration_limit") if math.isfinite(v)})
    cb = col("car_body_acceleration") + col("car_body_acceleration_plain")
    util = col("mf_comfort_deflection_utilisation")
    bv = next((v for v in col("comfort_limit") if math.isfinite(v)), math.nan)
    x_a = _max(dq, DELTA_Q_LIMIT_FILTERED)
    y_a = _max(acc + limits, 0.0)
    x_b = _max(cb, 0.0 if math.isnan(bv) else bv)
    y_b = _max(util, 1.0)
    rows: Rows = [[None] * 8 for _ in range(5)]
    # deck limit(s): one horizontal line per track type's limit (a gap row between)
    for k, lim in enumerate(limits[:2]):
        rows[3 * k][0:2] = [0.0, lim]
        rows[3 * k + 1][0:2] = [x_a, lim]
    rows[0][2:4] = [DELTA_Q_LIMIT_FILTERED, 0.0]
    rows[1][2:4] = [DELTA_Q_LIMIT_FILTERED, y_a]
    rows[0][4:6] = [0.0, 1.0]
    rows[1][4:6] = [x_b, 1.0]
    if math.isfinite(bv):
        rows[0][6:8] = [bv, 0.0]
        rows[1][6:8] = [bv, y_b]
    return rows


def _info(result: StudyResult, source: str, note: str) -> Rows:
    st = result.study
    n_failed = len(result.failures())
    stages = [
        name
        for name, on in (
            ("sizing", st.sizing is not None and any(b.sized for b in st.bridges)),
            ("moving-force check", st.eurocode is not None),
            ("interaction", st.interaction is not None),
        )
        if on
    ]
    rows: Rows = [
        ["Study", f"{st.name} ({source})"],
        ["Bridges", len(st.bridges)],
        ["Stages", ", ".join(stages)],
        [
            "Cases",
            f"{len(result.cases)} ({result.ran} run now, {len(result.cases) - result.ran} "
            f"from the results table), {n_failed} failed",
        ],
        ["Run time [s]", round(result.elapsed, 1)],
        ["Executor", result.executor],
        ["Results table (SQLite, resumes)", result.path.name],
        ["Notes", "; ".join([*(f"skipped: {s}" for s in result.skipped), *filter(None, [note])])],
    ]
    return rows


def study_blocks(
    result: StudyResult, layout: sc.StudyLayout, source: str = ""
) -> tuple[dict[str, Rows], dict[str, sc.CellValue], list[str]]:
    """The study result blocks of ``layout`` as rows of values.

    Returns
    -------
    blocks : dict
        Block name → rows (the summary in the units of its headers).
    cells : dict
        The status cell.
    notes : list of str
        What the workbook does not show (charts without data, cases beyond the capacity).
    """
    summary = result.summary()
    notes: list[str] = []
    ok, why = charts_available(summary)
    if not ok:
        notes.append(why)
    rows: Rows = []
    for rec in summary.to_dict("records"):
        row: list[sc.CellValue] = []
        for c in sc.STUDY_SUMMARY_COLUMNS:
            v = rec.get(c.key)
            row.append(_verdict(v) if c.key in sc.STUDY_VERDICT_KEYS else _value(v, c.scale))
        rows.append(row)
    cases = result.cases
    first = [c for c in _FIRST_CASE_COLUMNS if c in cases]
    order = first + [c for c in cases.columns if c not in first]
    case_rows: Rows = [[case_header(c) for c in order]]
    case_rows += [[_value(v) for v in r] for r in cases[order].itertuples(index=False)]
    if len(case_rows) > layout.cases.n_rows or len(order) > layout.cases.n_cols:
        notes.append(
            f"the Study cases sheet shows the first {layout.cases.n_rows - 1} cases and "
            f"{layout.cases.n_cols} columns; every case is in the results table "
            f"{result.path.name} (and in the export workbook: ttbi study … --xlsx)"
        )
    fail_rows: Rows = [[_value(v) for v in r] for r in result.failures().itertuples(index=False)]
    if len(fail_rows) > layout.failures.n_rows:
        notes.append(f"the first {layout.failures.n_rows} failures are shown")
    status = (
        f"OK — {result.study.name}: {len(summary)} summary rows, {len(cases)} cases, "
        f"{len(result.failures())} failed"
    )
    blocks = {
        layout.info.name: _info(result, source, "; ".join(notes)),
        layout.summary.name: rows,
        layout.lines.name: _lines(summary) if ok else [],
        layout.cases.name: case_rows,
        layout.failures.name: fail_rows,
    }
    return blocks, {sc.STUDY_STATUS_NAME: status}, notes


def write_study_results(
    port: WorkbookPort, result: StudyResult, layout: sc.StudyLayout, source: str = ""
) -> list[str]:
    """Write the study blocks into the workbook behind ``port`` (result sheets only)."""
    blocks, cells, notes = study_blocks(result, layout, source)
    write_blocks(port, blocks, cells)
    return notes


def export_study(result: StudyResult, path: str | Path, source: str = "") -> Path:
    """Write the results workbook of a study: Summary (with the charts when the study has
    the moving-force and the interaction results), Cases and Failures.

    Returns
    -------
    Path
        The file written (atomically).
    """
    layout = export_layout(result)
    ok, _ = charts_available(result.summary())
    wb = Workbook()
    wb.remove(wb.active)  # type: ignore[arg-type]
    names: dict[str, str] = {}
    build_study_sheets(wb, layout, names, charts=ok)
    for name, text in sorted(names.items()):
        wb.defined_names[name] = DefinedName(name, attr_text=text)
    port = OpenpyxlPort(wb, Path(path).name)
    write_study_results(port, result, layout, source)
    wb.properties.creator = "ttbi"
    wb.properties.title = f"ttbi study results: {result.study.name}"
    wb.active = 0
    return save_atomic(wb, Path(path))
