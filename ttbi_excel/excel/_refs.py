"""A1 references: parse and format ``Sheet!$A$1:$B$2`` text without touching a workbook."""

from __future__ import annotations

import re
from dataclasses import dataclass

from openpyxl.utils.cell import column_index_from_string, get_column_letter

_CELL = re.compile(r"^\$?([A-Za-z]{1,3})\$?(\d+)$")


@dataclass(frozen=True)
class Ref:
    """A rectangular range on one sheet (1-based rows and columns, inclusive).

    Attributes
    ----------
    sheet : str
        Sheet name (unquoted).
    row, col : int
        Top-left cell.
    last_row, last_col : int
        Bottom-right cell.
    """

    sheet: str
    row: int
    col: int
    last_row: int
    last_col: int

    @property
    def n_rows(self) -> int:
        """Number of rows."""
        return self.last_row - self.row + 1

    @property
    def n_cols(self) -> int:
        """Number of columns."""
        return self.last_col - self.col + 1

    @property
    def local(self) -> str:
        """The range without the sheet, e.g. ``"C5"`` or ``"C5:D9"``."""
        return cell_range(self.row, self.col, self.last_row, self.last_col)

    @property
    def absolute(self) -> str:
        """Defined-name text, e.g. ``"'Bridge'!$C$5:$D$9"``."""
        a = f"${get_column_letter(self.col)}${self.row}"
        if (self.last_row, self.last_col) == (self.row, self.col):
            return f"{quote_sheet(self.sheet)}!{a}"
        b = f"${get_column_letter(self.last_col)}${self.last_row}"
        return f"{quote_sheet(self.sheet)}!{a}:{b}"

    def cell(self, i: int, j: int) -> str:
        """``Sheet!A1`` address of the cell at 0-based offset (i, j) from the top-left."""
        return f"{self.sheet}!{cell(self.row + i, self.col + j)}"

    def column(self, j: int, first: int = 0, last: int | None = None) -> str:
        """``Sheet!C5:C9``: column j (0-based) from row offset ``first`` to ``last``."""
        last = self.n_rows - 1 if last is None else last
        c = self.col + j
        return f"{self.sheet}!{cell_range(self.row + first, c, self.row + last, c)}"

    def sub(self, i: int, j: int, n_rows: int, n_cols: int) -> Ref:
        """The sub-range at 0-based offset (i, j) of the given size."""
        return Ref(
            self.sheet,
            self.row + i,
            self.col + j,
            self.row + i + n_rows - 1,
            self.col + j + n_cols - 1,
        )

    def __str__(self) -> str:
        return f"{self.sheet}!{self.local}"


def cell(row: int, col: int) -> str:
    """``"C5"`` for row 5, column 3."""
    return f"{get_column_letter(col)}{row}"


def cell_range(row: int, col: int, last_row: int, last_col: int) -> str:
    """``"C5:D9"``, or ``"C5"`` for a single cell."""
    a = cell(row, col)
    return a if (row, col) == (last_row, last_col) else f"{a}:{cell(last_row, last_col)}"


def quote_sheet(sheet: str) -> str:
    """Sheet name as it appears in a formula (quoted when needed)."""
    if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.]*", sheet):
        return sheet
    return "'" + sheet.replace("'", "''") + "'"


def parse_ref(text: str) -> Ref | None:
    """Parse ``=Sheet!$A$1:$B$2`` (quotes, ``$`` and ``=`` optional); None if not a range.

    Broken references (``#REF!``), several areas and whole rows/columns give None.
    """
    t = text.strip()
    if t.startswith("="):
        t = t[1:]
    if "!" not in t or "#REF" in t.upper() or "," in t:
        return None
    sheet, _, addr = t.rpartition("!")
    if sheet.startswith("'") and sheet.endswith("'") and len(sheet) >= 2:
        sheet = sheet[1:-1].replace("''", "'")
    parts = addr.split(":")
    if len(parts) not in (1, 2) or not sheet:
        return None
    coords = []
    for p in parts:
        m = _CELL.match(p)
        if m is None:
            return None
        coords.append((int(m.group(2)), column_index_from_string(m.group(1).upper())))
    (r0, c0), (r1, c1) = coords[0], coords[-1]
    return Ref(sheet, min(r0, r1), min(c0, c1), max(r0, r1), max(c0, c1))
