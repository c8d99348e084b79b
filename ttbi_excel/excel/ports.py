"""Workbook ports: the only way ttbi reads and writes a workbook.

A port exchanges **scalars and 2-D lists** only: ``read`` returns rows of cell values,
``write`` takes rows of cell values, ``defined_names`` returns name → reference text. All
parsing, validation, unit conversion and formatting decisions live in shared code
(:mod:`ttbi_excel.excel.reader`, :mod:`ttbi_excel.excel.convert`,
:mod:`ttbi_excel.excel.writer`), so the two adapters cannot drift apart:

- :class:`OpenpyxlPort` — files (CLI, CI, batch), this module;
- :class:`~ttbi_excel.excel.addin.XlwingsPort` — a live Excel session (the ribbon button), a thin
  adapter with the same methods over ``book.names``, ``sheet.range(ref).value`` and
  ``clear_contents``.

Cell values are ``str | int | float | bool | datetime | None`` (``None`` = empty cell).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Sequence
from datetime import date, datetime, time, timedelta
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

from openpyxl import Workbook, load_workbook
from openpyxl.utils.cell import range_boundaries
from openpyxl.worksheet.worksheet import Worksheet

from ttbi_excel.excel.schema import CellValue

Rows = list[list[CellValue]]


def _plain(v: Any) -> CellValue:
    """An openpyxl value as a port value (dates and rich text become text)."""
    if v is None or isinstance(v, str | int | float | bool | datetime):
        return v
    if isinstance(v, date | time | timedelta):
        return v.isoformat() if not isinstance(v, timedelta) else str(v)
    return str(v)


@runtime_checkable
class WorkbookPort(Protocol):
    """What :func:`ttbi_excel.excel.app.run_workbook` needs from a workbook.

    ``ref`` arguments are local A1 ranges without the sheet (``"C5"``, ``"C5:E9"``).
    """

    @property
    def label(self) -> str:
        """Name of the workbook for messages (usually the file name)."""
        ...

    def sheet_names(self) -> list[str]:
        """Names of all sheets (hidden ones included), in tab order."""
        ...

    def defined_names(self) -> dict[str, str]:
        """Workbook-scope defined names → what they refer to (``"Sheet!$A$1:$B$2"``)."""
        ...

    def read(self, sheet: str, ref: str) -> Rows:
        """Values of a range as rows (always 2-D); formulas give their computed value."""
        ...

    def write(self, sheet: str, anchor: str, rows: Sequence[Sequence[CellValue]]) -> None:
        """Write rows of values with their top-left cell at ``anchor``."""
        ...

    def clear(self, sheet: str, ref: str) -> None:
        """Empty the values of a range (formats stay)."""
        ...

    def set_page_header(self, sheet: str, left: str, center: str, right: str) -> None:
        """Set the printed page header of a sheet (three text parts)."""
        ...


class OpenpyxlPort:
    """A port over an openpyxl workbook (a file loaded in memory).

    Parameters
    ----------
    wb : openpyxl.Workbook
        The workbook, loaded with formulas (``data_only=False``).
    label : str
        Name used in messages.
    path : Path, optional
        The file it was loaded from: formula cells in inputs are then read from the values
        Excel or LibreOffice cached there (openpyxl never computes formulas).
    """

    def __init__(self, wb: Workbook, label: str = "workbook", path: Path | None = None) -> None:
        self.wb = wb
        self._label = label
        self._path = path
        self._values: Workbook | None = None

    @classmethod
    def open(cls, path: str | Path) -> OpenpyxlPort:
        """Load a workbook file (``.xlsx`` or ``.xlsm``, macros kept)."""
        p = Path(path)
        wb = load_workbook(p, keep_vba=p.suffix.lower() == ".xlsm")
        return cls(wb, p.name, p)

    @property
    def label(self) -> str:
        """Name of the workbook for messages."""
        return self._label

    def sheet_names(self) -> list[str]:
        """Names of all sheets."""
        return list(self.wb.sheetnames)

    def defined_names(self) -> dict[str, str]:
        """Workbook-scope defined names → reference text."""
        return {name: str(dn.attr_text) for name, dn in self.wb.defined_names.items()}

    def _ws(self, sheet: str) -> Worksheet:
        ws = self.wb[sheet]
        if not isinstance(ws, Worksheet):
            raise KeyError(f"{sheet!r} is not a worksheet")
        return ws

    def _cached(self, sheet: str, row: int, col: int) -> CellValue:
        if self._path is None:
            return None
        if self._values is None:
            self._values = load_workbook(self._path, data_only=True, read_only=False)
        ws = self._values[sheet]
        v: Any = ws.cell(row, col).value if isinstance(ws, Worksheet) else None
        return _plain(v)

    def read(self, sheet: str, ref: str) -> Rows:
        """Values of a range; a formula gives its cached value (None if never computed)."""
        ws = self._ws(sheet)
        c0, r0, c1, r1 = range_boundaries(ref)
        assert c0 is not None and r0 is not None and c1 is not None and r1 is not None
        cells: dict[tuple[int, int], Any] = ws._cells
        out: Rows = []
        for r in range(r0, r1 + 1):
            row: list[CellValue] = []
            for c in range(c0, c1 + 1):
                cc = cells.get((r, c))
                v = None if cc is None else cc.value
                if isinstance(v, str) and cc is not None and cc.data_type == "f":
                    row.append(self._cached(sheet, r, c))
                else:
                    row.append(_plain(v))
            out.append(row)
        return out

    def write(self, sheet: str, anchor: str, rows: Sequence[Sequence[CellValue]]) -> None:
        """Write rows of values from ``anchor``; ``None`` empties a cell."""
        ws = self._ws(sheet)
        c0, r0, _, _ = range_boundaries(anchor)
        assert c0 is not None and r0 is not None
        cells: dict[tuple[int, int], Any] = ws._cells
        for i, row in enumerate(rows):
            for j, v in enumerate(row):
                key = (r0 + i, c0 + j)
                if v is None:
                    cc = cells.get(key)
                    if cc is not None:
                        cc.value = None
                    continue
                c = ws.cell(key[0], key[1])
                c.value = v
                if isinstance(v, str):
                    c.data_type = "s"  # text is never turned into a formula

    def clear(self, sheet: str, ref: str) -> None:
        """Empty the values of a range."""
        ws = self._ws(sheet)
        c0, r0, c1, r1 = range_boundaries(ref)
        assert c0 is not None and r0 is not None and c1 is not None and r1 is not None
        cells: dict[tuple[int, int], Any] = ws._cells
        for (r, c), cc in cells.items():
            if r0 <= r <= r1 and c0 <= c <= c1:
                cc.value = None

    def set_page_header(self, sheet: str, left: str, center: str, right: str) -> None:
        """Set the odd-page header of a sheet."""
        item = self._ws(sheet).oddHeader
        assert item is not None
        item.left.text = left
        item.center.text = center
        item.right.text = right

    def save(self, path: str | Path) -> Path:
        """Save the workbook atomically to ``path``."""
        return save_atomic(self.wb, Path(path))


def save_atomic(wb: Workbook, path: Path) -> Path:
    """Save ``wb`` to a temporary file next to ``path``, then rename it over ``path``.

    A crash or an error while saving never leaves a half-written workbook behind.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}-", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    try:
        wb.save(tmp)
        if path.exists():
            mode = path.stat().st_mode & 0o777
        else:
            umask = os.umask(0)
            os.umask(umask)
            mode = 0o666 & ~umask
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    return path
