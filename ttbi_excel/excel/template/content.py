"""What a workbook holds, as plain data: the staleness tests compare the committed template
and examples with a fresh build through :func:`fingerprint`."""

from __future__ import annotations

from typing import Any

from openpyxl import Workbook
from openpyxl.worksheet.worksheet import Worksheet


def fingerprint(wb: Workbook) -> dict[str, Any]:
    """What a workbook holds, as plain data: sheets, cells (value, number format, locked),
    data validations, conditional formats, defined names, charts, protection, print setup.

    Two builds compare equal when they would open identically in Excel, whatever the zip
    timestamps; the staleness tests of the committed template and examples use it.
    """
    out: dict[str, Any] = {
        "sheets": list(wb.sheetnames),
        "names": {n: str(d.attr_text) for n, d in sorted(wb.defined_names.items())},
    }
    for ws in wb.worksheets:
        cells = []
        for (r, c), cc in sorted(ws._cells.items()):
            locked = bool(cc.protection.locked)
            value = None if cc.value == "" else cc.value
            if value is None and cc.number_format == "General" and locked:
                continue
            cells.append((r, c, value, cc.number_format, locked))
        cfs = []
        for rng in ws.conditional_formatting:
            for rule in rng.rules:
                cfs.append((str(rng.sqref), rule.type, rule.operator, tuple(rule.formula or ())))
        charts = []
        for ch in getattr(ws, "_charts", []):
            charts.append(
                tuple(
                    (
                        s.xVal.numRef.f
                        if s.xVal is not None and s.xVal.numRef is not None
                        else None,
                        s.yVal.numRef.f
                        if s.yVal is not None and s.yVal.numRef is not None
                        else None,
                    )
                    for s in ch.series
                )
            )
        out[ws.title] = {
            "state": ws.sheet_state,
            "protected": bool(ws.protection.sheet),
            "cells": cells,
            "validations": sorted(
                (str(dv.sqref), dv.type, dv.operator, dv.formula1, dv.formula2)
                for dv in ws.data_validations.dataValidation
            ),
            "conditional": sorted(cfs),
            "charts": charts,
            "comments": sorted(
                (cc.coordinate, cc.comment.text)
                for cc in ws._cells.values()
                if cc.comment is not None
            ),
            "print_area": ws.print_area,
            "print_titles": ws.print_title_rows,
            "row_breaks": [b.id for b in ws.row_breaks.brk],
            "header": _hf_text(ws),
            "orientation": ws.page_setup.orientation,
            "widths": {k: d.width for k, d in sorted(ws.column_dimensions.items()) if d.width},
        }
    return out


def _hf_text(ws: Worksheet) -> tuple[str | None, ...]:
    parts: list[str | None] = []
    for item in (ws.oddHeader, ws.oddFooter):
        if item is None:
            parts += [None, None, None]
            continue
        parts += [item.left.text, item.center.text, item.right.text]
    return tuple(parts)
