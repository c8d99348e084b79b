"""Excel data validation says what the reader says (issue 12): a cell the reader refuses is
refused when typed, with the same bounds, open where the reader's are open.

References: the reader's rules — ``solver.model.sections`` (every section dimension, modulus
and density > 0; EI and mass of a direct section > 0), ``ttbi_excel.io.casefile`` (span
length in (0.5, 1000] m, EI and mass in their ranges, axle loads and coach lengths > 0, a
vertical support spring > 0 or rigid, a rotational one >= 0), the workbook's own fields
(line speed in (0, 600] km/h). Each data validation in the built template is evaluated here
as Excel evaluates it (its type, operator and bounds, or its custom formula), and the reader
is run on the boundary values.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest
from helpers.workbook_faults import span_row
from openpyxl import load_workbook
from openpyxl.workbook.workbook import Workbook

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import cell
from ttbi_excel.excel.convert import convert_inputs
from ttbi_excel.excel.examples import EXAMPLES, build_example, fill_inputs
from ttbi_excel.excel.ports import OpenpyxlPort
from ttbi_excel.excel.reader import read_inputs
from ttbi_excel.excel.template import write_template

_CUSTOM = re.compile(r"^AND\(ISNUMBER\((\w+)\)(,INT\(\1\)=\1)?,\1>([-+0-9.E]+),\1<=([-+0-9.E]+)\)$")


@pytest.fixture(scope="module")
def fresh(tmp_path_factory: pytest.TempPathFactory) -> Workbook:
    return load_workbook(write_template(tmp_path_factory.mktemp("dv") / "t.xlsx"))


def _dv(wb: Workbook, sheet: str, coord: str) -> Any:
    (dv,) = [d for d in wb[sheet].data_validations.dataValidation if coord in d.sqref]
    return dv


def _accepts(dv: Any, x: float) -> bool:
    """Whether Excel takes the number ``x`` in a cell under ``dv`` (the forms the template
    writes: decimal/whole with an operator, or an AND(ISNUMBER, >, <=) custom formula)."""
    if dv.type == "custom":
        m = _CUSTOM.match(dv.formula1)
        assert m, dv.formula1
        whole = m.group(2) is not None
        return (not whole or float(x).is_integer()) and float(m.group(3)) < x <= float(m.group(4))
    if dv.type == "whole" and not float(x).is_integer():
        return False
    a = float(dv.formula1)
    op = dv.operator or "between"
    if op == "between":
        return a <= x <= float(dv.formula2)
    return {
        "greaterThan": x > a,
        "greaterThanOrEqual": x >= a,
        "lessThanOrEqual": x <= a,
    }[op]


def _numeric() -> list[tuple[str, str, str, Any]]:
    """(id, sheet, first cell, field or column) of every number or integer input."""
    out: list[tuple[str, str, str, Any]] = [
        (f.name, f.sheet, f.ref.local, f)
        for f in (*sc.INPUT_FIELDS, *sc.STUDY_FIELDS)
        if f.kind in ("number", "integer")
    ]
    for t in (*sc.INPUT_TABLES, sc.STUDY_LISTS):
        for j, c in enumerate(t.columns):
            if c.kind in ("number", "integer") and t is not sc.SUPPORTS:
                out.append((f"{t.name}.{c.key}", t.sheet, cell(t.ref.row, t.ref.col + j), c))
    return out


NUMERIC = _numeric()


@pytest.mark.parametrize(("sheet", "first", "spec"), [n[1:] for n in NUMERIC],
                         ids=[n[0] for n in NUMERIC])  # fmt: skip
def test_validation_is_the_fields_rule(fresh: Workbook, sheet: str, first: str, spec: Any) -> None:
    """Every number cell: the lower bound refused when the rule is '>', taken when '>=';
    below it refused; the upper bound taken, above it refused; the bounds written exactly
    (a seed's 2147483647, never 2.14748e+09), and the error message says the same."""
    dv = _dv(fresh, sheet, first)
    lo, hi = spec.minimum, spec.maximum
    assert dv.showErrorMessage and dv.error
    step = 1.0 if spec.kind == "integer" else 1e-9 * max(1.0, abs(lo or 0.0), abs(hi or 0.0))
    if lo is not None:
        assert _accepts(dv, lo) is not spec.min_open
        assert not _accepts(dv, lo - max(1.0, abs(lo)))
        assert _accepts(dv, lo + step)
        assert f"{'>' if spec.min_open else '>='} {lo:g}".replace("e-06", "E-06") in dv.error or (
            not spec.min_open and f"from {lo:g}" in dv.error
        )
    if hi is not None:
        assert _accepts(dv, hi)
        assert not _accepts(dv, hi + max(1.0, abs(hi)))
        assert str(int(hi)) in dv.error if float(hi).is_integer() else str(hi) in dv.error
    assert "e+" not in dv.error and "e+" not in str(dv.formula1) + str(dv.formula2)


POSITIVE = (
    "in_line_speed",
    "in_spans.length",
    "in_spans.EI",
    "in_spans.mass",
    "in_spans.height",
    *(f"in_spans.{k}" for k in sc.SECTION_DIMENSIONS),
    "in_user_trains.coach_length",
    "in_user_axles.load",
)
"""Inputs the reader wants > 0 (the module docstring's references)."""


@pytest.mark.parametrize("key", POSITIVE)
def test_zero_and_negatives_refused_where_the_reader_wants_more(fresh: Workbook, key: str) -> None:
    """EI, mass, section dimensions, moduli, densities, axle loads, coach lengths, span
    length and line speed: 0 and −1 are refused in Excel, a positive value in range taken."""
    (_, sheet, first, spec) = next(n for n in NUMERIC if n[0] == key)
    dv = _dv(fresh, sheet, first)
    assert not _accepts(dv, 0.0) and not _accepts(dv, -1.0)
    inside = 1.0 if spec.maximum is None else min(1.0, spec.maximum)
    assert _accepts(dv, max(inside, (spec.minimum or 0.0) * 2))


def test_support_springs_message_and_rule(fresh: Workbook) -> None:
    """Vertical springs: > 0 or rigid (0 would leave the deck unsupported), in the formula,
    the message and the description; rotational: >= 0 or clamped."""
    t = sc.SUPPORTS
    vert = _dv(fresh, t.sheet, cell(t.ref.row, t.ref.col + t.index("k_vertical")))
    rot = _dv(fresh, t.sheet, cell(t.ref.row, t.ref.col + t.index("k_rotation")))
    assert ">0)" in vert.formula1 and ">=0" not in vert.formula1
    assert "> 0" in vert.error and ">= 0" not in vert.error
    assert ">=0)" in rot.formula1 and ">= 0" in rot.error


def _errors_at(tmp_path: Path, fields: dict[str, Any], tables: dict[str, Any]) -> list[str]:
    port = build_example(EXAMPLES[0])
    fill_inputs(port, fields, tables)
    path = port.save(tmp_path / "w.xlsx")
    conv = convert_inputs(read_inputs(OpenpyxlPort.open(path)))
    return [m.where for m in conv.errors]


@pytest.mark.parametrize(
    ("fields", "tables", "where", "refused"),
    [
        ({"in_line_speed": 0}, {}, "in_line_speed", True),
        ({"in_line_speed": 600}, {}, "in_line_speed", False),
        ({}, {"in_spans": [span_row(length=0.5, type="slab", height=1.0)]}, "length", True),
        ({}, {"in_spans": [span_row(length=20, type="direct", EI=0, mass=10)]}, "EI", True),
        ({}, {"in_spans": [span_row(length=20, type="direct", EI=30, mass=0)]}, "mass", True),
        ({}, {"in_spans": [span_row(length=20, type="slab", height=-1.0)]}, "height", True),
        ({}, {"in_spans": [span_row(length=20, type="slab", height=1.0, E=0)]}, "E", True),
        ({}, {"in_spans": [span_row(length=20, type="direct", EI=30, mass=10)]}, "EI", False),
    ],
    ids=["line 0", "line 600", "span 0.5", "EI 0", "mass 0", "height -1", "E 0", "direct ok"],
)
def test_the_reader_refuses_what_validation_refuses(
    fresh: Workbook, tmp_path: Path, fields: Any, tables: Any, where: str, refused: bool
) -> None:
    """The reader, run on the value, agrees with the template's data validation of its cell
    (the two say the same rule)."""
    if where.startswith("in_"):
        f = sc.input_field(where)
        sheet, first, value = f.sheet, f.ref.local, fields[where]
    else:
        t = sc.SPANS
        sheet, first = t.sheet, cell(t.ref.row, t.ref.col + t.index(where))
        value = tables["in_spans"][0][t.index(where)]
    assert _accepts(_dv(fresh, sheet, first), float(value)) is not refused
    errors = _errors_at(tmp_path, fields, tables)
    assert (f"{sheet}!{first}" in errors) is refused, errors
