"""The defined names of the template: every name and the range it refers to, gathered from
the whole contract (the template builder checks its names against them)."""

from __future__ import annotations

from ttbi_excel.excel._refs import Ref
from ttbi_excel.excel.schema.inputs import INPUT_FIELDS, INPUT_TABLES
from ttbi_excel.excel.schema.results import FORMULA_CELLS, RESULT_BLOCKS, RESULT_CELLS
from ttbi_excel.excel.schema.sheets import VERSION_CELL, VERSION_NAME
from ttbi_excel.excel.schema.study import STUDY_FIELDS, STUDY_LISTS
from ttbi_excel.excel.schema.study_results import STUDY_LAYOUT


def defined_names() -> dict[str, Ref]:
    """Every defined name of the template and the range it refers to."""
    out: dict[str, Ref] = {VERSION_NAME: VERSION_CELL}
    out.update({f.name: f.ref for f in INPUT_FIELDS})
    out.update({t.name: t.ref for t in INPUT_TABLES})
    out.update({b.name: b.ref for b in RESULT_BLOCKS})
    out.update(RESULT_CELLS)
    out.update(FORMULA_CELLS)
    out.update({f.name: f.ref for f in STUDY_FIELDS})
    out[STUDY_LISTS.name] = STUDY_LISTS.ref
    out.update(STUDY_LAYOUT.names())
    return out


def block_formats() -> dict[str, tuple[str, ...]]:
    """The number format of each column of every result block, by the block's defined name
    (the writer sets them with the values; the template leaves the empty blocks unformatted,
    which keeps the workbook small and quick to load and save)."""
    blocks = (*RESULT_BLOCKS, *STUDY_LAYOUT.blocks)
    return {b.name: tuple(b.format_of(j) for j in range(b.n_cols)) for b in blocks}
