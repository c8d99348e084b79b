"""Build the ttbi workbook template with openpyxl.

The committed ``templates/ttbi_template.xlsx`` is the output of :func:`build_template`;
``python -m ttbi_excel.excel.template [OUT.xlsx]`` (or ``ttbi template OUT.xlsx``) writes it, and
a test fails when the committed file differs from a fresh build.

Everything is driven by :mod:`ttbi_excel.excel.schema`: input cells (unit, default, description,
data validation, number format, unlocked), input tables, preview formulas, result blocks,
conditional formats, native charts pointing at the result blocks, defined names, sheet
protection (input sheets: labels and formulas locked) and the Report page setup.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from datetime import datetime
from pathlib import Path
from typing import Any

from openpyxl import Workbook
from openpyxl.chart import Reference, ScatterChart, Series
from openpyxl.chart.data_source import StrRef
from openpyxl.chart.series import SeriesLabel
from openpyxl.comments import Comment
from openpyxl.formatting.rule import CellIsRule
from openpyxl.styles import Alignment, Border, Font, PatternFill, Protection, Side
from openpyxl.workbook.defined_name import DefinedName
from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.header_footer import HeaderFooterItem
from openpyxl.worksheet.pagebreak import Break
from openpyxl.worksheet.properties import PageSetupProperties
from openpyxl.worksheet.worksheet import Worksheet

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref, cell, cell_range, quote_sheet
from ttbi_excel.excel.study_export import build_study_sheets

DEFAULT_PATH = Path(__file__).resolve().parents[2] / "templates" / "ttbi_template.xlsx"
"""Where the committed template lives in a source checkout."""

FONT = "Calibri"
FIXED_TIME = datetime(2025, 1, 1)
"""Document timestamps of the template (fixed, so that builds are reproducible)."""

F_TITLE = Font(name=FONT, size=16, bold=True, color="1F3864")
F_SUB = Font(name=FONT, size=10, italic=True, color="595959")
F_HEAD = Font(name=FONT, size=11, bold=True, color="1F3864")
F_BOLD = Font(name=FONT, size=10, bold=True)
F_BODY = Font(name=FONT, size=10)
F_NOTE = Font(name=FONT, size=9, italic=True, color="595959")
FILL_INPUT = PatternFill("solid", fgColor="FFF2CC")
FILL_HEAD = PatternFill("solid", fgColor="D9E1F2")
FILL_PREVIEW = PatternFill("solid", fgColor="EDEDED")
FILL_PASS = PatternFill("solid", fgColor="C6EFCE")
FILL_FAIL = PatternFill("solid", fgColor="FFC7CE")
FILL_GREY = PatternFill("solid", fgColor="E7E6E6")
FILL_WARN = PatternFill("solid", fgColor="FFEB9C")
THIN = Side(style="thin", color="BFBFBF")
BOX = Border(left=THIN, right=THIN, top=THIN, bottom=THIN)
UNLOCKED = Protection(locked=False)

WORKFLOW = (
    ("1.", "Project", "name, maximum line speed, track type (slab / ballasted), comfort level."),
    (
        "2.",
        "Bridge",
        "continuity, damping and one row per span: length and a section (slab, "
        "beam, composite box by height, or direct EI and mass); optional support springs.",
    ),
    (
        "3.",
        "Track",
        "track mass per track (blank = the default of the track type); the "
        "slab-track model of the interaction analysis.",
    ),
    (
        "4.",
        "Trains",
        "HSLM-A (all ten), single HSLM trains, HSLM-B, or user trains with their axles.",
    ),
    (
        "5.",
        "Analysis",
        "method (moving force, interaction or both), speed range and step, "
        "modes and numerics, LM71 factors, interaction settings (realisations, track quality, "
        "seed, speeds).",
    ),
    (
        "6.",
        "Limits",
        "deck acceleration limit, running-safety limits and the EN 1990 "
        "Figure A2.3 comfort table (editable; curves above 220 km/h are provisional).",
    ),
    (
        "7.",
        "Run",
        "in Excel: ribbon tab ttbi ▸ Run check (the add-in: ttbi excel install); "
        "progress shows in the status bar. Without Excel: ttbi run THIS.xlsx (writes "
        "THIS_results.xlsx; this file is not changed).",
    ),
    (
        "8.",
        "Read",
        "Messages (problems, warnings) → Summary (PASS/FAIL of every check) → "
        "Envelopes, Modes, Interaction (charts against speed) → Report (printable; PDF: ttbi "
        "report THIS_results.xlsx --pdf) → Log.",
    ),
    (
        "9.",
        "Study",
        "a parametric study over many bridges instead of one: fill in the Study sheet (types, "
        "spans, numbers of spans, heights or sized, trains, speeds, interaction, qualities) "
        "and press ttbi ▸ Run study with the Study sheet active, or run ttbi study THIS.xlsx "
        "(writes THIS_study_results.xlsx). Results: Study summary (with two charts), Study "
        "cases, Study failures.",
    ),
)


def _font_all(ws: Worksheet, row: int, col: int, value: Any, font: Font = F_BODY) -> None:
    c = ws.cell(row, col, value)
    c.font = font


def _cell(ws: Worksheet, row: int, col: int) -> Any:
    return ws.cell(row, col)


def _fit_page(ws: Worksheet) -> None:
    if ws.sheet_properties.pageSetUpPr is None:
        ws.sheet_properties.pageSetUpPr = PageSetupProperties()
    ws.sheet_properties.pageSetUpPr.fitToPage = True


def _header(ws: Worksheet, footer: bool = False) -> HeaderFooterItem:
    item = ws.oddFooter if footer else ws.oddHeader
    assert item is not None
    return item


def _title(ws: Worksheet, title: str, subtitle: str) -> None:
    _font_all(ws, 1, 2, title, F_TITLE)
    _font_all(ws, 2, 2, subtitle, F_SUB)


def _abs(ref: Ref) -> str:
    return ref.absolute


def _validation(
    kind: sc.Kind,
    choices: Sequence[str],
    minimum: float | None,
    maximum: float | None,
    min_open: bool,
    title: str,
    prompt: str,
    list_formula: str | None = None,
    custom: str | None = None,
) -> DataValidation:
    kw: dict[str, Any] = {
        "allow_blank": True,
        "showErrorMessage": True,
        "showInputMessage": True,
        "promptTitle": title[:32],
        "prompt": prompt[:255],
        "errorTitle": title[:32],
    }
    if custom is not None:
        kw.update(type="custom", formula1=custom)
        error = prompt
    elif kind in ("choice", "yesno"):
        kw.update(type="list", formula1=list_formula or '"' + ",".join(choices) + '"')
        error = (
            "Pick a train from the list or type a user train's name."
            if list_formula
            else "Pick one of: " + ", ".join(choices)
        )
    elif kind == "text":
        kw.update(type="textLength", operator="lessThanOrEqual", formula1="255")
        error = "Text of at most 255 characters."
    else:
        kw["type"] = "whole" if kind == "integer" else "decimal"
        if minimum is not None and maximum is not None:
            kw.update(operator="between", formula1=f"{minimum:g}", formula2=f"{maximum:g}")
            rng = f"from {minimum:g} to {maximum:g}"
        elif minimum is not None:
            kw.update(
                operator="greaterThan" if min_open else "greaterThanOrEqual",
                formula1=f"{minimum:g}",
            )
            rng = f"{'>' if min_open else '>='} {minimum:g}"
        else:
            kw.update(operator="between", formula1="-1E+300", formula2="1E+300")
            rng = "(any value)"
        error = f"A{'n integer' if kind == 'integer' else ' number'} {rng}."
    kw["error"] = error[:255]
    return DataValidation(**kw)


def _comment(text: str) -> Comment:
    c = Comment(text, "ttbi")
    c.width = 260
    c.height = 90
    return c


def _field_prompt(unit: str, default_text: str, description: str) -> str:
    u = f" [{unit}]" if unit else ""
    return f"{description}{u} Default: {default_text}."


def _input_sheet(
    ws: Worksheet,
    fields: Sequence[sc.InputField],
    heads: Sequence[sc.Heading],
    names: dict[str, str],
) -> None:
    for j, h in enumerate(("Input", "Value", "Unit", "Default", "Description"), start=2):
        c = ws.cell(4, j, h)
        c.font = F_BOLD
        c.fill = FILL_HEAD
    for head in heads:
        _font_all(ws, head.row, 2, head.text, F_HEAD)
    for f in fields:
        ws.cell(f.row, 2, f.label).font = F_BODY
        c = ws.cell(f.row, sc.VALUE_COL, f.default)
        c.font = F_BODY
        c.fill = FILL_INPUT
        c.border = BOX
        c.protection = UNLOCKED
        c.number_format = "@" if f.kind == "text" else f.number_format
        ws.cell(f.row, 4, f.unit or "–").font = F_NOTE
        ws.cell(f.row, 5, f.default_text).font = F_NOTE
        ws.cell(f.row, 6, f.description).font = F_NOTE
        dv = _validation(
            f.kind,
            f.choices,
            f.minimum,
            f.maximum,
            f.min_open,
            f.label,
            _field_prompt(f.unit, f.default_text, f.description),
        )
        ws.add_data_validation(dv)
        dv.add(f.ref.local)
        names[f.name] = _abs(f.ref)


def _table(ws: Worksheet, t: sc.InputTable, names: dict[str, str]) -> None:
    _font_all(ws, t.top, 2, t.title, F_HEAD)
    _font_all(ws, t.top + 1, 2, t.description, F_NOTE)
    for label, r in (("Column", t.top + 2), ("Unit", t.top + 3), ("Blank means", t.top + 4)):
        c = ws.cell(r, 2, label)
        c.font = F_BOLD
        c.fill = FILL_HEAD
    ref = t.ref
    for j, col in enumerate(t.columns):
        cc = ref.col + j
        h = ws.cell(t.top + 2, cc, col.header)
        h.font = F_BOLD
        h.fill = FILL_HEAD
        h.alignment = Alignment(wrap_text=True, vertical="top")
        h.comment = _comment(f"{col.header}: {col.description}")
        ws.cell(t.top + 3, cc, col.unit or "–").font = F_NOTE
        d = ws.cell(t.top + 4, cc, col.default_text)
        d.font = F_NOTE
        d.alignment = Alignment(wrap_text=True, vertical="top")
        letter = cell(1, cc)[:-1]
        ws.column_dimensions[letter].width = max(ws.column_dimensions[letter].width or 0, col.width)
        for i in range(t.n_rows):
            c = _cell(ws, ref.row + i, cc)
            c.fill = FILL_INPUT
            c.border = BOX
            c.font = F_BODY
            c.protection = UNLOCKED
            c.number_format = "@" if col.kind == "text" else col.number_format
        custom = None
        first = cell(ref.row, cc)
        if t is sc.SUPPORTS:
            word = "rigid" if col.key == "k_vertical" else "clamped"
            op = ">" if col.key == "k_vertical" else ">="
            custom = f'=OR({first}="{word}",AND(ISNUMBER({first}),{first}{op}0))'
        list_formula = None
        choices = col.choices
        if t is sc.TRAINS:
            last = 1 + len(sc.HSLM_CHOICES) + sc.USER_TRAINS.n_rows
            list_formula = f"={quote_sheet(sc.SHEET_LISTS)}!$A$2:$A${last}"
            choices = sc.HSLM_CHOICES
        dv = _validation(
            col.kind,
            choices,
            col.minimum,
            col.maximum,
            col.min_open,
            col.header,
            _field_prompt(col.unit, col.default_text, col.description),
            list_formula=list_formula,
            custom=custom,
        )
        ws.add_data_validation(dv)
        dv.add(cell_range(ref.row, cc, ref.last_row, cc))
    for i in range(t.n_rows):
        ws.cell(ref.row + i, 2, t.row_label.format(i=i + 1)).font = F_BODY
    for i, row in enumerate(t.default_rows):
        for j, v in enumerate(row):
            ws.cell(ref.row + i, ref.col + j, v)
    names[t.name] = _abs(ref)


def _previews(wb: Workbook, names: dict[str, str]) -> None:
    for p in sc.PREVIEWS:
        ws = wb[p.sheet]
        c0 = sc.PREVIEW_COL
        ws.cell(4, c0 - 1, "Preview").font = F_BOLD
        ws.cell(4, c0 - 1).fill = FILL_HEAD
        ws.cell(p.row, c0 - 1, p.label).font = F_NOTE
        max_row = sc.input_field("in_speed_max").row
        formula = p.formula.format(max_row=max_row, **_name_refs())
        c = ws.cell(p.row, c0, formula)
        c.fill = FILL_PREVIEW
        c.number_format = p.number_format
        c.font = F_BODY
        ws.cell(p.row, c0 + 1, p.unit).font = F_NOTE
    # span-table previews
    ws = wb[sc.SHEET_BRIDGE]
    t = sc.SPANS
    ref = t.ref
    col_of = {c.key: ref.col + j for j, c in enumerate(t.columns)}
    for k, (label, unit, formula, fmt) in enumerate(sc.SPAN_PREVIEWS):
        cc = ref.last_col + 1 + k
        h = ws.cell(t.top + 2, cc, f"{label} (preview)")
        h.font = F_BOLD
        h.fill = FILL_PREVIEW
        h.alignment = Alignment(wrap_text=True, vertical="top")
        ws.cell(t.top + 3, cc, unit).font = F_NOTE
        ws.column_dimensions[cell(1, cc)[:-1]].width = 12
        for i in range(t.n_rows):
            r = ref.row + i
            subs = {key: cell(r, c) for key, c in col_of.items()}
            subs["length_first"] = f"${cell(1, col_of['length'])[:-1]}${ref.row}"
            c = ws.cell(r, cc, formula.format(**subs))
            c.fill = FILL_PREVIEW
            c.number_format = fmt
            c.font = F_BODY


def _name_refs() -> dict[str, str]:
    return {f.name: f.name for f in sc.INPUT_FIELDS}


def _start(wb: Workbook, names: dict[str, str]) -> None:
    ws = wb[sc.SHEET_START]
    _title(
        ws,
        "ttbi — dynamic design check of railway bridges",
        "EN 1990 Annex A2 / EN 1991-2: HSLM moving-force check; train–track–bridge "
        "interaction: running safety and comfort",
    )
    ws.cell(3, 2, "Template version").font = F_BOLD
    ws.cell(sc.VERSION_CELL.row, sc.VERSION_CELL.col, sc.TEMPLATE_VERSION).font = F_BODY
    names[sc.VERSION_NAME] = _abs(sc.VERSION_CELL)
    ws.cell(4, 2, "Last run").font = F_BOLD
    c = ws.cell(4, 3, f"={sc.STATUS_NAME}")
    c.font = F_BODY
    c.fill = FILL_PREVIEW
    _font_all(ws, 6, 2, "Workflow", F_HEAD)
    for i, (n, sheet, text) in enumerate(WORKFLOW):
        r = 7 + i
        ws.cell(r, 2, f"{n} {sheet}").font = F_BOLD
        ws.cell(r, 3, text).font = F_BODY
    r = 7 + len(WORKFLOW) + 1
    _font_all(ws, r, 2, "Conventions", F_HEAD)
    notes = (
        (
            "Input cell",
            "yellow cells are inputs; every one has a unit, a default, a "
            "description (shown when selected) and data validation.",
            FILL_INPUT,
        ),
        (
            "Preview",
            "grey cells are formulas previewing a value from the inputs; the run "
            "computes everything itself.",
            FILL_PREVIEW,
        ),
        (
            "Protection",
            "labels and formulas are protected (no password: Review ▸ Unprotect "
            "sheet). Keep the sheet names and the defined names (in_*, out_*, msg_*): ttbi "
            "finds every cell through them.",
            None,
        ),
        (
            "Results",
            "the run writes only the result sheets and Messages; it never changes an input cell.",
            None,
        ),
        (
            "Status",
            "values from EN 1991-2 / EN 1990 carry a status; several are UNVERIFIED "
            "and the Figure A2.3 curves above 220 km/h are provisional (docs/eurocode-data.md).",
            None,
        ),
    )
    for i, (label, text, fill) in enumerate(notes):
        ws.cell(r + 1 + i, 2, label).font = F_BOLD
        if fill is not None:
            ws.cell(r + 1 + i, 2).fill = fill
        ws.cell(r + 1 + i, 3, text).font = F_BODY
    ws.column_dimensions["A"].width = 2
    ws.column_dimensions["B"].width = 18
    ws.column_dimensions["C"].width = 120


def _lists(wb: Workbook) -> None:
    ws = wb[sc.SHEET_LISTS]
    ws.cell(1, 1, "Trains").font = F_BOLD
    for i, name in enumerate(sc.HSLM_CHOICES):
        ws.cell(2 + i, 1, name)
    ut = sc.USER_TRAINS.ref
    for i in range(sc.USER_TRAINS.n_rows):
        src = f"{quote_sheet(ut.sheet)}!{cell(ut.row + i, ut.col)}"
        ws.cell(2 + len(sc.HSLM_CHOICES) + i, 1, f'=IF({src}="","",{src})')
    ws.sheet_state = "hidden"


def _block(ws: Worksheet, b: sc.ResultBlock, names: dict[str, str]) -> None:
    ref = b.ref
    if b.header:
        for j, h in enumerate(b.headers):
            c = ws.cell(ref.row - 1, ref.col + j, h)
            c.font = F_BOLD
            c.fill = FILL_HEAD
            c.alignment = Alignment(wrap_text=True, vertical="top")
    for j in range(b.n_cols):
        fmt = b.format_of(j)
        if fmt != "General":
            for i in range(b.n_rows):
                ws.cell(ref.row + i, ref.col + j).number_format = fmt
        if j < len(b.widths) and b.widths[j]:
            ws.column_dimensions[cell(1, ref.col + j)[:-1]].width = b.widths[j]
    names[b.name] = _abs(ref)


def _pass_fail(ws: Worksheet, rng: str) -> None:
    ws.conditional_formatting.add(
        rng,
        CellIsRule(
            operator="equal",
            formula=['"PASS"'],
            fill=FILL_PASS,
            font=Font(name=FONT, color="006100", bold=True),
        ),
    )
    ws.conditional_formatting.add(
        rng,
        CellIsRule(
            operator="equal",
            formula=['"FAIL"'],
            fill=FILL_FAIL,
            font=Font(name=FONT, color="9C0006", bold=True),
        ),
    )
    ws.conditional_formatting.add(
        rng, CellIsRule(operator="equal", formula=['"NOT RUN"'], fill=FILL_GREY)
    )


def _print_setup(ws: Worksheet, area: str, landscape: bool = True) -> None:
    ws.page_setup.orientation = "landscape" if landscape else "portrait"
    ws.page_setup.paperSize = ws.PAPERSIZE_A4
    ws.page_setup.fitToWidth = 1
    ws.page_setup.fitToHeight = 0
    _fit_page(ws)
    ws.print_area = area
    _header(ws, footer=True).left.text = "&F ▸ &A"
    _header(ws, footer=True).right.text = "Page &P of &N"


def _results(wb: Workbook, names: dict[str, str]) -> None:
    # Messages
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
    # Summary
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
        (sc.DYNAMIC_FACTORS, "Dynamic increment φ'dyn per train (EN 1991-2 6.4.6.5)"),
        (sc.FREQUENCY_LIMITS, "First frequency against EN 1991-2 Figure 6.10 (information)"),
    ):
        if title:
            _font_all(ws, b.row - 2, 2, title, F_HEAD)
        _block(ws, b, names)
    _pass_fail(ws, sc.CHECKS.ref.column(sc.CHECK_RESULT_COL).split("!")[1])
    ws.column_dimensions["A"].width = 2
    ws.freeze_panes = "A5"
    _print_setup(ws, f"A1:{cell(sc.FREQUENCY_LIMITS.ref.last_row, sc.CHECKS.ref.last_col)}")
    # Envelopes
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
    # Modes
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
    # Interaction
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
    # Report
    ws = wb[sc.SHEET_REPORT]
    for b in (sc.REPORT_TITLE, sc.REPORT_INFO, sc.REPORT_CHECKS, sc.REPORT_NOTES):
        _block(ws, b, names)
    ws.cell(sc.REPORT_TITLE.row, sc.REPORT_TITLE.col).font = F_TITLE
    for i in (1, 2):
        ws.cell(sc.REPORT_TITLE.row + i, sc.REPORT_TITLE.col).font = F_SUB
    for i in range(sc.REPORT_INFO.n_rows):
        ws.cell(sc.REPORT_INFO.row + i, sc.REPORT_INFO.col).font = F_BOLD
    _font_all(ws, sc.REPORT_CHECKS.row - 2, 2, "Design checks", F_HEAD)
    _font_all(ws, sc.REPORT_CHARTS_ROW - 1, 2, "Responses against speed", F_HEAD)
    _pass_fail(ws, sc.REPORT_CHECKS.ref.column(sc.CHECK_RESULT_COL).split("!")[1])
    ws.column_dimensions["A"].width = 2
    ws.page_setup.orientation = "portrait"
    ws.page_setup.paperSize = ws.PAPERSIZE_A4
    ws.page_setup.fitToWidth = 1
    ws.page_setup.fitToHeight = 0
    _fit_page(ws)
    ws.print_title_rows = "1:3"
    ws.row_breaks.append(Break(id=sc.REPORT_PAGE_BREAK))
    ws.print_area = f"A1:{cell(sc.REPORT_NOTES.ref.last_row, 12)}"
    ws.page_margins.top = 0.8
    ws.page_margins.bottom = 0.7
    ws.page_margins.left = ws.page_margins.right = 0.5
    _header(ws).left.text = "ttbi design check"
    _header(ws).center.text = "(not run)"
    _header(ws).right.text = "&D"
    _header(ws, footer=True).left.text = "&F"
    _header(ws, footer=True).right.text = "Page &P of &N"
    # Log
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


def _protect(wb: Workbook) -> None:
    for name in (sc.SHEET_START, *sc.INPUT_SHEETS, sc.SHEET_LISTS):
        ws = wb[name]
        ws.protection.sheet = True
        ws.protection.formatColumns = False
        ws.protection.formatRows = False


def build_template() -> Workbook:
    """Build the template workbook in memory.

    Returns
    -------
    openpyxl.Workbook
        Sheets, inputs, result blocks, charts, defined names and protection as described in
        :mod:`ttbi_excel.excel.schema`.
    """
    wb = Workbook()
    wb.remove(wb.active)  # type: ignore[arg-type]
    for name in sc.SHEETS:
        ws = wb.create_sheet(name)
        ws.sheet_properties.tabColor = (
            "FFC000"
            if name in sc.INPUT_SHEETS
            else "5B9BD5"
            if name in sc.RESULT_SHEETS
            else "A5A5A5"
        )
    names: dict[str, str] = {}
    _start(wb, names)
    subtitles = {
        sc.SHEET_PROJECT: "Project data, line speed, track type and comfort level.",
        sc.SHEET_BRIDGE: "Structural system, damping, spans with their sections, supports.",
        sc.SHEET_TRACK: "Track mass on the bridge; the track model of the interaction analysis.",
        sc.SHEET_TRAINS: "Trains to run: HSLM and user trains.",
        sc.SHEET_ANALYSIS: "Method, speeds, modes and numerics, interaction settings.",
        sc.SHEET_LIMITS: "Limits of the checks (editable defaults) and EN 1990 Figure A2.3.",
        sc.SHEET_STUDY: "A parametric study over many bridges (ttbi study THIS.xlsx, or the "
        "Run study button with this sheet active); the other input sheets are not used.",
    }
    for sheet in sc.INPUT_SHEETS:
        ws = wb[sheet]
        _title(ws, sheet, subtitles[sheet] + " Yellow cells are inputs.")
        _input_sheet(
            ws,
            [f for f in (*sc.INPUT_FIELDS, *sc.STUDY_FIELDS) if f.sheet == sheet],
            [h for h in (*sc.HEADINGS, *sc.STUDY_HEADINGS) if h.sheet == sheet],
            names,
        )
        ws.column_dimensions["A"].width = 2
        ws.column_dimensions["B"].width = 38
        ws.column_dimensions["C"].width = max(ws.column_dimensions["C"].width or 0, 20)
        ws.column_dimensions["D"].width = max(ws.column_dimensions["D"].width or 0, 11)
        ws.column_dimensions["E"].width = max(ws.column_dimensions["E"].width or 0, 14)
        for t in (*sc.INPUT_TABLES, sc.STUDY_LISTS):
            if t.sheet == sheet:
                _table(ws, t, names)
    _previews(wb, names)
    _lists(wb)
    _results(wb, names)
    _charts(wb)
    build_study_sheets(wb, sc.STUDY_LAYOUT, names)
    _protect(wb)
    for name, text in sorted(names.items()):
        wb.defined_names[name] = DefinedName(name, attr_text=text)
    expected = {n: r.absolute for n, r in sc.defined_names().items()}
    if names != expected:  # a schema entry the builder forgot, or the reverse
        raise AssertionError(f"template names differ from the schema: {set(names) ^ set(expected)}")
    wb.properties.creator = "ttbi"
    wb.properties.title = "ttbi workbook template"
    wb.properties.created = FIXED_TIME
    wb.properties.modified = FIXED_TIME
    wb.active = 0
    return wb


def fingerprint(wb: Workbook) -> dict[str, Any]:
    """What a workbook holds, as plain data: sheets, cells (value, number format, locked),
    data validations, conditional formats, defined names, charts, protection, print setup.

    Two builds compare equal when they would open identically in Excel, whatever the zip
    timestamps; the staleness tests of the committed template and examples use it.
    """
    out: dict[str, Any] = {
        "sheets": list(wb.sheetnames),
        "names": {n: str(d.attr_text) for n, d in sorted(wb.defined_names.items())},
    }
    for ws in wb.worksheets:
        cells = []
        for (r, c), cc in sorted(ws._cells.items()):
            locked = bool(cc.protection.locked)
            value = None if cc.value == "" else cc.value
            if value is None and cc.number_format == "General" and locked:
                continue
            cells.append((r, c, value, cc.number_format, locked))
        cfs = []
        for rng in ws.conditional_formatting:
            for rule in rng.rules:
                cfs.append((str(rng.sqref), rule.type, rule.operator, tuple(rule.formula or ())))
        charts = []
        for ch in getattr(ws, "_charts", []):
            charts.append(
                tuple(
                    (
                        s.xVal.numRef.f
                        if s.xVal is not None and s.xVal.numRef is not None
                        else None,
                        s.yVal.numRef.f
                        if s.yVal is not None and s.yVal.numRef is not None
                        else None,
                    )
                    for s in ch.series
                )
            )
        out[ws.title] = {
            "state": ws.sheet_state,
            "protected": bool(ws.protection.sheet),
            "cells": cells,
            "validations": sorted(
                (str(dv.sqref), dv.type, dv.operator, dv.formula1, dv.formula2)
                for dv in ws.data_validations.dataValidation
            ),
            "conditional": sorted(cfs),
            "charts": charts,
            "comments": sorted(
                (cc.coordinate, cc.comment.text)
                for cc in ws._cells.values()
                if cc.comment is not None
            ),
            "print_area": ws.print_area,
            "print_titles": ws.print_title_rows,
            "row_breaks": [b.id for b in ws.row_breaks.brk],
            "header": _hf_text(ws),
            "orientation": ws.page_setup.orientation,
            "widths": {k: d.width for k, d in sorted(ws.column_dimensions.items()) if d.width},
        }
    return out


def _hf_text(ws: Worksheet) -> tuple[str | None, ...]:
    parts: list[str | None] = []
    for item in (ws.oddHeader, ws.oddFooter):
        if item is None:
            parts += [None, None, None]
            continue
        parts += [item.left.text, item.center.text, item.right.text]
    return tuple(parts)


def write_template(path: str | Path = DEFAULT_PATH) -> Path:
    """Build the template and save it to ``path`` (atomically); return the path."""
    from ttbi_excel.excel.ports import save_atomic

    p = Path(path)
    save_atomic(build_template(), p)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m ttbi_excel.excel.template [OUT.xlsx]``: write the template."""
    args = list(sys.argv[1:] if argv is None else argv)
    out = write_template(args[0] if args else DEFAULT_PATH)
    sys.stdout.write(f"template written to {out}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
