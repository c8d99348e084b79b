"""The filled example workbooks of ``examples/``, generated from the template.

``python -m ttbi_excel.excel.examples [DIR]`` writes them; a test fails when a committed example
differs from a fresh build. Each example is a dictionary of input values by defined name
(in the workbook's units) plus table rows, so the examples are readable here and follow the
template whenever it changes.

==============================  =============================================================
``slab_bridge_20m.xlsx``         the bridge of ``examples/slab_bridge_20m.toml``: one 20 m
                                 span, report slab section 1.60 m, double track, slab track,
                                 line speed 320 km/h
``composite_bridge_50m.xlsx``    one 50 m span, report steel–concrete composite box, double
                                 track; steel box depth 5.2 m, the smallest 0.1 m step that
                                 passes every check (found by running the check: the deck
                                 acceleration governs, with the 0.5 % damping of Table 6.6;
                                 5.1 m gives 5.02 m/s²)
``three_span_continuous.xlsx``   3 × 25 m continuous, prestressed report slab section 1.60 m,
                                 double track (1.50 m fails the deck acceleration)
==============================  =============================================================
"""

from __future__ import annotations

import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import parse_ref
from ttbi_excel.excel.ports import OpenpyxlPort, WorkbookPort
from ttbi_excel.excel.template import build_template

EXAMPLES_DIR = Path(__file__).resolve().parents[2] / "examples"


@dataclass(frozen=True)
class Example:
    """A filled workbook: input values by defined name and table rows by table name."""

    file: str
    fields: Mapping[str, sc.CellValue]
    tables: Mapping[str, Sequence[Sequence[sc.CellValue]]] = field(default_factory=dict)


def _span(length: float, kind: str, height: float) -> list[sc.CellValue]:
    row: list[sc.CellValue] = [None] * len(sc.SPANS.columns)
    row[sc.SPANS.index("length")] = length
    row[sc.SPANS.index("type")] = kind
    row[sc.SPANS.index("height")] = height
    row[sc.SPANS.index("tracks")] = 2
    return row


EXAMPLES: tuple[Example, ...] = (
    Example(
        "slab_bridge_20m.xlsx",
        {
            "in_project_name": "Slab bridge 20 m, double track",
            "in_project_ref": "ttbi example 1",
            "in_description": "Simply supported 20 m concrete slab bridge (report slab "
            "section, 1.60 m), two slab tracks; the bridge of slab_bridge_20m.toml.",
            "in_line_speed": 320.0,
            "in_track_type": "slab",
            "in_comfort": "very good",
            "in_material": "reinforced",
            "in_speed_min": 150.0,
            "in_speed_step": 5.0,
        },
        {"in_spans": [_span(20.0, "slab", 1.60)]},
    ),
    Example(
        "composite_bridge_50m.xlsx",
        {
            "in_project_name": "Composite box bridge 50 m, double track",
            "in_project_ref": "ttbi example 2",
            "in_description": "Simply supported 50 m steel–concrete composite box (report "
            "section), two slab tracks; steel box depth 5.2 m, the smallest 0.1 m step "
            "passing every check (the deck acceleration governs).",
            "in_line_speed": 320.0,
            "in_track_type": "slab",
            "in_comfort": "very good",
            "in_speed_min": 150.0,
            "in_speed_step": 5.0,
        },
        {"in_spans": [_span(50.0, "composite", 5.2)]},
    ),
    Example(
        "three_span_continuous.xlsx",
        {
            "in_project_name": "Three-span continuous slab bridge 3 × 25 m",
            "in_project_ref": "ttbi example 3",
            "in_description": "Continuous 3 × 25 m prestressed concrete slab bridge (report "
            "slab section 1.60 m), two slab tracks.",
            "in_line_speed": 320.0,
            "in_track_type": "slab",
            "in_comfort": "very good",
            "in_continuous": "yes",
            "in_material": "prestressed",
            "in_speed_min": 150.0,
            "in_speed_step": 5.0,
        },
        {"in_spans": [_span(25.0, "slab", 1.60) for _ in range(3)]},
    ),
)


def fill_inputs(
    port: WorkbookPort,
    fields: Mapping[str, sc.CellValue],
    tables: Mapping[str, Sequence[Sequence[sc.CellValue]]] | None = None,
) -> None:
    """Write input values through a port, addressed by defined names.

    Tables are cleared first, then filled from their first row. Used to build examples and
    test workbooks (an engineer types the same values in Excel).
    """
    names = port.defined_names()
    for name, value in fields.items():
        ref = parse_ref(names[name])
        assert ref is not None
        port.write(ref.sheet, ref.local, [[value]])
    for name, rows in (tables or {}).items():
        ref = parse_ref(names[name])
        assert ref is not None
        port.clear(ref.sheet, ref.local)
        port.write(ref.sheet, ref.local, [list(r) for r in rows])


def build_example(ex: Example) -> OpenpyxlPort:
    """The template filled with an example's inputs (in memory)."""
    port = OpenpyxlPort(build_template(), ex.file)
    fill_inputs(port, ex.fields, ex.tables)
    return port


def write_examples(directory: str | Path = EXAMPLES_DIR) -> list[Path]:
    """Write every example workbook into ``directory``; return the paths."""
    out = []
    for ex in EXAMPLES:
        out.append(build_example(ex).save(Path(directory) / ex.file))
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m ttbi_excel.excel.examples [DIR]``: write the example workbooks."""
    args = list(sys.argv[1:] if argv is None else argv)
    for p in write_examples(args[0] if args else EXAMPLES_DIR):
        sys.stdout.write(f"written {p}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
