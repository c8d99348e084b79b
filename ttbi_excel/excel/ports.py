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

Cell values are ``str | int | float | bool | datetime | None`` (``None`` = empty cell). A
cell holding an error (``#DIV/0!``, ``#REF!``, …) reads as that text; ``formulas`` tells
which cells hold a formula and whether the workbook holds its value (a file saved without
recalculation does not), so that :mod:`ttbi_excel.excel.reader` can refuse such an input
instead of taking it as blank.

:func:`load_file` opens a workbook file and turns every way a file can be unreadable (empty,
truncated, another format, encrypted) into one :class:`~ttbi_excel.io.errors.InputError`;
:func:`save_atomic` saves through a temporary file, so that a failed save (a full disk)
leaves neither a half-written file nor anything changed.
"""

from __future__ import annotations

import contextlib
import os
import re
import tempfile
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import UTC, date, datetime, time, timedelta
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

from openpyxl import Workbook, load_workbook
from openpyxl.utils.cell import range_boundaries
from openpyxl.worksheet.formula import ArrayFormula
from openpyxl.worksheet.worksheet import Worksheet
from openpyxl.writer.excel import ExcelWriter

from ttbi_excel.excel.rows import fit_wrapped_rows
from ttbi_excel.excel.schema import CellValue
from ttbi_excel.io.errors import InputError, InputProblem

Rows = list[list[CellValue]]

WORKBOOK_SUFFIXES = (".xlsx", ".xlsm")
"""The workbook formats ttbi reads and writes."""


@dataclass(frozen=True)
class Formula:
    """A cell's formula as the workbook holds it.

    Attributes
    ----------
    text : str
        The formula, ``"=B12*2"`` (a link to another workbook names its file:
        ``"=[rates.xlsx]Sheet1!A1"``).
    computed : bool
        The workbook holds the formula's value (Excel and LibreOffice store it when they
        save; a workbook written by a script without recalculating does not).
    """

    text: str
    computed: bool


Formulas = list[list[Formula | None]]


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
        """Values of a range as rows (always 2-D); formulas give their computed value, a cell
        error its text (``"#DIV/0!"``)."""
        ...

    def formulas(self, sheet: str, ref: str) -> Formulas:
        """The formula of each cell of a range as rows (None for a constant or an empty
        cell, and wherever the port does not tell)."""
        ...

    def write(
        self,
        sheet: str,
        anchor: str,
        rows: Sequence[Sequence[CellValue]],
        formats: Sequence[str] = (),
    ) -> None:
        """Write rows of values with their top-left cell at ``anchor``; ``formats`` holds
        the number format of each column's values (``"General"`` or a missing entry leaves
        the column's format as it is)."""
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
        """Load a workbook file (``.xlsx`` or ``.xlsm``, macros kept).

        Raises
        ------
        InputError
            The file is missing or not a readable workbook (:func:`load_file`).
        """
        p = Path(path)
        return cls(load_file(p), p.name, p)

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

    def _cached(self, sheet: str, row: int, col: int) -> Any:
        """The cell as the file stores its value (a formula as its cached value; the
        workbook of values is loaded at the first formula met); None without a file or
        such a cell."""
        if self._path is None:
            return None
        if self._values is None:
            self._values = load_workbook(self._path, data_only=True, read_only=False)
        ws = self._values[sheet]
        if not isinstance(ws, Worksheet):
            return None
        cells: dict[tuple[int, int], Any] = ws._cells
        return cells.get((row, col))

    def _cells(self, sheet: str, ref: str) -> list[list[tuple[int, int, Any]]]:
        """``(row, col, cell or None)`` of a range, as rows."""
        ws = self._ws(sheet)
        c0, r0, c1, r1 = range_boundaries(ref)
        assert c0 is not None and r0 is not None and c1 is not None and r1 is not None
        cells: dict[tuple[int, int], Any] = ws._cells
        return [[(r, c, cells.get((r, c))) for c in range(c0, c1 + 1)] for r in range(r0, r1 + 1)]

    def read(self, sheet: str, ref: str) -> Rows:
        """Values of a range; a formula gives its cached value (None if never computed)."""
        out: Rows = []
        for cells in self._cells(sheet, ref):
            row: list[CellValue] = []
            for r, c, cc in cells:
                if cc is not None and cc.data_type == "f":
                    cached = self._cached(sheet, r, c)
                    row.append(None if cached is None else _plain(cached.value))
                else:
                    row.append(None if cc is None else _plain(cc.value))
            out.append(row)
        return out

    def formulas(self, sheet: str, ref: str) -> Formulas:
        """The formulas of a range; ``computed`` tells whether the file stores the value
        (always False for a workbook built in memory: openpyxl never computes)."""
        out: Formulas = []
        for cells in self._cells(sheet, ref):
            row: list[Formula | None] = []
            for r, c, cc in cells:
                if cc is None or cc.data_type != "f":
                    row.append(None)
                    continue
                cached = self._cached(sheet, r, c)
                # a cached empty text (=IF(…;"";…)) is a value: openpyxl keeps its type "str"
                computed = cached is not None and (
                    cached.value is not None or cached.data_type == "str"
                )
                row.append(Formula(self._formula_text(cc.value), computed))
            out.append(row)
        return out

    def _formula_text(self, value: Any) -> str:
        """A formula as Excel shows it: an array formula's text, links by file name."""
        text = str(value.text if isinstance(value, ArrayFormula) else value)
        text = text if text.startswith("=") else f"={text}"
        links = getattr(self.wb, "_external_links", [])

        def name(m: re.Match[str]) -> str:
            i = int(m.group(1)) - 1
            link = getattr(links[i], "file_link", None) if 0 <= i < len(links) else None
            target = getattr(link, "Target", None)
            return f"[{Path(str(target)).name}]" if target else m.group(0)

        return re.sub(r"\[(\d+)\]", name, text)

    def write(
        self,
        sheet: str,
        anchor: str,
        rows: Sequence[Sequence[CellValue]],
        formats: Sequence[str] = (),
    ) -> None:
        """Write rows of values from ``anchor``; ``None`` empties a cell. A column's number
        format (``formats``) goes to the cells given a value: the empty cells of a
        block's unused rows are not created (each cell costs time in every load and save)."""
        ws = self._ws(sheet)
        c0, r0, _, _ = range_boundaries(anchor)
        assert c0 is not None and r0 is not None
        cells: dict[tuple[int, int], Any] = ws._cells
        fmts = [f if f != "General" else None for f in formats]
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
                fmt = fmts[j] if j < len(fmts) else None
                if fmt is not None and c.number_format != fmt:
                    c.number_format = fmt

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

    def fit_rows(self, sheet: str) -> None:
        """Give the rows of a sheet whose wrapped text needs more than one line the height
        it needs, the others the default height (:func:`~ttbi_excel.excel.rows.fit_wrapped_rows`;
        Excel grows such rows itself when a value is written, LibreOffice does not)."""
        ws = self._ws(sheet)
        fit_wrapped_rows(ws, range(1, ws.max_row + 1))

    def save(self, path: str | Path) -> Path:
        """Save the workbook atomically to ``path``."""
        return save_atomic(self.wb, Path(path))


def _save(wb: Workbook, path: str) -> None:
    """openpyxl's save, closing the archive when writing fails: an archive left open would
    fail again when it is collected ("Exception ignored in ZipFile.__del__": noise after the
    real message, e.g. on a full disk)."""
    archive = zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED, allowZip64=True)
    wb.properties.modified = datetime.now(tz=UTC).replace(tzinfo=None)
    try:
        ExcelWriter(wb, archive).save()
    except BaseException:
        with contextlib.suppress(Exception):
            archive.close()  # sets archive.fp to None even when it fails
        raise


def save_atomic(wb: Workbook, path: Path) -> Path:
    """Save ``wb`` to a temporary file next to ``path``, then rename it over ``path``.

    A crash or an error while saving (a full disk, a folder that cannot be written) never
    leaves a half-written workbook behind, and an existing ``path`` stays as it was; the
    ``OSError`` is raised for the caller to report (:func:`ttbi_excel.io.outputs.write_error`).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}-", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    try:
        _save(wb, tmp)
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


# ----------------------------------------------------------------------------- opening files
_OLE_MAGIC = b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1"
"""The first bytes of an OLE compound file: an .xls, or an encrypted .xlsx."""
_ENCRYPTED = "EncryptedPackage".encode("utf-16-le")
"""The stream an encrypted (password to open) Office Open XML file keeps its package in."""
_SAVE_AGAIN = "a complete .xlsx workbook: copy it again, or open it in Excel and save it again"


def _unreadable(path: Path, exc: Exception) -> tuple[str, str]:
    """What is wrong with a file that does not load, and what is expected: (value, expected)."""
    try:
        with path.open("rb") as fh:
            head = fh.read(1 << 16)
            size = path.stat().st_size
    except OSError as err:
        return f"(cannot read: {err.strerror or err})", "a file you may read"
    if size == 0:
        return "(an empty file, 0 bytes)", _SAVE_AGAIN
    if head.startswith(_OLE_MAGIC):
        with contextlib.suppress(OSError):
            head = path.read_bytes()
        if _ENCRYPTED in head:
            return (
                "(encrypted: the workbook has a password to open)",
                "a workbook without a password to open: in Excel, File ▸ Info ▸ Protect "
                "Workbook ▸ Encrypt with Password, delete the password and save",
            )
        return (
            "(an Excel 97–2003 .xls file or another Office document, not .xlsx)",
            "an .xlsx workbook: open it in Excel or LibreOffice and save it as .xlsx",
        )
    if head.startswith(b"PK"):
        try:
            z = zipfile.ZipFile(path)
        except Exception:  # no central directory: the end of the file is missing
            return "(a damaged or incomplete zip archive: cut short?)", _SAVE_AGAIN
        with z:
            names = set(z.namelist())
            try:
                bad = z.testzip()
                mime = z.read("mimetype")[:80] if "mimetype" in names else b""
            except Exception:  # a part that does not even decompress (zlib.error)
                bad, mime = "(unknown)", b""
        if bad is not None:
            return f"(a damaged zip archive: its part {bad} is corrupt)", _SAVE_AGAIN
        if b"opendocument" in mime:
            return (
                "(an OpenDocument spreadsheet, not .xlsx)",
                "an .xlsx workbook: in LibreOffice, File ▸ Save As ▸ Excel 2007-365 (.xlsx)",
            )
        if "xl/workbook.xml" not in names:
            return "(a zip archive that holds no Excel workbook)", "an .xlsx workbook"
        detail = str(exc).splitlines()[0][:160] if str(exc) else type(exc).__name__
        return f"(a damaged workbook: {detail})", _SAVE_AGAIN
    text = head[:4096]
    try:
        text.decode("utf-8")
        kind = "a text file"
    except UnicodeDecodeError:
        kind = "not a zip archive"
    return (
        f"({kind}, not an .xlsx workbook)",
        "an .xlsx workbook (a CSV or text file is not one: copy its values into a ttbi "
        "template, ttbi template NEW.xlsx)",
    )


def load_file(path: str | Path) -> Workbook:
    """Load a workbook file with its formulas (``.xlsm``: macros kept).

    Parameters
    ----------
    path : path
        An ``.xlsx`` or ``.xlsm`` file.

    Returns
    -------
    openpyxl.Workbook

    Raises
    ------
    InputError
        One problem at the file (its ``where`` is the path as given, so the command prints
        one line): missing, a folder, another format, empty, cut short, damaged, encrypted.
    """
    p = Path(path)

    def bad(value: str, expected: str) -> InputError:
        return InputError(str(p), [InputProblem(str(p), value, expected)])

    if not p.exists():
        raise bad("(no such file)", "a workbook file")
    if p.is_dir():
        raise bad("(a folder)", "a workbook file")
    if p.suffix.lower() not in WORKBOOK_SUFFIXES:
        shown = repr(p.suffix) if p.suffix else "(no extension)"
        raise bad(
            shown,
            "an .xlsx or .xlsm workbook (save it in that format in Excel or LibreOffice)",
        )
    try:
        return load_workbook(p, keep_vba=p.suffix.lower() == ".xlsm")
    except Exception as exc:  # any failure to load is a problem of the file, never a crash
        raise bad(*_unreadable(p, exc)) from None
