"""Cell values and the field-reading base of the workbook builder.

The helpers normalise what crosses the port (stripped text, None for blank, dates as text)
and scale numbers to the case file's units (cell value × the field's ``scale``).
:class:`_FieldReader` reads the input fields and tables of a :class:`WorkbookInput`, copies
them into the case mapping with the cell of every case-file location, and collects the
messages of the checks made here; the sheet readers build on it.
"""

from __future__ import annotations

import math
from datetime import date, datetime, time
from typing import Any

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.convert.messages import EchoLine, Level, Loc, Message, show
from ttbi_excel.excel.reader import FieldValue, TableValue, WorkbookInput


def _g(x: float) -> str:
    """A bound as text: integers in full (2147483647), others as ``:g``."""
    return str(int(x)) if float(x).is_integer() else f"{x:g}"


def _blank(v: sc.CellValue) -> bool:
    """An empty cell: None or blank text."""
    return v is None or (isinstance(v, str) and not v.strip())


def _is_num(v: sc.CellValue) -> bool:
    """A finite number (not a yes/no)."""
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _text_value(v: sc.CellValue) -> sc.CellValue:
    """Normalise what crosses the port: stripped text, None for blank, dates as text."""
    if isinstance(v, datetime | date | time):
        return v.isoformat()
    if isinstance(v, str):
        s = v.strip()
        return s if s else None
    return v


def _number(v: sc.CellValue, kind: sc.Kind, scale: float) -> Any:
    """A cell value for the case file: numbers scaled (integers kept integral), anything
    else passed on unchanged so that the case-file parser reports it."""
    v = _text_value(v)
    if not _is_num(v):
        return v
    assert isinstance(v, int | float)
    if kind == "integer":
        return int(v) if float(v).is_integer() else float(v)
    return float(v) * scale


class _FieldReader:
    """The builder's state (case-file locations, messages, the Log's echo) and its
    field and table readers."""

    def __init__(self, inp: WorkbookInput) -> None:
        self.inp = inp
        self.locs: dict[str, Loc] = {}
        self.msgs: list[Message] = []
        self.echo: list[EchoLine] = []

    def err(self, where: str, value: sc.CellValue | str, text: str, raw: bool = True) -> None:
        """An ERROR at ``where``: the value found (shown as in a cell unless ``raw`` is False) and
        what is expected."""
        shown = show(value) if raw else str(value)
        self.msgs.append(Message("ERROR", where, shown, text))

    def note(self, text: str, where: str = "", level: Level = "NOTE") -> None:
        """A message without a value (a NOTE unless ``level`` says otherwise)."""
        self.msgs.append(Message(level, where, "", text))

    def fv(self, name: str) -> FieldValue | None:
        """The input field ``name`` as read (None if the workbook lacks it)."""
        return self.inp.fields.get(name)

    def raw(self, name: str) -> sc.CellValue:
        """The normalised value of the input field ``name`` (None if blank or missing)."""
        f = self.fv(name)
        return None if f is None else _text_value(f.value)

    def loc_field(self, key: str, name: str) -> None:
        """Record the cell of the input field ``name`` as case-file location ``key``."""
        f = self.fv(name)
        if f is None:
            return
        s = f.spec
        self.locs[key] = Loc(f.where, f.value, True, s.unit, s.case_unit or s.unit, s.scale)

    def put(self, table: dict[str, Any], key: str, name: str, case_key: str) -> None:
        """Copy a field into the mapping (blank: leave the key out = the case-file default)."""
        f = self.fv(name)
        if f is None:
            return
        self.loc_field(case_key, name)
        v = _text_value(f.value)
        if v is None:
            return
        s = f.spec
        if s.kind in ("number", "integer"):
            table[key] = _number(v, s.kind, s.scale)
        elif s.kind == "yesno":
            b = self.yesno(f.where, v, s.label)
            if b is not None:
                table[key] = b
        elif s.kind == "choice":
            table[key] = v.lower() if isinstance(v, str) and key != "dynamic_factor" else v
        else:
            table[key] = v if isinstance(v, str) else str(v)

    def yesno(self, where: str, v: sc.CellValue, label: str) -> bool | None:
        """A yes/no cell (TRUE/FALSE or the text yes/no); None after reporting anything else."""
        v = _text_value(v)
        if isinstance(v, bool):
            return v
        if isinstance(v, str) and v.lower() in (sc.YES, sc.NO):
            return v.lower() == sc.YES
        self.err(where, v, f"yes or no ({label})")
        return None

    def local_number(self, name: str, kind: sc.Kind = "number") -> float | None:
        """A number checked here against the schema (workbook-only inputs, and the inputs of
        the interaction analysis); a blank cell means the field's default (None if it has
        none). Errors name the cell, and the case-file key where there is one."""
        f = self.fv(name)
        if f is None:
            return None
        s = f.spec
        v = _text_value(f.value)
        if v is None:
            d = s.default
            return float(d) if isinstance(d, int | float) and _is_num(d) else None
        ok = _is_num(v)
        if ok:
            x = float(v)  # type: ignore[arg-type]
            if kind == "integer" and not x.is_integer():
                ok = False
            if s.minimum is not None and (x <= s.minimum if s.min_open else x < s.minimum):
                ok = False
            if s.maximum is not None and x > s.maximum:
                ok = False
        if not ok:
            rng = []
            if s.minimum is not None:
                rng.append(f"{'>' if s.min_open else '>='} {_g(s.minimum)}")
            if s.maximum is not None:
                rng.append(f"<= {_g(s.maximum)}")
            what = "an integer" if kind == "integer" else "a number"
            text = f"{what} {' and '.join(rng)} [{s.unit}] ({s.label})".replace("  ", " ")
            self.msgs.append(Message("ERROR", f.where, show(v), text, s.case_key or ""))
            return None
        return float(v)  # type: ignore[arg-type]

    def local_choice(self, name: str) -> str | None:
        """One of the field's choices (case-insensitive); a blank cell means its default."""
        f = self.fv(name)
        if f is None:
            return None
        v = _text_value(f.value)
        s = f.spec
        if isinstance(v, str):
            for c in s.choices:
                if v.lower() == c.lower():
                    return c
        if v is None and isinstance(s.default, str):
            return s.default
        self.err(f.where, v, "one of " + ", ".join(repr(c) for c in s.choices) + f" ({s.label})")
        return None

    def table(self, name: str) -> TableValue | None:
        """The input table ``name`` as read (None if the workbook lacks it)."""
        return self.inp.tables.get(name)

    @staticmethod
    def used(row: list[sc.CellValue]) -> bool:
        """A table row with any entry."""
        return any(not _blank(v) for v in row)

    def cellwise_numbers(self, t: TableValue, keys: tuple[str, ...]) -> None:
        """Text in a number column of a list-valued table: report each cell."""
        for i, row in enumerate(t.rows):
            for key in keys:
                v = _text_value(row[t.spec.index(key)])
                if v is not None and not _is_num(v):
                    col = t.spec.columns[t.spec.index(key)]
                    self.err(t.cell(i, key), v, f"a number [{col.unit}] ({col.header})")

    def col_loc(self, t: TableValue, key: str, i: int, case_key: str) -> None:
        """Record the cell of column ``key`` in row ``i`` as case-file location ``case_key``."""
        c = t.spec.columns[t.spec.index(key)]
        self.locs[case_key] = Loc(
            t.cell(i, key), t.value(i, key), True, c.unit, c.case_unit or c.unit, c.scale
        )

    def echo_all(self) -> None:
        """Echo every input field and every entry of the used table rows into the Log."""
        for f in self.inp.fields.values():
            self.echo.append(EchoLine(f.where, f.spec.label, f.value, f.spec.unit))
        for t in self.inp.tables.values():
            for i, row in enumerate(t.rows):
                if self.used(row):
                    for j, c in enumerate(t.spec.columns):
                        if not _blank(row[j]):
                            self.echo.append(
                                EchoLine(
                                    t.ref.cell(i, j),
                                    f"{t.spec.row_label.format(i=i + 1)}: {c.header}",
                                    row[j],
                                    c.unit,
                                )
                            )
