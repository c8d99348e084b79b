"""Formulas in input cells: a value the workbook holds is used, anything else is an input
problem at its cell (never a blank that silently means the default).

A workbook saved by a script (or by openpyxl, as ``ttbi run --in-place`` does) holds its
formulas without their values; Excel and LibreOffice store the value of every formula when
they save, and a cell error (``#DIV/0!``) as an error. The cells are written into the saved
workbook's XML as those programs leave them (``helpers.workbook_faults.set_cells``) and, as
the independent reference, recalculated by LibreOffice itself when it is installed.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from helpers.workbook_faults import Xml, formula, number, set_cells, set_field, text
from helpers.xlwings_fake import FakeBook

from ttbi_excel.cli.main import main
from ttbi_excel.excel import report
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.addin import XlwingsPort
from ttbi_excel.excel.app import run_file, run_workbook
from ttbi_excel.excel.convert import convert_inputs
from ttbi_excel.excel.examples import EXAMPLES, build_example
from ttbi_excel.excel.ports import Formula, OpenpyxlPort
from ttbi_excel.excel.reader import read_inputs
from ttbi_excel.excel.study_sheet import read_study
from ttbi_excel.io.errors import InputError

LINE_SPEED = sc.input_field("in_line_speed")
SPEED_MIN = sc.input_field("in_speed_min")
SPAN1 = sc.SPANS.ref.cell(0, 0)  # Bridge!C20
SPAN1_LOCAL = SPAN1.split("!")[1]


@pytest.fixture(scope="module")
def example(tmp_path_factory: pytest.TempPathFactory) -> bytes:
    """The 20 m slab example as saved (openpyxl: values only, no formula in an input)."""
    return build_example(EXAMPLES[0]).save(tmp_path_factory.mktemp("f") / "ex.xlsx").read_bytes()


def _file(tmp_path: Path, data: bytes) -> Path:
    tmp_path.mkdir(parents=True, exist_ok=True)
    p = tmp_path / "bridge.xlsx"
    p.write_bytes(data)
    return p


def _errors(path: Path) -> list[tuple[str, str, str]]:
    inp = read_inputs(OpenpyxlPort.open(path))
    conv = convert_inputs(inp)
    return [(m.where, m.value, m.text) for m in conv.errors]


def test_formula_without_value_in_a_field(example: bytes, tmp_path: Path) -> None:
    """A script wrote ``=160*2`` into the line speed and saved without calculating: one
    problem at Project!C12 showing the formula (today's default, V from the speeds, is not
    used silently); the input stays byte-identical and no results file appears."""
    src = _file(tmp_path, set_field(example, "in_line_speed", formula("160*2")))
    before = src.read_bytes()
    outcome, saved = run_file(src, tmp_path / "out.xlsx")
    assert not outcome.ok and saved is None and not (tmp_path / "out.xlsx").exists()
    (p,) = [e for e in outcome.problems if e.where == f"Project!{LINE_SPEED.ref.local}"]
    assert p.value == "=160*2 (formula not calculated)"
    assert "open it in Excel or LibreOffice and save it" in p.expected
    assert src.read_bytes() == before


def test_formula_without_value_in_a_table(example: bytes, tmp_path: Path) -> None:
    """The same in the spans table: exactly one problem, at the cell (no consequence such as
    'one or more span lengths' for the table)."""
    src = _file(tmp_path, set_cells(example, "Bridge", {SPAN1_LOCAL: formula("10*2")}))
    assert _errors(src) == [
        (
            SPAN1,
            "=10*2 (formula not calculated)",
            "a value: the workbook was saved without calculating its formulas (e.g. by a "
            "script); open it in Excel or LibreOffice and save it, or type the value into the "
            "cell",
        )
    ]


def test_cached_error_value(example: bytes, tmp_path: Path) -> None:
    """``=1/0`` as Excel saves it (``#DIV/0!``) in the lowest speed, and a ``#REF!`` typed
    into a span: each is a problem naming the error and its meaning."""
    data = set_field(example, "in_speed_min", formula("1/0", "#DIV/0!", error=True))
    data = set_cells(data, "Bridge", {SPAN1_LOCAL: Xml("e", value="#REF!")})
    errors = _errors(_file(tmp_path, data))
    assert len(errors) == 2, errors
    where = {e[0]: e for e in errors}
    _, v, t = where[f"Analysis!{SPEED_MIN.ref.local}"]
    assert v == "#DIV/0! (=1/0)" and "not the error #DIV/0! (a division by zero)" in t
    _, v, t = where[SPAN1]
    assert v == "#REF!" and "a reference to a cell that was deleted" in t


def test_link_to_another_workbook_without_value(example: bytes, tmp_path: Path) -> None:
    """A link whose value the file does not hold: the problem says where the value should come
    from; nothing else is reported (not the highest speed the line speed would give)."""
    data = set_field(example, "in_line_speed", formula("[1]Sheet1!A1"))
    (e,) = _errors(_file(tmp_path, data))
    assert e[0] == f"Project!{LINE_SPEED.ref.local}" and "another workbook" in e[2]
    assert e[1] == "=[1]Sheet1!A1 (formula not calculated)"


def test_formulas_with_values_are_used(example: bytes, tmp_path: Path) -> None:
    """Formulas with the values Excel stores give the same case as the typed values; a
    formula whose value is empty text (``=IF(…,"",…)``) is a blank, i.e. the default."""
    data = set_field(example, "in_line_speed", formula("160*2", 320.0))
    data = set_field(
        data,
        "in_project_name",
        formula('"Slab bridge 20 m, "&"double track"', "Slab bridge 20 m, double track"),
    )
    data = set_cells(data, "Bridge", {SPAN1_LOCAL: formula("10*2", 20.0)})
    data = set_field(data, "in_speed_max", formula('IF(1>0,"",400)', ""))
    port = OpenpyxlPort.open(_file(tmp_path, data))
    assert port.formulas(LINE_SPEED.sheet, LINE_SPEED.ref.local) == [[Formula("=160*2", True)]]
    conv = convert_inputs(read_inputs(port))
    ref = convert_inputs(read_inputs(OpenpyxlPort.open(_file(tmp_path / "v", example))))
    assert conv.errors == [] and conv.case is not None
    assert conv.mapping == ref.mapping


def test_in_memory_formula_is_not_calculated() -> None:
    """A workbook built in memory (openpyxl never computes): the same problem, through the
    port's formulas."""
    port = build_example(EXAMPLES[0])
    port.wb[LINE_SPEED.sheet][LINE_SPEED.ref.local] = "=160*2"
    inp = read_inputs(port)
    assert [p.where for p in inp.problems] == [f"Project!{LINE_SPEED.ref.local}"]
    assert inp.fields["in_line_speed"].value is None


def test_live_excel_cell_error(tmp_path: Path) -> None:
    """The live path (XlwingsPort): Excel has calculated every formula, and an error comes as
    its text (xlwings' err_to_str) — refused at its cell, as from a file."""
    port = build_example(EXAMPLES[0])
    port.wb[LINE_SPEED.sheet][LINE_SPEED.ref.local] = "#NAME?"
    outcome = run_workbook(XlwingsPort(FakeBook(port.wb)))
    assert not outcome.ok
    (p,) = outcome.problems
    assert p.where == f"Project!{LINE_SPEED.ref.local}" and p.value == "#NAME?"
    assert "an unknown function or name" in p.expected


def test_cli_names_the_cell(
    example: bytes, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    src = _file(tmp_path, set_field(example, "in_line_speed", formula("B12*2")))
    assert main(["run", str(src), "-q"]) == 2
    err = capsys.readouterr().err
    assert f"Project!{LINE_SPEED.ref.local}: =B12*2 (formula not calculated)" in err
    assert "Traceback" not in err


SOFFICE = report.find_soffice()


@pytest.mark.libreoffice
@pytest.mark.skipif(
    SOFFICE is None and os.environ.get("REQUIRE_LIBREOFFICE") != "1",
    reason="LibreOffice (soffice) not installed; CI sets REQUIRE_LIBREOFFICE=1",
)
def test_libreoffice_recalculated(tmp_path: Path) -> None:
    """The reference: LibreOffice opens a workbook with formulas in its inputs, calculates
    and saves them as it does for an engineer; its values are used, its #DIV/0! refused."""
    port = build_example(EXAMPLES[0])
    port.wb[LINE_SPEED.sheet][LINE_SPEED.ref.local] = "=160*2"
    port.wb["Bridge"][SPAN1_LOCAL] = "=10*2"
    port.wb[SPEED_MIN.sheet][SPEED_MIN.ref.local] = "=1/0"
    src = port.save(tmp_path / "formulas.xlsx")
    (saved,) = report.convert([src], "xlsx:Calc MS Excel 2007 XML", tmp_path / "lo")
    inp = read_inputs(OpenpyxlPort.open(saved))
    assert inp.fields["in_line_speed"].value == 320
    assert inp.tables["in_spans"].rows[0][0] == 20
    assert [(p.where, p.value) for p in inp.problems] == [
        (f"Analysis!{SPEED_MIN.ref.local}", "#DIV/0! (=1/0)")
    ]


def test_text_and_numbers_in_xml_read_as_typed(example: bytes, tmp_path: Path) -> None:
    """The XML helper itself: an inline text and a number read back as typed."""
    data = set_field(example, "in_project_ref", text("R-7"))
    data = set_field(data, "in_speed_step", number(10))
    inp = read_inputs(OpenpyxlPort.open(_file(tmp_path, data)))
    assert inp.fields["in_project_ref"].value == "R-7"
    assert inp.fields["in_speed_step"].value == 10
    assert inp.problems == []


def test_study_sheet_formula(example: bytes, tmp_path: Path) -> None:
    """The Study sheet reads its cells the same way: a formula without its value is refused
    at its cell (``ttbi study WORKBOOK.xlsx``, the Run-study button)."""
    f = sc.STUDY_FIELDS[0]
    data = set_cells(example, f.sheet, {f.ref.local: formula("LOWER(A1)")})
    with pytest.raises(InputError) as err:
        read_study(OpenpyxlPort.open(_file(tmp_path, data)))
    assert [(p.where, p.value) for p in err.value.problems] == [
        (f"{f.sheet}!{f.ref.local}", "=LOWER(A1) (formula not calculated)")
    ]
