"""What the conversion reports and where each case-file value came from.

A :class:`Message` is one line of the Messages sheet; a :class:`Loc` is the workbook cell (or
range) of one case-file location (``"[bridge] spans[1]"``); :func:`translate` moves a
problem the case-file parser reports to that cell, the case-file key kept in the message.
An :class:`EchoLine` is one input as the Log echoes it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref, parse_ref
from ttbi_excel.io.errors import InputProblem

Level = Literal["ERROR", "WARNING", "NOTE", "INFO"]


@dataclass(frozen=True)
class Message:
    """One line of the Messages sheet.

    Attributes
    ----------
    level : {"ERROR", "WARNING", "NOTE", "INFO"}
    where : str
        ``Sheet!Cell`` (or a range, or ``"Sheet (sheet)"``); empty for general messages.
    value : str
        What was found (as text).
    text : str
        What is expected (for errors) or the message.
    case_key : str
        The case-file location, where there is one.
    """

    level: Level
    where: str
    value: str
    text: str
    case_key: str = ""

    def problem(self) -> InputProblem:
        """As an :class:`InputProblem` (the case-file key appended to the expectation)."""
        key = f" (case file: {self.case_key})" if self.case_key else ""
        return InputProblem(self.where, self.value, self.text + key)


@dataclass(frozen=True)
class Loc:
    """Where a case-file value came from.

    Attributes
    ----------
    where : str
        ``Sheet!Cell`` or ``Sheet!C5:C9``.
    raw : CellValue
        The cell value as entered (single cells only).
    single : bool
        True for one cell.
    unit, case_unit : str
        Unit of the cell and of the case-file value (equal when ``scale`` is 1).
    scale : float
    """

    where: str
    raw: sc.CellValue = None
    single: bool = False
    unit: str = ""
    case_unit: str = ""
    scale: float = 1.0


@dataclass(frozen=True)
class EchoLine:
    """One input, as echoed into the Log: where, what, the value as entered, its unit."""

    where: str
    item: str
    value: sc.CellValue
    unit: str


def show(v: sc.CellValue) -> str:
    """A cell value as shown in messages: ``'text'``, ``-5.0``, ``(empty)``."""
    if v is None or (isinstance(v, str) and not v.strip()):
        return "(empty)"
    if isinstance(v, bool):
        return "TRUE" if v else "FALSE"
    if isinstance(v, float):
        return f"{v:.10g}"
    return repr(v)


def _lookup(key: str, locs: Mapping[str, Loc]) -> tuple[str, Loc] | None:
    """The case-file location, or the nearest table or list holding it, that has a cell."""
    k = key
    while k:
        if k in locs:
            return k, locs[k]
        cut = max(k.rfind(" "), k.rfind("["), k.rfind("#"))
        if cut <= 0:
            break
        k = k[:cut].rstrip()
    return None


def _inside(where: str, ranges: list[Ref]) -> bool:
    """``where`` lies within one of ``ranges`` (the cells that could not be read)."""
    r = parse_ref(where)
    if r is None:
        return False
    return any(
        r.sheet == q.sheet
        and q.row <= r.row
        and r.last_row <= q.last_row
        and q.col <= r.col
        and r.last_col <= q.last_col
        for q in ranges
    )


def _contains_reported(where: str, reported: list[Ref]) -> bool:
    """``where`` is a range holding a cell whose error is reported already."""
    r = parse_ref(where)
    if r is None or (r.n_rows == 1 and r.n_cols == 1):
        return False
    return any(
        q.sheet == r.sheet and r.row <= q.row <= r.last_row and r.col <= q.col <= r.last_col
        for q in reported
    )


def translate(p: InputProblem, locs: Mapping[str, Loc], label: str) -> Message:
    """Move a case-file problem to the workbook cell its value came from."""
    hit = _lookup(p.where, locs)
    if hit is None:
        return Message("ERROR", label, p.value, p.expected, p.where)
    key, loc = hit
    value = p.value
    text = p.expected
    if loc.single and key == p.where:
        value = show(loc.raw)
        if loc.scale != 1.0 or (loc.case_unit and loc.case_unit != loc.unit):
            text += (
                f" — the case file's unit is {loc.case_unit}; this cell is in {loc.unit} "
                f"(case value = cell × {loc.scale:g})"
            )
    if value == "[]":
        value = "(empty)"
    if p.value.startswith("(unknown key"):
        text = f"an empty cell: this column does not apply to the row's section type ({text})"
    return Message("ERROR", loc.where, value, text, p.where)
