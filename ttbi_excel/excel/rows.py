"""Row heights for wrapped text: LibreOffice does not grow a row whose wrapped cell holds a
long text when it opens a file written by openpyxl, so a printed note would run into the
next row. The heights are estimated here from the column widths."""

from __future__ import annotations

import math

from openpyxl.utils import get_column_letter
from openpyxl.worksheet.worksheet import Worksheet

LINE_HEIGHT_PT = 13.0
"""Height of one line of 10 pt text in a row [pt]."""

DEFAULT_WIDTH = 8.43
"""Width of a column without a width of its own [characters]."""


def _lines(text: str, width: float) -> int:
    """Lines a wrapped text needs in a column ``width`` characters wide (an estimate: 10 pt
    text fits about 1.2 characters per width unit)."""
    per_line = max(1.0, width * 1.2 - 1.0)
    return sum(max(1, math.ceil(len(part) / per_line)) for part in text.split("\n"))


def fit_wrapped_rows(ws: Worksheet, rows: range | None = None) -> int:
    """Give each row with wrapped text the height its longest text needs.

    Parameters
    ----------
    ws : Worksheet
    rows : range, optional
        Rows (1-based) to fit: each gets the height it needs, or the default height when
        one line is enough (a fit after an earlier run). Without it, every row of the sheet
        that needs more than one line and has no height of its own.

    Returns
    -------
    int
        The number of rows given a height of more than one line.
    """
    widths = {k: d.width for k, d in ws.column_dimensions.items() if d.width}
    need: dict[int, int] = {}
    for row in ws.iter_rows():
        for c in row:
            if not isinstance(c.value, str) or not c.value or not c.alignment.wrap_text:
                continue
            r = int(c.row or 0)
            width = float(widths.get(get_column_letter(int(c.column or 1)), DEFAULT_WIDTH))
            need[r] = max(need.get(r, 1), _lines(c.value, width))
    changed = 0
    targets = rows if rows is not None else sorted(need)
    for r in targets:
        lines = need.get(r, 1)
        if rows is None and ws.row_dimensions[r].height is not None:
            continue  # a height of its own
        ws.row_dimensions[r].height = lines * LINE_HEIGHT_PT if lines > 1 else None
        changed += lines > 1
    return changed
