"""Build the ttbi workbook template with openpyxl.

The committed ``templates/ttbi_template.xlsx`` is the output of :func:`build_template`;
``python -m ttbi_excel.excel.template [OUT.xlsx]`` (or ``ttbi template OUT.xlsx``) writes it, and
a test fails when the committed file differs from a fresh build.

Everything is driven by :mod:`ttbi_excel.excel.schema`: input cells (unit, default, description,
data validation, number format, unlocked), input tables, preview formulas, result blocks,
conditional formats, native charts pointing at the result blocks, defined names, sheet
protection (input sheets: labels and formulas locked) and the Report page setup.

Split by what it builds; the public names are re-exported here:

- :mod:`~ttbi_excel.excel.template.build`: :func:`build_template`, :func:`write_template`,
  :data:`DEFAULT_PATH` and ``main``;
- :mod:`~ttbi_excel.excel.template.styles`: fonts, fills and the helpers every sheet uses;
- :mod:`~ttbi_excel.excel.template.start`: the Start sheet;
- :mod:`~ttbi_excel.excel.template.inputs`: the input sheets, previews and the Lists sheet;
- :mod:`~ttbi_excel.excel.template.results`: the result sheets of the single-bridge run;
- :mod:`~ttbi_excel.excel.template.charts`: the native charts;
- :mod:`~ttbi_excel.excel.template.content`: :func:`fingerprint`, what a workbook holds as
  plain data.
"""

from __future__ import annotations

from ttbi_excel.excel.template.build import (
    DEFAULT_PATH,
    FIXED_TIME,
    build_template,
    main,
    write_template,
)
from ttbi_excel.excel.template.content import fingerprint
from ttbi_excel.excel.template.start import WORKFLOW
from ttbi_excel.excel.template.styles import (
    BOX,
    F_BODY,
    F_BOLD,
    F_HEAD,
    F_NOTE,
    F_SUB,
    F_TITLE,
    FILL_FAIL,
    FILL_GREY,
    FILL_HEAD,
    FILL_INPUT,
    FILL_PASS,
    FILL_PREVIEW,
    FILL_WARN,
    FONT,
    THIN,
    UNLOCKED,
)

__all__ = [
    "BOX",
    "DEFAULT_PATH",
    "FILL_FAIL",
    "FILL_GREY",
    "FILL_HEAD",
    "FILL_INPUT",
    "FILL_PASS",
    "FILL_PREVIEW",
    "FILL_WARN",
    "FIXED_TIME",
    "FONT",
    "F_BODY",
    "F_BOLD",
    "F_HEAD",
    "F_NOTE",
    "F_SUB",
    "F_TITLE",
    "THIN",
    "UNLOCKED",
    "WORKFLOW",
    "build_template",
    "fingerprint",
    "main",
    "write_template",
]
