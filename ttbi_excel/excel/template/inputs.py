"""The input sheets of the template: input cells with their unit, default, description and
data validation, input tables, the preview formulas next to them, and the hidden Lists sheet
(the train names the Trains table offers)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from openpyxl import Workbook
from openpyxl.styles import Alignment
from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.worksheet import Worksheet

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import cell, cell_range, quote_sheet
from ttbi_excel.excel.template.styles import (
    BOX,
    F_BODY,
    F_BOLD,
    F_HEAD,
    F_NOTE,
    FILL_HEAD,
    FILL_INPUT,
    FILL_PREVIEW,
    UNLOCKED,
    _abs,
    _cell,
    _comment,
    _font_all,
    _title,
)


def _number_text(x: float) -> str:
    """A bound as Excel reads it, exactly (``2147483647``, ``0.5``; never ``2.14748e+09``)."""
    return str(int(x)) if float(x).is_integer() else repr(float(x)).upper()


def _number_rule(
    kind: sc.Kind,
    minimum: float | None,
    maximum: float | None,
    min_open: bool,
    first: str,
) -> tuple[dict[str, Any], str]:
    """The data validation of a number or integer cell and its range in words: exactly the
    reader's rule (``> minimum`` when ``min_open``, else ``>= minimum``; ``<= maximum``).

    Excel's ``between`` includes both ends, so an open lower bound with an upper one is a
    custom formula on the range's first cell ``first`` (relative, as Excel applies it).
    """
    lo = None if minimum is None else _number_text(minimum)
    hi = None if maximum is None else _number_text(maximum)
    kw: dict[str, Any] = {"type": "whole" if kind == "integer" else "decimal"}
    if lo is not None and hi is not None and min_open:
        whole = f",INT({first})={first}" if kind == "integer" else ""
        kw = {
            "type": "custom",
            "formula1": f"AND(ISNUMBER({first}){whole},{first}>{lo},{first}<={hi})",
        }
        rng = f"> {lo} and <= {hi}"
    elif lo is not None and hi is not None:
        kw.update(operator="between", formula1=lo, formula2=hi)
        rng = f"from {lo} to {hi}"
    elif lo is not None:
        kw.update(operator="greaterThan" if min_open else "greaterThanOrEqual", formula1=lo)
        rng = f"{'>' if min_open else '>='} {lo}"
    elif hi is not None:
        kw.update(operator="lessThanOrEqual", formula1=hi)
        rng = f"<= {hi}"
    else:
        kw.update(operator="between", formula1="-1E+300", formula2="1E+300")
        rng = "(any value)"
    return kw, f"A{'n integer' if kind == 'integer' else ' number'} {rng}."


def _validation(
    kind: sc.Kind,
    choices: Sequence[str],
    minimum: float | None,
    maximum: float | None,
    min_open: bool,
    title: str,
    prompt: str,
    first: str,
    list_formula: str | None = None,
    custom: str | None = None,
) -> DataValidation:
    """The data validation of an input cell or table column whose first cell is ``first``."""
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
        rule, error = _number_rule(kind, minimum, maximum, min_open, first)
        kw.update(rule)
    kw["error"] = error[:255]
    return DataValidation(**kw)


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
            f.ref.local,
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
            last = 1 + len(sc.TRAIN_CHOICES) + sc.USER_TRAINS.n_rows
            list_formula = f"={quote_sheet(sc.SHEET_LISTS)}!$A$2:$A${last}"
            choices = sc.TRAIN_CHOICES
        dv = _validation(
            col.kind,
            choices,
            col.minimum,
            col.maximum,
            col.min_open,
            col.header,
            _field_prompt(col.unit, col.default_text, col.description),
            first,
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


def _lists(wb: Workbook) -> None:
    ws = wb[sc.SHEET_LISTS]
    ws.cell(1, 1, "Trains").font = F_BOLD
    for i, name in enumerate(sc.TRAIN_CHOICES):
        ws.cell(2 + i, 1, name)
    ut = sc.USER_TRAINS.ref
    for i in range(sc.USER_TRAINS.n_rows):
        src = f"{quote_sheet(ut.sheet)}!{cell(ut.row + i, ut.col)}"
        ws.cell(2 + len(sc.TRAIN_CHOICES) + i, 1, f'=IF({src}="","",{src})')
    ws.sheet_state = "hidden"


INPUT_SUBTITLES = {
    sc.SHEET_PROJECT: "Project data, line speed, track type and comfort level.",
    sc.SHEET_BRIDGE: "Structural system, damping, spans with their sections, supports.",
    sc.SHEET_TRACK: "Track mass on the bridge; the track model of the interaction analysis.",
    sc.SHEET_TRAINS: "Trains to run: HSLM and user trains.",
    sc.SHEET_ANALYSIS: "Method, speeds, modes and numerics, interaction settings.",
    sc.SHEET_LIMITS: "Limits of the checks (editable defaults) and EN 1990 Figure A2.3.",
    sc.SHEET_STUDY: "A parametric study over many bridges (ttbi study THIS.xlsx, or the "
    "Run study button with this sheet active); the other input sheets are not used.",
}
"""Subtitle of each input sheet (row 2)."""


def _input_sheets(wb: Workbook, names: dict[str, str]) -> None:
    """Every input sheet: title, fields with their headings, column widths, tables."""
    for sheet in sc.INPUT_SHEETS:
        ws = wb[sheet]
        _title(ws, sheet, INPUT_SUBTITLES[sheet] + " Yellow cells are inputs.")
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
