"""A fake of the few xlwings objects the XlwingsPort uses, behaving like xlwings on Windows
where it matters to the port: ``range(ref).value`` gives a scalar for one cell and a 1-D list
for one row or column unless ``options(ndim=2)``; numbers come back as floats (Excel stores
doubles); a text written with a leading apostrophe is stored without it; formulas are not
evaluated (``None``); a cell error (``#DIV/0!``) reads as None unless
``options(err_to_str=True)``; defined names carry ``refers_to`` with a leading ``=``;
sheet-scope names are named ``Sheet!name``.
"""

from __future__ import annotations

from datetime import datetime
from types import SimpleNamespace
from typing import Any

from openpyxl import Workbook
from openpyxl.utils.cell import range_boundaries


def _excel_value(cell: Any, err_to_str: bool = False) -> Any:
    v = cell.value
    if cell.data_type == "f":
        return None  # the fake does not calculate
    if cell.data_type == "e":
        return str(v) if err_to_str else None
    if isinstance(v, bool) or v is None or isinstance(v, str | datetime):
        return v
    if isinstance(v, int | float):
        return float(v)
    return str(v)


class FakeRange:
    """``sheet.range(ref)``: value get/set, ``options(ndim=2)``, ``number_format`` get/set,
    ``clear_contents()``."""

    def __init__(
        self, sheet: FakeSheet, ref: str, ndim: int | None = None, err_to_str: bool = False
    ) -> None:
        self.sheet = sheet
        self.ref = ref
        self.ndim = ndim
        self.err_to_str = err_to_str
        c0, r0, c1, r1 = range_boundaries(ref)
        assert c0 is not None and r0 is not None
        self.c0, self.r0 = c0, r0
        self.c1, self.r1 = (c1 or c0), (r1 or r0)

    def options(self, ndim: int | None = None, err_to_str: bool = False, **_: Any) -> FakeRange:
        return FakeRange(self.sheet, self.ref, ndim, err_to_str)

    @property
    def value(self) -> Any:
        ws = self.sheet.ws
        rows = [
            [_excel_value(ws.cell(r, c), self.err_to_str) for c in range(self.c0, self.c1 + 1)]
            for r in range(self.r0, self.r1 + 1)
        ]
        if self.ndim == 2:
            return rows
        if len(rows) == 1 and len(rows[0]) == 1:
            return rows[0][0]
        if len(rows) == 1:
            return rows[0]
        if len(rows[0]) == 1:
            return [r[0] for r in rows]
        return rows

    @value.setter
    def value(self, data: Any) -> None:
        self.sheet.book.writes += 1
        if not isinstance(data, list):
            data = [[data]]
        elif data and not isinstance(data[0], list):
            data = [data]
        ws = self.sheet.ws
        for i, row in enumerate(data):
            for j, v in enumerate(row):
                if isinstance(v, str) and v.startswith("'"):
                    v = v[1:]
                elif isinstance(v, int) and not isinstance(v, bool):
                    v = float(v)
                ws.cell(self.r0 + i, self.c0 + j).value = v

    @property
    def number_format(self) -> str:
        return str(self.sheet.ws.cell(self.r0, self.c0).number_format)

    @number_format.setter
    def number_format(self, fmt: str) -> None:
        ws = self.sheet.ws
        for r in range(self.r0, self.r1 + 1):
            for c in range(self.c0, self.c1 + 1):
                ws.cell(r, c).number_format = fmt

    def clear_contents(self) -> None:
        ws = self.sheet.ws
        for r in range(self.r0, self.r1 + 1):
            for c in range(self.c0, self.c1 + 1):
                ws.cell(r, c).value = None


class FakeSheet:
    def __init__(self, book: FakeBook, name: str) -> None:
        self.book = book
        self.name = name
        self.api = SimpleNamespace(
            PageSetup=SimpleNamespace(LeftHeader="", CenterHeader="", RightHeader="")
        )

    @property
    def ws(self) -> Any:
        return self.book.wb[self.name]

    def range(self, ref: str) -> FakeRange:
        return FakeRange(self, ref)

    def activate(self) -> None:
        self.book.active = self.name


class FakeSheets:
    def __init__(self, book: FakeBook) -> None:
        self.book = book
        self._sheets: dict[str, FakeSheet] = {}

    def _get(self, name: str) -> FakeSheet:
        if name not in self.book.wb.sheetnames:
            raise KeyError(name)
        return self._sheets.setdefault(name, FakeSheet(self.book, name))

    def __iter__(self) -> Any:
        return iter([self._get(n) for n in self.book.wb.sheetnames])

    def __getitem__(self, key: str | int) -> FakeSheet:
        return self._get(self.book.wb.sheetnames[key] if isinstance(key, int) else key)


class FakeApp:
    def __init__(self) -> None:
        self.status_history: list[Any] = []
        self.alerts: list[dict[str, Any]] = []
        self.answer = "no"
        """The button a Yes/No (or OK/Cancel) box is answered with: "yes", "no", "cancel"."""
        self.screen_updating = True

    @property
    def status_bar(self) -> Any:
        return self.status_history[-1] if self.status_history else False

    @status_bar.setter
    def status_bar(self, value: Any) -> None:
        self.status_history.append(value)

    def alert(
        self,
        prompt: str,
        title: str | None = None,
        buttons: str = "ok",
        mode: str | None = None,
        callback: str | None = None,
    ) -> str:
        self.alerts.append({"prompt": prompt, "title": title, "mode": mode, "buttons": buttons})
        return "ok" if buttons == "ok" else self.answer


class FakeBook:
    """The subset of ``xlwings.Book`` that XlwingsPort uses, over an openpyxl workbook."""

    def __init__(self, wb: Workbook, name: str = "bridge.xlsx") -> None:
        self.wb = wb
        self.name = name
        self.app = FakeApp()
        self.sheets = FakeSheets(self)
        self.active: str | None = None
        self.writes = 0

    @property
    def names(self) -> list[SimpleNamespace]:
        out = [
            SimpleNamespace(name=n, refers_to="=" + str(d.attr_text))
            for n, d in self.wb.defined_names.items()
        ]
        for ws in self.wb.worksheets:  # sheet-scope names, as Excel lists them
            if ws.print_area:
                out.append(
                    SimpleNamespace(name=f"{ws.title}!Print_Area", refers_to=f"={ws.print_area}")
                )
        return out


# ============================================================================ helpers
