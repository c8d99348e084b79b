"""Workbook inputs → the case-file mapping → :class:`~ttbi_excel.io.casefile.Case`.

One source of truth for input semantics: the input sheets are turned into the *same
mapping* a TOML case file parses to (docs/case-file.md), together with a map from every
case-file location (``"[bridge] spans[1]"``, ``"[analysis] speed_kmh min"``) to the
workbook cell it came from. :func:`~ttbi_excel.io.casefile.parse_case` then validates it, and
each problem it reports is moved to its ``Sheet!Cell`` (the case-file key stays in the
message). Only what a case file cannot express is checked here: rows of the tables, yes/no
cells, and the workbook-only inputs (running-safety limits, the track model of the
interaction analysis).

The interaction analysis (Analysis ▸ Method = Interaction or Both) becomes the case file's
``[interaction]`` table (train ``"critical"``, the interaction speed range, the track
quality, realisations, seed and the pad stiffness), parsed like a case file into
:class:`~solver.design.service.InteractionRequest`; :func:`interaction_study` then builds the
solver's :class:`~solver.interaction.study.InteractionStudy` for the critical train, with the whole
slab-track model of the Track sheet.

Units: cell value × the field's ``scale`` = case-file value (t/m → kg/m, GN·m² → N m²,
GPa → Pa, MN/m → N/m, % → ratio). km/h and kN are the case file's own units.

Split by concern; every name is re-exported here (``from ttbi_excel.excel.convert import
convert_inputs``):

- :mod:`~ttbi_excel.excel.convert.messages`: the messages, the cell of each case-file
  location, the Log's echo and the translation of a case-file problem to its cell;
- :mod:`~ttbi_excel.excel.convert.cells`: cell values and the field-reading base of the
  builder;
- :mod:`~ttbi_excel.excel.convert.project_bridge`: the Project and Bridge sheets (spans,
  sections, supports);
- :mod:`~ttbi_excel.excel.convert.analysis_trains`: the Analysis and Trains sheets and the
  Figure A2.3 table;
- :mod:`~ttbi_excel.excel.convert.interaction`: the inputs of the interaction analysis, its
  ``[interaction]`` table and messages, and :func:`interaction_study`;
- :mod:`~ttbi_excel.excel.convert.conversion`: :func:`convert_inputs` and its outcome,
  :class:`Conversion`.
"""

from __future__ import annotations

from ttbi_excel.excel.convert.conversion import Conversion, convert_inputs
from ttbi_excel.excel.convert.interaction import (
    INTERACTION_SPEEDS,
    LIMIT_CHECK_KEYS,
    WorkbookInteraction,
    interaction_study,
)
from ttbi_excel.excel.convert.messages import EchoLine, Level, Loc, Message, show, translate

__all__ = [
    "INTERACTION_SPEEDS",
    "LIMIT_CHECK_KEYS",
    "Conversion",
    "EchoLine",
    "Level",
    "Loc",
    "Message",
    "WorkbookInteraction",
    "convert_inputs",
    "interaction_study",
    "show",
    "translate",
]
