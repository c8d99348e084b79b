"""Cell values, rows and the writing of result blocks through a port.

:func:`cell_value` turns any value into what a cell holds, :data:`Rows` are the 2-D lists
every block is built as, :func:`write_blocks` writes blocks and single cells by defined name
(each block padded to its capacity, :func:`fit`), and :class:`RunInfo` is what the Log and
the report header say about a run.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from datetime import datetime
from typing import Any

import numpy as np

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref, parse_ref
from ttbi_excel.excel.ports import WorkbookPort

Rows = list[list[sc.CellValue]]


@dataclass(frozen=True)
class RunInfo:
    """What the Log and the report header say about a run.

    Attributes
    ----------
    started : datetime
        Local start time.
    run_time : float
        Wall time of the whole run [s].
    source : str
        Workbook name.
    versions : dict
        Package → version (``ttbi``, ``python``, ``numpy`` …).
    """

    started: datetime
    run_time: float
    source: str
    versions: Mapping[str, str] = field(default_factory=dict)

    @property
    def ttbi(self) -> str:
        """ttbi version."""
        return self.versions.get("ttbi", "unknown")

    @property
    def stamp(self) -> str:
        """Start time as ``YYYY-MM-DD HH:MM``."""
        return self.started.strftime("%Y-%m-%d %H:%M")


def cell_value(v: Any) -> sc.CellValue:
    """A value as written to a cell: numpy scalars → Python, NaN → empty, ±inf → text,
    booleans → yes/no, text that would read as a formula gets a leading space."""
    if v is None:
        return None
    if isinstance(v, bool | np.bool_):
        return sc.YES if bool(v) else sc.NO
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, float | np.floating):
        x = float(v)
        if math.isnan(x):
            return None
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return x
    if isinstance(v, int):
        return v
    s = str(v)
    return " " + s if s.startswith(("=", "+", "@")) else s


def header_text(text: str) -> str:
    """Text for a printed page header: ``&`` doubled (Excel reads ``&x`` as a code)."""
    return text.replace("&", "&&")


def _rows(data: Iterable[Sequence[Any]]) -> Rows:
    return [[cell_value(v) for v in r] for r in data]


# ----------------------------------------------------------------------------- writing
def fit(rows: Rows, ref: Ref) -> tuple[Rows, bool]:
    """Rows padded (with empty cells) or cut to the size of ``ref``; True if cut."""
    cut = len(rows) > ref.n_rows or any(len(r) > ref.n_cols for r in rows)
    out = [
        list(r[: ref.n_cols]) + [None] * (ref.n_cols - min(len(r), ref.n_cols))
        for r in rows[: ref.n_rows]
    ]
    out += [[None] * ref.n_cols for _ in range(ref.n_rows - len(out))]
    return out, cut


def write_blocks(
    port: WorkbookPort, blocks: Mapping[str, Rows], cells: Mapping[str, sc.CellValue] | None = None
) -> list[str]:
    """Write result blocks and single result cells by defined name.

    Parameters
    ----------
    port : WorkbookPort
    blocks : dict
        Block name → rows; each block is written whole (padded to capacity), with its
        columns' number formats (:func:`~ttbi_excel.excel.schema.block_formats`).
    cells : dict, optional
        Single-cell name → value.

    Returns
    -------
    list of str
        Names of the blocks whose rows did not all fit.
    """
    names = port.defined_names()
    formats = sc.block_formats()
    cut_blocks = []
    for name, rows in blocks.items():
        ref = parse_ref(names[name])
        assert ref is not None
        data, cut = fit(rows, ref)
        if cut:
            cut_blocks.append(name)
        port.write(ref.sheet, cell_anchor(ref), data, formats.get(name, ()))
    for name, value in (cells or {}).items():
        ref = parse_ref(names[name])
        assert ref is not None
        port.write(ref.sheet, cell_anchor(ref), [[cell_value(value)]])
    return cut_blocks


def cell_anchor(ref: Ref) -> str:
    """Top-left cell of a range, e.g. ``"C5"``."""
    return ref.sub(0, 0, 1, 1).local
