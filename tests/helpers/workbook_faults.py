"""Bad workbooks made by code: broken inputs, formulas as Excel or a script saves them,
damaged files and folders that cannot be written.

- :data:`CASES`: the 20 m slab example with one thing broken through the port, as an
  engineer might (used by ``test_excel_bad_inputs`` and the corpus).
- :func:`set_cells`: the cells of a saved workbook rewritten in its XML, as another program
  would leave them — a formula with or without the value Excel or LibreOffice stores when
  saving (openpyxl can write neither a cached value nor a cell error), a text, a number.
- File contents that are no readable workbook, and :func:`read_only_folder`.
"""

from __future__ import annotations

import contextlib
import io
import os
import shutil
import stat
import subprocess
import zipfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from xml.etree import ElementTree as ET

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.examples import fill_inputs
from ttbi_excel.excel.ports import OpenpyxlPort


# ----------------------------------------------------------------------------- broken inputs
def span_row(**kw: Any) -> list[Any]:
    """One row of the spans table, by column key."""
    return [kw.get(c.key) for c in sc.SPANS.columns]


def where(name: str) -> str:
    """``Sheet!Cell`` of an input field."""
    f = sc.input_field(name)
    return f"{f.sheet}!{f.ref.local}"


SPAN1 = sc.SPANS.ref.cell(0, 0)  # Bridge!C20: length of span 1


@dataclass(frozen=True)
class Case:
    id: str
    change: Callable[[OpenpyxlPort], None]
    expected: tuple[tuple[str, str, str], ...]
    """(where, part of the value shown, part of the expectation), one per problem."""


def fields(**values: Any) -> Callable[[OpenpyxlPort], None]:
    return lambda p: fill_inputs(p, values)


def tables(**rows: Any) -> Callable[[OpenpyxlPort], None]:
    return lambda p: fill_inputs(p, {}, rows)


def drop_sheet(name: str) -> Callable[[OpenpyxlPort], None]:
    return lambda p: p.wb.remove(p.wb[name])


def drop_name(name: str) -> Callable[[OpenpyxlPort], None]:
    return lambda p: p.wb.defined_names.pop(name)


CASES = (
    Case(
        "text in a number cell",
        fields(in_line_speed="fast"),
        ((where("in_line_speed"), "'fast'", "a number > 0 [km/h]"),),
    ),
    Case(
        "text span length",
        tables(in_spans=[span_row(length="twenty", type="slab", height=1.6, tracks=2)]),
        ((SPAN1, "'twenty'", "a number > 0.5 and <= 1000 [m]"),),
    ),
    Case(
        "negative span",
        tables(in_spans=[span_row(length=-20.0, type="slab", height=1.6, tracks=2)]),
        ((SPAN1, "-20", "a number > 0.5 and <= 1000 [m]"),),
    ),
    Case(
        "empty spans table",
        tables(in_spans=[]),
        ((str(sc.SPANS.ref.column(0)), "(empty)", "one or more span lengths"),),
    ),
    Case(
        "deleted input sheet",
        drop_sheet(sc.SHEET_TRACK),
        (("Track (sheet)", "(sheet missing)", "the sheet 'Track'"),),
    ),
    Case(
        "deleted result sheet",
        drop_sheet(sc.SHEET_SUMMARY),
        (("Summary (sheet)", "(sheet missing)", "needed to write the results"),),
    ),
    Case(
        "deleted defined name",
        drop_name("in_speed_step"),
        ((where("in_speed_step"), "(defined name missing)", "in_speed_step"),),
    ),
    Case(
        "deleted table name",
        drop_name("in_spans"),
        ((str(sc.SPANS.ref), "(defined name missing)", "in_spans"),),
    ),
    Case(
        "unknown train",
        tables(in_trains=[["HSLM-A11"]]),
        ((sc.TRAINS.ref.cell(0, 0), "'HSLM-A11'", "a train name: HSLM-A"),),
    ),
    Case(
        "speed range upside down",
        fields(in_speed_min=400.0, in_speed_max=200.0),
        (
            (
                f"{where('in_speed_min')}:{sc.input_field('in_speed_max').ref.local}",
                "(min = 400, max = 200)",
                "max >= min",
            ),
        ),
    ),
    Case(
        "negative EI in GN·m²",  # the cell's own value, not the SI one (-5000000000.0)
        tables(in_spans=[span_row(length=20.0, EI=-5.0, mass=15.0)]),
        ((sc.SPANS.ref.cell(0, sc.SPANS.index("EI")), "-5", "this cell is in GN·m²"),),
    ),
    Case(
        "bad span and bad section at once",  # a bad span hid the next row's section before
        tables(
            in_spans=[
                span_row(length=-20.0, type="slab", height=1.6, tracks=2),
                span_row(length=20.0, type="slab", tracks=2),
                span_row(length=20.0, type="slab", height=-1.0, tracks=2),
            ]
        ),
        (
            (SPAN1, "-20", "a number > 0.5 and <= 1000 [m]"),
            (sc.SPANS.ref.cell(1, sc.SPANS.index("height")), "(empty)", "'height' [m]"),
            (sc.SPANS.ref.cell(2, sc.SPANS.index("height")), "-1", "a positive number [m]"),
        ),
    ),
    Case(
        "several at once",
        fields(
            in_line_speed="fast",
            in_speed_min=400.0,
            in_speed_max=200.0,
            in_speed_step=-5.0,
            in_realisations="many",
        ),
        (
            (where("in_line_speed"), "'fast'", "a number > 0"),
            (
                f"{where('in_speed_min')}:{sc.input_field('in_speed_max').ref.local}",
                "(min = 400, max = 200)",
                "max >= min",
            ),
            (where("in_speed_step"), "-5", "a number > 0 [km/h]"),
            (where("in_realisations"), "'many'", "an integer >= 1"),
        ),
    ),
)


# ----------------------------------------------------------------------------- cells in XML
MAIN = "http://schemas.openxmlformats.org/spreadsheetml/2006/main"
REL = "http://schemas.openxmlformats.org/officeDocument/2006/relationships"
PKG = "http://schemas.openxmlformats.org/package/2006/relationships"


@dataclass(frozen=True)
class Xml:
    """What a cell holds in the sheet XML: its type ``t``, formula and stored value."""

    t: str | None = None
    formula: str | None = None
    value: str | None = None
    inline: str | None = None


def number(x: float) -> Xml:
    return Xml("n", value=f"{x:g}")


def text(s: str) -> Xml:
    return Xml("inlineStr", inline=s)


def formula(f: str, cached: float | str | None = None, *, error: bool = False) -> Xml:
    """A formula (without ``=``); ``cached`` the value Excel stores on saving (None: none, as
    a script leaves it); ``error``: ``cached`` is a cell error such as ``#DIV/0!``."""
    if cached is None:
        return Xml(None, f)
    if error:
        return Xml("e", f, str(cached))
    if isinstance(cached, str):
        return Xml("str", f, cached)
    return Xml("n", f, f"{cached:g}")


def _sheet_part(z: zipfile.ZipFile, sheet: str) -> str:
    wb = ET.fromstring(z.read("xl/workbook.xml"))
    rels = ET.fromstring(z.read("xl/_rels/workbook.xml.rels"))
    rid = next(s.get(f"{{{REL}}}id") for s in wb.iter(f"{{{MAIN}}}sheet") if s.get("name") == sheet)
    target = next(
        r.get("Target") for r in rels.iter(f"{{{PKG}}}Relationship") if r.get("Id") == rid
    )
    assert target is not None
    return target.lstrip("/") if target.startswith("/") else f"xl/{target}"


def set_cells(data: bytes, sheet: str, cells: dict[str, Xml]) -> bytes:
    """A copy of the workbook ``data`` with ``cells`` (``"C12"`` → content) of ``sheet``
    rewritten in the sheet's XML (the cells must exist: input cells always do)."""
    ET.register_namespace("", MAIN)
    ET.register_namespace("r", REL)
    src = zipfile.ZipFile(io.BytesIO(data))
    part = _sheet_part(src, sheet)
    root = ET.fromstring(src.read(part))
    todo = dict(cells)
    for c in root.iter(f"{{{MAIN}}}c"):
        x = todo.pop(c.get("r", ""), None)
        if x is None:
            continue
        for child in list(c):
            c.remove(child)
        c.attrib.pop("t", None)
        if x.t is not None:
            c.set("t", x.t)
        if x.formula is not None:
            ET.SubElement(c, f"{{{MAIN}}}f").text = x.formula
        if x.value is not None:
            ET.SubElement(c, f"{{{MAIN}}}v").text = x.value
        elif x.formula is not None:
            ET.SubElement(c, f"{{{MAIN}}}v")
        if x.inline is not None:
            ET.SubElement(ET.SubElement(c, f"{{{MAIN}}}is"), f"{{{MAIN}}}t").text = x.inline
    assert not todo, f"cells not in {sheet}: {sorted(todo)}"
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for info in src.infolist():
            body = ET.tostring(root, xml_declaration=True) if info.filename == part else None
            dst.writestr(info, body if body is not None else src.read(info.filename))
    return out.getvalue()


def set_field(data: bytes, name: str, x: Xml) -> bytes:
    """:func:`set_cells` of one input field, by its defined name."""
    f = sc.input_field(name)
    return set_cells(data, f.sheet, {f.ref.local: x})


# ----------------------------------------------------------------------------- damaged files
OLE_MAGIC = b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1"


def encrypted_bytes() -> bytes:
    """The start of an encrypted Office file as Excel saves one with a password to open: an
    OLE compound file whose directory holds the stream ``EncryptedPackage``."""
    header = OLE_MAGIC + bytes(504)
    entry = "EncryptedPackage".encode("utf-16-le").ljust(64, b"\0") + bytes(64)
    return header + entry + bytes(1024)


def xls_bytes() -> bytes:
    """An OLE compound file without an encrypted package (an Excel 97–2003 workbook)."""
    entry = "Workbook".encode("utf-16-le").ljust(64, b"\0") + bytes(64)
    return OLE_MAGIC + bytes(504) + entry + bytes(1024)


def ods_bytes() -> bytes:
    """A minimal OpenDocument spreadsheet (a zip whose first member is its mimetype)."""
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        z.writestr("mimetype", "application/vnd.oasis.opendocument.spreadsheet")
        z.writestr("content.xml", "<office:document-content/>")
    return out.getvalue()


def zip_without_workbook() -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        z.writestr("readme.txt", "not a workbook")
    return out.getvalue()


def corrupt_member(data: bytes, member: str = "xl/workbook.xml") -> bytes:
    """The workbook with the stored bytes of one part garbled (a bad CRC on reading)."""
    z = zipfile.ZipFile(io.BytesIO(data))
    info = z.getinfo(member)
    # local header: 30 bytes + name + extra, then the compressed data
    at = info.header_offset
    n = int.from_bytes(data[at + 26 : at + 28], "little")
    m = int.from_bytes(data[at + 28 : at + 30], "little")
    start = at + 30 + n + m
    body = bytearray(data)
    for i in range(start + 10, start + min(info.compress_size, 60)):
        body[i] ^= 0x5A
    return bytes(body)


# ----------------------------------------------------------------------------- read-only folders
@contextlib.contextmanager
def read_only_folder(path: Path) -> Iterator[bool]:
    """Make ``path`` (a folder) read-only for this process; yield whether that worked.

    ``chmod`` is enough for a user; the administrator (root, as in CI) writes anyway, so
    the folder is then also made immutable (``chattr +i``, undone afterwards).
    """
    path.mkdir(parents=True, exist_ok=True)
    mode = path.stat().st_mode
    os.chmod(path, stat.S_IRUSR | stat.S_IXUSR)
    immutable = False
    try:
        if os.access(path, os.W_OK) and shutil.which("chattr"):
            immutable = (
                subprocess.run(["chattr", "+i", str(path)], capture_output=True).returncode == 0
            )
        probe = path / ".probe"
        try:
            probe.touch()
            probe.unlink()
            works = False
        except OSError:
            works = True
        yield works
    finally:
        if immutable:
            subprocess.run(["chattr", "-i", str(path)], capture_output=True)
        os.chmod(path, mode)
