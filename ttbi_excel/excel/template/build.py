"""Build the ttbi workbook template with openpyxl, and write it.

:func:`build_template` puts the sheets together in tab order (Start, the input sheets, the
result sheets, the study sheets, the hidden Lists), adds the charts, the defined names
(checked against :func:`ttbi_excel.excel.schema.defined_names`) and the protection;
:func:`write_template` saves it, :func:`main` is ``python -m ttbi_excel.excel.template``.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from datetime import datetime
from pathlib import Path

from openpyxl import Workbook
from openpyxl.workbook.defined_name import DefinedName

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.study_export import build_study_sheets
from ttbi_excel.excel.template.charts import _charts
from ttbi_excel.excel.template.inputs import _input_sheets, _lists, _previews
from ttbi_excel.excel.template.results import _results
from ttbi_excel.excel.template.start import _start

DEFAULT_PATH = Path(__file__).resolve().parents[3] / "templates" / "ttbi_template.xlsx"
"""Where the committed template lives in a source checkout."""

FIXED_TIME = datetime(2025, 1, 1)
"""Document timestamps of the template (fixed, so that builds are reproducible)."""


def _protect(wb: Workbook) -> None:
    for name in (sc.SHEET_START, *sc.INPUT_SHEETS, sc.SHEET_LISTS):
        ws = wb[name]
        ws.protection.sheet = True
        ws.protection.formatColumns = False
        ws.protection.formatRows = False


def build_template() -> Workbook:
    """Build the template workbook in memory.

    Returns
    -------
    openpyxl.Workbook
        Sheets, inputs, result blocks, charts, defined names and protection as described in
        :mod:`ttbi_excel.excel.schema`.
    """
    wb = Workbook()
    wb.remove(wb.active)  # type: ignore[arg-type]
    for name in sc.SHEETS:
        ws = wb.create_sheet(name)
        ws.sheet_properties.tabColor = (
            "FFC000"
            if name in sc.INPUT_SHEETS
            else "5B9BD5"
            if name in sc.RESULT_SHEETS
            else "A5A5A5"
        )
    names: dict[str, str] = {}
    _start(wb, names)
    _input_sheets(wb, names)
    _previews(wb, names)
    _lists(wb)
    _results(wb, names)
    _charts(wb)
    build_study_sheets(wb, sc.STUDY_LAYOUT, names)
    _protect(wb)
    for name, text in sorted(names.items()):
        wb.defined_names[name] = DefinedName(name, attr_text=text)
    expected = {n: r.absolute for n, r in sc.defined_names().items()}
    if names != expected:  # a schema entry the builder forgot, or the reverse
        raise AssertionError(f"template names differ from the schema: {set(names) ^ set(expected)}")
    wb.properties.creator = "ttbi"
    wb.properties.title = "ttbi workbook template"
    wb.properties.created = FIXED_TIME
    wb.properties.modified = FIXED_TIME
    wb.active = 0
    return wb


def write_template(path: str | Path = DEFAULT_PATH) -> Path:
    """Build the template and save it to ``path`` (atomically); return the path."""
    from ttbi_excel.excel.ports import save_atomic

    p = Path(path)
    save_atomic(build_template(), p)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m ttbi_excel.excel.template [OUT.xlsx]``: write the template."""
    args = list(sys.argv[1:] if argv is None else argv)
    out = write_template(args[0] if args else DEFAULT_PATH)
    sys.stdout.write(f"template written to {out}\n")
    return 0
