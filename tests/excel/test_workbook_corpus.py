"""A corpus of bad workbooks, made by code: every one gives ``ttbi run`` exit code 2, a message
naming the Sheet!Cell (or the file, or the option and path), no traceback and no other noise,
and leaves the folder as it was — the input byte-identical, no results file, no temporary
file (the project's rule for input problems, docs/excel.md and docs/cli.md).

Each case starts from the 20 m slab example (one train, a coarse speed grid: the two cases
of a full disk run the check) and breaks one thing: a value out of range or of the wrong
kind, a sheet or defined name, a formula without its value or a cell error, a damaged file
or another format, an output path that cannot be written. Cells are changed in the saved
workbook's XML (``helpers.workbook_faults.set_cells``: fast, and as another program leaves
them) or, for the structural cases, through openpyxl.
"""

from __future__ import annotations

import errno
import gc
import os
import stat
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
from helpers.workbook_faults import (
    CASES,
    SPAN1,
    Xml,
    corrupt_member,
    encrypted_bytes,
    formula,
    number,
    ods_bytes,
    read_only_folder,
    set_cells,
    set_field,
    text,
    where,
    xls_bytes,
    zip_without_workbook,
)
from openpyxl import Workbook

from ttbi_excel.cli.main import main
from ttbi_excel.excel import ports
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.examples import EXAMPLES, build_example, fill_inputs
from ttbi_excel.excel.ports import OpenpyxlPort

FAST = {"in_speed_step": 40.0}
FAST_TRAINS = {"in_trains": [["HSLM-A1"]]}

Make = Callable[[bytes, Path], bytes]
"""The bad input from the example's bytes (and a scratch folder)."""
Prepare = Callable[[Path, Path, pytest.MonkeyPatch], Any]
"""The environment of a case (input file, its folder, monkeypatch); may return a context."""


@dataclass(frozen=True)
class Fault:
    id: str
    make: Make | None
    """None: the example as it is (an output fault)."""
    named: str
    """What the message must name: ``Sheet!Cell``, the file or ``option path``."""
    args: tuple[str, ...] = ()
    """More arguments of ``ttbi run``; ``{dir}`` is the input's folder, ``{src}`` the input."""
    prepare: Prepare | None = None
    file: str = "bridge.xlsx"
    says: tuple[str, ...] = field(default_factory=tuple)
    """Further text the message holds."""


def _field(name: str, x: Xml) -> Make:
    return lambda data, _: set_field(data, name, x)


def _cells(sheet: str, cells: dict[str, Xml]) -> Make:
    return lambda data, _: set_cells(data, sheet, cells)


def _local(address: str) -> str:
    return address.split("!")[1]


def _through_port(change: Callable[[OpenpyxlPort], None]) -> Make:
    def make(data: bytes, tmp: Path) -> bytes:
        p = tmp / "work.xlsx"
        p.write_bytes(data)
        port = OpenpyxlPort.open(p)
        change(port)
        out = port.save(tmp / "changed.xlsx").read_bytes()
        p.unlink()
        (tmp / "changed.xlsx").unlink()
        return out

    return make


def _bytes(content: bytes) -> Make:
    return lambda data, _: content


def _foreign(data: bytes, tmp: Path) -> bytes:
    wb = Workbook()
    wb.active["A1"] = "costs"
    wb.save(tmp / "other.xlsx")
    out = (tmp / "other.xlsx").read_bytes()
    (tmp / "other.xlsx").unlink()
    return out


TYPE1 = sc.SPANS.ref.cell(0, sc.SPANS.index("type"))
HEIGHT1 = sc.SPANS.ref.cell(0, sc.SPANS.index("height"))
AXLE_LOAD1 = sc.USER_AXLES.ref.cell(0, sc.USER_AXLES.index("load"))
AXLE_TRAIN1 = sc.USER_AXLES.ref.cell(0, sc.USER_AXLES.index("train"))
FIG_L1 = sc.FIGURE_A2_3.ref.cell(0, sc.FIGURE_A2_3.index("L"))

SPAN_ROW1 = {_local(sc.SPANS.ref.cell(0, j)): Xml() for j in range(sc.SPANS.ref.n_cols)}
IN_XML: dict[str, Make] = {
    # the cases of test_excel_bad_inputs that change cells, written into the XML (faster
    # than a round trip through openpyxl); the structural ones go through the port
    "text in a number cell": _field("in_line_speed", text("fast")),
    "text span length": _cells("Bridge", {_local(SPAN1): text("twenty")}),
    "negative span": _cells("Bridge", {_local(SPAN1): number(-20)}),
    "empty spans table": _cells("Bridge", SPAN_ROW1),
    "unknown train": _cells("Trains", {_local(sc.TRAINS.ref.cell(0, 0)): text("HSLM-A11")}),
    "speed range upside down": lambda data, _: set_field(
        set_field(data, "in_speed_min", number(400)), "in_speed_max", number(200)
    ),
}

VALUES = [
    Fault(
        f"values: {c.id}",
        IN_XML.get(c.id, _through_port(c.change)),
        c.expected[0][0],
        says=(c.expected[0][2],),
    )
    for c in CASES
] + [
    Fault("line speed 0", _field("in_line_speed", number(0)), where("in_line_speed")),
    Fault("speed step 0", _field("in_speed_step", number(0)), where("in_speed_step")),
    Fault("modes 2.5", _field("in_n_modes", number(2.5)), where("in_n_modes"), says=("integer",)),
    Fault("realisations 0", _field("in_realisations", number(0)), where("in_realisations")),
    Fault("track type", _field("in_track_type", text("concrete")), where("in_track_type")),
    Fault("comfort level", _field("in_comfort", text("excellent")), where("in_comfort")),
    Fault("method", _field("in_method", text("fast")), where("in_method")),
    Fault("continuous maybe", _field("in_continuous", text("maybe")), where("in_continuous")),
    Fault(
        "damping 50 %",
        _cells("Bridge", {"C10": text("user value"), "C11": number(50)}),
        where("in_damping_percent"),
    ),
    Fault("acceleration limit", _field("in_acc_limit", number(-1)), where("in_acc_limit")),
    Fault("alpha text", _field("in_alpha", text("x")), where("in_alpha")),
    Fault("element length 0", _field("in_element_length", number(0)), where("in_element_length")),
    Fault("seed -1", _field("in_seed", number(-1)), where("in_seed")),
    Fault(
        "contact loss limit",
        _field("in_lim_contact_loss", number(-5)),
        where("in_lim_contact_loss"),
    ),
    # the workbook's own fields (no case-file key) have a range too: a unit slip on the Track
    # or Limits sheet is named at its cell, not passed to the solver
    Fault(
        "rail modulus 1e300 GPa",
        _field("in_rail_E", number(1e300)),
        where("in_rail_E"),
        says=("<= 1000 [GPa]",),
    ),
    Fault(
        "pad spacing 600 (mm for m)",
        _field("in_pad_spacing", number(600)),
        where("in_pad_spacing"),
        says=(">= 0.1 and <= 5 [m]",),
    ),
    Fault("bed width 0", _field("in_bed_width_bridge", number(0)), where("in_bed_width_bridge")),
    Fault(
        "car-body limit 1e6",
        _field("in_lim_carbody", number(1e6)),
        where("in_lim_carbody"),
        says=("<= 20 [m/s²]",),
    ),
    Fault("section type", _cells("Bridge", {_local(TYPE1): text("wood")}), TYPE1),
    Fault(
        "section height",
        _cells("Bridge", {_local(HEIGHT1): number(-1)}),
        HEIGHT1,  # the height's own cell, not the row of the section
        says=("a positive number [m]",),
    ),
    Fault(
        "axle load text",
        _cells(
            "Trains",
            {_local(AXLE_TRAIN1): text("HSLM-A1"), _local(AXLE_LOAD1): text("heavy")},
        ),
        AXLE_LOAD1,
    ),
    Fault("figure A2.3 span text", _cells("Limits", {_local(FIG_L1): text("long")}), FIG_L1),
    Fault(
        "template version 1",
        _cells("Start", {sc.VERSION_CELL.local: text("1.4.0")}),
        f"Start!{sc.VERSION_CELL.local}",
        says=("a ttbi template of version 2.x",),
    ),
]

FORMULAS = [
    Fault(
        "formula not calculated",
        _field("in_line_speed", formula("160*2")),
        where("in_line_speed"),
        says=("=160*2 (formula not calculated)",),
    ),
    Fault(
        "table formula not calculated",
        _cells("Bridge", {_local(SPAN1): formula("10*2")}),
        SPAN1,
        says=("open it in Excel or LibreOffice and save it",),
    ),
    Fault(
        "#DIV/0!",
        _field("in_speed_min", formula("1/0", "#DIV/0!", error=True)),
        where("in_speed_min"),
        says=("#DIV/0! (=1/0)", "a division by zero"),
    ),
    Fault(
        "#NAME? in a text",
        _field("in_project_name", formula("PROJECTNAME()", "#NAME?", error=True)),
        where("in_project_name"),
        says=("an unknown function or name",),
    ),
    Fault(
        "#N/A typed in a table",
        _cells("Bridge", {_local(HEIGHT1): Xml("e", value="#N/A")}),
        HEIGHT1,
        says=("not the error #N/A",),
    ),
    Fault(
        "link not updated",
        _field("in_line_speed", formula("[1]Sheet1!B2")),
        where("in_line_speed"),
        says=("another workbook",),
    ),
]

FILES = [
    Fault("empty file", _bytes(b""), "bridge.xlsx", says=("(an empty file, 0 bytes)",)),
    Fault(
        "cut short",
        lambda data, _: data[: len(data) // 2],
        "bridge.xlsx",
        says=("incomplete zip archive",),
    ),
    Fault(
        "text under an .xlsx name",
        _bytes(b"span;speed\n20;320\n"),
        "bridge.xlsx",
        says=("a text file",),
    ),
    Fault("encrypted", _bytes(encrypted_bytes()), "bridge.xlsx", says=("password",)),
    Fault("an .xls renamed", _bytes(xls_bytes()), "bridge.xlsx", says=("Excel 97–2003",)),
    Fault("an .ods renamed", _bytes(ods_bytes()), "bridge.xlsx", says=("OpenDocument",)),
    Fault("a zip of something else", _bytes(zip_without_workbook()), "bridge.xlsx"),
    Fault(
        "a damaged part",
        lambda data, _: corrupt_member(data),
        "bridge.xlsx",
        says=("damaged",),
    ),
    Fault("another workbook", _foreign, "bridge.xlsx", says=("no ttbi input sheets",)),
    Fault("a .csv", _bytes(b"a,b\n"), "bridge.csv", file="bridge.csv", says=("'.csv'",)),
    Fault("an .xls", _bytes(xls_bytes()), "bridge.xls", file="bridge.xls", says=("'.xls'",)),
]


def _read_only_file(path: Path) -> None:
    path.write_bytes(b"earlier results")
    os.chmod(path, stat.S_IRUSR)


def _ro_output(src: Path, folder: Path, mp: pytest.MonkeyPatch) -> None:
    _read_only_file(folder / "kept.xlsx")


def _ro_input(src: Path, folder: Path, mp: pytest.MonkeyPatch) -> None:
    os.chmod(src, stat.S_IRUSR)


def _a_file_as_folder(src: Path, folder: Path, mp: pytest.MonkeyPatch) -> None:
    (folder / "notes").write_text("a file, not a folder")


def _a_folder(src: Path, folder: Path, mp: pytest.MonkeyPatch) -> None:
    (folder / "out.xlsx").mkdir()


def _full_disk_save(src: Path, folder: Path, mp: pytest.MonkeyPatch) -> None:
    """The save fails as on a full disk (after the check has run)."""

    def full(wb: Any, path: str) -> None:
        Path(path).write_bytes(b"PK\x03\x04 half")
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    mp.setattr(ports, "_save", full)


def _full_disk_device(src: Path, folder: Path, mp: pytest.MonkeyPatch) -> None:
    """A real full device: the temporary file the save writes is ``/dev/full``, so the
    error comes from inside openpyxl's zip writer."""
    if not Path("/dev/full").exists():
        pytest.skip("no /dev/full on this system")
    real = tempfile.mkstemp

    def mkstemp(suffix: str = "", prefix: str = "", dir: str | None = None) -> tuple[int, str]:
        fd, name = real(suffix=suffix, prefix=prefix, dir=dir)
        os.close(fd)
        if prefix.startswith(".ttbi-probe"):
            return os.open(name, os.O_WRONLY), name
        os.unlink(name)
        os.symlink("/dev/full", name)
        return os.open(name, os.O_WRONLY), name

    mp.setattr(ports.tempfile, "mkstemp", mkstemp)


def _ro_folder(sub: str) -> Prepare:
    def prepare(src: Path, folder: Path, mp: pytest.MonkeyPatch) -> Any:
        return read_only_folder(folder / sub)

    return prepare


def _ro_input_folder(src: Path, folder: Path, mp: pytest.MonkeyPatch) -> Any:
    return read_only_folder(folder)


OUTPUTS = [
    Fault("-o out.csv", None, "-o {dir}/out.csv", ("-o", "{dir}/out.csv"), says=("'.csv'",)),
    Fault("-o out.xlsm", None, "-o {dir}/out.xlsm", ("-o", "{dir}/out.xlsm"), says=(".xlsx",)),
    Fault(
        "-o an existing folder",
        None,
        "-o {dir}/out.xlsx",
        ("-o", "{dir}/out.xlsx"),
        _a_folder,
        says=("(an existing folder)",),
    ),
    Fault(
        "-o a read-only file",
        None,
        "-o {dir}/kept.xlsx",
        ("-o", "{dir}/kept.xlsx"),
        _ro_output,
        says=("(a read-only file)",),
    ),
    Fault(
        "-o the input",
        None,
        "-o {src}",
        ("-o", "{src}"),
        says=("--in-place",),
    ),
    Fault(
        "-o under a file",
        None,
        "-o {dir}/notes/out.xlsx",
        ("-o", "{dir}/notes/out.xlsx"),
        _a_file_as_folder,
        says=("is a file, not a folder",),
    ),
    Fault(
        "-o in a read-only folder",
        None,
        "-o {dir}/locked/out.xlsx",
        ("-o", "{dir}/locked/out.xlsx"),
        _ro_folder("locked"),
        says=("cannot write in the folder",),
    ),
    Fault(
        "default output in a read-only folder",
        None,
        "-o (default) {dir}/bridge_results.xlsx",
        (),
        _ro_input_folder,
        says=("cannot write in the folder",),
    ),
    Fault(
        "--in-place on a read-only input",
        None,
        "--in-place {src}",
        ("--in-place",),
        _ro_input,
        says=("(a read-only file)",),
    ),
    Fault("-o and --in-place", None, "-o/--in-place", ("-o", "{dir}/x.xlsx", "--in-place")),
    Fault(
        "full disk (save)",
        None,
        "-o {dir}/out.xlsx",
        ("-o", "{dir}/out.xlsx"),
        _full_disk_save,
        says=("No space left on device", "nothing was written"),
    ),
    Fault(
        "full disk (device)",
        None,
        "-o {dir}/out.xlsx",
        ("-o", "{dir}/out.xlsx"),
        _full_disk_device,
        says=("No space left on device",),
    ),
]

CORPUS = [*VALUES, *FORMULAS, *FILES, *OUTPUTS]


def test_corpus_size() -> None:
    assert len(CORPUS) >= 40
    assert len({f.id for f in CORPUS}) == len(CORPUS)


@pytest.fixture(scope="module")
def example(tmp_path_factory: pytest.TempPathFactory) -> bytes:
    """The 20 m slab example, one train, a coarse speed grid (a valid, quick workbook)."""
    port = build_example(EXAMPLES[0])
    fill_inputs(port, FAST, FAST_TRAINS)
    return port.save(tmp_path_factory.mktemp("corpus") / "fast.xlsx").read_bytes()


def _snapshot(folder: Path) -> dict[str, bytes | None]:
    """Every path under ``folder`` with the bytes of its files (None for folders)."""
    out: dict[str, bytes | None] = {}
    for p in sorted(folder.rglob("*")):
        out[str(p.relative_to(folder))] = p.read_bytes() if p.is_file() else None
    return out


@pytest.mark.parametrize("fault", CORPUS, ids=[f.id for f in CORPUS])
def test_bad_workbook(
    fault: Fault,
    example: bytes,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    """Exit 2, the place named, no traceback or 'Exception ignored', the folder unchanged."""
    folder = tmp_path / "work"
    folder.mkdir()
    scratch = tmp_path / "scratch"
    scratch.mkdir()
    src = folder / fault.file
    src.write_bytes(fault.make(example, scratch) if fault.make else example)
    unraisable: list[Any] = []
    monkeypatch.setattr(sys, "unraisablehook", unraisable.append)
    context = fault.prepare(src, folder, monkeypatch) if fault.prepare else None

    def fill(s: str) -> str:
        return s.format(dir=folder, src=src)

    def run() -> tuple[int, str, str, dict[str, bytes | None]]:
        before = _snapshot(folder)
        code = main(["run", str(src), "-q", *(fill(a) for a in fault.args)])
        gc.collect()  # an archive left open would complain now
        out, err = capsys.readouterr()
        assert _snapshot(folder) == before, "the folder changed"
        return code, out, err, before

    if context is not None:
        with context as works:
            if not works:
                pytest.skip("cannot make a read-only folder here")
            code, out, err, _ = run()
    else:
        code, out, err, _ = run()
    assert code == 2, (out, err)
    named = fill(fault.named)
    assert named in err, err
    for s in fault.says:
        assert s in err, err
    assert "Traceback" not in err + out and "Exception ignored" not in err
    assert unraisable == []
    assert "internal error" not in err
