"""The result sheets of the template: Messages, Summary, Envelopes, Spans, Modes, Interaction,
Report and Log — titles, result blocks with their headers, formats and defined names, the
PASS/FAIL formats and the print setup (the study result sheets are built by
:func:`ttbi_excel.excel.study_export.build_study_sheets`)."""

from __future__ import annotations

from openpyxl import Workbook
from openpyxl.formatting.rule import CellIsRule
from openpyxl.styles import Font
from openpyxl.worksheet.pagebreak import Break
from openpyxl.worksheet.worksheet import Worksheet

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import cell
from ttbi_excel.excel.template.styles import (
    F_BOLD,
    F_HEAD,
    F_SUB,
    F_TITLE,
    FILL_FAIL,
    FILL_WARN,
    FONT,
    _abs,
    _block,
    _fit_page,
    _font_all,
    _header,
    _pass_fail,
    _pass_fail_prefix,
    _print_setup,
    _title,
    _wrap,
)


def _messages(wb: Workbook, names: dict[str, str]) -> None:
    """The Messages sheet: the status cell and the message list."""
    ws = wb[sc.SHEET_MESSAGES]
    _title(
        ws,
        "Messages",
        "Input problems (each with its cell), warnings and notes of the last run. Written by ttbi.",
    )
    ws.cell(sc.STATUS.row, 2, "Status").font = F_BOLD
    c = ws.cell(sc.STATUS.row, sc.STATUS.col, sc.STATUS_NOT_RUN)
    c.font = F_BOLD
    names[sc.STATUS_NAME] = _abs(sc.STATUS)
    _block(ws, sc.MESSAGES, names)
    lv = sc.MESSAGES.ref.column(0)
    lv_local = lv.split("!")[1]
    ws.conditional_formatting.add(
        lv_local, CellIsRule(operator="equal", formula=['"ERROR"'], fill=FILL_FAIL)
    )
    ws.conditional_formatting.add(
        lv_local, CellIsRule(operator="equal", formula=['"WARNING"'], fill=FILL_WARN)
    )
    ws.column_dimensions["A"].width = 2
    _print_setup(ws, f"A1:{cell(sc.MESSAGES.ref.last_row, sc.MESSAGES.ref.last_col)}")


SUMMARY_VERDICT_ROWS = (5, 6)
"""0-based rows of the Summary's key facts that hold a verdict (moving force, interaction)."""


def _summary(wb: Workbook, names: dict[str, str]) -> None:
    """The Summary sheet: the overall verdict, the key facts and the checks."""
    ws = wb[sc.SHEET_SUMMARY]
    _title(
        ws,
        "Summary",
        "Every check with value, limit, utilisation, verdict and the "
        "governing train, speed and position. Written by ttbi.",
    )
    ws.cell(3, 2, "Overall (from the checks below)").font = F_BOLD
    res = sc.CHECKS.ref.column(sc.CHECK_RESULT_COL).split("!")[1]
    chk = sc.CHECKS.ref.column(sc.CHECK_NAME_COL).split("!")[1]
    # a comparison check (its name says so) shows PASS/FAIL but is not part of the verdict
    of = ws.cell(
        sc.OVERALL_FORMULA.row,
        sc.OVERALL_FORMULA.col,
        f'=IF(COUNTA({res})=0,"",IF(SUMPRODUCT(({res}="FAIL")'
        f'*ISERROR(FIND("{sc.COMPARISON_MARK}",{chk})))>0,"FAIL","PASS"))',
    )
    of.font = F_HEAD
    names[sc.OVERALL_NAME] = _abs(sc.OVERALL_FORMULA)
    _pass_fail(ws, sc.OVERALL_FORMULA.local)
    ws.cell(
        3,
        5,
        f'=IF(LEFT({sc.STATUS_NAME},2)="OK","","Not the results of the current '
        f'inputs: "&{sc.STATUS_NAME})',
    ).font = Font(name=FONT, bold=True, color="9C0006")
    for b, title in (
        (sc.SUMMARY_INFO, None),
        (sc.CHECKS, "Checks"),
        (sc.CHECK_STATUS, None),
        (sc.DYNAMIC_FACTORS, "Dynamic increment φ'dyn per train (EN 1991-2 6.4.6.5)"),
        (sc.FREQUENCY_LIMITS, "First frequency against EN 1991-2 Figure 6.10 (information)"),
        (
            sc.DESIGN_LOAD_EFFECTS,
            "Design load effects per span, kN m and kN (EN 1991-2 6.4.6.5(3)): the larger of "
            "Φ·LM71 and (1 + φ'dyn + φ''/2) × static HSLM",
        ),
        (
            sc.SPAN_PEAKS,
            "Largest deck acceleration and displacement of each span (fine deck grid)",
        ),
        (
            sc.VARIANTS_OUT,
            "Bridge variants (EN 1991-2 6.4.6.3): the results above are the envelope over them",
        ),
    ):
        if title:
            _font_all(ws, b.row - 2, 2, title, F_HEAD)
        _block(ws, b, names)
    _pass_fail(ws, sc.CHECKS.ref.column(sc.CHECK_RESULT_COL).split("!")[1])
    # the verdict lines of the key facts (PASS — …, FAIL — …, NOT RUN — …)
    for i in SUMMARY_VERDICT_ROWS:
        _pass_fail_prefix(ws, cell(sc.SUMMARY_INFO.row + i, sc.SUMMARY_INFO.col + 1))
    # the clause kept apart from the position, the note and data status wrapped in print
    _wrap(ws, sc.CHECKS, (11, 12), indent=(11,))
    _wrap(ws, sc.CHECK_STATUS, (0,))
    ws.column_dimensions["A"].width = 2
    ws.freeze_panes = "A5"
    _print_setup(
        ws, f"A1:{cell(sc.VARIANTS_OUT.ref.last_row, sc.DESIGN_LOAD_EFFECTS.ref.last_col)}"
    )


def _envelopes(wb: Workbook, names: dict[str, str]) -> None:
    """The Envelopes sheet: envelopes against speed, limit lines, deck envelope."""
    ws = wb[sc.SHEET_ENVELOPES]
    _title(
        ws,
        "Envelopes against speed",
        "Per train and speed run: largest deck "
        "acceleration and displacement over the deck. Written by ttbi.",
    )
    _block(ws, sc.ENV_TRAINS, names)
    for i in range(sc.MAX_TRAINS):
        ws.cell(sc.ENV_TRAINS.row, sc.ENV_TRAINS.col + 3 * i).font = F_HEAD
    for b in (sc.ENVELOPE, sc.ACC_LIMIT_LINE, sc.DISP_LIMIT_LINE, sc.DECK_ENVELOPE):
        _block(ws, b, names)
    _font_all(ws, sc.ENV_TOP, sc.ACC_LIMIT_LINE.col, "Limit lines", F_HEAD)
    _font_all(
        ws,
        sc.ENV_TOP,
        sc.DECK_ENVELOPE.col,
        "Deck envelope: largest values over trains and speeds at each deck point",
        F_HEAD,
    )
    ws.column_dimensions["A"].width = 2
    ws.column_dimensions["B"].width = 2
    _print_setup(ws, f"A1:{cell(sc.ENV_TOP - 2, 22)}")  # the two charts


def _spans(wb: Workbook, names: dict[str, str]) -> None:
    """The Spans sheet: the deck envelope charts, one row of charts per span, their data."""
    ws = wb[sc.SHEET_SPANS]
    _title(
        ws,
        "Spans: each span against speed with its own limits",
        "The deck envelope along the deck; per span, its largest deck acceleration and "
        "displacement over the trains against speed with that span's limits, the line speed V "
        "and 1.2 V dotted (charts of spans the bridge does not have stay empty). Written by "
        "ttbi.",
    )
    for b in (sc.SPAN_CURVES, sc.CHART_LINES):
        _block(ws, b, names)
    _font_all(
        ws,
        sc.SPAN_CURVES.row - 2,
        2,
        "Data of the charts: per span, the largest over the trains at each speed (a train "
        "not run at a speed: linear between its own runs); the comfort limit up to V",
        F_HEAD,
    )
    _font_all(ws, sc.CHART_LINES.row - 2, sc.CHART_LINES.col, "Chart lines and markers", F_HEAD)
    ws.column_dimensions["A"].width = 2
    _print_setup(ws, spans_print_area(sc.MAX_SPAN_CHARTS))


def spans_print_area(n_spans: int) -> str:
    """The Spans sheet's printed range: the deck charts and the charts of ``n_spans`` spans
    (a headless run prints only the spans the bridge has)."""
    n = max(0, min(n_spans, sc.MAX_SPAN_CHARTS))
    return f"A1:{cell(sc.SPAN_CHARTS_TOP + (n + 1) * sc.SPAN_CHART_ROWS - 1, 22)}"


def _modes(wb: Workbook, names: dict[str, str]) -> None:
    """The Modes sheet: frequencies and mode shapes."""
    ws = wb[sc.SHEET_MODES]
    _title(
        ws,
        "Modes",
        "Natural frequencies and damping; mode shapes scaled to a unit "
        "maximum (the solver's shapes are mass-normalised). Written by ttbi.",
    )
    _block(ws, sc.MODES, names)
    _block(ws, sc.MODE_SHAPES, names)
    ws.column_dimensions["A"].width = 2
    _print_setup(ws, f"A1:{cell(sc.MODES.ref.row + 30, sc.MODE_SHAPES.ref.last_col + 2)}")


def _interaction(wb: Workbook, names: dict[str, str]) -> None:
    """The Interaction sheet: the status and the indices against speed."""
    ws = wb[sc.SHEET_INTERACTION]
    _title(
        ws,
        "Interaction: running safety and comfort against speed",
        "Train–track–bridge interaction indices against speed: the worst of the "
        "realisations per speed, with the plain-track and smooth-rail references. "
        "Written by ttbi.",
    )
    ws.cell(sc.INTERACTION_STATUS.row, sc.INTERACTION_STATUS.col, "not run").font = F_BOLD
    names[sc.INTERACTION_STATUS_NAME] = _abs(sc.INTERACTION_STATUS)
    _block(ws, sc.INTERACTION, names)
    for j, text in sc.INTERACTION_GROUPS:
        _font_all(ws, sc.INTERACTION_CASES_ROW, sc.INTERACTION.col + j, text, F_HEAD)
    ws.row_dimensions[sc.INTERACTION.row - 1].height = 42  # three lines of wrapped headers
    ws.column_dimensions["A"].width = 2
    for col in range(sc.INTERACTION.ref.last_col + 1, 27):  # room for the charts
        ws.column_dimensions[cell(1, col)[:-1]].width = 12
    _print_setup(ws, f"A1:{cell(sc.INTERACTION.ref.row + 40, 26)}")


REPORT_HEADINGS = (
    (sc.REPORT_SPANS, "Input per span (EN 1991-2 6.4.6.3: mass, stiffness, damping)"),
    (sc.REPORT_MODES, "Modes (the first frequencies and their damping)"),
    (
        sc.REPORT_RESONANCE,
        "Resonance speeds v = f·D/i of the trains' coach lengths D (EN 1991-2 6.4.6.2)",
    ),
    (sc.REPORT_CHECKS, "Design checks (* provisional: see the notes)"),
    (
        sc.REPORT_DESIGN,
        "Design load effects, kN m and kN (EN 1991-2 6.4.6.5(3)): the larger of Φ·LM71 and "
        "(1 + φ'dyn + φ''/2) × static HSLM",
    ),
    (
        sc.REPORT_INTERACTION,
        "Interaction study: running safety and comfort, worst over the study's speeds, with "
        "the plain-track and smooth-rail references",
    ),
)
"""The Report's section headings, each two rows above its block."""


def _report_blocks(ws: Worksheet, names: dict[str, str]) -> None:
    """The Report's blocks, their headings, fonts and colours."""
    for b in (
        sc.REPORT_TITLE,
        sc.REPORT_TITLE_BLOCK,
        sc.REPORT_INFO,
        sc.REPORT_SPANS,
        sc.REPORT_MODES,
        sc.REPORT_DECISIONS,
        sc.REPORT_RESONANCE,
        sc.REPORT_CHECKS,
        sc.REPORT_CHECK_NOTES,
        sc.REPORT_DESIGN,
        sc.REPORT_INTERACTION,
        sc.REPORT_NOTES,
    ):
        _block(ws, b, names)
    ws.cell(sc.REPORT_TITLE.row, sc.REPORT_TITLE.col).font = F_TITLE
    for i in (1, 2):
        ws.cell(sc.REPORT_TITLE.row + i, sc.REPORT_TITLE.col).font = F_SUB
    for b in (sc.REPORT_TITLE_BLOCK, sc.REPORT_INFO, sc.REPORT_DECISIONS):
        for i in range(b.n_rows):
            ws.cell(b.row + i, b.col).font = F_BOLD
    for b, text in REPORT_HEADINGS:
        _font_all(ws, b.row - 2, 2, text, F_HEAD)
    _font_all(ws, sc.REPORT_CHARTS_ROW - 1, 2, "Responses against speed", F_HEAD)
    # the clause on one line (wide enough for the longest), the note and status wrapped
    _wrap(ws, sc.REPORT_CHECK_NOTES, (1, 2), indent=(0,))
    _wrap(ws, sc.REPORT_SPANS, (10, 11))
    _wrap(ws, sc.REPORT_CHECKS, (0,))
    _wrap(ws, sc.REPORT_DESIGN, ())
    # "Within the speed range" one character in from the right-aligned f3·D before it
    _wrap(ws, sc.REPORT_RESONANCE, (7,), indent=(7,))
    # "PASS *" / "FAIL *" (provisional) as well as PASS and FAIL; the verdict line too
    _pass_fail_prefix(ws, sc.REPORT_CHECKS.ref.column(sc.CHECK_RESULT_COL).split("!")[1])
    _pass_fail_prefix(ws, cell(sc.REPORT_INFO.row, sc.REPORT_INFO.col + 1))
    _pass_fail_prefix(ws, sc.REPORT_INTERACTION.ref.column(6).split("!")[1])


def _report(wb: Workbook, names: dict[str, str]) -> None:
    """The printable Report sheet: its blocks and the page setup (A4 landscape, fit to
    width, the title rows on every page, "Page i of n")."""
    ws = wb[sc.SHEET_REPORT]
    _report_blocks(ws, names)
    ws.column_dimensions["A"].width = 2
    ws.page_setup.orientation = "landscape"
    ws.page_setup.paperSize = ws.PAPERSIZE_A4
    ws.page_setup.fitToWidth = 1
    ws.page_setup.fitToHeight = 0
    _fit_page(ws)
    ws.print_title_rows = "1:3"
    for row in REPORT_BREAKS:
        ws.row_breaks.append(Break(id=row))
    ws.print_area = f"A1:{cell(sc.REPORT_NOTES.ref.last_row, sc.REPORT_LAST_COL)}"
    ws.page_margins.top = 0.8
    ws.page_margins.bottom = 0.7
    ws.page_margins.left = ws.page_margins.right = 0.5
    _header(ws).left.text = "ttbi design check"
    _header(ws).center.text = "(not run)"
    _header(ws).right.text = "&D"
    _header(ws, footer=True).left.text = "&F"
    _header(ws, footer=True).right.text = "Page &P of &N"


REPORT_BREAKS = (
    sc.REPORT_CHECKS.row - 3,
    sc.REPORT_CHARTS_ROW - 2,
    sc.REPORT_PAGE_BREAK,
)
"""Rows after which the Report starts a new page: before the checks, before the first
chart, before the second chart."""


def _log(wb: Workbook, names: dict[str, str]) -> None:
    """The Log sheet: the log and the equivalent case file."""
    ws = wb[sc.SHEET_LOG]
    _title(
        ws,
        "Log",
        "Echo of the inputs, the equivalent case file, warnings, versions, "
        "run time and seeds of the last run. Written by ttbi.",
    )
    _block(ws, sc.LOG, names)
    _block(ws, sc.CASE_TEXT, names)
    ws.column_dimensions["A"].width = 2
    _print_setup(ws, f"A1:{cell(sc.LOG.ref.last_row, sc.LOG.ref.last_col)}")


def _results(wb: Workbook, names: dict[str, str]) -> None:
    """Every result sheet of the single-bridge run, in tab order."""
    for build in (
        _messages,
        _summary,
        _envelopes,
        _spans,
        _modes,
        _interaction,
        _report,
        _log,
    ):
        build(wb, names)
